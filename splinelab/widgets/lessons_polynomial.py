"""Lesson 02's explorers: the cubic's 4x4 system, how many points a cubic takes, tangent
constraints, and Runge's phenomenon with the condition of the Vandermonde matrix.

Each ``explore_*`` function returns an :class:`~splinelab.widgets.Explorer`; put it last
in a cell to show it.
"""

from __future__ import annotations

import warnings

import ipywidgets
import matplotlib as mpl
import numpy as np

from .. import plotting
from ..plotting import COLORS, PALETTE
from ..polynomial import (
    IllConditionedWarning,
    chebyshev_nodes,
    fit_polynomial,
    interpolate_polynomial,
    polynomial_from_constraints,
    vandermonde,
)
from ._controls import Choice, Slider, Toggle
from ._explorer import Explorer, Frame
from ._lessons_base import (
    SAMPLES,
    PointLabels,
    draw_line,
    draw_segments,
    extent_of,
    fit_panel,
    html_matrix,
    legend_below,
    legend_beside,
    line_width,
    place_beside,
)
from .explorers import UNRESOLVED_CONDITION, resolved_condition

__all__ = [
    "CubicSystemExplorer",
    "PointCountExplorer",
    "TangentsExplorer",
    "RungeExplorer",
    "explore_cubic_system",
    "explore_point_count",
    "explore_tangents",
    "explore_runge",
    "TANGENT_MODES",
    "runge_function",
    "resolved_condition",
    "UNRESOLVED_CONDITION",
]

_T_NAMES = ("0", "1/3", "2/3", "1")


# ====================================================================== cubic system
class CubicSystemExplorer(Explorer):
    """The cubic through 4 points at ``t_i = i/3`` and its system ``A X = P``, live."""

    parameters = (Toggle("vertical", False, "vertical drag only"),)
    min_points = 4
    max_points = 4
    figsize = (6.5, 4.8)

    def prepare(self, points, params):
        """With ``vertical`` on, a point keeps its ``x``: only ``y`` follows the mouse."""
        frame = getattr(self, "_frame", None)
        if params["vertical"] and frame is not None and frame.points.shape == points.shape:
            points = points.copy()
            points[:, 0] = frame.points[:, 0]
        return points

    def build(self, figure):
        ax = figure.subplots()
        ax.set_title("the cubic through 4 points")
        frame = self._compute(self._points, self._params)
        self.drawings = {
            "curve": plotting.draw_curve(ax, frame.curve, SAMPLES, label="$c(t)$"),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
            "labels": PointLabels(ax, 4),
        }
        self.drawings["points"].markers.set_label("$P_i = c(t_i)$ (drag)")
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        legend_below(figure)
        self.system_html = ipywidgets.HTML()
        self.system_html.add_class("splinelab-system")

    def __init__(self, points, **options):
        super().__init__(points, **options)
        place_beside(self, self.system_html)

    def compute(self, points, params):
        nodes = np.linspace(0.0, 1.0, 4)
        matrix = vandermonde(nodes)
        curve = interpolate_polynomial(points, nodes)
        readouts = {
            "nodes t_i": nodes,
            "coefficients X = [a_j, b_j]": curve.coefficients,
            "condition number of A": curve.condition_number,
        }
        _, samples = plotting.sample_curve(curve, SAMPLES)
        data = {"points": points, "matrix": matrix, "coefficients": curve.coefficients}
        return Frame(curve, data, extent_of(points, samples), readouts)

    def system_table(self, frame) -> str:
        """The system ``A X = P`` as three HTML tables side by side."""
        d = frame.data
        a = html_matrix(
            d["matrix"], columns=("1", "t", "t²", "t³"),
            rows=[f"t = {name}" for name in _T_NAMES], caption="A",
        )  # fmt: skip
        x = html_matrix(
            d["coefficients"], columns=("a_j (x)", "b_j (y)"),
            rows=[f"j = {j}" for j in range(4)], caption="X",
        )  # fmt: skip
        p = html_matrix(
            d["points"], columns=("x_i", "y_i"), rows=[f"P_{i}" for i in range(4)], caption="P"
        )
        sign = '<span style="font-size: 1.6em; padding: 0 0.3em">{}</span>'
        return (
            '<div style="display: flex; flex-wrap: wrap; align-items: center">'
            f"{a}{sign.format('·')}{x}{sign.format('=')}{p}</div>"
            "<div style='margin-top: 0.5em'>Row <i>i</i> of <i>A</i> is "
            "[1, t<sub>i</sub>, t<sub>i</sub><sup>2</sup>, t<sub>i</sub><sup>3</sup>]; "
            "<i>X</i> is solved from <i>A X = P</i> (never by inverting <i>A</i>).</div>"
        )

    def apply(self, frame):
        d = frame.data
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self.drawings["labels"].update(
            d["points"], [f"$P_{i}$, $t = {name}$" for i, name in enumerate(_T_NAMES)]
        )
        self.system_html.value = self.system_table(frame)


def explore_cubic_system(points, **options) -> CubicSystemExplorer:
    """Lesson 02: drag 4 points; the system ``A X = P`` beside the figure follows.

    The cubic ``c(t) = a_0 + a_1 t + a_2 t² + a_3 t³`` (``b_j`` for ``y``) passes through
    ``P_i`` at ``t_i = i/3``; each point is labelled with its node. ``A`` (rows
    ``[1, t_i, t_i², t_i³]``) stays constant; ``P`` and the solution ``X`` change as you drag.
    The table is in ``explorer.system_html`` (an ``ipywidgets.HTML``). With the toggle
    ``vertical`` ("vertical drag only") a drag moves a point up and down only, so that its
    ``x`` and the whole ``x`` column of ``X`` stay exactly as they were.

    Readouts: ``"nodes t_i"``, ``"coefficients X = [a_j, b_j]"`` (shape (4, 2): column 0 the
    ``a_j``, column 1 the ``b_j``), ``"condition number of A"``.
    """
    options.setdefault("editable", False)
    return CubicSystemExplorer(points, **options)


# ====================================================================== point count
_CASES = {
    3: (
        "more unknowns than equations: 3 points give 3 equations for the 4 coefficients of "
        "each coordinate, so a whole family of cubics passes through them; the slider "
        "picks the free coefficient a_3 = b_3"
    ),
    4: (
        "as many equations as unknowns: 4 points fix the 4 coefficients of each "
        "coordinate, and exactly one cubic passes through them"
    ),
    5: (
        "over-determined: 5 equations for 4 unknowns per coordinate, so in general no "
        "cubic passes through all 5 points; the least-squares cubic minimises the sum of "
        "the squared residuals, and the quartic (degree 4) interpolates them"
    ),
}
_A3 = Slider("a3", -20.0, 20.0, 0.5, 0.0, "a₃ = b₃")
#: The family members drawn faintly when 3 points leave a_3 free.
FAMILY_A3 = np.linspace(_A3.low, _A3.high, 9)


def _cubic_through_three(points: np.ndarray, a3: float):
    """The cubic through 3 points at ``t = 0, 1/2, 1`` with ``a_3 = b_3 = a3``.

    The fourth equation fixes the third derivative, ``c''' = 6 a_3`` (for every ``t``).
    """
    constraints = [(t, 0, p) for t, p in zip((0.0, 0.5, 1.0), points, strict=True)]
    constraints.append((0.0, 3, np.full(points.shape[1], 6.0 * a3)))
    return polynomial_from_constraints(constraints, degree=3)


class PointCountExplorer(Explorer):
    """A cubic and 3, 4 or 5 points: a family, the unique one, or least squares."""

    min_points = 5
    max_points = 5
    figsize = (8.0, 5.0)

    def __init__(self, points, count: int = 3, a3: float = 0.0, **options):
        # The choice is called "points", like the constructor's first argument, so its
        # initial value goes in through the defaults of this instance's parameters.
        self.parameters = (
            Choice("points", (3, 4, 5), Choice("points", (3, 4, 5), 3).validate(count), "points"),
            Slider(_A3.name, _A3.low, _A3.high, _A3.step, _A3.validate(a3), _A3.label),
        )
        super().__init__(points, **options)

    def build(self, figure):
        ax = figure.subplots()
        frame = self._compute(self._points, self._params)
        self._family = draw_segments(ax, COLORS["curve"], linewidths=line_width(0.8), alpha=0.45)
        self.drawings = {
            "curve": plotting.draw_curve(ax, frame.curve, SAMPLES, label="cubic"),
            "quartic": draw_line(
                ax, "--", color=PALETTE["orange"], lw=line_width(0.8), label="quartic (degree 4)"
            ),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
            "unused": draw_line(
                ax,
                "o",
                mfc="white",
                mec=COLORS["polygon"],
                ms=float(mpl.rcParams["lines.markersize"]),
                zorder=4,
                label="not used (drag to prepare)",
            ),
            "fitted": draw_line(
                ax, "x", color=PALETTE["vermillion"], ms=9, mew=2, zorder=6, label="$c(t_i)$"
            ),
            "labels": PointLabels(ax, 5),
        }
        self._residuals = draw_segments(ax, PALETTE["vermillion"], linewidths=line_width(0.8))
        self._family.set_label("other cubics of the family")
        self._residuals.set_label("residuals $c(t_i) - P_i$")
        self.extra_artists = [self._family, self._residuals]
        self.drawings["points"].markers.set_label("points used (drag)")
        self._handles = {
            "family": self._family,
            "residuals": self._residuals,
            "points": self.drawings["points"].markers,
            "curve": self.drawings["curve"].line,
            **{name: self.drawings[name].line for name in ("quartic", "unused", "fitted")},
        }
        self._legend_case = None
        self._legend = None
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")

    def compute(self, points, params):
        n = int(params["points"])
        used = points[:n]
        nodes = np.linspace(0.0, 1.0, n)
        a3 = params["a3"]
        data = {"points": used, "unused": points[n:], "nodes": nodes}
        family = []
        if n == 3:
            curve = _cubic_through_three(used, a3)
            grid = np.linspace(0.0, 1.0, SAMPLES + 1)  # t = 1/2 is a sample
            family = [
                _cubic_through_three(used, value)(grid)
                for value in FAMILY_A3
                if not np.isclose(value, a3)
            ]
        elif n == 4:
            curve = interpolate_polynomial(used, nodes)
        else:
            curve = fit_polynomial(used, 3, nodes)
            quartic = interpolate_polynomial(used, nodes)
            data["quartic"] = plotting.sample_curve(quartic, SAMPLES)[1]
        fitted = curve(nodes)
        residuals = fitted - used
        data.update(
            family=family,
            fitted=fitted,
            residuals=np.stack([used, fitted], axis=1),
            samples=plotting.sample_curve(curve, SAMPLES)[1],
        )
        readouts = {
            "case": _CASES[n],
            "equations, unknowns per coordinate": f"{n}, 4",
            "residual norm": float(np.linalg.norm(residuals)),
            "coefficients [a_j, b_j] of the cubic": curve.coefficients,
        }
        if n == 3:
            readouts["free coefficient a_3 = b_3"] = a3
        extent = extent_of(points, data["samples"], *family, data.get("quartic", points))
        return Frame(curve, data, extent, readouts)

    def apply(self, frame):
        d, n = frame.data, int(frame.params["points"])
        self.drawings["curve"].update(frame.curve)
        self.drawings["points"].update(d["points"])
        self.drawings["unused"].update(d["unused"])
        self.drawings["quartic"].update(d.get("quartic", np.empty((0, 2))))
        self._family.set_segments(d["family"])
        self._residuals.set_segments(d["residuals"] if n == 5 else [])
        self.drawings["fitted"].update(d["fitted"] if n == 5 else np.empty((0, 2)))
        self.drawings["labels"].update(d["points"], [f"$t = {t:.3g}$" for t in d["nodes"]])
        title = {
            3: "3 points: a family of cubics",
            4: "4 points: one cubic",
            5: "5 points: least squares",
        }
        ax = self.figure.axes[0]
        ax.set_title(title[n])
        if n != self._legend_case:  # only the entries this case draws
            self._legend_case = n
            shown = {3: ("family", "curve", "points", "unused"), 4: ("curve", "points", "unused")}
            names = shown.get(n, ("curve", "quartic", "points", "fitted", "residuals"))
            if self._legend is not None:
                self._legend.remove()
            # one row below the axes whatever the case: the layout's room for it holds
            handles = [self._handles[name] for name in names]
            self._legend = legend_below(self.figure, handles, ncols=len(handles))
        control = getattr(self, "controls", {}).get("a3")
        if control is not None:  # the slider only means something with 3 points
            control.layout.display = None if n == 3 else "none"


def explore_point_count(points, count: int = 3, a3: float = 0.0, **options):
    """Lesson 02: a cubic and 3, 4 or 5 points (the ``points`` choice; initial ``count``).

    Takes 5 points and uses the first 3, the first 4 or all 5 of them (the unused ones are
    drawn hollow; they can still be dragged). The nodes are ``t_i = i/(n-1)``.

    * 3: infinitely many cubics pass through them. The slider sets the free coefficient,
      the same ``a_3 = b_3`` for both coordinates (the fourth equation is
      ``c''' = 6 a_3``); faint lines are other members of the family (``FAMILY_A3``).
    * 4: the unique interpolating cubic.
    * 5: the least-squares cubic (``fit_polynomial``) with its residuals drawn from each
      point to ``c(t_i)``, and the interpolating quartic (dashed).

    Readouts: ``"case"`` (one sentence), ``"residual norm"`` (``‖c(t_i) - P_i‖``, 0 when
    the cubic interpolates), ``"coefficients [a_j, b_j] of the cubic"``.
    """
    options.setdefault("editable", False)
    return PointCountExplorer(points, count=count, a3=a3, **options)


# ====================================================================== tangents
TANGENT_MODES = ("hermite", "3 points + 1 derivative")
#: Default points per mode: the curve points, then the tangent handle tips ``P + M/3``.
TANGENT_POINTS = {
    "hermite": np.array([[0.0, 0.0], [4.0, 0.0], [1.0, 2.0], [5.0, -2.0]]),
    "3 points + 1 derivative": np.array([[0.0, 0.0], [2.0, 2.0], [4.0, 0.0], [4.0, 2.0]]),
}
#: Each mode's constraints as (t, order, index of the point, index of the handle's base).
_LAYOUT = {
    "hermite": ((0.0, 0, 0, None), (1.0, 0, 1, None), (0.0, 1, 2, 0), (1.0, 1, 3, 1)),
    "3 points + 1 derivative": (
        (0.0, 0, 0, None),
        (0.5, 0, 1, None),
        (1.0, 0, 2, None),
        (0.5, 1, 3, 1),
    ),
}
_TANGENT_NAMES = {
    "hermite": ("$P_0$", "$P_1$", "$P_0 + M_0/3$", "$P_1 + M_1/3$"),
    "3 points + 1 derivative": ("$P_0$", "$P_1$", "$P_2$", "$P_1 + M/3$"),
}
_TANGENT_TITLES = {
    "hermite": "2 points + 2 derivatives (cubic Hermite)",
    "3 points + 1 derivative": "3 points + 1 derivative (at $t = 1/2$)",
}


class TangentsExplorer(Explorer):
    """A cubic from point and tangent constraints, with draggable tangent handles."""

    min_points = 4
    max_points = 4
    figsize = (8.0, 5.0)

    def __init__(self, points=None, constraints: str = "hermite", **options):
        # The lesson calls this choice "mode", like Explorer's display mode (the keyword
        # ``mode`` of the constructor), so its initial value goes in through the defaults.
        mode = Choice("mode", TANGENT_MODES, "hermite").validate(constraints)
        self.parameters = (Choice("mode", TANGENT_MODES, mode, "constraints"),)
        self._initial_mode_points = {name: p.copy() for name, p in TANGENT_POINTS.items()}
        if points is not None:
            self._initial_mode_points[mode] = np.array(points, dtype=float)
        self._mode_points = {name: p.copy() for name, p in self._initial_mode_points.items()}
        super().__init__(self._initial_mode_points[mode], **options)

    def prepare(self, points, params):
        current = getattr(self, "_params", None)
        if current is not None and params["mode"] != current["mode"]:
            return self._mode_points[params["mode"]].copy()  # each mode keeps its points
        return points

    def committed(self, frame):
        self._mode_points[frame.params["mode"]] = frame.points.copy()

    def reset(self):
        self._mode_points = {name: p.copy() for name, p in self._initial_mode_points.items()}
        super().reset()

    def build(self, figure):
        ax = figure.subplots()
        frame = self._compute(self._points, self._params)
        d = frame.data
        self.drawings = {
            "curve": plotting.draw_curve(ax, frame.curve, SAMPLES, label="$c(t)$"),
            "tangents": plotting.draw_vectors(ax, d["bases"], d["tangents"], scale=1.0 / 3.0),
            "points": draw_line(
                ax,
                "o",
                color=COLORS["points"],
                ms=float(mpl.rcParams["lines.markersize"]),
                mec="white",
                zorder=5,
                label="points (drag)",
            ),
            "tips": draw_line(
                ax,
                "D",
                color=COLORS["tangent"],
                ms=float(mpl.rcParams["lines.markersize"]),
                mec="white",
                zorder=5,
                label="tangent handles $P + M/3$ (drag)",
            ),
            "labels": PointLabels(ax, 4),
        }
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
        legend_beside(ax)

    def compute(self, points, params):
        mode = params["mode"]
        constraints, bases, tangents, point_rows, tip_rows = [], [], [], [], []
        for t, order, i, base in _LAYOUT[mode]:
            if order == 0:
                value = points[i]
                point_rows.append(i)
            else:
                value = 3.0 * (points[i] - points[base])  # the handle tip is P + M/3
                bases.append(points[base])
                tangents.append(value)
                tip_rows.append(i)
            constraints.append((t, order, value))
        curve = polynomial_from_constraints(constraints)
        matrix = np.vstack([vandermonde([t], 3, derivative=order) for t, order, _ in constraints])
        values = np.vstack([value for _, _, value in constraints])
        readouts = {
            "system rows": matrix,
            "right-hand side": values,
            "coefficients [a_j, b_j]": curve.coefficients,
            "tangents M": np.array(tangents),
        }
        _, samples = plotting.sample_curve(curve, SAMPLES)
        data = {
            "points": points[point_rows],
            "tips": points[tip_rows],
            "all": points,
            "bases": np.array(bases),
            "tangents": np.array(tangents),
        }
        return Frame(curve, data, extent_of(points, samples), readouts)

    def apply(self, frame):
        d, mode = frame.data, frame.params["mode"]
        self.drawings["curve"].update(frame.curve)
        self.drawings["tangents"].update(d["bases"], d["tangents"])
        self.drawings["points"].update(d["points"])
        self.drawings["tips"].update(d["tips"])
        self.drawings["labels"].update(d["all"], _TANGENT_NAMES[mode])
        self.figure.axes[0].set_title(_TANGENT_TITLES[mode])


def explore_tangents(
    mode: str = "hermite", points=None, *, display: str = "auto", **options
) -> TangentsExplorer:
    """Lesson 02: a cubic from point and tangent constraints (``polynomial_from_constraints``).

    ``mode="hermite"``: drag ``P_0``, ``P_1`` and the tips of the two tangent handles; the
    cubic has ``c(0) = P_0``, ``c(1) = P_1``, ``c'(0) = M_0``, ``c'(1) = M_1``.
    ``mode="3 points + 1 derivative"``: ``P_0, P_1, P_2`` at ``t = 0, 1/2, 1`` and the
    tangent ``c'(1/2) = M``. Each handle's tip is ``P + M/3`` (a third of the tangent, as a
    Bézier handle), the arrow runs from ``P`` to it. ``points``: the 4 points of the
    initial mode (curve points first, then handle tips; default ``TANGENT_POINTS``); each
    mode keeps its own points when you switch.

    Readouts: ``"system rows"`` (e.g. ``[0, 1, 1, 0.75]`` for the tangent at ``t = 1/2``),
    ``"right-hand side"``, ``"coefficients [a_j, b_j]"``, ``"tangents M"``.

    ``mode`` is the lesson's constraint mode (``explorer.set(mode=...)``); the display
    mode of the other explorers (``"auto"``, ``"widget"``, ``"inline"``, ``"agg"``) is
    ``display`` here.
    """
    options.setdefault("editable", False)
    return TangentsExplorer(points, constraints=mode, mode=display, **options)


# ====================================================================== runge
def runge_function(t):
    """Runge's function on ``[0, 1]``: ``f(t) = 1 / (1 + 25 (2t - 1)²)``."""
    return 1.0 / (1.0 + 25.0 * (2.0 * np.asarray(t, dtype=float) - 1.0) ** 2)


def _runge_nodes(n: int, kind: str) -> np.ndarray:
    return np.linspace(0.0, 1.0, n) if kind == "uniform" else chebyshev_nodes(n)


def runge_points(n: int, kind: str = "uniform") -> np.ndarray:
    """The points ``P_i = (t_i, f(t_i))`` at ``n`` uniform or Chebyshev nodes."""
    t = _runge_nodes(int(n), kind)
    return np.column_stack([t, runge_function(t)])


_N = Slider("n", 2, 60, 1, 11, "n", integer=True)
_GRID = np.linspace(0.0, 1.0, 2 * SAMPLES + 1)
_F = runge_function(_GRID)
METHODS = ("vandermonde", "barycentric")


def _interpolants(n: int, kind: str):
    """Both interpolants through the Runge points, and the Vandermonde warnings."""
    points = runge_points(n, kind)
    nodes = points[:, 0]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", IllConditionedWarning)
        vander = interpolate_polynomial(points, nodes, "vandermonde")
    bary = interpolate_polynomial(points, nodes, "barycentric")
    notes = [str(w.message) for w in caught if issubclass(w.category, IllConditionedWarning)]
    return {"vandermonde": vander, "barycentric": bary}, notes


def _values(curves) -> dict:
    """``y(t)`` of each interpolant on the grid.

    The barycentric form computes 0/0 at a grid value that is a node and then puts the
    node's value there: the result is right, the RuntimeWarning on the way is noise.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        return {name: curve(_GRID)[:, 1] for name, curve in curves.items()}


def _errors(values) -> dict:
    return {name: float(np.abs(y - _F).max()) for name, y in values.items()}


class RungeExplorer(Explorer):
    """Runge's phenomenon: ``f`` sampled at ``n`` nodes and its interpolating polynomial."""

    parameters = (
        _N,
        Choice("nodes", ("uniform", "chebyshev"), "uniform", "nodes"),
        Choice("method", METHODS, "vandermonde", "method"),
    )
    min_points = 2
    max_points = 60  # Chebyshev + barycentric keeps converging long after Vandermonde stalls
    figsize = (9.0, 6.0)
    #: The main panel's y-range is clipped to this, so that f stays readable.
    y_range = (-1.0, 2.0)

    def __init__(self, **options):
        self._tables: dict = {}
        defaults = self._defaults_with({k: v for k, v in options.items() if k in ("n", "nodes")})
        super().__init__(runge_points(defaults["n"], defaults["nodes"]), **options)

    def prepare(self, points, params):
        return runge_points(params["n"], params["nodes"])

    def fixed_indices(self, params):
        return tuple(range(int(params["n"])))  # the points are f's samples: not draggable

    def locked_message(self, i, params):
        return (
            "The nodes are samples of f and cannot be dragged: change n or the node "
            "placement instead."
        )

    def error_table(self, kind: str) -> dict:
        """Max error against ``n`` for both methods, computed once per node choice."""
        table = self._tables.get(kind)
        if table is None:
            n = np.arange(_N.low, _N.high + 1)
            rows = [_errors(_values(_interpolants(int(m), kind)[0])) for m in n]
            table = {"n": n.astype(float)}
            for name in METHODS:
                table[name] = np.array([row[name] for row in rows])
            self._tables[kind] = table
        return table

    def build(self, figure):
        ax, panel = figure.subplots(2, 1, height_ratios=(3, 2))
        ax.set_title("Runge's phenomenon: $f(t) = 1 / (1 + 25 (2t - 1)^2)$")
        panel.set_title("max error $|p(t) - f(t)|$ against $n$")
        self.drawings = {
            "f": draw_line(ax, color="black", lw=line_width(0.6), label="$f(t)$"),
            "interpolant": draw_line(
                ax, color=COLORS["curve"], lw=line_width(), label="interpolant $p(t)$"
            ),
            "points": plotting.draw_control_polygon(ax, self._points, polygon=False),
        }
        self.drawings["points"].markers.set_label("nodes $(t_i, f(t_i))$")
        for name, color in zip(METHODS, (PALETTE["vermillion"], PALETTE["blue"]), strict=True):
            self.drawings[f"error {name}"] = draw_line(
                panel, "-o", color=color, ms=3, lw=line_width(0.6), label=name
            )
        self.drawings["current"] = draw_line(
            panel, "o", ms=12, mfc="none", mec=COLORS["cursor"], mew=2.5, zorder=6,
            label="current $n$ and method",
        )  # fmt: skip
        ax.set_xlabel("$t$")
        ax.set_ylabel("$y$")
        legend_beside(ax)
        panel.set_yscale("log")
        panel.set_xlabel("$n$ (number of nodes)")
        panel.set_xlim(_N.low - 1.5, _N.high + 1.5)  # room for the ring at either end
        legend_beside(panel)
        self._panel_kind = None

    def compute(self, points, params):
        n, kind, method = int(params["n"]), params["nodes"], params["method"]
        curves, notes = _interpolants(n, kind)
        values = _values(curves)
        errors = _errors(values)
        table = self.error_table(kind)
        readouts = {
            "n": n,
            "nodes": kind,
            "method": method,
            "cond(A)": resolved_condition(curves["vandermonde"].condition_number),
            "max error": errors[method],
            "max |vandermonde - barycentric|": float(
                np.abs(values["vandermonde"] - values["barycentric"]).max()
            ),
        }
        messages = []
        if notes:
            prefix = "Warning: " if method == "vandermonde" else "(The Vandermonde comparison: "
            suffix = "" if method == "vandermonde" else ")"
            messages.append(prefix + notes[0] + suffix)
        interpolant = np.column_stack([_GRID, values[method]])
        data = {
            "points": points,
            "f": np.column_stack([_GRID, _F]),
            "interpolant": interpolant,
            "errors": {name: np.column_stack([table["n"], table[name]]) for name in METHODS},
            "current": np.array([[n, errors[method]]]),
        }
        extent = extent_of(points, interpolant)
        return Frame(curves[method], data, extent, readouts, warnings=messages)

    def apply(self, frame):
        d = frame.data
        for name in ("f", "interpolant", "current"):
            self.drawings[name].update(d[name])
        self.drawings["points"].update(d["points"])
        for name in METHODS:
            self.drawings[f"error {name}"].update(d["errors"][name])
        kind = frame.params["nodes"]
        if kind != self._panel_kind:  # the error curves change with the nodes only
            self._panel_kind = kind
            both = np.concatenate([d["errors"][name][:, 1] for name in METHODS])
            fit_panel(self.figure.axes[1], np.maximum(both, 1e-17), log=True)
            self.figure.axes[1].set_title(f"max error $|p(t) - f(t)|$ against $n$, {kind} nodes")

    def fit_view(self, extent):
        """Limits of the main panel: all of ``[0, 1]``, y clipped to :attr:`y_range`."""
        ax = self.figure.axes[0]
        low, high = self.y_range
        bottom = max(low, min(-0.1, float(extent[:, 1].min())))
        top = min(high, max(1.1, float(extent[:, 1].max())))
        limits = (-0.03, 1.03, bottom - 0.05, top + 0.05)
        if np.allclose((*ax.get_xlim(), *ax.get_ylim()), limits, rtol=1e-9, atol=0):
            return False
        ax.set_xlim(*limits[:2])
        ax.set_ylim(*limits[2:])
        return True


def explore_runge(
    n: int = 11, nodes: str = "uniform", method: str = "vandermonde", **options
) -> RungeExplorer:
    """Lesson 02: Runge's phenomenon, Chebyshev nodes and the Vandermonde condition.

    The points are ``P_i = (t_i, f(t_i))`` at ``n`` nodes (uniform or Chebyshev) of
    ``f(t) = 1 / (1 + 25 (2t - 1)²)``; the polynomial through them is drawn as the graph
    ``(t, y(t))`` against ``t`` (its ``x(t) = t`` is interpolated exactly, up to rounding,
    so the graph is what a lecturer draws on the board). The main panel's y-range is
    clipped to ``[-1, 2]``; the readout has the true error. ``method``: evaluate by
    solving the Vandermonde system or in barycentric form; the lower panel shows the max
    error against ``n`` for both methods (computed once per node choice, log scale) with a
    ring at the current ``n``. The points are samples of ``f``: they cannot be dragged.

    Readouts: ``"cond(A)"`` (of the Vandermonde matrix), ``"max error"`` (of the current
    method), ``"max |vandermonde - barycentric|"``. An ``IllConditionedWarning`` of the
    Vandermonde solution is shown in the status line, never printed.
    """
    options.setdefault("editable", False)
    return RungeExplorer(n=n, nodes=nodes, method=method, **options)
