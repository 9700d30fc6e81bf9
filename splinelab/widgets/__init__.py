"""Interactive explorers: live figures with sliders and control points you drag.

The interactive layer: it wires :mod:`splinelab.plotting` to ipywidgets controls and owns
all event handling. Use ``%matplotlib widget`` (ipympl) to drag points; under any other
backend the explorers still work with their sliders and re-rendered images.

``explorers`` holds the generic explorer of each curve family; the ``lessons_*`` modules
hold the figures of each lesson, built on the same :class:`Explorer`. The lessons'
``explore_bezier`` and ``explore_cardinal`` are the generic ones with the lessons' extras
(a play button, Catmull-Rom marked).
"""

from ._controls import Choice, Slider, Toggle
from ._explorer import DRAG_NOTICE, MODES, Explorer, Frame, format_value
from .explorers import (
    BezierExplorer,
    CardinalExplorer,
    LinearExplorer,
    PolynomialExplorer,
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
from .lessons_bezier import (
    AffineExplorer,
    BernsteinExplorer,
    DeCasteljauExplorer,
    HodographExplorer,
    HullExplorer,
    QuadraticExplorer,
    SubdivisionExplorer,
    VariationExplorer,
    explore_affine,
    explore_bernstein,
    explore_bezier,
    explore_hodograph,
    explore_hull,
    explore_quadratic,
    explore_subdivision,
    explore_variation,
)
from .lessons_cardinal import (
    BezierEquivalenceExplorer,
    CatmullRomExplorer,
    EndsExplorer,
    LocalControlExplorer,
    SegmentExplorer,
    explore_bezier_equivalence,
    explore_cardinal,
    explore_ends,
    explore_local_control,
    explore_segment,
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
    # the generic explorers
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
    # lesson 03
    "explore_quadratic",
    "explore_bernstein",
    "explore_hodograph",
    "explore_affine",
    "explore_variation",
    "explore_hull",
    "explore_subdivision",
    "DeCasteljauExplorer",
    "QuadraticExplorer",
    "BernsteinExplorer",
    "HodographExplorer",
    "AffineExplorer",
    "VariationExplorer",
    "HullExplorer",
    "SubdivisionExplorer",
    # lesson 04
    "explore_segment",
    "explore_local_control",
    "explore_bezier_equivalence",
    "explore_ends",
    "CatmullRomExplorer",
    "SegmentExplorer",
    "LocalControlExplorer",
    "BezierEquivalenceExplorer",
    "EndsExplorer",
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
