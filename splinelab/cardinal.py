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

import numpy as np

from ._validation import as_choice, as_points, as_real
from .curve import PiecewisePolynomial
from .hermite import CubicHermite

__all__ = ["ENDS", "cardinal_tangents", "CardinalSpline", "catmull_rom"]

#: How an open spline treats its first and last points.
ENDS = ("control", "duplicate", "reflect")


def _hermite_rows(p0, p1, m0, m1) -> list[np.ndarray]:
    """Monomial coefficients ``a_0 … a_3`` of Hermite segments from ``p0`` to ``p1``.

    ``a_0 = p_i``, ``a_1 = m_i``, ``a_2 = 3 (p_{i+1} - p_i) - 2 m_i - m_{i+1}``,
    ``a_3 = 2 (p_i - p_{i+1}) + m_i + m_{i+1}``: ``HERMITE_MATRIX`` applied to every segment.
    """
    chord = p1 - p0
    return [p0, m0, 3.0 * chord - (2.0 * m0 + m1), (m0 + m1) - 2.0 * chord]


def cardinal_tangents(points, k: float = 0.5, *, closed: bool = False) -> np.ndarray:
    """The tangents ``m_i = k (P_{i+1} - P_{i-1})``.

    Open (default): for the inner points ``P_1 … P_{n-2}``, shape ``(n - 2, d)``; needs
    ``n >= 3``. ``closed=True``: for every point with indices taken modulo ``n``, shape
    ``(n, d)``; needs ``n >= 3``.
    """
    points = as_points(points, minimum=3, needs="cardinal_tangents")
    k = as_real(k, "k")
    if closed:
        return k * (np.roll(points, -1, axis=0) - np.roll(points, 1, axis=0))
    return k * (points[2:] - points[:-2])


class CardinalSpline(PiecewisePolynomial):
    """A cardinal spline through ``points`` with strain ``k``.

    Parameters
    ----------
    points : array-like, shape ``(n, d)``
    k : float, default 0.5 (Catmull-Rom)
        Tangent ``m_i = k (P_{i+1} - P_{i-1})``.
    ends : {"control", "duplicate", "reflect"}
        For an open spline: ``"control"`` (the lecture's convention) runs from ``P_1`` to
        ``P_{n-2}``, the end points only steer the end tangents (needs ``n >= 4``);
        ``"duplicate"`` repeats each end point, so the curve passes through all points and
        the end tangent is ``k (P_1 - P_0)`` (``n >= 2``); ``"reflect"`` uses the phantom
        point ``2 P_0 - P_1`` (end tangent ``2 k (P_1 - P_0)``, ``n >= 2``).
    closed : bool
        Wrap around: ``n`` segments through all points, back to ``P_0`` (``n >= 3``);
        ``ends`` does not apply.
    extrapolate : bool
        Continue the first and last segments past ``t = 0`` and ``t = 1``.

    Attributes
    ----------
    knots : the points the curve passes through, in order (``P_0`` again at the end of a
        closed curve), shape ``(segments + 1, d)``
    tangents : the tangent at each of them (per unit of local parameter), same shape
    """

    def __init__(
        self,
        points,
        k: float = 0.5,
        ends: str = "control",
        closed: bool = False,
        *,
        extrapolate: bool = False,
    ):
        self.k = as_real(k, "k")
        self.ends = as_choice(ends, "ends", ENDS)
        self.closed = bool(closed)
        if self.closed:
            self.points = as_points(points, minimum=3, needs="a closed CardinalSpline")
            extended = np.vstack([self.points[-1:], self.points, self.points[:2]])
        else:
            minimum = 4 if self.ends == "control" else 2
            self.points = as_points(
                points, minimum=minimum, needs=f"CardinalSpline with ends={self.ends!r}"
            )
            first, last = self.points[:1], self.points[-1:]
            if self.ends == "control":
                extended = self.points
            elif self.ends == "duplicate":
                extended = np.vstack([first, self.points, last])
            else:  # reflect: phantom points mirror the neighbour through the end point
                extended = np.vstack(
                    [2 * first - self.points[1:2], self.points, 2 * last - self.points[-2:-1]]
                )
        self.knots = extended[1:-1]
        self.tangents = self.k * (extended[2:] - extended[:-2])
        self.extrapolate = bool(extrapolate)
        self._set_shape(self.knots.shape[0] - 1, 3, self.knots.shape[1])

    def _compute_table(self) -> np.ndarray:  # (S, 4, d)
        p, m = self.knots, self.tangents
        return np.stack(_hermite_rows(p[:-1], p[1:], m[:-1], m[1:]), axis=1)

    def _compute_by_coordinate(self) -> np.ndarray:  # (d, 4, S), built from transposed inputs
        p, m = np.ascontiguousarray(self.knots.T), np.ascontiguousarray(self.tangents.T)
        return np.stack(_hermite_rows(p[:, :-1], p[:, 1:], m[:, :-1], m[:, 1:]), axis=1)

    def segment(self, i: int) -> CubicHermite:
        """Segment ``i`` as a :class:`CubicHermite` in its local parameter ``u ∈ [0, 1]``."""
        i = self._segment_index(i)
        return CubicHermite(
            self.knots[i], self.knots[i + 1], self.tangents[i], self.tangents[i + 1]
        )

    def to_bezier(self) -> np.ndarray:
        """The Bézier control points of every segment, shape ``(segments, 4, d)``::

        q_0 = p_i,  q_1 = p_i + m_i / 3,  q_2 = p_{i+1} - m_{i+1} / 3,  q_3 = p_{i+1}

        with ``m_i = k (p_{i+1} - p_{i-1})`` (the Bézier end tangents ``3(q_1 - q_0)`` and
        ``3(q_3 - q_2)`` are the spline's tangents).
        """
        p, m = self.knots, self.tangents
        return np.stack([p[:-1], p[:-1] + m[:-1] / 3.0, p[1:] - m[1:] / 3.0, p[1:]], axis=1)

    def __repr__(self) -> str:
        shape = "closed" if self.closed else f"ends={self.ends!r}"
        return (
            f"CardinalSpline(k={self.k:g}, {shape}, points={self.points.shape[0]}, "
            f"segments={self.n_segments}, dimension={self.dimension})"
        )


def catmull_rom(points, **kwargs) -> CardinalSpline:
    """The Catmull-Rom spline: a :class:`CardinalSpline` with ``k = 1/2``.

    Takes the same keyword arguments as :class:`CardinalSpline` except ``k``:
    ``ends``, ``closed``, ``extrapolate``.
    """
    if "k" in kwargs:
        raise TypeError(
            "catmull_rom fixes k = 0.5; use CardinalSpline(points, k=...) for another k"
        )
    return CardinalSpline(points, 0.5, **kwargs)
