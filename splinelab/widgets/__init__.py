"""Interactive explorers: live figures with sliders and control points you drag.

The interactive layer: it wires :mod:`splinelab.plotting` to ipywidgets controls and owns
all event handling. Use ``%matplotlib widget`` (ipympl) to drag points; under any other
backend the explorers still work with their sliders and re-rendered images.
"""

from ._controls import Choice, Slider, Toggle
from ._explorer import DRAG_NOTICE, MODES, Explorer, Frame, format_value
from .explorers import (
    BezierExplorer,
    CardinalExplorer,
    LinearExplorer,
    PolynomialExplorer,
    explore_bezier,
    explore_cardinal,
    explore_linear,
    explore_polynomial,
)
from .lessons_applications import (
    CameraExplorer,
    JoinsExplorer,
    ParametrizationExplorer,
    RollercoasterExplorer,
    explore_camera,
    explore_joins,
    explore_parametrization,
    explore_rollercoaster,
)

__all__ = [
    "Explorer",
    "Frame",
    "Slider",
    "Choice",
    "Toggle",
    "MODES",
    "DRAG_NOTICE",
    "format_value",
    "explore_linear",
    "explore_polynomial",
    "explore_bezier",
    "explore_cardinal",
    "LinearExplorer",
    "PolynomialExplorer",
    "BezierExplorer",
    "CardinalExplorer",
    "explore_rollercoaster",
    "explore_joins",
    "explore_camera",
    "explore_parametrization",
    "RollercoasterExplorer",
    "JoinsExplorer",
    "CameraExplorer",
    "ParametrizationExplorer",
]
