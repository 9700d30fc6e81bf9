"""The figures added to lessons 00, 01 and 02: a spline's pieces and knots, the G² join,
what moved beyond rounding and what visibly, one lerp and its weights, the polygon's
speed jump, cond(A) past 1/ε, the vertical-only drag. Each is checked against the core
or a closed form, after .set, .move_point and synthesized drags."""

import numpy as np
import pytest
from explorer_helpers import assert_artists_finite, drag
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import splinelab as sl
from splinelab import plotting
from splinelab.bezier import match_curvature
from splinelab.widgets import (
    Explorer,
    explore_continuity,
    explore_control,
    explore_lerp,
    explore_pieces,
    explore_runge,
    explore_speed_jump,
)
from splinelab.widgets.explorers import UNRESOLVED_CONDITION, resolved_condition
from splinelab.widgets.lessons_intro import MOVED_TOLERANCE, ROUNDING_TOLERANCE

POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.5]])
SEVEN = np.array([[0, 0], [1, 1.5], [2, 0.5], [3, 2], [4, 1], [5, 2.5], [6, 1]], float)
UNEVEN = np.array([[0, 0], [0.5, 1], [3, 2], [4, 0.5], [7, 1]], float)


@pytest.fixture(autouse=True)
def no_full_renders(monkeypatch):
    """The artists' data is set by ``apply`` before any render: skip the renders here
    (``test_every_new_figure_renders`` renders each figure in full)."""
    monkeypatch.setattr(Explorer, "_request_frame", lambda self, **kw: None)
    monkeypatch.setattr(Explorer, "_relayout", lambda self: None)


def drawn(line):
    return np.asarray(line.get_xydata(), dtype=float)


def cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


# ====================================================================== core: G²
def bezier_end_curvature(points, end):
    """Closed form from the derivatives of the Bernstein form, independent of the core."""
    p = np.asarray(points, float)
    n = len(p) - 1
    if end == 0:
        d1, d2 = n * (p[1] - p[0]), n * (n - 1) * (p[2] - 2 * p[1] + p[0])
    else:
        d1, d2 = n * (p[-1] - p[-2]), n * (n - 1) * (p[-1] - 2 * p[-2] + p[-3])
    return cross(d1, d2) / np.hypot(*d1) ** 3


coordinate = st.floats(-5, 5, allow_nan=False)
SIGNS: set = set()
point = st.tuples(coordinate, coordinate).map(np.array)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(
    left=st.lists(point, min_size=3, max_size=5).map(np.array),
    rest=st.lists(point, min_size=2, max_size=4).map(np.array),
    reach=st.floats(0.2, 3.0),
)
def test_match_curvature_gives_both_pieces_the_same_curvature(left, rest, reach):
    leg = left[-1] - left[-2]
    scale = max(1.0, np.abs(left).max())
    before = left[-2] - left[-3]
    # a tangent at the join, and a curvature that rounding does not decide
    assume(np.hypot(*leg) > 1e-2 * scale)
    assume(np.hypot(*before) > 1e-2 * scale)
    q1 = left[-1] + reach * leg / np.hypot(*leg)
    right = np.vstack([left[-1], q1, rest])
    matched = match_curvature(left, right)
    np.testing.assert_array_equal(np.delete(matched, 2, axis=0), np.delete(right, 2, axis=0))
    tangent = leg / np.hypot(*leg)
    # q_2 keeps its place along the tangent: it only moved across it
    assert np.dot(matched[2] - right[2], tangent) == pytest.approx(0.0, abs=1e-9 * scale)
    kappa = bezier_end_curvature(left, 1)
    SIGNS.add(np.sign(kappa))
    assert sl.curvature(sl.BezierCurve(left), 1.0) == pytest.approx(kappa, rel=1e-7, abs=1e-9)
    assert sl.curvature(sl.BezierCurve(matched), 0.0) == pytest.approx(kappa, rel=1e-7, abs=1e-9)
    n = len(right) - 1
    h = cross(tangent, matched[2] - matched[0])
    assert h == pytest.approx(n / (n - 1) * kappa * reach**2, rel=1e-9, abs=1e-9)


def test_the_property_test_reached_both_turns():
    test_match_curvature_gives_both_pieces_the_same_curvature()
    assert {-1.0, 1.0} <= SIGNS


def test_match_curvature_reaches_g2_where_the_join_was_only_g1():
    left = np.array([[0, 0], [0.8, 1.6], [2.2, 2.0], [3.0, 1.2]])
    right = np.array([[3.0, 1.2], [3.6, 0.6], [5.0, 1.0], [6.0, 1.4]])
    assert sl.continuity(sl.BezierCurve(left), sl.BezierCurve(right)).geometric == 1
    matched = sl.BezierCurve(match_curvature(left, right))
    assert sl.continuity(sl.BezierCurve(left), matched).geometric == 2
    # the lesson's closed form for cubics: h = 1.5 κ |q_1 - q_0|²
    kappa = sl.curvature(sl.BezierCurve(left), 1.0)
    tangent = (right[1] - right[0]) / np.hypot(*(right[1] - right[0]))
    h = cross(tangent, matched.control_points[2] - right[0])
    assert h == pytest.approx(1.5 * kappa * np.sum((right[1] - right[0]) ** 2))


def test_match_curvature_refuses_what_has_no_curvature():
    left = np.array([[0, 0], [1, 1], [2, 1], [2, 1]], float)
    right = np.array([[2, 1], [3, 1], [4, 2], [5, 0]], float)
    with pytest.raises(ValueError, match="left\\[-1\\] - left\\[-2\\] has zero length"):
        match_curvature(left, right)
    with pytest.raises(ValueError, match="right\\[1\\] - right\\[0\\] has zero length"):
        match_curvature(right[::-1], np.array([[2, 1], [2, 1], [4, 2]], float))
    with pytest.raises(ValueError, match="in the plane"):
        match_curvature(np.zeros((4, 3)), np.ones((4, 3)))
    with pytest.raises(ValueError, match="at least 3 points"):
        match_curvature(left[:2], right)


# ====================================================================== lesson 00: pieces
def test_pieces_are_the_splines_segments_between_its_knots():
    explorer = explore_pieces(POINTS, mode="agg")
    curve = sl.catmull_rom(POINTS, ends="duplicate")
    r = explorer.readouts
    assert r["pieces"] == 4
    np.testing.assert_allclose(r["knots t_k"], [0, 0.25, 0.5, 0.75, 1])
    # an interpolating spline: the pieces meet at the points themselves
    np.testing.assert_allclose(drawn(explorer.drawings["knots"].line), POINTS, atol=1e-12)
    for i in range(4):
        piece = drawn(explorer.drawings[f"piece {i}"].line)
        u = np.linspace(0, 1, len(piece))
        np.testing.assert_allclose(piece, curve.segment(i)(u), atol=1e-12)
        interval = drawn(explorer.drawings[f"interval {i}"].line)
        np.testing.assert_allclose(interval[:, 0], [i / 4, (i + 1) / 4])
    assert drawn(explorer.drawings["piece 4"].line).size == 0
    assert r["piece at t"] == "1, for t in [1/4, 1/2], its own parameter u = 0.2"
    assert r["continuity at the inner knots"] == "C^1, G^1"
    np.testing.assert_allclose(drawn(explorer.drawings["cursor"].marker)[0], curve(0.3))
    explorer.set(t=1.0)
    assert explorer.readouts["piece at t"].startswith("3, for t in [3/4, 1]")
    assert explorer.readouts["piece at t"].endswith("u = 1")


def test_pieces_follow_a_new_point_and_a_drag():
    explorer = explore_pieces(POINTS, mode="agg")
    assert explorer.add_point((7.0, 0.0))
    assert explorer.readouts["pieces"] == 5
    np.testing.assert_allclose(explorer.readouts["knots t_k"], np.linspace(0, 1, 6))
    labels = [t.get_text() for t in explorer.drawings["knot labels"].texts]
    assert labels[:6] == ["0", "1/5", "2/5", "3/5", "4/5", "1"]
    assert drawn(explorer.drawings["piece 4"].line).size > 0
    drag(explorer, 2, (3.0, 3.5))
    curve = sl.catmull_rom(explorer.points, ends="duplicate")
    np.testing.assert_allclose(drawn(explorer.drawings["knots"].line), explorer.points, atol=1e-12)
    piece = drawn(explorer.drawings["piece 1"].line)
    np.testing.assert_allclose(piece, curve.segment(1)(np.linspace(0, 1, len(piece))), atol=1e-12)
    explorer.move_point(1, explorer.points[0])  # two points on top of each other
    assert_artists_finite(explorer.figure)


# ====================================================================== lesson 00: G²
def right_piece(explorer):
    p = explorer.points
    return sl.BezierCurve(p[:4]), sl.BezierCurve(np.vstack([p[3], p[4:]]))


def test_g2_mode_matches_the_curvature_on_both_sides_after_drags():
    explorer = explore_continuity(mode="G2", display="agg")
    for i, target in ((2, (2.0, 2.6)), (4, (4.5, 0.0)), (5, (4.0, -1.0)), (1, (1.2, 1.0))):
        drag(explorer, i, target, steps=3)
        left, right = right_piece(explorer)
        measured = sl.continuity(left, right)
        assert measured.geometric == 2, (i, measured)
        kappa = bezier_end_curvature(left.control_points, 1)
        rings = drawn(explorer.drawings["join curvatures"].line)
        np.testing.assert_allclose(rings, [[0.5, kappa], [0.5, kappa]], rtol=1e-7)
        np.testing.assert_allclose(
            explorer.readouts["curvatures κ(0.5-), κ(0.5+)"],
            [sl.curvature(left, 1.0), sl.curvature(right, 0.0)],
        )
        p = explorer.points
        assert explorer.readouts["q_2's distance h from the tangent line"] == pytest.approx(
            1.5 * kappa * np.sum((p[4] - p[3]) ** 2), rel=1e-7
        )
    # q_2 slides along the parallel: its distance across the tangent stays
    p = explorer.points
    tangent = (p[4] - p[3]) / np.hypot(*(p[4] - p[3]))
    h = cross(tangent, p[5] - p[3])
    drag(explorer, 5, p[5] + 0.7 * tangent + 0.5 * np.array([-tangent[1], tangent[0]]))
    q = explorer.points
    assert cross(tangent, q[5] - q[3]) == pytest.approx(h)
    assert np.dot(q[5] - p[5], tangent) == pytest.approx(0.7, abs=1e-9)
    guides = explorer._guides.get_segments()
    assert len(guides) == 2  # the tangent line and its parallel through q_2


def test_curvature_panel_draws_each_pieces_curvature_and_the_modes_below_g2_differ():
    explorer = explore_continuity(mode="G1", display="agg")
    left, right = right_piece(explorer)
    u = np.linspace(0, 1, 129)
    np.testing.assert_allclose(
        drawn(explorer.drawings["right curvature"].line), np.c_[0.5 + u / 2, sl.curvature(right, u)]
    )
    np.testing.assert_allclose(
        drawn(explorer.drawings["left curvature"].line), np.c_[u / 2, sl.curvature(left, u)]
    )
    for mode in ("G1", "C1"):
        explorer.set(mode=mode)
        a, b = explorer.readouts["curvatures κ(0.5-), κ(0.5+)"]
        assert abs(a - b) > 0.1, mode  # the default points: G1 and C1 are not G2
    explorer.set(mode="C2")
    a, b = explorer.readouts["curvatures κ(0.5-), κ(0.5+)"]
    assert a == pytest.approx(b)  # C² with a non-zero velocity is G²


def test_c0_says_how_to_see_the_kink_until_there_is_one():
    explorer = explore_continuity(mode="G1", display="agg")
    explorer.set(mode="C0")
    assert "drag q_1 off that line" in explorer.status
    assert explorer.readouts["measured continuity"].endswith("G^1")
    p = explorer.points
    drag(explorer, 4, p[4] + (0.0, 0.8), steps=2)
    assert explorer.readouts["measured continuity"] == "C^0, G^0"
    assert "drag q_1" not in explorer.status


def test_g2_with_a_degenerate_join_says_so():
    explorer = explore_continuity(mode="G2", display="agg")
    explorer.move_point(2, explorer.points[3])
    assert "G^2 is undefined" in explorer.status
    assert explorer.error is None
    assert_artists_finite(explorer.figure)


# ====================================================================== lessons 00, 02: moved
@pytest.mark.parametrize("i", [0, 1, 3])
def test_share_moved_counts_every_move_beyond_rounding_and_visibly_apart(i):
    explorer = explore_control(SEVEN, mode="agg")
    target = SEVEN[i] + (0.0, 1.0)
    drag(explorer, i, target)
    r = explorer.readouts
    moved = SEVEN.copy()
    moved[i] = target
    # the spline: exactly the segments that use the point (duplicate ends), nothing else
    spline_before, spline_after = (sl.catmull_rom(p, ends="duplicate") for p in (SEVEN, moved))
    t, old = plotting.sample_curve(spline_before, 256)
    shift = np.hypot(*(spline_after(t) - old).T)
    segments = [j for j in range(6) if i - 2 <= j <= i + 1]
    inside = np.zeros_like(t, dtype=bool)
    for j in segments:
        inside |= (t >= j / 6) & (t <= (j + 1) / 6)
    # the far segments stay where they were, to rounding (not always to the last bit)
    assert shift[~inside].max() < 1e-13
    # ... and inside them every sample moves but those at the other points (it interpolates)
    others = np.isclose(t[:, None], [k / 6 for k in range(7) if k != i], atol=1e-12).any(axis=1)
    assert r["share moved, cardinal"] == pytest.approx(np.mean(inside & ~others), abs=1e-12)
    # the polynomial: everything but the samples at the other nodes moves
    poly_before, poly_after = (sl.interpolate_polynomial(p) for p in (SEVEN, moved))
    _, old = plotting.sample_curve(poly_before, 256)
    new = poly_after(np.linspace(0, 1, len(old)))
    shift = np.hypot(*(new - old).T)
    assert r["share moved, polynomial"] > 0.97
    assert r["share moved, polynomial"] == pytest.approx(np.mean(shift > 1e-9), abs=0.01)
    diagonal = np.hypot(*np.ptp(np.vstack([moved, new, spline_after(t)]), axis=0))
    visibly = np.mean(shift > MOVED_TOLERANCE * diagonal)
    assert r["share moved visibly, polynomial"] == pytest.approx(visibly, abs=0.01)
    if i == 0:  # far from P_0 the polynomial moves, by less than 0.1 % of the figure
        assert r["share moved visibly, polynomial"] < 0.6 < r["share moved, polynomial"]
    else:
        assert r["share moved visibly, polynomial"] > 0.9
    shaded = explorer._shades["polynomial"].get_segments()
    assert sum(len(s) for s in shaded) == round(r["share moved, polynomial"] * len(old))
    assert ROUNDING_TOLERANCE < MOVED_TOLERANCE


def test_share_moved_starts_again_with_every_drag_and_after_reset():
    explorer = explore_control(SEVEN, mode="agg")
    assert explorer.readouts["share moved, polynomial"] == 0.0
    drag(explorer, 1, (1.0, 2.5))
    first = explorer.readouts["share moved, cardinal"]
    drag(explorer, 6, (6.0, 2.0))  # compared with the curve after the first drag
    second = explorer.readouts["share moved, cardinal"]
    assert first > 0.4
    assert second < 0.35
    explorer.reset()
    assert explorer.readouts["share moved, cardinal"] == 0.0
    assert explorer.readouts["share moved visibly, polynomial"] == 0.0


# ====================================================================== lesson 01: lerp
@pytest.mark.parametrize("t", [-0.5, -0.2, 0.0, 0.3, 1.0, 1.25, 1.5])
def test_lerp_shows_the_point_and_its_weights(t):
    explorer = explore_lerp((0.0, 0.0), (4.0, 2.0), t=t, mode="agg")
    a, b = np.array([0.0, 0.0]), np.array([4.0, 2.0])
    position = (1 - t) * a + t * b
    r = explorer.readouts
    np.testing.assert_allclose(r["c(t)"], position)
    np.testing.assert_allclose(r["weights 1 - t, t"], [1 - t, t])
    assert r["sum of the weights"] == pytest.approx(1.0)
    np.testing.assert_allclose(
        r["|c(t) - a|, |b - c(t)|"], [abs(t) * np.hypot(4, 2), abs(1 - t) * np.hypot(4, 2)]
    )
    np.testing.assert_allclose(drawn(explorer.drawings["cursor"].marker)[0], position)
    np.testing.assert_allclose(drawn(explorer.drawings["from a"].line), [a, position])
    np.testing.assert_allclose(drawn(explorer.drawings["to b"].line), [position, b])
    np.testing.assert_allclose(
        drawn(explorer.drawings["line"].line), [a - 0.5 * (b - a), a + 1.5 * (b - a)]
    )
    for bar, weight in zip(explorer._bars, (1 - t, t), strict=True):
        low, high = bar.get_y(), bar.get_y() + bar.get_height()
        assert (low, high) == pytest.approx((min(0, weight), max(0, weight)))
    inside = 0 <= t <= 1
    assert r["where"].startswith(
        "on the segment" if inside else ("before a" if t < 0 else "past b")
    )
    color = explorer.drawings["cursor"].marker.get_color()
    assert color == (plotting.COLORS["cursor"] if inside else plotting.PALETTE["vermillion"])


def test_lerp_follows_a_and_b_and_the_view_holds_while_t_moves():
    explorer = explore_lerp(mode="agg")
    drag(explorer, 1, (1.0, 3.0))
    a, b = explorer.points
    np.testing.assert_allclose(b, (1.0, 3.0), atol=1e-9)
    np.testing.assert_allclose(explorer.readouts["c(t)"], sl.lerp(a, b, 0.3))
    limits = explorer.figure.axes[0].get_xlim(), explorer.figure.axes[0].get_ylim()
    for t in (-0.5, 1.5, 0.7):
        explorer.set(t=t)
    assert (explorer.figure.axes[0].get_xlim(), explorer.figure.axes[0].get_ylim()) == limits
    explorer.move_point(1, a)  # a = b: a point, weights still defined
    assert explorer.error is None
    np.testing.assert_allclose(explorer.readouts["c(t)"], a)
    assert_artists_finite(explorer.figure)
    with pytest.raises(ValueError, match="t must lie in"):
        explorer.set(t=2.0)


# ====================================================================== lesson 01: speed
def test_speed_jump_draws_each_pieces_speed_and_the_jumps():
    explorer = explore_speed_jump(UNEVEN, mode="agg")
    lengths = np.hypot(*np.diff(UNEVEN, axis=0).T)
    speeds = 4 * lengths  # (N - 1) |P_{i+1} - P_i|
    r = explorer.readouts
    np.testing.assert_allclose(r["speeds of the pieces, (N - 1)|P_(i+1) - P_i|"], speeds)
    np.testing.assert_allclose(r["jumps at the inner knots"], np.diff(speeds))
    steps = explorer._steps.get_segments()
    for i, step in enumerate(steps):
        np.testing.assert_allclose(step, [[i / 4, speeds[i]], [(i + 1) / 4, speeds[i]]])
    for i, jump in enumerate(explorer._jumps.get_segments()):
        np.testing.assert_allclose(jump, [[(i + 1) / 4, speeds[i]], [(i + 1) / 4, speeds[i + 1]]])
    k = int(np.argmax(np.abs(np.diff(speeds))))
    assert r["largest jump"] == f"{np.diff(speeds)[k]:+.3g} at t = {(k + 1) / 4:.3g}"
    polygon = sl.PiecewiseLinear(UNEVEN)
    assert r["speed |c'(t)|"] == pytest.approx(np.hypot(*polygon.derivative(0.3)))
    np.testing.assert_allclose(drawn(explorer.drawings["speed dot"].marker)[0], [0.3, speeds[1]])
    labels = [t.get_text() for t in explorer.drawings["speed labels"].texts]
    assert labels[:4] == [f"{s:.3g}" for s in speeds]


def test_speed_jump_vanishes_where_neighbours_are_equally_long_and_follows_drags():
    explorer = explore_speed_jump(UNEVEN, mode="agg")
    # P_2 on the circle of radius |P_1 - P_0| around P_1: the jump at t = 1/4 reads 0
    p = explorer.points
    radius = np.hypot(*(p[1] - p[0]))
    drag(explorer, 2, p[1] + (radius, 0.0))
    jumps = explorer.readouts["jumps at the inner knots"]
    assert jumps[0] == pytest.approx(0.0, abs=1e-9)
    assert explorer.drawings["jump labels"].texts[0].get_text() == "0"
    assert explorer.add_point((8.0, 0.0))
    assert len(explorer._steps.get_segments()) == 5
    speeds = explorer.readouts["speeds of the pieces, (N - 1)|P_(i+1) - P_i|"]
    np.testing.assert_allclose(speeds, 5 * np.hypot(*np.diff(explorer.points, axis=0).T))
    two = explore_speed_jump(UNEVEN[:2], mode="agg")
    assert two.readouts["jumps at the inner knots"] == "one piece: no inner knot"
    assert_artists_finite(two.figure)


# ====================================================================== lesson 02
def test_condition_beyond_one_over_epsilon_is_said_not_printed():
    assert pytest.approx(4.5036e15, rel=1e-4) == UNRESOLVED_CONDITION
    assert resolved_condition(12.5) == 12.5
    for value in (UNRESOLVED_CONDITION, 1.67e19, np.inf, np.nan):
        assert resolved_condition(value).startswith("≥ 1/ε ≈ 4.5e+15")
    figure = explore_runge(n=30)  # drawn in the page (tests/test_live_polynomial.py)
    assert figure.all_readouts["cond(A)"].startswith("≥ 1/ε")
    figure.set(n=6)
    cond = np.linalg.cond(sl.vandermonde(np.linspace(0, 1, 6)))
    assert figure.all_readouts["cond(A)"] == pytest.approx(cond, rel=1e-6)


# ====================================================================== rendering
def test_every_new_figure_renders(monkeypatch):
    monkeypatch.undo()
    import io

    from PIL import Image

    figures = [
        explore_pieces(POINTS, mode="agg"),
        explore_lerp(mode="agg", t=1.4),
        explore_speed_jump(UNEVEN, mode="agg"),
        explore_continuity(mode="G2", display="agg"),
    ]
    for explorer in figures:
        image = Image.open(io.BytesIO(explorer.to_png()))
        assert image.size[0] > 500
        assert "image/png" in explorer._repr_mimebundle_()
        assert_artists_finite(explorer.figure)
