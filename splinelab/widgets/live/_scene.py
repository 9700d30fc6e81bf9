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
    slices, joins and sums of other expressions;
``casteljau``
    the lerp cascade of every ``group`` rows of another expression, at the parameter
    ``t`` (``part="levels"``: every level, stacked) or at ``samples`` equal steps of
    ``t`` in ``[0, 1]`` (``part="point"``: the last level only); its weights are convex,
    so a Bézier curve of any degree is drawn as accurately as the core evaluates it;
``data``, ``repeat``, ``outer``, ``transpose``, ``perspective``
    an array the scene keeps once (``scene["data"][key]``, for a table several layers
    use), rows repeated, a shape scaled by one column of weights
    (``(i, k) ↦ of_k · by_{i,col}``), a 2 × 2 block transposed, points at (angle,
    distance) from a camera as it sees them (:func:`perspective`);
``affine``
    ``x ↦ A x + b`` on every row of another expression (``A``, ``b`` numbers the kernel
    computed);
``apply``
    a constant matrix times another expression (a selection of rows, a fixed subdivision);
``hull``, ``crossings``
    the convex hull of the rows of another expression, and where a polyline crosses the
    line through two rows of another: as :func:`splinelab.geometry.convex_hull` and
    :func:`splinelab.geometry.line_crossings` compute them (the page's copies are held to
    them).
``where``, ``columns``, ``norm``
    rows shown while a parameter is in a range, one column of each of two expressions
    side by side (a graph against ``t``), the length of every row;
``nearest``, ``longest``, ``self_crossings``, ``moved``
    the nearest points on a polyline, the longest of pairs, where a polyline crosses
    itself, how a curve moved since the drag began (sample by sample);
``heading``, ``curvature``
    the direction of rows in degrees (unwrapped), the signed curvature from c′ and c″;
``horner``
    a polynomial from monomial coefficients the kernel computed (``coef``, rows ``a_0 …
    a_N``) at the values of another expression (``t``, its first column), by Horner's
    rule in the core's order (:func:`splinelab.curve.horner`, which the page repeats bit
    for bit), each value clipped to ``[-clip, clip]`` where ``clip`` is given
    (:func:`horner_values`);
``linspace``
    ``count`` equal steps from ``start`` to ``stop`` as one column, as
    :func:`numpy.linspace` computes them (bit for bit; ``count`` may be a parameter);
``arc_length``
    a curve's length ``L``, the parameter where the length from ``t = 0`` reaches a
    fraction of ``L``, or the point there (constant speed), on the intervals of the
    core's :class:`~splinelab.geometry.ArcLengthTable` (:func:`arc_length_op`).

A curve of the scene is a linear map of the points (:func:`curve_map`), coefficients the
kernel computed (:func:`fixed_curve`) or the Catmull-Rom spline at a knot spacing ``α``
that may be a page parameter (:func:`catmull_rom_curve`: knots from point distances,
not linear in the points).
"""

from __future__ import annotations

import base64
import math
from collections.abc import Callable
from typing import Any

import numpy as np

from ...curve import NODE_SLACK, horner

__all__ = [
    "line",
    "markers",
    "arrows",
    "labels",
    "encode",
    "decode",
    "curve_map",
    "linear_map",
    "const",
    "fixed_curve",
    "multilinear_curve_map",
    "multilinear_map",
    "evaluate_scene",
    "perspective",
    "coefficients",
    "horner_values",
    "evaluate_expression",
    "catmull_rom_curve",
    "arc_length_op",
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
    return _segment_map(_terms(_coefficient_map(make, n), linear or {}), n, extra)


def _coefficient_map(make: Callable[..., Any], n: int) -> Callable[..., np.ndarray]:
    """``values ↦`` the coefficients of ``make``'s curve on the identity: ``(deg+1, S, n)``
    (one polynomial, ``(deg+1, n)``, is a curve of one segment)."""
    eye = np.eye(n)

    def coefficient_map(**values):
        coefficients = np.asarray(make(eye, **values).coefficients, dtype=float)
        return coefficients[:, None, :] if coefficients.ndim == 2 else coefficients

    return coefficient_map


def _segment_map(terms: list, n: int, extra: dict) -> dict:
    """A curve of the scene from its terms ``(matrix (deg+1, S, n), powers)``: each segment
    keeps only the points it depends on (local support)."""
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


def polynomial_matrix(terms: list) -> dict:
    """A ``lin`` expression ``Σ_k (Π_p value_p^power) M_k`` from ``(M_k, {param: power})``
    pairs (zero matrices left out): a matrix that page parameters change, such as a
    constraint the page applies as a slider moves (:meth:`LiveFigure.constraint`)."""
    kept = [(np.asarray(m, dtype=float), p) for m, p in terms]
    kept = [(m, p) for k, (m, p) in enumerate(kept) if k == 0 or np.abs(m).max(initial=0.0) > 0]
    return {"op": "lin", "terms": [{"m": encode(m), "p": dict(p)} for m, p in kept]}


def matrix_of(expr: dict, params: dict) -> np.ndarray:
    """The matrix of a ``lin`` expression at these parameter values."""
    return sum(_weight(t.get("p", {}), params) * decode(t["m"]) for t in expr["terms"])


def fixed_curve(coefficients) -> dict:
    """A curve of the scene that the kernel computed, independent of the points: the
    coefficients ``(degree + 1, S, 2)`` of a piecewise polynomial with ``S`` uniform
    segments in ``t`` (the core's layout), evaluated, sampled and differentiated in the
    page like a curve of the points."""
    coefficients = np.asarray(coefficients, dtype=float)
    if coefficients.ndim != 3 or coefficients.shape[2] != 2:
        raise ValueError(
            f"coefficients must have shape (degree + 1, S, 2), got {coefficients.shape}"
        )
    degree, S = coefficients.shape[0] - 1, coefficients.shape[1]
    return {"S": int(S), "deg": int(degree), "coef": encode(coefficients.transpose(1, 0, 2))}


def catmull_rom_curve(n: int, alpha, *, ends: str = "control", closed: bool = False) -> dict:
    """A curve of the scene the page computes from the points: the core's
    :class:`~splinelab.cardinal.CatmullRomSpline` through ``n`` points at the knot spacing
    ``alpha`` (a number, or ``{"param": name}``: a page parameter), with ``ends`` or
    ``closed`` as there.

    Its knots come from the distances of the points (``|P_{i+1} - P_i|^alpha``), so it is
    no linear map of them: the page computes Barry and Goldman's tangents itself
    (``scene.js``: ``catmullRomCoefficients``, held to the core), the kernel asks the
    core (:func:`coefficients`). Points the core refuses (consecutive ones that coincide
    for ``alpha > 0``) are refused in the page with the core's message.
    """
    from ...cardinal import catmull_rom

    segments = catmull_rom(np.eye(n), ends=ends, closed=closed).n_segments  # checks n, ends
    spec = {"alpha": alpha, "ends": ends, "closed": bool(closed)}
    return {"S": int(segments), "deg": 3, "catmull_rom": spec}


def _catmull_rom_coefficients(curve: dict, points: np.ndarray, params: dict) -> np.ndarray:
    """The coefficients ``(S, 4, 2)`` of a :func:`catmull_rom_curve` at ``points``: the core's."""
    from ...cardinal import catmull_rom

    spec = curve["catmull_rom"]
    alpha = _param(spec["alpha"], params)
    spline = catmull_rom(points, alpha=alpha, ends=spec["ends"], closed=spec["closed"])
    return np.asarray(spline.coefficients, dtype=float).transpose(1, 0, 2)


def arc_length_op(curve: str, table, part: str = "length", fraction=None) -> dict:
    """An ``arc_length`` expression: the length ``L`` of the scene's curve ``curve``
    (``part="length"``, 1 × 1), the parameter ``t`` where the length from ``t = 0``
    reaches ``fraction · L`` (``"parameter"``, 1 × 1) or the point ``c(t)`` there
    (``"point"``, 1 × 2): a cart at constant speed.

    ``table`` is the core's :class:`~splinelab.geometry.ArcLengthTable` of the curve at
    the scene's points: the page integrates ``|c'|`` with its Gauss–Legendre rule on its
    intervals and inverts by Newton's method with bisection, as the table does
    (``scene.js``: ``arcLength``); the kernel asks the core. Its intervals are kept in
    ``scene["data"]["arc edges"]`` (one copy for every layer that uses them), so the
    scene must have them there: ``{"arc edges": encode(table.edges)}``.
    """
    if part not in ("length", "parameter", "point"):
        raise ValueError(f"part must be 'length', 'parameter' or 'point', got {part!r}")
    nodes, weights = table.quadrature
    expr = {
        "op": "arc_length", "curve": curve, "part": part,
        "edges": {"op": "data", "key": "arc edges"},
        "rule": [nodes.tolist(), weights.tolist()],
    }  # fmt: skip
    if part != "length":
        expr["fraction"] = fraction
    return expr


def _arc_length(expr: dict, ctx: _Context) -> np.ndarray:
    """The ``arc_length`` op, from the core's :class:`~splinelab.geometry.ArcLengthTable`."""
    from ...curve import PiecewisePolynomial
    from ...geometry import ArcLengthTable

    spec, coef = ctx.curve(expr["curve"])
    table = ArcLengthTable(PiecewisePolynomial(coef.transpose(1, 0, 2)))
    if expr["part"] == "length":
        return np.array([[table.length]])
    fraction = min(max(_param(expr["fraction"], ctx.params), 0.0), 1.0)
    t = float(table.parameter(fraction * table.length))
    if expr["part"] == "parameter":
        return np.array([[t]])
    s, u = segment_at(spec["S"], t)
    return _segment_value(coef, s, u, 0)


def const(array) -> dict:
    """A ``const`` expression: an array the kernel computed (redrawn when it sends a new
    scene), for what is not linear in the points."""
    array = np.asarray(array, dtype=float)
    return {"op": "const", "m": encode(array.reshape(-1, array.shape[-1]) if array.ndim else array)}


def _multilinear_terms(make: Callable[..., np.ndarray], names) -> list:
    """``make(**values)`` as ``Σ_S (Π_{p ∈ S} value_p) A_S`` over the subsets ``S`` of
    ``names`` (a map linear in each parameter, with products, e.g. Kochanek–Bartels'
    ``(1 − T)(1 + C)(1 + B)``), checked at a probe."""
    import itertools

    names = tuple(names)
    subsets = [s for size in range(len(names) + 1) for s in itertools.combinations(names, size)]
    corner = {
        s: np.asarray(make(**{name: float(name in s) for name in names}), dtype=float)
        for s in subsets
    }
    terms = []
    for s in subsets:
        m = sum(
            (-1) ** (len(s) - size) * corner[r]
            for size in range(len(s) + 1)
            for r in itertools.combinations(s, size)
        )
        if not s or np.abs(m).max(initial=0.0) > 0.0:
            terms.append((np.asarray(m, dtype=float), {name: 1 for name in s}))
    probe = {name: 0.3 + 0.17 * i for i, name in enumerate(names)}
    check = np.asarray(make(**probe), dtype=float)
    expected = sum(_weight(p, probe) * m for m, p in terms)
    scale = max(1.0, *(float(np.abs(m).max(initial=0.0)) for m, _ in terms))
    if not np.allclose(check, expected, rtol=0.0, atol=1e-12 * scale):
        raise ValueError(f"the figure's matrices are not multilinear in {', '.join(names)}")
    return terms


def multilinear_curve_map(make: Callable[..., Any], n: int, names, **extra) -> dict:
    """:func:`curve_map` for a curve linear in each page parameter of ``names``, with
    their products (one term per subset of ``names``)."""
    return _segment_map(_multilinear_terms(_coefficient_map(make, n), names), n, extra)


def multilinear_map(make: Callable[..., Any], n: int, names) -> dict:
    """:func:`linear_map` for an array linear in each parameter of ``names``, with their
    products (e.g. Kochanek–Bartels' tangents in T, C and B)."""
    eye = np.eye(n)
    terms = _multilinear_terms(lambda **values: np.asarray(make(eye, **values), dtype=float), names)
    return {"op": "lin", "terms": [{"m": encode(m), "p": p} for m, p in terms]}


# --------------------------------------------------------------------------- layers
def line(name: str, at: dict, **style) -> dict:
    """A layer of polylines through the rows of ``at`` (``group=g``: one every g rows).

    Style keys: ``color``, ``width`` (px), ``dash`` (px list), ``alpha``, ``closed``, ``z``
    (drawing order), ``panel``, ``when`` (a toggle parameter that shows it), ``extent``
    (False: the view need not hold it), ``kernel`` (True: arrays the kernel computed for
    the scene's state, faded in a page without a kernel once the points or a
    ``scene_parameter`` have left it; ``label`` names it there).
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
    """Labels ``text`` beside the rows of ``at``, placed where they overlap least
    (``values=expr``: the text is each row's first number, rounded as a person would)."""
    return {"name": name, "kind": "labels", "at": at, "text": list(text), **style}


def bars(name: str, at: dict, bar: float = 0.8, **style) -> dict:
    """Bars from 0 to the heights of ``at``'s rows ``(x, height)``, ``bar`` wide in x
    (data units; ``color``, ``alpha`` and the keys of :func:`line`)."""
    return {"name": name, "kind": "bars", "at": at, "bar": bar, **style}


def fill(name: str, at: dict, **style) -> dict:
    """Shaded regions: the rows of ``at`` as closed polygons (``group=g``: one every g
    rows; ``fill`` or ``color``, ``alpha``, and the keys of :func:`line`)."""
    return {"name": name, "kind": "fill", "at": at, **style}


# --------------------------------------------------------------------------- the interpreter
def _weight(powers: dict, params: dict) -> float:
    w = 1.0
    for name, power in powers.items():
        w *= float(params[name]) ** power
    return w


def rational_arc(expr: dict, params: dict) -> np.ndarray:
    """The ``rational_arc`` op: the rational quadratic on the unit circle's arc of
    ``theta`` (``P_0``, ``P_2`` at ``∓θ/2``, ``P_1`` where their tangents cross), weights
    ``(1, w, 1)`` with ``w`` by ``end``: ``"slider"`` (``10^log_weight``), ``"circle"``
    (``cos(θ/2)``), ``"0"`` or ``"∞"`` (the control polygon).

    ``part`` is ``"points"`` (the three control points), ``"curve"`` (``count`` samples
    at equal steps of ``t``; at ``w = ∞`` the polygon, ``count // 4`` steps a leg) or
    ``"shoulder"`` (``c(1/2)``).
    """
    half = _param(expr["theta"], params) / 2.0
    c, s = math.cos(half), math.sin(half)
    points = np.array([[c, -s], [1.0 / c, 0.0], [c, s]])
    end = expr["end"]
    if end == "circle":
        w = c
    elif end in ("0", "∞"):
        w = 0.0 if end == "0" else math.inf
    else:
        w = 10.0 ** _param(expr["log_weight"], params)
    part = expr["part"]
    if part == "points":
        return points
    if math.isinf(w):
        if part == "shoulder":
            return points[1:2].copy()
        u = np.linspace(0.0, 1.0, expr["count"] // 4 + 1)[:, None]
        return np.vstack([points[0] + u * (points[1] - points[0]),
                          points[1] + u[1:] * (points[2] - points[1])])  # fmt: skip
    t = np.array([0.5]) if part == "shoulder" else np.linspace(0.0, 1.0, expr["count"])
    b0, b1, b2 = (1.0 - t) ** 2, 2.0 * w * t * (1.0 - t), t**2
    return (b0[:, None] * points[0] + b1[:, None] * points[1] + b2[:, None] * points[2]) / (
        b0 + b1 + b2
    )[:, None]


def affine_matrix(angle: float, scale_x: float, scale_y: float, shear: float) -> np.ndarray:
    """``A = R(angle) · [[1, shear], [0, 1]] · diag(scale_x, scale_y)``, the angle in
    degrees: the linear part of a scene's ``affine`` map (``scene.js``: ``affineMatrix``)."""
    a = math.radians(angle)
    c, s = math.cos(a), math.sin(a)
    return np.array(
        [[c * scale_x, (c * shear - s) * scale_y], [s * scale_x, (s * shear + c) * scale_y]]
    )


def perspective(angles_distances, half: float, away: float) -> np.ndarray:
    """What a camera with the view angle ``2 · half`` (radians) sees of points at the
    given angles from its view direction (> 0: to its left) and distances: each point's
    image position ``-tan(angle) / tan(half)`` (−1 left edge, 1 right edge) and its
    distance; a point outside the view is ``(0, away)`` (``scene.js``: ``perspective``)."""
    a = np.asarray(angles_distances, dtype=float).reshape(-1, 2)
    angle, distance = a[:, 0], a[:, 1]
    inside = np.abs(angle) <= half
    image = np.where(inside, -np.tan(np.where(inside, angle, 0.0)) / math.tan(half), 0.0)
    return np.column_stack([image, np.where(inside, distance, away)])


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
    S, d1 = curve["S"], curve["deg"] + 1
    if "coef" in curve:  # a curve the kernel computed (independent of the points)
        return decode(curve["coef"]).reshape(S, d1, 2)
    if "catmull_rom" in curve:  # knots from the points' distances (not linear in them)
        return _catmull_rom_coefficients(curve, points, params)
    w = curve["w"]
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
    """The segment that holds ``t`` and its local parameter (as the page finds them):
    ``t`` in ``[s/S, (s+1)/S)``, the last segment closed, and within rounding of a node
    ``t`` is at the node (``t = i/S`` as written starts segment ``i``), as
    :mod:`splinelab.curve` finds it."""
    s = min(max(math.floor(t * S + NODE_SLACK * S), 0), S - 1)
    return s, t * S - s


def segments_at(S: int, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`segment_at` of every ``t``."""
    s = np.minimum(np.maximum(np.floor(t * S + NODE_SLACK * S), 0), S - 1).astype(int)
    return s, t * S - s


def _comb(coef: np.ndarray, S: int, count: int, part: str) -> np.ndarray:
    t = np.arange(count) / (count - 1)
    s, u = segments_at(S, t)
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


def _cascade(rows: np.ndarray, t: float) -> list[np.ndarray]:
    """Every level of the lerp cascade of ``rows`` at ``t`` (the page's arithmetic)."""
    levels = [rows]
    while levels[-1].shape[0] > 1:
        a = levels[-1]
        levels.append((1.0 - t) * a[:-1] + t * a[1:])
    return levels


def _casteljau(expr: dict, a: np.ndarray, params: dict) -> np.ndarray:
    group = expr.get("group", a.shape[0])
    starts = range(0, a.shape[0] - group + 1, group) if group else ()
    out = []
    for start in starts:
        rows = a[start : start + group]
        if expr.get("part", "levels") == "levels":
            out.extend(_cascade(rows, _param(expr["t"], params)))
        elif "samples" in expr:
            count = expr["samples"]
            out.extend(_cascade(rows, j / (count - 1))[-1] for j in range(count))
        else:
            out.append(_cascade(rows, _param(expr["t"], params))[-1])
    return np.vstack(out) if out else np.zeros((0, 2))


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
            first, stop = expr.get("segments", (0, S))
            s = np.repeat(np.arange(first, stop), per)
            u = np.tile(np.arange(per) / per, stop - first)
            inner = _segment_value(coef, s, u, order)
            end = _segment_value(coef, stop - 1, 1.0, order)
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
    if op == "casteljau":
        return _casteljau(expr, _evaluate(expr["of"], ctx), params)
    if op == "affine":
        a = _evaluate(expr["of"], ctx)
        if "map" in expr:  # a rotation, shear and scale of parameters, and a shift
            spec = expr["map"]
            (a00, a01), (a10, a11) = affine_matrix(
                *(_param(spec[k], params) for k in ("angle", "scale_x", "scale_y", "shear"))
            )
            b0, b1 = _param(spec["tx"], params), _param(spec["ty"], params)
        else:
            (a00, a01), (a10, a11) = expr["A"]
            b0, b1 = expr.get("b", (0.0, 0.0))
        return np.column_stack(
            [a00 * a[:, 0] + a01 * a[:, 1] + b0, a10 * a[:, 0] + a11 * a[:, 1] + b1]
        )
    if op == "rational_arc":
        return rational_arc(expr, params)
    if op == "data":  # an array the scene keeps once however many layers use it
        return decode(ctx.scene["data"][expr["key"]])
    if op == "perspective":  # rows (angle, distance) as a camera of the view angle sees them
        return perspective(_evaluate(expr["of"], ctx), _param(expr["half"], params), expr["away"])
    if op == "transpose":  # a 2 x 2 block's rows as columns (a map's matrix from its images)
        return _evaluate(expr["of"], ctx).T.copy()
    if op == "repeat":  # each row "each" times over, or the rows "times" times over
        a = _evaluate(expr["of"], ctx)
        if "each" in expr:
            return np.repeat(a, expr["each"], axis=0)
        return np.tile(a, (expr["times"], 1))
    if op == "outer":  # row i * len(of) + k is of[k] * by[i, col]: a shape scaled by weights
        a, b = _evaluate(expr["of"], ctx), _evaluate(expr["by"], ctx)
        scale = b[:, expr.get("col", 0)]
        return (scale[:, None, None] * a[None, :, :]).reshape(-1, a.shape[1])
    if op == "apply":
        return decode(expr["m"]) @ _evaluate(expr["of"], ctx)
    if op == "hull":
        from ...geometry import convex_hull

        return convex_hull(_evaluate(expr["of"], ctx))
    if op == "crossings":
        from ...geometry import line_crossings

        polyline, line = _evaluate(expr["of"], ctx), _evaluate(expr["line"], ctx)
        return line_crossings(polyline, line[0], line[1])[1]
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
    if op == "where":  # the rows of "of" while a parameter is in [low, high] (or outside)
        a = _evaluate(expr["of"], ctx)
        value = _param(expr["value"], params)
        inside = expr.get("low", -math.inf) <= value <= expr.get("high", math.inf)
        return a if inside != bool(expr.get("outside", False)) else a[:0]
    if op == "columns":  # rows (x[i, xcol], y[i, ycol]): a graph of one coordinate
        x, y = _evaluate(expr["x"], ctx), _evaluate(expr["y"], ctx)
        count = min(x.shape[0], y.shape[0])
        return np.column_stack([x[:count, expr.get("xcol", 0)], y[:count, expr.get("ycol", 0)]])
    if op == "norm":  # the length of every row, as one column
        a = _evaluate(expr["of"], ctx)
        return np.hypot(a[:, 0], a[:, 1])[:, None]
    if op == "nearest":  # each row of "of"'s nearest point on the polyline "on"
        from .._lessons_base import distance_to_polyline

        return distance_to_polyline(_evaluate(expr["of"], ctx), _evaluate(expr["on"], ctx))[1]
    if op == "longest":  # of pairs (a_i, b_i): the b of the longest (first of equals)
        pairs = _evaluate(expr["of"], ctx).reshape(-1, 2, 2)
        if pairs.shape[0] == 0:
            return np.zeros((0, 2))
        lengths = np.hypot(*(pairs[:, 1] - pairs[:, 0]).T)
        return pairs[int(np.argmax(lengths)), 1][None]
    if op == "self_crossings":  # where a polyline crosses itself (geometry.self_crossings)
        from ...geometry import self_crossings

        return self_crossings(_evaluate(expr["of"], ctx), closed=bool(expr.get("closed")))
    if op == "moved":
        return _moved(expr, ctx)
    if op == "horner":
        return _horner_op(expr, ctx)
    if op == "linspace":  # equal steps, as numpy computes them
        count = round(_param(expr["count"], params))
        return np.linspace(_param(expr["start"], params), _param(expr["stop"], params), count)[
            :, None
        ]
    if op == "arc_length":
        return _arc_length(expr, ctx)
    if op == "heading":  # the direction of every row in degrees, unwrapped along the rows
        a = _evaluate(expr["of"], ctx)
        return np.degrees(np.unwrap(np.arctan2(a[:, 1], a[:, 0])))[:, None]
    if op == "curvature":  # cross(c', c'') / |c'|^3 of rows of c' and c'' (0: no speed)
        d1, d2 = (_evaluate(e, ctx) for e in expr["of"])
        speed = np.hypot(d1[:, 0], d1[:, 1])
        moving = speed > 1e-12 * max(1.0, float(np.abs(d1).max(initial=0.0)))
        safe = np.where(moving, speed, 1.0)
        cross = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
        return np.where(moving, cross / safe / safe / safe, 0.0)[:, None]
    raise ValueError(f"unknown scene operation {op!r}")


def horner_values(coef: dict, t: dict, clip: float | None = None) -> dict:
    """A ``horner`` expression: the polynomial with the monomial coefficients ``coef``
    (an expression, e.g. :func:`const` of an ``(N + 1, d)`` array, rows ascending powers)
    at the first column of the expression ``t``, by :func:`splinelab.curve.horner`'s
    Horner rule (the page repeats its order, bit for bit); ``(m, d)`` rows, each value
    clipped to ``[-clip, clip]`` where ``clip`` is given (a curve drawn past the view)."""
    expr = {"op": "horner", "coef": coef, "t": t}
    if clip is not None:
        expr["clip"] = float(clip)
    return expr


def _horner_op(expr: dict, ctx: _Context) -> np.ndarray:
    coef = _evaluate(expr["coef"], ctx)
    t = _evaluate(expr["t"], ctx)[:, 0]
    values = horner(coef.reshape(coef.shape[0], -1), t)
    if "clip" in expr:
        values = np.clip(values, -expr["clip"], expr["clip"])
    return values


def _diagonal(*arrays) -> float:
    rows = np.vstack([np.asarray(a, dtype=float).reshape(-1, 2) for a in arrays])
    return float(np.hypot(*(rows.max(axis=0) - rows.min(axis=0))))


def _moved(expr: dict, ctx: _Context) -> np.ndarray:
    """How a curve moved since the drag began, sample by sample: a sample moved when it
    is farther than ``tol`` times the diagonal of ``scale_of``'s box from where it was.
    ``part``: "pairs" (consecutive samples that both moved, group 2), "share" (the
    fraction of samples that moved, 1 x 1) or "before" (the curve when the drag began,
    while any sample moved)."""
    curve, coef = ctx.curve(expr["curve"])
    S, per, part = curve["S"], expr["per"], expr.get("part", "pairs")
    baseline = None if ctx.memory is None else ctx.memory.get(expr["curve"])
    if baseline is not None:
        baseline = np.asarray(baseline, dtype=float).reshape(coef.shape[0], -1, 2)
    if baseline is None or baseline.shape != coef.shape:
        return np.zeros((1, 1)) if part == "share" else np.zeros((0, 2))
    s = np.append(np.repeat(np.arange(S), per), S - 1)
    u = np.append(np.tile(np.arange(per) / per, S), 1.0)
    now, before = _segment_value(coef, s, u, 0), _segment_value(baseline, s, u, 0)
    tol = expr["tol"] * _diagonal(*(_evaluate(e, ctx) for e in expr["scale_of"]))
    moved = np.hypot(*(now - before).T) > tol
    if part == "share":
        return np.array([[moved.mean()]])
    if part == "before":
        return before if moved.any() else np.zeros((0, 2))
    both = np.flatnonzero(moved[:-1] & moved[1:])
    return np.stack([now[both], now[both + 1]], axis=1).reshape(-1, 2)


def evaluate_scene(scene: dict, points, params: dict, memory: dict | None = None) -> dict:
    """Every layer's arrays for one state: ``{name: {"at": ..., "from": ...}}`` and the
    page readouts' values under ``"readouts"``, as the page computes them."""
    ctx = _Context(scene, np.asarray(points, dtype=float), params, memory)
    layers = {}
    for layer in scene["layers"]:
        layers[layer["name"]] = {
            key: _evaluate(layer[key], ctx) for key in ("at", "from", "values") if key in layer
        }
    readouts: dict[str, Any] = {}
    for r in scene.get("readouts", ()):
        if "value" in r:
            readouts[r["name"]] = _evaluate(r["value"], ctx)
        elif "changed_of" in r:
            segments = [s + r.get("plus", 0) for s in ctx.changed.get(r["changed_of"], [])]
            readouts[r["name"]] = len(segments) if r.get("as") == "count" else segments
    return {"layers": layers, "readouts": readouts}


def evaluate_expression(expr: dict, scene: dict, points, params: dict) -> np.ndarray:
    """One expression of ``scene`` at these points and parameters, as the page computes
    it (e.g. a scene's ``"points"``, where it puts the points)."""
    return _evaluate(expr, _Context(scene, np.asarray(points, dtype=float), params, None))


def label_texts(layer: dict, params: dict) -> list:
    """A labels layer's texts now: ``text``, or with ``text_by`` (``{"t": param spec,
    "segments": S, "texts": [...]}``) those of the segment that holds the parameter."""
    spec = layer.get("text_by")
    if spec is None:
        return list(layer.get("text", ()))
    s, _ = segment_at(spec["segments"], _param(spec["t"], params))
    return list(spec["texts"][s]) if s < len(spec["texts"]) else []
