"""Checks for the exercises of lesson 06, *C² curves*.

The expected values come from the core wherever it computes them, through thin adapters:
the natural tangents from :class:`splinelab.CubicSpline` (``_natural``), the curve point
at a knot value from :class:`splinelab.BSpline` (``_curve_point`` maps ``u`` to its
``[0, 1]``), the two tangents from :class:`splinelab.KochanekBartels` (``_kb``), the
uniform segment from ``BSpline.to_bezier`` (``_uniform_bezier``). One exercise has its own
rule: ``basis_value`` asks for one ``N_{i,p}(u)`` on any knot vector, degree 0 and knots
repeated more than ``p + 1`` times included, which :func:`splinelab.bspline_basis`
refuses; ``_basis`` is the one implementation that grades it. The lecturer's
``splinelab_course.references.c2`` holds the student-style solutions that ``ex.solution``
shows, not a second reference. ``_basis_cases`` and ``_de_boor_cases`` build the test
inputs; ``_tangents``, ``_zero_ends``, ``_span``, ``_cascade`` and the switches of
``_basis`` build wrong answers.
"""

from __future__ import annotations

import numpy as np

from ..bspline import BSpline, bspline_knots
from ..cardinal import CardinalSpline
from ..cubic_spline import CubicSpline
from ..kochanek_bartels import KochanekBartels
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "06_c2_splines"

__all__ = [
    "check_natural_tangents",
    "check_basis_value",
    "check_de_boor_point",
    "check_kb_tangents",
    "check_uniform_segment_bezier",
]


# -- exercise 1: the natural spline's system, assembled and solved ---------------------------


def _tangents(points, first=(2.0, 1.0), last=(1.0, 2.0), ends_rhs=3.0, inner="chord", factor=3.0):
    """The tangents of a system built like the natural spline's, with its pieces changeable."""
    p = np.asarray(points, float)
    n = p.shape[0]
    A = np.zeros((n, n))
    rhs = np.zeros_like(p)
    A[0, :2] = first
    rhs[0] = ends_rhs * (p[1] - p[0])
    for i in range(1, n - 1):
        A[i, i - 1 : i + 2] = [1.0, 4.0, 1.0]
        chord = p[i + 1] - p[i - 1] if inner == "chord" else p[i + 1] - p[i]
        rhs[i] = factor * chord
    A[-1, -2:] = last
    rhs[-1] = ends_rhs * (p[-1] - p[-2])
    return np.linalg.solve(A, rhs)


def _natural(points):
    return np.array(CubicSpline(points).tangents)


def _zero_ends(points):
    p = np.asarray(points, float)
    n = p.shape[0]
    A = np.zeros((n, n))
    rhs = np.zeros_like(p)
    A[0, 0] = A[-1, -1] = 1.0
    for i in range(1, n - 1):
        A[i, i - 1 : i + 2] = [1.0, 4.0, 1.0]
        rhs[i] = 3.0 * (p[i + 1] - p[i - 1])
    return np.linalg.solve(A, rhs)


def check_natural_tangents(student):
    """Check ``natural_tangents(points)``: the tangents ``m_0 … m_{n-1}`` of the natural spline.

    Per unit of each segment's own parameter ``u``, shape ``(n, 2)``: the solution of the
    system with the join rows and the two natural end rows.
    """
    rng = np.random.default_rng(60)
    line = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, 1.0], [3.0, 1.5], [4.0, 2.0]])
    bump = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0], [3.0, 0.0], [4.0, 0.0]])
    cases = [
        Case((bump,), _natural(bump), "one bump, four segments"),
        Case((line,), _natural(line), "evenly spaced on a line: every tangent is the step"),
        Case((bump[:3],), _natural(bump[:3]), "three points"),
    ]
    for _ in range(5):
        points = rng.normal(size=(int(rng.integers(4, 9)), 2))
        cases.append(Case((points,), _natural(points)))
    mistakes = [
        Mistake(
            lambda p: _tangents(p, first=(4.0, 1.0), last=(1.0, 4.0)),
            "the first and last rows are not joins: there is no segment beyond the ends. "
            "They state the end condition, c'' = 0 at P_0 and at P_{n-1}.",
            "first row 2 m_0 + m_1 = 3 (P_1 - P_0); last row m_{n-2} + 2 m_{n-1} = "
            "3 (P_{n-1} - P_{n-2}).",
        ),
        Mistake(
            lambda p: _tangents(p, last=(2.0, 1.0)),
            "the last row copies the first one's pattern; at the other end the last "
            "segment's c''(1) weighs m_{n-2} and m_{n-1} the other way round.",
            "c_{n-2}''(1) = -6 (P_{n-1} - P_{n-2}) + 2 m_{n-2} + 4 m_{n-1} = 0, so the last "
            "row is m_{n-2} + 2 m_{n-1} = 3 (P_{n-1} - P_{n-2}).",
        ),
        Mistake(
            lambda p: _tangents(p, inner="next"),
            "the right-hand side of a join row spans both segments that meet at P_i, "
            "from P_{i-1} to P_{i+1}, not one chord.",
        ),
        Mistake(
            lambda p: _tangents(p, ends_rhs=1.0, factor=1.0),
            "the factor 3 is missing on the right-hand side: dividing 6 (…) = 2 (…) by 2 "
            "leaves a 3.",
        ),
        Mistake(
            _zero_ends,
            "m_0 = m_{n-1} = 0 are clamped ends with zero tangents; natural ends ask for "
            "c'' = 0 there instead.",
        ),
        Mistake(
            lambda p: (len(p) - 1) * _natural(p),
            "the unknowns are tangents per unit of a segment's own u, dc/du, not dc/dt of the "
            "whole spline: drop the factor n - 1.",
        ),
    ]
    return run_check(
        "natural_tangents",
        student,
        cases,
        mistakes,
        signature="natural_tangents(points)",
        idea="n unknowns need n rows: one C² row for each inner point and one natural end "
        "row at each end; write the matrix and the right-hand side, then solve.",
        formula="rows 2 m_0 + m_1 = 3 (P_1 - P_0); m_{i-1} + 4 m_i + m_{i+1} = "
        "3 (P_{i+1} - P_{i-1}); m_{n-2} + 2 m_{n-1} = 3 (P_{n-1} - P_{n-2}); then "
        "np.linalg.solve(A, rhs).",
    )


# -- exercise 2: one basis function by the Cox–de Boor recursion -----------------------------


def _basis(knots, i, p, u, *, closed=False, swap=False, shift=0, drop_both=False):
    """N_{i,p}(u) by the recursion, with typical slips switchable."""
    if p == 0:
        if closed:
            return 1.0 if knots[i] <= u <= knots[i + 1] else 0.0
        return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
    options = {"closed": closed, "swap": swap, "shift": shift, "drop_both": drop_both}
    if drop_both and (knots[i + p] == knots[i] or knots[i + p + 1] == knots[i + 1]):
        return 0.0
    left = _basis(knots, i, p - 1, u, **options)
    right = _basis(knots, i + 1, p - 1, u, **options)
    if swap:
        left, right = right, left
    top = i + p + 1 - shift
    value = 0.0
    for weight_of, width, basis in (
        (u - knots[i], knots[i + p] - knots[i], left),
        (knots[top] - u, knots[top] - knots[i + 1], right),
    ):
        if width > 0:  # a zero-width span gives a zero term
            value += weight_of / width * basis
    return value


_CLAMPED = np.array([0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1], float)
_DOUBLE = np.array([0, 0, 0, 0, 0.4, 0.4, 1, 1, 1, 1], float)


def _basis_cases(seed: int) -> list[Case]:
    cases = [
        Case((_CLAMPED, 3, 3, 0.4), _basis(_CLAMPED, 3, 3, 0.4), "clamped cubic knots"),
        Case((_CLAMPED, 2, 1, 0.3), _basis(_CLAMPED, 2, 1, 0.3), "degree 1: a hat"),
        Case((_CLAMPED, 4, 0, 0.25), _basis(_CLAMPED, 4, 0, 0.25), "degree 0 at a knot"),
        Case((_CLAMPED, 0, 3, 0.1), _basis(_CLAMPED, 0, 3, 0.1), "the first function"),
        Case((_CLAMPED, 2, 3, 0.5), _basis(_CLAMPED, 2, 3, 0.5), "u at an inner knot"),
        Case((_DOUBLE, 3, 3, 0.4), _basis(_DOUBLE, 3, 3, 0.4), "a double inner knot"),
    ]
    rng = np.random.default_rng(seed)
    for _ in range(6):
        p = int(rng.integers(1, 4))
        inner = np.sort(rng.uniform(0.05, 0.95, int(rng.integers(1, 5))))
        knots = np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
        n = knots.shape[0] - p - 1
        i = int(rng.integers(0, n))
        u = float(rng.uniform(0, 0.999))
        cases.append(Case((knots, i, p, u), _basis(knots, i, p, u)))
    return cases


def check_basis_value(student):
    """Check ``basis_value(knots, i, p, u)``: ``N_{i,p}(u)`` by the Cox–de Boor recursion.

    Degree 0 is 1 on the half-open span ``u_i ≤ u < u_{i+1}`` and 0 elsewhere; a term
    whose denominator is zero (a repeated knot) counts as 0.
    """
    mistakes = [
        Mistake(
            None,
            "a term whose denominator is zero (a repeated knot, as at clamped ends) counts "
            "as 0: test the denominator before you divide, or 0/0 makes nan.",
            when=lambda answer, *args: bool(np.isnan(answer).any()),
        ),
        Mistake(
            lambda k, i, p, u: _basis(k, i, p, u, closed=True),
            "at a knot, degree 0 is 1 on the span to its right only: u_i ≤ u < u_{i+1}, "
            "half-open, or two spans count the same u.",
        ),
        Mistake(
            lambda k, i, p, u: _basis(k, i, p, u, drop_both=True),
            "a zero denominator zeroes its own term only: the other term of the same "
            "degree still counts (a zero-width span gives a zero term, not a zero function).",
        ),
        Mistake(
            lambda k, i, p, u: _basis(k, i, p, u, swap=True),
            "the rising weight (u - u_i)/(u_{i+p} - u_i) belongs to N_{i,p-1}, the falling "
            "one to N_{i+1,p-1}: yours are crossed.",
        ),
        Mistake(
            lambda k, i, p, u: _basis(k, i, p, u, shift=1),
            "the second term's knots: N_{i+1,p-1} lives on [u_{i+1}, u_{i+p+1}), so its "
            "weight falls from 1 at u_{i+1} to 0 at u_{i+p+1}.",
        ),
    ]
    return run_check(
        "basis_value",
        student,
        _basis_cases(61),
        mistakes,
        signature="basis_value(knots, i, p, u)",
        idea="degree 0 is an indicator of the span [u_i, u_{i+1}); each higher degree blends "
        "two functions of one degree less, with weights that rise and fall linearly over "
        "their knots (and a zero-width span gives a zero term).",
        formula="N_{i,p} = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1} + (u_{i+p+1} - u)/(u_{i+p+1} "
        "- u_{i+1}) N_{i+1,p-1}, each term 0 when its denominator is 0.",
    )


# -- exercise 3: a point by de Boor's cascade ---------------------------------------------------


def _curve_point(control_points, knots, degree, u):
    spline = BSpline(control_points, degree, knots)
    low, high = spline.domain
    return spline((u - low) / (high - low))


def _span(knots, degree, n, u):
    j = degree
    while j < n - 1 and knots[j + 1] <= u:
        j += 1
    return j


def _cascade(control_points, knots, degree, u, *, alpha_is_u=False, fixed=False, span=None):
    p, n = degree, len(control_points)
    j = _span(knots, p, n, u) if span is None else span
    level = np.asarray(control_points, float)[j - p : j + 1]
    for r in range(1, p + 1):
        i = np.arange(j - p + r, j + 1)
        top = i + p if fixed else i + p + 1 - r
        alpha = np.full(i.shape, u) if alpha_is_u else (u - knots[i]) / (knots[top] - knots[i])
        level = (1 - alpha[:, None]) * level[:-1] + alpha[:, None] * level[1:]
    return level[0]


def _de_boor_cases(seed: int) -> list[Case]:
    rng = np.random.default_rng(seed)
    four = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    seven = np.array([[0, 0], [1, 2], [2, -1], [3, 2], [4, 0], [5, 2], [6, 0]], float)
    clamped7 = bspline_knots(7, 3)
    uniform = bspline_knots(5, 2, "uniform")
    cases = [
        Case(
            (four, bspline_knots(4, 3), 3, 0.3),
            _curve_point(four, bspline_knots(4, 3), 3, 0.3),
            "four points, clamped: the Bézier curve",
        ),
        Case(
            (seven, clamped7, 3, 0.45),
            _curve_point(seven, clamped7, 3, 0.45),
            "seven points, the third span",
        ),
        Case(
            (seven, clamped7, 3, 0.5), _curve_point(seven, clamped7, 3, 0.5), "u at an inner knot"
        ),
        Case(
            (seven[:5], uniform, 2, 0.5),
            _curve_point(seven[:5], uniform, 2, 0.5),
            "degree 2, uniform unclamped knots",
        ),
        Case((seven, clamped7, 3, 1.0), _curve_point(seven, clamped7, 3, 1.0), "u = 1, the end"),
        Case((seven, clamped7, 3, 0.0), _curve_point(seven, clamped7, 3, 0.0), "u = u_p = 0"),
    ]
    # unclamped, an uneven domain [u_p, u_n] that is not [0, 1], and u where it starts
    six, skewed = seven[:6], np.array([0.0, 0.05, 0.1, 0.2, 0.3, 0.35, 0.6, 0.7, 0.8, 1.0])
    cases += [
        Case((six, skewed, 3, u), _curve_point(six, skewed, 3, u), note)
        for u, note in [
            (0.2, "unclamped: u = u_p, where the domain starts"),
            (0.47, "unclamped, a domain that is not [0, 1]"),
            (0.6, "unclamped: u = u_n, where the domain ends"),
        ]
    ]
    for _ in range(5):
        p = int(rng.integers(2, 4))
        n = int(rng.integers(p + 2, 9))
        inner = np.sort(rng.uniform(0.05, 0.95, n - p - 1))
        knots = np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
        points = rng.normal(size=(n, 2))
        u = float(rng.uniform(0, 1))
        cases.append(Case((points, knots, p, u), _curve_point(points, knots, p, u)))
    return cases


def check_de_boor_point(student):
    """Check ``de_boor_point(control_points, knots, degree, u)``: the curve point at ``u``.

    ``u`` is a knot value in the domain ``[u_p, u_n]``; in the span ``u_j ≤ u < u_{j+1}``
    (the last span holds ``u_n`` too) the cascade starts from ``P_{j-p} … P_j``.
    """
    mistakes = [
        Mistake(
            lambda c, k, p, u: BSpline(c, p, k)(u),
            "BSpline's own parameter runs over [0, 1] whatever the knots are; the exercise's "
            "u is a knot value in the domain [u_p, u_n]. Compute the cascade at u itself.",
        ),
        Mistake(
            lambda c, k, p, u: _cascade(c, k, p, u, alpha_is_u=True),
            "that is de Casteljau's lerp with u itself; in de Boor's cascade each lerp's "
            "weight is where u lies between the two knots that bound that step.",
        ),
        Mistake(
            lambda c, k, p, u: _cascade(c, k, p, u, fixed=True),
            "the knots that bound a step move closer with every level: at level r the "
            "interval is [u_i, u_{i+p+1-r}], not the same one at every level.",
        ),
        Mistake(
            lambda c, k, p, u: _cascade(c, k, p, u, span=p),
            "only the first span uses P_0 … P_p: find the span j of u first; the points "
            "that act there are P_{j-p} … P_j.",
        ),
        Mistake(
            lambda c, k, p, u: _cascade(c, k, p, u, span=max(_span(k, p, len(c), u) - 1, p)),
            "the span is off by one: j is the index with u_j ≤ u < u_{j+1}.",
        ),
        Mistake(
            lambda c, k, p, u: _cascade(
                c, k, p, u, span=min(_span(k, p, len(c), u) + 1, len(c) - 1)
            ),
            "the span is off by one: j is the index with u_j ≤ u < u_{j+1} (searchsorted "
            "with side='right' gives j + 1).",
        ),
    ]
    return run_check(
        "de_boor_point",
        student,
        _de_boor_cases(62),
        mistakes,
        signature="de_boor_point(control_points, knots, degree, u)",
        idea="find the span j with u_j ≤ u < u_{j+1}; start from the p + 1 points that act "
        "there and lerp neighbours p times, each lerp with the position of u between its "
        "own two knots.",
        formula="level r: P_i^r = (1 - α) P_{i-1}^{r-1} + α P_i^{r-1}, α = (u - u_i) / "
        "(u_{i+p+1-r} - u_i), for i = j-p+r … j.",
    )


# -- exercise 4: the two tangents of a Kochanek–Bartels point ----------------------------------


def _kb(points, T, C, B):
    """``[m⁻, m⁺]`` at ``P_1`` of the three points."""
    spline = KochanekBartels(points, T, C, B, ends="duplicate")
    return np.array([spline.incoming_tangents[1], spline.outgoing_tangents[1]])


def check_kb_tangents(student):
    """Check ``kb_tangents(points, tension, continuity, bias)``: ``[m⁻, m⁺]`` at ``P_1``.

    ``points`` are ``P_0, P_1, P_2``; the result holds the incoming tangent (the end of
    the segment arriving at ``P_1``) and the outgoing one, shape ``(2, 2)``.
    """
    rng = np.random.default_rng(63)
    three = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]])
    cases = [
        Case((three, 0.0, 0.0, 0.0), _kb(three, 0, 0, 0), "0, 0, 0: Catmull-Rom"),
        Case((three, 0.5, 0.0, 0.0), _kb(three, 0.5, 0, 0), "tension only"),
        Case((three, 0.0, 0.0, 0.5), _kb(three, 0, 0, 0.5), "bias only"),
        Case((three, 0.0, 0.5, 0.0), _kb(three, 0, 0.5, 0), "continuity only"),
    ]
    for _ in range(5):
        points = rng.normal(size=(3, 2))
        T, C, B = (float(x) for x in rng.uniform(-0.8, 0.8, 3))
        cases.append(Case((points, T, C, B), _kb(points, T, C, B)))
    mistakes = [
        Mistake(
            lambda p, T, C, B: _kb(p, T, -C, B),
            "incoming and outgoing are swapped (or the sign of C is): with C > 0 the "
            "outgoing tangent leans on the chord before P_1, the incoming one on the chord "
            "after it.",
        ),
        Mistake(
            lambda p, T, C, B: _kb(p, T, C, -B),
            "the sign of the bias: B > 0 gives the chord before P_1 more weight (the curve "
            "overshoots), B < 0 the chord after it.",
        ),
        Mistake(
            lambda p, T, C, B: _kb(p, -T, C, B),
            "tension shortens both tangents: the factor is 1 - T, so T = 1 gives zero tangents.",
        ),
        Mistake(
            lambda p, T, C, B: 2 * _kb(p, T, C, B),
            "at 0, 0, 0 both tangents must be Catmull-Rom's, the average of the two chords: "
            "a factor 1/2 is missing.",
        ),
        Mistake(
            lambda p, T, C, B: np.array([(1 - T) / 2 * (p[2] - p[0])] * 2),
            "continuity and bias weigh the chord before and the chord after differently: "
            "keep the two chords apart.",
        ),
    ]
    return run_check(
        "kb_tangents",
        student,
        cases,
        mistakes,
        signature="kb_tangents(points, tension, continuity, bias)",
        idea="start from Catmull-Rom, half of each chord, and multiply each chord's weight "
        "by the factors that tension, bias and continuity give it, for each tangent.",
        formula="m⁻ = (1-T)/2 [(1+B)(1-C) (P_1 - P_0) + (1-B)(1+C) (P_2 - P_1)], "
        "m⁺ = (1-T)/2 [(1+B)(1+C) (P_1 - P_0) + (1-B)(1-C) (P_2 - P_1)].",
    )


# -- exercise 5: a uniform cubic B-spline segment in Bézier form --------------------------------


def _uniform_bezier(points):
    knots = bspline_knots(4, 3, "uniform")
    return BSpline(points, 3, knots).to_bezier()[0]


def check_uniform_segment_bezier(student):
    """Check ``uniform_segment_bezier(points)``: Bézier ``q_0 … q_3`` of one uniform segment.

    ``points`` are the four control points ``P_0 … P_3`` of a uniform cubic B-spline
    segment; the result has shape ``(4, 2)``.
    """
    rng = np.random.default_rng(64)
    zigzag = np.array([[0.0, 0.0], [3.0, 3.0], [6.0, 0.0], [9.0, 3.0]])
    line = np.array([[0.0, 0.0], [3.0, 0.0], [6.0, 0.0], [9.0, 0.0]])
    cases = [
        Case((zigzag,), _uniform_bezier(zigzag), "a zigzag"),
        Case((line,), _uniform_bezier(line), "evenly spaced on a line"),
    ]
    cases += [Case((points,), _uniform_bezier(points)) for points in rng.normal(size=(5, 4, 2))]

    def interpolating_ends(p):
        q = _uniform_bezier(p)
        q[0], q[3] = p[1], p[2]
        return q

    def centroid_ends(p):
        q = _uniform_bezier(p)
        q[0], q[3] = p[:3].mean(axis=0), p[1:].mean(axis=0)
        return q

    mistakes = [
        Mistake(
            interpolating_ends,
            "the B-spline does not pass through its control points: the segment starts "
            "near P_1, not at it.",
        ),
        Mistake(
            centroid_ends,
            "q_0 is not the centroid of P_0, P_1, P_2: P_1 counts more. Work it out from "
            "the two thirds-points on either side of P_1.",
        ),
        Mistake(
            lambda p: CardinalSpline(p).to_bezier()[0],
            "that is the Catmull-Rom segment, which interpolates P_1 and P_2; the B-spline "
            "segment only approaches them.",
        ),
        Mistake(
            lambda p: _uniform_bezier(p)[[0, 2, 1, 3]],
            "q_1 is the third of the middle leg nearer P_1, q_2 the one nearer P_2.",
        ),
        Mistake(
            lambda p: _uniform_bezier(p)[1:3],
            "return all four points q_0 … q_3.",
        ),
    ]
    return run_check(
        "uniform_segment_bezier",
        student,
        cases,
        mistakes,
        signature="uniform_segment_bezier(points)",
        idea="q_1 and q_2 divide the middle leg P_1P_2 in thirds; q_0 lies halfway between "
        "the two thirds-points next to P_1 (one on each leg), q_3 likewise next to P_2.",
        formula="q_0 = (P_0 + 4 P_1 + P_2)/6, q_1 = (2 P_1 + P_2)/3, q_2 = (P_1 + 2 P_2)/3, "
        "q_3 = (P_1 + 4 P_2 + P_3)/6.",
    )
