"""Lesson 05's figures, drawn in the page: the rollercoaster, the joins, the camera path
and the parametrizations of Catmull-Rom.

Each is a :class:`~splinelab.widgets.live.LiveFigure`. The uniform closed Catmull-Rom
track is linear in its points, so the core hands the page its matrices and a drag, the
time slider and Play are drawn in the page at once. The knot spacing α of the
rollercoaster and of the parametrizations is a page parameter too: the page computes the
Catmull-Rom spline at any α from the points (:func:`~splinelab.widgets.live.catmull_rom_curve`,
held to the core), so its curves, carts, speeds and combs follow a drag and the α slider
at once, and the constant-speed cart is found on the intervals of the core's
:class:`~splinelab.geometry.ArcLengthTable`. What else is not linear in the points (the
camera's unit frame, cusps and loops, the slowest segment, G^2 breaks, the continuity
class of a join) the kernel computes from the core and sends as arrays
(``points_in_scene``: a new scene whenever the points move, or α, a ``scene_parameter``:
the offline edition keeps those arrays at every α). What moves with the camera's time
slider is tabulated on the Play's own steps, so Play stays in the page.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from .. import plotting
from ..cardinal import CardinalSpline, catmull_rom
from ..geometry import (
    ArcLengthTable,
    Defects,
    continuity,
    one_sided_curvatures,
    segment_defects,
)
from ..linear import PiecewiseLinear
from ._controls import Choice, Slider, Toggle
from .live import (
    LiveFigure,
    arc_length_op,
    arrows,
    catmull_rom_curve,
    const,
    curve_map,
    encode,
    labels,
    line,
    linear_map,
    markers,
    perspective,
)

__all__ = [
    "RollercoasterExplorer",
    "JoinsExplorer",
    "CameraExplorer",
    "ParametrizationExplorer",
    "explore_rollercoaster",
    "explore_joins",
    "explore_camera",
    "explore_parametrization",
    "one_sided_curvatures",
    "describe_defects",
    "g2_breaks",
    "closed_curve",
    "alpha_name",
]

#: Samples per segment of every drawn curve.
PER_SEGMENT = 8
#: Samples per segment when looking for cusps and loops inside segments.
DEFECT_SAMPLES = 160
#: A cusp: inside a segment the speed falls below this fraction of the segment's mean speed.
CUSP_FRACTION = 0.01
#: One-sided curvatures at a join differ (G^2 breaks) beyond this relative tolerance.
CURVATURE_RTOL = 1e-6
#: The steps of a lap the moving things are tabulated at (Play's steps: 1000, stride 2).
LAP_STEPS = 500
#: The steps of the camera's lap (its tables are larger: a figure's state stays small).
CAMERA_STEPS = 100
#: The steps of the lap at which the view panel is tabulated (every other camera step),
#: and the most places along the track it shows.
SEEN_STEPS = 50
SEEN_SAMPLES = 16
#: Teeth of a curvature comb.
COMB_TEETH = 161

NAMED_ALPHAS = {"uniform": 0.0, "centripetal": 0.5, "chordal": 1.0}
_ALPHA_NAMES = {value: name for name, value in NAMED_ALPHAS.items()}
_OVERLAY_COLORS = {
    "uniform": plotting.PALETTE["vermillion"],
    "centripetal": plotting.PALETTE["bluish_green"],
    "chordal": plotting.PALETTE["orange"],
}
NAIVE_COLOR = plotting.PALETTE["orange"]
CONSTANT_COLOR = plotting.PALETTE["bluish_green"]
TANGENT_COLOR = plotting.COLORS["tangent"]
NORMAL_COLOR = plotting.PALETTE["reddish_purple"]
VIEW_COLOR = plotting.COLORS["cursor"]
C = plotting.COLORS
#: Where a tabulated point that is not there (nothing seen) is put: far below any panel.
_AWAY = -1e6


# ---------------------------------------------------------------------- small helpers
def _diagonal(points: np.ndarray) -> float:
    """The bounding-box diagonal: the length scale of arrows, teeth and tolerances."""
    with np.errstate(over="ignore"):
        size = float(np.hypot(*np.ptp(points, axis=0)))
    if not math.isfinite(size) or size <= 0.0:
        size = max(1.0, float(np.abs(points).max()))
    return size


def _norms(vectors: np.ndarray) -> np.ndarray:
    return np.hypot(vectors[..., 0], vectors[..., 1])  # hypot: no overflow of the squares


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _measured(curve) -> ArcLengthTable:
    """The arc-length table of a track, refusing one whose length overflows."""
    table = ArcLengthTable(curve)
    if not math.isfinite(table.length):
        raise ValueError(
            "the track's coordinates are too large to measure its length (it overflows); "
            "move the points closer to the origin"
        )
    return table


def _number(x: float) -> str:
    x = float(x) + 0.0
    return "0" if abs(x) < 1e-12 else f"{x:.4g}"


def _lap_row(name: str = "time") -> dict:
    """The row of a table over the lap's steps at the slider's value."""
    return {"param": name, "times": LAP_STEPS}


def _tabulated(table: np.ndarray, rows: int, name: str = "time", steps: int = LAP_STEPS) -> dict:
    """``rows`` rows per lap step of ``table`` (``(steps + 1) * rows, 2``), at the slider."""
    return {
        "op": "rows", "of": const(table), "count": rows,
        "start": {"param": name, "times": steps * rows},
    }  # fmt: skip


def g2_breaks(left, right, defined, size: float, rtol: float = CURVATURE_RTOL) -> np.ndarray:
    """Joins whose curvature jumps: ``|κ_l - κ_r| > rtol · max(|κ_l|, |κ_r|) + 1e-9 / size``.

    A join without a direction on one side (``defined`` False) breaks G^2 as well (it is
    not even G^1).
    """
    tolerance = rtol * np.maximum(np.abs(left), np.abs(right)) + 1e-9 / size
    return ~defined | (np.abs(left - right) > tolerance)


def describe_defects(found: Defects) -> str:
    """The readout of :func:`splinelab.geometry.segment_defects`: counts and slowest speed."""

    def count(n, word):
        return f"{n} {word}{'' if n == 1 else 's'}"

    return (
        f"{count(len(found.cusps), 'cusp')}, {count(len(found.loops), 'loop')}, "
        f"smallest speed {_number(float(f'{found.min_speed:.3g}'))}"
    )


def _defects(curve) -> Defects:
    return segment_defects(curve, DEFECT_SAMPLES, CUSP_FRACTION)


def _comb_layers(curve_name: str | None, curve=None, when: str = "comb") -> list:
    """The curvature comb: from the page's curve, or (``curve``) the core's teeth."""
    if curve is None:
        teeth = {"op": "comb", "curve": curve_name, "count": COMB_TEETH, "part": "teeth"}
        tips = {"op": "comb", "curve": curve_name, "count": COMB_TEETH, "part": "tips"}
    else:
        base, top = plotting.curvature_comb(curve, COMB_TEETH)
        teeth, tips = const(np.stack([base, top], axis=1).reshape(-1, 2)), const(top)
    return [
        line("comb teeth", teeth, group=2, when=when, color=C["comb"], width=1, z=0),
        line("comb tips", tips, when=when, color=C["comb"], width=1.2, z=0),
    ]


class _ClosedTrack:
    """A closed polygon of points: a click inserts on the nearest leg; the last
    ``after_track`` points (a camera's target) are not on the track."""

    after_track = 0
    not_removable = ""

    def add_point(self, xy, index=None):
        if index is None:
            points = self.points
            track = points[: points.shape[0] - self.after_track]
            index = plotting.closed_insertion_index(track, np.asarray(xy, dtype=float))
        return super().add_point(xy, index)  # type: ignore[misc]

    def remove_point(self, i):
        n = self.points.shape[0]
        if self.after_track and -n <= i < n and i % n >= n - self.after_track:
            self.status = self.not_removable
            self.widget.status = self.not_removable
            return False
        return super().remove_point(i)  # type: ignore[misc]


# ---------------------------------------------------------------------- rollercoaster
class RollercoasterExplorer(_ClosedTrack, LiveFigure):
    """Lesson 05: two carts on a closed track, at parameter speed and at constant speed."""

    parameters = (
        Slider("time", 0.0, 1.0, 0.01, 0.0, "time"),
        Slider("alpha", 0.0, 1.0, 0.05, 0.0, "α"),
        Toggle("comb", False, "curvature comb"),
    )
    page_parameters = ("time", "alpha", "comb")
    scene_parameters = ("alpha",)  # the G² breaks and the arc-length table, per α
    points_in_scene = True
    play_parameter = "time"
    min_points = 3
    max_points = 64

    def needs(self, params):
        return "a closed track"

    def curve_at(self, points, params):
        """The track drawn, from the core."""
        return catmull_rom(points, alpha=params["alpha"], closed=True)

    def scene_at(self, points, params):
        n = points.shape[0]
        curve = self.curve_at(points, params)
        table = _measured(curve)
        speed_t = curve.sample_parameters(2 * PER_SEGMENT)
        speed = _norms(curve.sample(2 * PER_SEGMENT, order=1))
        left, right, defined = one_sided_curvatures(curve)
        breaks = g2_breaks(left, right, defined, _diagonal(points))
        top = max(float(speed.max()), table.length)
        # the track at the slider's knot spacing, computed in the page from the points; the
        # constant-speed cart and L on the intervals of the core's arc-length table
        curves = {"c": catmull_rom_curve(n, {"param": "alpha"}, closed=True)}
        time = {"param": "time"}
        length = arc_length_op("c", table)
        at_time = {"op": "add", "scale": [time], "of": [const([[1.0, 0.0]])]}  # (time, 0)
        naive_speed = {"op": "norm", "of": {"op": "at", "curve": "c", "t": time, "order": 1}}
        layers = _comb_layers("c")
        layers += [
            line("track", {"op": "sample", "curve": "c", "per": PER_SEGMENT}, color=C["curve"],
                 width=3, z=3),
            markers(
                "G2 breaks",
                const(curve.knots[:-1][breaks].reshape(-1, 2)),
                marker="D",
                hollow=True,
                color="#555555",
                size=8,
                z=2,
                kernel=True,
                label="the G² breaks",
            ),
            markers("cart at t = time", {"op": "at", "curve": "c", "t": time}, color=NAIVE_COLOR,
                    size=9, edge="#000", z=7),
            markers(
                "cart at constant speed",
                arc_length_op("c", table, "point", time),
                marker="s",
                color=CONSTANT_COLOR,
                size=9,
                edge="#000",
                z=7,
            ),
            line(
                "speed at t = time",
                {"op": "columns", "x": const(speed_t[:, None]), "y": {
                    "op": "norm", "of": {"op": "sample", "curve": "c", "per": 2 * PER_SEGMENT,
                                         "order": 1}}},
                panel=1,
                color=NAIVE_COLOR,
                width=2,
            ),
            line(
                "constant speed L",
                {"op": "columns", "x": const([[0.0], [1.0]]),
                 "y": {"op": "repeat", "of": length, "times": 2}},
                panel=1,
                color=CONSTANT_COLOR,
                width=2,
            ),
            line(
                "cursor",
                {
                    "op": "add",
                    "scale": [time, 1.0],
                    "of": [const([[1.0, 0.0], [1.0, 0.0]]), const([[0.0, 0.0], [0.0, 1.1 * top]])],
                },
                panel=1,
                color="#000",
                width=1,
                z=4,
                extent=False,
            ),
            markers(
                "speed dots",
                {"op": "cat", "of": [{"op": "columns", "x": at_time, "y": naive_speed},
                                     {"op": "columns", "x": at_time, "y": length}]},
                panel=1,
                color="#000",
                size=5,
                z=5,
            ),
        ]  # fmt: skip
        return {
            "panels": [
                {"title": "rollercoaster: drag the points", "aria": "the rollercoaster track"},
                {
                    "title": "speed |dc/d time|",
                    "equal": False,
                    "limits": [0, 1, 0, 1.1 * top],
                    "xlabel": "time (one lap = 1)",
                    "ylabel": "speed",
                    "aria": "the carts' speeds against time",
                },
            ],
            "aspect": 0.8,
            "cols": 2,
            "curves": curves,
            "data": {"arc edges": encode(table.edges)},
            "layers": layers,
            "legend": [
                {"label": "track", "color": C["curve"]},
                {"label": "cart at t = time; its speed |c′(t)|", "color": NAIVE_COLOR},
                {"label": "cart at constant speed; its speed L", "color": CONSTANT_COLOR},
                {"label": "curvature jumps (G² breaks)", "color": "#555555", "kind": "ring"},
            ],
            "readouts": [{"name": "time", "param": "time"}],
        }

    def readouts(self, points, params):
        curve = self.curve_at(points, params)
        table = _measured(curve)
        time = params["time"]
        t = np.array([time, table.parameter(min(time * table.length, table.length))])
        breaks = g2_breaks(*one_sided_curvatures(curve), _diagonal(points))
        where = ", ".join(f"P{_sub(j)}" for j in np.flatnonzero(breaks)) or "none"
        return {
            "track length L": table.length,
            "t of the cart at t = time": t[0],
            "t of the constant-speed cart": t[1],
            "speed at t = time, |c′(t)|": float(_norms(curve.derivative(t[0]))),
            "speed at constant speed, L": table.length,
            "G² breaks": f"{int(breaks.sum())} of {curve.n_segments} joins ({where})",
        }

    @property
    def curve(self):
        """The track drawn, from the core."""
        return self.curve_at(self.points, self.params)


def _sub(j: int) -> str:
    return str(j).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


def explore_rollercoaster(
    track_points, time: float = 0.0, alpha: float = 0.0, comb: bool = False, **options
) -> RollercoasterExplorer:
    """Lesson 05: a closed Catmull-Rom track through draggable points and two carts.

    The orange cart sits at ``t = time`` (parameter speed: each segment takes the same
    time, however long), the green one at ``t = table.parameter(time · L)`` (constant
    speed, computed in the page on the intervals of the core's arc-length table). The
    lower panel shows both
    speeds ``|dc/dtime|`` against time: ``|c'(t)|`` and ``L``. Diamonds mark the joins
    where the curvature jumps (G^2 breaks); ``comb=True`` draws the curvature comb.
    ``alpha`` is the knot spacing (0 uniform, the lesson's track; 0.5 centripetal; 1
    chordal).
    """
    return RollercoasterExplorer(track_points, time=time, alpha=alpha, comb=comb, **options)


# ---------------------------------------------------------------------- joins
FAMILIES = ("Catmull-Rom (uniform)", "centripetal", "piecewise linear", "cardinal k = 0")

#: Marker groups of the joins: (label, colour, test on (parametric, geometric)).
_JOIN_GROUPS = (
    ("C² or G²", plotting.PALETTE["bluish_green"], lambda p, g: p >= 2 or g >= 2),
    ("C¹ and G¹", plotting.PALETTE["blue"], lambda p, g: p == 1 and g == 1),
    ("G¹ only (C⁰)", plotting.PALETTE["orange"], lambda p, g: p == 0 and g == 1),
    ("C¹, not G¹ (stops)", plotting.PALETTE["reddish_purple"], lambda p, g: p == 1 and g == 0),
    ("C⁰ only (a corner)", plotting.PALETTE["vermillion"], lambda p, g: p <= 0 and g <= 0),
)
_SUPER = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def closed_curve(points, family: str):
    """The closed curve of one of :data:`FAMILIES` through ``points``."""
    if family == "Catmull-Rom (uniform)":
        return catmull_rom(points, closed=True)
    if family == "centripetal":
        return catmull_rom(points, alpha=0.5, closed=True)
    if family == "piecewise linear":
        return PiecewiseLinear(np.vstack([points, points[:1]]))
    return CardinalSpline(points, 0.0, closed=True)


def _join_label(level) -> str:
    if level.parametric < 0:
        return "gap"
    return f"C{str(level.parametric).translate(_SUPER)} G{str(level.geometric).translate(_SUPER)}"


@functools.lru_cache(maxsize=8)
def _join_levels(data: bytes, n: int, family: str) -> list:
    """The joins' classes (the scene and the readouts of one state ask for them both)."""
    curve = closed_curve(np.frombuffer(data).reshape(n, 2), family)
    S = curve.n_segments
    return [continuity(curve.segment(j - 1), curve.segment(j)) for j in range(S)]


class JoinsExplorer(_ClosedTrack, LiveFigure):
    """Lesson 05: the continuity class of every join of a closed curve, live."""

    parameters = (
        Choice("family", FAMILIES, FAMILIES[0], "curve"),
        Toggle("comb", True, "curvature comb"),
    )
    page_parameters = ("comb",)
    points_in_scene = True
    min_points = 3
    max_points = 24

    def needs(self, params):
        return "a closed curve"

    def levels(self, points, family):
        """The continuity of every join ``P_j`` (segment ``j - 1`` meets segment ``j``)."""
        points = np.ascontiguousarray(points, dtype=float)
        return _join_levels(points.tobytes(), points.shape[0], family)

    def scene_at(self, points, params):
        n = points.shape[0]
        family = params["family"]
        levels = self.levels(points, family)
        layers = []
        curves = {}
        if family == "centripetal":  # not linear in the points: the kernel's arrays
            curve = closed_curve(points, family)
            layers += _comb_layers(None, curve)
            drawn = const(curve.sample(PER_SEGMENT))
        else:
            curves["c"] = curve_map(lambda p: closed_curve(p, family), n)
            layers += _comb_layers("c")
            drawn = {"op": "sample", "curve": "c", "per": PER_SEGMENT}
        layers.append(line("curve", drawn, color=C["curve"], width=3, z=3))
        legend = [{"label": "joins:", "color": "transparent"}]
        for label, color, member in _JOIN_GROUPS:
            chosen = [j for j, c in enumerate(levels) if member(c.parametric, c.geometric)]
            legend.append({"label": label, "color": color, "kind": "ring"})
            if chosen:
                at = linear_map(lambda p, chosen=chosen: p[chosen], n)
                layers.append(markers(f"joins {label}", at, color=color, size=11, alpha=0.8, z=4))
        layers.append(
            labels("join labels", {"op": "points"}, [_join_label(c) for c in levels], z=8)
        )
        return {
            "panels": [{"title": "continuity at the joins", "aria": "a closed curve's joins"}],
            "aspect": 0.55,
            "curves": curves,
            "layers": layers,
            "legend": legend,
        }

    def readouts(self, points, params):
        levels = self.levels(points, params["family"])
        classes: dict = {}
        for j, level in enumerate(levels):
            classes.setdefault(str(level), []).append(f"P{_sub(j)}")
        weakest = min(range(len(levels)), key=lambda j: (levels[j].parametric, levels[j].geometric))
        return {
            "curve": params["family"],
            "joins": len(levels),
            "classes": "; ".join(f"{name}: {', '.join(at)}" for name, at in classes.items()),
            "weakest join": f"{levels[weakest]} at P{_sub(weakest)}",
        }

    @property
    def curve(self):
        """The closed curve drawn, from the core."""
        return closed_curve(self.points, self.params["family"])


def explore_joins(track_points, family: str = FAMILIES[0], comb: bool = True, **options):
    """Lesson 05: drag the points of a closed curve; every join shows its continuity.

    Each join ``P_j`` (segment ``j - 1`` meets segment ``j``) is classified by
    ``splinelab.continuity`` and labelled ``C^p G^g``; the marker's colour groups the
    classes (legend). ``family``: ``"Catmull-Rom (uniform)"`` (C^1, G^1; G^2 only by
    symmetry), ``"centripetal"`` (G^1 but C^0: the speed jumps), ``"piecewise linear"``
    (C^0: corners), ``"cardinal k = 0"`` (C^1 with zero velocity at every join: not G^1).
    """
    return JoinsExplorer(track_points, family=family, comb=comb, **options)


# ---------------------------------------------------------------------- camera
LOOKS = ("along the path", "at the target")


def camera_frames(curve, target, u, look: str) -> tuple:
    """The camera at every parameter of the array ``u``: positions, unit tangents ``T``,
    unit normals ``N`` (``T`` turned by 90°), view directions, curvatures (NaN where the
    path stops), where it stops (``T`` is then the direction of ``c''``) and where it is
    at the target (it then looks along the path)."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    position = curve(u)
    velocity, acceleration = curve.derivative(u), curve.derivative(u, 2)
    speed = _norms(velocity)
    scale = np.maximum(1.0, np.abs(position).max(axis=1))
    moving = speed > 1e-12 * scale
    safe = np.where(moving, speed, 1.0)[:, None]
    size = _norms(acceleration)
    turning = np.where(size > 0, size, 1.0)[:, None]
    stopped = np.where((size > 0)[:, None], acceleration / turning, [1.0, 0.0])
    tangent = np.where(moving[:, None], velocity / safe, stopped)
    # κ = (c' × c'') / |c'|³, in unit-sized factors so that no product overflows
    kappa = np.where(moving, _cross(tangent, acceleration / safe) / safe[:, 0], math.nan)
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    view, at_target = tangent, np.zeros(u.shape, dtype=bool)
    if look == "at the target":
        sight = np.asarray(target, dtype=float) - position
        distance = _norms(sight)
        at_target = distance <= 1e-12 * scale
        view = np.where(
            at_target[:, None], tangent, sight / np.where(at_target, 1.0, distance)[:, None]
        )
    return position, tangent, normal, view, kappa, ~moving, at_target


def camera_frame(curve, target, u: float, look: str) -> tuple:
    """:func:`camera_frames` at one ``u``, and a note where the frame is not the plain one."""
    position, tangent, normal, view, kappa, stops, at_target = camera_frames(curve, target, u, look)
    note = ""
    if stops[0]:
        note = "The path stops at this t (c′ = 0): T and N are those of c″."
    if at_target[0]:
        note = "The camera is at the target: it looks along the path."
    return position[0], tangent[0], normal[0], view[0], float(kappa[0]), note


class CameraExplorer(_ClosedTrack, LiveFigure):
    """Lesson 05: a camera flies along a closed track with its frame (T, N).

    ``points`` are the track's points followed by the target: the last draggable point
    (a star) is what the camera looks at when ``look="at the target"``.
    """

    parameters = (
        Slider("t", 0.0, 1.0, 0.01, 0.0, "t"),
        Choice("look", LOOKS, LOOKS[0], "look"),
        Slider("fov", 20.0, 160.0, 5.0, 70.0, "view angle °"),
        Toggle("constant_speed", True, "constant speed"),
    )
    #: t and the view angle move in the page: the kernel tabulates the camera's frame and
    #: the angles and distances of what is around it; the page turns the view's edges by
    #: ±fov/2 and projects (:func:`splinelab.widgets.live.perspective`)
    page_parameters = ("t", "fov")
    points_in_scene = True
    play_parameter = "t"
    play_steps = CAMERA_STEPS
    play_stride = 1
    play_interval = 80  # a lap in 8 s, as the rollercoaster's
    min_points = 4
    max_points = 33  # 32 track points and the target: the saved state stays below 100 KB
    after_track = 1
    not_removable = "The target (the star) cannot be removed; drag it instead."

    def __init__(self, points, *, camera_view: bool = True, **options):
        if not isinstance(camera_view, bool | np.bool_):
            raise TypeError(f"camera_view must be True or False, got {camera_view!r}")
        self.camera_view = bool(camera_view)
        super().__init__(points, **options)

    def needs(self, params):
        return "a camera path (3 track points and the target)"

    def _u(self, table, t, params):
        return table.parameter(np.asarray(t) * table.length) if params["constant_speed"] else t

    def scene_at(self, points, params):
        n = points.shape[0]
        track_points, target = points[:-1], points[-1]
        curve = catmull_rom(track_points, closed=True)
        table = _measured(curve)
        samples = curve.sample(PER_SEGMENT)
        size = _diagonal(np.vstack([track_points, samples]))
        arrow = 0.15 * size
        lap = np.linspace(0.0, 1.0, CAMERA_STEPS + 1)
        position, tangent, normal, view, *_ = camera_frames(
            curve, target, self._u(table, lap, params), params["look"]
        )
        # one table for each layer (a table used twice would be saved twice)
        tables = {
            "position": position, "T": tangent, "N": normal, "view": view,
            "frame": np.stack(
                [position + arrow * (tangent - 0.35 * normal), position + 1.3 * arrow * normal],
                axis=1,
            ),
            "sight": np.stack([position, np.broadcast_to(target, position.shape)], axis=1),
        }  # fmt: skip
        tables = {name: table.reshape(-1, 2) for name, table in tables.items()}
        if self.camera_view:
            every = CAMERA_STEPS // SEEN_STEPS
            count = min(curve.n_segments, SEEN_SAMPLES)
            middles = curve((np.arange(count) + 0.5) / count)
            group = np.vstack([middles, track_points, target[None]])
            around = self._angles(group, position[::every], view[::every])
            tables["seen track"] = around[:, :count].reshape(-1, 2)
            tables["seen points"] = around[:, count:-1].reshape(-1, 2)
            tables["seen target"] = around[:, -1:].reshape(-1, 2)

        def at_t(name):
            steps = SEEN_STEPS if name.startswith("seen") else CAMERA_STEPS
            return _tabulated(tables[name], tables[name].shape[0] // (steps + 1), "t", steps)

        def seen(name):  # (angle, distance) at t, as the camera of the view angle sees it
            half = {"param": "fov", "times": math.pi / 360.0}
            return {"op": "perspective", "of": at_t(name), "half": half, "away": _AWAY}

        at_target = params["look"] == "at the target"
        # the camera's position and view at t, kept once for the layers that use them
        data = {name: encode(tables.pop(name)) for name in ("position", "view")}
        position, looking = (
            {"op": "rows", "of": {"op": "data", "key": name}, "count": 1,
             "start": {"param": "t", "times": CAMERA_STEPS}}
            for name in ("position", "view")
        )  # fmt: skip

        def edge(sign: float, reach: float) -> dict:  # the view's edge at ±fov/2, so far out
            turn = {"angle": {"param": "fov", "times": sign / 2.0}, "scale_x": 1.0,
                    "scale_y": 1.0, "shear": 0.0, "tx": 0.0, "ty": 0.0}  # fmt: skip
            turned = {"op": "affine", "of": looking, "map": turn}
            return {"op": "add", "scale": [1.0, reach * size], "of": [position, turned]}

        camera = {"op": "cat", "of": [position, edge(1, 0.1), edge(-1, 0.1), position]}
        rays = {"op": "cat", "of": [edge(1, 0.6), position, edge(-1, 0.6), position]}
        layers = [
            line("path", {"op": "sample", "curve": "c", "per": PER_SEGMENT}, color=C["curve"],
                 width=3, z=3),
            markers(
                "target", linear_map(lambda p: p[-1:], n), marker="*",
                color=plotting.PALETTE["yellow"], edge="#000", size=12,
                alpha=1.0 if at_target else 0.4, z=9,
            ),
            line("camera", camera, color="#000", width=2, z=6),
            line("rays", rays, group=2, color="#000", width=0.8, dash=[2, 3], z=2, extent=False),
            arrows("view", position, looking, 1.6 * arrow, color=VIEW_COLOR, z=5),
            arrows("T", position, at_t("T"), arrow, color=TANGENT_COLOR, z=5),
            arrows("N", position, at_t("N"), arrow, color=NORMAL_COLOR, z=5),
            labels("frame", at_t("frame"), ["T", "N"], z=8),
        ]  # fmt: skip
        if at_target:
            layers.append(
                line("sight", at_t("sight"), color=VIEW_COLOR, width=1, dash=[5, 3], z=2,
                     extent=False)
            )  # fmt: skip
        panels = [{"title": "camera path", "aria": "the camera's path"}]
        if self.camera_view:
            # the farthest anything is on the lap, whatever the view angle: the panel holds
            # still through a Play and a turn of the view angle
            reach = float(around[..., 1].max(initial=0.0)) or size
            layers += [
                # the panel's limits are fixed: what is not seen, far below, is not drawn
                markers("seen track", seen("seen track"), panel=1, color=C["curve"], size=3),
                markers("seen points", seen("seen points"), panel=1, color=C["points"], size=6),
                markers("seen target", seen("seen target"), panel=1, marker="*",
                        color=plotting.PALETTE["yellow"], edge="#000", size=12),
            ]  # fmt: skip
            panels.append({
                "title": "what the camera sees", "equal": False,
                "limits": [-1.05, 1.05, 0.0, 1.1 * reach],
                "xlabel": "image position (−1 left, 1 right)", "ylabel": "distance",
                "aria": "what the camera sees",
            })  # fmt: skip
        return {
            "panels": panels,
            "aspect": 0.75 if self.camera_view else 0.55,
            "cols": 2 if self.camera_view else 1,
            "curves": {"c": curve_map(lambda p: catmull_rom(p[:-1], closed=True), n)},
            "data": data,
            "layers": layers,
            "point_names": [f"P{_sub(i)}" for i in range(n - 1)]
            + [f"P{_sub(n - 1)}, the target (star)"],
            "legend": [
                {"label": "path", "color": C["curve"]},
                {"label": "track points", "color": C["points"], "kind": "ring"},
                {"label": "target", "color": plotting.PALETTE["yellow"], "kind": "ring"},
                {"label": "camera", "color": "#000"},
                {"label": "T (unit tangent)", "color": TANGENT_COLOR},
                {"label": "N (unit normal)", "color": NORMAL_COLOR},
                {"label": "view direction", "color": VIEW_COLOR},
            ],
            "readouts": [{"name": "t", "param": "t"}],
        }

    @staticmethod
    def _angles(group, position, view):
        """The angle from the view direction (> 0: to the left) and the distance of every
        point of ``group`` from each of the ``positions`` looking along ``views``,
        ``(steps, len(group), 2)``: :func:`~splinelab.widgets.live.perspective` shows them."""
        relative = group[None] - position[:, None]
        angle = np.arctan2(_cross(view[:, None], relative), np.einsum("skd,sd->sk", relative, view))
        return np.stack([angle, _norms(relative)], axis=-1)

    def readouts(self, points, params):
        track_points, target = points[:-1], points[-1]
        curve = catmull_rom(track_points, closed=True)
        table = _measured(curve)
        t = params["t"]
        u = float(self._u(table, t, params))
        position, tangent, normal, view, kappa, note = camera_frame(
            curve, target, u, params["look"]
        )
        out = {
            "curve parameter": u,
            "arc length s": table.length_at(u),
            "position c": position,
            "T": tangent,
            "N": normal,
            "curvature κ": kappa if math.isfinite(kappa) else "undefined (c′ = 0)",
            "looking": params["look"],
        }
        if self.camera_view:
            angles = self._angles(track_points, position[None], view[None])[0]
            seen = perspective(angles, math.radians(params["fov"]) / 2.0, _AWAY)
            out["track points in view"] = int((seen[:, 1] != _AWAY).sum())
        if note:
            out["note"] = note
        return out

    @property
    def curve(self):
        """The camera's path, from the core."""
        return catmull_rom(self.points[:-1], closed=True)


def explore_camera(
    track_points,
    target=None,
    t: float = 0.0,
    look: str = LOOKS[0],
    fov: float = 70.0,
    constant_speed: bool = True,
    camera_view: bool = True,
    **options,
) -> CameraExplorer:
    """Lesson 05: a camera on a closed Catmull-Rom path, with its frame ``T``, ``N``.

    ``t`` (slider and play button) is the fraction of the lap: with ``constant_speed``
    the camera is at ``c(table.parameter(t · L))``, otherwise at ``c(t)`` (drawn at the
    nearest of the lap's 500 Play steps). The green arrow is the unit tangent ``T``, the
    purple one the unit normal ``N`` (each with its letter), the orange one where the
    camera looks: along ``T`` or, with ``look="at the target"``, at the star. The target
    (default: the centre of the track points) is the *last* draggable point of
    ``explorer.points``: ``explorer.move_point(-1, xy)`` moves it. ``camera_view`` adds
    the panel of what the camera sees: every point within the view angle ``fov`` at its
    image position ``-tan(angle) / tan(fov / 2)`` and its distance, up to the farthest
    distance it sees on the lap (so the panel holds still during a Play).
    """
    track_points = np.asarray(track_points, dtype=float)
    if target is None:
        target = track_points.mean(axis=0) if track_points.ndim == 2 else [0.0, 0.0]
    target = np.reshape(np.asarray(target, dtype=float), (1, -1))
    if track_points.ndim != 2 or track_points.shape[1] != target.shape[1]:
        raise ValueError(
            "track_points must have shape (n, 2) and target shape (2,), got "
            f"{track_points.shape} and {target.shape[1:]}"
        )
    points = np.vstack([track_points, target])
    return CameraExplorer(
        points, t=t, look=look, fov=fov, constant_speed=constant_speed,
        camera_view=camera_view, **options,
    )  # fmt: skip


# ---------------------------------------------------------------------- parametrization
def alpha_name(alpha: float) -> str:
    """``"0.5 (centripetal)"`` for a named alpha, else the number."""
    name = _ALPHA_NAMES.get(float(alpha))
    return f"{alpha:g} ({name})" if name else f"{alpha:g}"


def _slowest_segment(found: Defects, n_segments: int) -> int:
    """The segment whose smallest speed is the smallest fraction of its mean speed."""
    speed = found.speed.reshape(-1)[:-1].reshape(n_segments, -1)
    mean = speed.mean(axis=1)
    ratio = np.divide(speed.min(axis=1), mean, out=np.ones(n_segments), where=mean > 0)
    return int(np.argmin(ratio))


class ParametrizationExplorer(LiveFigure):
    """Lesson 05: uniform, centripetal and chordal Catmull-Rom; cusps and loops."""

    parameters = (
        Slider("alpha", 0.0, 1.0, 0.05, 0.0, "α"),
        Choice("ends", ("control", "reflect"), "control", "ends"),
    )
    page_parameters = ("alpha",)
    scene_parameters = ("alpha",)  # the slowest segment, its cusps and loops, per α
    points_in_scene = True
    min_points = 2
    max_points = 16

    def minimum_points(self, params):
        return 4 if params["ends"] == "control" else 2

    def needs(self, params):
        return f"ParametrizationExplorer with ends={params['ends']!r}"

    def curves_at(self, points, params):
        """The bold curve and the three named ones (None where one is not defined)."""
        alpha, ends = params["alpha"], params["ends"]
        curve = catmull_rom(points, alpha=alpha, ends=ends)
        others = {}
        for name, named in NAMED_ALPHAS.items():
            try:
                others[name] = (
                    curve if named == alpha else catmull_rom(points, alpha=named, ends=ends)
                )
            except ValueError:
                others[name] = None
        return curve, others

    def scene_at(self, points, params):
        n, ends = points.shape[0], params["ends"]
        curve, others = self.curves_at(points, params)
        found = _defects(curve)
        segment = _slowest_segment(found, curve.n_segments)
        inside = (segment + np.linspace(0.0, 1.0, DEFECT_SAMPLES + 1)) / curve.n_segments
        zoomed = [curve(inside)]
        # the curves at the slider's α and at the named ones, computed in the page from the
        # points; the kernel finds the slowest segment (zoomed) and the cusps and loops
        curves = {"c": catmull_rom_curve(n, {"param": "alpha"}, ends=ends)}

        def speed(name: str) -> dict:  # |c'(t)| at the defects' samples, against t
            velocity = {"op": "sample", "curve": name, "per": DEFECT_SAMPLES, "order": 1}
            return {"op": "columns", "x": {"op": "data", "key": "speed t"},
                    "y": {"op": "norm", "of": velocity}}  # fmt: skip

        def magnified(name: str) -> dict:  # the slowest segment, finely sampled
            return {"op": "sample", "curve": name, "per": DEFECT_SAMPLES,
                    "segments": [segment, segment + 1]}  # fmt: skip

        layers, legend = [], []
        for name, other in others.items():
            legend.append({"label": f"{name} α = {NAMED_ALPHAS[name]:g}",
                           "color": _OVERLAY_COLORS[name], "dash": True})  # fmt: skip
            if other is None:
                continue
            curves[name] = catmull_rom_curve(n, NAMED_ALPHAS[name], ends=ends)
            style = {"color": _OVERLAY_COLORS[name], "width": 1.5, "dash": [6, 4], "alpha": 0.7}
            layers += [
                line(name, {"op": "sample", "curve": name, "per": 2 * PER_SEGMENT}, z=2,
                     **style),
                line(f"{name} speed", speed(name), panel=2, **style),
                line(f"{name} zoomed", magnified(name), panel=1, z=2, **style),
            ]  # fmt: skip
            zoomed.append(other(inside))
        box = np.vstack(zoomed)
        low, high = box.min(axis=0), box.max(axis=0)
        centre, half = (low + high) / 2, np.maximum((high - low) / 2, 1e-6 * _diagonal(points))
        half = 1.15 * half
        frame = np.array([centre - half, [centre[0] + half[0], centre[1] - half[1]], centre + half,
                          [centre[0] - half[0], centre[1] + half[1]]])  # fmt: skip
        main = _diagonal(np.vstack([points, curve.sample(2 * PER_SEGMENT)]))
        factor = main / max(float(_norms(2 * half)), 1e-300)
        first = segment + (params["ends"] == "control")
        bold = {"color": C["curve"], "width": 3.5}
        cusps, loops = found.cusps.reshape(-1, 2), found.loops.reshape(-1, 2)
        # the kernel's: faded in a page without one once the points or α have moved
        cusp = {"marker": "v", "color": "#000", "size": 9, "z": 6, "kernel": True,
                "label": "the cusps"}  # fmt: skip
        ring = {"hollow": True, "color": plotting.PALETTE["reddish_purple"], "size": 12, "z": 6,
                "kernel": True, "label": "the loops"}  # fmt: skip
        layers += [
            line("curve", {"op": "sample", "curve": "c", "per": 2 * PER_SEGMENT}, z=3, **bold),
            line("polygon", {"op": "points"}, color=C["polygon"], width=1.2, dash=[5, 4], z=1),
            line("zoom box", const(frame), closed=True, color="#000", width=1, z=1, extent=False,
                 kernel=True, label="the zoom box"),
            markers("cusps", const(cusps), **cusp),
            markers("loops", const(loops), **ring),
            line("zoomed", magnified("c"), panel=1, **bold),
            markers("zoomed points", {"op": "points"}, panel=1, color=C["points"], size=5,
                    extent=False, z=5),
            markers("zoomed cusps", const(cusps), panel=1, extent=False, **cusp),
            markers("zoomed loops", const(loops), panel=1, extent=False, **ring),
            line("speed", speed("c"), panel=2, **bold),
        ]  # fmt: skip
        legend += [
            {"label": "current α", "color": C["curve"]},
            {"label": "cusp (speed ≈ 0)", "color": "#000", "kind": "ring"},
            {"label": "loop (self-crossing)", "color": plotting.PALETTE["reddish_purple"],
             "kind": "ring"},
        ]  # fmt: skip
        return {
            "panels": [
                {"title": "knots spaced |Pᵢ₊₁ − Pᵢ|^α", "aria": "the curves"},
                {
                    "title": f"P{_sub(first)} to P{_sub(first + 1)} magnified ×{factor:.2g}",
                    "aria": "the slowest segment, magnified",
                },
                {
                    "title": "speed |c′(t)|",
                    "equal": False,
                    "limits": [0, 1, 0, None],
                    "xlabel": "t",
                    "aria": "the speeds against t",
                },
            ],
            "cols": 3,
            "aspect": 0.8,
            "curves": curves,
            "data": {"speed t": encode(found.speed_t[:, None])},
            "layers": layers,
            "legend": legend,
        }

    def readouts(self, points, params):
        curve, others = self.curves_at(points, params)
        out = {"alpha": alpha_name(params["alpha"]), "current α": describe_defects(_defects(curve))}
        for name, other in others.items():
            key = f"{name} (α = {NAMED_ALPHAS[name]:g})"
            out[key] = (
                "not defined (coincident points)" if other is None
                else describe_defects(_defects(other))
            )  # fmt: skip
        return out

    @property
    def curve(self):
        """The bold curve, from the core."""
        return catmull_rom(self.points, alpha=self.params["alpha"], ends=self.params["ends"])


def explore_parametrization(
    points, alpha: float = 0.0, ends: str = "control", **options
) -> ParametrizationExplorer:
    """Lesson 05: move ``alpha`` from uniform (0) to centripetal (0.5) and chordal (1).

    The bold curve is the Catmull-Rom spline with the slider's ``alpha``, the dashed ones
    the three named parametrizations; the right panel shows their speeds ``|c'(t)|``.
    Black triangles mark cusps (inside a segment the speed falls below 1 % of the
    segment's mean), purple rings loops (a segment crossing itself), for the bold curve;
    the readouts count both for every parametrization. The middle panel magnifies the
    segment where the bold curve slows down most (the black box on the left), where a
    loop or a cusp, small next to the whole figure, shows. Consecutive points must be
    distinct for ``alpha > 0`` (the status line says so otherwise).
    """
    return ParametrizationExplorer(points, alpha=alpha, ends=ends, **options)
