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

# Lessons 03 and 04. Imported after .explorers on purpose: their explore_bezier and
# explore_cardinal (the generic explorers plus the lessons' extras) replace the generic ones.
from .lessons_bezier import (  # noqa: F811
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
from .lessons_cardinal import (  # noqa: F811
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
]
