"""Lesson 06's explorers: curves that are C².

The trilemma (interpolating, C² and local: pick two), the natural spline's tridiagonal
system, its end conditions, de Boor's cascade, the B-spline basis, knot multiplicity, the
Bézier segments of a uniform B-spline, Kochanek–Bartels' tension, continuity and bias, and
the rational quadratic that draws an exact circle arc. Every number comes from the core
(:mod:`splinelab.cubic_spline`, :mod:`splinelab.bspline`, :mod:`splinelab.kochanek_bartels`,
:mod:`splinelab.rational`); these classes only draw it.
"""

from __future__ import annotations

import math
import numbers
from html import escape

import ipywidgets
import matplotlib as mpl
import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D

from .. import plotting
from .._validation import as_int, as_points, as_real
from ..bezier import BezierCurve
from ..bspline import BSpline, bspline_basis, bspline_knots
from ..cardinal import ENDS, CardinalSpline
from ..cubic_spline import CubicSpline
from ..kochanek_bartels import KochanekBartels
from ..plotting import COLORS, PALETTE, extent_of, set_line, style_params
from ..rational import RationalBezierCurve
from ._controls import Choice, Slider, Toggle
from ._explorer import Explorer, Frame, format_value
from ._html import readout_name_html
from ._labels import PlacedLabels
from ._lessons_base import (
    SAMPLES,
    ArtistGroup,
    draw_segments,
    moved_mask,
    moved_segments,
    place_beside,
    plain_line,
)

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
#: What counts as "moved": more than this share of the figure's size (the rounding of a
#: solve is about 1e-15 of it; a real move is many orders above).
MOVED = 1e-9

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


def _in_style(explorer):
    """The explorer's style, for an artist made after the figure (a new legend)."""
    return mpl.rc_context(style_params(explorer.style) if explorer.style else {})


def _placed_labels(ax) -> PlacedLabels:
    """Labels that keep the figure's style: they are made when the figure is drawn, so
    their size is fixed now, while the style is in force (0.83 of the text, "small")."""
    return PlacedLabels(ax, fontsize=0.83 * float(mpl.rcParams["font.size"]))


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


class _DragBaseline:
    """The samples of the state before the last change of the points (a drag counts
    once, from its first motion to its release), to measure what moved."""

    def __init__(self):
        self.start = None

    def before(self, explorer, key: str):
        previous = getattr(explorer, "_frame", None)
        if previous is None:
            return None
        if explorer.dragging:
            if self.start is None:
                self.start = previous.data[key]
            return self.start
        self.start = None
        return previous.data[key]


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


class TrilemmaExplorer(Explorer):
    """Lesson 06 §1: a cubic spline cannot interpolate, be C² and be local at once.

    Three panels, the same points in each (drag a point in any of them: it moves in all
    three): Catmull-Rom, the natural cubic spline and the uniform cubic B-spline (the
    points are its control points), each with its curvature comb (one scale for all
    three, so the combs compare) and, lit, the part of the curve that moved in the last
    drag. The readouts give each curve's moved share: the share of its samples (at least
    256, equal steps of ``t`` in every segment) that moved by more than ``1e-9`` of the
    figure's size. An interpolating curve's samples at the points it passes through that
    did not move stay where they are: the natural spline's share is just under 1.
    """

    parameters = (Toggle("comb", True, "curvature comb"),)
    min_points = 5
    max_points = 16
    figsize = (10.0, 3.6)

    def __init__(self, points, **kwargs):
        self._baseline = _DragBaseline()
        super().__init__(points, **kwargs)

    def drag_axes(self):
        return tuple(self.figure.axes[:3])

    def build(self, figure):
        axes = figure.subplots(1, 3, sharex=True, sharey=True)
        self.drawings = {}
        for i, (ax, (name, properties)) in enumerate(zip(axes, TRILEMMA, strict=True)):
            # at most 15 pt: three titles side by side on the projector too
            size = min(float(mpl.rcParams["font.size"]), 15.0)
            ax.set_title(f"{name}\n{properties}", fontsize=size)
            moved = draw_segments(ax, COLORS["highlight"], linewidths=8.0, alpha=0.4, zorder=2)
            teeth = LineCollection([], colors=COLORS["comb"], linewidths=0.8, zorder=1)
            ax.add_collection(teeth, autolim=False)
            self.drawings[f"comb {i}"] = ArtistGroup(
                teeth, plain_line(ax, "-", color=COLORS["comb"], lw=1.0, zorder=1)
            )
            self.drawings[f"moved {i}"] = ArtistGroup(moved)
            self.drawings[f"curve {i}"] = ArtistGroup(
                plain_line(ax, "-", color=COLORS["curve"], lw=plotting.line_width(), zorder=3)
            )
            self.drawings[f"points {i}"] = plotting.draw_control_polygon(
                ax, self._points, polygon=(i == 2)
            )
            self.drawings[f"share {i}"] = ArtistGroup(
                ax.text(
                    0.02, 0.03, "", transform=ax.transAxes, fontsize="small", zorder=9,
                    bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none", "pad": 1.5},
                )
            )  # fmt: skip

    def compute(self, points, params):
        curves = trilemma_curves(points)
        samples = [plotting.sample_curve(c, SAMPLES)[1] for c in curves]
        size = _size(points, *samples)
        previous = getattr(self, "_frame", None)
        before = self._baseline.before(self, "samples")
        unchanged = previous is not None and np.array_equal(points, previous.points)
        if unchanged and not self.dragging:  # a toggle: the last drag's shares stay
            masks = previous.data["masks"]
        elif before is None or any(
            b.shape != s.shape for b, s in zip(before, samples, strict=True)
        ):
            masks = [None, None, None]  # the first state, or a point added or removed
        else:
            masks = [moved_mask(s, b, MOVED * size) for s, b in zip(samples, before, strict=True)]
        combs = [plotting.curvature_comb(c, 121, scale=1.0) for c in curves]  # tips - base = κ
        largest = max(float(np.hypot(*(tips - base).T).max()) for base, tips in combs)
        scale = 0.15 * size / largest if largest > 0 else 0.0  # one scale: the combs compare
        combs = [(base, base + scale * (tips - base)) for base, tips in combs]
        readouts = {}
        for (name, _), mask in zip(TRILEMMA, masks, strict=True):
            readouts[f"{name}: share moved"] = (
                float(mask.mean()) if mask is not None else "– (no drag yet)"
            )
        readouts["share moved counts"] = (
            f"each curve's samples ({', '.join(str(len(s)) for s in samples)}: equal steps of t "
            f"in every segment) that moved by more than {MOVED:g} of the figure's size in "
            "the last drag"
        )
        data = {"points": points, "samples": samples, "masks": masks, "combs": combs}
        shown = [tips for _, tips in combs] if params["comb"] else []
        return Frame(curves[1], data, extent_of(points, *samples, *shown), readouts)

    def apply(self, frame):
        if not self.dragging:
            self._baseline.start = None  # the next drag is measured from where it starts
        d = frame.data
        for i, name in enumerate(name for name, _ in TRILEMMA):
            teeth, envelope = self.drawings[f"comb {i}"].items
            base, tips = d["combs"][i]
            teeth.set_segments(np.stack([base, tips], axis=1))
            set_line(envelope, tips)
            for artist in (teeth, envelope):
                artist.set_visible(frame.params["comb"])
            set_line(self.drawings[f"curve {i}"].items[0], d["samples"][i])
            self.drawings[f"points {i}"].update(d["points"])
            mask = d["masks"][i]
            (moved,) = self.drawings[f"moved {i}"].items
            moved.set_segments([] if mask is None else moved_segments(d["samples"][i], mask))
            share = frame.readouts[f"{name}: share moved"]
            (text,) = self.drawings[f"share {i}"].items
            text.set_text(
                "drag a point" if isinstance(share, str) else f"moved: {100 * share:.0f} %"
            )


def explore_trilemma(points=None, comb: bool = True, **options) -> TrilemmaExplorer:
    """Lesson 06 §1: drag a point in any panel; see which curve passes through it, which
    is C² (the comb has no jumps) and which moves only nearby (the lit part).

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
    return format_value(float(x))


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
            f'<td style="{cell}">{escape(format_value(m[i]))}</td></tr>'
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


class SplineSystemExplorer(Explorer):
    """Lesson 06 §2: the natural spline's tridiagonal system, live.

    Beside the figure (below it on a narrow screen) the system ``A m = rhs`` of
    :meth:`CubicSpline.system`: one row per equation, the unknowns ``m_i`` (the tangents
    at the points), the right-hand side and the solution; the end condition's rows are
    highlighted (for ``ends="closed"``, the corners of the cyclic system). Drag a point:
    the right-hand side changes, the matrix does not. The arrows are the solved tangents
    ``m_i / 3`` (the Bézier handles).
    """

    parameters = (Choice("ends", SPLINE_ENDS, "natural", "ends"),)
    min_points = 3
    max_points = 9
    figsize = (6.0, 4.2)

    def __init__(self, points, **kwargs):
        self.system = ipywidgets.HTML()  # apply() fills it, from the first frame on
        self.system.add_class("splinelab-spline-system")
        super().__init__(points, **kwargs)
        place_beside(self, self.system)

    def minimum_points(self, params):
        return 4 if params["ends"] == "not-a-knot" else 3

    def needs(self, params):
        return f"SplineSystemExplorer with ends={params['ends']!r}"

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("C² spline: tangents from one system")
        d = self._frame.data
        self.drawings = {
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
            "tangents": plotting.draw_vectors(ax, d["knots"], d["tangents"], scale=1.0 / 3.0),
            "labels": _placed_labels(ax),
        }
        self.drawings["labels"].markers = (self.drawings["points"].markers,)
        self.drawings["labels"].avoid = (self.drawings["curve"].line,)

    def compute(self, points, params):
        curve = cubic_spline(points, params["ends"])
        system = curve.system()
        _, samples = plotting.sample_curve(curve, SAMPLES)
        m = system.solve()
        readouts = {
            "unknowns": system.size,
            "first row": system.first_row if not system.cyclic else system.inner_rows,
            "last row": system.last_row if not system.cyclic else system.inner_rows,
            "max |A m - rhs|": float(np.abs(system.matrix() @ m - system.rhs).max()),
        }
        data = {
            "samples": samples,
            "points": points,
            "knots": points,
            "tangents": m,
            "matrix": system.matrix(),
            "rhs": np.asarray(system.rhs),
        }
        tips = points + m / 3.0
        return Frame(curve, data, extent_of(points, samples, tips), readouts)

    def apply(self, frame):
        d = frame.data
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self.drawings["tangents"].update(d["knots"], d["tangents"])
        self.drawings["labels"].update(
            d["points"], [f"$P_{{{i}}}$" for i in range(len(d["points"]))]
        )
        self.system.value = system_html(frame.curve.system(), frame.params["ends"])


def explore_spline_system(points=None, ends: str = "natural", **options) -> SplineSystemExplorer:
    """Lesson 06 §2: the natural spline's tridiagonal system beside the figure, live.

    ``ends`` is one of "natural", "clamped" (to the end chords), "not-a-knot" and
    "closed" (the cyclic system); ``points`` default to the first six of the lesson's wave.
    """
    return SplineSystemExplorer(_points(points, WAVE[:6], "points", 3), ends=ends, **options)


# --------------------------------------------------------------------------- 3. end conditions
#: The curves of :class:`EndConditionsExplorer`: (parameter, ends, label, colour, style).
END_CURVES = (
    ("natural", "natural", "natural: c'' = 0 at the ends", PALETTE["blue"], "-"),
    ("clamped", "clamped", "clamped: c' given (arrows)", PALETTE["reddish_purple"], "-"),
    (
        "not_a_knot",
        "not-a-knot",
        "not-a-knot: c''' continuous at P₁, Pₙ₋₂",
        PALETTE["bluish_green"],
        "-",
    ),
    ("closed", "closed", "closed: C² at P₀ too", PALETTE["orange"], "--"),
)


class EndConditionsExplorer(Explorer):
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
    min_points = 4
    max_points = 16
    figsize = (9.0, 4.3)

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("end conditions on the same points")
        d = self._frame.data
        self.drawings = {}
        for (name, _, label, color, style), samples in zip(END_CURVES, d["samples"], strict=True):
            line = plain_line(
                ax, style, color=color, lw=plotting.line_width(), label=label, zorder=3
            )
            set_line(line, samples)
            self.drawings[name] = ArtistGroup(line)
        self.drawings["tangents"] = plotting.draw_vectors(
            ax, d["ends"], d["end tangents"], scale=1.0 / 3.0, color=PALETTE["reddish_purple"]
        )
        self.drawings["points"] = plotting.draw_control_polygon(ax, self._points, polygon=False)
        plotting.legend_below(figure, ncols=2)

    def compute(self, points, params):
        tangents = params["tangent"] * chord_tangents(points)
        curves = [
            CubicSpline(points),
            CubicSpline(points, "clamped", tangents),
            CubicSpline(points, "not-a-knot"),
            CubicSpline(points, closed=True),
        ]
        samples = [plotting.sample_curve(c, SAMPLES)[1] for c in curves]
        natural, clamped, knot, closed = curves

        def jump(curve, i, order):  # c^(order) across the join at the end of segment i
            return curve.segment(i + 1).derivative(0.0, order) - curve.segment(i).derivative(
                1.0, order
            )

        s = clamped.n_segments
        readouts = {
            "natural: c''(0), c''(1)": natural.derivative([0.0, 1.0], 2),
            "clamped: c'(0), c'(1)": clamped.derivative([0.0, 1.0]),
            "clamped: given T_0, T_1": tangents,
            "not-a-knot: jump of c''' at P_1, P_n-2 (per u)": np.array(
                [jump(knot, 0, 3), jump(knot, s - 2, 3)]
            ),
            "closed: c''(1) - c''(0)": closed.derivative(1.0, 2) - closed.derivative(0.0, 2),
        }
        shown = [x for (name, *_), x in zip(END_CURVES, samples, strict=True) if params[name]]
        ends = points[[0, -1]]
        data = {"points": points, "samples": samples, "ends": ends, "end tangents": tangents / s}
        extent = extent_of(points, *shown, ends + tangents / s / 3.0)
        return Frame(natural, data, extent, readouts)

    def apply(self, frame):
        d = frame.data
        for (name, *_), samples in zip(END_CURVES, d["samples"], strict=True):
            (line,) = self.drawings[name].items
            set_line(line, samples)
            line.set_visible(frame.params[name])
        self.drawings["tangents"].update(d["ends"], d["end tangents"])
        self.drawings["tangents"].quiver.set_visible(frame.params["clamped"])
        self.drawings["points"].update(d["points"])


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


class DeBoorExplorer(Explorer):
    """Lesson 06 §4: de Boor's cascade, the B-spline's de Casteljau.

    ``t`` (or Play) moves the point; the ``p + 1`` control points that act in its knot
    span are lit, and every level of the cascade is drawn as in lesson 03's de Casteljau
    figure, its points named ``P_i^(r)`` (up to degree 4). The small circles on the
    curve are its knots, where the segments meet. The readouts: the knot value ``u``,
    the span ``j`` (``u_j ≤ u < u_{j+1}``), which control points act, and ``c(t)`` both
    from the cascade and from the curve.
    """

    parameters = (_T, Toggle("levels", True, "de Boor levels"))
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
        super().__init__(points, **kwargs)

    def minimum_points(self, params):
        return max(self.min_points, self.degree + 1)

    def needs(self, params):
        return f"a B-spline of degree {self.degree}"

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title(f"de Boor's cascade, degree {self.degree}")
        d = self._frame.data
        self.drawings = {
            "active": ArtistGroup(
                plain_line(ax, "-", color=COLORS["highlight"], lw=7.0, alpha=0.35, zorder=1)
            ),
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES),
            "knots": ArtistGroup(
                plain_line(ax, "o", color="white", mec="black", ms=5, mew=1.0, zorder=4)
            ),
            "points": plotting.draw_control_polygon(ax, self._points),
            "levels": plotting.draw_de_casteljau(ax, d["levels"]),
            "labels": _placed_labels(ax),
        }

    def compute(self, points, params):
        spline = BSpline(points, self.degree, self.knots)
        t, p = params["t"], self.degree
        levels = spline.de_boor(t)
        j = spline.span(t)
        low, high = spline.domain
        _, samples = plotting.sample_curve(spline, SAMPLES)
        readouts = {
            "t": t,
            "u = u_p + t (u_n - u_p)": low + t * (high - low),
            "knot span j": j,
            "u_j ≤ u < u_j+1": np.array([spline.knots[j], spline.knots[j + 1]]),
            "control points acting": f"P_{j - p} … P_{j}",
            "c(t) (de Boor)": levels[-1][0],
            "c(t) (the curve)": spline(t),
            "knots": spline.knots,
        }
        data = {
            "samples": samples,
            "points": points,
            "levels": levels,
            "active": points[j - p : j + 1],
            "knots": spline(spline.breakpoints),
            "span": j,
        }
        return Frame(spline, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d, p = frame.data, self.degree
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        set_line(self.drawings["active"].items[0], d["active"])
        set_line(self.drawings["knots"].items[0], d["knots"])
        levels = self.drawings["levels"]
        levels.update(d["levels"])
        shown = frame.params["levels"]
        for line in levels.lines:
            line.set_visible(shown)
        j = d["span"]
        positions, strings, priority = [d["levels"][-1][0]], ["$c(t)$"], [0.0]
        positions += list(d["points"])
        strings += [f"$P_{{{i}}}$" for i in range(len(d["points"]))]
        priority += [1.0] * len(d["points"])
        if shown and (p * (p + 1)) // 2 + p + 1 <= self.max_point_labels:
            for r in range(1, p):
                positions += list(d["levels"][r])
                strings += [f"$P_{{{i}}}^{{({r})}}$" for i in range(j - p + r, j + 1)]
                priority += [1.0 + r] * len(d["levels"][r])
        labels = self.drawings["labels"]
        labels.markers = (
            self.drawings["points"].markers,
            *(levels.lines if shown else ()),
            levels.point,
        )
        labels.avoid = (self.drawings["curve"].line, self.drawings["points"].polygon)
        labels.update(positions, strings, priority=priority, merge=[True] * len(strings))

    def play_artists(self):
        levels = self.drawings["levels"]
        return [
            *levels.lines,
            levels.point,
            self.drawings["labels"],
            *self.drawings["active"].items,
        ]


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


class BasisExplorer(Explorer):
    """Lesson 06 §5: the B-spline basis ``N_{i,p}(u)``, with a cursor at ``t``.

    Each ``N_{i,p}`` keeps its colour at every degree (legend beside). The dots on the
    cursor are ``N_{i,p}(u)``; the readouts give their sum (1 on the domain: the
    partition of unity) and which of them are non-zero (at most ``p + 1``: the span's).
    The knots are the marks along the bottom, with their multiplicity. With the default
    knots (clamped, uniform, four segments) every degree 1 … 5 works; with ``knots``
    given, a degree that vector does not allow is refused in the status line.
    """

    parameters = (Slider("degree", 1, 5, 1, 3, "degree p", integer=True), _T)
    play_parameter = "t"
    min_points = 2
    max_points = 64
    figsize = (9.0, 3.8)

    def __init__(self, *, knots=None, **kwargs):
        if knots is not None:
            degree = as_int(kwargs.get("degree", 3), "degree", minimum=1)
            bspline_basis(knots, degree, 0.5)  # the core checks the knots, by their name
        self.given_knots = None if knots is None else np.asarray(knots, dtype=float)
        params = {"degree": kwargs.pop("degree", 3)}
        kwargs.setdefault("editable", False)
        marks = self.knot_marks(self._knots_for(as_int(params["degree"], "degree")))
        super().__init__(marks, **params, **kwargs)

    def _knots_for(self, degree: int) -> np.ndarray:
        if self.given_knots is not None:
            return self.given_knots
        return bspline_knots(BASIS_SEGMENTS + degree, degree)

    @staticmethod
    def knot_marks(knots) -> np.ndarray:
        return np.column_stack([knots, np.zeros_like(knots)])

    def prepare(self, points, params):
        return self.knot_marks(self._knots_for(params["degree"]))

    def fixed_indices(self, params):
        return tuple(range(self._points.shape[0]))

    def locked_message(self, i, params):
        return "The marks are the knots: they follow from the degree (and the knot vector given)."

    def fit_view(self, extent):
        ax = self.figure.axes[0]
        low, high = float(extent[:, 0].min()), float(extent[:, 0].max())
        pad = 0.03 * (high - low)
        limits = (low - pad, high + pad, -0.1, 1.12)
        if np.allclose((*ax.get_xlim(), *ax.get_ylim()), limits):
            return False
        ax.set_xlim(*limits[:2])
        ax.set_ylim(*limits[2:])
        return True

    def build(self, figure):
        ax = figure.subplots()
        ax.set_xlabel("$u$")
        ax.set_title(" ")  # in the figure's style; apply() gives the text
        self.lines = []  # one per basis function, made as the degree needs them
        self.drawings = {
            "cursor": ArtistGroup(plain_line(ax, "--", color="#333333", lw=1.5, zorder=4)),
            "dots": ArtistGroup(ax.scatter([], [], s=40, zorder=6, edgecolors="black")),
            "knots": ArtistGroup(plain_line(ax, "|", color="black", ms=14, mew=2.0, zorder=5)),
            "multiplicity": ArtistGroup(),
            "domain": ArtistGroup(
                plain_line(ax, ":", color="#555555", lw=1.0, zorder=1),
                plain_line(ax, ":", color="#555555", lw=1.0, zorder=1),
            ),
        }
        self._legend_count = -1

    def compute(self, points, params):
        p, knots = params["degree"], self._knots_for(params["degree"])
        n = knots.shape[0] - p - 1
        spline = BSpline(np.zeros((n, 2)), p, knots)  # checks the knots for this degree
        low, high = spline.domain
        u = low + params["t"] * (high - low)
        grid = np.linspace(knots[0], knots[-1], 401)
        grid = np.union1d(grid, knots)
        values = bspline_basis(knots, p, grid)
        at = bspline_basis(knots, p, u)
        j = spline.span(params["t"])
        nonzero = [int(i) for i in np.flatnonzero(at > 0.0)]
        distinct, counts = np.unique(knots, return_counts=True)
        readouts = {
            "degree p": p,
            "u": u,
            "Σ_i N_i,p(u)": float(at.sum()),
            "non-zero at u: i =": ", ".join(map(str, nonzero)),
            "the p + 1 of span j: i =": f"{j - p} … {j} (j = {j})",
            "N_i,p(u) of those": at[j - p : j + 1],
            "knots": knots,
        }
        data = {
            "grid": grid,
            "values": values,
            "u": u,
            "at": at,
            "domain": np.array([low, high]),
            "distinct": distinct,
            "counts": counts,
            "knots": knots,
        }
        extent = np.array([[knots[0], 0.0], [knots[-1], 1.0]])
        return Frame(spline, data, extent, readouts)

    def apply(self, frame):
        ax = self.figure.axes[0]
        d, p = frame.data, frame.params["degree"]
        n = d["values"].shape[1]
        while len(self.lines) < n:
            i = len(self.lines)
            self.lines.append(plain_line(ax, "-", color=index_color(i), lw=2.0, zorder=3))
            self.drawings[f"N {i}"] = ArtistGroup(self.lines[-1])
        for i, line in enumerate(self.lines):
            line.set_visible(i < n)
            line.set_label(f"$N_{{{i},{p}}}$" if i < n else "_hidden")
            if i < n:  # drawn on its support [u_i, u_i+p+1] only: zero elsewhere
                inside = (d["grid"] >= d["knots"][i]) & (d["grid"] <= d["knots"][i + p + 1])
                line.set_data(d["grid"][inside], d["values"][inside, i])
        if (n, p) != self._legend_count:  # a new legend: drawn with the background
            self._legend_count = (n, p)
            with _in_style(self):  # made after the figure: in its style all the same
                plotting.legend_beside(ax, handles=self.lines[:n], ncols=1 if n <= 9 else 2)
            plotting.set_title(ax, f"B-spline basis, degree {p}: {n} functions")
        set_line(self.drawings["cursor"].items[0], [[d["u"], -0.1], [d["u"], 1.12]])
        dots = self.drawings["dots"]
        shown = np.flatnonzero(d["at"] > 0)
        dots.items[0].set_offsets(np.column_stack([np.full(shown.size, d["u"]), d["at"][shown]]))
        dots.items[0].set_facecolors([index_color(int(i)) for i in shown])
        set_line(self.drawings["knots"].items[0], self.knot_marks(d["distinct"]))
        texts = self.drawings["multiplicity"]
        while len(texts.items) < len(d["distinct"]):
            with _in_style(self):
                text = ax.text(0, 0, "", fontsize="small", ha="center", va="bottom")
            texts.items = (*texts.items, text)
        for k, text in enumerate(texts.items):
            if k < len(d["distinct"]) and d["counts"][k] > 1:
                text.set_position((d["distinct"][k], 0.04))
                text.set_text(f"×{d['counts'][k]}")
            else:
                text.set_text("")
        low, high = d["domain"]
        first, second = self.drawings["domain"].items
        set_line(first, [[low, -0.1], [low, 1.12]])
        set_line(second, [[high, -0.1], [high, 1.12]])

    def play_artists(self):
        return [*self.drawings["cursor"].items, *self.drawings["dots"].items]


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


class KnotMultiplicityExplorer(Explorer):
    """Lesson 06 §6: knot multiplicity, live, on a cubic B-spline.

    ``ends``: clamped (``p + 1`` equal knots at each end: the curve starts at ``P_0`` and
    ends at ``P_{n-1}``, tangent to the polygon) or open (equally spaced knots: it starts
    and ends near, not at, them). ``multiplicity`` repeats the middle knot ``u*``: the
    curve is ``C^{3-m}`` there, and at ``m = 3`` it passes through a control point with
    a corner. The circles on the curve are the knots (``×m`` marks a repeated one).
    """

    parameters = (
        Choice("ends", KNOT_ENDS, "clamped", "ends"),
        Slider("multiplicity", 1, 3, 1, 1, "multiplicity of u*", integer=True),
    )
    min_points = 7
    max_points = 14
    degree = 3

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title(" ")  # in the figure's style; apply() gives the text
        self.drawings = {
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, self._points),
            "knots": ArtistGroup(
                plain_line(ax, "o", color="white", mec="black", ms=6, mew=1.2, zorder=6)
            ),
            "special": ArtistGroup(
                plain_line(ax, "o", color=COLORS["highlight"], mec="black", ms=9, zorder=6)
            ),
            "labels": _placed_labels(ax),
        }
        self.drawings["labels"].markers = (self.drawings["points"].markers,)
        self.drawings["labels"].avoid = (self.drawings["curve"].line,)

    def compute(self, points, params):
        m, n = params["multiplicity"], points.shape[0]
        knots = multiplicity_knots(n, params["ends"], m, self.degree)
        spline = BSpline(points, self.degree, knots)
        star = float(knots[(self.degree + n) // 2])
        t_star = (star - spline.domain[0]) / (spline.domain[1] - spline.domain[0])
        at_star = spline(t_star)
        _, samples = plotting.sample_curve(spline, SAMPLES)
        scale = _size(points)
        hits = np.flatnonzero(np.hypot(*(points - at_star).T) <= 1e-9 * scale)
        start, end = spline(0.0), spline(1.0)
        readouts = {
            "knots": knots,
            "u*": star,
            "multiplicity m": m,
            "continuity at u*": f"C^{self.degree - m} (C^(p - m), p = {self.degree})",
            "c(u*) is a control point": f"yes, P_{int(hits[0])}" if hits.size else "no",
            "c(0) - P_0": start - points[0],
            "c(1) - P_n-1": end - points[-1],
            "segments": spline.n_segments,
        }
        distinct, counts = np.unique(knots[self.degree : n + 1], return_counts=True)
        inside = (distinct - spline.domain[0]) / (spline.domain[1] - spline.domain[0])
        data = {
            "samples": samples,
            "points": points,
            "knots": spline(np.clip(inside, 0.0, 1.0)),
            "counts": counts,
            "star": at_star,
            "ends": np.array([start, end]),
        }
        return Frame(spline, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d = frame.data
        ax = self.figure.axes[0]
        plotting.set_title(
            ax,
            f"cubic B-spline, {frame.params['ends']} ends, "
            f"u* = {frame.readouts['u*']:.3g} repeated {frame.params['multiplicity']}×",
        )
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        set_line(self.drawings["knots"].items[0], d["knots"])
        set_line(self.drawings["special"].items[0], d["star"])
        count = len(d["points"])
        positions = [*d["points"], *d["knots"]]
        strings = [f"$P_{{{i}}}$" for i in range(count)]
        strings += [f"×{c}" if c > 1 else "" for c in d["counts"]]
        keep = [i for i, s in enumerate(strings) if s]
        self.drawings["labels"].update([positions[i] for i in keep], [strings[i] for i in keep])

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


class BSplineBezierExplorer(Explorer):
    """Lesson 06 §7: every segment of a uniform cubic B-spline is a cubic Bézier curve.

    Each segment in its own colour with its Bézier control polygon (``BSpline.to_bezier``):
    the inner Bézier points (squares) at the thirds of the control polygon's legs, the
    joins (circles) at the midpoints between the two thirds next to each control point.
    The readouts check both against the core: the largest distance from the thirds
    rule, and from the B-spline itself.
    """

    parameters = (Toggle("thirds", True, "thirds of the legs"),)
    min_points = 4
    max_points = 14

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("uniform cubic B-spline = cubic Bézier segments")
        thirds = plain_line(ax, "|", color="#555555", ms=9, mew=1.5, zorder=2)
        self.drawings = {
            "points": plotting.draw_control_polygon(ax, self._points),
            "thirds": ArtistGroup(thirds),
            "pieces": ArtistGroup(draw_segments(ax, COLORS["curve"], linewidths=3.5, zorder=3)),
            "polygons": ArtistGroup(
                draw_segments(ax, COLORS["curve"], linewidths=1.2, linestyles="--", zorder=4)
            ),
            "inner": ArtistGroup(
                ax.scatter([], [], marker="s", s=36, zorder=5, edgecolors="black")
            ),
            "joins": ArtistGroup(
                ax.scatter([], [], marker="o", s=46, zorder=5, edgecolors="black")
            ),
        }

    def compute(self, points, params):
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
        legs = np.concatenate([(2 * p[:-1] + p[1:]) / 3, (p[:-1] + 2 * p[1:]) / 3])
        readouts = {
            "segments": spline.n_segments,
            "max |Bézier segments - B-spline|": difference,
            "max |to_bezier - thirds rule|": rule,
            "segment 0: q_0 … q_3": q[0],
        }
        data = {"points": points, "bezier": q, "pieces": pieces, "legs": legs}
        return Frame(spline, data, extent_of(points, pieces), readouts)

    def apply(self, frame):
        d = frame.data
        colors = [index_color(i) for i in range(len(d["bezier"]))]
        (pieces,) = self.drawings["pieces"].items
        pieces.set_segments(list(d["pieces"]))
        pieces.set_colors(colors)
        (polygons,) = self.drawings["polygons"].items
        polygons.set_segments(list(d["bezier"]))
        polygons.set_colors(colors)
        (inner,) = self.drawings["inner"].items
        inner.set_offsets(d["bezier"][:, 1:3].reshape(-1, 2))
        inner.set_facecolors(np.repeat(colors, 2))
        (joins,) = self.drawings["joins"].items
        joins.set_offsets(np.vstack([d["bezier"][:, 0], d["bezier"][-1:, 3]]))
        joins.set_facecolors(["white"] * (len(d["bezier"]) + 1))
        (thirds,) = self.drawings["thirds"].items
        set_line(thirds, d["legs"])
        thirds.set_visible(frame.params["thirds"])
        self.drawings["points"].update(d["points"])


def explore_bspline_to_bezier(control_points=None, **options) -> BSplineBezierExplorer:
    """Lesson 06 §7: a uniform cubic B-spline, each segment in its colour with its Bézier
    control points; ``control_points`` default to the lesson's seven."""
    return BSplineBezierExplorer(_points(control_points, CONTROL, "control_points", 4), **options)


# --------------------------------------------------------------------------- 8. Kochanek–Bartels
#: The conventions box: what the parameters mean in the terms of lesson 04.
KB_CONVENTIONS = (
    "T = C = B = 0: Catmull-Rom. C = B = 0: the cardinal spline of lesson 04 with "
    "k = (1 − T)/2 (tests/test_kochanek_bartels.py::"
    "test_tension_alone_is_the_cardinal_spline_with_k_one_minus_t_over_two). "
    "C ≠ 0: incoming and outgoing tangents differ, the curve is no longer C¹."
)


class KochanekBartelsExplorer(Explorer):
    """Lesson 06 §8: Kochanek–Bartels splines, tension, continuity and bias.

    At every point both tangents, drawn at a third (the Bézier handles): the outgoing
    ``m_i⁺`` (green, leaving the point) and the incoming ``m_i⁻`` (orange, arriving). They
    coincide unless ``C ≠ 0``. The readouts give the conventions of lesson 04 in these
    terms: ``k = (1 − T)/2`` for ``C = B = 0`` (``KochanekBartels.k``), the distance from
    that cardinal spline, and whether the joins are C¹.
    """

    parameters = (
        Slider("tension", -1.0, 1.0, 0.05, 0.0, "tension T"),
        Slider("continuity", -1.0, 1.0, 0.05, 0.0, "continuity C"),
        Slider("bias", -1.0, 1.0, 0.05, 0.0, "bias B"),
        Choice("ends", ENDS, "control", "ends"),
    )
    min_points = 2
    max_points = 16

    def __init__(self, points, **kwargs):
        super().__init__(points, **kwargs)
        self.catmull_rom_button = ipywidgets.Button(
            description="T = C = B = 0: Catmull-Rom", layout={"width": "auto"}
        )
        self.catmull_rom_button.on_click(lambda _: self.set(tension=0.0, continuity=0.0, bias=0.0))
        self.add_controls(self.catmull_rom_button)

    def minimum_points(self, params):
        return 4 if params["ends"] == "control" else 2

    def needs(self, params):
        return f"KochanekBartelsExplorer with ends={params['ends']!r}"

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title(" ")  # in the figure's style; apply() gives the text
        d = self._frame.data
        self.drawings = {
            "curve": plotting.draw_curve(ax, self._frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
            "outgoing": plotting.draw_vectors(ax, d["knots"], d["outgoing"], scale=1.0 / 3.0),
            "incoming": plotting.draw_vectors(
                ax, d["knots"] - d["incoming"] / 3.0, d["incoming"], scale=1.0 / 3.0,
                color=PALETTE["orange"],
            ),
        }  # fmt: skip
        proxies = [
            Line2D([], [], color=COLORS["tangent"], lw=2.0, label="outgoing $m_i^+/3$"),
            Line2D([], [], color=PALETTE["orange"], lw=2.0, label="incoming $m_i^-/3$"),
        ]
        plotting.legend_beside(ax, handles=proxies)

    def compute(self, points, params):
        t, c, b = params["tension"], params["continuity"], params["bias"]
        spline = KochanekBartels(points, t, c, b, params["ends"])
        _, samples = plotting.sample_curve(spline, SAMPLES)
        outgoing, incoming = spline.outgoing_tangents, spline.incoming_tangents
        kink = float(np.abs(outgoing - incoming)[1:-1].max(initial=0.0))
        scale = _size(points)
        readouts = {"T, C, B": np.array([t, c, b])}
        try:
            k = spline.k
            cardinal = CardinalSpline(points, k, params["ends"])
            grid = np.linspace(0.0, 1.0, 101)
            readouts["k of lesson 04: (1 − T)/2"] = k
            readouts["max |KB - CardinalSpline(k)|"] = float(
                np.abs(spline(grid) - cardinal(grid)).max()
            )
        except AttributeError:
            readouts["k of lesson 04: (1 − T)/2"] = "none: C ≠ 0 or B ≠ 0"
        readouts["inner joins C¹"] = (
            "yes: m_i⁺ = m_i⁻" if kink <= 1e-12 * scale else f"no: max |m_i⁺ − m_i⁻| = {kink:.3g}"
        )
        readouts["conventions"] = KB_CONVENTIONS
        knots = spline.knots
        data = {
            "samples": samples,
            "points": points,
            "knots": knots,
            "outgoing": outgoing,
            "incoming": incoming,
        }
        tips = extent_of(knots + outgoing / 3.0, knots - incoming / 3.0)
        return Frame(spline, data, extent_of(points, samples, tips), readouts)

    def apply(self, frame):
        d, p = frame.data, frame.params
        plotting.set_title(
            self.figure.axes[0],
            f"Kochanek–Bartels: T = {p['tension']:.2f}, C = {p['continuity']:.2f}, "
            f"B = {p['bias']:.2f}",
        )
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self.drawings["outgoing"].update(d["knots"], d["outgoing"])
        self.drawings["incoming"].update(d["knots"] - d["incoming"] / 3.0, d["incoming"])

    def play_artists(self):
        return [self.figure.axes[0].title]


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
WEIGHT_ENDS = ("slider", "0", "∞")
#: The log-scaled weight slider runs over 10^LOG_RANGE[0] … 10^LOG_RANGE[1].
LOG_RANGE = (-2.0, 2.0)


def arc_points(theta: float) -> np.ndarray:
    """``P_0``, ``P_2`` on the unit circle at angles ``∓θ/2`` and ``P_1`` where their
    tangents cross, at distance ``1 / cos(θ/2)`` on the bisector."""
    half = theta / 2.0
    return np.array([[math.cos(half), -math.sin(half)], [1.0 / math.cos(half), 0.0],
                     [math.cos(half), math.sin(half)]])  # fmt: skip


class RationalArcExplorer(Explorer):
    """Lesson 06 §9: exact circles need weights.

    The rational quadratic Bézier curve with ``P_0``, ``P_2`` on the unit circle at
    ``∓θ/2`` and ``P_1`` where the tangents there cross, weights ``(1, w, 1)``. The
    middle weight runs from 0 (the chord) to ∞ (the control polygon): a log-scaled slider
    over ``10⁻² … 10²`` and the two ends by the ``w`` choice. At ``w = cos(θ/2)`` (the
    button) the curve is the circle's arc: the readout of its largest radial error
    ``max | |c(t)| − 1 |`` drops to rounding. Below it the curve is an ellipse's arc,
    at 1 the parabola, above a hyperbola's.
    """

    parameters = (
        Slider("theta", 0.1, 2.8, 0.01, math.pi / 2, "θ (rad)"),
        Slider("log_weight", *LOG_RANGE, 0.01, 0.0, "log₁₀ w"),
        Choice("weight_end", WEIGHT_ENDS, "slider", "w"),
    )
    min_points = 3
    max_points = 3
    figsize = (7.5, 4.5)

    def __init__(self, **kwargs):
        kwargs.setdefault("editable", False)
        theta = as_real(kwargs.get("theta", math.pi / 2), "theta")
        super().__init__(arc_points(theta), **kwargs)
        self.circle_button = ipywidgets.Button(
            description="w = cos(θ/2): the circle", layout={"width": "auto"}
        )
        self.circle_button.on_click(lambda _: self.set(**weight_params(self.circle_weight)))
        self.add_controls(self.circle_button)

    @property
    def circle_weight(self) -> float:
        """``cos(θ/2)``, the middle weight of the exact arc at the current ``θ``."""
        return math.cos(self._params["theta"] / 2.0)

    def prepare(self, points, params):
        return arc_points(params["theta"])

    def fixed_indices(self, params):
        return (0, 1, 2)

    def locked_message(self, i, params):
        return "The points follow θ: P₀ and P₂ on the circle, P₁ where their tangents cross."

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("rational quadratic Bézier: weights (1, w, 1)")
        angle = np.linspace(0.0, 2.0 * math.pi, 361)
        ax.plot(
            np.cos(angle),
            np.sin(angle),
            ":",
            color="#555555",
            lw=1.0,
            zorder=1,
            label="unit circle",
        )
        self.drawings = {
            "curve": ArtistGroup(
                plain_line(ax, "-", color=COLORS["curve"], lw=plotting.line_width(), zorder=3)
            ),
            "points": plotting.draw_control_polygon(ax, self._points),
            "shoulder": plotting.draw_point(ax, self._frame.data["shoulder"]),
            "labels": _placed_labels(ax),
        }
        self.drawings["labels"].markers = (self.drawings["points"].markers,)
        self.drawings["labels"].avoid = (self.drawings["curve"].items[0],)

    def compute(self, points, params):
        theta = params["theta"]
        end = params["weight_end"]
        w = {"0": 0.0, "∞": math.inf}.get(end, 10.0 ** params["log_weight"])
        if math.isinf(w):  # the limit: the control polygon
            u = np.linspace(0.0, 1.0, 129)[:, None]
            samples = np.vstack([points[0] + u * (points[1] - points[0]),
                                 points[1] + u[1:] * (points[2] - points[1])])  # fmt: skip
            curve = None
            shoulder = points[1]
        else:
            curve = RationalBezierCurve(points, [1.0, w, 1.0])
            samples = curve(np.linspace(0.0, 1.0, 513))
            shoulder = curve(0.5)
        error = float(np.abs(np.hypot(*samples.T) - 1.0).max())
        cos_half = math.cos(theta / 2.0)
        if w == 0.0:
            kind = "the chord (w = 0)"
        elif math.isinf(w):
            kind = "the control polygon (w = ∞)"
        elif abs(w - cos_half) <= 1e-12:
            kind = "the circle's arc (w = cos(θ/2))"
        else:
            kind = "an ellipse's arc" if w < 1 else "a parabola" if w == 1 else "a hyperbola's arc"
        readouts = {
            "θ (degrees)": math.degrees(theta),
            "w": w,
            "cos(θ/2)": cos_half,
            "max radial error | |c(t)| − 1 |": error,
            "the curve is": kind,
        }
        data = {"samples": samples, "points": points, "shoulder": shoulder}
        return Frame(curve, data, extent_of(points, samples, [[-1, -1], [1, 1]]), readouts)

    def apply(self, frame):
        d = frame.data
        set_line(self.drawings["curve"].items[0], d["samples"])
        self.drawings["points"].update(d["points"])
        self.drawings["shoulder"].update(d["shoulder"])
        w = frame.readouts["w"]
        shown = "∞" if math.isinf(w) else format_value(w)
        self.drawings["labels"].update(
            d["points"], ["$P_0$ (w = 1)", f"$P_1$ (w = {shown})", "$P_2$ (w = 1)"]
        )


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
