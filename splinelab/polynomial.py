"""One polynomial through all the points: Vandermonde systems, constraints, least squares.

A polynomial curve of degree ``N - 1`` in monomial form, one coordinate per column::

    c(t) = a_0 + a_1 t + a_2 t² + … + a_{N-1} t^{N-1}      (a_j ∈ R^d)

Interpolating ``N`` points at nodes ``t_i`` means solving the Vandermonde system
``A X = P`` with rows ``A_i = [1, t_i, t_i², …]``: solve it, never invert ``A``.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterable
from typing import Any

import numpy as np
import numpy.typing as npt

from ._validation import (
    _as_float_array,
    as_choice,
    as_flag,
    as_int,
    as_nodes,
    as_parameter,
    as_points,
    as_real,
    as_vector,
    check_finite_result,
    owned,
    read_only,
)
from .curve import Curve, PolynomialCurve, power_basis

__all__ = [
    "IllConditionedWarning",
    "vandermonde",
    "chebyshev_nodes",
    "PolynomialCurve",
    "BarycentricPolynomial",
    "interpolate_polynomial",
    "polynomial_from_constraints",
    "fit_polynomial",
    "condition_note",
]

#: Above this condition number fewer than about 6 of the ~16 digits of the coefficients
#: can be trusted (relative error ≈ cond · 2.2e-16).
UNRELIABLE_CONDITION = 1e10


#: Above this condition number the system is singular to working precision: the solution
#: would have no correct digit at all (cond · eps ≳ 1).
_SINGULAR_CONDITION = 1.0 / np.finfo(float).eps


class IllConditionedWarning(UserWarning):
    """The linear system is so ill-conditioned that its solution has lost most digits."""


def vandermonde(nodes: npt.ArrayLike, degree: int | None = None, derivative: int = 0) -> np.ndarray:
    """The matrix whose row ``i`` is ``[1, t_i, t_i², …, t_i^degree]`` or its derivative.

    With ``derivative = k`` the row holds ``d^k/dt^k t^j = j!/(j-k)! t^(j-k)`` (zero for
    ``j < k``); e.g. the cubic's first-derivative row is ``[0, 1, 2t, 3t²]``.

    Parameters
    ----------
    nodes : array_like, shape ``(m,)`` or a number
        Parameter values, any finite reals.
    degree : int, optional
        The highest power; default ``m - 1`` (a square matrix).
    derivative : int, default 0
        The order ``k`` of the derivative of every row.

    Returns
    -------
    ndarray, shape ``(m, degree + 1)``

    Raises
    ------
    ValueError
        If ``nodes`` is not finite and 1-D, ``degree`` or ``derivative`` is negative, or
        an entry overflows a float (e.g. ``t^degree`` for a huge ``t``).
    TypeError
        If an argument is not of the expected type.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.vandermonde([0, 0.5, 1])
    array([[1.  , 0.  , 0.  ],
           [1.  , 0.5 , 0.25],
           [1.  , 1.  , 1.  ]])
    >>> sl.vandermonde([0.5], degree=3, derivative=1)
    array([[0.  , 1.  , 1.  , 0.75]])
    """
    t = _as_float_array(nodes, "nodes")
    if t.ndim == 0:
        t = t.reshape(1)
    if t.ndim != 1:
        raise ValueError(f"nodes must be a 1-D array of parameter values, got shape {t.shape}")
    if not np.isfinite(t).all():
        raise ValueError(f"nodes must be finite, got {float(t[~np.isfinite(t)][0])!r}")
    if degree is None:
        if t.size == 0:
            raise ValueError("nodes must hold at least one value when degree is not given")
        degree = t.size - 1
    degree = as_int(degree, "degree", minimum=0)
    derivative = as_int(derivative, "derivative", minimum=0)
    matrix = power_basis(degree, t, derivative)
    return check_finite_result(
        matrix,
        f"vandermonde(nodes, degree={degree}, derivative={derivative})",
        "lower the degree or the derivative order, or keep the nodes near [0, 1]",
    )


def chebyshev_nodes(n: int, kind: int = 2) -> np.ndarray:
    """``n`` Chebyshev nodes on ``[0, 1]``, ascending.

    ``kind=2`` (default): the Chebyshev–Lobatto points ``(1 - cos(π i/(n-1))) / 2``, which
    include both ends, so the curve still starts at ``P_0`` and ends at ``P_{n-1}``.
    ``kind=1``: the roots of ``T_n``, ``(1 - cos(π (2i+1)/(2n))) / 2``, inside ``(0, 1)``.
    Both cluster towards the ends and tame Runge's phenomenon.

    Parameters
    ----------
    n : int
        How many nodes (at least 2 for ``kind=2``, 1 for ``kind=1``).
    kind : {2, 1}, default 2

    Returns
    -------
    ndarray, shape ``(n,)``

    Raises
    ------
    ValueError
        If ``n`` is too small or ``kind`` is not 1 or 2.
    TypeError
        If ``n`` or ``kind`` is not an integer.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.chebyshev_nodes(5)
    array([0.        , 0.14644661, 0.5       , 0.85355339, 1.        ])
    """
    kind = as_int(kind, "kind")
    as_choice(kind, "kind", (1, 2))
    n = as_int(n, "n", minimum=2 if kind == 2 else 1)
    if kind == 2:
        # sin of a symmetric angle keeps the nodes exactly symmetric about 1/2
        angle = np.pi * (2 * np.arange(n) - (n - 1)) / (2 * (n - 1))
    else:
        angle = np.pi * (2 * np.arange(n) - (n - 1)) / (2 * n)
    return (1.0 + np.sin(angle)) / 2.0


def _condition_number(matrix: np.ndarray) -> float:
    singular = np.linalg.svd(matrix, compute_uv=False)
    return float(singular[0] / singular[-1]) if singular[-1] > 0 else math.inf


def condition_note(condition: float) -> str:
    """What a condition number says of the digits of a solution, in words.

    Parameters
    ----------
    condition : float
        The condition number of a linear system (``inf`` for a singular one).

    Returns
    -------
    str
        ``"the condition number is C, so only about D digits of the coefficients can be
        trusted"``, with ``D = 16 - log10(C)`` rounded down (at least 0): the relative
        error of the solution is about ``C`` times the machine epsilon ``2.2e-16``. The
        text of :class:`IllConditionedWarning`.

    Raises
    ------
    TypeError
        If ``condition`` is not a real number.
    ValueError
        If ``condition`` is below 1 or NaN (a condition number is at least 1).

    Examples
    --------
    >>> condition_note(3.0e12)
    'the condition number is 3.00e+12, so only about 3 digits of the coefficients can be trusted'
    """
    if condition != math.inf:
        condition = as_real(condition, "condition")
    if not condition >= 1.0:
        raise ValueError(f"condition must be a condition number (at least 1), got {condition!r}")
    digits = max(0, int(16 - math.log10(condition))) if math.isfinite(condition) else 0
    return (
        f"the condition number is {condition:.2e}, so only about {digits} digits of the "
        "coefficients can be trusted"
    )


def _warn_if_unreliable(condition: float, what: str) -> None:
    if condition > UNRELIABLE_CONDITION:
        warnings.warn(
            f"{what}: {condition_note(condition)}; use Chebyshev nodes, fewer points or "
            'method="barycentric"',
            IllConditionedWarning,
            stacklevel=3,
        )


def _barycentric_weights(nodes: np.ndarray) -> np.ndarray:
    """``w_j = 1 / Π_{k≠j} (t_j - t_k)``, scaled by a common factor (it cancels)."""
    # Differences times 4 (the capacity of an interval of length 1 is 1/4) keep the
    # products near 1 instead of underflowing for many nodes.
    difference = 4.0 * (nodes[:, None] - nodes[None, :])
    np.fill_diagonal(difference, 1.0)
    sign = np.prod(np.sign(difference), axis=1)
    log_magnitude = np.log(np.abs(difference)).sum(axis=1)
    return sign * np.exp(log_magnitude.min() - log_magnitude)  # largest |w_j| is 1


class BarycentricPolynomial(Curve):
    """The interpolating polynomial evaluated in barycentric form (numerically stable).

    The same polynomial as the Vandermonde solution, without its coefficients::

        c(t) = Σ_j (w_j / (t - t_j)) P_j  /  Σ_j w_j / (t - t_j),
        w_j = 1 / Π_{k≠j} (t_j - t_k)

    Derivatives use the differentiation matrix ``D_ij = (w_j / w_i) / (t_i - t_j)``
    (``D_ii = -Σ_{j≠i} D_ij``): ``D P`` are the derivative's values at the nodes, and the
    derivative, a polynomial of lower degree, is their barycentric interpolant.

    Parameters
    ----------
    points : array_like, shape ``(N, d)``
        The points to pass through.
    nodes : array_like, shape ``(N,)``, optional
        Distinct parameter values in ``[0, 1]``; default ``t_i = i / (N - 1)``.
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]``.

    Raises
    ------
    ValueError
        If ``points`` is not a finite ``(N, d)`` array, or ``nodes`` are not distinct,
        finite values in ``[0, 1]``, one per point.
    TypeError
        If an argument is not of the expected type.

    Examples
    --------
    >>> import splinelab as sl
    >>> curve = sl.BarycentricPolynomial([[0, 0], [1, 1], [2, 0]])
    >>> curve(0.25)
    array([0.5 , 0.75])
    """

    def __init__(
        self,
        points: npt.ArrayLike,
        nodes: npt.ArrayLike | None = None,
        *,
        extrapolate: bool = False,
    ):
        self._points = owned(as_points(points, minimum=1, needs="BarycentricPolynomial"))
        n = self._points.shape[0]
        if nodes is None:
            nodes = np.linspace(0.0, 1.0, n) if n > 1 else np.array([0.0])
        self._nodes = owned(as_nodes(nodes, count=n))
        self._weights = owned(_barycentric_weights(self._nodes))
        self.degree = n - 1
        self._dimension = self._points.shape[1]
        self._extrapolate = as_flag(extrapolate, "extrapolate")
        self._values = {0: self._points}
        self._condition_number: float | None = None

    @property
    def points(self) -> np.ndarray:
        """The points ``P_i`` the polynomial passes through (read-only)."""
        return self._points

    @property
    def nodes(self) -> np.ndarray:
        """The parameter values ``t_i`` with ``c(t_i) = P_i`` (read-only)."""
        return self._nodes

    @property
    def weights(self) -> np.ndarray:
        """The barycentric weights ``w_j``, scaled so that the largest ``|w_j|`` is 1."""
        return self._weights

    @property
    def condition_number(self) -> float:
        """Condition number of the Vandermonde matrix of the nodes (which this form avoids)."""
        if self._condition_number is None:
            self._condition_number = _condition_number(vandermonde(self._nodes))
        return self._condition_number

    @property
    def coefficients(self) -> np.ndarray:
        """Coefficients ``a_0 …`` solved from the Vandermonde system (can be inaccurate)."""
        return read_only(np.linalg.solve(vandermonde(self._nodes), self._points))

    def _node_values(self, order: int) -> np.ndarray:
        """The ``order``-th derivative's values at the nodes: ``D^order P`` (cached)."""
        values = self._values.get(order)
        if values is None:
            nodes, weights = self._nodes, self._weights
            difference = nodes[:, None] - nodes[None, :]
            np.fill_diagonal(difference, 1.0)
            matrix = (weights[None, :] / weights[:, None]) / difference
            np.fill_diagonal(matrix, 0.0)
            np.fill_diagonal(matrix, -matrix.sum(axis=1))
            known = max(k for k in self._values if k < order)
            values = self._values[known]
            with np.errstate(over="ignore", invalid="ignore"):  # Curve reports overflow
                for k in range(known + 1, order + 1):  # a loop: no recursion limit
                    values = matrix @ values
                    self._values[k] = values
        return values

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        if order > self.degree:
            return np.zeros((t.shape[0], self.dimension))
        values = self._node_values(order)
        difference = t[:, None] - self._nodes[None, :]
        exact = difference == 0.0
        hit_rows = exact.any(axis=1)
        difference[exact] = 1.0
        # Scale each row by its smallest |t - t_j| (it cancels): no overflow for t within
        # a subnormal distance of a node. Rows that hit a node are overwritten below.
        nearest = np.abs(difference).min(axis=1, keepdims=True)
        kernel = self._weights * (nearest / difference)
        with np.errstate(divide="ignore", invalid="ignore"):
            out = (kernel @ values) / kernel.sum(axis=1, keepdims=True)
        if hit_rows.any():  # at a node the formula is 0/0: take the node's value
            rows, columns = np.nonzero(exact)
            out[rows] = values[columns]
        return out

    def __repr__(self) -> str:
        return f"BarycentricPolynomial(degree={self.degree}, dimension={self._dimension})"


def interpolate_polynomial(
    points: npt.ArrayLike,
    nodes: npt.ArrayLike | None = None,
    method: str = "vandermonde",
    *,
    extrapolate: bool = False,
) -> PolynomialCurve | BarycentricPolynomial:
    """The polynomial of degree ``N - 1`` through ``N`` points, ``c(t_i) = P_i``.

    Default nodes ``t_i = i / (N - 1)`` (the lecture's). ``method="vandermonde"`` solves
    ``A X = P`` with ``A_i = [1, t_i, …, t_i^{N-1}]`` and returns a :class:`PolynomialCurve`
    holding ``X`` (its ``condition_number`` is ``cond(A)``; an
    :class:`IllConditionedWarning` says when it makes the coefficients unreliable).
    ``method="barycentric"`` returns a :class:`BarycentricPolynomial`: the same polynomial,
    evaluated stably.

    Parameters
    ----------
    points : array_like, shape ``(N, d)``
    nodes : array_like, shape ``(N,)``, optional
        Distinct parameter values in ``[0, 1]``, one per point.
    method : {"vandermonde", "barycentric"}, default "vandermonde"
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]``.

    Returns
    -------
    PolynomialCurve or BarycentricPolynomial
        With its ``nodes`` and ``condition_number``.

    Raises
    ------
    ValueError
        If ``points`` is not a finite ``(N, d)`` array, the nodes are not distinct values
        in ``[0, 1]`` (one per point), or ``method`` is unknown.
    TypeError
        If an argument has the wrong type.

    Warns
    -----
    IllConditionedWarning
        If ``cond(A) > 1e10`` (fewer than about 6 digits of the coefficients are right).

    Examples
    --------
    >>> import splinelab as sl
    >>> curve = sl.interpolate_polynomial([[0, 0], [1, 1], [2, 0]])
    >>> curve.coefficients.round(12) + 0.0  # c(t) = (2t, 4t - 4t²)
    array([[ 0.,  0.],
           [ 2.,  4.],
           [ 0., -4.]])
    >>> curve.nodes
    array([0. , 0.5, 1. ])
    """
    method = as_choice(method, "method", ("vandermonde", "barycentric"))
    points = as_points(points, minimum=1, needs="interpolate_polynomial")
    n = points.shape[0]
    if nodes is None:
        nodes = np.linspace(0.0, 1.0, n) if n > 1 else np.array([0.0])
    nodes = as_nodes(nodes, count=n)
    if method == "barycentric":
        return BarycentricPolynomial(points, nodes, extrapolate=extrapolate)
    matrix = vandermonde(nodes)
    condition = _condition_number(matrix)
    _warn_if_unreliable(condition, f"interpolating {n} points with a degree-{n - 1} polynomial")
    return PolynomialCurve(
        np.linalg.solve(matrix, points),
        extrapolate=extrapolate,
        nodes=nodes,
        condition_number=condition,
    )


def _parse_constraint(
    index: int, constraint: Any, dimension: int | None
) -> tuple[float, int, np.ndarray]:
    name = f"constraints[{index}]"
    try:
        t, order, value = constraint
    except (TypeError, ValueError):
        raise ValueError(
            f"{name} must be a triple (t, order, value), e.g. (0.5, 1, [1.0, 0.0]), "
            f"got {constraint!r}"
        ) from None
    t_array, _ = as_parameter(t, name=f"{name} t")
    if t_array.size != 1:
        raise ValueError(f"{name} t must be a single parameter value, got {t_array.size} values")
    (t,) = t_array
    order = as_int(order, f"{name} order", minimum=0)
    value = as_vector(value, f"{name} value", dimension)
    return float(t), order, value


def polynomial_from_constraints(
    constraints: Iterable[tuple[float, int, npt.ArrayLike]],
    degree: int | None = None,
    *,
    extrapolate: bool = False,
) -> PolynomialCurve:
    """The polynomial that meets point and derivative constraints ``c^(k)(t) = v``.

    Each constraint is a triple ``(t, order, value)``: ``order = 0`` fixes the point at
    ``t``, ``order = 1`` its tangent ``c'(t)``, and so on. The system has one row per
    constraint, ``vandermonde([t], degree, derivative=order)``, e.g. for a cubic the
    tangent row ``[0, 1, 2t, 3t²]``. Examples:

    * 2 points + 2 derivatives, ``[(0, 0, P0), (1, 0, P1), (0, 1, M0), (1, 1, M1)]``:
      the cubic Hermite segment;
    * 3 points + 1 derivative, ``[(0, 0, P0), (0.5, 0, P1), (1, 0, P2), (0.5, 1, M)]``.

    ``degree`` defaults to ``len(constraints) - 1``. A degree-``n`` polynomial has ``n + 1``
    coefficients and needs exactly ``n + 1`` independent constraints: fewer leave more
    unknowns than equations, more over-determine it (see :func:`fit_polynomial`); both
    raise ``ValueError``, as does a set of constraints that does not pin the curve down.

    Parameters
    ----------
    constraints : iterable of ``(t, order, value)``
        ``t`` in ``[0, 1]``, ``order >= 0``, ``value`` of shape ``(d,)`` (one ``d`` for all).
    degree : int, optional
        Default ``len(constraints) - 1``.
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]`` on the result.

    Returns
    -------
    PolynomialCurve
        With its ``condition_number``.

    Raises
    ------
    ValueError
        For too few or too many constraints, a constraint that is not a triple, an order
        above the degree, two constraints on one derivative at one ``t``, or a singular
        system.
    TypeError
        If ``constraints`` is not iterable, or an entry has the wrong type.

    Warns
    -----
    IllConditionedWarning
        If the system's condition number exceeds 1e10.

    Examples
    --------
    >>> import splinelab as sl
    >>> cubic = sl.polynomial_from_constraints(
    ...     [(0, 0, [0, 0]), (1, 0, [1, 0]), (0, 1, [0, 1]), (1, 1, [0, -1])]
    ... )
    >>> cubic(0.5)  # the cubic Hermite segment
    array([0.5 , 0.25])
    """
    try:
        constraints = list(constraints)
    except TypeError:
        raise TypeError(
            f"constraints must be a list of (t, order, value) triples, got {constraints!r}"
        ) from None
    if not constraints:
        raise ValueError("constraints must hold at least one (t, order, value) triple, got none")
    parsed = []
    dimension = None
    for i, constraint in enumerate(constraints):
        t, order, value = _parse_constraint(i, constraint, dimension)
        dimension = value.shape[0]
        parsed.append((t, order, value))
    count = len(parsed)
    if degree is None:
        degree = count - 1
    degree = as_int(degree, "degree", minimum=0)
    unknowns = degree + 1
    if count < unknowns:
        raise ValueError(
            f"a degree-{degree} polynomial has {unknowns} coefficients per coordinate but "
            f"only {count} constraint{'s' if count != 1 else ''} {'were' if count != 1 else 'was'} "
            "given: more unknowns than equations, so there is "
            f"no unique solution; add {unknowns - count} constraint"
            f"{'s' if unknowns - count > 1 else ''} or lower the degree"
        )
    if count > unknowns:
        raise ValueError(
            f"a degree-{degree} polynomial has {unknowns} coefficients per coordinate but "
            f"{count} constraints were given: the system is over-determined and in general "
            "no polynomial of this degree meets them all; drop "
            f"{count - unknowns}, raise the degree, or use fit_polynomial for least squares"
        )
    seen: dict[tuple[float, int], int] = {}
    for i, (t, order, _) in enumerate(parsed):
        if order > degree:
            raise ValueError(
                f"constraints[{i}] fixes derivative order {order}, but every derivative of "
                f"order above {degree} of a degree-{degree} polynomial is zero"
            )
        if (t, order) in seen:
            raise ValueError(
                f"constraints[{seen[(t, order)]}] and constraints[{i}] both fix the "
                f"order-{order} derivative at t={t!r}: the system is singular"
            )
        seen[(t, order)] = i
    matrix = np.vstack([vandermonde([t], degree, derivative=order) for t, order, _ in parsed])
    values = np.vstack([value for _, _, value in parsed])
    condition = _condition_number(matrix)
    if not math.isfinite(condition) or condition > _SINGULAR_CONDITION:
        if not any(order == 0 for _, order, _ in parsed):
            reason = (
                "the constant term is free without a value: include at least one point "
                "constraint (order 0)"
            )
        else:
            reason = (
                "the constraints are dependent to working precision (e.g. a tangent that "
                "two point constraints already fix, or very many nodes crowded together)"
            )
        raise ValueError(
            "the constraints do not determine a unique polynomial: the system matrix is "
            f"singular (condition number {condition:.2e}); {reason}"
        )
    _warn_if_unreliable(condition, f"solving {count} constraints")
    return PolynomialCurve(
        np.linalg.solve(matrix, values), extrapolate=extrapolate, condition_number=condition
    )


def fit_polynomial(
    points: npt.ArrayLike,
    degree: int,
    nodes: npt.ArrayLike | None = None,
    *,
    extrapolate: bool = False,
) -> PolynomialCurve:
    """The least-squares polynomial of ``degree`` for more points than coefficients.

    Minimises ``Σ_i |c(t_i) - P_i|²`` over polynomials of the given degree (default nodes
    ``t_i = i / (N - 1)``). With ``N = degree + 1`` points it interpolates them. The result
    carries ``nodes``, ``condition_number`` (of the rectangular Vandermonde matrix) and
    ``residuals`` (``c(t_i) - P_i``, shape ``(N, d)``).

    Parameters
    ----------
    points : array_like, shape ``(N, d)``, ``N >= degree + 1``
    degree : int
        The degree of the polynomial, at least 0.
    nodes : array_like, shape ``(N,)``, optional
        Distinct parameter values in ``[0, 1]``, one per point.
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]`` on the result.

    Returns
    -------
    PolynomialCurve
        With its ``nodes``, ``condition_number`` and ``residuals``.

    Raises
    ------
    ValueError
        If there are fewer than ``degree + 1`` points, or the points or nodes are invalid.
    TypeError
        If an argument has the wrong type.

    Warns
    -----
    IllConditionedWarning
        If the Vandermonde matrix's condition number exceeds 1e10.

    Examples
    --------
    >>> import splinelab as sl
    >>> line = sl.fit_polynomial([[0, 0], [1, 1], [2, 0]], degree=1)
    >>> line.coefficients.round(12) + 0.0  # the best line: x = 2t, y = 1/3
    array([[0.        , 0.33333333],
           [2.        , 0.        ]])
    >>> line.residuals[:, 1]
    array([ 0.33333333, -0.66666667,  0.33333333])
    """
    points = as_points(points, minimum=1, needs="fit_polynomial")
    degree = as_int(degree, "degree", minimum=0)
    n = points.shape[0]
    if n < degree + 1:
        raise ValueError(
            f"fit_polynomial with degree={degree} needs at least {degree + 1} points, got {n}: "
            "with fewer there are more unknowns than equations"
        )
    if nodes is None:
        nodes = np.linspace(0.0, 1.0, n) if n > 1 else np.array([0.0])
    nodes = as_nodes(nodes, count=n)
    matrix = vandermonde(nodes, degree)
    condition = _condition_number(matrix)
    _warn_if_unreliable(condition, f"fitting a degree-{degree} polynomial")
    coefficients, *_ = np.linalg.lstsq(matrix, points, rcond=None)
    return PolynomialCurve(
        coefficients,
        extrapolate=extrapolate,
        nodes=nodes,
        condition_number=condition,
        residuals=matrix @ coefficients - points,
    )
