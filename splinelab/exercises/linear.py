"""Checks for the exercises of lesson 01, *Linear interpolation*.

The expected values come from the core: :func:`splinelab.lerp` and
:class:`splinelab.PiecewiseLinear` (its value and its derivative). The lecturer's
``splinelab_course.references.linear`` holds the student-style solutions that
``ex.solution`` shows; they do not grade.
"""

from __future__ import annotations

import numpy as np

from ..linear import PiecewiseLinear, lerp
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "01_linear"

__all__ = ["check_lerp", "check_piecewise_linear", "check_polyline_velocity"]


def check_lerp(student):
    """Check ``lerp(a, b, t) = (1 - t) a + t b`` for numbers and points, any real t."""
    rng = np.random.default_rng(10)
    a, b = np.array([0.0, 0.0]), np.array([2.0, 4.0])
    cases = [
        Case((a, b, 0.0), lerp(a, b, 0.0), "t = 0 gives a"),
        Case((a, b, 1.0), lerp(a, b, 1.0), "t = 1 gives b"),
        Case((a, b, 0.25), lerp(a, b, 0.25)),
        Case((3.0, 7.0, 0.5), float(lerp(3.0, 7.0, 0.5)), "numbers"),
        Case((a, b, 1.5), lerp(a, b, 1.5), "t > 1 extrapolates"),
    ]
    for _ in range(5):
        p, q, t = rng.normal(size=2), rng.normal(size=2), float(rng.uniform(-0.5, 1.5))
        cases.append(Case((p, q, t), lerp(p, q, t)))
    mistakes = [
        Mistake(lambda a, b, t: lerp(b, a, t), "a and b are swapped: at t = 0 lerp must give a."),
        Mistake(
            lambda a, b, t: np.asarray(a, float) + t * np.asarray(b, float),
            "a + t·b moves in the direction of b, not towards b: at t = 1 you must land on b.",
            "a + t·(b - a), the same as (1 - t)·a + t·b.",
        ),
        Mistake(
            lambda a, b, t: t * (np.asarray(b, float) - np.asarray(a, float)),
            "t·(b - a) is only the step from a; the point is where that step takes you from a.",
        ),
        Mistake(
            lambda a, b, t: (np.asarray(a, float) + np.asarray(b, float)) / 2,
            "that is the midpoint of a and b whatever t is; t says how far along to go.",
        ),
        Mistake(
            lambda a, b, t: t * np.asarray(a, float) + (1 - t) * np.asarray(b, float),
            "the weights are the wrong way round: a gets (1 - t), b gets t.",
        ),
        Mistake(
            lambda a, b, t: (
                np.clip(t, 0, 1) * np.asarray(b, float)
                + (1 - np.clip(t, 0, 1)) * np.asarray(a, float)
            ),
            "do not clamp t: outside [0, 1] lerp continues along the line (extrapolation).",
        ),
    ]
    return run_check(
        "lerp",
        student,
        cases,
        mistakes,
        signature="lerp(a, b, t)",
        idea="at t = 0 the answer is a, at t = 1 it is b, and in between it moves along "
        "the line from a to b in proportion to t.",
        formula="lerp(a, b, t) = (1 - t)·a + t·b works for numbers and numpy arrays alike.",
    )


def check_piecewise_linear(student):
    """Check ``piecewise_linear(points, t)``: the polygon through ``points`` at nodes i/(n-1)."""
    rng = np.random.default_rng(11)
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    cases = [
        Case((square, 0.0), PiecewiseLinear(square)(0.0), "t = 0, the first point"),
        Case((square, 1 / 3), PiecewiseLinear(square)(1 / 3), "t = 1/3, a node"),
        Case((square, 0.5), PiecewiseLinear(square)(0.5), "half-way along the middle side"),
        Case((square, 1.0), PiecewiseLinear(square)(1.0), "t = 1, the last point"),
        Case((square, 0.9), PiecewiseLinear(square)(0.9)),
    ]
    for _ in range(6):
        points = rng.normal(size=(int(rng.integers(2, 7)), 2))
        t = float(rng.random())
        cases.append(Case((points, t), PiecewiseLinear(points)(t)))

    def nodes_over_n(points, t):  # t_i = i / n instead of i / (n - 1)
        points = np.asarray(points, float)
        n = len(points)
        i = min(int(np.floor(t * n)), n - 2)
        u = t * n - i
        return (1 - u) * points[i] + u * points[i + 1]

    def global_t(points, t):  # the right segment, but t used as its local parameter
        points = np.asarray(points, float)
        segments = len(points) - 1
        i = min(int(np.floor(t * segments)), segments - 1)
        return (1 - t) * points[i] + t * points[i + 1]

    def rounded(points, t):  # the nearest node's segment instead of the one holding t
        points = np.asarray(points, float)
        segments = len(points) - 1
        i = min(int(np.round(t * segments)), segments - 1)
        u = t * segments - i
        return (1 - u) * points[i] + u * points[i + 1]

    def node(points, t):
        points = np.asarray(points, float)
        segments = len(points) - 1
        return points[min(int(np.floor(t * segments)), segments - 1)]

    mistakes = [
        Mistake(
            rounded,
            "round(...) picks the nearest node, whose segment may not hold t: the segment "
            "that holds t starts at the node just below it.",
            "i = floor((n - 1)·t), i.e. int(t * (n - 1)) for t >= 0.",
        ),
        Mistake(
            node,
            "you returned the node P_i where the segment starts; the point lies between "
            "P_i and P_{i+1}, as far along as t is along the segment.",
        ),
        Mistake(
            nodes_over_n,
            "with n points there are n - 1 segments: the nodes are t_i = i / (n - 1), not i / n.",
        ),
        Mistake(
            global_t,
            "inside segment i use the local parameter u = (n - 1)·t - i, not t itself.",
        ),
    ]
    return run_check(
        "piecewise_linear",
        student,
        cases,
        mistakes,
        signature="piecewise_linear(points, t)",
        idea="first find the segment that holds t, then lerp inside it with the segment's "
        "own parameter, which runs from 0 to 1 along that segment.",
        formula="find the segment i = floor((n - 1)·t) (the last one when t = 1), then "
        "lerp(P_i, P_{i+1}, u) with u = (n - 1)·t - i.",
    )


def check_polyline_velocity(student):
    """Check ``polyline_velocity(points, t)``: ``dc/dt = (n - 1)(P_{i+1} - P_i)`` in segment i."""
    rng = np.random.default_rng(12)
    points = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]])
    cases = [
        Case((points, 0.25), PiecewiseLinear(points).derivative(0.25), "inside the first segment"),
        Case((points, 0.75), PiecewiseLinear(points).derivative(0.75), "inside the second segment"),
        Case(
            (points, 1.0),
            PiecewiseLinear(points).derivative(1.0),
            "t = 1 belongs to the last segment",
        ),
        Case(
            (points, 0.5),
            PiecewiseLinear(points).derivative(0.5),
            "t = 1/2, the inner node: the segment after it",
        ),
    ]
    five = np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 1.0], [3.0, 4.0], [5.0, 4.0]])
    cases += [
        Case(
            (five, t),
            PiecewiseLinear(five).derivative(t),
            f"t = {t}, an inner node: the segment after it",
        )
        for t in (0.25, 0.75)
    ]
    for _ in range(6):
        p = rng.normal(size=(int(rng.integers(2, 7)), 2))
        t = float(rng.random())
        cases.append(Case((p, t), PiecewiseLinear(p).derivative(t)))

    def before_node(p, t):  # the segment that ends at a node, not the one that starts there
        segments = len(p) - 1
        i = min(max(int(np.ceil(t * segments)) - 1, 0), segments - 1)
        return segments * (np.asarray(p, float)[i + 1] - np.asarray(p, float)[i])

    mistakes = [
        Mistake(
            before_node,
            "at an inner node two segments meet; the convention here is the segment that "
            "starts at the node (the velocity just after it), and yours is the one that ends "
            "there.",
            "i = floor((n - 1)·t), so at t_i = i / (n - 1) the segment is i (the last at t = 1).",
        ),
        Mistake(
            lambda p, t: PiecewiseLinear(p).derivative(t) / (len(p) - 1),
            "P_{i+1} - P_i is how far the point goes while its segment's own parameter u "
            "runs over [0, 1]; how much of t does that take, and what does the chain rule "
            "make of it?",
        ),
        Mistake(
            lambda p, t: -PiecewiseLinear(p).derivative(t),
            "the velocity points from P_i towards P_{i+1}: P_{i+1} - P_i, not P_i - P_{i+1}.",
        ),
        Mistake(
            lambda p, t: PiecewiseLinear(p).derivative(t) * len(p) / (len(p) - 1),
            "the factor is the number of segments, n - 1, not the number of points.",
        ),
    ]
    return run_check(
        "polyline_velocity",
        student,
        cases,
        mistakes,
        signature="polyline_velocity(points, t)",
        idea="on one segment the point moves at a constant velocity: how far does it go, "
        "and how much of t does that take?",
        formula="in segment i = floor((n - 1)·t) the curve is P_i + u (P_{i+1} - P_i) with "
        "u = (n - 1)·t - i, so dc/dt = (n - 1)(P_{i+1} - P_i).",
    )
