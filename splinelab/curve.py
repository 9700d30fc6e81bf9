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

import numpy as np

from ._validation import as_int, as_parameter

__all__ = ["Curve", "PiecewisePolynomial"]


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


def _differentiate_coefficients(coefficients: np.ndarray, order: int) -> np.ndarray:
    """Monomial coefficients (ascending powers, axis 0) of the ``order``-th derivative."""
    degree = coefficients.shape[0] - 1
    if order > degree:
        return np.zeros((1, *coefficients.shape[1:]))
    powers = np.arange(order, degree + 1, dtype=float)
    factor = np.ones_like(powers)
    for j in range(order):  # falling factorial p (p-1) ... (p-order+1)
        factor *= powers - j
    return coefficients[order:] * factor.reshape((-1,) + (1,) * (coefficients.ndim - 1))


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
        coefficients = np.asarray(coefficients, dtype=float)
        if coefficients.ndim != 3 or min(coefficients.shape) < 1:
            raise ValueError(
                "coefficients must have shape (degree + 1, segments, d), "
                f"got shape {coefficients.shape}"
            )
        if not np.isfinite(coefficients).all():
            raise ValueError("coefficients must be finite")
        self._set_coefficients(coefficients)
        self.extrapolate = bool(extrapolate)

    def _set_coefficients(self, coefficients: np.ndarray) -> None:
        self.coefficients = coefficients
        self.degree = coefficients.shape[0] - 1
        self.n_segments = coefficients.shape[1]
        self.dimension = coefficients.shape[2]
        # Per coordinate and power a contiguous 1-D array, for fast gathers with np.take.
        self._by_coordinate = {0: np.ascontiguousarray(coefficients.transpose(2, 0, 1))}

    @property
    def breakpoints(self) -> np.ndarray:
        """The parameter values ``i / S`` where segments meet, ends included."""
        return np.linspace(0.0, 1.0, self.n_segments + 1)

    def _coefficients_by_coordinate(self, order: int) -> np.ndarray:
        """Coefficients of the ``order``-th derivative in ``u``, shape ``(d, degree+1, S)``."""
        cached = self._by_coordinate.get(order)
        if cached is None:
            derived = _differentiate_coefficients(self.coefficients, order)
            cached = np.ascontiguousarray(derived.transpose(2, 0, 1))
            self._by_coordinate[order] = cached
        return cached

    def _locate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Segment index and local parameter of each ``t``; t = 1 belongs to the last one."""
        scaled = t * self.n_segments
        index = np.floor(scaled).astype(np.intp)
        np.clip(index, 0, self.n_segments - 1, out=index)
        return index, scaled - index

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        index, u = self._locate(t)
        coefficients = self._coefficients_by_coordinate(order)
        out = np.empty((t.shape[0], self.dimension))
        for c in range(self.dimension):
            rows = coefficients[c]
            value = np.take(rows[-1], index)
            for j in range(rows.shape[0] - 2, -1, -1):  # Horner
                value *= u
                value += np.take(rows[j], index)
            out[:, c] = value
        if order:
            out *= float(self.n_segments) ** order  # chain rule: d/dt = S d/du
        return out

    def _local_basis(self, u: np.ndarray) -> np.ndarray:
        """Rows ``[1, u, u², …]`` for the local parameter values ``u``."""
        return np.vander(u, self.degree + 1, increasing=True)

    def sample_parameters(self, per_segment: int = 16) -> np.ndarray:
        """The parameter values that :meth:`sample` evaluates, shape ``(S·per_segment + 1,)``."""
        per_segment = as_int(per_segment, "per_segment", minimum=1)
        count = self.n_segments * per_segment
        return np.arange(count + 1) / count

    def sample(self, per_segment: int = 16) -> np.ndarray:
        """Points at ``per_segment`` equal local steps in every segment, plus the end point.

        Returns shape ``(S·per_segment + 1, d)``: the same points as
        ``curve(curve.sample_parameters(per_segment))``, computed as one matrix product
        of the local basis with every segment's coefficients (what a figure draws).
        """
        per_segment = as_int(per_segment, "per_segment", minimum=1)
        u = np.arange(per_segment) / per_segment
        basis = self._local_basis(u)  # (per_segment, degree + 1)
        segments, dimension = self.n_segments, self.dimension
        flat = self.coefficients.reshape(self.degree + 1, segments * dimension)
        points = (basis @ flat).reshape(per_segment, segments, dimension)
        out = np.empty((segments * per_segment + 1, dimension))
        out[:-1].reshape(segments, per_segment, dimension)[...] = points.transpose(1, 0, 2)
        out[-1] = self.coefficients[:, -1, :].sum(axis=0)  # the last segment at u = 1
        return out

    def _segment_index(self, i) -> int:
        i = as_int(i, "i")
        if not -self.n_segments <= i < self.n_segments:
            raise ValueError(
                f"segment index i must be in [0, {self.n_segments - 1}] "
                f"(this curve has {self.n_segments} segments), got {i}"
            )
        return i % self.n_segments

    def segment(self, i: int):
        """Segment ``i`` as a curve of its own local parameter ``u ∈ [0, 1]``."""
        from .polynomial import PolynomialCurve

        return PolynomialCurve(self.coefficients[:, self._segment_index(i), :])

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}(degree={self.degree}, segments={self.n_segments}, "
            f"dimension={self.dimension})"
        )
