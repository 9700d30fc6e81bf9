"""Differential geometry of any curve: tangent, normal, curvature, length, continuity at joins.

For a curve ``c(t)`` with velocity ``c'`` and acceleration ``c''``::

    T = c' / |c'|                      (unit tangent)
    N = T rotated by +90°              (unit normal, in 2-D)
    κ = (x' y'' - y' x'') / |c'|³      (signed curvature, in 2-D; > 0 turning left)
    L = ∫_{t0}^{t1} |c'(t)| dt         (arc length)
"""

from __future__ import annotations

import itertools
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from ._validation import as_flag, as_int, as_parameter, as_points, as_real, as_vector
from .curve import (
    _MONOMIAL_MAX_DEGREE,
    Curve,
    PiecewisePolynomial,
    PolynomialCurve,
    _derivative_factors,
    row_norms,
)

__all__ = [
    "unit_tangent",
    "unit_normal",
    "curvature",
    "arc_length",
    "ArcLengthWarning",
    "parameter_at_length",
    "ArcLengthTable",
    "Continuity",
    "continuity",
    "convex_hull",
    "distance_outside",
    "line_crossings",
    "self_crossings",
    "Defects",
    "segment_defects",
    "one_sided_curvatures",
    "one_sided_derivatives",
]

_GAUSS_ORDER = 10  # exact for polynomials of degree 19 on each interval
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(_GAUSS_ORDER)
#: Per-interval acceptance: the halves agree with the whole to this fraction of the
#: interval's length plus its share (by width) of the total, so the accepted errors
#: add up to at most 2·_ARC_RTOL of the length however many intervals there are.
_ARC_RTOL = 1e-13
#: The adaptive rule stops halving (and warns) past this many intervals, or 64 per
#: starting interval if that is more: a 60,000-segment spline needs far fewer.
_MAX_INTERVALS = 2_000_000
_MAX_INTERVALS_PER_START = 64
#: Above this degree the zeros of c'·c'' are found by sampling and bisection instead of
#: the eigenvalues of companion matrices of its monomial coefficients.
_COMPANION_MAX_DEGREE = 12
_EPS = np.finfo(float).eps
#: How many ulps of its coordinates a curve's points are taken to be known to, for the
#: floor of the arc length's accuracy (a length below that is mostly rounding).
_POSITION_ULPS = 4.0
#: A curve shorter than this many times that rounding counts as tiny.
_TINY_CURVE = 2.0**20


class ArcLengthWarning(RuntimeWarning):
    """The adaptive arc-length rule stopped before every interval met its tolerance."""


def _check_curve(curve: Any, name: str = "curve") -> None:
    if not isinstance(curve, Curve):
        raise TypeError(
            f"{name} must be a splinelab curve (e.g. BezierCurve, CardinalSpline), "
            f"got {type(curve).__name__}"
        )


def _velocity(
    curve: Curve, t: npt.ArrayLike, what: str
) -> tuple[np.ndarray, bool, np.ndarray, np.ndarray]:
    _check_curve(curve)
    array, scalar = as_parameter(t, extrapolate=curve.extrapolate)
    velocity = curve._evaluate(array, 1)
    speed = row_norms(velocity)  # scaled: no overflow at 1e154, no underflow at 1e-300
    if not (speed > 0.0).all():
        bad = array[~(speed > 0.0)][0]
        raise ValueError(
            f"{what} is undefined at t={float(bad)!r}: the derivative c'(t) there is the zero "
            "vector (e.g. coincident control points or a zero tangent), so the curve has "
            "no direction at that parameter"
        )
    if not np.isfinite(speed).all():
        bad = array[~np.isfinite(speed)][0]
        raise ValueError(f"{what} at t={float(bad)!r}: the derivative c'(t) overflows a float")
    return array, scalar, velocity, speed


def unit_tangent(curve: Curve, t: npt.ArrayLike) -> np.ndarray:
    """The unit tangent ``T(t) = c'(t) / |c'(t)|``, shaped like ``curve(t)``.

    Parameters
    ----------
    curve : Curve
        Any splinelab curve.
    t : float or array_like, shape ``(m,)``
        Parameter values in the curve's domain.

    Returns
    -------
    ndarray, shape ``(d,)`` or ``(m, d)``

    Raises
    ------
    ValueError
        Where ``c'(t)`` is the zero vector, or ``t`` is outside the domain.
    TypeError
        If ``curve`` is not a splinelab curve.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.unit_tangent(sl.PiecewiseLinear([[0, 0], [3, 4]]), 0.5)
    array([0.6, 0.8])
    """
    _, scalar, velocity, speed = _velocity(curve, t, "unit_tangent")
    tangent = velocity / speed[:, None]
    return tangent[0] if scalar else tangent


def unit_normal(curve: Curve, t: npt.ArrayLike) -> np.ndarray:
    """The unit normal of a 2-D curve: the unit tangent turned by +90°, ``(-T_y, T_x)``.

    It points to the left of the direction of travel, towards the centre of curvature
    where the signed curvature is positive.

    Parameters
    ----------
    curve : Curve
        A splinelab curve in the plane (``dimension == 2``).
    t : float or array_like, shape ``(m,)``
        Parameter values in the curve's domain.

    Returns
    -------
    ndarray, shape ``(2,)`` or ``(m, 2)``

    Raises
    ------
    ValueError
        If the curve is not 2-D, where ``c'(t)`` is the zero vector, or for ``t``
        outside the domain.
    TypeError
        If ``curve`` is not a splinelab curve.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.unit_normal(sl.PiecewiseLinear([[0, 0], [3, 4]]), 0.5)
    array([-0.8,  0.6])
    """
    _check_curve(curve)
    if curve.dimension != 2:
        raise ValueError(
            f"unit_normal needs a 2-D curve, got a curve with {curve.dimension} coordinates"
        )
    _, scalar, velocity, speed = _velocity(curve, t, "unit_normal")
    normal = np.column_stack([-velocity[:, 1], velocity[:, 0]]) / speed[:, None]
    return normal[0] if scalar else normal


def curvature(curve: Curve, t: npt.ArrayLike) -> float | np.ndarray:
    """The curvature at ``t``: signed in 2-D, ``κ = (x' y'' - y' x'') / |c'|³``.

    In other dimensions the unsigned ``κ = sqrt(|c'|² |c''|² - (c'·c'')²) / |c'|³``.
    Computed as ``|T × (c''/|c'|)| / |c'|`` so that no power of ``|c'|`` overflows or
    underflows: a curve scaled by ``s`` has curvature ``κ / s`` for any ``s`` a float holds.

    Parameters
    ----------
    curve : Curve
        Any splinelab curve.
    t : float or array_like, shape ``(m,)``
        Parameter values in the curve's domain.

    Returns
    -------
    float or ndarray, shape ``(m,)``

    Raises
    ------
    ValueError
        Where ``c'(t)`` is the zero vector, or ``t`` is outside the domain.
    TypeError
        If ``curve`` is not a splinelab curve.

    Examples
    --------
    >>> import splinelab as sl
    >>> parabola = sl.PolynomialCurve([[0, 0], [1, 0], [0, 1]])  # (t, t²)
    >>> sl.curvature(parabola, 0.0)  # 2 / (1 + 4t²)^(3/2)
    2.0
    """
    array, scalar, velocity, speed = _velocity(curve, t, "curvature")
    tangent = velocity / speed[:, None]
    acceleration = curve._evaluate(array, 2) / speed[:, None]  # c'' / |c'|
    if curve.dimension == 2:
        cross = tangent[:, 0] * acceleration[:, 1] - tangent[:, 1] * acceleration[:, 0]
    else:
        # |T|²|a|² - (T·a)² as the sum of squared 2x2 minors (Lagrange's identity):
        # no cancellation, so a straight line gets κ ≈ 0 rather than ~sqrt(eps)
        outer = tangent[:, :, None] * acceleration[:, None, :]
        minors = outer - outer.transpose(0, 2, 1)
        largest = np.abs(minors).max(axis=(1, 2), initial=0.0)
        unit = minors / np.where(largest > 0.0, largest, 1.0)[:, None, None]
        cross = largest * np.sqrt(0.5 * np.einsum("ijk,ijk->i", unit, unit))
    kappa = cross / speed
    return float(kappa[0]) if scalar else kappa


def _breakpoints(curve: Curve) -> np.ndarray:
    points = getattr(curve, "breakpoints", None)
    return np.asarray(points, dtype=float) if points is not None else np.array([0.0, 1.0])


def _gauss(curve: Curve, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Gauss–Legendre estimate of ``∫ |c'|`` over each interval ``[lo_j, hi_j]``."""
    half = 0.5 * (hi - lo)
    nodes = (0.5 * (hi + lo))[:, None] + half[:, None] * _GAUSS_X
    velocity = curve._evaluate(nodes.reshape(-1), 1)
    speed = row_norms(velocity).reshape(nodes.shape)
    return half * (speed @ _GAUSS_W)


def _segment_table(curve: Curve) -> np.ndarray | None:
    """Monomial coefficients ``(S, degree + 1, d)`` of the curve's pieces in ``u``, if cheap."""
    if isinstance(curve, PiecewisePolynomial):
        if curve.degree > _COMPANION_MAX_DEGREE:
            return None
        return curve._table
    if isinstance(curve, PolynomialCurve):
        return curve.coefficients[None] if curve.degree <= _COMPANION_MAX_DEGREE else None
    # a Bézier curve, known by its control points and monomial coefficients (geometry does
    # not import bezier, so that bezier may use geometry); a rational curve has no
    # coefficients: its speed is no polynomial
    degree = getattr(curve, "degree", None)
    coefficients = getattr(curve, "coefficients", None)
    if (
        hasattr(curve, "control_points")
        and isinstance(degree, int)
        and isinstance(coefficients, np.ndarray)
    ):
        return coefficients[None] if degree <= _COMPANION_MAX_DEGREE else None
    return None


def _real_roots(poly: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """Real roots of many polynomials (ascending coefficients, one row each).

    Returns ``(rows, roots)`` pairs, one per effective degree ``k``: ``roots`` has shape
    ``(len(rows), k)``, with NaN where a root is not real.
    """
    length = poly.shape[1]
    size = np.abs(poly).max(axis=1, keepdims=True)
    size[size == 0.0] = 1.0
    poly = poly / size
    # the effective degree: leading coefficients below 1e-12 of the largest are dropped
    # (they only move roots far outside [0, 1], where nothing is split)
    significant = np.abs(poly) > 1e-12
    degree = np.where(significant.any(axis=1), length - 1 - np.argmax(significant[:, ::-1], 1), 0)
    out = []
    for k in np.unique(degree):
        if k < 1:
            continue
        rows = np.flatnonzero(degree == k)
        monic = poly[rows, :k] / poly[rows, k : k + 1]
        companion = np.zeros((rows.size, k, k))
        companion[:, np.arange(1, k), np.arange(k - 1)] = 1.0
        companion[:, :, -1] = -monic
        roots = np.linalg.eigvals(companion)
        real = np.abs(roots.imag) <= 1e-7 * (1.0 + np.abs(roots.real))
        found = np.where(real, roots.real, np.nan)
        out.append((rows, _polished(poly[rows, : k + 1], found)))
    return out


def _polished(poly: np.ndarray, roots: np.ndarray, steps: int = 3) -> np.ndarray:
    """``roots`` of the polynomials ``poly`` (ascending, one row each) after Newton steps
    on the polynomial itself, each kept only where it makes ``|p|`` smaller.

    A companion matrix's eigenvalues are accurate relative to the largest root: with a
    tiny leading coefficient (a root far away), a root in ``[0, 1]`` may be off by 1e-5,
    and a split there misses the kink it is for.
    """

    def horner(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        value, slope = np.zeros_like(t), np.zeros_like(t)
        for column in range(poly.shape[1] - 1, -1, -1):
            slope = slope * t + value
            value = value * t + poly[:, column, None]
        return value, slope

    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        value, slope = horner(roots)
        for _ in range(steps):
            moved = roots - np.where(slope != 0.0, value / slope, 0.0)
            new_value, new_slope = horner(moved)
            better = np.abs(new_value) < np.abs(value)
            roots = np.where(better, moved, roots)
            value = np.where(better, new_value, value)
            slope = np.where(better, new_slope, slope)
    return roots


def _speed_critical_points(curve: Curve, t0: float, t1: float) -> np.ndarray:
    """Parameters in ``(t0, t1)`` where ``|c'|`` has a critical point: ``c'·c'' = 0``.

    Among them every zero of the speed (a cusp, a turn-back), where ``|c'|`` has a kink
    that Gauss–Legendre does not resolve; splitting there makes every piece smooth.
    Exact for polynomial pieces of degree up to 12 (eigenvalues of companion matrices of
    ``c'·c''``, degree ``2p - 3``); above it by sampling and bisection.
    """
    table = _segment_table(curve)
    if table is None:
        return _critical_points_by_sampling(curve, t0, t1)
    segments, count, _ = table.shape
    p = count - 1
    if p < 2:
        return np.empty(0)
    breaks = np.linspace(0.0, 1.0, segments + 1)
    first = max(0, int(np.searchsorted(breaks, t0, side="right")) - 1)
    last = min(segments - 1, max(first, int(np.searchsorted(breaks, t1, side="left")) - 1))
    pieces = table[first : last + 1]
    powers = np.arange(1, count, dtype=float)
    d1 = pieces[:, 1:, :] * powers[None, :, None]  # c'(u), degree p - 1
    d2 = d1[:, 1:, :] * powers[None, : p - 1, None]  # c''(u), degree p - 2
    scale = np.abs(d1).max(axis=(1, 2), keepdims=True)
    scale[scale == 0.0] = 1.0
    d1, d2 = d1 / scale, d2 / scale  # c'·c'' up to a positive factor: no overflow
    product = np.zeros((pieces.shape[0], 2 * p - 2))
    for i in range(p):
        for j in range(p - 1):
            product[:, i + j] += np.einsum("sc,sc->s", d1[:, i, :], d2[:, j, :])
    found = [np.empty(0)]
    for rows, roots in _real_roots(product):
        index = (rows + first)[:, None]
        # a root outside its segment's [0, 1] belongs to the polynomial, not the curve,
        # except past the ends, where the first and last segments continue
        inside = (roots > 0.0) & (roots < 1.0)
        inside |= (roots <= 0.0) & (index == 0)
        inside |= (roots >= 1.0) & (index == segments - 1)
        found.append(((index + roots) / segments)[inside])  # local u to t
    t = np.concatenate(found)
    return np.unique(t[(t > t0) & (t < t1)])


def _critical_points_by_sampling(curve: Curve, t0: float, t1: float) -> np.ndarray:
    """Sign changes of ``c'·c''`` on a fine grid, refined by bisection (any curve)."""
    degree = int(getattr(curve, "degree", 16))
    count = int(min(max(64, 8 * (degree + 1)), 8192))
    grid = np.linspace(t0, t1, count + 1)

    def sign(t: np.ndarray) -> np.ndarray:
        v, a = curve._evaluate(t, 1), curve._evaluate(t, 2)
        v = v / np.where(row_norms(v) > 0, row_norms(v), 1.0)[:, None]
        a = a / np.where(row_norms(a) > 0, row_norms(a), 1.0)[:, None]
        return np.sign(np.einsum("ij,ij->i", v, a))

    s = sign(grid)
    change = np.flatnonzero(s[:-1] * s[1:] < 0)
    zeros = grid[1:-1][s[1:-1] == 0]
    lo, hi, s_lo = grid[change], grid[change + 1], s[change]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        s_mid = sign(mid)
        left = s_mid * s_lo <= 0
        hi, lo = np.where(left, mid, hi), np.where(left, lo, mid)
    return np.unique(np.concatenate([zeros, 0.5 * (lo + hi)]))


def _length_table(curve: Curve, t0: float, t1: float) -> tuple[np.ndarray, np.ndarray]:
    """Adaptive Gauss–Legendre: sorted interval starts ``a`` (ending with ``t1``) and lengths.

    Intervals start at the segment breakpoints (where the curve may be only C^0) and at
    the critical points of the speed (cusps, turn-backs), so that ``|c'|`` is smooth on
    each, and are halved until the two halves agree with the whole to ``_ARC_RTOL`` of
    the total.
    """
    breaks = _breakpoints(curve)
    inner = breaks[(breaks > t0) & (breaks < t1)]
    critical = _speed_critical_points(curve, t0, t1)
    edges = np.unique(np.concatenate([[t0], inner, critical, [t1]]))
    lo, hi = edges[:-1], edges[1:]
    whole = _gauss(curve, lo, hi)
    scale = max(float(np.sum(whole)), np.finfo(float).tiny)
    # The points themselves are known to an ulp of their coordinates: a curve not much
    # longer than those ulps (a tiny arc far from the origin) may have a speed that is
    # mostly rounding, which no halving resolves; its length is known to about that much.
    magnitude = float(np.abs(curve._evaluate(edges, 0)).max())
    rounding = float(_POSITION_ULPS * _EPS * magnitude)
    if scale > _TINY_CURVE * rounding:
        rounding = 0.0
    per_width = max(_ARC_RTOL * scale, rounding) / (t1 - t0)
    budget = max(_MAX_INTERVALS, _MAX_INTERVALS_PER_START * lo.size)
    done_lo: list[np.ndarray] = []
    done_len: list[np.ndarray] = []
    done = 0
    unresolved = 0.0
    while lo.size:
        mid = 0.5 * (lo + hi)
        left, right = _gauss(curve, lo, mid), _gauss(curve, mid, hi)
        halves = left + right
        error = np.abs(halves - whole)
        width = hi - lo
        reach = np.maximum(np.maximum(np.abs(lo), np.abs(hi)), 1.0)
        # the rounding floor: t itself is known to an ulp, a noticeable share of a tiny
        # interval (1e-11 of a segment of a 60,000-segment spline)
        floor = 16.0 * _EPS * reach / width
        converged = error <= (_ARC_RTOL + floor) * np.abs(halves) + per_width * width
        # an interval a few ulps wide cannot be halved further
        converged |= width <= 8.0 * _EPS * reach
        if done + 2 * lo.size > budget:
            unresolved = float(np.sum(error[~converged]))
            converged[:] = True
        done_lo += [lo[converged], mid[converged]]
        done_len += [left[converged], right[converged]]
        done += 2 * int(np.count_nonzero(converged))
        keep = ~converged
        lo = np.concatenate([lo[keep], mid[keep]])
        hi = np.concatenate([mid[keep], hi[keep]])
        whole = np.concatenate([left[keep], right[keep]])
    measured = sum(float(np.sum(part)) for part in done_len)
    if measured == 0.0:
        pass  # a point (every speed measured is 0): its length is 0, nothing is uncertain
    elif rounding >= scale:  # what was measured is rounding only
        warnings.warn(
            f"arc length: the curve is no longer than the rounding of its coordinates "
            f"(about {rounding:.1g} at {magnitude:.3g}), so the result, "
            f"{measured:.3g}, is that rounding, not its "
            "length (move the curve nearer the origin, or "
            "scale it up, to measure it)",
            ArcLengthWarning,
            stacklevel=3,
        )
    elif rounding > _ARC_RTOL * scale:
        warnings.warn(
            f"arc length: the curve is only about {scale / (_EPS * magnitude):.3g} ulps of "
            f"its coordinates ({magnitude:.3g}) long, so rounding of its points alone makes "
            f"the result uncertain by about {rounding / scale:.1e} of the length (move the "
            "curve nearer the origin, or scale it up, to measure it)",
            ArcLengthWarning,
            stacklevel=3,
        )
    elif unresolved > _ARC_RTOL * scale:
        warnings.warn(
            f"arc length: stopped halving at {done:,} intervals before all of them met "
            f"the tolerance; the result may be off by up to about {unresolved / scale:.1e} "
            "of the length (split the curve into parts, or measure shorter stretches)",
            ArcLengthWarning,
            stacklevel=3,
        )
    starts = np.concatenate(done_lo) if done_lo else np.empty(0)
    lengths = np.concatenate(done_len) if done_len else np.empty(0)
    order = np.argsort(starts)
    return np.append(starts[order], t1), lengths[order]


def _check_bounds(curve: Any, t0: Any, t1: Any) -> tuple[float, float]:
    _check_curve(curve)
    t0, t1 = as_real(t0, "t0"), as_real(t1, "t1")
    as_parameter(np.array([t0, t1]), extrapolate=curve.extrapolate, name="t0 and t1")
    if t0 > t1:
        raise ValueError(f"t0 must not exceed t1, got t0={t0!r} > t1={t1!r}")
    return t0, t1


def arc_length(curve: Curve, t0: float = 0.0, t1: float = 1.0) -> float:
    """The length ``∫_{t0}^{t1} |c'(t)| dt`` of the curve between two parameter values.

    Gauss–Legendre quadrature (10 points) on intervals that start at every segment
    breakpoint and at every critical point of the speed ``|c'|`` (where ``c'·c'' = 0``:
    cusps, turn-backs, the tightest point of a near-cusp), halved adaptively until the
    estimate has converged to about 1e-13 of the length.

    Parameters
    ----------
    curve : Curve
        Any splinelab curve.
    t0, t1 : float
        The parameter interval, ``t0 <= t1``, in the curve's domain.

    Returns
    -------
    float
        The length; relative error below about 1e-12 on every interval, across cusps and
        turn-backs too, for coordinates of any magnitude a float holds (the speed is
        computed scaled, so 1e154 or 1e-300 neither overflows nor underflows).

    Raises
    ------
    ValueError
        If ``t0 > t1`` or either lies outside the domain.
    TypeError
        If ``curve`` is not a splinelab curve, or ``t0``, ``t1`` not real numbers.

    Warns
    -----
    ArcLengthWarning
        If the work reaches its limit (2 million intervals, or 64 per segment) before
        every interval converged; the message gives the size of the possible error.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.arc_length(sl.PiecewiseLinear([[0, 0], [3, 4], [3, 0]]))
    9.0
    >>> cusp = sl.BezierCurve([[0, 0], [1, 1], [0, 1], [1, 0]])  # c'(1/2) = 0
    >>> round(sl.arc_length(cusp, 0, 0.5), 12) == round(sl.arc_length(cusp, 0.5, 1), 12)
    True
    """
    t0, t1 = _check_bounds(curve, t0, t1)
    if t0 == t1:
        return 0.0
    _, lengths = _length_table(curve, t0, t1)
    return float(np.sum(np.sort(lengths)))


class ArcLengthTable:
    """Arc length of a curve and its inverse, for moving along it at constant speed.

    Built once per curve (adaptive Gauss–Legendre on every segment, a table of cumulative
    lengths at the interval ends), it answers many queries cheaply: ``length_at(t)`` is
    ``arc_length(curve, 0, t)`` and ``parameter(s)`` its inverse, both for numbers or
    arrays and accurate to about 1e-12 of the length. An animation at constant speed
    calls ``table.parameter(speed * time)`` once per frame.

    Parameters
    ----------
    curve : Curve
        Any splinelab curve (its domain ``[0, 1]`` is tabulated).

    Raises
    ------
    TypeError
        If ``curve`` is not a splinelab curve.

    Examples
    --------
    >>> import splinelab as sl
    >>> table = sl.ArcLengthTable(sl.PiecewiseLinear([[0, 0], [3, 4], [3, 0]]))
    >>> table.length, table.length_at(0.5)
    (9.0, 5.0)
    >>> table.parameter(7.0)  # 2 along the second side
    0.75
    """

    def __init__(self, curve: Curve):
        _check_curve(curve)
        self.curve = curve
        self._starts, lengths = _length_table(curve, 0.0, 1.0)
        self._lengths = lengths
        self._cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
        #: the whole length ``L``
        self.length = float(self._cumulative[-1])

    @property
    def edges(self) -> np.ndarray:
        """The ends of the intervals the table was built on, from 0 to 1 (read-only): the
        segment breakpoints and the speed's critical points, halved until Gauss–Legendre
        (:attr:`quadrature`) is accurate on each."""
        edges = self._starts.copy()
        edges.flags.writeable = False
        return edges

    @property
    def quadrature(self) -> tuple[np.ndarray, np.ndarray]:
        """The Gauss–Legendre nodes and weights on ``[-1, 1]`` the table applies to ``|c'|``
        on every interval (copies)."""
        return _GAUSS_X.copy(), _GAUSS_W.copy()

    def length_at(self, t: npt.ArrayLike) -> float | np.ndarray:
        """``arc_length(curve, 0, t)``: a float for a number, an array for an array.

        Raises ``ValueError`` for ``t`` outside ``[0, 1]``.
        """
        t, scalar = as_parameter(t, extrapolate=False)
        j = np.clip(np.searchsorted(self._starts, t, side="right") - 1, 0, self._lengths.size - 1)
        out = self._cumulative[j] + _gauss(self.curve, self._starts[j], t)
        return float(out[0]) if scalar else out

    def parameter(self, s: npt.ArrayLike) -> float | np.ndarray:
        """The parameter ``t`` at which the length from ``t = 0`` reaches ``s ∈ [0, L]``.

        The table brackets each ``s``; Newton's method on ``length_at(t) = s`` (with
        bisection as a safeguard) finishes it. Where the curve stops (``c' = 0`` over an
        interval) any ``t`` of that interval is a valid answer.
        """
        s_array, scalar = as_parameter(s, extrapolate=True, name="s")
        total = self.length
        slack = 1e-12 * total
        if s_array.size and (s_array.min() < -slack or s_array.max() > total + slack):
            bad = s_array[(s_array < -slack) | (s_array > total + slack)][0]
            raise ValueError(
                f"s must lie in [0, L] with L = arc_length(curve) = {total!r}, got {float(bad)!r}"
            )
        starts, lengths, cumulative = self._starts, self._lengths, self._cumulative
        target = np.clip(s_array, 0.0, total)
        j = np.clip(np.searchsorted(cumulative, target, side="right") - 1, 0, lengths.size - 1)
        lo, hi = starts[j].copy(), starts[j + 1].copy()
        base, remaining = starts[j], target - cumulative[j]
        share = np.divide(remaining, lengths[j], out=np.zeros_like(remaining), where=lengths[j] > 0)
        t = lo + np.clip(share, 0.0, 1.0) * (hi - lo)
        for _ in range(50):
            error = _gauss(self.curve, base, t) - remaining
            active = np.abs(error) > 1e-13 * total
            if not active.any():
                break
            # keep the bracket [lo, hi] around the root of the increasing function error(t)
            hi = np.where(error > 0, t, hi)
            lo = np.where(error < 0, t, lo)
            speed = row_norms(self.curve._evaluate(t, 1))
            newton = t - np.divide(error, speed, out=np.full_like(t, np.inf), where=speed > 0)
            inside = (newton > lo) & (newton < hi)
            t = np.where(active, np.where(inside, newton, 0.5 * (lo + hi)), t)
        return float(t[0]) if scalar else t

    def __repr__(self) -> str:
        return f"ArcLengthTable(length={self.length:.6g}, intervals={self._lengths.size})"


def parameter_at_length(curve: Curve, s: npt.ArrayLike) -> float | np.ndarray:
    """The parameter ``t`` at which the length from ``t = 0`` reaches ``s``: the inverse of
    ``arc_length(curve, 0, t)``, for moving along the curve at constant speed.

    For many queries on one curve (an animation), build an :class:`ArcLengthTable` once
    and call its ``parameter`` method.

    Parameters
    ----------
    curve : Curve
        Any splinelab curve.
    s : float or array_like, shape ``(m,)``
        Lengths in ``[0, L]``, ``L = arc_length(curve)``.

    Returns
    -------
    float or ndarray, shape ``(m,)``
        Accurate to about 1e-12 of ``L``.

    Raises
    ------
    ValueError
        If ``s`` is not finite or outside ``[0, L]``.
    TypeError
        If ``curve`` is not a splinelab curve.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.parameter_at_length(sl.PiecewiseLinear([[0, 0], [3, 4], [3, 0]]), 7.0)
    0.75
    """
    return ArcLengthTable(curve).parameter(s)


@dataclass(frozen=True)
class Continuity:
    """How smooth a join is: the highest ``C^n`` and ``G^n`` (``n <= 2``) that hold.

    ``-1`` means the curves do not even meet. ``G^1`` needs a non-zero tangent on both
    sides, so a join where ``c'`` vanishes is at most ``G^0`` whatever its ``C`` level.
    """

    parametric: int
    geometric: int

    def __str__(self) -> str:
        if self.parametric < 0:
            return "not continuous (the ends do not meet)"
        return f"C^{self.parametric}, G^{self.geometric}"


def _extent(curve: Curve) -> float:
    """The size of the curve: the diagonal of the bounding box of samples over ``[0, 1]``."""
    samples = curve._evaluate(np.linspace(0.0, 1.0, 33), 0)
    return float(row_norms((samples.max(axis=0) - samples.min(axis=0))[None])[0])


def _norm(vector: np.ndarray) -> float:
    return float(row_norms(vector[None])[0])


def _close(a: np.ndarray, b: np.ndarray, tol: float, scale: float) -> bool:
    """``|a - b| <= tol · scale``, plus the rounding error of ``a`` and ``b`` themselves."""
    size = max(_norm(a), _norm(b))
    with np.errstate(over="ignore"):
        difference = _norm(a - b) if np.isfinite(a - b).all() else np.inf
    return bool(difference <= tol * scale + 16.0 * _EPS * size)


def continuity(left: Curve, right: Curve, tol: float = 1e-9) -> Continuity:
    """Classify the join of ``left`` at ``t = 1`` with ``right`` at ``t = 0``.

    * ``C^0 = G^0``: the end points coincide;
    * ``C^1``: equal first derivatives; ``G^1``: equal unit tangents (same direction,
      any speed);
    * ``C^2``: also equal second derivatives; ``G^2``: ``G^1`` and equal curvature
      vectors ``(c'' - (c''·T) T) / |c'|²``.

    Every comparison is relative and scale-aware, so that a drawing and the same drawing
    scaled by any factor (1e-10 or 1e150) or moved far away get the same answer. With
    ``L`` the larger of the two curves' sizes (bounding-box diagonals): points must
    agree to ``tol · L``; derivatives to ``tol · max(|a_k|, |b_k|, L)`` (a derivative in
    ``t ∈ [0, 1]`` is a length per unit of ``t``); unit tangents to ``tol`` (an end
    slower than ``64 ε L`` has no direction); curvature vectors to
    ``tol · max(|κ_a|, |κ_b|, 1 / L)``; all up to the rounding of the values.

    Parameters
    ----------
    left, right : Curve
        Two splinelab curves of one dimension.
    tol : float, default 1e-9
        The relative tolerance, ``0 <= tol < 1``.

    Returns
    -------
    Continuity
        The highest ``C^n`` and ``G^n`` (``n <= 2``) that hold; ``-1`` if the ends do not
        meet.

    Raises
    ------
    ValueError
        If the dimensions differ, or ``tol`` is not in ``[0, 1)``.
    TypeError
        If ``left`` or ``right`` is not a splinelab curve, or ``tol`` not a real number.

    Examples
    --------
    >>> import splinelab as sl
    >>> left = sl.BezierCurve([[0, 0], [1, 1], [2, 1]])
    >>> right = sl.BezierCurve([[2, 1], [3, 1], [4, 2]])
    >>> print(sl.continuity(left, right))  # same tangent, opposite bend
    C^1, G^1
    >>> corner = sl.PiecewiseLinear([[1e-10, 0], [1e-10, 1e-10]])
    >>> print(sl.continuity(sl.PiecewiseLinear([[0, 0], [1e-10, 0]]), corner))
    C^0, G^0
    """
    _check_curve(left, "left")
    _check_curve(right, "right")
    if left.dimension != right.dimension:
        raise ValueError(
            "left and right must have the same dimension, got "
            f"{left.dimension} and {right.dimension}"
        )
    tol = as_real(tol, "tol")
    if not 0.0 <= tol < 1.0:
        raise ValueError(f"tol must be a relative tolerance in [0, 1), got {tol!r}")
    one, zero = np.array([1.0]), np.array([0.0])
    a = [left._evaluate(one, k)[0] for k in range(3)]
    b = [right._evaluate(zero, k)[0] for k in range(3)]
    size = max(_extent(left), _extent(right))
    if not _close(a[0], b[0], tol, size):
        return Continuity(-1, -1)
    speed_a, speed_b = _norm(a[1]), _norm(b[1])
    # derivatives in t ∈ [0, 1] are lengths per unit of t: compared to their own size,
    # and never below the size of the drawing (rounding makes a zero velocity 1e-16 L)
    parametric = 0
    if _close(a[1], b[1], tol, max(speed_a, speed_b, size)):
        parametric = 1
        if _close(a[2], b[2], tol, max(_norm(a[2]), _norm(b[2]), size)):
            parametric = 2
    geometric = 0
    moving = 64.0 * _EPS * size  # slower than this, the direction is rounding noise
    if speed_a > moving and speed_b > moving:
        ta, tb = a[1] / speed_a, b[1] / speed_b
        if _close(ta, tb, tol, 1.0):
            geometric = 1
            # (c'' - (c''·T) T) / |c'|², divided by |c'| twice: no overflow
            ka = (a[2] / speed_a - np.dot(a[2] / speed_a, ta) * ta) / speed_a
            kb = (b[2] / speed_b - np.dot(b[2] / speed_b, tb) * tb) / speed_b
            bend = 1.0 / size if size > 0.0 else 0.0
            if _close(ka, kb, tol, max(_norm(ka), _norm(kb), bend)):
                geometric = 2
    return Continuity(parametric, geometric)


# --------------------------------------------------------------------------- polygons
# Plane geometry of control polygons and sampled curves (2-D points, shape (n, 2)).
def _plane_points(points: npt.ArrayLike, name: str) -> np.ndarray:
    points = as_points(points, name)
    if points.shape[1] != 2:
        raise ValueError(f"{name} must be points in the plane, shape (n, 2), got {points.shape}")
    return points


def _scale(*arrays: npt.ArrayLike) -> float:
    """The size of the drawing: the largest coordinate (1 if everything is at 0)."""
    largest = max(float(np.abs(np.asarray(a, dtype=float)).max(initial=0.0)) for a in arrays)
    return largest if largest > 0.0 else 1.0


def _cross2(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def convex_hull(points: npt.ArrayLike, tol: float = 1e-12) -> np.ndarray:
    """The convex hull by Andrew's monotone chain, counter-clockwise, no repeated vertex.

    Collinear points give the two ends of their segment, coincident points one point.
    Coordinates are scaled to the unit box first, so tiny and huge drawings agree; a turn
    smaller than ``tol`` (of that box) counts as straight.

    Parameters
    ----------
    points : array_like, shape ``(n, 2)``
    tol : float, default 1e-12

    Returns
    -------
    ndarray, shape ``(h, 2)``
        The hull's vertices, counter-clockwise from the lowest-leftmost.

    Raises
    ------
    ValueError
        If ``points`` is not a finite ``(n, 2)`` array.
    TypeError
        If it does not hold real numbers, or ``tol`` is not a real number.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.geometry.convex_hull([[0, 0], [2, 0], [1, 1], [1, 3], [0, 2]])
    array([[0., 0.],
           [2., 0.],
           [1., 3.],
           [0., 2.]])
    """
    points = _plane_points(points, "points")
    tol = as_real(tol, "tol")
    centre = (points.min(axis=0) + points.max(axis=0)) / 2.0
    size = _scale(points - centre)
    unit = np.unique((points - centre) / size, axis=0)  # lexicographic order
    if unit.shape[0] <= 2:
        return unit * size + centre

    def chain(ordered: np.ndarray) -> list[np.ndarray]:
        kept: list = []
        for p in ordered:
            while len(kept) >= 2:
                o, a = kept[-2], kept[-1]
                if (a[0] - o[0]) * (p[1] - o[1]) - (a[1] - o[1]) * (p[0] - o[0]) > tol:
                    break
                kept.pop()
            kept.append(p)
        return kept

    lower, upper = chain(unit), chain(unit[::-1])
    hull = np.array(lower[:-1] + upper[:-1])
    return hull * size + centre


def distance_outside(samples: npt.ArrayLike, hull: npt.ArrayLike) -> float:
    """The largest distance of ``samples`` outside the convex polygon ``hull`` (CCW).

    0 when all are inside. For a hull of one point or a segment, the distance to it.

    Parameters
    ----------
    samples : array_like, shape ``(m, 2)``
    hull : array_like, shape ``(h, 2)``
        A convex polygon, counter-clockwise (as :func:`convex_hull` gives it).

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If either is not a finite array of plane points.
    TypeError
        If either does not hold real numbers.

    Examples
    --------
    >>> import splinelab as sl
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> sl.geometry.distance_outside([[0.5, 0.5], [3, 0.5]], square)
    2.0
    """
    samples = _plane_points(samples, "samples")
    hull = _plane_points(hull, "hull")
    repeated = np.all(hull == np.roll(hull, 1, axis=0), axis=1)  # e.g. a closed patch's
    hull = hull[:1] if repeated.all() else hull[~repeated]
    centre = hull.mean(axis=0)
    size = _scale(samples - centre, hull - centre)
    s, h = (samples - centre) / size, (hull - centre) / size
    if h.shape[0] == 1:
        return float(np.hypot(*(s - h[0]).T).max()) * size
    if h.shape[0] == 2:
        leg = h[1] - h[0]
        u = np.clip((s - h[0]) @ leg / (leg @ leg), 0.0, 1.0)
        return float(np.hypot(*(s - h[0] - u[:, None] * leg).T).max()) * size
    edges = np.roll(h, -1, axis=0) - h
    normals = np.column_stack([edges[:, 1], -edges[:, 0]]) / np.hypot(*edges.T)[:, None]
    outward = np.einsum("mkd,kd->mk", s[:, None, :] - h[None, :, :], normals)
    return max(float(outward.max(axis=1).max()), 0.0) * size


def line_crossings(
    points: npt.ArrayLike,
    a: npt.ArrayLike,
    b: npt.ArrayLike,
    *,
    closed: bool = False,
    tol: float = 1e-10,
) -> tuple[int, np.ndarray]:
    """How often the polyline through ``points`` crosses the infinite line through ``a``, ``b``.

    Counts sign changes of the signed distance along the polyline: a vertex on the line
    between the two sides counts once, a touch (both neighbours on one side) not at all;
    vertices within ``tol`` (relative to the size of the drawing) count as on the line.
    Returns ``(count, crossing_points)``, the points where the polyline crosses.

    Parameters
    ----------
    points : array_like, shape ``(n, 2)``
    a, b : array_like, shape ``(2,)``
        Two points of the line.
    closed : bool, default False
        Also count the side from the last point back to the first.
    tol : float, default 1e-10

    Returns
    -------
    (int, ndarray of shape ``(count, 2)``)

    Raises
    ------
    ValueError
        If the points are not finite plane points.
    TypeError
        If an argument has the wrong type (``closed`` must be a bool).

    Examples
    --------
    >>> import splinelab as sl
    >>> count, where = sl.geometry.line_crossings([[0, -1], [1, 1], [2, -1]], [0, 0], [1, 0])
    >>> count, where
    (2, array([[0.5, 0. ],
           [1.5, 0. ]]))
    """
    points = _plane_points(points, "points")
    a, b = as_vector(a, "a", 2), as_vector(b, "b", 2)
    tol = as_real(tol, "tol")
    if as_flag(closed, "closed"):
        points = np.vstack([points, points[:1]])
    centre = (a + b) / 2.0
    size = _scale(points - centre, b - centre)
    unit = (points - centre) / size  # scaled: tiny and huge drawings alike
    direction = (b - a) / size
    length = float(np.hypot(*direction))
    if not length > 0.0:
        return 0, np.zeros((0, 2))
    distance = (direction[0] * unit[:, 1] - direction[1] * unit[:, 0]) / length
    side = np.sign(distance)
    side[np.abs(distance) <= tol] = 0.0
    sided = np.flatnonzero(side)
    count, crossings = 0, []
    for i, j in itertools.pairwise(sided):
        if side[i] == side[j]:
            continue
        count += 1
        if j > i + 1:  # through vertices on the line: the first of them
            crossings.append(points[i + 1])
        else:
            s = distance[i] / (distance[i] - distance[j])
            crossings.append((1.0 - s) * points[i] + s * points[j])
    return count, np.array(crossings).reshape(-1, 2)


def self_crossings(polyline: npt.ArrayLike, closed: bool = False) -> np.ndarray:
    """Points where a polyline crosses itself (non-adjacent edges), at most one per edge.

    Every pair of edges that are not neighbours along the polyline is tested. A crossing
    counts where both edge parameters lie in ``[0, 1)``, so a crossing exactly at a vertex
    is counted once, not once for each edge that shares it. Parallel edges (overlapping
    ones too) touch, they do not cross, and do not count.

    Parameters
    ----------
    polyline : array_like, shape ``(n, 2)``
    closed : bool
        The polyline is closed, its last point repeating the first: the last edge and
        the first are neighbours too, and their shared point is no crossing.

    Returns
    -------
    ndarray, shape ``(k, 2)``

    Raises
    ------
    ValueError
        If ``polyline`` is not a finite array of plane points.
    TypeError
        If it does not hold real numbers, or ``closed`` is not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.geometry.self_crossings([[0, 0], [2, 2], [2, 0], [0, 2]])
    array([[1., 1.]])
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]
    >>> sl.geometry.self_crossings(square, closed=True).shape
    (0, 2)
    """
    polyline = _plane_points(polyline, "polyline")
    closed = as_flag(closed, "closed")
    start, edge = polyline[:-1], np.diff(polyline, axis=0)  # edges start + s edge, s in [0, 1)
    m = start.shape[0]
    if m < 3:
        return np.empty((0, 2))
    i, j = np.triu_indices(m, 2)  # j >= i + 2: never neighbours along the polyline
    if closed:
        keep = ~((i == 0) & (j == m - 1))  # the join of the last edge and the first
        i, j = i[keep], j[keep]
    # a box test first keeps the exact test to the few edges that can meet
    low = np.minimum(polyline[:-1], polyline[1:])
    high = np.maximum(polyline[:-1], polyline[1:])
    near = (low[i] <= high[j]).all(axis=1) & (low[j] <= high[i]).all(axis=1)
    i, j = i[near], j[near]
    d, e = edge[i], edge[j]
    denominator = _cross2(d, e)
    parallel = np.abs(denominator) <= 1e-12 * row_norms(d) * row_norms(e)
    safe = np.where(parallel, 1.0, denominator)
    offset = start[j] - start[i]
    s = _cross2(offset, e) / safe
    r = _cross2(offset, d) / safe
    hit = ~parallel & (s >= 0.0) & (s < 1.0) & (r >= 0.0) & (r < 1.0)
    return start[i][hit] + s[hit, None] * d[hit]


@dataclass(frozen=True)
class Defects:
    """Cusps and loops inside the segments of a plane curve (see :func:`segment_defects`).

    Attributes
    ----------
    cusps : ndarray, shape ``(k, 2)``
        Where the speed ``|c'(t)|`` nearly vanishes inside a segment.
    loops : ndarray, shape ``(m, 2)``
        Where a segment crosses itself.
    min_speed : float
        The smallest speed strictly inside a segment (over the samples).
    speed_t, speed : ndarray, shape ``(S * samples + 1,)``
        The samples' parameters and speeds.
    """

    cusps: np.ndarray
    loops: np.ndarray
    min_speed: float
    speed_t: np.ndarray
    speed: np.ndarray


def segment_defects(
    curve: PiecewisePolynomial, samples: int = 160, cusp_fraction: float = 0.01
) -> Defects:
    """Cusps and self-crossings inside each segment of a piecewise plane curve.

    A cusp is a local minimum of the speed ``|c'(t)|`` strictly inside a segment, below
    ``cusp_fraction`` of the segment's mean speed; a loop is a crossing of a segment's
    sampled polyline with itself (:func:`self_crossings`). A segment can only cross
    itself if its tangent turns by more than half a turn, so only such segments are
    searched for crossings. Crossings between different segments are not loops of a
    segment and are not reported.

    Parameters
    ----------
    curve : PiecewisePolynomial
        A curve in the plane with ``n_segments``, ``sample`` and ``sample_parameters``
        (every piecewise family of splinelab).
    samples : int
        Samples per segment (at least 4).
    cusp_fraction : float
        The share of a segment's mean speed below which a minimum of the speed is a cusp.

    Returns
    -------
    Defects

    Raises
    ------
    ValueError
        If the curve is not in the plane, ``samples`` is below 4 or ``cusp_fraction`` is
        not in ``(0, 1)``.
    TypeError
        If ``curve`` is not a piecewise curve.

    Examples
    --------
    >>> import splinelab as sl
    >>> points = [[2.4, -1.0], [2.7, 2.4], [2.9, 2.8], [-1.1, 2.1]]
    >>> found = sl.geometry.segment_defects(sl.catmull_rom(points))  # uniform: a loop
    >>> found.loops.round(2), found.cusps.shape
    (array([[2.94, 2.8 ]]), (0, 2))
    >>> found = sl.geometry.segment_defects(sl.catmull_rom(points, alpha=0.1))  # a cusp
    >>> found.loops.shape, found.cusps.round(2)
    ((0, 2), array([[3.07, 2.81]]))
    """
    if not hasattr(curve, "n_segments") or not hasattr(curve, "sample_parameters"):
        raise TypeError(
            f"curve must be a piecewise curve (n_segments, sample), got {type(curve).__name__}"
        )
    samples = as_int(samples, "samples")
    if samples < 4:
        raise ValueError(f"samples must be at least 4 per segment, got {samples}")
    cusp_fraction = as_real(cusp_fraction, "cusp_fraction")
    if not 0.0 < cusp_fraction < 1.0:
        raise ValueError(f"cusp_fraction must be in (0, 1), got {cusp_fraction}")
    points = np.asarray(curve.sample(samples), dtype=float)
    if points.ndim != 2 or points.shape[1] != 2:
        raise ValueError(f"curve must be a curve in the plane, got points of shape {points.shape}")
    velocity = np.asarray(curve.sample(samples, order=1), dtype=float)
    t = np.asarray(curve.sample_parameters(samples), dtype=float)
    speed = row_norms(velocity)
    cusps: list[np.ndarray] = []
    loops: list[np.ndarray] = []
    inner_min = np.inf
    for i in range(curve.n_segments):
        lo, hi = i * samples, (i + 1) * samples
        inner = speed[lo + 1 : hi]
        inner_min = min(inner_min, float(inner.min()))
        mean = float(speed[lo : hi + 1].mean())
        if mean > 0 and np.isfinite(mean):
            local = (inner[1:-1] <= inner[:-2]) & (inner[1:-1] < inner[2:])
            low = local & (inner[1:-1] < cusp_fraction * mean)
            cusps.append(points[lo + 2 + np.flatnonzero(low)])
        angles = np.unwrap(np.arctan2(velocity[lo : hi + 1, 1], velocity[lo : hi + 1, 0]))
        if np.ptp(angles) > 0.9 * np.pi:
            loops.append(self_crossings(points[lo : hi + 1]))
    return Defects(
        np.concatenate([np.empty((0, 2)), *cusps]),
        np.concatenate([np.empty((0, 2)), *loops]),
        float(inner_min),
        t,
        speed,
    )


def one_sided_curvatures(curve: Curve) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Signed curvature on both sides of every join of a closed 2-D piecewise curve.

    A curve is G^2 at a join where the two sides agree.

    Parameters
    ----------
    curve : Curve
        A closed piecewise polynomial curve in the plane of degree at most 3 (for
        instance a closed ``CardinalSpline``).

    Returns
    -------
    left, right : numpy.ndarray, shape (S,)
        Join ``j`` (at the start of segment ``j``, ``t = j / S``) has ``left[j]``, the
        curvature of segment ``j - 1`` (the last one for ``j = 0``) at its end, and
        ``right[j]``, that of segment ``j`` at its start: ``κ = (x' y'' - y' x'') / |c'|³``
        (the curvature does not depend on the parametrization).
    defined : numpy.ndarray of bool, shape (S,)
        False where a side has no direction (``c' = 0`` to rounding); its curvature is
        then reported as 0.

    Raises
    ------
    TypeError
        ``curve`` not a piecewise polynomial curve (e.g. ``CardinalSpline``).
    ValueError
        ``curve`` not 2-D, or of degree above 3.

    Examples
    --------
    >>> from splinelab import CardinalSpline
    >>> points = [[0.0, 0.0], [2.0, 0.0], [3.0, 1.0], [1.0, 2.0], [0.0, 1.0]]
    >>> left, right, defined = one_sided_curvatures(CardinalSpline(points, closed=True))
    >>> bool(np.allclose(left, right)), bool(defined.all())  # C^1 but not G^2
    (False, True)
    """
    coefficients = getattr(curve, "coefficients", None)
    if not isinstance(curve, Curve) or coefficients is None or np.ndim(coefficients) != 3:
        raise TypeError(
            "curve must be a piecewise polynomial curve (e.g. CardinalSpline), "
            f"got {type(curve).__name__}"
        )
    a = np.asarray(coefficients, dtype=float)  # (degree + 1, S, 2), ascending powers of u
    if a.shape[2] != 2 or a.shape[0] > 4:
        raise ValueError(
            "one_sided_curvatures needs a 2-D curve of degree at most 3, got coefficients "
            f"of shape {a.shape}"
        )
    a = np.concatenate([a, np.zeros((4 - a.shape[0], *a.shape[1:]))])
    start_v, start_a = a[1], 2.0 * a[2]
    end_v, end_a = a[1] + 2.0 * a[2] + 3.0 * a[3], 2.0 * a[2] + 6.0 * a[3]
    end_v, end_a = np.roll(end_v, 1, axis=0), np.roll(end_a, 1, axis=0)  # segment j - 1
    # work in units of the drawing's size, so that no product over- or underflows
    scale = max(float(np.abs(a).max()), np.finfo(float).tiny)

    def kappa(v: np.ndarray, acc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        v, acc = v / scale, acc / scale
        speed = np.hypot(v[:, 0], v[:, 1])
        moving = speed > 1e-12
        safe = np.where(moving, speed, 1.0)
        value = (v[:, 0] * acc[:, 1] - v[:, 1] * acc[:, 0]) / safe / safe / safe
        return np.where(moving, value, 0.0), moving

    left, left_ok = kappa(end_v, end_a)
    right, right_ok = kappa(start_v, start_a)
    return left / scale, right / scale, left_ok & right_ok


def _monomial_end_derivatives(a: np.ndarray, order: int) -> tuple[np.ndarray, np.ndarray]:
    """``c_i^(order)(1)`` and ``c_i^(order)(0)`` of monomial coefficients ``(degree + 1, S, d)``."""
    powers = np.arange(a.shape[0])
    # d^order/du^order of u^j is j!/(j - order)! u^(j - order): at u = 0 only j = order
    # survives, at u = 1 every j >= order adds j!/(j - order)!
    falling = np.array(
        [float(np.prod(np.arange(j - order + 1, j + 1))) if j >= order else 0.0 for j in powers]
    )
    end = np.einsum("j,jsd->sd", falling, a)
    start = falling[order] * a[order] if order < a.shape[0] else np.zeros(a.shape[1:])
    return end, start


def one_sided_derivatives(
    curve: Curve, order: int = 2, *, closed: bool | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The ``order``-th derivative on both sides of every join of a piecewise curve.

    A piecewise curve is ``C^order`` at a join where the two sides agree; ``right - left``
    is the jump. Derivatives are taken in the curve's parameter ``t`` and divided by
    ``S**order``: for segments of equal width ``1/S`` that is each segment's own
    parameter ``u ∈ [0, 1]``; for segments of unequal widths ``w_i`` (a B-spline on
    general knots) each side is ``(S w_i)^-order`` times its derivative in ``u``, so that
    both sides of a join are in the same units.

    Parameters
    ----------
    curve : PiecewisePolynomial
        For instance a ``CardinalSpline`` (any dimension, any degree).
    order : int, default 2
        The order of the derivative, at least 0.
    closed : bool or None, default None
        Whether the last segment joins the first; None takes ``curve.closed`` (False
        for a curve without that attribute).

    Returns
    -------
    left, right : numpy.ndarray, shape (J, d)
        Join ``j`` is the end of segment ``j`` and the start of segment ``j + 1``
        (``J = S - 1`` joins of an open curve); a closed curve has one more, ``J = S``,
        the last one between the last segment and the first. ``left[j]`` is
        ``c_j^(order)(1)``, ``right[j]`` is ``c_(j+1)^(order)(0)``.

    Raises
    ------
    TypeError
        ``curve`` not a piecewise polynomial, ``order`` not an integer, ``closed`` not a
        bool or None.
    ValueError
        ``order`` negative.

    Examples
    --------
    >>> from splinelab import CardinalSpline
    >>> points = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0], [5.0, 1.0]]
    >>> left, right = one_sided_derivatives(CardinalSpline(points, ends="duplicate"))
    >>> right - left  # C^1, not C^2: c'' jumps at the three inner points
    array([[ 2.,  4.],
           [ 1., -5.],
           [ 0., -1.]])
    """
    from ._validation import as_int

    if not isinstance(curve, PiecewisePolynomial):
        raise TypeError(
            "curve must be a piecewise polynomial curve (e.g. CardinalSpline), "
            f"got {type(curve).__name__}"
        )
    order = as_int(order, "order", minimum=0)
    if closed is None:
        closed = bool(getattr(curve, "closed", False))
    closed = as_flag(closed, "closed")
    bezier = getattr(curve, "to_bezier", None)
    if curve.degree > _MONOMIAL_MAX_DEGREE and callable(bezier):
        # N!/(N - order)! times the order-th differences of the first and last points of
        # every segment's Bézier polygon: exact at any degree, where monomials are not
        q = np.asarray(bezier(), dtype=float)  # (S, degree + 1, d)
        if order > curve.degree:
            end = start = np.zeros((q.shape[0], q.shape[2]))
        else:
            differences = np.diff(q, n=order, axis=1) * _derivative_factors(curve.degree, order)[-1]
            end, start = differences[:, -1], differences[:, 0]
    else:
        end, start = _monomial_end_derivatives(np.asarray(curve.coefficients, dtype=float), order)
    factor = curve._width_factor(order) if order else None
    if factor is not None:  # d/dt = (1 / w_i) d/du in segment i, in units of 1 / S
        end, start = end * factor[:, None], start * factor[:, None]
    if closed:
        return end, np.roll(start, -1, axis=0)
    return end[:-1], start[1:]
