"""Checks for the exercises of lesson 01, *Linear interpolation*.

The expected values come from the core, :class:`splinelab.PiecewiseLinear` (its
derivative on each side of a node), and from two rules the core does not compute:
``_exact_lerp``, the exactly rounded ``(1 - t) a + t b`` in rational arithmetic
(:mod:`fractions`), and ``_polygon``, the polygon at given nodes by :func:`numpy.interp`.
The lecturer's ``splinelab_course.references.linear`` holds the student-style solutions
that ``ex.solution`` shows; they do not grade.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ..linear import PiecewiseLinear
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "01_linear"

__all__ = ["check_velocity_jump", "check_lerp", "check_piecewise_linear"]


def _exact_lerp(a, b, t):
    """``(1 - t) a + t b`` in exact rational arithmetic, then rounded once to floats."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    t = Fraction(float(t))
    exact = [
        float((1 - t) * Fraction(x) + t * Fraction(y))
        for x, y in zip(a.ravel(), b.ravel(), strict=True)
    ]
    return np.array(exact).reshape(a.shape) if a.ndim else exact[0]


def check_lerp(student):
    """Check a ``lerp(a, b, t)`` that is exact where floating point can be exact.

    It must return ``a`` itself at ``t = 0``, ``b`` itself at ``t = 1`` and ``a`` itself
    for every ``t`` when ``a == b``, compared bit for bit; elsewhere (extrapolation too)
    it must agree with the exactly rounded ``(1 - t) a + t b`` (computed with
    :class:`fractions.Fraction`) to 1e-12. Neither printed form passes: ``a + t (b - a)``
    misses ``b`` at ``t = 1`` (0.2 and 0.9), ``(1 - t) a + t b`` misses ``a`` when
    ``a = b = 0.1`` and ``t = 0.2``.
    """
    rng = np.random.default_rng(10)
    p, q = np.array([0.2, -2.0]), np.array([0.9, 0.1])
    exact = [
        ((0.2, 0.9, 1.0), 0.9, "t = 1 must give b itself"),
        ((0.2, 0.9, 0.0), 0.2, "t = 0 must give a itself"),
        ((0.1, 0.1, 0.2), 0.1, "a = b: every weighted average of 0.1 and 0.1 is 0.1"),
        ((p, q, 1.0), q, "points, t = 1"),
        ((p, q, 0.0), p, "points, t = 0"),
        ((-2.0, 0.7, 1.0), 0.7, "t = 1"),
        ((0.9, 0.9, 0.2), 0.9, "a = b"),
        ((1.1, 1.1, 0.01), 1.1, "a = b"),
        ((2.3, 2.3, 0.08), 2.3, "a = b"),
        ((0.7, 0.2, 0.0), 0.7, "t = 0, b below a"),
        ((0.7, -2.0, 1.0), -2.0, "t = 1, b below a"),
    ]
    cases = [Case(args, value, note, rtol=0.0, atol=0.0) for args, value, note in exact]
    cases += [
        Case((p, q, 0.25), _exact_lerp(p, q, 0.25), "points, between the ends"),
        Case((3.0, 7.0, 0.5), _exact_lerp(3.0, 7.0, 0.5), "numbers"),
        Case((p, q, 1.5), _exact_lerp(p, q, 1.5), "t > 1 extrapolates"),
        Case((p, q, -0.5), _exact_lerp(p, q, -0.5), "t < 0 extrapolates"),
    ]
    for _ in range(5):
        a, b, t = rng.normal(size=2), rng.normal(size=2), float(rng.uniform(-0.5, 1.5))
        cases.append(Case((a, b, t), _exact_lerp(a, b, t)))

    def floats(*values):
        return [np.asarray(v, float) for v in values]

    def from_a(a, b, t):
        a, b = floats(a, b)
        return a + t * (b - a)

    def from_b(a, b, t):
        a, b = floats(a, b)
        return b - (1 - t) * (b - a)

    def weights(a, b, t):
        a, b = floats(a, b)
        return (1 - t) * a + t * b

    mistakes = [
        Mistake(
            from_a,
            "the form that starts from a and adds t times the difference is anchored at a: "
            "at t = 0 it adds exactly 0, but at t = 1 it adds the rounded difference b - a "
            "back to a, and that need not land on b.",
            "use a + t·(b - a) for t < 1/2 and b - (1 - t)·(b - a) for t >= 1/2: each form "
            "near the end it is anchored at.",
        ),
        Mistake(
            from_b,
            "the form that starts from b and subtracts (1 - t) times the difference is "
            "anchored at b: exact at t = 1, but at t = 0 it subtracts the rounded b - a from "
            "b, which need not give a.",
            "use a + t·(b - a) for t < 1/2 and b - (1 - t)·(b - a) for t >= 1/2.",
        ),
        Mistake(
            weights,
            "(1 - t)·a + t·b rounds the two products separately, so their errors need not "
            "cancel: with a = b the result can differ from a by a last digit, outside "
            "[a, b]. A form that adds t·(b - a) to an end gives a exactly when b - a is 0.",
        ),
        Mistake(
            lambda a, b, t: np.asarray(a, float) + t * np.asarray(b, float),
            "a + t·b moves in the direction of b, not towards b: at t = 1 you must land on b.",
        ),
        Mistake(
            lambda a, b, t: t * (np.asarray(b, float) - np.asarray(a, float)),
            "t·(b - a) is only the step from a; the point is where that step takes you from a.",
        ),
        Mistake(
            lambda a, b, t: _exact_lerp(b, a, t),
            "a and b are swapped: at t = 0 lerp must give a.",
        ),
        Mistake(
            lambda a, b, t: from_a(a, b, np.clip(t, 0, 1)),
            "do not clamp t: outside [0, 1] lerp continues along the line (extrapolation).",
        ),
        Mistake(
            lambda a, b, t: (np.asarray(a, float) + np.asarray(b, float)) / 2,
            "that is the midpoint of a and b whatever t is; t says how far along to go.",
        ),
    ]
    return run_check(
        "lerp",
        student,
        cases,
        mistakes,
        signature="lerp(a, b, t)",
        idea="each of the two printed forms is exact somewhere: find where each one adds or "
        "subtracts exactly nothing, and use each form where it is exact.",
        formula="lerp(a, b, t) = a + t·(b - a) for t < 1/2 and b - (1 - t)·(b - a) for t >= 1/2.",
        rtol=1e-12,
        atol=1e-12,
    )


def _polygon(points, nodes, t):
    """The polygon through ``points`` at ``nodes``, by ``numpy.interp`` coordinate by coordinate."""
    points = np.asarray(points, float)
    return np.array([np.interp(t, nodes, points[:, k]) for k in range(points.shape[1])])


def check_piecewise_linear(student):
    """Check ``piecewise_linear(points, nodes, t)``: the polygon through ``points`` with
    ``P_i`` at the given increasing ``nodes`` (not evenly spread), for ``t`` in
    ``[nodes[0], nodes[-1]]``. The expected values come from :func:`numpy.interp`, one
    coordinate at a time.
    """
    rng = np.random.default_rng(11)
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    uneven = np.array([0.0, 1.0, 3.0, 4.0])
    fixed = [
        (square, uneven, 2.0, "half-way along the long middle side"),
        (square, uneven, 0.5, "inside the first segment"),
        (square, uneven, 2.8, "nearer t_2 than t_1, but in the segment that starts at t_1"),
        (square, uneven, 3.5, "inside the last segment"),
        (square, uneven, 3.0, "t = t_2, a node"),
        (square, uneven, 0.0, "t = t_0, the first point"),
        (square, uneven, 4.0, "t = t_{N-1}, the last point"),
        (square, np.array([0.0, 0.1, 0.2, 1.0]), 0.6, "a long last segment"),
        (square, np.array([-1.0, 2.0, 2.5, 3.0]), 0.5, "nodes that start below 0"),
    ]
    cases = [Case((p, n, t), _polygon(p, n, t), note) for p, n, t, note in fixed]
    for _ in range(6):
        count = int(rng.integers(2, 8))
        points = rng.normal(size=(count, 2))
        nodes = np.cumsum(rng.uniform(0.1, 2.0, size=count)) - 1.0
        t = float(rng.uniform(nodes[0], nodes[-1]))
        cases.append(Case((points, nodes, t), _polygon(points, nodes, t)))

    def on_segment(points, nodes, i, u):
        points = np.asarray(points, float)
        return (1 - u) * points[i] + u * points[i + 1]

    def uniform(points, nodes, t):  # nodes ignored: t mapped to [0, 1], evenly spread
        nodes = np.asarray(nodes, float)
        s = (t - nodes[0]) / (nodes[-1] - nodes[0]) * (len(nodes) - 1)
        i = min(int(np.floor(s)), len(nodes) - 2)
        return on_segment(points, nodes, i, s - i)

    def segment(nodes, t):
        return min(int(np.searchsorted(nodes, t, side="right")) - 1, len(nodes) - 2)

    def unscaled(points, nodes, t):  # u = t - t_i, not divided by the segment's length
        i = segment(nodes, t)
        return on_segment(points, nodes, i, t - nodes[i])

    def whole_range(points, nodes, t):  # divided by the whole range instead
        i = segment(nodes, t)
        return on_segment(points, nodes, i, (t - nodes[i]) / (nodes[-1] - nodes[0]))

    def nearest(points, nodes, t):  # the segment after the nearest node
        nodes = np.asarray(nodes, float)
        i = min(int(np.argmin(np.abs(nodes - t))), len(nodes) - 2)
        return on_segment(points, nodes, i, (t - nodes[i]) / (nodes[i + 1] - nodes[i]))

    def node_only(points, nodes, t):
        return np.asarray(points, float)[segment(nodes, t)]

    mistakes = [
        Mistake(
            uniform,
            "that treats the nodes as evenly spread; here segment i runs from t_i to "
            "t_{i+1}, and those are given: look t up among them.",
        ),
        Mistake(
            unscaled,
            "u = t - t_i is 1 only if the segment is 1 long: u must reach 1 at t_{i+1}.",
            "u = (t - t_i) / (t_{i+1} - t_i).",
        ),
        Mistake(
            whole_range,
            "dividing by the whole range t_{N-1} - t_0 makes u reach 1 only at the end of "
            "the curve; u must run from 0 to 1 across this one segment.",
            "u = (t - t_i) / (t_{i+1} - t_i).",
        ),
        Mistake(
            nearest,
            "the nearest node need not start the segment that holds t: the segment starts "
            "at the last node at or below t.",
        ),
        Mistake(
            node_only,
            "you returned the node P_i where the segment starts; the point lies between "
            "P_i and P_{i+1}, as far along as t is along [t_i, t_{i+1}].",
        ),
    ]
    return run_check(
        "piecewise_linear",
        student,
        cases,
        mistakes,
        signature="piecewise_linear(points, nodes, t)",
        idea="first find the segment [t_i, t_{i+1}] that holds t (the nodes are sorted: "
        "halve the search, or let numpy do it), then lerp inside it with a parameter that "
        "is 0 at t_i and 1 at t_{i+1}; mind t = t_{N-1}.",
        formula="i = searchsorted(nodes, t, side='right') - 1, at most N - 2; then "
        "lerp(P_i, P_{i+1}, u) with u = (t - t_i) / (t_{i+1} - t_i).",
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
