"""One cubic Hermite segment with draggable tangents: a live figure in one small module.

The end points ``P_0``, ``P_1`` and the tips of the tangent handles ``H_0 = P_0 + m_0/3``,
``H_1 = P_1 - m_1/3`` are the four points to drag (the handles are the Bézier points
``q_1``, ``q_2`` of the segment); ``t`` moves ``c(t)`` and its velocity. Everything the
figure draws is a linear map of the four points, handed to the page by the core.
"""

from __future__ import annotations

import numpy as np

from .. import plotting
from ..hermite import CubicHermite
from ._controls import Slider, Toggle
from .live import LiveFigure, arrows, curve_map, labels, line, linear_map, markers

__all__ = ["HermiteExplorer", "explore_hermite"]

C = plotting.COLORS


def hermite(points) -> CubicHermite:
    """The segment from ``points[0]`` to ``points[3]`` with the handles ``points[1:3]``."""
    p0, h0, h1, p1 = np.asarray(points, dtype=float)
    return CubicHermite(p0, p1, 3.0 * (h0 - p0), 3.0 * (p1 - h1))


class HermiteExplorer(LiveFigure):
    """Drag the end points and the tangent handles; ``t`` moves ``c(t)`` and ``c'(t)/3``."""

    parameters = (Slider("t", 0.0, 1.0, 0.01, 0.5, "t"), Toggle("comb", False, "curvature comb"))
    page_parameters = ("t", "comb")
    min_points = max_points = 4

    def scene(self, n, params):
        at = {"op": "at", "curve": "c", "t": {"param": "t"}}
        velocity = {**at, "order": 1}
        tangents = linear_map(lambda p: 3.0 * np.array([p[1] - p[0], p[3] - p[2]]), n)
        comb = {"op": "comb", "curve": "c", "count": 81}
        return {
            "panels": [{"title": "a cubic Hermite segment: drag the handles"}],
            "aspect": 0.55,
            "curves": {"c": curve_map(hermite, n)},
            "point_names": ["P₀", "H₀ (handle of P₀)", "H₁ (handle of P₁)", "P₁"],
            "layers": [
                line("comb", comb, group=2, when="comb", width=1, color=C["comb"]),
                line("handles", {"op": "points"}, group=2, color=C["tangent"], dash=[5, 3]),
                line(
                    "curve",
                    {"op": "sample", "curve": "c", "per": 128},
                    color=C["curve"],
                    width=3,
                    z=2,
                ),
                arrows("velocity", at, velocity, 1 / 3, color=C["cursor"], z=3),
                markers("cursor", at, color=C["cursor"], edge="#000", size=6, extent=False),
                labels("labels", {"op": "points"}, ["P₀", "H₀", "H₁", "P₁"]),
            ],
            "readouts": [
                {"name": "t", "param": "t"},
                {"name": "c(t)", "value": at},
                {"name": "c′(t)", "value": velocity},
                {"name": "tangents m₀, m₁ = 3(H₀ − P₀), 3(P₁ − H₁)", "value": tangents},
            ],
        }

    def readouts(self, points, params):
        speed = np.hypot(*hermite(points).derivative(np.linspace(0.0, 1.0, 201)).T)
        return {"slowest speed |c′|": float(speed.min())}


def explore_hermite(points=((0, 0), (1, 2), (3, 2), (4, 0)), t: float = 0.5, **options):
    """A cubic Hermite segment from the end points and the tips of its tangent handles."""
    options.setdefault("editable", False)
    return HermiteExplorer(points, t=t, **options)
