"""What every curve shares: the calling convention, and the piecewise-polynomial engine.

Every curve maps the parameter domain ``t ∈ [0, 1]`` to points in ``d`` dimensions:

* ``curve(t)`` returns shape ``(d,)`` for a scalar ``t`` and ``(m, d)`` for ``m`` values;
* ``curve.derivative(t, order=1)`` returns the ``order``-th derivative ``d^k c / dt^k``
  with the same shapes;
* a ``t`` outside ``[0, 1]`` raises ``ValueError`` unless the curve was made with
  ``extrapolate=True``, in which case the first or last polynomial piece continues.

A piecewise curve with ``S`` segments gives each segment an equal share of ``[0, 1]``:
segment ``i`` covers ``[i/S, (i+1)/S]`` and has its own local parameter
``u = S t - i ∈ [0, 1]``, so that ``dc/dt = S dc/du``.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np
import numpy.typing as npt

from ._validation import (
    _as_float_array,
    as_flag,
    as_int,
    as_parameter,
    check_finite_result,
    owned,
    read_only,
)

__all__ = ["Curve", "PolynomialCurve", "PiecewisePolynomial", "horner"]

#: Below this many parameter values a polynomial is evaluated as one small matrix product
#: (fewer numpy calls); above it by Horner's rule per coordinate (less memory traffic).
_SMALL = 4096
#: Up to this degree monomial coefficients of a Bézier segment (``C(N, j) Δ^j P_0``, at
#: most ``3^N max |P_i|``) lose only a few ulps; above it curves that have control points
#: are evaluated through the Bernstein basis, whose non-negative weights keep the error
#: at ~N ulps of max |P_i| at any degree.
_MONOMIAL_MAX_DEGREE = 3
#: Parameter values per block when evaluating piecewise curves (256 KiB per temporary).
_CHUNK = 1 << 15
#: How close to a node ``i/S``, relative to ``S``, a ``t·S`` is the node itself (a few
#: roundings): ``t = i/S`` as written always starts segment ``i``.
NODE_SLACK = 8 * float(np.finfo(float).eps)


class Curve:
    """Base class of every curve: subclasses implement ``_evaluate(t, order)``.

    ``_evaluate`` receives a validated 1-D float array ``t`` and a derivative order and
    returns an array of shape ``(len(t), d)``. A subclass sets ``_dimension`` and
    ``_extrapolate`` (through :func:`splinelab._validation.as_flag`) in its constructor;
    ``dimension`` and ``extrapolate`` are read-only.
    """

    _dimension: int
    _extrapolate: bool = False

    @property
    def dimension(self) -> int:
        """The number of coordinates ``d`` of every point."""
        return self._dimension

    @property
    def extrapolate(self) -> bool:
        """Whether ``t`` may lie outside ``[0, 1]`` (the end pieces continue)."""
        return self._extrapolate

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def __call__(self, t: npt.ArrayLike) -> np.ndarray:
        """The point ``c(t)``: shape ``(d,)`` for a scalar ``t``, ``(m, d)`` for ``m`` values.

        Raises ``ValueError`` for ``t`` outside ``[0, 1]`` (unless the curve extrapolates),
        for a non-finite ``t``, and where the value would overflow a float.
        """
        array, scalar = as_parameter(t, extrapolate=self._extrapolate)
        out = self._evaluate(array, 0)
        if not np.isfinite(out).all():
            _overflow(out, array, "c(t)")
        return out[0] if scalar else out

    def derivative(self, t: npt.ArrayLike, order: int = 1) -> np.ndarray:
        """The derivative ``d^order c / dt^order`` at ``t``, shaped like ``curve(t)``.

        Orders above the curve's degree give zeros; ``order = 0`` is ``curve(t)``.
        Raises ``ValueError`` where the derivative is too large for a float.
        """
        order = as_int(order, "order", minimum=0)
        array, scalar = as_parameter(t, extrapolate=self._extrapolate)
        out = self._evaluate(array, order)
        if not np.isfinite(out).all():
            _overflow(out, array, f"the order-{order} derivative")
        return out[0] if scalar else out


def _overflow(out: np.ndarray, t: np.ndarray, what: str) -> None:
    bad = float(t[~np.isfinite(out).all(axis=1)][0])
    check_finite_result(
        out, f"{what} at t={bad!r}", "scale the points down, or stay closer to [0, 1]"
    )


def row_norms(vectors: np.ndarray) -> np.ndarray:
    """The length ``|v|`` of every row, without overflow or underflow.

    Each row is divided by its largest entry before squaring, so that vectors of size
    1e154 (whose squares overflow) or 1e-300 (whose squares underflow to 0) still get
    their length to a few ulps. Shape ``(m,)`` for ``(m, d)``.

    Examples
    --------
    >>> import numpy as np
    >>> row_norms(np.array([[3e200, 4e200], [3e-300, 4e-300]]))
    array([5.e+200, 5.e-300])
    """
    with np.errstate(over="ignore", under="ignore"):
        squares = np.einsum("ij,ij->i", vectors, vectors)
    if np.isfinite(squares).all():  # the common case: no overflow, and
        small = squares < 1e-290  # no square below where underflow loses digits
        if not small.any() or not vectors[small].any():
            return np.sqrt(squares)
    largest = np.abs(vectors).max(axis=1, initial=0.0)
    scale = np.where(largest > 0.0, largest, 1.0)
    unit = vectors / scale[:, None]
    return largest * np.sqrt(np.einsum("ij,ij->i", unit, unit))


def _derivative_factors(degree: int, order: int) -> np.ndarray:
    """``p! / (p - order)!`` for the powers ``p = order … degree`` (the falling factorials).

    Computed in floats: for huge degrees and orders the factors overflow to ``inf``, and
    the caller's finiteness check reports it.
    """
    powers = np.arange(order, degree + 1, dtype=float)
    factor = np.ones_like(powers)
    with np.errstate(over="ignore"):
        for j in range(order):
            factor *= powers - j
    return factor


def _differentiate_coefficients(coefficients: np.ndarray, order: int, axis: int = 0) -> np.ndarray:
    """Monomial coefficients (ascending powers along ``axis``) of the ``order``-th derivative."""
    coefficients = np.moveaxis(coefficients, axis, 0)
    degree = coefficients.shape[0] - 1
    if order > degree:
        derived = np.zeros((1, *coefficients.shape[1:]))
    else:
        factor = _derivative_factors(degree, order)
        with np.errstate(over="ignore", invalid="ignore"):
            derived = coefficients[order:] * factor.reshape((-1,) + (1,) * (coefficients.ndim - 1))
    return np.moveaxis(derived, 0, axis)


def _monomial_values(by_coordinate: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``Σ_j a_j t^j`` for coefficients ``by_coordinate`` of shape ``(d, degree + 1)``.

    Returns shape ``(m, d)`` (a transposed view: each coordinate is contiguous).
    """
    count = by_coordinate.shape[1]
    if 1 < count <= 64 and t.shape[0] <= _SMALL:  # rows 1, t, t², … and one matrix product
        with np.errstate(over="ignore", invalid="ignore"):  # the caller reports overflow
            powers = np.empty((count, t.shape[0]))
            powers[0] = 1.0
            powers[1] = t
            for j in range(2, count):
                np.multiply(powers[j - 1], t, out=powers[j])
            return np.dot(by_coordinate, powers).T
    return _horner_values(by_coordinate, t)


def _horner_values(by_coordinate: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``Σ_j a_j t^j`` by Horner's rule, one plain IEEE operation at a time:
    ``v = t·a_N; v += a_{N-1}; v *= t; …; v += a_0`` (no fused multiply-add, no sum in
    another order), so that any other evaluation in this order (the page's) gets the same
    bits. Coefficients ``(d, degree + 1)``; returns shape ``(m, d)`` (a transposed view)."""
    dimension, count = by_coordinate.shape
    if count == 1:  # a constant
        return np.broadcast_to(by_coordinate[:, 0], (t.shape[0], dimension)).copy()
    out = np.empty((dimension, t.shape[0]))
    with np.errstate(over="ignore", invalid="ignore"):  # the caller reports overflow
        for start in range(0, t.shape[0], _CHUNK):  # in blocks that stay in cache
            block = t[start : start + _CHUNK]
            for c in range(dimension):
                row, value = by_coordinate[c], out[c, start : start + _CHUNK]
                np.multiply(block, row[-1], out=value)
                for coefficient in row[-2:0:-1]:
                    value += coefficient
                    value *= block
                value += row[0]
    return out.T


def horner(coefficients: npt.ArrayLike, t: npt.ArrayLike) -> np.ndarray:
    """``p(t) = Σ_j a_j t^j`` by Horner's rule, in one fixed order of operations.

    ``v = t·a_N``, then ``v += a_{N-1}; v *= t`` down to ``a_1``, then ``v += a_0``: each a
    plain IEEE product or sum, so that another program evaluating in the same order gets
    the same bits (a live figure's page does: ``scene.js``, op ``horner``). ``curve(t)`` of
    a :class:`PolynomialCurve` may instead sum the same terms as a matrix product, which
    differs in the last bits, by far more where the coefficients are huge and cancel (a
    Vandermonde solve of high degree).

    Parameters
    ----------
    coefficients : array_like, shape ``(degree + 1,)`` or ``(degree + 1, d)``
        ``a_0 … a_N``, ascending powers (row ``j`` multiplies ``t^j``), finite.
    t : float or array_like, shape ``(m,)``
        Where to evaluate: any finite values (no domain: this is the polynomial itself).

    Returns
    -------
    float or ndarray
        Shape ``()``, ``(m,)``, ``(d,)`` or ``(m, d)``: the shape of ``t`` followed by
        that of one coefficient.

    Raises
    ------
    ValueError
        If ``coefficients`` is empty or not of one of these shapes, if ``t`` is not a
        number or a 1-D array, if either is not finite, or if a value overflows a float.
    TypeError
        If either does not hold real numbers.

    Examples
    --------
    >>> import numpy as np
    >>> from splinelab.curve import horner
    >>> horner([1.0, -3.0, 2.0], np.array([0.0, 0.5, 1.0]))  # 1 - 3t + 2t²
    array([1., 0., 0.])
    >>> horner([[0.0, 1.0], [1.0, 0.0], [0.0, 1.0]], 2.0)  # (t, 1 + t²)
    array([2., 5.])
    """
    array = _as_float_array(coefficients, "coefficients")
    if array.ndim not in (1, 2) or 0 in array.shape:
        raise ValueError(
            "coefficients must have shape (degree + 1,) or (degree + 1, d), one row per "
            f"power of t, got shape {array.shape}"
        )
    if not np.isfinite(array).all():
        raise ValueError("coefficients must be finite")
    values, scalar = as_parameter(t, extrapolate=True)
    by_coordinate = np.ascontiguousarray(array.reshape(array.shape[0], -1).T)
    out = _horner_values(by_coordinate, np.ascontiguousarray(values))
    if not np.isfinite(out).all():
        _overflow(out, values, "p(t)")
    out = out.reshape(values.shape + array.shape[1:])
    return out[0] if scalar else out


def power_basis(degree: int, u: np.ndarray, order: int = 0) -> np.ndarray:
    """Rows ``d^order/du^order [1, u, u², …, u^degree]`` at the values ``u``.

    The one implementation of the monomial basis and its derivatives: row ``i`` holds
    ``p!/(p-order)! u_i^(p-order)`` in column ``p >= order`` and zeros before.
    :func:`splinelab.vandermonde` is this with its arguments checked.
    """
    basis = np.zeros((u.shape[0], degree + 1))
    if order <= degree:
        powers = np.arange(degree + 1 - order)
        with np.errstate(over="ignore", invalid="ignore"):
            basis[:, order:] = _derivative_factors(degree, order) * u[:, None] ** powers
    return basis


def sample_matrix(basis: np.ndarray, dimension: int) -> np.ndarray:
    """The matrix ``K`` with ``geometry (S, m·d) @ K = samples (S, per_segment·d)``.

    ``basis[j, k]`` is the weight of the segment's ``k``-th geometry row (a coefficient, a
    point, a tangent) at its ``j``-th sample; ``K = kron(basis.T, I_d)`` applies it to every
    coordinate, so that one matrix product yields all samples already in curve order.
    """
    matrix = np.kron(basis.T, np.eye(dimension))
    matrix.setflags(write=False)
    return matrix


@lru_cache(maxsize=64)
def _monomial_sample_matrix(
    degree: int, dimension: int, per_segment: int, order: int
) -> np.ndarray:
    u = np.arange(per_segment) / per_segment
    return sample_matrix(power_basis(degree, u, order), dimension)


def _optional(value: Any, name: str) -> np.ndarray | None:
    return None if value is None else owned(_as_float_array(value, name))


class PolynomialCurve(Curve):
    """A polynomial curve ``c(t) = Σ_j a_j t^j`` on ``[0, 1]``, evaluated by Horner's rule.

    Parameters
    ----------
    coefficients : array_like, shape ``(degree + 1, d)``
        Row ``j`` is ``a_j``, the coefficient of ``t^j`` (``a_0 … a_3`` for a cubic).
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]`` (the same polynomial continues).
    nodes : array_like, optional
        The interpolation nodes the curve was built from, if any.
    condition_number : float, optional
        The condition number of the linear system that was solved, if any.
    residuals : array_like, optional
        ``c(t_i) - P_i`` of a least-squares fit, shape ``(N, d)``, if any.

    Raises
    ------
    ValueError
        If ``coefficients`` is not a finite array of shape ``(degree + 1, d)``.
    TypeError
        If it does not hold real numbers, or ``extrapolate`` is not a bool.

    Notes
    -----
    The curve keeps read-only copies of what it is given: editing the caller's array
    afterwards does not change it, and its own arrays cannot be edited.

    Examples
    --------
    >>> import splinelab as sl
    >>> parabola = sl.PolynomialCurve([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])  # (t, t²)
    >>> parabola(0.5)
    array([0.5 , 0.25])
    >>> parabola.derivative(0.5, order=2)
    array([0., 2.])
    """

    def __init__(
        self,
        coefficients: npt.ArrayLike,
        *,
        extrapolate: bool = False,
        nodes: npt.ArrayLike | None = None,
        condition_number: float | None = None,
        residuals: npt.ArrayLike | None = None,
    ):
        array = _as_float_array(coefficients, "coefficients")
        if array.ndim != 2 or 0 in array.shape:
            raise ValueError(
                "coefficients must have shape (degree + 1, d), one row per power of t, "
                f"got shape {array.shape}"
            )
        if not np.isfinite(array).all():
            raise ValueError("coefficients must be finite")
        self._coefficients = owned(array)
        self._degree = array.shape[0] - 1
        self._dimension = array.shape[1]
        self._extrapolate = as_flag(extrapolate, "extrapolate")
        self._nodes = _optional(nodes, "nodes")
        self._condition_number = None if condition_number is None else float(condition_number)
        self._residuals = _optional(residuals, "residuals")
        self._by_coordinate: dict[int, np.ndarray] = {}

    @property
    def coefficients(self) -> np.ndarray:
        """The monomial coefficients ``a_0 … a_N``, shape ``(degree + 1, d)`` (read-only)."""
        return self._coefficients

    @property
    def degree(self) -> int:
        """The degree ``N`` (``len(coefficients) - 1``)."""
        return self._degree

    @property
    def nodes(self) -> np.ndarray | None:
        """The interpolation nodes the curve was built from, or ``None`` (read-only)."""
        return self._nodes

    @property
    def condition_number(self) -> float | None:
        """The condition number of the system solved to build the curve, or ``None``."""
        return self._condition_number

    @property
    def residuals(self) -> np.ndarray | None:
        """``c(t_i) - P_i`` of a least-squares fit, or ``None`` (read-only)."""
        return self._residuals

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        if order > self._degree:
            return np.zeros((t.shape[0], self._dimension))
        by_coordinate = self._by_coordinate.get(order)
        if by_coordinate is None:  # (d, degree + 1 - order), one contiguous row per coordinate
            derived = _differentiate_coefficients(self._coefficients, order)
            by_coordinate = np.ascontiguousarray(derived.T)
            self._by_coordinate[order] = by_coordinate
        return _monomial_values(by_coordinate, t)

    def __repr__(self) -> str:
        return f"{type(self).__name__}(degree={self._degree}, dimension={self._dimension})"


class PiecewisePolynomial(Curve):
    """A curve made of ``S`` polynomial segments sharing ``[0, 1]`` uniformly.

    Segment ``i`` is ``c_i(u) = Σ_j a_{j,i} u^j`` in its local parameter ``u = S t - i``.
    Every spline family hands its pieces to this one engine.

    Parameters
    ----------
    coefficients : array_like, shape ``(degree + 1, S, d)``
        Monomial coefficients of every segment in its local parameter, ascending powers.
    extrapolate : bool, default False
        Continue the first and last segments past ``t = 0`` and ``t = 1``.

    Raises
    ------
    ValueError
        If ``coefficients`` is not a finite array of shape ``(degree + 1, S, d)``.
    TypeError
        If it does not hold real numbers, or ``extrapolate`` is not a bool.

    Examples
    --------
    Two straight segments, from (0, 0) to (1, 0) and on to (1, 1):

    >>> import numpy as np
    >>> import splinelab as sl
    >>> a0 = [[0.0, 0.0], [1.0, 0.0]]  # the start of each segment
    >>> a1 = [[1.0, 0.0], [0.0, 1.0]]  # its direction
    >>> corner = sl.PiecewisePolynomial(np.array([a0, a1]))
    >>> corner(np.array([0.25, 0.75]))
    array([[0.5, 0. ],
           [1. , 0.5]])
    >>> corner.derivative(0.75)  # d/dt = S d/du
    array([0., 2.])
    """

    n_segments: int
    degree: int

    def __init__(self, coefficients: npt.ArrayLike, *, extrapolate: bool = False):
        array = _as_float_array(coefficients, "coefficients")
        if array.ndim != 3 or min(array.shape) < 1:
            raise ValueError(
                f"coefficients must have shape (degree + 1, segments, d), got shape {array.shape}"
            )
        if not np.isfinite(array).all():
            raise ValueError("coefficients must be finite")
        self._init_pieces(
            array.shape[1],
            array.shape[0] - 1,
            array.shape[2],
            extrapolate=extrapolate,
            table=np.ascontiguousarray(array.transpose(1, 0, 2)),
        )

    def _init_pieces(
        self,
        segments: int,
        degree: int,
        dimension: int,
        *,
        extrapolate: bool,
        table: np.ndarray | None = None,
    ) -> None:
        """Set the sizes, the ``extrapolate`` flag and (optionally) the coefficient table.

        What every subclass's constructor calls once its geometry is known. Two layouts
        serve two routes: the table ``(S, degree + 1, d)`` for :meth:`sample` (one matrix
        product) and one row per coordinate and power ``(d, degree + 1, S)`` for
        ``curve(t)`` (gathers). A subclass that knows its segments' geometry builds either
        on first use (``_compute_table``, ``_compute_by_coordinate``); by default the
        second is the transpose of the first. The table passed here is copied.
        """
        self.n_segments, self.degree, self._dimension = segments, degree, dimension
        self._extrapolate = as_flag(extrapolate, "extrapolate")
        self._table_cache: np.ndarray | None = None if table is None else owned(table)
        self._by_coordinate: dict[int, np.ndarray] = {}

    def _compute_table(self) -> np.ndarray:  # pragma: no cover - every subclass sets or builds it
        raise NotImplementedError("a PiecewisePolynomial subclass must provide its coefficients")

    def _compute_by_coordinate(self) -> np.ndarray:
        return np.ascontiguousarray(self._table.transpose(2, 1, 0))

    @property
    def _table(self) -> np.ndarray:
        """The coefficients as a read-only, C-contiguous ``(S, degree + 1, d)`` table."""
        if self._table_cache is None:
            table = self._compute_table()
            table.setflags(write=False)
            self._table_cache = table
        return self._table_cache

    @property
    def coefficients(self) -> np.ndarray:
        """Monomial coefficients ``a_{j,i}`` in the local parameter (read-only).

        Shape ``(degree + 1, S, d)``: ``coefficients[j, i]`` multiplies ``u^j`` in segment ``i``.
        """
        return read_only(self._table.transpose(1, 0, 2))

    @property
    def breakpoints(self) -> np.ndarray:
        """The parameter values ``i / S`` where segments meet, ends included (read-only)."""
        return read_only(np.linspace(0.0, 1.0, self.n_segments + 1))

    def _width_factor(self, order: int) -> np.ndarray | None:
        """``(1 / (S w_i))^order`` for segments of unequal widths ``w_i``; ``None`` here.

        The factor that turns a derivative in a segment's ``u`` into one in ``t``
        divided by ``S^order``: 1 for the equal segments of this engine (``None``, no
        arithmetic), not for a B-spline on general knots.
        """
        return None

    def _coefficients_by_coordinate(self, order: int) -> np.ndarray:
        """Coefficients of the ``order``-th derivative in ``u``, shape ``(d, degree+1-order, S)``.

        Each coordinate and power is a contiguous row, for fast gathers with ``np.take``.
        """
        cached = self._by_coordinate.get(order)
        if cached is None:
            if order == 0:
                cached = self._compute_by_coordinate()
            else:
                cached = _differentiate_coefficients(self._coefficients_by_coordinate(0), order, 1)
            cached = np.ascontiguousarray(cached)  # contiguous rows make np.take fast
            self._by_coordinate[order] = cached
        return cached

    def _locate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Segment index and local parameter of each ``t``; t = 1 belongs to the last one.

        A node ``t = i / S`` belongs to segment ``i`` (the one it starts), even where the
        rounded product ``t·S`` falls an ulp short of ``i``: within ``NODE_SLACK`` of a
        node (relative to ``S``), ``t`` is the node (``u`` may then come out a rounding
        below 0: the same point). The index is clipped to the segments while still a
        float, so that a ``t`` far outside ``[0, 1]`` (``t·S`` past ``2⁶³``) still picks
        the end segment.
        """
        S = self.n_segments
        scaled = t * S
        # within rounding of a node, t is at the node: t = i/S as written can scale to
        # just below i, and segment i starts there (u may come out a rounding below 0)
        clipped = np.minimum(scaled + NODE_SLACK * S, S - 1)
        if self._extrapolate:
            np.maximum(clipped, 0.0, out=clipped)
        index = clipped.astype(np.intp)  # truncation: floor, as clipped >= 0
        return index, np.subtract(scaled, index, out=scaled)

    def locate(self, t: float) -> tuple[int, float]:
        """The segment ``i`` that holds ``t`` and the local parameter ``u = S t - i`` there.

        A node ``t = i / S`` starts segment ``i``; ``t = 1`` is the end of the last one.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.PiecewiseLinear([[0, 0], [1, 0], [1, 1]]).locate(0.75)
        (1, 0.5)
        """
        array, _ = as_parameter(t, extrapolate=self._extrapolate)
        if array.shape != (1,):
            raise ValueError(f"t must be one number, got {array.shape[0]} values")
        index, u = self._locate(array)
        return int(index[0]), float(u[0])

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        if order > self.degree:
            return np.zeros((t.shape[0], self._dimension))
        coefficients = self._coefficients_by_coordinate(order)
        out = np.empty((self._dimension, t.shape[0]))
        gathered = np.empty(min(t.shape[0], _CHUNK))
        # Blocks small enough that every temporary stays in cache: about twice as fast
        # for a million values as whole-array passes, which are bound by memory traffic.
        with np.errstate(over="ignore", invalid="ignore"):  # Curve reports overflow
            for start in range(0, t.shape[0], _CHUNK):
                stop = min(start + _CHUNK, t.shape[0])
                index, u = self._locate(t[start:stop])
                scratch = gathered[: stop - start]
                for c in range(self._dimension):  # Horner on gathered coefficients
                    rows, value = coefficients[c], out[c, start:stop]
                    # mode="clip" (the indices are in range already) avoids buffering `out`
                    np.take(rows[-1], index, out=value, mode="clip")
                    for j in range(rows.shape[0] - 2, -1, -1):
                        value *= u
                        np.take(rows[j], index, out=scratch, mode="clip")
                        value += scratch
            if order:
                out *= np.power(float(self.n_segments), order)  # chain rule: d/dt = S d/du
        return out.T

    def sample_parameters(self, per_segment: int = 16) -> np.ndarray:
        """The parameter values that :meth:`sample` evaluates, shape ``(S·per_segment + 1,)``.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.PiecewiseLinear([[0, 0], [1, 0], [1, 1]]).sample_parameters(2)
        array([0.  , 0.25, 0.5 , 0.75, 1.  ])
        """
        per_segment = as_int(per_segment, "per_segment", minimum=1)
        count = self.n_segments * per_segment
        return np.arange(count + 1) / count

    def sample(self, per_segment: int = 16, order: int = 0) -> np.ndarray:
        """Points at ``per_segment`` equal local steps in every segment, plus the end point.

        Parameters
        ----------
        per_segment : int, default 16
            Samples per segment (at least 1).
        order : int, default 0
            Derivative order (0 for the points themselves).

        Returns
        -------
        ndarray, shape ``(S·per_segment + 1, d)``
            The same values as ``curve(curve.sample_parameters(per_segment))`` (or
            ``curve.derivative(…, order)``), computed as one matrix product of every
            segment's coefficients with the local basis (what a figure draws).

        Raises
        ------
        ValueError
            If ``per_segment < 1`` or ``order < 0``, or the values overflow a float.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.PiecewiseLinear([[0, 0], [1, 0], [1, 1]]).sample(2)
        array([[0. , 0. ],
               [0.5, 0. ],
               [1. , 0. ],
               [1. , 0.5],
               [1. , 1. ]])
        """
        per_segment = as_int(per_segment, "per_segment", minimum=1)
        order = as_int(order, "order", minimum=0)
        segments, dimension = self.n_segments, self._dimension
        out = np.empty((segments * per_segment + 1, dimension))
        if order > self.degree:
            out[:] = 0.0
            return out
        geometry, matrix, end = self._sample_parts(per_segment, order)
        with np.errstate(over="ignore", invalid="ignore"):
            np.matmul(geometry, matrix, out=out[:-1].reshape(segments, per_segment * dimension))
            out[-1] = end
            if order:
                out *= np.power(float(segments), order)  # chain rule: d/dt = S d/du
        return check_finite_result(out, f"the order-{order} samples", "scale the points down")

    def _sample_parts(
        self, per_segment: int, order: int
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``geometry (S, m·d)``, its sample matrix and the ``order``-th derivative in ``u``
        of the last segment at ``u = 1``, for :meth:`sample`; here from the coefficients."""
        matrix = _monomial_sample_matrix(self.degree, self._dimension, per_segment, order)
        end = power_basis(self.degree, np.ones(1), order)[0] @ self._table[-1]
        return self._table.reshape(self.n_segments, -1), matrix, end

    def _segment_index(self, i: Any) -> int:
        i = as_int(i, "i")
        if not -self.n_segments <= i < self.n_segments:
            raise ValueError(
                f"segment index i must be in [0, {self.n_segments - 1}] (or negative from the "
                f"end, down to {-self.n_segments}), since this curve has {self.n_segments} "
                f"segment{'s' if self.n_segments != 1 else ''}; got {i}"
            )
        return int(i % self.n_segments)

    def segment(self, i: int) -> Curve:
        """Segment ``i`` as a curve of its own local parameter ``u ∈ [0, 1]``.

        Parameters
        ----------
        i : int
            The segment's index, negative from the end (``-1`` is the last).

        Returns
        -------
        Curve
            The segment's polynomial in ``u``: a ``PolynomialCurve`` of its coefficients
            here, a ``CubicHermite`` for the Hermite splines, a ``BezierCurve`` of its
            control points for a B-spline.

        Raises
        ------
        ValueError
            If there is no segment ``i``.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.PiecewiseLinear([[0, 0], [1, 0], [1, 1]]).segment(-1).coefficients
        array([[1., 0.],
               [0., 1.]])
        """
        return PolynomialCurve(self._table[self._segment_index(i)])

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}(degree={self.degree}, segments={self.n_segments}, "
            f"dimension={self._dimension})"
        )
