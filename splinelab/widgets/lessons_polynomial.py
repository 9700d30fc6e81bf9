"""Lesson 02's figures, drawn in the page: the cubic's 4x4 system, how many points a cubic
takes, the polynomial through N points (global control), tangent constraints, and Runge's
phenomenon with the condition of the Vandermonde matrix.

Each is a :class:`~splinelab.widgets.live.LiveFigure`. At fixed nodes every polynomial
here is linear in its points (interpolation, least squares, point and tangent
constraints), so the core hands the page the curve as a matrix times the points and a
drag is drawn in the page at once; the free coefficient ``a_3`` of a cubic through three
points enters as ``a_3`` times the core's cubic through three zeros. Runge's figure has
no points to drag: its arrays come from the kernel for each ``n``, node placement and
method.
"""

from __future__ import annotations

import warnings

import numpy as np

from .. import plotting
from ..curve import horner
from ..polynomial import (
    IllConditionedWarning,
    chebyshev_nodes,
    condition_note,
    fit_polynomial,
    interpolate_polynomial,
    polynomial_from_constraints,
    vandermonde,
)
from ._controls import Choice, Slider, Toggle
from ._lessons_base import html_matrix
from .live import LiveFigure, curve_map, encode, horner_values, labels, line, linear_map, markers
from .live import const as _const

__all__ = [
    "CubicSystemExplorer",
    "PointCountExplorer",
    "PolynomialFigure",
    "TangentsExplorer",
    "RungeExplorer",
    "explore_cubic_system",
    "explore_point_count",
    "explore_polynomial",
    "explore_tangents",
    "explore_runge",
    "TANGENT_MODES",
    "FAMILY_A3",
    "runge_function",
    "runge_points",
    "resolved_condition",
    "UNRESOLVED_CONDITION",
]

C = plotting.COLORS
PALETTE = plotting.PALETTE
#: Samples of a drawn curve (t = 1/2 is one of them).
SAMPLES = 256
_GRID = np.linspace(0.0, 1.0, SAMPLES + 1)
_T_NAMES = ("0", "1/3", "2/3", "1")

#: 1/ε: a condition number at or above it is beyond what a float resolves (every digit
#: of the solution may be lost, and the computed number itself is rounding noise).
UNRESOLVED_CONDITION = 1.0 / np.finfo(float).eps


def resolved_condition(value: float):
    """``cond(A)`` as a readout: the number, or "≥ 1/ε ≈ 4.5e15" where floats cannot tell."""
    if not value < UNRESOLVED_CONDITION:  # also inf and nan
        return f"≥ 1/ε ≈ {UNRESOLVED_CONDITION:.2g} (beyond what floating point resolves)"
    return float(value)


_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def _quiet(make):
    """``make`` with the Vandermonde warnings silenced (the readouts say it instead)."""

    def wrapped(*args, **kwargs):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", IllConditionedWarning)
            return make(*args, **kwargs)

    return wrapped


def _samples(make, n: int) -> dict:
    """``make(points)`` (a curve of the core) sampled on ``[0, 1]``, as a matrix times the
    points."""
    return linear_map(_quiet(lambda p: make(p)(_GRID)), n)


def _graph(of: dict, coordinate: int, grid=_GRID) -> dict:
    """The graph ``(t, coordinate of of(t))`` against ``t`` on ``grid``."""
    ts = np.column_stack([grid, grid])
    return {"op": "columns", "x": _const(ts), "y": of, "ycol": coordinate}


def _points_legend(label: str, color: str = C["points"]) -> dict:
    return {"label": label, "color": color, "kind": "dot"}


# ====================================================================== cubic system
class CubicSystemExplorer(LiveFigure):
    """The cubic through 4 points at ``t_i = i/3`` and its system ``A X = P``, live.

    The table beside the figure is the system (``figure.system_html``); with
    ``vertical`` ("vertical drag only") a drag moves a point up and down only.
    """

    parameters = (Toggle("vertical", False, "vertical drag only"),)
    page_parameters = ("vertical",)
    min_points = max_points = 4
    nodes = np.linspace(0.0, 1.0, 4)

    def _cubic(self, points):
        return interpolate_polynomial(points, self.nodes)

    def scene(self, n, params):
        return {
            "panels": [
                {
                    "title": "the cubic through 4 points",
                    "aria": "the cubic through four points",
                    "xlabel": "x",
                    "ylabel": "y",
                }
            ],
            "aspect": 0.6,
            "keep_x_when": "vertical",
            "curves": {"c": curve_map(self._cubic, n)},
            "layers": [
                line(
                    "curve",
                    {"op": "sample", "curve": "c", "per": SAMPLES},
                    color=C["curve"],
                    width=2.5,
                    z=2,
                ),
                labels(
                    "labels",
                    {"op": "points"},
                    [f"P{str(i).translate(_SUB)}, t = {name}" for i, name in enumerate(_T_NAMES)],
                ),
            ],
            "legend": [
                {"label": "c(t)", "color": C["curve"]},
                _points_legend("Pᵢ = c(tᵢ) (drag)"),
            ],
            "readouts": [
                {
                    "name": "coefficients X = [a_j, b_j]",
                    "value": linear_map(lambda p: self._cubic(p).coefficients, n),
                },
            ],
        }

    def readouts(self, points, params):
        return {
            "nodes t_i": self.nodes,
            "condition number of A": self._cubic(points).condition_number,
        }

    def side(self, points, params):
        return self.system_table(points)

    def system_table(self, points) -> str:
        """The system ``A X = P`` as three HTML tables side by side."""
        a = html_matrix(
            vandermonde(self.nodes), columns=("1", "t", "t²", "t³"),
            rows=[f"t = {name}" for name in _T_NAMES], caption="A",
        )  # fmt: skip
        x = html_matrix(
            self._cubic(points).coefficients, columns=("a_j (x)", "b_j (y)"),
            rows=[f"j = {j}" for j in range(4)], caption="X",
        )  # fmt: skip
        p = html_matrix(
            points, columns=("x_i", "y_i"), rows=[f"P_{i}" for i in range(4)], caption="P"
        )
        sign = '<span style="font-size: 1.6em; padding: 0 0.3em">{}</span>'
        return (
            '<div class="splinelab-system" style="display: flex; flex-wrap: wrap; '
            f'align-items: center">{a}{sign.format("·")}{x}{sign.format("=")}{p}</div>'
            "<div style='margin-top: 0.5em'>Row <i>i</i> of <i>A</i> is "
            "[1, t<sub>i</sub>, t<sub>i</sub><sup>2</sup>, t<sub>i</sub><sup>3</sup>]; "
            "<i>X</i> is solved from <i>A X = P</i> (never by inverting <i>A</i>).</div>"
        )

    @property
    def system_html(self) -> str:
        """The table beside the figure: ``A · X = P`` at the current points."""
        return self.widget.side_html

    @property
    def curve(self):
        """The cubic drawn, from the core."""
        return self._cubic(self.points)

    def move_point(self, i, xy) -> None:
        """Move point ``i`` to ``xy`` as a drag would (with ``vertical``, only its y)."""
        xy = np.asarray(xy, dtype=float)
        if self.params["vertical"] and xy.shape == (2,):
            xy = np.array([self.points[i][0], xy[1]]) if -4 <= int(i) < 4 else xy
        super().move_point(i, xy)


def explore_cubic_system(points, **options) -> CubicSystemExplorer:
    """Lesson 02: drag 4 points; the system ``A X = P`` beside the figure follows.

    The cubic ``c(t) = a_0 + a_1 t + a_2 t² + a_3 t³`` (``b_j`` for ``y``) passes through
    ``P_i`` at ``t_i = i/3``; each point is labelled with its node. ``A`` (rows
    ``[1, t_i, t_i², t_i³]``) stays constant; ``P`` and the solution ``X`` change as you drag.
    The table is ``figure.system_html``. With the toggle ``vertical`` ("vertical drag
    only") a drag moves a point up and down only, so that its ``x`` and the whole ``x``
    column of ``X`` stay exactly as they were.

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
_TITLES = {
    3: "3 points: a family of cubics",
    4: "4 points: one cubic",
    5: "5 points: least squares",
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


class _Count(Choice):
    """The number of points used; the page's dropdown sends it as text."""

    def validate(self, value):
        if isinstance(value, str) and value.strip().isdigit():
            value = int(value)
        return super().validate(value)


class PointCountExplorer(LiveFigure):
    """A cubic and 3, 4 or 5 points: a family, the unique one, or least squares.

    With 3 points the cubic is the one through them with ``a_3 = b_3 = 0`` plus ``a_3``
    times the cubic through three zeros with ``a_3 = 1``, ``t (t - 1/2) (t - 1)`` in both
    coordinates (both from the core): the slider is drawn in the page.
    """

    page_parameters = ("a3",)
    min_points = max_points = 5

    def __init__(self, points, count: int = 3, a3: float = 0.0, **options):
        # The choice is called "points", like the constructor's first argument, so its
        # initial value goes in through the defaults of this instance's parameters.
        choice = _Count("points", (3, 4, 5), 3, "points")
        self.parameters = (
            _Count("points", (3, 4, 5), choice.validate(count), "points"),
            Slider(_A3.name, _A3.low, _A3.high, _A3.step, _A3.validate(a3), _A3.label),
        )
        super().__init__(points, **options)

    def _control(self, parameter):
        spec = super()._control(parameter)
        if parameter.name == "a3":
            spec["shown_when"] = ["points", 3]  # the slider only means something with 3
        return spec

    @staticmethod
    def _curve(points: np.ndarray, count: int):
        """The cubic of the case (with ``a_3 = 0`` for 3 points)."""
        used = points[:count]
        nodes = np.linspace(0.0, 1.0, count)
        if count == 3:
            return _cubic_through_three(used, 0.0)
        if count == 4:
            return interpolate_polynomial(used, nodes)
        return fit_polynomial(used, 3, nodes)

    def scene(self, n, params):
        m = int(params["points"])
        nodes = np.linspace(0.0, 1.0, m)
        used = linear_map(lambda p: p[:m], n)
        cubic = _samples(lambda p: self._curve(p, m), n)
        coefficients = linear_map(lambda p: self._curve(p, m).coefficients, n)
        fitted = linear_map(lambda p: self._curve(p, m)(nodes), n)
        a3 = {"param": "a3"}
        layers, legend = [], []
        if m == 3:
            free = _cubic_through_three(np.zeros((3, 2)), 1.0)  # t (t - 1/2) (t - 1)
            shift = _const(free(_GRID))
            family = {
                "op": "add",
                "of": [
                    linear_map(lambda p: np.tile(self._curve(p, 3)(_GRID), (len(FAMILY_A3), 1)), n),
                    _const(np.vstack([a * free(_GRID) for a in FAMILY_A3])),
                ],
            }
            layers.append(line("family", family, group=_GRID.size, color=C["comb"], width=0.9,
                               alpha=0.7, z=1))  # fmt: skip
            cubic = {"op": "add", "of": [cubic, shift], "scale": [1, a3]}
            coefficients = {
                "op": "add",
                "of": [coefficients, _const(free.coefficients)],
                "scale": [1, a3],
            }
            legend.append({"label": "other cubics of the family", "color": C["comb"]})
        layers.append(line("cubic", cubic, color=C["curve"], width=2.5, z=3))
        legend.append({"label": "cubic", "color": C["curve"]})
        if m == 5:
            quartic = _samples(lambda p: interpolate_polynomial(p, nodes), n)
            layers += [
                line("quartic", quartic, color=PALETTE["orange"], width=1.8, dash=[6, 4], z=2),
                line(
                    "residuals",
                    {"op": "interleave", "of": [used, fitted]},
                    group=2,
                    color=PALETTE["reddish_purple"],
                    width=1.2,
                    z=4,
                ),
                markers("fitted", fitted, marker="D", color=PALETTE["reddish_purple"], size=4, z=5),
            ]
            legend += [
                {"label": "quartic (degree 4)", "color": PALETTE["orange"], "dash": True},
                {"label": "c(tᵢ)", "color": PALETTE["reddish_purple"], "kind": "dot"},
                {"label": "residuals c(tᵢ) − Pᵢ", "color": PALETTE["reddish_purple"]},
            ]
        layers.append(labels("labels", used, [f"t = {t:.3g}" for t in nodes]))
        legend.append(_points_legend("points used (drag)"))
        if m < 5:
            legend.append({"label": "not used (drag to prepare)", "color": C["points"],
                           "kind": "ring"})  # fmt: skip
        readouts = [{"name": "coefficients [a_j, b_j] of the cubic", "value": coefficients}]
        if m == 3:
            readouts.append({"name": "free coefficient a_3 = b_3", "param": "a3"})
        return {
            "panels": [
                {
                    "title": _TITLES[m],
                    "aria": "a cubic and its points",
                    "xlabel": "x",
                    "ylabel": "y",
                }
            ],
            "aspect": 0.6,
            "point_style": {"color": C["points"], "hollow": list(range(m, n))},
            "curves": {},
            "layers": layers,
            "legend": legend,
            "readouts": readouts,
        }

    @property
    def curve(self):
        """The cubic drawn at the current state, from the core."""
        m, a3 = int(self.params["points"]), self.params["a3"]
        if m == 3:
            return _cubic_through_three(self.points[:3], a3)
        return self._curve(self.points, m)

    def readouts(self, points, params):
        m = int(params["points"])
        used = points[:m]
        nodes = np.linspace(0.0, 1.0, m)
        cubic = _cubic_through_three(used, params["a3"]) if m == 3 else self._curve(points, m)
        return {
            "case": _CASES[m],
            "equations, unknowns per coordinate": f"{m}, 4",
            "residual norm": float(np.linalg.norm(cubic(nodes) - used)),
        }


def explore_point_count(points, count: int = 3, a3: float = 0.0, **options):
    """Lesson 02: a cubic and 3, 4 or 5 points (the ``points`` choice; initial ``count``).

    Takes 5 points and uses the first 3, the first 4 or all 5 of them (the unused ones are
    drawn hollow; they can still be dragged). The nodes are ``t_i = i/(n-1)``.

    * 3: infinitely many cubics pass through them. The slider sets the free coefficient,
      the same ``a_3 = b_3`` for both coordinates (the fourth equation is
      ``c''' = 6 a_3``); faint lines are members of the family (``FAMILY_A3``).
    * 4: the unique interpolating cubic.
    * 5: the least-squares cubic (``fit_polynomial``) with its residuals drawn from each
      point to ``c(t_i)``, and the interpolating quartic (dashed).

    Readouts: ``"case"`` (one sentence), ``"residual norm"`` (``‖c(t_i) - P_i‖``, 0 when
    the cubic interpolates), ``"coefficients [a_j, b_j] of the cubic"``.
    """
    options.setdefault("editable", False)
    return PointCountExplorer(points, count=count, a3=a3, **options)


# ====================================================================== N points
def _nodes(n: int, kind: str) -> np.ndarray:
    return np.linspace(0.0, 1.0, n) if kind == "uniform" else chebyshev_nodes(n)


class PolynomialFigure(LiveFigure):
    """Lesson 02: the polynomial through N points; drag one and the whole curve moves.

    Click on empty space to add a point (the degree rises), shift-click to remove one.
    The right panel shows ``x(t)`` and ``y(t)`` against ``t`` with the nodes ``t_i``.
    """

    parameters = (
        Slider("t", 0.0, 1.0, 0.01, 0.5, "t"),
        Choice("nodes", ("uniform", "chebyshev"), "uniform", "nodes"),
        Choice("method", ("vandermonde", "barycentric"), "vandermonde", "method"),
    )
    page_parameters = ("t",)
    min_points = 2
    max_points = 16

    @staticmethod
    def _polynomial(points, params):
        nodes = _nodes(points.shape[0], params["nodes"])
        return _quiet(interpolate_polynomial)(points, nodes, params["method"])

    def scene(self, n, params):
        nodes = _nodes(n, params["nodes"])
        coefficients = _quiet(lambda p: interpolate_polynomial(p, nodes).coefficients)
        at = {"op": "at", "curve": "c", "t": {"param": "t"}}
        # the curve as the method evaluates it: Horner on the solved coefficients, or the
        # barycentric form (its samples are a matrix times the points)
        if params["method"] == "vandermonde":
            curve = {"op": "sample", "curve": "c", "per": SAMPLES}
        else:
            curve = _samples(lambda p: self._polynomial(p, params), n)
        t_here = {"op": "add", "of": [_const([[1.0, 1.0]])], "scale": [{"param": "t"}]}
        node_ts = _const(np.column_stack([nodes, nodes]))
        blue, red = PALETTE["blue"], PALETTE["vermillion"]
        return {
            "panels": [
                {"title": "interpolating polynomial", "aria": "the interpolating polynomial"},
                {
                    "title": "x(t), y(t) and the nodes tᵢ",
                    "equal": False,
                    "limits": [-0.02, 1.02, None, None],
                    "xlabel": "t",
                },
            ],
            "cols": 2,
            "aspect": 0.75,
            "curves": {"c": curve_map(lambda p: _Coefficients(coefficients(p)), n)},
            "layers": [
                line("curve", curve, color=C["curve"], width=2.5, z=2),
                markers("cursor", at, color=C["cursor"], edge="#000", size=6, z=6, extent=False),
                line("x(t)", _graph(curve, 0), panel=1, color=blue, width=2),
                line("y(t)", _graph(curve, 1), panel=1, color=red, width=2),
                markers(
                    "nodes x",
                    {"op": "columns", "x": node_ts, "y": {"op": "points"}},
                    panel=1,
                    color=blue,
                    size=4,
                    z=3,
                ),
                markers(
                    "nodes y",
                    {"op": "columns", "x": node_ts, "y": {"op": "points"}, "ycol": 1},
                    panel=1,
                    color=red,
                    size=4,
                    z=3,
                ),
                markers(
                    "x(t) at t",
                    {"op": "columns", "x": t_here, "y": at},
                    panel=1,
                    color=C["cursor"],
                    edge="#000",
                    size=5,
                    z=5,
                    extent=False,
                ),
                markers(
                    "y(t) at t",
                    {"op": "columns", "x": t_here, "y": at, "ycol": 1},
                    panel=1,
                    color=C["cursor"],
                    edge="#000",
                    size=5,
                    z=5,
                    extent=False,
                ),
            ],
            "legend": [
                {"label": "c(t)", "color": C["curve"]},
                _points_legend("points Pᵢ (drag; click adds, shift-click removes)"),
                {"label": "c(t) at t", "color": C["cursor"], "kind": "dot"},
                {"label": "x(t) and xᵢ at tᵢ", "color": blue},
                {"label": "y(t) and yᵢ at tᵢ", "color": red},
            ],
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "c(t)", "value": at},
                {"name": "coefficients a_0 … a_N-1", "value": linear_map(coefficients, n)},
            ],
        }

    def readouts(self, points, params):
        curve = self._polynomial(points, params)
        return {
            "degree": points.shape[0] - 1,
            "nodes t_i": _nodes(points.shape[0], params["nodes"]),
            "condition number": resolved_condition(curve.condition_number),
        }

    @property
    def curve(self):
        """The polynomial drawn, from the core."""
        return self._polynomial(self.points, self.params)


class _Coefficients:
    """Monomial coefficients ``(N, d)`` as a curve of one segment for :func:`curve_map`."""

    def __init__(self, coefficients):
        self.coefficients = coefficients


def explore_polynomial(
    points, t: float = 0.5, nodes: str = "uniform", method: str = "vandermonde", **options
) -> PolynomialFigure:
    """Lesson 02: drag a point and watch the whole polynomial move (global control).

    Click to add points (the degree rises: Runge's phenomenon), shift-click to remove;
    ``nodes="chebyshev"`` tames the wiggles; the readouts show the coefficients and the
    condition number of the Vandermonde matrix.
    """
    return PolynomialFigure(points, t=t, nodes=nodes, method=method, **options)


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
    "hermite": ("P₀", "P₁", "P₀ + M₀/3", "P₁ + M₁/3"),
    "3 points + 1 derivative": ("P₀", "P₁", "P₂", "P₁ + M/3"),
}
_TANGENT_TITLES = {
    "hermite": "2 points + 2 derivatives (cubic Hermite)",
    "3 points + 1 derivative": "3 points + 1 derivative (at t = 1/2)",
}


def _constraints(points: np.ndarray, mode: str) -> list:
    """The mode's constraints ``(t, order, value)``; a handle's tip is ``P + M/3``."""
    out = []
    for t, order, i, base in _LAYOUT[mode]:
        value = points[i] if order == 0 else 3.0 * (points[i] - points[base])
        out.append((t, order, value))
    return out


class TangentsExplorer(LiveFigure):
    """A cubic from point and tangent constraints, with draggable tangent handles; each
    mode keeps its own points when you switch."""

    min_points = max_points = 4

    def __init__(self, points=None, constraints: str = "hermite", **options):
        # The lesson calls this choice "mode"; its initial value goes in through the
        # defaults of this instance's parameters.
        mode = Choice("mode", TANGENT_MODES, "hermite").validate(constraints)
        self.parameters = (Choice("mode", TANGENT_MODES, mode, "constraints"),)
        self._first_points = {name: p.copy() for name, p in TANGENT_POINTS.items()}
        if points is not None:
            self._first_points[mode] = np.array(points, dtype=float)
        self._each_mode = {name: p.copy() for name, p in self._first_points.items()}
        super().__init__(self._first_points[mode], **options)

    def arrange(self, points, params):
        if not hasattr(self, "widget"):  # the figure is being made: its own points
            return points
        before = self.params["mode"]
        if params["mode"] != before:  # each mode keeps its points
            self._each_mode[before] = self.points
            return self._each_mode[params["mode"]].copy()
        return points

    def reset(self) -> None:
        self._each_mode = {name: p.copy() for name, p in self._first_points.items()}
        super().reset()

    def scene(self, n, params):
        mode = params["mode"]
        layout = _LAYOUT[mode]
        tips = [i for _, order, i, _ in layout if order == 1]
        bases = [base for _, order, _, base in layout if order == 1]
        tangents = linear_map(lambda p: 3.0 * (p[tips] - p[bases]), n)
        values = linear_map(lambda p: np.vstack([v for _, _, v in _constraints(p, mode)]), n)
        make = lambda p: polynomial_from_constraints(_constraints(p, mode))  # noqa: E731
        return {
            "panels": [
                {
                    "title": _TANGENT_TITLES[mode],
                    "aria": "a cubic from constraints",
                    "xlabel": "x",
                    "ylabel": "y",
                }
            ],
            "aspect": 0.6,
            "point_names": list(_TANGENT_NAMES[mode]),
            "point_style": {
                "color": C["points"],
                "markers": ["D" if i in tips else "o" for i in range(n)],
                "colors": [C["tangent"] if i in tips else C["points"] for i in range(n)],
            },
            "curves": {"c": curve_map(make, n)},
            "layers": [
                line(
                    "curve",
                    {"op": "sample", "curve": "c", "per": SAMPLES},
                    color=C["curve"],
                    width=2.5,
                    z=2,
                ),
                {
                    "name": "tangents",
                    "kind": "arrows",
                    "scale": 1 / 3,
                    "from": linear_map(lambda p: p[bases], n),
                    "at": tangents,
                    "color": C["tangent"],
                    "width": 1.8,
                    "z": 4,
                },
                labels("labels", {"op": "points"}, _TANGENT_NAMES[mode]),
            ],
            "legend": [
                {"label": "c(t)", "color": C["curve"]},
                _points_legend("points (drag)"),
                _points_legend("tangent handles P + M/3 (drag)", C["tangent"]),
            ],
            "readouts": [
                {"name": "right-hand side", "value": values},
                {
                    "name": "coefficients [a_j, b_j]",
                    "value": linear_map(lambda p: make(p).coefficients, n),
                },
                {"name": "tangents M", "value": tangents},
            ],
        }

    def readouts(self, points, params):
        rows = [vandermonde([t], 3, derivative=order) for t, order, _, _ in _LAYOUT[params["mode"]]]
        return {"system rows": np.vstack(rows)}

    @property
    def curve(self):
        """The cubic drawn, from the core."""
        return polynomial_from_constraints(_constraints(self.points, self.params["mode"]))


def explore_tangents(mode: str = "hermite", points=None, **options) -> TangentsExplorer:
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

    ``mode`` is the lesson's constraint mode (``figure.set(mode=...)``).
    """
    options.setdefault("editable", False)
    return TangentsExplorer(points, constraints=mode, **options)


# ====================================================================== runge
def runge_function(t):
    """Runge's function on ``[0, 1]``: ``f(t) = 1 / (1 + 25 (2t - 1)²)``."""
    return 1.0 / (1.0 + 25.0 * (2.0 * np.asarray(t, dtype=float) - 1.0) ** 2)


def runge_points(n: int, kind: str = "uniform") -> np.ndarray:
    """The points ``P_i = (t_i, f(t_i))`` at ``n`` uniform or Chebyshev nodes."""
    t = _nodes(int(n), kind)
    return np.column_stack([t, runge_function(t)])


_N = Slider("n", 2, 60, 1, 11, "n", integer=True)
#: The interpolant is drawn clipped to [-_CLIP, _CLIP] (the view shows far less).
_CLIP = 1e3
_FINE = np.linspace(0.0, 1.0, 2 * SAMPLES + 1)
_F = runge_function(_FINE)
METHODS = ("vandermonde", "barycentric")
_VANDER = METHODS[0]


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
    """``y(t)`` of each interpolant on the grid: the Vandermonde one by Horner's rule from
    its coefficients (:func:`splinelab.curve.horner`), as the page draws it bit for bit.

    The barycentric form computes 0/0 at a grid value that is a node and then puts the
    node's value there: the result is right, the RuntimeWarning on the way is noise.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        values = {name: curve(_FINE)[:, 1] for name, curve in curves.items() if name != _VANDER}
    return {_VANDER: horner(curves[_VANDER].coefficients[:, 1], _FINE), **values}


def _errors(values) -> dict:
    return {name: float(np.abs(y - _F).max()) for name, y in values.items()}


class RungeExplorer(LiveFigure):
    """Runge's phenomenon: ``f`` sampled at ``n`` nodes and its interpolating polynomial;
    below, the max error against ``n`` for both methods (log scale), a ring at ``n``.

    The Vandermonde interpolant is drawn in the page from the kernel's coefficients, by
    Horner's rule in the core's order (its readouts and error table are of the same
    values); the grid, ``f`` and the error tables are the scene's ``data``, so that a
    state at another ``n`` is its coefficients, its nodes and the y-limits: a page
    without a kernel holds every ``n`` (:attr:`offline_every_value`).
    """

    parameters = (
        _N,
        Choice("nodes", ("uniform", "chebyshev"), "uniform", "nodes"),
        Choice("method", METHODS, "vandermonde", "method"),
    )
    min_points = 2
    max_points = 60  # Chebyshev + barycentric keeps converging long after Vandermonde stalls
    offline_every_value = ("n",)
    #: The main panel's y-range is clipped to this, so that f stays readable.
    y_range = (-1.0, 2.0)

    def __init__(self, **options):
        self._error_tables: dict = {}
        n = _N.validate(options.get("n", _N.default))
        kind = options.get("nodes", "uniform")
        kind = kind if kind in ("uniform", "chebyshev") else "uniform"  # the base says why
        super().__init__(runge_points(n, kind), **options)

    def arrange(self, points, params):
        return runge_points(params["n"], params["nodes"])

    def error_table(self, kind: str) -> dict:
        """Max error against ``n`` for both methods, computed once per node choice."""
        table = self._error_tables.get(kind)
        if table is None:
            n = np.arange(_N.low, _N.high + 1)
            rows = [_errors(_values(_interpolants(int(m), kind)[0])) for m in n]
            table = {"n": n.astype(float)}
            for name in METHODS:
                table[name] = np.array([row[name] for row in rows])
            self._error_tables[kind] = table
        return table

    def _state(self, params):
        curves, notes = _interpolants(int(params["n"]), params["nodes"])
        values = _values(curves)
        return curves, notes, values, _errors(values)

    def scene(self, n, params):
        kind, method = params["nodes"], params["method"]
        curves, _, values, _ = self._state(params)
        table = self.error_table(kind)
        grid = {"op": "data", "key": "f"}  # rows (t, f(t)) on the grid
        data = {"f": encode(np.column_stack([_FINE, _F]))}
        # where the scene puts the points (a page without a kernel takes them from here):
        # uniform nodes are numpy's linspace, which the page repeats; only f(t_i) is data
        nodes = runge_points(n, kind)
        if kind == "uniform":
            data["nodes"] = encode(nodes[:, 1:])
            points = {"op": "columns", "x": {"op": "linspace", "start": 0.0, "stop": 1.0,
                      "count": {"param": "n"}}, "y": {"op": "data", "key": "nodes"}}  # fmt: skip
        else:
            data["nodes"] = encode(nodes)
            points = {"op": "data", "key": "nodes"}
        if method == _VANDER:  # drawn in the page from the coefficients of y(t)
            data["coefficients"] = encode(curves[_VANDER].coefficients[:, 1:])
            y = horner_values({"op": "data", "key": "coefficients"}, grid, clip=_CLIP)
        else:
            y = _const(np.clip(values[method], -_CLIP, _CLIP)[:, None])
        low, high = self.y_range
        finite = values[method][np.isfinite(values[method])]
        bottom = max(low, min(-0.1, float(finite.min(initial=0.0))))
        top = min(high, max(1.1, float(finite.max(initial=1.0))))
        colors = {"vandermonde": PALETTE["vermillion"], "barycentric": PALETTE["reddish_purple"]}
        layers = [
            line("f", grid, color="#000", width=1.4, z=1),
            line(
                "interpolant",
                {"op": "columns", "x": grid, "y": y},
                color=C["curve"],
                width=2.5,
                z=2,
                extent=False,
            ),
        ]
        for name in METHODS:
            log_error = np.log10(np.maximum(table[name], 1e-17))
            data[f"error {name}"] = encode(np.column_stack([table["n"], log_error]))
            graph = {"op": "data", "key": f"error {name}"}
            layers.append(line(f"error {name}", graph, panel=1, color=colors[name], width=1.4))
            layers.append(markers(f"error {name} points", graph, panel=1, color=colors[name],
                                  size=2.5))  # fmt: skip
        # the error table's row of this n (its values are the readouts')
        here = {"op": "rows", "of": {"op": "data", "key": f"error {method}"},
                "start": {"param": "n", "plus": -_N.low}, "count": 1}  # fmt: skip
        layers.append(markers("current", here, panel=1, hollow=True, color=C["cursor"], size=9,
                              z=6))  # fmt: skip
        return {
            "data": data,
            "points": points,
            "fixed": "all",  # the points are f's samples: not draggable
            "panels": [
                {
                    "title": "Runge's phenomenon: f(t) = 1 / (1 + 25 (2t − 1)²)",
                    "aria": "Runge's function and its interpolating polynomial",
                    "equal": False,
                    "limits": [-0.03, 1.03, bottom - 0.05, top + 0.05],
                    "xlabel": "t",
                    "ylabel": "y",
                },
                {
                    "title": f"max error |p(t) − f(t)| against n, {kind} nodes (log scale)",
                    "equal": False,
                    "limits": [_N.low - 1.5, _N.high + 1.5, None, None],
                    "xlabel": "n (number of nodes)",
                    "ylabel": "log₁₀ max error",
                },
            ],
            "aspect": 0.36,
            "locked_message": (
                "The nodes are samples of f and cannot be dragged: change n or the node "
                "placement instead."
            ),
            "curves": {},
            "layers": layers,
            "legend": [
                {"label": "f(t)", "color": "#000"},
                {"label": "interpolant p(t)", "color": C["curve"]},
                _points_legend("nodes (tᵢ, f(tᵢ))", "#999"),
                {"label": "error, vandermonde", "color": colors["vandermonde"]},
                {"label": "error, barycentric", "color": colors["barycentric"]},
                {"label": "current n and method", "color": C["cursor"], "kind": "ring"},
            ],
        }

    def readouts(self, points, params):
        curves, notes, values, errors = self._state(params)
        method = params["method"]
        out = {  # n, the nodes and the method are the controls'
            "cond(A)": resolved_condition(curves["vandermonde"].condition_number),
            "max error": errors[method],
            "max |vandermonde - barycentric|": float(
                np.abs(values["vandermonde"] - values["barycentric"]).max()
            ),
        }
        if notes:
            name = (
                "Vandermonde warning" if method == "vandermonde" else "(the Vandermonde comparison)"
            )
            out[name] = condition_note(curves["vandermonde"].condition_number)
        return out

    @property
    def curve(self):
        """The interpolant of the current method, from the core."""
        curves, *_ = self._state(self.params)
        return curves[self.params["method"]]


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
    method), ``"max |vandermonde - barycentric|"``; a warning of the Vandermonde
    solution is a readout too, never printed.
    """
    options.setdefault("editable", False)
    return RungeExplorer(n=n, nodes=nodes, method=method, **options)
