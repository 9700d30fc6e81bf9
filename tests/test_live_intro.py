"""The live figures of lesson 00 (``explore_control`` is shared with lessons 02 and 03).

For random states (and drags: what moved since the drag began) the page's interpreter
(``scene.js`` under Node.js) draws what the kernel's does to 1e-12 (relative); the
kernel's layers are the core's curves, and what they say moved is what local and global
control predict: a Catmull-Rom spline moves near the point only, an interpolating
polynomial everywhere but at the other nodes, a Bézier curve everywhere but at its ends.
"""

from __future__ import annotations

import numpy as np
import pytest
from live_helpers import assert_page_draws_the_kernels, page_evaluate

import splinelab as sl
from splinelab.cardinal import catmull_rom
from splinelab.geometry import self_crossings
from splinelab.widgets import explore_control
from splinelab.widgets import lessons_intro as li
from splinelab.widgets._lessons_base import distance_to_polyline
from splinelab.widgets.live import evaluate_scene

SEVEN = np.array([[0, 0], [1, 1.5], [2, 0.5], [3, 2], [4, 1], [5, 2.5], [6, 1]], float)
POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.5]])


def random_points(n: int, rng) -> np.ndarray:
    steps = np.column_stack([rng.uniform(0.3, 1.5, n), rng.normal(0, 1.0, n)])
    return np.cumsum(steps, axis=0) * rng.choice([1e-3, 1.0, 50.0])


def close(a, b, rtol=1e-12) -> bool:
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(1e-300, float(np.abs(a).max(initial=0.0)), float(np.abs(b).max(initial=0.0)))
    return a.shape == b.shape and bool(np.abs(a - b).max(initial=0.0) <= rtol * scale)


def _control(p, rng):
    count = int(rng.integers(1, 4))
    families = tuple(rng.permutation(li.FAMILIES)[:count])
    figure = explore_control(p[:12], families=families)
    i = int(rng.integers(0, figure.points.shape[0]))
    size = float(np.abs(figure.points).max())
    figure.move_point(i, figure.points[i] + size * rng.normal(0, 0.2, 2))  # a drag
    return figure


def _shape(p, rng):
    if rng.random() < 0.5:  # a loop: the curve crosses itself
        p = p.copy()
        p[len(p) // 2] = p[0] + (p[-1] - p[0]) * 0.5 + rng.normal(0, 1, 2) * np.ptp(p)
    return li.explore_shape(p[:16], closed=bool(rng.random() < 0.5))


FACTORIES = {
    "control": _control,
    "fit": lambda p, rng: li.explore_fit(p[:12]),
    "extrapolation": lambda p, rng: li.explore_extrapolation(
        p[:4], t=float(rng.uniform(-0.5, 1.5))
    ),
    "shape": _shape,
    "pieces": lambda p, rng: li.explore_pieces(p[:10], t=float(rng.uniform(0, 1))),
    "continuity": lambda p, rng: li.explore_continuity(
        str(rng.choice(li.CONTINUITY_MODES)),
        np.vstack([p, p + 1.0])[:7],
        reach=float(rng.uniform(*li.REACH_RANGE)),
        bend=float(rng.uniform(*li.BEND_RANGE)),
    ),
}


def states(name: str, count: int = 24) -> list:
    rng = np.random.default_rng(sum(map(ord, name)))
    return [
        FACTORIES[name](random_points(int(rng.integers(4, 13)), rng), rng) for _ in range(count)
    ]


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_the_page_draws_what_the_kernel_computes(name):
    figures = states(name)
    cases = [(f.current_scene, f.points, f.params, f.drag_baseline) for f in figures]
    page = page_evaluate(cases)
    for figure, drawn in zip(figures, page, strict=True):
        kernel = evaluate_scene(
            figure.current_scene, figure.points, figure.params, figure.drag_baseline
        )
        assert set(drawn["layers"]) == set(kernel["layers"])
        for layer, arrays in kernel["layers"].items():
            for key, array in arrays.items():
                assert close(drawn["layers"][layer][key], array.reshape(-1, array.shape[-1])), (
                    name, layer, key, figure.params,
                )  # fmt: skip
        for readout, value in kernel["readouts"].items():
            shape = drawn["readouts"][readout].shape
            assert close(drawn["readouts"][readout], value.reshape(shape)), (name, readout)


# ====================================================================== explore_control
def test_control_draws_the_core_curves():
    figure = explore_control(SEVEN, families=li.FAMILIES)
    for family, curve in figure.curves.items():
        samples = figure.layer(family)
        assert close(samples, curve(np.linspace(0.0, 1.0, samples.shape[0])))
    assert close(figure.curves["polynomial"](np.linspace(0, 1, 7)), SEVEN)  # interpolating
    assert close(figure.curves["bezier"](np.array([0.0, 1.0])), SEVEN[[0, -1]])
    # before any drag nothing is shaded and nothing moved
    for family in li.FAMILIES:
        assert figure.layer(f"{family} moved").shape == (0, 2)
        assert figure.layer(f"{family} before").shape == (0, 2)
        assert figure.all_readouts[f"share moved, {family}"] == 0.0


def _moved_t(figure, family, tol):
    """The parameters of the samples that moved, from the core (an independent count)."""
    before = li._family_curve(family, figure.drag_baseline_points)
    after = figure.curves[family]
    samples = figure.layer(family)
    t = np.linspace(0.0, 1.0, samples.shape[0])
    old, new = before(t), after(t)
    box = np.vstack([figure.points, *(c(t) for c in figure.curves.values())])
    diagonal = np.hypot(*np.ptp(box, axis=0))
    return t[np.hypot(*(new - old).T) > tol * diagonal]


@pytest.mark.parametrize("j", range(7))
def test_local_and_global_control_as_the_lesson_says(j):
    figure = explore_control(SEVEN, families=li.FAMILIES)
    figure.drag_baseline_points = figure.points
    figure.move_point(j, SEVEN[j] + (0.3, 1.0))
    r = figure.all_readouts
    S = 6
    # Catmull-Rom (ends duplicated): P_j steers the segments j-2 … j+1 only
    moved = _moved_t(figure, "cardinal", li.ROUNDING_TOLERANCE)
    assert moved.min() >= max(0, j - 2) / S - 1e-12
    assert moved.max() <= min(S, j + 2) / S + 1e-12
    share = float(r["share moved, cardinal"][0, 0])
    assert share == pytest.approx(moved.size / figure.layer("cardinal").shape[0])
    assert share < 0.7
    # the polynomial moves everywhere but at the other nodes
    moved = _moved_t(figure, "polynomial", li.ROUNDING_TOLERANCE)
    still = np.setdiff1d(np.linspace(0, 1, 257), moved)
    others = [i / 6 for i in range(7) if i != j]
    assert all(np.min(np.abs(np.asarray(others) - t)) < 2 / 256 for t in still)
    assert float(r["share moved, polynomial"][0, 0]) > 0.95
    # the Bézier curve everywhere but at its ends (an inner point)
    moved = _moved_t(figure, "bezier", li.ROUNDING_TOLERANCE)
    if 0 < j < 6:  # the ends stay; away from them everything moves
        assert 0.0 not in moved
        assert 1.0 not in moved
        t = np.linspace(0, 1, figure.layer("bezier").shape[0])
        assert np.isin(t[(t > 0.1) & (t < 0.9)], moved).all()
    # the visible band lies inside the band beyond rounding; both are drawn on the curve
    for family in li.FAMILIES:
        visibly = float(r[f"share moved visibly, {family}"][0, 0])
        assert visibly <= float(r[f"share moved, {family}"][0, 0])
        pairs = figure.layer(f"{family} moved")
        assert pairs.shape[0] % 2 == 0
        assert close(figure.layer(f"{family} before"), figure.layer(family)) is False
        samples = figure.layer(family)
        assert all(np.any(np.all(np.abs(samples - p) < 1e-12, axis=1)) for p in pairs)


def test_control_shares_are_the_lessons_numbers_and_reset_clears_them():
    figure = explore_control(SEVEN)
    figure.move_point(1, SEVEN[1] + (0.0, 1.0))
    r = figure.all_readouts
    assert float(r["share moved, polynomial"][0, 0]) == pytest.approx(0.98, abs=0.01)
    assert float(r["share moved, cardinal"][0, 0]) == pytest.approx(0.49, abs=0.01)
    figure.reset()
    figure.move_point(0, SEVEN[0] + (0.0, 1.0))
    r = figure.all_readouts
    assert float(r["share moved, polynomial"][0, 0]) == pytest.approx(0.99, abs=0.01)
    assert float(r["share moved visibly, polynomial"][0, 0]) == pytest.approx(0.41, abs=0.01)
    figure.reset()
    assert figure.drag_baseline is None
    assert figure.all_readouts["share moved, polynomial"] == 0.0
    assert close(figure.points, SEVEN)


def test_control_rejects_bad_families_and_keeps_the_point_count():
    with pytest.raises(ValueError, match="families"):
        explore_control(SEVEN, families=("hermite",))
    with pytest.raises(ValueError, match="families"):
        explore_control(SEVEN, families=())
    with pytest.raises(TypeError, match="families"):
        explore_control(SEVEN, families=3)
    with pytest.raises(ValueError, match="at most 12"):
        explore_control(np.arange(26.0).reshape(13, 2))
    figure = explore_control(SEVEN)
    assert not figure.add_point((3.0, 5.0))  # not editable unless asked
    editable = explore_control(SEVEN, editable=True)
    assert editable.add_point((3.0, 5.0))
    assert editable.layer("polynomial").shape == (257, 2)
    single = explore_control(SEVEN, families=("bezier",))
    assert len(single.current_scene["panels"]) == 1
    assert catmull_rom(SEVEN, ends="duplicate").n_segments == 6
    assert sl.BezierCurve(SEVEN).degree == 6


@pytest.mark.parametrize("i", [0, 1, 3])
def test_share_moved_counts_every_move_beyond_rounding_and_visibly_apart(i):
    figure = explore_control(SEVEN)
    target = SEVEN[i] + (0.0, 1.0)
    figure.move_point(i, target)
    r = figure.all_readouts
    moved = SEVEN.copy()
    moved[i] = target
    # the spline: exactly the samples of the segments that use the point (duplicate
    # ends) but those at the other points, where it interpolates
    spline_before, spline_after = (catmull_rom(p, ends="duplicate") for p in (SEVEN, moved))
    t = np.linspace(0, 1, figure.layer("cardinal").shape[0])
    shift = np.hypot(*(spline_after(t) - spline_before(t)).T)
    inside = np.zeros_like(t, dtype=bool)
    for j in (j for j in range(6) if i - 2 <= j <= i + 1):
        inside |= (t >= j / 6) & (t <= (j + 1) / 6)
    assert shift[~inside].max() < 1e-13  # the far segments stay, to rounding
    others = np.isclose(t[:, None], [k / 6 for k in range(7) if k != i], atol=1e-12).any(axis=1)
    assert float(r["share moved, cardinal"][0, 0]) == pytest.approx(np.mean(inside & ~others))
    # the polynomial: everything but the samples at the other nodes moves
    u = np.linspace(0, 1, figure.layer("polynomial").shape[0])
    poly_before, poly_after = (sl.interpolate_polynomial(p) for p in (SEVEN, moved))
    shift = np.hypot(*(poly_after(u) - poly_before(u)).T)
    share = float(r["share moved, polynomial"][0, 0])
    assert share > 0.97
    assert share == pytest.approx(np.mean(shift > 1e-9), abs=0.01)
    diagonal = np.hypot(*np.ptp(np.vstack([moved, poly_after(u), spline_after(t)]), axis=0))
    visibly = float(r["share moved visibly, polynomial"][0, 0])
    assert visibly == pytest.approx(np.mean(shift > li.MOVED_TOLERANCE * diagonal), abs=0.01)
    if i == 0:  # far from P_0 the polynomial moves, by less than 0.1 % of the figure
        assert visibly < 0.6 < share
    else:
        assert visibly > 0.9
    # a later drag compares with the curve after this one
    figure.move_point(6, (6.0, 2.0))
    assert float(figure.all_readouts["share moved, cardinal"][0, 0]) < 0.35


# ====================================================================== explore_fit
@pytest.mark.parametrize("trial", range(6))
def test_fit_draws_both_curves_and_the_gaps_to_the_nearest_points(trial):
    rng = np.random.default_rng(trial)
    points = random_points(int(rng.integers(3, 13)), rng)
    figure = li.explore_fit(points)
    spline, bezier = catmull_rom(points, ends="duplicate"), sl.BezierCurve(points)
    inner, outer = figure.layer("interpolating"), figure.layer("approximating")
    assert close(inner, spline(np.linspace(0, 1, inner.shape[0])))
    assert close(outer, bezier(np.linspace(0, 1, outer.shape[0])))
    gap, nearest = distance_to_polyline(points, outer)
    pairs = figure.layer("gaps").reshape(-1, 2, 2)
    assert close(pairs[:, 0], points)
    assert close(pairs[:, 1], nearest)
    # each foot is the nearest point of the drawn curve: no sample is nearer
    for p, foot in zip(points, pairs[:, 1], strict=True):
        assert np.hypot(*(p - foot)) <= np.hypot(*(outer - p).T).min() + 1e-12 * np.ptp(points)
    worst = int(np.argmax(gap))
    assert close(figure.layer("largest distance"), [nearest[worst]])
    r = figure.all_readouts
    assert r["max distance, Catmull-Rom"] <= 1e-12 * np.abs(points).max()  # interpolating
    assert r["max distance, Bézier"] == pytest.approx(gap.max(), rel=1e-9)
    assert r["point farthest from the Bézier curve"] == f"P_{worst}"
    assert close(bezier(np.array([0.0, 1.0])), points[[0, -1]])  # through its ends only


# ====================================================================== extrapolation
@pytest.mark.parametrize("t", [-0.5, -0.1, 0.0, 0.4, 1.0, 1.2, 1.5])
def test_extrapolation_continues_the_cubic_through_the_points(t):
    figure = li.explore_extrapolation(POINTS[:4], t=t)
    # the cubic through the points at t_i = i/3, from the Lagrange form (closed form)
    nodes = np.arange(4) / 3

    def cubic(s):
        s = np.atleast_1d(s)
        out = np.zeros((s.size, 2))
        for i in range(4):
            weight = np.prod(
                [(s - nodes[j]) / (nodes[i] - nodes[j]) for j in range(4) if j != i], axis=0
            )
            out += weight[:, None] * POINTS[i]
        return out

    inside, before, after = (figure.layer(k) for k in ("inside", "before", "after"))
    assert close(inside, cubic(np.linspace(0, 1, inside.shape[0])), rtol=1e-10)
    assert close(before, cubic(np.linspace(-0.5, 0, before.shape[0])), rtol=1e-10)
    assert close(after, cubic(np.linspace(1, 1.5, after.shape[0])), rtol=1e-10)
    assert close(figure.layer("ends"), POINTS[[0, 3]], rtol=1e-10)
    interpolating = 0 <= t <= 1
    dot = figure.layer("cursor" if interpolating else "cursor outside")
    assert close(dot, cubic(t), rtol=1e-10)
    assert figure.layer("cursor outside" if interpolating else "cursor").shape == (0, 2)
    r = figure.all_readouts
    assert close(r["c(t)"], cubic(t), rtol=1e-10)
    assert r["region"] == ("interpolating" if interpolating else "extrapolating")
    with pytest.raises(ValueError, match="t"):
        figure.set(t=1.6)
    with pytest.raises(ValueError, match="4 points"):
        li.explore_extrapolation(POINTS)


# ====================================================================== explore_shape
def figure_eight(n=12):
    s = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.c_[np.sin(s), np.sin(s) * np.cos(s)]


def test_shape_marks_the_crossings_and_measures_the_length():
    figure = li.explore_shape(figure_eight(), closed=True)
    samples = figure.layer("curve")
    assert close(samples[0], samples[-1])  # closed
    crossings = figure.layer("crossings")
    assert close(crossings, self_crossings(samples, closed=True))
    assert crossings.shape[0] == 1
    assert np.hypot(*crossings[0]) < 0.05  # the figure eight crosses at the origin
    r = figure.all_readouts
    assert r["shape"] == "closed"
    assert r["self-intersections"] == 1
    assert r["length"] == pytest.approx(sl.arc_length(figure.curve))
    theta = np.linspace(0, 2 * np.pi, 10, endpoint=False)
    circle = li.explore_shape(np.c_[np.cos(theta), np.sin(theta)], closed=True)
    assert circle.layer("crossings").shape == (0, 2)  # the closing join is no crossing
    assert circle.all_readouts["length"] == pytest.approx(2 * np.pi, rel=0.01)
    assert close(circle.layer("start"), [[1.0, 0.0]])
    circle.set(closed=False)
    assert circle.all_readouts["shape"] == "open"
    two = li.explore_shape(POINTS[:2])
    two.set(closed=True)  # a closed curve needs 3 points: said, not raised
    assert "needs at least 3 points" in two.status
    assert two.params["closed"] is False


# ====================================================================== explore_pieces
@pytest.mark.parametrize("n", [2, 3, 5, 10])
def test_pieces_are_the_splines_segments_and_the_knots_its_breakpoints(n):
    rng = np.random.default_rng(n)
    points = random_points(n, rng)
    t = float(rng.uniform(0, 1))
    figure = li.explore_pieces(points, t=t)
    spline = catmull_rom(points, ends="duplicate")
    S = spline.n_segments
    assert n - 1 == S
    for i in range(S):
        piece = figure.layer(f"piece {i}")
        u = np.linspace(0, 1, piece.shape[0])
        assert close(piece, spline((i + u) / S))
        assert close(figure.layer(f"interval {i}"), [[i / S, 0], [(i + 1) / S, 0]])
    assert close(figure.layer("knots"), points)  # an interpolating spline: its points
    assert close(figure.layer("cursor"), [spline(t)])
    assert close(figure.layer("t"), [[t, 0.0]])
    r = figure.all_readouts
    assert r["pieces"] == S
    assert r["knots t_k"].split(", ")[0] == "0"
    assert r["knots t_k"].split(", ")[-1] == "1"
    i = min(int(t * S), S - 1)
    assert r["piece at t"].startswith(f"{i}, for t in [")
    layers = {layer["name"]: layer for layer in figure.current_scene["layers"]}
    assert layers["knot labels"]["text"][1] == ("1" if S == 1 else f"1/{S}")


def test_pieces_gain_a_piece_and_a_knot_with_a_point():
    figure = li.explore_pieces(POINTS)
    assert figure.all_readouts["continuity at the inner knots"] == "C^1, G^1"
    assert figure.add_point((7.0, 0.0))
    assert figure.all_readouts["pieces"] == 5
    assert figure.all_readouts["knots t_k"] == "0, 1/5, 2/5, 3/5, 4/5, 1"
    figure.set(t=1.0)
    assert figure.all_readouts["piece at t"] == "4, for t in [4/5, 1], its own parameter u = 1"
    with pytest.raises(ValueError, match="at most 10"):
        li.explore_pieces(np.arange(22.0).reshape(11, 2))


# ====================================================================== explore_continuity
def bezier_end_curvature(points, end):
    """Closed form from the derivatives of the Bernstein form, independent of the core."""
    p = np.asarray(points, float)
    n = len(p) - 1
    if end == 0:
        d1, d2 = n * (p[1] - p[0]), n * (n - 1) * (p[2] - 2 * p[1] + p[0])
    else:
        d1, d2 = n * (p[-1] - p[-2]), n * (n - 1) * (p[-1] - 2 * p[-2] + p[-3])
    return (d1[0] * d2[1] - d1[1] * d2[0]) / np.hypot(*d1) ** 3


@pytest.mark.parametrize("mode", li.CONTINUITY_MODES)
@pytest.mark.parametrize("trial", range(4))
def test_continuity_modes_hold_after_drags(mode, trial):
    rng = np.random.default_rng(trial)
    figure = li.explore_continuity(mode, reach=float(rng.uniform(0.3, 2.5)),
                                   bend=float(rng.uniform(-3, 3)))  # fmt: skip
    for _ in range(3):  # drags of the free points: the constrained ones follow
        free = [i for i in range(7) if i not in figure.fixed_indices(figure.params)]
        i = int(rng.choice(free))
        figure.move_point(i, figure.points[i] + rng.normal(0, 0.5, 2))
    p = figure.points
    left, right = p[:4], np.vstack([p[3], p[4:]])
    d = p[3] - p[2]
    cross = lambda a, b: a[0] * b[1] - a[1] * b[0]
    if mode != "C0":  # G1 at least: q_1 - q_0 is a positive multiple of p_3 - p_2
        e = p[4] - p[3]
        assert abs(cross(d, e)) <= 1e-12 * np.hypot(*d) * np.hypot(*e)
        assert d @ e > 0
    if mode in ("C1", "C2"):
        assert close(p[4] - p[3], d)  # equal velocities
    if mode in ("G2", "C2"):  # equal curvatures, from the closed form
        assert bezier_end_curvature(left, 1) == pytest.approx(
            bezier_end_curvature(right, 0), rel=1e-9, abs=1e-12
        )
    if mode == "C2":
        assert close(right[2] - 2 * right[1] + right[0], left[3] - 2 * left[2] + left[1])
    measured = sl.continuity(sl.BezierCurve(left), sl.BezierCurve(right))
    r = figure.all_readouts
    assert r["measured continuity"] == str(measured)
    assert measured.geometric >= {"C0": 0, "G1": 1, "C1": 1, "G2": 2, "C2": 2}[mode]
    assert measured.parametric >= {"C1": 1, "C2": 2}.get(mode, 0)
    # what is drawn: the core's pieces, their legs and the graphs against t
    for side, piece in zip(("left", "right"), figure.pieces, strict=True):
        samples = figure.layer(f"{side} piece")
        u = np.linspace(0, 1, samples.shape[0])
        assert close(samples, piece(u))
        speed = figure.layer(f"{side} speed")
        assert close(speed[:, 1], 2 * np.hypot(*piece.derivative(u).T))
        assert close(speed[:, 0], (0.0 if side == "left" else 0.5) + 0.5 * u)
        bend = figure.layer(f"{side} curvature")[:, 1]
        assert close(bend, sl.curvature(piece, u), rtol=1e-9)
    assert close(figure.layer("left velocity"), [d])
    assert close(figure.layer("right velocity"), [p[4] - p[3]])
    assert close(r["c'(0.5-), left"], [6 * d])
    angles = np.concatenate([figure.layer("left angle")[:, 1], figure.layer("right angle")[:, 1]])
    velocity = np.vstack([2 * piece.derivative(np.linspace(0, 1, 129)) for piece in figure.pieces])
    assert close(angles, np.degrees(np.unwrap(np.arctan2(velocity[:, 1], velocity[:, 0]))))
    assert np.abs(np.diff(angles)).max() < 180  # unwrapped: no jump of a full turn
    rings = figure.layer("join curvatures")[:, 1]
    assert close(rings, r["curvatures κ(0.5-), κ(0.5+)"], rtol=1e-9)


def test_continuity_default_is_the_lessons_g1_join_and_c0_says_how_to_see_a_kink():
    figure = li.explore_continuity()
    assert figure.params["mode"] == "G1"
    assert close(figure.points[:4], li.CONTINUITY_POINTS[:4])
    assert figure.all_readouts["measured continuity"].endswith("G^1")
    figure.set(mode="C0")
    assert "drag q_1 off that line" in figure.all_readouts["note"]
    figure.move_point(4, figure.points[4] + (0.0, 0.5))
    assert "note" not in figure.all_readouts
    assert figure.all_readouts["measured continuity"] == "C^0, G^0"
    figure.set(mode="C1")
    assert figure.current_scene["fixed"] == [4]
    assert "q₁ is set by the join" in figure.current_scene["locked_message"]
    before = figure.points[4].copy()
    figure.move_point(4, (9.0, 9.0))  # a locked point: the join puts it back
    assert close(figure.points[4], before)
    figure.set(mode="G2", reach=2.0)
    assert figure.all_readouts["measured continuity"].endswith("G^2")
    assert close(figure.points[4] - figure.points[3], 2.0 * (figure.points[3] - figure.points[2]))


def test_continuity_rejects_bad_input():
    with pytest.raises(ValueError, match="mode"):
        li.explore_continuity(mode="G3")
    with pytest.raises(ValueError, match=r"7 points|at least 7"):
        li.explore_continuity(points=li.CONTINUITY_POINTS[:5])
    with pytest.raises(ValueError, match="reach"):
        li.explore_continuity(reach=5.0)
    assert np.allclose(li.join_matrix("C0"), np.eye(7))
    assert np.allclose(li.join_matrix("C2") @ np.arange(14.0).reshape(7, 2),
                       li.constrain_join(np.arange(14.0).reshape(7, 2), "C2")[0])  # fmt: skip


# ====================================================================== degenerate input
def _degenerate(kind: str, n: int) -> np.ndarray:
    rng = np.random.default_rng(n)
    base = rng.normal(0, 1, (n, 2))
    if kind == "coincident":
        return np.zeros((n, 2))
    if kind == "collinear":
        return np.c_[np.arange(n), 2 * np.arange(n)].astype(float)
    if kind == "repeated":
        base[1] = base[0]
        return base
    return base * {"tiny": 1e-12, "huge": 1e9}[kind]


MAKERS = {
    "control": lambda p: explore_control(p[:7], families=li.FAMILIES),
    "fit": lambda p: li.explore_fit(p),
    "extrapolation": lambda p: li.explore_extrapolation(p[:4]),
    "shape": lambda p: li.explore_shape(p, closed=True),
    "pieces": lambda p: li.explore_pieces(p),
    "continuity": lambda p: li.explore_continuity("G2", p[:7]),
}


@pytest.mark.parametrize("kind", ["coincident", "collinear", "repeated", "tiny", "huge"])
@pytest.mark.parametrize("name", sorted(MAKERS))
def test_degenerate_points_end_in_the_status_line_never_in_a_nan(name, kind):
    """Points that break naive code: the figure draws finite arrays, or says why not."""
    figure = MAKERS[name](_degenerate(kind, 8))
    figure.move_point(1, figure.points[1] + 1e-3)  # and after a drag
    if figure.status:
        assert figure.status.endswith("The figure shows the last valid state.")
    scene = evaluate_scene(figure.current_scene, figure.points, figure.params)
    for layer, arrays in scene["layers"].items():
        for array in arrays.values():
            assert np.isfinite(array).all(), (name, kind, layer)
    readouts = figure.all_readouts
    for value in readouts.values():
        if isinstance(value, np.ndarray | float):
            assert np.isfinite(value).all(), (name, kind, readouts)


def test_the_continuity_sliders_move_the_join_in_the_page_and_show_where_they_act():
    from splinelab.widgets.live._scene import matrix_of

    figure = li.explore_continuity(mode="G2")
    assert {"reach", "bend"} <= set(figure.page_parameters)
    terms = figure.constraint(7, figure.params)
    for reach, bend in [(0.3, -2.0), (2.5, 3.1), (1.0, 0.0)]:
        values = {"reach": reach, "bend": bend}
        assert np.allclose(matrix_of(terms, values), li.join_matrix("G2", reach, bend), atol=1e-13)
    shown = {c["name"]: c.get("shown_when") for c in figure.widget.controls if "name" in c}
    assert shown["reach"] == ["mode", ["G1", "G2"]]
    assert shown["bend"] == ["mode", ["G2"]]
    assert_page_draws_the_kernels([(figure, None)])
