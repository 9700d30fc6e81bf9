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

import numpy as np

from ._validation import _as_float_array, as_int, as_parameter

__all__ = ["Curve", "PiecewisePolynomial"]

#: Below this many parameter values a polynomial is evaluated as one small matrix product
#: (fewer numpy calls); above it by Horner's rule per coordinate (less memory traffic).
_SMALL = 4096
#: Parameter values per block when evaluating piecewise curves (256 KiB per temporary).
_CHUNK = 1 << 15


class Curve:
    """Base class of every curve: subclasses implement ``_evaluate(t, order)``.

    ``_evaluate`` receives a validated 1-D float array ``t`` and a derivative order and
    returns an array of shape ``(len(t), d)``.
    """

    dimension: int
    extrapolate: bool = False

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def __call__(self, t):
        """The point ``c(t)``: shape ``(d,)`` for a scalar ``t``, ``(m, d)`` for ``m`` values."""
        array, scalar = as_parameter(t, extrapolate=self.extrapolate)
        out = self._evaluate(array, 0)
        return out[0] if scalar else out

    def derivative(self, t, order: int = 1):
        """The derivative ``d^order c / dt^order`` at ``t``, shaped like ``curve(t)``."""
        order = as_int(order, "order", minimum=0)
        array, scalar = as_parameter(t, extrapolate=self.extrapolate)
        out = self._evaluate(array, order)
        return out[0] if scalar else out


def _derivative_factors(degree: int, order: int) -> np.ndarray:
    """``p! / (p - order)!`` for the powers ``p = order … degree`` (the falling factorials)."""
    powers = np.arange(order, degree + 1, dtype=float)
    factor = np.ones_like(powers)
    for j in range(order):
        factor *= powers - j
    return factor


def _differentiate_coefficients(coefficients: np.ndarray, order: int, axis: int = 0):
    """Monomial coefficients (ascending powers along ``axis``) of the ``order``-th derivative."""
    coefficients = np.moveaxis(coefficients, axis, 0)
    degree = coefficients.shape[0] - 1
    if order > degree:
        derived = np.zeros((1, *coefficients.shape[1:]))
    else:
        factor = _derivative_factors(degree, order)
        derived = coefficients[order:] * factor.reshape((-1,) + (1,) * (coefficients.ndim - 1))
    return np.moveaxis(derived, 0, axis)


def _monomial_values(by_coordinate: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``Σ_j a_j t^j`` for coefficients ``by_coordinate`` of shape ``(d, degree + 1)``.

    Returns shape ``(m, d)`` (a transposed view: each coordinate is contiguous).
    """
    dimension, count = by_coordinate.shape
    if count == 1:  # a constant
        return np.broadcast_to(by_coordinate[:, 0], (t.shape[0], dimension)).copy()
    if t.shape[0] <= _SMALL:  # rows 1, t, t², … and one small matrix product
        powers = np.empty((count, t.shape[0]))
        powers[0] = 1.0
        powers[1] = t
        for j in range(2, count):
            np.multiply(powers[j - 1], t, out=powers[j])
        return np.dot(by_coordinate, powers).T
    out = np.empty((dimension, t.shape[0]))
    for start in range(0, t.shape[0], _CHUNK):  # Horner, in blocks that stay in cache
        block = t[start : start + _CHUNK]
        for c in range(dimension):
            row, value = by_coordinate[c], out[c, start : start + _CHUNK]
            np.multiply(block, row[-1], out=value)
            for coefficient in row[-2:0:-1]:
                value += coefficient
                value *= block
            value += row[0]
    return out.T


def power_basis(degree: int, u: np.ndarray, order: int = 0) -> np.ndarray:
    """Rows ``d^order/du^order [1, u, u², …, u^degree]`` at the values ``u``."""
    basis = np.zeros((u.shape[0], degree + 1))
    if order <= degree:
        powers = np.arange(degree + 1 - order)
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
def _monomial_sample_matrix(degree: int, dimension: int, per_segment: int, order: int):
    u = np.arange(per_segment) / per_segment
    return sample_matrix(power_basis(degree, u, order), dimension)


class PiecewisePolynomial(Curve):
    """A curve made of ``S`` polynomial segments sharing ``[0, 1]`` uniformly.

    Segment ``i`` is ``c_i(u) = Σ_j a_{j,i} u^j`` in its local parameter ``u = S t - i``.

    Parameters
    ----------
    coefficients : array, shape ``(degree + 1, S, d)``
        Monomial coefficients of every segment in its local parameter, ascending powers.
    extrapolate : bool
        Continue the first and last segments past ``t = 0`` and ``t = 1``.
    """

    def __init__(self, coefficients, *, extrapolate: bool = False):
        coefficients = _as_float_array(coefficients, "coefficients")
        if coefficients.ndim != 3 or min(coefficients.shape) < 1:
            raise ValueError(
                "coefficients must have shape (degree + 1, segments, d), "
                f"got shape {coefficients.shape}"
            )
        if not np.isfinite(coefficients).all():
            raise ValueError("coefficients must be finite")
        self._set_shape(coefficients.shape[1], coefficients.shape[0] - 1, coefficients.shape[2])
        self._table_cache = np.ascontiguousarray(coefficients.transpose(1, 0, 2))
        self.extrapolate = bool(extrapolate)

    def _set_shape(self, segments: int, degree: int, dimension: int) -> None:
        """Set the sizes and empty the caches; the coefficients are built on first use.

        Two layouts serve two routes: the table ``(S, degree + 1, d)`` for :meth:`sample`
        (one matrix product) and one row per coordinate and power ``(d, degree + 1, S)``
        for ``curve(t)`` (gathers). A subclass that knows its segments' geometry builds
        either directly (``_compute_table``, ``_compute_by_coordinate``); by default the
        second is the transpose of the first.
        """
        self.n_segments, self.degree, self.dimension = segments, degree, dimension
        self._table_cache: np.ndarray | None = None
        self._by_coordinate: dict[int, np.ndarray] = {}

    def _compute_table(self) -> np.ndarray:  # pragma: no cover - every subclass sets or builds it
        raise NotImplementedError("a PiecewisePolynomial subclass must provide its coefficients")

    def _compute_by_coordinate(self) -> np.ndarray:
        return np.ascontiguousarray(self._table.transpose(2, 1, 0))

    @property
    def _table(self) -> np.ndarray:
        """The coefficients as a C-contiguous ``(S, degree + 1, d)`` table."""
        if self._table_cache is None:
            self._table_cache = self._compute_table()
        return self._table_cache

    @property
    def coefficients(self) -> np.ndarray:
        """Monomial coefficients ``a_{j,i}`` in the local parameter.

        Shape ``(degree + 1, S, d)``: ``coefficients[j, i]`` multiplies ``u^j`` in segment ``i``.
        """
        return self._table.transpose(1, 0, 2)

    @property
    def breakpoints(self) -> np.ndarray:
        """The parameter values ``i / S`` where segments meet, ends included."""
        return np.linspace(0.0, 1.0, self.n_segments + 1)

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
        """Segment index and local parameter of each ``t``; t = 1 belongs to the last one."""
        scaled = t * self.n_segments
        index = scaled.astype(np.intp)  # truncation: floor for t >= 0
        if self.extrapolate:
            np.clip(index, 0, self.n_segments - 1, out=index)
        else:
            np.minimum(index, self.n_segments - 1, out=index)
        return index, np.subtract(scaled, index, out=scaled)

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        coefficients = self._coefficients_by_coordinate(order)
        out = np.empty((self.dimension, t.shape[0]))
        gathered = np.empty(min(t.shape[0], _CHUNK))
        # Blocks small enough that every temporary stays in cache: about twice as fast
        # for a million values as whole-array passes, which are bound by memory traffic.
        for start in range(0, t.shape[0], _CHUNK):
            stop = min(start + _CHUNK, t.shape[0])
            index, u = self._locate(t[start:stop])
            scratch = gathered[: stop - start]
            for c in range(self.dimension):  # Horner on gathered coefficients
                rows, value = coefficients[c], out[c, start:stop]
                # mode="clip" (the indices are in range already) avoids buffering `out`
                np.take(rows[-1], index, out=value, mode="clip")
                for j in range(rows.shape[0] - 2, -1, -1):
                    value *= u
                    np.take(rows[j], index, out=scratch, mode="clip")
                    value += scratch
        if order:
            out *= float(self.n_segments) ** order  # chain rule: d/dt = S d/du
        return out.T

    def sample_parameters(self, per_segment: int = 16) -> np.ndarray:
        """The parameter values that :meth:`sample` evaluates, shape ``(S·per_segment + 1,)``."""
        per_segment = as_int(per_segment, "per_segment", minimum=1)
        count = self.n_segments * per_segment
        return np.arange(count + 1) / count

    def sample(self, per_segment: int = 16, order: int = 0) -> np.ndarray:
        """Points at ``per_segment`` equal local steps in every segment, plus the end point.

        Returns shape ``(S·per_segment + 1, d)``: the same values as
        ``curve(curve.sample_parameters(per_segment))`` (or ``curve.derivative(…, order)``),
        computed as one matrix product of every segment's coefficients with the local
        basis (what a figure draws).
        """
        per_segment = as_int(per_segment, "per_segment", minimum=1)
        order = as_int(order, "order", minimum=0)
        segments, dimension = self.n_segments, self.dimension
        geometry, matrix, end = self._sample_parts(per_segment, order)
        out = np.empty((segments * per_segment + 1, dimension))
        np.matmul(geometry, matrix, out=out[:-1].reshape(segments, per_segment * dimension))
        out[-1] = end
        if order:
            out *= float(segments) ** order  # chain rule: d/dt = S d/du
        return out

    def _sample_parts(self, per_segment: int, order: int):
        """``geometry (S, m·d)``, its sample matrix and the ``order``-th derivative in ``u``
        of the last segment at ``u = 1``, for :meth:`sample`; here from the coefficients."""
        matrix = _monomial_sample_matrix(self.degree, self.dimension, per_segment, order)
        end = power_basis(self.degree, np.ones(1), order)[0] @ self._table[-1]
        return self._table.reshape(self.n_segments, -1), matrix, end

    def _segment_index(self, i) -> int:
        i = as_int(i, "i")
        if not -self.n_segments <= i < self.n_segments:
            raise ValueError(
                f"segment index i must be in [0, {self.n_segments - 1}] (or negative from the "
                f"end, down to {-self.n_segments}), since this curve has {self.n_segments} "
                f"segment{'s' if self.n_segments != 1 else ''}; got {i}"
            )
        return i % self.n_segments

    def segment(self, i: int):
        """Segment ``i`` as a curve of its own local parameter ``u ∈ [0, 1]``."""
        from .polynomial import PolynomialCurve

        return PolynomialCurve(self._table[self._segment_index(i)])

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}(degree={self.degree}, segments={self.n_segments}, "
            f"dimension={self.dimension})"
        )
