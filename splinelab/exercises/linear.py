"""Checks for the exercises of lesson 01, *Linear interpolation*.

The expected values come from the core: :func:`splinelab.lerp` and
:class:`splinelab.PiecewiseLinear` (its value, and its derivative on each side of a node).
The lecturer's ``splinelab_course.references.linear`` holds the student-style solutions
that ``ex.solution`` shows; they do not grade.
"""

from __future__ import annotations

import numpy as np

from ..linear import PiecewiseLinear, lerp
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "01_linear"

__all__ = ["check_velocity_jump", "check_lerp", "check_piecewise_linear"]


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


def check_velocity_jump(student):
    """Check ``velocity_jump(points, i)``: ``c′`` just after the inner node ``t_i`` minus before.

    ``points`` has shape ``(N, 2)`` and ``1 <= i <= N - 2``. The expected jump is measured
    on the core: :meth:`splinelab.PiecewiseLinear.derivative` on the segment that starts at
    ``P_i`` minus the one on the segment that ends there (the velocity is constant along a
    segment, so its middle will do).
    """
    rng = np.random.default_rng(12)

    def jump(points, i):
        polygon = PiecewiseLinear(points)
        nodes = polygon.nodes
        after = polygon.derivative((nodes[i] + nodes[i + 1]) / 2)
        before = polygon.derivative((nodes[i - 1] + nodes[i]) / 2)
        return after - before

    line = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])
    bent = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]])
    uneven = np.array([[0.0, 0.0], [1.0, 0.0], [3.0, 0.0], [3.0, 1.0]])
    five = np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 1.0], [3.0, 4.0], [5.0, 4.0]])
    fixed = [
        (line, 1, "equally spaced on a line: no jump"),
        (bent, 1, "a right-angled corner"),
        (uneven, 1, "on a line, but the next segment is twice as long"),
        (five, 2, "the middle node of five"),
        (five, 3, "the last inner node"),
    ]
    cases = [Case((p, i), jump(p, i), note) for p, i, note in fixed]
    for _ in range(6):
        p = rng.normal(size=(int(rng.integers(3, 8)), 2))
        i = int(rng.integers(1, len(p) - 1))
        cases.append(Case((p, i), jump(p, i)))

    def arrays(p):
        return np.asarray(p, float), len(p) - 1  # the points, and N - 1 segments

    def second_difference(p, i):
        p, _ = arrays(p)
        return p[i + 1] - 2 * p[i] + p[i - 1]

    mistakes = [
        Mistake(
            lambda p, i: -jump(p, i),
            "that is the velocity before the node minus the one after it; a jump is where "
            "you arrive minus where you were: after minus before.",
        ),
        Mistake(
            second_difference,
            "P_{i+1} - 2 P_i + P_{i-1} is the jump of dc/du, per local parameter; the curve "
            "runs through a segment while t moves only 1/(N - 1): what does the chain rule "
            "make of that?",
            "c′ = (N - 1)(P_{i+1} - P_i) after the node and (N - 1)(P_i - P_{i-1}) before it.",
        ),
        Mistake(
            lambda p, i: len(p) * second_difference(p, i),
            "the factor is the number of segments, N - 1, not the number of points.",
        ),
        Mistake(
            lambda p, i: (len(p) - 1) * (np.asarray(p, float)[i + 1] - np.asarray(p, float)[i]),
            "that is only the velocity after the node; the jump compares it with the velocity "
            "on the segment before.",
        ),
        Mistake(
            lambda p, i: (len(p) - 1) * (np.asarray(p, float)[i + 1] - np.asarray(p, float)[i - 1]),
            "P_{i+1} - P_{i-1} adds the two segments' vectors; a jump is the difference of "
            "the velocity after and the velocity before.",
        ),
        Mistake(
            lambda p, i: jump(p, i + 1),
            "you computed the jump at the next node: node i sits at P_i, between the segments "
            "from P_{i-1} and to P_{i+1}.",
        ),
        Mistake(
            None,
            "that is the jump of the speed, one number; the velocity is a vector, and it can "
            "jump in direction while the speed stays the same. Return the vector difference.",
            when=lambda answer, p, i: (
                np.ndim(answer) == 0
                and np.isclose(
                    answer,
                    (len(p) - 1)
                    * (
                        np.linalg.norm(np.subtract(p[i + 1], p[i]))
                        - np.linalg.norm(np.subtract(p[i], p[i - 1]))
                    ),
                )
            ),
        ),
    ]
    return run_check(
        "velocity_jump",
        student,
        cases,
        mistakes,
        signature="velocity_jump(points, i)",
        idea="write down the velocity on the segment that ends at P_i and on the one that "
        "starts there; the jump is the one after minus the one before.",
        formula="(N - 1)(P_{i+1} - P_i) - (N - 1)(P_i - P_{i-1}) = (N - 1)(P_{i+1} - 2 P_i + "
        "P_{i-1}).",
    )
