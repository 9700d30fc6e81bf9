"""Interpolating cubic splines that are C²: one tridiagonal system for all the tangents.

The spline through ``P_0 … P_{n-1}`` is made of cubic Hermite segments (as the cardinal
spline is), but its tangents ``m_i`` are not read off the neighbours: they are the
unknowns that make the second derivative continuous. With the local parameter
``u ∈ [0, 1]`` of every segment, segment ``i`` has ``c_i''(0) = 6 (P_{i+1} - P_i) - 4 m_i
- 2 m_{i+1}`` and ``c_i''(1) = -6 (P_{i+1} - P_i) + 2 m_i + 4 m_{i+1}``, so the join
``c_{i-1}''(1) = c_i''(0)`` at an inner point reads::

    m_{i-1} + 4 m_i + m_{i+1} = 3 (P_{i+1} - P_{i-1})

``n - 2`` such rows for ``n`` unknowns: two end conditions close the system.

* ``"natural"``: ``c''= 0`` at both ends, ``2 m_0 + m_1 = 3 (P_1 - P_0)`` and
  ``m_{n-2} + 2 m_{n-1} = 3 (P_{n-1} - P_{n-2})``;
* ``"clamped"``: the end tangents are given, ``m_0 = T_0 / S`` and ``m_{n-1} = T_1 / S``
  (``T`` is ``dc/dt``, the spline's own derivative, and ``S = n - 1`` segments);
* ``"not-a-knot"``: the third derivative is continuous at ``P_1`` and ``P_{n-2}`` too
  (the first two and the last two segments are one cubic each); that condition,
  ``m_0 - m_2 = 4 P_1 - 2 P_0 - 2 P_2``, plus the row of ``P_1`` gives the tridiagonal
  row ``m_0 + 2 m_1 = (-5 P_0 + 4 P_1 + P_2) / 2`` (likewise at the other end);
* ``closed=True``: the join rows hold at every point, indices modulo ``n``: a cyclic
  tridiagonal system.

The matrix is tridiagonal and diagonally dominant, so it is solved in ``O(n)`` by
elimination without pivoting (:func:`solve_tridiagonal`), never as a dense system.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ._validation import (
    _as_float_array,
    _check_finite,
    as_choice,
    as_flag,
    as_points,
    owned,
    read_only,
    scale_if_extreme,
)
from .hermite import CubicHermiteSpline

__all__ = ["CUBIC_ENDS", "TridiagonalSystem", "solve_tridiagonal", "CubicSpline"]

#: The end conditions of an open cubic spline.
CUBIC_ENDS = ("natural", "clamped", "not-a-knot")

#: Largest system that :meth:`TridiagonalSystem.matrix` writes out densely.
_DENSE_LIMIT = 2000


def _as_diagonal(value: npt.ArrayLike, name: str, n: int | None) -> np.ndarray:
    array = _as_float_array(value, name)
    if array.ndim != 1 or (n is not None and array.shape[0] != n):
        expected = "a 1-D array" if n is None else f"a 1-D array of {n} values"
        raise ValueError(f"{name} must be {expected}, got shape {array.shape}")
    _check_finite(array, name)
    return array


def _eliminate(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Solve the tridiagonal system by odd-even (cyclic) reduction.

    Row ``i`` is ``a_i x_{i-1} + b_i x_i + c_i x_{i+1} = d_i`` (``a_0 = c_{n-1} = 0``),
    ``d`` of shape ``(n, k)``. Each level eliminates the odd-numbered unknowns from the
    even-numbered rows, which leaves a tridiagonal system of half the size; the last
    level has one unknown, and the odd ones follow back up from their two neighbours.
    The same Gaussian elimination as the Thomas algorithm in another order of the rows,
    ``O(n)`` work in about ``log2 n`` whole-array steps (a row-by-row loop in Python
    would be hundreds of times slower), and stable for diagonally dominant matrices.
    """
    levels = []
    while b.shape[0] > 1:
        ae, be, ce, de = a[0::2], b[0::2], c[0::2], d[0::2]
        ao, bo, co, do = a[1::2], b[1::2], c[1::2], d[1::2]
        even, odd = be.shape[0], bo.shape[0]
        inverse = 1.0 / bo
        # row 2j takes -a/b of row 2j-1 (odd j-1) and -c/b of row 2j+1 (odd j)
        left = -ae[1:] * inverse[: even - 1]
        right = -ce[:odd] * inverse
        new_a = np.zeros(even)
        new_c = np.zeros(even)
        new_a[1:] = left * ao[: even - 1]
        new_c[:odd] = right * co
        new_b = be.copy()
        new_b[1:] += left * co[: even - 1]
        new_b[:odd] += right * ao
        new_d = de.copy()
        new_d[1:] += left[:, None] * do[: even - 1]
        new_d[:odd] += right[:, None] * do
        levels.append((ao, inverse, co, do))
        a, b, c, d = new_a, new_b, new_c, new_d
    x = d / b[:, None]
    for ao, inverse, co, do in reversed(levels):
        odd = ao.shape[0]
        full = np.empty((x.shape[0] + odd, x.shape[1]))
        full[0::2] = x
        odd_x = do - ao[:, None] * x[:odd]
        after = x[1 : odd + 1]  # the right neighbour of odd row j is even row j + 1
        odd_x[: after.shape[0]] -= co[: after.shape[0], None] * after
        odd_x *= inverse[:, None]
        full[1::2] = odd_x
        x = full
    return x


def solve_tridiagonal(
    lower: npt.ArrayLike,
    diagonal: npt.ArrayLike,
    upper: npt.ArrayLike,
    rhs: npt.ArrayLike,
    *,
    cyclic: bool = False,
) -> np.ndarray:
    """Solve a tridiagonal (or cyclic tridiagonal) system in ``O(n)``.

    Row ``i`` reads ``lower[i] x_{i-1} + diagonal[i] x_i + upper[i] x_{i+1} = rhs[i]``.
    Open (default): ``lower[0]`` and ``upper[-1]`` are outside the matrix and must be 0.
    ``cyclic=True``: indices wrap around, so ``lower[0]`` multiplies ``x_{n-1}`` and
    ``upper[-1]`` multiplies ``x_0`` (the corners of the matrix); solved by the
    Sherman–Morrison formula as an open system with a rank-one correction.

    Elimination without pivoting (odd-even reduction), fast for diagonally dominant
    matrices such as the cubic spline's; where its residual shows it unreliable, the
    system is solved again with partial pivoting.

    Parameters
    ----------
    lower, diagonal, upper : array-like, shape ``(n,)``
    rhs : array-like, shape ``(n,)`` or ``(n, k)``
        One right-hand side, or ``k`` of them (e.g. one per coordinate).
    cyclic : bool

    Returns
    -------
    numpy.ndarray
        ``x``, shaped like ``rhs``.

    Raises
    ------
    ValueError
        For mismatched shapes, non-finite entries, a non-zero ``lower[0]`` or
        ``upper[-1]`` in an open system, or a matrix that is singular to working precision
        (for a cyclic one: or whose tridiagonal part, without its corners, is).

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> sl.solve_tridiagonal([0, 1, 1], [4, 4, 4], [1, 1, 0], [5, 6, 5]).tolist()
    [1.0, 1.0, 1.0]
    """
    cyclic = as_flag(cyclic, "cyclic")
    b = _as_diagonal(diagonal, "diagonal", None)
    n = b.shape[0]
    if n == 0:
        raise ValueError("diagonal must hold at least one value, got an empty array")
    a = _as_diagonal(lower, "lower", n)
    c = _as_diagonal(upper, "upper", n)
    d = _as_float_array(rhs, "rhs")
    if d.ndim not in (1, 2) or d.shape[0] != n:
        raise ValueError(
            f"rhs must have shape ({n},) or ({n}, k) like the diagonal, got shape {d.shape}"
        )
    _check_finite(d, "rhs")
    if not cyclic and (a[0] != 0.0 or c[-1] != 0.0):
        raise ValueError(
            "lower[0] and upper[-1] lie outside an open tridiagonal matrix and must be 0, "
            f"got {a[0]!r} and {c[-1]!r}; pass cyclic=True for a cyclic system"
        )
    x = _solve(a, b, c, d.reshape(n, -1), cyclic)
    return x[:, 0] if d.ndim == 1 else x


def _solve(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, cyclic: bool) -> np.ndarray:
    """:func:`solve_tridiagonal` on checked arrays, ``d`` of shape ``(n, k)``.

    Every row is first scaled by a power of two (exact) so that its largest entry lies in
    ``[1, 2)``: no product of two entries overflows at 1e160 or underflows at 1e-170. A
    matrix singular to working precision raises.
    """
    n = b.shape[0]
    a, b, c, d = _equilibrate(a, b, c, d)
    with np.errstate(all="ignore"):
        if cyclic and n > 2:
            solution = _solve_cyclic(a, b, c, d)
        else:
            if cyclic:  # n <= 2: the corners fall on the band
                a, b, c = a.copy(), b.copy(), c.copy()
                if n == 2:
                    c[0] += a[0]
                    a[1] += c[1]
                else:
                    b += a + c
                a[0] = c[-1] = 0.0
            solution = _solve_open(a, b, c, d)
    if solution is None:
        what = "cyclic tridiagonal system" if cyclic else "tridiagonal system"
        raise ValueError(f"the {what} is singular to working precision: no reliable solution")
    return solution


def _solve_open(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray | None:
    """An open system by the fast reduction, kept where its residual shows it backward
    stable, else by partial pivoting; ``None`` for a singular matrix."""
    x = _eliminate(a, b, c, d)
    if _backward_stable(a, b, c, d, x, False):
        return x
    return _eliminate_pivoting(a, b, c, d)


def _equilibrate(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The rows scaled by powers of two so that each one's largest entry is in ``[1, 2)``."""
    largest = np.maximum(np.maximum(np.abs(a), np.abs(b)), np.abs(c))
    exponent = np.frexp(largest)[1]
    if not (largest > 0.0).all():  # a zero row: singular, the solver reports it
        exponent = np.where(largest > 0.0, exponent, 1)
    if (exponent == 1).all():
        return a, b, c, d
    scale = np.ldexp(1.0, 1 - exponent)
    with np.errstate(over="ignore", under="ignore"):
        return a * scale, b * scale, c * scale, d * scale[:, None]


def _residual_parts(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, x: np.ndarray, cyclic: bool
) -> tuple[np.ndarray, np.ndarray]:
    """``A x`` and ``|A| |x|`` row by row (the corners included for a cyclic system)."""
    before = np.roll(x, 1, axis=0) if cyclic else np.vstack([np.zeros_like(x[:1]), x[:-1]])
    after = np.roll(x, -1, axis=0) if cyclic else np.vstack([x[1:], np.zeros_like(x[:1])])
    product = a[:, None] * before + b[:, None] * x + c[:, None] * after
    size = np.abs(a)[:, None] * np.abs(before) + np.abs(b)[:, None] * np.abs(x)
    size += np.abs(c)[:, None] * np.abs(after)
    return product, size


#: The largest backward error ``max |A x - d| / max (|A| |x| + |d|)`` accepted.
_BACKWARD_TOLERANCE = 2.0**-40


def _backward_stable(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, x: np.ndarray, cyclic: bool
) -> bool:
    """Whether ``x`` is finite and solves a system within ``2^-40`` of ``A x = d``."""
    if not np.isfinite(x).all():
        return False
    product, size = _residual_parts(a, b, c, x, cyclic)
    residual = np.abs(product - d).max(axis=0)
    bound = (size + np.abs(d)).max(axis=0)
    return bool((residual <= _BACKWARD_TOLERANCE * bound).all())


def _eliminate_pivoting(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray
) -> np.ndarray | None:
    """Gaussian elimination with partial pivoting (LAPACK's ``gtsv``), or ``None`` if singular.

    Row by row in Python, so slower than :func:`_eliminate`; only used where that one is
    not backward stable. A swap of rows ``i`` and ``i + 1`` fills in a second
    superdiagonal. The matrix counts as singular when a pivot is below
    ``n·ε·max |A|``.
    """
    n = b.shape[0]
    diag, upper, second = b.tolist(), c.tolist(), [0.0] * n
    lower = a.tolist()  # lower[i + 1] is the entry below diag[i]
    rhs = d.astype(float, copy=True)
    for i in range(n - 1):
        below = lower[i + 1]
        if abs(diag[i]) >= abs(below):
            if diag[i] == 0.0:
                return None
            factor = below / diag[i]
            diag[i + 1] -= factor * upper[i]
            rhs[i + 1] -= factor * rhs[i]
        else:
            factor = diag[i] / below
            diag[i], kept = below, diag[i + 1]
            diag[i + 1] = upper[i] - factor * kept
            if i < n - 2:
                second[i] = upper[i + 1]
                upper[i + 1] = -factor * second[i]
            upper[i] = kept
            top = rhs[i].copy()
            rhs[i] = rhs[i + 1]
            rhs[i + 1] = top - factor * rhs[i + 1]
    largest = max(max(map(abs, diag)), max(map(abs, upper)), max(map(abs, second)))
    if min(map(abs, diag)) <= n * np.finfo(float).eps * largest:
        return None
    x = np.empty_like(rhs)
    x[-1] = rhs[-1] / diag[-1]
    if n > 1:
        x[-2] = (rhs[-2] - upper[-2] * x[-1]) / diag[-2]
    for i in range(n - 3, -1, -1):
        x[i] = (rhs[i] - upper[i] * x[i + 1] - second[i] * x[i + 2]) / diag[i]
    return x if np.isfinite(x).all() else None


def _solve_cyclic(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray | None:
    """Cyclic system ``A x = d`` as ``(T + u vᵀ) x = d`` with ``T`` tridiagonal (n >= 3).

    ``u = (γ, 0, …, 0, c_{n-1})``, ``v = (1, 0, …, 0, a_0 / γ)`` put the corners back,
    ``γ = -b_0`` keeps ``T`` as dominant as ``A``. Then ``x = y - z (v·y) / (1 + v·z)``
    with ``T y = d`` and ``T z = u``: one open solve with two right-hand sides (pivoting
    where ``T`` needs it). The corner term is ``c_{n-1} (a_0 / γ)``, never the product
    ``c_{n-1} a_0`` (which overflows or underflows where the entries are extreme).
    ``None`` where ``T`` is singular or ``x`` does not solve ``A x = d`` (``A`` singular).
    """
    n = b.shape[0]
    top, bottom = a[0], c[-1]  # row 0 reaches x_{n-1}; row n-1 reaches x_0
    gamma = -b[0] if b[0] != 0.0 else -1.0
    ratio = top / gamma
    t_b = b.copy()
    t_b[0] -= gamma
    t_b[-1] -= bottom * ratio
    t_a, t_c = a.copy(), c.copy()
    t_a[0] = t_c[-1] = 0.0
    u = np.zeros((n, 1))
    u[0], u[-1] = gamma, bottom
    both = _solve_open(t_a, t_b, t_c, np.hstack([d, u]))
    if both is None:
        return None
    y, z = both[:, :-1], both[:, -1:]
    v_y = y[0] + ratio * y[-1]
    v_z = z[0, 0] + ratio * z[-1, 0]
    x = y - z * (v_y / (1.0 + v_z))
    return x if _backward_stable(a, b, c, d, x, True) else None


@dataclass(frozen=True, eq=False)
class TridiagonalSystem:
    """The linear system of a cubic spline: ``A m = rhs`` with ``A`` tridiagonal.

    Row ``i`` reads ``lower[i] m_{i-1} + diagonal[i] m_i + upper[i] m_{i+1} = rhs[i]``;
    in an open system ``lower[0] = upper[-1] = 0``, in a cyclic one they are the corners
    (``m_{-1}`` is ``m_{n-1}`` and ``m_n`` is ``m_0``).

    Parameters
    ----------
    lower, diagonal, upper : numpy.ndarray, shape ``(n,)``
    rhs : numpy.ndarray, shape ``(n, d)``
        One right-hand side per coordinate.
    cyclic : bool
    unknowns : str
        What the solution's entries are.
    first_row, inner_rows, last_row : str
        Which condition each row states.

    Raises
    ------
    ValueError
        From :meth:`solve`, if the matrix is singular (or would need pivoting), and from
        :meth:`matrix` for ``n > 2000``. The fields themselves are not checked: a system
        comes from :meth:`CubicSpline.system`, whose arrays are read-only.

    Examples
    --------
    >>> import splinelab as sl
    >>> system = sl.CubicSpline([[0, 0], [1, 2], [3, 3]]).system()
    >>> system.first_row
    "natural end: c''(0) = 0"
    >>> system.solve().tolist()  # the tangents m_0, m_1, m_2
    [[0.75, 2.25], [1.5, 1.5], [2.25, 0.75]]
    """

    lower: np.ndarray
    diagonal: np.ndarray
    upper: np.ndarray
    rhs: np.ndarray
    cyclic: bool
    unknowns: str
    first_row: str
    inner_rows: str
    last_row: str

    @property
    def size(self) -> int:
        """The number of unknowns ``n``."""
        return self.diagonal.shape[0]

    def matrix(self) -> np.ndarray:
        """The matrix ``A`` written out, shape ``(n, n)`` (for showing, up to n = 2000)."""
        n = self.size
        if n > _DENSE_LIMIT:
            raise ValueError(
                f"matrix() writes out the system densely, for showing it, up to "
                f"n = {_DENSE_LIMIT}; this one has n = {n}: use lower, diagonal and upper"
            )
        matrix = np.diag(self.diagonal)
        if n > 1:
            matrix += np.diag(self.lower[1:], -1) + np.diag(self.upper[:-1], 1)
        if self.cyclic:
            matrix[0, n - 1] += self.lower[0]
            matrix[n - 1, 0] += self.upper[-1]
        return matrix

    def solve(self) -> np.ndarray:
        """The unknowns, shape ``(n, d)``, in ``O(n)`` (:func:`solve_tridiagonal`)."""
        return _solve(self.lower, self.diagonal, self.upper, self.rhs, self.cyclic)


_UNKNOWNS = "m_i, the tangent dc/du at P_i per unit of a segment's local parameter u"


def _spline_system(
    points: np.ndarray, ends: str, tangents: np.ndarray | None, closed: bool
) -> TridiagonalSystem:
    """The rows of the spline's system for ``points`` (already scaled near 1)."""
    n, dimension = points.shape
    lower, diagonal, upper = np.ones(n), np.full(n, 4.0), np.ones(n)
    rhs = np.empty((n, dimension))
    if closed:
        np.subtract(np.roll(points, -1, axis=0), np.roll(points, 1, axis=0), out=rhs)
        rhs *= 3.0
        join = "C² join at P_i (indices modulo n)"
        return _system(lower, diagonal, upper, rhs, True, join, join, join)
    np.subtract(points[2:], points[:-2], out=rhs[1:-1])
    rhs[1:-1] *= 3.0
    lower[0] = upper[-1] = 0.0
    first_chord, last_chord = points[1] - points[0], points[-1] - points[-2]
    if ends == "clamped":
        assert tangents is not None  # CubicSpline checks that clamped ends have them
        segments = n - 1
        diagonal[0] = diagonal[-1] = 1.0
        upper[0] = lower[-1] = 0.0
        rhs[0], rhs[-1] = tangents[0] / segments, tangents[1] / segments
        first, last = "clamped end: m_0 = T_0 / S", "clamped end: m_{n-1} = T_1 / S"
    elif ends == "natural" or n == 2:  # not-a-knot through two points is their line too
        diagonal[0] = diagonal[-1] = 2.0
        rhs[0], rhs[-1] = 3.0 * first_chord, 3.0 * last_chord
        first, last = "natural end: c''(0) = 0", "natural end: c''(1) = 0"
    elif n == 3:  # one cubic through three points: the parabola (third derivative zero)
        diagonal[0] = diagonal[-1] = upper[0] = lower[-1] = 1.0
        rhs[0], rhs[-1] = 2.0 * first_chord, 2.0 * last_chord
        first = "not-a-knot through 3 points: the parabola, c'''= 0 in segment 0"
        last = "not-a-knot through 3 points: the parabola, c'''= 0 in segment 1"
    else:
        diagonal[0] = diagonal[-1] = 1.0
        upper[0] = lower[-1] = 2.0
        rhs[0] = 0.5 * (-5.0 * points[0] + 4.0 * points[1] + points[2])
        rhs[-1] = 0.5 * (5.0 * points[-1] - 4.0 * points[-2] - points[-3])
        first = "not-a-knot: c''' continuous at P_1 (with the row of P_1)"
        last = "not-a-knot: c''' continuous at P_{n-2} (with the row of P_{n-2})"
    inner = "C² join at P_i: m_{i-1} + 4 m_i + m_{i+1} = 3 (P_{i+1} - P_{i-1})"
    return _system(lower, diagonal, upper, rhs, False, first, inner, last)


def _system(
    lower: np.ndarray,
    diagonal: np.ndarray,
    upper: np.ndarray,
    rhs: np.ndarray,
    cyclic: bool,
    first: str,
    inner: str,
    last: str,
) -> TridiagonalSystem:
    return TridiagonalSystem(
        lower=read_only(lower),
        diagonal=read_only(diagonal),
        upper=read_only(upper),
        rhs=read_only(rhs),
        cyclic=cyclic,
        unknowns=_UNKNOWNS,
        first_row=first,
        inner_rows=inner,
        last_row=last,
    )


class CubicSpline(CubicHermiteSpline):
    """The C² interpolating cubic spline through ``points``: a :class:`CubicHermiteSpline`
    whose tangents solve one tridiagonal system.

    Cubic Hermite segments from ``P_i`` to ``P_{i+1}``, sharing ``t ∈ [0, 1]`` uniformly
    (segment ``i`` covers ``[i/S, (i+1)/S]``), whose tangents solve the tridiagonal
    system of the module's docstring: position, velocity and acceleration are continuous
    at every point. Unlike the cardinal spline it is global: moving one point moves the
    whole curve (by amounts that decay by about ``2 - √3 ≈ 0.27`` per segment).

    Parameters
    ----------
    points : array-like, shape ``(n, d)``
        ``n >= 2`` points (``n >= 3`` for a closed curve).
    ends : {"natural", "clamped", "not-a-knot"}
        The end conditions of an open spline (see the module docstring).
    tangents : array-like, shape ``(2, d)``, optional
        For ``ends="clamped"`` only: the derivatives ``dc/dt`` at ``t = 0`` and ``t = 1``.
    closed : bool
        A closed curve: ``n`` segments, back to ``P_0``, C² everywhere; ``ends`` does not
        apply.
    extrapolate : bool
        Continue the first and last segments past ``t = 0`` and ``t = 1``.

    Attributes
    ----------
    points : the points given (a read-only copy), shape ``(n, d)``
    knots : the points the curve passes through (``P_0`` again at the end of a closed
        curve), shape ``(segments + 1, d)``
    tangents : the tangent ``m_i`` at each knot, per unit of local parameter (the
        solution of :meth:`system`), same shape
    end_tangents : the clamped tangents as given, or ``None``

    Raises
    ------
    ValueError
        For too few points, an unknown ``ends``, or ``tangents`` missing for
        ``"clamped"``, given for another end condition or a closed curve, or not of shape
        ``(2, d)``.
    TypeError
        For a ``closed`` or ``extrapolate`` that is not a bool.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> spline = sl.CubicSpline([[0, 0], [1, 2], [3, 3], [4, 0]])
    >>> spline(0.0).tolist(), spline.n_segments
    ([0.0, 0.0], 3)
    >>> np.round(spline.derivative([0.0, 1.0], order=2), 12).tolist()  # natural ends
    [[0.0, 0.0], [0.0, 0.0]]
    >>> spline.system().matrix()
    array([[2., 1., 0., 0.],
           [1., 4., 1., 0.],
           [0., 1., 4., 1.],
           [0., 0., 1., 2.]])
    >>> spline.to_bezier().shape
    (3, 4, 2)
    """

    def __init__(
        self,
        points: npt.ArrayLike,
        ends: str = "natural",
        tangents: npt.ArrayLike | None = None,
        closed: bool = False,
        *,
        extrapolate: bool = False,
    ):
        self._ends = as_choice(ends, "ends", CUBIC_ENDS)
        self._closed = as_flag(closed, "closed")
        extrapolate = as_flag(extrapolate, "extrapolate")
        if self._closed:
            given = as_points(points, minimum=3, needs="a closed CubicSpline")
        else:
            given = as_points(points, minimum=2, needs="CubicSpline")
        self._points = owned(given)
        self._end_tangents = self._check_end_tangents(tangents, given.shape[1])
        # The maths runs on points scaled by a power of two near 1 (exact), so that the
        # right-hand sides neither overflow nor underflow at any scale a float can hold.
        scale = scale_if_extreme(given)
        clamped = self._end_tangents
        if clamped is not None:
            scale = min(scale, scale_if_extreme(clamped))
        if scale != 1.0:
            given = given * scale
            clamped = None if clamped is None else clamped * scale
        self._system = _spline_system(given, self._ends, clamped, self._closed)
        self._scale = scale
        m = self._system.solve()
        if scale != 1.0:
            m /= scale
        knots = self._points
        if self._closed:
            knots, m = np.vstack([knots, knots[:1]]), np.vstack([m, m[:1]])
        self._set_hermite(knots, m, m[:-1], m[1:], extrapolate=extrapolate)

    def _check_end_tangents(
        self, tangents: npt.ArrayLike | None, dimension: int
    ) -> np.ndarray | None:
        """The clamped end tangents as a read-only ``(2, d)`` copy, or ``None``."""
        if tangents is None:
            if self._ends == "clamped" and not self._closed:
                raise ValueError(
                    "ends='clamped' needs tangents=[T_0, T_1], the derivatives dc/dt at both ends"
                )
            return None
        if self._closed or self._ends != "clamped":
            where = "a closed curve" if self._closed else f"ends={self._ends!r}"
            raise ValueError(
                f"tangents apply to ends='clamped' only, not to {where}; leave them out"
            )
        end_tangents = as_points(tangents, "tangents")
        if end_tangents.shape != (2, dimension):
            raise ValueError(
                f"tangents must have shape (2, {dimension}): dc/dt at t = 0 and at t = 1, "
                f"got shape {end_tangents.shape}"
            )
        return owned(end_tangents)

    @property
    def ends(self) -> str:
        """The end conditions of an open spline (one of ``CUBIC_ENDS``)."""
        return self._ends

    @property
    def end_tangents(self) -> np.ndarray | None:
        """The clamped end tangents ``dc/dt`` at ``t = 0`` and ``t = 1`` as given, or ``None``."""
        return self._end_tangents

    def system(self) -> TridiagonalSystem:
        """The tridiagonal system whose solution is :attr:`tangents`.

        Its right-hand sides are in the units of :attr:`points` (``system().solve()``
        equals ``tangents`` at the points, ``tangents[:-1]`` for a closed curve).
        """
        s = self._system
        if self._scale == 1.0:
            return s
        return dataclasses.replace(s, rhs=read_only(s.rhs / self._scale))

    def __repr__(self) -> str:
        shape = "closed" if self._closed else f"ends={self._ends!r}"
        return (
            f"CubicSpline({shape}, points={self._points.shape[0]}, "
            f"segments={self.n_segments}, dimension={self._dimension})"
        )
