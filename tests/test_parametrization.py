"""Catmull-Rom parametrizations (uniform, centripetal, chordal) and constant-speed motion."""

import numpy as np
import pytest
from conftest import examples
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.interpolate import CubicHermiteSpline

import splinelab as sl


def barry_goldman(p0, p1, p2, p3, alpha, u):
    """Point of the segment P1 → P2 by the Barry-Goldman pyramid of lerps (independent oracle)."""
    t0 = 0.0
    t1 = t0 + np.linalg.norm(p1 - p0) ** alpha
    t2 = t1 + np.linalg.norm(p2 - p1) ** alpha
    t3 = t2 + np.linalg.norm(p3 - p2) ** alpha
    s = (t1 + u * (t2 - t1))[:, None]

    def blend(a, b, ta, tb):
        return (tb - s) / (tb - ta) * a + (s - ta) / (tb - ta) * b

    a1, a2, a3 = blend(p0, p1, t0, t1), blend(p1, p2, t1, t2), blend(p2, p3, t2, t3)
    b1, b2 = blend(a1, a2, t0, t2), blend(a2, a3, t1, t3)
    return blend(b1, b2, t1, t2)


def spread_points(n, seed):
    rng = np.random.default_rng(seed)
    return np.cumsum(rng.normal(size=(n, 2)) + [1.0, 0.0], axis=0)


@pytest.mark.parametrize("alpha", [0.0, 0.5, 1.0, 0.3])
@pytest.mark.parametrize(
    ("ends", "closed"), [("control", False), ("reflect", False), ("control", True)]
)
def test_every_segment_matches_the_barry_goldman_pyramid(alpha, ends, closed):
    points = spread_points(7, seed=int(alpha * 10) + closed)
    spline = sl.catmull_rom(points, alpha=alpha, ends=ends, closed=closed)
    if closed:
        extended = np.vstack([points[-1:], points, points[:2]])
    elif ends == "reflect":
        extended = np.vstack([2 * points[0] - points[1], points, 2 * points[-1] - points[-2]])
    else:
        extended = points
    u = np.linspace(0.0, 1.0, 41)
    for i in range(spline.n_segments):
        expected = barry_goldman(*extended[i : i + 4], alpha, u)
        got = spline((i + u) / spline.n_segments)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12 * np.abs(points).max())


@pytest.mark.parametrize("alpha", [0.5, 1.0])
def test_matches_cubic_hermite_spline_on_the_knots(alpha):
    points = spread_points(9, seed=4)
    spline = sl.catmull_rom(points, alpha=alpha)
    oracle = CubicHermiteSpline(spline.knot_values, spline.knots, spline.tangents, axis=0)
    t = np.linspace(0.0, 1.0, 513)
    index = np.minimum((t * spline.n_segments).astype(int), spline.n_segments - 1)
    u = t * spline.n_segments - index
    s = spline.knot_values[index] + u * spline.intervals[index]
    np.testing.assert_allclose(spline(t), oracle(s), rtol=0, atol=1e-12)
    # velocity in t is the knot-parameter velocity times the segment's knot interval
    velocity = oracle(s, 1) * (spline.intervals[index] * spline.n_segments)[:, None]
    np.testing.assert_allclose(spline.derivative(t), velocity, rtol=1e-10, atol=1e-9)


def test_uniform_is_the_cardinal_spline_with_k_one_half():
    points = spread_points(8, seed=5)
    t = np.linspace(0, 1, 301)
    for closed in (False, True):
        uniform = sl.catmull_rom(points, closed=closed)  # alpha = 0 by default
        assert type(uniform) is sl.CatmullRomSpline
        assert isinstance(uniform, sl.CubicHermiteSpline)
        assert not isinstance(uniform, sl.CardinalSpline)  # a family of its own
        assert uniform.alpha == sl.CatmullRomSpline(points).alpha == 0.0
        same = sl.CatmullRomSpline(points, closed=closed)
        cardinal = sl.CardinalSpline(points, k=0.5, closed=closed)
        # the same numbers, bit for bit: one formula for the uniform tangents
        np.testing.assert_array_equal(uniform(t), cardinal(t))
        np.testing.assert_array_equal(same.tangents, cardinal.tangents)
        np.testing.assert_array_equal(same.derivative(t, 2), cardinal.derivative(t, 2))


def test_joins_are_g1_and_pass_through_the_points():
    points = spread_points(8, seed=6)
    spline = sl.catmull_rom(points, alpha=0.5, closed=True)
    np.testing.assert_allclose(spline(spline.breakpoints), np.vstack([points, points[:1]]))
    for i in range(spline.n_segments):
        join = sl.continuity(spline.segment(i), spline.segment((i + 1) % spline.n_segments))
        assert join.geometric >= 1
        assert join.parametric >= 0


def _segment_has_cusp_or_loop(segment, samples=400):
    """A zero speed inside the segment (a cusp) or two crossing pieces (a loop)."""
    u = np.linspace(0.0, 1.0, samples)
    speed = np.linalg.norm(segment.derivative(u), axis=1)
    if speed[1:-1].min() < 1e-9 * max(1.0, speed.max()):  # the ends may have zero tangents
        return True
    xy = segment(u)
    a, b = xy[:-1], xy[1:]
    for j in range(len(a) - 2):  # does piece j cross a later, non-adjacent piece?
        c, d = a[j + 2 :], b[j + 2 :]
        r, s = b[j] - a[j], d - c
        denominator = r[0] * s[:, 1] - r[1] * s[:, 0]
        ok = np.abs(denominator) > 1e-15
        q = c - a[j]
        lam = np.where(
            ok, (q[:, 0] * s[:, 1] - q[:, 1] * s[:, 0]) / np.where(ok, denominator, 1), -1
        )
        mu = np.where(ok, (q[:, 0] * r[1] - q[:, 1] * r[0]) / np.where(ok, denominator, 1), -1)
        if np.any(ok & (lam > 0) & (lam < 1) & (mu > 0) & (mu < 1)):
            return True
    return False


def test_the_classic_configuration_loops_when_uniform_but_not_when_centripetal():
    # a short middle chord between two long ones: uniform Catmull-Rom overshoots into a loop
    points = np.array([[2.4, -1.0], [2.7, 2.4], [2.8, 2.8], [-1.1, 2.6]])
    assert _segment_has_cusp_or_loop(sl.catmull_rom(points).segment(0))
    assert not _segment_has_cusp_or_loop(sl.catmull_rom(points, alpha=0.5).segment(0))


coordinates = st.floats(-10, 10, allow_nan=False, allow_infinity=False)


@settings(max_examples=examples(60), deadline=None)
@given(arrays(np.float64, (4, 2), elements=coordinates))
def test_centripetal_has_no_cusp_or_self_intersection_inside_a_segment(points):
    chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
    if chords.min() < 1e-3 * max(1.0, chords.max()):  # (nearly) coincident points
        return
    segment = sl.catmull_rom(points, alpha=0.5).segment(0)
    assert not _segment_has_cusp_or_loop(segment)


def test_bad_parametrizations_are_refused_with_a_reason():
    points = spread_points(5, seed=7)
    with pytest.raises(ValueError, match=r"alpha must lie in \[0, 1\].*got 2.0"):
        sl.catmull_rom(points, alpha=2.0)
    with pytest.raises(ValueError, match="alpha must be finite"):
        sl.catmull_rom(points, alpha=float("nan"))
    with pytest.raises(TypeError, match="alpha must be a real number"):
        sl.catmull_rom(points, alpha="centripetal")
    with pytest.raises(ValueError, match=r"ends='duplicate'.*zero knot interval"):
        sl.catmull_rom(points, alpha=0.5, ends="duplicate")
    repeated = np.vstack([points[:2], points[1:]])
    with pytest.raises(ValueError, match="points P_1 and P_2 coincide"):
        sl.catmull_rom(repeated, alpha=0.5)
    with pytest.raises(TypeError, match="catmull_rom fixes k"):
        sl.catmull_rom(points, k=0.3)
    with pytest.raises(ValueError, match="a closed CatmullRomSpline needs at least 3"):
        sl.catmull_rom(points[:2], alpha=0.5, closed=True)


def test_repr_names_the_parametrization():
    spline = sl.catmull_rom(spread_points(5, seed=8), alpha=0.5, closed=True)
    assert repr(spline).startswith("CatmullRomSpline(alpha=0.5, closed")


# -- constant speed ---------------------------------------------------------------------


def closed_track(n=50, seed=9):
    rng = np.random.default_rng(seed)
    angle = np.sort(rng.uniform(0, 2 * np.pi, n))
    radius = 3 + rng.uniform(-0.5, 0.5, n)
    return np.column_stack([radius * np.cos(angle), 1.5 * radius * np.sin(angle)])


@pytest.mark.parametrize("alpha", [0.0, 0.5])
def test_arc_length_table_inverts_to_1e_6_of_the_length_and_agrees_with_quad(alpha):
    from scipy.integrate import quad

    spline = sl.catmull_rom(closed_track(), alpha=alpha, closed=True)
    table = sl.ArcLengthTable(spline)
    s = np.linspace(0.0, table.length, 101)
    t = table.parameter(s)
    np.testing.assert_allclose(table.length_at(t), s, rtol=0, atol=1e-9 * table.length)
    assert np.all(np.diff(t) > 0)
    for t_value, s_value in zip(t[::20], s[::20], strict=True):  # an independent integral
        breaks = spline.breakpoints[spline.breakpoints < t_value]
        pieces = [*breaks, t_value]
        speed = lambda x: np.linalg.norm(spline.derivative(x))
        integral = sum(
            quad(speed, a, b, epsabs=1e-13, epsrel=1e-13)[0] for a, b in zip(pieces, pieces[1:])
        )
        assert abs(integral - s_value) <= 1e-6 * table.length
    assert table.length == pytest.approx(sl.arc_length(spline), rel=1e-12)


def test_arc_length_table_shows_its_intervals_and_its_rule():
    """What a page needs to integrate as the table does: intervals from 0 to 1 holding
    every breakpoint and every zero of the speed (a cusp), on which the table's rule of
    |c'| adds up to the length; read-only, and copies."""
    cusp = sl.BezierCurve([[0, 0], [1, 1], [0, 1], [1, 0]])  # speed 0 at t = 1/2
    for curve in (sl.catmull_rom(closed_track(), alpha=0.5, closed=True), cusp):
        table = sl.ArcLengthTable(curve)
        edges = table.edges
        assert edges[0] == 0.0
        assert edges[-1] == 1.0
        assert np.all(np.diff(edges) > 0)
        assert set(getattr(curve, "breakpoints", [0.0, 1.0])) <= set(edges)
        nodes, weights = table.quadrature
        assert weights.sum() == pytest.approx(2.0, rel=1e-15)
        lo, hi = edges[:-1, None], edges[1:, None]
        t = (0.5 * (lo + hi) + 0.5 * (hi - lo) * nodes).ravel()
        speed = np.linalg.norm(curve.derivative(t), axis=1).reshape(-1, nodes.size)
        assert (0.5 * (hi - lo)[:, 0] * (speed @ weights)).sum() == pytest.approx(
            table.length, rel=1e-13
        )
        with pytest.raises(ValueError, match="read-only"):
            edges[0] = 0.5
        nodes[0] = 7.0
        assert table.quadrature[0][0] != 7.0
    assert np.abs(sl.ArcLengthTable(cusp).edges - 0.5).min() <= 1e-15  # split at the cusp


def test_constant_speed_samples_are_evenly_spaced_along_the_track():
    spline = sl.catmull_rom(closed_track(), alpha=0.5, closed=True)
    table = sl.ArcLengthTable(spline)
    frames = 600
    t = table.parameter(np.linspace(0.0, table.length, frames + 1))
    steps = np.array([sl.arc_length(spline, a, b) for a, b in zip(t[:-1], t[1:], strict=True)])
    np.testing.assert_allclose(steps, table.length / frames, rtol=1e-6)
    # naive parameter speed is far from constant on this track
    naive = spline.sample_parameters(12)
    naive_steps = np.array(
        [sl.arc_length(spline, a, b) for a, b in zip(naive[:-1], naive[1:], strict=True)]
    )
    assert naive_steps.max() / naive_steps.min() > 1.5


def test_scalar_queries_and_bounds():
    table = sl.ArcLengthTable(sl.PiecewiseLinear([[0, 0], [3, 4], [3, 10]]))
    assert table.length == pytest.approx(11.0, rel=1e-13)
    assert table.parameter(5.0) == pytest.approx(0.5, abs=1e-12)
    assert isinstance(table.parameter(5.0), float)
    assert table.length_at(0.5) == pytest.approx(5.0, rel=1e-13)
    with pytest.raises(ValueError, match=r"s must lie in \[0, L\]"):
        table.parameter(11.5)
    with pytest.raises(ValueError, match="t must lie in the curve's domain"):
        table.length_at(1.5)
    with pytest.raises(TypeError, match="curve must be a splinelab curve"):
        sl.ArcLengthTable([[0, 0], [1, 1]])
    assert "length=11" in repr(table)
