"""B-splines: smooth curves steered by control points, one polynomial piece per knot span.

A B-spline of degree ``p`` with control points ``P_0 … P_{n-1}`` and a non-decreasing
knot vector ``u_0 ≤ u_1 ≤ … ≤ u_{n+p}`` is::

    c(u) = Σ_i N_{i,p}(u) P_i,     u ∈ [u_p, u_n]

with the basis functions of the Cox–de Boor recursion::

    N_{i,0}(u) = 1 if u_i ≤ u < u_{i+1}, else 0
    N_{i,r}(u) = (u - u_i) / (u_{i+r} - u_i) N_{i,r-1}(u)
               + (u_{i+r+1} - u) / (u_{i+r+1} - u_{i+1}) N_{i+1,r-1}(u)

(a term with a zero denominator is 0). On ``[u_p, u_n]`` they are non-negative and sum
to 1; ``N_{i,p}`` is non-zero on ``[u_i, u_{i+p+1})`` only, so at any ``u`` at most
``p + 1`` control points act (local control), and at a knot of multiplicity ``k`` the
curve is ``C^{p-k}``.

As for every curve in splinelab the parameter is ``t ∈ [0, 1]``; here it runs over the
domain ``[u_p, u_n]`` linearly, ``u = u_p + t (u_n - u_p)``. Knots lie in ``[0, 1]``; with
the default clamped knots (``p + 1`` equal knots at each end) the domain is ``[0, 1]`` and
``u = t``. The curve is evaluated from the Bézier control points of its segments
(:meth:`BSpline.to_bezier`) in the Bernstein basis, whose non-negative weights keep the
error at a few ulps of the control points at any degree (monomial coefficients would
cancel catastrophically: a relative error of 1e2 at degree 40). de Boor's cascade
(:func:`de_boor`) gives the same points with every intermediate level, as de
Casteljau's does for a Bézier curve.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

import numpy as np
import numpy.typing as npt

from ._validation import (
    _as_float_array,
    _check_finite,
    as_choice,
    as_flag,
    as_int,
    as_parameter,
    as_points,
    as_real,
    owned,
    read_only,
)
from .bezier import BezierCurve, _basis, _bernstein_rows, _binomials, _monomial_from_bezier
from .curve import _CHUNK, PiecewisePolynomial, sample_matrix

__all__ = ["KNOT_KINDS", "bspline_knots", "bspline_basis", "de_boor", "BSpline"]

#: The usual knot vectors: clamped ends, open (uniform, unclamped) and closed (periodic).
KNOT_KINDS = ("clamped", "uniform", "closed")


def bspline_knots(n: int, degree: int = 3, kind: str = "clamped") -> np.ndarray:
    """A knot vector in ``[0, 1]`` for ``n`` control points of degree ``p``.

    * ``"clamped"``: ``p + 1`` knots at 0 and at 1, the inner ones equally spaced; the
      curve starts at ``P_0`` and ends at ``P_{n-1}``, tangent to the polygon there
      (``n + p + 1`` knots, ``n >= p + 1``);
    * ``"uniform"``: all ``n + p + 1`` knots equally spaced (open, unclamped); the curve
      runs over ``[u_p, u_n]`` and starts near, not at, ``P_0`` (``n >= p + 1``);
    * ``"closed"``: the periodic vector for a closed curve through ``n`` points wrapped
      by ``p`` more (``P_0 … P_{p-1}`` again): ``n + 2p + 1`` equally spaced knots
      (``n >= 3``); this is what ``BSpline(points, closed=True)`` uses.

    Parameters
    ----------
    n : int
        The number of control points.
    degree : int, default 3
        ``p >= 1``.
    kind : {"clamped", "uniform", "closed"}, default "clamped"

    Returns
    -------
    numpy.ndarray
        The knots, non-decreasing in ``[0, 1]``: shape ``(n + p + 1,)``, or
        ``(n + 2p + 1,)`` for ``"closed"``.

    Raises
    ------
    ValueError
        If ``n`` is too small for the kind and degree, ``degree < 1``, or ``kind`` is not
        one of ``KNOT_KINDS``.
    TypeError
        If ``n`` or ``degree`` is not an integer.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.bspline_knots(5, 3).tolist()
    [0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0]
    >>> sl.bspline_knots(3, 2, "uniform").tolist()
    [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
    """
    degree = as_int(degree, "degree", minimum=1)
    kind = as_choice(kind, "kind", KNOT_KINDS)
    if kind == "closed":
        n = as_int(n, "n", minimum=3)
        return _equally_spaced(n + 2 * degree + 1)
    n = as_int(n, "n", minimum=degree + 1)
    if kind == "uniform":
        return _equally_spaced(n + degree + 1)
    inner = _equally_spaced(n - degree + 1)
    return np.concatenate([np.zeros(degree), inner, np.ones(degree)])


def _equally_spaced(count: int) -> np.ndarray:
    """``i / (count - 1)``, each correctly rounded (``linspace`` may miss by an ulp)."""
    return np.arange(count) / (count - 1)


def _as_knots(knots: npt.ArrayLike, count: int, degree: int) -> np.ndarray:
    """Validate a knot vector for ``count`` control points of degree ``degree``."""
    array = _as_float_array(knots, "knots")
    expected = count + degree + 1
    if array.ndim != 1 or array.shape[0] != expected:
        raise ValueError(
            f"knots must be a 1-D array of n + degree + 1 = {count} + {degree} + 1 = "
            f"{expected} values, got shape {array.shape}"
        )
    _check_finite(array, "knots")
    if array.min() < 0.0 or array.max() > 1.0:
        bad = array[(array < 0.0) | (array > 1.0)][0]
        raise ValueError(f"knots must lie in [0, 1], got {float(bad)!r}")
    drops = np.flatnonzero(np.diff(array) < 0.0)
    if drops.size:
        i = int(drops[0])
        raise ValueError(
            f"knots must be non-decreasing, but knots[{i}] = {float(array[i])!r} > "
            f"knots[{i + 1}] = {float(array[i + 1])!r}"
        )
    low, high = float(array[degree]), float(array[count])
    if not low < high:
        raise ValueError(
            f"the curve's domain [knots[{degree}], knots[{count}]] = [{low!r}, {high!r}] "
            "is empty: the knots there must differ"
        )
    values, multiplicity = np.unique(array, return_counts=True)
    inner = (values > low) & (values < high)
    limit = np.where(inner, degree, degree + 1)
    if (multiplicity > limit).any():
        k = int(np.flatnonzero(multiplicity > limit)[0])
        where = "an inner knot" if inner[k] else "a knot"
        raise ValueError(
            f"knots: {where} may repeat at most {int(limit[k])} times for degree {degree} "
            f"(more would break the curve), but {float(values[k])!r} repeats "
            f"{int(multiplicity[k])} times"
        )
    return array


def _nonempty_span(knots: np.ndarray, x: np.ndarray, low: float, high: float) -> np.ndarray:
    """The index ``j`` of the knot span ``[u_j, u_{j+1})`` of each ``x`` within the domain.

    Values at or past the domain's end belong to its last span, values before its start
    to the first one (extrapolation continues the end pieces).
    """
    starts = np.flatnonzero((np.diff(knots) > 0.0) & (knots[:-1] >= low) & (knots[1:] <= high))
    index = np.searchsorted(knots[starts], x, side="right") - 1
    np.clip(index, 0, starts.shape[0] - 1, out=index)
    return starts[index]


def bspline_basis(knots: npt.ArrayLike, degree: int, x: npt.ArrayLike) -> np.ndarray:
    """All basis functions ``N_{i,p}(x)`` of the knot vector, by the Cox–de Boor recursion.

    ``x`` is in the knots' own units and may lie anywhere in ``[u_0, u_{last}]``, outside
    the curve's domain too (to draw the functions over all their knots; they sum to 1
    only on the domain ``[u_p, u_n]``). Each span is half-open, ``[u_j, u_{j+1})``, except
    that the last non-empty span also holds its end.

    Parameters
    ----------
    knots : array-like, shape ``(L,)``
        Non-decreasing, in ``[0, 1]``.
    degree : int
        ``p >= 1``; there are ``n = L - p - 1`` functions.
    x : float or array-like of shape ``(m,)``

    Returns
    -------
    numpy.ndarray
        Shape ``(m, n)`` (``(n,)`` for a scalar ``x``): column ``i`` is ``N_{i,p}``.

    Raises
    ------
    ValueError
        If the knots are not a valid knot vector for ``degree`` (too few, decreasing,
        outside ``[0, 1]``, repeated too often), or ``x`` is not finite or outside the knots.
    TypeError
        If ``degree`` is not an integer or an argument does not hold real numbers.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.bspline_basis([0, 0, 0, 1, 1, 1], 2, 0.5).tolist()  # Bernstein, degree 2
    [0.25, 0.5, 0.25]
    """
    degree = as_int(degree, "degree", minimum=1)
    array = _as_float_array(knots, "knots")
    if array.ndim != 1 or array.shape[0] < degree + 2:
        raise ValueError(
            f"knots must be a 1-D array of at least degree + 2 = {degree + 2} values, "
            f"got shape {array.shape}"
        )
    knots = _as_knots(array, array.shape[0] - degree - 1, degree)
    values, scalar = _as_knot_values(x, "x", knots[0], knots[-1])
    basis = _cox_de_boor(knots, degree, values)
    return basis[0] if scalar else basis


def _as_knot_values(
    x: npt.ArrayLike, name: str, low: float, high: float
) -> tuple[np.ndarray, bool]:
    array = _as_float_array(x, name)
    scalar = array.ndim == 0
    if array.ndim > 1:
        raise ValueError(f"{name} must be a number or a 1-D array, got shape {array.shape}")
    array = array.reshape(-1)
    _check_finite(array, name)
    if array.size and (array.min() < low or array.max() > high):
        bad = array[(array < low) | (array > high)][0]
        raise ValueError(
            f"{name} must lie within the knots, in [{float(low)!r}, {float(high)!r}], "
            f"got {float(bad)!r}"
        )
    return array, scalar


def _cox_de_boor(knots: np.ndarray, degree: int, x: np.ndarray) -> np.ndarray:
    """``N_{i,p}(x)`` for every ``i``, shape ``(m, len(knots) - p - 1)``."""
    span = _nonempty_span(knots, x, knots[0], knots[-1])
    basis = np.zeros((x.shape[0], knots.shape[0] - 1))
    basis[np.arange(x.shape[0]), span] = 1.0
    column = x[:, None]
    for r in range(1, degree + 1):
        count = knots.shape[0] - 1 - r
        lo, hi = knots[:count], knots[r : r + count]  # u_i and u_{i+r}
        lo1, hi1 = knots[1 : 1 + count], knots[r + 1 : r + 1 + count]  # u_{i+1}, u_{i+r+1}
        with np.errstate(divide="ignore", invalid="ignore"):
            rise = np.where(hi > lo, (column - lo) / (hi - lo), 0.0)
            fall = np.where(hi1 > lo1, (hi1 - column) / (hi1 - lo1), 0.0)
        basis = rise * basis[:, :count] + fall * basis[:, 1 : count + 1]
    return basis


def _blossoms(
    control: np.ndarray, knots: np.ndarray, degree: int, span: np.ndarray, arguments: np.ndarray
) -> list[np.ndarray]:
    """de Boor's cascade in span ``j`` with argument ``τ_r`` at level ``r``.

    ``span`` has shape ``(S,)``, ``arguments`` ``(S, K, p)``: returns the levels, a list of
    ``p + 1`` arrays of shape ``(S, K, p + 1 - r, d)``. With ``τ_r = u`` for every ``r``
    the last level is the curve point ``c(u)``; with ``τ = (b, …, b, a, …, a)`` it is a
    Bézier control point of the span ``[a, b]`` (the blossom of the segment).
    """
    p = degree
    rows = span[:, None] - p + np.arange(p + 1)  # P_{j-p} … P_j
    level = np.broadcast_to(
        control[rows][:, None], (span.shape[0], arguments.shape[1], p + 1, control.shape[1])
    )
    levels = [level]
    for r in range(1, p + 1):
        i = span[:, None] - p + r + np.arange(p + 1 - r)  # d_i^r for i = j-p+r … j
        lo, hi = knots[i], knots[i + p + 1 - r]
        alpha = (arguments[:, :, r - 1, None] - lo[:, None, :]) / (hi - lo)[:, None, :]
        alpha = alpha[..., None]
        level = (1.0 - alpha) * level[:, :, :-1] + alpha * level[:, :, 1:]
        levels.append(level)
    return levels


@lru_cache(maxsize=64)
def _bernstein_sample_matrix(degree: int, dimension: int, per_segment: int) -> np.ndarray:
    """The sample matrix of the Bernstein basis at ``u = k / per_segment``, ``k < per_segment``."""
    return sample_matrix(_basis(degree, np.arange(per_segment) / per_segment), dimension)


#: Up to this degree the binomials ``C(n, i)`` (at most 1.8e18) are folded into the
#: segments' points, which saves a pass per weight; above it the weights carry them.
_FOLD_MAX_DEGREE = 64


def _bernstein_values(
    table: np.ndarray, locate: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]], t: np.ndarray
) -> np.ndarray:
    """``Σ_i B_i^n(u) b_{i,s}`` at every ``t`` for a table ``(d, n + 1, S)`` of segment points.

    Up to degree ``_FOLD_MAX_DEGREE`` the table holds ``C(n, i) b_{i,s}`` (see
    :meth:`BSpline._bernstein_table`). ``locate`` gives the segment ``s`` and local ``u``
    of each ``t``. Gathers of one coordinate and index at a time, in blocks that stay in
    cache (as the monomial engine of :class:`~splinelab.curve.PiecewisePolynomial`);
    shape ``(m, d)``.
    """
    dimension, count = table.shape[0], table.shape[1]
    degree = count - 1
    out = np.empty((dimension, t.shape[0]))
    block = min(t.shape[0], _CHUNK)
    scratch, buffer = np.empty(block), np.empty((count, block))
    with np.errstate(over="ignore", invalid="ignore"):  # Curve reports overflow
        for start in range(0, t.shape[0], _CHUNK):
            stop = min(start + _CHUNK, t.shape[0])
            index, u = locate(t[start:stop])
            if degree <= _FOLD_MAX_DEGREE:
                weights = _bernstein_rows(degree, u, buffer[:, : stop - start], binomials=False)
            else:
                weights = _basis(degree, u).T
            gathered = scratch[: stop - start]
            for c in range(dimension):
                rows, value = table[c], out[c, start:stop]
                np.take(rows[0], index, out=value, mode="clip")  # indices are in range
                value *= weights[0]
                for i in range(1, count):
                    np.take(rows[i], index, out=gathered, mode="clip")
                    gathered *= weights[i]
                    value += gathered
    return out.T


class BSpline(PiecewisePolynomial):
    """The B-spline curve of degree ``p`` with ``n`` control points and a knot vector.

    Parameters
    ----------
    control_points : array-like, shape ``(n, d)``
        ``n >= p + 1`` (``n >= 3`` for a closed curve).
    degree : int, default 3
        ``p >= 1``.
    knots : array-like, shape ``(n + p + 1,)``, optional
        Non-decreasing, in ``[0, 1]``; an inner knot repeats at most ``p`` times.
        ``None`` (default) is the clamped uniform vector ``bspline_knots(n, p)``.
    closed : bool
        A closed curve: the control points are wrapped by ``P_0 … P_{p-1}`` on the
        periodic knot vector ``bspline_knots(n, p, "closed")`` (``knots`` must be ``None``);
        the curve is ``C^{p-1}`` everywhere, the join at ``t = 0 ≡ 1`` too.
    extrapolate : bool
        Continue the first and last pieces past ``t = 0`` and ``t = 1``.

    Attributes
    ----------
    control_points : the control points given (read-only), shape ``(n, d)``
    knots : the knot vector (read-only); for a closed curve the periodic one, of the
        ``n + p`` wrapped control points
    domain : ``(u_p, u_n)``, the knot values that ``t = 0`` and ``t = 1`` map to
    breakpoints : the parameters ``t`` of the distinct knots in the domain, where the
        segments meet (equally spaced for the kinds of :func:`bspline_knots`)

    Raises
    ------
    ValueError
        For too few or non-finite control points, an invalid knot vector (wrong length,
        decreasing, outside ``[0, 1]``, an empty domain, a knot repeated more than ``p``
        times inside), or ``knots`` given for a closed curve.
    TypeError
        If ``degree`` is not an integer, or ``closed`` or ``extrapolate`` not a bool.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> spline = sl.BSpline([[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]])
    >>> spline(0.0).tolist(), spline(1.0).tolist()  # clamped: through the end points
    ([0.0, 0.0], [6.0, 1.0])
    >>> spline.n_segments, spline.basis(0.3).sum().round(12)
    (2, np.float64(1.0))
    >>> spline.to_bezier()[0].tolist()  # the first segment as a cubic Bézier curve
    [[0.0, 0.0], [1.0, 2.0], [2.0, 2.5], [2.75, 2.0]]
    """

    def __init__(
        self,
        control_points: npt.ArrayLike,
        degree: int = 3,
        knots: npt.ArrayLike | None = None,
        *,
        closed: bool = False,
        extrapolate: bool = False,
    ):
        degree = as_int(degree, "degree", minimum=1)
        self._closed = as_flag(closed, "closed")
        extrapolate = as_flag(extrapolate, "extrapolate")
        if self._closed:
            if knots is not None:
                raise ValueError(
                    "a closed BSpline uses the periodic knot vector bspline_knots(n, degree, "
                    "'closed'); leave knots out"
                )
            points = as_points(
                control_points, "control_points", minimum=3, needs="a closed BSpline"
            )
            wrapped = points[np.arange(points.shape[0] + degree) % points.shape[0]]
            knot_vector = bspline_knots(points.shape[0], degree, "closed")
        else:
            points = as_points(
                control_points,
                "control_points",
                minimum=degree + 1,
                needs=f"a BSpline of degree {degree}",
            )
            wrapped = points
            if knots is None:
                knot_vector = bspline_knots(points.shape[0], degree)
            else:
                knot_vector = _as_knots(knots, points.shape[0], degree)
        self._control_points = owned(points)
        self._control = self._control_points if wrapped is points else owned(wrapped)
        self._knots = owned(knot_vector)
        count = self._control.shape[0]
        self._domain = (float(self._knots[degree]), float(self._knots[count]))
        low, high = self._domain
        inside = self._knots[degree : count + 1]
        distinct = np.unique(inside)
        self._width = high - low
        breakpoints = (distinct - low) / self._width
        breakpoints[-1] = 1.0
        self._breaks = owned(breakpoints)
        segments = distinct.shape[0] - 1
        self._uniform = bool(
            np.abs(breakpoints - np.arange(segments + 1) / segments).max() <= 4e-16 * segments
        )
        self._spans = _nonempty_span(self._knots, distinct[:-1], low, high)
        self._bezier: np.ndarray | None = None
        self._bernstein: dict[int, np.ndarray] = {}
        self._init_pieces(segments, degree, points.shape[1], extrapolate=extrapolate)

    @property
    def control_points(self) -> np.ndarray:
        """The control points given, shape ``(n, d)`` (read-only)."""
        return self._control_points

    @property
    def knots(self) -> np.ndarray:
        """The knot vector (read-only); for a closed curve the periodic one of the
        ``n + p`` wrapped control points."""
        return self._knots

    @property
    def domain(self) -> tuple[float, float]:
        """``(u_p, u_n)``, the knot values that ``t = 0`` and ``t = 1`` map to."""
        return self._domain

    @property
    def closed(self) -> bool:
        """Whether the curve is closed (periodic knots, wrapped control points)."""
        return self._closed

    # -- the Bézier segments, which the piecewise-polynomial engine evaluates -------------

    def _bezier_points(self) -> np.ndarray:
        """The Bézier control points of every segment (read-only, computed once)."""
        if self._bezier is None:
            p = self.degree
            a, b = self.knots[self._spans], self.knots[self._spans + 1]
            use_b = np.arange(p)[None, :] < np.arange(p + 1)[:, None]  # (K, p): level < k
            arguments = np.where(use_b[None], b[:, None, None], a[:, None, None])
            levels = _blossoms(self._control, self.knots, p, self._spans, arguments)
            self._bezier = read_only(np.ascontiguousarray(levels[-1][:, :, 0, :]))
        return self._bezier

    def to_bezier(self) -> np.ndarray:
        """The Bézier control points of every segment, shape ``(segments, p + 1, d)``.

        Control point ``k`` of the segment over the knot span ``[a, b]`` is the blossom
        ``f(b, …, b, a, …, a)`` with ``k`` arguments ``b``: de Boor's cascade with ``b``
        in its first ``k`` levels and ``a`` in the others. For the uniform cubic the
        inner two are at the thirds of the control polygon's middle leg.
        """
        return self._bezier_points().copy()

    def segment(self, i: int) -> BezierCurve:
        """Segment ``i`` as the :class:`BezierCurve` of its control points, in ``u ∈ [0, 1]``.

        (A Bézier curve rather than monomial coefficients: exact at any degree.) Negative
        ``i`` counts from the end; ``ValueError`` if there is no segment ``i``.
        """
        return BezierCurve(self._bezier_points()[self._segment_index(i)])

    def _compute_table(self) -> np.ndarray:  # (S, p + 1, d), monomial in the local u
        # for coefficients and extrapolation; curve(t), sample() and segment() use Bernstein
        matrix = _monomial_from_bezier(np.eye(self.degree + 1))
        return np.ascontiguousarray(np.matmul(matrix, self._bezier_points()))

    def _derivative_bezier(self, order: int) -> np.ndarray:
        """The Bézier points of every segment of ``d^order c / du^order``, in knot units.

        Shape ``(S, p + 1 - order, d)``. From the derivative's own B-spline, de Boor's
        differences ``Q_i = p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1})`` on the knots
        without their ends (as scipy's ``BSpline.derivative``), then its segments'
        blossoms: differencing a segment's own Bézier points instead would divide their
        rounding by the span's width to the ``order``, in a narrow span (1e-3 of the
        domain) a million ulps of the second derivative.
        """
        control, knots, p = self._control, self.knots, self.degree
        for _ in range(order):
            n = control.shape[0]
            gap = (knots[p + 1 : p + n] - knots[1:n])[:, None]
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                # a zero gap belongs to a function that vanishes on the domain
                control = np.where(gap > 0.0, p * np.diff(control, axis=0) / gap, 0.0)
            knots, p = knots[1:-1], p - 1
        spans = self._spans - order
        a, b = self.knots[self._spans], self.knots[self._spans + 1]
        use_b = np.arange(p)[None, :] < np.arange(p + 1)[:, None]  # (K, p): level < k
        arguments = np.where(use_b[None], b[:, None, None], a[:, None, None])
        with np.errstate(over="ignore", invalid="ignore"):  # Curve reports overflow
            levels = _blossoms(control, knots, p, spans, arguments)
        return np.ascontiguousarray(levels[-1][:, :, 0, :])

    def _bernstein_table(self, order: int) -> np.ndarray:
        """The Bézier points of every segment's ``order``-th derivative in ``t``.

        Shape ``(d, p + 1 - order, S)``, one contiguous row per coordinate and index:
        :meth:`_derivative_bezier` times the chain rule ``(u_n - u_p)^order``, and up to
        degree ``_FOLD_MAX_DEGREE`` times the binomials of the weights.
        """
        cached = self._bernstein.get(order)
        if cached is None:
            points = self._bezier_points() if not order else self._derivative_bezier(order)
            with np.errstate(over="ignore", invalid="ignore"):  # Curve reports overflow
                if order:
                    points = points * self._width**order
                if self.degree - order <= _FOLD_MAX_DEGREE:
                    points = points * _binomials(self.degree - order)[None, :, None]
            cached = np.ascontiguousarray(points.transpose(2, 1, 0))
            self._bernstein[order] = cached
        return cached

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        if order > self.degree:
            return np.zeros((t.shape[0], self._dimension))
        if self._extrapolate:  # past the ends: the end pieces' monomials continue
            outside = (t < 0.0) | (t > 1.0)
            if outside.any():
                out = np.empty((t.shape[0], self._dimension))
                out[outside] = super()._evaluate(t[outside], order)
                out[~outside] = self._evaluate(t[~outside], order)
                return out
        return _bernstein_values(self._bernstein_table(order), self._locate, t)

    # -- segments of unequal length (a general knot vector) --------------------------------

    @property
    def breakpoints(self) -> np.ndarray:
        """The parameter values where segments meet, ends included."""
        return self._breaks

    def _width_factor(self, order: int) -> np.ndarray | None:
        return None if self._uniform else self._factor(order)

    def _factor(self, order: int) -> np.ndarray:
        """``(1 / (S w_i))^order``: the engine's chain rule ``S^order`` made ``1 / w_i^order``."""
        return (1.0 / (np.diff(self._breaks) * self.n_segments)) ** order

    def _locate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if self._uniform:
            return super()._locate(t)
        index = np.searchsorted(self._breaks, t, side="right") - 1
        np.clip(index, 0, self.n_segments - 1, out=index)
        start = self._breaks[index]
        width = self._breaks[index + 1] - start
        return index, (t - start) / width

    def _coefficients_by_coordinate(self, order: int) -> np.ndarray:
        cached = self._by_coordinate.get(order)
        if cached is None:
            cached = super()._coefficients_by_coordinate(order)
            if order and not self._uniform:
                cached = np.ascontiguousarray(cached * self._factor(order))
                self._by_coordinate[order] = cached
        return cached

    def sample_parameters(self, per_segment: int = 16) -> np.ndarray:
        """The parameter values that :meth:`sample` evaluates: ``per_segment`` equal steps
        in every segment, plus ``t = 1``; shape ``(S·per_segment + 1,)``."""
        if self._uniform:
            return super().sample_parameters(per_segment)
        per_segment = as_int(per_segment, "per_segment", minimum=1)
        start, width = self._breaks[:-1, None], np.diff(self._breaks)[:, None]
        steps = start + width * (np.arange(per_segment) / per_segment)
        return np.append(steps.ravel(), 1.0)

    def _sample_parts(
        self, per_segment: int, order: int
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        # The Bézier points of the derivative with the Bernstein sample matrix (what
        # curve(t) computes too); the engine multiplies by S^order after
        if not order:
            points = self._bezier_points()
        else:
            with np.errstate(over="ignore", invalid="ignore"):
                scale = (self._width / self.n_segments) ** order
                points = self._derivative_bezier(order) * scale
        degree = self.degree - order
        matrix = _bernstein_sample_matrix(degree, self._dimension, per_segment)
        return points.reshape(self.n_segments, -1), matrix, points[-1, -1]

    # -- the B-spline's own tools -----------------------------------------------------------

    def _knot_values(self, t: npt.ArrayLike) -> tuple[np.ndarray, bool]:
        """Validated ``t`` mapped to the knot values ``u = u_p + t (u_n - u_p)``."""
        array, scalar = as_parameter(t, extrapolate=self._extrapolate)
        return self.domain[0] + array * self._width, scalar

    def span(self, t: npt.ArrayLike) -> int | np.ndarray:
        """The knot span ``j`` of each ``t``: the curve there is shaped by ``P_{j-p} … P_j``.

        An int for a scalar ``t``, an int array otherwise (indices into the wrapped
        control points of a closed curve: take them modulo ``n``).
        """
        x, scalar = self._knot_values(t)
        span = _nonempty_span(self.knots, x, *self.domain)
        return int(span[0]) if scalar else span

    def basis(self, t: npt.ArrayLike) -> np.ndarray:
        """The basis functions at ``t``: ``curve(t) = basis(t) @ control_points``.

        Shape ``(m, n)`` (``(n,)`` for a scalar ``t``): column ``i`` is ``N_{i,p}`` at the
        knot value of ``t``. Each row sums to 1 and has at most ``p + 1`` non-zero
        entries. For a closed curve the columns of the wrapped copies are added to their
        originals (the periodic basis).
        """
        x, scalar = self._knot_values(t)
        basis = _cox_de_boor(self.knots, self.degree, x)
        if self.closed:  # wrapped column j is control point j mod n (p may exceed n)
            n = self.control_points.shape[0]
            folded = np.zeros((basis.shape[0], n))
            for start in range(0, basis.shape[1], n):
                block = basis[:, start : start + n]
                folded[:, : block.shape[1]] += block
            basis = folded
        return basis[0] if scalar else basis

    def de_boor(self, t: npt.ArrayLike) -> list[np.ndarray]:
        """de Boor's cascade at ``t``: the ``p + 1`` levels, as :func:`de_boor`."""
        x, scalar = self._knot_values(t)
        span = _nonempty_span(self.knots, x, *self.domain)
        arguments = np.broadcast_to(x[:, None, None], (x.shape[0], 1, self.degree))
        cascade = _blossoms(self._control, self.knots, self.degree, span, arguments)
        levels = [level[:, 0] for level in cascade]
        if scalar:
            return [np.array(level[0]) for level in levels]
        return [np.array(level) for level in levels]

    def insert_knot(self, knot: float, times: int = 1) -> BSpline:
        """The same curve with ``knot`` inserted ``times`` times (Boehm's algorithm).

        ``knot`` is a knot value strictly inside the domain (for the default clamped knots,
        the parameter ``t`` itself). Each insertion adds one control point: those of the
        ``p`` affected ones are replaced by points on the polygon's legs::

            Q_i = (1 - α_i) P_{i-1} + α_i P_i,   α_i = (u - u_i) / (u_{i+p} - u_i)

        for ``i = j - p + 1 … j`` (``u`` in span ``j``). The result traces the same curve
        for the same ``t``; a closed curve becomes an open B-spline on its periodic knots.
        """
        knot = as_real(knot, "knot")
        times = as_int(times, "times", minimum=1)
        low, high = self.domain
        if not low < knot < high:
            raise ValueError(
                f"knot must lie strictly inside the domain ({low!r}, {high!r}), got {knot!r}"
            )
        present = int(np.count_nonzero(self.knots == knot))
        if present + times > self.degree:
            raise ValueError(
                f"knot {knot!r} is there {present} time(s) already; inserting it {times} more "
                f"would exceed multiplicity {self.degree}, the most an inner knot may have for "
                f"degree {self.degree}"
            )
        points, knots, p = np.array(self._control), np.array(self.knots), self.degree
        for _ in range(times):
            j = int(np.searchsorted(knots, knot, side="right") - 1)
            i = np.arange(j - p + 1, j + 1)
            alpha = ((knot - knots[i]) / (knots[i + p] - knots[i]))[:, None]
            inner = (1.0 - alpha) * points[i - 1] + alpha * points[i]
            points = np.vstack([points[: j - p + 1], inner, points[j:]])
            knots = np.insert(knots, j + 1, knot)
        return BSpline(points, p, knots, extrapolate=self.extrapolate)

    def __repr__(self) -> str:
        shape = "closed" if self.closed else f"knots={self.knots.shape[0]}"
        return (
            f"BSpline(degree={self.degree}, control_points={self.control_points.shape[0]}, "
            f"{shape}, segments={self.n_segments}, dimension={self.dimension})"
        )


def de_boor(
    control_points: npt.ArrayLike,
    t: npt.ArrayLike,
    degree: int = 3,
    knots: npt.ArrayLike | None = None,
    *,
    closed: bool = False,
    extrapolate: bool = False,
) -> list[np.ndarray]:
    """de Boor's cascade at ``t``: a list of ``p + 1`` levels, the B-spline's de Casteljau.

    Level 0 holds the ``p + 1`` control points ``P_{j-p} … P_j`` that act in the knot span
    ``j`` of ``u = u_p + t (u_n - u_p)``; level ``r`` lerps each pair of neighbours::

        P_i^r = (1 - α) P_{i-1}^{r-1} + α P_i^{r-1},   α = (u - u_i) / (u_{i+p+1-r} - u_i)

    and the last level is the curve point. For a scalar ``t`` level ``r`` has shape
    ``(p + 1 - r, d)``; for ``m`` values ``(m, p + 1 - r, d)``. ``knots``, ``closed`` and
    ``extrapolate`` as for :class:`BSpline` (``knots=None``: clamped uniform);
    :meth:`BSpline.span` tells which control points level 0 holds.

    Parameters
    ----------
    control_points : array-like, shape ``(n, d)``
    t : float or array-like of shape ``(m,)``
        Parameter values in ``[0, 1]`` (any finite values with ``extrapolate=True``).
    degree : int, default 3
    knots : array-like, shape ``(n + p + 1,)``, optional
    closed, extrapolate : bool, default False
        As for :class:`BSpline`.

    Returns
    -------
    list of numpy.ndarray
        The ``p + 1`` levels of the cascade, the last one the curve point.

    Raises
    ------
    ValueError, TypeError
        As for :class:`BSpline`, and for a ``t`` outside ``[0, 1]`` without ``extrapolate``.

    Examples
    --------
    >>> import splinelab as sl
    >>> levels = sl.de_boor([[0, 0], [1, 2], [3, 3], [4, 0]], 0.5)
    >>> [level.shape for level in levels]
    [(4, 2), (3, 2), (2, 2), (1, 2)]
    >>> levels[-1][0].tolist()  # with four points and clamped knots: the Bézier curve
    [2.0, 1.875]
    """
    spline = BSpline(control_points, degree, knots, closed=closed, extrapolate=extrapolate)
    return spline.de_boor(t)
