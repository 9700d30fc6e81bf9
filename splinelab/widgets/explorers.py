"""The generic explorer of each curve family, all built on :class:`Explorer`.

``explore_linear`` and ``explore_polynomial`` are here; ``explore_bezier`` and
``explore_cardinal`` live in ``lessons_bezier`` and ``lessons_cardinal``, which add the
lessons' extras (a play button, Catmull-Rom marked) to the classes defined here. Each
``explore_*`` function takes the initial points and the family's parameters and returns an
explorer; put it last in a cell to show it.
"""

from __future__ import annotations

import numpy as np

from .. import plotting
from ..bezier import BezierCurve, bernstein_basis, de_casteljau
from ..cardinal import ENDS, CardinalSpline
from ..geometry import continuity
from ..linear import PiecewiseLinear
from ..plotting import extent_of, fit_panel, legend_beside
from ..polynomial import chebyshev_nodes, interpolate_polynomial
from ._controls import Choice, Slider, Toggle
from ._explorer import Explorer, Frame

__all__ = [
    "LinearExplorer",
    "PolynomialExplorer",
    "BezierExplorer",
    "CardinalExplorer",
    "explore_linear",
    "explore_polynomial",
    "resolved_condition",
    "UNRESOLVED_CONDITION",
]

#: Samples of every drawn curve: smooth on a projector, cheap to recompute.
SAMPLES = 256

_T = Slider("t", 0.0, 1.0, 0.01, 0.5, "t")

#: 1/ε: a condition number at or above it is beyond what a float resolves (every digit
#: of the solution may be lost, and the computed number itself is rounding noise).
UNRESOLVED_CONDITION = 1.0 / np.finfo(float).eps


def resolved_condition(value: float):
    """``cond(A)`` as a readout: the number, or "≥ 1/ε ≈ 4.5e15" where floats cannot tell."""
    if not value < UNRESOLVED_CONDITION:  # also inf and nan
        return f"≥ 1/ε ≈ {UNRESOLVED_CONDITION:.2g} (beyond what floating point resolves)"
    return float(value)


def _weakest_join(curve) -> str:
    """The continuity of the least smooth join between segments, and where it is."""
    if curve.n_segments < 2:
        return "one segment: no joins"
    levels = [
        continuity(curve.segment(i), curve.segment(i + 1)) for i in range(curve.n_segments - 1)
    ]
    if getattr(curve, "closed", False):
        levels.append(continuity(curve.segment(-1), curve.segment(0)))
    i = min(range(len(levels)), key=lambda j: (levels[j].parametric, levels[j].geometric))
    return f"{levels[i]} (the weakest join, at t = {(i + 1) / curve.n_segments:.3g})"


class LinearExplorer(Explorer):
    """Lesson 01: the polygon through the points, ``c(t)`` and the jumping derivative."""

    parameters = (_T,)
    min_points = 2
    max_points = 16

    def build(self, figure):
        ax, panel = figure.subplots(1, 2, width_ratios=(3, 2))
        ax.set_title("piecewise linear: $c(t)$")
        panel.set_title("$c'(t)$ jumps at every inner point")
        curve, t = self._frame.curve, self._params["t"]
        self.drawings = {
            "curve": plotting.draw_curve(ax, curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
            "velocity": plotting.draw_vectors(ax, curve(t), curve.derivative(t), scale=0.0),
            "cursor": plotting.draw_point(ax, curve(t)),
            "derivative": plotting.draw_derivative_panel(panel, curve, 1, t, SAMPLES),
        }
        legend_beside(panel)  # off the staircase, which reaches every corner of the panel
        panel.set_xlim(0.0, 1.0)

    def compute(self, points, params):
        curve = PiecewiseLinear(points)
        t = params["t"]
        grid, samples = plotting.sample_curve(curve, SAMPLES)
        position, velocity = curve(t), curve.derivative(t)
        i, u = curve.locate(t)
        readouts = {
            "t": t,
            "segment": f"{i} (P_{i} to P_{i + 1}), u = {u:.3g}",
            "c(t)": position,
            "c'(t)": velocity,
            "continuity": _weakest_join(curve),
        }
        data = {
            "samples": samples,
            "derivative": curve.derivative(grid),
            "position": position,
            "velocity": velocity,
            "points": points,
        }
        return Frame(curve, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d, n_segments = frame.data, frame.curve.n_segments
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self.drawings["cursor"].update(d["position"])
        self.drawings["velocity"].scale = 1.0 / n_segments  # the arrow spans one segment
        self.drawings["velocity"].update(d["position"], d["velocity"])
        panel = self.drawings["derivative"]
        panel.update(frame.curve, frame.params["t"])
        if not self.dragging:  # fixed limits during a drag keep the blit background valid
            fit_panel(panel.lines[0].axes, d["derivative"])


def explore_linear(points, t: float = 0.5, **options) -> LinearExplorer:
    """Lesson 01: drag the points of a piecewise linear curve; ``t`` moves ``c(t)``.

    The right panel shows ``x'(t)`` and ``y'(t)``: a staircase, because the curve is only
    C^0. ``options`` are those of :class:`Explorer` (``editable``, ``mode``, ``style``,
    ``pick_radius``).
    """
    return LinearExplorer(points, t=t, **options)


class PolynomialExplorer(Explorer):
    """Lesson 02: one polynomial of degree ``N - 1`` through all ``N`` points."""

    parameters = (
        _T,
        Choice("nodes", ("uniform", "chebyshev"), "uniform", "nodes"),
        Choice("method", ("vandermonde", "barycentric"), "vandermonde", "method"),
    )
    min_points = 2
    max_points = 20

    def build(self, figure):
        ax, panel = figure.subplots(1, 2, width_ratios=(3, 2))
        ax.set_title("interpolating polynomial")
        panel.set_title("$x(t)$, $y(t)$ and the nodes $t_i$")
        frame = self._frame
        self.drawings = {
            "curve": plotting.draw_curve(ax, frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
            "cursor": plotting.draw_point(ax, frame.data["position"]),
            "coordinates": plotting.draw_derivative_panel(
                panel, frame.curve, 0, self._params["t"], SAMPLES
            ),
        }
        (self._node_x,) = panel.plot([], [], "o", color=plotting.PALETTE["blue"])
        (self._node_y,) = panel.plot([], [], "o", color=plotting.PALETTE["vermillion"])
        self.extra_artists = (self._node_x, self._node_y)
        legend_beside(panel)  # off the curves and the nodes (x(1) sits in the top corner)
        panel.set_xlim(-0.02, 1.02)

    def compute(self, points, params):
        n = points.shape[0]
        nodes = np.linspace(0.0, 1.0, n) if params["nodes"] == "uniform" else chebyshev_nodes(n)
        curve = interpolate_polynomial(points, nodes, params["method"])
        t = params["t"]
        _, samples = plotting.sample_curve(curve, SAMPLES)
        position = curve(t)
        readouts = {
            "degree": n - 1,
            "t": t,
            "c(t)": position,
            "nodes t_i": nodes,
            "coefficients a_0 … a_N-1": curve.coefficients,
            "condition number": resolved_condition(curve.condition_number),
        }
        data = {"samples": samples, "position": position, "points": points, "nodes": nodes}
        return Frame(curve, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d = frame.data
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self.drawings["cursor"].update(d["position"])
        panel = self.drawings["coordinates"]
        panel.update(frame.curve, frame.params["t"])
        self._node_x.set_data(d["nodes"], d["points"][:, 0])
        self._node_y.set_data(d["nodes"], d["points"][:, 1])
        if not self.dragging:  # fixed limits during a drag keep the blit background valid
            fit_panel(
                panel.lines[0].axes, np.concatenate([d["samples"].ravel(), d["points"].ravel()])
            )


def explore_polynomial(
    points, t: float = 0.5, nodes: str = "uniform", method: str = "vandermonde", **options
) -> PolynomialExplorer:
    """Lesson 02: drag a point and watch the whole polynomial move (global control).

    Click to add points (the degree rises: Runge's phenomenon), shift-click to remove;
    ``nodes="chebyshev"`` tames the wiggles; the readouts show the coefficients and the
    condition number of the Vandermonde matrix.
    """
    return PolynomialExplorer(points, t=t, nodes=nodes, method=method, **options)


class BezierExplorer(Explorer):
    """Lesson 03: the Bézier curve, its de Casteljau cascade and the Bernstein weights."""

    parameters = (_T, Toggle("levels", True, "de Casteljau"))
    min_points = 2
    max_points = 12

    def build(self, figure):
        ax, panel = figure.subplots(1, 2, width_ratios=(3, 2))
        ax.set_title("Bézier curve and de Casteljau")
        panel.set_title("Bernstein weights $B_i^N(t)$")
        frame = self._frame
        self.drawings = {
            "curve": plotting.draw_curve(ax, frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, self._points),
            "levels": plotting.draw_de_casteljau(ax, frame.data["levels"]),
            "velocity": plotting.draw_vectors(
                ax, frame.data["position"], frame.data["velocity"], scale=0.0
            ),
            "bernstein": plotting.draw_bernstein(panel, frame.curve.degree, self._params["t"]),
        }

    def compute(self, points, params):
        curve = BezierCurve(points)
        t, n = params["t"], curve.degree
        _, samples = plotting.sample_curve(curve, SAMPLES)
        levels = de_casteljau(points, t)
        velocity = curve.derivative(t)
        readouts = {
            "degree N": n,
            "t": t,
            "c(t)": levels[-1][0],
            "c'(t)": velocity,
            "c'(0) = N (P_1 - P_0)": n * (points[1] - points[0]),
            "c'(1) = N (P_N - P_N-1)": n * (points[-1] - points[-2]),
            "weights B_i^N(t)": bernstein_basis(n, t),
        }
        data = {
            "samples": samples,
            "levels": levels,
            "position": levels[-1][0],
            "velocity": velocity,
        }
        return Frame(curve, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d, t = frame.data, frame.params["t"]
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["levels"][0])
        levels = self.drawings["levels"]
        levels.update(d["levels"])
        for line in levels.lines:
            line.set_visible(frame.params["levels"])
        self.drawings["velocity"].scale = 1.0 / frame.curve.degree  # c'(t)/N: a polygon leg
        self.drawings["velocity"].update(d["position"], d["velocity"])
        self.drawings["bernstein"].update(frame.curve.degree, t)


class CardinalExplorer(Explorer):
    """Lesson 04: cardinal splines, tangents ``k (P_{i+1} - P_{i-1})``, local control."""

    parameters = (
        Slider("k", -0.5, 1.5, 0.05, 0.5, "k"),
        Choice("ends", ENDS, "control", "ends"),
        Toggle("closed", False, "closed"),
        _T,
        Toggle("comb", False, "curvature comb"),
    )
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

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("cardinal spline")
        frame = self._frame
        d = frame.data
        self.drawings = {
            "comb": plotting.draw_curvature_comb(ax, frame.curve, 121),
            "curve": plotting.draw_curve(ax, frame.curve, SAMPLES),
            "points": plotting.draw_control_polygon(ax, self._points),
            "tangents": plotting.draw_vectors(ax, d["knots"], d["tangents"], scale=1.0 / 3.0),
            "handles": plotting.draw_control_polygon(
                ax, d["bezier"], polygon=True, color=plotting.COLORS["tangent"]
            ),
            "cursor": plotting.draw_point(ax, d["position"]),
        }

    def compute(self, points, params):
        curve = CardinalSpline(points, params["k"], params["ends"], params["closed"])
        t = params["t"]
        _, samples = plotting.sample_curve(curve, SAMPLES)
        i, _ = curve.locate(t)
        bezier = curve.to_bezier()[i]
        position = curve(t)
        readouts = {
            "k": params["k"],
            "t": t,
            "c(t)": position,
            "segment": i,
            "Bézier q_0 … q_3 of the segment": bezier,
            "tangents m_i": curve.tangents,
            "continuity": _weakest_join(curve),
        }
        data = {
            "samples": samples,
            "knots": curve.knots,
            "tangents": curve.tangents,
            "bezier": bezier,
            "position": position,
            "points": points,
        }
        if params["comb"]:
            data["comb"] = plotting.curvature_comb(curve, 121)
        # every segment's handles, not only this one's: the view must not follow t
        extent = extent_of(points, samples, curve.to_bezier(), curve.knots + curve.tangents / 3.0)
        return Frame(curve, data, extent, readouts)

    def apply(self, frame):
        d = frame.data
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"], closed=frame.curve.closed)
        self.drawings["tangents"].update(d["knots"], d["tangents"])
        self.drawings["handles"].update(d["bezier"])
        self.drawings["cursor"].update(d["position"])
        comb = self.drawings["comb"]
        show = "comb" in d
        if show:
            comb.update(frame.curve)
        for artist in comb.artists:
            artist.set_visible(show)
