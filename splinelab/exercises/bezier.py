"""Checks for the exercises of lesson 03, *Bézier curves*.

The expected values come from the core: :func:`splinelab.de_casteljau` (one step, the
point, the levels), :func:`splinelab.bernstein_basis`, and :class:`splinelab.BezierCurve`
(``elevate``, ``split``, ``hodograph``). The lecturer's
``splinelab_course.references.bezier`` holds the student-style solutions that
``ex.solution`` shows; they do not grade. ``_control_polygons`` only builds test inputs.
"""

from __future__ import annotations

from math import comb

import numpy as np

from ..bezier import BezierCurve, bernstein_basis, de_casteljau
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "03_bezier"

__all__ = [
    "check_de_casteljau_step",
    "check_de_casteljau_point",
    "check_constant_velocity_points",
    "check_bernstein_of_square",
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


def check_constant_velocity_points(student):
    """Check ``constant_velocity_points(start, velocity, n)``: the ``n + 1`` control points
    of the degree-``n`` curve ``c(t) = start + t · velocity``.

    The hodograph must be the constant ``velocity``, so every scaled edge
    ``n (P_{i+1} - P_i)`` is ``velocity``: ``P_i = start + (i / n) velocity``. The expected
    points come from :meth:`BezierCurve.elevate`, raising the segment from ``start`` to
    ``start + velocity`` to degree ``n``.
    """

    def expected(start, velocity, n):
        start = np.asarray(start, float)
        curve = BezierCurve(np.array([start, start + np.asarray(velocity, float)]))
        for _ in range(n - 1):
            curve = curve.elevate()
        return curve.control_points

    rng = np.random.default_rng(32)
    fixed = [
        ((0.0, 0.0), (3.0, 6.0), 3, "a cubic, from the origin"),
        ((1.0, 2.0), (4.0, 0.0), 1, "degree 1: the segment itself"),
        ((1.0, -1.0), (-2.0, 1.0), 5, "degree 5"),
    ]
    cases = [
        Case((np.array(a), np.array(v), n), expected(a, v, n), note) for a, v, n, note in fixed
    ]
    for _ in range(5):
        a, v, n = rng.normal(size=2), rng.normal(size=2), int(rng.integers(2, 8))
        cases.append(Case((a, v, n), expected(a, v, n)))

    def spaced(a, v, n, step, count):
        return np.asarray(a, float) + np.arange(count)[:, None] * step * np.asarray(v, float)

    mistakes = [
        Mistake(
            lambda a, v, n: spaced(a, v, n, 1.0, n + 1),
            "your curve is n times too fast: the hodograph's control points are the edges "
            "times the degree, and they must all be the velocity.",
        ),
        Mistake(
            lambda a, v, n: spaced(a, v, n, 1 / (n + 1), n + 1),
            "n is the degree: the n + 1 points are n edges apart, not n + 1.",
        ),
        Mistake(
            lambda a, v, n: spaced(a, v, n, 1 / (n - 1), n) if n > 1 else spaced(a, v, n, 1, 2),
            "a curve of degree n has n + 1 control points.",
        ),
        Mistake(
            lambda a, v, n: spaced(a, v, n, 1 / n, n + 1)[::-1],
            "your points run backwards: the curve starts at start, c(0) = P_0.",
        ),
        Mistake(
            lambda a, v, n: np.vstack([np.asarray(a, float), np.asarray(a, float) + v]),
            "return all n + 1 control points of the degree-n curve, not only its two ends.",
        ),
    ]
    return run_check(
        "constant_velocity_points",
        student,
        cases,
        mistakes,
        signature="constant_velocity_points(start, velocity, n)",
        idea="c′(t) is the Bézier curve of the scaled edges n (P_{i+1} − P_i); it is the "
        "constant velocity when all its control points are that velocity.",
        formula="P_i = start + (i / n)·velocity for i = 0 … n: "
        "start + np.arange(n + 1)[:, None] / n * velocity.",
    )


def check_bernstein_of_square(student):
    """Check ``bernstein_of_square(n, t)``: ``Σ_i (i/n)² B_i^n(t)`` in closed form.

    The value is ``t² + t (1 − t) / n``: the Bernstein form reproduces lines, not
    parabolas. Expected from :func:`splinelab.bernstein_basis`, times the values.
    """
    rng = np.random.default_rng(33)
    fixed = [(3, 0.3, "a cubic"), (2, 0.5, ""), (1, 0.5, "degree 1: the segment from 0 to 1")]
    fixed += [(5, 0.0, "t = 0"), (4, 1.0, "t = 1"), (10, 0.7, "degree 10")]
    fixed += [(int(rng.integers(1, 12)), float(rng.random()), "") for _ in range(5)]
    # the curve with the control values (i/n)², by the core's Bernstein weights
    cases = [
        Case((n, t), float(bernstein_basis(n, t) @ (np.arange(n + 1) / n) ** 2), note)
        for n, t, note in fixed
    ]
    mistakes = [
        Mistake(
            lambda n, t: t**2,
            "t² is what a parabola would give; the points (i/n)² are on one, yet the curve "
            "is not: linear precision reproduces lines only. Apply the hodograph to the "
            "values (i/n)² and see what is left over.",
        ),
        Mistake(
            lambda n, t: t,
            "that is Σ (i/n) B_i^n(t), linear precision; here the values are squared.",
        ),
        Mistake(
            lambda n, t: t**2 + t * (1 - t) / (n + 1),
            "n is the degree here, one less than the number of values (i/n)².",
        ),
        Mistake(
            lambda n, t: t**2 - t * (1 - t) / n,
            "the curve lies above the parabola: the values (i/n)² are a convex polygon and "
            "the curve is an average of its points, so check the sign of the extra term.",
        ),
        Mistake(
            lambda n, t: (n - 1) / n * t**2,
            "the hodograph's control values are (2i + 1)/n: you kept the 2i/n part and "
            "dropped the constant 1/n.",
        ),
        Mistake(
            lambda n, t: t**2 + t / n,
            "at t = 1 the curve must end at the last value, (n/n)² = 1.",
        ),
    ]
    return run_check(
        "bernstein_of_square",
        student,
        cases,
        mistakes,
        signature="bernstein_of_square(n, t)",
        idea="read Σ (i/n)² B_i^n(t) as a Bézier curve in one coordinate with control values "
        "(i/n)²; its hodograph has the values n((i+1)² − i²)/n², which linear precision "
        "sums at degree n − 1; then integrate from the value 0 at t = 0.",
        formula="c′(t) = 2t (n − 1)/n + 1/n and c(0) = 0, so Σ (i/n)² B_i^n(t) = t² + t (1 − t)/n.",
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
