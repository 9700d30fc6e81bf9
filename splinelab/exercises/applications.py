"""Checks for the exercises of lesson 05, *Applications*.

Where the core computes the answer the expected values come from it: the knots from
:class:`splinelab.CatmullRomSpline`'s ``knot_values``, the true length (to tell a more
accurate answer from a wrong one) from :func:`splinelab.arc_length`. The exercises
prescribe their own rules, which the core does not use: 5- and 10-point Gauss-Legendre
(``_gauss_length``, ``_length_to``), Newton's method on that partial length started at
``s / L`` (``_parameter``), and the inverse table lookup (``_parameters``). Those
helpers are the one implementation that grades; the lecturer's
``splinelab_course.references.applications`` holds the student-style solutions that
``ex.solution`` shows, not a second reference. ``_tame_segments`` only builds test
inputs, ``_newton_steps`` and ``_chord_parameter`` build wrong answers and
``_more_accurate`` diagnoses one.
"""

from __future__ import annotations

import numpy as np

from ..bezier import BezierCurve
from ..cardinal import CatmullRomSpline
from ..geometry import arc_length
from ..hermite import CubicHermite
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "05_applications"

__all__ = [
    "check_segment_length",
    "check_constant_speed_parameters",
    "check_knot_values",
    "check_partial_length",
    "check_parameter_at_length",
]


def _gauss_length(segment, nodes: int = 5) -> float:
    x, w = np.polynomial.legendre.leggauss(nodes)
    speed = np.linalg.norm(segment.derivative((x + 1) / 2), axis=1)
    return float(np.sum(w / 2 * speed))


def _more_accurate(answer, segment) -> bool:
    """Closer to the true length than the 5-point rule is: a finer rule or sl.arc_length."""
    true, five = arc_length(segment), _gauss_length(segment)
    return bool(abs(float(answer) - true) < 0.5 * abs(five - true))


def check_segment_length(student):
    """Check ``segment_length(segment)``: 5-point Gauss-Legendre of ``|c'(t)|`` on [0, 1]."""
    rng = np.random.default_rng(50)
    line = BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    arch = CubicHermite([0.0, 0.0], [4.0, 0.0], [3.0, 6.0], [3.0, -6.0])
    cases = [
        Case((line,), _gauss_length(line), "a straight line of length 3·√2"),
        Case((arch,), _gauss_length(arch), "an arch"),
    ]
    for _ in range(4):
        curve = BezierCurve(rng.normal(size=(4, 2)) * 2)
        cases.append(Case((curve,), _gauss_length(curve)))
    mistakes = [
        Mistake(
            None,
            "your length is more accurate than the exercise's: closer to the true length "
            "than 5-point Gauss-Legendre gets (a finer rule, or sl.arc_length?). Right, but "
            "the exercise is the 5-point rule itself, which is off by about 1e-4 here: use "
            "leggauss(5).",
            when=_more_accurate,
        ),
        Mistake(
            lambda c: 2 * _gauss_length(c),
            "the weights of leggauss sum to 2 (the length of [-1, 1]); on [0, 1] use w / 2.",
        ),
        Mistake(
            lambda c: float(
                np.sum(
                    np.polynomial.legendre.leggauss(5)[1]
                    / 2
                    * np.linalg.norm(
                        c.derivative(np.clip(np.polynomial.legendre.leggauss(5)[0], 0, 1)), axis=1
                    )
                )
            ),
            "map the nodes from [-1, 1] to [0, 1] with t = (x + 1) / 2 before evaluating.",
        ),
        Mistake(
            lambda c: float(np.linalg.norm(c(1.0) - c(0.0))),
            "that is the straight distance between the ends; integrate the speed |c'(t)|.",
        ),
        Mistake(
            lambda c: float(
                np.sum(
                    np.polynomial.legendre.leggauss(5)[1]
                    / 2
                    * np.sum(c.derivative((np.polynomial.legendre.leggauss(5)[0] + 1) / 2), axis=1)
                )
            ),
            "the speed is the length of the velocity vector, np.linalg.norm(..., axis=1), "
            "not the sum of its coordinates.",
        ),
    ]
    return run_check(
        "segment_length",
        student,
        cases,
        mistakes,
        signature="segment_length(segment)",
        idea="the length is the integral of the speed |c'(t)| over [0, 1]; Gauss-Legendre "
        "replaces it by a weighted sum of a few speeds, with nodes and weights given on "
        "[-1, 1].",
        formula="x, w = np.polynomial.legendre.leggauss(5); t = (x + 1) / 2; "
        "return Σ (w / 2)·|segment.derivative(t)|.",
        rtol=1e-10,
    )


def _parameters(lengths, s):
    lengths = np.asarray(lengths, float)
    return np.interp(s, lengths, np.linspace(0.0, 1.0, len(lengths)))


def check_constant_speed_parameters(student):
    """Check ``constant_speed_parameters(lengths, s)``: invert a cumulative-length table."""
    rng = np.random.default_rng(51)
    even = np.linspace(0.0, 4.0, 5)
    uneven = np.array([0.0, 0.5, 2.0, 2.5, 6.0])
    cases = [
        Case((even, np.array([0.0, 1.0, 2.5, 4.0])), _parameters(even, [0.0, 1.0, 2.5, 4.0])),
        Case(
            (uneven, np.array([0.25, 1.25, 6.0])),
            _parameters(uneven, [0.25, 1.25, 6.0]),
            "uneven table",
        ),
    ]
    for _ in range(4):
        table = np.concatenate([[0.0], np.cumsum(rng.uniform(0.1, 2.0, int(rng.integers(3, 9))))])
        s = np.sort(rng.uniform(0.0, table[-1], 5))
        cases.append(Case((table, s), _parameters(table, s)))
    mistakes = [
        Mistake(
            lambda lengths, s: np.interp(s, np.linspace(0, 1, len(lengths)), lengths),
            "np.interp(x, xp, fp) looks x up in xp: here x = s, xp = the lengths and fp = the "
            "parameter values.",
        ),
        Mistake(
            lambda lengths, s: np.asarray(s, float) / np.asarray(lengths, float)[-1],
            "s / L is the naive parameter; the point of the table is that length and t are "
            "not proportional.",
        ),
        Mistake(
            lambda lengths, s: np.interp(s, lengths, np.arange(len(lengths), dtype=float)),
            "the table's parameters are t_j = j / (m - 1) in [0, 1], not the indices j.",
        ),
    ]
    return run_check(
        "constant_speed_parameters",
        student,
        cases,
        mistakes,
        signature="constant_speed_parameters(lengths, s)",
        idea="the table pairs parameters t_j with the lengths up to them; look each s up "
        "among the lengths and read off the parameter (interpolation, the other way round).",
        formula="t_table = np.linspace(0, 1, len(lengths)); return np.interp(s, lengths, t_table).",
    )


def check_knot_values(student):
    """Check ``knot_values(points, alpha)``: ``t_0 = 0, t_{i+1} = t_i + |P_{i+1} - P_i|^alpha``."""
    rng = np.random.default_rng(52)
    square = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]])
    cases = [
        Case((square, 0.0), CatmullRomSpline(square, 0.0, ends="reflect").knot_values, "uniform"),
        Case(
            (square, 0.5), CatmullRomSpline(square, 0.5, ends="reflect").knot_values, "centripetal"
        ),
        Case((square, 1.0), CatmullRomSpline(square, 1.0, ends="reflect").knot_values, "chordal"),
    ]
    for _ in range(4):
        points = rng.normal(size=(int(rng.integers(3, 8)), 2)) * 3
        alpha = float(rng.choice([0.0, 0.5, 1.0]))
        cases.append(
            Case((points, alpha), CatmullRomSpline(points, alpha, ends="reflect").knot_values)
        )
    mistakes = [
        Mistake(
            lambda p, a: CatmullRomSpline(p, a, ends="reflect").knot_values[1:],
            "start with t_0 = 0: N points have N knots.",
        ),
        Mistake(
            lambda p, a: np.concatenate(
                [[0.0], np.cumsum(np.sum(np.diff(np.asarray(p, float), axis=0) ** 2, axis=1) ** a)]
            ),
            "use the distance |P_{i+1} - P_i| (the square root of the sum of squares), "
            "then raise it to alpha.",
        ),
        Mistake(
            lambda p, a: np.concatenate(
                [[0.0], np.linalg.norm(np.diff(np.asarray(p, float), axis=0), axis=1) ** a]
            ),
            "the knots accumulate: t_{i+1} = t_i + step, so take np.cumsum of the steps.",
        ),
        Mistake(
            lambda p, a: np.concatenate(
                [[0.0], CatmullRomSpline(p, 1.0, ends="reflect").knot_values[1:] ** a]
            ),
            "raise each step to alpha before adding the steps up: (Σ d)^α is not Σ d^α.",
        ),
    ]
    return run_check(
        "knot_values",
        student,
        cases,
        mistakes,
        signature="knot_values(points, alpha)",
        idea="each knot is the one before it plus the distance between neighbouring "
        "points, raised to alpha.",
        formula="steps = |P_{i+1} - P_i| ** alpha; knots = [0, cumsum(steps)...].",
    )


# -- exercises 4 and 5: the length up to t, and Newton's method inverting it ----------------


def _length_to(segment, t, nodes: int = 10) -> float:
    x, w = np.polynomial.legendre.leggauss(nodes)
    speed = np.linalg.norm(segment.derivative(t * (x + 1) / 2), axis=1)
    return float(np.sum(t * w / 2 * speed))


def _tame_segments(seed: int, count: int):
    """Cubic segments that head one way with a speed well away from zero."""
    rng = np.random.default_rng(seed)
    segments = []
    for _ in range(count):
        base = np.column_stack([np.arange(4.0), np.zeros(4)])
        segments.append(BezierCurve(base + rng.uniform(-0.4, 0.4, size=(4, 2))))
    return segments, rng


def check_partial_length(student):
    """Check ``partial_length(segment, t)``: 10-point Gauss-Legendre of ``|c′|`` on ``[0, t]``."""
    line = BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    arch = CubicHermite([0.0, 0.0], [4.0, 0.0], [3.0, 6.0], [3.0, -6.0])
    cases = [
        Case((line, 0.5), _length_to(line, 0.5), "half of a line of length 3·√2"),
        Case((arch, 1.0), _length_to(arch, 1.0), "the whole arch"),
        Case((arch, 0.3), _length_to(arch, 0.3), "part of the arch"),
        Case((arch, 0.0), 0.0, "t = 0: nothing covered yet"),
    ]
    segments, rng = _tame_segments(53, 4)
    cases += [
        Case((c, float(t)), _length_to(c, t)) for c, t in zip(segments, rng.random(4), strict=True)
    ]
    mistakes = [
        Mistake(
            lambda c, t: _length_to(c, 1.0) * t,
            "that is t times the whole length, as if the speed were constant (or as if the "
            "nodes had stayed on [0, 1]): the nodes must move to [0, t].",
        ),
        Mistake(
            lambda c, t: _length_to(c, 1.0),
            "that is the length of the whole segment; integrate only up to t.",
        ),
        Mistake(
            lambda c, t: float(
                np.sum(
                    np.polynomial.legendre.leggauss(10)[1]
                    / 2
                    * np.linalg.norm(
                        c.derivative(t * (np.polynomial.legendre.leggauss(10)[0] + 1) / 2), axis=1
                    )
                )
            ),
            "you moved the nodes to [0, t], but the weights must shrink with the interval: "
            "an interval of length t scales them by t/2.",
        ),
        Mistake(
            lambda c, t: float(np.linalg.norm(c(t) - c(0.0))),
            "that is the straight distance from c(0) to c(t); integrate the speed |c′|.",
        ),
    ]
    return run_check(
        "partial_length",
        student,
        cases,
        mistakes,
        signature="partial_length(segment, t)",
        idea="change the variable of ∫₀ᵗ |c′(τ)| dτ so that τ runs over [0, t] while x runs "
        "over [-1, 1]; both the nodes and the weights change.",
        formula="x, w = np.polynomial.legendre.leggauss(10); τ = t (x + 1) / 2; the length is "
        "Σ (t / 2) w_j |c′(τ_j)|.",
        rtol=1e-8,
        atol=1e-10,
    )


def _parameter(segment, s, steps: int = 50) -> float:
    """Newton's method on s(t) = s, started at t = s / L, as the lesson describes."""
    t = s / _length_to(segment, 1.0)
    for _ in range(steps):
        step = (_length_to(segment, t) - s) / np.linalg.norm(segment.derivative(t))
        t = float(np.clip(t - step, 0.0, 1.0))
        if abs(step) < 1e-14:
            break
    return t


def _newton_steps(segment, s, steps):
    t = s / _length_to(segment, 1.0)
    for _ in range(steps):
        t -= (_length_to(segment, t) - s) / np.linalg.norm(segment.derivative(t))
    return t


def _chord_parameter(segment, s):
    """The t where the straight distance from c(0) reaches s (bisection)."""
    low, high = 0.0, 1.0
    for _ in range(60):
        middle = (low + high) / 2
        if np.linalg.norm(segment(middle) - segment(0.0)) < s:
            low = middle
        else:
            high = middle
    return (low + high) / 2


def check_parameter_at_length(student):
    """Check ``parameter_at_length(segment, s)``: the ``t`` at which ``s(t) = s``, by Newton.

    ``s(t)`` is the length from ``c(0)`` to ``c(t)`` (``partial_length``); ``ds/dt = |c′(t)|``.
    """
    arch = CubicHermite([0.0, 0.0], [4.0, 0.0], [3.0, 6.0], [3.0, -6.0])
    whole = _length_to(arch, 1.0)
    cases = [
        Case((arch, 0.0), 0.0, "s = 0 is the start"),
        Case((arch, 0.9 * whole), _parameter(arch, 0.9 * whole), "near the end"),
        Case((arch, 0.3 * whole), _parameter(arch, 0.3 * whole), "30 % of the way"),
    ]
    segments, rng = _tame_segments(54, 4)
    for c, fraction in zip(segments, rng.uniform(0.1, 0.9, 4), strict=True):
        s = float(fraction * _length_to(c, 1.0))
        cases.append(Case((c, s), _parameter(c, s)))
    mistakes = [
        Mistake(
            lambda c, s: _newton_steps(c, s, 0),
            "that is the first guess t = s / L, exact only at constant speed; improve it with "
            "Newton steps.",
        ),
        Mistake(
            lambda c, s: _newton_steps(c, s, 1),
            "one Newton step gets close but not there: repeat until the step is negligible.",
        ),
        Mistake(
            lambda c, s: s,
            "s is a length and t a parameter in [0, 1]: solve s(t) = s for t.",
        ),
        Mistake(
            _chord_parameter,
            "you matched the straight distance |c(t) − c(0)|; s(t) is the length along the curve.",
        ),
    ]
    return run_check(
        "parameter_at_length",
        student,
        cases,
        mistakes,
        signature="parameter_at_length(segment, s)",
        idea="start from a guess for t and improve it: the error s(t) − s, divided by the "
        "rate ds/dt = |c′(t)|, tells how far t is off.",
        formula="Newton's method: from t = s / s(1), repeat t ← t − (s(t) − s) / |c′(t)| "
        "with your partial_length as s(t), until the step is below 1e-12.",
        rtol=1e-7,
        atol=1e-9,
    )
