"""Lesson 00's explorers: interpolation vs approximation, extrapolation, global shape,
local vs global control, continuity at a join.

Each ``explore_*`` function returns an :class:`~splinelab.widgets.Explorer`; put it last
in a cell to show it. The draggable points live in the first (left or top) axes; other
panels mirror them.
"""

from __future__ import annotations

import numpy as np

from ..bezier import BezierCurve, match_curvature
from ..cardinal import catmull_rom
from ..geometry import arc_length, continuity, curvature, self_crossings
from ..plotting import COLORS, PALETTE
from ..polynomial import interpolate_polynomial
from ._controls import Choice, Slider, Toggle
from ._lessons_base import distance_to_polyline
from .live import LiveFigure, const, curve_map, evaluate_scene, linear_map, polynomial_matrix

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

#: Samples of every drawn curve: smooth on a projector, cheap to recompute.
SAMPLES = 256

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
def _points_layer(panel: int = 0, **style) -> dict:
    layer = {
        "name": f"polygon {panel}", "kind": "line", "at": {"op": "points"}, "panel": panel,
        "color": COLORS["polygon"], "width": 1.2, "dash": [5, 4], "z": 1,
    }  # fmt: skip
    layer.update(style)
    return layer


def _sample(curve: str, segments: int) -> dict:
    return {"op": "sample", "curve": curve, "per": _per(segments)}


class FitExplorer(LiveFigure):
    """Interpolation (Catmull-Rom) and approximation (Bézier) of the same points: drawn
    in the page, the gaps from each point to the nearest point of the Bézier curve too."""

    min_points = 2
    max_points = 12

    def scene(self, n, params):
        S = n - 1
        inner, outer = _sample("catmull-rom", S), _sample("bezier", 1)
        nearest = {"op": "nearest", "of": {"op": "points"}, "on": outer}
        gaps = {"op": "interleave", "of": [{"op": "points"}, nearest]}
        return {
            "panels": [
                {"title": "interpolation: Catmull-Rom, through every point",
                 "aria": "interpolation", "xlabel": "x", "ylabel": "y"},
                {"title": "approximation: Bézier, through the ends only",
                 "aria": "approximation", "xlabel": "x"},
            ],
            "cols": 2,
            "aspect": 0.75,
            "shared": True,
            "points_in_every_panel": True,
            "curves": {
                "catmull-rom": curve_map(lambda p: catmull_rom(p, ends="duplicate"), n),
                "bezier": curve_map(BezierCurve, n),
            },
            "layers": [
                {"name": "interpolating", "kind": "line", "color": COLORS["curve"],
                 "width": 2.5, "z": 3, "at": inner},
                _points_layer(1),
                {"name": "approximating", "kind": "line", "panel": 1, "color": COLORS["curve"],
                 "width": 2.5, "z": 3, "at": outer},
                {"name": "gaps", "kind": "line", "panel": 1, "group": 2, "z": 4,
                 "color": PALETTE["vermillion"], "width": 1.5, "dash": [2, 3], "at": gaps},
                {"name": "largest distance", "kind": "markers", "panel": 1, "z": 6,
                 "hollow": True, "color": PALETTE["vermillion"], "size": 11, "extent": False,
                 "at": {"op": "longest", "of": gaps}},
            ],
            "legend": [
                {"label": "the curve", "color": COLORS["curve"]},
                {"label": "points Pᵢ (drag in the left panel)", "color": COLORS["points"],
                 "kind": "dot"},
                {"label": "control polygon", "color": COLORS["polygon"], "dash": True},
                {"label": "to the nearest point of the curve", "color": PALETTE["vermillion"],
                 "dash": True},
                {"label": "largest distance", "color": PALETTE["vermillion"], "kind": "ring"},
            ],
        }  # fmt: skip

    def readouts(self, points, params):
        curves = self.curves_of(points)
        S = points.shape[0] - 1  # the samples drawn: _per(S) per segment, _per(1) in all
        inner = curves["catmull-rom"](np.linspace(0.0, 1.0, _per(S) * S + 1))
        outer = curves["bezier"](np.linspace(0.0, 1.0, _per(1) + 1))
        gap_in, _ = distance_to_polyline(points, inner)
        gap_out, _ = distance_to_polyline(points, outer)
        return {
            "max distance, Catmull-Rom": float(gap_in.max()),
            "max distance, Bézier": float(gap_out.max()),
            "point farthest from the Bézier curve": f"P_{int(np.argmax(gap_out))}",
        }

    @staticmethod
    def curves_of(points) -> dict:
        """The two curves of ``points``, from the core."""
        return {"catmull-rom": catmull_rom(points, ends="duplicate"), "bezier": BezierCurve(points)}

    @property
    def curves(self) -> dict:
        """The two curves drawn, from the core."""
        return self.curves_of(self.points)


def explore_fit(points, **options) -> FitExplorer:
    """Lesson 00: the same points, interpolated (left) and approximated (right).

    Left: the Catmull-Rom spline with ``ends="duplicate"`` passes through every point.
    Right: the Bézier curve with the points as control points passes only through the
    first and the last; dotted lines join each point to the nearest point of the curve,
    the largest distance ringed. Drag the points in the left panel (click to add one,
    shift-click to remove one).

    Readouts: ``"max distance, Catmull-Rom"`` and ``"max distance, Bézier"``, the largest
    distance of a point from the sampled curve (0 for an interpolating curve), and
    ``"point farthest from the Bézier curve"``.
    """
    return FitExplorer(points, **options)


# ====================================================================== extrapolation
#: The range of ``t`` the extrapolation figure draws and offers.
EXTRAPOLATION_RANGE = (-0.5, 1.5)


class ExtrapolationExplorer(LiveFigure):
    """The cubic through 4 points, continued past ``[0, 1]``: drawn in the page."""

    parameters = (Slider("t", *EXTRAPOLATION_RANGE, 0.05, 1.2, "t"),)
    page_parameters = ("t",)
    min_points = max_points = 4
    domain = EXTRAPOLATION_RANGE

    def scene(self, n, params):
        low, high = self.domain
        make = lambda p: interpolate_polynomial(p, extrapolate=True)  # noqa: E731
        half = SAMPLES // 2
        before = linear_map(lambda p: make(p)(np.linspace(low, 0.0, half)), n)
        after = linear_map(lambda p: make(p)(np.linspace(1.0, high, half)), n)
        cursor = {"op": "at", "curve": "c", "t": {"param": "t"}}
        ends = {
            "op": "cat",
            "of": [{"op": "at", "curve": "c", "t": 0.0}, {"op": "at", "curve": "c", "t": 1.0}],
        }
        inside = {"op": "where", "of": cursor, "value": {"param": "t"}, "low": 0.0, "high": 1.0}
        dashed = {"color": COLORS["curve"], "width": 2.5, "dash": [7, 5], "z": 3}
        return {
            "panels": [{"title": "extrapolation: the cubic continued past its data",
                        "aria": "extrapolation", "xlabel": "x", "ylabel": "y"}],
            "aspect": 0.55,
            "curves": {"c": curve_map(make, n)},
            "layers": [
                {"name": "inside", "kind": "line", "color": COLORS["curve"], "width": 2.5,
                 "z": 3, "at": _sample("c", 1)},
                {"name": "before", "kind": "line", "at": before, **dashed},
                {"name": "after", "kind": "line", "at": after, **dashed},
                {"name": "ends", "kind": "markers", "marker": "s", "hollow": True,
                 "color": "#000", "size": 8, "z": 5, "at": ends},
                {"name": "cursor", "kind": "markers", "color": COLORS["cursor"], "edge": "#000",
                 "size": 7, "z": 6, "at": inside},
                {"name": "cursor outside", "kind": "markers", "color": PALETTE["vermillion"],
                 "edge": "#000", "size": 7, "z": 6, "at": {**inside, "outside": True}},
                {"name": "labels", "kind": "labels", "text": ["t = 0", "t = 1"], "at": ends},
            ],
            "legend": [
                {"label": "interpolated, 0 ≤ t ≤ 1", "color": COLORS["curve"]},
                {"label": "extrapolated, t < 0 or t > 1", "color": COLORS["curve"],
                 "dash": True},
                {"label": "points Pᵢ at tᵢ = i/3", "color": COLORS["points"], "kind": "dot"},
                {"label": "where the data ends", "color": "#000", "kind": "ring"},
                {"label": "c(t) interpolating", "color": COLORS["cursor"], "kind": "dot"},
                {"label": "c(t) extrapolating", "color": PALETTE["vermillion"], "kind": "dot"},
            ],
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "c(t)", "value": cursor},
            ],
        }  # fmt: skip

    def readouts(self, points, params):
        t = params["t"]
        return {
            "region": "interpolating" if 0.0 <= t <= 1.0 else "extrapolating",
            "data range": "t in [0, 1]",
        }

    @property
    def curve(self):
        """The cubic drawn, from the core."""
        return interpolate_polynomial(self.points, extrapolate=True)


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
class ShapeExplorer(LiveFigure):
    """Global properties of a Catmull-Rom curve: open or closed, crossings, length. The
    crossings of the drawn polyline are found in the page as it moves."""

    parameters = (Toggle("closed", False, "closed"),)
    min_points = 2
    max_points = 16

    def minimum_points(self, params):
        return 3 if params["closed"] else 2

    def needs(self, params):
        return "a closed ShapeExplorer" if params["closed"] else "ShapeExplorer"

    def scene(self, n, params):
        closed = bool(params["closed"])
        curve = curve_map(lambda p: catmull_rom(p, ends="duplicate", closed=closed), n)
        samples = _sample("c", curve["S"])
        return {
            "panels": [{"title": "global properties: open or closed, self-intersections, length",
                        "aria": "global properties", "xlabel": "x", "ylabel": "y"}],
            "aspect": 0.55,
            "curves": {"c": curve},
            "layers": [
                {"name": "curve", "kind": "line", "color": COLORS["curve"], "width": 2.5,
                 "z": 3, "at": samples},
                {"name": "crossings", "kind": "markers", "marker": "D", "size": 7, "z": 6,
                 "color": PALETTE["reddish_purple"], "edge": "#000",
                 "at": {"op": "self_crossings", "of": samples, "closed": closed}},
                {"name": "start", "kind": "markers", "marker": "s", "size": 5, "z": 6,
                 "color": "#000", "at": {"op": "at", "curve": "c", "t": 0.0}},
            ],
            "legend": [
                {"label": "Catmull-Rom curve", "color": COLORS["curve"]},
                {"label": "points Pᵢ (drag)", "color": COLORS["points"], "kind": "dot"},
                {"label": "self-intersection", "color": PALETTE["reddish_purple"],
                 "kind": "dot"},
                {"label": "start, t = 0", "color": "#000", "kind": "dot"},
            ],
        }  # fmt: skip

    def readouts(self, points, params):
        closed = bool(params["closed"])
        curve = catmull_rom(points, ends="duplicate", closed=closed)
        # the crossings of the polyline the page draws (a crossing at a sample is counted
        # by the same rounding as the page's)
        scene = self.scene_for(points, params)
        samples = evaluate_scene(scene, points, params)["layers"]["curve"]["at"]
        return {
            "shape": "closed" if closed else "open",
            "self-intersections": int(self_crossings(samples, closed=closed).shape[0]),
            "length": arc_length(curve),
        }

    @property
    def curve(self):
        """The spline drawn, from the core."""
        return catmull_rom(self.points, ends="duplicate", closed=bool(self.params["closed"]))


def explore_shape(points, closed: bool = False, **options) -> ShapeExplorer:
    """Lesson 00: Catmull-Rom through the points (``ends="duplicate"``); ``closed`` wraps.

    Drag a point across the curve to make it cross itself: every crossing is marked with
    a diamond. Click to add a point, shift-click to remove one.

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


def _per(segments: int) -> int:
    """Samples per segment: about :data:`SAMPLES` on the whole curve."""
    return max(1, -(-SAMPLES // segments))


class ControlExplorer(LiveFigure):
    """Local vs global control: what part of each curve moves when one point moves.

    Drawn in the page: each family is a linear map of the points, and the shading
    compares each curve, sample by sample, with the curve *when the current drag began*
    (for ``move_point``: before that move). It stays after the release, until the next
    drag; ``reset()`` clears it. The light band is what moved beyond rounding, by more than
    :data:`ROUNDING_TOLERANCE` of the drawing's diagonal; the darker band inside it what
    moved *visibly*, by more than :data:`MOVED_TOLERANCE` of it; a readout gives each share.
    """

    min_points = 2
    max_points = 12

    def __init__(self, points, families=DEFAULT_FAMILIES, **options):
        self.families = tuple(families)
        super().__init__(points, **options)

    def scene(self, n, params):
        curves, layers, readouts = {}, [], []
        for family in self.families:
            curves[family] = curve_map(lambda p, family=family: _family_curve(family, p), n)
        S = {f: curves[f]["S"] for f in self.families}
        # the drawing's diagonal: the points and every curve, as now
        scale_of = [{"op": "points"}] + [
            {"op": "sample", "curve": f, "per": _per(S[f])} for f in self.families
        ]
        orange = PALETTE["orange"]
        for i, family in enumerate(self.families):
            moved = {"op": "moved", "curve": family, "per": _per(S[family]), "scale_of": scale_of}
            beyond = {**moved, "tol": ROUNDING_TOLERANCE}
            visibly = {**moved, "tol": MOVED_TOLERANCE}
            layers += [
                {"name": f"{family} before", "kind": "line", "panel": i, "z": 2,
                 "color": COLORS["polygon"], "width": 1.5, "dash": [5, 4], "extent": False,
                 "at": {**beyond, "part": "before"}},
                {"name": f"{family} moved", "kind": "line", "panel": i, "group": 2, "z": 1,
                 "color": orange, "width": 12, "alpha": 0.22, "extent": False, "at": beyond},
                {"name": f"{family} moved visibly", "kind": "line", "panel": i, "group": 2,
                 "z": 1.5, "color": orange, "width": 6, "alpha": 0.6, "extent": False,
                 "at": visibly},
                {"name": family, "kind": "line", "panel": i, "z": 3, "color": COLORS["curve"],
                 "width": 2.5, "at": {"op": "sample", "curve": family, "per": _per(S[family])}},
            ]  # fmt: skip
            readouts += [
                {"name": f"share moved, {family}", "value": {**beyond, "part": "share"}},
                {"name": f"share moved visibly, {family}", "value": {**visibly, "part": "share"}},
            ]
        return {
            "panels": [
                {
                    "title": _FAMILY_TITLES[f],
                    "aria": f"local and global control: {f}",
                    "xlabel": "x",
                    "ylabel": "y" if i == 0 else "",
                }
                for i, f in enumerate(self.families)
            ],
            "cols": len(self.families),
            "aspect": 0.75 if len(self.families) > 1 else 0.5,
            "shared": True,
            "points_in_every_panel": True,
            "curves": curves,
            "layers": layers,
            "legend": [
                {"label": "curve", "color": COLORS["curve"]},
                {"label": "before the drag", "color": COLORS["polygon"], "dash": True},
                {"label": "moved (beyond rounding)", "color": "#f6dfae"},
                {"label": "moved visibly (> 0.1 %)", "color": "#edbd5c"},
                {
                    "label": "points (drag in the first panel)",
                    "color": COLORS["points"],
                    "kind": "dot",
                },
            ],
            "readouts": readouts,
        }

    def move_point(self, i: int, xy) -> None:
        """Move point ``i`` to ``xy``: the shading compares with the curves before it."""
        self.remember_drag()
        super().move_point(i, xy)

    def reset(self) -> None:
        """Back to the points the figure was made with, no shading."""
        self.end_drag()
        super().reset()

    @property
    def curves(self) -> dict:
        """The curves drawn, from the core, by family."""
        return {f: _family_curve(f, self.points) for f in self.families}


def explore_control(points, families=DEFAULT_FAMILIES, **options) -> ControlExplorer:
    """Lesson 00 (and 02, 03): drag one point and see which part of each curve moves.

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


#: ``β₁``, the reach of ``q_1``: ``q_1 - q_0 = β₁ (p_3 - p_2)`` (G1, G2; C1 and C2 take 1).
REACH_RANGE = (0.25, 3.0)
#: ``β₂``, the bend of ``q_2`` along the tangent (G2; C2 takes 0).
BEND_RANGE = (-4.0, 4.0)


def join_matrix(mode: str, reach: float = 1.0, bend: float = 0.0) -> np.ndarray:
    """The ``7 × 7`` matrix that sets the right piece's constrained points for ``mode``.

    With ``d = p_3 - p_2`` and the Beta-constraints of a join (``c_r'(0) = β₁ c_l'(1)``,
    ``c_r''(0) = β₁² c_l''(1) + β₂ c_l'(1)``): G1 puts ``q_1 = p_3 + β₁ d`` on the tangent
    ray; G2 also ``q_2 = p_3 + 2 β₁ d + β₁² (p_3 - 2 p_2 + p_1) + (β₂ / 2) d``, which gives
    both pieces the same curvature at the join; C1 and C2 are ``β₁ = 1``, ``β₂ = 0``
    (``q_1 = 2 p_3 - p_2``, ``q_2 = p_1 - 4 p_2 + 4 p_3``); C0 sets only the shared point.
    Linear in the points: the page applies it as it drags.
    """
    C = np.eye(7)
    if mode in ("C1", "C2"):
        reach, bend = 1.0, 0.0
    if mode != "C0":
        if mode in ("G1", "G2", "C1", "C2"):
            C[4] = 0.0
            C[4, 3], C[4, 2] = 1.0 + reach, -reach
        if mode in ("G2", "C2"):
            C[5] = 0.0
            d = np.zeros(7)
            d[3], d[2] = 1.0, -1.0
            second = np.zeros(7)
            second[3], second[2], second[1] = 1.0, -2.0, 1.0
            C[5] = 2 * reach * d + reach**2 * second + 0.5 * bend * d
            C[5, 3] += 1.0
    return C


class ContinuityExplorer(LiveFigure):
    """Two cubic Bézier pieces joined at ``p_3 = q_0`` with a chosen continuity, drawn in
    the page: the join condition is a linear map of the points (:func:`join_matrix`), so
    the constrained points follow a drag at once; the sliders ``β₁`` and ``β₂`` slide
    ``q_1`` along the tangent (G1, G2) and ``q_2`` along its line (G2)."""

    min_points = max_points = 7
    page_parameters = ("reach", "bend")

    def __init__(self, points, join: str = "G1", **options):
        # the lesson calls the join "mode": its initial value goes in through the defaults
        join = Choice("mode", CONTINUITY_MODES, "G1").validate(join)
        self.parameters = (
            Choice("mode", CONTINUITY_MODES, join, "join"),
            Slider("reach", *REACH_RANGE, 0.05, 1.0, "β₁: |q₁ − q₀| / |p₃ − p₂|"),
            Slider("bend", *BEND_RANGE, 0.1, 0.0, "β₂: q₂ along the tangent"),
        )
        points = np.asarray(points, dtype=float)
        if points.shape == (7, 2) and "reach" not in options:
            leg, own = points[3] - points[2], points[4] - points[3]
            if np.hypot(*leg) > 0:  # q_1 keeps its own distance from the join
                reach = float(np.clip(np.hypot(*own) / np.hypot(*leg), *REACH_RANGE))
                options["reach"] = round(reach / 0.05) * 0.05
        super().__init__(points, **options)

    def _control(self, parameter):
        spec = super()._control(parameter)
        # β₁ sets q₁ in G1 and G2, β₂ q₂ in G2; C1 and C2 fix both, C0 neither
        if parameter.name == "reach":
            spec["shown_when"] = ["mode", ["G1", "G2"]]
        elif parameter.name == "bend":
            spec["shown_when"] = ["mode", ["G2"]]
        return spec

    def constraint(self, n, params):
        # a polynomial in the page's β₁ and β₂: A + β₁ B + β₁² D + β₂ E
        mode = params["mode"]
        base = join_matrix(mode, 0.0, 0.0)
        ahead, back = join_matrix(mode, 1.0, 0.0), join_matrix(mode, -1.0, 0.0)
        return polynomial_matrix([
            (base, {}),
            ((ahead - back) / 2, {"reach": 1}),
            ((ahead + back) / 2 - base, {"reach": 2}),
            (join_matrix(mode, 0.0, 1.0) - base, {"bend": 1}),
        ])  # fmt: skip

    def fixed_indices(self, params):
        return {"C0": (), "G1": (4,), "C1": (4,), "G2": (4, 5), "C2": (4, 5)}[params["mode"]]

    def scene(self, n, params):
        mode = params["mode"]
        per = SAMPLES // 2
        u = np.linspace(0.0, 1.0, per + 1)
        t = {"left": 0.5 * u, "right": 0.5 + 0.5 * u}
        pieces = {
            "left": lambda p: BezierCurve(p[:4]),
            "right": lambda p: BezierCurve(np.vstack([p[3:4], p[4:]])),
        }
        curves = {side: curve_map(make, n) for side, make in pieces.items()}
        velocity = {  # dc/dt: each piece runs over half of t
            side: {"op": "add", "of": [{"op": "sample", "curve": side, "per": per, "order": 1}],
                   "scale": [2.0]}
            for side in pieces
        }  # fmt: skip
        second = {  # d²c/dt² = 4 d²c/du²
            side: {"op": "add", "of": [{"op": "sample", "curve": side, "per": per, "order": 2}],
                   "scale": [4.0]}
            for side in pieces
        }  # fmt: skip
        heading = {
            "op": "heading",
            "of": {"op": "cat", "of": [velocity["left"], velocity["right"]]},
        }
        bends = {side: {"op": "curvature", "of": [velocity[side], second[side]]} for side in pieces}
        join = _rows({"op": "points"}, 3, 1)
        legs = {
            "left": linear_map(lambda p: (p[3] - p[2])[None], n),
            "right": linear_map(lambda p: (p[4] - p[3])[None], n),
        }
        layers = []
        for k, (side, color) in enumerate(zip(pieces, _PIECE_COLORS, strict=True)):
            layers += [
                {"name": f"{side} piece", "kind": "line", "color": color, "width": 2.5, "z": 3,
                 "at": {"op": "sample", "curve": side, "per": per}},
                {"name": f"{side} polygon", "kind": "line", "color": COLORS["polygon"],
                 "width": 1.2, "dash": [5, 4], "z": 1,
                 "at": _rows({"op": "points"}, 3 * k, 4)},
                {"name": f"{side} velocity", "kind": "arrows", "from": join, "at": legs[side],
                 "color": color, "width": 2, "z": 4},
                {"name": f"{side} speed", "kind": "line", "panel": 1, "color": color,
                 "width": 2, "z": 3, "at": {"op": "columns", "x": const(np.c_[t[side], t[side]]),
                                            "y": {"op": "norm", "of": velocity[side]}}},
                {"name": f"{side} angle", "kind": "line", "panel": 2, "color": color,
                 "width": 2, "z": 3,
                 "at": {"op": "columns", "x": const(np.c_[t[side], t[side]]),
                        "y": _rows(heading, k * (per + 1), per + 1)}},
                {"name": f"{side} curvature", "kind": "line", "panel": 3, "color": color,
                 "width": 2, "z": 3, "at": {"op": "columns", "x": const(np.c_[t[side], t[side]]),
                                            "y": bends[side]}},
            ]  # fmt: skip
        layers += [
            {"name": "join curvatures", "kind": "markers", "panel": 3, "hollow": True,
             "color": "#000", "size": 6, "z": 5,
             "at": {"op": "cat", "of": [  # columns: "cat" joins two-column rows only
                 {"op": "columns", "x": const([[0.5, 0.5]]), "y": _rows(bends["left"], per, 1)},
                 {"op": "columns", "x": const([[0.5, 0.5]]), "y": _rows(bends["right"], 0, 1)},
             ]}},
            {"name": "curvature zero", "kind": "line", "panel": 3, "color": COLORS["polygon"],
             "width": 1, "z": 1, "at": const([[0.0, 0.0], [1.0, 0.0]])},
            {"name": "labels", "kind": "labels", "at": {"op": "points"},
             "text": ["p₀", "p₁", "p₂", "p₃ = q₀", "q₁", "q₂", "q₃"]},
        ]  # fmt: skip
        if mode in ("G1", "G2"):  # where q_1 (G1, G2) and q_2 (G2) slide: dotted lines
            guides = [lambda p: np.stack([p[3], p[3] + 3.0 * (p[3] - p[2])])]
            if mode == "G2":
                guides.append(
                    lambda p: np.stack([p[5] - 2.0 * (p[3] - p[2]), p[5] + 2.0 * (p[3] - p[2])])
                )
            for g, make in enumerate(guides):
                layers.append({
                    "name": f"guide {g}", "kind": "line", "color": COLORS["polygon"],
                    "width": 1, "dash": [2, 3], "z": 1, "extent": False,
                    "at": linear_map(make, n),
                })  # fmt: skip
        locked = {
            4: "q₁ is set by the join: drag p₂ or p₃ to move it"
            + (", or slide β₁ along the tangent" if mode in ("G1", "G2") else ""),
            5: "q₂ is set by the join: drag p₁, p₂ or p₃ to move it"
            + (", or slide β₁ and β₂" if mode == "G2" else ""),
        }
        graph = {"equal": False, "xlabel": "t (join at 0.5)"}
        return {
            "panels": [
                {"title": f"two cubic Bézier pieces joined with {mode[0]}{'⁰¹²'[int(mode[1])]} "
                          "continuity", "aria": "the join", "xlabel": "x", "ylabel": "y"},
                {"title": "speed |c′(t)|", "aria": "the speed", **graph,
                 "limits": [0.0, 1.0, 0.0, None]},
                {"title": "direction of travel (°)", "aria": "the direction", **graph,
                 "limits": [0.0, 1.0, None, None]},
                {"title": "curvature κ(t)", "aria": "the curvature", **graph,
                 "limits": [0.0, 1.0, None, None]},
            ],
            "cols": 2,
            "aspect": 0.5,
            "curves": curves,
            "layers": layers,
            "point_names": ["p₀", "p₁", "p₂", "p₃ = q₀", "q₁", "q₂", "q₃"],
            "locked_message": " ".join(locked[i] + "." for i in self.fixed_indices(params)),
            "legend": [
                {"label": "left piece", "color": _PIECE_COLORS[0]},
                {"label": "right piece", "color": _PIECE_COLORS[1]},
                {"label": "control points (drag)", "color": COLORS["points"], "kind": "dot"},
                {"label": "set by the join condition", "color": "#999", "kind": "dot"},
                {"label": "c′(0.5∓)/6: the legs at the join", "color": "#000"},
                {"label": "κ at the join, both sides", "color": "#000", "kind": "ring"},
            ],
            "readouts": [
                {"name": "c'(0.5-), left", "value": _rows(velocity["left"], per, 1)},
                {"name": "c'(0.5+), right", "value": _rows(velocity["right"], 0, 1)},
            ],
        }  # fmt: skip

    def readouts(self, points, params):
        left, right = self.pieces_of(points)
        measured = continuity(left, right)
        join_left, join_right = 2.0 * left.derivative(1.0), 2.0 * right.derivative(0.0)
        bends = np.array([_curvature_at(left, 1.0), _curvature_at(right, 0.0)])
        leg = points[4] - points[3]
        reach = float(np.hypot(*leg))
        tangent = leg / reach if reach > 0.0 else np.zeros(2)
        offset = points[5] - points[3]
        out = {
            "mode": params["mode"],
            "measured continuity": str(measured),
            "speeds |c'(0.5-)|, |c'(0.5+)|": np.hypot(*np.stack([join_left, join_right]).T),
            "curvatures κ(0.5-), κ(0.5+)": bends,
            "q_2's distance h from the tangent line": float(
                tangent[0] * offset[1] - tangent[1] * offset[0]
            ),
            "1.5 κ(0.5-) |q_1 - q_0|²": 1.5 * float(bends[0]) * reach**2,
        }
        if params["mode"] == "C0" and measured.geometric >= 1:
            out["note"] = (
                "C0 sets only the shared point, and q_1 still lies on the tangent line: "
                "drag q_1 off that line to see a kink."
            )
        return out

    @staticmethod
    def pieces_of(points) -> tuple:
        """The two pieces of ``points`` (``p_0 … p_3``, then ``q_1, q_2, q_3``), from the core."""
        p = np.asarray(points, dtype=float)
        return BezierCurve(p[:4]), BezierCurve(np.vstack([p[3:4], p[4:]]))

    @property
    def pieces(self) -> tuple:
        """The two pieces drawn, from the core."""
        return self.pieces_of(self.points)


def _curvature_at(curve, u: float) -> float:
    """``splinelab.curvature`` of a piece at ``u``; 0 where it has no velocity."""
    speed = float(np.hypot(*curve.derivative(u)))
    if speed <= 1e-12 * max(1.0, float(np.abs(curve.control_points).max())):
        return 0.0
    return float(curvature(curve, u))


def _rows(expr: dict, start: int, count: int) -> dict:
    return {"op": "rows", "of": expr, "start": start, "count": count}


def explore_continuity(mode: str = "G1", points=None, **options) -> ContinuityExplorer:
    """Lesson 00: two cubic Bézier pieces and the continuity of their join.

    The left piece has control points ``p_0 … p_3``, the right ``q_0 = p_3, q_1, q_2, q_3``.
    ``mode`` ("C0", "G1", "C1", "G2", "C2") sets the right piece's constrained points from
    the left piece (grey; see :func:`join_matrix`); the others can be dragged. In G1 and G2
    ``q_1`` lies on the tangent ray at ``β₁`` times the leg ``p_3 - p_2`` (the slider ``β₁``
    slides it along the dotted line); in G2 ``q_2`` is where both pieces have the same
    curvature, ``β₂`` sliding it along its dotted line. The arrows at the join are the
    legs ``p_3 - p_2`` and ``q_1 - q_0``, i.e. the one-sided velocities ``c'(0.5∓)/6``.
    The other panels: the speed ``|c'(t)|``, the direction of travel (the angle of the unit
    tangent, unwrapped) and the signed curvature ``κ`` against the global parameter
    ``t``, each piece on half of ``[0, 1]``, both one-sided curvatures at the join ringed.

    ``points``: the 7 points ``p_0 … p_3, q_1, q_2, q_3`` (default
    :data:`CONTINUITY_POINTS`). Readouts: ``"mode"``, ``"measured continuity"``
    (``str(splinelab.continuity(left, right))``, e.g. ``"C^1, G^1"``), ``"c'(0.5-), left"``,
    ``"c'(0.5+), right"`` (velocities in the global ``t``), the two speeds, the two
    curvatures ``"curvatures κ(0.5-), κ(0.5+)"``, and in C0 mode while the join is still
    G1 a note to drag ``q_1`` off the tangent line.
    """
    options.setdefault("editable", False)
    points = CONTINUITY_POINTS if points is None else points
    return ContinuityExplorer(points, join=mode, **options)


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


class PiecesExplorer(LiveFigure):
    """A Catmull-Rom spline drawn piece by piece, its knots marked, ``t`` on the knot line
    (drawn in the page)."""

    parameters = (Slider("t", 0.0, 1.0, 0.01, 0.3, "t"),)
    page_parameters = ("t",)
    min_points = 2
    max_points = 10

    def scene(self, n, params):
        curve = curve_map(lambda p: catmull_rom(p, ends="duplicate"), n)
        S = curve["S"]
        per = _per(S)
        knots = np.arange(S + 1) / S
        pieces = {"op": "pieces", "curve": "c", "per": per}
        at_knots = {"op": "cat", "of": [{"op": "each", "curve": "c", "u": 0.0},
                                        {"op": "at", "curve": "c", "t": 1.0}]}  # fmt: skip
        layers = []
        for i in range(S):
            color = _PIECE_CYCLE[i % len(_PIECE_CYCLE)]
            layers += [
                {"name": f"piece {i}", "kind": "line", "color": color, "width": 3, "z": 3,
                 "at": {"op": "rows", "of": pieces, "start": i * (per + 1), "count": per + 1}},
                {"name": f"interval {i}", "kind": "line", "panel": 1, "color": color,
                 "width": 7, "z": 2, "at": const([[knots[i], 0.0], [knots[i + 1], 0.0]])},
            ]  # fmt: skip
        ticks = np.repeat(np.column_stack([knots, np.zeros_like(knots)]), 2, axis=0)
        ticks[::2, 1], ticks[1::2, 1] = -0.25, 0.25
        layers += [
            {"name": "knots", "kind": "markers", "marker": "D", "hollow": True, "color": "#000",
             "size": 6, "z": 5, "at": at_knots},
            {"name": "cursor", "kind": "markers", "color": COLORS["cursor"], "edge": "#000",
             "size": 7, "z": 6, "extent": False, "at": {"op": "at", "curve": "c",
                                                        "t": {"param": "t"}}},
            {"name": "knot ticks", "kind": "line", "panel": 1, "group": 2, "color": "#000",
             "width": 2, "z": 4, "at": const(ticks)},
            {"name": "t", "kind": "markers", "panel": 1, "color": COLORS["cursor"],
             "edge": "#000", "size": 7, "z": 6,
             "at": {"op": "columns", "x": _t_pair(), "y": const([[0.0, 0.0]])}},
            {"name": "knot labels", "kind": "labels", "panel": 1,
             "text": [_fraction(k) for k in knots],
             "at": const(np.column_stack([knots, np.full_like(knots, -0.25)]))},
        ]  # fmt: skip
        return {
            "panels": [
                {"title": "a spline: polynomial pieces that meet at the knots",
                 "aria": "the pieces of a spline", "xlabel": "x", "ylabel": "y"},
                {"title": "the parameter t: an interval per piece, knots between",
                 "aria": "the parameter line", "equal": False,
                 "limits": [-0.03, 1.03, -1.0, 1.0], "xlabel": "t (knots labelled)"},
            ],
            "cols": 2,
            "aspect": 0.75,
            "curves": {"c": curve},
            "layers": layers,
            "legend": [
                {"label": "pieces (one colour each)", "color": _PIECE_CYCLE[0]},
                {"label": "points Pᵢ (drag)", "color": COLORS["points"], "kind": "dot"},
                {"label": "c(t_k) at the knots t_k: the pieces meet", "color": "#000",
                 "kind": "ring"},
                {"label": "c(t) and t", "color": COLORS["cursor"], "kind": "dot"},
            ],
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "c(t)", "value": {"op": "at", "curve": "c", "t": {"param": "t"}}},
            ],
        }  # fmt: skip

    def readouts(self, points, params):
        curve = catmull_rom(points, ends="duplicate")
        count = curve.n_segments
        knots = np.asarray(curve.breakpoints, dtype=float)
        t = params["t"]
        i = min(int(np.floor(t * count)), count - 1)
        u = t * count - i
        joins = {str(continuity(curve.segment(k), curve.segment(k + 1))) for k in range(count - 1)}
        return {
            "pieces": count,
            "knots t_k": ", ".join(_fraction(k) for k in knots),
            "piece at t": f"{i}, for t in [{_fraction(knots[i])}, {_fraction(knots[i + 1])}], "
            f"its own parameter u = {_number(u)}",
            "continuity at the inner knots": ", ".join(sorted(joins)) or "no inner knot",
        }

    @property
    def curve(self):
        """The spline drawn, from the core."""
        return catmull_rom(self.points, ends="duplicate")


def _number(x: float) -> str:
    x = float(x) + 0.0
    return "0" if abs(x) < 1e-12 else f"{x:.4g}"


def _t_pair() -> dict:
    """``[[t, t]]``: the slider's ``t`` as an array (a graph's abscissa)."""
    return {"op": "add", "of": [const([[1.0, 1.0]])], "scale": [{"param": "t"}]}


def explore_pieces(points, t: float = 0.3, **options) -> PiecesExplorer:
    """Lesson 00: the pieces and knots of a spline (Catmull-Rom, ``ends="duplicate"``).

    Each polynomial piece in its own colour; white diamonds mark ``c(t_k)``, where two
    pieces meet, at the knots ``t_k = k / S`` of the ``S`` pieces (for this interpolating
    spline they are the points themselves). Beside it, the parameter line: one coloured
    interval per piece, the knots as ticks, and ``t`` (the slider; the dot ``c(t)`` on the
    curve). Drag a point; click to add one (a new piece and a new knot), shift-click to
    remove one.

    Readouts: ``"pieces"``, ``"knots t_k"``, ``"t"``, ``"piece at t"`` (the piece, its
    interval and its own parameter ``u = S t - i``), ``"continuity at the inner knots"``
    (``splinelab.continuity`` of neighbouring pieces).
    """
    return PiecesExplorer(points, t=t, **options)
