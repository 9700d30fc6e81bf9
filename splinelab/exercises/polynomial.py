"""Checks for the exercises of lesson 02, *Polynomial interpolation*.

The expected values come from the core: :func:`splinelab.vandermonde` (the matrix and its
derivative row), :func:`splinelab.interpolate_polynomial`,
:func:`splinelab.polynomial_from_constraints` and :func:`splinelab.fit_polynomial` (their
``coefficients``). The lecturer's ``splinelab_course.references.polynomial`` holds the
student-style solutions that ``ex.solution`` shows; they do not grade.
"""

from __future__ import annotations

import numpy as np

from ..polynomial import (
    fit_polynomial,
    interpolate_polynomial,
    polynomial_from_constraints,
    vandermonde,
)
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "02_polynomial"

__all__ = [
    "check_vandermonde_matrix",
    "check_cubic_coefficients",
    "check_derivative_row",
    "check_three_plus_one",
    "check_least_squares_cubic",
]


def check_vandermonde_matrix(student):
    """Check ``vandermonde_matrix(nodes)``: row i is ``[1, t_i, t_i², …, t_i^(n-1)]``."""
    rng = np.random.default_rng(20)
    cases = [
        Case((np.array([0.0, 1 / 3, 2 / 3, 1.0]),), None, "the cubic's nodes i/3"),
        Case((np.array([0.0, 0.5, 1.0]),), None, "three nodes"),
        Case((np.array([0.25]),), None, "a single node"),
    ]
    cases += [Case((np.sort(rng.random(int(rng.integers(2, 7)))),), None) for _ in range(4)]
    cases = [Case(c.args, vandermonde(*c.args), c.note) for c in cases]
    mistakes = [
        Mistake(
            lambda t: np.vander(t),
            "your columns run from the highest power down (np.vander's default); the lesson's "
            "rows start with t⁰ = 1 and go up.",
            "np.vander(nodes, increasing=True).",
        ),
        Mistake(
            lambda t: np.arange(len(t), dtype=float)[:, None] ** np.arange(len(t)),
            "you raised the row numbers i to the powers; row i holds the powers of the node t_i.",
        ),
        Mistake(
            lambda t: np.asarray(t, float)[:, None] * np.arange(len(t)),
            "entry (i, j) is t_i to the power j, not t_i times j.",
        ),
        Mistake(lambda t: vandermonde(t).T, "that is the transpose: one row per node."),
        Mistake(
            lambda t: np.asarray(t, float)[:, None] ** np.arange(1, len(t) + 1),
            "the first column is t⁰ = 1: the powers run 0, 1, …, n - 1.",
        ),
        Mistake(
            lambda t: np.asarray(t, float)[:, None] ** np.arange(len(t) - 1),
            "n nodes need n columns (powers 0 … n - 1) so that the matrix is square.",
        ),
    ]
    return run_check(
        "vandermonde_matrix",
        student,
        cases,
        mistakes,
        signature="vandermonde_matrix(nodes)",
        idea="one row per node, one column per power of t, and the first column is t⁰.",
        formula="entry (i, j) is t_i ** j for j = 0 … n - 1: np.vander(nodes, increasing=True).",
    )


def check_cubic_coefficients(student):
    """Check ``cubic_coefficients(points)``: ``[a_0; a_1; a_2; a_3]`` of the cubic through 4 points.

    The cubic passes ``P_i`` at ``t_i = i/3``; the answer has shape ``(4, 2)``, row j holding
    the coefficients of ``t^j`` for x and y.
    """
    rng = np.random.default_rng(21)
    line = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    arch = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 2.0], [3.0, 0.0]])
    cases = [
        Case((line,), interpolate_polynomial(line).coefficients, "points on a line"),
        Case((arch,), interpolate_polynomial(arch).coefficients),
    ]
    cases += [
        Case((p,), interpolate_polynomial(p).coefficients) for p in rng.normal(size=(4, 4, 2))
    ]
    mistakes = [
        Mistake(
            lambda p: np.linalg.solve(vandermonde(np.arange(4) / 4), np.asarray(p, float)),
            "the nodes of 4 points are 0, 1/3, 2/3, 1 (t_i = i / (n - 1)), not i / 4.",
        ),
        Mistake(
            lambda p: interpolate_polynomial(p).coefficients.T,
            "return one row per power of t: shape (4, 2), not (2, 4).",
        ),
        Mistake(
            lambda p: interpolate_polynomial(p).coefficients[::-1],
            "your rows run from a_3 down to a_0 (np.polyfit's order); the lesson's order is "
            "a_0, a_1, a_2, a_3.",
        ),
        Mistake(
            lambda p: vandermonde(np.arange(4) / 3) @ np.asarray(p, float),
            "you multiplied A by the points; the coefficients are what A must be multiplied "
            "by to give the points.",
            "X solves A X = P: np.linalg.solve(A, points).",
        ),
        Mistake(
            lambda p: np.linalg.solve(vandermonde(np.arange(4.0)), np.asarray(p, float)),
            "the nodes are t_i = i / 3 in [0, 1], not the indices 0, 1, 2, 3.",
        ),
    ]
    return run_check(
        "cubic_coefficients",
        student,
        cases,
        mistakes,
        signature="cubic_coefficients(points)",
        idea="the cubic must pass P_i at t_i = i/3: four equations, one per point, linear in "
        "the unknown coefficients.",
        formula="build A with rows [1, t_i, t_i², t_i³] at t_i = i/3 and solve A X = P: "
        "np.linalg.solve(A, points).",
        forbid={
            "numpy.linalg.inv": "the lesson's rule is solve, never invert: let numpy solve "
            "A X = P directly; forming the inverse is slower and loses more digits when A "
            "is ill-conditioned."
        },
        rtol=1e-7,
        atol=1e-8,
    )


def check_derivative_row(student):
    """Check ``derivative_row(t, degree)``: ``d/dt [1, t, …, t^degree]``.

    (The lecture's 3-entry row ``[1, 2t, 3t²]`` is the same without the leading 0.)
    """
    rng = np.random.default_rng(22)
    cases = [
        Case((0.5, 3), vandermonde([0.5], 3, derivative=1)[0], "the lecture's row at t = 1/2"),
        Case((0.0, 3), vandermonde([0.0], 3, derivative=1)[0], "t = 0"),
        Case((1.0, 3), vandermonde([1.0], 3, derivative=1)[0], "t = 1"),
        Case((0.3, 1), vandermonde([0.3], 1, derivative=1)[0], "a line"),
    ]
    for _ in range(4):
        t, degree = float(rng.random()), int(rng.integers(2, 7))
        cases.append(Case((t, degree), vandermonde([t], degree, derivative=1)[0]))
    mistakes = [
        Mistake(
            lambda t, n: vandermonde([t], n, derivative=1)[0][1:],
            "keep the leading 0: the derivative of the constant column belongs in the row, "
            "so that it lines up with a_0 … a_n (a full 4-column row is [0, 1, 2t, 3t²]).",
        ),
        Mistake(
            lambda t, n: np.concatenate([[0.0], float(t) ** np.arange(n)]),
            "your row drops each power by one, as it should; differentiate t³ by hand and "
            "compare the entry in front with yours.",
        ),
        Mistake(
            lambda t, n: np.arange(n + 1) * float(t) ** np.arange(n + 1),
            "d/dt t^j = j·t^(j-1): the power drops by one.",
        ),
        Mistake(
            lambda t, n: vandermonde([t], n - 1, derivative=1)[0],
            "a polynomial of degree n has n + 1 coefficients a_0 … a_n, so the row has "
            "degree + 1 entries.",
        ),
        Mistake(
            None,
            "at t = 0 the first entry came out as 0·t^(-1) = 0·∞ = nan: write the j = 0 "
            "entry as 0 on its own.",
            when=lambda answer, t, n: bool(np.isnan(answer).any()),
        ),
    ]
    return run_check(
        "derivative_row",
        student,
        cases,
        mistakes,
        signature="derivative_row(t, degree)",
        idea="differentiate each power t^j of the row [1, t, t², …] on its own.",
        formula="entry j is j·t^(j-1) (and 0 for j = 0), for j = 0 … degree.",
    )


# -- exercises 4 and 5: the 3 + 1 system, and the least-squares cubic -----------------------


def check_three_plus_one(student):
    """Check ``three_plus_one(points, velocity, s)``: the cubic with c(0), c(½), c(1) and c′(s).

    ``points`` are ``P_0, P_1, P_2`` (shape (3, 2)) at ``t = 0, ½, 1``, ``velocity`` is
    ``c′(s)``; the answer is ``X`` of shape (4, 2), row j the coefficients of ``t^j``.
    """
    rng = np.random.default_rng(23)
    arch = np.array([[0.0, 0.0], [2.0, 1.0], [4.0, 0.0]])
    cases = [
        Case((arch, np.array([1.0, -2.0]), 0.35), None, "s between two points"),
        Case((arch, np.array([2.0, 0.0]), 0.5), None, "the lesson's example, s = ½"),
        Case((arch, np.array([0.0, 0.0]), 0.5), None, "the curve pauses at P_1"),
        Case((arch, np.array([4.0, 4.0]), 0.0), None, "the velocity at the start"),
    ]
    for s in (0.1, 0.6, 0.95):  # away from the two values of s where the system is singular
        cases.append(Case((rng.normal(size=(3, 2)), rng.normal(size=2), s), None))
    cases = [
        Case(
            (p, v, s),
            polynomial_from_constraints(
                [(0.0, 0, p[0]), (0.5, 0, p[1]), (1.0, 0, p[2]), (s, 1, v)]
            ).coefficients,
            note,
        )
        for (p, v, s), note in ((c.args, c.note) for c in cases)
    ]

    def system(p, v, point_rows, slope_row):  # a wrong 4 × 4 system, solved
        rows = np.vstack([point_rows, slope_row])
        return np.linalg.solve(rows, np.vstack([np.asarray(p, float), np.asarray(v, float)]))

    def shifted(p, v, s):
        return system(p, v, vandermonde([0.0, 0.5, 1.0], 3), [1, 2 * s, 3 * s**2, 0])

    mistakes = [
        Mistake(
            shifted,
            "your derivative row is shifted by one column: a_0 does not appear in c′(t) (the "
            "derivative of the constant 1 is 0), so its entry in the row is 0.",
        ),
        Mistake(
            lambda p, v, s: system(p, v, vandermonde([0.0, 0.5, 1.0], 3), vandermonde([s], 3)),
            "the fourth row is a point row at s; a velocity needs the derivative of "
            "[1, t, t², t³] there.",
        ),
        Mistake(
            lambda p, v, s: system(
                p, v, vandermonde([0.0, 0.5, 1.0], 3), vandermonde([0.5], 3, derivative=1)
            ),
            "the derivative row must be taken at s, where the velocity is given, not at ½.",
        ),
        Mistake(
            lambda p, v, s: system(
                p, v, vandermonde([0, 1 / 3, 2 / 3], 3), vandermonde([s], 3, derivative=1)
            ),
            "the three points sit at t = 0, ½, 1 here, not at i/3.",
        ),
        Mistake(
            lambda p, v, s: np.linalg.solve(
                np.vstack(
                    [
                        vandermonde(np.array([0, 0.5, 0, 1]))[[0, 1]],
                        vandermonde([s], 3, derivative=1)[0],
                        vandermonde(np.array([1.0, 0, 0, 0]))[0],
                    ]
                ),
                np.vstack([np.asarray(p, float), np.asarray(v, float)]),
            ),
            "each row of the matrix goes with the row of the right-hand side beside it: keep "
            "the conditions and their values in the same order.",
        ),
        Mistake(
            lambda p, v, s: (
                system(p, v, vandermonde([0.0, 0.5, 1.0], 3), vandermonde([s], 3, derivative=1)).T
            ),
            "return one row per power of t: shape (4, 2).",
        ),
    ]
    return run_check(
        "three_plus_one",
        student,
        cases,
        mistakes,
        signature="three_plus_one(points, velocity, s)",
        idea="four conditions make four rows: a point row for each point and a derivative "
        "row for the velocity, each at its own t; then solve, never invert.",
        formula="A has the rows [1, t, t², t³] at t = 0, ½, 1 and, below them, the derivative row "
        "[0, 1, 2s, 3s²]; X = np.linalg.solve(A, np.vstack([points, velocity])).",
    )


def check_least_squares_cubic(student):
    """Check ``least_squares_cubic(points)``: the cubic that minimises ``Σ |c(t_i) − P_i|²``.

    The nodes are ``t_i = i/(n − 1)`` for ``n ≥ 4`` points; the answer has shape (4, 2).
    """
    rng = np.random.default_rng(24)
    five = np.array([[0, 0], [1, 2], [2, 1.5], [3, 2.5], [4, 0]], float)
    cases = [
        Case((five,), fit_polynomial(five, 3).coefficients, "the lesson's five points"),
        Case(
            (five[:4],),
            fit_polynomial(five[:4], 3).coefficients,
            "four points: the interpolating cubic",
        ),
    ]
    cases += [
        Case((p,), fit_polynomial(p, 3).coefficients)
        for p in (rng.normal(size=(n, 2)) for n in (6, 9, 5))
    ]
    mistakes = [
        Mistake(
            lambda p: np.linalg.solve(vandermonde(np.arange(4) / 3), np.asarray(p, float)[:4]),
            "that cubic interpolates the first four points and ignores the others; use all "
            "n rows of the (n × 4) system and minimise the residual.",
        ),
        Mistake(
            lambda p: fit_polynomial(p, 3).coefficients[::-1],
            "your rows run from t³ down to 1 (np.polyfit's order); the lesson's order is "
            "a_0, a_1, a_2, a_3.",
        ),
        Mistake(
            lambda p: fit_polynomial(p, 3, np.arange(len(p)) / len(p)).coefficients,
            "the nodes of n points are t_i = i/(n − 1): the last point sits at t = 1.",
        ),
        Mistake(
            lambda p: np.linalg.lstsq(vandermonde(np.arange(len(p)), 3), p, rcond=None)[0],
            "the nodes run over [0, 1], t_i = i/(n − 1), not 0, 1, 2, …",
        ),
        Mistake(
            lambda p: fit_polynomial(p, 3).coefficients.T,
            "return one row per power of t: shape (4, 2).",
        ),
    ]
    return run_check(
        "least_squares_cubic",
        student,
        cases,
        mistakes,
        signature="least_squares_cubic(points)",
        idea="one row per point makes a tall system A X ≈ P that no cubic satisfies exactly: "
        "find the X with the smallest residual.",
        formula="with t = np.linspace(0, 1, n), A = t[:, None] ** np.arange(4) (n × 4); X is "
        "np.linalg.lstsq(A, points, rcond=None)[0], the X that solves AᵀA X = Aᵀ P.",
        rtol=1e-8,
        atol=1e-8,
    )
