"""Lesson 01's figures, drawn in the page: one lerp with its two weights, the polygon
with the staircase of its velocity, and the speed of a polygon that jumps at every knot.

Each is a :class:`~splinelab.widgets.live.LiveFigure`: the core hands the page the lerp
and the piecewise linear curve as linear maps of the points, so a drag and the ``t``
slider are drawn in the page at once; the readouts that need the core (the segment and
its local parameter, the continuity, the speeds and their jumps) come from the kernel.
"""

from __future__ import annotations

import numpy as np

from ..geometry import continuity
from ..linear import PiecewiseLinear, lerp
from ..plotting import COLORS, PALETTE
from ._controls import Slider
from .live import LiveFigure, const, curve_map, linear_map

__all__ = [
    "LerpExplorer",
    "PolygonExplorer",
    "SpeedJumpExplorer",
    "explore_lerp",
    "explore_linear",
    "explore_speed_jump",
    "LERP_RANGE",
]

#: The range of ``t`` the lerp figure offers: the segment and half its length beyond each end.
LERP_RANGE = (-0.5, 1.5)
#: The weight of ``a`` is drawn in this colour, on the bar and on the part of the segment
#: it measures (from ``c(t)`` to ``b``); the weight of ``b`` likewise.
_WEIGHT_COLORS = {"a": PALETTE["sky_blue"], "b": PALETTE["bluish_green"]}
#: Samples of the curve per segment at least (a polygon: its corners are its samples).
SAMPLES = 256


def _rows(expr: dict, start: int, count: int) -> dict:
    return {"op": "rows", "of": expr, "start": start, "count": count}


def _t_pair() -> dict:
    """``[[t, t]]``: the slider's ``t`` as an array (a graph's abscissa)."""
    return {"op": "add", "of": [const([[1.0, 1.0]])], "scale": [{"param": "t"}]}


def _number(x: float) -> str:
    x = float(x) + 0.0
    return "0" if abs(x) < 1e-12 else f"{x:.4g}"


# ====================================================================== one lerp
def lerp_weights(t: float) -> np.ndarray:
    """The weights ``1 - t`` of ``a`` and ``t`` of ``b`` in ``lerp(a, b, t)``, from the core."""
    return lerp(np.array([1.0, 0.0]), np.array([0.0, 1.0]), t)


class LerpExplorer(LiveFigure):
    """``c(t) = (1 - t) a + t b`` for draggable ``a``, ``b`` and ``t`` in ``[-0.5, 1.5]``;
    beside it the two weights as bars."""

    parameters = (Slider("t", *LERP_RANGE, 0.01, 0.3, "t"),)
    page_parameters = ("t",)
    min_points = max_points = 2

    def scene(self, n, params):
        low, high = LERP_RANGE
        cursor = linear_map(lambda p, t: lerp(p[0], p[1], t)[None], n, {"t": 0.3})
        line = linear_map(lambda p: np.stack([lerp(p[0], p[1], low), lerp(p[0], p[1], high)]), n)
        a, b = _rows({"op": "points"}, 0, 1), _rows({"op": "points"}, 1, 1)
        # the bars (x, height): (0, 1 - t) and (1, t), the weights the core's lerp gives
        zero, one = lerp_weights(0.0), lerp_weights(1.0)
        bars = {
            "op": "add",
            "of": [
                const([[0.0, zero[0]], [1.0, zero[1]]]),
                const([[0.0, one[0] - zero[0]], [0.0, one[1] - zero[1]]]),
            ],
            "scale": [1.0, {"param": "t"}],
        }
        weights = {
            "op": "add",
            "of": [const([zero]), const([one - zero])],
            "scale": [1.0, {"param": "t"}],
        }
        span = [[low - 0.1, 0.0], [high + 0.1, 0.0]]
        return {
            "panels": [
                {"title": "c(t) = (1 − t) a + t b", "aria": "one lerp", "xlabel": "x",
                 "ylabel": "y"},
                {
                    "title": "the weights",
                    "aria": "the weights",
                    "equal": False,
                    "limits": [-0.6, 1.6, low - 0.25, high + 0.25],
                    "xlabel": "1 − t (on a)      t (on b)",
                    "ylabel": "weight",
                },
            ],
            "cols": 2,
            "aspect": 0.75,
            "point_names": ["a", "b"],
            "layers": [
                {"name": "line", "kind": "line", "at": line, "color": COLORS["polygon"],
                 "width": 1.2, "dash": [2, 3], "z": 1},
                {"name": "from a", "kind": "line", "at": {"op": "cat", "of": [a, cursor]},
                 "color": _WEIGHT_COLORS["b"], "width": 6, "z": 2},
                {"name": "to b", "kind": "line", "at": {"op": "cat", "of": [cursor, b]},
                 "color": _WEIGHT_COLORS["a"], "width": 3, "z": 2.5},
                {"name": "segment", "kind": "line", "at": {"op": "points"}, "color": "#000",
                 "width": 1, "z": 3},
                {"name": "cursor", "kind": "markers", "color": COLORS["cursor"], "edge": "#000",
                 "size": 6, "z": 6, "at": {"op": "where", "of": cursor, "value": {"param": "t"},
                                           "low": 0.0, "high": 1.0}},
                {"name": "cursor outside", "kind": "markers", "color": PALETTE["vermillion"],
                 "edge": "#000", "size": 6, "z": 6,
                 "at": {"op": "where", "of": cursor, "value": {"param": "t"}, "low": 0.0,
                        "high": 1.0, "outside": True}},
                {"name": "labels", "kind": "labels", "text": ["a", "b", "c(t)"],
                 "at": {"op": "cat", "of": [{"op": "points"}, cursor]}},
                {"name": "weight of a", "kind": "bars", "panel": 1, "bar": 0.6,
                 "color": _WEIGHT_COLORS["a"], "z": 2, "at": _rows(bars, 0, 1)},
                {"name": "weight of b", "kind": "bars", "panel": 1, "bar": 0.6,
                 "color": _WEIGHT_COLORS["b"], "z": 2, "at": _rows(bars, 1, 1)},
                {"name": "zero", "kind": "line", "panel": 1, "at": const(span),
                 "color": COLORS["polygon"], "width": 1, "z": 1},
                {"name": "one", "kind": "line", "panel": 1, "at": const(np.add(span, [0, 1])),
                 "color": COLORS["polygon"], "width": 1, "dash": [5, 4], "z": 1},
                {"name": "weight labels", "kind": "labels", "panel": 1, "text": [],
                 "at": bars,  # each bar's value: its height, as the first column
                 "values": {"op": "columns", "x": bars, "xcol": 1, "y": bars, "ycol": 0}},
            ],
            "legend": [
                {"label": "the line through a and b", "color": COLORS["polygon"], "dash": True},
                {"label": "the segment, 0 ≤ t ≤ 1", "color": "#000"},
                {"label": "a to c(t): t |b − a|", "color": _WEIGHT_COLORS["b"]},
                {"label": "c(t) to b: (1 − t) |b − a|", "color": _WEIGHT_COLORS["a"]},
                {"label": "c(t) on the segment", "color": COLORS["cursor"], "kind": "dot"},
                {"label": "c(t) off it: extrapolating", "color": PALETTE["vermillion"],
                 "kind": "dot"},
            ],
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "weights 1 - t, t", "value": weights},
                {"name": "c(t)", "value": cursor},
            ],
        }  # fmt: skip

    def readouts(self, points, params):
        a, b = points
        t = params["t"]
        position = lerp(a, b, t)
        weights = lerp_weights(t)
        if t < 0.0:
            where = "before a: extrapolating (t < 0, the weight of b is negative)"
        elif t > 1.0:
            where = "past b: extrapolating (t > 1, the weight of a is negative)"
        else:
            where = "on the segment: interpolating (both weights in [0, 1])"
        return {
            "sum of the weights": float(weights.sum()),
            "|c(t) - a|, |b - c(t)|": np.array(
                [np.hypot(*(position - a)), np.hypot(*(b - position))]
            ),
            "|b - a|": float(np.hypot(*(b - a))),
            "where": where,
        }


def explore_lerp(a=(0.0, 0.0), b=(4.0, 2.0), t: float = 0.3, **options) -> LerpExplorer:
    """Lesson 01: one lerp, ``c(t) = (1 - t) a + t b``, with its two weights.

    Drag ``a`` and ``b``; the slider runs ``t`` over ``[-0.5, 1.5]``. The segment from ``a``
    to ``b`` is black, the line through them dotted; the dot ``c(t)`` is orange on the
    segment and vermillion off it (extrapolation). The part from ``a`` to ``c(t)``, of
    length ``t |b - a|``, is green like the bar of ``t``, the weight of ``b``; the part from
    ``c(t)`` to ``b``, ``(1 - t) |b - a|``, is sky blue like the bar of ``1 - t``, the weight
    of ``a``: each point's weight is the share of the segment on the *other* side of
    ``c(t)``. Outside ``[0, 1]`` one bar turns negative.

    Readouts: ``"t"``, ``"weights 1 - t, t"``, ``"sum of the weights"`` (always 1),
    ``"c(t)"`` (``splinelab.lerp``), ``"|c(t) - a|, |b - c(t)|"``, ``"|b - a|"``,
    ``"where"`` (interpolating or extrapolating, and which weight is negative).
    """
    options.setdefault("editable", False)
    return LerpExplorer([a, b], t=t, **options)


# ====================================================================== the polygon
def _per(segments: int) -> int:
    return max(1, -(-SAMPLES // segments))


def _segment_readout(n: int, t: float) -> str:
    S = n - 1
    i = min(int(np.floor(t * S)), S - 1)
    u = t * S - i
    return f"{i} (P_{i} to P_{i + 1}), u = {_number(u)}"


def _weakest_join(curve: PiecewiseLinear) -> str:
    if curve.n_segments < 2:
        return "one segment: no joins"
    levels = [
        continuity(curve.segment(i), curve.segment(i + 1)) for i in range(curve.n_segments - 1)
    ]
    i = min(range(len(levels)), key=lambda j: (levels[j].parametric, levels[j].geometric))
    return f"{levels[i]} (the weakest join, at t = {_number((i + 1) / curve.n_segments)})"


def _staircase_t(S: int) -> np.ndarray:
    """``0, 1/S, 1/S, 2/S, …, 1``: the abscissae of a staircase, two per segment."""
    knots = np.arange(S + 1) / S
    return np.column_stack([np.repeat(knots, 2)[1:-1]] * 2)


class PolygonExplorer(LiveFigure):
    """Lesson 01: the polygon through the points, ``c(t)`` with its velocity, and the
    staircase of ``x'(t)``, ``y'(t)`` against ``t``."""

    parameters = (Slider("t", 0.0, 1.0, 0.01, 0.5, "t"),)
    page_parameters = ("t",)
    min_points = 2
    max_points = 16

    def scene(self, n, params):
        S = n - 1
        at = {"op": "at", "curve": "c", "t": {"param": "t"}}
        velocity = {**at, "order": 1}
        steps = {
            "op": "interleave",
            "of": [
                {"op": "each", "curve": "c", "u": 0.0, "order": 1},
                {"op": "each", "curve": "c", "u": 1.0, "order": 1},
            ],
        }
        t = _t_pair()
        layers = [
            {"name": "curve", "kind": "line", "color": COLORS["curve"], "width": 2.5, "z": 3,
             "at": {"op": "sample", "curve": "c", "per": _per(S)}},
            {"name": "velocity", "kind": "arrows", "from": at, "at": velocity, "scale": 1 / S,
             "color": COLORS["tangent"], "width": 2, "z": 4},
            {"name": "cursor", "kind": "markers", "at": at, "color": COLORS["cursor"],
             "edge": "#000", "size": 7, "z": 6, "extent": False},
            {"name": "t line", "kind": "line", "panel": 1, "color": COLORS["cursor"], "width": 1.5,
             "z": 1, "at": {"op": "cat", "of": [
                 {"op": "columns", "x": t, "y": const([[0.0, 0.0]])},
                 {"op": "columns", "x": t, "y": velocity, "ycol": 0},
                 {"op": "columns", "x": t, "y": velocity, "ycol": 1}]}},
        ]  # fmt: skip
        for col, (name, color) in enumerate(
            (("x′(t)", PALETTE["blue"]), ("y′(t)", PALETTE["vermillion"]))
        ):
            layers.append({
                "name": name, "kind": "line", "panel": 1, "color": color, "width": 2, "z": 3,
                "at": {"op": "columns", "x": const(_staircase_t(S)), "y": steps, "ycol": col},
            })  # fmt: skip
            layers.append({
                "name": f"{name} at t", "kind": "markers", "panel": 1, "color": color,
                "size": 5, "z": 4, "at": {"op": "columns", "x": t, "y": velocity, "ycol": col},
            })  # fmt: skip
        return {
            "panels": [
                {
                    "title": "piecewise linear: c(t)",
                    "aria": "the polygon",
                    "xlabel": "x",
                    "ylabel": "y",
                },
                {
                    "title": "c′(t) jumps at every inner point",
                    "aria": "the velocity against t",
                    "equal": False,
                    "limits": [0.0, 1.0, None, None],
                    "xlabel": "t",
                },
            ],
            "cols": 2,
            "aspect": 0.7,
            "curves": {"c": curve_map(PiecewiseLinear, n)},
            "layers": layers,
            "legend": [
                {"label": "c(t)", "color": COLORS["cursor"], "kind": "dot"},
                {"label": "c′(t)/(N − 1): one segment long", "color": COLORS["tangent"]},
                {"label": "x′(t)", "color": PALETTE["blue"]},
                {"label": "y′(t)", "color": PALETTE["vermillion"]},
            ],
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "c(t)", "value": at},
                {"name": "c'(t)", "value": velocity},
            ],
        }

    def readouts(self, points, params):
        return {
            "segment": _segment_readout(points.shape[0], params["t"]),
            "continuity": _weakest_join(PiecewiseLinear(points)),
        }

    @property
    def curve(self) -> PiecewiseLinear:
        """The polygon drawn, from the core."""
        return PiecewiseLinear(self.points)


def explore_linear(points, t: float = 0.5, **options) -> PolygonExplorer:
    """Lesson 01: drag the points of a piecewise linear curve; ``t`` moves ``c(t)``.

    The green arrow is the velocity ``c'(t)`` at ``1/(N - 1)`` of its length (it spans one
    segment). The right panel shows ``x'(t)`` and ``y'(t)``: a staircase, because the
    curve is only C^0; the orange line marks ``t``. Click to add a point, shift-click to
    remove one. Readouts: ``"t"``, ``"segment"`` (``i (P_i to P_i+1), u = …``), ``"c(t)"``,
    ``"c'(t)"``, ``"continuity"`` (the weakest join).
    """
    return PolygonExplorer(points, t=t, **options)


# ====================================================================== speed jump
class SpeedJumpExplorer(LiveFigure):
    """The polygon through the points, each piece's speed, and its jumps at the knots."""

    parameters = (Slider("t", 0.0, 1.0, 0.01, 0.3, "t"),)
    page_parameters = ("t",)
    min_points = 2
    max_points = 10

    def scene(self, n, params):
        S = n - 1
        at = {"op": "at", "curve": "c", "t": {"param": "t"}}
        velocity = {**at, "order": 1}
        each = {"op": "each", "curve": "c", "u": 0.0, "order": 1}
        steps = {"op": "norm", "of": {"op": "interleave", "of": [each, each]}}
        knots = np.arange(S + 1) / S
        t = _t_pair()
        middles = linear_map(lambda p: 0.5 * (p[:-1] + p[1:]), n)
        layers = [
            {"name": "curve", "kind": "line", "color": COLORS["curve"], "width": 2.5, "z": 3,
             "at": {"op": "sample", "curve": "c", "per": _per(S)}},
            {"name": "cursor", "kind": "markers", "at": at, "color": COLORS["cursor"],
             "edge": "#000", "size": 7, "z": 6, "extent": False},
            {"name": "speed labels", "kind": "labels", "color": COLORS["curve"],
             "text": [], "values": {"op": "norm", "of": each}, "at": middles},
            {"name": "steps", "kind": "line", "panel": 1, "group": 2, "color": COLORS["curve"],
             "width": 2.5, "z": 3,
             "at": {"op": "columns", "x": const(np.column_stack([np.repeat(knots, 2)[1:-1]] * 2)),
                    "y": steps}},
            {"name": "speed at t", "kind": "markers", "panel": 1, "color": COLORS["cursor"],
             "edge": "#000", "size": 6, "z": 6,
             "at": {"op": "columns", "x": t, "y": {"op": "norm", "of": velocity}}},
        ]  # fmt: skip
        if S > 1:
            inner = np.column_stack([np.repeat(knots[1:-1], 2)] * 2)
            jump_ends = {
                "op": "interleave",
                "of": [_rows(each, 0, S - 1), _rows(each, 1, S - 1)],
            }
            # each jump's value: the speed after the knot less the speed before it
            after, before = (
                {"op": "columns", "x": speed, "y": speed}
                for speed in (
                    {"op": "norm", "of": _rows(each, 1, S - 1)},
                    {"op": "norm", "of": _rows(each, 0, S - 1)},
                )
            )
            jumps = {"op": "add", "of": [after, before], "scale": [1.0, -1.0]}
            layers += [
                {"name": "jumps", "kind": "line", "panel": 1, "group": 2, "width": 3, "z": 4,
                 "color": PALETTE["vermillion"],
                 "at": {"op": "columns", "x": const(inner), "y": {"op": "norm", "of": jump_ends}}},
                {"name": "knots", "kind": "line", "panel": 1, "group": 2, "width": 1, "z": 1,
                 "color": COLORS["polygon"], "dash": [2, 3],
                 "at": {"op": "columns", "x": const(inner), "y": {"op": "norm", "of": {
                     "op": "interleave", "of": [const(np.zeros((S - 1, 2))),
                                                _rows(each, 0, S - 1)]}}}},
                {"name": "jump labels", "kind": "labels", "panel": 1,
                 "color": PALETTE["vermillion"], "text": [], "values": jumps,
                 "at": {"op": "columns", "x": const(inner[::2]),
                        "y": {"op": "norm", "of": _rows(each, 1, S - 1)}}},
            ]  # fmt: skip
        return {
            "panels": [
                {
                    "title": "each piece has its own speed",
                    "aria": "the polygon",
                    "xlabel": "x",
                    "ylabel": "y",
                },
                {
                    "title": "speed |c′(t)|: a jump at every inner knot",
                    "aria": "the speed",
                    "equal": False,
                    "limits": [0.0, 1.0, 0.0, None],
                    "xlabel": "t (knots tᵢ = i/(N − 1) dotted)",
                },
            ],
            "cols": 2,
            "aspect": 0.7,
            "curves": {"c": curve_map(PiecewiseLinear, n)},
            "layers": layers,
            "legend": [
                {"label": "(N − 1) |Pᵢ₊₁ − Pᵢ| on piece i", "color": COLORS["curve"]},
                {"label": "the jump at a knot", "color": PALETTE["vermillion"]},
                {"label": "c(t) and its speed", "color": COLORS["cursor"], "kind": "dot"},
            ],
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "speed |c'(t)|", "value": {"op": "norm", "of": velocity}},
            ],
        }

    def readouts(self, points, params):
        curve = PiecewiseLinear(points)
        knots = np.asarray(curve.nodes, dtype=float)
        middles = 0.5 * (knots[:-1] + knots[1:])
        speeds = np.hypot(*curve.derivative(middles).T)  # constant on each piece
        jumps = np.diff(speeds)
        tiny = 1e-12 * max(float(speeds.max(initial=0.0)), 1e-300)
        jumps = np.where(np.abs(jumps) <= tiny, 0.0, jumps)
        out: dict = {
            "speeds of the pieces, (N - 1)|P_(i+1) - P_i|": speeds,
            "jumps at the inner knots": jumps if jumps.size else "one piece: no inner knot",
        }
        if jumps.size:
            k = int(np.argmax(np.abs(jumps)))
            sign = "" if jumps[k] == 0 else ("+" if jumps[k] > 0 else "−")
            out["largest jump"] = f"{sign}{_number(abs(jumps[k]))} at t = {_number(knots[k + 1])}"
        return out

    @property
    def curve(self) -> PiecewiseLinear:
        """The polygon drawn, from the core."""
        return PiecewiseLinear(self.points)


def explore_speed_jump(points, t: float = 0.3, **options) -> SpeedJumpExplorer:
    """Lesson 01: the speed of the piecewise linear curve, piece by piece.

    Left: the polygon through the points (drag them; click to add one, shift-click to
    remove one), each piece labelled with its speed. Right: the speed ``|c'(t)|`` against
    ``t``, constant ``(N - 1) |P_{i+1} - P_i|`` on piece ``i`` (``splinelab.PiecewiseLinear``'s
    derivative), with the jump at every inner knot ``t_i = i/(N - 1)`` drawn in vermillion
    and labelled. The slider moves the dot ``c(t)`` and the dot on the speed.

    Readouts: ``"speeds of the pieces, (N - 1)|P_(i+1) - P_i|"``, ``"jumps at the inner
    knots"`` (right speed minus left speed), ``"t"``, ``"speed |c'(t)|"``, ``"largest
    jump"``.
    """
    return SpeedJumpExplorer(points, t=t, **options)
