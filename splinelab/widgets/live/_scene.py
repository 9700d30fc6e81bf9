"""The scene of a live figure: curves as linear maps of the points, layers as expressions.

A live figure draws in the page, so the page must compute what it draws; the maths stays
in the core because what the page gets is what the core computed, in the lecture's form
``c(t) = T · M · G``: every family here is linear in its control points, so the core's
curve, built once on the identity (each point a unit vector), *is* the matrix that maps
the points to the coefficients. The page multiplies (``scene.js``); this module builds
the scene and interprets it the same way in the kernel, for the static image, for the
readouts a test asks for, and as the reference the page's numbers are held to.

Expressions (JSON objects with an ``op``):

``points``
    the draggable points, ``(n, 2)``;
``lin``
    ``Σ_j w_j M_j · P`` with ``w_j`` a product of powers of page parameters;
``sample``, ``at``, ``each``, ``pieces``, ``bezier``, ``comb``, ``changed``
    a curve of the scene sampled on every segment, at the parameter ``t``, at each
    segment's start or end, as separate pieces, as Bézier control points, its
    curvature comb, the segments that changed;
``rows``, ``cat``, ``add``, ``interleave``, ``small``
    slices, joins and sums of other expressions.
"""

from __future__ import annotations

import base64
import math
from collections.abc import Callable
from typing import Any

import numpy as np

__all__ = [
    "line",
    "markers",
    "arrows",
    "labels",
    "encode",
    "decode",
    "curve_map",
    "linear_map",
    "evaluate_scene",
    "coefficients",
]


def encode(array) -> dict:
    """A float array as JSON: base64 of its float64 little-endian bytes, and its shape."""
    array = np.ascontiguousarray(array, dtype="<f8")
    return {"b64": base64.b64encode(array.tobytes()).decode("ascii"), "shape": list(array.shape)}


def decode(spec: dict) -> np.ndarray:
    """The array :func:`encode` wrote."""
    data = np.frombuffer(base64.b64decode(spec["b64"]), dtype="<f8")
    return data.reshape(spec["shape"]).copy()


def _terms(make: Callable[..., np.ndarray], linear: dict[str, float]) -> list:
    """``make(**values)`` as ``A_0 + Σ_p value_p A_p``, checked linear in each parameter."""
    zero = {name: 0.0 for name in linear}
    base = np.asarray(make(**zero), dtype=float)
    terms = [(base, {})]
    for name, probe in linear.items():
        one = np.asarray(make(**{**zero, name: 1.0}), dtype=float) - base
        check = np.asarray(make(**{**zero, name: probe}), dtype=float)
        scale = max(1.0, float(np.abs(base).max(initial=0.0)), float(np.abs(one).max(initial=0.0)))
        if not np.allclose(check, base + probe * one, rtol=0.0, atol=1e-12 * scale):
            raise ValueError(f"the figure's matrices are not linear in {name}")
        terms.append((one, {name: 1}))
    return terms


def curve_map(
    make: Callable[..., Any], n: int, linear: dict[str, float] | None = None, **extra
) -> dict:
    """A curve of the scene: the linear map from ``n`` points to its coefficients.

    ``make(points, **values)`` builds the core's curve (a piecewise polynomial with
    ``coefficients`` of shape ``(degree + 1, S, d)`` and uniform segments in ``t``, or one
    polynomial with ``coefficients`` of shape ``(degree + 1, d)``); it is
    called on the identity, so the curve's coefficients are the map's columns. Page
    parameters in ``linear`` (name → a value to check linearity at) become one term each.
    Each segment keeps only the points it depends on (local support).
    """
    linear = linear or {}
    eye = np.eye(n)

    def coefficient_map(**values):
        coefficients = np.asarray(make(eye, **values).coefficients, dtype=float)
        # (deg+1, S, n); one polynomial, (deg+1, n), is a curve of one segment
        return coefficients[:, None, :] if coefficients.ndim == 2 else coefficients

    terms = _terms(coefficient_map, linear)
    degree = terms[0][0].shape[0] - 1
    segments = terms[0][0].shape[1]
    used = np.zeros((segments, n), dtype=bool)
    for matrix, _ in terms:
        used |= np.abs(matrix).max(axis=0) > 0.0
    width = max(1, int(used.sum(axis=1).max()))
    idx = np.zeros((segments, width), dtype=int)
    blocks = [np.zeros((segments, degree + 1, width)) for _ in terms]
    for s in range(segments):
        columns = np.flatnonzero(used[s])
        idx[s, : columns.size] = columns
        for block, (matrix, _) in zip(blocks, terms, strict=True):
            block[s, :, : columns.size] = matrix[:, s, columns]
    return {
        "S": int(segments),
        "deg": int(degree),
        "w": width,
        "idx": idx.ravel().tolist(),
        "terms": [
            {"m": encode(block.reshape(segments * (degree + 1), width)), "p": powers}
            for block, (_, powers) in zip(blocks, terms, strict=True)
        ],
        **extra,
    }


def linear_map(make: Callable[..., Any], n: int, linear: dict[str, float] | None = None) -> dict:
    """A ``lin`` expression: ``make(points, **values)`` (an ``(m, 2)`` array linear in the
    points, e.g. phantom points or tangents) as matrices applied to the points."""
    eye = np.eye(n)
    terms = _terms(lambda **values: np.asarray(make(eye, **values), dtype=float), linear or {})
    return {"op": "lin", "terms": [{"m": encode(m), "p": p} for m, p in terms]}


# --------------------------------------------------------------------------- layers
def line(name: str, at: dict, **style) -> dict:
    """A layer of polylines through the rows of ``at`` (``group=g``: one every g rows).

    Style keys: ``color``, ``width`` (px), ``dash`` (px list), ``alpha``, ``closed``, ``z``
    (drawing order), ``panel``, ``when`` (a toggle parameter that shows it), ``extent``
    (False: the view need not hold it).
    """
    return {"name": name, "kind": "line", "at": at, **style}


def markers(name: str, at: dict, **style) -> dict:
    """A layer of markers at the rows of ``at`` (``marker``: "o", "s", "D"; ``size``,
    ``hollow``, ``edge``, and the keys of :func:`line`)."""
    return {"name": name, "kind": "markers", "at": at, **style}


def arrows(name: str, base: dict, vectors: dict, scale: float = 1.0, **style) -> dict:
    """A layer of arrows from the rows of ``base`` to ``base + scale * vectors``."""
    return {"name": name, "kind": "arrows", "from": base, "at": vectors, "scale": scale, **style}


def labels(name: str, at: dict, text, **style) -> dict:
    """Labels ``text`` beside the rows of ``at``, placed where they overlap least."""
    return {"name": name, "kind": "labels", "at": at, "text": list(text), **style}


# --------------------------------------------------------------------------- the interpreter
def _weight(powers: dict, params: dict) -> float:
    w = 1.0
    for name, power in powers.items():
        w *= float(params[name]) ** power
    return w


def _param(spec, params: dict) -> float:
    if isinstance(spec, int | float):
        return float(spec)
    value = float(params[spec["param"]])  # clamped, then scaled, then shifted
    if "max" in spec:
        value = min(value, spec["max"])
    if "min" in spec:
        value = max(value, spec["min"])
    if "times" in spec:
        value *= spec["times"]
    if "plus" in spec:
        value += spec["plus"]
    return value


def coefficients(curve: dict, points: np.ndarray, params: dict) -> np.ndarray:
    """The monomial coefficients ``(S, degree + 1, 2)`` of a scene curve at ``points``."""
    S, d1, w = curve["S"], curve["deg"] + 1, curve["w"]
    idx = np.asarray(curve["idx"], dtype=int).reshape(S, w)
    gathered = points[idx]  # (S, w, 2)
    out = np.zeros((S, d1, 2))
    for term in curve["terms"]:
        weight = _weight(term["p"], params)
        if weight:
            block = decode(term["m"]).reshape(S, d1, w)
            out += weight * np.einsum("sjw,swd->sjd", block, gathered)
    return out


def _segment_value(coef: np.ndarray, s, u, order: int) -> np.ndarray:
    """``c^(order)(u)`` of segments ``s`` in their own parameter (Horner's rule)."""
    s = np.atleast_1d(s)
    u = np.atleast_1d(np.asarray(u, dtype=float))
    d1 = coef.shape[1]
    value = np.zeros((s.size, 2))
    for j in range(d1 - 1, order - 1, -1):
        factor = math.prod(range(j - order + 1, j + 1))
        value = value * u[:, None] + factor * coef[s, j]
    return value


def segment_at(S: int, t: float) -> tuple[int, float]:
    """The segment that holds ``t`` and its local parameter (as the page finds them)."""
    s = min(max(math.floor(t * S), 0), S - 1)
    return s, t * S - s


def _comb(coef: np.ndarray, S: int, count: int, part: str) -> np.ndarray:
    t = np.arange(count) / (count - 1)
    s = np.minimum(np.maximum(np.floor(t * S), 0), S - 1).astype(int)
    u = t * S - s
    base = _segment_value(coef, s, u, 0)
    v = _segment_value(coef, s, u, 1) * S
    a = _segment_value(coef, s, u, 2) * S**2
    stop = 1e-12 * max(1.0, float(np.abs(base).max()))
    speed = np.hypot(v[:, 0], v[:, 1])
    moving = speed > stop
    safe = np.where(moving, speed, 1.0)
    kappa = np.where(moving, (v[:, 0] * a[:, 1] - v[:, 1] * a[:, 0]) / safe / safe / safe, 0.0)
    normal = np.where(moving[:, None], np.column_stack([-v[:, 1], v[:, 0]]) / safe[:, None], 0.0)
    largest = float(np.abs(kappa).max())
    diagonal = float(np.hypot(*np.ptp(base, axis=0)))
    scale = 0.2 * diagonal / largest if largest > 0 and math.isfinite(largest) else 0.0
    tips = base - scale * kappa[:, None] * normal
    if part == "tips":
        return tips
    return np.stack([base, tips], axis=1).reshape(-1, 2)


def _bezier(coef: np.ndarray) -> np.ndarray:
    _S, d1, _ = coef.shape
    n = d1 - 1
    convert = np.array(
        [
            [math.comb(i, j) / math.comb(n, j) if j <= i else 0.0 for j in range(d1)]
            for i in range(d1)
        ]
    )
    return np.einsum("ij,sjd->sid", convert, coef).reshape(-1, 2)


def drawing_scale(*arrays) -> float:
    """The largest magnitude among the arrays (1 if all are 0)."""
    largest = max(float(np.abs(a).max(initial=0.0)) for a in arrays)
    return largest if largest > 0.0 else 1.0


def changed_segments(baseline, coef: np.ndarray, rtol: float) -> list[int]:
    """The segments of ``coef`` that differ from ``baseline`` (by shape if counts differ)."""
    if baseline is None:
        return []
    tol = rtol * drawing_scale(baseline, coef)
    if baseline.shape == coef.shape:
        return [int(s) for s in np.flatnonzero(np.abs(coef - baseline).max(axis=(1, 2)) > tol)]
    same = (np.abs(coef[:, None] - baseline[None, :]) <= tol).all(axis=(2, 3))
    return [int(s) for s in np.flatnonzero(~same.any(axis=1))]


class _Context:
    def __init__(self, scene: dict, points: np.ndarray, params: dict, memory: dict | None):
        self.scene, self.points, self.params, self.memory = scene, points, params, memory
        self.coef: dict[str, np.ndarray] = {}
        self.changed: dict[str, list[int]] = {}

    def curve(self, name: str) -> tuple[dict, np.ndarray]:
        if name not in self.coef:
            self.coef[name] = coefficients(self.scene["curves"][name], self.points, self.params)
        return self.scene["curves"][name], self.coef[name]


def _evaluate(expr: dict, ctx: _Context) -> np.ndarray:
    op = expr["op"]
    P, params = ctx.points, ctx.params
    if op == "points":
        return P
    if op == "const":
        return decode(expr["m"])
    if op == "lin":
        out = None
        for term in expr["terms"]:
            value = _weight(term.get("p", {}), params) * (decode(term["m"]) @ P)
            out = value if out is None else out + value
        return out
    if op in ("sample", "at", "each", "pieces", "bezier", "comb", "changed", "segment_of"):
        curve, coef = ctx.curve(expr["curve"])
        S = curve["S"]
        order = expr.get("order", 0)
        if op == "sample":
            per = expr["per"]
            s = np.repeat(np.arange(S), per)
            u = np.tile(np.arange(per) / per, S)
            inner = _segment_value(coef, s, u, order)
            end = _segment_value(coef, S - 1, 1.0, order)
            return np.vstack([inner, end]) * S**order
        if op == "at":
            s, u = segment_at(S, _param(expr["t"], params))
            return _segment_value(coef, s, u, order) * S**order
        if op == "segment_of":
            return np.array([[segment_at(S, _param(expr["t"], params))[0]]], dtype=float)
        if op == "each":
            chain = 1 if expr.get("local") else S**order
            return _segment_value(coef, np.arange(S), np.full(S, expr["u"]), order) * chain
        if op == "pieces":
            per = expr["per"]
            s = np.repeat(np.arange(S), per + 1)
            u = np.tile(np.arange(per + 1) / per, S)
            return _segment_value(coef, s, u, 0)
        if op == "bezier":
            return _bezier(coef)
        if op == "comb":
            return _comb(coef, S, expr["count"], expr.get("part", "teeth"))
        # changed
        baseline = None if ctx.memory is None else ctx.memory.get(expr["curve"])
        changed = changed_segments(baseline, coef, expr["rtol"])
        ctx.changed[expr["curve"]] = changed
        per = expr["per"]
        if not changed:
            return np.zeros((0, 2))
        s = np.repeat(changed, per + 1)
        u = np.tile(np.arange(per + 1) / per, len(changed))
        return _segment_value(coef, s, u, 0)
    if op == "rows":
        a = _evaluate(expr["of"], ctx)
        if "start_of" in expr:
            start = _evaluate(expr["start_of"], ctx)[0, 0] * expr.get("times", 1)
        else:
            start = _param(expr["start"], params)
        start = min(max(round(start), 0), a.shape[0])
        count = a.shape[0] if "count" not in expr else expr["count"]
        return a[start : start + count]
    if op == "cat":
        return np.vstack([_evaluate(e, ctx) for e in expr["of"]])
    if op == "add":
        parts = [_evaluate(e, ctx) for e in expr["of"]]
        scales = expr.get("scale", [1.0] * len(parts))
        return sum(_param(w, params) * p for w, p in zip(scales, parts, strict=True))
    if op == "interleave":
        a, b = (_evaluate(e, ctx) for e in expr["of"])
        return np.stack([a, b], axis=1).reshape(-1, 2)
    if op == "small":
        values, at = _evaluate(expr["values"], ctx), _evaluate(expr["at"], ctx)
        scale = drawing_scale(*(_evaluate(e, ctx) for e in expr["scale_of"]))
        keep = np.abs(values).max(axis=1) <= expr["tol"] * scale
        return at[keep]
    raise ValueError(f"unknown scene operation {op!r}")


def evaluate_scene(scene: dict, points, params: dict, memory: dict | None = None) -> dict:
    """Every layer's arrays for one state: ``{name: {"at": ..., "from": ...}}`` and the
    page readouts' values under ``"readouts"``, as the page computes them."""
    ctx = _Context(scene, np.asarray(points, dtype=float), params, memory)
    layers = {}
    for layer in scene["layers"]:
        layers[layer["name"]] = {
            key: _evaluate(layer[key], ctx) for key in ("at", "from") if key in layer
        }
    readouts: dict[str, Any] = {}
    for r in scene.get("readouts", ()):
        if "value" in r:
            readouts[r["name"]] = _evaluate(r["value"], ctx)
        elif "changed_of" in r:
            segments = [s + r.get("plus", 0) for s in ctx.changed.get(r["changed_of"], [])]
            readouts[r["name"]] = len(segments) if r.get("as") == "count" else segments
    return {"layers": layers, "readouts": readouts}
