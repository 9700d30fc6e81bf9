"""The live figures of lesson 01: one lerp and its weights, the polygon and the staircase
of its velocity, the polygon's speed and its jumps.

For random states the page's interpreter (``scene.js`` under Node.js) draws what the
kernel's does to 1e-12 (relative), and the kernel's layers are the core's lerp and
``PiecewiseLinear``, or closed forms: ``(N - 1) |P_(i+1) - P_i|`` for the speeds.
"""

from __future__ import annotations

import numpy as np
import pytest
from live_helpers import assert_page_draws_the_kernels, close, page_evaluate, random_points

import splinelab as sl
from splinelab.plotting import COLORS, PALETTE
from splinelab.widgets import explore_lerp, explore_linear, explore_speed_jump
from splinelab.widgets import lessons_linear as ll
from splinelab.widgets.live import evaluate_scene

UNEVEN = np.array([[0, 0], [0.5, 1], [3, 2], [4, 0.5], [7, 1]], float)


FACTORIES = {
    "lerp": lambda p, rng: explore_lerp(p[0], p[1], t=float(rng.uniform(-0.5, 1.5))),
    "linear": lambda p, rng: explore_linear(p, t=float(rng.uniform(0, 1))),
    "speed": lambda p, rng: explore_speed_jump(p[:10], t=float(rng.uniform(0, 1))),
}


def states(name: str, count: int = 24) -> list:
    rng = np.random.default_rng(sum(map(ord, name)))
    out = [FACTORIES[name](random_points(int(rng.integers(2, 13)), rng), rng) for _ in range(count)]
    # the edges: t at a knot and at the ends, two points (one piece, no inner knot)
    out.append(FACTORIES[name](UNEVEN, rng))
    out[-1].set(t=0.5 if name != "lerp" else 1.0)
    out.append(FACTORIES[name](UNEVEN[:2], rng))
    out[-1].set(t=1.0 if name != "lerp" else -0.5)
    return out


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_the_page_draws_what_the_kernel_computes(name):
    figures = states(name)
    assert_page_draws_the_kernels([(f, None) for f in figures])


# ====================================================================== lerp
@pytest.mark.parametrize("t", [-0.5, -0.2, 0.0, 0.3, 1.0, 1.25, 1.5])
def test_lerp_draws_the_point_its_parts_and_its_weights(t):
    figure = explore_lerp((0.0, 0.0), (4.0, 2.0), t=t)
    a, b = np.array([0.0, 0.0]), np.array([4.0, 2.0])
    position = (1 - t) * a + t * b  # the closed form, not the core's lerp
    r = figure.all_readouts
    assert close(r["c(t)"], [position])
    assert close(r["weights 1 - t, t"], [[1 - t, t]])
    assert r["sum of the weights"] == pytest.approx(1.0)
    length = np.hypot(4, 2)
    assert close(r["|c(t) - a|, |b - c(t)|"], [abs(t) * length, abs(1 - t) * length])
    assert close(figure.layer("from a"), [a, position])
    assert close(figure.layer("to b"), [position, b])
    assert close(figure.layer("line"), [a - 0.5 * (b - a), a + 1.5 * (b - a)])
    assert close(figure.layer("weight of a"), [[0.0, 1 - t]])
    assert close(figure.layer("weight of b"), [[1.0, t]])
    layers = evaluate_scene(figure.current_scene, figure.points, figure.params)["layers"]
    assert close(layers["weight labels"]["values"][:, 0], [1 - t, t])  # each bar's number
    inside = 0 <= t <= 1
    assert figure.layer("cursor").shape[0] == int(inside)  # orange on the segment
    assert figure.layer("cursor outside").shape[0] == int(not inside)  # vermillion off it
    layers = {layer["name"]: layer for layer in figure.current_scene["layers"]}
    assert layers["cursor"]["color"] == COLORS["cursor"]
    assert layers["cursor outside"]["color"] == PALETTE["vermillion"]
    assert r["where"].startswith(
        "on the segment" if inside else ("before a" if t < 0 else "past b")
    )


def test_lerp_follows_a_and_b_and_rejects_bad_input():
    figure = explore_lerp()
    figure.move_point(1, (1.0, 3.0))
    a, b = figure.points
    assert close(figure.all_readouts["c(t)"], [sl.lerp(a, b, 0.3)])
    figure.move_point(1, a)  # a = b: a point, the weights still defined
    assert figure.error is None
    assert figure.status == ""
    assert close(figure.all_readouts["c(t)"], [a])
    with pytest.raises(ValueError, match="t"):
        figure.set(t=2.0)
    with pytest.raises(ValueError, match="t"):
        explore_lerp(t=-0.6)
    with pytest.raises(ValueError, match="2-D"):
        explore_lerp((0, 0, 0), (1, 1, 1))
    with pytest.raises(TypeError, match="k"):
        figure.set(k=1)
    assert not figure.add_point((5.0, 5.0))  # exactly a and b
    assert figure.points.shape == (2, 2)


# ====================================================================== the polygon
@pytest.mark.parametrize("trial", range(8))
def test_the_polygon_figure_draws_the_core_curve_and_its_staircase(trial):
    rng = np.random.default_rng(trial)
    points = random_points(int(rng.integers(2, 13)), rng)
    t = float(rng.uniform(0, 1))
    figure = explore_linear(points, t=t)
    polygon = sl.PiecewiseLinear(points)
    samples = figure.layer("curve")
    assert close(samples, polygon(np.linspace(0.0, 1.0, samples.shape[0])))
    assert close(figure.layer("cursor"), [polygon(t)])
    assert close(figure.layer("velocity"), [polygon.derivative(t)])
    S = len(points) - 1
    assert figure.current_scene["layers"][1]["scale"] == pytest.approx(1 / S)  # one segment
    # the staircase: (N - 1)(P_(i+1) - P_i) from t_i to t_(i+1), an independent closed form
    legs = S * np.diff(points, axis=0)
    knots = np.arange(S + 1) / S
    for col, name in enumerate(("x′(t)", "y′(t)")):
        stairs = figure.layer(name)
        expected = np.column_stack([np.repeat(knots, 2)[1:-1], np.repeat(legs[:, col], 2)])
        assert close(stairs, expected)
        assert close(figure.layer(f"{name} at t"), [[t, polygon.derivative(t)[col]]])
    r = figure.all_readouts
    i = min(int(np.floor(t * S)), S - 1)
    assert r["segment"].startswith(f"{i} (P_{i} to P_{i + 1}), u = ")
    assert float(r["segment"].split("u = ")[1]) == pytest.approx(t * S - i, abs=5e-4)
    if S == 1:
        assert r["continuity"] == "one segment: no joins"
    else:  # a random polygon has a kink: C^0 at its weakest join
        assert r["continuity"].startswith("C^0, G^0 (the weakest join, at t = ")


def test_the_polygon_readouts_name_segment_and_join_and_points_come_and_go():
    figure = explore_linear(UNEVEN, t=0.5)
    assert figure.all_readouts["segment"] == "2 (P_2 to P_3), u = 0"
    assert figure.all_readouts["continuity"].startswith("C^0, G^0")
    line = explore_linear([[0, 0], [1, 1], [2, 2]], t=1.0)  # equal steps on a line: C¹
    assert line.all_readouts["segment"] == "1 (P_1 to P_2), u = 1"
    assert not line.all_readouts["continuity"].startswith("C^0")  # smooth: no kink
    assert figure.add_point((8.0, 0.0))
    assert figure.points.shape == (6, 2)
    assert figure.layer("x′(t)").shape == (10, 2)
    assert figure.remove_point(0)
    assert close(figure.layer("curve")[0], figure.points[0])
    with pytest.raises(ValueError, match="at least 2"):
        explore_linear([[0, 0]])
    with pytest.raises(ValueError, match="at most 16"):
        explore_linear(np.arange(34.0).reshape(17, 2))


# ====================================================================== speed jump
def test_speed_jump_draws_each_pieces_speed_and_the_jumps():
    figure = explore_speed_jump(UNEVEN)
    speeds = 4 * np.hypot(*np.diff(UNEVEN, axis=0).T)  # (N - 1) |P_(i+1) - P_i|
    r = figure.all_readouts
    assert close(r["speeds of the pieces, (N - 1)|P_(i+1) - P_i|"], speeds)
    assert close(r["jumps at the inner knots"], np.diff(speeds))
    steps = figure.layer("steps").reshape(-1, 2, 2)
    for i, step in enumerate(steps):
        assert close(step, [[i / 4, speeds[i]], [(i + 1) / 4, speeds[i]]])
    jumps = figure.layer("jumps").reshape(-1, 2, 2)
    for i, jump in enumerate(jumps):
        assert close(jump, [[(i + 1) / 4, speeds[i]], [(i + 1) / 4, speeds[i + 1]]])
    k = int(np.argmax(np.abs(np.diff(speeds))))
    assert r["largest jump"] == f"+{np.diff(speeds)[k]:.4g} at t = {(k + 1) / 4:.4g}"
    polygon = sl.PiecewiseLinear(UNEVEN)
    assert close(r["speed |c'(t)|"], [[np.hypot(*polygon.derivative(0.3))]])
    assert close(figure.layer("speed at t"), [[0.3, speeds[1]]])
    labels = evaluate_scene(figure.current_scene, figure.points, figure.params)["layers"]
    assert close(labels["speed labels"]["values"][:, 0], speeds)
    assert close(labels["jump labels"]["values"][:, 0], np.diff(speeds))  # each jump's number
    assert close(figure.layer("speed labels"), 0.5 * (UNEVEN[:-1] + UNEVEN[1:]))


def test_speed_jump_reads_zero_where_neighbours_are_equally_long_and_follows_changes():
    figure = explore_speed_jump(UNEVEN)
    p = figure.points
    radius = np.hypot(*(p[1] - p[0]))
    figure.move_point(2, p[1] + (radius, 0.0))  # |P_2 - P_1| = |P_1 - P_0|: no jump at 1/4
    jumps = figure.all_readouts["jumps at the inner knots"]
    assert jumps[0] == 0.0  # rounding noise shown as 0
    assert figure.add_point((8.0, 0.0))
    assert figure.layer("steps").shape == (10, 2)
    speeds = figure.all_readouts["speeds of the pieces, (N - 1)|P_(i+1) - P_i|"]
    assert close(speeds, 5 * np.hypot(*np.diff(figure.points, axis=0).T))
    two = explore_speed_jump(UNEVEN[:2])
    assert two.all_readouts["jumps at the inner knots"] == "one piece: no inner knot"
    assert "jumps" not in [layer["name"] for layer in two.current_scene["layers"]]
    assert two.layer("steps").shape == (2, 2)
    with pytest.raises(ValueError, match="at most 10"):
        explore_speed_jump(np.arange(22.0).reshape(11, 2))
    with pytest.raises(TypeError, match="editable"):
        explore_speed_jump(UNEVEN, editable="yes")


def test_every_figure_has_a_static_image_and_a_widget():
    for figure in (explore_lerp(t=1.4), explore_linear(UNEVEN), explore_speed_jump(UNEVEN)):
        bundle = figure._repr_mimebundle_()
        assert bundle["image/png"]
        assert "application/vnd.jupyter.widget-view+json" in bundle
        assert repr(figure).startswith(type(figure).__name__)
    assert ll.lerp_weights(0.25) == pytest.approx([0.75, 0.25])


@pytest.mark.parametrize("kind", ["coincident", "tiny", "huge"])
@pytest.mark.parametrize(
    "make",
    [
        lambda p: explore_lerp(p[0], p[1], t=1.5),
        lambda p: explore_linear(p, t=1.0),
        lambda p: explore_speed_jump(p, t=0.0),
    ],
    ids=["lerp", "linear", "speed"],
)
def test_degenerate_points_draw_finite_arrays(make, kind):
    points = {"coincident": np.zeros((5, 2)), "tiny": UNEVEN * 1e-12, "huge": UNEVEN * 1e9}[kind]
    figure = make(points)
    for layer, arrays in evaluate_scene(figure.current_scene, figure.points, figure.params)[
        "layers"
    ].items():
        for array in arrays.values():
            assert np.isfinite(array).all(), layer
    assert figure.status == ""
    if kind == "coincident" and isinstance(figure, ll.SpeedJumpExplorer):  # no speed at all
        assert close(figure.all_readouts["jumps at the inner knots"], np.zeros(3))


def test_the_page_finds_the_segment_at_a_node_as_the_core_does():
    """t = 15/22 on 22 segments: t·S rounds to just below 15; the page's velocity there
    is segment 15's, the core's and the kernel interpreter's."""
    from splinelab.widgets.live import curve_map, markers

    points = np.c_[np.arange(23.0), (np.arange(23.0) ** 2) % 7]
    cases = []
    for i in (3, 15, 19):
        at = {"op": "at", "curve": "c", "t": i / 22, "order": 1}
        scene = {
            "panels": [{}],
            "curves": {"c": curve_map(sl.PiecewiseLinear, 23)},
            "layers": [markers("velocity", at)],
        }
        cases.append((scene, points, {}, None))
    drawn = page_evaluate(cases)
    for (scene, *_), page, i in zip(cases, drawn, (3, 15, 19), strict=True):
        expected = 22 * (points[i + 1] - points[i])
        kernel = evaluate_scene(scene, points, {})["layers"]["velocity"]["at"]
        np.testing.assert_allclose(np.reshape(page["layers"]["velocity"]["at"], (1, 2)), [expected])
        np.testing.assert_allclose(kernel, [expected])
        np.testing.assert_allclose(sl.PiecewiseLinear(points).derivative(i / 22), expected)
