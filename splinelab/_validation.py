"""Input checks shared by every curve family.

Every public function validates its arguments here, so that bad input fails early with a
message that names the argument, says what was expected and shows what was given, instead
of a numpy error from deep inside or a silent NaN.
"""

from __future__ import annotations

import numbers
import operator

import numpy as np

__all__ = [
    "as_points",
    "as_vector",
    "as_parameter",
    "as_nodes",
    "as_real",
    "as_int",
    "as_choice",
]


_minimum, _maximum = np.minimum.reduce, np.maximum.reduce


def _describe(value) -> str:
    """A short description of ``value`` for an error message."""
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape} and dtype {value.dtype}"
    text = repr(value)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"{type(value).__name__} {text}"


def _as_float_array(value, name: str) -> np.ndarray:
    """Convert ``value`` to a float array, or raise a TypeError/ValueError naming ``name``."""
    if isinstance(value, np.ndarray) and value.dtype.kind in "fiu":
        return value.astype(float, copy=False)
    try:
        array = np.asarray(value)
    except (ValueError, TypeError) as exc:  # ragged nested sequences
        raise ValueError(
            f"{name} must be a rectangular array of numbers, got {_describe(value)} ({exc})"
        ) from None
    if array.dtype.kind == "b" or array.dtype.kind not in "fiu":
        if array.dtype.kind == "O":
            raise ValueError(
                f"{name} must be a rectangular array of numbers, got {_describe(value)}"
            )
        raise TypeError(f"{name} must contain real numbers, got {_describe(value)}")
    return array.astype(float, copy=False)


def _check_finite(array: np.ndarray, name: str) -> None:
    if not np.isfinite(array).all():
        bad = np.argwhere(~np.isfinite(array))[0]
        where = tuple(int(i) for i in bad) if array.ndim else ()
        raise ValueError(
            f"{name} must be finite, got {float(array[tuple(bad)])!r} at index {where}"
            if array.ndim
            else f"{name} must be finite, got {float(array)!r}"
        )


def as_points(points, name: str = "points", *, minimum: int = 1, needs: str = "") -> np.ndarray:
    """Return ``points`` as a finite float array of shape ``(n, d)`` with ``n >= minimum``.

    ``needs`` completes the sentence "... needs at least {minimum} points" so that the
    message says which family asked, e.g. ``"CardinalSpline with ends='control'"``.
    """
    array = _as_float_array(points, name)
    if array.ndim != 2 or array.shape[1] < 1:
        hint = ""
        if array.ndim == 1:
            hint = f"; for one coordinate pass a column, e.g. np.reshape({name}, (-1, 1))"
        raise ValueError(
            f"{name} must have shape (n, d): n points with d >= 1 coordinates each, "
            f"got shape {array.shape}{hint}"
        )
    _check_finite(array, name)
    if array.shape[0] < minimum:
        who = needs or "this curve"
        raise ValueError(
            f"{who} needs at least {minimum} point{'s' if minimum != 1 else ''} in {name}, "
            f"got {array.shape[0]}"
        )
    return array


def as_vector(value, name: str, dimension: int | None = None) -> np.ndarray:
    """Return ``value`` as a finite float vector of shape ``(d,)``; a scalar gives ``(1,)``."""
    array = _as_float_array(value, name)
    if array.ndim == 0:
        array = array.reshape(1)
    if array.ndim != 1:
        raise ValueError(f"{name} must be a point or vector of shape (d,), got shape {array.shape}")
    if dimension is not None and array.shape[0] != dimension:
        raise ValueError(
            f"{name} must have {dimension} coordinate{'s' if dimension != 1 else ''} "
            f"like the others, got {array.shape[0]}"
        )
    _check_finite(array, name)
    return array


def as_parameter(t, *, extrapolate: bool = False, name: str = "t") -> tuple[np.ndarray, bool]:
    """Return ``(t as a 1-D float array, whether t was a scalar)``.

    ``t`` must be finite and, unless ``extrapolate`` is true, lie in the domain ``[0, 1]``.
    """
    if type(t) is np.ndarray and t.dtype == np.float64 and t.ndim == 1:
        array, scalar = t, False  # the common case, kept cheap for slider callbacks
    elif isinstance(t, float | int) and not isinstance(t, bool):
        array = np.array([t], dtype=float)
        scalar = True
    else:
        array = _as_float_array(t, name)
        scalar = array.ndim == 0
        if array.ndim > 1:
            raise ValueError(
                f"{name} must be a number or a 1-D array of parameter values, "
                f"got shape {array.shape}"
            )
        array = array.reshape(-1)
    if extrapolate:
        if not np.isfinite(array).all():
            _check_finite(array, name)
    # min and max propagate NaN, which fails both comparisons and lands here too.
    elif array.size and not (_minimum(array) >= 0.0 and _maximum(array) <= 1.0):
        _check_finite(array, name)
        bad = array[(array < 0.0) | (array > 1.0)][0]
        raise ValueError(
            f"{name} must lie in the curve's domain [0, 1], got {float(bad)!r}; "
            "make the curve with extrapolate=True to continue it past its ends"
        )
    return array, scalar


def as_nodes(nodes, name: str = "nodes", *, count: int | None = None) -> np.ndarray:
    """Return distinct, finite parameter values in ``[0, 1]`` as a 1-D float array."""
    array = _as_float_array(nodes, name)
    if array.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array of parameter values, got shape {array.shape}")
    if count is not None and array.shape[0] != count:
        raise ValueError(
            f"{name} must hold one parameter value per point: expected {count}, "
            f"got {array.shape[0]}"
        )
    _check_finite(array, name)
    if array.size and (array.min() < 0.0 or array.max() > 1.0):
        bad = array[(array < 0.0) | (array > 1.0)][0]
        raise ValueError(f"{name} must lie in the domain [0, 1], got {float(bad)!r}")
    order = np.argsort(array, kind="stable")
    same = np.flatnonzero(np.diff(array[order]) == 0.0)
    if same.size:
        i, j = sorted((int(order[same[0]]), int(order[same[0] + 1])))
        raise ValueError(
            f"{name} must be distinct, but {name}[{i}] and {name}[{j}] are both {float(array[i])!r}"
        )
    return array


def as_real(value, name: str) -> float:
    """Return ``value`` as a finite Python float."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "fiu":
            value = value.item()
        else:
            raise TypeError(f"{name} must be a real number, got {_describe(value)}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return value


def as_int(value, name: str, *, minimum: int | None = None) -> int:
    """Return ``value`` as a Python int, at least ``minimum``."""
    if isinstance(value, bool):
        raise TypeError(f"{name} must be an integer, got {_describe(value)}")
    try:
        result = operator.index(value)
    except TypeError:
        raise TypeError(f"{name} must be an integer, got {_describe(value)}") from None
    if minimum is not None and result < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {result}")
    return result


def as_choice(value, name: str, choices) -> str:
    """Return ``value`` if it is one of ``choices``."""
    if value not in choices:
        options = ", ".join(repr(c) for c in choices)
        raise ValueError(f"{name} must be one of {options}; got {value!r}")
    return value
