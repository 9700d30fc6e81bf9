"""Lesson 06's explorers: curves that are C².

The trilemma (interpolating, C² and local: pick two), the natural spline's tridiagonal
system, its end conditions, de Boor's cascade, the B-spline basis, knot multiplicity, the
Bézier segments of a uniform B-spline, Kochanek–Bartels' tension, continuity and bias, and
the rational quadratic that draws an exact circle arc. Every number comes from the core
(:mod:`splinelab.cubic_spline`, :mod:`splinelab.bspline`, :mod:`splinelab.kochanek_bartels`,
:mod:`splinelab.rational`); these classes only draw it.

Each is a :class:`~splinelab.widgets.live.LiveFigure`, drawn in the page: the curves
reach it as linear maps of the points (Kochanek–Bartels' as one map per product of T, C
and B; de Boor's cascade as curves of ``t``; the basis as the core's values at every
step of ``t``), so drags and those sliders are drawn at once; what changes the maps
(ends, degree, knots, the arc's ``θ`` and weight) comes from the kernel.
"""

from __future__ import annotations

import math
import numbers
from html import escape

import numpy as np

from .._validation import as_int, as_points, as_real
from ..bezier import BezierCurve
from ..bspline import BSpline, bspline_basis, bspline_knots
from ..cardinal import ENDS, CardinalSpline
from ..cubic_spline import CubicSpline
from ..kochanek_bartels import KochanekBartels
from ..plotting import COLORS, PALETTE, extent_of
from ..polynomial import vandermonde
from ..rational import RationalBezierCurve
from ._controls import Choice, Slider, Toggle
from ._html import readout_name_html
from .live import (
    Button,
    LiveFigure,
    curve_map,
    fixed_curve,
    format_readout,
    linear_map,
    multilinear_curve_map,
    multilinear_map,
)
from .live import const as _const

__all__ = [
    "TrilemmaExplorer",
    "SplineSystemExplorer",
    "EndConditionsExplorer",
    "DeBoorExplorer",
    "BasisExplorer",
    "KnotMultiplicityExplorer",
    "BSplineBezierExplorer",
    "KochanekBartelsExplorer",
    "RationalArcExplorer",
    "explore_trilemma",
    "explore_spline_system",
    "explore_end_conditions",
    "explore_de_boor",
    "explore_bspline_basis",
    "explore_knot_multiplicity",
    "explore_bspline_to_bezier",
    "explore_kochanek_bartels",
    "explore_rational_arc",
]

#: The lesson's points: a wave of nine, enough segments for local control to show.
WAVE = np.array(
    [[0, 0], [1, 1.6], [2, 0.6], [3, 2.2], [4, 1.0], [5, 2.4], [6, 0.8], [7, 2.0], [8, 0.4]],
    dtype=float,
)
#: Control points of the B-spline figures (seven: three inner knots for a clamped cubic).
CONTROL = np.array(
    [[0, 0], [1, 2], [2.5, 2.6], [3.5, 0.4], [5, 0.2], [6, 2.2], [7.5, 1.4]], dtype=float
)
#: Colours that stay apart for up to ten indices (basis functions, segments).
INDEX_COLORS = (
    PALETTE["blue"],
    PALETTE["vermillion"],
    PALETTE["bluish_green"],
    PALETTE["orange"],
    PALETTE["reddish_purple"],
    PALETTE["sky_blue"],
    "#332288",
    "#8C564B",
    "#7F7F7F",
    "#BCBD22",
)


def index_color(i: int) -> str:
    """The colour of index ``i`` (a basis function, a segment): the same in every state."""
    return INDEX_COLORS[i % len(INDEX_COLORS)]


def _points(points, default, name: str, minimum: int) -> np.ndarray:
    """``points`` (or the lesson's default), checked with the argument's own name."""
    if points is None:
        return default.copy()
    points = as_points(points, name, minimum=minimum, needs=f"this figure's {name}")
    if points.shape[1] != 2:
        raise ValueError(f"{name} must be 2-D, shape (n, 2), got shape {points.shape}")
    return points


def _size(*arrays) -> float:
    """The figure's size: the diagonal of what it shows (1 if that is a point)."""
    extent = extent_of(*arrays)
    size = float(np.hypot(*np.ptp(extent, axis=0)))
    return size if size > 0.0 else 1.0


def chord_tangents(points) -> np.ndarray:
    """End tangents ``dc/dt`` for a clamped spline: the end chords, per unit of a segment.

    ``T_0 = S (P_1 - P_0)`` and ``T_1 = S (P_{n-1} - P_{n-2})`` with ``S = n - 1``
    segments, so that ``m_0 = P_1 - P_0`` (and likewise at the end).
    """
    p = np.asarray(points, dtype=float)
    return (p.shape[0] - 1) * np.array([p[1] - p[0], p[-1] - p[-2]])


C = COLORS
#: Samples of a whole curve (shared by its segments).
LIVE_SAMPLES = 256
#: The colours of the levels of a cascade (as lesson 03's de Casteljau figure).
LEVEL_COLORS = COLORS["levels"]


def _subscript(i: int) -> str:
    return str(i).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


def _superscript(i: int) -> str:
    return str(i).translate(str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹"))


def _per_segment(segments: int) -> int:
    return max(1, -(-LIVE_SAMPLES // segments))


def _points_layer(closed: bool = False, panel: int = 0) -> dict:
    return {
        "name": f"polygon {panel}", "kind": "line", "at": {"op": "points"}, "panel": panel,
        "color": C["polygon"], "width": 1.2, "dash": [5, 4], "closed": closed, "z": 1,
    }  # fmt: skip


def _curve_layer(curve: str, segments: int, panel: int = 0, **style) -> dict:
    layer = {
        "name": f"curve {curve}", "kind": "line", "panel": panel, "color": C["curve"],
        "width": 2.5, "z": 3,
        "at": {"op": "sample", "curve": curve, "per": _per_segment(segments)},
    }  # fmt: skip
    layer.update(style)
    return layer


def _rounded(value, scale: float) -> np.ndarray:
    """``value`` with its rounding noise (at most ``1e-12 · scale``) shown as 0."""
    value = np.asarray(value, dtype=float)
    return np.where(np.abs(value) <= 1e-12 * scale, 0.0, value) + 0.0


def _comb_layer(curve: str, panel: int = 0) -> dict:
    return {
        "name": f"comb {curve}", "kind": "line", "group": 2, "when": "comb", "panel": panel,
        "color": C["comb"], "width": 0.8, "z": 0,
        "at": {"op": "comb", "curve": curve, "count": 121, "part": "teeth"},
    }  # fmt: skip


# --------------------------------------------------------------------------- 1. trilemma
#: The three curves of the trilemma: (name, properties).
TRILEMMA = (
    ("Catmull-Rom", "interpolates · C¹ · local"),
    ("natural cubic spline", "interpolates · C² · global"),
    ("uniform cubic B-spline", "approximates · C² · local"),
)


def trilemma_curves(points) -> list:
    """Catmull-Rom (through every point, ``ends="duplicate"``), the natural cubic spline,
    and the uniform cubic B-spline with ``points`` as its control points."""
    points = np.asarray(points, dtype=float)
    return [
        CardinalSpline(points, 0.5, "duplicate"),
        CubicSpline(points),
        BSpline(points, 3, bspline_knots(points.shape[0], 3, "uniform")),
    ]


class TrilemmaExplorer(LiveFigure):
    """Lesson 06 §1: a cubic spline cannot interpolate, be C² and be local at once.

    Three panels, the same points in each (drag a point in any of them: it moves in all
    three): Catmull-Rom, the natural cubic spline and the uniform cubic B-spline (the
    points are its control points), each with its curvature comb and, lit, the segments
    that moved in the drag. The readouts count each curve's segments that moved: a
    segment counts if its coefficients changed by more than ``1e-12`` of their size.
    """

    parameters = (Toggle("comb", True, "curvature comb"),)
    page_parameters = ("comb",)
    min_points = 5
    max_points = 16

    def scene(self, n, params):
        curves, layers, readouts, panels = {}, [], [], []
        makers = (
            lambda p: CardinalSpline(p, 0.5, "duplicate"),
            lambda p: CubicSpline(p),
            lambda p: BSpline(p, 3, bspline_knots(p.shape[0], 3, "uniform")),
        )
        for i, ((name, properties), make) in enumerate(zip(TRILEMMA, makers, strict=True)):
            key = f"c{i}"
            curves[key] = curve_map(make, n)
            S = curves[key]["S"]
            per = _per_segment(S)
            panels.append({"title": f"{name}: {properties}", "aria": name})
            layers += [
                _comb_layer(key, i),
                {
                    "name": f"moved {i}",
                    "kind": "line",
                    "group": per + 1,
                    "panel": i,
                    "color": C["highlight"],
                    "width": 8,
                    "alpha": 0.4,
                    "z": 2,
                    "extent": False,
                    "at": {"op": "changed", "curve": key, "per": per, "rtol": 1e-12},
                },
                _curve_layer(key, S, panel=i),
            ]
            if i == 2:
                layers.append(_points_layer(panel=i))
            readouts.append({"name": f"{name}: segments moved", "changed_of": key, "as": "count"})
        return {
            "panels": panels,
            "cols": 3,
            "aspect": 0.9,
            "shared": True,
            "points_in_every_panel": True,
            "drag_panels": [0, 1, 2],
            "curves": curves,
            "layers": layers,
            "readouts": readouts,
        }

    def readouts(self, points, params):
        return {
            f"{name}: segments": curve.n_segments
            for (name, _), curve in zip(TRILEMMA, trilemma_curves(points), strict=True)
        }

    @property
    def curves(self) -> list:
        """Catmull-Rom, the natural spline and the uniform cubic B-spline drawn now."""
        return trilemma_curves(self.points)


def explore_trilemma(points=None, comb: bool = True, **options) -> TrilemmaExplorer:
    """Lesson 06 §1: drag a point in any panel; see which curve passes through it, which
    is C² (the comb has no jumps) and which moves only nearby (the lit segments).

    ``points`` default to a wave of nine; at least five, at most sixteen.
    """
    return TrilemmaExplorer(_points(points, WAVE, "points", 5), comb=comb, **options)


# --------------------------------------------------------------------------- 2. the system
SPLINE_ENDS = ("natural", "clamped", "not-a-knot", "closed")


def cubic_spline(points, ends: str) -> CubicSpline:
    """The C² cubic spline of the lesson for one of :data:`SPLINE_ENDS` (clamped to the
    end chords, :func:`chord_tangents`)."""
    if ends == "closed":
        return CubicSpline(points, closed=True)
    if ends == "clamped":
        return CubicSpline(points, "clamped", chord_tangents(points))
    return CubicSpline(points, ends)


def _entry(x: float) -> str:
    return format_readout(float(x))


def system_html(system, ends: str) -> str:
    """The tridiagonal system ``A m = rhs`` as an HTML table: one row per equation, the
    unknowns ``m_i``, the right-hand side (x, y); the end condition's rows (and, for a
    closed curve, the corner entries of the cyclic system) highlighted."""
    matrix, rhs, m = system.matrix(), np.asarray(system.rhs), system.solve()
    n = system.size
    end_rows = set() if system.cyclic else {0, n - 1}
    mark = "background: #FCE8C8"
    cell = "padding: 0.1em 0.45em; text-align: right; font-family: monospace"
    head = (
        f'<tr><th style="{cell}">row</th>'
        + "".join(f'<th style="{cell}">m<sub>{j}</sub></th>' for j in range(n))
        + f'<th style="{cell}"></th><th style="{cell}" colspan=2>right-hand side (x, y)</th>'
        + f'<th style="{cell}">m<sub>i</sub> (solved)</th></tr>'
    )
    body = ""
    for i in range(n):
        style = f' style="{mark}"' if i in end_rows else ""
        entries = ""
        for j in range(n):
            value = matrix[i, j]
            corner = system.cyclic and (i, j) in ((0, n - 1), (n - 1, 0))
            look = cell + ("; font-weight: bold" if value else "; color: #BBBBBB")
            look += f"; {mark}" if corner else ""
            entries += f'<td style="{look}" data-entry="{i},{j}">{_entry(value)}</td>'
        body += (
            f'<tr{style} data-row="{i}"><th style="{cell}">{i}</th>{entries}'
            f'<td style="{cell}">=</td>'
            f'<td style="{cell}" data-rhs="{i},0">{_entry(rhs[i, 0])}</td>'
            f'<td style="{cell}" data-rhs="{i},1">{_entry(rhs[i, 1])}</td>'
            f'<td style="{cell}">{escape(format_readout(m[i]))}</td></tr>'
        )
    kind = "cyclic tridiagonal (corners from the wrap-around)" if system.cyclic else "tridiagonal"
    rows = (
        f"<li>every row: {readout_name_html(system.inner_rows)}</li>"
        if system.cyclic
        else (
            f'<li><span style="{mark}">row 0</span>: {readout_name_html(system.first_row)}</li>'
            f"<li>rows 1 … {n - 2}: {readout_name_html(system.inner_rows)}</li>"
            f'<li><span style="{mark}">row {n - 1}</span>: '
            f"{readout_name_html(system.last_row)}</li>"
        )
    )
    return (
        f"<p><b>ends = {escape(ends)}</b>: A m = rhs, {kind}, {n} unknowns "
        f"(m<sub>i</sub>: {readout_name_html(system.unknowns)})</p>"
        f'<table class="splinelab-system" style="border-collapse: collapse">{head}{body}</table>'
        f'<ul style="margin: 0.3em 0">{rows}</ul>'
    )


class SplineSystemExplorer(LiveFigure):
    """Lesson 06 §2: the natural spline's tridiagonal system, live.

    Beside the figure the system ``A m = rhs`` of :meth:`CubicSpline.system`: one row per
    equation, the unknowns ``m_i`` (the tangents at the points), the right-hand side and
    the solution; the end condition's rows are highlighted (for ``ends="closed"``, the
    corners of the cyclic system). Drag a point: the right-hand side changes, the matrix
    does not. The arrows are the solved tangents ``m_i / 3`` (the Bézier handles).
    """

    parameters = (Choice("ends", SPLINE_ENDS, "natural", "ends"),)
    min_points = 3
    max_points = 9

    def minimum_points(self, params):
        return 4 if params["ends"] == "not-a-knot" else 3

    def needs(self, params):
        return f"SplineSystemExplorer with ends={params['ends']!r}"

    def scene(self, n, params):
        ends = params["ends"]
        curve = curve_map(lambda p: cubic_spline(p, ends), n)
        tangents = linear_map(lambda p: cubic_spline(p, ends).system().solve(), n)
        return {
            "panels": [{"title": "C² spline: tangents from one system", "aria": "the spline"}],
            "aspect": 0.62,
            "curves": {"c": curve},
            "layers": [
                _curve_layer("c", curve["S"]),
                {
                    "name": "tangents",
                    "kind": "arrows",
                    "from": {"op": "points"},
                    "at": tangents,
                    "scale": 1 / 3,
                    "color": C["tangent"],
                    "width": 1.8,
                    "z": 4,
                },
                {
                    "name": "labels",
                    "kind": "labels",
                    "at": {"op": "points"},
                    "text": [f"P{_subscript(i)}" for i in range(n)],
                },
            ],
        }

    def readouts(self, points, params):
        system = cubic_spline(points, params["ends"]).system()
        m = system.solve()
        return {
            "unknowns": system.size,
            "first row": system.first_row if not system.cyclic else system.inner_rows,
            "last row": system.last_row if not system.cyclic else system.inner_rows,
            "max |A m - rhs|": float(np.abs(system.matrix() @ m - system.rhs).max()),
        }

    def side(self, points, params):
        return system_html(cubic_spline(points, params["ends"]).system(), params["ends"])

    @property
    def curve(self) -> CubicSpline:
        """The spline drawn, from the core."""
        return cubic_spline(self.points, self.params["ends"])

    @property
    def system(self):
        """The spline's system ``A m = rhs`` (:meth:`CubicSpline.system`)."""
        return self.curve.system()


def explore_spline_system(points=None, ends: str = "natural", **options) -> SplineSystemExplorer:
    """Lesson 06 §2: the natural spline's tridiagonal system beside the figure, live.

    ``ends`` is one of "natural", "clamped" (to the end chords), "not-a-knot" and
    "closed" (the cyclic system); ``points`` default to the first six of the lesson's wave.
    """
    return SplineSystemExplorer(_points(points, WAVE[:6], "points", 3), ends=ends, **options)


# --------------------------------------------------------------------------- 3. end conditions
#: The curves of :class:`EndConditionsExplorer`: (parameter, ends, label, colour, dashed).
END_CURVES = (
    ("natural", "natural", "natural: c″ = 0 at the ends", PALETTE["blue"], False),
    ("clamped", "clamped", "clamped: c′ given (arrows)", PALETTE["reddish_purple"], False),
    (
        "not_a_knot",
        "not-a-knot",
        "not-a-knot: c‴ continuous at P₁, Pₙ₋₂",
        PALETTE["bluish_green"],
        False,
    ),
    ("closed", "closed", "closed: C² at P₀ too", PALETTE["orange"], True),
)


def _end_curve(ends: str):
    """``make(points, tangent)``: one curve of :class:`EndConditionsExplorer` (the clamped
    one's end tangents are ``tangent`` times the end chords: linear in it)."""
    if ends == "clamped":
        return lambda p, tangent: CubicSpline(p, "clamped", tangent * chord_tangents(p))
    if ends == "closed":
        return lambda p, tangent: CubicSpline(p, closed=True)
    return lambda p, tangent: CubicSpline(p, ends)


class EndConditionsExplorer(LiveFigure):
    """Lesson 06 §3: the four ways to close the system, on the same points (drag them).

    Natural (``c'' = 0`` at both ends), clamped (the end tangents given: the arrows,
    ``T / S`` at a third, i.e. the Bézier handles; ``tangent`` scales them), not-a-knot
    (the first two and the last two segments are one cubic each) and closed. A checkbox
    per curve; the readouts give what each condition makes true, from the core.
    """

    parameters = (
        Toggle("natural", True, "natural"),
        Toggle("clamped", True, "clamped"),
        Toggle("not_a_knot", True, "not-a-knot"),
        Toggle("closed", True, "closed"),
        Slider("tangent", 0.0, 3.0, 0.1, 1.0, "clamped ×"),
    )
    page_parameters = ("natural", "clamped", "not_a_knot", "closed", "tangent")
    min_points = 4
    max_points = 16

    def scene(self, n, params):
        curves, layers = {}, []
        for name, ends, _, color, dashed in END_CURVES:
            curves[name] = curve_map(
                lambda p, tangent, ends=ends: _end_curve(ends)(p, tangent), n, {"tangent": 0.7}
            )
            layer = _curve_layer(name, curves[name]["S"], color=color, when=name)
            if dashed:
                layer["dash"] = [7, 4]
            layers.append(layer)
        S = n - 1
        layers.append({
            "name": "tangents", "kind": "arrows", "when": "clamped", "z": 4, "width": 1.8,
            "from": linear_map(lambda p: p[[0, -1]], n), "scale": 1 / 3,
            "at": linear_map(
                lambda p, tangent: tangent * chord_tangents(p) / S, n, {"tangent": 0.7}
            ),
            "color": PALETTE["reddish_purple"],
        })  # fmt: skip
        return {
            "panels": [{"title": "end conditions on the same points", "aria": "end conditions"}],
            "aspect": 0.5,
            "curves": curves,
            "layers": layers,
            "legend": [
                {"label": label, "color": color, "dash": dashed}
                for _, _, label, color, dashed in END_CURVES
            ],
            "readouts": [{"name": "clamped ×", "param": "tangent"}],
        }

    def readouts(self, points, params):
        tangents = params["tangent"] * chord_tangents(points)
        natural = CubicSpline(points)
        clamped = CubicSpline(points, "clamped", tangents)
        knot = CubicSpline(points, "not-a-knot")
        closed = CubicSpline(points, closed=True)

        def jump(curve, i, order):  # c^(order) across the join at the end of segment i
            return curve.segment(i + 1).derivative(0.0, order) - curve.segment(i).derivative(
                1.0, order
            )

        s = clamped.n_segments
        size = _size(points)  # rounding noise of a derivative of order r: 1e-12 size S^r
        return {
            "natural: c″(0), c″(1)": _rounded(natural.derivative([0.0, 1.0], 2), size * s**2),
            "clamped: c′(0), c′(1)": _rounded(clamped.derivative([0.0, 1.0]), size * s),
            "clamped: given T₀, T₁": tangents,
            "not-a-knot: jump of c‴ at P₁, Pₙ₋₂ (per u)": _rounded(
                np.array([jump(knot, 0, 3), jump(knot, s - 2, 3)]), size
            ),
            "closed: c″(1) − c″(0)": _rounded(
                closed.derivative(1.0, 2) - closed.derivative(0.0, 2), size * (s + 1) ** 2
            ),
        }

    @property
    def curves(self) -> list:
        """Natural, clamped, not-a-knot and closed, as drawn now (from the core)."""
        return [_end_curve(ends)(self.points, self.params["tangent"]) for _, ends, *_ in END_CURVES]


def explore_end_conditions(points=None, tangent: float = 1.0, **options) -> EndConditionsExplorer:
    """Lesson 06 §3: natural, clamped, not-a-knot and closed on the same draggable points.

    The clamped tangents are the end chords (``m_0 = P_1 - P_0``) times ``tangent``;
    ``points`` default to the first six of the lesson's wave.
    """
    return EndConditionsExplorer(_points(points, WAVE[:6], "points", 4), tangent=tangent, **options)


# --------------------------------------------------------------------------- 4. de Boor
_T = Slider("t", 0.0, 1.0, 0.01, 0.4, "t")


def _knot_vector(knots, n: int, degree: int, name: str = "knots") -> np.ndarray | None:
    if knots is None:
        return None
    return BSpline(np.zeros((n, 2)), degree, knots).knots.copy()  # the core checks it


class _Pieces:
    """A piecewise polynomial by its monomial coefficients ``(degree + 1, S, d)`` in each
    of ``S`` equal segments of ``t`` (what :func:`curve_map` reads)."""

    def __init__(self, coefficients):
        self.coefficients = coefficients


def cascade_pieces(spline: BSpline) -> list[list[_Pieces]]:
    """de Boor's cascade as curves of ``t``: level ``r``, point ``k`` (``P_{j-p+r+k}^{(r)}``
    in the span ``j`` of each segment) is a polynomial of degree ``r`` in each segment,
    found by interpolating the core's :meth:`BSpline.de_boor` at ``p + 1`` nodes inside
    it (exact: its degree is at most ``p``). Needs equal segments of ``t``."""
    p, S = spline.degree, spline.n_segments
    nodes = (1.0 - np.cos((np.arange(p + 1) + 0.5) * math.pi / (p + 1))) / 2.0  # in (0, 1)
    V = vandermonde(nodes, p)
    out = [[np.zeros((p + 1, S, spline.dimension)) for _ in range(p + 1 - r)] for r in range(p + 1)]
    for s in range(S):
        levels = spline.de_boor((s + nodes) / S)  # [(p + 1, p + 1 - r, d)]
        for r, level in enumerate(levels):
            for k in range(p + 1 - r):
                out[r][k][:, s, :] = np.linalg.solve(V, level[:, k, :])
    return [[_Pieces(c) for c in level] for level in out]


def _equal_segments(spline: BSpline) -> bool:
    S = spline.n_segments
    return bool(np.abs(spline.breakpoints - np.arange(S + 1) / S).max() <= 1e-14)


class DeBoorExplorer(LiveFigure):
    """Lesson 06 §4: de Boor's cascade, the B-spline's de Casteljau.

    ``t`` (or Play) moves the point; the ``p + 1`` control points that act in its knot
    span are lit, and every level of the cascade is drawn as in lesson 03's de Casteljau
    figure, its points named ``P_i^(r)`` (up to degree 4). The small circles on the
    curve are its knots, where the segments meet. The readouts: the knot value ``u``,
    the span ``j`` (``u_j ≤ u < u_{j+1}``), which control points act, and ``c(t)`` both
    from the cascade and from the curve.

    With equal segments (the default knots) the page draws every ``t``: each point of the
    cascade is a curve of ``t`` the core hands over; with other knots the kernel does.
    """

    parameters = (_T, Toggle("levels", True, "de Boor levels"))
    page_parameters = ("t", "levels")
    play_parameter = "t"
    min_points = 2
    max_points = 14
    max_point_labels = 15

    def __init__(self, points, *, degree: int = 3, knots=None, **kwargs):
        self.degree = as_int(degree, "degree", minimum=1)
        n = np.asarray(points).shape[0] if np.ndim(points) == 2 else 0
        self.knots = _knot_vector(knots, n, self.degree)
        if self.knots is not None:  # as many control points as the knots have room for
            self.min_points = self.max_points = self.knots.shape[0] - self.degree - 1
            kwargs.setdefault("editable", False)
            if not _equal_segments(BSpline(np.zeros((n, 2)), self.degree, self.knots)):
                self.page_parameters = ("levels",)  # t moves unequal segments: the kernel
        super().__init__(points, **kwargs)

    def minimum_points(self, params):
        return max(self.min_points, self.degree + 1)

    def needs(self, params):
        return f"a B-spline of degree {self.degree}"

    def _spline(self, points) -> BSpline:
        return BSpline(points, self.degree, self.knots)

    def scene(self, n, params):
        p = self.degree
        spline = self._spline(np.eye(n))
        S = spline.n_segments
        curves = {"c": curve_map(self._spline, n) if "t" in self.page_parameters else None}
        if "t" in self.page_parameters:
            pieces = cascade_pieces(spline)
            for r, level in enumerate(pieces):
                for k, piece in enumerate(level):
                    curves[f"L{r}.{k}"] = curve_map(lambda _p, piece=piece: piece, n)
            level_of = [
                {
                    "op": "cat",
                    "of": [
                        {"op": "at", "curve": f"L{r}.{k}", "t": {"param": "t"}}
                        for k in range(p + 1 - r)
                    ],
                }
                for r in range(p + 1)
            ]
            samples = {"op": "sample", "curve": "c", "per": _per_segment(S)}
        else:  # the kernel's t: every level a linear map of the points at that t
            t = params["t"]
            level_of = [
                linear_map(lambda P, r=r: self._spline(P).de_boor(t)[r], n) for r in range(p + 1)
            ]
            grid = self._spline(np.eye(n)).sample_parameters(_per_segment(S))
            samples = linear_map(lambda P: self._spline(P)(grid), n)
            del curves["c"]
        # which span t is in: the names of the cascade's points change with it
        spans = [int(spline.span((s + 0.5) / S)) for s in range(S)]
        texts = []
        for j in spans:
            names = ["c(t)"]
            if (p * (p + 1)) // 2 + p + 1 <= self.max_point_labels:
                for r in range(1, p):
                    names += [
                        f"P{_subscript(i)}⁽{_superscript(r)}⁾" for i in range(j - p + r, j + 1)
                    ]
            texts.append(names)
        label_at = {"op": "cat", "of": [level_of[p], *level_of[1:p]]}
        layers = [
            {
                "name": "active",
                "kind": "line",
                "at": level_of[0],
                "color": C["highlight"],
                "width": 7,
                "alpha": 0.35,
                "z": 1,
            },
            _points_layer(),
            {
                "name": "curve c",
                "kind": "line",
                "at": samples,
                "color": C["curve"],
                "width": 2.5,
                "z": 3,
            },
            {
                "name": "knots",
                "kind": "markers",
                "hollow": True,
                "color": "#000",
                "size": 4,
                "z": 4,
                "at": linear_map(lambda P: self._spline(P)(spline.breakpoints), n),
            },
        ]
        for r in range(1, p):
            layers.append({
                "name": f"level {r}", "kind": "line", "at": level_of[r], "when": "levels",
                "color": LEVEL_COLORS[(r - 1) % len(LEVEL_COLORS)], "width": 1.6, "z": 5,
            })  # fmt: skip
            layers.append({
                "name": f"level {r} points", "kind": "markers", "at": level_of[r],
                "when": "levels", "color": LEVEL_COLORS[(r - 1) % len(LEVEL_COLORS)],
                "size": 4, "z": 5,
            })  # fmt: skip
        layers += [
            {
                "name": "c(t)",
                "kind": "markers",
                "at": level_of[p],
                "color": C["cursor"],
                "edge": "#000",
                "size": 6,
                "z": 7,
                "extent": False,
            },
            {
                "name": "point labels",
                "kind": "labels",
                "at": {"op": "points"},
                "text": [f"P{_subscript(i)}" for i in range(n)],
            },
            {
                "name": "cascade labels",
                "kind": "labels",
                "when": "levels",
                "at": label_at,
                "text_by": {"t": {"param": "t"}, "segments": S, "texts": texts},
            },
            {
                "name": "c(t) label",
                "kind": "labels",
                "unless": True,
                "when": "levels",
                "at": level_of[p],
                "text": ["c(t)"],
            },
        ]
        return {
            "panels": [{"title": f"de Boor's cascade, degree {p}", "aria": "de Boor's cascade"}],
            "aspect": 0.55,
            "curves": {k: v for k, v in curves.items() if v is not None},
            "layers": layers,
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "c(t) (de Boor)", "value": level_of[p]},
            ],
        }

    def readouts(self, points, params):
        spline = self._spline(points)
        t, p = params["t"], self.degree
        j = spline.span(t)
        low, high = spline.domain
        return {
            "u = u_p + t (u_n − u_p)": low + t * (high - low),
            "knot span j": j,
            "u_j ≤ u < u_j+1": np.array([spline.knots[j], spline.knots[j + 1]]),
            "control points acting": f"P{_subscript(j - p)} … P{_subscript(j)}",
            "c(t) (the curve)": spline(t),
            "knots": spline.knots,
        }

    @property
    def curve(self) -> BSpline:
        """The B-spline drawn, from the core."""
        return self._spline(self.points)


def explore_de_boor(
    control_points=None, degree: int = 3, knots=None, t: float = 0.4, **options
) -> DeBoorExplorer:
    """Lesson 06 §4: de Boor's cascade with a ``t`` slider and Play.

    ``knots`` (non-decreasing, in [0, 1], ``n + degree + 1`` of them) default to the
    clamped uniform vector; with ``knots`` given the number of control points is fixed
    (no adding or removing). ``control_points`` default to the lesson's seven.
    """
    degree = as_int(degree, "degree", minimum=1)
    points = _points(control_points, CONTROL, "control_points", degree + 1)
    return DeBoorExplorer(points, degree=degree, knots=knots, t=t, **options)


# --------------------------------------------------------------------------- 5. the basis
#: Segments of the default (clamped uniform) knot vector of the basis figure.
BASIS_SEGMENTS = 4


class BasisExplorer(LiveFigure):
    """Lesson 06 §5: the B-spline basis ``N_{i,p}(u)``, with a cursor at ``t``.

    Each ``N_{i,p}`` keeps its colour at every degree (legend below). The dots on the
    cursor are ``N_{i,p}(u)``; the readouts give their sum (1 on the domain: the
    partition of unity) and which of them are non-zero (at most ``p + 1``: the span's).
    The knots are the marks along the bottom (the figure's points, fixed), with their
    multiplicity. With the default knots (clamped, uniform, four segments) every degree
    1 … 5 works; with ``knots`` given, a degree that vector does not allow is refused in
    the status line.

    The graphs are the core's arrays for the degree; the cursor and its dots are the
    core's values at every step of the ``t`` slider, sent once, so ``t`` and Play are
    drawn in the page.
    """

    parameters = (Slider("degree", 1, 5, 1, 3, "degree p", integer=True), _T)
    page_parameters = ("t",)
    play_parameter = "t"
    play_steps = 100  # the slider's steps: the page has the dots at each
    play_stride = 1
    play_interval = 40
    min_points = 2
    max_points = 64
    #: The steps of ``t`` the page has the cursor's values at (the slider's).
    steps = 100

    def __init__(self, *, knots=None, **kwargs):
        if knots is not None:
            degree = as_int(kwargs.get("degree", 3), "degree", minimum=1)
            bspline_basis(knots, degree, 0.5)  # the core checks the knots, by their name
        self.given_knots = None if knots is None else np.asarray(knots, dtype=float)
        kwargs.setdefault("editable", False)
        degree = kwargs.get("degree", 3)
        marks = self.knot_marks(np.unique(self.knots_for(as_int(degree, "degree"))))
        super().__init__(marks, **kwargs)

    def knots_for(self, degree: int) -> np.ndarray:
        """The knot vector at ``degree``: the one given, or the clamped uniform one."""
        if self.given_knots is not None:
            return self.given_knots
        return bspline_knots(BASIS_SEGMENTS + degree, degree)

    @staticmethod
    def knot_marks(knots) -> np.ndarray:
        return np.column_stack([knots, np.zeros_like(knots)])

    def fixed_indices(self, params):
        return tuple(range(np.unique(self.knots_for(params["degree"])).shape[0]))

    def scene(self, n, params):
        p = params["degree"]
        knots = self.knots_for(p)
        count = knots.shape[0] - p - 1
        spline = BSpline(np.zeros((count, 2)), p, knots)  # checks the knots for this degree
        low, high = spline.domain
        distinct, counts = np.unique(knots, return_counts=True)
        if _equal_segments(spline):
            return self._curve_scene(p, knots, spline, distinct, counts)
        grid = np.union1d(np.linspace(knots[0], knots[-1], 201), knots)
        values = bspline_basis(knots, p, grid)
        u = low + np.arange(self.steps + 1) / self.steps * (high - low)
        at = bspline_basis(knots, p, u)  # (steps + 1, count)
        layers = [
            {
                "name": "cursor", "kind": "line", "color": "#333333", "width": 1.5,
                "dash": [5, 4], "z": 4, "extent": False,
                "at": {
                    "op": "rows", "count": 2, "start": {"param": "t", "times": 2 * self.steps},
                    "of": _const(np.column_stack([np.repeat(u, 2), np.tile([-0.1, 1.12], u.size)])),
                },
            },
        ]  # fmt: skip
        legend = []
        for i in range(count):
            color = index_color(i)
            inside = (grid >= knots[i]) & (grid <= knots[i + p + 1])  # its support
            layers.append({
                "name": f"N {i}", "kind": "line", "color": color, "width": 2, "z": 3,
                "at": _const(np.column_stack([grid[inside], values[inside, i]])),
            })  # fmt: skip
            layers.append({
                "name": f"N {i} at u", "kind": "markers", "color": color, "edge": "#000",
                "size": 5, "z": 6, "extent": False,
                "at": {
                    "op": "rows", "count": 1, "start": {"param": "t", "times": self.steps},
                    "of": _const(np.column_stack([u, at[:, i]])),
                },
            })  # fmt: skip
            legend.append({"label": f"N{_subscript(i)},{_subscript(p)}", "color": color})
        return self._basis_scene(p, count, (low, high), layers, legend, distinct, counts, {})

    #: Samples per knot span of a basis function's graph drawn in the page.
    per_span = 50

    def _curve_scene(self, p, knots, spline, distinct, counts):
        """The basis on equal knot spans, drawn in the page: ``N_i`` is the B-spline of
        the points ``(ξ_j, δ_ij)`` (``ξ_j`` the Greville abscissae, so that its x is ``u``),
        a curve of the core's coefficients; its graph is the spans of its support, its dot
        the curve at ``t``. Small: every degree's scene is saved for the offline page."""
        count = knots.shape[0] - p - 1
        low, high = spline.domain
        S = spline.n_segments
        greville = np.array([knots[j + 1 : j + p + 1].mean() for j in range(count)])
        breaks = low + spline.breakpoints * (high - low)  # in u
        t = {"param": "t"}
        layers = [
            {
                "name": "cursor", "kind": "line", "color": "#333333", "width": 1.5,
                "dash": [5, 4], "z": 4, "extent": False,
                "at": {"op": "add", "scale": [t, 1.0], "of": [
                    _const([[high - low, 0.0], [high - low, 0.0]]),
                    _const([[low, -0.1], [low, 1.12]]),
                ]},
            },
        ]  # fmt: skip
        curves, legend = {}, []
        for i in range(count):
            color = index_color(i)
            graph = np.column_stack([greville, np.eye(count)[i]])
            coefficients = np.array(BSpline(graph, p, knots).coefficients)
            # what is zero up to the conversion's rounding is zero (N_i vanishes there),
            # and x is u on every span exactly (the Greville sum up to rounding)
            coefficients[np.abs(coefficients) < 1e-14] = 0.0
            coefficients[:, :, 0] = 0.0
            coefficients[0, :, 0] = breaks[:-1]
            coefficients[1, :, 0] = np.diff(breaks)
            curves[f"N {i}"] = fixed_curve(coefficients)
            first = int(np.searchsorted(breaks, max(knots[i], low) + 1e-14 * (high - low)))
            stop = int(np.searchsorted(breaks, min(knots[i + p + 1], high) - 1e-14 * (high - low)))
            first, stop = max(first - 1, 0), max(min(stop + 1, S), first)
            layers.append({
                "name": f"N {i}", "kind": "line", "color": color, "width": 2, "z": 3,
                "at": {"op": "sample", "curve": f"N {i}", "per": self.per_span,
                       "segments": [first, stop]},
            })  # fmt: skip
            layers.append({
                "name": f"N {i} at u", "kind": "markers", "color": color, "edge": "#000",
                "size": 5, "z": 6, "extent": False,
                "at": {"op": "at", "curve": f"N {i}", "t": t},
            })  # fmt: skip
            legend.append({"label": f"N{_subscript(i)},{_subscript(p)}", "color": color})
        return self._basis_scene(p, count, (low, high), layers, legend, distinct, counts, curves)

    def _basis_scene(self, p, count, domain, layers, legend, distinct, counts, curves):
        low, high = domain
        layers.insert(0, {
            "name": "domain", "kind": "line", "group": 2, "color": "#555555", "width": 1,
            "dash": [2, 3], "z": 1,
            "at": _const([[low, -0.1], [low, 1.12], [high, -0.1], [high, 1.12]]),
        })  # fmt: skip
        repeated = [k for k, c in enumerate(counts) if c > 1]
        layers.append({
            "name": "multiplicities", "kind": "labels",
            "at": _const(self.knot_marks(distinct[repeated])),
            "text": [f"×{counts[k]}" for k in repeated],
        })  # fmt: skip
        return {
            "panels": [
                {
                    "title": f"B-spline basis, degree {p}: {count} functions",
                    "aria": "the B-spline basis",
                    "equal": False,
                    "limits": [None, None, -0.1, 1.12],
                    "xlabel": "u",
                }
            ],
            "aspect": 0.42,
            "curves": curves,
            "layers": layers,
            "legend": legend,
            "point_names": [f"knot u = {format_readout(k)}" for k in distinct],
            "locked_message": (
                "The marks are the knots: they follow from the degree (and the knot vector given)."
            ),
            "readouts": [{"name": "t", "param": "t"}],
        }

    def readouts(self, points, params):
        p, knots = params["degree"], self.knots_for(params["degree"])
        count = knots.shape[0] - p - 1
        spline = BSpline(np.zeros((count, 2)), p, knots)
        low, high = spline.domain
        u = low + params["t"] * (high - low)
        at = bspline_basis(knots, p, u)
        j = spline.span(params["t"])
        nonzero = [int(i) for i in np.flatnonzero(at > 0.0)]
        return {
            "degree p": p,
            "u": u,
            "Σ_i N_i,p(u)": float(at.sum()),
            "non-zero at u: i =": ", ".join(map(str, nonzero)),
            "the p + 1 of span j: i =": f"{j - p} … {j} (j = {j})",
            "N_i,p(u) of those": at[j - p : j + 1],
            "knots": knots,
        }


def explore_bspline_basis(degree: int = 3, knots=None, t: float = 0.4, **options) -> BasisExplorer:
    """Lesson 06 §5: the basis functions ``N_{i,p}(u)`` with a cursor (slider, Play).

    ``degree`` 1 … 5 (a slider); ``knots`` default to the clamped uniform vector of four
    segments for each degree.
    """
    return BasisExplorer(degree=degree, knots=knots, t=t, **options)


# --------------------------------------------------------------------------- 6. multiplicity
KNOT_ENDS = ("clamped", "open")


def multiplicity_knots(n: int, ends: str, multiplicity: int, degree: int = 3) -> np.ndarray:
    """The knot vector of the multiplicity figure: clamped or open (uniform) ends, and the
    middle knot ``u*`` of the domain repeated ``multiplicity`` times, its nearest
    neighbours (left, right, left, …) slid onto it. Needs ``n >= degree + 4``."""
    knots = bspline_knots(n, degree, "clamped" if ends == "clamped" else "uniform")
    middle = (degree + n) // 2
    for step in range(1, multiplicity):
        offset = (step + 1) // 2 * (-1 if step % 2 else 1)
        knots[middle + offset] = knots[middle]
    return knots


class KnotMultiplicityExplorer(LiveFigure):
    """Lesson 06 §6: knot multiplicity, live, on a cubic B-spline.

    ``ends``: clamped (``p + 1`` equal knots at each end: the curve starts at ``P_0`` and
    ends at ``P_{n-1}``, tangent to the polygon) or open (equally spaced knots: it starts
    and ends near, not at, them). ``multiplicity`` repeats the middle knot ``u*``: the
    curve is ``C^{3-m}`` there, and at ``m = 3`` it passes through a control point with
    a corner. The circles on the curve are the knots (``×m`` marks a repeated one).

    At fixed knots the curve is linear in the points: the page draws a drag; the ends and
    the multiplicity (new knots) come from the kernel.
    """

    parameters = (
        Choice("ends", KNOT_ENDS, "clamped", "ends"),
        Slider("multiplicity", 1, 3, 1, 1, "multiplicity of u*", integer=True),
    )
    min_points = 7
    max_points = 14
    degree = 3

    def _spline(self, points, params) -> BSpline:
        n = points.shape[0]
        knots = multiplicity_knots(n, params["ends"], params["multiplicity"], self.degree)
        return BSpline(points, self.degree, knots)

    def scene(self, n, params):
        p, m = self.degree, params["multiplicity"]
        spline = self._spline(np.eye(n), params)
        knots = spline.knots
        star = float(knots[(p + n) // 2])
        low, high = spline.domain
        t_star = (star - low) / (high - low)
        grid = spline.sample_parameters(_per_segment(spline.n_segments))
        distinct, counts = np.unique(knots[p : n + 1], return_counts=True)
        inside = np.clip((distinct - low) / (high - low), 0.0, 1.0)
        repeated = [i for i, c in enumerate(counts) if c > 1]
        return {
            "panels": [
                {
                    "title": (
                        f"cubic B-spline, {params['ends']} ends, u* = {format_readout(star)} "
                        f"repeated {m}×"
                    ),
                    "aria": "knot multiplicity",
                }
            ],
            "aspect": 0.55,
            "curves": {},
            "layers": [
                _points_layer(),
                {
                    "name": "curve",
                    "kind": "line",
                    "color": C["curve"],
                    "width": 2.5,
                    "z": 3,
                    "at": linear_map(lambda P: self._spline(P, params)(grid), n),
                },
                {
                    "name": "knots",
                    "kind": "markers",
                    "hollow": True,
                    "color": "#000",
                    "size": 4.5,
                    "z": 6,
                    "at": linear_map(lambda P: self._spline(P, params)(inside), n),
                },
                {
                    "name": "u*",
                    "kind": "markers",
                    "color": C["highlight"],
                    "edge": "#000",
                    "size": 6.5,
                    "z": 6,
                    "at": linear_map(lambda P: self._spline(P, params)(t_star)[None], n),
                },
                {
                    "name": "point labels",
                    "kind": "labels",
                    "at": {"op": "points"},
                    "text": [f"P{_subscript(i)}" for i in range(n)],
                },
                {
                    "name": "multiplicities",
                    "kind": "labels",
                    "at": linear_map(lambda P: self._spline(P, params)(inside[repeated]), n),
                    "text": [f"×{counts[i]}" for i in repeated],
                },
            ],
            "readouts": [
                {
                    "name": "c(u*)",
                    "value": linear_map(lambda P: self._spline(P, params)(t_star)[None], n),
                }
            ],
        }

    def readouts(self, points, params):
        m, n = params["multiplicity"], points.shape[0]
        spline = self._spline(points, params)
        knots = spline.knots
        star = float(knots[(self.degree + n) // 2])
        t_star = (star - spline.domain[0]) / (spline.domain[1] - spline.domain[0])
        at_star = spline(t_star)
        scale = _size(points)
        hits = np.flatnonzero(np.hypot(*(points - at_star).T) <= 1e-9 * scale)
        return {
            "knots": knots,
            "u*": star,
            "multiplicity m": m,
            "continuity at u*": f"C{_superscript(self.degree - m)} (C^(p − m), p = {self.degree})",
            "c(u*) is a control point": f"yes, P{_subscript(int(hits[0]))}" if hits.size else "no",
            "c(0) − P₀": _rounded(spline(0.0) - points[0], scale),
            "c(1) − Pₙ₋₁": _rounded(spline(1.0) - points[-1], scale),
            "segments": spline.n_segments,
        }

    @property
    def curve(self) -> BSpline:
        """The B-spline drawn, from the core."""
        return self._spline(self.points, self.params)

    @property
    def knots(self) -> np.ndarray:
        """The knot vector drawn now."""
        return self.curve.knots


def explore_knot_multiplicity(
    control_points=None, ends: str = "clamped", multiplicity: int = 1, **options
) -> KnotMultiplicityExplorer:
    """Lesson 06 §6: clamped or open ends, and the multiplicity 1 … 3 of the middle knot.

    ``control_points`` (at least seven) default to the lesson's seven.
    """
    points = _points(control_points, CONTROL, "control_points", 7)
    return KnotMultiplicityExplorer(points, ends=ends, multiplicity=multiplicity, **options)


# --------------------------------------------------------------------------- 7. Bézier form
def uniform_cubic(points) -> BSpline:
    """The uniform (open) cubic B-spline with ``points`` as its control points."""
    points = np.asarray(points, dtype=float)
    return BSpline(points, 3, bspline_knots(points.shape[0], 3, "uniform"))


class BSplineBezierExplorer(LiveFigure):
    """Lesson 06 §7: every segment of a uniform cubic B-spline is a cubic Bézier curve.

    Each segment in its own colour with its Bézier control polygon (``BSpline.to_bezier``):
    the inner Bézier points (squares) at the thirds of the control polygon's legs, the
    joins (circles) at the midpoints between the two thirds next to each control point.
    The readouts check both against the core: the largest distance from the thirds
    rule, and from the B-spline itself.
    """

    parameters = (Toggle("thirds", True, "thirds of the legs"),)
    page_parameters = ("thirds",)
    min_points = 4
    max_points = 14

    def scene(self, n, params):
        curve = curve_map(uniform_cubic, n)
        S = curve["S"]
        pieces = {"op": "pieces", "curve": "c", "per": 64}
        bezier = {"op": "bezier", "curve": "c"}
        layers = [
            _points_layer(),
            {
                "name": "thirds",
                "kind": "markers",
                "when": "thirds",
                "marker": "D",
                "color": "#555555",
                "size": 2.5,
                "z": 2,
                "at": linear_map(
                    lambda p: np.concatenate([(2 * p[:-1] + p[1:]) / 3, (p[:-1] + 2 * p[1:]) / 3]),
                    n,
                ),
            },
        ]
        for s in range(S):
            color = index_color(s)
            layers += [
                {
                    "name": f"segment {s}",
                    "kind": "line",
                    "color": color,
                    "width": 3.5,
                    "z": 3,
                    "at": {"op": "rows", "of": pieces, "start": 65 * s, "count": 65},
                },
                {
                    "name": f"Bézier polygon {s}",
                    "kind": "line",
                    "color": color,
                    "width": 1.2,
                    "dash": [5, 3],
                    "z": 4,
                    "at": {"op": "rows", "of": bezier, "start": 4 * s, "count": 4},
                },
                {
                    "name": f"inner {s}",
                    "kind": "markers",
                    "marker": "s",
                    "color": color,
                    "edge": "#000",
                    "size": 4,
                    "z": 5,
                    "at": {"op": "rows", "of": bezier, "start": 4 * s + 1, "count": 2},
                },
            ]
        layers.append({
            "name": "joins", "kind": "markers", "hollow": True, "edge": "#000",
            "color": "#000", "size": 4.5, "z": 6,
            "at": {"op": "cat", "of": [
                {"op": "each", "curve": "c", "u": 0.0},
                {"op": "at", "curve": "c", "t": 1.0},
            ]},
        })  # fmt: skip
        return {
            "panels": [
                {
                    "title": "uniform cubic B-spline = cubic Bézier segments",
                    "aria": "the Bézier segments of a B-spline",
                }
            ],
            "aspect": 0.55,
            "curves": {"c": curve},
            "layers": layers,
            "legend": [
                {"label": "joins q₀, q₃ (circles)", "color": "#000", "kind": "ring"},
                {"label": "inner q₁, q₂ (squares) at the thirds (diamonds)", "color": "#555555"},
            ],
            "readouts": [
                {
                    "name": "segment 0: q₀ … q₃",
                    "value": {"op": "rows", "of": bezier, "start": 0, "count": 4},
                }
            ],
        }

    def readouts(self, points, params):
        spline = uniform_cubic(points)
        q = spline.to_bezier()  # (S, 4, 2)
        u = np.linspace(0.0, 1.0, 65)
        pieces = np.array([BezierCurve(segment)(u) for segment in q])
        t = (np.arange(spline.n_segments)[:, None] + u[None, :]) / spline.n_segments
        difference = float(np.abs(pieces - spline(t.ravel()).reshape(pieces.shape)).max())
        p = points
        thirds = np.stack([(2 * p[1:-2] + p[2:-1]) / 3, (p[1:-2] + 2 * p[2:-1]) / 3], axis=1)
        joins = (p[:-2] + 4 * p[1:-1] + p[2:]) / 6  # midpoints between neighbouring thirds
        rule = max(
            float(np.abs(q[:, 1:3] - thirds).max()),
            float(np.abs(q[:, 0] - joins[:-1]).max()),
            float(np.abs(q[:, 3] - joins[1:]).max()),
        )
        return {
            "segments": spline.n_segments,
            "max |Bézier segments − B-spline|": difference,
            "max |to_bezier − thirds rule|": rule,
        }

    @property
    def curve(self) -> BSpline:
        """The B-spline drawn, from the core."""
        return uniform_cubic(self.points)


def explore_bspline_to_bezier(control_points=None, **options) -> BSplineBezierExplorer:
    """Lesson 06 §7: a uniform cubic B-spline, each segment in its colour with its Bézier
    control points; ``control_points`` default to the lesson's seven."""
    return BSplineBezierExplorer(_points(control_points, CONTROL, "control_points", 4), **options)


# --------------------------------------------------------------------------- 8. Kochanek–Bartels
#: The conventions box: what the parameters mean in the terms of lesson 04.
KB_CONVENTIONS = (
    "T = C = B = 0: Catmull-Rom. C = B = 0: the cardinal spline of lesson 04 with "
    "k = (1 − T)/2. C ≠ 0: incoming and outgoing tangents differ, the curve is no "
    "longer C¹."
)
_TCB = ("tension", "continuity", "bias")


class KochanekBartelsExplorer(LiveFigure):
    """Lesson 06 §8: Kochanek–Bartels splines, tension, continuity and bias.

    At every point both tangents, drawn at a third (the Bézier handles): the outgoing
    ``m_i⁺`` (green, leaving the point) and the incoming ``m_i⁻`` (orange, arriving). They
    coincide unless ``C ≠ 0``. The readouts give the conventions of lesson 04 in these
    terms: ``k = (1 − T)/2`` for ``C = B = 0`` (``KochanekBartels.k``), the distance from
    that cardinal spline, and whether the joins are C¹.

    The curve is linear in each of T, C and B (with their products): the core hands the
    page one matrix per product, so the three sliders are drawn in the page.
    """

    parameters = (
        Slider("tension", -1.0, 1.0, 0.05, 0.0, "tension T"),
        Slider("continuity", -1.0, 1.0, 0.05, 0.0, "continuity C"),
        Slider("bias", -1.0, 1.0, 0.05, 0.0, "bias B"),
        Choice("ends", ENDS, "control", "ends"),
    )
    page_parameters = _TCB
    buttons = (
        Button("T = C = B = 0: Catmull-Rom", "back to Catmull-Rom", tension=0.0,
               continuity=0.0, bias=0.0),
    )  # fmt: skip
    min_points = 2
    max_points = 16

    def minimum_points(self, params):
        return 4 if params["ends"] == "control" else 2

    def needs(self, params):
        return f"KochanekBartelsExplorer with ends={params['ends']!r}"

    def scene(self, n, params):
        ends = params["ends"]

        def make(p, tension, continuity, bias):
            return KochanekBartels(p, tension, continuity, bias, ends)

        curve = multilinear_curve_map(make, n, _TCB)
        knots = linear_map(lambda p: make(p, 0.0, 0.0, 0.0).knots, n)
        outgoing = multilinear_map(lambda p, **v: make(p, **v).outgoing_tangents, n, _TCB)
        incoming = multilinear_map(lambda p, **v: make(p, **v).incoming_tangents, n, _TCB)
        orange = PALETTE["orange"]
        return {
            "panels": [
                {"title": "Kochanek–Bartels: tension, continuity, bias", "aria": "the spline"}
            ],
            "aspect": 0.5,
            "curves": {"c": curve},
            "layers": [
                _curve_layer("c", curve["S"]),
                {
                    "name": "outgoing",
                    "kind": "arrows",
                    "from": knots,
                    "at": outgoing,
                    "scale": 1 / 3,
                    "color": C["tangent"],
                    "width": 1.8,
                    "z": 4,
                },
                {
                    "name": "incoming",
                    "kind": "arrows",
                    "at": incoming,
                    "scale": 1 / 3,
                    "from": {"op": "add", "of": [knots, incoming], "scale": [1, -1 / 3]},
                    "color": orange,
                    "width": 1.8,
                    "z": 4,
                },
            ],
            "legend": [
                {"label": "outgoing m_i⁺/3", "color": C["tangent"]},
                {"label": "incoming m_i⁻/3", "color": orange},
            ],
            "readouts": [
                {"name": "tension T", "param": "tension"},
                {"name": "continuity C", "param": "continuity"},
                {"name": "bias B", "param": "bias"},
            ],
        }

    def readouts(self, points, params):
        t, c, b = params["tension"], params["continuity"], params["bias"]
        spline = KochanekBartels(points, t, c, b, params["ends"])
        outgoing, incoming = spline.outgoing_tangents, spline.incoming_tangents
        kink = float(np.abs(outgoing - incoming)[1:-1].max(initial=0.0))
        scale = _size(points)
        readouts: dict = {}
        try:
            k = spline.k
            cardinal = CardinalSpline(points, k, params["ends"])
            grid = np.linspace(0.0, 1.0, 101)
            readouts["k of lesson 04: (1 − T)/2"] = k
            readouts["max |KB − CardinalSpline(k)|"] = float(
                np.abs(spline(grid) - cardinal(grid)).max()
            )
        except AttributeError:
            readouts["k of lesson 04: (1 − T)/2"] = "none: C ≠ 0 or B ≠ 0"
        readouts["inner joins C¹"] = (
            "yes: m_i⁺ = m_i⁻"
            if kink <= 1e-12 * scale
            else f"no: max |m_i⁺ − m_i⁻| = {format_readout(kink)}"
        )
        readouts["conventions"] = KB_CONVENTIONS
        return readouts

    @property
    def curve(self) -> KochanekBartels:
        """The spline drawn, from the core."""
        p = self.params
        return KochanekBartels(self.points, p["tension"], p["continuity"], p["bias"], p["ends"])


def explore_kochanek_bartels(
    points=None, tension: float = 0.0, continuity: float = 0.0, bias: float = 0.0,
    ends: str = "control", **options,
) -> KochanekBartelsExplorer:  # fmt: skip
    """Lesson 06 §8: tension, continuity and bias sliders (−1 … 1), both tangents drawn.

    ``points`` default to the first seven of the lesson's wave; ``ends`` as for
    :class:`~splinelab.CardinalSpline`.
    """
    return KochanekBartelsExplorer(
        _points(points, WAVE[:7], "points", 2), tension=tension, continuity=continuity,
        bias=bias, ends=ends, **options,
    )  # fmt: skip


# --------------------------------------------------------------------------- 9. rational arc
#: The choice of the exact arc's weight ``cos(θ/2)`` (the button sets it).
CIRCLE = "cos(θ/2)"
WEIGHT_ENDS = ("slider", "0", "∞", CIRCLE)
#: The log-scaled weight slider runs over 10^LOG_RANGE[0] … 10^LOG_RANGE[1].
LOG_RANGE = (-2.0, 2.0)


def arc_points(theta: float) -> np.ndarray:
    """``P_0``, ``P_2`` on the unit circle at angles ``∓θ/2`` and ``P_1`` where their
    tangents cross, at distance ``1 / cos(θ/2)`` on the bisector."""
    half = theta / 2.0
    return np.array([[math.cos(half), -math.sin(half)], [1.0 / math.cos(half), 0.0],
                     [math.cos(half), math.sin(half)]])  # fmt: skip


class RationalArcExplorer(LiveFigure):
    """Lesson 06 §9: exact circles need weights.

    The rational quadratic Bézier curve with ``P_0``, ``P_2`` on the unit circle at
    ``∓θ/2`` and ``P_1`` where the tangents there cross, weights ``(1, w, 1)``. The
    middle weight runs from 0 (the chord) to ∞ (the control polygon): a log-scaled slider
    over ``10⁻² … 10²`` and the two ends by the ``w`` choice. At ``w = cos(θ/2)`` (the
    button, or the choice) the curve is the circle's arc: the readout of its largest
    radial error ``max | |c(t)| − 1 |`` drops to rounding. Below it the curve is an
    ellipse's arc, at 1 the parabola, above a hyperbola's.

    The curve is not linear in the weight, and the points follow ``θ``: the page computes
    both from ``θ`` and ``w`` (the scene's ``rational_arc`` op, the rational quadratic in
    closed form, held to :class:`~splinelab.rational.RationalBezierCurve` by the tests),
    so the sliders move the figure in one frame, offline too; the kernel computes the
    readouts (the points are not dragged: they follow ``θ``, :attr:`control_points`).
    """

    parameters = (
        Slider("theta", 0.1, 2.8, 0.01, math.pi / 2, "θ (rad)"),
        Slider("log_weight", *LOG_RANGE, 0.01, 0.0, "log₁₀ w"),
        Choice("weight_end", WEIGHT_ENDS, "slider", "w"),
    )
    buttons = (
        Button("w = cos(θ/2): the circle", "the weight of the exact arc", weight_end=CIRCLE),
    )
    page_parameters = ("theta", "log_weight")
    min_points = 3
    max_points = 3

    def __init__(self, **kwargs):
        kwargs.setdefault("editable", False)
        theta = as_real(kwargs.get("theta", math.pi / 2), "theta")
        super().__init__(arc_points(theta), **kwargs)

    @property
    def circle_weight(self) -> float:
        """``cos(θ/2)``, the middle weight of the exact arc at the current ``θ``."""
        return math.cos(self.params["theta"] / 2.0)

    @property
    def control_points(self) -> np.ndarray:
        """``P_0, P_1, P_2`` at the current ``θ`` (:func:`arc_points`)."""
        return arc_points(self.params["theta"])

    def weight(self, params) -> float:
        """The middle weight ``w`` the parameters say: 0, ∞, ``cos(θ/2)`` or the slider's."""
        end = params["weight_end"]
        if end == CIRCLE:
            return math.cos(params["theta"] / 2.0)
        return {"0": 0.0, "∞": math.inf}.get(end, 10.0 ** params["log_weight"])

    def fixed_indices(self, params):
        return (0, 1, 2)

    def _arrays(self, params) -> dict:
        points = arc_points(params["theta"])
        w = self.weight(params)
        if math.isinf(w):  # the limit: the control polygon
            u = np.linspace(0.0, 1.0, 129)[:, None]
            samples = np.vstack([points[0] + u * (points[1] - points[0]),
                                 points[1] + u[1:] * (points[2] - points[1])])  # fmt: skip
            shoulder = points[1]
        else:
            curve = RationalBezierCurve(points, [1.0, w, 1.0])
            samples = curve(np.linspace(0.0, 1.0, 513))
            shoulder = curve(0.5)
        return {"points": points, "w": w, "samples": samples, "shoulder": shoulder}

    def scene(self, n, params):
        angle = np.linspace(0.0, 2.0 * math.pi, 361)
        end = {CIRCLE: "circle", "0": "0", "∞": "∞"}.get(params["weight_end"], "slider")
        arc = {"op": "rational_arc", "theta": {"param": "theta"},
               "log_weight": {"param": "log_weight"}, "end": end}  # fmt: skip
        middle = {"0": "P₁ (w = 0)", "∞": "P₁ (w = ∞)"}.get(end, "P₁ (weight w)")
        return {
            "panels": [
                {"title": "rational quadratic Bézier: weights (1, w, 1)", "aria": "the arc"}
            ],
            "aspect": 0.6,
            "drag_panels": [],
            "curves": {},
            "layers": [
                {
                    "name": "unit circle",
                    "kind": "line",
                    "color": "#555555",
                    "width": 1,
                    "dash": [2, 3],
                    "z": 1,
                    "at": _const(np.column_stack([np.cos(angle), np.sin(angle)])),
                },
                {
                    "name": "polygon",
                    "kind": "line",
                    "color": C["polygon"],
                    "width": 1.2,
                    "dash": [5, 4],
                    "z": 2,
                    "at": {**arc, "part": "points"},
                },
                {
                    "name": "curve",
                    "kind": "line",
                    "color": C["curve"],
                    "width": 2.5,
                    "z": 3,
                    "at": {**arc, "part": "curve", "count": 513},
                },
                {
                    "name": "control points",
                    "kind": "markers",
                    "color": C["points"],
                    "size": 5,
                    "z": 5,
                    "at": {**arc, "part": "points"},
                },
                {
                    "name": "c(1/2)",
                    "kind": "markers",
                    "color": C["cursor"],
                    "edge": "#000",
                    "size": 5,
                    "z": 6,
                    "at": {**arc, "part": "shoulder"},
                },
                {
                    "name": "labels",
                    "kind": "labels",
                    "at": {**arc, "part": "points"},
                    "text": ["P₀ (w = 1)", middle, "P₂ (w = 1)"],
                },
            ],
            "legend": [
                {"label": "unit circle", "color": "#555555", "dash": True},
                {"label": "c(1/2)", "color": C["cursor"], "kind": "ring"},
            ],
        }

    def readouts(self, points, params):
        theta = params["theta"]
        d = self._arrays(params)
        w = d["w"]
        error = float(np.abs(np.hypot(*d["samples"].T) - 1.0).max())
        cos_half = math.cos(theta / 2.0)
        if w == 0.0:
            kind = "the chord (w = 0)"
        elif math.isinf(w):
            kind = "the control polygon (w = ∞)"
        elif abs(w - cos_half) <= 1e-12:
            kind = "the circle's arc (w = cos(θ/2))"
        else:
            kind = "an ellipse's arc" if w < 1 else "a parabola" if w == 1 else "a hyperbola's arc"
        return {
            "θ (degrees)": f"{math.degrees(theta):.1f}°",
            "w": "∞" if math.isinf(w) else w,
            "cos(θ/2)": cos_half,
            "max radial error | |c(t)| − 1 |": error,
            "the curve is": kind,
        }

    @property
    def samples(self) -> np.ndarray:
        """The curve drawn now (or the control polygon, at ``w = ∞``)."""
        return self._arrays(self.params)["samples"]


def weight_params(weight) -> dict:
    """The explorer's parameters for a middle weight: 0, ∞ or one in ``10⁻² … 10²``."""
    if isinstance(weight, numbers.Real) and not isinstance(weight, bool) and weight == math.inf:
        return {"weight_end": "∞"}
    w = as_real(weight, "weight")
    if w == 0.0:
        return {"weight_end": "0"}
    low, high = 10.0 ** LOG_RANGE[0], 10.0 ** LOG_RANGE[1]
    if not (math.isfinite(w) and low <= w <= high):
        raise ValueError(
            f"weight must be 0, math.inf or in [{low:g}, {high:g}] (the slider's range), "
            f"got {weight!r}"
        )
    return {
        "weight_end": "slider",
        "log_weight": min(max(math.log10(w), LOG_RANGE[0]), LOG_RANGE[1]),
    }


def explore_rational_arc(
    theta: float = math.pi / 2, weight: float = 1.0, **options
) -> RationalArcExplorer:
    """Lesson 06 §9: the rational quadratic on the unit circle's arc of ``theta`` radians
    (0.1 … 2.8), middle weight ``weight`` (0, ``math.inf`` or ``1e-2 … 1e2``).

    At ``weight = cos(theta / 2)`` it is the circle (the button sets it).
    """
    return RationalArcExplorer(theta=theta, **weight_params(weight), **options)
