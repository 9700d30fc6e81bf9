"""The exercises and questions of lesson 06 (C² curves) against independent oracles.

Each check's expected answers are recomputed with scipy (linalg.solve_banded,
interpolate.CubicSpline with uniform and chord-length knots, BSpline, BPoly) or a closed
form; the reference solutions pass; the questions' numbers are
recomputed. (The plausible wrong answers and their hints are in test_exercise_mistakes.py.)
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import interpolate, linalg

import splinelab as sl
from splinelab import exercises as ex
from splinelab.exercises import _checking, c2
from splinelab.exercises._checking import reset_hints
from splinelab.exercises.quiz import quiz
from splinelab.widgets.lessons_c2 import arc_points as c2_arc_points
from splinelab_course.references import c2 as solutions

RNG = np.random.default_rng(606)
CHECKS = {
    ex.check_thomas: solutions.thomas,
    ex.check_not_a_knot_tangents: solutions.not_a_knot_tangents,
    ex.check_chord_natural_tangents: solutions.chord_natural_tangents,
    ex.check_interpolating_control_points: solutions.interpolating_control_points,
    ex.check_cubic_arc: solutions.cubic_arc,
}


@pytest.fixture(autouse=True)
def _fresh_hints():
    reset_hints()
    yield
    reset_hints()


def _case_args(check):
    """The arguments of every case a check makes: the reference, recorded as it runs (in
    this process: in the child process a check forks, the record would be lost)."""
    seen = []
    reference = CHECKS[check]

    def recording(*args):
        seen.append(args)
        return reference(*args)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(_checking, "FORK", False)
        assert check(recording), "the reference passes while recorded"
    return seen


@pytest.mark.parametrize("check", CHECKS, ids=lambda c: c.__name__)
def test_reference_solution_passes(check):
    verdict = check(CHECKS[check])
    assert verdict.passed, verdict.message


@pytest.mark.parametrize("check", CHECKS, ids=lambda c: c.__name__)
def test_the_unfinished_stub_is_told_to_return(check):
    verdict = check(lambda *args: None)
    assert not verdict.passed
    assert "returned None" in verdict.message


def _dense(lower, diagonal, upper):
    return np.diag(diagonal) + np.diag(lower[1:], -1) + np.diag(upper[:-1], 1)


def test_every_case_of_thomas_matches_scipy_banded_solve():
    cases = _case_args(ex.check_thomas)
    assert any(np.ndim(rhs) == 1 for *_, rhs in cases), "one right-hand side"
    assert max(len(diagonal) for _, diagonal, _, _ in cases) >= 400, "a large system"
    for lower, diagonal, upper, rhs in cases:
        banded = np.vstack([np.r_[0.0, upper[:-1]], diagonal, np.r_[lower[1:], 0.0]])
        oracle = linalg.solve_banded((1, 1), banded, rhs)
        assert np.allclose(_dense(lower, diagonal, upper) @ oracle, rhs)
        assert np.allclose(sl.solve_tridiagonal(lower, diagonal, upper, rhs), oracle)
        assert np.allclose(solutions.thomas(lower, diagonal, upper, rhs), oracle)


@pytest.mark.parametrize("n", [4, 5, 7, 10])
def test_not_a_knot_tangents_match_scipy(n):
    points = RNG.normal(size=(n, 2))
    # knots at 0, 1, …, n-1: scipy's derivative in x is the tangent per unit of u
    oracle = interpolate.CubicSpline(np.arange(n), points, bc_type="not-a-knot")
    expected = oracle.derivative()(np.arange(n))
    assert np.allclose(c2._not_a_knot(points), expected)
    assert np.allclose(solutions.not_a_knot_tangents(points), expected)
    # the raw c''' rows, before m_2 is eliminated, give the same tangents
    assert np.allclose(c2._not_a_knot_rows(points), expected)


def test_every_case_of_not_a_knot_tangents_matches_scipy():
    for (points,) in _case_args(ex.check_not_a_knot_tangents):
        n = len(points)
        oracle = interpolate.CubicSpline(np.arange(n), points, bc_type="not-a-knot")
        assert np.allclose(c2._not_a_knot(points), oracle.derivative()(np.arange(n)))


def test_the_not_a_knot_spline_gives_a_cubic_back_at_equal_steps():
    polynomial = np.polynomial.polynomial
    coefficients = RNG.normal(size=(4, 2))
    t = np.linspace(0, 1, 7)
    points = polynomial.polyval(t, coefficients).T
    velocity = polynomial.polyval(t, polynomial.polyder(coefficients)).T
    assert np.allclose(solutions.not_a_knot_tangents(points), velocity / 6)  # per unit of u


def _chord_knots(points):
    return np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))]


@pytest.mark.parametrize("n", [2, 3, 5, 9])
def test_chord_natural_tangents_match_scipy_with_chord_length_knots(n):
    points = np.cumsum(RNG.normal(size=(n, 2)), axis=0)
    t = _chord_knots(points)
    oracle = interpolate.CubicSpline(t, points, bc_type="natural")
    expected = oracle.derivative()(t)
    assert np.allclose(c2._chord_natural(points), expected)
    assert np.allclose(solutions.chord_natural_tangents(points), expected)


def test_every_case_of_chord_natural_tangents_matches_scipy():
    for (points,) in _case_args(ex.check_chord_natural_tangents):
        t = _chord_knots(points)
        oracle = interpolate.CubicSpline(t, points, bc_type="natural")
        assert np.allclose(c2._chord_natural(points), oracle.derivative()(t))


def test_with_equal_chords_the_chord_spline_is_the_uniform_one_rescaled():
    points = np.array([[0.0, 0.0], [3.0, 4.0], [6.0, 0.0], [9.0, 4.0], [12.0, 0.0]])
    assert np.allclose(5.0 * c2._chord_natural(points), sl.CubicSpline(points).tangents)


@pytest.mark.parametrize("n", [2, 3, 6, 9])
def test_the_interpolating_b_spline_is_scipy_natural_spline(n):
    points = RNG.normal(size=(n, 2))
    D = solutions.interpolating_control_points(points)
    assert np.allclose(D, c2._interpolating(points))
    # D_{-1} … D_n on the uniform knots -3 … n + 2: the joins are at 0, 1, …, n - 1
    bspline = interpolate.BSpline(np.arange(-3.0, n + 3), D, 3)
    natural = interpolate.CubicSpline(np.arange(n), points, bc_type="natural")
    x = np.linspace(0, n - 1, 8 * n + 1)
    assert np.allclose(bspline(np.arange(n)), points)
    assert np.allclose(bspline(x), natural(x))
    assert np.allclose(bspline.derivative(2)([0, n - 1]), 0.0)


def test_every_case_of_interpolating_control_points_passes_through_its_points():
    for (points,) in _case_args(ex.check_interpolating_control_points):
        n = len(points)
        bspline = interpolate.BSpline(np.arange(-3.0, n + 3), c2._interpolating(points), 3)
        assert np.allclose(bspline(np.arange(n)), points)
        assert np.allclose(bspline.derivative(2)([0, n - 1]), 0.0)


def _closed_form_arc(theta):
    h = 4 / 3 * np.tan(theta / 4)
    end, tangent = (
        np.array([np.cos(theta), np.sin(theta)]),
        np.array([-np.sin(theta), np.cos(theta)]),
    )
    return np.array([[1.0, 0.0], [1.0, h], end - h * tangent, end])


def _radial_error(control_points):
    curve = interpolate.BPoly(control_points[:, None, :], [0, 1])
    return np.linalg.norm(curve(np.linspace(0, 1, 2001)), axis=1) - 1


@pytest.mark.parametrize("theta", [0.3, 1.0, np.pi / 2, 2.5, np.pi])
def test_the_cubic_arc_is_the_closed_form_and_touches_the_circle_at_its_middle(theta):
    expected = _closed_form_arc(theta)
    assert np.allclose(c2._cubic_arc(theta), expected)
    assert np.allclose(solutions.cubic_arc(theta), expected)
    radial = _radial_error(expected)
    assert radial.min() > -1e-12, "the cubic stays outside the circle"
    assert abs(radial[1000]) < 1e-12, "and touches it at t = ½"


def test_the_cubic_arcs_radial_error_falls_like_the_sixth_power_of_the_angle():
    errors = [_radial_error(_closed_form_arc(theta)).max() for theta in (0.4, 0.2)]
    assert errors[0] / errors[1] == pytest.approx(64, rel=0.02)
    exact = sl.circular_arc(np.pi / 2)  # the rational arc: on the circle to rounding
    assert np.abs(np.linalg.norm(exact(np.linspace(0, 1, 201)), axis=1) - 1).max() < 1e-14


def test_the_questions_numbers_are_right():
    # the arc's weight: c(1/2) on the circle only at cos(θ/2), outside it at 1
    arc = quiz("06.arc_weight")
    assert "cos(θ/2)" in arc.options[arc.answer]
    theta = 1.3
    for w, inside in ((math.cos(theta / 2), 0.0), (1.0, 1.0)):
        shoulder = sl.RationalBezierCurve(c2_arc_points(theta), [1.0, w, 1.0])(0.5)
        assert (np.hypot(*shoulder) - 1.0 > 1e-9) == bool(inside)
    # negative tension: k = (1 - T)/2 = 1 doubles Catmull-Rom's tangents
    kb = quiz("06.kb_tension")
    assert "double" in kb.options[kb.answer]
    P = RNG.normal(size=(6, 2))
    doubled = sl.KochanekBartels(P, tension=-1.0).tangents
    assert np.allclose(doubled, 2 * sl.CatmullRomSpline(P).tangents)
    # four non-zero cubic basis functions inside any span: the supports, not the spacing
    nonzero = quiz("06.nonzero")
    assert "four spans" in nonzero.options[nonzero.answer]
    for knots in (
        np.array([0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1], float),
        np.array([0, 0, 0, 0, 0.05, 0.1, 0.7, 0.71, 0.9, 1, 1, 1, 1], float),
    ):
        for u in (0.02, 0.45, 0.705, 0.95):
            row = interpolate.BSpline.design_matrix([u], knots, 3).toarray()[0]
            j = int(np.searchsorted(knots, u, side="right")) - 1
            assert set(np.flatnonzero(row > 1e-14)) == set(range(j - 3, j + 1))
    # a triple knot of a cubic: C⁰ (through a control point) and not C¹
    corner = quiz("06.corner")
    assert "C⁰" in corner.options[corner.answer]
    triple = np.array([0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1], float)
    P = RNG.normal(size=(7, 2))
    curve = interpolate.BSpline(triple, P, 3)
    eps = 1e-9
    assert np.allclose(curve(0.5 - eps), curve(0.5 + eps), atol=1e-6)  # C⁰ …
    assert np.allclose(curve(0.5), P[3])  # … at the control point …
    jump = curve.derivative()(0.5 - eps) - curve.derivative()(0.5 + eps)
    assert np.linalg.norm(jump) > 1e-3  # … and not C¹
    double = np.array([0, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 1], float)  # the C¹ of the last option
    curve = interpolate.BSpline(double, P[:6], 3)
    assert np.allclose(curve.derivative()(0.5 - eps), curve.derivative()(0.5 + eps), atol=1e-6)


# -- correct answers written another way pass ---------------------------------------------------


def _thomas_normalised(lower, diagonal, upper, rhs):
    """The textbook form: divide each row by its pivot, c' and d' (Thomas' own)."""
    n = len(diagonal)
    c, d = np.zeros(n), np.array(rhs, float)
    c[0], d[0] = upper[0] / diagonal[0], d[0] / diagonal[0]
    for i in range(1, n):
        pivot = diagonal[i] - lower[i] * c[i - 1]
        c[i] = upper[i] / pivot
        d[i] = (d[i] - lower[i] * d[i - 1]) / pivot
    for i in range(n - 2, -1, -1):
        d[i] = d[i] - c[i] * d[i + 1]
    return d


def _not_a_knot_uneliminated(points):
    """The raw c''' rows kept (not tridiagonal), solved by a dense solve."""
    return c2._not_a_knot_rows(points)


def _chord_by_segments(points):
    """Rows written per segment, u-tangents h m, multiplied out by h_{i-1} h_i."""
    p = np.asarray(points, float)
    d = np.diff(p, axis=0)
    h = np.linalg.norm(d, axis=1)
    n = len(p)
    A, rhs = np.zeros((n, n)), np.zeros_like(p)
    for i in range(1, n - 1):
        a, b = h[i - 1], h[i]
        A[i, i - 1 : i + 2] = [b, 2 * (a + b), a]
        rhs[i] = 3 * (b / a * d[i - 1] + a / b * d[i])
    A[0, :2], A[-1, -2:] = [2, 1], [1, 2]
    rhs[0], rhs[-1] = 3 * d[0] / h[0], 3 * d[-1] / h[-1]
    return np.linalg.solve(A, rhs)


def _interpolating_full_system(points):
    """All n + 2 rows at once: the joins and c'' = 0 at both ends."""
    p = np.asarray(points, float)
    n = len(p)
    A, rhs = np.zeros((n + 2, n + 2)), np.zeros((n + 2, 2))
    for i in range(n):
        A[i + 1, i : i + 3] = [1 / 6, 4 / 6, 1 / 6]
        rhs[i + 1] = p[i]
    A[0, :3] = A[-1, -3:] = [1, -2, 1]
    return np.linalg.solve(A, rhs)


def _cubic_arc_rotated(theta):
    """The symmetric arc about the x-axis, handle 4(1 - cos φ)/(3 sin φ), rotated by φ."""
    phi = theta / 2
    h = 4 * (1 - np.cos(phi)) / (3 * np.sin(phi))
    half = np.array(
        [
            [np.cos(phi), -np.sin(phi)],
            [np.cos(phi) + h * np.sin(phi), -np.sin(phi) + h * np.cos(phi)],
            [np.cos(phi) + h * np.sin(phi), np.sin(phi) - h * np.cos(phi)],
            [np.cos(phi), np.sin(phi)],
        ]
    )
    turn = np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])
    return half @ turn.T


@pytest.mark.parametrize(
    ("check", "alternative"),
    [
        (ex.check_thomas, _thomas_normalised),
        (ex.check_not_a_knot_tangents, _not_a_knot_uneliminated),
        (ex.check_chord_natural_tangents, _chord_by_segments),
        (ex.check_interpolating_control_points, _interpolating_full_system),
        (ex.check_cubic_arc, _cubic_arc_rotated),
    ],
    ids=lambda f: f.__name__,
)
def test_a_correct_alternative_form_passes(check, alternative):
    verdict = check(alternative)
    assert verdict.passed, verdict.message


# -- the lesson's derivations, recomputed -----------------------------------------------------


def _scipy_basis(knots, degree, i, u, nu=0):
    coefficients = np.eye(len(knots) - degree - 1)[i]
    return interpolate.BSpline(knots, coefficients, degree, extrapolate=False)(u, nu)


@pytest.mark.parametrize("degree", [1, 2, 3, 4])
def test_the_lessons_basis_derivative_matches_scipy(degree):
    """N'_{i,p} = p/(u_{i+p} - u_i) N_{i,p-1} - p/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}."""
    inner = np.array([0.2, 0.45, 0.45, 0.7])
    knots = np.concatenate([np.zeros(degree + 1), inner, np.ones(degree + 1)])
    u = np.array([0.1, 0.3, 0.5, 0.62, 0.9])  # off the knots
    for i in range(len(knots) - degree - 1):
        expected = _scipy_basis(knots, degree, i, u, nu=1)
        ours = np.zeros_like(u)
        for j, width in (
            (i, knots[i + degree] - knots[i]),
            (i + 1, -(knots[i + degree + 1] - knots[i + 1])),
        ):
            if width != 0 and j < len(knots) - degree:
                ours += degree / width * _scipy_basis(knots, degree - 1, j, u)
        assert np.allclose(np.nan_to_num(ours), expected), i


@pytest.mark.parametrize(("degree", "multiplicity"), [(3, 1), (3, 2), (3, 3), (4, 2), (2, 2)])
def test_a_knot_of_multiplicity_m_is_c_p_minus_m_and_no_more(degree, multiplicity):
    knots = np.concatenate(
        [np.zeros(degree + 1), [0.3], [0.5] * multiplicity, [0.8], np.ones(degree + 1)]
    )
    points = np.random.default_rng(degree * 10 + multiplicity).normal(
        size=(len(knots) - degree - 1, 2)
    )
    curve = interpolate.BSpline(knots, points, degree)
    left, right = 0.5 - 1e-7, 0.5 + 1e-7
    smooth = degree - multiplicity
    for k in range(smooth + 1):
        jump = (
            curve.derivative(k)(right) - curve.derivative(k)(left)
            if k
            else curve(right) - curve(left)
        )
        assert np.linalg.norm(jump) < 1e-4 * (1 + np.linalg.norm(curve.derivative(k)(left))), k
    jump = curve.derivative(smooth + 1)(right) - curve.derivative(smooth + 1)(left)
    assert np.linalg.norm(jump) > 1e-2
    if multiplicity == degree:  # through the control point P_{j-p}
        j = int(np.searchsorted(knots, 0.5, side="right")) - 1
        assert np.allclose(curve(0.5), points[j - degree])
