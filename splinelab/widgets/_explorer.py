"""``Explorer``: a persistent figure, its controls, draggable points and readouts.

The building block of every interactive figure in the lessons. One figure is made once
and kept; every change (a slider, a dragged point) recomputes the curve with the core,
moves the existing artists with ``set_data`` and asks for one redraw. Mouse handling uses
matplotlib's own event API (``mpl_connect``), so the same code runs on ipympl's canvas in
the browser and on an Agg canvas in tests, where events are synthesized.

Three ways to show the figure (``mode``):

``"widget"``
    ipympl's canvas (``%matplotlib widget``): points can be dragged. Redraws go through
    ``canvas.draw_idle()``, and while one is pending further requests are coalesced, so a
    burst of motion events queues at most one redraw.
``"inline"``
    any other backend: the figure is rendered to a PNG shown in an ``ipywidgets.Image``
    after every change; sliders work, dragging needs ``%matplotlib widget`` (said once).
``"agg"``
    a plain Agg canvas drawn after every change, for scripts, tests and benchmarks.

Whatever the mode, displaying an explorer also leaves a PNG of its figure in the cell's
output, which is what GitHub, nbviewer and an HTML export show.
"""

from __future__ import annotations

import base64
import io
import itertools
import math
import time
import warnings
from dataclasses import dataclass, field
from html import escape

import ipywidgets
import matplotlib as mpl
import numpy as np
from matplotlib.backend_bases import MouseButton
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.layout_engine import ConstrainedLayoutEngine

from .._validation import as_choice, as_int, as_points, as_real, as_vector
from ..plotting import COLORS, current_style, style_params
from ._html import readout_name_html

__all__ = ["Explorer", "Frame", "MODES", "DRAG_NOTICE"]

MODES = ("auto", "widget", "inline", "agg")

DRAG_NOTICE = (
    "Dragging points needs the interactive backend: run <code>%matplotlib widget</code> "
    "(ipympl) in a cell before making explorers. Sliders work here."
)

#: A pending redraw older than this is assumed lost (e.g. the view was closed) and is
#: requested again, so a figure can never freeze waiting for a draw that never comes.
_STALE_REDRAW_SECONDS = 0.5
#: Coordinates beyond this magnitude are refused: curvature needs |c'|³ and matplotlib's
#: transforms multiply coordinates, which must not overflow.
_MAX_COORDINATE = 1e100

_inline_notice_shown = False
_figure_numbers = itertools.count(1)
_canvas_class = None


def _explorer_canvas():
    """ipympl's canvas, whose draw (asked for by the front end) blits during a drag."""
    global _canvas_class
    if _canvas_class is None:
        from ipympl.backend_nbagg import Canvas

        class ExplorerCanvas(Canvas):
            def __init__(self, figure, *, explorer):
                super().__init__(figure)
                self._explorer = explorer

            def draw(self):
                explorer = self._explorer
                if explorer._background is not None:
                    explorer._blit()
                else:
                    super().draw()

        _canvas_class = ExplorerCanvas
    return _canvas_class


def _ipympl_active() -> bool:
    backend = mpl.get_backend().lower()
    return "ipympl" in backend or backend in {"widget", "nbagg.ipympl"}


@dataclass
class Frame:
    """What one state of an explorer draws.

    ``data`` holds every array that reaches an artist (checked finite before any artist
    is touched), ``extent`` the points the first axes must show, ``readouts`` the numbers
    the lesson talks about, ``warnings`` messages for the status line.
    """

    curve: object
    data: dict
    extent: np.ndarray
    readouts: dict
    warnings: list = field(default_factory=list)
    params: dict = field(default_factory=dict)  # set by Explorer: the state being drawn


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
    :class:`Toggle`) and implement three hooks:

    * ``build(figure)``: make the axes (the draggable points live in ``figure.axes[0]``)
      and the drawings (a dict ``self.drawings``) for the first frame, ``self._frame``;
    * ``compute(points, params) -> Frame``: the new state with the core, touching no
      artist (an exception here leaves the figure as it was);
    * ``apply(frame)``: move the artists to the frame.

    The interface for tests and scripted demos is the same on every explorer:
    ``figure``, ``points``, ``params``, ``set(**params)``, ``move_point(i, xy)``,
    ``add_point(xy)``, ``remove_point(i)``, ``reset()``, ``readouts``, ``status``.

    Parameters
    ----------
    points : array-like, shape ``(n, 2)``
    editable : bool
        Clicking empty space in the first axes adds a point, shift-clicking a point
        removes it (within ``min_points`` … ``max_points``).
    mode : {"auto", "widget", "inline", "agg"}
        See the module docstring; "auto" picks "widget" under ipympl, else "inline".
    style : {"notebook", "projector"}, "current" or None
        The figure's style; the default "current" is the one chosen with
        ``splinelab.plotting.use_style`` ("notebook" until then); None keeps the current
        rcParams as they are.
    pick_radius : float
        How close (in screen pixels) the mouse must come to a point to grab it.
    blit : bool
        During a drag (and a Play, in the explorers that have one), redraw only the moving
        artists over a saved background (axes, ticks and labels stay still) instead of
        the whole figure.
    **params
        Initial values of the explorer's parameters.
    """

    parameters: tuple = ()
    min_points: int = 2
    max_points: int = 16
    figsize: tuple = (9.0, 4.5)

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
        defaults = self._defaults_with(params)
        points = self._validate_points(points, self._minimum(defaults), self._needs(defaults))
        self._initial_points = points.copy()
        self._initial_params = defaults
        self._points = points
        self._params = dict(self._initial_params)
        self.editable = bool(editable)
        self.pick_radius = as_real(pick_radius, "pick_radius")
        self.blit = bool(blit)
        mode = as_choice(mode, "mode", MODES)
        if mode == "auto":
            mode = "widget" if _ipympl_active() else "inline"
        self.mode = mode
        self.status = ""
        self.error: Exception | None = None
        self.redraw_requests = 0
        self.redraws_coalesced = 0
        self.draws = 0
        self.blits = 0  # frames drawn over a kept background
        self.blit_backgrounds = 0  # backgrounds rendered for them
        self._redraw_pending = False
        self._pending_since = 0.0
        self._drag_index: int | None = None
        self._background = None  # the figure without its moving artists (a drag, a Play)
        self._blit_set = None  # None: every moving artist (a drag); else a callable of them
        self._hover_index: int | None = None
        self._syncing = False

        frame = self._compute(self._points, self._params)
        _check_frame(frame)  # a bad initial configuration is the caller's error: raise
        self._frame = frame  # what build() draws first
        if style == "current":
            style = current_style()
        with mpl.rc_context(style_params(style) if style else {}):
            # Laid out by hand (see _relayout): a constrained layout on every draw would
            # double the cost of each frame for positions that rarely change.
            self.figure = Figure(figsize=self.figsize, layout="none")
            self._layout = ConstrainedLayoutEngine()
            self._make_canvas()
            self.build(self.figure)
            ax = self.figure.axes[0]
            (self._highlight,) = ax.plot(
                [], [], "o", ms=float(mpl.rcParams["lines.markersize"]) * 2.0, mfc="none",
                mec=COLORS["highlight"], mew=3.0, zorder=7, visible=False,
            )  # fmt: skip
        self._make_widgets()
        self.apply(frame)
        self._fit_view(frame.extent)
        self._relayout()  # one layout pass, the costly part of making a figure
        for _ in range(3):  # the same view for the box the layout settled on, until stable:
            if not self._fit_view(frame.extent):
                break
            self._relayout()  # new limits, new tick labels (e.g. a minus sign): room for them
        self._readout_html.value = self._readouts_html(frame.readouts)
        self._set_status(" ".join(frame.warnings))
        self.figure.canvas.mpl_connect("draw_event", self._on_draw)
        # ipympl resizes the figure to the width of the notebook: lay it out again then,
        # or tick labels laid out for the first size are cut off at the edges
        self.figure.canvas.mpl_connect("resize_event", self._on_resize)
        for name in ("button_press_event", "motion_notify_event", "button_release_event"):
            self.figure.canvas.mpl_connect(name, self._on_mouse)
        self.figure.canvas.mpl_connect("figure_leave_event", self._on_leave)
        for axes in self.figure.axes:  # new limits (a refit, the toolbar's zoom): new background
            axes.callbacks.connect("xlim_changed", self._on_limits)
            axes.callbacks.connect("ylim_changed", self._on_limits)
        self._render_now()

    # ----------------------------------------------------------------- subclass hooks
    def build(self, figure: Figure) -> None:  # pragma: no cover - abstract
        raise NotImplementedError

    def compute(self, points: np.ndarray, params: dict) -> Frame:  # pragma: no cover
        raise NotImplementedError

    def apply(self, frame: Frame) -> None:  # pragma: no cover - abstract
        raise NotImplementedError

    def _minimum(self, params: dict) -> int:
        """The fewest points the curve needs with these parameters."""
        return self.min_points

    def _needs(self, params: dict) -> str:
        """Who needs the minimum, for messages: e.g. "CardinalExplorer with ends='control'"."""
        return type(self).__name__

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

    def _make_canvas(self) -> None:
        if self.mode == "widget":
            from ipympl.backend_nbagg import FigureManager

            # The canvas is made by hand, not by pyplot: no global figure registry, and
            # nothing for pyplot to show a second time at the end of the cell.
            canvas = _explorer_canvas()(self.figure, explorer=self)
            manager = FigureManager(canvas, next(_figure_numbers))
            canvas.footer_visible = False
            canvas.resizable = False
            # ipympl draws its toolbar over the canvas (absolutely positioned, 3 px in from
            # the edge it is put on): at the top, in the strip of the header above the
            # figure, it covers nothing of it; always shown, so that nothing fades in
            canvas.header_visible = True
            manager.set_window_title("\u00a0")  # the header strip, empty: no "Figure 3"
            canvas.toolbar_position = "top"
            canvas.toolbar_visible = "visible"
        else:
            FigureCanvasAgg(self.figure)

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
            view = self.figure.canvas
        else:
            view = ipywidgets.Image(format="png")
            if self.mode == "inline" and not _inline_notice_shown:
                _inline_notice_shown = True
                self._notice_html.value = f"<i>{DRAG_NOTICE}</i>"
        self._image = view if self.mode != "widget" else None
        self.widget = ipywidgets.VBox(
            [
                ipywidgets.HBox(list(self.controls.values()), layout={"flex_flow": "row wrap"}),
                view,
                self._readout_html,
                self._status_html,
                self._notice_html,
            ]
        )
        self.widget.add_class("splinelab-explorer")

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
    def curve(self):
        """The core curve now drawn."""
        return self._frame.curve

    @property
    def readouts(self) -> dict:
        """The numbers the lesson talks about, for the current state."""
        return dict(self._frame.readouts)

    def readout_text(self, name: str) -> str:
        """A readout as the explorer prints it."""
        return format_value(self._frame.readouts[name])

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
        new = dict(self._params)
        new.update({name: known[name].validate(value) for name, value in params.items()})
        self._update(self._points, new, fit=True)
        self._sync_controls()

    def move_point(self, i: int, xy) -> None:
        """Move point ``i`` to ``xy``, as a drag would (the view is refitted)."""
        self._move(self._point_index(i), xy, fit=True)

    def add_point(self, xy, index: int | None = None) -> bool:
        """Insert a point at ``xy`` (by default where it lengthens the polygon least)."""
        xy = as_vector(xy, "xy", 2)
        n = self._points.shape[0]
        if n >= self.max_points:
            self._set_status(
                f"This figure takes at most {self.max_points} points: shift-click a point to "
                "remove it first."
            )
            return False
        index = self._insertion_index(xy) if index is None else as_int(index, "index")
        if not 0 <= index <= n:
            raise ValueError(f"index must be in [0, {n}], got {index}")
        return self._update(np.insert(self._points, index, xy, axis=0), self._params, fit=True)

    def remove_point(self, i: int) -> bool:
        """Remove point ``i`` unless the curve would have too few points."""
        i = self._point_index(i)
        minimum = self._minimum(self._params)
        if self._points.shape[0] <= minimum:
            self._set_status(f"Cannot remove a point: this figure needs at least {minimum} points.")
            return False
        return self._update(np.delete(self._points, i, axis=0), self._params, fit=True)

    def reset(self) -> None:
        """Back to the points and parameters the explorer was made with."""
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
        if self.mode == "widget":
            self.figure.canvas.close()

    def _repr_mimebundle_(self, include=None, exclude=None):
        bundle = self.widget._repr_mimebundle_(include=include, exclude=exclude)
        # The PNG stays in the saved notebook: GitHub, nbviewer and HTML exports show it
        # where there is no widget front end. No text/html: nbval would compare it.
        png = base64.b64encode(self.to_png()).decode("ascii")
        bundle["image/png"] = png
        if self.mode == "widget":
            # A page that shows the saved widget state without a kernel (the offline HTML
            # edition) draws the canvas from its saved image, as ipympl's own display does.
            canvas = self.figure.canvas
            ratio = getattr(canvas, "device_pixel_ratio", 1.0) or 1.0
            width, height = self.figure.bbox.size
            canvas._size = (width / ratio, height / ratio)
            canvas._data_url = f"data:image/png;base64,{png}"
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
        xy = as_vector(xy, "xy", 2)
        points = self._points.copy()
        points[i] = xy
        return self._update(points, self._params, fit=fit)

    def _update(self, points: np.ndarray, params: dict, *, fit: bool) -> bool:
        """Compute, check, then draw; on any failure keep the last good state."""
        try:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                frame = self._compute(points, params)
                _check_frame(frame)
                self._apply_frame(frame, fit=fit)
        except Exception as exc:  # shown in the status line, never lost in a log
            self._report(exc)
            return False
        frame.warnings.extend(f"Warning: {w.message}" for w in caught)
        self._points, self._params, self._frame = points, params, frame
        self.error = None
        self._place_highlight()
        self._set_status(" ".join(frame.warnings))
        self._request_redraw()
        return True

    def _compute(self, points: np.ndarray, params: dict) -> Frame:
        """``compute``, with its warnings caught for the status line instead of the log."""
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            frame = self.compute(points, params)
        frame.params = dict(params)
        frame.warnings = [*frame.warnings, *(f"Warning: {w.message}" for w in caught)]
        return frame

    def _apply_frame(self, frame: Frame, *, fit: bool) -> None:
        try:
            self.apply(frame)
            if fit and self._fit_view(frame.extent):
                self._relayout()
        except Exception:
            if getattr(self, "_frame", None) is not None:
                self.apply(self._frame)  # put the last good state back
            raise
        self._readout_html.value = self._readouts_html(frame.readouts)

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
        def observe(change):
            if self._syncing:
                return
            try:
                value = next(p for p in self.parameters if p.name == name).validate(change.new)
                self._update(self._points, {**self._params, name: value}, fit=True)
            except Exception as exc:
                self._report(exc)

        return observe

    @property
    def dragging(self) -> bool:
        """Whether a point is being dragged (subclasses keep panel limits fixed then)."""
        return self._drag_index is not None

    def _relayout(self) -> None:
        """Place the axes with a constrained layout, once (tick labels may have changed)."""
        self._layout.execute(self.figure)

    def _fit_view(self, extent: np.ndarray) -> bool:
        """Limits that show ``extent`` with a margin, at equal scale on both axes.

        The aspect is matched here rather than by ``set_aspect("equal")``, whose
        "datalim" adjustment would override these limits at draw time.
        """
        ax = self.figure.axes[0]
        low, high = extent.min(axis=0), extent.max(axis=0)
        centre, half = (low + high) / 2.0, (high - low) / 2.0
        size = float(half.max())
        scale = max(1.0, float(np.abs(centre).max()))
        if not size > 1e-9 * scale:  # every point in one place, to the screen's precision
            size = 0.1 * scale
        half = np.maximum(half, 0.05 * size) * 1.1 + 0.03 * size
        box = ax.get_position()
        width, height = self.figure.get_size_inches()
        ratio = (box.height * height) / (box.width * width)  # box height / width
        if half[1] < half[0] * ratio:
            half[1] = half[0] * ratio
        else:
            half[0] = half[1] / ratio
        xlim = (centre[0] - half[0], centre[0] + half[0])
        ylim = (centre[1] - half[1], centre[1] + half[1])
        if np.allclose((*ax.get_xlim(), *ax.get_ylim()), (*xlim, *ylim), rtol=1e-9, atol=0):
            return False
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        return True

    def _insertion_index(self, xy: np.ndarray) -> int:
        """Where ``xy`` lengthens the polygon least: between two points, or at an end."""
        p = self._points
        costs = [np.linalg.norm(xy - p[0])]  # before P_0
        legs = np.linalg.norm(np.diff(p, axis=0), axis=1)
        detour = np.linalg.norm(p[:-1] - xy, axis=1) + np.linalg.norm(p[1:] - xy, axis=1)
        costs.extend(detour - legs)
        costs.append(np.linalg.norm(xy - p[-1]))  # after P_{n-1}
        return int(np.argmin(costs))

    # ----------------------------------------------------------------- drawing
    def _request_redraw(self, *, force: bool = False) -> None:
        """Ask for one redraw; in widget mode coalesce requests while one is pending."""
        if self.mode != "widget":
            self._render_now()
            return
        now = time.perf_counter()
        if self._redraw_pending and not force and now - self._pending_since < _STALE_REDRAW_SECONDS:
            self.redraws_coalesced += 1
            return
        self._redraw_pending = True
        self._pending_since = now
        self.redraw_requests += 1
        self.figure.canvas.draw_idle()

    def _render_now(self) -> None:
        if self.mode == "widget":
            self._request_redraw(force=True)
        elif self.mode == "inline":
            self._image.value = self.to_png()
        elif self._background is not None:
            self._blit()
        else:
            self.figure.canvas.draw()

    def _moving_artists(self) -> list:
        """Every artist an update can move, in drawing order."""
        artists = [self._highlight]
        for drawing in self.drawings.values():
            artists.extend(drawing.artists)
        artists.extend(getattr(self, "extra_artists", ()))
        return sorted(artists, key=lambda artist: artist.get_zorder())

    def _blitted_artists(self) -> list:
        """The artists drawn over the background: all moving ones, or the chosen few."""
        if self._blit_set is None:
            return self._moving_artists()
        return sorted(self._blit_set(), key=lambda artist: artist.get_zorder())

    def _begin_blit(self, artists=None) -> bool:
        """Render everything but ``artists()`` (default: every moving artist) once, keep it.

        From then on a redraw restores this background and draws only those artists,
        until :meth:`_end_blit` (the end of a drag, any change beyond them, new limits).
        """
        if self.mode == "inline" or not self.blit:
            return False
        self._end_blit()
        self._blit_set = artists
        for artist in self._blitted_artists():
            artist.set_animated(True)
        canvas = self.figure.canvas
        FigureCanvasAgg.draw(canvas)  # renders only: ipympl sends nothing yet
        self._background = canvas.copy_from_bbox(self.figure.bbox)
        self._background_limits = self._limits()
        self.blit_backgrounds += 1
        return True

    def _blit(self) -> None:
        """One drag or Play frame: the kept background plus the moving artists."""
        canvas = self.figure.canvas
        canvas.restore_region(self._background)
        for artist in self._blitted_artists():
            if artist.get_visible():
                self.figure.draw_artist(artist)
        canvas.blit(self.figure.bbox)  # ipympl: sends the changed pixels
        self.blits += 1
        self._on_draw(None)

    def _end_blit(self) -> None:
        if self._background is None:
            return
        self._background = None
        for artist in self._blitted_artists():
            artist.set_animated(False)
        self._blit_set = None

    def _limits(self) -> list:
        return [(*axes.get_xlim(), *axes.get_ylim()) for axes in self.figure.axes]

    def _on_limits(self, axes) -> None:
        """Limits changed: the kept background shows the old ones, drop it."""
        if self._background is not None and self._limits() != self._background_limits:
            self._end_blit()

    def _on_draw(self, event) -> None:
        self._redraw_pending = False
        self.draws += 1

    # ----------------------------------------------------------------- mouse
    def _pixel_radius(self) -> float:
        ratio = getattr(self.figure.canvas, "device_pixel_ratio", 1.0) or 1.0
        return self.pick_radius * float(ratio)

    def _hit(self, event) -> int | None:
        """Index of the point nearest the mouse within the pick radius, or None."""
        ax = self.figure.axes[0]
        if event.x is None or event.y is None:
            return None
        screen = ax.transData.transform(self._points)
        distance = np.hypot(screen[:, 0] - event.x, screen[:, 1] - event.y)
        i = int(np.argmin(distance))
        return i if distance[i] <= self._pixel_radius() else None

    def _event_xy(self, event) -> np.ndarray:
        ax = self.figure.axes[0]
        if event.inaxes is ax and event.xdata is not None:
            return np.array([event.xdata, event.ydata], dtype=float)
        return ax.transData.inverted().transform((event.x, event.y))

    def _navigating(self) -> bool:
        toolbar = getattr(self.figure.canvas, "toolbar", None)
        return bool(getattr(toolbar, "mode", "")) or self.figure.canvas.widgetlock.locked()

    def _on_mouse(self, event) -> None:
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
        if event.inaxes is not self.figure.axes[0] or self._navigating():
            return
        if event.button != MouseButton.LEFT:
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
            self._place_highlight()
            self._begin_blit()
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
            self._move(self._drag_index, self._event_xy(event), fit=False)
        elif event.inaxes is self.figure.axes[0] and not self._navigating():
            self._set_hover(self._hit(event))
        else:
            self._set_hover(None)

    def _on_resize(self, event) -> None:
        try:
            self._end_blit()  # the background has the old size
            self._relayout()
            self._fit_view(self._frame.extent)
            self._request_redraw(force=True)
        except Exception as exc:  # a failing handler must not go silent in the log
            self._report(exc)

    def _on_leave(self, event) -> None:
        # A drag that leaves the figure ends there: the browser sends no release from
        # outside the canvas, so the view is refitted as on a release, at once.
        try:
            self._end_drag()
        except Exception as exc:  # a failing handler must not go silent in the log
            self._report(exc)
        self._set_hover(None)

    def _end_drag(self) -> None:
        if self._drag_index is None:
            return
        self._drag_index = None
        self._end_blit()
        self.apply(self._frame)  # panels refit their limits now that the drag is over
        ax = self.figure.axes[0]
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        low, high = self._frame.extent.min(axis=0), self._frame.extent.max(axis=0)
        if (low[0] < x0 or high[0] > x1 or low[1] < y0 or high[1] > y1) and self._fit_view(
            self._frame.extent
        ):
            self._relayout()
        self._request_redraw(force=True)  # the final position is always drawn in full

    def _place_highlight(self) -> None:
        i = self._hover_index
        if i is not None and i >= self._points.shape[0]:
            i = self._hover_index = None
        if i is None:
            self._highlight.set_visible(False)
        else:
            self._highlight.set_data([self._points[i, 0]], [self._points[i, 1]])
            self._highlight.set_visible(True)

    def _set_hover(self, i: int | None) -> None:
        if i != self._hover_index:
            self._hover_index = i
            self._place_highlight()
            self._request_redraw()
