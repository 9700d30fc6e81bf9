"""Lesson 03's explorers: de Casteljau, the quadratic by hand, Bernstein weights, the
hodograph, and the properties (affine invariance, variation diminishing, convex hull and
linear precision, subdivision and degree elevation).

Each ``explore_*`` function takes the initial points and parameters and returns an
:class:`~splinelab.widgets.Explorer`; put it last in a cell to show it. Every explorer
updates its artists in place (``set_data``) and asks for one redraw per change.

:func:`explore_bezier` here replaces the generic one of :mod:`.explorers` in
``splinelab.widgets``: the same explorer plus a play button and labelled levels.
"""

from __future__ import annotations

from html import escape

import ipywidgets
import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon

from .. import plotting
from .._validation import as_int, as_vector
from ..bezier import BezierCurve, bernstein_basis, de_casteljau, polygon_distances, subdivide
from ..geometry import convex_hull, distance_outside, line_crossings
from ..plotting import extent_of
from ._controls import Slider, Toggle
from ._explorer import Explorer, Frame, format_value
from ._labels import PlacedLabels
from ._lessons_base import ArtistGroup, drawing_scale, place_beside, plain_line, set_line
from .explorers import SAMPLES, BezierExplorer

__all__ = [
    "DeCasteljauExplorer",
    "QuadraticExplorer",
    "BernsteinExplorer",
    "HodographExplorer",
    "AffineExplorer",
    "VariationExplorer",
    "HullExplorer",
    "SubdivisionExplorer",
    "explore_bezier",
    "explore_quadratic",
    "explore_bernstein",
    "explore_hodograph",
    "explore_affine",
    "explore_variation",
    "explore_hull",
    "explore_subdivision",
    "convex_hull",
    "line_crossings",
]

#: The highest degree the lesson's explorers offer (the prose says "up to degree 8").
MAX_DEGREE = 8
#: Steps of the play button over t ∈ [0, 1].
PLAY_STEPS = 100


def _t_slider(default: float) -> Slider:
    return Slider("t", 0.0, 1.0, 0.01, default, "t")


# --------------------------------------------------------------------------- drawings
def _add_controls(explorer, *widgets) -> None:
    row = explorer.widget.children[0]
    row.children = (*row.children, *widgets)


def _fit_equal(ax, points) -> None:
    """Limits of a secondary panel that show ``points`` at equal scale on both axes."""
    low, high = points.min(axis=0), points.max(axis=0)
    centre, half = (low + high) / 2.0, (high - low) / 2.0
    size = float(half.max())
    if not size > 1e-9 * max(1.0, float(np.abs(centre).max())):
        size = 0.1 * max(1.0, float(np.abs(centre).max()))
    half = np.maximum(half, 0.05 * size) * 1.15
    box = ax.get_position()
    width, height = ax.figure.get_size_inches()
    ratio = (box.height * height) / (box.width * width)
    if half[1] < half[0] * ratio:
        half[1] = half[0] * ratio
    else:
        half[0] = half[1] / ratio
    ax.set_xlim(centre[0] - half[0], centre[0] + half[0])
    ax.set_ylim(centre[1] - half[1], centre[1] + half[1])


def _vector_html(v) -> str:
    return escape(format_value(np.asarray(v, dtype=float)))


# --------------------------------------------------------------------------- 1. de Casteljau
class DeCasteljauExplorer(BezierExplorer):
    """Lesson 03 §1: the generic :class:`BezierExplorer` plus a play button for ``t`` and
    labels on the de Casteljau levels.

    Up to degree 4 every point of every level is named (``P_i^(r)``); above, each level
    gets one label, ``level r``, in its colour. Labels never overlap: ``c(t)`` and the
    control points come first, a label with no room left is left out, and the names of
    points that coincide (all of them at ``t = 0`` and ``t = 1``) are joined into one,
    ``P_0 = P_0^(1) = … = c(t)``. Degrees 1 … 11 (``max_points`` of the generic explorer,
    12): click adds a control point, shift-click removes one.

    The last level's segment, ``P_0^(N-1) P_1^(N-1)``, is drawn in the tangent's colour
    and continued as the tangent line at ``c(t)``; the arrow from ``c(t)`` is
    ``c'(t)/N = P_1^(N-1) - P_0^(N-1)`` (a legend under the figure says so). The readouts
    put ``N (P_1^(N-1) - P_0^(N-1))`` beside ``BezierCurve.derivative(t)``.
    """

    #: Above this many labelled points (degree 4), each level gets one label, not one a point.
    max_point_labels = 15
    #: The inner levels' colours (the last level wears the tangent's).
    level_colors = (plotting.PALETTE["sky_blue"], plotting.PALETTE["reddish_purple"])
    #: How far the tangent line runs past the last segment, in lengths of the segment.
    tangent_reach = 0.6

    play_parameter = "t"
    play_steps = PLAY_STEPS
    play_stride = 1
    play_interval = 60  # ms
    play_label = "play t"

    def build(self, figure):
        super().build(figure)
        ax = figure.axes[0]
        green = plotting.COLORS["tangent"]
        width = plotting.line_width()
        self.drawings["tangent"] = ArtistGroup(
            plain_line(ax, "--", color=green, lw=width * 0.5, zorder=3),
            plain_line(ax, "-", color=green, lw=width * 1.1, solid_capstyle="round", zorder=4),
        )
        self.drawings["labels"] = PlacedLabels(ax)
        handles = [
            Line2D([], [], color=green, lw=width * 1.1),
            Line2D([], [], color=green, marker=">", ms=7, lw=width * 0.6),
        ]
        labels = [
            "last level $P_0^{(N-1)}P_1^{(N-1)}$: the tangent at $c(t)$",
            "arrow $c'(t)/N = P_1^{(N-1)} - P_0^{(N-1)}$",
        ]
        figure.legend(handles, labels, loc="outside lower left", ncols=2, fontsize="small")

    def compute(self, points, params):
        frame = super().compute(points, params)
        levels, n = frame.data["levels"], frame.curve.degree
        first, second = levels[-2]  # the last level but the point: two points
        cascade = n * (second - first)
        derivative = frame.data["velocity"]  # BezierCurve.derivative(t)
        reach = self.tangent_reach * (second - first)
        frame.data["tangent"] = np.array([first, second])
        frame.data["tangent_line"] = np.array([first - reach, second + reach])
        frame.readouts = {
            "degree N": n,
            "t": params["t"],
            "c(t)": levels[-1][0],
            "c'(t) = N (P_1^(N-1) - P_0^(N-1))": cascade,
            "c'(t)": derivative,  # BezierCurve.derivative(t)
            "|difference|": float(np.abs(cascade - derivative).max()),
            "c'(0) = N (P_1 - P_0)": frame.readouts["c'(0) = N (P_1 - P_0)"],
            "c'(1) = N (P_N - P_N-1)": frame.readouts["c'(1) = N (P_N - P_N-1)"],
            "weights B_i^N(t)": frame.readouts["weights B_i^N(t)"],
        }
        return frame

    def apply(self, frame):
        super().apply(frame)
        levels, shown = frame.data["levels"], frame.params["levels"]
        n = len(levels) - 1
        lines = self.drawings["levels"].lines
        for r, line in enumerate(lines, start=1):
            last = r == n - 1
            line.set_color(plotting.COLORS["tangent"] if last else self.level_colors[(r - 1) % 2])
        line, segment = self.drawings["tangent"].items
        set_line(line, frame.data["tangent_line"])
        set_line(segment, frame.data["tangent"])
        # c(t) first, then the control points, then the levels in order
        positions, strings, priority, colors = [levels[-1][0]], ["$c(t)$"], [0.0], [None]
        positions += list(levels[0])
        strings += [f"$P_{{{i}}}$" for i in range(n + 1)]
        priority += [1.0] * (n + 1)
        colors += [None] * (n + 1)
        level_colors = [line.get_color() for line in self.drawings["levels"].lines]
        each_point = n * (n + 1) // 2 + n + 1 <= self.max_point_labels
        for r in range(1, n) if shown else ():
            if each_point:
                positions += list(levels[r])
                strings += [f"$P_{{{i}}}^{{({r})}}$" for i in range(len(levels[r]))]
                priority += [1.0 + r] * len(levels[r])
                colors += [None] * len(levels[r])
            else:  # one label a level, at its first or last point, alternately
                positions.append(levels[r][0] if r % 2 else levels[r][-1])
                strings.append(f"level {r}")
                priority.append(1.0 + r)
                colors.append(level_colors[r - 1])
        order = np.argsort(priority, kind="stable")
        # the cascade's order (P_i before P_i^(r) before c(t)) for joined names
        cascade = [*range(1, len(strings)), 0]
        rank = np.empty(len(strings))
        rank[order] = np.arange(len(strings))
        labels = self.drawings["labels"]
        labels.markers = (
            self.drawings["points"].markers,
            *(self.drawings["levels"].lines if shown else ()),
            self.drawings["levels"].point,
        )
        velocity = frame.data["velocity"] / n  # the arrow: c'(t)/N, as drawn
        tip = levels[-1][0] + velocity
        labels.avoid = (
            self.drawings["curve"].line,
            self.drawings["points"].polygon,
            *(self.drawings["levels"].lines if shown else ()),
            *self.drawings["tangent"].items,
            np.array([levels[-1][0], tip]),
        )
        labels.update(  # the arrow's name last: it gives way to every point's
            [*(positions[i] for i in cascade), tip],
            [*(strings[i] for i in cascade), "$c'(t)/N$"],
            priority=[*(rank[i] for i in cascade), len(strings)],
            merge=[True] * len(strings) + [False],
            colors=[*(colors[i] for i in cascade), plotting.COLORS["tangent"]],
        )


def explore_bezier(points, t: float = 0.5, levels: bool = True, **options) -> DeCasteljauExplorer:
    """Lesson 03: drag the control points; ``t`` (or the play button) runs the cascade.

    Every level of de Casteljau's cascade is drawn and labelled (``P_i^(r)`` up to degree
    4, ``level r`` above; labels never overlap); click adds a control point (up to degree
    11), shift-click removes one.
    """
    return DeCasteljauExplorer(points, t=t, levels=levels, **options)


# --------------------------------------------------------------------------- 2. quadratic
#: The points of the quadratic figure, as labelled: c(t), the control points, level 1.
QUADRATIC_LABELS = ("$c(t)$", "$P_0$", "$P_1$", "$P_2$", "$P_0^{(1)}$", "$P_1^{(1)}$")


class QuadraticExplorer(Explorer):
    """Lesson 03 §2: the quadratic Bézier curve expanded by hand, live.

    Beside the figure (and only there: no second table of the same numbers below it):
    the two first-level lerps with their numbers, then
    ``c(t) = (1-t)² P_0 + 2t(1-t) P_1 + t² P_2`` with each weight's value, and the end
    tangents. The arrows are the end tangents at half length, ``c'(0)/2 = P_1 - P_0``
    leaving ``P_0`` and ``c'(1)/2 = P_2 - P_1`` arriving at ``P_2``: along the legs of the
    polygon, so the axes fit the points and the curve.
    """

    parameters = (_t_slider(0.3),)
    min_points = 3
    max_points = 3
    figsize = (6.0, 4.2)

    def __init__(self, points, **kwargs):
        self.expansion = ipywidgets.HTML()  # apply() fills it, from the first frame on
        self.expansion.add_class("splinelab-expansion")
        super().__init__(points, **kwargs)
        place_beside(self, self.expansion)

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("quadratic Bézier: two rounds of lerp")
        d = self._frame.data
        self.drawings = {
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, self._points),
            "level": ArtistGroup(
                plain_line(
                    ax,
                    "-o",
                    color=plotting.COLORS["levels"][0],
                    lw=plotting.mpl.rcParams["lines.linewidth"] * 0.6,
                    zorder=4,
                )
            ),
            "tangents": plotting.draw_vectors(ax, d["starts"], d["end_tangents"], scale=0.5),
            "cursor": plotting.draw_point(ax, d["position"]),
            "labels": PlacedLabels(ax),
        }

    def compute(self, points, params):
        t = params["t"]
        curve = BezierCurve(points)
        _, samples = plotting.sample_curve(curve, SAMPLES)
        levels = de_casteljau(points, t)
        weights = bernstein_basis(2, t)
        position = weights @ points
        end_tangents = np.array([2.0 * (points[1] - points[0]), 2.0 * (points[2] - points[1])])
        readouts = {
            "t": t,
            "P_0^(1) = (1-t) P_0 + t P_1": levels[1][0],
            "P_1^(1) = (1-t) P_1 + t P_2": levels[1][1],
            "weights (1-t)², 2t(1-t), t²": weights,
            "c(t)": position,
            "c'(0) = 2 (P_1 - P_0)": end_tangents[0],
            "c'(1) = 2 (P_2 - P_1)": end_tangents[1],
        }
        data = {
            "samples": samples,
            "points": points,
            "level": levels[1],
            "position": position,
            "weights": weights,
            "starts": points[:2],  # c'(0)/2 leaves P_0, c'(1)/2 arrives at P_2 from P_1
            "end_tangents": end_tangents,
        }
        return Frame(curve, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d, t = frame.data, frame.params["t"]
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        set_line(self.drawings["level"].items[0], d["level"])
        self.drawings["tangents"].update(d["starts"], d["end_tangents"])
        self.drawings["cursor"].update(d["position"])
        p = d["points"]
        labels = self.drawings["labels"]
        labels.markers = (
            self.drawings["points"].markers,
            self.drawings["level"].items[0],
            self.drawings["cursor"].marker,
        )
        labels.avoid = (self.drawings["curve"].line, self.drawings["level"].items[0], p)
        along = 0.75 if t < 0.5 else 0.25  # along the arrows, away from P_0^(1), P_1^(1)
        labels.update(
            [
                d["position"],
                *p,
                *d["level"],
                p[0] + along * (p[1] - p[0]),
                p[1] + along * (p[2] - p[1]),
            ],
            [*QUADRATIC_LABELS, "$c'(0)/2$", "$c'(1)/2$"],
            merge=[True] * 6 + [False] * 2,
            colors=[None] * 6 + [plotting.COLORS["tangent"]] * 2,
        )
        self.expansion.value = self._expansion_html(d, t)

    show_readouts = False  # the expansion beside the figure shows every number, once

    @staticmethod
    def _expansion_html(d: dict, t: float) -> str:
        p = [_vector_html(x) for x in d["points"]]
        w = d["weights"]
        s, u = f"{t:.4g}", f"{1 - t:.4g}"
        names = [f"P<sub>{i}</sub>" for i in range(3)]
        rows = [
            (
                f"P<sub>0</sub><sup>(1)</sup> = (1−t) {names[0]} + t {names[1]}",
                f"{u}·{p[0]} + {s}·{p[1]}",
                d["level"][0],
            ),
            (
                f"P<sub>1</sub><sup>(1)</sup> = (1−t) {names[1]} + t {names[2]}",
                f"{u}·{p[1]} + {s}·{p[2]}",
                d["level"][1],
            ),
            (
                f"c(t) = (1−t)² {names[0]} + 2t(1−t) {names[1]} + t² {names[2]}",
                " + ".join(f"{weight:.4g}·{point}" for weight, point in zip(w, p, strict=True)),
                d["position"],
            ),
            (f"c′(0) = 2({names[1]} − {names[0]})", f"2·({p[1]} − {p[0]})", d["end_tangents"][0]),
            (f"c′(1) = 2({names[2]} − {names[1]})", f"2·({p[2]} − {p[1]})", d["end_tangents"][1]),
        ]
        body = "".join(
            f"<tr><td>{name}</td><td>= {numbers}</td><td>= <b>{_vector_html(value)}</b></td></tr>"
            for name, numbers, value in rows
        )
        weights = ", ".join(f"{x:.4g}" for x in w)
        return (
            f"<p>t = {s}; weights (1−t)², 2t(1−t), t² = {weights} (sum {w.sum():.4g})</p>"
            f'<table class="splinelab-expansion">{body}</table>'
            "<p>The arrows are c′(0)/2 = P<sub>1</sub> − P<sub>0</sub> and "
            "c′(1)/2 = P<sub>2</sub> − P<sub>1</sub>: half the end tangents, along the legs.</p>"
        )


def explore_quadratic(points, t: float = 0.3, **options) -> QuadraticExplorer:
    """Lesson 03 §2: three draggable points; the expansion beside the figure follows ``t``."""
    options.setdefault("editable", False)  # exactly three points
    return QuadraticExplorer(points, t=t, **options)


# --------------------------------------------------------------------------- 3. Bernstein
def _default_polygon(degree: int) -> np.ndarray:
    """An arch of ``degree + 1`` control points over ``x ∈ [0, 4]``."""
    s = np.linspace(0.0, 1.0, degree + 1)
    return np.column_stack([4.0 * s, 3.0 * np.sin(np.pi * s) + 0.5 * s])


class BernsteinExplorer(Explorer):
    """Lesson 03 §3: the Bernstein polynomials ``B_i^N``, their values at ``t`` as bars
    (which sum to 1), and a control polygon of ``N + 1`` points whose curve they blend.

    The ``degree`` slider sets ``N`` (1 … 8); each degree keeps its own dragged polygon
    (a new degree starts from an arch). Clicking adds a point, shift-click removes one:
    the degree follows. The halo around each control point grows with its weight.

    ``B_i^N`` keeps its colour (``plotting.BERNSTEIN_COLORS[i]``) when ``N`` changes, its
    bar wears it too, and a legend under the figure names the curves and the ``t``
    cursor, whose orange no curve uses.
    """

    parameters = (
        Slider("degree", 1, MAX_DEGREE, 1, 3, "degree N", integer=True),
        _t_slider(0.3),
    )
    min_points = 2
    max_points = MAX_DEGREE + 1
    figsize = (9.0, 4.1)  # inside the notebook's output area, beside its toolbar

    def __init__(self, points, **kwargs):
        self._polygons: dict[int, np.ndarray] = {}
        super().__init__(points, **kwargs)
        self._polygons[self._params["degree"]] = self._points.copy()

    def resolve(self, points, params):
        n = points.shape[0]
        if n != params["degree"] + 1:
            if params["degree"] != self._params["degree"]:  # the slider moved: new polygon
                points = self._polygons.get(params["degree"])
                if points is None:
                    points = _default_polygon(params["degree"])
            else:  # a point was added or removed: the degree follows
                params = {**params, "degree": n - 1}
        return points, params

    def committed(self, frame):
        self._polygons[frame.params["degree"]] = frame.points.copy()

    def build(self, figure):
        ax, basis, bars = figure.subplots(1, 3, width_ratios=(3, 3, 2))
        ax.set_title("$c(t) = \\sum_i B_i^N(t)\\,P_i$")
        basis.set_title("Bernstein polynomials $B_i^N(t)$")
        bars.set_title("weights at $t$")
        d = self._frame.data
        halo = ax.scatter(
            d["points"][:, 0],
            d["points"][:, 1],
            s=d["sizes"],
            color=plotting.COLORS["cursor"],
            alpha=0.35,
            zorder=1,
            linewidths=0,
        )
        container = bars.bar(
            np.arange(MAX_DEGREE + 1), np.zeros(MAX_DEGREE + 1), color="#7F7F7F", zorder=3
        )
        bars.set_ylim(0.0, 1.05)
        bars.set_xlabel("$i$")
        total = bars.text(0.97, 0.95, "", transform=bars.transAxes, ha="right", va="top")
        self._bars_degree = -1
        self.legend = None  # apply() makes it, and again for every new degree
        self.drawings = {
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, d["points"]),
            "halo": ArtistGroup(halo),
            "cursor": plotting.draw_point(ax, d["position"]),
            "bernstein": plotting.draw_bernstein(
                basis, d["points"].shape[0] - 1, self._params["t"]
            ),
            "bars": ArtistGroup(*container.patches, total),
        }

    def compute(self, points, params):
        n, t = points.shape[0] - 1, params["t"]
        curve = BezierCurve(points)
        _, samples = plotting.sample_curve(curve, SAMPLES)
        weights = bernstein_basis(n, t)
        position = weights @ points
        readouts = {
            "degree N": n,
            "t": t,
            "weights B_i^N(t)": weights,
            "sum of weights": float(weights.sum()),
            "c(t) = Σ B_i^N(t) P_i": position,
        }
        data = {
            "samples": samples,
            "points": points,
            "weights": weights,
            "sizes": 60.0 + 1400.0 * weights,
            "position": position,
        }
        return Frame(curve, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d, n = frame.data, frame.data["points"].shape[0] - 1
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        halo = self.drawings["halo"].items[0]
        halo.set_offsets(d["points"])
        halo.set_sizes(d["sizes"])
        self.drawings["cursor"].update(d["position"])
        basis = self.drawings["bernstein"]
        basis.update(n, frame.params["t"])
        *patches, total = self.drawings["bars"].items
        colors = [line.get_color() for line in basis.lines]
        for i, patch in enumerate(patches):
            patch.set_visible(i <= n)
            patch.set_height(float(d["weights"][i]) if i <= n else 0.0)
            if i <= n:
                patch.set_facecolor(colors[i])
        total.set_text(f"sum = {d['weights'].sum():.4g}")
        if n != self._bars_degree:
            bars = total.axes
            bars.set_xlim(-0.6, n + 0.6)
            bars.set_xticks(range(n + 1))
            self._bars_degree = n
            self._name_curves(basis, n)

    def _name_curves(self, basis, n: int) -> None:
        """The legend under the figure: ``B_0^N … B_N^N`` and the cursor, in one row."""
        if self.legend is not None:
            self.legend.remove()
        labels = [f"$B_{{{i}}}^{{{n}}}$" for i in range(n + 1)]
        self.legend = self.figure.legend(
            [*basis.lines, basis.cursor],
            [*labels, "$t$ (weights: the dots)"],
            loc="outside lower center",
            ncols=n + 2,
            fontsize="small",
            frameon=False,
            handlelength=1.5,
            columnspacing=1.2,
        )


def explore_bernstein(degree: int = 3, t: float = 0.3, points=None, **options):
    """Lesson 03 §3: the Bernstein basis of degree ``degree`` with a cursor at ``t``.

    The bars are the weights ``B_i^N(t)``, which always sum to 1; the left panel blends a
    control polygon with them (``points``: ``degree + 1`` points, default an arch).
    """
    degree = as_int(degree, "degree", minimum=1)
    if degree > MAX_DEGREE:
        raise ValueError(f"degree must be in [1, {MAX_DEGREE}], got {degree}")
    if points is None:
        points = _default_polygon(degree)
    elif np.shape(points)[:1] != (degree + 1,):
        raise ValueError(
            f"points must hold degree + 1 = {degree + 1} control points for degree {degree}, "
            f"got shape {np.shape(points)}"
        )
    return BernsteinExplorer(points, degree=degree, t=t, **options)


# --------------------------------------------------------------------------- 4. hodograph
class HodographExplorer(Explorer):
    """Lesson 03 §4: the curve with its end tangents and ``c'(t)``, and beside it the
    hodograph: the Bézier curve of degree ``N - 1`` with control points
    ``N (P_{i+1} - P_i)``, drawn from the origin, with the point ``c'(t)`` on it.

    On the curve the arrows are drawn at ``1/N`` of their length (the end tangents then
    span the first and last legs); in the hodograph panel ``c'(t)`` is at full length.
    """

    parameters = (_t_slider(0.5),)
    min_points = 2
    max_points = MAX_DEGREE + 1

    def build(self, figure):
        ax, panel = figure.subplots(1, 2)
        ax.set_title("curve; arrows $c'/N$")
        panel.set_title("hodograph $c'(t)$ from the origin")
        panel.axhline(0.0, color="#7F7F7F", lw=0.8)
        panel.axvline(0.0, color="#7F7F7F", lw=0.8)
        d, curve = self._frame.data, self._frame.curve
        scale = 1.0 / curve.degree
        self.drawings = {
            "curve": plotting.draw_curve(ax, curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, d["points"]),
            "ends": plotting.draw_vectors(ax, d["ends"], d["end_tangents"], scale=scale),
            "velocity": plotting.draw_vectors(
                ax, d["position"], d["velocity"], scale=scale, color=plotting.COLORS["cursor"]
            ),
            "cursor": plotting.draw_point(ax, d["position"]),
            "hodograph": plotting.draw_curve(panel, curve.hodograph(), SAMPLES),
            "hodograph points": plotting.draw_control_polygon(
                panel, d["hodograph_points"], color=plotting.COLORS["tangent"]
            ),
            "arrow": plotting.draw_vectors(
                panel, np.zeros(2), d["velocity"], color=plotting.COLORS["cursor"]
            ),
            "derivative": plotting.draw_point(panel, d["velocity"]),
        }

    def compute(self, points, params):
        t = params["t"]
        curve = BezierCurve(points)
        n = curve.degree
        hodograph = curve.hodograph()
        _, samples = plotting.sample_curve(curve, SAMPLES)
        _, velocities = plotting.sample_curve(hodograph, SAMPLES)
        position, velocity = curve(t), curve.derivative(t)
        end_tangents = np.array([n * (points[1] - points[0]), n * (points[-1] - points[-2])])
        readouts = {
            "degree N": n,
            "t": t,
            "c(t)": position,
            "c'(t)": velocity,
            "c'(0) = N (P_1 - P_0)": end_tangents[0],
            "c'(1) = N (P_N - P_N-1)": end_tangents[1],
            "hodograph: degree": hodograph.degree,
            "hodograph: control points N (P_i+1 - P_i)": hodograph.control_points,
        }
        data = {
            "samples": samples,
            "points": points,
            "ends": points[[0, -1]],
            "end_tangents": end_tangents,
            "position": position,
            "velocity": velocity,
            "hodograph_points": hodograph.control_points,
            "velocities": velocities,
        }
        # the arrows' tips in view too: c'(1)/N points out of the curve, past P_N
        tips = np.vstack([points[[0, -1]] + end_tangents / n, position + velocity / n])
        return Frame(curve, data, extent_of(points, samples, tips), readouts)

    def apply(self, frame):
        d, curve = frame.data, frame.curve
        scale = 1.0 / curve.degree
        self.drawings["curve"].update(curve)
        self.drawings["points"].update(d["points"])
        for name, origins, vectors in (
            ("ends", d["ends"], d["end_tangents"]),
            ("velocity", d["position"], d["velocity"]),
        ):
            self.drawings[name].scale = scale
            self.drawings[name].update(origins, vectors)
        self.drawings["cursor"].update(d["position"])
        self.drawings["hodograph"].update(curve.hodograph())
        self.drawings["hodograph points"].update(d["hodograph_points"])
        self.drawings["arrow"].update(np.zeros(2), d["velocity"])
        self.drawings["derivative"].update(d["velocity"])
        if not self.dragging:  # fixed limits during a drag keep the blit background valid
            box = np.vstack([d["hodograph_points"], d["velocities"], np.zeros((1, 2))])
            _fit_equal(self.figure.axes[1], box)


def explore_hodograph(points, t: float = 0.5, **options) -> HodographExplorer:
    """Lesson 03 §4: drag the points; compare the arrow ``c'(t)`` with the hodograph."""
    return HodographExplorer(points, t=t, **options)


# --------------------------------------------------------------------------- 5. affine
def affine_map(angle: float, scale_x: float, scale_y: float, shear: float) -> np.ndarray:
    """``A = R(angle) · [[1, shear], [0, 1]] · diag(scale_x, scale_y)`` (angle in degrees)."""
    a = np.radians(angle)
    rotation = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    return rotation @ np.array([[1.0, shear], [0.0, 1.0]]) @ np.diag([scale_x, scale_y])


class AffineExplorer(Explorer):
    """Lesson 03 §5: affine invariance, demonstrated.

    ``x ↦ A x + b`` with ``A`` from the rotation, scale and shear sliders and
    ``b = (tx, ty)``. The solid curve is built from the transformed control points; the
    dots on it are the original curve's points, transformed. The readout is the largest
    distance between the two (rounding only).
    """

    parameters = (
        Slider("angle", -180.0, 180.0, 5.0, 30.0, "rotate °"),
        Slider("scale_x", 0.25, 2.5, 0.05, 1.0, "scale x"),
        Slider("scale_y", 0.25, 2.5, 0.05, 1.0, "scale y"),
        Slider("shear", -1.0, 1.0, 0.05, 0.3, "shear"),
        Slider("tx", -8.0, 8.0, 0.1, 5.0, "move x"),
        Slider("ty", -8.0, 8.0, 0.1, 0.0, "move y"),
    )
    min_points = 2
    max_points = MAX_DEGREE + 1
    figsize = (8.0, 5.0)
    #: Every how many samples of the original curve a transformed dot is drawn.
    dot_every = 8

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("curve of $AP + b$ (line) and $A\\,c(t) + b$ (dots)")
        d = self._frame.data
        self.drawings = {
            "original": plotting.draw_curve(
                ax, BezierCurve(d["points"]), SAMPLES, color="#7F7F7F", alpha=0.7
            ),
            "points": plotting.draw_control_polygon(ax, d["points"]),
            "moved points": plotting.draw_control_polygon(
                ax, d["moved_points"], color=plotting.COLORS["tangent"]
            ),
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES),
            "dots": ArtistGroup(
                plain_line(
                    ax,
                    "o",
                    color=plotting.COLORS["cursor"],
                    mec="black",
                    mew=0.6,
                    ms=plotting.mpl.rcParams["lines.markersize"] * 0.8,
                    zorder=6,
                )
            ),
        }

    def compute(self, points, params):
        matrix = affine_map(params["angle"], params["scale_x"], params["scale_y"], params["shear"])
        offset = np.array([params["tx"], params["ty"]])
        original = BezierCurve(points)
        moved_points = points @ matrix.T + offset
        curve = BezierCurve(moved_points)
        grid, samples = plotting.sample_curve(original, SAMPLES)
        mapped = samples @ matrix.T + offset
        difference = float(np.abs(curve(grid) - mapped).max())
        readouts = {
            "A": matrix,
            "b": offset,
            "max |curve(AP + b) - (A c + b)|": difference,
            "relative to the size": difference / drawing_scale(moved_points),
        }
        data = {
            "points": points,
            "moved_points": moved_points,
            "samples": samples,
            "dots": mapped[:: self.dot_every],
        }
        return Frame(curve, data, extent_of(points, samples, moved_points, mapped), readouts)

    def apply(self, frame):
        d = frame.data
        self.drawings["original"].update(BezierCurve(d["points"]))
        self.drawings["points"].update(d["points"])
        self.drawings["moved points"].update(d["moved_points"])
        self.drawings["curve"].update(frame.curve)
        set_line(self.drawings["dots"].items[0], d["dots"])


def explore_affine(points, **options) -> AffineExplorer:
    """Lesson 03 §5: move the sliders; transformed curve and transformed points coincide.

    ``options`` may set the initial ``angle``, ``scale_x``, ``scale_y``, ``shear``,
    ``tx``, ``ty`` and those of :class:`Explorer`.
    """
    return AffineExplorer(points, **options)


# --------------------------------------------------------------------------- 6. variation
def _insertion_index(points: np.ndarray, xy: np.ndarray) -> int:
    """Where ``xy`` lengthens the polygon least (as :class:`Explorer` does)."""
    costs = [np.linalg.norm(xy - points[0])]
    legs = np.linalg.norm(np.diff(points, axis=0), axis=1)
    detour = np.linalg.norm(points[:-1] - xy, axis=1) + np.linalg.norm(points[1:] - xy, axis=1)
    costs.extend(detour - legs)
    costs.append(np.linalg.norm(xy - points[-1]))
    return int(np.argmin(costs))


class VariationExplorer(Explorer):
    """Lesson 03 §5: variation diminishing. A line (drag its two grey handles) crosses the
    curve no more often than the control polygon; both counts are shown.

    ``points`` of the explorer are the control points followed by the two handles
    (``control_points`` and ``handles`` give them apart); clicks add control points.
    """

    parameters = ()
    min_points = 4  # 2 control points + 2 handles
    max_points = MAX_DEGREE + 3
    figsize = (8.0, 5.0)
    #: Samples of the curve for counting crossings (sign changes between samples).
    crossing_samples = 1024

    @property
    def control_points(self) -> np.ndarray:
        return self._points[:-2].copy()

    @property
    def handles(self) -> np.ndarray:
        return self._points[-2:].copy()

    def needs(self, params):
        return "VariationExplorer (2 control points and the line's 2 handles)"

    def add_point(self, xy, index=None) -> bool:
        """Insert a control point (never among the handles)."""
        xy = as_vector(xy, "xy", 2)
        control = self._points[:-2]
        if index is None:
            index = _insertion_index(control, xy)
        index = as_int(index, "index")
        if not 0 <= index <= control.shape[0]:
            raise ValueError(f"index must be in [0, {control.shape[0]}], got {index}")
        return super().add_point(xy, index)

    def removal_message(self, i, params):
        if i >= self._points.shape[0] - 2:  # control points go, the line's handles stay
            return "The line's two handles cannot be removed; drag them instead."
        return None

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("a line crosses the curve at most as often as the polygon")
        d = self._frame.data
        self.drawings = {
            "line": ArtistGroup(plain_line(ax, "-", color="#7F7F7F", lw=1.5, zorder=2)),
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, d["points"]),
            "handles": ArtistGroup(
                plain_line(ax, "s", color="#555555", ms=9, mec="white", zorder=5),
                plain_line(ax, "x", color=plotting.COLORS["curve"], ms=10, mew=2.5, zorder=6),
                plain_line(ax, "+", color=plotting.COLORS["points"], ms=12, mew=2.5, zorder=6),
                ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", zorder=8),
            ),
        }
        self.drawings["points"].polygon.set_linestyle("-")  # the polygon's crossings count

    def compute(self, points, params):
        control, handles = points[:-2], points[-2:]
        curve = BezierCurve(control)
        _, samples = plotting.sample_curve(curve, SAMPLES)
        dense = curve(np.linspace(0.0, 1.0, self.crossing_samples))
        a, b = handles
        warnings = []
        on_curve, curve_points = line_crossings(dense, a, b)
        on_polygon, polygon_points = line_crossings(control, a, b)
        direction = b - a
        length = float(np.hypot(*direction))
        if not length > 1e-12 * drawing_scale(handles):
            warnings.append("The line's two handles coincide: drag one away to make a line.")
            line = handles
        else:
            reach = 4.0 * (float(np.hypot(*np.ptp(np.vstack([points, samples]), axis=0))) + length)
            line = np.array([a - reach * direction / length, a + reach * direction / length])
        readouts = {
            "crossings: curve": on_curve,
            "crossings: control polygon": on_polygon,
            "curve ≤ polygon": on_curve <= on_polygon,
            "degree N": curve.degree,
        }
        data = {
            "samples": samples,
            "points": control,
            "handles": handles,
            "line": line,
            "curve_crossings": curve_points,
            "polygon_crossings": polygon_points,
        }
        frame = Frame(curve, data, extent_of(points, samples), readouts, warnings)
        return frame

    def apply(self, frame):
        d = frame.data
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        line_artist = self.drawings["line"].items[0]
        set_line(line_artist, d["line"])
        handles, on_curve, on_polygon, text = self.drawings["handles"].items
        set_line(handles, d["handles"])
        set_line(on_curve, d["curve_crossings"])
        set_line(on_polygon, d["polygon_crossings"])
        r = frame.readouts
        text.set_text(
            f"crossings: curve {r['crossings: curve']}  ·  "
            f"polygon {r['crossings: control polygon']}"
        )


def explore_variation(points, line=None, **options) -> VariationExplorer:
    """Lesson 03 §5: drag the grey handles of the line; compare the two crossing counts.

    ``line``: the two handle points (default: a horizontal line at the mean height).
    """
    from .._validation import as_points

    control = as_points(points, minimum=2, needs="explore_variation")
    if line is None:
        low, high = control.min(axis=0), control.max(axis=0)
        y = float(control[:, 1].mean())
        line = [[low[0], y], [high[0], y]]
    line = as_points(line, "line", minimum=2, needs="explore_variation")
    if line.shape[0] != 2:
        raise ValueError(f"line must be two handle points, shape (2, 2), got {line.shape}")
    if control.shape[1] != line.shape[1]:
        raise ValueError(
            f"line must have the points' dimension {control.shape[1]}, got {line.shape[1]}"
        )
    return VariationExplorer(np.vstack([control, line]), **options)


# --------------------------------------------------------------------------- 7. hull
def _evenly_spaced(points: np.ndarray) -> np.ndarray:
    s = np.linspace(0.0, 1.0, points.shape[0])[:, None]
    return (1.0 - s) * points[0] + s * points[-1]


class HullExplorer(Explorer):
    """Lesson 03 §5: the curve inside the convex hull (shaded) of its control points, and
    linear precision: ``collinear`` snaps the points evenly onto the line ``P_0 P_N``,
    and the curve becomes that line at constant speed (the dots are equal steps in ``t``).

    Switching ``collinear`` off brings the points back to where they were; dragging,
    adding or removing a point switches it off too (the points stay where they are).
    """

    parameters = (Toggle("collinear", False, "collinear, evenly spaced"),)
    min_points = 2
    max_points = MAX_DEGREE + 1
    figsize = (8.0, 5.0)
    #: Dots at equal steps of t.
    ticks = 21
    #: Outside the hull by at most this (relative to the size) counts as inside.
    tolerance = 1e-9

    def __init__(self, points, **kwargs):
        self._loose = None
        if kwargs.get("collinear"):
            self._loose = np.array(points, dtype=float)
            points = _evenly_spaced(self._loose)
        super().__init__(points, **kwargs)

    def resolve(self, points, params):
        # Only a change of the toggle itself (the same points) snaps or restores.
        unmoved = points.shape == self._points.shape and np.array_equal(points, self._points)
        if unmoved and params["collinear"] != self._params["collinear"]:
            if params["collinear"]:
                self._loose = points.copy()
                points = _evenly_spaced(points)
            elif self._loose is not None and self._loose.shape == points.shape:
                points = self._loose
        elif params["collinear"] and not self.is_evenly_spaced(points):
            # a point was dragged, added or removed: the points are no longer collinear
            params = {**params, "collinear": False}
            self._loose = None  # unticked by the drag: nothing to bring back
        return points, params

    def is_evenly_spaced(self, points) -> bool:
        """Whether ``points`` lie evenly spaced on a line (to ``tolerance``)."""
        size = drawing_scale(points - points.mean(axis=0))
        return bool(np.abs(points - _evenly_spaced(points)).max() <= self.tolerance * size)

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("convex hull of the control points")
        d = self._frame.data
        patch = Polygon(
            d["hull"], closed=True, color=plotting.PALETTE["sky_blue"], alpha=0.25, zorder=1
        )
        ax.add_patch(patch)
        self.drawings = {
            "hull": ArtistGroup(patch),
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, d["points"]),
            "ticks": ArtistGroup(
                plain_line(
                    ax, "o", color=plotting.COLORS["cursor"], mec="black", mew=0.6, ms=5, zorder=6
                )
            ),
        }

    def compute(self, points, params):
        curve = BezierCurve(points)
        _, samples = plotting.sample_curve(curve, SAMPLES)
        hull = convex_hull(points)
        size = drawing_scale(points - points.mean(axis=0))
        outside = distance_outside(samples, hull)
        speed = np.hypot(*curve.derivative(np.linspace(0.0, 1.0, SAMPLES)).T)
        even = self.is_evenly_spaced(points)
        readouts = {
            "curve inside the hull": outside <= self.tolerance * size,
            "max distance outside the hull": outside,
            "hull vertices": hull.shape[0],
            "evenly spaced on a line": bool(even),
            "speed |c'(t)|: min": float(speed.min()),
            "speed |c'(t)|: max": float(speed.max()),
        }
        data = {
            "samples": samples,
            "points": points,
            "hull": hull,
            "ticks": curve(np.linspace(0.0, 1.0, self.ticks)),
        }
        return Frame(curve, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d = frame.data
        self.drawings["hull"].items[0].set_xy(d["hull"])
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        set_line(self.drawings["ticks"].items[0], d["ticks"])


def explore_hull(points, collinear: bool = False, **options) -> HullExplorer:
    """Lesson 03 §5: the shaded convex hull holds the curve; toggle ``collinear``."""
    return HullExplorer(points, collinear=collinear, **options)


# --------------------------------------------------------------------------- 8. subdivision
#: The de Casteljau levels of the subdivision figure, all in one colour.
LEVELS_COLOR = plotting.COLORS["levels"][0]


class SubdivisionExplorer(Explorer):
    """Lesson 03 §6: subdivision at ``t`` (the two halves' polygons in two colours, built
    from the de Casteljau points), repeated ``depth`` times so the polygons close in on
    the curve; and ``elevate`` extra degrees: a longer polygon of the same curve.

    A legend names the colours; the line beside the sliders says what ``depth`` does and
    how many pieces and control points there are. The pieces trace the curve exactly;
    what converges is their control polygons: the readout is the largest distance of a
    piece's polygon from its piece (:func:`~splinelab.bezier.polygon_distances`), and by
    how much it shrank from one halving less (about 4: the distance goes as the square
    of the pieces' length). For a straight curve it is 0 from the start ("—").
    """

    parameters = (
        _t_slider(0.5),
        Slider("depth", 0, 5, 1, 0, "depth", integer=True),
        Slider("elevate", 0, 5, 1, 0, "elevate", integer=True),
    )
    min_points = 2
    max_points = MAX_DEGREE + 1
    #: Samples of ``polygon_distances`` (a drag at depth 5 measures 96 pieces a frame).
    distance_samples = 32

    def __init__(self, points, **kwargs):
        self.explanation = ipywidgets.HTML()  # apply() fills it, from the first frame on
        self.explanation.add_class("splinelab-explanation")
        super().__init__(points, **kwargs)
        _add_controls(self, self.explanation)

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("subdivision and degree elevation")
        d = self._frame.data
        colors = (plotting.PALETTE["vermillion"], plotting.PALETTE["bluish_green"])
        pieces = LineCollection([], linewidths=1.5, zorder=3, alpha=0.9)
        ax.add_collection(pieces, autolim=False)
        self._side_colors = colors
        self.drawings = {
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES, lw=4.0, alpha=0.35),
            "points": plotting.draw_control_polygon(ax, d["points"]),
            "levels": plotting.draw_de_casteljau(ax, d["levels"]),
            "pieces": ArtistGroup(
                pieces,
                plain_line(ax, "o", color=colors[0], ms=4, zorder=4),
                plain_line(ax, "o", color=colors[1], ms=4, zorder=4),
            ),
            "elevated": ArtistGroup(
                plain_line(
                    ax,
                    "-s",
                    color=plotting.PALETTE["reddish_purple"],
                    lw=1.0,
                    ms=5,
                    zorder=4,
                    alpha=0.8,
                )
            ),
        }
        self._legend(ax)

    def _legend(self, ax) -> None:
        """What each colour is, outside the axes on the right (it never covers the curve)."""
        left, right = self._side_colors
        handles = [
            Line2D([], [], color=plotting.COLORS["curve"], lw=4.0, alpha=0.35),
            Line2D([], [], color=plotting.COLORS["polygon"], ls="--", marker="o",
                   mfc=plotting.COLORS["points"], mec="white"),
            Line2D([], [], color=LEVELS_COLOR, marker="o", ms=4, lw=1.0),
            Line2D([], [], color=left, marker="o", ms=4, lw=1.5),
            Line2D([], [], color=right, marker="o", ms=4, lw=1.5),
            Line2D([], [], color=plotting.PALETTE["reddish_purple"], marker="s", ms=5, lw=1.0),
        ]  # fmt: skip
        labels = [
            "the curve",
            "control polygon",
            "levels at t",
            "pieces of [0, t]",
            "pieces of [t, 1]",
            "elevated polygon",
        ]
        ax.legend(
            handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small",
            borderaxespad=0.0,
        )  # fmt: skip

    def compute(self, points, params):
        t, depth, extra = params["t"], params["depth"], params["elevate"]
        curve = BezierCurve(points)
        _, samples = plotting.sample_curve(curve, SAMPLES)
        pieces = subdivide(curve, t, depth)
        # what converges: the pieces' polygons to the curve (the pieces are the curve)
        where = self.distance_samples
        polygons = [p.control_points for p, *_ in pieces]
        distance = float(polygon_distances(polygons, where).max())
        coarser = [(curve,)] if depth == 0 else subdivide(curve, t, depth - 1)
        before = float(polygon_distances([p.control_points for p, *_ in coarser], where).max())
        elevated = curve
        for _ in range(extra):
            elevated = elevated.elevate()
        grid = np.linspace(0.0, 1.0, SAMPLES)
        elevation_gap = float(np.abs(elevated(grid) - curve(grid)).max())
        polygons = np.array([piece.control_points for piece, *_ in pieces])
        sides = np.array([side for *_, side in pieces])
        readouts = {
            "split at t": t,
            "pieces": len(pieces),
            "control points of the pieces": int(polygons.shape[0] * polygons.shape[1]),
            "control polygons ↔ curve: max distance": distance,
            "divided by, from one halving less": (
                before / distance if distance > 1e-12 * drawing_scale(points) else "—"
            ),
            "degree after elevation": elevated.degree,
            "control points after elevation": elevated.degree + 1,
            "max distance elevated ↔ curve": elevation_gap,
        }
        data = {
            "samples": samples,
            "points": points,
            "levels": de_casteljau(points, t),
            "polygons": polygons,
            "sides": sides,
            "elevated": elevated.control_points,
        }
        return Frame(curve, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d = frame.data
        self.explanation.value = self._explanation_html(frame)
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self.drawings["levels"].update(d["levels"])
        for line in self.drawings["levels"].lines:  # one colour: the pieces have theirs
            line.set_color(LEVELS_COLOR)
        lines, left, right = self.drawings["pieces"].items
        lines.set_segments(list(d["polygons"]))
        lines.set_color([self._side_colors[side] for side in d["sides"]])
        set_line(left, d["polygons"][d["sides"] == 0])
        set_line(right, d["polygons"][d["sides"] == 1])
        elevated = self.drawings["elevated"].items[0]
        set_line(elevated, d["elevated"])
        elevated.set_visible(frame.params["elevate"] > 0)

    @staticmethod
    def _explanation_html(frame) -> str:
        depth, r = frame.params["depth"], frame.readouts
        halved = (
            "not halved further"
            if depth == 0
            else f"each part halved {depth} time{'s' if depth > 1 else ''} more (at u = 1/2)"
        )
        return (
            f"<b>depth {depth}</b>: split at t, {halved}: "
            f"{r['pieces']} pieces of degree {frame.curve.degree}, "
            f"{r['control points of the pieces']} control points in all"
        )


def explore_subdivision(
    points, t: float = 0.5, depth: int = 0, elevate: int = 0, **options
) -> SubdivisionExplorer:
    """Lesson 03 §6: split at ``t``, subdivide ``depth`` times more, elevate the degree."""
    return SubdivisionExplorer(points, t=t, depth=depth, elevate=elevate, **options)
