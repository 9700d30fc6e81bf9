"""Lesson 00's explorers: interpolation vs approximation, extrapolation, global shape,
local vs global control, continuity at a join.

Each ``explore_*`` function returns an :class:`~splinelab.widgets.Explorer`; put it last
in a cell to show it. The draggable points live in the first (left or top) axes; other
panels mirror them.
"""

from __future__ import annotations

import matplotlib as mpl
import numpy as np

from .. import plotting
from ..bezier import BezierCurve, match_curvature
from ..cardinal import catmull_rom
from ..curve import PiecewisePolynomial
from ..geometry import arc_length, continuity, curvature, self_crossings
from ..plotting import COLORS, PALETTE
from ..polynomial import interpolate_polynomial
from ._controls import Choice, Slider, Toggle
from ._explorer import Explorer, Frame
from ._lessons_base import (
    SAMPLES,
    PointLabels,
    distance_to_polyline,
    draw_line,
    draw_segments,
    extent_of,
    fit_panel,
    legend_below,
    legend_beside,
    line_width,
    moved_segments,
)

__all__ = [
    "FitExplorer",
    "ExtrapolationExplorer",
    "ShapeExplorer",
    "ControlExplorer",
    "ContinuityExplorer",
    "PiecesExplorer",
    "explore_pieces",
    "explore_fit",
    "explore_extrapolation",
    "explore_shape",
    "explore_control",
    "explore_continuity",
    "FAMILIES",
    "CONTINUITY_MODES",
]

#: The curve families :func:`explore_control` can compare.
FAMILIES = ("polynomial", "cardinal", "bezier")
#: The families compared by default: global against local control.
DEFAULT_FAMILIES = ("polynomial", "cardinal")
#: The joins :func:`explore_continuity` can enforce.
CONTINUITY_MODES = ("C0", "G1", "C1", "G2", "C2")
#: A sample moved *visibly* when it moved by more than this share of the drawing's
#: diagonal (0.1 %, about a pixel of the figure).
MOVED_TOLERANCE = 1e-3
#: A sample moved at all when it moved by more than this share of the drawing's diagonal:
#: far above the rounding of the curves' evaluation (~1e-13), far below any real move.
ROUNDING_TOLERANCE = 1e-9


def _diagonal(extent: np.ndarray) -> float:
    return float(np.hypot(*np.ptp(extent, axis=0)))


# ====================================================================== explore_fit
class FitExplorer(Explorer):
    """Interpolation (Catmull-Rom) and approximation (Bézier) of the same points."""

    min_points = 2
    max_points = 12
    figsize = (9.4, 4.4)

    def build(self, figure):
        left, right = figure.subplots(1, 2, sharex=True, sharey=True)
        left.set_title("interpolation: Catmull-Rom\npasses through every point")
        right.set_title("approximation: Bézier\npasses through the end points only")
        frame = self._compute(self._points, self._params)
        curves = frame.curve
        self.drawings = {
            "interpolating": plotting.draw_curve(
                left, curves["catmull-rom"], SAMPLES, label="Catmull-Rom curve"
            ),
            "points": plotting.draw_control_polygon(left, self._points, polygon=False),
            "approximating": plotting.draw_curve(
                right, curves["bezier"], SAMPLES, label="Bézier curve"
            ),
            "control": plotting.draw_control_polygon(right, self._points),
        }
        self.drawings["points"].markers.set_label("points $P_i$ (drag)")
        self.drawings["control"].markers.set_label("the same points")
        self._gaps = draw_segments(right, PALETTE["vermillion"], linewidths=1.5, linestyles=":")
        (self._worst,) = right.plot(
            [], [], "o", mfc="none", mec=PALETTE["vermillion"], ms=14, mew=2, zorder=6,
            label="largest distance",
        )  # fmt: skip
        self.extra_artists = [self._gaps, self._worst]
        for ax in (left, right):
            ax.set_xlabel("$x$")
        legend_below(figure)  # outside the panels: it covers no point, however dragged
        left.set_ylabel("$y$")

    def compute(self, points, params):
        interpolating = catmull_rom(points, ends="duplicate")
        approximating = BezierCurve(points)
        _, inner = plotting.sample_curve(interpolating, SAMPLES)
        _, outer = plotting.sample_curve(approximating, SAMPLES)
        gap_in, _ = distance_to_polyline(points, inner)
        gap_out, nearest = distance_to_polyline(points, outer)
        worst = int(np.argmax(gap_out))
        readouts = {
            "max distance, Catmull-Rom": float(gap_in.max()),
            "max distance, Bézier": float(gap_out.max()),
            "point farthest from the Bézier curve": f"P_{worst}",
        }
        data = {
            "points": points,
            "catmull-rom": inner,
            "bezier": outer,
            "gaps": np.stack([points, nearest], axis=1),
            "worst": np.stack([points[worst], nearest[worst]]),
        }
        curves = {"catmull-rom": interpolating, "bezier": approximating}
        return Frame(curves, data, extent_of(points, inner, outer), readouts)

    def apply(self, frame):
        d = frame.data
        self.drawings["interpolating"].update(frame.curve["catmull-rom"])
        self.drawings["approximating"].update(frame.curve["bezier"])
        self.drawings["points"].update(d["points"])
        self.drawings["control"].update(d["points"])
        self._gaps.set_segments(d["gaps"])
        self._worst.set_data(d["worst"][1:, 0], d["worst"][1:, 1])


def explore_fit(points, **options) -> FitExplorer:
    """Lesson 00: the same points, interpolated (left) and approximated (right).

    Left: the Catmull-Rom spline with ``ends="duplicate"`` passes through every point.
    Right: the Bézier curve with the points as control points passes only through the
    first and the last; dotted lines join each point to the nearest point of the curve.
    Drag the points in the left panel (click to add one, shift-click to remove one).

    Readouts: ``"max distance, Catmull-Rom"`` and ``"max distance, Bézier"``, the largest
    distance of a point from the sampled curve (0 for an interpolating curve).
    """
    return FitExplorer(points, **options)


# ====================================================================== extrapolation
class ExtrapolationExplorer(Explorer):
    """The cubic through 4 points, continued past ``[0, 1]``."""

    parameters = (Slider("t", -0.5, 1.5, 0.05, 1.2, "t"),)
    min_points = 4
    max_points = 4
    figsize = (8.0, 5.0)
    domain = (-0.5, 1.5)

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("extrapolation: the cubic continued past its data")
        frame = self._compute(self._points, self._params)
        d = frame.data
        self.drawings = {
            "curve": plotting.draw_curve(
                ax, frame.curve, SAMPLES, label="interpolated, $0 \\leq t \\leq 1$"
            ),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
            "cursor": plotting.draw_point(ax, d["position"]),
            "labels": PointLabels(ax, 2),
        }
        style = {"color": COLORS["curve"], "lw": line_width(), "ls": "--"}
        (self._before,) = ax.plot([], [], **style, label="extrapolated, $t < 0$ or $t > 1$")
        (self._after,) = ax.plot([], [], **style)
        (self._ends,) = ax.plot(
            [], [], "s", ms=12, mfc="none", mec="black", mew=1.5, zorder=6,
            label="where the data ends",
        )  # fmt: skip
        self.drawings["points"].markers.set_label("points $P_i$ at $t_i = i/3$")
        self.drawings["cursor"].marker.set_label("$c(t)$")
        self.extra_artists = [self._before, self._after, self._ends]
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        legend = legend_beside(ax)
        # the legend's dot takes the colour of c(t): orange inside [0, 1], vermillion out
        texts = [text.get_text() for text in legend.get_texts()]
        self._cursor_key = legend.legend_handles[texts.index("$c(t)$")]

    def compute(self, points, params):
        curve = interpolate_polynomial(points, extrapolate=True)
        t = params["t"]
        low, high = self.domain
        before = curve(np.linspace(low, 0.0, SAMPLES // 2))
        after = curve(np.linspace(1.0, high, SAMPLES // 2))
        _, inside = plotting.sample_curve(curve, SAMPLES)
        position = curve(t)
        interpolating = 0.0 <= t <= 1.0
        readouts = {
            "t": t,
            "c(t)": position,
            "region": "interpolating" if interpolating else "extrapolating",
            "data range": "t in [0, 1]",
        }
        data = {
            "points": points,
            "inside": inside,
            "before": before,
            "after": after,
            "ends": curve(np.array([0.0, 1.0])),
            "position": position,
        }
        return Frame(curve, data, extent_of(points, inside, before, after), readouts)

    def apply(self, frame):
        d = frame.data
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self.drawings["cursor"].update(d["position"])
        inside = frame.readouts["region"] == "interpolating"
        color = COLORS["cursor"] if inside else PALETTE["vermillion"]
        self.drawings["cursor"].marker.set_color(color)
        self._cursor_key.set_color(color)
        self.drawings["labels"].update(d["ends"], ["$t = 0$", "$t = 1$"])
        self._before.set_data(d["before"][:, 0], d["before"][:, 1])
        self._after.set_data(d["after"][:, 0], d["after"][:, 1])
        self._ends.set_data(d["ends"][:, 0], d["ends"][:, 1])


def explore_extrapolation(points, t: float = 1.2, **options) -> ExtrapolationExplorer:
    """Lesson 00: the cubic through 4 points, drawn over ``t ∈ [-0.5, 1.5]``.

    Solid over the data's range ``[0, 1]``, dashed outside (extrapolated with the same
    polynomial); squares mark ``c(0)`` and ``c(1)``, where the data ends. The slider moves
    the dot ``c(t)``, orange while interpolating, vermillion while extrapolating.

    Readouts: ``"t"``, ``"c(t)"``, ``"region"`` (``"interpolating"`` for ``0 ≤ t ≤ 1``,
    else ``"extrapolating"``).
    """
    options.setdefault("editable", False)
    return ExtrapolationExplorer(points, t=t, **options)


# ====================================================================== explore_shape
class ShapeExplorer(Explorer):
    """Global properties of a Catmull-Rom curve: open or closed, crossings, length."""

    parameters = (Toggle("closed", False, "closed"),)
    min_points = 2
    max_points = 16
    figsize = (8.0, 5.0)

    def minimum_points(self, params):
        return 3 if params["closed"] else 2

    def needs(self, params):
        return "a closed ShapeExplorer" if params["closed"] else "ShapeExplorer"

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("global properties: open or closed, self-intersections, length")
        frame = self._compute(self._points, self._params)
        self.drawings = {
            "curve": plotting.draw_curve(ax, frame.curve, SAMPLES, label="Catmull-Rom curve"),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
        }
        self.drawings["points"].markers.set_label("points $P_i$ (drag)")
        (self._crossings,) = ax.plot(
            [], [], "X", color=PALETTE["reddish_purple"], ms=13, mec="black", mew=0.8, zorder=6,
            label="self-intersection",
        )  # fmt: skip
        (self._start,) = ax.plot(
            [], [], ">", color="black", ms=10, zorder=6, label="start, $t = 0$"
        )
        self.extra_artists = [self._crossings, self._start]
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        legend_beside(ax)

    def compute(self, points, params):
        closed = params["closed"]
        curve = catmull_rom(points, ends="duplicate", closed=closed)
        _, samples = plotting.sample_curve(curve, SAMPLES)
        crossings = self_crossings(samples, closed=closed)
        readouts = {
            "shape": "closed" if closed else "open",
            "self-intersections": int(crossings.shape[0]),
            "length": arc_length(curve),
        }
        data = {"points": points, "samples": samples, "crossings": crossings}
        return Frame(curve, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d = frame.data
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self._crossings.set_data(d["crossings"][:, 0], d["crossings"][:, 1])
        self._start.set_data(d["samples"][:1, 0], d["samples"][:1, 1])


def explore_shape(points, closed: bool = False, **options) -> ShapeExplorer:
    """Lesson 00: Catmull-Rom through the points (``ends="duplicate"``); ``closed`` wraps.

    Drag a point across the curve to make it cross itself: every crossing is marked with
    an X. Click to add a point, shift-click to remove one.

    Readouts: ``"shape"`` (``"open"`` / ``"closed"``), ``"self-intersections"`` (the
    crossings of non-neighbouring legs of the drawn polyline), ``"length"`` (``arc_length``).
    """
    return ShapeExplorer(points, closed=closed, **options)


# ====================================================================== explore_control
def _family_curve(family: str, points: np.ndarray):
    if family == "polynomial":
        return interpolate_polynomial(points)
    if family == "bezier":
        return BezierCurve(points)
    return catmull_rom(points, ends="duplicate")


_FAMILY_TITLES = {
    "polynomial": "one polynomial through all points",
    "cardinal": "Catmull-Rom spline",
    "bezier": "Bézier curve of the points",
}


class ControlExplorer(Explorer):
    """Local vs global control: what part of each curve moves when one point moves.

    The shading compares each curve with the curve *before the current drag began* (for
    ``move_point``: before that move). It stays after the release, until the next drag;
    ``reset()`` clears it. The light band is what moved beyond rounding, by more than
    :data:`ROUNDING_TOLERANCE` of the drawing's diagonal; the darker band inside it what
    moved *visibly*, by more than :data:`MOVED_TOLERANCE` of it; a readout gives each share.
    """

    min_points = 2
    max_points = 12
    figsize = (9.4, 4.4)

    def __init__(self, points, families=DEFAULT_FAMILIES, **options):
        self.families = families
        self._reference = None
        self._forget = False
        super().__init__(points, **options)

    def build(self, figure):
        axes = np.atleast_1d(figure.subplots(1, len(self.families), sharex=True, sharey=True))
        frame = self._compute(self._points, self._params)
        self.drawings = {}
        self.extra_artists = []
        self._shades, self._visible_shades, self._ghosts = {}, {}, {}
        for i, (ax, family) in enumerate(zip(axes, self.families, strict=True)):
            ax.set_title(_FAMILY_TITLES[family])
            (ghost,) = ax.plot(
                [], [], "--", color=COLORS["polygon"], lw=line_width(0.7), zorder=2,
                label="before the drag",
            )  # fmt: skip
            shade = draw_segments(
                ax, PALETTE["orange"], linewidths=line_width(6.0), alpha=0.22, zorder=2,
                capstyle="round", joinstyle="round", label="moved (beyond rounding)",
            )  # fmt: skip
            visible = draw_segments(
                ax, PALETTE["orange"], linewidths=line_width(3.0), alpha=0.6, zorder=2,
                capstyle="round", joinstyle="round", label="moved visibly (> 0.1 %)",
            )  # fmt: skip
            self.drawings[family] = plotting.draw_curve(
                ax, frame.curve[family], SAMPLES, label="curve"
            )
            self.drawings[f"points {i}"] = plotting.draw_control_polygon(
                ax, self._points, polygon=False
            )
            self._shades[family], self._ghosts[family] = shade, ghost
            self._visible_shades[family] = visible
            self.extra_artists += [ghost, shade, visible]
            ax.set_xlabel("$x$")
        axes[0].set_ylabel("$y$")
        self.drawings["points"] = self.drawings.pop("points 0")
        self.drawings["points"].markers.set_label("points (drag here)")
        legend_below(figure)  # the panels share their entries

    def _current_samples(self):
        """The samples a later state is compared with: the curve as it is now."""
        frame = getattr(self, "_frame", None)
        return None if frame is None else {f: frame.data[f] for f in self.families}

    def drag_started(self, i):
        self._reference = self._current_samples()  # a drag compares with where it began

    def resolve(self, points, params):
        if self._forget:
            self._forget = False
            self._reference = None
        elif not self.dragging:  # a scripted move compares with the curve before it
            same = points.shape == self._points.shape
            self._reference = self._current_samples() if same else None
        return points, params

    def reset(self):
        self._forget = True
        super().reset()

    def compute(self, points, params):
        curves, samples = {}, {}
        for family in self.families:
            curves[family] = _family_curve(family, points)
            samples[family] = plotting.sample_curve(curves[family], SAMPLES)[1]
        extent = extent_of(points, *samples.values())
        diagonal = _diagonal(extent)
        reference = self._reference
        data, readouts = {"points": points}, {}
        for family in self.families:
            before = samples[family]
            if reference is not None and reference[family].shape == before.shape:
                before = reference[family]
            shift = np.hypot(*(samples[family] - before).T)
            mask = shift > ROUNDING_TOLERANCE * diagonal
            visibly = shift > MOVED_TOLERANCE * diagonal
            data[family] = samples[family]
            data[f"{family} before"] = before
            data[f"{family} moved"] = moved_segments(samples[family], mask)
            data[f"{family} moved visibly"] = moved_segments(samples[family], visibly)
            readouts[f"share moved, {family}"] = float(mask.mean())
            readouts[f"share moved visibly, {family}"] = float(visibly.mean())
        return Frame(curves, data, extent, readouts)

    def apply(self, frame):
        d = frame.data
        for i, family in enumerate(self.families):
            self.drawings[family].update(frame.curve[family])
            key = "points" if i == 0 else f"points {i}"
            self.drawings[key].update(d["points"])
            self._shades[family].set_segments(d[f"{family} moved"])
            self._visible_shades[family].set_segments(d[f"{family} moved visibly"])
            moved = len(d[f"{family} moved"]) > 0
            ghost = self._ghosts[family]
            ghost.set_data(d[f"{family} before"][:, 0], d[f"{family} before"][:, 1])
            ghost.set_visible(moved)


def explore_control(points, families=DEFAULT_FAMILIES, **options) -> ControlExplorer:
    """Lesson 00 (and 02): drag one point and see which part of each curve moves.

    One panel per family, side by side, with the same points: ``"polynomial"`` is
    ``interpolate_polynomial(points)`` (global control: every sample moves),
    ``"cardinal"`` is ``catmull_rom(points, ends="duplicate")`` (local control: only the
    segments near the point), ``"bezier"`` is ``BezierCurve(points)`` (global control:
    everything but the two ends moves). Drag in the first panel. The light orange band is
    the part of the curve that moved at all compared with the curve before the drag began
    (dashed grey), the darker band the part that moved visibly; they stay after the release
    until the next drag, and ``reset()`` clears them.

    Readouts: ``"share moved, <family>"``, the fraction of the curve's samples that moved
    at all (beyond rounding: by more than ``ROUNDING_TOLERANCE`` = 1e-9 of the drawing's
    diagonal), and ``"share moved visibly, <family>"``, the fraction that moved by more
    than 0.1 % of it (``MOVED_TOLERANCE``). Points cannot be added unless ``editable=True``.
    """
    try:
        families = tuple(families)
    except TypeError:
        raise TypeError(f"families must be a tuple of names, got {families!r}") from None
    if not families or len(set(families)) != len(families) or set(families) - set(FAMILIES):
        raise ValueError(
            f"families must be distinct names among {FAMILIES}, e.g. ('polynomial',), "
            f"got {families!r}"
        )
    options.setdefault("editable", False)
    return ControlExplorer(points, families, **options)


# ====================================================================== continuity
#: Default control points: p_0 … p_3 of the left piece, then q_1, q_2, q_3 of the right.
CONTINUITY_POINTS = np.array(
    [[0.0, 0.0], [0.8, 1.6], [2.2, 2.0], [3.0, 1.2], [3.9, 0.3], [5.2, 0.2], [6.0, 1.4]]
)
_PIECE_COLORS = (PALETTE["blue"], PALETTE["reddish_purple"])


def constrain_join(points: np.ndarray, mode: str) -> tuple[np.ndarray, list]:
    """The 7 control points with the right piece's constrained ones set for ``mode``.

    ``points`` is ``p_0 … p_3, q_1, q_2, q_3`` (``q_0 = p_3`` is shared):

    * C0: the shared point only;
    * G1: ``q_1`` on the ray from ``p_2`` through ``p_3``, at its own distance from ``p_3``;
    * C1: ``q_1 = 2 p_3 - p_2`` (equal velocities ``3 (p_3 - p_2) = 3 (q_1 - q_0)``);
    * G2: ``q_1`` as in G1, and ``q_2`` on the line parallel to the tangent at the
      distance ``h = 1.5 κ |q_1 - q_0|²`` that gives the right piece the left one's
      curvature ``κ`` at the join (:func:`splinelab.bezier.match_curvature`), keeping its
      own position along the tangent;
    * C2: also ``q_2 = p_1 - 4 p_2 + 4 p_3`` (equal ``c'' = 6 (p_3 - 2 p_2 + p_1)``).

    Returns the points and the warnings (a direction that cannot be defined).
    """
    p = points.copy()
    p1, p2, p3 = p[1], p[2], p[3]
    notes = []
    if mode in ("C1", "C2"):
        p[4] = 2.0 * p3 - p2
    elif mode in ("G1", "G2"):
        leg = p3 - p2
        length = float(np.hypot(*leg))
        scale = max(1.0, float(np.abs(p).max()))
        if length > 1e-12 * scale:
            p[4] = p3 + float(np.hypot(*(p[4] - p3))) * leg / length
            if mode == "G2" and float(np.hypot(*(p[4] - p3))) > 1e-12 * scale:
                p[4:] = match_curvature(p[:4], p[3:])[1:]
            elif mode == "G2":
                notes.append("q_1 = q_0: the right piece has no tangent there, G^2 is undefined.")
        else:
            notes.append(
                f"p_2 = p_3: the left tangent at the join has no direction, "
                f"{mode[0]}^{mode[1]} is undefined."
            )
    if mode == "C2":
        p[5] = p1 - 4.0 * p2 + 4.0 * p3
    return p, notes


def _curvatures(curve, u: np.ndarray) -> np.ndarray:
    """``splinelab.curvature`` of a piece at ``u``; 0 where it has no velocity (no direction)."""
    speed = np.hypot(*curve.derivative(u).T)
    moving = speed > 1e-12 * max(1.0, float(np.abs(curve.control_points).max()))
    kappa = np.zeros_like(u)
    if moving.any():
        kappa[moving] = curvature(curve, u[moving])
    return kappa


class ContinuityExplorer(Explorer):
    """Two cubic Bézier pieces joined at ``p_3 = q_0`` with a chosen continuity."""

    min_points = 7
    max_points = 7
    figsize = (9.4, 6.0)

    def __init__(self, points, join: str = "G1", **options):
        # The lesson calls this choice "mode", like Explorer's display mode (the keyword
        # ``mode`` of the constructor), so its initial value goes in through the defaults.
        join = Choice("mode", CONTINUITY_MODES, "G1").validate(join)
        self.parameters = (Choice("mode", CONTINUITY_MODES, join, "join"),)
        super().__init__(points, **options)

    def prepare(self, points, params):
        return constrain_join(points, params["mode"])[0]

    def fixed_indices(self, params):
        return {"C1": (4,), "C2": (4, 5)}.get(params["mode"], ())

    def locked_message(self, i, params):
        if i == 4:
            rule, inputs = "q_1 = 2 p_3 - p_2 (equal velocities at the join)", "p_2 or p_3"
        else:
            rule, inputs = "q_2 = p_1 - 4 p_2 + 4 p_3 (equal c'' at the join)", "p_1, p_2 or p_3"
        return (
            f"{'q_1' if i == 4 else 'q_2'} is locked in {params['mode']} mode: {rule}. "
            f"Drag {inputs} to move it, or choose the join C0, G1 or G2 to drag it yourself."
        )

    def build(self, figure):
        grid = figure.add_gridspec(2, 3, height_ratios=(3, 2))
        ax = figure.add_subplot(grid[0, :])
        speed = figure.add_subplot(grid[1, 0])
        angle = figure.add_subplot(grid[1, 1], sharex=speed)
        bend = figure.add_subplot(grid[1, 2], sharex=speed)
        ax.set_title("two cubic Bézier pieces joined at $p_3 = q_0$")
        speed.set_title("speed $|c'(t)|$")
        angle.set_title("direction of travel (°)")
        bend.set_title("curvature $\\kappa(t)$")
        frame = self._compute(self._points, self._params)
        d = frame.data
        self.drawings = {}
        for name, color in zip(("left", "right"), _PIECE_COLORS, strict=True):
            self.drawings[name] = plotting.draw_curve(
                ax, frame.curve[name], SAMPLES // 2, color=color, label=f"{name} piece"
            )
            polygon = plotting.draw_control_polygon(ax, d[f"{name} control"])
            polygon.markers.set_visible(False)  # markers: free and fixed points, below
            self.drawings[f"{name} polygon"] = polygon
            self.drawings[f"{name} velocity"] = plotting.draw_vectors(
                ax, d["join"], d[f"{name} velocity"], scale=1.0 / 6.0, color=color
            )
            for panel, key in ((speed, "speed"), (angle, "angle"), (bend, "curvature")):
                self.drawings[f"{name} {key}"] = draw_line(panel, color=color, lw=line_width(0.8))
        self._guides = draw_segments(
            ax, COLORS["polygon"], linewidths=1.0, linestyles=":", zorder=1
        )
        self.extra_artists = [self._guides]
        self.drawings["join curvatures"] = draw_line(
            bend, "o", color="black", mfc="white", ms=6, mew=1.5, zorder=6
        )
        size = float(mpl.rcParams["lines.markersize"])
        self.drawings["points"] = draw_line(
            ax, "o", color=COLORS["points"], ms=size, mec="white", zorder=5,
            label="control points (drag)",
        )  # fmt: skip
        self.drawings["fixed"] = draw_line(
            ax, "s", mfc="white", mec=COLORS["points"], mew=2.0, ms=size, zorder=5,
            label="set by the join condition",
        )  # fmt: skip
        self.drawings["labels"] = PointLabels(ax, 7)
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        legend_beside(ax)
        for panel in (speed, angle, bend):
            panel.axvline(0.5, color=COLORS["polygon"], lw=1.0, ls=":", zorder=1)
            panel.set_xlabel("$t$ (join at 0.5)")
            panel.set_xlim(0.0, 1.0)
        bend.axhline(0.0, color=COLORS["polygon"], lw=0.8, zorder=1)

    def compute(self, points, params):
        p, notes = constrain_join(points, params["mode"])
        left_control = p[:4]
        right_control = np.vstack([p[3:4], p[4:]])
        left, right = BezierCurve(left_control), BezierCurve(right_control)
        whole = PiecewisePolynomial(np.stack([left.coefficients, right.coefficients], axis=1))
        u = np.linspace(0.0, 1.0, SAMPLES // 2 + 1)
        t = {"left": 0.5 * u, "right": 0.5 + 0.5 * u}
        velocity = {"left": 2.0 * left.derivative(u), "right": 2.0 * right.derivative(u)}  # dc/dt
        heading = np.degrees(
            np.unwrap(np.arctan2(*np.vstack([velocity["left"], velocity["right"]])[:, ::-1].T))
        )
        half = u.shape[0]
        join_left, join_right = velocity["left"][-1], velocity["right"][0]
        # the curvature does not depend on the parametrization: each piece's own u will do
        bends = {"left": _curvatures(left, u), "right": _curvatures(right, u)}
        measured = continuity(left, right)
        readouts = {
            "mode": params["mode"],
            "measured continuity": str(measured),
            "c'(0.5-), left": join_left,
            "c'(0.5+), right": join_right,
            "speeds |c'(0.5-)|, |c'(0.5+)|": np.hypot(*np.stack([join_left, join_right]).T),
            "curvatures κ(0.5-), κ(0.5+)": np.array([bends["left"][-1], bends["right"][0]]),
        }
        leg = p[4] - p[3]
        reach = float(np.hypot(*leg))
        tangent = leg / reach if reach > 0.0 else np.zeros(2)
        offset = p[5] - p[3]
        readouts["q_2's distance h from the tangent line"] = float(
            tangent[0] * offset[1] - tangent[1] * offset[0]
        )
        readouts["1.5 κ(0.5-) |q_1 - q_0|²"] = 1.5 * float(bends["left"][-1]) * reach**2
        if params["mode"] == "C0" and measured.geometric >= 1:
            notes.append(
                "C0 sets only the shared point, and q_1 still lies on the tangent line: "
                "drag q_1 off that line to see a kink."
            )
        data = {
            "points": p,
            "left control": left_control,
            "right control": right_control,
            "join": p[3],
            "left velocity": join_left,
            "right velocity": join_right,
            "join curvatures": np.array([[0.5, bends["left"][-1]], [0.5, bends["right"][0]]]),
        }
        for side in ("left", "right"):
            data[f"{side} speed"] = np.column_stack([t[side], np.hypot(*velocity[side].T)])
            data[f"{side} curvature"] = np.column_stack([t[side], bends[side]])
        data["left angle"] = np.column_stack([t["left"], heading[:half]])
        data["right angle"] = np.column_stack([t["right"], heading[half:]])
        # where q_1 (G1, G2) and q_2 (G2) may slide: the tangent line and its parallel
        span = 2.0 * float(np.hypot(*np.ptp(p, axis=0)))
        guides = []
        if params["mode"] in ("G1", "G2") and reach > 0.0:
            guides.append(np.stack([p[3], p[3] + span * tangent]))
            if params["mode"] == "G2":
                guides.append(np.stack([p[5] - span * tangent, p[5] + span * tangent]))
        data["guides"] = guides
        curves = {"left": left, "right": right, "whole": whole}
        extent = extent_of(p, left(u), right(u))
        return Frame(curves, data, extent, readouts, warnings=notes)

    def _show_in_legend(self, label: str, shown: bool) -> None:
        """Show or hide one legend entry (its place stays: the layout does not jump)."""
        legend = self.figure.axes[0].get_legend()
        for text, handle in zip(legend.get_texts(), legend.legend_handles, strict=True):
            if text.get_text() == label:
                text.set_visible(shown)
                handle.set_visible(shown)

    def apply(self, frame):
        d, mode = frame.data, frame.params["mode"]
        fixed = list(self.fixed_indices(frame.params))
        free = [i for i in range(7) if i not in fixed]
        for side in ("left", "right"):
            self.drawings[side].update(frame.curve[side])
            self.drawings[f"{side} velocity"].update(d["join"], d[f"{side} velocity"])
            self.drawings[f"{side} polygon"].update(d[f"{side} control"])
            for panel in ("speed", "angle", "curvature"):
                self.drawings[f"{side} {panel}"].update(d[f"{side} {panel}"])
        self.drawings["join curvatures"].update(d["join curvatures"])
        self._guides.set_segments(d["guides"])
        self.drawings["points"].update(d["points"][free])
        self.drawings["fixed"].update(d["points"][fixed])
        self._show_in_legend("set by the join condition", bool(fixed))
        names = ["$p_0$", "$p_1$", "$p_2$", "$p_3 = q_0$", "$q_1$", "$q_2$", "$q_3$"]
        self.drawings["labels"].update(d["points"], names)
        self.figure.axes[0].set_title(
            f"two cubic Bézier pieces joined with {mode[0]}$^{mode[1]}$ continuity"
        )
        if not self.dragging:  # fixed limits during a drag keep the blit background valid
            speeds = np.concatenate([d["left speed"][:, 1], d["right speed"][:, 1]])
            angles = np.concatenate([d["left angle"][:, 1], d["right angle"][:, 1]])
            bends = np.concatenate([d["left curvature"][:, 1], d["right curvature"][:, 1]])
            fit_panel(self.figure.axes[1], speeds, low=0.0)
            fit_panel(self.figure.axes[2], angles)
            fit_panel(self.figure.axes[3], np.append(bends, 0.0))


def explore_continuity(
    mode: str = "G1", points=None, *, display: str = "auto", **options
) -> ContinuityExplorer:
    """Lesson 00: two cubic Bézier pieces and the continuity of their join.

    The left piece has control points ``p_0 … p_3``, the right ``q_0 = p_3, q_1, q_2, q_3``.
    ``mode`` ("C0", "G1", "C1", "G2", "C2") sets the right piece's constrained points from
    the left piece (white squares; see :func:`constrain_join`); the others can be dragged.
    In G1 and G2 mode ``q_1`` can be dragged too: it slides along the tangent line, keeping
    its distance from the join; in G2 ``q_2`` slides along the line parallel to the tangent
    whose distance ``1.5 κ |q_1 - q_0|²`` matches the curvature (both lines dotted). The
    arrows at the join are the one-sided velocities ``c'(0.5∓)`` / 6 (i.e. the legs
    ``p_3 - p_2`` and ``q_1 - q_0``). Lower panels: the speed ``|c'(t)|`` and
    the direction of travel (the angle of the unit tangent, unwrapped) against the global
    parameter ``t``, each piece on half of ``[0, 1]``, and the signed curvature ``κ``, with
    both one-sided values at the join ringed. In C0 mode, while the join is still G1 (as
    the other modes left it), the status line says to drag ``q_1`` off the tangent line.

    ``points``: the 7 points ``p_0 … p_3, q_1, q_2, q_3`` (default
    :data:`CONTINUITY_POINTS`). Readouts: ``"mode"``, ``"measured continuity"``
    (``str(splinelab.continuity(left, right))``, e.g. ``"C^1, G^1"``), ``"c'(0.5-), left"``,
    ``"c'(0.5+), right"`` (velocities in the global ``t``), the two speeds and the two
    curvatures ``"curvatures κ(0.5-), κ(0.5+)"`` (``splinelab.curvature`` of each piece).

    ``mode`` is the lesson's join mode (``explorer.set(mode="C1")``); the display mode of
    the other explorers (``"auto"``, ``"widget"``, ``"inline"``, ``"agg"``) is ``display``
    here.
    """
    options.setdefault("editable", False)
    points = CONTINUITY_POINTS if points is None else points
    return ContinuityExplorer(points, join=mode, mode=display, **options)


# ====================================================================== pieces and knots
#: Colours of the pieces, in turn (the curve's own blue first).
_PIECE_CYCLE = tuple(
    PALETTE[name] for name in ("blue", "bluish_green", "reddish_purple", "sky_blue")
)  # not vermillion (the points) nor orange (the cursor)


def _fraction(t: float) -> str:
    """A knot as the lesson writes it: 0, 1/4, 1/2, …, 1 (a decimal past small fractions)."""
    from fractions import Fraction

    value = Fraction(t).limit_denominator(64)
    return str(value) if abs(float(value) - t) < 1e-12 else f"{t:.3g}"


class PiecesExplorer(Explorer):
    """A Catmull-Rom spline drawn piece by piece, its knots marked, ``t`` on the knot line."""

    parameters = (Slider("t", 0.0, 1.0, 0.01, 0.3, "t"),)
    min_points = 2
    max_points = 10
    figsize = (8.6, 5.4)

    def build(self, figure):
        ax, line = figure.subplots(2, 1, height_ratios=(5, 1))
        ax.set_title("a spline: polynomial pieces that meet at the knots")
        line.set_title("the parameter $t$: one interval per piece, the knots between them")
        frame = self._compute(self._points, self._params)
        d = frame.data
        count = self.max_points - 1
        self.drawings = {}
        for i in range(count):
            color = _PIECE_CYCLE[i % len(_PIECE_CYCLE)]
            label = "pieces (one colour each)" if i == 0 else None
            self.drawings[f"piece {i}"] = draw_line(
                ax, color=color, lw=line_width(), zorder=3, label=label
            )
            self.drawings[f"interval {i}"] = draw_line(
                line, color=color, lw=line_width(3.0), solid_capstyle="butt", zorder=2
            )
        self.drawings["points"] = plotting.draw_control_polygon(ax, self._points, polygon=False)
        self.drawings["points"].markers.set_label("points $P_i$ (drag)")
        self.drawings["knots"] = draw_line(
            ax, "D", mfc="white", mec="black", mew=1.5, ms=11, zorder=4,
            label="$c(t_k)$ at the knots $t_k$: the pieces meet",
        )  # fmt: skip
        self.drawings["knot ticks"] = draw_line(line, "|", color="black", ms=16, mew=2, zorder=4)
        self.drawings["cursor"] = plotting.draw_point(ax, d["position"])
        self.drawings["cursor"].marker.set_label("$c(t)$")
        self.drawings["t"] = plotting.draw_point(line, d["t"])
        self.drawings["knot labels"] = PointLabels(line, self.max_points)
        for text in self.drawings["knot labels"].texts:
            text.set_position((0, -18))
            text.set_horizontalalignment("center")
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        legend_beside(ax)
        line.set_xlim(-0.03, 1.03)
        line.set_ylim(-1.0, 1.0)
        line.set_yticks([])
        line.set_xticks([])  # the knots are the labels of this line
        line.set_xlabel("$t$ (knots labelled)")
        for side in ("left", "right", "top"):
            line.spines[side].set_visible(False)

    def compute(self, points, params):
        curve = catmull_rom(points, ends="duplicate")
        count = curve.n_segments
        knots = np.asarray(curve.breakpoints, dtype=float)
        per = max(2, SAMPLES // count)
        pieces = [curve(np.linspace(knots[i], knots[i + 1], per + 1)) for i in range(count)]
        t = params["t"]
        i, u = curve.locate(t)
        joins = {str(continuity(curve.segment(k), curve.segment(k + 1))) for k in range(count - 1)}
        readouts = {
            "pieces": count,
            "knots t_k": knots,
            "t": t,
            "piece at t": f"{i}, for t in [{_fraction(knots[i])}, {_fraction(knots[i + 1])}], "
            f"its own parameter u = {u:.3g}",
            "continuity at the inner knots": ", ".join(sorted(joins)) or "no inner knot",
        }
        data = {
            "points": points,
            "pieces": pieces,
            "knots": curve(knots),
            "knot line": knots,
            "position": curve(t),
            "t": np.array([t, 0.0]),
        }
        return Frame(curve, data, extent_of(points, *pieces), readouts)

    def apply(self, frame):
        d = frame.data
        knots = d["knot line"]
        count = len(d["pieces"])
        for i in range(self.max_points - 1):
            piece = d["pieces"][i] if i < count else np.empty((0, 2))
            interval = np.array([[knots[i], 0.0], [knots[i + 1], 0.0]]) if i < count else piece
            self.drawings[f"piece {i}"].update(piece)
            self.drawings[f"interval {i}"].update(interval)
        self.drawings["points"].update(d["points"])
        self.drawings["knots"].update(d["knots"])
        self.drawings["knot ticks"].update(np.column_stack([knots, np.zeros_like(knots)]))
        self.drawings["cursor"].update(d["position"])
        self.drawings["t"].update(d["t"])
        self.drawings["knot labels"].update(
            np.column_stack([knots, np.zeros_like(knots)]), [_fraction(k) for k in knots]
        )


def explore_pieces(points, t: float = 0.3, **options) -> PiecesExplorer:
    """Lesson 00: the pieces and knots of a spline (Catmull-Rom, ``ends="duplicate"``).

    Each polynomial piece in its own colour; white diamonds mark ``c(t_k)``, where two
    pieces meet, at the knots ``t_k = k / S`` of the ``S`` pieces (for this interpolating
    spline they are the points themselves). Below, the parameter line: one coloured
    interval per piece, the knots as ticks, and ``t`` (the slider; the dot ``c(t)`` above).
    Drag a point; click to add one (a new piece and a new knot), shift-click to remove one.

    Readouts: ``"pieces"``, ``"knots t_k"``, ``"t"``, ``"piece at t"`` (the piece, its
    interval and its own parameter ``u = S t - i``), ``"continuity at the inner knots"``
    (``splinelab.continuity`` of neighbouring pieces).
    """
    return PiecesExplorer(points, t=t, **options)
