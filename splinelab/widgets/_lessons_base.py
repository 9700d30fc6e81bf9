"""What the lesson explorers share: polyline tools, labels and line artists.

The polyline tools measure a *sampled* curve, i.e. what the figure draws: distances of
points from it, the parts that moved between two states, where it crosses itself.
"""

from __future__ import annotations

from html import escape

import ipywidgets
import numpy as np

from ..plotting import extent_of, fit_panel, legend_below, legend_beside, line_width, set_line
from ._explorer import format_value

__all__ = [
    "SAMPLES",
    "extent_of",
    "fit_panel",
    "legend_beside",
    "legend_below",
    "distance_to_polyline",
    "moved_mask",
    "moved_segments",
    "html_matrix",
    "PointLabels",
    "LineArtist",
    "draw_line",
    "line_width",
    "drawing_scale",
    "ArtistGroup",
    "plain_line",
    "set_line",
]

#: Samples of every drawn curve: smooth on a projector, cheap to recompute.
SAMPLES = 256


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


def draw_segments(ax, color, **style):
    """An empty ``LineCollection`` (shaded or residual segments), filled in place later."""
    from matplotlib.collections import LineCollection

    collection = LineCollection([], colors=color, **style)
    ax.add_collection(collection, autolim=False)
    return collection


def place_beside(explorer, side) -> None:
    """Put ``side`` (an HTML table or derivation) in one wrapping row with the figure.

    In the notebook the figure takes the whole width and ``side`` wraps below it; on a
    slide it stays to the right where it fits beside a figure that keeps most of the
    width (see ``splinelab.widgets._layout``).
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


def drawing_scale(*arrays) -> float:
    """The size of the drawing: the largest coordinate (1 if everything is at 0)."""
    largest = max(float(np.abs(np.asarray(a, dtype=float)).max(initial=0.0)) for a in arrays)
    return largest if largest > 0.0 else 1.0


class ArtistGroup:
    """A few plain artists, for ``self.drawings`` (so that blitting moves them)."""

    def __init__(self, *artists):
        self.items = artists

    @property
    def artists(self) -> tuple:
        return tuple(self.items)


def plain_line(ax, style="-", **kwargs):
    (line,) = ax.plot([], [], style, **kwargs)
    return line
