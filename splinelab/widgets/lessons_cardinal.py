"""Lesson 04's figures, drawn in the page: the strain k (k = 1/2 is Catmull-Rom), one
segment's Hermite system solved in the open, local control, the Bézier form of every
segment, the choices at the ends, and the jump of the second derivative at the joins.

Each is a :class:`~splinelab.widgets.live.LiveFigure`: the core hands the page the
cardinal spline as a linear map of the points, ``A_0 + k A_1`` per segment, so a drag, the
``k`` slider and ``t`` are drawn in the page at once; the ends, closing the curve and the
number of points come from the kernel, and so do the readouts that need the core.
"""

from __future__ import annotations

from html import escape

import numpy as np

from .. import plotting
from ..bezier import BezierCurve
from ..cardinal import ENDS, CardinalSpline, phantom_points
from ..geometry import continuity, one_sided_derivatives
from ..polynomial import polynomial_from_constraints, vandermonde
from ._controls import Choice, Slider, Toggle
from .live import Button, LiveFigure, curve_map, linear_map

__all__ = [
    "CatmullRomExplorer",
    "SegmentExplorer",
    "LocalControlExplorer",
    "BezierEquivalenceExplorer",
    "EndsExplorer",
    "SecondDerivativeExplorer",
    "explore_cardinal",
    "explore_segment",
    "explore_local_control",
    "explore_bezier_equivalence",
    "explore_ends",
    "explore_second_derivative",
    "changed_segments",
    "parabola_steps",
    "spline_name",
]

CATMULL_ROM_K = 0.5
#: Samples of a whole curve (shared by its segments, every join among them).
SAMPLES = 256
C = plotting.COLORS


def _k_slider(label: str = "k") -> Slider:
    return Slider("k", -0.5, 1.5, 0.05, CATMULL_ROM_K, label)


def spline_name(k: float) -> str:
    """ "Catmull-Rom (k = 1/2)" at k = 1/2, else "cardinal, k = …"."""
    if abs(k - CATMULL_ROM_K) < 1e-12:
        return "Catmull-Rom (k = 1/2)"
    return f"cardinal, k = {k:.3g} (k = 1/2 is Catmull-Rom)"


def _name_readout(name: str = "spline") -> dict:
    return {
        "name": name,
        "param": "k",
        "cases": [[CATMULL_ROM_K, "Catmull-Rom (k = 1/2)"]],
        "format": "cardinal, k = {k} (k = 1/2 is Catmull-Rom)",
    }


def _cardinal(ends: str = "control", closed: bool = False):
    """``make(points, k)`` for :func:`curve_map`: the lesson's cardinal spline."""
    return lambda points, k: CardinalSpline(points, k, ends, closed)


def _per_segment(segments: int) -> int:
    return max(1, -(-SAMPLES // segments))


def _points_layer(closed: bool = False, panel: int = 0) -> dict:
    return {
        "name": f"polygon {panel}", "kind": "line", "at": {"op": "points"}, "panel": panel,
        "color": C["polygon"], "width": 1.2, "dash": [5, 4], "closed": closed, "z": 1,
    }  # fmt: skip


def _curve_layer(curve: str = "c", segments: int = 1, panel: int = 0, **style) -> dict:
    layer = {
        "name": f"curve {curve}", "kind": "line", "panel": panel, "color": C["curve"],
        "width": 2.5, "z": 3,
        "at": {"op": "sample", "curve": curve, "per": _per_segment(segments)},
    }  # fmt: skip
    layer.update(style)
    return layer


def _weakest_join(curve) -> str:
    """The continuity of the least smooth join between segments, and where it is."""
    if curve.n_segments < 2:
        return "one segment: no joins"
    pairs = [(i, i + 1) for i in range(curve.n_segments - 1)]
    if curve.closed:
        pairs.append((curve.n_segments - 1, 0))
    levels = [continuity(curve.segment(a), curve.segment(b)) for a, b in pairs]
    i = min(range(len(levels)), key=lambda j: (levels[j].parametric, levels[j].geometric))
    where = (i + 1) / curve.n_segments
    return f"{levels[i]} (the weakest join, at t = {where:.3g})"


# --------------------------------------------------------------------------- §1 k and Catmull-Rom
class CatmullRomExplorer(LiveFigure):
    """Lesson 04 §1: drag a point and only the nearby segments move; ``k`` is the strain
    (the button sets Catmull-Rom's 1/2); the green arrows are the tangents ``m_i / 3``,
    the Bézier handles; the green polygon is the Bézier form of the segment that holds
    ``c(t)``; the comb shows the curvature. ``ends`` is disabled while ``closed`` is on.
    """

    parameters = (
        _k_slider(),
        Choice("ends", ENDS, "control", "ends"),
        Toggle("closed", False, "closed"),
        Slider("t", 0.0, 1.0, 0.01, 0.5, "t"),
        Toggle("comb", False, "curvature comb"),
    )
    page_parameters = ("k", "t", "comb")
    buttons = (Button("k = ½: Catmull-Rom", "set the strain k to 1/2", k=CATMULL_ROM_K),)
    min_points = 2
    max_points = 24

    def minimum_points(self, params):
        if params["closed"]:
            return 3
        return 4 if params["ends"] == "control" else 2

    def needs(self, params):
        if params["closed"]:
            return "a closed CardinalExplorer"
        return f"CardinalExplorer with ends={params['ends']!r}"

    def _control(self, parameter):
        spec = super()._control(parameter)
        if parameter.name == "ends":
            spec.update(disabled_by="closed", disabled_reason="a closed curve has no ends")
        return spec

    def scene(self, n, params):
        make = _cardinal(params["ends"], params["closed"])
        curve = make(np.eye(n), 0.5)
        S = curve.n_segments
        knots = linear_map(lambda p: make(p, 0.5).knots, n)
        tangents = linear_map(lambda p, k: make(p, k).tangents, n, {"k": 0.5})
        handles = {
            "op": "rows", "of": {"op": "bezier", "curve": "c"}, "count": 4, "times": 4,
            "start_of": {"op": "segment_of", "curve": "c", "t": {"param": "t"}},
        }  # fmt: skip
        return {
            "panels": [
                {
                    "title": {
                        "param": "k",
                        "cases": [[CATMULL_ROM_K, "Catmull-Rom"]],
                        "format": "cardinal, k = {k}",
                    },
                    "aria": "the cardinal spline",
                }
            ],
            "aspect": 0.55,
            "curves": {"c": curve_map(make, n, {"k": 0.5})},
            "layers": [
                {
                    "name": "comb teeth",
                    "kind": "line",
                    "group": 2,
                    "when": "comb",
                    "color": C["comb"],
                    "width": 1,
                    "z": 0,
                    "at": {"op": "comb", "curve": "c", "count": 121, "part": "teeth"},
                },
                {
                    "name": "comb tips",
                    "kind": "line",
                    "when": "comb",
                    "color": C["comb"],
                    "width": 1.2,
                    "z": 0,
                    "at": {"op": "comb", "curve": "c", "count": 121, "part": "tips"},
                },
                _points_layer(params["closed"]),
                _curve_layer("c", S),
                {
                    "name": "tangents",
                    "kind": "arrows",
                    "from": knots,
                    "at": tangents,
                    "scale": 1 / 3,
                    "color": C["tangent"],
                    "width": 1.8,
                    "z": 4,
                },
                {
                    "name": "handles",
                    "kind": "line",
                    "at": handles,
                    "color": C["tangent"],
                    "width": 1.5,
                    "z": 5,
                },
                {
                    "name": "handle points",
                    "kind": "markers",
                    "at": handles,
                    "marker": "s",
                    "color": C["tangent"],
                    "size": 4,
                    "z": 5,
                },
                {
                    "name": "cursor",
                    "kind": "markers",
                    "color": C["cursor"],
                    "size": 6,
                    "edge": "#000",
                    "z": 6,
                    "extent": False,
                    "at": {"op": "at", "curve": "c", "t": {"param": "t"}},
                },
            ],
            "readouts": [
                _name_readout(),
                {"name": "k", "param": "k"},
                {"name": "t", "param": "t"},
                {"name": "c(t)", "value": {"op": "at", "curve": "c", "t": {"param": "t"}}},
                {
                    "name": "segment",
                    "value": {"op": "segment_of", "curve": "c", "t": {"param": "t"}},
                },
                {"name": "Bézier q_0 … q_3 of the segment", "value": handles},
                {"name": "tangents m_i", "value": tangents},
            ],
        }

    def readouts(self, points, params):
        curve = CardinalSpline(points, params["k"], params["ends"], params["closed"])
        return {"continuity": _weakest_join(curve)}

    @property
    def curve(self) -> CardinalSpline:
        """The spline drawn, from the core."""
        p = self.params
        return CardinalSpline(self.points, p["k"], p["ends"], p["closed"])


def explore_cardinal(
    points,
    k: float = 0.5,
    ends: str = "control",
    closed: bool = False,
    t: float = 0.5,
    comb: bool = False,
    **options,
) -> CatmullRomExplorer:
    """Lesson 04: drag a point and only the nearby segments move (local control).

    ``k`` is the strain (``k = 1/2``, the button, is Catmull-Rom); the green arrows are
    the tangents ``m_i / 3`` at the knots, i.e. the Bézier handles; the green polygon is
    the Bézier form ``q_0 … q_3`` of the segment that holds ``c(t)``.
    """
    return CatmullRomExplorer(points, k=k, ends=ends, closed=closed, t=t, comb=comb, **options)


# --------------------------------------------------------------------------- §2 one segment
_ROW_NAMES = ("c(0) = P₁", "c(1) = P₂", "c′(0) = k(P₂−P₀)", "c′(1) = k(P₃−P₁)")
_CONSTRAINTS = ((0.0, 0), (1.0, 0), (0.0, 1), (1.0, 1))  # (t, order) of each row


def _number(x: float) -> str:
    x = float(x) + 0.0
    return "0" if abs(x) < 1e-12 else f"{x:.4g}"


class SegmentExplorer(LiveFigure):
    """Lesson 04 §2: four points, one segment from ``P_1`` to ``P_2`` (bold); ``P_0`` and
    ``P_3`` only steer, through the tangents ``k (P_2 - P_0)`` at ``P_1`` and
    ``k (P_3 - P_1)`` at ``P_2`` (arrows at full length).

    Beside the figure, the segment's Hermite system (each condition's row and its right
    side) and the coefficients solved in the open with ``polynomial_from_constraints``;
    the readouts compare them with the spline's segment.
    """

    parameters = (_k_slider(),)
    page_parameters = ("k",)
    min_points = 4
    max_points = 4

    def scene(self, n, params):
        chords = linear_map(lambda p: p[[0, 2, 1, 3]], n)
        knots = linear_map(lambda p: p[1:3], n)
        tangents = linear_map(lambda p, k: k * np.array([p[2] - p[0], p[3] - p[1]]), n, {"k": 1})
        tips = {"op": "add", "of": [knots, tangents]}
        return {
            "panels": [
                {"title": "one segment: P₁ → P₂; P₀ and P₃ steer", "aria": "one cardinal segment"}
            ],
            "aspect": 0.62,
            "curves": {"c": curve_map(lambda p, k: CardinalSpline(p, k), n, {"k": 0.5})},
            "layers": [
                {
                    "name": "chords",
                    "kind": "line",
                    "group": 2,
                    "at": chords,
                    "color": C["polygon"],
                    "width": 1,
                    "dash": [2, 3],
                    "z": 1,
                },
                _curve_layer("c", 1, width=4.5),
                {
                    "name": "steering",
                    "kind": "markers",
                    "marker": "D",
                    "hollow": True,
                    "color": C["points"],
                    "size": 6,
                    "z": 6,
                    "at": linear_map(lambda p: p[[0, 3]], n),
                },
                {
                    "name": "tangents",
                    "kind": "arrows",
                    "from": knots,
                    "at": tangents,
                    "scale": 1.0,
                    "color": C["tangent"],
                    "width": 2,
                    "z": 4,
                },
                {
                    "name": "labels",
                    "kind": "labels",
                    "at": {"op": "cat", "of": [{"op": "points"}, tips]},
                    "text": ["P₀", "P₁", "P₂", "P₃", "k(P₂ − P₀)", "k(P₃ − P₁)"],
                },
            ],
        }

    def _system(self, points, params):
        k = params["k"]
        p0, p1, p2, p3 = points
        values = (p1, p2, k * (p2 - p0), k * (p3 - p1))
        constraints = [(t, order, v) for (t, order), v in zip(_CONSTRAINTS, values, strict=True)]
        by_hand = polynomial_from_constraints(constraints)
        matrix = np.vstack([vandermonde([t], 3, derivative=order) for t, order in _CONSTRAINTS])
        return values, by_hand, matrix

    def readouts(self, points, params):
        _, by_hand, _ = self._system(points, params)
        ours = CardinalSpline(points, params["k"]).segment(0).coefficients
        return {
            "max |a (solved) − spline.segment(0).coefficients|": float(
                np.abs(by_hand.coefficients - ours).max()
            ),
            "condition number of the matrix": by_hand.condition_number,
        }

    def side(self, points, params):
        values, by_hand, matrix = self._system(points, params)
        cell = 'style="padding: 0 0.3em; white-space: nowrap"'
        head = (
            f"<tr><th {cell}>condition</th><th {cell}>row</th>"
            f"<th {cell}>value</th><th {cell}>a<sub>j</sub> solved</th></tr>"
        )
        rows = "".join(
            f"<tr><td {cell}>{escape(name)}</td>"
            f"<td {cell}><code>{' '.join(_number(x) for x in row)}</code></td>"
            f"<td {cell}>({_number(rhs[0])}, {_number(rhs[1])})</td>"
            f"<td {cell}>({_number(a[0])}, {_number(a[1])})</td></tr>"
            for name, row, rhs, a in zip(
                _ROW_NAMES, matrix, values, by_hand.coefficients, strict=True
            )
        )
        return (
            f"<p>k = {_number(params['k'])}: row · a = value</p>"
            f'<table class="splinelab-system">{head}{rows}</table>'
        )


def explore_segment(points, k: float = 0.5, **options) -> SegmentExplorer:
    """Lesson 04 §2: drag ``P_0`` and ``P_3`` and watch the segment ``P_1 → P_2`` bend."""
    options.setdefault("editable", False)  # exactly four points
    return SegmentExplorer(points, k=k, **options)


# --------------------------------------------------------------------------- §3 local control
def changed_segments(before: CardinalSpline, after: CardinalSpline, rtol: float = 1e-12):
    """Indices of the segments of ``after`` that differ from ``before``.

    With as many segments, segment ``i`` is compared with segment ``i``; otherwise (a point
    was added or removed) a segment counts as changed if no segment of ``before`` has its
    coefficients. The tolerance is relative to the size of the coefficients.
    """
    from .live._scene import changed_segments as by_coefficients

    a = np.moveaxis(before.coefficients, 1, 0)  # (S, 4, d)
    b = np.moveaxis(after.coefficients, 1, 0)
    return by_coefficients(a, b, rtol)


class LocalControlExplorer(LiveFigure):
    """Lesson 04 §3: local control, seen. During a drag, the segments that changed since it
    began are highlighted; the readout names them (segment ``i`` runs from ``P_i`` to
    ``P_{i+1}``, as in the lesson) and counts them (at most 4). Click adds a point,
    shift-click removes one.
    """

    parameters = (_k_slider(), Choice("ends", ENDS, "control", "ends"))
    page_parameters = ("k",)
    min_points = 2
    max_points = 24

    def minimum_points(self, params):
        return 4 if params["ends"] == "control" else 2

    def needs(self, params):
        return f"LocalControlExplorer with ends={params['ends']!r}"

    def scene(self, n, params):
        make = _cardinal(params["ends"])
        S = make(np.eye(n), 0.5).n_segments
        first = 1 if params["ends"] == "control" else 0  # segment s starts at P_(s + first)
        per = _per_segment(S)
        return {
            "panels": [
                {"title": "local control: the highlighted segments moved", "aria": "local control"}
            ],
            "aspect": 0.55,
            "curves": {"c": curve_map(make, n, {"k": 0.5})},
            "layers": [
                {
                    "name": "changed",
                    "kind": "line",
                    "group": per + 1,
                    "color": C["highlight"],
                    "width": 9,
                    "alpha": 0.45,
                    "z": 2,
                    "extent": False,
                    "at": {"op": "changed", "curve": "c", "per": per, "rtol": 1e-12},
                },
                _points_layer(),
                _curve_layer("c", S),
                {
                    "name": "numbers",
                    "kind": "labels",
                    "text": [str(s + first) for s in range(S)],
                    "at": {"op": "each", "curve": "c", "u": 0.5},
                },
            ],
            "readouts": [
                {"name": "changed segments (P_i to P_i+1), i =", "changed_of": "c", "plus": first},
                {"name": "how many changed", "changed_of": "c", "as": "count"},
                {"name": "spline.segment(s) indices, s =", "changed_of": "c"},
            ],
        }

    def readouts(self, points, params):
        return {"segments": CardinalSpline(points, params["k"], params["ends"]).n_segments}

    @property
    def changed(self) -> list:
        """Segments (named by their first point ``P_i``) that changed during the drag."""
        value = self.all_readouts["changed segments (P_i to P_i+1), i ="]
        return [] if value == "none" else [int(s) for s in value.split(", ")]


def explore_local_control(
    points, k: float = 0.5, ends: str = "control", **options
) -> LocalControlExplorer:
    """Lesson 04 §3: drag a point; the segments that moved light up (at most four)."""
    return LocalControlExplorer(points, k=k, ends=ends, **options)


# --------------------------------------------------------------------------- §4 Bézier form
class BezierEquivalenceExplorer(LiveFigure):
    """Lesson 04 §4: the cardinal spline and, overlaid, every segment's Bézier control
    polygon ``q_0 … q_3``. The ``segment`` slider picks the segment whose ``q_0 … q_3``
    are labelled (and offers the segments there are)."""

    parameters = (_k_slider(), Slider("segment", 0, 22, 1, 0, "segment", integer=True))
    page_parameters = ("k", "segment")
    min_points = 4
    max_points = 24

    def _control(self, parameter):
        spec = super()._control(parameter)
        if parameter.name == "segment":
            spec["max_of"] = "segments"
        return spec

    def scene(self, n, params):
        S = CardinalSpline(np.eye(n), 0.5).n_segments
        chosen = {"param": "segment", "max": S - 1}
        bezier = {"op": "bezier", "curve": "c"}
        return {
            "panels": [
                {
                    "title": "every segment is a cubic Bézier curve",
                    "aria": "the Bézier form of every segment",
                }
            ],
            "aspect": 0.55,
            "limits": {"segments": S - 1},
            "curves": {"c": curve_map(lambda p, k: CardinalSpline(p, k), n, {"k": 0.5})},
            "layers": [
                {
                    "name": "chosen",
                    "kind": "line",
                    "color": C["cursor"],
                    "width": 7,
                    "alpha": 0.5,
                    "z": 2,
                    "at": {
                        "op": "rows",
                        "of": {"op": "pieces", "curve": "c", "per": 32},
                        "start": {**chosen, "times": 33},
                        "count": 33,
                    },
                },
                {
                    "name": "polygons",
                    "kind": "line",
                    "group": 4,
                    "at": bezier,
                    "color": C["tangent"],
                    "width": 1.3,
                    "dash": [5, 3],
                    "z": 3,
                },
                {
                    "name": "handles",
                    "kind": "markers",
                    "marker": "s",
                    "at": bezier,
                    "color": C["tangent"],
                    "size": 4,
                    "z": 4,
                },
                _curve_layer("c", S),
                {
                    "name": "labels",
                    "kind": "labels",
                    "text": ["q₀", "q₁", "q₂", "q₃"],
                    "color": C["tangent"],
                    "at": {"op": "rows", "of": bezier, "start": {**chosen, "times": 4}, "count": 4},
                },
            ],
            "readouts": [
                {"name": "k", "param": "k"},
                {"name": "labelled segment", "param": "segment", "max": S - 1},
                {
                    "name": "q_0 … q_3 of the segment",
                    "value": {
                        "op": "rows",
                        "of": bezier,
                        "start": {**chosen, "times": 4},
                        "count": 4,
                    },
                },
            ],
        }

    def readouts(self, points, params):
        curve = CardinalSpline(points, params["k"])
        q = curve.to_bezier()
        u = np.linspace(0.0, 1.0, 33)
        difference = max(
            float(np.abs(BezierCurve(q[s])(u) - curve.segment(s)(u)).max())
            for s in range(curve.n_segments)
        )
        return {"segments": curve.n_segments, "max |spline − Bézier segments|": difference}


def explore_bezier_equivalence(
    points, k: float = 0.5, segment: int = 0, **options
) -> BezierEquivalenceExplorer:
    """Lesson 04 §4: drag the points; every segment's Bézier polygon follows."""
    return BezierEquivalenceExplorer(points, k=k, segment=segment, **options)


# --------------------------------------------------------------------------- §5 ends
#: The panels of :class:`EndsExplorer`: (title, ends, closed).
PANELS = (
    ("ends='control'", "control", False),
    ("ends='duplicate'", "duplicate", False),
    ("ends='reflect'", "reflect", False),
    ("closed=True", "control", True),
)


class EndsExplorer(LiveFigure):
    """Lesson 04 §5: the same points (drag them in the first panel) with each end
    convention, and closed. Phantom points are hollow; the start of each curve is the
    orange dot; the readouts give each curve's number of segments and where it starts."""

    parameters = (_k_slider(),)
    page_parameters = ("k",)
    min_points = 4
    max_points = 24

    def scene(self, n, params):
        curves, layers, readouts = {}, [], []
        for i, (title, ends, closed) in enumerate(PANELS):
            name = f"c{i}"
            make = _cardinal(ends, closed)
            S = make(np.eye(n), 0.5).n_segments
            curves[name] = curve_map(make, n, {"k": 0.5})
            layers.append(_points_layer(closed, panel=i))
            layers.append(_curve_layer(name, S, panel=i))
            if not closed:
                layers.append({
                    "name": f"phantoms {i}", "kind": "markers", "hollow": True, "panel": i,
                    "color": C["points"], "size": 6, "z": 6,
                    "at": linear_map(lambda p, ends=ends: phantom_points(p, ends), n),
                })  # fmt: skip
            start = {"op": "at", "curve": name, "t": 0.0}
            layers.append({
                "name": f"start {i}", "kind": "markers", "panel": i, "color": C["cursor"],
                "edge": "#000", "size": 5, "z": 7, "at": start,
            })  # fmt: skip
            readouts.append({"name": f"{title}: starts at", "value": start})
        return {
            "panels": [{"title": title, "aria": "the end conventions"} for title, _, _ in PANELS],
            "cols": 2,
            "aspect": 0.62,
            "shared": True,
            "points_in_every_panel": True,
            "curves": curves,
            "layers": layers,
            "readouts": readouts,
        }

    def readouts(self, points, params):
        return {
            f"{title}: segments": CardinalSpline(points, params["k"], ends, closed).n_segments
            for title, ends, closed in PANELS
        }

    @property
    def curves(self) -> list:
        """The four splines drawn, in the order of :data:`PANELS`."""
        return [
            CardinalSpline(self.points, self.params["k"], ends, closed)
            for _, ends, closed in PANELS
        ]


def explore_ends(points, k: float = 0.5, **options) -> EndsExplorer:
    """Lesson 04 §5: ends='control', 'duplicate', 'reflect' and closed, side by side."""
    return EndsExplorer(points, k=k, **options)


# --------------------------------------------------------------------------- §6 is it C²?
def _vector(v) -> str:
    return "(" + ", ".join(_number(x) for x in v) + ")"


def _point_name(j: int) -> str:
    """``P`` with the index ``j`` as subscript digits: a readout's value is plain text."""
    return "P" + str(j).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


def _parabola_basis(n: int) -> np.ndarray:
    i = np.arange(n, dtype=float)
    return np.column_stack([np.ones_like(i), i, i * i])


def parabola_steps(points) -> np.ndarray:
    """The points at equal steps ``i = 0, 1, …`` along the parabola ``a + b i + c i²``
    nearest ``points`` (least squares in each coordinate)."""
    points = np.asarray(points, dtype=float)
    basis = _parabola_basis(points.shape[0])
    coefficients, *_ = np.linalg.lstsq(basis, points, rcond=None)
    return basis @ coefficients


class SecondDerivativeExplorer(LiveFigure):
    """Lesson 04 §6: is the spline C²? At every inner point ``P_j`` (``ends="duplicate"``,
    so segment ``i`` runs from ``P_i`` to ``P_{i+1}``) the second derivative of the
    segment arriving (``c''`` at its ``u = 1``) and of the segment leaving (at ``u = 0``),
    as arrows ``c''/6`` from ``P_j``, and the jump between their tips.

    The readouts give each join (before, after, the jump), the largest jump and where the
    spline is C², from :func:`splinelab.geometry.one_sided_derivatives`, and a check of
    them from the velocity alone. Ticking ``parabola`` keeps the points at equal steps
    along the nearest parabola: there Catmull-Rom is C², any other ``k`` is not.
    """

    parameters = (_k_slider(), Toggle("parabola", False, "equal steps on a parabola"))
    page_parameters = ("k",)
    min_points = 3
    max_points = 12
    #: The arrows are the second derivatives divided by this (for a cubic Bézier
    #: segment, c''(0)/6 = q_0 - 2 q_1 + q_2: the size of its polygon's legs).
    arrow_scale = 6.0
    #: A jump at most this, relative to the size of the drawing, counts as none.
    tolerance = 1e-9

    def constraint(self, n, params):
        if not params["parabola"]:
            return None
        basis = _parabola_basis(n)
        return basis @ np.linalg.lstsq(basis, np.eye(n), rcond=None)[0]

    def scene(self, n, params):
        S = n - 1
        joins = linear_map(lambda p: p[1:-1], n)
        before = {
            "op": "rows",
            "of": {"op": "each", "curve": "c", "u": 1.0, "order": 2, "local": True},
            "start": 0,
            "count": S - 1,
        }
        after = {
            "op": "rows",
            "of": {"op": "each", "curve": "c", "u": 0.0, "order": 2, "local": True},
            "start": 1,
            "count": S - 1,
        }
        w = 1 / self.arrow_scale
        orange, sky = plotting.PALETTE["orange"], plotting.PALETTE["sky_blue"]
        return {
            "panels": [
                {
                    "title": "is it C²? c″ on both sides of every join",
                    "aria": "second derivatives at the joins",
                }
            ],
            "aspect": 0.42,
            "curves": {
                "c": curve_map(lambda p, k: CardinalSpline(p, k, "duplicate"), n, {"k": 0.5})
            },
            "layers": [
                _curve_layer("c", S),
                {
                    "name": "before",
                    "kind": "arrows",
                    "from": joins,
                    "at": before,
                    "scale": w,
                    "color": orange,
                    "width": 2,
                    "z": 4,
                },
                {
                    "name": "after",
                    "kind": "arrows",
                    "from": joins,
                    "at": after,
                    "scale": w,
                    "color": sky,
                    "width": 2,
                    "z": 4,
                },
                {
                    "name": "jumps",
                    "kind": "line",
                    "group": 2,
                    "color": "#000",
                    "width": 1.2,
                    "dash": [4, 3],
                    "z": 5,
                    "at": {
                        "op": "interleave",
                        "of": [
                            {"op": "add", "of": [joins, before], "scale": [1, w]},
                            {"op": "add", "of": [joins, after], "scale": [1, w]},
                        ],
                    },
                },
                {
                    "name": "smooth",
                    "kind": "markers",
                    "hollow": True,
                    "color": C["tangent"],
                    "size": 9,
                    "z": 6,
                    "extent": False,
                    "at": {
                        "op": "small",
                        "values": {"op": "add", "of": [after, before], "scale": [1, -1]},
                        "at": joins,
                        "tol": self.tolerance,
                        "scale_of": [{"op": "points"}, before, after],
                    },
                },
            ],
            "legend": [
                {"label": "c″/6 arriving (segment before, u = 1)", "color": orange},
                {"label": "c″/6 leaving (segment after, u = 0)", "color": sky},
                {"label": "the jump", "color": "#000", "dash": True},
                {"label": "no jump: C² at this join", "color": C["tangent"], "kind": "ring"},
            ],
        }

    def readouts(self, points, params):
        spline = CardinalSpline(points, params["k"], "duplicate")
        before, after = one_sided_derivatives(spline, 2)
        jumps = after - before
        n = spline.n_segments
        # the check: c' is quadratic on a segment and continuous at a join (C^1), so the
        # three-point one-sided differences of c' give c'' on either side exactly
        h = 0.25 / n
        t = np.arange(1, n) / n
        v = [spline.derivative(t + s * h) for s in (-2, -1, 0, 1, 2)]
        by_differences = (
            (3 * v[2] - 4 * v[1] + v[0]) / (2 * h) / n**2,
            (-3 * v[2] + 4 * v[3] - v[4]) / (2 * h) / n**2,
        )
        agree = max(
            float(np.abs(by_differences[0] - before).max()),
            float(np.abs(by_differences[1] - after).max()),
        )
        from .live._scene import drawing_scale

        size = np.abs(jumps).max(axis=1)
        smooth = size <= self.tolerance * drawing_scale(points, before, after)
        readouts: dict = {}
        for j, (b, a, jump) in enumerate(zip(before, after, jumps, strict=True), start=1):
            readouts[f"c″ at {_point_name(j)}: before → after, jump"] = (
                f"{_vector(b)} → {_vector(a)}, jump {_vector(jump)}"
            )
        largest = int(np.argmax(size))
        where = ", ".join(_point_name(j + 1) for j in np.flatnonzero(smooth))
        readouts["largest |jump|"] = (
            f"{_number(np.hypot(*jumps[largest]))} at {_point_name(largest + 1)}"
        )
        readouts["C² at"] = where or "no join"
        readouts["one-sided differences of c′(t) agree to"] = agree
        return readouts


def explore_second_derivative(
    points, k: float = 0.5, parabola: bool = False, **options
) -> SecondDerivativeExplorer:
    """Lesson 04 §6: drag the points, slide ``k``: does ``c''`` jump at the joins?

    ``parabola`` puts the points at equal steps along the nearest parabola.
    """
    return SecondDerivativeExplorer(points, k=k, parabola=parabola, **options)
