"""``LiveFigure``: a figure drawn in the page, its state and readouts kept in the kernel.

A live figure declares its parameters, its scene (:meth:`LiveFigure.scene`: the curves as
linear maps of the points and the layers drawn from them, see :mod:`._scene`) and the
readouts that need the core (:meth:`LiveFigure.readouts`). The page draws every change
of the points and of the *page parameters* (those that only move ``t`` or enter the
matrices linearly, such as the strain ``k``) in the event's own handler; the kernel
rebuilds the scene when anything else changes (the ends, the number of points) and
answers every state the page sends with its readouts. The kernel always ends with the
page's points: a test or a later cell reads ``figure.points``.

Hooks for a new figure (nothing else to override):

``scene(n, params) -> dict``
    panels, curves and layers for ``n`` points (built with :func:`curve_map`,
    :func:`linear_map` and the expressions of :mod:`._scene`); called again only when
    ``n`` or a kernel parameter changes;
``scene_at(points, params) -> dict``
    with ``points_in_scene = True``: the scene at these points, for what is not linear
    in them (arrays the kernel computes, :func:`const`), rebuilt whenever they move;
``readouts(points, params) -> dict``
    name → value, computed in the kernel after the figure moved;
``side(points, params) -> str``
    HTML shown beside the figure (a table), or "";
``constraint(n, params)``
    an ``(n, n)`` matrix the points are kept at (``P ← C P``), or None; or, where page
    parameters change it, :func:`polynomial_matrix` terms in them (the page applies it
    as those sliders move);
``arrange(points, params) -> points``
    the points the figure takes for a new state, before the constraint (e.g. samples of a
    function when a slider sets their number, or each mode's own points); the page adopts
    them;
``minimum_points(params)``, ``needs(params)``, ``fixed_indices(params)``
    as for the kernel-drawn explorers;
``resolve(points, params) -> (points, params)``
    the state a change leads to (e.g. a new degree brings its own polygon, a drag
    unticks a toggle): the page adopts it when it differs from what the page sent.
"""

from __future__ import annotations

import base64
import io
import json
import math
import time
import weakref
from html import escape
from pathlib import Path

import anywidget
import matplotlib as mpl
import numpy as np
import traitlets
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..._validation import as_int, as_points, as_vector
from ...plotting import COLORS, current_style, insertion_index, style_params
from .._controls import Choice, Slider, Toggle
from ._scene import (
    coefficients,
    decode,
    encode,
    evaluate_expression,
    evaluate_scene,
    label_texts,
)

__all__ = ["LiveFigure", "LiveView", "Button", "format_readout"]

_HERE = Path(__file__).parent


def _module_source() -> str:
    """The figure's ES module: the scene's interpreter, then the figure (one file: the
    page loads it from a ``blob:`` URL, where no relative import resolves)."""
    scene = (_HERE / "scene.js").read_text(encoding="utf-8")
    figure = (_HERE / "figure.js").read_text(encoding="utf-8")
    return scene + "\n" + figure


class LiveView(anywidget.AnyWidget):
    """The page's half of a live figure (its state; :class:`LiveFigure` drives it)."""

    _esm = _module_source()
    _css = (_HERE / "figure.css").read_text(encoding="utf-8")

    scene = traitlets.Dict().tag(sync=True)
    controls = traitlets.List().tag(sync=True)
    params = traitlets.Dict().tag(sync=True)
    points = traitlets.List().tag(sync=True)
    #: The page's count of its own changes; ``computed`` is the one the readouts are of.
    revision = traitlets.Int(0).tag(sync=True)
    computed = traitlets.Int(0).tag(sync=True)
    #: The kernel's count of its own changes (a cell's ``set``): the page adopts them.
    epoch = traitlets.Int(0).tag(sync=True)
    kernel_readouts = traitlets.List().tag(sync=True)
    side_html = traitlets.Unicode("").tag(sync=True)
    status = traitlets.Unicode("").tag(sync=True)
    status_error = traitlets.Bool(False).tag(sync=True)
    #: "notebook" or "projector". Not called ``style``: a DOM widget's front end takes its
    #: ``style`` for a style widget and fails to draw one from a string.
    look = traitlets.Unicode("notebook").tag(sync=True)
    #: What answering one state costs the kernel (ms): the page spaces its updates by it.
    cost = traitlets.Float(0.0).tag(sync=True)
    #: For a page with no kernel (the offline edition): the scenes at the other values of
    #: the parameters the kernel computes, one changed at a time from the saved state
    #: (:meth:`LiveFigure.save_offline_variants`); empty in a notebook with its kernel.
    variants = traitlets.List().tag(sync=True)


#: Every live figure made in this kernel, while it lives: :func:`save_offline_variants`
#: prepares them all for a page without a kernel.
_FIGURES: weakref.WeakSet = weakref.WeakSet()

#: At most this many bytes of JSON of saved variants per figure (its saved state stays small).
OFFLINE_BUDGET = 100_000
#: A slider with more values than this is not saved value by value (the kernel computes it).
OFFLINE_MAX_VALUES = 12


def _scene_patch(base: dict, scene: dict) -> dict:
    """What ``scene`` changes of ``base`` (:meth:`LiveFigure.variant_scene` undoes it): the
    keys whose values differ; of ``layers``, the name of each layer ``base`` has as it is;
    of ``curves`` and ``data``, the entries that differ (``None`` for one ``scene``
    lacks); of ``panels``, the index of each panel ``base`` has as it is, and
    ``[index, changed keys, dropped keys]`` for one that differs from it (a new limit)."""
    patch = {k: v for k, v in scene.items() if base.get(k) != v}
    names = [layer["name"] for layer in base.get("layers", ())]
    if "layers" in patch and len(set(names)) == len(names):  # named once each
        kept = {layer["name"]: layer for layer in base["layers"]}
        patch["layers"] = [
            layer["name"] if kept.get(layer["name"]) == layer else layer
            for layer in patch["layers"]
        ]
    for key in ("curves", "data"):
        if key in patch and isinstance(base.get(key), dict) and isinstance(patch[key], dict):
            old, new = base[key], patch[key]
            patch[key] = {
                **{k: v for k, v in new.items() if old.get(k) != v},
                **{k: None for k in old if k not in new},
            }
    if "panels" in patch and isinstance(base.get("panels"), list):
        old_panels = base["panels"]
        patch["panels"] = [
            _panel_patch(i, old_panels[i], panel) if i < len(old_panels) else panel
            for i, panel in enumerate(patch["panels"])
        ]
    return patch


def _panel_patch(index: int, old: dict, new: dict):
    """Panel ``new`` as what differs from panel ``index`` of the saved scene, ``old``."""
    if old == new:
        return index
    changed = {k: v for k, v in new.items() if old.get(k) != v or k not in old}
    dropped = [k for k in old if k not in new]
    return [index, changed, dropped] if dropped else [index, changed]


def save_offline_variants(budget: int = OFFLINE_BUDGET) -> int:
    """Prepare every live figure of this kernel for a page with no kernel: each saves the
    scenes at the other values of its discrete parameters (see
    :meth:`LiveFigure.save_offline_variants`). The offline edition calls it after running
    a lesson; returns how many variants were saved."""
    return sum(figure.save_offline_variants(budget) for figure in list(_FIGURES))


class Button:
    """A button beside the controls that sets parameters (e.g. k = 1/2)."""

    def __init__(self, label: str, tooltip: str = "", **values):
        self.label, self.tooltip, self.values = label, tooltip, values


def format_readout(value) -> str:
    """A readout as a person rounds it: 4 significant digits, rounding noise as 0."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool | np.bool_):
        return str(bool(value))
    if isinstance(value, int | np.integer):
        return str(int(value))
    array = np.asarray(value, dtype=float)
    if array.ndim == 0:
        x = float(array)
        if not math.isfinite(x):
            return str(x)
        return "0" if abs(x) < 1e-12 else f"{x:.4g}"
    finite = np.abs(array[np.isfinite(array)])
    if finite.size:
        array = np.where(np.abs(array) <= 1e-12 * max(1e-300, finite.max()), 0.0, array)
    if array.ndim == 1:
        return "(" + ", ".join(format_readout(x) for x in array) + ")"
    return "[" + ", ".join(format_readout(row) for row in array) + "]"


def _control_spec(parameter, page: bool) -> dict:
    label = parameter.label or parameter.name
    if isinstance(parameter, Slider):
        return {
            "kind": "slider", "name": parameter.name, "label": label, "min": parameter.low,
            "max": parameter.high, "step": parameter.step, "integer": parameter.integer,
            "page": page,
        }  # fmt: skip
    if isinstance(parameter, Choice):
        return {
            "kind": "choice", "name": parameter.name, "label": label,
            "options": list(parameter.options), "page": page,
        }  # fmt: skip
    if isinstance(parameter, Toggle):
        return {"kind": "toggle", "name": parameter.name, "label": label, "page": page}
    raise TypeError(f"unknown parameter {parameter!r}")


class LiveFigure:
    """A live figure: points to drag (and add and remove), parameters, readouts.

    The interface for lessons, tests and scripted demos is that of the kernel-drawn
    explorers: ``points``, ``params``, ``set(**params)``, ``move_point(i, xy)``,
    ``add_point(xy)``, ``remove_point(i)``, ``reset()``, ``readouts``, ``status``,
    ``widget``; :meth:`layer` gives the arrays a layer draws at the current state.

    Parameters
    ----------
    points : array-like, shape ``(n, 2)``
    editable : bool
        A click on empty space adds a point, a shift-click (or Delete) removes one.
    style : {"notebook", "projector"}, "current" or None
    **params
        Initial values of the parameters.
    """

    parameters: tuple = ()
    #: Parameters the page computes itself (t, k, a toggle of a page layer).
    page_parameters: tuple = ()
    #: Page parameters that some layers the kernel computes also depend on (a knot spacing
    #: and the arc-length table or the cusps at it): the page draws what it computes at
    #: once, the kernel sends a new scene after (throttled, as for a drag), and a page
    #: without a kernel is given those layers at every value (:meth:`offline_values`;
    #: the layers marked ``"kernel": True`` are faded there once the state has left the
    #: one they were computed for).
    scene_parameters: tuple = ()
    #: Extra buttons (each sets parameters).
    buttons: tuple = ()
    min_points: int = 2
    max_points: int = 16
    play_parameter: str | None = None
    play_steps: int = 1000
    play_stride: int = 2
    play_interval: int = 16
    play_label: str = "play"
    #: The scene depends on where the points are, not only on how many (knots spaced by
    #: their distances, an arc-length table): the kernel rebuilds it, from
    #: :meth:`scene_at`, whenever they move; the page draws its last scene until then.
    points_in_scene: bool = False
    #: what sending the last answer to the page took (ms), counted in the next one's cost
    _sending_ms: float = 0.0
    #: Sliders the kernel computes whose states are saved for a page without a kernel at
    #: every value, however many (:data:`OFFLINE_MAX_VALUES` does not apply; the budget
    #: does): for a figure whose states at each value are small (a few numbers each).
    offline_every_value: tuple = ()

    def __init__(self, points, *, editable: bool = True, style: str | None = "current", **params):
        if not isinstance(editable, bool | np.bool_):
            raise TypeError(f"editable must be True or False, got {editable!r}")
        self.editable = bool(editable)
        if style == "current":
            style = current_style()
        if style not in (None, "notebook", "projector"):
            raise ValueError(
                f"style must be 'notebook', 'projector', 'current' or None, got {style!r}"
            )
        self.style = style or "notebook"
        defaults = self._defaults_with(params)
        points = self._validate_points(points, defaults)
        self._scene_key = None
        self._scene_cache: dict = {}
        # a bad configuration raises here, and so does a state the figure cannot draw
        points, defaults, _ = self._state_for(points, defaults)
        self._initial = (points.copy(), dict(defaults))
        self._points, self._params = points, dict(defaults)
        self._memory = None
        self.status = ""
        self.error: Exception | None = None
        self.widget = LiveView(look=self.style)
        self.widget.controls = self._controls()
        self._publish(readouts=True)
        self.widget.observe(self._on_page, names="revision")
        self.widget.on_msg(self._on_message)
        _FIGURES.add(self)

    # ----------------------------------------------------------------- hooks
    def scene(self, n: int, params: dict) -> dict:  # pragma: no cover - abstract
        raise NotImplementedError

    def scene_at(self, points: np.ndarray, params: dict) -> dict:
        """The scene at ``points`` of a figure with ``points_in_scene`` (arrays the kernel
        computed, e.g. with :func:`const`); by default :meth:`scene`."""
        return self.scene(points.shape[0], params)

    def readouts(self, points: np.ndarray, params: dict) -> dict:
        return {}

    def side(self, points: np.ndarray, params: dict) -> str:
        return ""

    def constraint(self, n: int, params: dict):
        return None

    def arrange(self, points: np.ndarray, params: dict) -> np.ndarray:
        return points

    def minimum_points(self, params: dict) -> int:
        return self.min_points

    def needs(self, params: dict) -> str:
        return type(self).__name__

    def fixed_indices(self, params: dict) -> tuple:
        return ()

    def resolve(self, points: np.ndarray, params: dict) -> tuple:
        return points, params

    # ----------------------------------------------------------------- state
    @property
    def points(self) -> np.ndarray:
        """The points (a copy)."""
        return self._points.copy()

    @property
    def params(self) -> dict:
        """The parameters (a copy)."""
        return dict(self._params)

    @property
    def current_scene(self) -> dict:
        """The scene the page draws now."""
        return self._scene_of(self._points.shape[0], self._params, self._points)

    def scene_for(self, points, params: dict) -> dict:
        """The scene the page draws at ``points`` and ``params`` (for a hook such as
        :meth:`readouts`, which must depend on its arguments only, not on the state)."""
        points = np.asarray(points, dtype=float)
        return self._scene_of(points.shape[0], params, points)

    def layer(self, name: str, key: str = "at") -> np.ndarray:
        """The array layer ``name`` draws now (``key="from"``: an arrow layer's bases)."""
        values = evaluate_scene(self.current_scene, self._points, self._params, self._memory)
        return values["layers"][name][key]

    @property
    def all_readouts(self) -> dict:
        """Every readout, the page's (as text) and the kernel's (as values)."""
        scene = self.current_scene
        values = evaluate_scene(scene, self._points, self._params, self._memory)["readouts"]
        out: dict = {}
        for readout in scene.get("readouts", ()):
            if "param" in readout:
                value = self._params[readout["param"]]
                if "max" in readout:
                    value = min(value, readout["max"])
                for case, text in readout.get("cases", ()):
                    if abs(value - case) < 1e-12:
                        value = text
                        break
                else:
                    if "format" in readout:
                        value = readout["format"].replace(
                            "{" + readout["param"] + "}", format_readout(value)
                        )
                out[readout["name"]] = value
            else:
                value = values[readout["name"]]
                if isinstance(value, list):
                    value = ", ".join(str(s) for s in value) if value else "none"
                out[readout["name"]] = value
        out.update(self._readouts)
        return out

    def _defaults_with(self, params: dict) -> dict:
        known = {p.name: p for p in self.parameters}
        unknown = sorted(set(params) - set(known))
        if unknown:
            raise TypeError(
                f"{type(self).__name__} has no parameter {unknown[0]!r}; "
                f"its parameters are {', '.join(sorted(known)) or 'none'}"
            )
        values = {p.name: p.default for p in self.parameters}
        values.update({name: known[name].validate(value) for name, value in params.items()})
        return values

    def _validate_points(self, points, params) -> np.ndarray:
        points = as_points(points, minimum=self.minimum_points(params), needs=self.needs(params))
        if points.shape[1] != 2:
            raise ValueError(
                f"points must be 2-D, shape (n, 2), to be drawn and dragged, "
                f"got shape {points.shape}"
            )
        if points.shape[0] > self.max_points:
            raise ValueError(
                f"{type(self).__name__} takes at most {self.max_points} points, "
                f"got {points.shape[0]}"
            )
        if np.abs(points).max() > 1e100:
            raise ValueError(
                f"coordinates up to {float(np.abs(points).max()):.3g} are too large to draw "
                "(at most 1e+100); move the points closer to the origin"
            )
        return points.copy()

    def _prepare(self, points: np.ndarray, params: dict) -> np.ndarray:
        points = np.asarray(self.arrange(points, params), dtype=float)
        matrix = self._constraint_matrix(points.shape[0], params)
        if matrix is None:
            return points
        constrained = matrix @ points
        # the page applies the constraint as it drags: points that keep it already (to
        # rounding: the page sums in its own order) stay the page's, to the last bit
        scale = max(1.0, float(np.abs(constrained).max(initial=0.0)))
        if np.abs(constrained - points).max(initial=0.0) <= 1e-12 * scale:
            return points
        return constrained

    def _constraint_matrix(self, n: int, params: dict) -> np.ndarray | None:
        """:meth:`constraint` at these parameters, as a matrix (or None)."""
        matrix = self.constraint(n, params)
        if isinstance(matrix, dict):
            from ._scene import matrix_of

            return matrix_of(matrix, params)
        return None if matrix is None else np.asarray(matrix, dtype=float)

    def _kernel_key(self, n: int, params: dict, points=None) -> tuple:
        kept = [
            k for k in sorted(params) if k not in self.page_parameters or k in self.scene_parameters
        ]
        key = (n, *((k, params[k]) for k in kept))
        if self.points_in_scene and points is not None:
            key += (np.asarray(points, dtype=float).tobytes(),)
        return key

    def _scene_of(self, n: int, params: dict, points=None) -> dict:
        key = self._kernel_key(n, params, points)
        if key not in self._scene_cache:
            if len(self._scene_cache) > 16:
                self._scene_cache.clear()
            if self.points_in_scene and points is not None:
                scene = self.scene_at(np.asarray(points, dtype=float), params)
            else:
                scene = self.scene(n, params)
            scene.setdefault("editable", self.editable)
            scene.setdefault("fixed", list(self.fixed_indices(params)))
            scene.setdefault("highlight", COLORS["highlight"])
            scene.setdefault("point_style", {"color": COLORS["points"]})
            # without point_names, the page names point i "P" and i in subscript digits
            matrix = self.constraint(n, params)
            if isinstance(matrix, dict):  # terms in page parameters: the page evaluates them
                scene["constraint"] = matrix
            elif matrix is not None:
                from ._scene import encode

                scene["constraint"] = encode(matrix)
            self._scene_cache[key] = scene
        return self._scene_cache[key]

    def _controls(self) -> list:
        specs = []
        if self.play_parameter is not None:
            specs.append({
                "kind": "play", "label": self.play_label, "param": self.play_parameter,
                "steps": self.play_steps, "stride": self.play_stride,
                "interval": self.play_interval,
            })  # fmt: skip
        for p in self.parameters:
            specs.append(self._control(p))
        for b in self.buttons:
            specs.append(
                {"kind": "button", "label": b.label, "tooltip": b.tooltip, "set": b.values}
            )
        return specs

    def _control(self, parameter) -> dict:
        """The control of one parameter (a figure may add ``max_of``, ``disabled_by``)."""
        spec = _control_spec(parameter, parameter.name in self.page_parameters)
        if parameter.name in self.scene_parameters:
            spec["kernel_layers"] = True  # the page draws it; the kernel's layers follow
        return spec

    def _compute_readouts(self) -> None:
        start = time.perf_counter()
        self._readouts = self.readouts(self._points, self._params)
        self._side = self.side(self._points, self._params)
        self._cost = 1000.0 * (time.perf_counter() - start)

    def _publish(self, *, readouts: bool) -> None:
        """Send the kernel's state to the page (which adopts it: a new epoch)."""
        if readouts:
            self._compute_readouts()
        view = self.widget
        with view.hold_sync():
            view.scene = self.current_scene
            view.params = _jsonable(self._params)
            view.points = self._points.tolist()
            view.kernel_readouts = _readout_rows(self._readouts)
            view.side_html = self._side
            view.cost = self._cost
            view.computed = view.revision
            view.epoch = view.epoch + 1

    def _state_for(self, points: np.ndarray, params: dict) -> tuple:
        """The state ``points`` and ``params`` lead to (after ``resolve``, the minimum,
        the constraint) and its scene; raises if the figure cannot draw it."""
        points, params = self.resolve(points, params)
        minimum = self.minimum_points(params)
        if points.shape[0] < minimum:
            raise ValueError(
                f"{self.needs(params)} needs at least {minimum} points, got {points.shape[0]}"
            )
        points = self._prepare(points, params)
        scene = self._scene_of(points.shape[0], params, points)
        values = evaluate_scene(scene, points, params)
        for name, arrays in values["layers"].items():
            for array in arrays.values():
                if not np.isfinite(array).all():
                    raise ValueError(
                        f"the figure's {name} came out not finite; try other points or parameters"
                    )
        return points, dict(params), scene

    def _try_state(self, points: np.ndarray, params: dict) -> bool:
        """Accept ``points`` and ``params`` if the figure can draw them; else say why."""
        try:
            points, params, _ = self._state_for(points, params)
        except (ValueError, TypeError, ArithmeticError) as exc:
            self._report(exc)
            return False
        self._points, self._params = points, params
        self.error = None
        self._set_status("")
        return True

    # ----------------------------------------------------------------- offline
    def offline_values(self, parameter) -> tuple:
        """The values of a parameter the kernel computes that a page without a kernel can
        be given in advance: a choice's options, a toggle's two states, a slider's steps
        (at most :data:`OFFLINE_MAX_VALUES`, unless the figure names the slider in
        :attr:`offline_every_value` or :attr:`scene_parameters`); none for a parameter the
        page computes alone."""
        every = (
            parameter.name in self.scene_parameters or parameter.name in self.offline_every_value
        )
        if parameter.name in self.page_parameters and parameter.name not in self.scene_parameters:
            return ()
        if isinstance(parameter, Choice):
            return tuple(parameter.options)
        if isinstance(parameter, Toggle):
            return (False, True)
        count = round((parameter.high - parameter.low) / parameter.step) + 1
        if count > OFFLINE_MAX_VALUES and not every:
            return ()
        values = [parameter.low + i * parameter.step for i in range(count)]
        if parameter.integer:
            return tuple(round(v) for v in values)
        return tuple(float(round(v, 12)) for v in values)

    def offline_variants(self, budget: int = OFFLINE_BUDGET) -> list[dict]:
        """The states at the other values of each parameter the kernel computes, one
        parameter changed at a time from the state now: for each, the parameter, its
        value, the state's parameters, its points (where they change, or where the scene
        depends on them: as :func:`encode` writes them, or ``"scene"`` where the scene's
        ``"points"`` expression makes them, to the last bit; :meth:`variant_points`), its
        scene and its kernel readouts (``at_points``: true for a figure whose scene
        depends on where the points are; absent, false). Parameters with the fewest
        values first; a parameter's variants all or none, within ``budget`` bytes of JSON.
        A value the figure cannot draw is left out (the page says it needs Python).

        A scene is saved as what differs from the scene now: ``scene_patch`` (its keys
        whose values differ) and ``scene_drop`` (the keys it lacks), e.g. only the
        constraint and the fixed points of another join mode (``scene_drop`` absent: it
        lacks none); :func:`variant_scene` rebuilds it, as the page does."""
        base = self.current_scene
        parameters = sorted(
            (p for p in self.parameters if self.offline_values(p)),
            key=lambda p: len(self.offline_values(p)),
        )
        saved: list[dict] = []
        used = 0
        for parameter in parameters:
            batch = []
            for value in self.offline_values(parameter):
                if value == self._params[parameter.name]:
                    continue
                try:
                    points, params, scene = self._state_for(
                        self._points.copy(), {**self._params, parameter.name: value}
                    )
                    readouts = self.readouts(points, params)
                except (ValueError, TypeError, ArithmeticError):
                    continue
                moved = points.shape != self._points.shape or not np.array_equal(
                    points, self._points
                )
                variant = {
                    "param": parameter.name,
                    "value": value,
                    "params": _jsonable(params),
                    "points": _saved_points(scene, points, params)
                    if moved or self.points_in_scene
                    else None,
                    "scene_patch": _scene_patch(base, scene),
                    "readouts": _readout_rows(readouts),
                }
                if self.points_in_scene:
                    variant["at_points"] = True
                dropped = [k for k in base if k not in scene]
                if dropped:
                    variant["scene_drop"] = dropped
                batch.append(variant)
            size = len(json.dumps(batch))
            if batch and used + size <= budget:
                saved += batch
                used += size
        return saved

    @staticmethod
    def variant_scene(saved: dict, variant: dict) -> dict:
        """The scene of a saved variant (:meth:`offline_variants`), from the scene saved:
        its ``layers`` name the saved scene's layers it keeps, its ``curves`` and
        ``data`` hold the entries that differ (``null``: gone), its ``panels`` the index
        of a saved panel it keeps or ``[index, changed, dropped]`` (as ``figure.js``'s
        ``variantScene`` rebuilds it)."""
        drop = variant.get("scene_drop", ())
        scene = {k: v for k, v in saved.items() if k not in drop}
        patch = dict(variant["scene_patch"])
        if "layers" in patch:
            kept = {layer["name"]: layer for layer in saved.get("layers", ())}
            patch["layers"] = [kept[x] if isinstance(x, str) else x for x in patch["layers"]]
        for key in ("curves", "data"):
            if isinstance(patch.get(key), dict) and isinstance(saved.get(key), dict):
                merged = {**saved[key], **patch[key]}
                patch[key] = {k: v for k, v in merged.items() if v is not None}
        if "panels" in patch and isinstance(saved.get("panels"), list):
            patch["panels"] = [_panel_of(saved["panels"], x) for x in patch["panels"]]
        return {**scene, **patch}

    @classmethod
    def variant_points(cls, saved: dict, variant: dict) -> np.ndarray | None:
        """The points of a saved variant (:meth:`offline_variants`) of the scene ``saved``,
        as the page takes them, or None where they are the saved state's."""
        points = variant["points"]
        if points == "scene":
            scene = cls.variant_scene(saved, variant)
            return evaluate_expression(scene["points"], scene, np.zeros((0, 2)), variant["params"])
        return None if points is None else decode(points)

    def save_offline_variants(self, budget: int = OFFLINE_BUDGET) -> int:
        """Keep :meth:`offline_variants` in the figure's saved state, for a page with no
        kernel (the offline edition); returns how many."""
        variants = self.offline_variants(budget)
        self.widget.variants = variants
        return len(variants)

    def _report(self, exc: Exception) -> None:
        self.error = exc
        self._set_status(
            f"{type(exc).__name__}: {exc}. The figure shows the last valid state.", error=True
        )

    def _set_status(self, text: str, *, error: bool = False) -> None:
        self.status = text
        if hasattr(self, "widget"):
            self.widget.status = text
            self.widget.status_error = error

    # ----------------------------------------------------------------- the page
    def _on_page(self, change) -> None:
        """The page drew a new state: take it, answer with the readouts."""
        start = time.perf_counter()
        view = self.widget
        try:
            points = np.array(view.points, dtype=float).reshape(-1, 2)
            params = {}
            for p in self.parameters:
                params[p.name] = p.validate(view.params.get(p.name, self._params[p.name]))
            points = self._validate_points(points, params)
        except (ValueError, TypeError) as exc:
            self._report(exc)
            self._publish(readouts=False)
            return
        rebuild = self._kernel_key(points.shape[0], params, points) != self._kernel_key(
            self._points.shape[0], self._params, self._points
        )
        if not self._try_state(points, params):
            self._publish(readouts=False)  # the page goes back to the last valid state
            return
        if rebuild and not np.array_equal(self._points, points):
            self._publish(readouts=True)  # a new constraint moved the points: the page adopts
            return
        if self._params != params or not np.array_equal(self._points, points):
            self._publish(readouts=True)  # resolve() changed the state: the page adopts it
            return
        self._compute_readouts()
        with view.hold_sync():
            if rebuild:
                view.scene = self.current_scene
            view.kernel_readouts = _readout_rows(self._readouts)
            view.side_html = self._side
            # the whole answer, checks and messages included (sending them, when the
            # block ends, as the last answer took): the page spaces its updates by it, so
            # that a dragging student keeps the kernel busy 5 % of the time
            view.cost = 1000.0 * (time.perf_counter() - start) + self._sending_ms
            view.computed = change.new
            sending = time.perf_counter()
        self._sending_ms = 1000.0 * (time.perf_counter() - sending)

    def _on_message(self, _widget, content, _buffers) -> None:
        kind = content.get("type") if isinstance(content, dict) else None
        try:
            if kind == "ping":
                self.widget.send({"type": "pong"})
            elif kind == "add":
                self.add_point(content["xy"])
            elif kind == "remove":
                self.remove_point(int(content["index"]))
        except Exception as exc:  # shown beside the figure, never lost in a log
            self._report(exc)

    # ----------------------------------------------------------------- changes
    def set(self, **params) -> None:
        """Change parameters, e.g. ``figure.set(t=0.25, k=0.0)``; a value out of range
        raises; a configuration the curve cannot take is shown in the status line."""
        known = {p.name: p for p in self.parameters}
        for name in params:
            if name not in known:
                raise TypeError(
                    f"{type(self).__name__} has no parameter {name!r}; "
                    f"its parameters are {', '.join(sorted(known)) or 'none'}"
                )
        values = {name: known[name].validate(value) for name, value in params.items()}
        self._try_state(self._points, {**self._params, **values})
        self._publish(readouts=True)

    def move_point(self, i: int, xy) -> None:
        """Move point ``i`` to ``xy``, as a drag would."""
        i = self._index(i)
        xy = as_vector(xy, "xy", 2)
        points = self._points.copy()
        points[i] = xy
        self._try_state(points, self._params)
        self._publish(readouts=True)

    def add_point(self, xy, index: int | None = None) -> bool:
        """Insert a point at ``xy`` (by default where it lengthens the polygon least)."""
        xy = as_vector(xy, "xy", 2)
        n = self._points.shape[0]
        if not self.editable:
            self._set_status("Points cannot be added to this figure.")
            self._publish(readouts=False)
            return False
        if n >= self.max_points:
            self._set_status(
                f"This figure takes at most {self.max_points} points: shift-click a point to "
                "remove it first."
            )
            self._publish(readouts=False)
            return False
        index = insertion_index(self._points, xy) if index is None else as_int(index, "index")
        if not 0 <= index <= n:
            raise ValueError(f"index must be in [0, {n}], got {index}")
        done = self._try_state(np.insert(self._points, index, xy, axis=0), self._params)
        self._publish(readouts=True)
        return done

    def remove_point(self, i: int) -> bool:
        """Remove point ``i`` unless the curve would have too few points."""
        i = self._index(i)
        minimum = self.minimum_points(self._params)
        if not self.editable or self._points.shape[0] <= minimum:
            self._set_status(
                "Points cannot be removed from this figure."
                if not self.editable
                else f"Cannot remove a point: this figure needs at least {minimum} points."
            )
            self._publish(readouts=False)
            return False
        done = self._try_state(np.delete(self._points, i, axis=0), self._params)
        self._publish(readouts=True)
        return done

    def reset(self) -> None:
        """Back to the points and parameters the figure was made with."""
        points, params = self._initial
        self._try_state(points.copy(), dict(params))
        self._publish(readouts=True)

    def _index(self, i) -> int:
        i = as_int(i, "i")
        n = self._points.shape[0]
        if not -n <= i < n:
            raise IndexError(f"point index {i} out of range for {n} points")
        return i % n

    def remember_drag(self) -> None:
        """Begin a drag as the page does: ``changed`` layers compare with this state."""
        scene = self.current_scene
        self._memory = {
            name: coefficients(curve, self._points, self._params)
            for name, curve in scene["curves"].items()
        }

    def end_drag(self) -> None:
        """End a drag begun with :meth:`remember_drag`."""
        self._memory = None

    @property
    def drag_baseline(self) -> dict | None:
        """The curves' coefficients when the current drag began (None outside a drag)."""
        return self._memory

    # ----------------------------------------------------------------- display
    def to_png(self) -> bytes:
        """The figure as it is now, drawn by matplotlib (the static image of the cell)."""
        buffer = io.BytesIO()
        self._static_figure().savefig(buffer, format="png", dpi=100)
        return buffer.getvalue()

    def _static_figure(self) -> Figure:
        scene = self.current_scene
        values = evaluate_scene(scene, self._points, self._params, self._memory)["layers"]
        cols = scene.get("cols", 1)
        rows = math.ceil(len(scene["panels"]) / cols)
        width = 9.0
        with mpl.rc_context(style_params(self.style)):
            figure = Figure(figsize=(width, width * scene.get("aspect", 0.6) * rows / cols + 0.4))
            FigureCanvasAgg(figure)
            axes = figure.subplots(rows, cols, squeeze=False).ravel()
            for index, (ax, panel) in enumerate(zip(axes, scene["panels"], strict=False)):
                title = panel.get("title", "")
                if isinstance(title, dict):
                    title = _title_text(title, self._params)
                ax.set_title(title)
                if panel.get("equal", True):
                    ax.set_aspect("equal", adjustable="datalim")
                ax.set_xlabel(panel.get("xlabel", ""))
                ax.set_ylabel(panel.get("ylabel", ""))
                for layer in sorted(scene["layers"], key=lambda layer: layer.get("z", 0)):
                    if layer.get("panel", 0) != index or not _visible(layer, self._params):
                        continue
                    if "text_by" in layer:
                        layer = {**layer, "text": label_texts(layer, self._params)}
                    _draw_static(ax, layer, values[layer["name"]])
                if index in scene.get("drag_panels", [0]):
                    _draw_points_static(ax, scene, self._points)
                limits = panel.get("limits") or [None] * 4
                if limits[0] is not None or limits[1] is not None:
                    ax.set_xlim(limits[0], limits[1])
                if limits[2] is not None or limits[3] is not None:
                    ax.set_ylim(limits[2], limits[3])
            figure.set_layout_engine("constrained")
        return figure

    def _repr_mimebundle_(self, include=None, exclude=None):
        data, _ = self.widget._repr_mimebundle_()
        # the static image stays in the saved notebook for GitHub and nbviewer; the widget
        # view is what JupyterLab and the offline edition show
        data["image/png"] = base64.b64encode(self.to_png()).decode("ascii")
        data["text/plain"] = repr(self)
        return data

    def __repr__(self) -> str:
        shown = ", ".join(f"{name}={value!r}" for name, value in self._params.items())
        return f"{type(self).__name__}({self._points.shape[0]} points, {shown})"

    def close(self) -> None:
        self.widget.close()


def _saved_points(scene: dict, points: np.ndarray, params: dict):
    """A saved variant's points: ``"scene"`` where the scene's ``"points"`` expression
    makes them exactly (a few numbers instead of every coordinate), else encoded."""
    if "points" in scene:
        made = evaluate_expression(scene["points"], scene, points, params)
        if made.shape == points.shape and np.array_equal(made, points):
            return "scene"
    return encode(points)


def _panel_of(panels: list, entry) -> dict:
    """A panel of a saved variant's scene: ``entry`` as :func:`_scene_patch` wrote it."""
    if isinstance(entry, int):
        return panels[entry]
    if isinstance(entry, list):
        index, changed, *dropped = entry
        kept = {k: v for k, v in panels[index].items() if k not in (dropped[0] if dropped else ())}
        return {**kept, **changed}
    return entry


def _readout_rows(readouts: dict) -> list:
    """The kernel's readouts as the page shows them: ``[name, text]`` rows."""
    return [[name, format_readout(value)] for name, value in readouts.items()]


def _jsonable(params: dict) -> dict:
    out = {}
    for key, value in params.items():
        if isinstance(value, np.generic):
            value = value.item()
        out[key] = value
    return out


def _visible(layer: dict, params: dict) -> bool:
    if "when" not in layer:
        return True
    return bool(params[layer["when"]]) != bool(layer.get("unless", False))


def _title_text(title: dict, params: dict) -> str:
    value = float(params[title["param"]])
    for case, text in title.get("cases", ()):
        if abs(value - case) < 1e-12:
            return text
    return title["format"].replace("{" + title["param"] + "}", format_readout(value))


def _draw_points_static(ax, scene: dict, points: np.ndarray) -> None:
    """The draggable points as the page draws them (``point_style``: per point
    ``markers``, ``colors`` and ``hollow`` indices)."""
    style = scene.get("point_style", {})
    markers, colors = style.get("markers") or (), style.get("colors") or ()
    fixed = scene.get("fixed", ())  # indices, or "all": none can be dragged
    hollow = set(style.get("hollow", ()))
    fixed = set(range(points.shape[0])) if fixed == "all" else set(fixed)
    for i, (x, y) in enumerate(points):
        color = colors[i] if i < len(colors) else style.get("color", COLORS["points"])
        face = "white" if i in hollow else "#999999" if i in fixed else color
        marker = markers[i] if i < len(markers) else style.get("marker", "o")
        ax.plot([x], [y], marker, color=color, mfc=face, mec=color, ls="none", zorder=8)


def _draw_static(ax, layer: dict, value: dict) -> None:
    kind, a = layer["kind"], value.get("at")
    if a is None or a.size == 0:
        return
    color = layer.get("color", "black")
    alpha = layer.get("alpha", 1.0)
    if kind == "line":
        group = layer.get("group", a.shape[0])
        linestyle = "--" if layer.get("dash") else "-"
        for s in range(0, a.shape[0] - group + 1, group):
            piece = a[s : s + group]
            if layer.get("closed"):
                piece = np.vstack([piece, piece[:1]])
            ax.plot(*piece.T, color=color, lw=layer.get("width", 2), ls=linestyle, alpha=alpha)
    elif kind == "markers":
        face = "white" if layer.get("hollow") else layer.get("fill", color)
        ax.plot(*a.T, layer.get("marker", "o"), color=color, mfc=face, alpha=alpha, ls="none")
    elif kind == "bars":
        ax.bar(a[:, 0], a[:, 1], width=layer.get("bar", 0.8), color=color, alpha=alpha)
    elif kind == "fill":
        group = layer.get("group", a.shape[0])
        for s in range(0, a.shape[0] - group + 1, group):
            ax.fill(*a[s : s + group].T, color=layer.get("fill", color), alpha=alpha, lw=0)
    elif kind == "arrows":
        base = value["from"]
        tips = base + layer.get("scale", 1.0) * a
        for (x0, y0), (x1, y1) in zip(base, tips, strict=True):
            ax.annotate(
                "", (x1, y1), (x0, y0), arrowprops={"arrowstyle": "-|>", "color": color, "lw": 2}
            )
        ax.update_datalim(np.vstack([base, tips]))
    elif kind == "labels":
        texts = layer.get("text", ())
        if "values" in value:
            texts = [format_readout(float(v)) for v in value["values"][:, 0]]
        for (x, y), text in zip(a, texts, strict=False):
            ax.annotate(
                text, (x, y), xytext=(6, 6), textcoords="offset points", color=color,
                fontsize="small",
            )  # fmt: skip


def escape_table(rows: list[list[str]], head: list[str]) -> str:
    """An HTML table of text cells (escaped)."""
    cell = 'style="padding: 0 0.3em; white-space: nowrap"'
    header = "".join(f"<th {cell}>{escape(h)}</th>" for h in head)
    body = "".join(
        "<tr>" + "".join(f"<td {cell}>{escape(c)}</td>" for c in row) + "</tr>" for row in rows
    )
    return f"<table><tr>{header}</tr>{body}</table>"
