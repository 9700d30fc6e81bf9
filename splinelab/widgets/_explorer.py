"""``Explorer``: a persistent figure, its controls, draggable points and readouts.

The building block of every interactive figure in the lessons. One figure is made once
and kept; every change (a slider, a dragged point) computes the new state with the core
once (:meth:`Explorer.compute`, a :class:`Frame`), moves the existing artists to it
(:meth:`Explorer.apply`) and asks the canvas for one frame. Mouse handling uses
matplotlib's own event API (``mpl_connect``), so the same code runs on ipympl's canvas in
the browser and on an Agg canvas in tests, where events are synthesized.

One drag, from the browser to the pixels, runs one way:

1. the browser sends a motion event; :meth:`Explorer._on_motion` only notes the newest
   position and asks the canvas for a frame;
2. if no frame is in flight, the canvas draws it at once (while one is, the event costs
   a dictionary update: latest wins, and the browser's answer to the frame in flight
   draws the newest state): it runs its frame hook, where the explorer computes the
   newest state and applies it to the artists;
3. the canvas draws the moving artists over its kept background (or everything, if
   anything else changed) and sends the changed pixels;
4. then the readouts of that state are shown (the canvas's shown hook): they follow
   the figure, never lead it.

Three ways to show the figure (``mode``):

``"widget"``
    ipympl's canvas (``%matplotlib widget``): points can be dragged, the figure follows
    the width of the cell's output area.
``"inline"``
    any other backend: the figure is rendered to a PNG shown in an ``ipywidgets.Image``
    after every change; sliders work, dragging needs ``%matplotlib widget`` (said once).
``"agg"``
    a plain Agg canvas drawn after every change, for scripts, tests and benchmarks.

Whatever the mode, displaying an explorer also leaves a PNG of its figure in the cell's
output, which is what GitHub, nbviewer and an HTML export show.

Hooks for a new explorer (and nothing else to override):

``build(figure)``
    make the axes (the draggable points live in ``figure.axes[0]``) and the drawings
    (``self.drawings``: objects with ``artists`` and ``update``) for ``self.frame``;
``compute(points, params) -> Frame``
    the new state with the core, touching no artist;
``apply(frame)``
    move the artists to the frame (its only input);
``resolve(points, params) -> (points, params)``
    the state a change asks for, from the current one (a new degree brings its own
    polygon, an added point raises the degree);
``prepare(points, params) -> points``
    the points a state shows, from the points asked for (constraints);
``committed(frame)``
    a state was accepted and drawn (remember it, e.g. one polygon per degree);
``drag_started(i)``
    the mouse took point ``i`` (the state before the drag is ``self.frame``);
``fixed_indices(params)``, ``locked_message(i, params)``
    the points the mouse may not grab, and why;
``removal_message(i, params)``
    why point ``i`` may not be removed, or None;
``insertion_index(points, xy)``
    where a clicked point goes;
``drag_axes()``
    the axes whose points the mouse can grab (by default the first; several panels that
    show the same points can all be dragged in);
``minimum_points(params)``, ``needs(params)``
    the fewest points a state takes, and who says so;
``play_parameter``, ``play_artists()``
    the slider a Play button animates (with ``play_steps``, ``play_stride``,
    ``play_interval``, ``play_label``), and what it moves;
``show_readouts``
    False where the figure shows its numbers itself (no readout table).
"""

from __future__ import annotations

import base64
import io
import math
import warnings
from dataclasses import dataclass, field
from html import escape
from typing import Any

import ipywidgets
import matplotlib as mpl
import numpy as np
from matplotlib.backend_bases import MouseButton
from matplotlib.figure import Figure
from matplotlib.layout_engine import ConstrainedLayoutEngine

from .._validation import as_choice, as_int, as_points, as_real, as_vector
from ..plotting import COLORS, current_style, insertion_index, style_params
from ._canvas import ipympl_active, make_canvas, resize_agg
from ._html import readout_name_html
from ._layout import FIT_SCRIPT, fit_size, layout_key, style_block, view_limits

__all__ = ["Explorer", "Frame", "MODES", "DRAG_NOTICE", "format_value"]

MODES = ("auto", "widget", "inline", "agg")

DRAG_NOTICE = (
    "Dragging points needs the interactive backend: run <code>%matplotlib widget</code> "
    "(ipympl) in a cell before making explorers. Sliders work here."
)

#: Coordinates beyond this magnitude are refused: curvature needs |c'|³ and matplotlib's
#: transforms multiply coordinates, which must not overflow.
_MAX_COORDINATE = 1e100

_inline_notice_shown = False


@dataclass
class Frame:
    """One state of an explorer, computed once: the only input of :meth:`Explorer.apply`.

    Attributes
    ----------
    curve : Curve or None
        The core curve the state draws (``explorer.curve``).
    data : dict of str to array-like
        Every array that reaches an artist (checked finite before any artist is touched).
    extent : ndarray, shape ``(m, 2)``
        The points the first axes must show.
    readouts : dict of str to object
        The numbers the lesson talks about, shown under the figure.
    warnings : list of str
        Messages for the status line.
    params : dict
        The parameters of the state (set by :class:`Explorer`).
    points : ndarray, shape ``(n, 2)``
        The points of the state (set by :class:`Explorer`).
    """

    curve: object
    data: dict[str, object]
    extent: np.ndarray
    readouts: dict[str, object]
    warnings: list[str] = field(default_factory=list)
    params: dict[str, object] = field(default_factory=dict)
    points: np.ndarray | None = None


def _iter_arrays(name: str, value):
    if isinstance(value, dict):
        for key, item in value.items():
            yield from _iter_arrays(key, item)
    elif isinstance(value, list | tuple):
        for item in value:
            yield from _iter_arrays(name, item)
    elif value is not None:
        yield name, np.asarray(value, dtype=float)


def _check_frame(frame: Frame) -> None:
    for name, array in _iter_arrays("data", frame.data):
        if not np.isfinite(array).all():
            raise ValueError(
                f"the figure's {name} came out not finite (an overflow or a division by "
                "almost zero while evaluating the curve); try other points or parameters"
            )
    largest = float(np.abs(frame.extent).max())
    if largest > _MAX_COORDINATE:
        raise ValueError(
            f"coordinates up to {largest:.3g} are too large to draw (at most "
            f"{_MAX_COORDINATE:.0e}); move the points closer to the origin"
        )


def _as_flag(value, name: str) -> bool:
    if not isinstance(value, bool | np.bool_):
        raise TypeError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def format_value(value) -> str:
    """A readout as text: numbers to 4 significant digits, vectors as ``(x, y)``."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool | np.bool_):
        return str(bool(value))
    if isinstance(value, int | np.integer):
        return str(int(value))
    array = np.asarray(value, dtype=float)
    if array.ndim == 0:
        number = float(array) + 0.0  # + 0.0 turns -0.0 into 0.0
        return f"{number:.4g}" if math.isfinite(number) else str(number)
    finite = np.abs(array[np.isfinite(array)])
    if finite.size:  # rounding noise (1e-15 next to 5.3) reads as 0, as it is
        array = np.where(np.abs(array) <= 1e-12 * finite.max(), 0.0, array)
    if array.ndim == 1:
        return "(" + ", ".join(format_value(x) for x in array) + ")"
    return "[" + ", ".join(format_value(row) for row in array) + "]"


class Explorer:
    """A live figure whose points can be dragged and whose parameters have controls.

    Subclasses declare ``parameters`` (:class:`Slider`, :class:`Choice`,
    :class:`Toggle`) and implement the hooks listed in the module docstring: ``build``,
    ``compute`` and ``apply`` always, the others where the figure needs them.

    The interface for tests and scripted demos is the same on every explorer:
    ``figure``, ``points``, ``params``, ``frame``, ``set(**params)``, ``move_point(i, xy)``,
    ``add_point(xy)``, ``remove_point(i)``, ``reset()``, ``readouts``, ``status``.

    Parameters
    ----------
    points : array-like, shape ``(n, 2)``
    editable : bool
        Clicking empty space in the first axes adds a point, shift-clicking a point
        removes it (within the explorer's ``min_points`` … ``max_points``).
    mode : {"auto", "widget", "inline", "agg"}
        See the module docstring; "auto" picks "widget" under ipympl, else "inline".
    style : {"notebook", "projector"}, "current" or None
        The figure's style; the default "current" is the one chosen with
        ``splinelab.plotting.use_style`` ("notebook" until then); None keeps the current
        rcParams as they are.
    pick_radius : float
        How close (in screen pixels, > 0) the mouse must come to a point to grab it.
    blit : bool
        Draw a frame in which only the moving artists changed (a drag, most sliders, a
        Play) over a kept background instead of drawing the whole figure.
    **params
        Initial values of the explorer's parameters.

    Raises
    ------
    TypeError
        ``editable`` or ``blit`` not a bool, an unknown parameter.
    ValueError
        Bad points, ``pick_radius`` not positive, a parameter out of its range.
    """

    parameters: tuple = ()
    min_points: int = 2
    max_points: int = 16
    figsize: tuple = (9.0, 4.5)
    #: The name of the slider (values in [0, 1]) a Play button animates, or None.
    play_parameter: str | None = None
    play_steps: int = 1000
    play_stride: int = 2
    play_interval: int = 16  # ms
    play_label: str = "play"
    #: Show the frame's readouts as a table under the figure.
    show_readouts: bool = True

    def __init__(
        self,
        points,
        *,
        editable: bool = True,
        mode: str = "auto",
        style: str | None = "current",
        pick_radius: float = 12.0,
        blit: bool = True,
        **params,
    ):
        self.editable = _as_flag(editable, "editable")
        self.blit = _as_flag(blit, "blit")
        radius = as_real(pick_radius, "pick_radius")
        if not (math.isfinite(radius) and radius > 0.0):
            raise ValueError(
                f"pick_radius must be a positive number of pixels, got {pick_radius!r}"
            )
        self.pick_radius = radius
        mode = as_choice(mode, "mode", MODES)
        if mode == "auto":
            mode = "widget" if ipympl_active() else "inline"
        self.mode = mode
        defaults = self._defaults_with(params)
        points = self._validate_points(points, self.minimum_points(defaults), self.needs(defaults))
        points = np.array(self.prepare(points, defaults), dtype=float)
        self._initial_points = points.copy()
        self._initial_params = defaults
        self._points = points
        self._params = dict(defaults)
        self.status = ""
        self.error: Exception | None = None
        self._drag_index: int | None = None
        self._hover_index: int | None = None
        self._pointer: tuple | None = None  # where the mouse is over the canvas (pixels)
        self._syncing = False
        self._pending_params: dict | None = None
        self._pending_move: tuple | None = None
        self._in_frame = False
        self._readouts_due: str | None = None

        frame = self._compute(self._points, self._params)
        _check_frame(frame)  # a bad initial configuration is the caller's error: raise
        self._frame = frame  # what build() draws first
        if style == "current":
            style = current_style()
        self.style = style
        with mpl.rc_context(style_params(style) if style else {}):
            # Laid out by hand (see _layout_if_needed): a constrained layout on every draw
            # would cost more than the draw itself, for positions that rarely change.
            self.figure = Figure(figsize=self.figsize, layout="none")
            self._layout = ConstrainedLayoutEngine()
            self.canvas = make_canvas(self.figure, self.mode)
            self.build(self.figure)
            self._drag_ax = self.figure.axes[0]  # the axes of the current (or last) press
            # one highlight in every axes the points can be grabbed in: the same point lit
            self._highlights = [
                ax.plot(
                    [], [], "o", ms=float(mpl.rcParams["lines.markersize"]) * 2.0, mfc="none",
                    mec=COLORS["highlight"], mew=3.0, zorder=7, visible=False, clip_on=False,
                )[0]
                for ax in self.drag_axes()
            ]  # fmt: skip
            self._highlight = self._highlights[0]
            # not clipped: a point dragged past the axes (the page keeps sending the
            # pointer's moves, see _layout) shows where it is until the release refits
        self._make_widgets()
        self.apply(frame)
        self.fit_view(frame.extent)
        self._relayout()  # one layout pass, the costly part of making a figure
        for _ in range(3):  # the same view for the box the layout settled on, until stable:
            if not self.fit_view(frame.extent):
                break
            self._relayout()  # new limits, new tick labels (e.g. a minus sign): room for them
        self._layout_key = layout_key(self.figure)
        self._layout_limits = view_limits(self.figure)
        self._readout_html.value = self._readouts_html(frame.readouts)
        self._set_status(" ".join(frame.warnings))
        canvas = self.canvas
        canvas.set_moving(self._moving_artists())
        canvas.on_frame(self._on_frame)
        canvas.on_shown(self._show_readouts)
        # a new size (the output area's width): lay out again, or tick labels laid out
        # for the first size are cut off at the edges
        canvas.mpl_connect("resize_event", self._on_resize)
        for name in ("button_press_event", "motion_notify_event", "button_release_event"):
            canvas.mpl_connect(name, self._on_mouse)
        canvas.mpl_connect("figure_leave_event", self._on_leave)
        self._request_frame()

    # ----------------------------------------------------------------- hooks
    def build(self, figure: Figure) -> None:  # pragma: no cover - abstract
        """Make the axes and ``self.drawings`` for the first state, ``self.frame``."""
        raise NotImplementedError

    def compute(self, points: np.ndarray, params: dict) -> Frame:  # pragma: no cover
        """The state of ``points`` and ``params``, with the core; touch no artist.

        An exception here (or a frame that is not finite) leaves the figure as it was
        and is shown in the status line.
        """
        raise NotImplementedError

    def apply(self, frame: Frame) -> None:  # pragma: no cover - abstract
        """Move the artists to ``frame``, the only input (``frame.params``, ``.points``)."""
        raise NotImplementedError

    def resolve(self, points: np.ndarray, params: dict) -> tuple[np.ndarray, dict]:
        """The state a change asks for: ``(points, params)`` from the ones given.

        Called before ``prepare`` and ``compute`` with the points and parameters a
        change asks for, while ``self.points`` and ``self.params`` still hold the current
        state; a change of one may bring a change of the other (the controls follow).
        By default both are kept as they are.
        """
        return points, params

    def committed(self, frame: Frame) -> None:
        """A state was accepted: ``frame`` is now ``self.frame`` (nothing by default)."""

    def drag_started(self, i: int) -> None:
        """The mouse took point ``i``; ``self.frame`` is the state before the drag."""

    def removal_message(self, i: int, params: dict) -> str | None:
        """Why point ``i`` may not be removed (shown in the status line), or None."""
        return None

    def prepare(self, points: np.ndarray, params: dict) -> np.ndarray:
        """The points of the state ``params`` shows, from the points asked for.

        Where a point is set by a constraint (a mirrored handle, samples of a function
        at ``n`` nodes), put it there; by default the points are kept as they are.
        """
        return points

    def fixed_indices(self, params: dict) -> tuple:
        """Indices of the points the mouse may not grab (drawn, set by the explorer)."""
        return ()

    def locked_message(self, i: int, params: dict) -> str:
        """What the status line says when point ``i``, a fixed one, is clicked."""
        return "This point is set by the figure and cannot be dragged."

    def minimum_points(self, params: dict) -> int:
        """The fewest points the curve needs with these parameters."""
        return self.min_points

    def needs(self, params: dict) -> str:
        """Who needs the minimum, for messages: e.g. "CardinalExplorer with ends='control'"."""
        return type(self).__name__

    def insertion_index(self, points: np.ndarray, xy: np.ndarray) -> int:
        """Where a clicked point ``xy`` goes: by default where it lengthens the polygon least."""
        return insertion_index(points, xy)

    def drag_axes(self) -> tuple:
        """The axes in which the points can be grabbed and dragged (``figure.axes[0]``
        by default). Each must show the points in its own data coordinates, as they are:
        a press in any of them grabs the nearest free point, and the drag follows the
        mouse in that axes."""
        return (self.figure.axes[0],)

    def fit_view(self, extent: np.ndarray) -> bool:
        """Limits of the first axes that show ``extent`` at equal scale; True if changed."""
        from ..plotting import fit_equal

        return fit_equal(self.figure.axes[0], extent, self.figure.get_size_inches())

    def play_artists(self) -> list:
        """The artists a change of ``play_parameter`` alone moves (for the record: every
        moving artist is drawn over the background anyway)."""
        return []

    # ----------------------------------------------------------------- construction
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

    def _validate_points(self, points, minimum: int, needs: str) -> np.ndarray:
        name = type(self).__name__
        points = as_points(points, minimum=minimum, needs=needs)
        if points.shape[1] != 2:
            raise ValueError(
                f"points must be 2-D, shape (n, 2), to be drawn and dragged, "
                f"got shape {points.shape}"
            )
        if points.shape[0] > self.max_points:
            raise ValueError(
                f"{name} takes at most {self.max_points} points, got {points.shape[0]}"
            )
        return points.copy()

    def _make_widgets(self) -> None:
        global _inline_notice_shown
        self.controls = {p.name: p.make_widget(self._params[p.name]) for p in self.parameters}
        for name, control in self.controls.items():
            control.observe(self._control_observer(name), names="value")
        self._readout_html = ipywidgets.HTML()
        self._readout_html.add_class("splinelab-readouts")
        self._status_html = ipywidgets.HTML()
        self._status_html.add_class("splinelab-status")
        self._notice_html = ipywidgets.HTML()
        if self.mode == "widget":
            view = self.canvas
            view.layout.max_width = "100%"
        else:
            view = ipywidgets.Image(format="png", layout={"max_width": "100%"})
            if self.mode == "inline" and not _inline_notice_shown:
                _inline_notice_shown = True
                self._notice_html.value = f"<i>{DRAG_NOTICE}</i>"
        self._image = view if self.mode != "widget" else None
        # The output area's width, reported by a few lines of script in the page (see
        # splinelab.widgets._layout): the figure follows it.
        self._size_probe = ipywidgets.Text(layout={"display": "none"})
        self._size_probe.add_class("splinelab-size")
        self._size_probe.observe(self._on_size, names="value")
        self._fit_html = ipywidgets.HTML(style_block(self.style) + FIT_SCRIPT)
        self._fit_html.add_class("splinelab-fit")
        bar = ipywidgets.HBox(list(self.controls.values()), layout={"flex_flow": "row wrap"})
        bar.add_class("splinelab-controls")
        self.widget = ipywidgets.VBox(
            [
                bar,
                view,
                self._readout_html,
                self._status_html,
                self._notice_html,
                self._size_probe,
                self._fit_html,
            ],
            layout={"width": "100%", "max_width": "100%"},
        )
        self.widget.add_class("splinelab-explorer")
        if self.style == "projector":
            self.widget.add_class("splinelab-projector")
        if self.play_parameter is not None:
            self._add_play()

    def _add_play(self) -> None:
        """A Play button in front of the controls, driving the ``play_parameter`` slider.

        It counts ``0 … play_steps`` in strides of ``play_stride`` every ``play_interval``
        ms and sets the slider to ``value / play_steps``; moving the slider by hand moves
        the button's position too.
        """
        steps = self.play_steps
        control = self.controls[self.play_parameter]
        self.play = ipywidgets.Play(
            value=round(self._params[self.play_parameter] * steps),
            min=0,
            max=steps,
            step=self.play_stride,
            interval=self.play_interval,
            repeat=True,
            description=self.play_label,
        )
        syncing = [False]

        def from_play(change):
            if not syncing[0]:
                value = change.new / steps
                if abs(control.value - value) > 1e-12:
                    control.value = value  # the slider's observer draws the frame

        def to_play(change):
            syncing[0] = True
            try:
                self.play.value = round(change.new * steps)
            finally:
                syncing[0] = False

        self.play.observe(from_play, names="value")
        control.observe(to_play, names="value")
        self.add_controls(self.play, first=True)

    def add_controls(self, *widgets, first: bool = False) -> None:
        """Put more widgets in the explorer's row of controls (at its start if ``first``)."""
        bar = self.widget.children[0]
        bar.children = (*widgets, *bar.children) if first else (*bar.children, *widgets)

    # ----------------------------------------------------------------- public interface
    @property
    def points(self) -> np.ndarray:
        """The current points (a copy), shape ``(n, 2)``."""
        return self._points.copy()

    @property
    def params(self) -> dict:
        """The current parameter values."""
        return dict(self._params)

    @property
    def frame(self) -> Frame:
        """The state now drawn."""
        return self._frame

    @property
    def curve(self):
        """The core curve now drawn."""
        return self._frame.curve

    @property
    def readouts(self) -> dict:
        """The numbers the lesson talks about, for the current state."""
        return dict(self._frame.readouts)

    @property
    def dragging(self) -> bool:
        """Whether a point is being dragged (panels keep their limits then)."""
        return self._drag_index is not None

    # counters, for tests and benchmarks
    @property
    def draws(self) -> int:
        """Frames drawn in full (the background rendered again)."""
        return self.canvas.full_draws

    @property
    def blits(self) -> int:
        """Frames drawn over the kept background."""
        return self.canvas.blits

    def set(self, **params) -> None:
        """Change parameters, e.g. ``explorer.set(t=0.25, k=0.0)``.

        Unknown names and values outside a control's range raise; a configuration the
        curve cannot take (e.g. too few points for the chosen ends) is shown in the
        status line and the explorer keeps its previous state.
        """
        known = {p.name: p for p in self.parameters}
        for name in params:
            if name not in known:
                raise TypeError(
                    f"{type(self).__name__} has no parameter {name!r}; "
                    f"its parameters are {', '.join(sorted(known)) or 'none'}"
                )
        values = {name: known[name].validate(value) for name, value in params.items()}
        self._flush()
        self._update(self._points, {**self._params, **values}, fit=True)
        self._sync_controls()

    def move_point(self, i: int, xy) -> None:
        """Move point ``i`` to ``xy``, as a drag would (the view is refitted)."""
        i = self._point_index(i)
        xy = as_vector(xy, "xy", 2)
        self._flush()
        self._move(i, xy, fit=True)

    def add_point(self, xy, index: int | None = None) -> bool:
        """Insert a point at ``xy`` (by default where it lengthens the polygon least)."""
        xy = as_vector(xy, "xy", 2)
        self._flush()
        n = self._points.shape[0]
        if n >= self.max_points:
            self._set_status(
                f"This figure takes at most {self.max_points} points: shift-click a point to "
                "remove it first."
            )
            return False
        index = self.insertion_index(self._points, xy) if index is None else as_int(index, "index")
        if not 0 <= index <= n:
            raise ValueError(f"index must be in [0, {n}], got {index}")
        done = self._update(np.insert(self._points, index, xy, axis=0), self._params, fit=True)
        if done:  # the held and the highlighted point keep their identity
            self._drag_index = _shifted(self._drag_index, index, +1)
            self._hover_index = _shifted(self._hover_index, index, +1)
        return done

    def remove_point(self, i: int) -> bool:
        """Remove point ``i`` unless the curve would have too few points.

        Removing the point being dragged ends the drag.
        """
        i = self._point_index(i)
        self._flush()
        refused = self.removal_message(i, self._params)
        if refused:
            self._set_status(refused)
            return False
        minimum = self.minimum_points(self._params)
        if self._points.shape[0] <= minimum:
            self._set_status(f"Cannot remove a point: this figure needs at least {minimum} points.")
            return False
        if i == self._drag_index:
            self._end_drag()
        done = self._update(np.delete(self._points, i, axis=0), self._params, fit=True)
        if done:
            self._drag_index = _shifted(self._drag_index, i + 1, -1)
            self._hover_index = None if self._hover_index == i else self._hover_index
            self._hover_index = _shifted(self._hover_index, i + 1, -1)
            self._place_highlight()
        return done

    def reset(self) -> None:
        """Back to the points and parameters the explorer was made with."""
        self._pending_params = self._pending_move = None
        self._end_drag()
        self._update(self._initial_points.copy(), dict(self._initial_params), fit=True)
        self._sync_controls()

    def to_png(self) -> bytes:
        """The figure as it is now, as PNG bytes."""
        buffer = io.BytesIO()
        self.figure.savefig(buffer, format="png", dpi="figure")
        return buffer.getvalue()

    def close(self) -> None:
        """Close the widgets (and the ipympl canvas)."""
        self.widget.close()
        for control in self.controls.values():
            control.close()
        if getattr(self, "play", None) is not None:
            self.play.close()
        if self.mode == "widget":
            self.canvas.close()

    def _repr_mimebundle_(self, include=None, exclude=None):
        self._flush()
        bundle = self.widget._repr_mimebundle_(include=include, exclude=exclude)
        # The PNG stays in the saved notebook: GitHub, nbviewer and HTML exports show it
        # where there is no widget front end. No text/html: nbval would compare it.
        png = base64.b64encode(self.to_png()).decode("ascii")
        bundle["image/png"] = png
        if self.mode == "widget":
            # a page that shows the saved widget state without a kernel (the offline HTML
            # edition) draws the canvas from its saved image, as ipympl's own display does
            self.canvas.keep_image(png)
        bundle["text/plain"] = repr(self)
        return bundle

    def __repr__(self) -> str:
        shown = ", ".join(f"{name}={value!r}" for name, value in self._params.items())
        return f"{type(self).__name__}({self._points.shape[0]} points, {shown})"

    # ----------------------------------------------------------------- state changes
    def _point_index(self, i) -> int:
        i = as_int(i, "i")
        n = self._points.shape[0]
        if not -n <= i < n:
            raise IndexError(f"point index i must be in [0, {n - 1}], got {i}")
        return i % n

    def _move(self, i: int, xy, *, fit: bool) -> bool:
        points = self._points.copy()
        points[i] = xy
        return self._update(points, self._params, fit=fit)

    def _update(self, points: np.ndarray, params: dict, *, fit: bool) -> bool:
        """Prepare, compute, check, then apply and ask for a frame; on any failure keep
        the last good state (and say why in the status line)."""
        try:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                asked = params
                points, params = self.resolve(np.array(points, dtype=float), dict(params))
                points = np.array(self.prepare(np.array(points, dtype=float), params), float)
                frame = self._compute(points, params)
                _check_frame(frame)
                self._apply_frame(frame, fit=fit)
        except Exception as exc:  # shown in the status line, never lost in a log
            self._report(exc)
            return False
        frame.warnings.extend(f"Warning: {w.message}" for w in caught)
        self._points, self._params, self._frame = points, params, frame
        self.error = None
        self.committed(frame)
        if params != asked:  # the state took other parameters than asked: controls follow
            self._sync_controls()
        if not self.dragging:  # the ring marks the point under the mouse, if any is now
            self._hover_index = self._hit_at(self._pointer)
        self._place_highlight()
        self._set_status(" ".join(frame.warnings))
        if not self._in_frame:
            self._request_frame()
        return True

    def _compute(self, points: np.ndarray, params: dict) -> Frame:
        """``compute``, with its warnings caught for the status line instead of the log."""
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            frame = self.compute(points, params)
        frame.params = dict(params)
        frame.points = points
        frame.warnings = [*frame.warnings, *(f"Warning: {w.message}" for w in caught)]
        return frame

    def _apply_frame(self, frame: Frame, *, fit: bool) -> None:
        try:
            self.apply(frame)
            if fit and not self._view_holds(frame.extent):
                self.fit_view(frame.extent)
            self._layout_if_needed(frame.extent)
        except Exception:
            if getattr(self, "_frame", None) is not None:
                self.apply(self._frame)  # put the last good state back
            raise
        # shown once the figure shows the frame (the canvas's shown hook), never before
        self._readouts_due = self._readouts_html(frame.readouts)
        moving = self._moving_artists()
        if set(moving) != set(self.canvas.moving):  # new artists of a drawing: they move too
            self.canvas.set_moving(moving)

    #: The view is kept while the extent fills at least this share of it (in its larger
    #: direction): a slider that bends the curve a little moves the curve, not the axes.
    VIEW_HOLDS = 0.6

    def _view_holds(self, extent) -> bool:
        """Whether the first axes still show ``extent`` well enough to keep their limits."""
        ax = self.figure.axes[0]
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        low, high = extent.min(axis=0), extent.max(axis=0)
        if low[0] < x0 or high[0] > x1 or low[1] < y0 or high[1] > y1:
            return False
        share = max((high[0] - low[0]) / (x1 - x0), (high[1] - low[1]) / (y1 - y0))
        return bool(share >= self.VIEW_HOLDS)

    def _layout_if_needed(self, extent) -> None:
        """Lay the figure out again only if the size or the tick labels' extent changed."""
        limits = view_limits(self.figure)
        if limits == self._layout_limits:  # same limits, same tick labels: nothing to do
            return
        key = layout_key(self.figure)
        if key == self._layout_key:
            self._layout_limits = limits
            return
        self._relayout()
        if not self.dragging:
            self.fit_view(extent)
        self._layout_key = layout_key(self.figure)
        self._layout_limits = view_limits(self.figure)

    def _relayout(self) -> None:
        """Place the axes with a constrained layout, once (tick labels may have changed)."""
        self._layout.execute(self.figure)

    def _flush(self) -> None:
        """Apply input still waiting for its frame now (before a scripted change)."""
        if self._pending_params is not None or self._pending_move is not None:
            self._on_frame()
            self._request_frame()

    def _on_frame(self) -> None:
        """The canvas's frame hook: bring the figure to the newest input (latest wins)."""
        params, move = self._pending_params, self._pending_move
        self._pending_params = self._pending_move = None
        if params is None and move is None:
            return
        points = self._points
        if move is not None:
            points = points.copy()
            points[move[0]] = move[1]
        self._in_frame = True
        try:
            self._update(points, self._params if params is None else params, fit=move is None)
            if params is not None:
                self._sync_controls()
        finally:
            self._in_frame = False

    def _report(self, exc: Exception) -> None:
        self.error = exc
        self._set_status(
            f"{type(exc).__name__}: {exc}. The figure shows the last valid state.", error=True
        )
        self._sync_controls()

    def _set_status(self, text: str, *, error: bool = False) -> None:
        self.status = text
        color = "#D55E00" if error else "#555555"
        self._status_html.value = (
            f'<span style="color: {color}">{escape(text)}</span>' if text else ""
        )

    def _readouts_html(self, readouts: dict) -> str:
        if not self.show_readouts:
            return ""
        rows = "".join(
            f'<tr><th style="text-align: left; padding-right: 1em">{readout_name_html(name)}</th>'
            f'<td data-readout="{escape(name)}"><code>{escape(format_value(value))}</code>'
            "</td></tr>"
            for name, value in readouts.items()
        )
        return f"<table>{rows}</table>"

    def _sync_controls(self) -> None:
        self._syncing = True
        try:
            for name, control in self.controls.items():
                if control.value != self._params[name]:
                    control.value = self._params[name]
        finally:
            self._syncing = False

    def _control_observer(self, name: str):
        parameter = next(p for p in self.parameters if p.name == name)

        def observe(change):
            if self._syncing:
                return
            try:
                value = parameter.validate(change.new)
            except Exception as exc:
                self._report(exc)
                return
            if self.mode == "widget":  # drawn when the browser asks for the next frame
                base = self._params if self._pending_params is None else self._pending_params
                self._pending_params = {**base, name: value}
                self.canvas.request_frame()
            else:
                self._update(self._points, {**self._params, name: value}, fit=True)

        return observe

    # ----------------------------------------------------------------- drawing
    def _moving_artists(self) -> list:
        """Every artist an update can move: drawn over the kept background."""
        artists = list(self._highlights)
        for drawing in self.drawings.values():
            artists.extend(drawing.artists)
        artists.extend(getattr(self, "extra_artists", ()))
        artists.extend(self.play_artists())
        return artists

    def _request_frame(self, *, force: bool = False) -> None:
        if not self.blit:
            self.canvas.invalidate()
        if self.mode == "inline":
            self._image.value = self.to_png()
            self._show_readouts()
        else:
            self.canvas.request_frame(force=force)

    def _show_readouts(self) -> None:
        """The readouts of the state the figure now shows (after its frame was sent)."""
        html, self._readouts_due = self._readouts_due, None
        if html is not None:
            self._readout_html.value = html

    def _on_size(self, change) -> None:
        """The output area's width (and the height left on screen) as reported by the page."""
        try:
            width, height = (float(x) for x in str(change.new).split())
        except ValueError:
            return
        size = fit_size(self.figsize, width, height)
        current = self.figure.bbox.size / (getattr(self.canvas, "device_pixel_ratio", 1) or 1)
        if size is None or np.allclose(size, current, atol=2.0):
            return
        if self.mode == "widget":
            self.canvas.resize_css(*size)
        else:
            resize_agg(self.canvas, *size)

    def _on_resize(self, event) -> None:
        try:
            self._relayout()
            self.fit_view(self._frame.extent)
            self._relayout()
            self._layout_key = layout_key(self.figure)
            self._layout_limits = view_limits(self.figure)
            self.canvas.invalidate()
            self._request_frame(force=True)
        except Exception as exc:  # a failing handler must not go silent in the log
            self._report(exc)

    # ----------------------------------------------------------------- mouse
    def _pixel_radius(self) -> float:
        ratio = getattr(self.canvas, "device_pixel_ratio", 1.0) or 1.0
        return self.pick_radius * float(ratio)

    def _event_axes(self, event):
        """The drag axes of ``event`` (where the mouse is, else the one of the drag)."""
        return event.inaxes if event.inaxes in self.drag_axes() else self._drag_ax

    def _distances(self, event) -> np.ndarray | None:
        if event.x is None or event.y is None:
            return None
        screen = self._event_axes(event).transData.transform(self._points)
        return np.hypot(screen[:, 0] - event.x, screen[:, 1] - event.y)

    def _hit_at(self, pointer: tuple | None) -> int | None:
        """The free point within the pick radius of ``pointer`` (pixels), or None."""
        if pointer is None:
            return None
        x, y = pointer
        ax = next((a for a in self.drag_axes() if a.bbox.contains(x, y)), None)
        return None if ax is None else self._hit(_Pointer(x, y, ax))

    def _hit(self, event) -> int | None:
        """Index of the free point nearest the mouse within the pick radius, or None."""
        distance = self._distances(event)
        if distance is None:
            return None
        fixed = list(self.fixed_indices(self._params))
        distance[fixed] = np.inf
        i = int(np.argmin(distance))
        return i if distance[i] <= self._pixel_radius() else None

    def _locked_hit(self, event) -> int | None:
        """The fixed point a click lands on (no free point as close), or None."""
        fixed = list(self.fixed_indices(self._params))
        distance = self._distances(event)
        if not fixed or distance is None or self._hit(event) is not None:
            return None
        i = int(np.argmin(distance[fixed]))
        return int(fixed[i]) if distance[fixed][i] <= self._pixel_radius() else None

    def _event_xy(self, event) -> np.ndarray:
        ax = self._drag_ax
        if event.inaxes is ax and event.xdata is not None:
            return np.array([event.xdata, event.ydata], dtype=float)
        return ax.transData.inverted().transform((event.x, event.y))

    def _navigating(self) -> bool:
        toolbar = getattr(self.canvas, "toolbar", None)
        return bool(getattr(toolbar, "mode", "")) or self.canvas.widgetlock.locked()

    def _on_mouse(self, event) -> None:
        self._pointer = None if event.x is None else (event.x, event.y)
        try:
            if event.name == "button_press_event":
                self._on_press(event)
            elif event.name == "motion_notify_event":
                self._on_motion(event)
            else:
                self._end_drag()
        except Exception as exc:  # a failing handler must not go silent in the log
            self._report(exc)

    def _on_press(self, event) -> None:
        if event.inaxes not in self.drag_axes() or self._navigating():
            return
        if event.button != MouseButton.LEFT:
            return
        self._flush()
        self._drag_ax = event.inaxes
        locked = self._locked_hit(event)
        if locked is not None:  # a click on a fixed point: say why nothing moves
            self._set_status(self.locked_message(locked, self._params))
            return
        shift = "shift" in (getattr(event, "modifiers", None) or ()) or (
            event.key or ""
        ).startswith("shift")
        i = self._hit(event)
        if shift:
            if self.editable and i is not None:
                self._set_hover(None)
                self.remove_point(i)
        elif i is not None:
            self._drag_index = i
            self._hover_index = i
            self.drag_started(i)
            self._place_highlight()
            self._request_frame()
        elif self.editable:
            self.add_point(self._event_xy(event))

    def _on_motion(self, event) -> None:
        buttons = getattr(event, "buttons", None)  # pressed buttons, where the backend says
        if self._drag_index is not None and buttons is not None and MouseButton.LEFT not in buttons:
            # the button was released outside the figure, where no release event reached us
            self._end_drag()
            return
        if self._drag_index is not None:
            self._hover_index = self._drag_index
            xy = self._event_xy(event)
            if self.mode == "widget":  # drawn when the browser asks for the next frame
                self._pending_move = (self._drag_index, xy)
                self.canvas.request_frame()
            else:
                self._move(self._drag_index, xy, fit=False)
        elif event.inaxes in self.drag_axes() and not self._navigating():
            self._set_hover(self._hit(event))
        else:
            self._set_hover(None)

    def _on_leave(self, event) -> None:
        # The page captures the pointer for a drag (see _layout): it keeps sending moves
        # from outside the canvas and the release, and no leave until then. Where it does
        # not, a drag that leaves the figure ends there, refitted as on a release.
        self._pointer = None
        try:
            self._end_drag()
        except Exception as exc:  # a failing handler must not go silent in the log
            self._report(exc)
        self._set_hover(None)

    def _end_drag(self) -> None:
        if self._drag_index is None:
            return
        self._flush()
        self._drag_index = None
        self.apply(self._frame)  # panels refit their limits now that the drag is over
        ax = self.figure.axes[0]
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        low, high = self._frame.extent.min(axis=0), self._frame.extent.max(axis=0)
        if low[0] < x0 or high[0] > x1 or low[1] < y0 or high[1] > y1:
            self.fit_view(self._frame.extent)
        self._layout_if_needed(self._frame.extent)
        self._request_frame(force=True)  # the final position is always drawn

    def _place_highlight(self) -> None:
        i = self._hover_index
        if i is not None and i >= self._points.shape[0]:
            i = self._hover_index = None
        for highlight in self._highlights:
            if i is None:
                highlight.set_visible(False)
            else:
                highlight.set_data([self._points[i, 0]], [self._points[i, 1]])
                highlight.set_visible(True)

    def _set_hover(self, i: int | None) -> None:
        if i != self._hover_index:
            self._hover_index = i
            self._place_highlight()
            self._request_frame()


@dataclass
class _Pointer:
    """Where the mouse is, in pixels, and the drag axes it is in: what hit tests read of
    an event."""

    x: float
    y: float
    inaxes: Any = None


def _shifted(index: int | None, start: int, by: int) -> int | None:
    """``index`` after inserting (``by`` = +1) or removing (-1) a point at ``start``."""
    if index is None or index < start:
        return index
    return index + by
