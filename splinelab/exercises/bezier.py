"""Checks for the exercises of lesson 03, *Bézier curves*.

The expected values come from the core: :func:`splinelab.de_casteljau` (one step, the
point, the levels), :func:`splinelab.bernstein`, and :class:`splinelab.BezierCurve`
(``derivative``, ``split``, ``hodograph``). The lecturer's
``splinelab_course.references.bezier`` holds the student-style solutions that
``ex.solution`` shows; they do not grade. ``_control_polygons`` only builds test inputs.
"""

from __future__ import annotations

from math import comb

import numpy as np

from ..bezier import BezierCurve, bernstein, de_casteljau
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "03_bezier"

__all__ = [
    "check_de_casteljau_step",
    "check_de_casteljau_point",
    "check_bernstein_value",
    "check_bezier_end_tangents",
    "check_split_bezier",
    "check_second_derivative_points",
]


def _control_polygons(seed: int, count: int = 5):
    rng = np.random.default_rng(seed)
    return [rng.normal(size=(int(rng.integers(2, 7)), 2)) for _ in range(count)], rng


def check_de_casteljau_step(student):
    """Check ``de_casteljau_step(points, t)``: one level of the cascade, ``n - 1`` points.

    ``P_i' = (1 - t) P_i + t P_{i+1}`` for ``i = 0 … n - 2``.
    """
    quad = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]])
    cases = [
        Case((quad, 0.5), de_casteljau(quad, 0.5)[1], "three points, t = 1/2"),
        Case((quad, 0.25), de_casteljau(quad, 0.25)[1]),
        Case((quad[:2], 0.3), de_casteljau(quad[:2], 0.3)[1], "two points give one"),
    ]
    polygons, rng = _control_polygons(30)
    cases += [
        Case((p, float(t)), de_casteljau(p, t)[1])
        for p, t in zip(polygons, rng.random(5), strict=True)
    ]
    mistakes = [
        Mistake(
            lambda p, t: t * np.asarray(p)[:-1] + (1 - t) * np.asarray(p)[1:],
            "the weights are swapped: P_i gets (1 - t) and P_{i+1} gets t, so that t = 0 "
            "keeps the first point.",
        ),
        Mistake(
            lambda p, t: np.vstack([de_casteljau(p, t)[1], np.asarray(p)[-1:]]),
            "a level has one point fewer than the one before: n points give n - 1.",
        ),
        Mistake(
            lambda p, t: de_casteljau(p, t)[-1][0],
            "that is the end of the whole cascade; one step only lerps each pair of "
            "neighbours once.",
        ),
        Mistake(
            lambda p, t: de_casteljau(p, t)[1].T,
            "return one row per point: shape (n - 1, 2).",
        ),
        Mistake(
            lambda p, t: (np.asarray(p)[:-1] + np.asarray(p)[1:]) / 2,
            "those are the midpoints, right only for t = 1/2: each new point lies a "
            "fraction t of the way from P_i to P_{i+1}.",
        ),
    ]
    return run_check(
        "de_casteljau_step",
        student,
        cases,
        mistakes,
        signature="de_casteljau_step(points, t)",
        idea="each new point lerps one pair of neighbours, P_i and P_{i+1}, with the same t.",
        formula="lerp every pair of neighbours: (1 - t)·points[:-1] + t·points[1:].",
    )


def check_de_casteljau_point(student):
    """Check ``de_casteljau_point(points, t)``: repeat the step until one point is left."""
    cubic = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    cases = [
        Case((cubic, 0.0), de_casteljau(cubic, 0.0)[-1][0], "t = 0 gives P_0"),
        Case((cubic, 1.0), de_casteljau(cubic, 1.0)[-1][0], "t = 1 gives P_N"),
        Case((cubic, 0.5), de_casteljau(cubic, 0.5)[-1][0]),
        Case((cubic, 0.2), de_casteljau(cubic, 0.2)[-1][0], "not symmetric"),
    ]
    polygons, rng = _control_polygons(31)
    cases += [
        Case((p, float(t)), de_casteljau(p, t)[-1][0])
        for p, t in zip(polygons, rng.random(5), strict=True)
    ]

    def degree_is_count(p, t):  # Bernstein form with n = len(points) instead of len - 1
        n = len(p)
        return sum(
            comb(n, i) * (1 - t) ** (n - i) * t**i * np.asarray(p[i], float) for i in range(n)
        )

    mistakes = [
        Mistake(
            degree_is_count,
            "your degree is the number of control points; N + 1 points make a curve of "
            "degree N (a cubic has 4 points).",
            "B(t) = Σ_{i=0}^{N} C(N, i)(1 - t)^(N-i) t^i P_i with N = len(points) - 1.",
        ),
        Mistake(
            lambda p, t: de_casteljau(p, t)[-1][0][None, :],
            "return the point itself, shape (2,), not a level holding one point: level[0].",
        ),
        Mistake(
            lambda p, t: de_casteljau(p, t)[1],
            "keep going: repeat the step on each new level until a single point is left.",
        ),
        Mistake(
            lambda p, t: de_casteljau(p, 1 - t)[-1][0],
            "your curve runs backwards: at t = 0 it must start at P_0. Check the weights of "
            "the lerp.",
        ),
        Mistake(
            lambda p, t: (1 - t) * np.asarray(p)[0] + t * np.asarray(p)[-1],
            "that is the straight line from P_0 to P_N; the inner points must steer the "
            "curve through the intermediate levels.",
        ),
        Mistake(
            lambda p, t: (
                de_casteljau(de_casteljau(p, t)[1], t)[1][0]
                if len(p) > 2
                else de_casteljau(p, t)[1][0]
            ),
            "two steps only work for three points: loop until one point is left.",
        ),
        Mistake(
            lambda p, t: np.asarray(p, float).mean(axis=0),
            "the average of the control points ignores t: the weights change along the curve.",
        ),
    ]
    return run_check(
        "de_casteljau_point",
        student,
        cases,
        mistakes,
        signature="de_casteljau_point(points, t)",
        idea="apply the step again and again: each level has one point fewer, and the "
        "last level has one.",
        formula="while there is more than one point, replace the points by one "
        "de_casteljau_step; return the last point (shape (2,)).",
    )


def check_bernstein_value(student):
    """Check ``bernstein_value(n, i, t) = C(n, i) (1 - t)^(n-i) t^i``."""
    rng = np.random.default_rng(32)
    fixed = [(3, 1, 0.5, "B_1^3 at t = 1/2"), (5, 2, 0.7, "degree 5"), (2, 2, 0.3, "")]
    fixed += [(3, 0, 0.0, "B_0^3 at t = 0"), (1, 0, 0.25, "degree 1 is lerp's weight")]
    cases = [Case((n, i, t), bernstein(n, i, t), note) for n, i, t, note in fixed]
    for _ in range(5):
        n = int(rng.integers(1, 9))
        i, t = int(rng.integers(0, n + 1)), float(rng.random())
        cases.append(Case((n, i, t), bernstein(n, i, t)))
    mistakes = [
        Mistake(
            lambda n, i, t: (comb(n, i - 1) if i >= 1 else 0) * (1 - t) ** (n - i) * t**i,
            "the binomial coefficient is C(n, i), with the same i as the weight, not C(n, i - 1).",
        ),
        Mistake(
            lambda n, i, t: comb(n + 1, i) * (1 - t) ** (n - i) * t**i,
            "the binomial coefficient is C(n, i) with n the degree, not C(n + 1, i).",
        ),
        Mistake(
            lambda n, i, t: (1 - t) ** (n - i) * t**i,
            "add your weights over i = 0 … n at one t: they should sum to 1, and they do "
            "not. Something that counts is missing from each: in how many ways can i of "
            "the n factors pick t?",
        ),
        Mistake(
            lambda n, i, t: comb(n, i) * t ** (n - i) * (1 - t) ** i,
            "the powers are swapped: t goes with i, (1 - t) with n - i, so that B_0 is 1 at t = 0.",
        ),
        Mistake(
            lambda n, i, t: comb(n, i) * (1 - t) ** (n - i - 1) * t**i,
            "the powers of t and (1 - t) must add up to n.",
        ),
    ]
    return run_check(
        "bernstein_value",
        student,
        cases,
        mistakes,
        signature="bernstein_value(n, i, t)",
        idea="B_i^n is a binomial coefficient times a power of (1 - t) times a power of t, "
        "and the n + 1 weights of a degree sum to 1.",
        formula="B_i^n(t) = C(n, i)·(1 - t)^(n-i)·t^i with C(n, i) = math.comb(n, i).",
    )


def check_bezier_end_tangents(student):
    """Check ``bezier_end_tangents(points)``: ``[N (P_1 - P_0), N (P_N - P_{N-1})]``, (2, 2)."""
    cubic = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    cases = [Case((cubic,), BezierCurve(cubic).derivative(np.array([0.0, 1.0])), "a cubic: N = 3")]
    polygons, _ = _control_polygons(33, 6)
    cases += [Case((p,), BezierCurve(p).derivative(np.array([0.0, 1.0]))) for p in polygons]
    mistakes = [
        Mistake(
            lambda p: BezierCurve(p).derivative(np.array([0.0, 1.0])) / (len(p) - 1),
            "your tangents point the right way but are too short: differentiate (1 - t)^N "
            "at t = 0 and see what comes down in front.",
        ),
        Mistake(
            lambda p: BezierCurve(p).derivative(np.array([0.0, 1.0])) * len(p) / (len(p) - 1),
            "N is the degree, one less than the number of control points.",
        ),
        Mistake(
            lambda p: BezierCurve(p).derivative(np.array([0.0, 1.0])) * np.array([[1.0], [-1.0]]),
            "at the end the curve arrives from P_{N-1}: N (P_N - P_{N-1}), not P_{N-1} - P_N.",
        ),
        Mistake(
            lambda p: np.array([np.asarray(p[-1], float) - p[0]] * 2) * (len(p) - 1),
            "each end tangent uses the control point next to that end, not the other end.",
        ),
    ]
    return run_check(
        "bezier_end_tangents",
        student,
        cases,
        mistakes,
        signature="bezier_end_tangents(points)",
        idea="differentiate the Bernstein form at t = 0 and at t = 1: only the two control "
        "points nearest each end are left.",
        formula="with N = len(points) - 1 return np.array([N (P_1 - P_0), N (P_N - P_{N-1})]).",
    )


# -- exercises 5 and 6: subdivision, and the second derivative's control points -------------


def check_split_bezier(student):
    """Check ``split_bezier(points, t)``: the control polygons of the parts [0, t] and [t, 1].

    Left: the first point of every level of the cascade, ``P_0 … c(t)``; right: the last
    point of every level from the bottom up, ``c(t) … P_N``. Returned as ``(left, right)``.
    """
    cubic = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    cases = [
        Case(
            (cubic, 0.5),
            np.array([part.control_points for part in BezierCurve(cubic).split(0.5)]),
            "a cubic at its middle",
        ),
        Case(
            (cubic, 0.25),
            np.array([part.control_points for part in BezierCurve(cubic).split(0.25)]),
            "not symmetric",
        ),
        Case(
            (cubic[:2], 0.3),
            np.array([part.control_points for part in BezierCurve(cubic[:2]).split(0.3)]),
            "a segment splits into two segments",
        ),
    ]
    polygons, rng = _control_polygons(34)
    cases += [
        Case((p, float(t)), np.array([part.control_points for part in BezierCurve(p).split(t)]))
        for p, t in zip(polygons, rng.random(5), strict=True)
    ]
    mistakes = [
        Mistake(
            lambda p, t: np.array(
                [
                    np.array([part.control_points for part in BezierCurve(p).split(t)])[0],
                    np.array([part.control_points for part in BezierCurve(p).split(t)])[1][::-1],
                ]
            ),
            "your right polygon runs backwards: the part [t, 1] starts at c(t) and ends at P_N.",
        ),
        Mistake(
            lambda p, t: np.array([part.control_points for part in BezierCurve(p).split(t)])[::-1],
            "the two parts are swapped: the left one, [0, t], starts at P_0.",
        ),
        Mistake(
            lambda p, t: np.array(
                [
                    [level[0] for level in de_casteljau(p, t)],
                    [level[0] for level in de_casteljau(p, t)][::-1],
                ]
            ),
            "the right part is made of the last points of the levels, not the first ones.",
        ),
        Mistake(
            lambda p, t: np.array([part.control_points for part in BezierCurve(p).split(0.5)]),
            "split at the given t: the cascade must run with that t, not with ½.",
        ),
    ]
    return run_check(
        "split_bezier",
        student,
        cases,
        mistakes,
        signature="split_bezier(points, t)",
        idea="run the cascade at t and keep every level; each part's polygon is made of the "
        "outer points of the levels, and both parts share the point c(t).",
        formula="level 0 is the points, level r is (1 − t)·level[:-1] + t·level[1:] of "
        "level r − 1; left = [each level's first point], right = [each level's last "
        "point, the last level first].",
    )


def check_second_derivative_points(student):
    """Check ``second_derivative_points(points)``: the control points of ``c″(t)``.

    ``c″`` is a Bézier curve of degree ``N − 2`` with control points
    ``N (N − 1) (P_{i+2} − 2 P_{i+1} + P_i)``: the hodograph of the hodograph.
    """
    cubic = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    line = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    cases = [
        Case(
            (cubic,),
            BezierCurve(cubic).hodograph().hodograph().control_points,
            "a cubic: c″ is a line",
        ),
        Case(
            (line,),
            BezierCurve(line).hodograph().hodograph().control_points,
            "evenly spaced on a line: no acceleration",
        ),
        Case(
            (cubic[:3],),
            BezierCurve(cubic[:3]).hodograph().hodograph().control_points,
            "a quadratic: c″ is constant",
        ),
    ]
    polygons, _ = _control_polygons(35, 6)
    cases += [
        Case((p,), BezierCurve(p).hodograph().hodograph().control_points)
        for p in polygons
        if len(p) >= 3
    ]
    mistakes = [
        Mistake(
            lambda p: np.diff(np.asarray(p, float), n=2, axis=0),
            "each differentiation brings the degree of the curve it differentiates as a factor.",
        ),
        Mistake(
            lambda p: (len(p) - 1) ** 2 * np.diff(np.asarray(p, float), n=2, axis=0),
            "the second differentiation acts on the hodograph, whose degree is one lower.",
        ),
        Mistake(
            lambda p: (len(p) - 1) * np.diff(np.asarray(p, float), n=2, axis=0),
            "only one factor of the degree: the rule applies twice, each time with the "
            "degree of the curve at hand.",
        ),
        Mistake(
            lambda p: len(p) * (len(p) - 1) * np.diff(np.asarray(p, float), n=2, axis=0),
            "N is the degree, one less than the number of control points.",
        ),
    ]
    return run_check(
        "second_derivative_points",
        student,
        cases,
        mistakes,
        signature="second_derivative_points(points)",
        idea="apply the hodograph rule twice: the derivative's control points are the edges "
        "of the polygon times the degree of the curve being differentiated.",
        formula="with n = len(points) − 1 the points are n (n − 1) (P_{i+2} − 2 P_{i+1} + P_i) for "
        "i = 0 … n − 2: np.diff twice, times n and then n − 1.",
    )
