"""Cardinal splines and Catmull-Rom: cubic Hermite segments whose tangents come from the points.

The tangent at ``P_i`` is parallel to the chord of its neighbours::

    m_i = k (P_{i+1} - P_{i-1})

with the strain parameter ``k`` (``k = 1/2`` is Catmull-Rom, ``k = 0`` gives zero
tangents). The segment from ``P_i`` to ``P_{i+1}`` is the cubic Hermite segment with
tangents ``m_i`` and ``m_{i+1}``, so it depends on the four points ``P_{i-1} … P_{i+2}``
only: moving one point changes at most four segments (local control).

Its Bézier control points are::

    q_0 = P_i,  q_1 = P_i + (k/3)(P_{i+1} - P_{i-1}),
    q_2 = P_{i+1} - (k/3)(P_{i+2} - P_i),  q_3 = P_{i+1}
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from ._validation import as_choice, as_flag, as_points, as_real, owned
from .curve import row_norms
from .hermite import CubicHermiteSpline, _finite

__all__ = [
    "ENDS",
    "cardinal_tangents",
    "CardinalSpline",
    "CatmullRomSpline",
    "catmull_rom",
    "phantom_points",
]

#: How an open spline treats its first and last points.
ENDS = ("control", "duplicate", "reflect")


def cardinal_tangents(points: npt.ArrayLike, k: float = 0.5, *, closed: bool = False) -> np.ndarray:
    """The tangents ``m_i = k (P_{i+1} - P_{i-1})``.

    Parameters
    ----------
    points : array_like, shape ``(n, d)``, ``n >= 3``
    k : float, default 0.5
        The strain (``1/2`` is Catmull-Rom).
    closed : bool, default False
        Take the indices modulo ``n`` and give a tangent at every point.

    Returns
    -------
    ndarray
        Open: the tangents at the inner points ``P_1 … P_{n-2}``, shape ``(n - 2, d)``.
        Closed: at every point, shape ``(n, d)``.

    Raises
    ------
    ValueError
        If ``points`` is not a finite ``(n, d)`` array with ``n >= 3``.
    TypeError
        If ``k`` is not a real number or ``closed`` not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.cardinal_tangents([[0, 0], [1, 1], [2, 0]])
    array([[1., 0.]])
    """
    points = as_points(points, minimum=3, needs="cardinal_tangents")
    k = as_real(k, "k")
    if as_flag(closed, "closed"):
        points_around = np.vstack([points[-1:], points, points[:1]])
        return _finite(_uniform_tangents(points_around, k), "tangents", points)
    return _finite(_uniform_tangents(points, k), "tangents", points)


def _through_points(
    points: npt.ArrayLike, ends: Any, closed: Any, family: str
) -> tuple[str, bool, np.ndarray, np.ndarray]:
    """Check ``ends`` and ``closed`` and add the phantom neighbours the end tangents need.

    Returns ``(ends, closed, points, extended)``: the curve runs through
    ``extended[1:-1]``; the outermost points only set tangents.
    """
    ends = as_choice(ends, "ends", ENDS)
    closed = as_flag(closed, "closed")
    if closed:
        points = as_points(points, minimum=3, needs=f"a closed {family}")
        return ends, closed, points, np.vstack([points[-1:], points, points[:2]])
    minimum = 4 if ends == "control" else 2
    points = as_points(points, minimum=minimum, needs=f"{family} with ends={ends!r}")
    first, last = points[:1], points[-1:]
    if ends == "control":
        return ends, closed, points, points
    if ends == "duplicate":
        return ends, closed, points, np.vstack([first, points, last])
    # reflect: phantom points mirror the neighbour through the end point
    with np.errstate(over="ignore", invalid="ignore"):
        extended = np.vstack([2 * first - points[1:2], points, 2 * last - points[-2:-1]])
    return ends, closed, points, _finite(extended, "mirror points 2 P_0 - P_1", points)


def _uniform_tangents(extended: np.ndarray, k: float) -> np.ndarray:
    """``k (P_{i+1} - P_{i-1})`` at every knot ``extended[1:-1]``: the cardinal tangents."""
    with np.errstate(over="ignore", invalid="ignore"):
        return k * (extended[2:] - extended[:-2])


def _describe(curve: CubicHermiteSpline, parameter: str, ends: str) -> str:
    """The ``repr`` of a Hermite family through points."""
    shape = "closed" if curve.closed else f"ends={ends!r}"
    return (
        f"{type(curve).__name__}({parameter}, {shape}, points={curve.points.shape[0]}, "
        f"segments={curve.n_segments}, dimension={curve.dimension})"
    )


class CardinalSpline(CubicHermiteSpline):
    """A cardinal spline through ``points`` with strain ``k``: a :class:`CubicHermiteSpline`
    with the tangents ``m_i = k (P_{i+1} - P_{i-1})``.

    Parameters
    ----------
    points : array_like, shape ``(n, d)``
        The points; the curve keeps a read-only copy.
    k : float, default 0.5 (Catmull-Rom)
        Tangent ``m_i = k (P_{i+1} - P_{i-1})``.
    ends : {"control", "duplicate", "reflect"}
        For an open spline: ``"control"`` (the lecture's convention) runs from ``P_1`` to
        ``P_{n-2}``, the end points only steer the end tangents (needs ``n >= 4``);
        ``"duplicate"`` repeats each end point, so the curve passes through all points and
        the end tangent is ``k (P_1 - P_0)`` (``n >= 2``); ``"reflect"`` uses the phantom
        point ``2 P_0 - P_1`` (end tangent ``2 k (P_1 - P_0)``, ``n >= 2``).
    closed : bool, default False
        Wrap around: ``n`` segments through all points, back to ``P_0`` (``n >= 3``);
        ``ends`` does not apply.
    extrapolate : bool, default False
        Continue the first and last segments past ``t = 0`` and ``t = 1``.

    Attributes
    ----------
    points : ndarray, shape ``(n, d)``
        The points given (read-only, like every array below).
    knots : ndarray, shape ``(segments + 1, d)``
        The points the curve passes through, in order (``P_0`` again at the end of a
        closed curve).
    tangents : ndarray, shape ``(segments + 1, d)``
        The tangent at each knot (per unit of local parameter).

    Raises
    ------
    ValueError
        If ``points`` is not a finite ``(n, d)`` array with enough points for ``ends``,
        or ``ends`` is not one of ``ENDS``.
    TypeError
        If ``k`` is not a real number, or ``closed`` or ``extrapolate`` not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> spline = sl.CardinalSpline([[0, 0], [1, 1], [2, 0], [3, 1]])
    >>> spline.n_segments, spline(0.0), spline(1.0)  # from P_1 to P_2
    (1, array([1., 1.]), array([2., 0.]))
    >>> spline.tangents
    array([[1., 0.],
           [1., 0.]])
    """

    def __init__(
        self,
        points: npt.ArrayLike,
        k: float = 0.5,
        ends: str = "control",
        closed: bool = False,
        *,
        extrapolate: bool = False,
    ):
        self._k = as_real(k, "k")
        extrapolate = as_flag(extrapolate, "extrapolate")
        self._ends, self._closed, given, extended = _through_points(
            points, ends, closed, "CardinalSpline"
        )
        self._points = owned(given)
        tangents = _uniform_tangents(extended, self._k)
        self._set_hermite(
            extended[1:-1], tangents, tangents[:-1], tangents[1:], extrapolate=extrapolate
        )

    @property
    def k(self) -> float:
        """The strain ``k`` of the tangents ``m_i = k (P_{i+1} - P_{i-1})``."""
        return self._k

    @property
    def ends(self) -> str:
        """How an open spline treats its end points (one of ``ENDS``)."""
        return self._ends

    def __repr__(self) -> str:
        return _describe(self, f"k={self._k:g}", self._ends)


class CatmullRomSpline(CubicHermiteSpline):
    """A Catmull-Rom spline with knot spacing ``|P_{i+1} - P_i|^alpha`` (Barry-Goldman).

    A :class:`CubicHermiteSpline` that computes its tangents from the points and their
    knot spacing. ``alpha = 0`` (default) is uniform: the cardinal spline with ``k = 1/2``,
    the same numbers as ``CardinalSpline(points)``; ``1/2`` centripetal, ``1`` chordal. With knot
    intervals ``Δ_i = |P_{i+1} - P_i|^alpha`` the tangent at ``P_i`` (per unit of the knot
    parameter) is Barry and Goldman's::

        m_i = Δ_i / (Δ_{i-1} + Δ_i) · (P_i - P_{i-1}) / Δ_{i-1}
            + Δ_{i-1} / (Δ_{i-1} + Δ_i) · (P_{i+1} - P_i) / Δ_i

    and segment ``i`` is the cubic Hermite segment with tangents ``Δ_i m_i`` and
    ``Δ_i m_{i+1}`` in its local parameter ``u ∈ [0, 1]``. As everywhere in splinelab the
    segments share ``t ∈ [0, 1]`` uniformly; the knots change the curve's shape, not how
    ``t`` is divided (``knot_values`` holds the cumulative knots). Joins are G^1: the
    direction is continuous, the speed in ``t`` may jump where ``Δ`` changes.

    Centripetal (``alpha = 1/2``) has no cusp and no self-intersection inside a segment.

    Parameters
    ----------
    points : array_like, shape ``(n, d)``
        The points; the curve keeps a read-only copy.
    alpha : float in ``[0, 1]``, default 0
        The knot spacing exponent.
    ends : {"control", "duplicate", "reflect"}
        As for :class:`CardinalSpline`; ``"duplicate"`` only with ``alpha = 0`` (it would
        put two knots on one point).
    closed : bool, default False
        Wrap around back to ``P_0``.
    extrapolate : bool, default False
        Continue the first and last segments past ``t = 0`` and ``t = 1``.

    Raises
    ------
    ValueError
        If ``alpha`` is outside ``[0, 1]``, consecutive points coincide (``alpha > 0``),
        or the points or ``ends`` are invalid as for :class:`CardinalSpline`.
    TypeError
        If ``alpha`` is not a real number, or ``closed`` or ``extrapolate`` not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> spline = sl.CatmullRomSpline([[0, 0], [1, 0], [5, 0], [6, 0]], alpha=1.0)
    >>> spline.intervals  # |P_{i+1} - P_i|^alpha of the one segment
    array([4.])
    >>> spline(0.5)  # chordal: uniform speed along a straight line
    array([3., 0.])
    """

    def __init__(
        self,
        points: npt.ArrayLike,
        alpha: float = 0.0,
        ends: str = "control",
        closed: bool = False,
        *,
        extrapolate: bool = False,
    ):
        self._alpha = as_real(alpha, "alpha")
        if not 0.0 <= self._alpha <= 1.0:
            raise ValueError(
                "alpha must lie in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), "
                f"got {self._alpha!r}"
            )
        extrapolate = as_flag(extrapolate, "extrapolate")
        self._ends, self._closed, given, extended = _through_points(
            points, ends, closed, "CatmullRomSpline"
        )
        if self._ends == "duplicate" and not self._closed and self._alpha > 0:
            raise ValueError(
                "ends='duplicate' repeats the end points, which gives a zero knot interval "
                f"|P_1 - P_0|^alpha = 0 for alpha={self._alpha:g}; use ends='reflect' or "
                "'control'"
            )
        self._points = owned(given)
        count = extended.shape[0] - 2  # knots
        if self._alpha == 0.0:  # uniform: exactly the cardinal spline with k = 1/2
            self._intervals = owned(np.ones(count - 1))
            self._knot_values = owned(np.arange(count, dtype=float))
            tangents = _uniform_tangents(extended, 0.5)
            start, end = tangents[:-1], tangents[1:]
        else:
            tangents, start, end = self._barry_goldman(extended)
        self._set_hermite(extended[1:-1], tangents, start, end, extrapolate=extrapolate)

    def _barry_goldman(self, extended: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The knot-parameter tangents at every knot and the segments' tangents in ``u``."""
        steps = np.diff(extended, axis=0)
        chords = row_norms(steps)  # no overflow at 1e154, no underflow at 1e-300
        intervals = chords**self._alpha
        if not (intervals > 0).all():
            j = int(np.flatnonzero(~(intervals > 0))[0])
            raise ValueError(
                f"consecutive points must be distinct for alpha={self._alpha:g} (a zero "
                f"distance gives a zero knot interval), but {self._describe_pair(j)}"
            )
        before, after = intervals[:-1], intervals[1:]  # Δ_{i-1} and Δ_i at each knot
        incoming = steps[:-1] / before[:, None]
        outgoing = steps[1:] / after[:, None]
        # Δ_i/(Δ_{i-1}+Δ_i) and Δ_{i-1}/(Δ_{i-1}+Δ_i): weights in [0, 1], never overflow
        total = before + after
        tangents = (after / total)[:, None] * incoming + (before / total)[:, None] * outgoing
        self._intervals = owned(intervals[1:-1])  # Δ_i of every segment
        self._knot_values = owned(np.concatenate([[0.0], np.cumsum(self._intervals)]))
        scale = self._intervals[:, None]  # d/du = Δ_i d/ds inside segment i
        return tangents, scale * tangents[:-1], scale * tangents[1:]

    def _describe_pair(self, j: int) -> str:
        """Name the given points whose distance is the ``j``-th step of the extended points.

        A phantom end point of ``ends="reflect"`` (``2 P_0 - P_1``) is at the distance of
        ``P_0`` from ``P_1``, so that pair is the one to name.
        """
        n = self._points.shape[0]
        if self._closed:
            first, second = (j - 1) % n, j % n
        else:
            offset = 0 if self._ends == "control" else 1
            first, second = j - offset, j + 1 - offset
            if first < 0:  # the mirror of P_1 through P_0
                first, second = 0, 1
            elif second > n - 1:  # the mirror of P_{n-2} through P_{n-1}
                first, second = n - 2, n - 1
        return f"points P_{first} and P_{second} coincide"

    @property
    def alpha(self) -> float:
        """The knot spacing exponent (0 uniform, 1/2 centripetal, 1 chordal)."""
        return self._alpha

    @property
    def intervals(self) -> np.ndarray:
        """The knot interval ``Δ_i = |P_{i+1} - P_i|^alpha`` of every segment (read-only)."""
        return self._intervals

    @property
    def knot_values(self) -> np.ndarray:
        """The cumulative knots ``0, Δ_0, Δ_0 + Δ_1, …`` at the knots (read-only)."""
        return self._knot_values

    @property
    def k(self) -> float:
        """``1/2``: the strain of the uniform case (``alpha = 0``), a cardinal spline."""
        return 0.5

    @property
    def ends(self) -> str:
        """How an open spline treats its end points (one of ``ENDS``)."""
        return self._ends

    def __repr__(self) -> str:
        return _describe(self, f"alpha={self._alpha:g}", self._ends)


def catmull_rom(
    points: npt.ArrayLike,
    *,
    alpha: float = 0.0,
    ends: str = "control",
    closed: bool = False,
    extrapolate: bool = False,
    **kwargs: Any,
) -> CatmullRomSpline:
    """The Catmull-Rom spline through ``points``: ``CatmullRomSpline(points, alpha, …)``.

    Parameters
    ----------
    points : array_like, shape ``(n, d)``
    alpha : float in ``[0, 1]``, default 0
        ``0`` the lecture's uniform Catmull-Rom (the cardinal spline with ``k = 1/2``),
        ``0.5`` centripetal, ``1`` chordal; the same default as :class:`CatmullRomSpline`.
    ends : {"control", "duplicate", "reflect"}, default "control"
    closed : bool, default False
    extrapolate : bool, default False
        As for :class:`CatmullRomSpline`.

    Returns
    -------
    CatmullRomSpline
        A :class:`~splinelab.CubicHermiteSpline` with the tangents of Catmull-Rom (for
        ``alpha = 0`` those of the cardinal spline with ``k = 1/2``).

    Raises
    ------
    TypeError
        If ``k`` is given (Catmull-Rom fixes it), or an argument has the wrong type.
    ValueError
        As for :class:`CatmullRomSpline`.

    Examples
    --------
    >>> import splinelab as sl
    >>> points = [[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]]
    >>> spline = sl.catmull_rom(points, ends="duplicate")
    >>> spline.n_segments, spline(0.5)
    (4, array([3., 3.]))
    >>> sl.catmull_rom(points, alpha=0.5)
    CatmullRomSpline(alpha=0.5, ends='control', points=5, segments=2, dimension=2)
    """
    if "k" in kwargs:
        raise TypeError(
            "catmull_rom fixes k = 0.5; use CardinalSpline(points, k=...) for another k"
        )
    if kwargs:
        raise TypeError(f"catmull_rom got unexpected keyword arguments {sorted(kwargs)}")
    return CatmullRomSpline(points, alpha, ends, closed, extrapolate=extrapolate)


def phantom_points(points: npt.ArrayLike, ends: str) -> np.ndarray:
    """The points an open cardinal spline adds beyond its ends.

    These are the points the tangents at the ends are taken from.

    Parameters
    ----------
    points : array_like, shape (n, d)
        The spline's points, ``n >= 2``.
    ends : {"control", "duplicate", "reflect"}
        ``"control"`` adds none (the first and last points only steer), ``"duplicate"``
        repeats ``P_0`` and ``P_N``, ``"reflect"`` mirrors the neighbours:
        ``2 P_0 - P_1`` and ``2 P_N - P_N-1``.

    Returns
    -------
    numpy.ndarray, shape (m, d)
        The added points, ``m = 0`` or ``2``: the one before ``P_0``, then the one after
        ``P_N``.

    Raises
    ------
    ValueError
        Fewer than two points, or ``ends`` not one of :data:`ENDS`.

    Examples
    --------
    >>> phantom_points([[0.0, 0.0], [1.0, 1.0], [3.0, 1.0]], "reflect")
    array([[-1., -1.],
           [ 5.,  1.]])
    >>> phantom_points([[0.0, 0.0], [1.0, 1.0]], "control").shape
    (0, 2)
    """
    points = as_points(points, minimum=2)
    ends = as_choice(ends, "ends", ENDS)
    if ends == "duplicate":
        return points[[0, -1]].copy()
    if ends == "reflect":
        return np.array([2 * points[0] - points[1], 2 * points[-1] - points[-2]])
    return np.zeros((0, points.shape[1]))
