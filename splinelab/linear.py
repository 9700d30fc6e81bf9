"""Linear interpolation: ``lerp`` and the piecewise linear curve through the points."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ._validation import _as_float_array, _check_finite, as_points, check_finite_result, owned
from .curve import PiecewisePolynomial

__all__ = ["lerp", "PiecewiseLinear"]


def lerp(a: npt.ArrayLike, b: npt.ArrayLike, t: npt.ArrayLike) -> np.ndarray:
    """Linear interpolation between ``a`` and ``b``::

        lerp(a, b, t) = (1 - t) a + t b

    Parameters
    ----------
    a, b : float or array_like of one shape
        The values at ``t = 0`` and ``t = 1`` (numbers or points).
    t : float or array_like, shape ``(m,)``
        Any finite values: outside ``[0, 1]`` is linear extrapolation along the same line.

    Returns
    -------
    ndarray
        Shaped like ``a`` for a scalar ``t``; with a leading axis of length ``m`` for
        ``m`` values.

    Raises
    ------
    ValueError
        If ``a`` and ``b`` differ in shape, anything is not finite, ``t`` has more than
        one axis, or the result overflows.
    TypeError
        If an argument does not hold real numbers.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> sl.lerp([0, 0], [2, 4], 0.25)
    array([0.5, 1. ])
    >>> sl.lerp(1.0, 3.0, np.array([0.0, 0.5, 1.5]))
    array([1., 2., 4.])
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
    with np.errstate(over="ignore", invalid="ignore"):
        out = (1.0 - weight) * a + weight * b
    return check_finite_result(out, "lerp(a, b, t)")


class PiecewiseLinear(PiecewisePolynomial):
    """The polygon through ``points``, visited at the nodes ``t_i = i / (n - 1)``.

    Between two neighbours it is a ``lerp``::

        c(t) = (1 - u) P_i + u P_{i+1},   u = (n - 1) t - i,   t ∈ [t_i, t_{i+1}]

    Continuous (C^0) but its derivative ``(n - 1)(P_{i+1} - P_i)`` jumps at every inner
    point. At a node the derivative is the one of the segment that starts there (and of
    the last segment at ``t = 1``).

    Parameters
    ----------
    points : array_like, shape ``(n, d)``, ``n >= 2``
        The vertices; the curve keeps a read-only copy.
    extrapolate : bool, default False
        Continue the first and last segments past ``t = 0`` and ``t = 1``.

    Raises
    ------
    ValueError
        If ``points`` is not a finite ``(n, d)`` array of at least 2 points, or a side
        ``P_{i+1} - P_i`` overflows.
    TypeError
        If it does not hold real numbers, or ``extrapolate`` is not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> polygon = sl.PiecewiseLinear([[0, 0], [1, 0], [1, 1]])
    >>> polygon(0.75)
    array([1. , 0.5])
    >>> polygon.nodes
    array([0. , 0.5, 1. ])
    """

    def __init__(self, points: npt.ArrayLike, *, extrapolate: bool = False):
        given = as_points(points, minimum=2, needs="PiecewiseLinear")
        self._points = owned(given)
        start, end = self._points[:-1], self._points[1:]
        with np.errstate(over="ignore", invalid="ignore"):
            table = np.stack([start, end - start], axis=1)  # a_0 = P_i, a_1 = P_{i+1} - P_i
        check_finite_result(table, "the sides P_{i+1} - P_i", "scale the points down")
        self._init_pieces(start.shape[0], 1, start.shape[1], extrapolate=extrapolate, table=table)

    @property
    def points(self) -> np.ndarray:
        """The vertices ``P_i``, shape ``(n, d)`` (read-only)."""
        return self._points

    @property
    def nodes(self) -> np.ndarray:
        """The parameter values ``t_i = i / (n - 1)`` at which the curve passes ``P_i``."""
        return self.breakpoints
