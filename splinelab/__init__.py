"""splinelab: interpolating curves for teaching, from lerp to Catmull-Rom.

Every curve follows one convention: points are arrays of shape ``(n, d)``, the parameter
runs over ``t ∈ [0, 1]``, ``curve(t)`` gives ``(d,)`` or ``(m, d)`` and
``curve.derivative(t, order)`` its derivatives. The mathematics imports only numpy.
"""

from .bezier import BezierCurve, bernstein, bernstein_basis, de_casteljau
from .bspline import BSpline, bspline_basis, bspline_knots, de_boor
from .cardinal import CardinalSpline, CatmullRomSpline, cardinal_tangents, catmull_rom
from .cubic_spline import CubicSpline, TridiagonalSystem, solve_tridiagonal
from .curve import Curve, PiecewisePolynomial, PolynomialCurve
from .geometry import (
    ArcLengthTable,
    ArcLengthWarning,
    Continuity,
    arc_length,
    continuity,
    curvature,
    parameter_at_length,
    unit_normal,
    unit_tangent,
)
from .hermite import CubicHermite, CubicHermiteSpline, hermite_basis
from .kochanek_bartels import KochanekBartels
from .linear import PiecewiseLinear, lerp
from .polynomial import (
    BarycentricPolynomial,
    IllConditionedWarning,
    chebyshev_nodes,
    fit_polynomial,
    interpolate_polynomial,
    polynomial_from_constraints,
    vandermonde,
)
from .rational import RationalBezierCurve, circular_arc

__version__ = "0.1.0"

__all__ = [
    "ArcLengthTable",
    "ArcLengthWarning",
    "BarycentricPolynomial",
    "BezierCurve",
    "CardinalSpline",
    "CatmullRomSpline",
    "Continuity",
    "CubicHermite",
    "CubicHermiteSpline",
    "Curve",
    "IllConditionedWarning",
    "PiecewiseLinear",
    "PiecewisePolynomial",
    "PolynomialCurve",
    "arc_length",
    "bernstein",
    "bernstein_basis",
    "cardinal_tangents",
    "catmull_rom",
    "chebyshev_nodes",
    "continuity",
    "curvature",
    "de_casteljau",
    "fit_polynomial",
    "hermite_basis",
    "interpolate_polynomial",
    "lerp",
    "parameter_at_length",
    "polynomial_from_constraints",
    "unit_normal",
    "unit_tangent",
    "vandermonde",
    # C² curves, B-splines, Kochanek–Bartels and rational Bézier curves
    "CubicSpline",
    "TridiagonalSystem",
    "solve_tridiagonal",
    "BSpline",
    "bspline_basis",
    "bspline_knots",
    "de_boor",
    "KochanekBartels",
    "RationalBezierCurve",
    "circular_arc",
]
