"""Checks for the exercises of lesson 06, *C² curves*.

Each exercise asks for something the lesson sets up but leaves to the student to derive or
to make fast, and the expected values come from the core wherever it computes them:
``thomas`` (elimination in ``O(n)``) from :func:`splinelab.solve_tridiagonal`;
``not_a_knot_tangents`` (the end rows derived from ``c‴``) from
:class:`splinelab.CubicSpline` (``_not_a_knot``); ``chord_natural_tangents`` (the natural
spline in chord-length parameters, whose rows the lesson derives) from its rows solved by
:func:`splinelab.solve_tridiagonal` (``_chord_natural``); ``interpolating_control_points``
(the uniform cubic B-spline through the points) from the natural spline's Bézier points
(``_interpolating``), since the two curves are one; ``cubic_arc`` (a cubic through the
arc's midpoint) from a bisection on :class:`splinelab.BezierCurve` (``_cubic_arc``). The
lecturer's ``splinelab_course.references.c2`` holds the student-style solutions that
``ex.solution`` shows, not a second reference. ``_tridiagonal_cases`` builds inputs; the
switches of ``_thomas``, ``_not_a_knot_rows``, ``_chord_rows`` and ``_arc_points`` build
wrong answers.
"""

from __future__ import annotations

import numpy as np

from ..bezier import BezierCurve
from ..cubic_spline import CubicSpline, solve_tridiagonal
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "06_c2_splines"

__all__ = [
    "check_thomas",
    "check_not_a_knot_tangents",
    "check_chord_natural_tangents",
    "check_interpolating_control_points",
    "check_cubic_arc",
]


# -- exercise 1: the Thomas algorithm ------------------------------------------------------------


def _thomas(a, b, c, d, *, swap=False, keep_rhs=False, no_upper=False, shift=False):
    """Forward elimination and back substitution, with typical slips switchable."""
    a, b, c = (np.asarray(x, float) for x in (a, b, c))
    if swap:  # upper passed where lower belongs, and lower where upper does
        a, c = c, a
    if shift:  # row i takes lower[i - 1], as if lower had n - 1 entries
        a = np.roll(a, -1)
        a[-1] = 0.0
    d = np.array(d, float)
    b = b.copy()
    n = b.shape[0]
    for i in range(1, n):
        w = a[i] / b[i - 1]
        b[i] -= w * c[i - 1]
        if not keep_rhs:
            d[i] = d[i] - w * d[i - 1]
    x = np.empty_like(d)
    x[-1] = d[-1] / b[-1]
    for i in range(n - 2, -1, -1):
        x[i] = d[i] / b[i] if no_upper else (d[i] - c[i] * x[i + 1]) / b[i]
    return x


def _tridiagonal_cases(seed: int) -> list[Case]:
    rng = np.random.default_rng(seed)
    spline = CubicSpline(np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1.5], [7, 0]], float))
    system = spline.system()
    rows = [
        (system.lower, system.diagonal, system.upper, system.rhs, "the natural spline's system"),
        ([0.0], [2.0], [0.0], [3.0], "one unknown"),
        ([0.0, 1.0], [4.0, 3.0], [2.0, 0.0], [[1.0, 2.0], [5.0, -1.0]], "two unknowns"),
    ]
    for n in (5, 8, 12):  # diagonally dominant, not symmetric
        a, c = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
        a[0] = c[-1] = 0.0
        b = np.abs(a) + np.abs(c) + rng.uniform(0.5, 2.0, n)
        b *= rng.choice([-1.0, 1.0], n)
        d = rng.normal(size=(n, 2)) if n != 8 else rng.normal(size=n)
        rows.append((a, b, c, d, "one right-hand side" if n == 8 else ""))
    n = 400  # large: the dense matrix would have 160 000 entries
    a, c = np.ones(n), np.ones(n)
    a[0] = c[-1] = 0.0
    rows.append((a, np.full(n, 4.0), c, rng.normal(size=(n, 2)), "400 unknowns"))
    return [
        Case(tuple(np.array(x, float) for x in (a, b, c, d)), solve_tridiagonal(a, b, c, d), note)
        for a, b, c, d, note in rows
    ]


def check_thomas(student):
    """Check ``thomas(lower, diagonal, upper, rhs)``: ``x`` with row ``i`` of the system.

    Row ``i`` reads ``lower[i] x_{i-1} + diagonal[i] x_i + upper[i] x_{i+1} = rhs[i]``;
    ``lower[0]`` and ``upper[-1]`` are 0; ``rhs`` has shape ``(n,)`` or ``(n, k)`` and the
    answer has its shape.
    """
    dense = (
        "the exercise is the O(n) elimination itself: a dense solve costs O(n³) and ignores "
        "the zeros. Eliminate lower[i] row by row, then substitute back."
    )
    mistakes = [
        Mistake(
            lambda a, b, c, d: _thomas(a, b, c, d, keep_rhs=True),
            "subtracting a multiple of the row above changes the right-hand side too: "
            "do to rhs[i] what you do to the row.",
        ),
        Mistake(
            lambda a, b, c, d: _thomas(a, b, c, d, no_upper=True),
            "after the forward sweep every row still holds upper[i] x_{i+1}: the back "
            "substitution must subtract it, from the last row upwards.",
        ),
        Mistake(
            lambda a, b, c, d: _thomas(a, b, c, d, swap=True),
            "lower[i] multiplies x_{i-1}, the unknown before the diagonal, and upper[i] "
            "x_{i+1}: yours are the other way round.",
        ),
        Mistake(
            lambda a, b, c, d: _thomas(a, b, c, d, shift=True),
            "lower has n entries, one per row, with lower[0] = 0 unused: row i uses "
            "lower[i], not lower[i - 1].",
        ),
    ]
    return run_check(
        "thomas",
        student,
        _tridiagonal_cases(60),
        mistakes,
        signature="thomas(lower, diagonal, upper, rhs)",
        idea="go down the rows once: subtract the multiple of the row above that removes "
        "lower[i] (from the diagonal and from the right-hand side); the last row then has one "
        "unknown; go back up, each row giving one more.",
        formula="w = lower[i]/diagonal'[i-1]; diagonal'[i] = diagonal[i] - w upper[i-1]; "
        "rhs'[i] = rhs[i] - w rhs'[i-1]; then x[n-1] = rhs'[n-1]/diagonal'[n-1] and "
        "x[i] = (rhs'[i] - upper[i] x[i+1])/diagonal'[i].",
        forbid={
            "numpy.linalg.solve": dense,
            "splinelab.solve_tridiagonal": "that is splinelab's own O(n) solver; the exercise "
            "is to write the sweep yourself: eliminate lower[i] row by row, then substitute back.",
        },
    )


# -- exercise 2: the not-a-knot end rows -------------------------------------------------------


def _not_a_knot(points):
    return np.array(CubicSpline(points, "not-a-knot").tangents)


def _not_a_knot_rows(points, first=-2.0, last=2.0, natural_last=False):
    """The spline with the raw c‴ rows ``m_0 - m_2 = first (P_0 - 2P_1 + P_2)`` and
    ``m_{n-1} - m_{n-3} = last (P_{n-3} - 2P_{n-2} + P_{n-1})``, solved densely."""
    p = np.asarray(points, float)
    n = p.shape[0]
    A, rhs = np.zeros((n, n)), np.zeros_like(p)
    for i in range(1, n - 1):
        A[i, i - 1 : i + 2] = [1.0, 4.0, 1.0]
        rhs[i] = 3.0 * (p[i + 1] - p[i - 1])
    A[0, [0, 2]] = [1.0, -1.0]
    rhs[0] = first * (p[0] - 2 * p[1] + p[2])
    if natural_last:
        A[-1, -2:] = [1.0, 2.0]
        rhs[-1] = 3.0 * (p[-1] - p[-2])
    else:
        A[-1, [-3, -1]] = [-1.0, 1.0]
        rhs[-1] = last * (p[-3] - 2 * p[-2] + p[-1])
    return np.linalg.solve(A, rhs)


def check_not_a_knot_tangents(student):
    """Check ``not_a_knot_tangents(points)``: the tangents of the not-a-knot spline.

    ``n >= 4`` points; per unit of each segment's ``u``, shape ``(n, 2)``: the join rows of
    section 2 with ``c‴`` continuous at ``P_1`` and at ``P_{n-2}``.
    """
    rng = np.random.default_rng(61)
    cubic = np.polynomial.polynomial.polyval(
        np.linspace(0, 1, 6), np.array([[0, 0], [3, 1], [-3, 2], [1, -2]], float)
    ).T
    line = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, 1.0], [3.0, 1.5]])
    bump = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0], [3.0, 0.0], [4.0, 0.0]])
    cases = [
        Case((bump,), _not_a_knot(bump), "one bump, four segments"),
        Case((cubic,), _not_a_knot(cubic), "six points of one cubic at equal steps"),
        Case((line,), _not_a_knot(line), "four points on a line"),
    ]
    for _ in range(5):
        points = rng.normal(size=(int(rng.integers(4, 9)), 2))
        cases.append(Case((points,), _not_a_knot(points)))
    mistakes = [
        Mistake(
            lambda p: np.array(CubicSpline(p).tangents),
            "those are the natural spline's tangents (c'' = 0 at the ends); not-a-knot asks "
            "for c''' to be the same on both sides of P_1 and of P_{n-2}.",
        ),
        Mistake(
            lambda p: _not_a_knot_rows(p, first=2.0, last=-2.0),
            "a sign: c_i''' = 12 (P_i - P_{i+1}) + 6 m_i + 6 m_{i+1}; set c_0''' = c_1''' "
            "and collect the P's on the right carefully.",
        ),
        Mistake(
            lambda p: _not_a_knot_rows(p, first=-1.0, last=1.0),
            "the right-hand side is too small by a factor 2: H_0''' = 12 and H_2''' = 6, "
            "so dividing by 6 leaves 2 (P_0 - 2 P_1 + P_2).",
        ),
        Mistake(
            lambda p: _not_a_knot_rows(p, first=-2.0, last=-2.0),
            "the last row copies the first one's sign: at P_{n-2} the segment before is "
            "c_{n-3} and the one after c_{n-2}; derive that row afresh.",
        ),
        Mistake(
            lambda p: _not_a_knot_rows(p, natural_last=True),
            "both ends are not-a-knot: the last row comes from c''' at P_{n-2}, not from c'' = 0.",
        ),
    ]
    return run_check(
        "not_a_knot_tangents",
        student,
        cases,
        mistakes,
        signature="not_a_knot_tangents(points)",
        idea="differentiate the Hermite segment three times (H''' is a constant for each "
        "basis function), set c_0''' = c_1''' at P_1 and c_{n-3}''' = c_{n-2}''' at P_{n-2}; "
        "those two rows and the n - 2 join rows make the system.",
        formula="m_0 - m_2 = -2 (P_0 - 2 P_1 + P_2), m_{n-1} - m_{n-3} = 2 (P_{n-3} - "
        "2 P_{n-2} + P_{n-1}); with the row of P_1, m_0 + 2 m_1 = (-5 P_0 + 4 P_1 + P_2)/2 "
        "(likewise at the end).",
    )


# -- exercise 3: the natural spline in chord-length parameters ---------------------------------


def _chord_rows(points, *, square=True, swap=False, uniform_ends=False):
    """The lesson's rows for the knots t_i at the chord lengths, with slips switchable."""
    p = np.asarray(points, float)
    delta = np.diff(p, axis=0)
    h = np.linalg.norm(delta, axis=1)
    g = 1.0 / h
    power = h**2 if square else h
    n = p.shape[0]
    lower, diagonal, upper = np.zeros(n), np.zeros(n), np.zeros(n)
    rhs = np.zeros_like(p)
    before, after = (g[1:], g[:-1]) if swap else (g[:-1], g[1:])
    lower[1:-1], upper[1:-1] = before, after
    diagonal[1:-1] = 2.0 * (g[:-1] + g[1:])
    rhs[1:-1] = 3.0 * (delta[:-1] / power[:-1, None] + delta[1:] / power[1:, None])
    power = h**2  # the end rows, 2 m_0 + m_1 = 3 (P_1 - P_0)/h_0, are rarely the slip
    if uniform_ends:  # the rows of section 2, 2 m_0 + m_1 = 3 (P_1 - P_0)
        diagonal[0], upper[0], lower[-1], diagonal[-1] = 2.0, 1.0, 1.0, 2.0
        rhs[0], rhs[-1] = 3.0 * delta[0], 3.0 * delta[-1]
    else:  # c'' = 0 at both ends, each row divided by its h as the inner ones are
        diagonal[0], upper[0] = 2.0 * g[0], g[0]
        lower[-1], diagonal[-1] = g[-1], 2.0 * g[-1]
        rhs[0], rhs[-1] = 3.0 * delta[0] / power[0], 3.0 * delta[-1] / power[-1]
    return solve_tridiagonal(lower, diagonal, upper, rhs)


def _chord_natural(points):
    return _chord_rows(points)


def _chord_length(points):
    return float(np.linalg.norm(np.diff(np.asarray(points, float), axis=0), axis=1).sum())


def check_chord_natural_tangents(student):
    """Check ``chord_natural_tangents(points)``: ``dc/dt`` at the points, ``t`` the chord length.

    The knots are ``t_0 = 0``, ``t_{i+1} = t_i + |P_{i+1} - P_i|``; the spline is C² in
    ``t`` with ``c'' = 0`` at both ends; shape ``(n, 2)``.
    """
    rng = np.random.default_rng(62)
    uneven = np.array([[0.0, 0.0], [0.3, 0.2], [3.0, 2.0], [3.5, 1.8], [6.0, 0.0]])
    line = np.array([[0.0, 0.0], [0.5, 0.0], [2.0, 0.0], [2.5, 0.0], [6.0, 0.0]])
    even = np.array([[0.0, 0.0], [3.0, 4.0], [6.0, 0.0], [9.0, 4.0]])
    cases = [
        Case((uneven,), _chord_natural(uneven), "two short chords and two long ones"),
        Case((line,), _chord_natural(line), "on a line: t is the distance, |c'| = 1"),
        Case((even,), _chord_natural(even), "equal chords of length 5"),
        Case((uneven[:2],), _chord_natural(uneven[:2]), "two points"),
    ]
    for _ in range(5):
        points = np.cumsum(rng.normal(size=(int(rng.integers(3, 9)), 2)), axis=0)
        cases.append(Case((points,), _chord_natural(points)))
    mistakes = [
        Mistake(
            lambda p: np.array(CubicSpline(p).tangents),
            "those are the uniform rows of section 2, which give every segment the same "
            "share of the parameter; with chord-length knots each row weighs its two "
            "segments by their lengths h_{i-1} and h_i.",
        ),
        Mistake(
            lambda p: _chord_length(p) * _chord_natural(p),
            "the parameter is the chord length itself, not divided by the total: t_{n-1} is "
            "the sum of the chords, and dc/dt on a line has length 1.",
        ),
        Mistake(
            lambda p: _chord_rows(p, square=False),
            "c'' in t is d²c/du² divided by h², the square of the segment's length: the "
            "right-hand side has (P_{i+1} - P_i)/h_i², not /h_i.",
        ),
        Mistake(
            lambda p: _chord_rows(p, swap=True),
            "the lengths are crossed: m_{i-1} belongs to the segment before P_i, so its "
            "weight is 1/h_{i-1}, and m_{i+1}'s is 1/h_i.",
        ),
        Mistake(
            lambda p: _chord_rows(p, uniform_ends=True),
            "the end rows need the lengths too: c_0''(t_0) = 0 involves h_0 as every inner "
            "row involves its two lengths.",
        ),
    ]
    return run_check(
        "chord_natural_tangents",
        student,
        cases,
        mistakes,
        signature="chord_natural_tangents(points)",
        idea="segment i runs over t_i ≤ t ≤ t_{i+1}, u = (t - t_i)/h_i: its Hermite tangents "
        "are h_i m_i and h_i m_{i+1}, and c'' in t is d²c/du² / h_i². Write c'' = 0 at both "
        "ends, c'' equal at every inner point, and solve the tridiagonal system.",
        formula="rows m_{i-1}/h_{i-1} + 2 (1/h_{i-1} + 1/h_i) m_i + m_{i+1}/h_i = "
        "3 [(P_i - P_{i-1})/h_{i-1}² + (P_{i+1} - P_i)/h_i²]; ends 2 m_0 + m_1 = "
        "3 (P_1 - P_0)/h_0 and m_{n-2} + 2 m_{n-1} = 3 (P_{n-1} - P_{n-2})/h_{n-2}.",
    )


# -- exercise 4: the uniform cubic B-spline through the points ---------------------------------


def _interpolating(points):
    """D_{-1} … D_n from the natural spline's Bézier points (the two curves are one)."""
    p = np.asarray(points, float)
    m = np.array(CubicSpline(p).tangents)
    q1, q2 = p[:-1] + m[:-1] / 3, p[1:] - m[1:] / 3  # each segment's inner Bézier points
    inner = np.vstack([2 * q1 - q2, [2 * q2[-1] - q1[-1]]])  # D_0 … D_{n-1}
    return np.vstack([2 * inner[0] - inner[1], inner, 2 * inner[-1] - inner[-2]])


def _one_four_one(points, *, ends="natural"):
    """D_{-1} … D_n from all n + 2 rows at once: the joins and the chosen end rows."""
    p = np.asarray(points, float)
    n = p.shape[0]
    A, rhs = np.zeros((n + 2, n + 2)), np.zeros((n + 2, p.shape[1]))
    for i in range(n):
        A[i + 1, i : i + 3] = [1.0, 4.0, 1.0]
        rhs[i + 1] = 6.0 * p[i]
    if ends == "repeat":  # D_{-1} = D_0 and D_n = D_{n-1}
        A[0, :2], A[-1, -2:] = [1.0, -1.0], [-1.0, 1.0]
    elif ends == "pinned":  # D_0 = P_0 and D_{n-1} = P_{n-1}, then repeated
        A[0, :2], A[-1, -2:] = [1.0, -1.0], [-1.0, 1.0]
        A[1], A[-2] = 0.0, 0.0
        A[1, 1], A[-2, -2] = 1.0, 1.0
        rhs[1], rhs[-2] = p[0], p[-1]
    return np.linalg.solve(A, rhs)


def check_interpolating_control_points(student):
    """Check ``interpolating_control_points(points)``: ``D_{-1} … D_n``, shape ``(n + 2, 2)``.

    The uniform cubic B-spline on these control points passes through ``P_i`` at its
    ``i``-th join and has ``c'' = 0`` at both ends.
    """
    rng = np.random.default_rng(63)
    wave = np.array([[0, 0], [1, 1.6], [2, 0.6], [3, 2.2], [4, 1], [5, 2.4]], float)
    line = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, 1.0], [3.0, 1.5]])
    cases = [
        Case((wave,), _interpolating(wave), "a wave"),
        Case((line,), _interpolating(line), "evenly spaced on a line"),
        Case((wave[:3],), _interpolating(wave[:3]), "three points"),
        Case((wave[:2],), _interpolating(wave[:2]), "two points"),
    ]
    cases += [Case((p,), _interpolating(p)) for p in rng.normal(size=(4, 7, 2))]
    mistakes = [
        Mistake(
            lambda p: np.vstack([2 * p[0] - p[1], p, 2 * p[-1] - p[-2]]),
            "a B-spline on the data themselves misses them: the curve passes through "
            "(D_{i-1} + 4 D_i + D_{i+1})/6, not through D_i; solve for the D's.",
        ),
        Mistake(
            lambda p: _interpolating(p) / 6.0,
            "the join point is a weighted average, (D_{i-1} + 4 D_i + D_{i+1})/6: the "
            "weights sum to 1, so the right-hand side is 6 P_i.",
        ),
        Mistake(
            lambda p: _one_four_one(p, ends="repeat"),
            "repeating the end point is not a natural end: c'' at the start is proportional "
            "to D_{-1} - 2 D_0 + D_1, and it must be 0.",
        ),
        Mistake(
            lambda p: _one_four_one(p, ends="pinned"),
            "repeating the end point is not a natural end: c'' at the start is proportional "
            "to D_{-1} - 2 D_0 + D_1, and it must be 0.",
        ),
        Mistake(
            None,
            "return all n + 2 control points D_{-1}, D_0, …, D_n: the B-spline needs one "
            "more beyond each end to reach P_0 and P_{n-1}.",
            when=lambda answer, p: np.shape(answer) == np.shape(p),
        ),
    ]
    return run_check(
        "interpolating_control_points",
        student,
        cases,
        mistakes,
        signature="interpolating_control_points(points)",
        idea="the segment from P_i to P_{i+1} starts at q_0 = (D_{i-1} + 4 D_i + D_{i+1})/6 "
        "(section 7): one row per point. The two natural ends give two more rows; first see "
        "what they say about D_0 and D_{n-1}.",
        formula="D_{-1} - 2 D_0 + D_1 = 0 with (D_{-1} + 4 D_0 + D_1)/6 = P_0 gives D_0 = P_0 "
        "(likewise D_{n-1} = P_{n-1}); solve D_{i-1} + 4 D_i + D_{i+1} = 6 P_i for "
        "D_1 … D_{n-2}; then D_{-1} = 2 P_0 - D_1, D_n = 2 P_{n-1} - D_{n-2}.",
    )


# -- exercise 5: a cubic Bézier arc ------------------------------------------------------------


def _arc_points(theta, handle, *, forward=False):
    """Bézier points of the arc from (1, 0) to (cos θ, sin θ), handles of length ``handle``."""
    start, end = np.array([1.0, 0.0]), np.array([np.cos(theta), np.sin(theta)])
    leaving, arriving = np.array([0.0, 1.0]), np.array([-np.sin(theta), np.cos(theta)])
    back = end + handle * arriving if forward else end - handle * arriving
    return np.array([start, start + handle * leaving, back, end])


def _cubic_arc(theta):
    """The cubic whose c(½) lies on the unit circle, the handle found by bisection."""
    low, high = 0.0, 2.0
    for _ in range(80):  # |c(½)| grows with the handle length
        middle = (low + high) / 2
        radius = np.linalg.norm(BezierCurve(_arc_points(theta, middle))(0.5))
        low, high = (middle, high) if radius < 1.0 else (low, middle)
    return _arc_points(theta, (low + high) / 2)


def check_cubic_arc(student):
    """Check ``cubic_arc(theta)``: the four Bézier points of a cubic close to the unit arc.

    From ``(1, 0)`` to ``(cos θ, sin θ)``, counter-clockwise, ``0 < θ ≤ π``; the handles
    lie along the circle's tangents and ``c(½)`` is on the circle; shape ``(4, 2)``.
    """
    angles = [np.pi / 2, np.pi / 3, 2.0, np.pi, 0.4, 1.1]
    notes = ["a quarter circle", "60°", "", "a half circle", "a small arc", ""]
    cases = [
        Case((theta,), _cubic_arc(theta), note) for theta, note in zip(angles, notes, strict=True)
    ]
    mistakes = [
        Mistake(
            lambda t: _arc_points(t, 4 / 3 * np.tan(t / 2)),
            "the tangent that fixes the handle belongs to a quarter of the arc: by symmetry "
            "work with the half angle θ/2 between P_0 and c(½), and halve it once more.",
        ),
        Mistake(
            lambda t: _arc_points(t, np.tan(t / 4)),
            "c(½) = (P_0 + 3 P_1 + 3 P_2 + P_3)/8: the handles enter with weight 3/8 each; "
            "a factor is missing.",
        ),
        Mistake(
            lambda t: _arc_points(t, 0.5523),
            "0.5523 is the handle of a quarter circle only: the handle depends on θ.",
        ),
        Mistake(
            lambda t: _arc_points(t, 2 / 3 * np.tan(t / 2)),
            "that is the parabola of the quadratic arc with all weights 1, raised to degree "
            "3: its c(½) lies outside the circle. Choose the handle that puts c(½) on it.",
        ),
        Mistake(
            lambda t: _arc_points(t, 4 / 3 * np.tan(t / 4), forward=True),
            "P_2 lies behind P_3 along the tangent at the end: c'(1) = 3 (P_3 - P_2) points "
            "on along the circle.",
        ),
    ]
    return run_check(
        "cubic_arc",
        student,
        cases,
        mistakes,
        signature="cubic_arc(theta)",
        idea="put P_1 on the tangent at P_0 and P_2 on the tangent at P_3, both at the same "
        "distance h; by symmetry c(½) lies on the arc's bisector: require |c(½)| = 1 and "
        "solve for h.",
        formula="h = 4/3 · (1 - cos(θ/2))/sin(θ/2) = 4/3 · tan(θ/4); P_1 = (1, h), "
        "P_2 = (cos θ + h sin θ, sin θ - h cos θ).",
    )
