"""What the lesson explorers share: a base with fixed or derived points, and polyline tools.

:class:`LessonExplorer` adds two hooks to :class:`Explorer` for figures whose draggable
points are not simply "the points of the curve":

* ``prepare(points, params) -> points`` normalises every new state before it is computed
  (a constrained control point is put where its constraint says, the points of a
  function sampled at ``n`` nodes are regenerated when ``n`` changes);
* ``fixed_indices(params)`` lists the points the mouse may not grab (they are drawn, but
  set by the explorer).

The polyline tools measure a *sampled* curve, i.e. what the figure draws: distances of
points from it, the parts that moved between two states, where it crosses itself.
"""

from __future__ import annotations

from html import escape

import ipywidgets
import matplotlib as mpl
import numpy as np

from ._explorer import Explorer, format_value

__all__ = [
    "SAMPLES",
    "LessonExplorer",
    "extent_of",
    "fit_panel",
    "distance_to_polyline",
    "moved_mask",
    "moved_segments",
    "self_intersections",
    "html_matrix",
    "PointLabels",
    "LineArtist",
    "draw_line",
    "line_width",
]

#: Samples of every drawn curve: smooth on a projector, cheap to recompute.
SAMPLES = 256

_OPTIONS = ("editable", "mode", "style", "pick_radius")


def extent_of(*arrays) -> np.ndarray:
    """All the 2-D points of ``arrays`` stacked, for a frame's ``extent``."""
    return np.vstack([np.asarray(a, dtype=float).reshape(-1, 2) for a in arrays])


def legend_beside(ax, **options):
    """The legend of ``ax`` to its right, outside it: no dragged point can go under it
    (the layout makes room for it)."""
    options = {"fontsize": "small", **options}
    return ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, **options)


def legend_below(figure, handles=None, ncols: int | None = None, **options):
    """One legend for the whole figure, under all its axes (outside them).

    ``handles`` default to every labelled artist of every axes, once per label; at most
    four entries go in one row, more in two.
    """
    if handles is None:
        handles, labels = [], set()
        for ax in figure.axes:
            for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
                if label not in labels:
                    labels.add(label)
                    handles.append(handle)
    if ncols is None:
        ncols = len(handles) if len(handles) <= 4 else -(-len(handles) // 2)
    options = {"fontsize": "small", **options}
    return figure.legend(handles=handles, loc="outside lower center", ncols=ncols, **options)


def fit_panel(ax, values, low: float | None = None, log: bool = False) -> None:
    """y-limits of a secondary panel around ``values`` (finite, checked by the frame)."""
    values = np.asarray(values, dtype=float).ravel()
    if log:
        values = np.log10(values)
    top, bottom = float(values.max()), float(values.min())
    if low is not None:
        bottom = min(bottom, low)
    pad = 0.08 * (top - bottom) if top > bottom else max(1.0, abs(top)) * 0.1
    if log:
        ax.set_ylim(10.0 ** (bottom - pad), 10.0 ** (top + pad))
    else:
        ax.set_ylim(bottom - pad, top + pad)


class LessonExplorer(Explorer):
    """An :class:`Explorer` whose points may be normalised (``prepare``) or fixed.

    The base :class:`Explorer` has no hook for points that the explorer itself sets, so
    this class wraps its private ``_update`` (every state change goes through it) and
    ``_hit`` (which point the mouse grabs).
    """

    def __init__(self, points, **kwargs):
        options = {name: kwargs.pop(name) for name in _OPTIONS if name in kwargs}
        defaults = self._defaults_with(kwargs)
        points = self._validate_points(points, self._minimum(defaults), self._needs(defaults))
        super().__init__(self.prepare(points, defaults), **options, **kwargs)

    # ---------------------------------------------------------------- hooks
    def prepare(self, points: np.ndarray, params: dict) -> np.ndarray:
        """The points of the state ``params`` shows, from the points asked for."""
        return points

    def fixed_indices(self, params: dict) -> tuple:
        """Indices of points the mouse cannot grab."""
        return ()

    def locked_message(self, i: int, params: dict) -> str:
        """What the status line says when point ``i``, a fixed one, is clicked."""
        return "This point is set by the figure and cannot be dragged."

    # ---------------------------------------------------------------- wrapped internals
    def _update(self, points, params, *, fit):
        try:
            points = self.prepare(np.array(points, dtype=float), params)
        except Exception as exc:  # like a failing compute: status line, last state kept
            self._report(exc)
            return False
        return super()._update(points, params, fit=fit)

    def _on_press(self, event):
        locked = self._locked_hit(event)
        if locked is not None:  # a click on a fixed point: say why nothing moves
            self._set_status(self.locked_message(locked, self._params))
            return
        super()._on_press(event)

    def _locked_hit(self, event):
        """The fixed point a left click lands on (no free point as close), or None."""
        fixed = self.fixed_indices(self._params)
        if not fixed or event.inaxes is not self.figure.axes[0] or event.x is None:
            return None
        if event.button != 1 or self._navigating() or self._hit(event) is not None:
            return None
        screen = self.figure.axes[0].transData.transform(self._points[list(fixed)])
        distance = np.hypot(screen[:, 0] - event.x, screen[:, 1] - event.y)
        i = int(np.argmin(distance))
        return int(fixed[i]) if distance[i] <= self._pixel_radius() else None

    def _hit(self, event):
        fixed = self.fixed_indices(self._params)
        if not fixed:
            return super()._hit(event)
        if event.x is None or event.y is None:
            return None
        screen = self.figure.axes[0].transData.transform(self._points)
        distance = np.hypot(screen[:, 0] - event.x, screen[:, 1] - event.y)
        distance[list(fixed)] = np.inf
        i = int(np.argmin(distance))
        return i if distance[i] <= self._pixel_radius() else None


def distance_to_polyline(points, polyline) -> tuple[np.ndarray, np.ndarray]:
    """For each point, its distance to the polyline and the nearest point on it.

    Returns ``(distance, nearest)`` of shapes ``(m,)`` and ``(m, 2)``. The polyline's
    legs are segments, so a point between two samples is measured to the leg.
    """
    points = np.asarray(points, dtype=float)
    polyline = np.asarray(polyline, dtype=float)
    if polyline.shape[0] == 1:
        nearest = np.repeat(polyline, points.shape[0], axis=0)
        return np.hypot(*(points - nearest).T), nearest
    a, b = polyline[:-1], polyline[1:]
    leg = b - a  # (k, 2)
    length2 = np.einsum("ij,ij->i", leg, leg)
    offset = points[:, None, :] - a[None, :, :]  # (m, k, 2)
    along = np.einsum("mkj,kj->mk", offset, leg)
    s = np.divide(along, length2, out=np.zeros_like(along), where=length2 > 0)
    s = np.clip(s, 0.0, 1.0)
    foot = a[None, :, :] + s[..., None] * leg[None, :, :]
    gap = np.hypot(*(points[:, None, :] - foot).transpose(2, 0, 1))  # (m, k)
    best = np.argmin(gap, axis=1)
    rows = np.arange(points.shape[0])
    return gap[rows, best], foot[rows, best]


def moved_mask(new, old, tolerance: float) -> np.ndarray:
    """Which samples moved by more than ``tolerance`` (same parameters, row by row)."""
    return np.hypot(*(np.asarray(new) - np.asarray(old)).T) > tolerance


def moved_segments(samples, mask) -> list:
    """The runs of consecutive moved samples, as polylines (one array ``(k, 2)`` each)."""
    samples = np.asarray(samples, dtype=float)
    mask = np.asarray(mask, dtype=bool)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(np.int8), [0]])))
    return [samples[start:stop] for start, stop in zip(edges[::2], edges[1::2], strict=True)]


def self_intersections(polyline, closed: bool = False) -> np.ndarray:
    """The points where a polyline crosses itself, shape ``(k, 2)``.

    Every pair of legs that are not neighbours is tested (for a closed polyline, whose
    last sample repeats the first, the last leg and the first are neighbours too). A
    crossing counts where both leg parameters lie in ``[0, 1)``, so a crossing exactly at
    a sample is counted once, not once per leg that shares it. Parallel legs (also
    overlapping ones) do not count: they touch, they do not cross.
    """
    p = np.asarray(polyline, dtype=float)
    a, d = p[:-1], np.diff(p, axis=0)  # legs a + s d, s in [0, 1)
    k = a.shape[0]
    if k < 3:
        return np.empty((0, 2))
    i, j = np.triu_indices(k, 2)  # j >= i + 2: never neighbours along the polyline
    if closed:
        keep = ~((i == 0) & (j == k - 1))  # the wrap-around join
        i, j = i[keep], j[keep]
    # a box test first keeps the exact test to the few legs that can meet
    low = np.minimum(p[:-1], p[1:])
    high = np.maximum(p[:-1], p[1:])
    near = (low[i] <= high[j]).all(axis=1) & (low[j] <= high[i]).all(axis=1)
    i, j = i[near], j[near]
    di, dj = d[i], d[j]
    cross = di[:, 0] * dj[:, 1] - di[:, 1] * dj[:, 0]
    scale = np.hypot(*di.T) * np.hypot(*dj.T)
    parallel = np.abs(cross) <= 1e-12 * scale
    safe = np.where(parallel, 1.0, cross)
    r = a[j] - a[i]
    s = (r[:, 0] * dj[:, 1] - r[:, 1] * dj[:, 0]) / safe
    u = (r[:, 0] * di[:, 1] - r[:, 1] * di[:, 0]) / safe
    hit = ~parallel & (s >= 0.0) & (s < 1.0) & (u >= 0.0) & (u < 1.0)
    return a[i][hit] + s[hit, None] * di[hit]


def draw_segments(ax, color, **style):
    """An empty ``LineCollection`` (shaded or residual segments), filled in place later."""
    from matplotlib.collections import LineCollection

    collection = LineCollection([], colors=color, **style)
    ax.add_collection(collection, autolim=False)
    return collection


def place_beside(explorer, side) -> None:
    """Put ``side`` (an HTML table or derivation) to the right of the figure.

    The row wraps: where the window is too narrow for both (a laptop with the file
    browser open), ``side`` moves below the figure instead of being cut off.
    """
    children = list(explorer.widget.children)
    children[1] = ipywidgets.HBox(
        [children[1], side],
        layout={"align_items": "flex-start", "flex_flow": "row wrap", "width": "100%"},
    )
    explorer.widget.children = tuple(children)


def html_matrix(matrix, *, columns=None, rows=None, caption: str = "") -> str:
    """A small matrix as an HTML table, with optional column and row headers."""
    matrix = np.atleast_2d(np.asarray(matrix, dtype=float))
    finite = np.abs(matrix[np.isfinite(matrix)])
    if finite.size:  # rounding noise next to the entries' size shows as 0
        matrix = np.where(np.abs(matrix) <= 1e-12 * finite.max(), 0.0, matrix)
    cell = (
        'style="padding: 0.15em 0.6em; text-align: right; font-family: monospace; '
        'white-space: nowrap"'
    )
    head = ""
    if columns is not None:
        corner = "<th></th>" if rows is not None else ""
        head = "<tr>" + corner + "".join(f"<th {cell}>{c}</th>" for c in columns) + "</tr>"
    body = ""
    for r, row in enumerate(matrix):
        label = f"<th {cell}>{rows[r]}</th>" if rows is not None else ""
        body += (
            "<tr>"
            + label
            + "".join(f"<td {cell}>{escape(format_value(float(v)))}</td>" for v in row)
            + "</tr>"
        )
    title = f"<caption style='font-weight: bold'>{caption}</caption>" if caption else ""
    return (
        '<table style="border-left: 2px solid #444; border-right: 2px solid #444; '
        f'border-collapse: collapse; margin: 0 0.4em">{title}{head}{body}</table>'
    )


class PointLabels:
    """Text labels that follow points (``P_0``, ``t = 1/3``, …), updated in place."""

    def __init__(self, ax, count: int, *, color: str = "#333333"):
        self.texts = [
            ax.annotate(
                "",
                (0.0, 0.0),
                xytext=(7, 7),
                textcoords="offset points",
                color=color,
                fontsize="small",
                zorder=8,
            )
            for _ in range(count)
        ]

    @property
    def artists(self) -> tuple:
        return tuple(self.texts)

    def update(self, positions, strings) -> None:
        for text, xy, string in zip(self.texts, positions, strings, strict=False):
            text.xy = (float(xy[0]), float(xy[1]))
            text.set_text(string)
        for text in self.texts[len(strings) :]:
            text.set_text("")


def line_width(scale: float = 1.0) -> float:
    """The style's line width times ``scale`` (thicker on the projector)."""
    return float(mpl.rcParams["lines.linewidth"]) * scale


class LineArtist:
    """One ``Line2D`` moved to an ``(m, 2)`` array of points (a drawing like plotting's)."""

    def __init__(self, line):
        self.line = line

    @property
    def artists(self) -> tuple:
        return (self.line,)

    def update(self, xy) -> None:
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        self.line.set_data(xy[:, 0], xy[:, 1])


def draw_line(ax, *args, **style) -> LineArtist:
    """An empty line with matplotlib's ``plot`` arguments, e.g. ``draw_line(ax, "o")``."""
    (line,) = ax.plot([], [], *args, **style)
    return LineArtist(line)
