"""Bézier curves: Bernstein polynomials, the de Casteljau cascade, and their tools.

A Bézier curve of degree ``N`` blends its ``N + 1`` control points with the Bernstein
polynomials, whose weights are non-negative on ``[0, 1]`` and sum to 1::

    c(t) = Σ_{i=0}^{N} B_i^N(t) P_i,      B_i^N(t) = C(N, i) (1 - t)^(N-i) t^i

The same point is the end of de Casteljau's cascade of ``lerp``s.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from ._validation import (
    as_flag,
    as_int,
    as_parameter,
    as_points,
    as_real,
    check_finite_result,
    owned,
)
from .curve import _MONOMIAL_MAX_DEGREE, Curve, _derivative_factors, _monomial_values

__all__ = [
    "bernstein",
    "bernstein_basis",
    "de_casteljau",
    "BezierCurve",
    "subdivide",
    "polygon_distance",
    "polygon_distances",
    "match_curvature",
]

_CHUNK = 1 << 20  # basis entries per block when evaluating a curve (8 MiB)
#: Up to this degree the basis is ``C(n, i) t^i (1 - t)^(n - i)`` with exact binomials
#: (near the mode neither power underflows); above it, the same product in logarithms
#: (binomials past n = 1029 overflow a float, the powers underflow before the product).
_DIRECT_MAX_DEGREE = 1000
#: The largest basis ``bernstein_basis`` builds in one call (32 MiB of floats).
_MAX_BASIS_ENTRIES = 1 << 22
#: Newton (or bisection) steps towards the nearest point of a curve (``polygon_distance``).
_NEAREST_STEPS = 7


def _binomials(n: int) -> np.ndarray:
    return np.array([math.comb(n, i) for i in range(n + 1)], dtype=float)


def _log_binomials(n: int) -> np.ndarray:
    """``log C(n, i)`` for ``i = 0 … n``, as a cumulative sum of ``log((n - j + 1) / j)``.

    Summed in extended precision (``np.longdouble``): the rounding of a long cumulative
    sum grows with ``n``, and these logarithms reach ``n log 2``.
    """
    j = np.arange(1, n + 1, dtype=np.longdouble)
    out = np.zeros(n + 1, dtype=np.longdouble)
    np.cumsum(np.log((n - j + 1) / j), out=out[1:])
    k = np.arange(n // 2 + 1)
    out[n - k] = out[k]  # C(n, n - i) = C(n, i): the second half mirrors the first exactly
    return out


def bernstein(n: int, i: int, t: npt.ArrayLike, *, extrapolate: bool = False) -> float | np.ndarray:
    """The Bernstein polynomial ``B_i^n(t) = C(n, i) (1 - t)^(n-i) t^i``.

    Parameters
    ----------
    n : int
        The degree, at least 0.
    i : int
        The index, ``0 <= i <= n``.
    t : float or array_like, shape ``(m,)``
        Parameter values in ``[0, 1]`` (any finite values with ``extrapolate=True``).
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]``.

    Returns
    -------
    float or ndarray, shape ``(m,)``
        A float for a scalar ``t``, an array for ``m`` values.

    Raises
    ------
    ValueError
        If ``n < 0``, ``i`` is outside ``[0, n]``, or ``t`` is not finite or outside
        ``[0, 1]`` without ``extrapolate``.
    TypeError
        If ``n`` or ``i`` is not an integer, or ``extrapolate`` is not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.bernstein(3, 1, 0.5)  # 3 (1/2)^2 (1/2)
    0.375
    """
    n = as_int(n, "n", minimum=0)
    i = as_int(i, "i")
    if not 0 <= i <= n:
        raise ValueError(f"i must be in [0, n] = [0, {n}], got {i}")
    t, scalar = as_parameter(t, extrapolate=as_flag(extrapolate, "extrapolate"))
    if n <= _DIRECT_MAX_DEGREE or (extrapolate and not ((t >= 0) & (t <= 1)).all()):
        with np.errstate(over="ignore", invalid="ignore"):
            binomial = float(math.comb(n, i)) if n <= 1000 else math.inf
            value = binomial * (1.0 - t) ** (n - i) * t**i
    else:
        log_comb = _log_binomials(n)[i]
        value = _log_space(np.array(log_comb), np.array([float(i)]), float(n), t[:, None])[:, 0]
    check_finite_result(value, f"bernstein({n}, {i}, t)", "stay closer to [0, 1]")
    return float(value[0]) if scalar else value


def _log_space(log_comb: np.ndarray, i: np.ndarray, n: float, column: np.ndarray) -> np.ndarray:
    """``exp(log C + i log t + (n - i) log(1 - t))`` with ``0 log 0 = 0``, for ``t ∈ [0, 1]``."""
    with np.errstate(divide="ignore", invalid="ignore"):
        wide = column.astype(np.longdouble)  # the exponent is a difference of large terms
        log_t, log_s = np.log(wide), np.log1p(-wide)
        exponent = log_comb + np.where(i == 0, 0.0, i * log_t)
        exponent += np.where(i == n, 0.0, (n - i) * log_s)
    return np.exp(exponent).astype(float)


def _bernstein_rows(
    n: int, u: np.ndarray, out: np.ndarray | None = None, *, binomials: bool = True
) -> np.ndarray:
    """``B_i^n(u)`` for ``i = 0 … n`` as rows, shape ``(n + 1, m)``, for ``n <= 1000``.

    The one computation of the Bernstein weights: the powers of ``u`` and ``1 - u`` by
    repeated multiplication (no ``pow``), each weight a product of non-negative factors
    on ``[0, 1]``, so relative accuracy ~``n`` ulps. With ``binomials=False`` the rows are
    ``u^i (1 - u)^(n - i)`` (the caller folds the binomials ``C(n, i)`` into its
    coefficients). ``out`` is an optional ``(n + 1, m)`` buffer. For ``n > 1000`` the
    binomials overflow; :func:`_basis` then works in logarithms.
    """
    rows = np.empty((n + 1, u.shape[0])) if out is None else out
    if n == 0:
        rows[0] = 1.0
        return rows
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):  # callers report
        if n == 1:
            rows[1] = u
        else:
            np.multiply(u, u, out=rows[2])
        for i in range(3, n + 1):  # rows[i] = u^i
            np.multiply(rows[i - 1], u, out=rows[i])
        np.subtract(1.0, u, out=rows[0])  # rows[0]: (1 - u)^(n - i), raised as i falls
        if n > 1:
            v = rows[0].copy()
            for i in range(n - 1, 1, -1):
                rows[i] *= rows[0]
                rows[0] *= v
            np.multiply(u, rows[0], out=rows[1])  # u (1 - u)^(n - 1)
            rows[0] *= v  # (1 - u)^n
        if binomials and n > 1:
            rows[1:n] *= _binomials(n)[1:n, None]
    return rows


def _basis(n: int, t: np.ndarray) -> np.ndarray:
    """The Bernstein basis of degree ``n`` at checked ``t``, shape ``(m, n + 1)``."""
    if n <= _DIRECT_MAX_DEGREE:
        return _bernstein_rows(n, t).T
    if not ((t >= 0.0) & (t <= 1.0)).all():
        with np.errstate(over="ignore", invalid="ignore"):  # callers report overflow
            powers = np.arange(n + 1)
            column = t[:, None]
            binomials = np.exp(_log_binomials(n)).astype(float)
            return binomials * column**powers * (1.0 - column) ** (n - powers)
    return _log_space(_log_binomials(n), np.arange(n + 1).astype(float), float(n), t[:, None])


def bernstein_basis(n: int, t: npt.ArrayLike, *, extrapolate: bool = False) -> np.ndarray:
    """All ``n + 1`` Bernstein polynomials of degree ``n`` at ``t``.

    Parameters
    ----------
    n : int
        The degree, at least 0.
    t : float or array_like, shape ``(m,)``
        Parameter values in ``[0, 1]`` (any finite values with ``extrapolate=True``).
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]``.

    Returns
    -------
    ndarray, shape ``(m, n + 1)`` (``(n + 1,)`` for a scalar ``t``)
        Column ``i`` is ``B_i^n(t)``. Every row sums to 1 (partition of unity), and
        ``basis @ P`` is the Bézier curve of the control points ``P``.

    Raises
    ------
    ValueError
        If ``n < 0``, ``t`` is not finite or outside ``[0, 1]`` without ``extrapolate``,
        the basis would hold more than 2**22 values (``m·(n + 1)``; 32 MiB), or a value
        overflows (far outside ``[0, 1]``).
    TypeError
        If ``n`` is not an integer, or ``extrapolate`` is not a bool.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.bernstein_basis(3, 0.5)
    array([0.125, 0.375, 0.375, 0.125])
    """
    n = as_int(n, "n", minimum=0)
    t, scalar = as_parameter(t, extrapolate=as_flag(extrapolate, "extrapolate"))
    if t.shape[0] * (n + 1) > _MAX_BASIS_ENTRIES:
        raise ValueError(
            f"bernstein_basis(n={n}, t) for {t.shape[0]} value{'s' if t.shape[0] != 1 else ''} "
            f"of t would hold {t.shape[0] * (n + 1):,} values, more than the "
            f"{_MAX_BASIS_ENTRIES:,} (32 MiB) it builds at once; evaluate fewer t at a time "
            "or use bernstein(n, i, t) for single polynomials"
        )
    basis = check_finite_result(_basis(n, t), f"bernstein_basis({n}, t)", "stay closer to [0, 1]")
    return basis[0] if scalar else basis


def de_casteljau(
    control_points: npt.ArrayLike, t: npt.ArrayLike, *, extrapolate: bool = False
) -> list[np.ndarray]:
    """The whole de Casteljau cascade at ``t``: a list of ``N + 1`` levels.

    Level 0 is the control points; level ``r`` is obtained from level ``r - 1`` by
    ``lerp``-ing each pair of neighbours::

        P_i^r = (1 - t) P_i^{r-1} + t P_{i+1}^{r-1}

    and the last level holds the single curve point ``c(t) = P_0^N``.

    Parameters
    ----------
    control_points : array_like, shape ``(N + 1, d)``
    t : float or array_like, shape ``(m,)``
        Parameter values in ``[0, 1]`` (any finite values with ``extrapolate=True``).
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]``.

    Returns
    -------
    list of ndarray
        For a scalar ``t`` level ``r`` has shape ``(N + 1 - r, d)``; for ``m`` values,
        ``(m, N + 1 - r, d)``.

    Raises
    ------
    ValueError
        If ``control_points`` is not a finite ``(N + 1, d)`` array, or ``t`` is not
        finite or outside ``[0, 1]`` without ``extrapolate``.
    TypeError
        If an argument is not of the expected type.

    Examples
    --------
    >>> import splinelab as sl
    >>> levels = sl.de_casteljau([[0, 0], [1, 2], [2, 0]], 0.5)
    >>> levels[1]
    array([[0.5, 1. ],
           [1.5, 1. ]])
    >>> levels[-1]  # the curve point
    array([[1., 1.]])
    """
    points = as_points(control_points, "control_points", minimum=1, needs="de_casteljau")
    t, scalar = as_parameter(t, extrapolate=as_flag(extrapolate, "extrapolate"))
    weight = t[:, None, None]
    level = np.broadcast_to(points, (t.shape[0], *points.shape))
    levels = [level]
    with np.errstate(over="ignore", invalid="ignore"):
        while level.shape[1] > 1:
            level = (1.0 - weight) * level[:, :-1] + weight * level[:, 1:]
            levels.append(level)
    check_finite_result(level, "de_casteljau(control_points, t)", "stay closer to [0, 1]")
    if scalar:
        return [np.array(level[0]) for level in levels]
    return [np.array(level) for level in levels]


def _monomial_from_bezier(points: np.ndarray) -> np.ndarray:
    """Coefficients ``a_j = C(N, j) Δ^j P_0`` of ``t^j`` (forward differences of the points).

    Equal to ``C(N, j) Σ_i (-1)^(j-i) C(j, i) P_i``. For high degrees these overflow a
    float (they grow like 4^N); the caller reports it.
    """
    n = points.shape[0] - 1
    out = np.empty_like(points)
    difference = points
    with np.errstate(over="ignore", invalid="ignore"):
        binomials = _binomials(n) if n <= 1000 else np.exp(_log_binomials(n)).astype(float)
        for j in range(n + 1):
            out[j] = binomials[j] * difference[0]
            difference = np.diff(difference, axis=0)
    return out


class BezierCurve(Curve):
    """The Bézier curve of ``N + 1`` control points (degree ``N``)::

        c(t) = Σ_i B_i^N(t) P_i
        c'(t) = N Σ_{i=0}^{N-1} (P_{i+1} - P_i) B_i^{N-1}(t)

    so the end tangents are ``N (P_1 - P_0)`` and ``N (P_N - P_{N-1})``. It interpolates
    ``P_0`` and ``P_N``; the inner control points only steer.

    Parameters
    ----------
    control_points : array_like, shape ``(N + 1, d)``
        The control points; the curve keeps a read-only copy.
    extrapolate : bool, default False
        Allow ``t`` outside ``[0, 1]`` (the same polynomial continues).

    Raises
    ------
    ValueError
        If ``control_points`` is not a finite ``(N + 1, d)`` array.
    TypeError
        If it does not hold real numbers, or ``extrapolate`` is not a bool.

    Notes
    -----
    Any degree works: up to degree 1000 the Bernstein weights use exact binomials, above
    it logarithms (relative accuracy about ``N`` ulps). The ``k``-th derivative is the
    Bézier curve of ``N!/(N-k)! Δ^k P``; where that overflows a float, ``derivative``
    raises ``ValueError`` instead of returning ``inf``.

    Examples
    --------
    >>> import splinelab as sl
    >>> arch = sl.BezierCurve([[0, 0], [1, 2], [2, 0]])
    >>> arch(0.5)
    array([1., 1.])
    >>> arch.derivative(0.0)  # N (P_1 - P_0)
    array([2., 4.])
    >>> arch.derivative(0.5, order=3)  # above the degree: zero
    array([0., 0.])
    """

    def __init__(self, control_points: npt.ArrayLike, *, extrapolate: bool = False):
        points = as_points(control_points, "control_points", minimum=1, needs="BezierCurve")
        self._setup(owned(points), as_flag(extrapolate, "extrapolate"))

    @classmethod
    def _from_owned(cls, points: np.ndarray, extrapolate: bool) -> BezierCurve:
        """A curve of points this module computed (a hodograph, a half): no checks again."""
        curve = cls.__new__(cls)
        points.setflags(write=False)
        curve._setup(points, extrapolate)
        return curve

    def _setup(self, points: np.ndarray, extrapolate: bool) -> None:
        self._control_points = points
        self.degree = points.shape[0] - 1
        self._dimension = points.shape[1]
        self._extrapolate = extrapolate
        self._hodographs: dict[int, BezierCurve] = {0: self}
        self._monomial: np.ndarray | None = None
        if self.degree <= _MONOMIAL_MAX_DEGREE:
            self._monomial = np.ascontiguousarray(_monomial_from_bezier(points).T)

    @property
    def control_points(self) -> np.ndarray:
        """The control points ``P_0 … P_N``, shape ``(N + 1, d)`` (read-only)."""
        return self._control_points

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        if order:
            if order > self.degree:
                return np.zeros((t.shape[0], self._dimension))
            return self._derived(order)._evaluate(t, 0)
        if self._monomial is not None:
            return _monomial_values(self._monomial, t)
        return self._bernstein_values(t)

    def _bernstein_values(self, t: np.ndarray) -> np.ndarray:
        """``Σ_i B_i^N(t) P_i`` through the Bernstein basis, at any degree.

        Each value is a combination of the points with non-negative weights, so a curve
        of positive numbers (a rational curve's denominator) is accurate relative to its
        own size, not only to ``max |P_i|`` as the monomial route of low degrees is.
        """
        out = np.empty((t.shape[0], self._dimension))
        chunk = max(1, _CHUNK // (self.degree + 1))
        with np.errstate(over="ignore", invalid="ignore"):  # Curve reports overflow
            for start in range(0, t.shape[0], chunk):
                block = t[start : start + chunk]
                out[start : start + chunk] = _basis(self.degree, block) @ self._control_points
        return out

    def _derived(self, order: int) -> BezierCurve:
        """The ``order``-th derivative: the Bézier curve of ``N!/(N-order)! Δ^order P``."""
        curve = self._hodographs.get(order)
        if curve is None:
            difference = np.diff(self._control_points, n=order, axis=0)
            factor = _derivative_factors(self.degree, order)[-1]  # N! / (N - order)!
            with np.errstate(over="ignore", invalid="ignore"):
                points = np.where(difference == 0.0, 0.0, difference * factor)
            curve = BezierCurve._from_owned(points, self._extrapolate)
            self._hodographs[order] = curve
        return curve

    def hodograph(self) -> BezierCurve:
        """The derivative as a Bézier curve of degree ``N - 1``.

        Returns
        -------
        BezierCurve
            The curve of the control points ``N (P_{i+1} - P_i)``; for a degree-0 curve
            (a single point) the zero curve.

        Raises
        ------
        ValueError
            If the derivative's control points overflow a float.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.BezierCurve([[0, 0], [1, 2], [2, 0]]).hodograph().control_points
        array([[ 2.,  4.],
               [ 2., -4.]])
        """
        if self.degree == 0:
            points = np.zeros_like(self._control_points)
        else:
            with np.errstate(over="ignore", invalid="ignore"):
                points = self.degree * np.diff(self._control_points, axis=0)
            check_finite_result(points, "the hodograph's control points")
        return BezierCurve._from_owned(points, self._extrapolate)

    def split(self, t: float = 0.5) -> tuple[BezierCurve, BezierCurve]:
        """Subdivide at ``t``: two Bézier curves of the same degree that together trace this one.

        The left curve's control points are the first point of every de Casteljau level,
        the right curve's the last point of every level (in reverse). Each is
        parametrized over its own ``[0, 1]``.

        Parameters
        ----------
        t : float, default 0.5
            Where to split, in ``[0, 1]``.

        Returns
        -------
        (BezierCurve, BezierCurve)
            The part over ``[0, t]`` and the part over ``[t, 1]``.

        Raises
        ------
        ValueError
            If ``t`` is not in ``[0, 1]``.
        TypeError
            If ``t`` is not a real number.

        Examples
        --------
        >>> import splinelab as sl
        >>> left, right = sl.BezierCurve([[0, 0], [1, 2], [2, 0]]).split(0.5)
        >>> left.control_points
        array([[0. , 0. ],
               [0.5, 1. ],
               [1. , 1. ]])
        """
        t = as_real(t, "t")
        if not 0.0 <= t <= 1.0:
            raise ValueError(f"t must lie in [0, 1] to split the curve, got {t!r}")
        levels = de_casteljau(self._control_points, t)
        left = np.array([level[0] for level in levels])
        right = np.array([level[-1] for level in reversed(levels)])
        return (
            BezierCurve._from_owned(left, self._extrapolate),
            BezierCurve._from_owned(right, self._extrapolate),
        )

    def elevate(self) -> BezierCurve:
        """The same curve with one degree more: ``N + 2`` control points::

            Q_i = (i / (N + 1)) P_{i-1} + (1 - i / (N + 1)) P_i,   i = 0 … N + 1

        Returns
        -------
        BezierCurve
            A curve of degree ``N + 1`` that traces the same points for every ``t``.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.BezierCurve([[0, 0], [2, 2]]).elevate().control_points
        array([[0., 0.],
               [1., 1.],
               [2., 2.]])
        """
        n = self.degree
        points = self._control_points
        alpha = (np.arange(1, n + 1) / (n + 1))[:, None]
        inner = alpha * points[:-1] + (1.0 - alpha) * points[1:]
        return BezierCurve._from_owned(
            np.vstack([points[:1], inner, points[-1:]]), self._extrapolate
        )

    @property
    def coefficients(self) -> np.ndarray:
        """Monomial coefficients ``a_0 … a_N`` of ``c(t) = Σ a_j t^j``, shape ``(N + 1, d)``.

        Raises ``ValueError`` where they overflow a float (they grow like ``4^N``).
        """
        out = check_finite_result(
            _monomial_from_bezier(self._control_points),
            f"the monomial coefficients of this degree-{self.degree} curve",
            "use its control points",
        )
        out.setflags(write=False)
        return out

    def __repr__(self) -> str:
        return f"BezierCurve(degree={self.degree}, dimension={self._dimension})"


def subdivide(
    curve: BezierCurve, t: float = 0.5, depth: int = 0
) -> list[tuple[BezierCurve, float, float, int]]:
    """Split ``curve`` at ``t``, then halve every piece ``depth`` times (de Casteljau).

    The control polygons of the pieces converge to the curve as ``depth`` grows: each
    halving divides their distance from the curve (:func:`polygon_distance`) by about 4.

    Parameters
    ----------
    curve : BezierCurve
        The curve to subdivide.
    t : float, default 0.5
        Where the first split falls, in ``[0, 1]``.
    depth : int, default 0
        How many times every piece is halved after the first split.

    Returns
    -------
    list of tuple
        ``2 ** (depth + 1)`` tuples ``(piece, a, b, side)`` in order along the curve:
        ``piece`` is a :class:`BezierCurve` of the same degree that traces ``curve`` over
        ``[a, b]`` (``piece(s) = curve(a + s (b - a))``); ``side`` is 0 for the pieces of
        ``[0, t]`` and 1 for those of ``[t, 1]``.

    Raises
    ------
    TypeError
        ``curve`` not a :class:`BezierCurve`.
    ValueError
        ``t`` outside ``[0, 1]``, ``depth`` negative.

    Examples
    --------
    >>> curve = BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
    >>> pieces = subdivide(curve, 0.25, depth=1)
    >>> [(a, b, side) for _, a, b, side in pieces]
    [(0.0, 0.125, 0), (0.125, 0.25, 0), (0.25, 0.625, 1), (0.625, 1.0, 1)]
    >>> piece, a, b, _ = pieces[2]
    >>> bool(np.allclose(piece(0.5), curve((a + b) / 2)))
    True
    """
    from ._validation import as_int, as_real

    if not isinstance(curve, BezierCurve):
        raise TypeError(f"curve must be a BezierCurve, got {type(curve).__name__}")
    t = as_real(t, "t")
    if not 0.0 <= t <= 1.0:
        raise ValueError(f"t must lie in [0, 1], got {t!r}")
    depth = as_int(depth, "depth", minimum=0)
    left, right = curve.split(t)
    pieces = [(left, 0.0, t, 0), (right, t, 1.0, 1)]
    for _ in range(depth):
        halves = []
        for piece, a, b, side in pieces:
            first, second = piece.split(0.5)
            middle = (a + b) / 2.0
            halves += [(first, a, middle, side), (second, middle, b, side)]
        pieces = halves
    return pieces


def _distances_to_polylines(points: np.ndarray, polylines: np.ndarray) -> np.ndarray:
    """Distances ``(K, M)`` of the points ``(K, M, d)`` to the polylines ``(K, L, d)``,
    each set of points to its own polyline (the nearest of its legs)."""
    a, leg = polylines[:, :-1], np.diff(polylines, axis=1)  # (K, L - 1, d)
    length2 = np.einsum("kld,kld->kl", leg, leg)
    offset = points[:, :, None, :] - a[:, None, :, :]  # (K, M, L - 1, d)
    along = np.einsum("kmld,kld->kml", offset, leg)
    s = np.divide(along, length2[:, None, :], out=np.zeros_like(along), where=length2[:, None] > 0)
    foot = a[:, None] + np.clip(s, 0.0, 1.0)[..., None] * leg[:, None]
    return np.sqrt(((points[:, :, None, :] - foot) ** 2).sum(axis=3)).min(axis=2)


def _stack_values(polygons: np.ndarray, s: np.ndarray, order: int) -> np.ndarray:
    """``c_k^(order)(s_km)`` of the Bézier curves ``polygons`` ``(K, N + 1, d)`` at ``s``
    ``(K, M)``: the Bernstein form of the ``order``-th hodograph."""
    n = polygons.shape[1] - 1
    if order > n:
        return np.zeros((*s.shape, polygons.shape[2]))
    points = np.diff(polygons, n=order, axis=1) * (math.perm(n, order) if order else 1)
    basis = _basis(n - order, s.reshape(-1)).reshape(*s.shape, n - order + 1)
    return np.matmul(basis, points)


def _nearest_in(
    polygons: np.ndarray, points: np.ndarray, s: np.ndarray, lo: np.ndarray, hi: np.ndarray
) -> np.ndarray:
    """The distance of each point ``(Q, d)`` to its curve ``polygons`` ``(Q, N + 1, d)``
    at the nearest point in ``[lo, hi]``, from ``s``: Newton's method on ``g(s) = (c(s) - q)
    · c'(s) = 0`` kept in its bracket (a bisection where a step would leave it). Returns the
    least distance of every point tried, shape ``(Q,)``."""
    q, s = points[:, None, :], s[:, None]
    lo, hi = lo[:, None], hi[:, None]
    out = np.full(points.shape[0], np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        for step in range(_NEAREST_STEPS + 1):
            offset = _stack_values(polygons, s, 0) - q
            out = np.minimum(out, np.sqrt((offset**2).sum(axis=2))[:, 0])
            if step == _NEAREST_STEPS:
                break
            first = _stack_values(polygons, s, 1)
            g = (offset * first).sum(axis=2)
            slope = (first**2).sum(axis=2) + (offset * _stack_values(polygons, s, 2)).sum(axis=2)
            lo, hi = np.where(g < 0.0, s, lo), np.where(g > 0.0, s, hi)
            newton = s - g / slope
            inside = (slope > 0.0) & (newton >= lo) & (newton <= hi)
            s = np.where(g == 0.0, s, np.where(inside, newton, 0.5 * (lo + hi)))
    return out


def _distances_to_curves(points: np.ndarray, polygons: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Distances ``(K, M)`` of the points ``(K, M, d)`` to the Bézier curves ``polygons``.

    From the samples at ``u`` (sorted, both ends among them): around each of the two
    nearest local minima of the sampled distance, the nearest point of the curve between
    the neighbouring samples (:func:`_nearest_in`). Never farther than the nearest sample;
    the true distance unless the nearest point lies in a dip of the distance narrower than
    the samples' spacing.
    """
    count, many, dimension = points.shape
    samples = np.einsum("mi,kid->kmd", _basis(polygons.shape[1] - 1, u), polygons)
    gap = np.sqrt(((points[:, :, None, :] - samples[:, None, :, :]) ** 2).sum(axis=3))
    out = gap.min(axis=2).ravel()
    padded = np.pad(gap, ((0, 0), (0, 0), (1, 1)), constant_values=np.inf)
    dips = np.where((gap <= padded[..., :-2]) & (gap <= padded[..., 2:]), gap, np.inf)
    best = np.argsort(dips, axis=2)[..., :2].reshape(count * many, -1)  # the two nearest
    dips = dips.reshape(count * many, -1)
    owner = np.repeat(np.arange(count), many)
    flat = points.reshape(count * many, dimension)
    last = u.shape[0] - 1
    # no point of the curve between two samples is nearer than the nearer sample less
    # the curve's largest speed (N times its longest leg) times the spacing
    speed = (polygons.shape[1] - 1) * np.sqrt((np.diff(polygons, axis=1) ** 2).sum(axis=2)).max(1)
    reach = (speed * float(np.diff(u).max()))[owner]
    for c in range(best.shape[1]):
        i = best[:, c]
        gap_i = dips[np.arange(i.shape[0]), i]
        where = np.flatnonzero(np.isfinite(gap_i) & ((c == 0) | (gap_i - reach < out)))
        j = i[where]
        lo, hi = u[np.maximum(j - 1, 0)], u[np.minimum(j + 1, last)]
        reached = _nearest_in(polygons[owner[where]], flat[where], u[j], lo, hi)
        out[where] = np.minimum(out[where], reached)
    return out.reshape(count, many)


def _largest(
    evaluate: Callable[[np.ndarray, np.ndarray], np.ndarray],
    owner: np.ndarray,
    slope: np.ndarray,
    x: np.ndarray,
    values: np.ndarray,
    owners: int,
    tolerance: float,
    keep: int = 4,
    split: int = 4,
    rounds: int = 16,
) -> np.ndarray:
    """The largest value of each owner's functions on ``[0, 1]``, from samples and bounds.

    Piece ``p`` (of ``P``) is a function ``f_p`` on ``[0, 1]`` with Lipschitz constant
    ``slope[p]``, belonging to owner ``owner[p]``; ``values[p]`` are its values at the
    sorted ``x`` (both ends among them); ``evaluate(pieces, x)`` gives ``f`` of the given
    pieces at the given points. Branch and bound: an interval ``[x₀, x₁]`` between two
    known values cannot hold more than ``(f₀ + f₁ + slope·(x₁ − x₀)) / 2``; the intervals
    that could still beat their owner's best by more than ``tolerance`` times it are cut
    in ``split`` (at most ``keep`` an owner a round, the most promising), until none is
    left or after ``rounds`` rounds. Returns ``(owners,)``: the best value found, within
    ``tolerance`` of the maximum relative to it, unless the rounds ran out.
    """
    best = np.full(owners, -np.inf)
    np.maximum.at(best, owner, values.max(axis=1))
    piece = np.repeat(np.arange(owner.shape[0]), x.shape[0] - 1)
    x0, x1 = np.tile(x[:-1], owner.shape[0]), np.tile(x[1:], owner.shape[0])
    f0, f1 = values[:, :-1].ravel(), values[:, 1:].ravel()
    for _ in range(rounds):
        bound = 0.5 * (f0 + f1 + slope[piece] * (x1 - x0))
        target = best[owner[piece]]
        open_ = bound > target + tolerance * np.abs(target) + 1e-15
        if not open_.any():
            break
        piece, x0, x1, f0, f1, bound = (a[open_] for a in (piece, x0, x1, f0, f1, bound))
        # the `keep` most promising intervals of each owner
        order = np.lexsort((-bound, owner[piece]))
        group = owner[piece][order]
        rank = np.arange(order.shape[0]) - np.searchsorted(group, group)
        chosen = order[rank < keep]
        piece, x0, x1, f0, f1 = (a[chosen] for a in (piece, x0, x1, f0, f1))
        # each interval in `split` parts: (I, split + 1) ends, the inner ones new
        fraction = np.arange(split + 1) / split
        ends = x0[:, None] + fraction * (x1 - x0)[:, None]
        inner = evaluate(np.repeat(piece, split - 1), ends[:, 1:-1].ravel())
        known = np.column_stack([f0, inner.reshape(-1, split - 1), f1])
        np.maximum.at(best, owner[piece], known.max(axis=1))
        piece = np.repeat(piece, split)
        x0, x1 = ends[:, :-1].ravel(), ends[:, 1:].ravel()
        f0, f1 = known[:, :-1].ravel(), known[:, 1:].ravel()
    return best


def polygon_distances(
    polygons: npt.ArrayLike, samples: int = 64, *, tolerance: float = 1e-4
) -> np.ndarray:
    """:func:`polygon_distance` of many Bézier curves of one degree at once.

    Parameters
    ----------
    polygons : array_like, shape ``(K, N + 1, d)``
        The control polygons (for instance those of the pieces of :func:`subdivide`).
    samples : int, default 64
        As for :func:`polygon_distance`.
    tolerance : float, default 1e-4
        As for :func:`polygon_distance`.

    Returns
    -------
    numpy.ndarray, shape ``(K,)``

    Raises
    ------
    ValueError
        ``polygons`` not a finite array of shape ``(K, N + 1, d)`` with ``K >= 1``, ``N >= 1``;
        ``samples`` below 2; ``tolerance`` not in ``(0, 1)``.
    TypeError
        ``polygons`` not real numbers, ``samples`` not an integer.

    Examples
    --------
    The pieces of a subdivision, all at once: each halving brings the polygons about four
    times closer to the curve.

    >>> curve = BezierCurve([[-1.0, 0.0], [0.0, 1.0], [1.0, 0.0]])
    >>> polygons = [
    ...     [p.control_points for p, *_ in subdivide(curve, 0.5, depth)] for depth in (0, 1)
    ... ]
    >>> [round(float(polygon_distances(p).max()), 4) for p in polygons]
    [0.1129, 0.0303]
    """
    array = np.asarray(polygons)
    if array.dtype.kind not in "iuf":
        raise TypeError(f"polygons must hold real numbers, got dtype {array.dtype}")
    array = array.astype(float)
    if array.ndim != 3 or array.shape[0] < 1 or array.shape[1] < 2 or array.shape[2] < 1:
        raise ValueError(
            "polygons must have shape (K, N + 1, d) with K >= 1 and N >= 1, "
            f"got shape {array.shape}"
        )
    if not np.isfinite(array).all():
        raise ValueError("polygons must be finite")
    samples = as_int(samples, "samples", minimum=2)
    tolerance = as_real(tolerance, "tolerance")
    if not 0.0 < tolerance < 1.0:
        raise ValueError(f"tolerance must be in (0, 1), a relative accuracy, got {tolerance!r}")
    scale = np.abs(array).max(axis=(1, 2))
    safe = np.where(scale > 0.0, scale, 1.0)
    unit = array / safe[:, None, None]  # unit size: no square over- or underflows
    u = np.linspace(0.0, 1.0, samples)
    along = np.linspace(0.0, 1.0, samples // 4 + 2)  # a leg's first samples
    guesses = np.linspace(0.0, 1.0, min(samples, 33))  # where the nearest point starts
    out = np.empty(array.shape[0])
    block = max(1, 8192 // (samples * array.shape[1]))  # bounded temporaries
    for k in range(0, array.shape[0], block):
        p = unit[k : k + block]
        out[k : k + block] = _hausdorff(p, u, along, guesses, tolerance)
    return out * np.where(scale > 0.0, scale, 0.0)


def _hausdorff(
    p: np.ndarray, u: np.ndarray, along: np.ndarray, guesses: np.ndarray, tolerance: float
) -> np.ndarray:
    """:func:`polygon_distances` of polygons ``p`` ``(K, N + 1, d)`` of unit size.

    Each one-sided distance is the largest of a function along a parameter: the distance
    to the polygon along the curve (Lipschitz with the curve's largest speed, at most
    ``N`` times its longest leg), the distance to the curve along each leg (Lipschitz 1
    in the leg's length). Both start from samples (``u`` on the curve, ``along`` on
    each leg) and are refined by :func:`_largest` to ``tolerance`` of the distance.
    """
    count, n = p.shape[0], p.shape[1] - 1
    legs = np.diff(p, axis=1)  # (K, N, d)
    length = np.sqrt((legs**2).sum(axis=2))  # (K, N)
    owner = np.arange(count)

    def from_curve(piece: np.ndarray, x: np.ndarray) -> np.ndarray:
        on_curve = _stack_values(p[piece], x[:, None], 0)
        return _distances_to_polylines(on_curve, p[piece])[:, 0]

    on_curve = np.einsum("mi,kid->kmd", _basis(n, u), p)
    first = _distances_to_polylines(on_curve, p)  # (K, samples)
    speed = n * length.max(axis=1)
    curve_side = _largest(from_curve, owner, speed, u, first, count, tolerance)

    def from_polygon(piece: np.ndarray, x: np.ndarray) -> np.ndarray:
        k, leg = np.divmod(piece, n)
        q = p[k, leg] + x[:, None] * legs[k, leg]
        return _distances_to_curves(q[:, None, :], p[k], guesses)[:, 0]

    points = p[:, :-1, None, :] + along[None, None, :, None] * legs[:, :, None, :]
    first = _distances_to_curves(points.reshape(count, -1, p.shape[2]), p, guesses)
    polygon_side = _largest(
        from_polygon,
        np.repeat(owner, n),
        length.ravel(),
        along,
        first.reshape(count * n, along.shape[0]),
        count,
        tolerance,
    )
    return np.maximum(curve_side, polygon_side)


def polygon_distance(curve: BezierCurve, samples: int = 64, *, tolerance: float = 1e-4) -> float:
    """The distance between a Bézier curve and its control polygon (Hausdorff).

    The larger of the two one-sided distances: how far the farthest point of the curve
    is from the polygon, and how far the farthest point of the polygon is from the
    curve. It is what shrinks when a curve is subdivided (:func:`subdivide`): a piece
    ``h`` long has a polygon within ``O(h²)`` of it, so every halving divides the
    distance by about 4 (once the pieces are short, and where the curve does not stop,
    ``c' = 0``), while the pieces themselves trace the curve exactly.

    Parameters
    ----------
    curve : BezierCurve
        The curve (any dimension).
    samples : int, default 64
        Where the two distances are first measured: at this many points of the curve
        (to the polygon, exactly), and at a quarter as many of each leg of the polygon
        (to the curve, by Newton's method from the nearest of 33 samples of it, both
        ends among them). Between them, where the largest value could be, by bounds on
        how fast each distance can change (the distance to the curve is exact unless the
        curve's nearest point lies in a dip narrower than its samples' spacing).
    tolerance : float, default 1e-4
        The relative accuracy: the result is within ``tolerance`` times the distance of
        the true one (unless the refinement's 16 rounds run out first, on a polygon that
        is almost as far from the curve along a whole leg); coarser is faster.

    Returns
    -------
    float

    Raises
    ------
    TypeError
        ``curve`` not a :class:`BezierCurve`, ``samples`` not an integer.
    ValueError
        ``samples`` below 2, ``tolerance`` not in ``(0, 1)``.

    Examples
    --------
    The symmetric quadratic of height ``h`` over ``[-1, 1]`` is ``h / 2`` from its
    polygon (at the middle control point, above the curve's apex):

    >>> curve = BezierCurve([[-1.0, 0.0], [0.0, 1.0], [1.0, 0.0]])
    >>> round(polygon_distance(curve), 6)
    0.5
    >>> left, right = curve.split(0.5)
    >>> round(polygon_distance(curve) / polygon_distance(left), 1)  # about 4
    4.4
    """
    if not isinstance(curve, BezierCurve):
        raise TypeError(f"curve must be a BezierCurve, got {type(curve).__name__}")
    if curve.degree == 0:
        return 0.0  # one point: the curve is its polygon
    return float(polygon_distances(curve.control_points[None], samples, tolerance=tolerance)[0])


def match_curvature(left: npt.ArrayLike, right: npt.ArrayLike) -> np.ndarray:
    """The control points of ``right`` with its third point placed for a G² join.

    ``left`` (degree ``m``) ends where ``right`` (degree ``n``) starts, and ``right[1]``
    lies on the tangent line at the join (a G¹ join). The signed curvature of a Bézier
    curve at its ends depends only on the first or last three control points:

    .. math::

        κ(1) = \\frac{m - 1}{m} \\frac{(p_{m-1} - p_{m-2}) × (p_m - p_{m-1})}{|p_m - p_{m-1}|^3},
        \\qquad
        κ(0) = \\frac{n - 1}{n} \\frac{h}{|q_1 - q_0|^2},

    with ``h = T × (q_2 - q_0)`` the signed distance of ``q_2`` from the tangent line
    (``T`` the unit tangent). Equal curvature on both sides therefore puts ``q_2`` on the
    line parallel to the tangent at ``h = n/(n-1) · κ(1) · |q_1 - q_0|²`` (``1.5 κ
    |q_1 - q_0|²`` for cubics); ``q_2`` keeps its position along the tangent.

    Parameters
    ----------
    left, right : array_like, shape ``(m + 1, 2)`` and ``(n + 1, 2)``
        Control points in the plane, each of degree at least 2.

    Returns
    -------
    numpy.ndarray, shape ``(n + 1, 2)``
        ``right`` with ``right[2]`` moved; the other points as given.

    Raises
    ------
    ValueError
        Points not 2-D, a degree below 2, or a join leg of zero length (``left[-1] =
        left[-2]`` or ``right[1] = right[0]``: no tangent, no curvature).

    Examples
    --------
    >>> left = [[0.0, 0.0], [1.0, 1.0], [2.0, 1.0], [3.0, 1.0]]  # straight at its end
    >>> match_curvature(left, [[3.0, 1.0], [4.0, 1.0], [5.0, 3.0], [6.0, 0.0]])[2]
    array([5., 1.])
    """
    p = as_points(left, "left", minimum=3, needs="match_curvature")
    q = as_points(right, "right", minimum=3, needs="match_curvature").copy()
    if p.shape[1] != 2 or q.shape[1] != 2:
        raise ValueError(
            f"left and right must be points in the plane, shape (n, 2), got shapes "
            f"{p.shape} and {q.shape}"
        )
    scale = max(float(np.abs(p).max()), float(np.abs(q).max()), 1.0)
    leg_left, leg_right = p[-1] - p[-2], q[1] - q[0]
    length_left, length_right = math.hypot(*leg_left), math.hypot(*leg_right)
    for name, length in (
        ("left[-1] - left[-2]", length_left),
        ("right[1] - right[0]", length_right),
    ):
        if length <= 1e-12 * scale:
            raise ValueError(
                f"the join leg {name} has zero length: the tangent at the join has no "
                "direction, so the curvature there is undefined"
            )
    m, n = p.shape[0] - 1, q.shape[0] - 1
    before = p[-2] - p[-3]
    kappa = (m - 1) / m * (before[0] * leg_left[1] - before[1] * leg_left[0]) / length_left**3
    tangent = leg_right / length_right
    normal = np.array([-tangent[1], tangent[0]])
    along = float(np.dot(q[2] - q[0], tangent))
    h = n / (n - 1) * kappa * length_right**2
    q[2] = q[0] + along * tangent + h * normal
    return q
