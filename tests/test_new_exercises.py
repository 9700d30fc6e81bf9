"""The derivation and prediction exercises of lessons 02-05 and the understanding questions.

Each check's reference answer is compared with an independent oracle (scipy.interpolate,
scipy.integrate, numpy.polynomial, closed forms); the reference solution passes; each
plausible wrong answer, written as a student would, fails with the hint that names it.
"""

from __future__ import annotations

import html
import json
import re

import numpy as np
import pytest
from scipy import integrate, interpolate, optimize

import splinelab as sl
from splinelab import exercises as ex
from splinelab.bezier import BezierCurve
from splinelab.exercises import applications, questions
from splinelab.exercises.quiz import Choice, Number, quiz
from splinelab.hermite import CubicHermite
from splinelab_course.references import applications as _applications_extra
from splinelab_course.references import bezier as _bezier_extra
from splinelab_course.references import cardinal as _cardinal_extra
from splinelab_course.references import introduction as _introduction_extra
from splinelab_course.references import linear as _linear_extra
from splinelab_course.references import polynomial as _polynomial_extra

RNG = np.random.default_rng(1212)

# -- the checks' answers against independent oracles ----------------------------------------


@pytest.mark.parametrize(("seed", "s"), [(0, 0.5), (1, 0.0), (2, 0.3), (3, 0.9), (4, 1.0)])
def test_three_plus_one_matches_scipy_hermite_interpolation(seed, s):
    rng = np.random.default_rng(seed)
    points, velocity = rng.normal(size=(3, 2)), rng.normal(size=2)
    constraints = [(0.0, 0, points[0]), (0.5, 0, points[1]), (1.0, 0, points[2]), (s, 1, velocity)]
    X = sl.polynomial_from_constraints(constraints).coefficients  # what the check expects
    t = np.linspace(0, 1, 7)
    if s in (0.0, 0.5, 1.0):  # Krogh: a repeated node carries the value, then the derivative
        nodes = sorted([0, 0.5, 1, s])
        values = [points[0], points[1], points[2]]
        values.insert(nodes.index(s) + 1, velocity)
        assert np.allclose(
            (t[:, None] ** np.arange(4)) @ X, interpolate.KroghInterpolator(nodes, values)(t)
        )
    curve = np.polynomial.polynomial.Polynomial
    for axis in range(2):
        x = curve(X[:, axis])
        assert np.allclose(x([0, 0.5, 1]), points[:, axis])
        assert np.isclose(x.deriv()(s), velocity[axis])


def test_the_3_plus_1_system_is_singular_where_the_lesson_says():
    """c = t(t − ½)(t − 1) passes the three nodes; its c′ vanishes at s = (3 ± √3)/6."""
    for s in ((3 - np.sqrt(3)) / 6, (3 + np.sqrt(3)) / 6):
        rows = np.vstack([np.array([0, 0.5, 1])[:, None] ** np.arange(4), [0, 1, 2 * s, 3 * s**2]])
        assert abs(np.linalg.det(rows)) < 1e-12
    assert quiz("02.singular_slope").answer == pytest.approx((3 - np.sqrt(3)) / 6)


@pytest.mark.parametrize("n", [4, 5, 7, 10])
def test_least_squares_cubic_matches_numpy_polyfit(n):
    points = RNG.normal(size=(n, 2))
    oracle = np.polynomial.polynomial.polyfit(np.linspace(0, 1, n), points, 3)
    assert np.allclose(sl.fit_polynomial(points, 3).coefficients, oracle)


@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_split_polygons_draw_the_two_parts(degree):
    points, t = RNG.normal(size=(degree + 1, 2)), 0.37
    left, right = (part.control_points for part in BezierCurve(points).split(t))
    whole = interpolate.BPoly(points[:, None, :], [0, 1])
    u = np.linspace(0, 1, 9)
    assert np.allclose(interpolate.BPoly(left[:, None, :], [0, 1])(u), whole(t * u))
    assert np.allclose(interpolate.BPoly(right[:, None, :], [0, 1])(u), whole(t + (1 - t) * u))


@pytest.mark.parametrize("degree", [2, 3, 4, 6])
def test_second_derivative_points_match_scipy_bernstein(degree):
    points = RNG.normal(size=(degree + 1, 2))
    oracle = interpolate.BPoly(points[:, None, :], [0, 1]).derivative(2).c[:, 0, :]
    assert np.allclose(BezierCurve(points).hodograph().hodograph().control_points, oracle)


@pytest.mark.parametrize("n", [1, 2, 3, 6])
def test_constant_velocity_points_trace_the_line_at_constant_speed_in_scipy(n):
    start, velocity = RNG.normal(size=2), RNG.normal(size=2)
    points = _bezier_extra.constant_velocity_points(start, velocity, n)
    curve = interpolate.BPoly(points[:, None, :], [0, 1])
    t = np.linspace(0, 1, 9)
    assert np.allclose(curve(t), start + t[:, None] * velocity)
    assert np.allclose(curve.derivative()(t), velocity)
    assert ex.check_constant_velocity_points(_bezier_extra.constant_velocity_points)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 9])
def test_bernstein_of_a_square_matches_scipy_and_linear_precision_holds(n):
    """Σ (i/n) B_i^n(t) = t (linear precision) and Σ (i/n)² B_i^n(t) = t² + t(1 − t)/n."""
    t = np.linspace(0, 1, 11)
    values = np.arange(n + 1) / n
    line = interpolate.BPoly(values[:, None], [0, 1])
    square = interpolate.BPoly((values**2)[:, None], [0, 1])
    assert np.allclose(line(t), t)
    assert np.allclose(square(t), _bezier_extra.bernstein_of_square(n, t))
    assert np.all(square(t) >= t**2 - 1e-15)  # above the parabola, as the hint says


@pytest.mark.parametrize("k", [0.0, 0.5, 0.8, -0.3])
def test_segment_midpoint_matches_scipy_cubic_hermite(k):
    P = RNG.normal(size=(6, 2))
    for i in (1, 2, 3):
        tangents = [k * (P[i + 1] - P[i - 1]), k * (P[i + 2] - P[i])]
        oracle = interpolate.CubicHermiteSpline([0, 1], P[i : i + 2], tangents)(0.5)
        assert np.allclose(sl.CardinalSpline(P, k, closed=True).segment(i)(0.5), oracle)
        assert np.allclose(_cardinal_extra.segment_midpoint(P, i, k), oracle)
        if k == 0.5:  # the four-point rule the exercise asks for
            assert np.allclose(oracle, (-P[i - 1] + 9 * P[i] + 9 * P[i + 1] - P[i + 2]) / 16)


@pytest.mark.parametrize("seed", range(4))
def test_hermite_to_bezier_matches_scipy_from_derivatives(seed):
    p0, p1, m0, m1 = np.random.default_rng(seed).normal(size=(4, 2))
    oracle = interpolate.BPoly.from_derivatives([0, 1], [[p0, m0], [p1, m1]]).c[:, 0, :]
    assert np.allclose(CubicHermite(p0, p1, m0, m1).to_bezier(), oracle)
    assert np.allclose(_cardinal_extra.hermite_to_bezier(p0, p1, m0, m1), oracle)


@pytest.mark.parametrize("k", [0.25, 0.5, 1.0])
def test_reflected_ends_keep_evenly_spaced_points_at_constant_speed(k):
    """The exercise's claim: with reflected ends the end tangents are as long as the inner
    ones, so points evenly spaced on a line give constant speed only if 2k = 1, and the
    end tangent is 2k (P_1 − P_0) in every case (closed form, and a scipy Hermite)."""
    P = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, 1.0], [3.0, 1.5], [4.0, 2.0]])
    spline = sl.CardinalSpline(P, k, ends="reflect")
    tangents = spline.tangents
    assert np.allclose(tangents, 2 * k * (P[1] - P[0]))  # all equal, the ends too
    assert np.allclose(_cardinal_extra.reflected_end_tangents(P, k), tangents[[0, -1]])
    duplicate = sl.CardinalSpline(P, k, ends="duplicate").tangents
    assert np.allclose(duplicate[0], tangents[0] / 2)
    oracle = interpolate.CubicHermiteSpline([0, 1], P[:2], tangents[:2])
    u = np.linspace(0, 1, 7)
    assert np.allclose(spline.segment(0)(u), oracle(u))


def _cardinal_matrix(k):
    """What the check expects: the segment through the unit points, column l from P_l."""
    return sl.CardinalSpline(np.eye(4), k).segment(0).coefficients


@pytest.mark.parametrize("k", [0.0, 0.5, 0.8, -0.3])
def test_cardinal_matrix_matches_scipy_cubic_hermite(k):
    P = RNG.normal(size=(4, 2))
    oracle = interpolate.CubicHermiteSpline([0, 1], P[1:3], [k * (P[2] - P[0]), k * (P[3] - P[1])])
    u = np.linspace(0, 1, 7)
    assert np.allclose((u[:, None] ** np.arange(4)) @ _cardinal_matrix(k) @ P, oracle(u))
    if k == 0.5:  # the closed form of Catmull-Rom's matrix
        closed = 0.5 * np.array([[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]])
        assert np.allclose(_cardinal_matrix(k), closed)


def _jump(P, k):
    """What the check expects: c″ leaving P_2 minus c″ arriving there."""
    spline = sl.CardinalSpline(P, k)
    return spline.segment(1).derivative(0.0, 2) - spline.segment(0).derivative(1.0, 2)


@pytest.mark.parametrize("k", [0.0, 0.5, 1.0])
def test_second_derivative_jump_matches_scipy(k):
    P = RNG.normal(size=(5, 2))
    tangents = k * (P[2:] - P[:-2])  # m_1, m_2, m_3
    spline = interpolate.CubicHermiteSpline([0, 1, 2], P[1:4], tangents)
    c = spline.derivative(2).c  # each piece's c″ in its own local x, coefficients high first
    arriving = c[0, 0] * 1 + c[1, 0]  # piece 0 at x = 1
    leaving = c[1, 1]  # piece 1 at x = 0
    assert np.allclose(_jump(P, k), leaving - arriving)
    if k == 0.5:  # the closed form derived in the lesson
        assert np.allclose(_jump(P, k), P[0] - 2 * P[1] + 2 * P[3] - P[4])


def test_partial_length_matches_scipy_quad():
    for segment in applications._tame_segments(7, 4)[0]:
        for t in (0.2, 0.65, 1.0):
            exact, _ = integrate.quad(lambda x, c=segment: np.linalg.norm(c.derivative(x)), 0, t)
            # within the check's tolerance, so a more accurate answer passes too
            assert applications._length_to(segment, t) == pytest.approx(exact, rel=1e-9)


def test_parameter_at_length_matches_a_root_finder():
    for segment in applications._tame_segments(8, 4)[0]:
        speed = lambda x, c=segment: np.linalg.norm(c.derivative(x))
        for s in (0.5, 1.7, 2.6):
            exact = optimize.brentq(
                lambda t, v=speed, s=s: integrate.quad(v, 0, t)[0] - s, 0, 1, xtol=1e-14
            )
            assert applications._parameter(segment, s) == pytest.approx(exact, abs=1e-9)


def test_a_more_accurate_length_also_passes():
    """scipy's adaptive quadrature is more accurate than 10 Gauss points: it must pass."""

    def partial_length(segment, t):
        return integrate.quad(lambda x: np.linalg.norm(segment.derivative(x)), 0, t, epsabs=1e-13)[
            0
        ]

    def parameter_at_length(segment, s):
        return optimize.brentq(lambda t: partial_length(segment, t) - s, 0, 1, xtol=1e-14)

    assert ex.check_partial_length(partial_length)
    assert ex.check_parameter_at_length(parameter_at_length)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 8, 12])
def test_exact_degree_matches_scipys_legendre_roots(n):
    """scipy's own nodes and weights: exact for x^(2n-1) (and below), wrong for x^(2n)."""
    from scipy.special import roots_legendre

    x, w = roots_legendre(n)
    integral = [w @ x**k for k in range(2 * n + 1)]
    exact = [(1 + (-1) ** k) / (k + 1) for k in range(2 * n + 1)]
    assert np.allclose(integral[: 2 * n], exact[: 2 * n], rtol=0, atol=1e-12)
    assert abs(integral[2 * n] - exact[2 * n]) > 1e-10
    assert applications._exact_degree(n) == 2 * n - 1


def _scipy_catmull_rom(points, alpha):
    """Non-uniform Catmull-Rom in its knot parameter, as scipy's cubic Hermite spline."""
    knots = np.concatenate(
        [[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1) ** alpha)]
    )
    P, t = points, knots
    tangents = [
        (P[i] - P[i - 1]) / (t[i] - t[i - 1])
        - (P[i + 1] - P[i - 1]) / (t[i + 1] - t[i - 1])
        + (P[i + 1] - P[i]) / (t[i + 1] - t[i])
        for i in range(1, len(P) - 1)
    ]
    return interpolate.CubicHermiteSpline(t[1:-1], P[1:-1], tangents), t


@pytest.mark.parametrize("alpha", [0.0, 0.25, 0.5, 1.0])
def test_join_speed_ratio_matches_scipy_on_the_knot_parameter(alpha):
    """The check's speeds (the core's segments) are Δt·|C′| of the spline in its knots."""
    rng = np.random.default_rng(int(alpha * 100))
    for dimension in (2, 3):
        three = applications._join_points(rng, dimension)
        ends = [three[0] + 0.5 * (three[0] - three[2]), three[2] + 0.5 * (three[2] - three[0])]
        points = np.vstack([ends[0], three, ends[1]])
        C, t = _scipy_catmull_rom(points, alpha)
        arriving = (t[2] - t[1]) * np.linalg.norm(C.derivative()(t[2]))
        leaving = (t[3] - t[2]) * np.linalg.norm(C.derivative()(t[2]))
        assert applications._join_ratio(three, alpha) == pytest.approx(leaving / arriving)
        core = sl.catmull_rom(points, alpha=alpha)
        for i, (a, b) in enumerate([(t[1], t[2]), (t[2], t[3])]):
            u = np.linspace(0, 1, 5)
            assert np.allclose(
                core.segment(i).derivative(u), (b - a) * C.derivative()(a + u * (b - a))
            )


def test_correct_alternative_forms_pass():
    """Answers written another way than the reference's, all right, all accepted."""

    def exact_degree(n):  # tried on the powers, as the verifying cell does
        x, w = np.polynomial.legendre.leggauss(n)
        k = 0
        while np.isclose(w @ x**k, (1 + (-1) ** k) / (k + 1), rtol=1e-12, atol=1e-12):
            k += 1
        return k - 1

    def join_speed_ratio(points, alpha):  # from the cumulative knots
        knots = np.concatenate(
            [[0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1) ** alpha)]
        )
        return np.diff(knots)[1] / np.diff(knots)[0]

    def join_speed_by_the_core(points, alpha):  # measured on splinelab's own spline
        spline = sl.catmull_rom(points, alpha=alpha, ends="reflect")
        return np.linalg.norm(spline.segment(1).derivative(0.0)) / np.linalg.norm(
            spline.segment(0).derivative(1.0)
        )

    def parameter_at_length(segment, s):  # Newton with a guard, stopping on the residual
        t = s / _applications_extra.partial_length(segment, 1.0)
        while abs(_applications_extra.partial_length(segment, t) - s) > 1e-13:
            t = min(
                max(
                    t
                    - (_applications_extra.partial_length(segment, t) - s)
                    / np.linalg.norm(segment.derivative(t)),
                    0.0,
                ),
                1.0,
            )
        return t

    assert ex.check_exact_degree(exact_degree)
    assert ex.check_join_speed_ratio(join_speed_ratio)
    assert ex.check_join_speed_ratio(join_speed_by_the_core)
    assert ex.check_parameter_at_length(parameter_at_length)


# -- lessons 00 to 02: the derivation exercises against closed forms and scipy ---------------


@pytest.mark.parametrize(("radius", "m"), [(1.0, 3), (2.0, 6), (0.5, 17), (3.0, 400)])
def test_the_inscribed_length_is_the_closed_form_and_falls_short_like_one_over_m_squared(radius, m):
    angles = 2 * np.pi * np.arange(m + 1) / m
    corners = radius * np.column_stack([np.cos(angles), np.sin(angles)])
    measured = float(np.sum(np.hypot(*np.diff(corners, axis=0).T)))  # numpy, not the core
    assert measured == pytest.approx(2 * m * radius * np.sin(np.pi / m), rel=1e-12)
    shortfall = 2 * np.pi * radius - measured
    assert shortfall > 0, "a chord is shorter than its arc"
    assert shortfall == pytest.approx(np.pi**3 * radius / (3 * m**2), rel=2.5 / m**2)


def test_a_curve_sampled_twice_as_finely_falls_short_by_a_quarter():
    """The lesson's claim for a spline: the polygon's shortfall falls like 1/m²."""
    curve = sl.catmull_rom([[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1.5]], ends="duplicate")
    speed = lambda x: np.linalg.norm(curve.derivative(x))
    exact = sum(integrate.quad(speed, a, a + 0.25, epsabs=1e-13)[0] for a in (0, 0.25, 0.5, 0.75))
    shortfalls = []
    for m in (100, 200, 400):
        samples = curve(np.linspace(0, 1, m + 1))
        shortfalls.append(exact - np.sum(np.hypot(*np.diff(samples, axis=0).T)))
    assert all(s > 0 for s in shortfalls)
    ratios = np.array(shortfalls[:-1]) / np.array(shortfalls[1:])
    assert np.allclose(ratios, 4, rtol=0.1), ratios
    assert sl.arc_length(curve) == pytest.approx(exact, rel=1e-9)


@pytest.mark.parametrize("n", [2, 3, 4, 7, 10])
def test_the_moved_pieces_are_those_a_scipy_hermite_spline_moves(n):
    """Catmull-Rom with duplicated ends as scipy's CubicHermiteSpline, one point moved."""
    rng = np.random.default_rng(n)
    points = rng.normal(size=(n, 2))

    def spline(p):
        padded = np.vstack([p[:1], p, p[-1:]])
        return interpolate.CubicHermiteSpline(np.arange(n), p, (padded[2:] - padded[:-2]) / 2)

    for j in range(n):
        moved = points.copy()
        moved[j] += [0.5, -1.0]
        before, after = spline(points), spline(moved)
        found = [
            i
            for i in range(n - 1)
            if np.abs(
                after(i + np.linspace(0.05, 0.95, 5)) - before(i + np.linspace(0.05, 0.95, 5))
            ).max()
            > 1e-9
        ]
        assert found == list(_introduction_extra.moved_pieces(n, j)), (n, j)


def test_the_exact_lerp_is_exact_where_the_lesson_says_and_the_printed_forms_are_not():
    """The two-sided lerp meets a, b and a = b bit for bit, and is as close as the exactly
    rounded value (fractions) elsewhere; a + t(b - a) misses 0.9, (1 - t)a + tb misses 0.1."""
    from fractions import Fraction

    lerp = _linear_extra.lerp
    assert 0.2 + 1.0 * (0.9 - 0.2) != 0.9
    assert (1 - 0.2) * 0.1 + 0.2 * 0.1 != 0.1
    assert lerp(0.2, 0.9, 1.0) == 0.9
    assert lerp(0.1, 0.1, 0.2) == 0.1
    for _ in range(300):
        a, b = RNG.normal(size=2) * 10.0 ** RNG.integers(-3, 4, size=2)
        t = float(RNG.uniform(-0.5, 1.5))
        assert lerp(a, b, 0.0) == a
        assert lerp(a, b, 1.0) == b
        assert lerp(a, a, t) == a
        exact = (1 - Fraction(t)) * Fraction(a) + Fraction(t) * Fraction(b)
        scale = max(abs(a), abs(b)) * (1 + abs(t))
        assert abs(Fraction(lerp(a, b, t)) - exact) <= 4 * 2.0**-52 * scale
        if 0 <= t <= 1:
            assert min(a, b) <= lerp(a, b, t) <= max(a, b)


@pytest.mark.parametrize("seed", range(4))
def test_the_polygon_at_given_nodes_matches_scipy_interp1d(seed):
    rng = np.random.default_rng(seed)
    points = rng.normal(size=(6, 2))
    nodes = np.cumsum(rng.uniform(0.1, 2.0, size=6))
    oracle = interpolate.interp1d(nodes, points, axis=0)
    for t in [nodes[0], nodes[-1], *nodes[1:-1], *rng.uniform(nodes[0], nodes[-1], 10)]:
        assert np.allclose(_linear_extra.piecewise_linear(points, nodes, t), oracle(t))


def test_the_velocity_jump_is_the_scaled_second_difference_and_zero_only_at_the_midpoint():
    rng = np.random.default_rng(2301)
    for _ in range(10):
        points = rng.normal(size=(int(rng.integers(3, 8)), 2))
        n = len(points)
        x = np.linspace(0, 1, n)
        polygon = interpolate.interp1d(x, points, axis=0)  # scipy's piecewise linear
        for i in range(1, n - 1):
            h = 1e-6
            after = (polygon(x[i] + 2 * h) - polygon(x[i] + h)) / h
            before = (polygon(x[i] - h) - polygon(x[i] - 2 * h)) / h
            jump = _linear_extra.velocity_jump(points, i)
            assert np.allclose(jump, after - before, atol=1e-5)
            assert np.allclose(jump, (n - 1) * np.diff(points, 2, axis=0)[i - 1])
    P0, P2 = np.array([0.0, 0.0]), np.array([4.0, 2.0])
    for P1, zero in [((P0 + P2) / 2, True), (P0 + 0.3 * (P2 - P0), False), ([2.0, 3.0], False)]:
        jump = _linear_extra.velocity_jump(np.array([P0, P1, P2]), 1)
        assert np.allclose(jump, 0) == zero


def test_the_cubic_weights_are_lagranges_and_add_up_to_one():
    nodes = np.arange(4) / 3
    for t in np.linspace(-0.3, 1.3, 17):
        expected = [interpolate.lagrange(nodes, np.eye(4)[i])(t) for i in range(4)]
        weights = _polynomial_extra.cubic_weights(t)
        assert np.allclose(weights, expected, atol=1e-12)
        assert weights.sum() == pytest.approx(1.0)
    assert np.allclose(_polynomial_extra.cubic_weights(0.5), [-1 / 16, 9 / 16, 9 / 16, -1 / 16])


@pytest.mark.parametrize(("degree", "order"), [(3, 1), (3, 2), (4, 3), (5, 2), (2, 3), (3, 0)])
def test_the_derivative_row_of_any_order_is_numpys_polyder(degree, order):
    for t in (0.0, 0.4, 1.0, 1.7):
        expected = [
            np.polynomial.polynomial.polyval(
                t, np.polynomial.polynomial.polyder(np.eye(degree + 1)[j], order)
            )
            for j in range(degree + 1)
        ]
        assert np.allclose(_polynomial_extra.derivative_row(t, degree, order), expected)
        assert np.allclose(sl.vandermonde([t], degree, derivative=order)[0], expected)


def _least_squares_by_qr(points):  # A = QR, then R X = Qᵀ P: the same minimiser
    t = np.linspace(0, 1, len(points))
    Q, R = np.linalg.qr(t[:, None] ** np.arange(4))
    return np.linalg.solve(R, Q.T @ points)


@pytest.mark.parametrize(
    "call",
    [
        lambda A, p: np.linalg.lstsq(A, p, rcond=None)[0],
        lambda A, p: np.polynomial.polynomial.polyfit(A[:, 1], p, 3),
        lambda A, p: sl.fit_polynomial(p, 3).coefficients,
    ],
)
def test_the_least_squares_cubic_must_be_derived_not_called(call):
    def least_squares_cubic(points):
        t = np.linspace(0, 1, len(points))
        return call(t[:, None] ** np.arange(4), points)

    verdict = ex.check_least_squares_cubic(least_squares_cubic)
    assert not verdict
    assert "gives the right numbers, but calls" in verdict.message
    assert "normal equations" in verdict.message


def test_the_least_squares_residuals_add_up_to_zero_as_the_lesson_derives():
    """Aᵀ r = 0 (scipy's lstsq as the oracle): the column of ones makes Σ r_i = 0."""
    from scipy import linalg

    points = RNG.normal(size=(7, 2))
    A = np.linspace(0, 1, 7)[:, None] ** np.arange(4)
    X = _polynomial_extra.least_squares_cubic(points)
    assert np.allclose(X, linalg.lstsq(A, points)[0])
    r = points - A @ X
    assert np.allclose(A.T @ r, 0)
    assert np.allclose(r.sum(axis=0), 0)
    assert np.abs(r).max() > 1e-3  # seven random points: the cubic misses them


def _lerp_by_where(a, b, t):  # one branch for numbers and arrays, the switch at t <= 1/2
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.where(t <= 0.5, a + t * (b - a), b - (1 - t) * (b - a))


def _lerp_patched_end(a, b, t):  # exact at t = 1 by a test, a + t(b - a) elsewhere
    return b if t == 1 else a + t * (b - a)


def _polygon_by_bisection(points, nodes, t):
    low, high = 0, len(nodes) - 1  # nodes[low] <= t <= nodes[high]
    while high - low > 1:
        middle = (low + high) // 2
        low, high = (middle, high) if nodes[middle] <= t else (low, middle)
    u = (t - nodes[low]) / (nodes[high] - nodes[low])
    return points[low] + u * (points[high] - points[low])


def _polygon_by_interp(points, nodes, t):
    return np.array([np.interp(t, nodes, column) for column in np.asarray(points).T])


ALTERNATIVES = [  # right answers in another form than the references': each must pass
    (ex.check_least_squares_cubic, _least_squares_by_qr),
    (ex.check_lerp, _lerp_by_where),
    (ex.check_lerp, _lerp_patched_end),
    (ex.check_piecewise_linear, _polygon_by_bisection),
    (ex.check_piecewise_linear, _polygon_by_interp),
    (ex.check_inscribed_length, lambda r, m: m * r * np.sqrt(2 - 2 * np.cos(2 * np.pi / m))),
    (
        ex.check_inscribed_length,
        lambda r, m: m * np.hypot(r * (np.cos(2 * np.pi / m) - 1), r * np.sin(2 * np.pi / m)),
    ),
    (ex.check_moved_pieces, lambda n, j: [i for i in range(n - 1) if i - 1 <= j <= i + 2]),
    (ex.check_moved_pieces, lambda n, j: np.arange(n - 1)[max(j - 2, 0) : j + 2]),
    (ex.check_velocity_jump, lambda p, i: (len(p) - 1) * np.diff(p, 2, axis=0)[i - 1]),
    (ex.check_cubic_weights, lambda t: _lagrange_weights(t)),
    (
        ex.check_cubic_weights,
        lambda t: np.linalg.lstsq(
            np.vander(np.arange(4) / 3, increasing=True).T, t ** np.arange(4), rcond=None
        )[0],
    ),
    (ex.check_derivative_row, lambda t, n, k: _row_by_polyder(t, n, k)),
]


def _lagrange_weights(t):
    nodes = np.arange(4) / 3
    return np.array(
        [
            np.prod([(t - nodes[k]) / (nodes[i] - nodes[k]) for k in range(4) if k != i])
            for i in range(4)
        ]
    )


def _row_by_polyder(t, degree, order):
    P = np.polynomial.polynomial
    return np.array(
        [P.polyval(t, P.polyder(np.eye(degree + 1)[j], order)) for j in range(degree + 1)]
    )


@pytest.mark.parametrize(("check", "answer"), ALTERNATIVES)
def test_a_right_answer_in_another_form_passes(check, answer):
    verdict = check(answer)
    assert verdict.passed, verdict.message


# -- the reference solutions pass ------------------------------------------------------------

SOLUTIONS = [
    (ex.check_inscribed_length, _introduction_extra.inscribed_length),
    (ex.check_moved_pieces, _introduction_extra.moved_pieces),
    (ex.check_velocity_jump, _linear_extra.velocity_jump),
    (ex.check_lerp, _linear_extra.lerp),
    (ex.check_piecewise_linear, _linear_extra.piecewise_linear),
    (ex.check_cubic_weights, _polynomial_extra.cubic_weights),
    (ex.check_derivative_row, _polynomial_extra.derivative_row),
    (ex.check_three_plus_one, _polynomial_extra.three_plus_one),
    (ex.check_least_squares_cubic, _polynomial_extra.least_squares_cubic),
    (ex.check_split_bezier, _bezier_extra.split_bezier),
    (ex.check_second_derivative_points, _bezier_extra.second_derivative_points),
    (ex.check_cardinal_matrix, _cardinal_extra.cardinal_matrix),
    (ex.check_second_derivative_jump, _cardinal_extra.second_derivative_jump),
    (ex.check_partial_length, _applications_extra.partial_length),
    (ex.check_parameter_at_length, _applications_extra.parameter_at_length),
    (ex.check_exact_degree, _applications_extra.exact_degree),
    (ex.check_join_speed_ratio, _applications_extra.join_speed_ratio),
]


@pytest.mark.parametrize(("check", "solution"), SOLUTIONS, ids=lambda x: x.__name__)
def test_reference_solution_passes(check, solution):
    verdict = check(solution)
    assert verdict, verdict.message
    assert verdict.message.startswith("✔")


@pytest.mark.parametrize(("check", "solution"), SOLUTIONS, ids=lambda x: x.__name__)
def test_the_unfinished_stub_is_told_to_return(check, solution):
    def stub(*args): ...

    verdict = check(stub)
    assert not verdict
    assert "returned None" in verdict.message


# -- correct answers in another form than the reference's pass ---------------------------


def _midpoint_from_bezier(points, i, k):  # the Bézier points at u = 1/2: (1, 3, 3, 1)/8
    p = points
    q = [p[i], p[i] + k / 3 * (p[i + 1] - p[i - 1]), p[i + 1] - k / 3 * (p[i + 2] - p[i]), p[i + 1]]
    return (q[0] + 3 * q[1] + 3 * q[2] + q[3]) / 8


def _bezier_by_solving(p0, p1, m0, m1):  # the four conditions on the Bernstein form, solved
    rows = np.array([[1, 0, 0, 0], [0, 0, 0, 1], [-3, 3, 0, 0], [0, 0, -3, 3]], float)
    return np.linalg.solve(rows, np.array([p0, p1, m0, m1]))


ALTERNATIVES = [
    (
        ex.check_constant_velocity_points,
        lambda a, v, n: np.linspace(a, a + v, n + 1),
    ),
    (ex.check_bernstein_of_square, lambda n, t: (t * t * (n - 1) + t) / n),
    (ex.check_segment_midpoint, _midpoint_from_bezier),
    (ex.check_hermite_to_bezier, _bezier_by_solving),
    (
        ex.check_hermite_to_bezier,
        lambda p0, p1, m0, m1: [list(p0), list((3 * p0 + m0) / 3), list(p1 - m1 / 3), list(p1)],
    ),
    (
        ex.check_reflected_end_tangents,
        lambda p, k: 2 * k * np.array([p[1] - p[0], p[-1] - p[-2]]),
    ),
]


@pytest.mark.parametrize(
    ("check", "answer"), ALTERNATIVES, ids=lambda x: getattr(x, "__name__", "")
)
def test_a_correct_answer_in_another_form_passes(check, answer):
    verdict = check(answer)
    assert verdict, verdict.message


# -- plausible wrong answers, as a student would write them, and the hint each gets ---------


def _solve_3p1(points, velocity, slope_row, point_t=(0.0, 0.5, 1.0), order=(0, 1, 2, 3)):
    t = np.array(point_t)
    rows = np.vstack([t[:, None] ** np.arange(4), slope_row])[list(order)]
    return np.linalg.solve(rows, np.vstack([points, velocity]))


def _second(p0, p1, m0, m1, u):
    return (12 * u - 6) * p0 + (6 - 12 * u) * p1 + (6 * u - 4) * m0 + (6 * u - 2) * m1


def _tangents(p, k):
    return [k * (p[i + 1] - p[i - 1]) for i in (1, 2, 3)]


def _jump_both_at_zero(p, k):
    m1, m2, m3 = _tangents(p, k)
    return _second(p[2], p[3], m2, m3, 0) - _second(p[1], p[2], m1, m2, 0)


def _leaving_only(p, k):
    _, m2, m3 = _tangents(p, k)
    return _second(p[2], p[3], m2, m3, 0)


def _gauss_nodes_moved_weights_not(c, t):
    x, w = np.polynomial.legendre.leggauss(10)
    return np.sum(w / 2 * np.linalg.norm(c.derivative(t * (x + 1) / 2), axis=1))


def _chord_bisection(c, s):
    low, high = 0.0, 1.0
    while high - low > 1e-14:
        middle = (low + high) / 2
        low, high = (middle, high) if np.linalg.norm(c(middle) - c(0.0)) < s else (low, middle)
    return low


def _newton_fixed_steps(c, s, steps, sign=1.0):  # a sign slip, kept inside [0, 1]
    t = s / _applications_extra.partial_length(c, 1.0)
    for _ in range(steps):
        step = (_applications_extra.partial_length(c, t) - s) / np.linalg.norm(c.derivative(t))
        t = min(max(t - sign * step, 0.0), 1.0)
    return t


def _one_newton_step(c, s):
    t = s / _applications_extra.partial_length(c, 1.0)
    return t - (_applications_extra.partial_length(c, t) - s) / np.linalg.norm(c.derivative(t))


WRONG = {
    "three_plus_one": (
        ex.check_three_plus_one,
        [
            (lambda p, v, s: _solve_3p1(p, v, [1, 2 * s, 3 * s**2, 0]), "shifted by one column"),
            (lambda p, v, s: _solve_3p1(p, v, [1, s, s**2, s**3]), "point row at s"),
            (lambda p, v, s: _solve_3p1(p, v, [0, 1, 1, 0.75]), "not at ½"),
            (
                lambda p, v, s: _solve_3p1(p, v, [0, 1, 2 * s, 3 * s**2], (0, 1 / 3, 2 / 3)),
                "not at i/3",
            ),
            (
                lambda p, v, s: _solve_3p1(p, v, [0, 1, 2 * s, 3 * s**2], order=[0, 1, 3, 2]),
                "same order",
            ),
            (lambda p, v, s: _solve_3p1(p, v, [0, 1, 2 * s, 3 * s**2]).T, "shape (4, 2)"),
        ],
    ),
    "least_squares_cubic": (
        ex.check_least_squares_cubic,
        [
            (
                lambda p: np.linalg.solve(np.vander(np.arange(4) / 3, increasing=True), p[:4]),
                "interpolates the first four points",
            ),
            (lambda p: np.polyfit(np.linspace(0, 1, len(p)), p, 3), "np.polyfit's order"),
            (
                lambda p: np.polynomial.polynomial.polyfit(np.arange(len(p)) / len(p), p, 3),
                "the last point sits at t = 1",
            ),
            (
                lambda p: np.polynomial.polynomial.polyfit(np.arange(len(p)), p, 3),
                "not 0, 1, 2",
            ),
        ],
    ),
    "split_bezier": (
        ex.check_split_bezier,
        [
            (
                lambda p, t: (
                    _bezier_extra.split_bezier(p, t)[0],
                    _bezier_extra.split_bezier(p, t)[1][::-1],
                ),
                "runs backwards",
            ),
            (lambda p, t: _bezier_extra.split_bezier(p, t)[::-1], "swapped"),
            (
                lambda p, t: (
                    _bezier_extra.split_bezier(p, t)[0],
                    _bezier_extra.split_bezier(p, t)[0][::-1],
                ),
                "last points of the levels",
            ),
            (lambda p, t: _bezier_extra.split_bezier(p, 0.5), "not with ½"),
        ],
    ),
    "second_derivative_points": (
        ex.check_second_derivative_points,
        [
            (lambda p: np.diff(p, n=2, axis=0), "degree of the curve it differentiates"),
            (lambda p: (len(p) - 1) ** 2 * np.diff(p, n=2, axis=0), "one lower"),
            (lambda p: (len(p) - 1) * np.diff(p, n=2, axis=0), "only one factor"),
            (lambda p: len(p) * (len(p) - 1) * np.diff(p, n=2, axis=0), "one less than the number"),
        ],
    ),
    "cardinal_matrix": (
        ex.check_cardinal_matrix,
        [
            (lambda k: _cardinal_extra.M_H, "that is the Hermite matrix"),
            (lambda k: _cardinal_extra.cardinal_matrix(k).T, "transposed"),
            (lambda k: _cardinal_extra.cardinal_matrix(k)[::-1], "from u³ down"),
            (lambda k: _cardinal_extra.cardinal_matrix(k / 3), "k/3 belongs to the Bézier"),
            (lambda k: _cardinal_extra.cardinal_matrix(0.5), "whatever k is"),
            (
                lambda k: (
                    _cardinal_extra.M_H
                    @ np.array([[0, 1, 0, 0], [0, 0, 1, 0], [0, -k, k, 0], [0, 0, -k, k]])
                ),
                "chord of its neighbours",
            ),
        ],
    ),
    "second_derivative_jump": (
        ex.check_second_derivative_jump,
        [
            (lambda p, k: -_cardinal_extra.second_derivative_jump(p, k), "after the join minus"),
            (lambda p, k: _jump_both_at_zero(p, k), "u = 1"),
            (lambda p, k: _cardinal_extra.second_derivative_jump(p, k / 3), "k/3 belongs"),
            (lambda p, k: np.zeros(2), "jump of c′"),
            (lambda p, k: _leaving_only(p, k), "one side only"),
        ],
    ),
    "partial_length": (
        ex.check_partial_length,
        [
            (lambda c, t: t * _applications_extra.partial_length(c, 1.0), "t times the whole"),
            (lambda c, t: _applications_extra.partial_length(c, 1.0), "the whole segment"),
            (lambda c, t: _gauss_nodes_moved_weights_not(c, t), "weights must shrink"),
            (lambda c, t: np.linalg.norm(c(t) - c(0.0)), "straight distance"),
        ],
    ),
    "parameter_at_length": (
        ex.check_parameter_at_length,
        [
            (lambda c, s: s / _applications_extra.partial_length(c, 1.0), "first guess"),
            (lambda c, s: _one_newton_step(c, s), "one Newton step"),
            (lambda c, s: s, "s is a length"),
            (_chord_bisection, "straight distance"),
            (lambda c, s: _newton_fixed_steps(c, s, 20, sign=-1.0), "direction"),
        ],
    ),
    "exact_degree": (
        ex.check_exact_degree,
        [
            (lambda n: n, "count both"),
            (lambda n: n - 1, "fixed in advance"),
            (lambda n: 2 * n, "squared"),
        ],
    ),
    "join_speed_ratio": (
        ex.check_join_speed_ratio,
        [
            (lambda p, a: 1, "same share of t"),
            (
                lambda p, a: np.linalg.norm(p[2] - p[1]) / np.linalg.norm(p[1] - p[0]),
                "raised to alpha",
            ),
            (
                lambda p, a: (np.linalg.norm(p[1] - p[0]) / np.linalg.norm(p[2] - p[1])) ** a,
                "upside down",
            ),
        ],
    ),
}


CATALOGUE = [
    pytest.param(check, wrong, hint, id=f"{name}-{number}")
    for name, (check, answers) in WRONG.items()
    for number, (wrong, hint) in enumerate(answers)
]


@pytest.mark.parametrize(("check", "wrong", "hint"), CATALOGUE)
def test_a_plausible_wrong_answer_fails_with_the_hint_that_names_it(check, wrong, hint):
    verdict = check(wrong)
    assert not verdict
    first, _, given = verdict.message.partition("Hint:")
    assert first.startswith("✘")
    assert hint in given, verdict.message


# -- understanding questions --------------------------------------------------------------

LESSONS = ["00", "01", "02", "03", "04", "05", "06"]


@pytest.mark.parametrize("lesson", LESSONS)
def test_every_lesson_has_at_least_two_questions(lesson):
    assert sum(key.startswith(lesson + ".") for key in questions.QUESTIONS) >= 2


@pytest.mark.parametrize("key", list(questions.QUESTIONS))
def test_a_question_renders_without_network_and_its_answer_is_consistent(key):
    question = quiz(key)
    page = question._repr_html_()
    assert not re.search(r"(src|href)\s*=\s*['\"]?(https?:)?//", page), "loads from the network"
    assert page == quiz(key)._repr_html_(), "the output must not change between runs (nbval)"
    assert "✔" not in repr(question), "the text form does not give the answer away"
    if isinstance(question, Choice):
        assert page.count("<details") == len(question.options)
        assert page.count("✔ Right.") == 1
        assert page.count("✘ Not this one.") == len(question.options) - 1
        # the right verdict belongs to the option marked as the answer
        options = page.split("<details")[1:]
        assert "✔ Right." in options[question.answer]
    else:
        data = json.loads(_unescape(re.search(r'data-quiz="([^"]*)"', page).group(1)))
        assert data["answer"] == question.answer
        for value, hint in question.mistakes:
            assert abs(value - question.answer) > question.tolerance, hint
        assert "<script>" in page
        assert "splinelab-quiz-fallback" in page


def _unescape(text):
    return html.unescape(text)


def test_numeric_answers_are_right():
    """The numbers of the questions, recomputed."""
    # full tension: k = 0, zero tangents, the control polygon
    tension = quiz("04.tension")
    assert "control polygon" in tension.options[tension.answer]
    P = np.random.default_rng(2).normal(size=(6, 2))
    straight = sl.CardinalSpline(P, k=0.0)
    u = np.linspace(0.0, 1.0, 11)
    for i in range(straight.n_segments):
        a, b = straight.knots[i], straight.knots[i + 1]
        segment = straight.segment(i)
        points = segment(u)
        assert np.allclose(np.cross(points - a, b - a), 0.0, atol=1e-12)  # on the chord
        assert np.allclose(segment.derivative(np.array([0.0, 1.0])), 0.0)  # stopping there
    hermite = CubicHermite([0, 0], [1, 0], [1, 0], [1, 0])
    assert hermite is not None


def _right(key):
    question = quiz(key)
    assert isinstance(question, Choice), "a why-question, not a plug-in number"
    return question.options[question.answer]


def test_00_interpolating_the_bezier_curve_leans_the_catmull_rom_spline_reaches():
    assert "part of the way" in _right("00.interpolating")
    points = np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1.5]], float)
    u = np.linspace(0, 1, 2001)
    for lift in (2.0, 10.0):
        pulled = points.copy()
        pulled[2, 1] += lift
        bezier = BezierCurve(pulled)(u)
        gap = np.min(np.linalg.norm(bezier - pulled[2], axis=1))
        assert gap > 0.5 * lift  # it rises 6/16 of the way at most
        rise = bezier[:, 1].max() - BezierCurve(points)(u)[:, 1].max()
        assert rise <= 6 / 16 * lift + 1e-9
        assert np.allclose(sl.catmull_rom(pulled, ends="duplicate")(0.5), pulled[2])
    assert max(sl.bernstein(4, 2, u)) == pytest.approx(6 / 16, abs=1e-6)


def test_00_speed_jump_the_direction_agrees_and_the_speed_doubles():
    assert "twice as fast" in _right("00.speed_jump")
    end = np.array([1.0, 1.0])
    left = BezierCurve(
        [[-2, 0], end - np.array([2, 1]) / 3 - [0.5, 0.5], end - np.array([2, 1]) / 3, end]
    )
    right = BezierCurve([end, end + np.array([4, 2]) / 3, [4, 1], [5, 3]])
    assert np.allclose(left.derivative(1.0), [2, 1])
    assert np.allclose(right.derivative(0.0), [4, 2])
    joined = sl.continuity(left, right)
    assert joined.geometric >= 1
    assert joined.parametric == 0
    speeds = np.linalg.norm(right.derivative(0.0)), np.linalg.norm(left.derivative(1.0))
    assert speeds[0] / speeds[1] == pytest.approx(2.0)


def test_00_local_control_each_catmull_rom_piece_depends_on_four_points_only():
    assert "four points" in _right("00.local_control")
    seven = np.array([[0, 0], [1, 1.5], [2, 0.5], [3, 2], [4, 1], [5, 2.5], [6, 1]], float)
    moved = seven.copy()
    moved[3] += [0.0, 1.0]
    spline, spline_moved = (sl.catmull_rom(p, ends="duplicate") for p in (seven, moved))
    u = np.linspace(0.1, 0.9, 5)
    still = [i for i in range(6) if np.allclose(spline.segment(i)(u), spline_moved.segment(i)(u))]
    assert still == [0, 5]  # the pieces whose four points leave out P_3
    polynomial, polynomial_moved = (sl.interpolate_polynomial(p) for p in (seven, moved))
    t = (np.arange(6) + 0.5) / 6  # the middle of every piece
    assert np.all(np.linalg.norm(polynomial(t) - polynomial_moved(t), axis=1) > 1e-6)


def test_01_speed_a_new_point_speeds_up_every_other_segment_by_n_over_n_minus_one():
    assert "N/(N − 1)" in _right("01.speed")
    points = np.array([[0, 0], [3, 4], [3, 5], [6, 5]], float)
    split = np.insert(points, 1, (points[0] + points[1]) / 2, axis=0)  # same drawing
    before, after = sl.PiecewiseLinear(points), sl.PiecewiseLinear(split)
    n = len(points)
    for old, new in ((1, 2), (2, 3)):  # the segments that were not split
        speed = np.linalg.norm(before.derivative((old + 0.5) / (n - 1)))
        speed_after = np.linalg.norm(after.derivative((new + 0.5) / n))
        assert speed_after / speed == pytest.approx(n / (n - 1))


def test_01_continuity_the_polygon_is_c1_only_where_the_middle_point_is_the_midpoint():
    assert "midpoint" in _right("01.continuity")
    P0, P2 = np.array([0.0, 0.0]), np.array([4.0, 2.0])
    for P1, c1, g1 in [
        ((P0 + P2) / 2, True, True),
        (P0 + 0.3 * (P2 - P0), False, True),  # on the line, not half-way
        (np.array([2.0, 3.0]), False, False),  # not on the line
        (np.array([3.0, -1.0]), False, False),  # equal lengths, |P1 - P0| = |P2 - P1| = √10
    ]:
        polygon = sl.PiecewiseLinear([P0, P1, P2])
        joined = sl.continuity(polygon.segment(0), polygon.segment(1))
        assert (joined.parametric >= 1) == c1
        assert (joined.geometric >= 1) == g1


def test_02_three_points_two_cubics_differ_by_a_multiple_of_the_cubic_zero_at_the_nodes():
    assert "t(t − ½)(t − 1)" in _right("02.three_points")
    points = RNG.normal(size=(3, 2))
    base = [(0.0, 0, points[0]), (0.5, 0, points[1]), (1.0, 0, points[2])]
    one, other = (
        sl.polynomial_from_constraints([*base, (0.0, 1, v)]).coefficients
        for v in ([1.0, 0.0], [-2.0, 3.0])
    )
    q = np.polynomial.polynomial.polyfromroots([0, 0.5, 1])  # t(t - 1/2)(t - 1), lowest first
    difference = one - other
    ratio = difference[3] / q[3]
    assert np.allclose(difference, np.outer(q, ratio))


def test_02_digits_a_large_condition_number_is_not_a_bad_curve():
    assert "says nothing about whether" in _right("02.digits")

    def runge(t):
        return 1 / (1 + 25 * (2 * t - 1) ** 2)

    t = np.linspace(0, 1, 1001)
    chebyshev = sl.chebyshev_nodes(16)
    assert np.linalg.cond(sl.vandermonde(chebyshev)) > 1e10
    curve = interpolate.BarycentricInterpolator(chebyshev, runge(chebyshev))
    assert np.max(np.abs(curve(t) - runge(t))) < 0.1  # a good curve despite κ > 10¹⁰
    uniform = np.linspace(0, 1, 16)
    runaway = interpolate.BarycentricInterpolator(uniform, runge(uniform))
    assert np.max(np.abs(runaway(t) - runge(t))) > 1  # Runge: bad, for another reason


def _gauss_relative_errors(segment, nodes):
    true, _ = integrate.quad(
        lambda u: np.linalg.norm(segment.derivative(u)), 0, 1, epsabs=1e-14, limit=200
    )
    errors = []
    for n in nodes:
        x, w = np.polynomial.legendre.leggauss(n)
        estimate = np.sum(w / 2 * np.linalg.norm(segment.derivative((x + 1) / 2), axis=1))
        errors.append(abs(estimate - true) / true)
    return errors


def test_gauss_digits_double_on_a_smooth_speed_and_not_near_a_cusp():
    question = quiz("05.gauss_digits")
    assert "orders of magnitude" in question.options[question.answer]
    angle = np.array(
        [0, 0.4, 1.0, 1.3, 2.1, 2.6, 3.0, 3.5, 4.3, 4.6, 5.2, 5.8]
    )  # lesson 05's track
    radius = np.array([4, 3.6, 4.2, 3.0, 3.8, 4.4, 3.5, 4.0, 3.2, 4.5, 3.9, 4.1])
    track = sl.catmull_rom(
        np.column_stack([radius * np.cos(angle), 0.7 * radius * np.sin(angle)]), closed=True
    )
    for i in range(track.n_segments):  # speeds well away from 0: the digits about double
        five, ten = _gauss_relative_errors(track.segment(i), (5, 10))
        assert 1.4 < np.log(ten) / np.log(five) < 2.6, i  # the digits grow by half or more
        assert ten < five / 100
    cusp = BezierCurve([[0, 0], [1, 1], [0, 1], [1, 0]])  # speed 0 at t = 1/2
    five, ten = _gauss_relative_errors(cusp, (5, 10))
    assert ten > five / 10  # not even one digit gained
    assert ten > 1e-3


def test_newton_squares_the_error_and_leaves_the_interval_near_a_cusp():
    question = quiz("05.newton_converges")
    assert "quadratic" in question.options[question.answer]
    for segment in applications._tame_segments(9, 4)[0]:
        length = applications._length_to(segment, 1.0)
        s = 0.45 * length
        root = optimize.brentq(
            lambda t, c=segment, s=s: applications._length_to(c, t) - s, 0, 1, xtol=1e-15
        )
        t, errors = s / length, []
        for _ in range(3):
            errors.append(abs(t - root))
            t -= (applications._length_to(segment, t) - s) / np.linalg.norm(segment.derivative(t))
        errors.append(abs(t - root))
        assert errors[0] < 0.2
        for before, after in zip(errors[:-1], errors[1:]):  # e_(k+1) <= C e_k² with C modest
            assert after <= 2.0 * before**2 + 1e-13
    near = BezierCurve([[0, 0], [1, 1], [0.05, 1], [1, 0]])  # speed 0.0375 at t = 1/2
    s = applications._length_to(near, 0.5) + 0.1
    step = (applications._length_to(near, 0.5) - s) / np.linalg.norm(near.derivative(0.5))
    assert not 0 <= 0.5 - step <= 1


def test_a_translation_leaves_the_hodograph_alone():
    assert "nothing" in _right("03.hodograph_shift")
    P, v = RNG.normal(size=(5, 2)), RNG.normal(size=2)
    moved = interpolate.BPoly((P + v)[:, None, :], [0, 1]).derivative()
    t = np.linspace(0, 1, 7)
    assert np.allclose(moved(t), interpolate.BPoly(P[:, None, :], [0, 1]).derivative()(t))
    assert np.allclose(
        BezierCurve(P + v).hodograph().control_points, BezierCurve(P).hodograph().control_points
    )


def test_elevation_shortens_the_first_leg_and_keeps_the_speed():
    assert "it stays" in _right("03.elevated_speed")
    P = RNG.normal(size=(4, 2))
    Q = BezierCurve(P).elevate().control_points
    assert np.allclose(Q[1] - Q[0], 3 / 4 * (P[1] - P[0]))
    assert np.allclose(Q[1], P[0] / 4 + 3 * P[1] / 4)
    assert np.allclose(4 * (Q[1] - Q[0]), interpolate.BPoly(P[:, None, :], [0, 1]).derivative()(0))


def test_moving_an_inner_point_moves_the_curve_by_its_weight():
    assert "B₁³(t)·d" in _right("03.global")
    P, d = RNG.normal(size=(4, 2)), RNG.normal(size=2)
    moved = P.copy()
    moved[1] += d
    t = np.linspace(0, 1, 301)
    shift = BezierCurve(moved)(t) - BezierCurve(P)(t)
    weight = 3 * t * (1 - t) ** 2  # B_1^3, written out
    assert np.allclose(shift, weight[:, None] * d)
    best = optimize.minimize_scalar(
        lambda x: -3 * x * (1 - x) ** 2, bounds=(0, 1), method="bounded"
    )
    assert best.x == pytest.approx(1 / 3, abs=1e-6)
    assert -best.fun == pytest.approx(4 / 9)
    assert np.allclose(shift[[0, -1]], 0.0)


@pytest.mark.parametrize("j", [3, 4, 5])
def test_moving_one_point_changes_the_four_segments_the_question_names(j):
    assert "mⱼ₋₁ and mⱼ₊₁" in _right("04.segments_moved")
    P = RNG.normal(size=(10, 2))
    moved = P.copy()
    moved[j] += [0.3, -0.2]
    before, after = sl.CardinalSpline(P, 0.5), sl.CardinalSpline(moved, 0.5)
    # ends="control": segment s runs from P_{s+1} to P_{s+2}, so segment i of the question,
    # from P_i, is s = i - 1; the question's segments j - 2 … j + 1 are s = j - 3 … j
    changed = [
        s
        for s in range(before.n_segments)
        if not np.allclose(before.segment(s).coefficients, after.segment(s).coefficients)
    ]
    assert changed == [j - 3, j - 2, j - 1, j]


def test_an_unknown_question_is_a_clear_error():
    with pytest.raises(ValueError, match=r"questions of lesson 03: 03\.hodograph_shift"):
        quiz("03.nope")
    with pytest.raises(TypeError, match="key must be"):
        quiz(3)


def test_malformed_questions_are_refused():
    with pytest.raises(ValueError, match="at least two options"):
        Choice("q", ("a",), 0, ("x",))
    with pytest.raises(ValueError, match="one explanation per option"):
        Choice("q", ("a", "b"), 0, ("x",))
    with pytest.raises(ValueError, match="answer must index"):
        Choice("q", ("a", "b"), 2, ("x", "y"))
    with pytest.raises(ValueError, match="tolerance must be positive"):
        Number("q", 1.0, "e", tolerance=0)


@pytest.mark.parametrize("name", sorted(WRONG))
def test_a_second_wrong_answer_gets_the_formula_the_first_does_not(name):
    """Every exercise has two tiers: an idea first, the formula from the second miss on."""
    from splinelab.exercises._checking import reset_hints

    check, wrong_answers = WRONG[name]
    wrong, _ = wrong_answers[0]
    reset_hints()
    first, second = check(wrong), check(wrong)
    assert "Formula:" not in first.message
    assert second.message.splitlines()[-1].strip().startswith("Formula:"), second.message
