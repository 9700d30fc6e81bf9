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
from .lessons_intro import (
    ContinuityExplorer,
    ControlExplorer,
    ExtrapolationExplorer,
    FitExplorer,
    ShapeExplorer,
    explore_continuity,
    explore_control,
    explore_extrapolation,
    explore_fit,
    explore_shape,
)
from .lessons_polynomial import (
    CubicSystemExplorer,
    PointCountExplorer,
    RungeExplorer,
    TangentsExplorer,
    explore_cubic_system,
    explore_point_count,
    explore_runge,
    explore_tangents,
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
    # lesson 00
    "explore_fit",
    "explore_extrapolation",
    "explore_shape",
    "explore_control",
    "explore_continuity",
    "FitExplorer",
    "ExtrapolationExplorer",
    "ShapeExplorer",
    "ControlExplorer",
    "ContinuityExplorer",
    # lesson 02
    "explore_cubic_system",
    "explore_point_count",
    "explore_tangents",
    "explore_runge",
    "CubicSystemExplorer",
    "PointCountExplorer",
    "TangentsExplorer",
    "RungeExplorer",
    # lesson 05
    "explore_rollercoaster",
    "explore_joins",
    "explore_camera",
    "explore_parametrization",
    "RollercoasterExplorer",
    "JoinsExplorer",
    "CameraExplorer",
    "ParametrizationExplorer",
]
