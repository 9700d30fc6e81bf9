"""Cubic Hermite segments, against scipy's CubicHermiteSpline and KroghInterpolator."""

import numpy as np
import pytest
from conftest import (
    assert_close,
    bpoly,
    central_difference,
    coordinate,
    inner_parameter,
    scale_of,
)
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.interpolate import CubicHermiteSpline, KroghInterpolator

import splinelab as sl

T = np.linspace(0.0, 1.0, 33)
geometry = st.integers(1, 3).flatmap(lambda d: arrays(np.float64, (4, d), elements=coordinate))


def _unit_hermite(j):
    """The cubic with values (p0, p1) and slopes (m0, m1) all 0 except the j-th, which is 1."""
    yi = np.zeros(4)  # Krogh order: c(0), c'(0), c(1), c'(1)
    yi[[0, 2, 1, 3][j]] = 1.0
    return KroghInterpolator([0.0, 0.0, 1.0, 1.0], yi)


@pytest.mark.parametrize("derivative", [0, 1, 2, 3, 4])
def test_hermite_basis_functions_meet_their_end_conditions(derivative):
    basis = sl.hermite_basis(T, derivative)
    assert basis.shape == (T.size, 4)
    for j in range(4):
        assert_close(basis[:, j], _unit_hermite(j).derivative(T, derivative), 1e-12, 6.0)
    assert sl.hermite_basis(0.25, derivative).shape == (4,)


def test_hermite_point_weights_sum_to_one_and_extrapolate_only_when_asked():
    basis = sl.hermite_basis(T)
    assert_close(basis[:, 0] + basis[:, 1], np.ones(T.size), 1e-15)
    t = np.array([-1.0, 2.0])
    outside = sl.hermite_basis(t, extrapolate=True)
    for j in range(4):
        assert_close(outside[:, j], _unit_hermite(j)(t), 1e-12, 30.0)
    with pytest.raises(ValueError, match="extrapolate=True"):
        sl.hermite_basis(t)


@given(geometry)
def test_cubic_hermite_matches_cubic_hermite_spline_in_every_derivative(geometry):
    p0, p1, m0, m1 = geometry
    curve = sl.CubicHermite(p0, p1, m0, m1)
    oracle = CubicHermiteSpline([0.0, 1.0], [p0, p1], [m0, m1])
    scale = scale_of(geometry) * 12
    for order in range(5):
        expected = oracle.derivative(order)(T) if order else oracle(T)
        assert_close(curve.derivative(T, order), expected, 1e-13, scale)
    assert_close(curve(0.0), p0, 1e-15, scale)
    assert_close(curve(1.0), p1, 1e-14, scale)
    assert_close(curve.derivative(0.0), m0, 1e-14, scale)
    assert_close(curve.derivative(1.0), m1, 1e-14, scale)


@given(geometry, inner_parameter)
def test_cubic_hermite_derivative_matches_central_differences(geometry, t):
    curve = sl.CubicHermite(*geometry)
    expected = central_difference(curve, [t], 1e-6)
    assert_close(curve.derivative([t]), expected, 1e-7, scale_of(geometry) * 20)


@given(geometry)
def test_cubic_hermite_is_the_bezier_of_to_bezier_and_the_constraint_solution(geometry):
    p0, p1, m0, m1 = geometry
    curve = sl.CubicHermite(p0, p1, m0, m1)
    control = curve.to_bezier()
    assert control.shape == (4, geometry.shape[1])
    scale = scale_of(geometry) * 4
    assert_close(control[[0, 3]], [p0, p1], 0.0)
    assert_close(3 * (control[1] - control[0]), m0, 1e-14, scale)
    assert_close(3 * (control[3] - control[2]), m1, 1e-14, scale)
    assert_close(sl.BezierCurve(control)(T), curve(T), 1e-13, scale)
    assert_close(bpoly(control)(T), curve(T), 1e-13, scale)
    constrained = sl.polynomial_from_constraints([(0, 0, p0), (1, 0, p1), (0, 1, m0), (1, 1, m1)])
    assert_close(constrained.coefficients, curve.coefficients, 1e-13, scale)
    assert_close(sl.hermite_basis(T) @ geometry, curve(T), 1e-13, scale)


def test_cubic_hermite_extrapolates_its_cubic():
    rng = np.random.default_rng(21)
    p0, p1, m0, m1 = rng.normal(size=(4, 2))
    curve = sl.CubicHermite(p0, p1, m0, m1, extrapolate=True)
    oracle = CubicHermiteSpline([0.0, 1.0], [p0, p1], [m0, m1], extrapolate=True)
    t = np.array([-0.8, -0.2, 1.3, 2.0])
    assert_close(curve(t), oracle(t), 1e-13, scale_of(oracle(t)))
    assert_close(curve.derivative(t, 2), oracle.derivative(2)(t), 1e-13, scale_of(oracle(t)) * 6)
    with pytest.raises(ValueError, match="extrapolate=True"):
        sl.CubicHermite(p0, p1, m0, m1)(t)


def test_numbers_make_a_one_dimensional_segment():
    curve = sl.CubicHermite(0.0, 1.0, 0.0, 0.0)  # smoothstep 3t² - 2t³
    assert curve.dimension == 1
    assert_close(curve(T)[:, 0], 3 * T**2 - 2 * T**3, 1e-15)
    assert repr(curve) == "CubicHermite(dimension=1)"


def test_zero_tangents_and_coincident_points_stay_finite():
    point = np.array([1.5, -2.0])
    zero = np.zeros(2)
    curve = sl.CubicHermite(point, point, zero, zero)
    assert_close(curve(T), np.tile(point, (T.size, 1)), 1e-15)
    for order in range(1, 4):
        assert_close(curve.derivative(T, order), np.zeros((T.size, 2)), 0.0)
    assert np.isfinite(curve.to_bezier()).all()


# -- the Hermite family: one piecewise cubic Hermite base, each family its tangents ------


FAMILIES = {
    "cardinal": lambda p: sl.CardinalSpline(p, 0.3, "reflect"),
    "catmull-rom": lambda p: sl.catmull_rom(p, alpha=0.5, ends="reflect"),
    "kochanek-bartels": lambda p: sl.KochanekBartels(p, 0.2, -0.4, 0.3, "duplicate"),
    "cubic": lambda p: sl.CubicSpline(p, "not-a-knot"),
    "closed cubic": lambda p: sl.CubicSpline(p, closed=True),
}


def test_no_family_is_another_one():
    points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0]])
    for make in FAMILIES.values():
        assert isinstance(make(points), sl.CubicHermiteSpline)
    assert not isinstance(sl.CubicSpline(points), sl.CardinalSpline)
    assert not isinstance(sl.KochanekBartels(points), sl.CardinalSpline)
    assert not hasattr(sl.CubicSpline(points), "k")


@given(st.sampled_from(sorted(FAMILIES)), st.integers(5, 12), st.integers(0, 2**32 - 1))
def test_every_family_is_the_hermite_spline_of_its_tangents(family, n, seed):
    points = np.random.default_rng(seed).normal(size=(n, 2))
    curve = FAMILIES[family](points)
    incoming = getattr(curve, "incoming_tangents", None)
    if family == "catmull-rom":  # tangents per unit of knot parameter: Δ_i m_i in u
        segments = [curve.segment(i) for i in range(curve.n_segments)]
        leaving = np.vstack([[s.m0 for s in segments], segments[-1].m1])
        incoming = np.vstack([segments[0].m0, [s.m1 for s in segments]])
    else:
        leaving = curve.tangents
    hermite = sl.CubicHermiteSpline(curve.knots, leaving, incoming)
    t = np.linspace(0.0, 1.0, 97)
    for order in range(4):
        assert_close(
            hermite.derivative(t, order),
            curve.derivative(t, order),
            1e-12,
            scale_of(curve.derivative(t, order)),
        )


@given(st.integers(2, 10), st.integers(0, 2**32 - 1))
def test_cubic_hermite_spline_matches_scipy(n, seed):
    rng = np.random.default_rng(seed)
    knots, tangents = rng.normal(size=(n, 2)), rng.normal(size=(n, 2))
    curve = sl.CubicHermiteSpline(knots, tangents)
    oracle = CubicHermiteSpline(np.arange(n), knots, tangents)  # x = segment index: dc/dx = dc/du
    t = np.linspace(0.0, 1.0, 41)
    segments = n - 1
    for order in range(4):
        expected = oracle(t * segments, order) * float(segments) ** order
        assert_close(curve.derivative(t, order), expected, 1e-12, scale_of(expected))
    assert_close(curve.sample(5), oracle(curve.sample_parameters(5) * segments), 1e-12)


def test_cubic_hermite_spline_refuses_mismatched_tangents():
    with pytest.raises(ValueError, match=r"tangents must have the shape of knots, \(3, 2\)"):
        sl.CubicHermiteSpline([[0, 0], [1, 1], [2, 0]], [[1, 0], [1, 0]])
    with pytest.raises(ValueError, match=r"knots needs at least 2 points|at least 2"):
        sl.CubicHermiteSpline([[0, 0]], [[1, 0]])
