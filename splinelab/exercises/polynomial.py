"""Checks for the exercises of lesson 02, *Polynomial interpolation*.

The expected values come from the core: :func:`splinelab.vandermonde` (its derivative
rows of any order), :func:`splinelab.interpolate_polynomial` (of the unit points, for the
weights),
:func:`splinelab.polynomial_from_constraints` and :func:`splinelab.fit_polynomial` (their
``coefficients``). The lecturer's ``splinelab_course.references.polynomial`` holds the
student-style solutions that ``ex.solution`` shows; they do not grade.
"""

from __future__ import annotations

import math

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
    "check_cubic_weights",
    "check_derivative_row",
    "check_three_plus_one",
    "check_least_squares_cubic",
]


def check_cubic_weights(student):
    """Check ``cubic_weights(t)``: the weights ``w_i(t)`` with ``c(t) = Σ w_i(t) P_i``.

    ``c`` is the cubic through four points ``P_i`` at ``t_i = i/3``; the answer has shape
    ``(4,)``. The expected weights come from the core: the cubic through the four unit
    points ``e_0 … e_3`` of 4-space, :func:`splinelab.interpolate_polynomial` of the identity,
    has ``c(t) = Σ w_i(t) e_i = w(t)``.
    """
    rng = np.random.default_rng(21)
    weights = interpolate_polynomial(np.eye(4), extrapolate=True)
    fixed = [
        (0.0, "t = 0, the first node"),
        (1 / 3, "t = 1/3, a node"),
        (0.5, "half-way"),
        (0.2, "between the first two nodes"),
        (1.0, "t = 1, the last node"),
        (1.25, "t > 1: extrapolation"),
    ]
    cases = [Case((t,), weights(t), note) for t, note in fixed]
    cases += [Case((t,), weights(t)) for t in rng.uniform(-0.2, 1.2, 5)]
    nodes = np.arange(4) / 3
    A = vandermonde(nodes)

    def powers(t):
        return float(t) ** np.arange(4)

    def numerators(t):  # the Lagrange products without their denominators
        return np.array([np.prod([t - nodes[k] for k in range(4) if k != i]) for i in range(4)])

    mistakes = [
        Mistake(
            lambda t: np.linalg.solve(A, powers(t)),
            "you solved A w = T(t) with T(t) = [1, t, t², t³]: write c(t) = T(t) X with "
            "X = A⁻¹P and look at which side of A⁻¹ the row T(t) stands.",
            "w is the row T(t) A⁻¹: it solves Aᵀ w = T(t)ᵀ.",
        ),
        Mistake(
            powers,
            "that is the row of powers [1, t, t², t³]: it multiplies the coefficients X, "
            "not the points. The weights say how much of each point P_i is in c(t).",
        ),
        Mistake(
            lambda t: interpolate_polynomial(np.eye(4), np.arange(4) / 4, extrapolate=True)(t),
            "the nodes of four points are 0, 1/3, 2/3, 1 (t_i = i/3), not i/4.",
        ),
        Mistake(
            numerators,
            "each weight must be 1 at its own node: the product of (t − t_k) over k ≠ i "
            "vanishes at the other nodes, but at t_i it is not 1 yet. Divide by its value there.",
        ),
        Mistake(
            lambda t: weights(t)[::-1],
            "your weights run in reverse: w_0 belongs to P_0, which the cubic passes at t = 0.",
        ),
        Mistake(
            lambda t: np.array([1 - t, 0.0, 0.0, t]),
            "those are the lerp weights of the two end points; the cubic passes the inner "
            "points too, so they carry weight.",
        ),
    ]
    return run_check(
        "cubic_weights",
        student,
        cases,
        mistakes,
        signature="cubic_weights(t)",
        idea="c(t) = T(t) X with T(t) = [1, t, t², t³] and X solving A X = P: so c(t) is one "
        "row of numbers times P, whatever the points are. That row holds the weights.",
        formula="w(t) = T(t) A⁻¹ solves Aᵀ w = T(t)ᵀ: np.linalg.solve(A.T, t ** np.arange(4)) "
        "with A the Vandermonde matrix of 0, 1/3, 2/3, 1 (or the Lagrange form "
        "w_i = ∏_{k≠i} (t − t_k)/(t_i − t_k)).",
        forbid={
            "numpy.linalg.inv": "the lesson's rule is solve, never invert: the row T(t) A⁻¹ "
            "is the solution of the system Aᵀ w = T(t)ᵀ, which numpy solves directly; "
            "forming the inverse is slower and loses more digits when A is ill-conditioned."
        },
    )


def check_derivative_row(student):
    """Check ``derivative_row(t, degree, order)``: ``d^order/dt^order [1, t, …, t^degree]``.

    Entry ``j`` is ``j (j − 1) … (j − order + 1) t^(j − order)``, and 0 for ``j < order``
    (the first-derivative row ``[0, 1, 2t, 3t²]`` of the lesson is ``order = 1``). The
    expected rows come from :func:`splinelab.vandermonde` with ``derivative=order``.
    """
    rng = np.random.default_rng(22)
    fixed = [
        (0.5, 3, 1, "the lesson's first-derivative row at t = 1/2"),
        (0.5, 3, 2, "the second derivative of a cubic"),
        (0.0, 3, 2, "t = 0"),
        (1.0, 4, 3, "the third derivative of a quartic at t = 1"),
        (0.3, 3, 0, "order 0: the point row itself"),
        (0.7, 2, 3, "a quadratic differentiated three times"),
        (2.0, 5, 2, "t = 2, degree 5"),
    ]
    cases = [Case((t, n, k), vandermonde([t], n, derivative=k)[0], note) for t, n, k, note in fixed]
    for _ in range(4):
        t, n = float(rng.random()), int(rng.integers(2, 7))
        k = int(rng.integers(1, n + 1))
        cases.append(Case((t, n, k), vandermonde([t], n, derivative=k)[0]))

    def power_row(t, n, k, factor):  # factor(j) t^(j - k) for j >= k, else 0
        return np.array([factor(j) * float(t) ** (j - k) if j >= k else 0.0 for j in range(n + 1)])

    mistakes = [
        Mistake(
            lambda t, n, k: power_row(t, n, k, lambda j: float(j) ** k),
            "each differentiation brings down the power the term has *then*: t^j gives "
            "j t^(j−1), then j (j − 1) t^(j−2); you brought down j every time.",
            "entry j is j (j − 1) … (j − order + 1) t^(j − order) = j!/(j − order)! t^(j − order).",
        ),
        Mistake(
            lambda t, n, k: power_row(t, n, k, lambda j: float(j)),
            "the power dropped by `order`, but only one factor came down: every "
            "differentiation brings one down.",
        ),
        Mistake(
            lambda t, n, k: power_row(t, n, k, lambda j: float(math.comb(j, k))),
            "that is the binomial coefficient: the derivative keeps the whole falling product "
            "j (j − 1) …, with no division by order! (that division belongs to Taylor's "
            "coefficients).",
        ),
        Mistake(
            lambda t, n, k: vandermonde([t], n, derivative=1)[0],
            "that is the first derivative whatever the order: differentiate the row `order` times.",
        ),
        Mistake(
            lambda t, n, k: vandermonde([t], n, derivative=k)[0][k:],
            "keep the leading zeros: the powers below `order` differentiate to 0, and the "
            "row must still line up with a_0 … a_degree (degree + 1 entries).",
        ),
        Mistake(
            None,
            "at t = 0 an entry came out as 0·t^(negative power) = 0·∞ = nan: the terms with "
            "j < order are 0 on their own.",
            when=lambda answer, t, n, k: bool(np.isnan(answer).any()),
        ),
    ]
    return run_check(
        "derivative_row",
        student,
        cases,
        mistakes,
        signature="derivative_row(t, degree, order)",
        idea="differentiate one power t^j `order` times, by hand, and watch what comes down "
        "in front each time; a power below `order` runs out.",
        formula="entry j is j (j − 1) … (j − order + 1) t^(j − order) for j >= order (math.perm(j, "
        "order) is that product) and 0 for j < order, for j = 0 … degree.",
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
    derive = (
        "derive the normal equations and solve them yourself: the exercise is to find what "
        "this function computes (set the derivative of Σ |c(t_i) − P_i|² with respect to "
        "each coefficient to 0)."
    )
    return run_check(
        "least_squares_cubic",
        student,
        cases,
        mistakes,
        signature="least_squares_cubic(points)",
        idea="one row per point makes a tall system A X ≈ P that no cubic satisfies exactly; "
        "the error E = Σ_i |row_i X − P_i|² is a quadratic in the coefficients: at its "
        "minimum each partial derivative ∂E/∂a_j is 0. Write those four equations as one "
        "matrix equation.",
        formula="with t = np.linspace(0, 1, n), A = t[:, None] ** np.arange(4) (n × 4); "
        "∂E/∂X = 2 Aᵀ(A X − P) = 0 gives the normal equations AᵀA X = Aᵀ P: "
        "np.linalg.solve(A.T @ A, A.T @ points).",
        rtol=1e-8,
        atol=1e-8,
        forbid={
            "numpy.linalg.lstsq": derive,
            "scipy.linalg.lstsq": derive,
            "numpy.polyfit": derive,
            "numpy.polynomial.polynomial.polyfit": derive,
            "splinelab.fit_polynomial": derive,
        },
    )
