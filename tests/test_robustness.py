"""No silent wrong answers: each class of input that once gave one, as a property.

Every test here draws many inputs of one class (shared arrays, cusps, extreme magnitudes,
scaled and moved joins, flags, orders and degrees, far extrapolation, odd number types)
and checks the answer against an independent oracle (scipy.integrate.quad, closed forms,
a fresh curve) or a clear error. Each one records which states it reached
(``hypothesis.event``) and pushes towards the worst case (``hypothesis.target``); the
``reached`` fixture then asserts that the interesting states were drawn often enough.
"""

from __future__ import annotations

import math
import re
import warnings
from collections import Counter
from decimal import Decimal
from fractions import Fraction

import numpy as np
import numpy.polynomial.polynomial as P
import pytest
from conftest import examples
from hypothesis import HealthCheck, event, example, given, settings, target
from hypothesis import strategies as st
from scipy.integrate import quad

import splinelab as sl

COORDINATE = st.floats(-10, 10, allow_nan=False, allow_infinity=False)


def points_strategy(n_min: int, n_max: int, dimension: int = 2):
    return st.integers(n_min, n_max).flatmap(
        lambda n: st.lists(
            st.lists(COORDINATE, min_size=dimension, max_size=dimension),
            min_size=n,
            max_size=n,
        )
    )


def spread(n: int, seed: int, dimension: int = 2) -> np.ndarray:
    """Points with distinct neighbours (every family accepts them)."""
    rng = np.random.default_rng(seed)
    steps = rng.normal(size=(n, dimension)) + 0.5
    return np.cumsum(steps, axis=0)


# -------------------------------------------------------------- curves own their data
FAMILIES = {
    "PolynomialCurve": lambda a: sl.PolynomialCurve(a),
    "PiecewisePolynomial": lambda a: sl.PiecewisePolynomial(a.reshape(2, -1, a.shape[1])[:, :2]),
    "PiecewiseLinear": lambda a: sl.PiecewiseLinear(a),
    "BezierCurve": lambda a: sl.BezierCurve(a),
    "BarycentricPolynomial": lambda a: sl.BarycentricPolynomial(a),
    "interpolate_polynomial": lambda a: sl.interpolate_polynomial(a),
    "fit_polynomial": lambda a: sl.fit_polynomial(a, degree=2),
    "CubicHermite": lambda a: sl.CubicHermite(a[0], a[1], a[2], a[3]),
    "CardinalSpline": lambda a: sl.CardinalSpline(a, k=0.3, ends="reflect"),
    "CardinalSpline closed": lambda a: sl.CardinalSpline(a, closed=True),
    "CatmullRomSpline": lambda a: sl.CatmullRomSpline(a, alpha=0.5),
    "catmull_rom chordal": lambda a: sl.catmull_rom(a, alpha=1.0, ends="reflect"),
}


def _exposed_arrays(curve) -> dict[str, np.ndarray]:
    """Every array a curve exposes as a public attribute or property."""
    found = {}
    for name in dir(curve):
        if name.startswith("_"):
            continue
        try:
            value = getattr(curve, name)
        except ValueError:  # e.g. the coefficients of a huge degree: refused clearly
            continue
        if isinstance(value, np.ndarray):
            found[name] = value
    return found


@settings(max_examples=examples(200), deadline=None)
@given(
    family=st.sampled_from(sorted(FAMILIES)),
    seed=st.integers(0, 2**16),
    evaluate_first=st.booleans(),
    edit=st.sampled_from(["add", "scale", "replace row"]),
)
def test_a_curve_never_follows_edits_of_the_callers_array(family, seed, evaluate_first, edit):
    given_points = spread(6, seed)
    original = given_points.copy()
    t = np.linspace(0, 1, 9)
    curve = FAMILIES[family](given_points)
    if evaluate_first:
        curve(t)
        curve.derivative(t, 2)
    if edit == "add":
        given_points[2] += 10.0
    elif edit == "scale":
        given_points *= 3.0
    else:
        given_points[0] = given_points[-1]
    fresh = FAMILIES[family](original)
    event(f"{family}, evaluated first: {evaluate_first}")
    np.testing.assert_array_equal(curve(t), fresh(t))
    np.testing.assert_array_equal(curve.derivative(t, 1), fresh.derivative(t, 1))
    if hasattr(curve, "sample"):
        np.testing.assert_array_equal(curve.sample(4), fresh.sample(4))


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_every_array_a_curve_exposes_is_read_only(family):
    curve = FAMILIES[family](spread(6, seed=1))
    curve(0.5)  # caches filled
    arrays = _exposed_arrays(curve)
    assert arrays, family
    for name, array in arrays.items():
        assert not array.flags.writeable, f"{family}.{name} can be edited"
        with pytest.raises(ValueError, match="read-only"):
            array.flat[0] = 1.0
    for name in ("points", "knots", "coefficients", "control_points", "tangents"):
        if name in arrays:
            with pytest.raises(AttributeError):
                setattr(curve, name, arrays[name] + 1.0)


def test_the_segments_and_halves_of_a_curve_own_their_data_too():
    spline = sl.catmull_rom(spread(6, seed=2))
    piece = spline.segment(1)
    assert not piece.coefficients.flags.writeable
    assert not piece.p0.flags.writeable
    left, _ = sl.BezierCurve(spread(5, seed=3)).split(0.3)
    assert not left.control_points.flags.writeable
    assert not sl.BezierCurve(spread(5, seed=3)).hodograph().control_points.flags.writeable


# ------------------------------------------------- arc length across cusps, turn-backs
def _quad_length(curve, t0: float, t1: float, splits) -> float:
    """scipy's adaptive quadrature, told where the speed has its kinks."""
    edges = sorted({t0, t1, *[s for s in splits if t0 < s < t1]})

    def speed(t: float) -> float:
        return float(np.linalg.norm(curve.derivative(t)))

    total = 0.0
    for a, b in zip(edges[:-1], edges[1:]):
        value, _ = quad(speed, a, b, epsabs=0.0, epsrel=1e-13, limit=200)
        total += value
    return total


@settings(max_examples=examples(150), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    coefficients=st.lists(
        st.lists(st.floats(-3, 3), min_size=2, max_size=2), min_size=4, max_size=6
    ),
    cusp=st.floats(0.02, 0.98),
    bounds=st.tuples(st.floats(0, 1), st.floats(0, 1)),
    one_dimensional=st.booleans(),
)
@example(  # the issue's example: the Bézier cusp at t = 1/2, measured up to 0.995
    coefficients=sl.BezierCurve([[0, 0], [1, 1], [0, 1], [1, 0]]).coefficients.tolist(),
    cusp=0.5,
    bounds=(0.0, 0.995),
    one_dimensional=False,
)
@example(  # the thorough profile's: a turn-back whose c'·c'' has a leading 1e-12, so the
    # companion matrix put its root 2e-5 off (the core now polishes roots by Newton steps)
    coefficients=[[0.0, 0.0], [0.0, 0.0], [0.0, 0.25], [0.0, 1e-13]],
    cusp=0.02,
    bounds=(0.0, 1.0),
    one_dimensional=False,
)
def test_arc_length_is_accurate_across_a_cusp_or_a_turn_back(
    coefficients, cusp, bounds, one_dimensional
):
    a = np.array(coefficients)
    if one_dimensional:  # a turn-back: the point runs back along its own track
        a = a[:, :1]
    # shift a_1 so that c'(cusp) = 0: a cusp in the plane, a turn-back on the line
    a[1] -= sl.PolynomialCurve(a).derivative(cusp)
    curve = sl.PolynomialCurve(a)
    t0, t1 = sorted(bounds)
    if t1 - t0 < 1e-3 or np.abs(a[2:]).max() < 1e-2:
        return
    # the speed's kinks: the cusp, and where a coordinate turns back (on the line, every
    # zero of x' is one; in the plane, a near-zero of the speed is hard for quad too)
    turns = []
    for column in a.T:  # low to high powers; the negligible highest ones dropped
        d = P.polyder(column)
        d = P.polytrim(d, 1e-12 * np.abs(d).max(initial=0.0))
        if d.size > 1 and d[-1] != 0.0:
            turns += [float(r.real) for r in P.polyroots(d) if abs(r.imag) < 1e-12]
    reference = _quad_length(curve, t0, t1, [cusp, *turns])
    if reference < 1e-6:
        return
    error = abs(sl.arc_length(curve, t0, t1) - reference) / reference
    inside = t0 < cusp < t1
    event(f"{'turn-back' if one_dimensional else 'cusp'} inside the interval: {inside}")
    target(error, label="relative error")
    assert error <= 2e-12, (error, t0, t1, cusp)


def test_arc_length_of_the_bezier_cusp_is_right_on_both_sides():
    cusp = sl.BezierCurve([[0, 0], [1, 1], [0, 1], [1, 0]])
    for t1 in (0.4, 0.5, 0.6, 0.995, 1.0):
        reference = _quad_length(cusp, 0.0, t1, [0.5])
        assert abs(sl.arc_length(cusp, 0.0, t1) - reference) <= 2e-12 * reference


def _collinear_length(x: np.ndarray, direction: np.ndarray) -> float:
    """Closed form: a Catmull-Rom spline through points on a line ``x_i · direction``.

    Each segment is the cubic ``x(u)`` of the Hermite formula; its length is its total
    variation ``Σ |x(u_{k+1}) - x(u_k)|`` between the roots of the quadratic ``x'(u)``.
    """
    m = 0.5 * (x[2:] - x[:-2])  # tangents at x[1] … x[-2]
    p0, p1, m0, m1 = x[1:-2], x[2:-1], m[:-1], m[1:]
    a = 3 * (p1 - p0) - 2 * m0 - m1  # x(u) = p0 + m0 u + a u² + b u³
    b = 2 * (p0 - p1) + m0 + m1
    total = 0.0
    for c0, c1, c2, c3 in zip(p0, m0, a, b):
        roots = [r.real for r in np.roots([3 * c3, 2 * c2, c1]) if abs(r.imag) < 1e-12]
        u = np.array(sorted({0.0, 1.0, *[r for r in roots if 0 < r < 1]}))
        values = c0 + u * (c1 + u * (c2 + u * c3))
        total += float(np.abs(np.diff(values)).sum())
    return total * float(np.linalg.norm(direction))


def test_a_60000_segment_spline_full_of_turn_backs_has_its_exact_length():
    rng = np.random.default_rng(60000)
    x = rng.normal(size=60_003)  # back and forth along one line: turn-backs everywhere
    direction = np.array([0.6, 0.8])
    spline = sl.catmull_rom(x[:, None] * direction + [3.0, -1.0])
    assert spline.n_segments == 60_000
    exact = _collinear_length(x, direction)
    with warnings.catch_warnings():
        warnings.simplefilter("error", sl.ArcLengthWarning)  # no silent or loud cap
        length = sl.arc_length(spline)
    assert abs(length - exact) <= 1e-12 * exact, abs(length - exact) / exact


def test_the_work_limit_is_said_not_hidden(monkeypatch):
    from splinelab import geometry

    monkeypatch.setattr(geometry, "_MAX_INTERVALS", 4)
    monkeypatch.setattr(geometry, "_MAX_INTERVALS_PER_START", 1)
    curve = sl.BezierCurve([[0, 0], [1, 1], [0, 1], [1, 0], [3, 3], [0, 0.1]])
    with pytest.warns(sl.ArcLengthWarning, match=r"may be off by up to about \d"):
        sl.arc_length(curve)


# ---------------------------------------------------------------------- magnitudes
SCALE = st.integers(-300, 300)


@settings(max_examples=examples(120), deadline=None)
@given(exponent=SCALE, alpha=st.sampled_from([0.0, 0.5, 1.0]), seed=st.integers(0, 1000))
@example(exponent=154, alpha=0.5, seed=0)
@example(exponent=-300, alpha=0.5, seed=0)
@example(exponent=300, alpha=1.0, seed=0)
def test_every_result_scales_with_the_drawing(exponent, alpha, seed):
    s = 10.0**exponent
    points = spread(6, seed)
    unit = sl.catmull_rom(points, alpha=alpha, ends="reflect")
    scaled = sl.catmull_rom(points * s, alpha=alpha, ends="reflect")
    t = np.linspace(0, 1, 7)
    event(f"scale 1e{exponent // 100 * 100:+d} to 1e{exponent // 100 * 100 + 99:+d}")
    np.testing.assert_allclose(scaled(t) / s, unit(t), rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(sl.unit_tangent(scaled, t), sl.unit_tangent(unit, t), atol=1e-13)
    # near an inflection the curvature is a difference of products: its error is a few
    # ulps of the curve's largest curvature, not of the tiny value itself
    kappa = sl.curvature(unit, t)
    np.testing.assert_allclose(
        sl.curvature(scaled, t) * s, kappa, rtol=1e-12, atol=1e-12 * np.abs(kappa).max()
    )
    assert math.isclose(sl.arc_length(scaled) / s, sl.arc_length(unit), rel_tol=1e-12)
    bezier = sl.BezierCurve(points * s)
    assert math.isclose(
        sl.arc_length(bezier) / s, sl.arc_length(sl.BezierCurve(points)), rel_tol=1e-12
    )
    halves = (sl.BezierCurve(points[:3] * s), sl.BezierCurve(points[2:5] * s))
    assert sl.continuity(*halves) == sl.continuity(
        sl.BezierCurve(points[:3]), sl.BezierCurve(points[2:5])
    )


def test_points_too_large_for_their_tangents_say_so():
    huge = np.array([[0.0, 0.0], [1.5e308, 0.0], [-1.5e308, 0.0], [1.5e308, 0.0]])
    with pytest.raises(ValueError, match="points are too large: the coefficients overflow"):
        sl.CardinalSpline(huge)(0.5)
    with pytest.raises(ValueError, match="points are too large: the tangents overflow"):
        sl.cardinal_tangents(huge[[1, 0, 2]])  # P_2 - P_0 = -3e308
    with pytest.raises(ValueError, match="points are too large: the mirror points"):
        sl.CardinalSpline(huge[1:], ends="reflect")


# -------------------------------------------------------------- tolerances of joins
JOINS = ("C^0 only", "C^1", "C^2", "G^1 only")
EXPECTED = {"C^0 only": (0, 0), "C^1": (1, 1), "C^2": (2, 2), "G^1 only": (0, 1)}


def _join(kind: str, left: np.ndarray, free: np.ndarray, ratio: float):
    _, p1, p2, p3 = left
    q0 = p3
    if kind == "C^0 only":
        q1 = free[0]
    elif kind == "G^1 only":
        q1 = p3 + ratio * (p3 - p2)
    else:
        q1 = p3 + (p3 - p2)
    q2 = (p3 - 2 * p2 + p1) + 2 * q1 - q0 if kind == "C^2" else free[1]
    return left, np.array([q0, q1, q2, free[2]])


@settings(max_examples=examples(200), deadline=None)
@given(
    kind=st.sampled_from(JOINS),
    seed=st.integers(0, 10**6),
    exponent=st.integers(-200, 200),
    shift=st.floats(-1e3, 1e3),
    ratio=st.floats(0.2, 5.0).filter(lambda r: abs(r - 1) > 0.05),
)
@example(kind="C^0 only", seed=0, exponent=-10, shift=0.0, ratio=2.0)
def test_continuity_is_the_same_at_any_scale_and_place(kind, seed, exponent, shift, ratio):
    rng = np.random.default_rng(seed)
    left, right = _join(kind, rng.uniform(-5, 5, (4, 2)), rng.uniform(-5, 5, (3, 2)), ratio)
    if min(np.linalg.norm(left[3] - left[2]), np.linalg.norm(right[1] - right[0])) < 0.3:
        return  # a nearly stopped end: its direction is not well defined
    s = 10.0**exponent
    found = sl.continuity(
        sl.BezierCurve(left * s + shift * s), sl.BezierCurve(right * s + shift * s)
    )
    event(kind)
    assert (found.parametric, found.geometric) == EXPECTED[kind], (kind, str(found))


@settings(max_examples=examples(100), deadline=None)
@given(exponent=st.integers(-300, 300), gap=st.floats(1e-6, 1e3), seed=st.integers(0, 100))
def test_ends_apart_by_more_than_tol_of_the_drawing_do_not_meet(exponent, gap, seed):
    s = 10.0**exponent
    points = spread(4, seed) * s
    left = sl.BezierCurve(points)
    size = np.ptp(points, axis=0).max()
    right = sl.BezierCurve(points[::-1] + [gap * size, 0.0])
    event(f"gap ≥ 1: {gap >= 1}")
    assert sl.continuity(left, right).parametric == -1


def test_the_issues_joins():
    tiny = 1e-10
    corner = sl.continuity(
        sl.PiecewiseLinear([[0, 0], [tiny, 0]]), sl.PiecewiseLinear([[tiny, 0], [tiny, tiny]])
    )
    assert str(corner) == "C^0, G^0"
    apart = sl.continuity(
        sl.PiecewiseLinear([[0, 0], [1, 0]]), sl.PiecewiseLinear([[1e300, 0], [2e300, 0]])
    )
    assert apart.parametric == -1


@pytest.mark.parametrize("tol", [-1, -1e-12, 1.0, 2.5])
def test_continuity_refuses_a_tolerance_outside_0_1(tol):
    line = sl.PiecewiseLinear([[0, 0], [1, 0]])
    with pytest.raises(ValueError, match=r"tol must be a relative tolerance in \[0, 1\)"):
        sl.continuity(line, line, tol=tol)


# ------------------------------------------------------------------------ flags
NOT_A_BOOL = st.one_of(
    st.text(max_size=5),
    st.integers(),
    st.floats(allow_nan=False),
    st.none(),
    st.lists(st.booleans(), min_size=1, max_size=3).map(np.array),
)
FLAGGED = {
    "closed": lambda v: sl.CardinalSpline(spread(5, 0), closed=v),
    "closed ": lambda v: sl.catmull_rom(spread(5, 0), closed=v),
    "closed  ": lambda v: sl.cardinal_tangents(spread(5, 0), closed=v),
    "closed   ": lambda v: sl.geometry.line_crossings(spread(5, 0), [0, 0], [1, 1], closed=v),
    "extrapolate": lambda v: sl.BezierCurve(spread(3, 0), extrapolate=v),
    "extrapolate ": lambda v: sl.PiecewiseLinear(spread(3, 0), extrapolate=v),
    "extrapolate  ": lambda v: sl.interpolate_polynomial(spread(3, 0), extrapolate=v),
    "extrapolate   ": lambda v: sl.bernstein_basis(3, 0.5, extrapolate=v),
    "extrapolate    ": lambda v: sl.hermite_basis(0.5, extrapolate=v),
    "extrapolate     ": lambda v: sl.CatmullRomSpline(spread(5, 0), 0.5, extrapolate=v),
}


@settings(max_examples=examples(200), deadline=None)
@given(flag=st.sampled_from(sorted(FLAGGED)), value=NOT_A_BOOL)
@example(flag="closed", value="no")
@example(flag="extrapolate", value="no")
def test_a_flag_that_is_not_a_bool_is_a_type_error_naming_it(flag, value):
    event(type(value).__name__)
    with pytest.raises(TypeError, match=rf"{flag.strip()} must be True or False, got"):
        FLAGGED[flag](value)


@pytest.mark.parametrize("flag", sorted(FLAGGED))
def test_a_bool_flag_and_numpys_bool_are_accepted(flag):
    for value in (True, False, np.True_, np.False_):
        FLAGGED[flag](value)


# ------------------------------------------------------- orders, degrees, far out
ORDERED = {
    "PiecewiseLinear": lambda: sl.PiecewiseLinear(spread(5, 0)),
    "CardinalSpline": lambda: sl.CardinalSpline(spread(6, 0)),
    "PolynomialCurve": lambda: sl.interpolate_polynomial(spread(5, 0)),
    "BarycentricPolynomial": lambda: sl.BarycentricPolynomial(spread(5, 0)),
    "BezierCurve": lambda: sl.BezierCurve(spread(5, 0)),
    "CubicHermite": lambda: sl.CubicHermite([0, 0], [1, 0], [1, 1], [1, -1]),
}


@settings(max_examples=examples(100), deadline=None)
@given(family=st.sampled_from(sorted(ORDERED)), extra=st.integers(1, 10**5))
@example(family="PiecewiseLinear", extra=599)
def test_derivatives_above_the_degree_are_zero(family, extra):
    curve = ORDERED[family]()
    order = curve.degree + extra
    t = np.linspace(0, 1, 5)
    event(f"order above the degree by {'< 100' if extra < 100 else '>= 100'}")
    np.testing.assert_array_equal(curve.derivative(t, order), np.zeros((5, curve.dimension)))
    if hasattr(curve, "sample"):
        np.testing.assert_array_equal(curve.sample(2, order), 0.0)


@settings(max_examples=examples(25), deadline=None)
@given(degree=st.integers(1000, 3000), seed=st.integers(0, 100), t=st.floats(0, 1))
@example(degree=1100, seed=0, t=0.3)
def test_bezier_curves_of_any_degree_agree_with_de_casteljau(degree, seed, t):
    points = np.random.default_rng(seed).normal(size=(degree + 1, 2))
    curve = sl.BezierCurve(points)
    event(f"degree above 1029 (binomials overflow a float): {degree > 1029}")
    reference = sl.de_casteljau(points, t)[-1][0]
    scale = np.abs(points).max()
    assert np.abs(curve(t) - reference).max() <= 1e-12 * degree * scale


@settings(max_examples=examples(40), deadline=None)
@given(n=st.integers(1001, 400_000), t=st.floats(0, 1))
def test_the_bernstein_basis_of_a_huge_degree_sums_to_one(n, t):
    basis = sl.bernstein_basis(n, t)
    event(f"n >= 1e5: {n >= 100_000}")
    assert abs(basis.sum() - 1.0) <= 1e-10
    i = int(np.argmax(basis))
    assert math.isclose(basis[i], sl.bernstein(n, i, t), rel_tol=1e-9)


def test_huge_requests_are_refused_clearly_not_hung():
    with pytest.raises(ValueError, match=r"would hold 10,000,001 values"):
        sl.bernstein_basis(10**7, 0.5)
    line = sl.BezierCurve(np.linspace(0, 1, 1001)[:, None])
    with pytest.raises(ValueError, match=r"order-999 derivative at t=0\.5: too large for a float"):
        line.derivative(0.5, 999)
    with pytest.raises(ValueError, match="monomial coefficients of this degree-1100 curve"):
        _ = sl.BezierCurve(np.ones((1101, 2))).coefficients
    polynomial = sl.BarycentricPolynomial(np.random.default_rng(0).normal(size=(1001, 1)))
    with pytest.raises(ValueError, match="too large for a float"):  # no RecursionError
        polynomial.derivative(0.5, 999)
    with pytest.raises(ValueError, match=r"vandermonde\(nodes, degree=1000, derivative=999\)"):
        sl.vandermonde([2.0], degree=1000, derivative=999)


@settings(max_examples=examples(150), deadline=None)
@given(
    exponent=st.floats(0, 300),
    side=st.sampled_from([-1.0, 1.0]),
    family=st.sampled_from(["CardinalSpline", "PiecewiseLinear"]),
)
@example(exponent=19.0, side=1.0, family="CardinalSpline")  # t·S past 2⁶³
def test_far_extrapolation_continues_the_end_segment(exponent, side, family):
    points = spread(6, seed=4)
    if family == "CardinalSpline":
        curve = sl.CardinalSpline(points, extrapolate=True)
    else:
        curve = sl.PiecewiseLinear(points, extrapolate=True)
    t = side * 10.0**exponent
    end = curve.segment(-1 if side > 0 else 0)
    polynomial = sl.PolynomialCurve(end.coefficients, extrapolate=True)
    u = t * curve.n_segments - (curve.n_segments - 1 if side > 0 else 0)
    try:
        expected = polynomial(u)
    except ValueError:
        event("overflows: a clear error")
        with pytest.raises(ValueError, match="too large for a float"):
            curve(t)
        return
    event("finite")
    np.testing.assert_allclose(curve(t), expected, rtol=1e-12)


# -------------------------------------------------------------------- messages
@settings(max_examples=examples(60), deadline=None)
@given(
    values=st.lists(
        st.tuples(st.fractions(max_denominator=1000), st.decimals(-100, 100, places=3)),
        min_size=2,
        max_size=6,
    )
)
def test_fractions_and_decimals_are_numbers(values):
    as_objects = np.array(values, dtype=object)
    as_floats = np.array([[float(a), float(b)] for a, b in values])
    event(f"{len(values)} points")
    np.testing.assert_array_equal(sl.BezierCurve(as_objects)(0.3), sl.BezierCurve(as_floats)(0.3))
    np.testing.assert_array_equal(sl.BezierCurve(values)(0.3), sl.BezierCurve(as_floats)(0.3))


def test_object_arrays_that_are_not_numbers_name_what_they_hold():
    with pytest.raises(TypeError, match=r"points must contain real numbers, .* holding str 'a'"):
        sl.PiecewiseLinear(np.array([[0, "a"], [1, 2]], dtype=object))
    with pytest.raises(TypeError, match="holding complex"):
        sl.PiecewiseLinear(np.array([[0, 1j], [1, 2]], dtype=object))
    assert sl.PiecewiseLinear([[Fraction(1, 3), Decimal("2.5")], [1, 2]])(0.0)[1] == 2.5


@settings(max_examples=examples(100), deadline=None)
@given(
    n=st.integers(4, 8),
    where=st.integers(0, 7),
    mode=st.sampled_from(["control", "reflect", "closed"]),
    alpha=st.sampled_from([0.5, 1.0]),
)
def test_coincident_points_are_named_as_the_caller_numbers_them(n, where, mode, alpha):
    points = spread(n, seed=n)
    i = where % n
    j = (i + 1) % n
    if mode != "closed" and j == 0:
        i, j = n - 2, n - 1
    points[j] = points[i]
    closed = mode == "closed"
    ends = "control" if closed else mode
    if mode == "control" and (i == 0 or j == n - 1):
        event("an end step of ends='control'")
    with pytest.raises(ValueError, match="coincide") as info:
        sl.CatmullRomSpline(points, alpha, ends=ends, closed=closed)
    message = str(info.value)
    named = [int(k) for k in re.findall(r"P_(-?\d+)", message)]
    assert len(named) == 2, message
    assert all(0 <= k < n for k in named), message
    a, b = named
    np.testing.assert_array_equal(points[a], points[b])
    event(f"{mode}: the pair P_{a}, P_{b} named")


def test_a_scalar_nan_has_no_index():
    with pytest.raises(ValueError, match=r"^t must be finite, got nan$"):
        sl.BezierCurve(spread(3, 0))(float("nan"))
    with pytest.raises(ValueError, match=r"^t must be finite, got nan$"):
        sl.BezierCurve(spread(3, 0))(np.float64("nan"))
    with pytest.raises(ValueError, match=r"index \(1,\)"):
        sl.BezierCurve(spread(3, 0))([0.5, float("nan")])


# ------------------------------------------------------ the states really reached
def test_the_properties_reach_the_states_they_claim():
    """Run two of the properties again and count their events: every state is drawn."""
    counts: Counter[str] = Counter()
    import hypothesis.control

    original = hypothesis.control.event

    def counting(value, payload=""):
        counts[str(value)] += 1
        return original(value, payload)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(__import__(__name__), "event", counting)
        test_continuity_is_the_same_at_any_scale_and_place()
        test_a_curve_never_follows_edits_of_the_callers_array()
    for kind in JOINS:
        assert counts[kind] >= 10, counts
    evaluated = sum(v for k, v in counts.items() if k.endswith("evaluated first: True"))
    fresh = sum(v for k, v in counts.items() if k.endswith("evaluated first: False"))
    assert evaluated >= 20, counts
    assert fresh >= 20, counts
    families = {key.split(", evaluated")[0] for key in counts if "evaluated" in key}
    assert families == set(FAMILIES), counts


# ---------------------------------------------------------------- the module graph
def test_the_mathematics_has_no_import_cycle():
    """Each core module imports only modules above it in one order (no cycle)."""
    import ast
    from pathlib import Path

    package = Path(sl.__file__).parent
    core = ["_validation", "curve", "linear", "hermite", "polynomial", "bezier", "cardinal"]
    core += ["geometry"]
    graph = {}
    for name in core:
        tree = ast.parse((package / f"{name}.py").read_text())
        graph[name] = {
            node.module
            for node in ast.walk(tree)
            if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module
        }
    for position, name in enumerate(core):
        assert graph[name] <= set(core[:position]), (name, graph[name])
    assert "polynomial" not in graph["curve"]
    assert "bezier" not in graph["geometry"]  # so that bezier may use geometry
