"""The exercises and questions of lesson 06 (C² curves) against independent oracles.

Each check's expected answers are recomputed with scipy.interpolate (CubicSpline,
BSpline, BPoly) or a closed form; the reference solutions pass; the questions' numbers are
recomputed. (The plausible wrong answers and their hints are in test_exercise_mistakes.py.)
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import interpolate

import splinelab as sl
from splinelab import exercises as ex
from splinelab.exercises import _checking, c2
from splinelab.exercises._checking import reset_hints
from splinelab.exercises.quiz import quiz
from splinelab.widgets.lessons_c2 import arc_points as c2_arc_points
from splinelab_course.references import c2 as solutions

RNG = np.random.default_rng(606)
CHECKS = {
    ex.check_natural_tangents: solutions.natural_tangents,
    ex.check_basis_value: solutions.basis_value,
    ex.check_de_boor_point: solutions.de_boor_point,
    ex.check_kb_tangents: solutions.kb_tangents,
    ex.check_uniform_segment_bezier: solutions.uniform_segment_bezier,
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


@pytest.mark.parametrize("n", [2, 3, 5, 9])
def test_natural_tangents_match_scipy_natural_cubic_spline(n):
    points = RNG.normal(size=(n, 2))
    # knots at 0, 1, …, n-1: scipy's derivative in x is the tangent per unit of u
    oracle = interpolate.CubicSpline(np.arange(n), points, bc_type="natural")
    expected = oracle.derivative()(np.arange(n))
    assert np.allclose(c2._natural(points), expected)
    assert np.allclose(solutions.natural_tangents(points), expected)


def test_every_case_of_natural_tangents_matches_scipy():
    for (points,) in _case_args(ex.check_natural_tangents):
        n = len(points)
        oracle = interpolate.CubicSpline(np.arange(n), points, bc_type="natural")
        assert np.allclose(c2._natural(points), oracle.derivative()(np.arange(n)))


def test_basis_values_match_scipy_design_matrix():
    """Every case of the check, and a sweep, against scipy's B-spline basis."""
    cases = _case_args(ex.check_basis_value)
    assert {args[2] for args in cases} >= {0, 1, 2, 3}, "degrees 0 to 3 are reached"
    assert any(args[3] in args[0][1:-1] for args in cases), "u at an inner knot is reached"
    for knots, i, p, u in cases:
        knots = np.asarray(knots, float)
        n = len(knots) - p - 1
        if p == 0:
            expected = float(knots[i] <= u < knots[i + 1])
        else:
            coefficients = np.eye(n)[i]
            expected = interpolate.BSpline(knots, coefficients, p, extrapolate=False)(u)
        assert c2._basis(knots, i, p, u) == pytest.approx(expected, abs=1e-12)
    knots = np.array([0, 0, 0, 0, 0.2, 0.5, 0.5, 0.8, 1, 1, 1, 1], float)
    u = np.linspace(0, 0.999, 37)
    matrix = interpolate.BSpline.design_matrix(u, knots, 3).toarray()
    for i in range(matrix.shape[1]):
        ours = [c2._basis(knots, i, 3, x) for x in u]
        assert np.allclose(ours, matrix[:, i], atol=1e-12)


@pytest.mark.parametrize("degree", [1, 2, 3, 4])
def test_de_boor_points_match_scipy_bspline(degree):
    n = degree + 4
    inner = np.sort(RNG.uniform(0.05, 0.95, n - degree - 1))
    knots = np.concatenate([np.zeros(degree + 1), inner, np.ones(degree + 1)])
    points = RNG.normal(size=(n, 2))
    oracle = interpolate.BSpline(knots, points, degree)
    for u in [0.0, *RNG.uniform(0, 1, 6), inner[0], 1.0]:
        assert np.allclose(c2._curve_point(points, knots, degree, u), oracle(u))
        assert np.allclose(solutions.de_boor_point(points, knots, degree, u), oracle(u))


def test_every_case_of_de_boor_point_matches_scipy():
    cases = _case_args(ex.check_de_boor_point)
    assert any(knots[0] != knots[degree] for _, knots, degree, _ in cases), "an unclamped case"
    for points, knots, degree, u in cases:
        oracle = interpolate.BSpline(np.asarray(knots, float), points, degree)
        assert np.allclose(c2._curve_point(points, knots, degree, u), oracle(u))


def test_kb_tangents_reduce_to_the_closed_forms():
    P = RNG.normal(size=(3, 2))
    before, after = P[1] - P[0], P[2] - P[1]
    for T in (0.0, 0.2, -0.5):  # C = B = 0: a cardinal tangent with k = (1 - T)/2
        both = c2._kb(P, T, 0.0, 0.0)
        assert np.allclose(both, [(1 - T) / 2 * (P[2] - P[0])] * 2)
    incoming, outgoing = c2._kb(P, 0.0, 1.0, 0.0)  # C = 1: each tangent is one chord
    assert np.allclose(incoming, after)
    assert np.allclose(outgoing, before)
    incoming, outgoing = c2._kb(P, 0.0, 0.0, 1.0)  # B = 1: both along the chord before
    assert np.allclose(incoming, before)
    assert np.allclose(outgoing, before)


def test_kb_tangents_make_the_join_of_scipy_hermite_pieces():
    """The outgoing tangent starts the next Hermite segment, the incoming one ends the last."""
    P = RNG.normal(size=(3, 2))
    T, C, B = 0.3, -0.4, 0.2
    incoming, outgoing = c2._kb(P, T, C, B)
    arriving = interpolate.CubicHermiteSpline([0, 1], P[:2], [P[1] - P[0], incoming])
    leaving = interpolate.CubicHermiteSpline([0, 1], P[1:], [outgoing, P[2] - P[1]])
    assert np.allclose(arriving.derivative()(1.0), incoming)
    assert np.allclose(leaving.derivative()(0.0), outgoing)
    assert np.allclose(arriving(1.0), leaving(0.0))


@pytest.mark.parametrize("seed", range(4))
def test_uniform_segment_bezier_matches_scipy(seed):
    P = np.random.default_rng(seed).normal(size=(4, 2))
    spline = interpolate.BSpline(np.arange(8.0), P, 3)  # uniform knots 0 … 7, domain [3, 4]
    q = c2._uniform_bezier(P)
    bezier = interpolate.BPoly(q[:, None, :], [3.0, 4.0])
    x = np.linspace(3, 4, 11)
    assert np.allclose(bezier(x), spline(x))
    assert np.allclose(solutions.uniform_segment_bezier(P), q)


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
    # non-zero cubic basis functions inside a span, and the continuity at a triple knot
    knots = np.array([0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1], float)
    row = interpolate.BSpline.design_matrix([0.45], knots, 3).toarray()[0]
    assert np.count_nonzero(row > 1e-14) == quiz("06.nonzero").answer
    triple = np.array([0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1], float)
    P = RNG.normal(size=(7, 2))
    curve = interpolate.BSpline(triple, P, 3)
    eps = 1e-9
    assert np.allclose(curve(0.5 - eps), curve(0.5 + eps), atol=1e-6)  # C⁰ …
    jump = curve.derivative()(0.5 - eps) - curve.derivative()(0.5 + eps)
    assert np.linalg.norm(jump) > 1e-3  # … and not C¹
    assert quiz("06.corner").answer == 0
