"""Live figures: drawn in the page from matrices the core computes, state in the kernel.

``_scene``
    the scene: curves as linear maps of the points, layers as expressions, and the
    kernel's interpreter of them (``scene.js`` is the page's);
``_figure``
    :class:`LiveFigure`, the base a lesson's figure subclasses, and :class:`LiveView`,
    the anywidget it drives (``figure.js``, ``figure.css``).

A new figure is one class: its ``parameters`` (which of them the page computes:
``page_parameters``), its ``scene(n, params)`` (panels, curves, layers) and the
``readouts(points, params)`` that need the core.
"""

from ._figure import Button, LiveFigure, LiveView, format_readout
from ._scene import arrows, curve_map, evaluate_scene, labels, line, linear_map, markers

__all__ = [
    "LiveFigure",
    "LiveView",
    "Button",
    "curve_map",
    "line",
    "markers",
    "arrows",
    "labels",
    "linear_map",
    "evaluate_scene",
    "format_readout",
]
