"""Cubic Hermite segments and splines: cubics fixed by end points and end tangents.

With ``c(0) = p0``, ``c(1) = p1``, ``c'(0) = m0``, ``c'(1) = m1``::

    c(t) = H_0(t) p0 + H_1(t) p1 + H_2(t) m0 + H_3(t) m1

    H_0 = 2t³ - 3t² + 1     H_1 = -2t³ + 3t²
    H_2 = t³ - 2t² + t      H_3 = t³ - t²

which is the solution of the 4x4 system with rows ``[1, 0, 0, 0]``, ``[1, 1, 1, 1]``,
``[0, 1, 0, 0]`` and ``[0, 1, 2, 3]`` (two point rows, two derivative rows).

:class:`CubicHermiteSpline` strings such segments together through knots with a tangent
at each (as ``scipy.interpolate.CubicHermiteSpline``): the cardinal and Catmull-Rom
splines, Kochanek–Bartels and the C² cubic spline are Hermite splines that only differ
in how they compute their tangents.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import numpy.typing as npt

from ._validation import as_flag, as_int, as_parameter, as_points, as_vector, owned
from .curve import PiecewisePolynomial, PolynomialCurve, power_basis, sample_matrix

__all__ = ["HERMITE_MATRIX", "hermite_basis", "CubicHermite", "CubicHermiteSpline"]

#: Monomial coefficients of the Hermite functions: column j holds H_j = Σ_p M[p, j] t^p,
#: so that the coefficients of a segment are ``HERMITE_MATRIX @ [p0, p1, m0, m1]``.
HERMITE_MATRIX = np.array(
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [-3.0, 3.0, -2.0, -1.0],
        [2.0, -2.0, 1.0, 1.0],
    ]
)
HERMITE_MATRIX.setflags(write=False)


def hermite_weights(u: np.ndarray, order: int = 0) -> np.ndarray:
    """``[H_0, H_1, H_2, H_3]`` (or their ``order``-th derivatives) at checked values ``u``.

    The one implementation of the Hermite functions: :func:`hermite_basis` checks its
    arguments and calls this; the cardinal splines call it directly. Shape ``(m, 4)``.
    """
    return power_basis(3, u, order) @ HERMITE_MATRIX


def hermite_to_bezier(
    p0: np.ndarray, p1: np.ndarray, m0: np.ndarray, m1: np.ndarray, axis: int = 0
) -> np.ndarray:
    """The cubic Bézier control points ``[p0, p0 + m0/3, p1 - m1/3, p1]`` of Hermite data.

    The one conversion for a single segment (arrays of shape ``(d,)``) and for many
    (``(S, d)``, with the four control points stacked on ``axis``).
    """
    return np.stack([p0, p0 + m0 / 3.0, p1 - m1 / 3.0, p1], axis=axis)


def hermite_basis(
    t: npt.ArrayLike, derivative: int = 0, *, extrapolate: bool = False
) -> np.ndarray:
    """The four cubic Hermite functions ``[H_0, H_1, H_2, H_3]`` (weights of p0, p1, m0, m1).

    Parameters
    ----------
    t : float or array_like, shape ``(m,)``
        Parameter values in ``[0, 1]`` (any finite values with ``extrapolate=True``).
    derivative : int, default 0
        Give the ``derivative``-th derivatives of the four functions instead.
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]``.

    Returns
    -------
    ndarray, shape ``(m, 4)`` (``(4,)`` for a scalar ``t``)

    Raises
    ------
    ValueError
        If ``derivative < 0``, or ``t`` is not finite or outside ``[0, 1]`` without
        ``extrapolate``.
    TypeError
        If ``derivative`` is not an integer, or ``extrapolate`` is not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.hermite_basis(0.5)
    array([ 0.5  ,  0.5  ,  0.125, -0.125])
    >>> sl.hermite_basis(0.0, derivative=1)  # only H_2 has slope at the start
    array([0., 0., 1., 0.])
    """
    derivative = as_int(derivative, "derivative", minimum=0)
    u, scalar = as_parameter(t, extrapolate=as_flag(extrapolate, "extrapolate"))
    basis = hermite_weights(u, derivative)
    return basis[0] if scalar else basis


class CubicHermite(PolynomialCurve):
    """One cubic segment from ``p0`` to ``p1`` with tangents ``m0`` at ``t = 0`` and ``m1`` at 1.

    A :class:`PolynomialCurve` whose ``coefficients`` ``a_0 … a_3`` are::

        a_0 = p0,  a_1 = m0,  a_2 = -3 p0 + 3 p1 - 2 m0 - m1,  a_3 = 2 p0 - 2 p1 + m0 + m1

    Parameters
    ----------
    p0, p1 : array_like, shape ``(d,)``
        The end points.
    m0, m1 : array_like, shape ``(d,)``
        The tangents ``c'(0)`` and ``c'(1)``.
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]``.

    Raises
    ------
    ValueError
        If the four vectors are not finite or not of one dimension.
    TypeError
        If they do not hold real numbers, or ``extrapolate`` is not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> segment = sl.CubicHermite([0, 0], [1, 0], [0, 1], [0, -1])
    >>> segment(0.5)
    array([0.5 , 0.25])
    >>> segment.to_bezier()
    array([[0.        , 0.        ],
           [0.        , 0.33333333],
           [1.        , 0.33333333],
           [1.        , 0.        ]])
    """

    def __init__(
        self,
        p0: npt.ArrayLike,
        p1: npt.ArrayLike,
        m0: npt.ArrayLike,
        m1: npt.ArrayLike,
        *,
        extrapolate: bool = False,
    ):
        start = as_vector(p0, "p0")
        dimension = start.shape[0]
        geometry = owned(
            np.stack(
                [
                    start,
                    as_vector(p1, "p1", dimension),
                    as_vector(m0, "m0", dimension),
                    as_vector(m1, "m1", dimension),
                ]
            )
        )
        self._geometry = geometry
        super().__init__(HERMITE_MATRIX @ geometry, extrapolate=extrapolate)

    @property
    def p0(self) -> np.ndarray:
        """The start point ``c(0)`` (read-only)."""
        return self._geometry[0]

    @property
    def p1(self) -> np.ndarray:
        """The end point ``c(1)`` (read-only)."""
        return self._geometry[1]

    @property
    def m0(self) -> np.ndarray:
        """The start tangent ``c'(0)`` (read-only)."""
        return self._geometry[2]

    @property
    def m1(self) -> np.ndarray:
        """The end tangent ``c'(1)`` (read-only)."""
        return self._geometry[3]

    def to_bezier(self) -> np.ndarray:
        """The equivalent cubic Bézier control points ``[p0, p0 + m0/3, p1 - m1/3, p1]``.

        Returns
        -------
        ndarray, shape ``(4, d)``
        """
        return hermite_to_bezier(*self._geometry)

    def __repr__(self) -> str:
        return f"CubicHermite(dimension={self._dimension})"


def _hermite_coefficients(
    p0: np.ndarray, p1: np.ndarray, m0: np.ndarray, m1: np.ndarray, axis: int
) -> np.ndarray:
    """Monomial coefficients ``a_0 … a_3`` of Hermite segments from ``p0`` to ``p1``.

    ``a_0 = p_i``, ``a_1 = m_i``, ``a_2 = 3 (p_{i+1} - p_i) - 2 m_i - m_{i+1}``,
    ``a_3 = 2 (p_i - p_{i+1}) + m_i + m_{i+1}``: ``HERMITE_MATRIX`` applied to every
    segment. The powers go on ``axis`` of the result. Filled in place with one temporary:
    for 1e5 segments the temporaries of plain expressions cost more than the arithmetic.
    """
    shape = list(p0.shape)
    shape.insert(axis, 4)
    out = np.empty(shape)
    a0, a1, a2, a3 = (out[(slice(None),) * axis + (k,)] for k in range(4))  # views
    a0[...] = p0
    a1[...] = m0
    chord = np.subtract(p1, p0)
    np.multiply(chord, 3.0, out=a2)
    a2 -= m0
    a2 -= m0
    a2 -= m1
    np.add(m0, m1, out=a3)
    a3 -= chord
    a3 -= chord
    return out


@lru_cache(maxsize=64)
def _hermite_sample_matrix(dimension: int, per_segment: int, order: int) -> np.ndarray:
    return sample_matrix(hermite_weights(np.arange(per_segment) / per_segment, order), dimension)


def _finite(array: np.ndarray, what: str, points: np.ndarray) -> np.ndarray:
    """``array`` if it is finite, else a ``ValueError`` that names the points' size."""
    if not np.isfinite(array).all():
        raise ValueError(
            f"points are too large: the {what} overflow a float (the largest coordinate is "
            f"{float(np.abs(points).max()):.3g}); scale the points down"
        )
    return array


class CubicHermiteSpline(PiecewisePolynomial):
    """The piecewise cubic Hermite curve through ``knots`` with given tangents.

    Segment ``i`` runs from ``knots[i]`` to ``knots[i + 1]`` in its local parameter
    ``u ∈ [0, 1]`` (the segments share ``t ∈ [0, 1]`` uniformly), leaving along
    ``tangents[i]`` and arriving along ``incoming[i + 1]``: the :class:`CubicHermite`
    segment of that data. The curve is C¹ where the two tangents at a knot agree (the
    default). Every Hermite family is one of these that computes its tangents:
    :class:`~splinelab.CardinalSpline`, :class:`~splinelab.CatmullRomSpline`,
    :class:`~splinelab.KochanekBartels`, :class:`~splinelab.CubicSpline`.

    Parameters
    ----------
    knots : array_like, shape ``(S + 1, d)``
        The points the curve passes through, ``S >= 1``.
    tangents : array_like, shape ``(S + 1, d)``
        ``dc/du`` leaving every knot, per unit of the local parameter.
    incoming : array_like, shape ``(S + 1, d)``, optional
        ``dc/du`` arriving at every knot; ``None`` (default) is ``tangents``.
    extrapolate : bool, default False
        Continue the first and last segments past ``t = 0`` and ``t = 1``.

    Attributes
    ----------
    knots, tangents : ndarray, shape ``(S + 1, d)`` (read-only)
    points : ndarray
        The points the curve was made from (read-only): here the knots; a family's own
        points (with the end points that only steer, say).
    closed : bool
        Whether the last knot is the first point again (False here).

    Raises
    ------
    ValueError
        If the arrays are not finite, of different shapes, or hold fewer than two knots.
    TypeError
        If they do not hold real numbers, or ``extrapolate`` is not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> arch = sl.CubicHermiteSpline([[0, 0], [1, 1], [2, 0]], [[1, 1], [1, 0], [1, -1]])
    >>> arch.n_segments, arch(0.5), arch.derivative(0.5)
    (2, array([1., 1.]), array([2., 0.]))
    >>> arch.segment(1).m1
    array([ 1., -1.])
    """

    _closed: bool = False

    def __init__(
        self,
        knots: npt.ArrayLike,
        tangents: npt.ArrayLike,
        incoming: npt.ArrayLike | None = None,
        *,
        extrapolate: bool = False,
    ):
        points = as_points(knots, "knots", minimum=2, needs="CubicHermiteSpline")
        leaving = as_points(tangents, "tangents")
        arriving = leaving if incoming is None else as_points(incoming, "incoming")
        for name, array in (("tangents", leaving), ("incoming", arriving)):
            if array.shape != points.shape:
                raise ValueError(
                    f"{name} must have the shape of knots, {points.shape} (one tangent per "
                    f"knot), got shape {array.shape}"
                )
        self._points = owned(points)
        self._set_hermite(points, leaving, leaving[:-1], arriving[1:], extrapolate=extrapolate)

    def _set_hermite(
        self,
        knots: np.ndarray,
        tangents: np.ndarray,
        start: np.ndarray,
        end: np.ndarray,
        *,
        extrapolate: bool,
    ) -> None:
        """Keep the Hermite data and set up the pieces (a family's constructor ends here).

        ``knots`` and ``tangents`` are the points the curve passes through and the tangent
        reported at each; ``start`` and ``end`` the tangents at the start and end of every
        segment in its local parameter. ``_points`` must be set.
        """
        self._knots = owned(knots)
        self._tangents = owned(_finite(tangents, "tangents", self._points))
        self._segment_m0 = owned(_finite(start, "tangents", self._points))
        self._segment_m1 = owned(_finite(end, "tangents", self._points))
        knots = self._knots
        self._init_pieces(knots.shape[0] - 1, 3, knots.shape[1], extrapolate=extrapolate)

    @property
    def points(self) -> np.ndarray:
        """The points the curve was made from, shape ``(n, d)`` (read-only)."""
        return self._points

    @property
    def closed(self) -> bool:
        """Whether the curve wraps around back to its first point."""
        return self._closed

    @property
    def knots(self) -> np.ndarray:
        """The points the curve passes through, shape ``(segments + 1, d)`` (read-only)."""
        return self._knots

    @property
    def tangents(self) -> np.ndarray:
        """The tangent at every knot, shape ``(segments + 1, d)`` (read-only)."""
        return self._tangents

    def _sample_parts(
        self, per_segment: int, order: int
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        # From the Hermite geometry [p_i, p_{i+1}, m_i, m_{i+1}] of every segment: a copy of
        # the data, without the arithmetic and temporaries of the monomial coefficients.
        p = self._knots
        geometry = np.hstack([p[:-1], p[1:], self._segment_m0, self._segment_m1])
        matrix = _hermite_sample_matrix(self._dimension, per_segment, order)
        end = hermite_weights(np.ones(1), order)[0] @ geometry[-1].reshape(4, -1)
        return geometry, matrix, end

    def _compute_table(self) -> np.ndarray:  # (S, 4, d)
        p = self._knots
        with np.errstate(over="ignore", invalid="ignore"):
            table = _hermite_coefficients(p[:-1], p[1:], self._segment_m0, self._segment_m1, axis=1)
        return _finite(table, "coefficients", self._points)

    def _compute_by_coordinate(self) -> np.ndarray:  # (d, 4, S), built from transposed inputs
        p = np.ascontiguousarray(self._knots.T)
        m0, m1 = (np.ascontiguousarray(m.T) for m in (self._segment_m0, self._segment_m1))
        with np.errstate(over="ignore", invalid="ignore"):
            table = _hermite_coefficients(p[:, :-1], p[:, 1:], m0, m1, axis=1)
        return _finite(table, "coefficients", self._points)

    def segment(self, i: int) -> CubicHermite:
        """Segment ``i`` as a :class:`CubicHermite` in its local parameter ``u ∈ [0, 1]``.

        Parameters
        ----------
        i : int
            The segment's index, negative from the end (``-1`` is the last).

        Returns
        -------
        CubicHermite

        Raises
        ------
        ValueError
            If there is no segment ``i``.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.CardinalSpline([[0, 0], [1, 1], [2, 0], [3, 1]]).segment(0).m0
        array([1., 0.])
        """
        i = self._segment_index(i)
        return CubicHermite(
            self._knots[i], self._knots[i + 1], self._segment_m0[i], self._segment_m1[i]
        )

    def to_bezier(self) -> np.ndarray:
        """The Bézier control points of every segment, shape ``(segments, 4, d)``::

            q_0 = p_i,  q_1 = p_i + m_i / 3,  q_2 = p_{i+1} - m_{i+1} / 3,  q_3 = p_{i+1}

        with the tangents ``m`` at the segment's start and end (the Bézier end tangents
        ``3(q_1 - q_0)`` and ``3(q_3 - q_2)`` are the spline's).

        Returns
        -------
        ndarray, shape ``(segments, 4, d)``

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.CardinalSpline([[0, 0], [1, 1], [2, 0], [3, 1]]).to_bezier()[0]
        array([[1.        , 1.        ],
               [1.33333333, 1.        ],
               [1.66666667, 0.        ],
               [2.        , 0.        ]])
        """
        p = self._knots
        return hermite_to_bezier(p[:-1], p[1:], self._segment_m0, self._segment_m1, axis=1)

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}(knots={self._knots.shape[0]}, segments={self.n_segments}, "
            f"dimension={self._dimension})"
        )
