"""Kochanek–Bartels (TCB) splines: cardinal splines with tension, continuity and bias.

Cubic Hermite segments through the points, as the cardinal spline, but each point has
two tangents, the incoming one (at the end of the segment arriving at ``P_i``) and the
outgoing one (at the start of the segment leaving it), from its two chords::

    outgoing  m_i⁺ = (1-T)(1+B)(1+C)/2 · (P_i - P_{i-1}) + (1-T)(1-B)(1-C)/2 · (P_{i+1} - P_i)
    incoming  m_i⁻ = (1-T)(1+B)(1-C)/2 · (P_i - P_{i-1}) + (1-T)(1-B)(1+C)/2 · (P_{i+1} - P_i)

* tension ``T`` shortens both tangents (``T = 1``: zero tangents, ``T = -1``: doubled);
* continuity ``C`` makes them differ: ``C = 0`` gives a C¹ join, ``C = ±1`` a corner;
* bias ``B`` turns them towards the chord before (``B > 0``) or after (``B < 0``).

At ``T = C = B = 0`` both are ``(P_{i+1} - P_{i-1}) / 2``: Catmull-Rom. With ``C = B = 0``
they are ``k (P_{i+1} - P_{i-1})`` with ``k = (1 - T) / 2``: the cardinal spline of
strain ``k``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ._validation import as_flag, as_per_point, owned, scale_if_extreme
from .cardinal import _describe, _through_points
from .hermite import CubicHermiteSpline

__all__ = ["KochanekBartels"]


class KochanekBartels(CubicHermiteSpline):
    """The Kochanek–Bartels spline through ``points``: a :class:`CubicHermiteSpline` with
    two tangents at each point, from tension, continuity and bias.

    Parameters
    ----------
    points : array-like, shape ``(n, d)``
    tension, continuity, bias : float or array-like of shape ``(n,)``
        One value for every point, or one per point of ``points`` (with
        ``ends="control"`` the values of the two end points are not used, as those points
        only steer).
    ends : {"control", "duplicate", "reflect"}
        As for :class:`~splinelab.CardinalSpline`: ``"control"`` runs from ``P_1`` to ``P_{n-2}``
        (``n >= 4``), ``"duplicate"`` repeats each end point and ``"reflect"`` mirrors its
        neighbour through it (both through all points, ``n >= 2``).
    closed : bool
        Through all ``n`` points and back to ``P_0`` (``n >= 3``); ``ends`` does not apply.
    extrapolate : bool
        Continue the first and last segments past ``t = 0`` and ``t = 1``.

    Attributes
    ----------
    knots : the points the curve passes through, shape ``(segments + 1, d)``
    outgoing_tangents, incoming_tangents : ``m_i⁺`` and ``m_i⁻`` at each knot, per unit
        of local parameter, same shape (``tangents`` is ``outgoing_tangents``)
    tension, continuity, bias : one value per point of ``points``

    Raises
    ------
    ValueError
        If ``points`` is not a finite ``(n, d)`` array with enough points for ``ends``,
        ``ends`` is not one of ``ENDS``, or a parameter is neither a finite number nor one
        per point.
    TypeError
        If a parameter does not hold real numbers, or ``closed`` or ``extrapolate`` is not
        a bool.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> points = np.array([[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]])
    >>> spline = sl.KochanekBartels(points, ends="duplicate")
    >>> t = np.linspace(0, 1, 9)
    >>> bool(np.allclose(spline(t), sl.catmull_rom(points, ends="duplicate")(t)))
    True
    >>> corner = sl.KochanekBartels(points, continuity=-1, ends="duplicate")
    >>> corner.incoming_tangents[1].tolist(), corner.outgoing_tangents[1].tolist()
    ([1.0, 2.0], [2.0, 1.0])
    """

    def __init__(
        self,
        points: npt.ArrayLike,
        tension: npt.ArrayLike = 0.0,
        continuity: npt.ArrayLike = 0.0,
        bias: npt.ArrayLike = 0.0,
        ends: str = "control",
        closed: bool = False,
        *,
        extrapolate: bool = False,
    ):
        extrapolate = as_flag(extrapolate, "extrapolate")
        self._ends, self._closed, given, extended = _through_points(
            points, ends, closed, "KochanekBartels"
        )
        self._points = owned(given)
        n = given.shape[0]
        self._tension, self._continuity, self._bias = (
            owned(as_per_point(value, name, n))
            for value, name in (
                (tension, "tension"),
                (continuity, "continuity"),
                (bias, "bias"),
            )
        )
        outgoing, incoming = self._tcb_tangents(extended)
        self._incoming = owned(incoming)
        self._set_hermite(
            extended[1:-1], outgoing, outgoing[:-1], incoming[1:], extrapolate=extrapolate
        )

    def _tcb_tangents(self, extended: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``m_i⁺`` and ``m_i⁻`` at every knot ``extended[1:-1]``: segment i leaves P_i
        along ``m_i⁺`` and arrives at P_{i+1} along ``m_{i+1}⁻``."""
        n = self._points.shape[0]
        if self._closed:  # the parameters of every knot
            at = np.arange(n + 1) % n
        elif self._ends == "control":
            at = np.arange(1, n - 1)
        else:
            at = np.arange(n)
        t, c, b = (x[at][:, None] for x in (self._tension, self._continuity, self._bias))
        scale = scale_if_extreme(extended)  # so that chords neither overflow nor underflow
        scaled = extended * scale if scale != 1.0 else extended
        before, after = scaled[1:-1] - scaled[:-2], scaled[2:] - scaled[1:-1]
        with np.errstate(over="ignore", invalid="ignore"):
            outgoing = (1 - t) * ((1 + b) * (1 + c) * before + (1 - b) * (1 - c) * after) / 2
            incoming = (1 - t) * ((1 + b) * (1 - c) * before + (1 - b) * (1 + c) * after) / 2
            outgoing /= scale
            incoming /= scale
        return outgoing, incoming

    @property
    def tension(self) -> np.ndarray:
        """The tension ``T`` of every point of :attr:`points`, shape ``(n,)`` (read-only)."""
        return self._tension

    @property
    def continuity(self) -> np.ndarray:
        """The continuity ``C`` of every point of :attr:`points`, shape ``(n,)`` (read-only)."""
        return self._continuity

    @property
    def bias(self) -> np.ndarray:
        """The bias ``B`` of every point of :attr:`points`, shape ``(n,)`` (read-only)."""
        return self._bias

    @property
    def k(self) -> float:
        """The strain ``k = (1 - T) / 2`` of the cardinal spline this curve is, where it is one.

        With ``C = B = 0`` at every point and one tension ``T`` for all of them, both
        tangents are ``k (P_{i+1} - P_{i-1})``: the cardinal spline of strain ``k``
        (Catmull-Rom, ``k = 1/2``, at ``T = 0``). Otherwise there is no single ``k`` and
        this raises ``AttributeError`` saying why.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.KochanekBartels([[0, 0], [1, 2], [3, 3], [4, 0]], tension=0.5).k
        0.25
        """
        tension, continuity, bias = self._tension, self._continuity, self._bias
        if (continuity != 0).any() or (bias != 0).any():
            raise AttributeError(
                "this KochanekBartels spline has no strain k: k = (1 - T)/2 holds only for "
                "continuity = bias = 0 at every point (it is then the cardinal spline of "
                "strain k); use tension, continuity, bias and the tangents"
            )
        if (tension != tension[0]).any():
            raise AttributeError(
                "this KochanekBartels spline has no single strain k: its tension differs "
                "from point to point (k_i = (1 - T_i)/2 at each point)"
            )
        return float((1.0 - tension[0]) / 2.0)

    @property
    def outgoing_tangents(self) -> np.ndarray:
        """``m_i⁺``, the tangent leaving every knot, shape ``(segments + 1, d)`` (read-only).

        The same array as :attr:`tangents`.
        """
        return self._tangents

    @property
    def incoming_tangents(self) -> np.ndarray:
        """``m_i⁻``, the tangent arriving at every knot, shape ``(segments + 1, d)`` (read-only)."""
        return self._incoming

    @property
    def ends(self) -> str:
        """How an open spline treats its end points (one of ``ENDS``)."""
        return self._ends

    def __repr__(self) -> str:
        def one(values: np.ndarray) -> str:
            return f"{values[0]:g}" if (values == values[0]).all() else "per point"

        parameters = (
            f"tension={one(self._tension)}, continuity={one(self._continuity)}, "
            f"bias={one(self._bias)}"
        )
        return _describe(self, parameters, self._ends)
