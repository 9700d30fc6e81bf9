"""Tangent, normal, curvature, arc length, parameter_at_length and continuity at joins.

Oracles: exact formulas on curves where they are known (the parabola y = x², straight
lines, polygons), numpy's cross product, and scipy.integrate.quad of the speed.
"""

import itertools
from fractions import Fraction

import numpy as np
import numpy.polynomial.polynomial as npoly
import pytest
from conftest import assert_close, coordinate, examples, point_arrays, scale_of
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from numpy.polynomial import Polynomial
from scipy.integrate import quad

import splinelab as sl
from splinelab import geometry

T = np.linspace(0.0, 1.0, 31)
PARABOLA = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])  # c(t) = (t, t²)


def _speed(curve):
    return lambda t: float(np.linalg.norm(curve.derivative(t)))


def _quad_length(curve, t0=0.0, t1=1.0):
    """∫ |c'| dt by adaptive quadrature, split at the curve's breakpoints."""
    breaks = getattr(curve, "breakpoints", np.array([0.0, 1.0]))
    edges = np.concatenate([[t0], breaks[(breaks > t0) & (breaks < t1)], [t1]])
    return sum(
        quad(_speed(curve), a, b, epsabs=0.0, epsrel=1e-13, limit=200)[0]
        for a, b in itertools.pairwise(edges)
    )


def _speed_is_smooth(curve):
    """Whether |c'| is smooth inside every segment, where 1e-10 is promised.

    |c'| has a kink where c' = 0 inside a segment (a cusp, or a collinear curve turning
    back); there adaptive Gauss–Legendre can settle early on a wrong value (~1e-6).
    """
    if isinstance(curve, sl.PiecewiseLinear):
        return True  # constant speed on every side
    segments = getattr(curve, "n_segments", 1)
    inside = (np.arange(segments)[:, None] + np.linspace(0, 1, 201)[1:-1]) / segments
    speed = np.linalg.norm(curve.derivative(inside.ravel()), axis=1)
    return bool(speed.min() > 1e-2 * speed.max())


def _reversed_polynomial(curve):
    """The monomial coefficients of c(1 - t), by numpy's polynomial composition."""
    reverse = Polynomial([1.0, -1.0])
    columns = [Polynomial(curve.coefficients[:, c])(reverse).coef for c in range(curve.dimension)]
    width = max(len(c) for c in columns)
    return np.column_stack([np.pad(c, (0, width - len(c))) for c in columns])


def _some_curves():
    rng = np.random.default_rng(42)
    yield sl.BezierCurve(rng.normal(size=(4, 2)))
    yield sl.BezierCurve(rng.normal(size=(7, 3)))
    yield sl.catmull_rom(rng.normal(size=(7, 2)), ends="reflect")
    yield sl.CardinalSpline(rng.normal(size=(5, 2)), k=0.8, closed=True)
    yield sl.CubicHermite(*rng.normal(size=(4, 2)))
    yield sl.interpolate_polynomial(rng.normal(size=(5, 2)), method="barycentric")


CURVES = list(_some_curves())
CURVE_IDS = ["bezier3", "bezier6-3d", "catmull-rom", "closed-cardinal", "hermite", "barycentric"]


# --- unit tangent and normal ----------------------------------------------------------------


@given(point_arrays(2, 7))
def test_unit_tangent_has_norm_one_and_points_along_the_derivative(points):
    curve = sl.BezierCurve(points)
    velocity = curve.derivative(T)
    speed = np.linalg.norm(velocity, axis=1)
    assume(np.all(speed > 1e-6 * scale_of(points)))
    tangent = sl.unit_tangent(curve, T)
    assert tangent.shape == velocity.shape
    assert_close(np.linalg.norm(tangent, axis=1), np.ones(T.size), 1e-14)
    # parallel, same direction: T · c' = |c'|
    assert_close(np.einsum("ij,ij->i", tangent, velocity), speed, 1e-12, scale_of(speed))
    assert_close(tangent * speed[:, None], velocity, 1e-12, scale_of(velocity))
    assert sl.unit_tangent(curve, 0.5).shape == (points.shape[1],)


@pytest.mark.parametrize("curve", [c for c in CURVES if c.dimension == 2], ids=str)
def test_unit_normal_is_the_tangent_turned_left(curve):
    tangent = sl.unit_tangent(curve, T)
    normal = sl.unit_normal(curve, T)
    assert normal.shape == (T.size, 2)
    assert_close(np.linalg.norm(normal, axis=1), np.ones(T.size), 1e-14)
    assert_close(np.einsum("ij,ij->i", normal, tangent), np.zeros(T.size), 1e-15)
    determinant = tangent[:, 0] * normal[:, 1] - tangent[:, 1] * normal[:, 0]
    assert_close(determinant, np.ones(T.size), 1e-15)  # +90°: N is on the left
    assert sl.unit_normal(curve, 0.5).shape == (2,)
    assert_close(sl.unit_normal(curve, 0.5), normal[15], 1e-15)


def test_unit_normal_points_towards_the_centre_where_curvature_is_positive():
    curve = sl.PolynomialCurve(PARABOLA)  # turns left, centre of curvature above
    assert_close(sl.unit_normal(curve, 0.0), [0.0, 1.0], 1e-15)
    assert sl.curvature(curve, 0.0) > 0


@pytest.mark.parametrize("dimension", [1, 3])
def test_unit_normal_is_only_for_plane_curves(dimension):
    curve = sl.BezierCurve(np.eye(3)[:, :dimension])
    with pytest.raises(ValueError, match=f"unit_normal needs a 2-D curve.*{dimension} coordinate"):
        sl.unit_normal(curve, 0.5)


def test_unit_tangent_of_a_zero_derivative_says_so():
    # a cubic Bézier with doubled end control points stops at both ends
    curve = sl.BezierCurve([[0.0, 0.0], [0.0, 0.0], [1.0, 1.0], [1.0, 1.0]])
    with pytest.raises(ValueError, match=r"unit_tangent is undefined at t=.*0\.0.*zero vector"):
        sl.unit_tangent(curve, 0.0)
    with pytest.raises(ValueError, match=r"unit_tangent is undefined at t=.*1\.0.*zero vector"):
        sl.unit_tangent(curve, [0.5, 1.0])
    with pytest.raises(ValueError, match=r"unit_normal is undefined|unit_tangent is undefined"):
        sl.unit_normal(curve, 1.0)
    with pytest.raises(ValueError, match=r"curvature is undefined at t=.*zero vector"):
        sl.curvature(curve, 0.0)
    assert np.isfinite(sl.unit_tangent(curve, 0.5)).all()


# --- curvature ------------------------------------------------------------------------------


def test_curvature_of_the_parabola_y_equals_x_squared():
    curve = sl.PolynomialCurve(PARABOLA)
    assert_close(sl.curvature(curve, T), 2.0 / (1.0 + 4.0 * T**2) ** 1.5, 1e-14)
    assert isinstance(sl.curvature(curve, 0.5), float)
    assert sl.curvature(curve, 0.5) == pytest.approx(2.0 / 2.0**1.5, rel=1e-15)


def test_curvature_changes_sign_when_the_curve_is_reversed():
    for curve in [sl.PolynomialCurve(PARABOLA), *[c for c in CURVES if c.dimension == 2][:1]]:
        if isinstance(curve, sl.BezierCurve):
            reversed_curve = sl.BezierCurve(curve.control_points[::-1])
        else:
            reversed_curve = sl.PolynomialCurve(_reversed_polynomial(curve))
        forward = sl.curvature(curve, T)
        assert_close(sl.curvature(reversed_curve, 1.0 - T), -forward, 1e-11, scale_of(forward))


@given(point_arrays(3, 6, dimension=2), st.floats(0.1, 10.0))
def test_scaling_a_curve_by_lambda_divides_its_curvature_by_lambda(points, factor):
    curve = sl.BezierCurve(points)
    assume(np.all(np.linalg.norm(curve.derivative(T), axis=1) > 1e-3 * scale_of(points)))
    kappa = sl.curvature(curve, T)
    scaled = sl.curvature(sl.BezierCurve(factor * points), T)
    assert_close(scaled * factor, kappa, 1e-9, scale_of(kappa))


@pytest.mark.parametrize("curve", [c for c in CURVES if c.dimension == 3], ids=str)
def test_curvature_in_3d_is_the_norm_of_the_cross_product_over_speed_cubed(curve):
    velocity, acceleration = curve.derivative(T), curve.derivative(T, 2)
    expected = (
        np.linalg.norm(np.cross(velocity, acceleration), axis=1)
        / np.linalg.norm(velocity, axis=1) ** 3
    )
    assert_close(sl.curvature(curve, T), expected, 1e-11, scale_of(expected))


def test_a_plane_curve_embedded_in_3d_has_the_unsigned_curvature_and_lines_have_none():
    plane = CURVES[0]
    embedded = sl.BezierCurve(np.column_stack([plane.control_points, np.zeros(4)]))
    assert_close(sl.curvature(embedded, T), np.abs(sl.curvature(plane, T)), 1e-11, 10.0)
    line = sl.BezierCurve([[0.0, 1.0, 2.0], [1.0, 3.0, 2.5], [4.0, 9.0, 4.0]])  # collinear
    assert_close(sl.curvature(line, T), np.zeros(T.size), 1e-14)
    assert_close(sl.curvature(sl.BezierCurve([[0.0], [1.0], [5.0]]), T), np.zeros(T.size), 0.0)


@given(point_arrays(2, 2, dimension=3), st.integers(2, 8), st.floats(0.05, 0.95))
def test_curvature_of_a_straight_curve_in_3d_is_zero_to_rounding(ends, degree, t):
    # collinear but unevenly spaced control points: a line traced at a varying speed
    a, b = ends
    assume(np.linalg.norm(b - a) > 1e-3)
    weights = np.sort(np.random.default_rng(degree).uniform(0, 1, degree + 1))
    weights[[0, -1]] = 0.0, 1.0
    curve = sl.BezierCurve([sl.lerp(a, b, w) for w in weights])
    assume(np.linalg.norm(curve.derivative(t)) > 1e-2 * np.linalg.norm(b - a))
    acceleration = np.linalg.norm(curve.derivative(t, 2))
    speed = np.linalg.norm(curve.derivative(t))
    assert sl.curvature(curve, t) <= 1e-12 * (1 + acceleration / speed**2)


# --- arc length -----------------------------------------------------------------------------


@given(
    arrays(np.float64, 2, elements=coordinate),
    arrays(np.float64, 2, elements=st.floats(-1, 1)),
    arrays(np.float64, st.integers(2, 9), elements=st.floats(0, 10)),
)
def test_arc_length_of_a_polyline_along_a_line_is_its_length(origin, direction, offsets):
    assume(np.linalg.norm(direction) > 1e-3)
    unit = direction / np.linalg.norm(direction)
    offsets = np.sort(offsets)
    points = origin + offsets[:, None] * unit
    expected = offsets[-1] - offsets[0]
    assert sl.arc_length(sl.PiecewiseLinear(points)) == pytest.approx(
        expected, rel=1e-12, abs=1e-12 * scale_of(points)
    )


@given(point_arrays(2, 2), st.integers(1, 12))
def test_arc_length_of_a_bezier_with_evenly_spaced_collinear_control_points(ends, degree):
    a, b = ends
    points = np.array([sl.lerp(a, b, i / degree) for i in range(degree + 1)])
    expected = float(np.linalg.norm(b - a))
    length = sl.arc_length(sl.BezierCurve(points))
    assert length == pytest.approx(expected, rel=1e-12, abs=1e-13 * scale_of(points))


@given(point_arrays(2, 10))
def test_arc_length_of_a_polyline_is_the_sum_of_its_sides(points):
    expected = float(np.sum(np.linalg.norm(np.diff(points, axis=0), axis=1)))
    length = sl.arc_length(sl.PiecewiseLinear(points))
    assert length == pytest.approx(expected, rel=1e-12, abs=1e-13 * scale_of(points))


@pytest.mark.parametrize("curve", CURVES, ids=CURVE_IDS)
def test_arc_length_matches_quad_of_the_speed(curve):
    expected = _quad_length(curve)
    assert sl.arc_length(curve) == pytest.approx(expected, rel=1e-10)
    for t0, t1 in [(0.0, 0.37), (0.21, 0.83), (0.5, 1.0)]:
        assert sl.arc_length(curve, t0, t1) == pytest.approx(_quad_length(curve, t0, t1), rel=1e-10)


@given(point_arrays(2, 8, dimension=2), st.floats(0.0, 1.0), st.floats(0.0, 1.0))
def test_arc_length_adds_up_over_adjacent_intervals(points, a, b):
    a, b = sorted((a, b))
    curve = sl.catmull_rom(points, ends="duplicate")
    assume(_speed_is_smooth(curve))
    whole = sl.arc_length(curve)
    parts = sl.arc_length(curve, 0.0, a) + sl.arc_length(curve, a, b) + sl.arc_length(curve, b, 1)
    assert parts == pytest.approx(whole, rel=1e-10, abs=1e-12 * scale_of(points))
    assert sl.arc_length(curve, a, a) == 0.0


def test_arc_length_of_a_polyline_with_very_many_sides():
    # more segments than the adaptive scheme may halve: each side is still one exact interval
    rng = np.random.default_rng(99)
    points = np.cumsum(rng.normal(size=(120_001, 2)), axis=0)
    expected = float(np.sum(np.linalg.norm(np.diff(points, axis=0), axis=1)))
    assert sl.arc_length(sl.PiecewiseLinear(points)) == pytest.approx(expected, rel=1e-12)


def test_arc_length_of_an_extrapolated_curve_beyond_its_ends():
    rng = np.random.default_rng(5)
    curve = sl.catmull_rom(rng.normal(size=(6, 2)), extrapolate=True)
    expected = _quad_length(curve, -0.5, 1.25)
    assert sl.arc_length(curve, -0.5, 1.25) == pytest.approx(expected, rel=1e-10)


def test_arc_length_of_a_curve_with_a_cusp():
    # the semicubical parabola (t², t³) around t = 0, as a polynomial on [0, 1] from t = -1/2
    x = np.append(npoly.polyfromroots([0.5, 0.5]), 0.0)  # (t - 1/2)², padded to a cubic
    curve = sl.PolynomialCurve(np.column_stack([x, npoly.polyfromroots([0.5] * 3)]))
    assert_close(curve(0.5), [0.0, 0.0], 1e-15)
    assert_close(curve.derivative(0.5), [0.0, 0.0], 1e-15)  # it stops at the cusp
    assert sl.arc_length(curve) == pytest.approx(_quad_length(curve), rel=1e-10)


def test_arc_length_of_a_point_is_zero():
    for curve in (sl.BezierCurve(np.ones((4, 2))), sl.CardinalSpline(np.ones((5, 3)))):
        assert sl.arc_length(curve) == 0.0
        assert sl.parameter_at_length(curve, 0.0) == pytest.approx(0.5, abs=0.5)
        assert np.isfinite(sl.parameter_at_length(curve, [0.0, 0.0])).all()


# --- parameter_at_length --------------------------------------------------------------------


curves_at_every_scale = st.tuples(
    point_arrays(2, 7, dimension=2),
    st.integers(-6, 6),
    st.sampled_from(["bezier", "catmull-rom", "linear"]),
)


def _build(points, exponent, family):
    points = points * 10.0**exponent
    if family == "bezier":
        return sl.BezierCurve(points)
    if family == "catmull-rom":
        return sl.catmull_rom(points, ends="reflect")
    return sl.PiecewiseLinear(points)


@given(curves_at_every_scale, arrays(np.float64, st.integers(1, 6), elements=st.floats(0, 1)))
def test_parameter_at_length_inverts_arc_length(curve_spec, fractions):
    curve = _build(*curve_spec)
    assume(_speed_is_smooth(curve))
    total = sl.arc_length(curve)
    assume(total > 0.0)
    s = fractions * total
    t = sl.parameter_at_length(curve, s)
    assert t.shape == s.shape
    assert np.all((t >= 0.0) & (t <= 1.0))
    back = np.array([sl.arc_length(curve, 0.0, value) for value in t])
    assert_close(back, s, 1e-9, total)


@given(curves_at_every_scale)
def test_parameter_at_length_of_the_ends_and_its_monotonicity(curve_spec):
    curve = _build(*curve_spec)
    assume(_speed_is_smooth(curve))
    total = sl.arc_length(curve)
    assume(total > 0.0)
    assert sl.arc_length(curve, 0.0, sl.parameter_at_length(curve, 0.0)) <= 1e-9 * total
    assert sl.arc_length(curve, sl.parameter_at_length(curve, total), 1.0) <= 1e-9 * total
    t = sl.parameter_at_length(curve, np.linspace(0.0, total, 25))
    assert np.all(np.diff(t) >= -1e-12)
    assert isinstance(sl.parameter_at_length(curve, total / 2), float)


def test_parameter_at_length_on_a_constant_speed_line_is_proportional():
    curve = sl.BezierCurve([[1.0, 1.0], [2.0, 3.0], [3.0, 5.0]])  # c(t) = (1 + 2t, 1 + 4t)
    total = np.sqrt(20.0)
    assert sl.arc_length(curve) == pytest.approx(total, rel=1e-15)
    s = np.linspace(0.0, total, 11)
    assert_close(sl.parameter_at_length(curve, s), s / total, 1e-13)


def test_parameter_at_length_outside_zero_to_length_raises():
    curve = sl.BezierCurve([[0.0, 0.0], [3.0, 4.0]])  # length 5
    for bad, shown in [(-0.1, r"-0\.1"), (5.1, r"5\.1"), ([1.0, 7.0], r"7\.0")]:
        message = rf"s must lie in \[0, L\] with L = arc_length\(curve\) = .*(5|4\.99).*{shown}"
        with pytest.raises(ValueError, match=message):
            sl.parameter_at_length(curve, bad)
    tiny = sl.BezierCurve([[0.0, 0.0], [3e-9, 4e-9]])  # the bound is relative to L
    with pytest.raises(ValueError, match=r"s must lie in \[0, L\]"):
        sl.parameter_at_length(tiny, 5.1e-9)
    assert sl.parameter_at_length(tiny, 2.5e-9) == pytest.approx(0.5, rel=1e-9)


# --- continuity -----------------------------------------------------------------------------


def _cubic():
    return sl.BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]])


def test_one_cubic_split_in_the_middle_is_c2_at_the_join():
    left, right = _cubic().split(0.5)
    assert sl.continuity(left, right) == sl.Continuity(2, 2)
    assert str(sl.continuity(left, right)) == "C^2, G^2"


def test_one_cubic_split_elsewhere_is_only_c0_but_g2():
    # left(u) = c(0.3 u) and right(u) = c(0.3 + 0.7 u) run at different speeds
    left, right = _cubic().split(0.3)
    assert sl.continuity(left, right) == sl.Continuity(0, 2)


def test_a_reparametrized_continuation_is_c1_and_g2_but_not_c2():
    cubic = sl.PolynomialCurve(_cubic().coefficients)
    # right(u) = c(1 + u + u²/2): the same path, same velocity at the join, other acceleration
    shift = Polynomial([1.0, 1.0, 0.5])
    columns = [Polynomial(cubic.coefficients[:, c])(shift).coef for c in range(2)]
    right = sl.PolynomialCurve(np.column_stack(columns))
    assert sl.continuity(cubic, right) == sl.Continuity(1, 2)


def test_catmull_rom_joins_are_c1_and_g1_but_not_second_order():
    spline = sl.catmull_rom(np.random.default_rng(1).normal(size=(6, 2)))
    for i in range(spline.n_segments - 1):
        assert sl.continuity(spline.segment(i), spline.segment(i + 1)) == sl.Continuity(1, 1)


def test_scaling_one_tangent_keeps_g1_but_breaks_c1():
    p0, p1, p2 = np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 0.0]])
    m = np.array([1.0, 0.5])
    left = sl.CubicHermite(p0, p1, np.array([1.0, 2.0]), m)
    right = sl.CubicHermite(p1, p2, 2.5 * m, np.array([1.0, -1.0]))
    assert sl.continuity(left, right) == sl.Continuity(0, 1)
    assert str(sl.continuity(left, right)) == "C^0, G^1"


def test_a_corner_is_c0_only_and_a_gap_is_not_continuous():
    left = sl.BezierCurve([[0.0, 0.0], [1.0, 0.0]])
    corner = sl.BezierCurve([[1.0, 0.0], [1.0, 1.0]])
    assert sl.continuity(left, corner) == sl.Continuity(0, 0)
    gap = sl.BezierCurve([[1.0, 1e-3], [2.0, 0.0]])
    result = sl.continuity(left, gap)
    assert result == sl.Continuity(-1, -1)
    assert str(result) == "not continuous (the ends do not meet)"
    # within a looser tolerance the nearly straight continuation counts as smooth
    assert sl.continuity(left, gap, tol=1e-2) == sl.Continuity(2, 2)


def test_a_join_where_the_curve_stops_is_not_g1():
    left = sl.BezierCurve([[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]])  # stops at its end
    right = sl.BezierCurve([[1.0, 0.0], [1.0, 0.0], [1.0, 1.0]])  # and starts from rest
    result = sl.continuity(left, right)
    assert result.parametric == 1
    assert result.geometric == 0


def test_continuity_needs_curves_of_one_dimension():
    with pytest.raises(
        ValueError, match="left and right must have the same dimension, got 2 and 3"
    ):
        sl.continuity(_cubic(), sl.BezierCurve(np.eye(3)))


# ------------------------------------------------------------------ plane polygons
def test_self_crossings_of_a_figure_eight_and_of_a_simple_polygon():
    # a bow tie: the edges (0,0)-(2,2) and (2,0)-(0,2) cross at (1, 1)
    bow = np.array([[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0], [0.0, 0.0]])
    np.testing.assert_allclose(geometry.self_crossings(bow), [[1.0, 1.0]])
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    assert geometry.self_crossings(square).shape == (0, 2)


@settings(max_examples=examples(60))
@given(st.integers(3, 12), st.integers(0, 2**32 - 1))
def test_self_crossings_lie_on_two_non_adjacent_edges(n, seed):
    polyline = np.random.default_rng(seed).uniform(-1, 1, (n, 2))
    for point in geometry.self_crossings(polyline):
        starts, ends = polyline[:-1], polyline[1:]
        edge = ends - starts
        along = np.einsum("ij,ij->i", point - starts, edge) / np.einsum("ij,ij->i", edge, edge)
        foot = starts + np.clip(along, 0, 1)[:, None] * edge
        on = np.flatnonzero(np.linalg.norm(foot - point, axis=1) < 1e-9)
        assert len(on) >= 2
        assert on.max() - on.min() >= 2  # not merely the shared vertex of neighbours


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: geometry.convex_hull([[0, 0, 0]]), r"points must be points in the plane"),
        (lambda: geometry.convex_hull([[0, np.nan]]), r"points"),
        (lambda: geometry.line_crossings([[0, 0], [1, 1]], (0, 0), (1, 2, 3)), r"\ba\b|\bb\b"),
        (lambda: geometry.distance_outside([[0, 0]], [[0, 0, 1]]), r"hull must be points"),
        (lambda: geometry.self_crossings([0, 1, 2]), r"polyline must have shape \(n, d\)"),
    ],
)
def test_plane_polygon_helpers_name_the_bad_argument(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def _brute_force_crossings(polyline, closed=False):
    """Every pair of non-adjacent edges, in exact rational arithmetic (the oracle)."""
    p = [tuple(Fraction(float(c)) for c in row) for row in polyline]
    m = len(p) - 1
    found = []
    for i in range(m):
        for j in range(i + 2, m):
            if closed and i == 0 and j == m - 1:
                continue
            (ax, ay), (bx, by) = p[i], p[i + 1]
            (cx, cy), (dx, dy) = p[j], p[j + 1]
            d, e = (bx - ax, by - ay), (dx - cx, dy - cy)
            den = d[0] * e[1] - d[1] * e[0]
            if den == 0:
                continue
            off = (cx - ax, cy - ay)
            s = (off[0] * e[1] - off[1] * e[0]) / den
            r = (off[0] * d[1] - off[1] * d[0]) / den
            if 0 <= s < 1 and 0 <= r < 1:
                found.append((float(ax + s * d[0]), float(ay + s * d[1])))
    return np.array(found).reshape(-1, 2)


@settings(max_examples=examples(80), deadline=None)
@given(st.integers(2, 14), st.booleans(), st.integers(0, 2**32 - 1))
def test_self_crossings_agree_with_a_brute_force_oracle(n, closed, seed):
    polyline = np.random.default_rng(seed).uniform(-1, 1, (n, 2))
    if closed:
        polyline = np.vstack([polyline, polyline[:1]])
    found = geometry.self_crossings(polyline, closed=closed)
    expected = _brute_force_crossings(polyline, closed)
    assert found.shape == expected.shape
    order = np.lexsort(found.T), np.lexsort(expected.T)
    np.testing.assert_allclose(found[order[0]], expected[order[1]], atol=1e-12)


def test_self_crossings_reach_crossing_and_simple_polylines():
    # the random polylines of the oracle test reach both kinds of state
    counts = [
        len(geometry.self_crossings(np.random.default_rng(seed).uniform(-1, 1, (n, 2))))
        for n in range(2, 15)
        for seed in range(3)
    ]
    assert 0 in counts
    assert max(counts) >= 2


def test_a_crossing_at_a_vertex_counts_once_and_a_closed_join_not_at_all():
    through = np.array([[0, 0], [1, 1], [2, 2], [2, 0], [1, 1], [0, 2]], float)
    np.testing.assert_allclose(geometry.self_crossings(through), [[1.0, 1.0]])
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], float)
    assert geometry.self_crossings(square, closed=True).shape == (0, 2)
    # open, the last edge ends on the first edge's start: an end touches, it does not cross
    assert geometry.self_crossings(square).shape == (0, 2)
    overlapping = np.array([[0, 0], [4, 0], [4, 1], [3, 1], [1, 0], [2, 0]], float)  # on edge 0
    assert geometry.self_crossings(overlapping).shape == (0, 2)


def _cubic_segment(coefficients):
    return sl.PiecewisePolynomial(np.asarray(coefficients, dtype=float)[:, None, :])


def test_segment_defects_find_the_node_of_a_nodal_cubic():
    # c(t) = (t² - 1, t³ - t) crosses itself at the origin (t = ±1); t = 3u - 1.5
    t = np.polynomial.Polynomial([-1.5, 3.0])
    x, y = t**2 - 1, t**3 - t
    coefficients = np.column_stack([np.pad(x.coef, (0, 1)), y.coef])
    found = geometry.segment_defects(_cubic_segment(coefficients))
    assert found.loops.shape == (1, 2)
    assert found.cusps.shape == (0, 2)
    # the chords' crossing nears the node as the samples' spacing squared
    error = np.linalg.norm(found.loops[0])
    finer = geometry.segment_defects(_cubic_segment(coefficients), samples=640)
    assert error < 1e-3
    assert np.linalg.norm(finer.loops[0]) < error / 8
    # the speed: |c'(t)| · dt/du, in closed form
    u = found.speed_t
    tt = 3 * u - 1.5
    np.testing.assert_allclose(found.speed, 3 * np.hypot(2 * tt, 3 * tt**2 - 1), rtol=1e-12)


def test_segment_defects_find_the_cusp_of_a_semicubical_parabola():
    # c(t) = (t², t³), t = 2u - 1: stops at the origin (u = 1/2)
    t = np.polynomial.Polynomial([-1.0, 2.0])
    coefficients = np.column_stack([np.pad((t**2).coef, (0, 1)), (t**3).coef])
    found = geometry.segment_defects(_cubic_segment(coefficients), samples=40)
    np.testing.assert_allclose(found.cusps, [[0.0, 0.0]], atol=1e-12)
    assert found.loops.shape == (0, 2)
    assert found.min_speed == pytest.approx(0.0, abs=1e-12)


def test_segment_defects_of_a_gentle_spline_find_nothing():
    found = geometry.segment_defects(sl.catmull_rom([[0, 0], [1, 1], [2, 0], [3, 1]]))
    assert found.loops.shape == found.cusps.shape == (0, 2)
    assert found.min_speed > 0.1


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: geometry.segment_defects(sl.lerp), TypeError, "curve must be a piecewise"),
        (lambda: geometry.segment_defects(_CR, samples=2), ValueError, "samples must be at"),
        (lambda: geometry.segment_defects(_CR, cusp_fraction=1.5), ValueError, "cusp_fraction"),
        (lambda: geometry.self_crossings([[0, 0], [1, 1]], closed=1), TypeError, "closed"),
    ],
)
def test_segment_defects_name_the_bad_argument(call, error, message):
    with pytest.raises(error, match=message):
        call()


_CR = sl.catmull_rom([[0, 0], [1, 1], [2, 0], [3, 1]])


@pytest.mark.parametrize("radius", [3e-16, 1e-14, 1e-13])
def test_arc_length_of_an_arc_below_the_rounding_of_its_centre_warns_at_once(radius, monkeypatch):
    # it halved intervals for 4-16 s (millions of them) before warning
    from splinelab import geometry

    calls = []
    gauss = geometry._gauss
    monkeypatch.setattr(geometry, "_gauss", lambda *a: calls.append(a[1].size) or gauss(*a))
    arc = sl.circular_arc(1.0, radius, center=(1.0, 1.0))
    with pytest.warns(sl.geometry.ArcLengthWarning, match=r"(ulps|rounding) of its coordinates"):
        length = sl.arc_length(arc)
    assert sum(calls) < 1000, "halved far past what rounding allows"
    # within the uncertainty the warning gives: a few ulps of the coordinates
    assert abs(length - radius) <= 16 * 2.2e-16


def test_an_arc_whose_points_round_to_one_says_its_length_is_only_rounding():
    arc = sl.circular_arc(1.0, 1e-12, center=(1e6, 1e6))  # 1e-12 is below an ulp of 1e6
    assert np.ptp(arc.control_points, axis=0).max() == 0.0  # the control points coincide
    with pytest.warns(sl.ArcLengthWarning, match=r"no longer than the rounding .* is that"):
        length = sl.arc_length(arc)
    assert length <= 4 * np.finfo(float).eps * 1e6  # the rounding the warning names
