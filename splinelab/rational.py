"""Rational Bézier curves: a weight per control point, and exact conic sections.

With weights ``w_i`` the curve is the ratio of two Bézier curves::

    c(t) = Σ_i w_i B_i^N(t) P_i  /  Σ_i w_i B_i^N(t)

that is, the Bézier curve of the points ``(w_i P_i, w_i)`` in one dimension more,
projected back by dividing by its last coordinate. Equal weights give the polynomial
Bézier curve; a larger ``w_i`` pulls the curve towards ``P_i``. No polynomial curve is a
circle (``x(t)² + y(t)² = 1`` cannot hold for non-constant polynomials ``x``, ``y``), but
the rational quadratic with end points on a circle, the middle control point where their
tangents meet, and middle weight ``cos(θ/2)`` for an arc of angle ``θ`` is exactly that arc.

Derivatives follow from ``A = w c`` (``A`` the numerator, ``w`` the denominator) by
Leibniz's rule::

    c^(k) = (A^(k) - Σ_{j=1}^{k} C(k, j) w^(j) c^(k-j)) / w
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from ._validation import (
    _as_float_array,
    _check_finite,
    as_flag,
    as_points,
    as_real,
    as_vector,
    owned,
    power_of_two_scale,
)
from .bezier import BezierCurve
from .curve import Curve

__all__ = ["RationalBezierCurve", "circular_arc"]

#: Highest derivative order computed (the Leibniz recursion costs order² curve products).
MAX_ORDER = 64


#: The binary exponent the largest weight is scaled to (headroom below 2^1024 for the
#: derivatives' factors N!/(N - k)!, room above 2^-1074 for the smallest weights).
_LARGEST_WEIGHT_EXPONENT = 900


class RationalBezierCurve(Curve):
    """The rational Bézier curve of ``N + 1`` control points with weights.

    Parameters
    ----------
    control_points : array-like, shape ``(N + 1, d)``
    weights : array-like, shape ``(N + 1,)``
        Finite; the first and last positive, the inner ones positive or zero (a zero
        weight removes that point's pull; then the denominator is still positive on
        ``[0, 1]``). Scaling all weights by one factor leaves the curve unchanged.
    extrapolate : bool
        Allow ``t`` outside ``[0, 1]`` (where the denominator may vanish: such a ``t`` is
        an error).

    Attributes
    ----------
    control_points, weights : read-only copies of the inputs
    degree : int
        ``N``.

    Raises
    ------
    ValueError
        If the control points are not a finite ``(N + 1, d)`` array, the weights not one
        finite number per point, the end weights not positive or an inner one negative;
        when evaluated, at a pole (a zero denominator, outside ``[0, 1]``) or for a
        derivative order above ``MAX_ORDER``.
    TypeError
        If an argument does not hold real numbers, or ``extrapolate`` is not a bool.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> quarter = sl.RationalBezierCurve([[1, 0], [1, 1], [0, 1]], [1, np.sqrt(0.5), 1])
    >>> points = quarter(np.linspace(0, 1, 5))
    >>> np.round(np.hypot(*points.T), 14).tolist()  # on the unit circle
    [1.0, 1.0, 1.0, 1.0, 1.0]
    >>> quarter.derivative(0.0).round(12).tolist()  # N (w_1 / w_0) (P_1 - P_0)
    [0.0, 1.414213562373]
    """

    def __init__(
        self, control_points: npt.ArrayLike, weights: npt.ArrayLike, *, extrapolate: bool = False
    ):
        points = as_points(control_points, "control_points", needs="RationalBezierCurve")
        self._extrapolate = as_flag(extrapolate, "extrapolate")
        weights = _as_float_array(weights, "weights")
        count = points.shape[0]
        if weights.shape != (count,):
            raise ValueError(
                f"weights must hold one number per control point, shape ({count},), "
                f"got shape {weights.shape}"
            )
        _check_finite(weights, "weights")
        if (weights < 0).any() or weights[0] <= 0 or weights[-1] <= 0:
            wrong = weights < 0
            wrong[[0, -1]] |= weights[[0, -1]] <= 0
            bad = int(np.flatnonzero(wrong)[0])
            raise ValueError(
                "weights must be positive (an inner weight may be 0), "
                f"got weights[{bad}] = {float(weights[bad])!r}"
            )
        self._control_points = owned(points)
        self._weights = owned(weights)
        self._degree = count - 1
        self._dimension = points.shape[1]
        # The homogeneous curve (w P, w), scaled by powers of two (exact): the points near
        # 1 and the largest weight at 2^900, so that w P does not overflow and weights
        # spanning up to 2^1970 (a float's whole range, nearly) do not underflow to 0.
        self._scale = power_of_two_scale(points)
        top = int(np.frexp(weights.max())[1])
        w = np.ldexp(weights, _LARGEST_WEIGHT_EXPONENT - top)
        self._homogeneous = BezierCurve(np.column_stack([points * self._scale * w[:, None], w]))

    @property
    def control_points(self) -> np.ndarray:
        """The control points ``P_0 … P_N``, shape ``(N + 1, d)`` (read-only)."""
        return self._control_points

    @property
    def weights(self) -> np.ndarray:
        """The weights ``w_0 … w_N``, shape ``(N + 1,)`` (read-only)."""
        return self._weights

    @property
    def degree(self) -> int:
        """The degree ``N`` (one less than the number of control points)."""
        return self._degree

    def homogeneous(self) -> BezierCurve:
        """The polynomial Bézier curve of ``(w_i P_i, w_i)`` in ``d + 1`` dimensions.

        Its first ``d`` coordinates divided by its last one are this curve.
        """
        w = self.weights
        return BezierCurve(np.column_stack([self.control_points * w[:, None], w]))

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        if order > MAX_ORDER:
            raise ValueError(
                f"order must be at most {MAX_ORDER} for a rational curve (its derivatives "
                f"do not vanish; each order costs more than the last), got {order}"
            )
        # the Bernstein route at every degree: the denominator Σ w_i B_i(t) is a positive
        # combination, accurate relative to itself however small some weights are
        values = [
            self._homogeneous._derived(k)._bernstein_values(t)
            if k <= self._degree
            else np.zeros((t.shape[0], self._dimension + 1))
            for k in range(order + 1)
        ]
        w = values[0][:, -1:]
        if not (w != 0).all():
            bad = float(t[np.flatnonzero(w[:, 0] == 0)[0]])
            if 0.0 <= bad <= 1.0:  # Σ w_i B_i(t) > 0 on [0, 1]: only underflow gives 0
                raise ValueError(
                    f"the weights span too many orders of magnitude (from "
                    f"{float(self._weights[self._weights > 0].min())!r} to "
                    f"{float(self._weights.max())!r}): the denominator underflows at "
                    f"t = {bad!r}; bring the weights closer together"
                )
            raise ValueError(
                f"t = {bad!r} is a pole of this rational curve: its denominator "
                "Σ w_i B_i(t) is zero there"
            )
        derivatives: list[np.ndarray] = []
        with np.errstate(over="ignore", invalid="ignore"):
            for k in range(order + 1):
                value = values[k][:, :-1].copy()
                for j in range(1, min(k, self._degree) + 1):
                    value -= math.comb(k, j) * values[j][:, -1:] * derivatives[k - j]
                derivatives.append(value / w)
        out = derivatives[order] / self._scale
        if not np.isfinite(out).all():
            raise ValueError(
                "the curve's value is too large for a float here (t close to a pole of the "
                "rational curve, or a derivative order too high for these weights)"
            )
        return out

    def __repr__(self) -> str:
        return f"RationalBezierCurve(degree={self._degree}, dimension={self._dimension})"


def circular_arc(
    angle: float,
    radius: float = 1.0,
    center: npt.ArrayLike = (0.0, 0.0),
    start: float = 0.0,
) -> RationalBezierCurve:
    """The exact circular arc of ``angle`` radians as a rational quadratic Bézier curve.

    From the angle ``start`` to ``start + angle`` (counter-clockwise for a positive
    ``angle``, ``0 < |angle| < π``) on the circle of ``radius`` about ``center``: end
    points on the circle, the middle control point where the end tangents meet (at
    distance ``radius / cos(θ/2)`` from the centre), and weights ``(1, cos(θ/2), 1)``.

    Parameters
    ----------
    angle : float
        The arc's angle in radians, ``0 < |angle| < π``.
    radius : float, default 1
        Positive.
    center : array-like, shape ``(2,)``, default ``(0, 0)``
    start : float, default 0
        The angle of the first end point, in radians.

    Returns
    -------
    RationalBezierCurve
        The rational quadratic of the arc.

    Raises
    ------
    ValueError
        If ``angle`` is 0 or ``|angle| >= π``, ``radius`` is not positive, or ``center``
        is not a finite point in the plane.
    TypeError
        If an argument is not a real number.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> arc = sl.circular_arc(np.pi / 2)
    >>> arc.weights.round(6).tolist()
    [1.0, 0.707107, 1.0]
    >>> np.round(arc(0.5), 12).tolist()  # the middle of the arc, at 45°
    [0.707106781187, 0.707106781187]
    """
    angle = as_real(angle, "angle")
    if not 0.0 < abs(angle) < math.pi:
        raise ValueError(
            "angle must be in (-π, π) and not 0 for one rational quadratic (join two arcs "
            f"for more), got {angle!r}"
        )
    radius = as_real(radius, "radius")
    if not radius > 0.0:
        raise ValueError(f"radius must be positive, got {radius!r}")
    center = as_vector(center, "center", 2)
    start = as_real(start, "start")
    half = angle / 2.0
    directions = np.array([start, start + half, start + angle])
    unit = np.column_stack([np.cos(directions), np.sin(directions)])
    distance = np.array([radius, radius / math.cos(half), radius])
    with np.errstate(over="ignore", invalid="ignore"):
        points = center + distance[:, None] * unit
    if not np.isfinite(points).all():
        raise ValueError(
            f"radius={radius!r} with angle={angle!r} and center={center.tolist()!r} puts a "
            f"control point beyond the largest float (the middle one lies radius / "
            f"cos(angle / 2) = {distance[1]:.3g} from the centre); use a smaller radius or "
            "angle, or a centre nearer the origin"
        )
    return RationalBezierCurve(points, [1.0, math.cos(half), 1.0])
