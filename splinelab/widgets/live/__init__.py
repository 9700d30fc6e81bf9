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

A panel is drawn at equal scale unless it says ``"equal": False`` (a graph against
``t``, bars); ``"limits": [x0, x1, y0, y1]`` fixes what it names (``None``: from the
data), ``"xlabel"`` and ``"ylabel"`` name its axes. A scene's ``"fixed"`` lists the
points that cannot be dragged (``"all"``: none can); its ``"point_names"`` name them for
a screen reader (by default ``P₀, P₁, …``); its ``"points"``, an expression, where it
puts the points (the page without a kernel takes a saved state's points from it).
"""

from ._figure import Button, LiveFigure, LiveView, format_readout, save_offline_variants
from ._scene import (
    arc_length_op,
    arrows,
    bars,
    catmull_rom_curve,
    const,
    curve_map,
    encode,
    evaluate_scene,
    fill,
    fixed_curve,
    horner_values,
    labels,
    line,
    linear_map,
    markers,
    multilinear_curve_map,
    multilinear_map,
    perspective,
    polynomial_matrix,
)

__all__ = [
    "LiveFigure",
    "LiveView",
    "Button",
    "curve_map",
    "line",
    "markers",
    "arrows",
    "labels",
    "bars",
    "fill",
    "linear_map",
    "const",
    "encode",
    "fixed_curve",
    "horner_values",
    "multilinear_curve_map",
    "multilinear_map",
    "polynomial_matrix",
    "evaluate_scene",
    "perspective",
    "catmull_rom_curve",
    "arc_length_op",
    "format_readout",
    "save_offline_variants",
]
