"""Lesson 03's figures, drawn in the page: de Casteljau, the quadratic by hand, Bernstein
weights, the hodograph, and the properties (affine invariance, variation diminishing,
convex hull and linear precision, subdivision and degree elevation).

Each is a :class:`~splinelab.widgets.live.LiveFigure`. A Bézier curve is drawn in the page
by the lerp cascade (the scene's ``casteljau``: convex weights, as accurate as the core at
every degree) of its control points, so a drag and the ``t`` slider (and its play button)
are drawn at once; what is not linear in the points (the convex hull, a line's
crossings) is the core's computation, copied into the page for the offline edition and
held to the core by the tests. Degrees, depths and the affine map come from the kernel,
and so do the readouts and tables that need the core.
"""

from __future__ import annotations

from html import escape

import numpy as np

from .. import plotting
from .._validation import as_int, as_points, as_vector
from ..bezier import (
    BezierCurve,
    bernstein_basis,
    de_casteljau,
    polygon_distances,
    subdivide,
)
from ..geometry import convex_hull, distance_outside, line_crossings
from ..plotting import insertion_index
from ._controls import Slider, Toggle
from .live import LiveFigure, const, format_readout
from .live._scene import affine_matrix, drawing_scale, encode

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
    "affine_map",
    "convex_hull",
    "line_crossings",
]

#: The highest degree the lesson's figures offer (the prose says "up to degree 8").
MAX_DEGREE = 8
#: Steps of the play button over t ∈ [0, 1].
PLAY_STEPS = 100
#: Samples of a curve (and its end).
SAMPLES = 257
C = plotting.COLORS
P = plotting.PALETTE
POINTS = {"op": "points"}
T = {"param": "t"}


def _t_slider(default: float) -> Slider:
    return Slider("t", 0.0, 1.0, 0.01, default, "t")


def _sub(i) -> str:
    return str(i).translate(str.maketrans("0123456789-N", "₀₁₂₃₄₅₆₇₈₉₋ₙ"))


def _sup(r) -> str:
    return "⁽" + str(r).translate(str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")) + "⁾"


def apply(matrix, of: dict) -> dict:
    """``matrix @ of``: a fixed linear map of another expression's rows."""
    return {"op": "apply", "m": encode(np.atleast_2d(np.asarray(matrix, dtype=float))), "of": of}


def select(rows, count: int) -> np.ndarray:
    """The 0/1 matrix that picks ``rows`` out of ``count``."""
    out = np.zeros((len(rows), count))
    out[np.arange(len(rows)), rows] = 1.0
    return out


def cascade(of: dict = POINTS, t=T) -> dict:
    """Every level of the de Casteljau cascade of ``of`` at ``t``, stacked."""
    return {"op": "casteljau", "of": of, "t": t, "part": "levels"}


def samples(of: dict = POINTS, count: int = SAMPLES, group: int | None = None) -> dict:
    """The Bézier curve of ``of`` (every ``group`` rows) at ``count`` equal steps of t."""
    expr = {"op": "casteljau", "of": of, "part": "point", "samples": count}
    if group is not None:
        expr["group"] = group
    return expr


def point_at(of: dict = POINTS, t=T, group: int | None = None) -> dict:
    """The Bézier curve of ``of`` (every ``group`` rows) at ``t``."""
    expr = {"op": "casteljau", "of": of, "part": "point", "t": t}
    if group is not None:
        expr["group"] = group
    return expr


def level_start(n: int, r: int) -> int:
    """The first row of level ``r`` in the stacked cascade of ``n`` points."""
    return sum(n - q for q in range(r))


def level(n: int, r: int, of: dict | None = None) -> dict:
    """Level ``r`` of the cascade (``n`` points) at ``t``."""
    return {
        "op": "rows", "of": of or cascade(), "start": level_start(n, r), "count": n - r,
    }  # fmt: skip


def _polygon(panel: int = 0, dash=(5, 4), **style) -> dict:
    layer = {
        "name": f"polygon {panel}", "kind": "line", "at": POINTS, "panel": panel,
        "color": C["polygon"], "width": 1.2, "dash": list(dash), "z": 1,
    }  # fmt: skip
    layer.update(style)
    return layer


def _curve(at: dict | None = None, name: str = "curve", **style) -> dict:
    layer = {
        "name": name, "kind": "line", "at": at or samples(), "color": C["curve"],
        "width": 2.5, "z": 3,
    }  # fmt: skip
    layer.update(style)
    return layer


def _cursor(at: dict, name: str = "cursor", **style) -> dict:
    layer = {
        "name": name, "kind": "markers", "at": at, "color": C["cursor"], "edge": "#000",
        "size": 6, "z": 7, "extent": False,
    }  # fmt: skip
    layer.update(style)
    return layer


def _vector_html(v) -> str:
    return escape(format_readout(np.asarray(v, dtype=float)))


# --------------------------------------------------------------------------- 1. de Casteljau
class DeCasteljauExplorer(LiveFigure):
    """Lesson 03 §1: drag the control points; ``t`` (or the play button) runs the cascade.

    Every level of de Casteljau's cascade is drawn (``levels`` shows or hides the inner
    ones); up to degree 4 every point of every level is named (``P_i^(r)``), above each
    level gets one label, ``level r``. Degrees 1 … 11: click adds a control point,
    shift-click removes one.

    The last level's segment, ``P_0^(N-1) P_1^(N-1)``, is drawn in the tangent's colour
    and continued (dashed) as the tangent line at ``c(t)``; the arrow from ``c(t)`` is
    ``c'(t)/N = P_1^(N-1) - P_0^(N-1)``. The readouts put ``N (P_1^(N-1) - P_0^(N-1))``
    beside ``BezierCurve.derivative(t)``.
    """

    parameters = (_t_slider(0.5), Toggle("levels", True, "levels"))
    page_parameters = ("t", "levels")
    min_points = 2
    max_points = 12
    #: Up to this many labelled points (degree 4), each point of a level is named.
    max_point_labels = 15
    #: The inner levels' colours (the last level wears the tangent's).
    level_colors = (P["sky_blue"], P["reddish_purple"])
    #: How far the tangent line runs past the last segment, in lengths of the segment.
    tangent_reach = 0.6
    play_parameter = "t"
    play_steps = PLAY_STEPS
    play_stride = 1
    play_interval = 60  # ms
    play_label = "play t"

    def needs(self, params):
        return "explore_bezier"

    def scene(self, n, params):
        N = n - 1
        levels = cascade()
        last = level_start(n, N)
        first = {"op": "rows", "of": levels, "start": level_start(n, N - 1), "count": 1}
        second = {"op": "rows", "of": levels, "start": level_start(n, N - 1) + 1, "count": 1}
        position = {"op": "rows", "of": levels, "start": last, "count": 1}
        velocity = {"op": "add", "of": [second, first], "scale": [1, -1]}  # c'(t) / N
        reach = self.tangent_reach
        tangent_line = {
            "op": "cat",
            "of": [
                {"op": "add", "of": [first, second], "scale": [1 + reach, -reach]},
                {"op": "add", "of": [second, first], "scale": [1 + reach, -reach]},
            ],
        }
        layers = [_polygon(), _curve()]
        names = [f"P{_sub(i)}" for i in range(n)]
        level_names, level_at = [], []
        each_point = self.max_point_labels >= N * (N + 1) // 2 + N + 1
        for r in range(1, N):
            color = C["tangent"] if r == N - 1 else self.level_colors[(r - 1) % 2]
            at = level(n, r, levels)
            layers.append({
                "name": f"level {r}", "kind": "line", "at": at, "color": color,
                "width": 2.4 if r == N - 1 else 1.4, "z": 4 if r == N - 1 else 2,
                **({} if r == N - 1 else {"when": "levels"}),
            })  # fmt: skip
            layers.append({
                "name": f"level {r} points", "kind": "markers", "at": at, "color": color,
                "size": 3.5, "z": 5, **({} if r == N - 1 else {"when": "levels"}),
            })  # fmt: skip
            if each_point:
                level_names += [f"P{_sub(i)}{_sup(r)}" for i in range(n - r)]
                level_at.append(at)
            else:  # one label a level, at its first or last point, alternately
                level_names.append(f"level {r}")
                level_at.append({
                    "op": "rows", "of": levels, "count": 1,
                    "start": level_start(n, r) + (0 if r % 2 else n - r - 1),
                })  # fmt: skip
        tip = {"op": "add", "of": [position, velocity]}
        layers += [
            {
                "name": "tangent line", "kind": "line", "at": tangent_line, "color": C["tangent"],
                "width": 1.2, "dash": [6, 4], "z": 3, "extent": False,
            },
            {
                "name": "velocity", "kind": "arrows", "from": position, "at": velocity,
                "scale": 1.0, "color": C["tangent"], "width": 2, "z": 6,
            },
            _cursor(position),
            {
                "name": "names", "kind": "labels", "text": ["c(t)", *names, "c′(t)/N"],
                "at": {"op": "cat", "of": [position, POINTS, tip]},
            },
        ]  # fmt: skip
        if level_at:
            layers.append({
                "name": "level names", "kind": "labels", "when": "levels",
                "text": level_names, "color": "#444", "at": {"op": "cat", "of": level_at},
            })  # fmt: skip
        legend = [
            {"label": f"level {r}", "color": self.level_colors[(r - 1) % 2]}
            for r in range(1, min(N - 1, 3))
        ]
        legend += [
            {"label": "last level P₀⁽ᴺ⁻¹⁾P₁⁽ᴺ⁻¹⁾: the tangent at c(t)", "color": C["tangent"]},
            {"label": "arrow c′(t)/N = P₁⁽ᴺ⁻¹⁾ − P₀⁽ᴺ⁻¹⁾", "color": C["tangent"], "kind": "arrow"},
        ]
        return {
            "panels": [
                {"title": f"de Casteljau, degree N = {N}", "aria": "the de Casteljau cascade"}
            ],
            "aspect": 0.55,
            "curves": {},
            "layers": layers,
            "legend": legend,
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "c(t)", "value": position},
                {
                    "name": "c'(t) = N (P_1^(N-1) - P_0^(N-1))",
                    "value": {"op": "add", "of": [second, first], "scale": [N, -N]},
                },
            ],
        }

    def readouts(self, points, params):
        t, N = params["t"], points.shape[0] - 1
        curve = BezierCurve(points)
        levels = de_casteljau(points, t)
        cascade_value = N * (levels[-2][1] - levels[-2][0])
        derivative = curve.derivative(t)
        return {
            "degree N": N,
            "c'(t)": derivative,  # BezierCurve.derivative(t)
            "|difference|": float(np.abs(cascade_value - derivative).max()),
            "c'(0) = N (P_1 - P_0)": N * (points[1] - points[0]),
            "c'(1) = N (P_N - P_N-1)": N * (points[-1] - points[-2]),
            "weights B_i^N(t)": bernstein_basis(N, t),
        }

    @property
    def curve(self) -> BezierCurve:
        """The curve drawn, from the core."""
        return BezierCurve(self.points)


def explore_bezier(points, t: float = 0.5, levels: bool = True, **options) -> DeCasteljauExplorer:
    """Lesson 03: drag the control points; ``t`` (or the play button) runs the cascade.

    Every level of de Casteljau's cascade is drawn and labelled (``P_i^(r)`` up to degree
    4, ``level r`` above); click adds a control point (up to degree 11), shift-click
    removes one.
    """
    return DeCasteljauExplorer(points, t=t, levels=levels, **options)


# --------------------------------------------------------------------------- 2. quadratic
class QuadraticExplorer(LiveFigure):
    """Lesson 03 §2: the quadratic Bézier curve expanded by hand, live.

    Beside the figure: the two first-level lerps with their numbers, then
    ``c(t) = (1-t)² P_0 + 2t(1-t) P_1 + t² P_2`` with each weight's value, and the end
    tangents. The arrows are the end tangents at half length, ``c'(0)/2 = P_1 - P_0``
    leaving ``P_0`` and ``c'(1)/2 = P_2 - P_1`` arriving at ``P_2``: along the legs.
    """

    parameters = (_t_slider(0.3),)
    page_parameters = ("t",)
    min_points = 3
    max_points = 3

    def needs(self, params):
        return "explore_quadratic"

    def scene(self, n, params):
        levels = cascade()
        first = level(3, 1, levels)
        position = {"op": "rows", "of": levels, "start": 5, "count": 1}
        legs = apply([[-1, 1, 0], [0, -1, 1]], POINTS)  # c'(0)/2, c'(1)/2
        along = apply([[0.4, 0.6, 0], [0, 0.4, 0.6]], POINTS)
        return {
            "panels": [{"title": "quadratic Bézier: two rounds of lerp", "aria": "the quadratic"}],
            "aspect": 0.6,
            "curves": {},
            "point_names": ["P₀", "P₁", "P₂"],
            "layers": [
                _polygon(),
                _curve(),
                {
                    "name": "level 1",
                    "kind": "line",
                    "at": first,
                    "color": C["levels"][0],
                    "width": 1.6,
                    "z": 4,
                },
                {
                    "name": "level 1 points",
                    "kind": "markers",
                    "at": first,
                    "color": C["levels"][0],
                    "size": 4,
                    "z": 5,
                },
                {
                    "name": "end tangents",
                    "kind": "arrows",
                    "from": apply(select([0, 1], 3), POINTS),
                    "at": legs,
                    "scale": 1.0,
                    "color": C["tangent"],
                    "width": 2,
                    "z": 4,
                },
                _cursor(position),
                {
                    "name": "labels",
                    "kind": "labels",
                    "text": ["c(t)", "P₀", "P₁", "P₂", "P₀⁽¹⁾", "P₁⁽¹⁾"],
                    "at": {"op": "cat", "of": [position, POINTS, first]},
                },
                {
                    "name": "tangent names",
                    "kind": "labels",
                    "color": C["tangent"],
                    "text": ["c′(0)/2", "c′(1)/2"],
                    "at": along,
                },
            ],
            "readouts": [{"name": "t", "param": "t"}, {"name": "c(t)", "value": position}],
        }

    def _terms(self, points, t):
        levels = de_casteljau(points, t)
        weights = bernstein_basis(2, t)
        return {
            "level": levels[1],
            "weights": weights,
            "position": weights @ points,
            "end_tangents": np.array(
                [2.0 * (points[1] - points[0]), 2.0 * (points[2] - points[1])]
            ),
        }

    def readouts(self, points, params):
        d = self._terms(points, params["t"])
        return {
            "weights (1-t)², 2t(1-t), t²": d["weights"],
            "c(t) = Σ weights · P_i": d["position"],
        }

    def side(self, points, params):
        t = params["t"]
        d = self._terms(points, t)
        p = [_vector_html(x) for x in points]
        w = d["weights"]
        s, u = format_readout(t), format_readout(1 - t)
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
                " + ".join(f"{format_readout(x)}·{q}" for x, q in zip(w, p, strict=True)),
                d["position"],
            ),
            (f"c′(0) = 2({names[1]} − {names[0]})", f"2·({p[1]} − {p[0]})", d["end_tangents"][0]),
            (f"c′(1) = 2({names[2]} − {names[1]})", f"2·({p[2]} − {p[1]})", d["end_tangents"][1]),
        ]
        body = "".join(
            f"<tr><td>{name}</td><td>= {numbers}</td><td>= <b>{_vector_html(value)}</b></td></tr>"
            for name, numbers, value in rows
        )
        weights = ", ".join(format_readout(x) for x in w)
        return (
            f"<p>t = {s}; weights (1−t)², 2t(1−t), t² = {weights} "
            f"(sum {format_readout(w.sum())})</p>"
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


def _weighted(N: int, values) -> dict:
    """Rows ``Σ_j B_j^N(t) V_{k,j}`` for each ``k``: the Bézier curves (one a group of
    ``N + 1`` constant rows) at ``t``, i.e. the weights at ``t`` applied to constants."""
    values = np.asarray(values, dtype=float).reshape(-1, N + 1, 2)
    return point_at(const(values.reshape(-1, 2)), group=N + 1)


class BernsteinExplorer(LiveFigure):
    """Lesson 03 §3: the Bernstein polynomials ``B_i^N``, their values at ``t`` as bars
    (which sum to 1), and a control polygon of ``N + 1`` points whose curve they blend.

    The ``degree`` slider sets ``N`` (1 … 8); each degree keeps its own dragged polygon
    (a new degree starts from an arch). Clicking adds a point, shift-click removes one:
    the degree follows. The halo around each control point grows with its weight.
    ``B_i^N`` keeps its colour (``plotting.BERNSTEIN_COLORS[i]``) whatever ``N``.
    """

    parameters = (
        Slider("degree", 1, MAX_DEGREE, 1, 3, "degree N", integer=True),
        _t_slider(0.3),
    )
    page_parameters = ("t",)
    min_points = 2
    max_points = MAX_DEGREE + 1
    #: Vertices of a halo, and its radius at weight 1 (of the size of the first polygon).
    halo_vertices = 24
    halo_reach = 0.12

    def __init__(self, points, **kwargs):
        self.polygons: dict[int, np.ndarray] = {}
        start = np.asarray(points, dtype=float)
        size = float(np.hypot(*np.ptp(start, axis=0))) if start.ndim == 2 and start.size else 1.0
        self.halo_radius = self.halo_reach * (size if size > 0 else 1.0)
        super().__init__(points, **kwargs)

    def needs(self, params):
        return "explore_bernstein"

    def resolve(self, points, params):
        n = points.shape[0]
        if n != params["degree"] + 1:
            current = self.params["degree"] if hasattr(self, "widget") else params["degree"]
            if params["degree"] != current:  # the slider moved: that degree's polygon
                self.polygons[current] = self.points
                points = self.polygons.get(params["degree"])
                if points is None:
                    points = _default_polygon(params["degree"])
            else:  # a point was added or removed: the degree follows
                if not 2 <= n <= MAX_DEGREE + 1:
                    raise ValueError(f"the degree must be in [1, {MAX_DEGREE}], got {n - 1}")
                params = {**params, "degree": n - 1}
        return points, params

    def scene(self, n, params):
        N = n - 1
        colors = [plotting.BERNSTEIN_COLORS[i] for i in range(n)]
        eye = np.eye(n)
        position = point_at()
        # B_i^N against t is the Bézier curve of the points (j/N, δ_ij) (linear precision
        # in x): its graph, its dot (t, B_i(t)) and its bar (i, B_i(t)) are lerp cascades
        # of N + 1 constant points each
        graphs = [np.stack([np.linspace(0, 1, n), eye[i]], axis=1) for i in range(n)]
        dots = [_weighted(N, graph) for graph in graphs]
        bars = [_weighted(N, np.stack([np.full(n, float(i)), eye[i]], axis=1)) for i in range(n)]
        angles = np.linspace(0.0, 2 * np.pi, self.halo_vertices, endpoint=False)
        circle = self.halo_radius * np.column_stack([np.cos(angles), np.sin(angles)])
        # halo i: the circle scaled by B_i(t) (column 1 of its dot) around P_i
        rims = {"op": "outer", "of": const(circle), "by": {"op": "cat", "of": dots}, "col": 1}
        centres = {"op": "repeat", "of": POINTS, "each": self.halo_vertices}
        halo = {"op": "add", "of": [centres, rims]}
        cursor_line = point_at(const([[0, 0], [1, 0], [0, 1.05], [1, 1.05]]), group=2)
        layers = [
            {
                "name": "halos", "kind": "fill", "at": halo, "group": self.halo_vertices,
                "color": C["cursor"], "alpha": 0.35, "z": 0, "extent": False,
            },
            _polygon(),
            _curve(),
            _cursor(position),
            {
                "name": "t line", "kind": "line", "panel": 1, "at": cursor_line,
                "color": C["cursor"], "width": 1.5, "z": 1,
            },
        ]  # fmt: skip
        for i in range(n):
            layers.append({
                "name": f"B{i}", "kind": "line", "panel": 1, "color": colors[i], "width": 2,
                "z": 2, "at": {"op": "casteljau", "of": const(graphs[i]), "part": "point",
                               "samples": SAMPLES},
            })  # fmt: skip
        layers.append({
            "name": "weights", "kind": "markers", "panel": 1, "color": C["cursor"],
            "edge": "#000", "size": 4.5, "z": 3, "at": {"op": "cat", "of": dots},
        })  # fmt: skip
        for i in range(n):
            layers.append({
                "name": f"bar {i}", "kind": "bars", "panel": 2, "at": bars[i], "bar": 0.7,
                "color": colors[i], "z": 2,
            })  # fmt: skip
        return {
            "panels": [
                {"title": "c(t) = Σ Bᵢᴺ(t) Pᵢ", "aria": "the curve the weights blend"},
                {
                    "title": f"Bernstein polynomials Bᵢ{_sup(N)[1:-1]}(t)",
                    "equal": False,
                    "limits": [0.0, 1.0, 0.0, 1.05],
                    "xlabel": "t",
                },
                {
                    "title": "weights at t",
                    "equal": False,
                    "xlabel": "i",
                    "limits": [-0.6, N + 0.6, 0.0, 1.05],
                },
            ],
            "cols": 3,
            "aspect": 0.9,
            "curves": {},
            "layers": layers,
            "legend": [
                *({"label": f"B{_sub(i)}{_sup(N)[1:-1]}", "color": colors[i]} for i in range(n)),
                {"label": "t (weights: the dots)", "color": C["cursor"]},
            ],
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "c(t) = Σ B_i^N(t) P_i", "value": position},
            ],
        }

    def readouts(self, points, params):
        weights = bernstein_basis(points.shape[0] - 1, params["t"])
        return {
            "degree N": points.shape[0] - 1,
            "weights B_i^N(t)": weights,
            "sum of weights": float(weights.sum()),
        }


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
def _hodograph_points(p):
    """``N (P_{i+1} - P_i)``: the control points of the hodograph."""
    return BezierCurve(p).hodograph().control_points


class HodographExplorer(LiveFigure):
    """Lesson 03 §4: the curve with its end tangents and ``c'(t)``, and beside it the
    hodograph: the Bézier curve of degree ``N - 1`` with control points
    ``N (P_{i+1} - P_i)``, drawn from the origin, with the point ``c'(t)`` on it.

    On the curve the arrows are drawn at ``1/N`` of their length (the end tangents then
    span the first and last legs); in the hodograph panel ``c'(t)`` is at full length.
    """

    parameters = (_t_slider(0.5),)
    page_parameters = ("t",)
    min_points = 2
    max_points = MAX_DEGREE + 1

    def needs(self, params):
        return "explore_hodograph"

    def scene(self, n, params):
        N = n - 1
        eye = np.eye(n)
        H = apply(_hodograph_points(eye), POINTS)
        ends = apply(select([0, n - 1], n), POINTS)
        end_tangents = apply(N * np.array([eye[1] - eye[0], eye[-1] - eye[-2]]), POINTS)
        position = point_at()
        velocity = point_at(H)
        origin = const([[0.0, 0.0]])
        axes = const([[-1e6, 0], [1e6, 0], [0, -1e6], [0, 1e6]])
        grey = "#7F7F7F"
        return {
            "panels": [
                {"title": "curve; arrows c′/N", "aria": "the curve"},
                {"title": "hodograph c′(t) from the origin", "aria": "the hodograph"},
            ],
            "cols": 2,
            "aspect": 0.8,
            "curves": {},
            "layers": [
                _polygon(),
                _curve(),
                {
                    "name": "end tangents",
                    "kind": "arrows",
                    "from": ends,
                    "at": end_tangents,
                    "scale": 1 / N,
                    "color": C["tangent"],
                    "width": 2,
                    "z": 4,
                },
                {
                    "name": "velocity",
                    "kind": "arrows",
                    "from": position,
                    "at": velocity,
                    "scale": 1 / N,
                    "color": C["cursor"],
                    "width": 2,
                    "z": 5,
                },
                _cursor(position),
                {
                    "name": "axes",
                    "kind": "line",
                    "panel": 1,
                    "group": 2,
                    "at": axes,
                    "color": grey,
                    "width": 0.8,
                    "z": 0,
                    "extent": False,
                },
                {
                    "name": "origin",
                    "kind": "markers",
                    "panel": 1,
                    "at": origin,
                    "color": grey,
                    "size": 2,
                    "z": 0,
                },
                _curve(samples(H), "hodograph", panel=1),
                {
                    "name": "hodograph polygon",
                    "kind": "line",
                    "panel": 1,
                    "at": H,
                    "color": C["tangent"],
                    "width": 1.2,
                    "dash": [5, 4],
                    "z": 1,
                },
                {
                    "name": "hodograph points",
                    "kind": "markers",
                    "panel": 1,
                    "at": H,
                    "color": C["tangent"],
                    "size": 4,
                    "z": 4,
                },
                {
                    "name": "arrow",
                    "kind": "arrows",
                    "panel": 1,
                    "from": origin,
                    "at": velocity,
                    "scale": 1.0,
                    "color": C["cursor"],
                    "width": 2,
                    "z": 5,
                },
                _cursor(velocity, "derivative", panel=1),
            ],
            "legend": [
                {"label": "end tangents c′(0)/N, c′(1)/N", "color": C["tangent"], "kind": "arrow"},
                {"label": "c′(t)", "color": C["cursor"], "kind": "arrow"},
                {"label": "hodograph control points N(Pᵢ₊₁ − Pᵢ)", "color": C["tangent"]},
            ],
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "c(t)", "value": position},
                {"name": "c'(t)", "value": velocity},
            ],
        }

    def readouts(self, points, params):
        curve = BezierCurve(points)
        N = curve.degree
        hodograph = curve.hodograph()
        return {
            "degree N": N,
            "c'(0) = N (P_1 - P_0)": N * (points[1] - points[0]),
            "c'(1) = N (P_N - P_N-1)": N * (points[-1] - points[-2]),
            "hodograph: degree": hodograph.degree,
            "hodograph: control points N (P_i+1 - P_i)": hodograph.control_points,
        }


def explore_hodograph(points, t: float = 0.5, **options) -> HodographExplorer:
    """Lesson 03 §4: drag the points; compare the arrow ``c'(t)`` with the hodograph."""
    return HodographExplorer(points, t=t, **options)


# --------------------------------------------------------------------------- 5. affine
def affine_map(angle: float, scale_x: float, scale_y: float, shear: float) -> np.ndarray:
    """``A = R(angle) · [[1, shear], [0, 1]] · diag(scale_x, scale_y)`` (angle in degrees),
    as the page computes it from the sliders."""
    return affine_matrix(angle, scale_x, scale_y, shear)


class AffineExplorer(LiveFigure):
    """Lesson 03 §5: affine invariance, demonstrated.

    ``x ↦ A x + b`` with ``A`` from the rotation, scale and shear sliders and
    ``b = (tx, ty)``, computed in the page as the sliders move (and a drag). The solid
    curve is built from the transformed control points; the dots on it are the original
    curve's points, transformed. The readout is the largest distance between the two.
    """

    parameters = (
        Slider("angle", -180.0, 180.0, 5.0, 30.0, "rotate °"),
        Slider("scale_x", 0.25, 2.5, 0.05, 1.0, "scale x"),
        Slider("scale_y", 0.25, 2.5, 0.05, 1.0, "scale y"),
        Slider("shear", -1.0, 1.0, 0.05, 0.3, "shear"),
        Slider("tx", -8.0, 8.0, 0.1, 5.0, "move x"),
        Slider("ty", -8.0, 8.0, 0.1, 0.0, "move y"),
    )
    page_parameters = ("angle", "scale_x", "scale_y", "shear", "tx", "ty")
    min_points = 2
    max_points = MAX_DEGREE + 1
    #: Every how many samples of the original curve a transformed dot is drawn.
    dot_every = 8

    def needs(self, params):
        return "explore_affine"

    @staticmethod
    def transform(params) -> tuple[np.ndarray, np.ndarray]:
        """``A`` and ``b`` of the parameters."""
        matrix = affine_map(params["angle"], params["scale_x"], params["scale_y"], params["shear"])
        return matrix, np.array([params["tx"], params["ty"]], dtype=float)

    def scene(self, n, params):
        def moved(of, shift=True):
            # the map as the page computes it from the sliders (without b: its matrix)
            spec = {k: {"param": k} for k in self.page_parameters}
            if not shift:
                spec = {**spec, "tx": 0.0, "ty": 0.0}
            return {"op": "affine", "of": of, "map": spec}

        dots = samples(count=(SAMPLES - 1) // self.dot_every + 1)
        return {
            "panels": [
                {"title": "curve of AP + b (line) and A c(t) + b (dots)", "aria": "affine map"}
            ],
            "aspect": 0.6,
            "curves": {},
            "layers": [
                _curve(name="original", color="#7F7F7F", alpha=0.7, z=2),
                _polygon(),
                {
                    "name": "moved polygon",
                    "kind": "line",
                    "at": moved(POINTS),
                    "color": C["tangent"],
                    "width": 1.2,
                    "dash": [5, 4],
                    "z": 1,
                },
                {
                    "name": "moved points",
                    "kind": "markers",
                    "at": moved(POINTS),
                    "color": C["tangent"],
                    "size": 5,
                    "z": 5,
                },
                _curve(samples(moved(POINTS))),
                _cursor(moved(dots), "dots", size=4, extent=True),
            ],
            "legend": [
                {"label": "the original curve", "color": "#7F7F7F"},
                {"label": "AP + b and its curve", "color": C["tangent"]},
                {"label": "A c(t) + b", "color": C["cursor"], "kind": "ring"},
            ],
            "readouts": [  # the map, as the page applies it (A: the images of e₁, e₂)
                {"name": "A", "value": {"op": "transpose", "of": moved(const(np.eye(2)), False)}},
                {"name": "b", "value": moved(const([[0.0, 0.0]]))},
            ],
        }

    def readouts(self, points, params):
        matrix, offset = self.transform(params)
        moved_points = points @ matrix.T + offset
        grid = np.linspace(0.0, 1.0, SAMPLES)
        mapped = BezierCurve(points)(grid) @ matrix.T + offset
        difference = float(np.abs(BezierCurve(moved_points)(grid) - mapped).max())
        return {
            "max |curve(AP + b) - (A c + b)|": difference,
            "relative to the size": difference / drawing_scale(moved_points),
        }


def explore_affine(points, **options) -> AffineExplorer:
    """Lesson 03 §5: move the sliders; transformed curve and transformed points coincide.

    ``options`` may set the initial ``angle``, ``scale_x``, ``scale_y``, ``shear``,
    ``tx``, ``ty`` and those of :class:`LiveFigure`.
    """
    return AffineExplorer(points, **options)


# --------------------------------------------------------------------------- 6. variation
class VariationExplorer(LiveFigure):
    """Lesson 03 §5: variation diminishing. A line (drag its two grey handles) crosses the
    curve no more often than the control polygon; both counts are shown, and the
    crossings are marked (× on the curve, + on the polygon).

    ``points`` of the figure are the control points followed by the two handles
    (``control_points`` and ``handles`` give them apart); clicks add control points.
    """

    min_points = 4  # 2 control points + 2 handles
    max_points = MAX_DEGREE + 3
    #: Samples of the curve for counting crossings (sign changes between samples).
    crossing_samples = 1024
    #: How far the line runs past its handles, in lengths between them.
    line_reach = 200.0

    @property
    def control_points(self) -> np.ndarray:
        return self.points[:-2]

    @property
    def handles(self) -> np.ndarray:
        return self.points[-2:]

    def needs(self, params):
        return "VariationExplorer (2 control points and the line's 2 handles)"

    def scene(self, n, params):
        m = n - 2
        control = apply(select(range(m), n), POINTS)
        handles = apply(select([m, n - 1], n), POINTS)
        r = self.line_reach
        line = apply([[1 + r, -r], [-r, 1 + r]], handles)
        dense = samples(control, self.crossing_samples)
        return {
            "panels": [
                {
                    "title": "a line crosses the curve at most as often as the polygon",
                    "aria": "variation diminishing",
                }
            ],
            "aspect": 0.6,
            "curves": {},
            "point_names": [*(f"P{_sub(i)}" for i in range(m)), "line handle 1", "line handle 2"],
            "layers": [
                {
                    "name": "line",
                    "kind": "line",
                    "at": line,
                    "color": "#7F7F7F",
                    "width": 1.5,
                    "z": 2,
                    "extent": False,
                },
                _polygon(at=control, dash=[]),
                _curve(samples(control)),
                {
                    "name": "handles",
                    "kind": "markers",
                    "marker": "s",
                    "at": handles,
                    "color": "#555555",
                    "size": 7,
                    "z": 5,
                },
                {
                    "name": "curve crossings",
                    "kind": "markers",
                    "marker": "D",
                    "hollow": True,
                    "at": {"op": "crossings", "of": dense, "line": handles},
                    "color": C["curve"],
                    "size": 6,
                    "z": 6,
                    "extent": False,
                },
                {
                    "name": "polygon crossings",
                    "kind": "markers",
                    "marker": "s",
                    "hollow": True,
                    "at": {"op": "crossings", "of": control, "line": handles},
                    "color": C["points"],
                    "size": 8,
                    "z": 6,
                    "extent": False,
                },
            ],
            "legend": [
                {"label": "the line (drag its grey handles)", "color": "#7F7F7F"},
                {"label": "crossings of the curve", "color": C["curve"], "kind": "ring"},
                {"label": "crossings of the control polygon", "color": C["points"], "kind": "ring"},
            ],
        }

    def readouts(self, points, params):
        control, (a, b) = points[:-2], points[-2:]
        dense = BezierCurve(control)(np.linspace(0.0, 1.0, self.crossing_samples))
        on_curve, _ = line_crossings(dense, a, b)
        on_polygon, _ = line_crossings(control, a, b)
        out = {
            "crossings: curve": on_curve,
            "crossings: control polygon": on_polygon,
            "curve ≤ polygon": on_curve <= on_polygon,
            "degree N": control.shape[0] - 1,
        }
        if not float(np.hypot(*(b - a))) > 1e-12 * drawing_scale(points[-2:]):
            out["line"] = "the two handles coincide: drag one away to make a line"
        return out

    def add_point(self, xy, index=None) -> bool:
        """Insert a control point (never among the handles)."""
        xy = as_vector(xy, "xy", 2)
        control = self.points[:-2]
        if index is None:
            index = insertion_index(control, xy)
        index = as_int(index, "index")
        if not 0 <= index <= control.shape[0]:
            raise ValueError(f"index must be in [0, {control.shape[0]}], got {index}")
        return super().add_point(xy, index)

    def remove_point(self, i) -> bool:
        """Remove a control point; the line's two handles stay."""
        n = self.points.shape[0]
        j = as_int(i, "i")
        if -2 <= j - n < 0 or j in (-1, -2):
            self.status = "The line's two handles cannot be removed; drag them instead."
            self.widget.status = self.status
            self.widget.status_error = False
            return False
        return super().remove_point(i)


def explore_variation(points, line=None, **options) -> VariationExplorer:
    """Lesson 03 §5: drag the grey handles of the line; compare the two crossing counts.

    ``line``: the two handle points (default: a horizontal line at the mean height).
    """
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


class HullExplorer(LiveFigure):
    """Lesson 03 §5: the curve inside the convex hull (shaded) of its control points, and
    linear precision: ``collinear`` snaps the points evenly onto the line ``P_0 P_N``,
    and the curve becomes that line at constant speed (the dots are equal steps in ``t``).

    Switching ``collinear`` off brings the points back to where they were; dragging,
    adding or removing a point switches it off too (the points stay where they are).
    """

    parameters = (Toggle("collinear", False, "collinear, evenly spaced"),)
    min_points = 2
    max_points = MAX_DEGREE + 1
    #: Dots at equal steps of t.
    ticks = 21
    #: Outside the hull by at most this (relative to the size) counts as inside.
    tolerance = 1e-9

    def __init__(self, points, **kwargs):
        self.loose = None
        if kwargs.get("collinear"):
            self.loose = np.array(points, dtype=float)
            points = _evenly_spaced(self.loose)
        super().__init__(points, **kwargs)

    def needs(self, params):
        return "explore_hull"

    def resolve(self, points, params):
        if not hasattr(self, "widget"):
            return points, params
        current, before = self.points, self.params
        unmoved = points.shape == current.shape and np.array_equal(points, current)
        if unmoved and params["collinear"] != before["collinear"]:
            if params["collinear"]:
                self.loose = points.copy()
                points = _evenly_spaced(points)
            elif self.loose is not None and self.loose.shape == points.shape:
                points = self.loose
        elif params["collinear"] and not self.is_evenly_spaced(points):
            # a point was dragged, added or removed: the points are no longer collinear
            params = {**params, "collinear": False}
            self.loose = None
        return points, params

    def is_evenly_spaced(self, points) -> bool:
        """Whether ``points`` lie evenly spaced on a line (to ``tolerance``)."""
        points = np.asarray(points, dtype=float)
        size = drawing_scale(points - points.mean(axis=0))
        return bool(np.abs(points - _evenly_spaced(points)).max() <= self.tolerance * size)

    def scene(self, n, params):
        return {
            "panels": [{"title": "convex hull of the control points", "aria": "the convex hull"}],
            "aspect": 0.6,
            "curves": {},
            "layers": [
                {
                    "name": "hull",
                    "kind": "fill",
                    "at": {"op": "hull", "of": POINTS},
                    "color": P["sky_blue"],
                    "alpha": 0.25,
                    "z": 0,
                },
                _polygon(),
                _curve(),
                _cursor(samples(count=self.ticks), "ticks", size=4.5, extent=True),
            ],
            "legend": [
                {"label": "convex hull", "color": P["sky_blue"], "kind": "box"},
                {
                    "label": f"c(t) at t = 0, 1/{self.ticks - 1}, …, 1",
                    "color": C["cursor"],
                    "kind": "ring",
                },
            ],
        }

    def readouts(self, points, params):
        curve = BezierCurve(points)
        grid = np.linspace(0.0, 1.0, SAMPLES)
        hull = convex_hull(points)
        size = drawing_scale(points - points.mean(axis=0))
        outside = distance_outside(curve(grid), hull)
        speed = np.hypot(*curve.derivative(grid).T)
        return {
            "curve inside the hull": outside <= self.tolerance * size,
            "max distance outside the hull": outside,
            "hull vertices": hull.shape[0],
            "evenly spaced on a line": self.is_evenly_spaced(points),
            "speed |c'(t)|: min": float(speed.min()),
            "speed |c'(t)|: max": float(speed.max()),
        }


def explore_hull(points, collinear: bool = False, **options) -> HullExplorer:
    """Lesson 03 §5: the shaded convex hull holds the curve; toggle ``collinear``."""
    return HullExplorer(points, collinear=collinear, **options)


# --------------------------------------------------------------------------- 8. subdivision
#: The de Casteljau levels of the subdivision figure, all in one colour.
LEVELS_COLOR = C["levels"][0]
SIDE_COLORS = (P["vermillion"], P["bluish_green"])
ELEVATED_COLOR = P["reddish_purple"]


def halving(n: int, depth: int) -> np.ndarray:
    """The map from a polygon of ``n`` points to the polygons of its ``2**depth`` pieces
    after halving ``depth`` times (the core's ``subdivide`` on the identity)."""
    if depth == 0:
        return np.eye(n)
    pieces = subdivide(BezierCurve(np.eye(n)), 0.5, depth - 1)
    return np.vstack([piece.control_points for piece, *_ in pieces])


def elevation(n: int, times: int) -> np.ndarray:
    """The map from ``n`` control points to those of the curve elevated ``times``."""
    curve = BezierCurve(np.eye(n))
    for _ in range(times):
        curve = curve.elevate()
    return curve.control_points


class SubdivisionExplorer(LiveFigure):
    """Lesson 03 §6: subdivision at ``t`` (the two halves' polygons in two colours, the
    first and the last points of the de Casteljau levels), repeated ``depth`` times so
    the polygons close in on the curve; and ``elevate`` extra degrees: a longer polygon of
    the same curve.

    The line beside the sliders says what ``depth`` does and how many pieces and control
    points there are. The readout is the largest distance of a piece's polygon from its
    piece (:func:`~splinelab.bezier.polygon_distances`), and by how much it shrank from
    one halving less (about 4). For a straight curve it is 0 from the start ("—").
    """

    parameters = (
        _t_slider(0.5),
        Slider("depth", 0, 5, 1, 0, "depth", integer=True),
        Slider("elevate", 0, 5, 1, 0, "elevate", integer=True),
    )
    page_parameters = ("t",)
    min_points = 2
    max_points = MAX_DEGREE + 1
    #: Samples of ``polygon_distances`` (a drag at depth 5 measures 64 pieces), and its
    #: relative accuracy: enough for the three digits the readout shows.
    distance_samples = 32
    distance_tolerance = 1e-3

    def needs(self, params):
        return "explore_subdivision"

    def scene(self, n, params):
        depth, extra = params["depth"], params["elevate"]
        N = n - 1
        levels = cascade()
        rows = n * (n + 1) // 2
        firsts = [level_start(n, r) for r in range(n)]
        lasts = [level_start(n, r) + n - r - 1 for r in reversed(range(n))]
        halves = halving(n, depth)
        # the two parts' polygons (picked from the levels), then halved: two small maps
        left = apply(halves, apply(select(firsts, rows), levels))
        right = apply(halves, apply(select(lasts, rows), levels))
        layers = [
            _curve(width=4.0, alpha=0.35, z=1),
            _polygon(),
            {
                "name": "levels at t", "kind": "markers", "at": {"op": "rows", "of": levels,
                "start": n, "count": rows - n}, "color": LEVELS_COLOR, "size": 3.5, "z": 4,
            },
        ]  # fmt: skip
        for r in range(1, N):
            layers.append({
                "name": f"level {r}", "kind": "line", "at": level(n, r, levels),
                "color": LEVELS_COLOR, "width": 1.0, "z": 4,
            })  # fmt: skip
        for name, at, color in (("left", left, SIDE_COLORS[0]), ("right", right, SIDE_COLORS[1])):
            layers.append({
                "name": f"pieces {name}", "kind": "line", "at": at, "group": n, "color": color,
                "width": 1.5, "alpha": 0.9, "z": 3,
            })  # fmt: skip
            layers.append({
                "name": f"points {name}", "kind": "markers", "at": at, "color": color,
                "size": 3.5, "z": 4,
            })  # fmt: skip
        if extra:
            elevated = apply(elevation(n, extra), POINTS)
            layers.append({
                "name": "elevated", "kind": "line", "at": elevated, "color": ELEVATED_COLOR,
                "width": 1.0, "alpha": 0.8, "z": 4,
            })  # fmt: skip
            layers.append({
                "name": "elevated points", "kind": "markers", "marker": "s", "at": elevated,
                "color": ELEVATED_COLOR, "size": 4, "z": 4,
            })  # fmt: skip
        return {
            "panels": [{"title": "subdivision and degree elevation", "aria": "subdivision"}],
            "aspect": 0.6,
            "curves": {},
            "layers": layers,
            "legend": [
                {"label": "the curve", "color": C["curve"]},
                {"label": "control polygon", "color": C["polygon"], "dash": True},
                {"label": "levels at t", "color": LEVELS_COLOR},
                {"label": "pieces of [0, t]", "color": SIDE_COLORS[0]},
                {"label": "pieces of [t, 1]", "color": SIDE_COLORS[1]},
                {"label": "elevated polygon", "color": ELEVATED_COLOR},
            ],
            "readouts": [{"name": "split at t", "param": "t"}],
        }

    def readouts(self, points, params):
        t, depth, extra = params["t"], params["depth"], params["elevate"]
        curve = BezierCurve(points)
        pieces = subdivide(curve, t, depth)
        where = self.distance_samples
        polygons = [p.control_points for p, *_ in pieces]
        accuracy = self.distance_tolerance
        distance = float(polygon_distances(polygons, where, tolerance=accuracy).max())
        coarser = [(curve,)] if depth == 0 else subdivide(curve, t, depth - 1)
        before = float(
            polygon_distances(
                [p.control_points for p, *_ in coarser], where, tolerance=accuracy
            ).max()
        )
        elevated = curve
        for _ in range(extra):
            elevated = elevated.elevate()
        grid = np.linspace(0.0, 1.0, SAMPLES)
        return {
            "pieces": len(pieces),
            "control points of the pieces": len(pieces) * points.shape[0],
            "control polygons ↔ curve: max distance": distance,
            "divided by, from one halving less": (
                before / distance if distance > 1e-12 * drawing_scale(points) else "—"
            ),
            "degree after elevation": elevated.degree,
            "control points after elevation": elevated.degree + 1,
            "max distance elevated ↔ curve": float(np.abs(elevated(grid) - curve(grid)).max()),
        }

    def side(self, points, params):
        depth = params["depth"]
        pieces = 2 ** (depth + 1)
        halved = (
            "not halved further"
            if depth == 0
            else f"each part halved {depth} time{'s' if depth > 1 else ''} more (at u = 1/2)"
        )
        return (
            f"<p><b>depth {depth}</b>: split at t, {halved}: "
            f"{pieces} pieces of degree {points.shape[0] - 1}, "
            f"{pieces * points.shape[0]} control points in all</p>"
        )

    @property
    def pieces(self) -> np.ndarray:
        """The pieces' control polygons drawn, ``(pieces, N + 1, 2)``, along the curve."""
        n = self.points.shape[0]
        both = np.vstack([self.layer("pieces left"), self.layer("pieces right")])
        return both.reshape(-1, n, 2)


def explore_subdivision(
    points, t: float = 0.5, depth: int = 0, elevate: int = 0, **options
) -> SubdivisionExplorer:
    """Lesson 03 §6: split at ``t``, subdivide ``depth`` times more, elevate the degree."""
    return SubdivisionExplorer(points, t=t, depth=depth, elevate=elevate, **options)
