"""Linear interpolation: ``lerp`` and the piecewise linear curve through the points."""

from __future__ import annotations

import numpy as np

from ._validation import _as_float_array, _check_finite, as_points
from .curve import PiecewisePolynomial

__all__ = ["lerp", "PiecewiseLinear"]


def lerp(a, b, t):
    """Linear interpolation between ``a`` and ``b``::

        lerp(a, b, t) = (1 - t) a + t b

    ``a`` and ``b`` are numbers or points of the same shape. For an array ``t`` of ``m``
    values the result has a leading axis of length ``m``. ``t`` may lie outside
    ``[0, 1]``: that is linear extrapolation along the same line.
    """
    a = _as_float_array(a, "a")
    b = _as_float_array(b, "b")
    if a.shape != b.shape:
        raise ValueError(f"a and b must have the same shape, got {a.shape} and {b.shape}")
    _check_finite(a, "a")
    _check_finite(b, "b")
    t = _as_float_array(t, "t")
    if t.ndim > 1:
        raise ValueError(f"t must be a number or a 1-D array, got shape {t.shape}")
    _check_finite(t, "t")
    weight = t.reshape(t.shape + (1,) * a.ndim)
    # (1 - t) a + t b, not a + t (b - a): exact at both ends, t = 0 gives a and t = 1 gives b.
    return (1.0 - weight) * a + weight * b


class PiecewiseLinear(PiecewisePolynomial):
    """The polygon through ``points``, visited at the nodes ``t_i = i / (n - 1)``.

    Between two neighbours it is a ``lerp``::

        c(t) = (1 - u) P_i + u P_{i+1},   u = (n - 1) t - i,   t ∈ [t_i, t_{i+1}]

    Continuous (C^0) but its derivative ``(n - 1)(P_{i+1} - P_i)`` jumps at every inner
    point. At a node the derivative is the one of the segment that starts there (and of
    the last segment at ``t = 1``).
    """

    def __init__(self, points, *, extrapolate: bool = False):
        self.points = as_points(points, minimum=2, needs="PiecewiseLinear")
        start, end = self.points[:-1], self.points[1:]
        self.extrapolate = bool(extrapolate)
        self._set_shape(start.shape[0], 1, start.shape[1])
        self._table_cache = np.stack([start, end - start], axis=1)  # a_0 = P_i, a_1 = P_{i+1}-P_i

    @property
    def nodes(self) -> np.ndarray:
        """The parameter values ``t_i = i / (n - 1)`` at which the curve passes ``P_i``."""
        return self.breakpoints
