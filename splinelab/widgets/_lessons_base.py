"""Tools the lessons' figures share: the distance of points from a sampled curve (what
the figure draws), and a small matrix as an HTML table.
"""

from __future__ import annotations

from html import escape

import numpy as np

from .live import format_readout

__all__ = ["distance_to_polyline", "html_matrix"]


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
            + "".join(f"<td {cell}>{escape(format_readout(float(v)))}</td>" for v in row)
            + "</tr>"
        )
    title = f"<caption style='font-weight: bold'>{caption}</caption>" if caption else ""
    return (
        '<table style="border-left: 2px solid #444; border-right: 2px solid #444; '
        f'border-collapse: collapse; margin: 0 0.4em">{title}{head}{body}</table>'
    )
