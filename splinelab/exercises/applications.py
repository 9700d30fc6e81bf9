"""Checks for the exercises of lesson 05, *Applications*.

Where the core computes the answer the expected values come from it: the speed jump at a
join from :func:`splinelab.catmull_rom`'s segments (``_join_ratio``), the highest degree a
Gauss-Legendre rule integrates exactly from numpy's ``leggauss`` tried on the powers of
``x`` (``_exact_degree``). The exercises that prescribe their own rule, which the core does
not use, are graded by it: 10-point Gauss-Legendre on ``[0, t]`` (``_length_to``) and
Newton's method on that partial length started at ``s / L`` (``_parameter``). Those
helpers are the one implementation that grades; the lecturer's
``splinelab_course.references.applications`` holds the student-style solutions that
``ex.solution`` shows, not a second reference. ``_tame_segments`` and ``_join_points``
only build test inputs, ``_newton_steps`` and ``_chord_parameter`` build wrong answers,
``_left_the_interval`` and ``_not_converged`` diagnose them.
"""

from __future__ import annotations

import numpy as np

from ..bezier import BezierCurve
from ..cardinal import catmull_rom
from ..hermite import CubicHermite
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "05_applications"

__all__ = [
    "check_exact_degree",
    "check_partial_length",
    "check_parameter_at_length",
    "check_join_speed_ratio",
]


# -- section 1: how far n Gauss-Legendre nodes reach -----------------------------------------


def _exact_degree(n: int) -> int:
    """The highest d such that ``leggauss(n)`` integrates 1, x, ..., x^d exactly on [-1, 1]."""
    x, w = np.polynomial.legendre.leggauss(n)
    degree = -1
    for k in range(2 * n + 3):
        exact = 2.0 / (k + 1) if k % 2 == 0 else 0.0
        if abs(float(np.sum(w * x**k)) - exact) > 1e-12:
            break
        degree = k
    return degree


def check_exact_degree(student):
    """Check ``exact_degree(n)``: the highest degree n-point Gauss-Legendre gets exactly."""
    rng = np.random.default_rng(50)
    cases = [Case((n,), float(_exact_degree(n)), "one node" if n == 1 else "") for n in (2, 1, 3)]
    cases += [Case((5,), float(_exact_degree(5)), "the rule of the question")]
    cases += [Case((10,), float(_exact_degree(10)), "the 10 nodes of sl.arc_length")]
    cases += [Case((int(n),), float(_exact_degree(int(n)))) for n in rng.integers(4, 16, 3)]
    mistakes = [
        Mistake(
            lambda n: float(n - 1),
            "that is what n nodes fixed in advance give (the polynomial through n values); "
            "Gauss chooses where the nodes go as well as their weights.",
        ),
        Mistake(
            lambda n: float(n),
            "the nodes are free numbers too, not only the weights: count both.",
        ),
        Mistake(
            lambda n: float(2 * n),
            "test your claim on p(x) = (x − x₁)²⋯(x − xₙ)², the product over the rule's own "
            "nodes, squared: what is its degree, what does the rule give for it, and what "
            "is its integral?",
        ),
        Mistake(
            lambda n: float(2 * n + 1),
            "a polynomial of degree d has d + 1 coefficients: compare that count with the "
            "free numbers of the rule.",
        ),
    ]
    return run_check(
        "exact_degree",
        student,
        cases,
        mistakes,
        signature="exact_degree(n)",
        idea="count the free numbers of the rule (n nodes and n weights) and the conditions "
        "that exactness for every polynomial of degree d imposes (one per power 1, x, …, x^d).",
        formula="2n free numbers match the 2n conditions of the powers x⁰ … x^(2n−1): "
        "degree 2n − 1. Degree 2n fails: (x − x₁)²⋯(x − xₙ)² > 0 has a positive integral "
        "and the rule gives 0.",
    )


# -- sections 1 and 2: the length up to t, and Newton's method inverting it -------------------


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


def _left_the_interval(answer, segment, s) -> bool:
    """Out of [0, 1], not finite, or stuck on an end while s is strictly inside (0, L)."""
    t = float(np.asarray(answer, float).ravel()[0]) if np.size(answer) == 1 else np.nan
    inside = 0.0 < s < _length_to(segment, 1.0)
    return bool(not 0.0 <= t <= 1.0 or (inside and t in (0.0, 1.0)))


def _not_converged(answer, segment, s) -> bool:
    """In [0, 1] and within 5 % of the whole length of the target, but not on it."""
    if np.size(answer) != 1:
        return False
    t = float(np.asarray(answer, float).ravel()[0])
    if not 0.0 < t < 1.0:
        return False
    return bool(abs(_length_to(segment, t) - s) < 0.05 * _length_to(segment, 1.0))


def check_parameter_at_length(student):
    """Check ``parameter_at_length(segment, s)``: the ``t`` at which ``s(t) = s``, by Newton.

    ``s(t)`` is the length from ``c(0)`` to ``c(t)`` (``partial_length``); the student derives
    the step from ``ds/dt = |c′(t)|``.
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
        Mistake(
            None,
            "your t is near the answer but not there: repeat the step until it is negligible "
            "(below 1e-12), not a fixed number of times.",
            when=_not_converged,
        ),
        Mistake(
            None,
            "your steps carried t out of [0, 1] (or onto an end): check the step's direction "
            "(t must grow while s(t) < s) and its size (a missing length turned into a "
            "change of parameter, through the derivative of s(t)).",
            when=_left_the_interval,
        ),
    ]
    return run_check(
        "parameter_at_length",
        student,
        cases,
        mistakes,
        signature="parameter_at_length(segment, s)",
        idea="Newton's method solves f(t) = 0 by following the tangent of f; here "
        "f(t) = s(t) − s, and s(t) is the integral of the speed up to t: what is its "
        "derivative?",
        formula="ds/dt = |c′(t)| (the integral's upper limit), so from t = s / s(1) repeat "
        "t ← t − (s(t) − s) / |c′(t)| with your partial_length as s(t), until the step is "
        "below 1e-12.",
        rtol=1e-7,
        atol=1e-9,
    )


# -- section 5: the speed jump at a join of a non-uniform Catmull-Rom spline -----------------


def _join_ratio(points, alpha) -> float:
    """|c′| leaving P₁ over |c′| arriving there, from the core's spline through P₀, P₁, P₂.

    The end control points before P₀ and after P₂ are set apart from the three points; the
    ratio does not depend on them (the claim the exercise derives).
    """
    P = np.asarray(points, float)
    ends = [P[0] + 0.5 * (P[0] - P[2]), P[2] + 0.5 * (P[2] - P[0])]
    spline = catmull_rom(np.vstack([ends[0], P, ends[1]]), alpha=alpha)
    arriving = np.linalg.norm(spline.segment(0).derivative(1.0))
    leaving = np.linalg.norm(spline.segment(1).derivative(0.0))
    return float(leaving / arriving)


def _join_points(rng, dimension: int):
    """Three points whose two legs differ in length by a factor between 2 and 6."""
    first = rng.uniform(0.4, 1.5)
    legs = [first, first * rng.uniform(2.0, 6.0)]
    if rng.random() < 0.5:
        legs.reverse()
    directions = rng.normal(size=(2, dimension))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    start = rng.normal(size=dimension)
    middle = start + legs[0] * directions[0]
    return np.array([start, middle, middle + legs[1] * directions[1]])


def check_join_speed_ratio(student):
    """Check ``join_speed_ratio(points, alpha)``: the speed jump at P₁ in the figures' ``t``."""
    rng = np.random.default_rng(55)
    bend = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 4.0]])  # legs of length 1 and 4
    cases = [
        Case((bend, 0.0), _join_ratio(bend, 0.0), "uniform"),
        Case((bend, 1.0), _join_ratio(bend, 1.0), "chordal, legs 1 and 4"),
        Case((bend, 0.5), _join_ratio(bend, 0.5), "centripetal, legs 1 and 4"),
    ]
    for alpha, dimension in ((0.5, 2), (1.0, 3), (0.25, 2), (0.75, 3)):
        points = _join_points(rng, dimension)
        cases.append(Case((points, alpha), _join_ratio(points, alpha)))

    def legs(p):
        return np.linalg.norm(np.diff(np.asarray(p, float), axis=0), axis=1)

    mistakes = [
        Mistake(
            lambda p, a: 1.0,
            "in its own knot parameter the spline is C¹, but the figures give every segment "
            "the same share of t: how does the velocity change when a segment's knot "
            "interval is squeezed onto it?",
        ),
        Mistake(
            lambda p, a: float((legs(p)[0] / legs(p)[1]) ** a),
            "that is upside down: the speed leaving P₁ divided by the speed arriving there.",
        ),
        Mistake(
            lambda p, a: float(legs(p)[1] / legs(p)[0]),
            "that is the chordal ratio whatever alpha is: a knot interval is the distance "
            "raised to alpha.",
        ),
        Mistake(
            lambda p, a: float((legs(p)[1] / legs(p)[0]) ** (2 * a)),
            "a distance is the square root of the sum of squares: raise the distance, not "
            "its square, to alpha.",
        ),
        Mistake(
            lambda p, a: float((legs(p)[0] ** a + legs(p)[1] ** a) / legs(p)[0] ** a),
            "that is a ratio of knot values t₂ / t₁; the speeds depend on the knot "
            "intervals, the differences of neighbouring knots.",
        ),
    ]
    return run_check(
        "join_speed_ratio",
        student,
        cases,
        mistakes,
        signature="join_speed_ratio(points, alpha)",
        idea="write segment i in the figures' parameter as c(u) = C(tᵢ + u·(tᵢ₊₁ − tᵢ)) with "
        "C the spline in its knot parameter, and differentiate by the chain rule; C′ is the "
        "same on both sides of the join.",
        formula="|dc/du| = (tᵢ₊₁ − tᵢ)·|C′|, so the ratio is (t₂ − t₁)/(t₁ − t₀) = "
        "(|P₂ − P₁| / |P₁ − P₀|)^α.",
        rtol=1e-8,
        atol=1e-10,
    )
