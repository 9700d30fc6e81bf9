"""Rational Bézier curves: the circle in closed form, scipy's BPoly for equal weights, and
exact rational arithmetic (fractions.Fraction) for derivatives of any order.
"""

import math
from fractions import Fraction

import numpy as np
import pytest
from conftest import assert_close, bpoly, coordinate, scale_of
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import splinelab as sl


def _arc_closed_form(angle, t):
    """The rational quadratic arc from -θ/2 to θ/2 passes the angle φ(t) with
    tan(φ/2) = tan(θ/4) (2t - 1), so c = (cos φ, sin φ) and c' = φ' (-sin φ, cos φ)."""
    q = math.tan(angle / 4)
    phi = 2 * np.arctan(q * (2 * t - 1))
    dphi = 4 * q / (1 + (q * (2 * t - 1)) ** 2)
    return phi, dphi


def test_circular_arc_is_exact_against_the_closed_form():
    reached = set()

    @given(
        st.floats(0.01, 3.1),
        st.sampled_from([1.0, -1.0]),
        st.floats(1e-3, 1e3),
        arrays(np.float64, 2, elements=coordinate),
        st.floats(-7.0, 7.0),
    )
    def check(size, sign, radius, center, start):
        angle = sign * size
        arc = sl.circular_arc(angle, radius, center, start)
        assert_close(arc.weights, np.array([1.0, math.cos(angle / 2), 1.0]), 1e-16)
        t = np.linspace(0.0, 1.0, 33)
        phi, dphi = _arc_closed_form(abs(angle), t)
        direction = start + angle / 2 + sign * phi
        unit = np.column_stack([np.cos(direction), np.sin(direction)])
        tangent = sign * np.column_stack([-np.sin(direction), np.cos(direction)])
        scale = scale_of(center) + radius
        assert_close(arc(t), center + radius * unit, 2e-15, scale)
        assert_close(arc.derivative(t), radius * dphi[:, None] * tangent, 1e-14, scale * 4)
        distance = np.linalg.norm(arc(t) - center, axis=1)
        assert_close(distance, np.full(t.size, radius), 2e-15, scale)
        reached.add("near a half circle" if size > 3.0 else "tiny" if size < 0.1 else "arc")
        reached.add("clockwise" if sign < 0 else "counter-clockwise")

    check()
    assert {"near a half circle", "tiny", "arc", "clockwise", "counter-clockwise"} <= reached


def test_four_quarter_arcs_close_the_circle_with_continuous_tangents():
    arcs = [sl.circular_arc(np.pi / 2, 2.0, (1.0, -1.0), k * np.pi / 2) for k in range(4)]
    for a, b in zip(arcs, arcs[1:] + arcs[:1]):
        assert_close(a(1.0), b(0.0), 1e-15, 3.0)
        assert_close(a.derivative(1.0), b.derivative(0.0), 1e-14, 10.0)


def test_equal_weights_give_the_polynomial_bezier_curve():
    rng = np.random.default_rng(4)
    t = np.linspace(0.0, 1.0, 21)
    for degree in range(0, 8):
        points = rng.normal(size=(degree + 1, 3))
        weight = rng.uniform(0.1, 10.0)
        curve = sl.RationalBezierCurve(points, np.full(degree + 1, weight))
        oracle = bpoly(points)
        for order in range(0, degree + 2):
            expected = oracle(t, order) if order <= degree else np.zeros((t.size, 3))
            assert_close(curve.derivative(t, order), expected, 1e-11, scale_of(expected, points))


def _exact_derivatives(points, weights, t, orders):
    """d^k/dt^k of Σ w_i B_i P_i / Σ w_i B_i at a rational t, in exact arithmetic.

    The numerator N_k of the k-th derivative over the denominator D^(k+1) obeys
    N_{k+1} = N_k' D - (k + 1) N_k D' (the quotient rule, applied k times).
    """
    n = len(weights) - 1

    def bernstein_poly(i):  # coefficients, ascending powers of t
        poly = [Fraction(0)] * (n + 1)
        for j in range(n - i + 1):  # C(n, i) t^i (1 - t)^(n-i)
            poly[i + j] += math.comb(n, i) * math.comb(n - i, j) * (-1) ** j
        return poly

    def add(a, b):
        out = [Fraction(0)] * max(len(a), len(b))
        for i, x in enumerate(a):
            out[i] += x
        for i, x in enumerate(b):
            out[i] += x
        return out

    def mul(a, b):
        out = [Fraction(0)] * (len(a) + len(b) - 1)
        for i, x in enumerate(a):
            for j, y in enumerate(b):
                out[i + j] += x * y
        return out

    def scale(a, s):
        return [x * s for x in a]

    def diff(a):
        return [i * a[i] for i in range(1, len(a))] or [Fraction(0)]

    def value(a, x):
        return sum(c * x**i for i, c in enumerate(a))

    w = [Fraction(x) for x in weights]
    denominator = [Fraction(0)]
    for i in range(n + 1):
        denominator = add(denominator, scale(bernstein_poly(i), w[i]))
    results = {}
    for c in range(points.shape[1]):
        numerator = [Fraction(0)]
        for i in range(n + 1):
            numerator = add(numerator, scale(bernstein_poly(i), w[i] * Fraction(points[i, c])))
        current = numerator
        for k in range(max(orders) + 1):
            if k in orders:
                results[(k, c)] = value(current, t) / value(denominator, t) ** (k + 1)
            current = add(
                mul(diff(current), denominator), scale(mul(current, diff(denominator)), -(k + 1))
            )
    return np.array([[float(results[(k, c)]) for c in range(points.shape[1])] for k in orders])


def test_derivatives_of_any_order_against_exact_rational_arithmetic():
    reached = set()

    @given(
        st.integers(1, 5),
        st.data(),
        st.sampled_from([Fraction(0), Fraction(1, 3), Fraction(1, 2), Fraction(7, 8), Fraction(1)]),
    )
    def check(degree, data, t):
        points = data.draw(arrays(np.float64, (degree + 1, 2), elements=st.integers(-8, 8)))
        weights = data.draw(st.lists(st.integers(1, 16), min_size=degree + 1, max_size=degree + 1))
        weights = np.array(weights, dtype=float) / 4
        curve = sl.RationalBezierCurve(points, weights)
        orders = list(range(0, degree + 3))
        expected = _exact_derivatives(points, weights, t, orders)
        for k in orders:
            actual = curve.derivative(float(t), k)
            tolerance = 1e-13 * math.factorial(k) * 8**k
            assert_close(actual, expected[k], tolerance, scale_of(expected[k], points))
        reached.add(f"degree {degree}")
        if len(set(weights.tolist())) > 1:
            reached.add("unequal weights")

    check()
    assert {f"degree {p}" for p in range(1, 6)} | {"unequal weights"} <= reached, reached


def test_a_larger_weight_pulls_the_curve_towards_its_point():
    points = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
    distances = []
    for weight in (0.0, 0.25, 1.0, 4.0, 100.0):
        curve = sl.RationalBezierCurve(points, [1.0, weight, 1.0])
        distances.append(np.linalg.norm(curve(0.5) - points[1]))
    assert all(a > b for a, b in zip(distances, distances[1:]))
    assert_close(sl.RationalBezierCurve(points, [1, 0, 1])(0.5), np.array([1.0, 0.0]), 1e-15)


def test_homogeneous_form_projects_to_the_curve():
    points = np.random.default_rng(5).normal(size=(4, 2))
    weights = np.array([1.0, 2.0, 0.5, 3.0])
    curve = sl.RationalBezierCurve(points, weights)
    lifted = curve.homogeneous()
    t = np.linspace(0, 1, 9)
    projected = lifted(t)[:, :2] / lifted(t)[:, 2:]
    assert_close(projected, curve(t), 1e-14)
    assert lifted.dimension == 3


@pytest.mark.parametrize("scale", [1e-300, 1e300])
def test_any_scale_of_points_and_weights(scale):
    points = np.random.default_rng(6).normal(size=(3, 2))
    weights = np.array([1.0, 0.3, 2.0])
    t = np.linspace(0, 1, 11)
    unit = sl.RationalBezierCurve(points, weights)
    for curve in (
        sl.RationalBezierCurve(points * scale, weights),
        sl.RationalBezierCurve(points, weights * scale),
    ):
        factor = scale if curve.control_points[0, 0] != points[0, 0] else 1.0
        assert_close(curve(t) / factor, unit(t), 1e-15, 4.0)
        assert_close(curve.derivative(t, 2) / factor, unit.derivative(t, 2), 1e-13, 100.0)


def test_extrapolation_refuses_a_pole():
    curve = sl.RationalBezierCurve(
        [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1, 0, 1], extrapolate=True
    )
    # with weights (1, 0, 1) the denominator (1-t)² + t² never vanishes: fine far out
    assert np.isfinite(curve(5.0)).all()
    poles = sl.RationalBezierCurve([[0.0, 0.0], [2.0, 1.0]], [1.0, 3.0], extrapolate=True)
    # denominator 1 + 2t: zero at t = -1/2
    with pytest.raises(ValueError, match=r"t = -0.5 is a pole of this rational curve"):
        poles(-0.5)
    with pytest.raises(ValueError, match="too large for a float here"):
        poles.derivative(-0.5 + 2**-50, 60)  # about 60! / (2^-50)^61


def test_the_curve_owns_its_data_and_repr():
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    weights = np.array([1.0, 2.0, 1.0])
    curve = sl.RationalBezierCurve(points, weights)
    before = curve(0.3)
    points[1] = 10
    weights[1] = 0.1
    assert_close(curve(0.3), before, 0.0)
    for array in (curve.control_points, curve.weights):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 0.0
    assert repr(curve) == "RationalBezierCurve(degree=2, dimension=2)"


P3 = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]

BAD = [
    (
        lambda: sl.RationalBezierCurve(P3, [1, 1]),
        ValueError,
        r"weights must hold one number per control point, shape \(3,\), got shape \(2,\)",
    ),
    (
        lambda: sl.RationalBezierCurve(P3, [1, -1, 1]),
        ValueError,
        r"weights must be positive \(an inner weight may be 0\), got weights\[1\] = -1.0",
    ),
    (lambda: sl.RationalBezierCurve(P3, [0, 1, 1]), ValueError, r"got weights\[0\] = 0.0"),
    (lambda: sl.RationalBezierCurve(P3, [1, 1, 0]), ValueError, r"got weights\[2\] = 0.0"),
    (
        lambda: sl.RationalBezierCurve(P3, [1, np.nan, 1]),
        ValueError,
        r"weights must be finite, got nan at index \(1,\)",
    ),
    (lambda: sl.RationalBezierCurve(P3, [1, np.inf, 1]), ValueError, r"weights must be finite"),
    (
        lambda: sl.RationalBezierCurve(P3, ["a", "b", "c"]),
        TypeError,
        r"weights must contain real numbers",
    ),
    (
        lambda: sl.RationalBezierCurve([1, 2, 3], [1, 1, 1]),
        ValueError,
        r"control_points must have shape \(n, d\)",
    ),
    (
        lambda: sl.RationalBezierCurve(P3, [1, 1, 1], extrapolate="no"),
        TypeError,
        r"extrapolate must be True or False",
    ),
    (
        lambda: sl.RationalBezierCurve(P3, [1, 1, 1]).derivative(0.5, 65),
        ValueError,
        r"order must be at most 64 for a rational curve.*got 65",
    ),
    (
        lambda: sl.RationalBezierCurve(P3, [1, 1, 1])(1.5),
        ValueError,
        r"t must lie in the curve's domain \[0, 1\]",
    ),
    (lambda: sl.circular_arc(np.pi), ValueError, r"angle must be in \(-π, π\) and not 0"),
    (lambda: sl.circular_arc(0.0), ValueError, r"angle must be in \(-π, π\) and not 0"),
    (lambda: sl.circular_arc(1.0, radius=0.0), ValueError, r"radius must be positive, got 0.0"),
    (lambda: sl.circular_arc(1.0, center=(0, 0, 0)), ValueError, r"center must have 2 coordinates"),
    (lambda: sl.circular_arc("1"), TypeError, r"angle must be a real number"),
]


@pytest.mark.parametrize(("call", "error", "match"), BAD)
def test_bad_input_names_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()


@given(
    st.integers(-300, 300),
    st.integers(-300, 300),
    st.floats(1e-6, 1.0 - 1e-6) | st.sampled_from([0.0, 1.0]),
)
def test_weights_spanning_any_float_range_give_no_false_pole(low, high, t):
    # with weights spanning more than about 1e300 the scaled denominator underflowed to 0
    weights = [10.0**low, 1.0, 10.0**high]
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    value = sl.RationalBezierCurve(points, weights)(t)
    exact = [
        Fraction(w) * Fraction(math.comb(2, i)) * Fraction(t) ** i * (1 - Fraction(t)) ** (2 - i)
        for i, w in enumerate(weights)
    ]
    expected = [
        float(sum(e * Fraction(p[k]) for e, p in zip(exact, points)) / sum(exact)) for k in range(2)
    ]
    assert_close(value, np.array(expected), 1e-14, 2.0)


@given(st.integers(4, 40), st.integers(0, 2**32 - 1), st.floats(0.0, 1.0))
def test_rational_curves_of_high_degree_are_exact(degree, seed, t):
    rng = np.random.default_rng(seed)
    points = rng.normal(size=(degree + 1, 2))
    points[:, 0] = (-1.0) ** np.arange(degree + 1)
    weights = rng.uniform(0.5, 2.0, degree + 1)
    exact = [
        Fraction(w) * math.comb(degree, i) * Fraction(t) ** i * (1 - Fraction(t)) ** (degree - i)
        for i, w in enumerate(weights)
    ]
    expected = [
        float(sum(e * Fraction(p[k]) for e, p in zip(exact, points)) / sum(exact)) for k in range(2)
    ]
    value = sl.RationalBezierCurve(points, weights)(t)
    assert_close(value, np.array(expected), 64 * degree * 2.2e-16, 4.0)


def test_circular_arc_too_large_names_the_radius_and_the_angle():
    with pytest.raises(ValueError, match=r"radius=1e\+308 with angle=3\.1 .*smaller radius"):
        sl.circular_arc(3.1, 1e308)
