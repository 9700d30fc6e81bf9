"""Lesson 01's explorers: one lerp with its two weights, and the speed of a polygon that
jumps at every knot.

Each ``explore_*`` function returns an :class:`~splinelab.widgets.Explorer`; put it last
in a cell to show it. (The polygon with its staircase of ``c'(t)`` is
:func:`~splinelab.widgets.explore_linear`.)
"""

from __future__ import annotations

import numpy as np

from .. import plotting
from ..linear import PiecewiseLinear, lerp
from ..plotting import COLORS, PALETTE
from ._controls import Slider
from ._explorer import Explorer, Frame
from ._lessons_base import (
    ArtistGroup,
    PointLabels,
    draw_line,
    draw_segments,
    extent_of,
    fit_panel,
    legend_below,
    line_width,
)

__all__ = ["LerpExplorer", "SpeedJumpExplorer", "explore_lerp", "explore_speed_jump"]

#: The range of ``t`` the lerp figure offers: the segment and half its length beyond each end.
LERP_RANGE = (-0.5, 1.5)
#: The weight of ``a`` is drawn in this colour, on the bar and on the part of the segment
#: it measures (from ``c(t)`` to ``b``); the weight of ``b`` likewise.
_WEIGHT_COLORS = {"a": PALETTE["sky_blue"], "b": PALETTE["bluish_green"]}


# ====================================================================== one lerp
class LerpExplorer(Explorer):
    """``c(t) = (1 - t) a + t b`` for draggable ``a``, ``b`` and ``t`` in ``[-0.5, 1.5]``."""

    parameters = (Slider("t", *LERP_RANGE, 0.01, 0.3, "t"),)
    min_points = 2
    max_points = 2
    figsize = (9.4, 4.4)

    def build(self, figure):
        ax, bars = figure.subplots(1, 2, width_ratios=(3, 1.3))
        ax.set_title("$c(t) = (1 - t)\\,a + t\\,b$")
        bars.set_title("the weights")
        frame = self._compute(self._points, self._params)
        d = frame.data
        self.drawings = {
            "line": draw_line(
                ax,
                ":",
                color=COLORS["polygon"],
                lw=line_width(0.6),
                zorder=1,
                label="the line through $a$ and $b$",
            ),
            "to b": draw_line(
                ax,
                color=_WEIGHT_COLORS["a"],
                lw=line_width(1.3),  # narrower, over the other: seen where they overlap (t > 1)
                solid_capstyle="butt",
                zorder=2.5,
                label="$c(t)$ to $b$: $(1 - t)\\,|b - a|$",
            ),
            "from a": draw_line(
                ax,
                color=_WEIGHT_COLORS["b"],
                lw=line_width(2.6),
                solid_capstyle="butt",
                zorder=2,
                label="$a$ to $c(t)$: $t\\,|b - a|$",
            ),
            "segment": draw_line(
                ax,
                color="black",
                lw=line_width(0.5),
                zorder=3,
                label="the segment, $0 \\leq t \\leq 1$",
            ),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
            "cursor": plotting.draw_point(ax, d["position"]),
            "labels": PointLabels(ax, 3),
        }
        self.drawings["points"].markers.set_label("$a$, $b$ (drag)")
        self.drawings["cursor"].marker.set_label("$c(t)$")
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        legend_below(figure, ncols=3)  # outside the axes: it covers no point, however dragged
        rectangles = bars.bar(
            [0, 1], [0.5, 0.5], width=0.6,
            color=[_WEIGHT_COLORS["a"], _WEIGHT_COLORS["b"]], edgecolor="black", zorder=3,
        )  # fmt: skip
        texts = [
            bars.text(x, 0.0, "", ha="center", va="bottom", fontsize="small", zorder=4)
            for x in (0, 1)
        ]
        self._bars, self._bar_texts = list(rectangles), texts
        self.drawings["bars"] = ArtistGroup(*rectangles, *texts)
        for level in (0.0, 1.0):
            bars.axhline(level, color=COLORS["polygon"], lw=1.0, ls="-" if level == 0 else "--")
        bars.set_xticks([0, 1], ["$1 - t$\n(on $a$)", "$t$\n(on $b$)"])
        bars.set_xlim(-0.6, 1.6)
        bars.set_ylim(LERP_RANGE[0] - 0.25, LERP_RANGE[1] + 0.25)
        bars.set_ylabel("weight")

    def compute(self, points, params):
        a, b = points
        t = params["t"]
        low, high = LERP_RANGE
        position = lerp(a, b, t)
        weights = np.array([1.0 - t, t])
        length = float(np.hypot(*(b - a)))
        if t < 0.0:
            where = "before a: extrapolating (t < 0, the weight of b is negative)"
        elif t > 1.0:
            where = "past b: extrapolating (t > 1, the weight of a is negative)"
        else:
            where = "on the segment: interpolating (both weights in [0, 1])"
        readouts = {
            "t": t,
            "weights 1 - t, t": weights,
            "sum of the weights": float(weights.sum()),
            "c(t)": position,
            "|c(t) - a|, |b - c(t)|": np.array(
                [np.hypot(*(position - a)), np.hypot(*(b - position))]
            ),
            "|b - a|": length,
            "where": where,
        }
        data = {
            "points": points,
            "line": np.stack([lerp(a, b, low), lerp(a, b, high)]),
            "segment": np.stack([a, b]),
            "from a": np.stack([a, position]),
            "to b": np.stack([position, b]),
            "position": position,
            "weights": weights,
        }
        return Frame(None, data, extent_of(points, data["line"]), readouts)

    def apply(self, frame):
        d, t = frame.data, frame.params["t"]
        for name in ("line", "segment", "from a", "to b"):
            self.drawings[name].update(d[name])
        self.drawings["points"].update(d["points"])
        self.drawings["cursor"].update(d["position"])
        inside = 0.0 <= t <= 1.0
        self.drawings["cursor"].marker.set_color(
            COLORS["cursor"] if inside else PALETTE["vermillion"]
        )
        self.drawings["labels"].update(
            [*d["points"], d["position"]], ["$a$", "$b$", f"$c({t:.2f})$"]
        )
        for bar, text, weight in zip(self._bars, self._bar_texts, d["weights"], strict=True):
            bar.set_y(min(0.0, weight))
            bar.set_height(abs(weight))
            text.set_text(f"{weight:+.2f}")
            text.set_y(max(0.0, weight) + 0.03)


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
    points = np.array([a, b], dtype=float)
    options.setdefault("editable", False)
    return LerpExplorer(points, t=t, **options)


# ====================================================================== speed jump
class SpeedJumpExplorer(Explorer):
    """The polygon through the points, each piece's speed, and its jumps at the knots."""

    parameters = (Slider("t", 0.0, 1.0, 0.01, 0.3, "t"),)
    min_points = 2
    max_points = 10
    figsize = (9.4, 4.4)

    def build(self, figure):
        ax, panel = figure.subplots(1, 2, width_ratios=(3, 2))
        ax.set_title("each piece has its own speed")
        panel.set_title("speed $|c'(t)|$: a jump at every inner knot")
        frame = self._compute(self._points, self._params)
        d = frame.data
        self.drawings = {
            "curve": plotting.draw_curve(ax, frame.curve, 64, label="$c(t)$"),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
            "cursor": plotting.draw_point(ax, d["position"]),
            "speed labels": PointLabels(ax, self.max_points - 1, color=COLORS["curve"]),
            "speed dot": plotting.draw_point(panel, d["speed dot"]),
            "jump labels": PointLabels(panel, self.max_points - 2, color=PALETTE["vermillion"]),
        }
        self.drawings["points"].markers.set_label("$P_i$ (drag)")
        for text in self.drawings["speed labels"].texts:  # readable where it crosses a line
            text.set_bbox({"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 1.0})
        self._steps = draw_segments(panel, COLORS["curve"], linewidths=line_width(), zorder=3)
        self._jumps = draw_segments(
            panel, PALETTE["vermillion"], linewidths=line_width(1.2), zorder=4
        )
        self._knots = draw_segments(
            panel, COLORS["polygon"], linewidths=1.0, linestyles=":", zorder=1
        )
        self._steps.set_label("$(N - 1)\\,|P_{i+1} - P_i|$ on piece $i$")
        self._jumps.set_label("the jump at a knot")
        self.extra_artists = [self._steps, self._jumps, self._knots]
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        panel.set_xlabel("$t$ (knots $t_i = i/(N - 1)$ dotted)")
        panel.set_xlim(0.0, 1.0)
        legend_below(figure)  # outside the panels: it covers no step, however dragged

    def compute(self, points, params):
        curve = PiecewiseLinear(points)
        knots = np.asarray(curve.nodes, dtype=float)
        middles = 0.5 * (knots[:-1] + knots[1:])
        speeds = np.hypot(*curve.derivative(middles).T)  # constant on each piece
        jumps = np.diff(speeds)
        t = params["t"]
        speed = float(np.hypot(*curve.derivative(t)))
        readouts = {
            "speeds of the pieces, (N - 1)|P_(i+1) - P_i|": speeds,
            "jumps at the inner knots": jumps if jumps.size else "one piece: no inner knot",
            "t": t,
            "speed |c'(t)|": speed,
        }
        if jumps.size:
            k = int(np.argmax(np.abs(jumps)))
            readouts["largest jump"] = f"{jumps[k]:+.3g} at t = {knots[k + 1]:.3g}"
        top = float(speeds.max()) if speeds.size else 1.0
        data = {
            "points": points,
            "position": curve(t),
            "steps": [np.array([[knots[i], s], [knots[i + 1], s]]) for i, s in enumerate(speeds)],
            "jumps": [
                np.array([[knots[i + 1], speeds[i]], [knots[i + 1], speeds[i + 1]]])
                for i in range(jumps.size)
            ],
            "knots": [np.array([[k, 0.0], [k, 1.15 * top + 1e-12]]) for k in knots[1:-1]],
            "speed dot": np.array([t, speed]),
            "middles": 0.5 * (points[:-1] + points[1:]),
            "speeds": speeds,
            "jump places": np.column_stack([knots[1:-1], 0.5 * (speeds[:-1] + speeds[1:])]),
        }
        return Frame(curve, data, extent_of(points), readouts)

    def apply(self, frame):
        d = frame.data
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self.drawings["cursor"].update(d["position"])
        self.drawings["speed dot"].update(d["speed dot"])
        self.drawings["speed labels"].update(d["middles"], [f"{s:.3g}" for s in d["speeds"]])
        jumps = np.diff(d["speeds"])
        tiny = 1e-9 * max(float(d["speeds"].max(initial=0.0)), 1e-300)
        texts = ["0" if abs(j) <= tiny else f"{j:+.2g}" for j in jumps]
        self.drawings["jump labels"].update(d["jump places"], texts)
        self._steps.set_segments(d["steps"])
        self._jumps.set_segments(d["jumps"])
        self._knots.set_segments(d["knots"])
        if not self.dragging:  # fixed limits during a drag keep the blit background valid
            fit_panel(self.figure.axes[1], np.append(d["speeds"], 0.0), low=0.0)


def explore_speed_jump(points, t: float = 0.3, **options) -> SpeedJumpExplorer:
    """Lesson 01: the speed of the piecewise linear curve, piece by piece.

    Left: the polygon through the points (drag them; click to add one, shift-click to
    remove one), each piece labelled with its speed. Right: the speed ``|c'(t)|`` against
    ``t``, constant ``(N - 1) |P_{i+1} - P_i|`` on piece ``i`` (``splinelab.PiecewiseLinear``'s
    derivative), with the jump at every inner knot ``t_i = i/(N - 1)`` drawn and labelled.
    The slider moves the dot ``c(t)`` and the dot on the speed.

    Readouts: ``"speeds of the pieces, (N - 1)|P_(i+1) - P_i|"``, ``"jumps at the inner
    knots"`` (right speed minus left speed), ``"t"``, ``"speed |c'(t)|"``, ``"largest
    jump"``.
    """
    return SpeedJumpExplorer(points, t=t, **options)
