"""Lesson 03's live figures: what the page draws is the core's, at random states.

For every figure, the page's interpreter of the scene (``scene.js`` under Node.js) draws
what the kernel's does (to 1e-12 relative), the kernel's layers are the core's curves,
cascades, hodographs, hulls, crossings, subdivisions and elevations (or a closed form),
and the kernel keeps the lesson's state rules (a degree keeps its polygon, a drag
unticks ``collinear``, the line's handles stay).
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import examples
from hypothesis import given, settings
from hypothesis import strategies as st
from live_helpers import assert_page_draws_the_kernels, close, page_evaluate, random_points
from test_live_figures import page_sends

import splinelab as sl
from splinelab.bezier import bernstein_basis, de_casteljau, polygon_distance, subdivide
from splinelab.geometry import convex_hull, distance_outside, line_crossings
from splinelab.widgets import lessons_bezier as lb
from splinelab.widgets._html import readout_name_html
from splinelab.widgets.live import evaluate_scene

P = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
ZIGZAG = np.array([[0, 0], [1, 3], [2, -2], [3, 3], [4, 0]], float)
GRID = np.linspace(0.0, 1.0, lb.SAMPLES)


def _t(rng):
    return float(rng.choice([0.0, 1.0, rng.uniform(0, 1), rng.uniform(0, 1)]))


FACTORIES = {
    "bezier": lambda p, rng: lb.explore_bezier(p, t=_t(rng), levels=bool(rng.random() < 0.7)),
    "quadratic": lambda p, rng: lb.explore_quadratic(p[:3], t=_t(rng)),
    "bernstein": lambda p, rng: lb.explore_bernstein(
        degree=min(8, len(p) - 1), t=_t(rng), points=p[:9]
    ),
    "hodograph": lambda p, rng: lb.explore_hodograph(p[:9], t=_t(rng)),
    "affine": lambda p, rng: lb.explore_affine(
        p[:9],
        angle=float(rng.uniform(-180, 180)),
        scale_x=float(rng.uniform(0.25, 2.5)),
        scale_y=float(rng.uniform(0.25, 2.5)),
        shear=float(rng.uniform(-1, 1)),
        tx=float(rng.uniform(-8, 8)),
        ty=float(rng.uniform(-8, 8)),
    ),
    "variation": lambda p, rng: lb.explore_variation(
        p[:9], line=[p[0] + rng.normal(0, 1, 2), p[-1] + rng.normal(0, 1, 2)]
    ),
    "hull": lambda p, rng: lb.explore_hull(p[:9], collinear=bool(rng.random() < 0.3)),
    "subdivision": lambda p, rng: lb.explore_subdivision(
        p[:9], t=_t(rng), depth=int(rng.integers(0, 6)), elevate=int(rng.integers(0, 6))
    ),
}


def states(name: str, count: int = 16):
    rng = np.random.default_rng(sum(map(ord, name)))
    sizes = (2, 3, 4, 5, 9, 12) if name == "bezier" else (3, 4, 5, 7, 9)
    return [FACTORIES[name](random_points(int(rng.choice(sizes)), rng), rng) for _ in range(count)]


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_the_page_draws_what_the_kernel_computes(name):
    figures = states(name)
    assert_page_draws_the_kernels([(f, None) for f in figures])


@pytest.mark.parametrize("trial", range(8))
def test_de_casteljau_draws_the_cores_cascade_curve_and_tangent(trial):
    rng = np.random.default_rng(trial)
    p = random_points(int(rng.integers(2, 13)), rng)
    t = float(rng.uniform(0, 1))
    figure = lb.explore_bezier(p, t=t)
    curve, levels, n = sl.BezierCurve(p), de_casteljau(p, t), p.shape[0] - 1
    assert close(figure.layer("curve"), curve(GRID), 1e-12)
    for r in range(1, n):
        assert close(figure.layer(f"level {r}"), levels[r])
    assert close(figure.layer("cursor"), curve(t)[None])
    assert close(figure.layer("velocity"), curve.derivative(t)[None] / n, 1e-10)
    assert close(figure.layer("velocity", "from"), curve(t)[None])
    first, second = levels[-2]
    reach = figure.tangent_reach * (second - first)
    assert close(figure.layer("tangent line"), [first - reach, second + reach])
    readouts = figure.all_readouts
    assert close(readouts["c'(t) = N (P_1^(N-1) - P_0^(N-1))"], readouts["c'(t)"][None], 1e-10)
    assert readouts["|difference|"] <= 1e-10 * np.abs(readouts["c'(t)"]).max()
    assert close(readouts["weights B_i^N(t)"], bernstein_basis(n, t))


def test_de_casteljau_names_every_point_up_to_degree_4_and_levels_above():
    figure = lb.explore_bezier(P, t=0.25)
    names = next(layer for layer in figure.current_scene["layers"] if layer["name"] == "names")
    assert names["text"] == ["c(t)", "P₀", "P₁", "P₂", "P₃", "c′(t)/N"]
    levels = next(lay for lay in figure.current_scene["layers"] if lay["name"] == "level names")
    assert levels["text"] == ["P₀⁽¹⁾", "P₁⁽¹⁾", "P₂⁽¹⁾", "P₀⁽²⁾", "P₁⁽²⁾"]
    assert close(figure.layer("level names"), np.vstack(de_casteljau(P, 0.25)[1:3]))
    for _ in range(4):  # clicks up to degree 7: one label a level
        figure.add_point([5.0, 1.0 + figure.points.shape[0]])
    assert figure.points.shape[0] == 8
    levels = next(lay for lay in figure.current_scene["layers"] if lay["name"] == "level names")
    assert levels["text"] == [f"level {r}" for r in range(1, 7)]
    controls = figure.widget.controls
    assert controls[0]["kind"] == "play"
    assert controls[0]["param"] == "t"


def test_the_figures_state_follows_the_page_and_set():
    figure = lb.explore_bezier(P)
    moved = P.copy()
    moved[1] = [1.5, 3.0]
    page_sends(figure, moved, t=0.8)
    assert close(figure.points, moved)
    assert figure.params["t"] == 0.8
    readouts = dict(figure.widget.kernel_readouts)
    assert readouts["degree N"] == "3"
    figure.set(t=1.0)
    assert close(figure.layer("cursor"), moved[-1:])


def test_quadratic_expansion_is_the_closed_form():
    q = np.array([[0.0, 0.0], [2.0, 3.0], [4.0, 0.0]])
    figure = lb.explore_quadratic(q, t=0.3)
    t = 0.3
    closed_form = (1 - t) ** 2 * q[0] + 2 * t * (1 - t) * q[1] + t**2 * q[2]
    assert close(figure.layer("cursor"), closed_form[None])
    assert close(figure.layer("level 1"), [(1 - t) * q[0] + t * q[1], (1 - t) * q[1] + t * q[2]])
    assert close(figure.layer("end tangents"), [q[1] - q[0], q[2] - q[1]])
    html = figure.widget.side_html
    assert "0.49, 0.42, 0.09" in html  # the weights at t = 0.3
    assert "(1.2, 1.26)" in html  # c(0.3)
    assert not figure.add_point([1.0, 1.0])
    page_sends(figure, q + [1.0, 0.0], t=0.5)
    assert "(3, 1.5)" in figure.widget.side_html


def test_bernstein_bars_dots_and_halos_are_the_weights():
    figure = lb.explore_bernstein(degree=5, t=0.37)
    weights = bernstein_basis(5, 0.37)
    heights = [figure.layer(f"bar {i}")[0, 1] for i in range(6)]  # each bar's top
    assert close(np.array(heights), weights)
    assert close(figure.layer("weights"), np.column_stack([np.full(6, 0.37), weights]))
    assert close(figure.layer("B2"), np.column_stack([GRID, bernstein_basis(5, GRID)[:, 2]]))
    halos = figure.layer("halos").reshape(6, figure.halo_vertices, 2)
    radii = np.hypot(*(halos - figure.points[:, None]).transpose(2, 0, 1))
    assert close(radii, np.repeat(weights[:, None] * figure.halo_radius, figure.halo_vertices, 1))
    assert figure.all_readouts["sum of weights"] == pytest.approx(1.0)


def test_bernstein_keeps_each_degrees_polygon_and_clicks_change_the_degree():
    figure = lb.explore_bernstein(degree=3)
    figure.move_point(1, [1.0, 5.0])
    dragged = figure.points
    figure.set(degree=6)
    assert figure.points.shape == (7, 2)
    assert close(figure.points, lb._default_polygon(6))
    page_sends(figure, figure.points, degree=3)  # the slider, in the page
    assert close(figure.widget.points, dragged)
    assert figure.add_point([2.0, -1.0])
    assert figure.params["degree"] == 4
    assert figure.widget.params["degree"] == 4
    assert figure.remove_point(0)
    assert figure.params["degree"] == 3


def test_hodograph_is_the_derivative_curve_from_the_origin():
    rng = np.random.default_rng(3)
    p = random_points(6, rng)
    figure = lb.explore_hodograph(p, t=0.4)
    curve = sl.BezierCurve(p)
    assert close(figure.layer("hodograph"), curve.derivative(GRID), 1e-11)
    assert close(figure.layer("hodograph points"), 5 * np.diff(p, axis=0))
    assert close(figure.layer("derivative"), curve.derivative(0.4)[None], 1e-11)
    assert close(figure.layer("end tangents"), [5 * (p[1] - p[0]), 5 * (p[-1] - p[-2])])
    assert close(figure.layer("arrow", "from"), [[0.0, 0.0]])


@settings(max_examples=examples(10), deadline=None)
@given(
    angle=st.floats(-180, 180),
    scale=st.floats(0.25, 2.5),
    shear=st.floats(-1, 1),
    shift=st.floats(-8, 8),
)
def test_affine_invariance_to_rounding(angle, scale, shear, shift):
    figure = lb.explore_affine(P, angle=angle, scale_x=scale, scale_y=2.75 - scale, shear=shear,
                               tx=shift, ty=-shift)  # fmt: skip
    a, b = lb.affine_map(angle, scale, 2.75 - scale, shear), np.array([shift, -shift])
    moved = P @ a.T + b
    assert close(figure.layer("moved points"), moved)
    assert close(figure.layer("curve"), sl.BezierCurve(moved)(GRID), 1e-11)
    assert close(figure.layer("dots"), sl.BezierCurve(P)(GRID[::8]) @ a.T + b, 1e-11)
    assert figure.all_readouts["relative to the size"] < 1e-13
    # A and b are the page's readouts (offline too): the map it applies
    assert close(figure.all_readouts["A"], a)
    assert close(figure.all_readouts["b"], b[None])


def test_affine_map_is_rotation_shear_scale():
    np.testing.assert_allclose(lb.affine_map(90, 1, 1, 0), [[0, -1], [1, 0]], atol=1e-15)
    np.testing.assert_allclose(lb.affine_map(0, 2, 3, 0.5), [[2, 1.5], [0, 3]])


def test_line_crossings_counts():
    zig = np.array([[0, 0], [1, 2], [2, 0], [3, 2], [4, 0]], float)
    assert line_crossings(zig, (0, 1), (4, 1))[0] == 4
    assert line_crossings(zig, (0, 2), (4, 2))[0] == 0  # touches the peaks only
    count, where = line_crossings(zig, (1, -1), (1, 5))  # through the vertex (1, 2): once
    assert count == 1
    np.testing.assert_allclose(where, [[1, 2]])
    assert line_crossings(zig, (1, 1), (1, 1))[0] == 0  # no line


def test_variation_marks_the_cores_crossings_and_keeps_its_handles():
    figure = lb.explore_variation(ZIGZAG, line=[[0, 0.3], [4, 0.3]])
    readouts = figure.all_readouts
    assert readouts["crossings: control polygon"] == 4
    assert readouts["crossings: curve"] == 2
    assert readouts["curve ≤ polygon"] is True
    dense = sl.BezierCurve(ZIGZAG)(np.linspace(0, 1, 1024))
    assert close(figure.layer("curve crossings"), line_crossings(dense, [0, 0.3], [4, 0.3])[1])
    assert close(figure.layer("polygon crossings"), line_crossings(ZIGZAG, [0, 0.3], [4, 0.3])[1])
    line = figure.layer("line")
    assert line[:, 0].min() < -100
    assert line[:, 0].max() > 100
    np.testing.assert_allclose(line[:, 1], 0.3)
    assert not figure.remove_point(5)
    assert "handles" in figure.status
    assert figure.add_point((5.0, 1.0))
    assert figure.control_points.shape == (6, 2)
    assert close(figure.handles, [[0, 0.3], [4, 0.3]])
    figure.move_point(7, figure.points[6])
    assert "coincide" in figure.all_readouts["line"]


@settings(max_examples=examples(40), deadline=None)
@given(
    line=st.lists(st.floats(-4, 6, allow_nan=False), min_size=4, max_size=4),
    wiggle=st.lists(st.floats(-3, 3, allow_nan=False), min_size=5, max_size=5),
)
def test_variation_diminishing_under_any_line(line, wiggle):
    control = np.c_[np.arange(5.0), wiggle]
    a, b = np.reshape(line, (2, 2))
    dense = sl.BezierCurve(control)(np.linspace(0, 1, 1024))
    assert line_crossings(dense, a, b)[0] <= line_crossings(control, a, b)[0]


def test_convex_hull_monotone_chain():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.5, 0]])
    np.testing.assert_allclose(convex_hull(square), [[0, 0], [1, 0], [1, 1], [0, 1]])
    np.testing.assert_allclose(convex_hull([[0, 0], [1, 1], [2, 2]]), [[0, 0], [2, 2]])
    np.testing.assert_allclose(convex_hull([[3, 3], [3, 3]]), [[3, 3]])
    assert distance_outside([[2.0, 0.5]], square[:4]) == pytest.approx(1.0)
    assert distance_outside([[3.0, 4.0]], [[0.0, 0.0]]) == pytest.approx(5.0)
    assert distance_outside([[1.0, 1.0]], [[0.0, 0.0], [2.0, 0.0]]) == pytest.approx(1.0)


def test_the_pages_hull_and_crossings_are_the_cores_in_hard_cases():
    """Collinear, coincident, tiny and huge points; lines through vertices."""
    cases = [
        np.array([[0, 0], [1, 1], [2, 2], [3, 3.0]]),
        np.array([[1, 1], [1, 1], [2, 0.0], [1, 1]]),
        np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.5, 0]]) * 1e-7,
        random_points(9) * 1e6,
    ]
    figures = [lb.explore_hull(p) for p in cases]
    figures += [lb.explore_variation(ZIGZAG, line=[[1, -1], [1, 5]])]
    figures += [lb.explore_variation(ZIGZAG, line=[[0, 3], [4, 3]])]
    page = page_evaluate([(f.current_scene, f.points, f.params, None) for f in figures])
    for figure, drawn in zip(figures[:4], page, strict=False):
        assert close(drawn["layers"]["hull"]["at"], convex_hull(figure.points))
    for figure, drawn in zip(figures[4:], page[4:], strict=True):
        for name in ("curve crossings", "polygon crossings"):
            assert close(drawn["layers"][name]["at"], figure.layer(name)), name


def test_hull_holds_the_curve_and_collinear_gives_constant_speed():
    figure = lb.explore_hull(P)
    assert close(figure.layer("hull"), convex_hull(P))
    assert figure.all_readouts["curve inside the hull"] is True
    figure.set(collinear=True)
    assert close(figure.points, np.linspace(P[0], P[-1], 4))
    ticks = figure.layer("ticks")
    assert close(np.diff(ticks, axis=0), np.tile((P[-1] - P[0]) / 20, (20, 1)))
    readouts = figure.all_readouts
    assert readouts["speed |c'(t)|: min"] == pytest.approx(readouts["speed |c'(t)|: max"])
    figure.set(collinear=False)  # back to where they were
    assert close(figure.points, P)


def test_hull_dragging_a_snapped_point_unticks_collinear_in_the_page():
    figure = lb.explore_hull(P, collinear=True)
    epoch = figure.widget.epoch
    moved = figure.points
    moved[1] += [0.0, 1.0]
    page_sends(figure, moved)
    assert figure.params["collinear"] is False
    assert figure.widget.params["collinear"] is False
    assert figure.widget.epoch == epoch + 1  # the page adopts the unticked box
    assert close(figure.points, moved)
    figure.set(collinear=True)
    assert close(figure.points, np.linspace(moved[0], moved[-1], 4))
    figure.set(collinear=False)  # back to the dragged points
    assert close(figure.points, moved)


@pytest.mark.parametrize("depth", [0, 1, 3])
def test_subdivision_pieces_are_the_cores_and_elevation_changes_nothing(depth):
    rng = np.random.default_rng(depth)
    p = random_points(5, rng)
    figure = lb.explore_subdivision(p, t=0.3, depth=depth, elevate=2)
    pieces = subdivide(sl.BezierCurve(p), 0.3, depth)
    assert close(figure.pieces, np.array([q.control_points for q, *_ in pieces]), 1e-11)
    assert close(figure.layer("points left"), figure.layer("pieces left"))
    elevated = sl.BezierCurve(p).elevate().elevate()
    assert close(figure.layer("elevated"), elevated.control_points)
    readouts = figure.all_readouts
    assert readouts["pieces"] == 2 ** (depth + 1)
    assert readouts["degree after elevation"] == 6
    assert readouts["max distance elevated ↔ curve"] < 1e-12 * np.abs(p).max()
    assert f"<b>depth {depth}</b>" in figure.widget.side_html
    worst = max(polygon_distance(q, 32) for q, *_ in pieces)
    assert readouts["control polygons ↔ curve: max distance"] == pytest.approx(worst)


def test_subdivision_polygons_close_in_about_four_times_a_depth():
    figure = lb.explore_subdivision(P, t=0.5, depth=3)
    assert 3.0 < figure.all_readouts["divided by, from one halving less"] < 5.0
    straight = lb.explore_subdivision(np.linspace(P[0], P[-1], 4), depth=2)
    assert straight.all_readouts["divided by, from one halving less"] == "—"


@pytest.mark.parametrize(
    ("call", "error", "match"),
    [
        (lambda: lb.explore_bezier([[0, 0]]), ValueError, "at least 2"),
        (lambda: lb.explore_bezier(np.zeros((13, 2))), ValueError, "at most 12"),
        (lambda: lb.explore_bezier(P, t=2), ValueError, "t must lie in"),
        (lambda: lb.explore_bezier(P, levels="yes"), TypeError, "levels"),
        (lambda: lb.explore_bezier(P, degree=3), TypeError, "no parameter 'degree'"),
        (lambda: lb.explore_quadratic(P), ValueError, "at most 3"),
        (lambda: lb.explore_bernstein(degree=9), ValueError, "degree must be in"),
        (lambda: lb.explore_bernstein(degree=2, points=P), ValueError, "degree \\+ 1 = 3"),
        (lambda: lb.explore_bernstein(degree="3"), TypeError, "degree"),
        (lambda: lb.explore_hodograph(np.zeros((4, 3))), ValueError, "2-D"),
        (lambda: lb.explore_affine(P, angle=400), ValueError, "angle must lie in"),
        (lambda: lb.explore_variation(P, line=[[0, 0]]), ValueError, "line"),
        (lambda: lb.explore_hull(P, collinear=1), TypeError, "collinear"),
        (lambda: lb.explore_subdivision(P, depth=9), ValueError, "depth must lie in"),
        (lambda: lb.explore_subdivision(P, depth=1.5), TypeError, "depth"),
    ],
)
def test_bad_input_is_a_clear_error(call, error, match):
    with pytest.raises(error, match=match):
        call()


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_every_figure_has_a_static_image_and_no_private_name_of_the_base(name):
    figure = states(name, 1)[0]
    bundle = figure._repr_mimebundle_()
    assert bundle["image/png"]
    assert "application/vnd.jupyter.widget-view+json" in bundle


def test_the_lesson_module_uses_no_private_name_of_the_base():
    import inspect
    import re

    from splinelab.widgets.live._figure import LiveFigure

    base = set(re.findall(r"self\.(_\w+)", inspect.getsource(LiveFigure)))
    used = set(re.findall(r"self\.(_\w+)", inspect.getsource(lb)))
    assert not used & base, sorted(used & base)


CHANGES = {
    "bezier": {"t": 1.0, "levels": False},
    "quadratic": {"t": 0.0},
    "bernstein": {"t": 0.5, "degree": 1},
    "hodograph": {"t": 1.0},
    "affine": {"angle": -180.0, "scale_x": 0.25, "shear": -1.0},
    "variation": {},
    "hull": {"collinear": True},
    "subdivision": {"t": 0.0, "depth": 5, "elevate": 5},
}


def _degenerate(points: np.ndarray, how: str) -> np.ndarray:
    points = points.astype(float).copy()
    if how == "coincident":
        points[:] = points[0]
    elif how == "collinear":
        points[:, 1] = 2.0 * points[:, 0] + 1.0
    elif how == "pair":
        points[1] = points[0]
    elif how == "tiny":
        points *= 1e-12
    elif how == "huge":
        points *= 1e9
    elif how == "overflow":
        points *= 1e95
    return points


@pytest.mark.parametrize("name", sorted(FACTORIES))
@pytest.mark.parametrize("how", ["coincident", "collinear", "pair", "tiny", "huge", "overflow"])
def test_degenerate_points_never_escape_or_draw_nan(name, how):
    figure = states(name, 1)[0]
    target = _degenerate(figure.points, how)
    for i, xy in enumerate(target):
        figure.move_point(i, xy)
    figure.set(**CHANGES[name])
    figure.add_point(figure.points.mean(axis=0) + 1e-3)
    assert figure.error is None or figure.status.endswith("the last valid state.")
    values = evaluate_scene(figure.current_scene, figure.points, figure.params)
    for layer, arrays in values["layers"].items():
        for array in arrays.values():
            assert np.isfinite(array).all(), (layer, how)
    for value in figure.all_readouts.values():
        if not isinstance(value, str):
            assert np.isfinite(np.asarray(value, dtype=float)).all()


@pytest.mark.parametrize(
    ("name", "html"),
    [
        ("segments (P_i to P_i+1), i =", "segments (P<sub>i</sub> to P<sub>i+1</sub>), i ="),
        ("weights B_i^N(t)", "weights B<sub>i</sub><sup>N</sup>(t)"),
        ("c'(1) = N (P_N - P_N-1)", "c′(1) = N (P<sub>N</sub> − P<sub>N−1</sub>)"),
        ("P_0^(1) = (1-t) P_0", "P<sub>0</sub><sup>(1)</sup> = (1−t) P<sub>0</sub>"),
        ("q_0 … q_3 of the segment", "q<sub>0</sub> … q<sub>3</sub> of the segment"),
        ("x_{max} < 2", "x<sub>max</sub> &lt; 2"),
        ("ends='control': segments", "ends=&#x27;control&#x27;: segments"),
    ],
)  # fmt: skip
def test_readout_names_are_html_with_sub_and_superscripts(name, html):
    assert readout_name_html(name) == html
