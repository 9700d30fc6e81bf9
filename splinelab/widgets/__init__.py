"""Interactive figures: live figures with sliders and control points you drag.

The interactive layer, which owns all event handling. Every lesson's figure is a live
figure (:mod:`splinelab.widgets.live`): drawn in the page from matrices the core
computes, with its state in the kernel; nothing is drawn in the kernel.

``live``
    the base, :class:`~splinelab.widgets.live.LiveFigure`, and its layers: a new figure
    is one class that declares its layers and what each is computed from;
``_controls``, ``_html``, ``_lessons_base``
    controls as controls, readout names, shared tools (distances to a sampled curve, a
    matrix as a table);
``lessons_intro``, ``lessons_linear``, ``lessons_polynomial``, ``lessons_bezier``,
``lessons_cardinal``, ``lessons_applications``, ``lessons_c2``, ``lessons_hermite``
    the figures of lessons 00 to 06 (and a Hermite segment), one module each; none
    imports another lesson's private names.

``__all__`` holds what a lesson calls (the ``explore_*`` functions) and what a new
figure is built from (:class:`~splinelab.widgets.live.LiveFigure` and the controls);
the figure classes are importable from here too.
"""

from ._controls import Choice, Slider, Toggle
from .lessons_applications import CameraExplorer as CameraExplorer
from .lessons_applications import JoinsExplorer as JoinsExplorer
from .lessons_applications import ParametrizationExplorer as ParametrizationExplorer
from .lessons_applications import RollercoasterExplorer as RollercoasterExplorer
from .lessons_applications import (
    explore_camera,
    explore_joins,
    explore_parametrization,
    explore_rollercoaster,
)
from .lessons_bezier import AffineExplorer as AffineExplorer
from .lessons_bezier import BernsteinExplorer as BernsteinExplorer
from .lessons_bezier import DeCasteljauExplorer as DeCasteljauExplorer
from .lessons_bezier import HodographExplorer as HodographExplorer
from .lessons_bezier import HullExplorer as HullExplorer
from .lessons_bezier import QuadraticExplorer as QuadraticExplorer
from .lessons_bezier import SubdivisionExplorer as SubdivisionExplorer
from .lessons_bezier import VariationExplorer as VariationExplorer
from .lessons_bezier import (
    explore_affine,
    explore_bernstein,
    explore_bezier,
    explore_hodograph,
    explore_hull,
    explore_quadratic,
    explore_subdivision,
    explore_variation,
)
from .lessons_c2 import BasisExplorer as BasisExplorer
from .lessons_c2 import BSplineBezierExplorer as BSplineBezierExplorer
from .lessons_c2 import DeBoorExplorer as DeBoorExplorer
from .lessons_c2 import EndConditionsExplorer as EndConditionsExplorer
from .lessons_c2 import KnotMultiplicityExplorer as KnotMultiplicityExplorer
from .lessons_c2 import KochanekBartelsExplorer as KochanekBartelsExplorer
from .lessons_c2 import RationalArcExplorer as RationalArcExplorer
from .lessons_c2 import SplineSystemExplorer as SplineSystemExplorer
from .lessons_c2 import TrilemmaExplorer as TrilemmaExplorer
from .lessons_c2 import (
    explore_bspline_basis,
    explore_bspline_to_bezier,
    explore_de_boor,
    explore_end_conditions,
    explore_knot_multiplicity,
    explore_kochanek_bartels,
    explore_rational_arc,
    explore_spline_system,
    explore_trilemma,
)
from .lessons_cardinal import BezierEquivalenceExplorer as BezierEquivalenceExplorer
from .lessons_cardinal import CatmullRomExplorer as CatmullRomExplorer
from .lessons_cardinal import EndsExplorer as EndsExplorer
from .lessons_cardinal import LocalControlExplorer as LocalControlExplorer
from .lessons_cardinal import SecondDerivativeExplorer as SecondDerivativeExplorer
from .lessons_cardinal import SegmentExplorer as SegmentExplorer
from .lessons_cardinal import (
    explore_bezier_equivalence,
    explore_cardinal,
    explore_ends,
    explore_local_control,
    explore_second_derivative,
    explore_segment,
)
from .lessons_intro import ContinuityExplorer as ContinuityExplorer
from .lessons_intro import ControlExplorer as ControlExplorer
from .lessons_intro import ExtrapolationExplorer as ExtrapolationExplorer
from .lessons_intro import FitExplorer as FitExplorer
from .lessons_intro import PiecesExplorer as PiecesExplorer
from .lessons_intro import ShapeExplorer as ShapeExplorer
from .lessons_intro import (
    explore_continuity,
    explore_control,
    explore_extrapolation,
    explore_fit,
    explore_pieces,
    explore_shape,
)
from .lessons_linear import LerpExplorer as LerpExplorer
from .lessons_linear import PolygonExplorer as PolygonExplorer
from .lessons_linear import SpeedJumpExplorer as SpeedJumpExplorer
from .lessons_linear import explore_lerp, explore_linear, explore_speed_jump
from .lessons_polynomial import CubicSystemExplorer as CubicSystemExplorer
from .lessons_polynomial import PointCountExplorer as PointCountExplorer
from .lessons_polynomial import PolynomialFigure as PolynomialFigure
from .lessons_polynomial import RungeExplorer as RungeExplorer
from .lessons_polynomial import TangentsExplorer as TangentsExplorer
from .lessons_polynomial import (
    explore_cubic_system,
    explore_point_count,
    explore_polynomial,
    explore_runge,
    explore_tangents,
)
from .live import LiveFigure as LiveFigure

__all__ = [
    # the base and its controls
    "LiveFigure",
    "Slider",
    "Choice",
    "Toggle",
    # what the lessons call
    "explore_affine",
    "explore_bernstein",
    "explore_bezier",
    "explore_bezier_equivalence",
    "explore_bspline_basis",
    "explore_bspline_to_bezier",
    "explore_camera",
    "explore_cardinal",
    "explore_continuity",
    "explore_control",
    "explore_cubic_system",
    "explore_de_boor",
    "explore_end_conditions",
    "explore_ends",
    "explore_extrapolation",
    "explore_fit",
    "explore_hodograph",
    "explore_hull",
    "explore_joins",
    "explore_knot_multiplicity",
    "explore_kochanek_bartels",
    "explore_lerp",
    "explore_linear",
    "explore_local_control",
    "explore_parametrization",
    "explore_pieces",
    "explore_point_count",
    "explore_polynomial",
    "explore_quadratic",
    "explore_rational_arc",
    "explore_rollercoaster",
    "explore_runge",
    "explore_second_derivative",
    "explore_segment",
    "explore_shape",
    "explore_speed_jump",
    "explore_spline_system",
    "explore_subdivision",
    "explore_tangents",
    "explore_trilemma",
    "explore_variation",
]
