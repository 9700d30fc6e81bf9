"""Bernstein polynomials, de Casteljau and BezierCurve, against scipy's BPoly."""

import math

import numpy as np
import pytest
from conftest import (
    affine_maps,
    assert_close,
    bpoly,
    central_difference,
    inner_parameter,
    parameter,
    point_arrays,
    scale_of,
)
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.interpolate import PPoly

import splinelab as sl

T = np.linspace(0.0, 1.0, 57)
parameters = arrays(np.float64, st.integers(1, 12), elements=parameter)


# --- Bernstein polynomials ------------------------------------------------------------------


@pytest.mark.parametrize("n", [0, 1, 2, 3, 5, 10, 20])
def test_bernstein_polynomials_match_bpoly_with_a_unit_coefficient(n):
    basis = sl.bernstein_basis(n, T)
    assert basis.shape == (T.size, n + 1)
    for i in range(n + 1):
        unit = np.zeros((n + 1, 1))
        unit[i] = 1.0
        expected = bpoly(unit)(T)[:, 0]
        assert_close(sl.bernstein(n, i, T), expected, 1e-14)
        assert_close(basis[:, i], expected, 1e-14)
        assert isinstance(sl.bernstein(n, i, 0.3), float)
        assert sl.bernstein(n, i, 0.3) == pytest.approx(math.comb(n, i) * 0.7 ** (n - i) * 0.3**i)


@given(st.integers(0, 25), parameters)
def test_bernstein_basis_is_a_non_negative_partition_of_unity(n, t):
    basis = sl.bernstein_basis(n, t)
    assert np.all(basis >= 0.0)
    assert_close(basis.sum(axis=1), np.ones(t.size), 1e-13 * (n + 1))


@given(st.integers(0, 12), parameter)
def test_bernstein_basis_of_a_scalar_is_one_row(n, t):
    row = sl.bernstein_basis(n, t)
    assert row.shape == (n + 1,)
    assert_close(row, [sl.bernstein(n, i, t) for i in range(n + 1)], 1e-15)


def test_bernstein_extrapolates_only_when_asked():
    t = np.array([-0.5, 1.5])
    unit = np.zeros((4, 1))
    unit[1] = 1.0
    expected = bpoly(unit, extrapolate=True)(t)[:, 0]
    assert_close(sl.bernstein(3, 1, t, extrapolate=True), expected, 1e-14)
    assert_close(sl.bernstein_basis(3, t, extrapolate=True)[:, 1], expected, 1e-14)
    with pytest.raises(ValueError, match="t must lie in"):
        sl.bernstein(3, 1, t)


# --- de Casteljau ---------------------------------------------------------------------------


@given(point_arrays(1, 10), parameter)
def test_de_casteljau_cascade_is_repeated_lerp_ending_at_the_curve_point(points, t):
    levels = sl.de_casteljau(points, t)
    n = points.shape[0]
    assert len(levels) == n
    assert_close(levels[0], points, 0.0)
    for r in range(1, n):
        assert levels[r].shape == (n - r, points.shape[1])
        previous = levels[r - 1]
        expected = np.array([sl.lerp(previous[i], previous[i + 1], t) for i in range(n - r)])
        assert_close(levels[r], expected, 0.0)
    assert levels[-1].shape == (1, points.shape[1])
    assert_close(levels[-1][0], bpoly(points)(t), 1e-13, scale_of(points))


@given(point_arrays(1, 8), parameters)
def test_de_casteljau_of_many_values_stacks_the_cascades(points, t):
    levels = sl.de_casteljau(points, t)
    n, d = points.shape
    for r, level in enumerate(levels):
        assert level.shape == (t.size, n - r, d)
    for j, value in enumerate(t):
        for r, level in enumerate(sl.de_casteljau(points, float(value))):
            assert_close(levels[r][j], level, 0.0)
    assert_close(levels[-1][:, 0], bpoly(points)(t), 1e-13, scale_of(points))


# --- BezierCurve ----------------------------------------------------------------------------


@pytest.mark.parametrize("degree", range(1, 21))
def test_bezier_curve_of_degree_up_to_20_agrees_with_de_casteljau_and_bpoly(degree):
    rng = np.random.default_rng(degree)
    points = rng.uniform(-100.0, 100.0, size=(degree + 1, 3))
    curve = sl.BezierCurve(points)
    assert curve.degree == degree
    assert curve.dimension == 3
    scale = np.abs(points).max()
    cascade = sl.de_casteljau(points, T)[-1][:, 0]
    assert_close(curve(T), cascade, 1e-12, scale)
    assert_close(curve(T), bpoly(points)(T), 1e-12, scale)


@pytest.mark.parametrize("degree", [0, 1, 2, 3, 4, 7, 12])
def test_bezier_derivatives_of_every_order_match_bpoly(degree):
    rng = np.random.default_rng(50 + degree)
    points = rng.normal(size=(degree + 1, 2))
    curve = sl.BezierCurve(points)
    oracle = bpoly(points)
    for order in range(degree + 2):
        expected = oracle.derivative(order)(T) if order else oracle(T)
        scale = scale_of(points) * math.perm(degree, min(order, degree)) * 2**order
        assert_close(curve.derivative(T, order), expected, 1e-12, scale)
    assert_close(curve.derivative(T, degree + 1), np.zeros((T.size, 2)), 0.0)


@given(point_arrays(1, 10))
def test_bezier_passes_its_first_and_last_control_points(points):
    curve = sl.BezierCurve(points)
    assert_close(curve(0.0), points[0], 1e-14, scale_of(points))
    assert_close(curve(1.0), points[-1], 1e-13, scale_of(points))


@given(point_arrays(2, 10))
def test_bezier_end_tangents_are_n_times_the_end_legs(points):
    curve = sl.BezierCurve(points)
    n = curve.degree
    scale = scale_of(points) * n
    assert_close(curve.derivative(0.0), n * (points[1] - points[0]), 1e-13, scale)
    assert_close(curve.derivative(1.0), n * (points[-1] - points[-2]), 1e-13, scale)


@given(point_arrays(1, 9), inner_parameter)
def test_bezier_derivatives_match_central_differences(points, t):
    curve = sl.BezierCurve(points)
    n = max(curve.degree, 1)
    h = 1e-6
    for order in (1, 2):
        expected = central_difference(lambda s, k=order: curve.derivative(s, k - 1), [t], h)
        scale = scale_of(points) * (2.0 * n) ** (order + 2)
        assert_close(curve.derivative([t], order), expected, 1e-7, scale)


@given(point_arrays(1, 9))
def test_hodograph_control_points_are_n_times_the_differences(points):
    curve = sl.BezierCurve(points)
    n = curve.degree
    hodograph = curve.hodograph()
    if n == 0:
        assert_close(hodograph.control_points, np.zeros_like(points), 0.0)
    else:
        expected = np.array([n * (points[i + 1] - points[i]) for i in range(n)])
        assert_close(hodograph.control_points, expected, 0.0)
        assert hodograph.degree == n - 1
    assert_close(hodograph(T), curve.derivative(T), 1e-12, scale_of(points) * (n + 1))
    assert_close(
        hodograph.hodograph()(T), curve.derivative(T, 2), 1e-12, scale_of(points) * 4 * n**2
    )


@given(point_arrays(1, 9), st.floats(0.0, 1.0), parameters)
def test_split_gives_two_curves_that_trace_the_original(points, at, u):
    curve = sl.BezierCurve(points)
    left, right = curve.split(at)
    assert left.degree == right.degree == curve.degree
    scale = scale_of(points)
    assert_close(left(u), curve(at * u), 1e-12, scale)
    assert_close(right(u), curve(at + (1 - at) * u), 1e-12, scale)
    levels = sl.de_casteljau(points, at)
    assert_close(left.control_points, [level[0] for level in levels], 0.0)
    assert_close(right.control_points[::-1], [level[-1] for level in levels], 0.0)
    assert_close(left.control_points[-1], right.control_points[0], 0.0)  # they meet


def test_split_defaults_to_the_middle():
    points = np.random.default_rng(4).normal(size=(5, 2))
    left, right = sl.BezierCurve(points).split()
    assert_close(left(1.0), sl.BezierCurve(points)(0.5), 1e-14)
    assert_close(right(0.0), sl.BezierCurve(points)(0.5), 1e-14)


@given(point_arrays(1, 9), parameters, st.integers(1, 3))
def test_elevate_keeps_the_curve(points, t, times):
    curve = sl.BezierCurve(points)
    elevated = curve
    for _ in range(times):
        elevated = elevated.elevate()
    assert elevated.degree == curve.degree + times
    assert_close(elevated.control_points[[0, -1]], points[[0, -1]], 0.0)
    assert_close(elevated(t), curve(t), 1e-12, scale_of(points))
    assert_close(elevated.derivative(t), curve.derivative(t), 1e-11, scale_of(points) * 20)


def test_elevate_uses_the_convex_combination_of_neighbours():
    points = np.random.default_rng(9).normal(size=(4, 2))
    n = 3
    expected = [points[0]]
    expected += [(i / (n + 1)) * points[i - 1] + (1 - i / (n + 1)) * points[i] for i in (1, 2, 3)]
    expected += [points[-1]]
    assert_close(sl.BezierCurve(points).elevate().control_points, expected, 1e-15)


@given(point_arrays(1, 8, dimension=2), affine_maps(2), parameters)
def test_bezier_curves_are_affine_invariant(points, affine, t):
    matrix, shift = affine
    mapped = sl.BezierCurve(points @ matrix.T + shift)
    expected = sl.BezierCurve(points)(t) @ matrix.T + shift
    assert_close(mapped(t), expected, 1e-11, scale_of(points, shift) * 10)


@given(point_arrays(1, 10))
def test_monomial_coefficients_match_scipy_power_basis(points):
    curve = sl.BezierCurve(points)
    power = PPoly.from_bernstein_basis(bpoly(points))  # c[k] multiplies x^(N-k)
    expected = power.c[::-1, 0, :]
    scale = scale_of(points) * 2.0**curve.degree * math.comb(curve.degree, curve.degree // 2)
    assert_close(curve.coefficients, expected, 1e-13, scale)


@pytest.mark.parametrize("degree", [2, 3, 6])
def test_bezier_extrapolation_continues_the_polynomial(degree):
    rng = np.random.default_rng(30 + degree)
    points = rng.normal(size=(degree + 1, 2))
    curve = sl.BezierCurve(points, extrapolate=True)
    t = np.array([-0.7, -0.01, 1.01, 1.8])
    oracle = bpoly(points, extrapolate=True)
    polynomial = sl.PolynomialCurve(curve.coefficients, extrapolate=True)
    scale = scale_of(oracle(t))
    assert_close(curve(t), oracle(t), 1e-12, scale)
    assert_close(curve(t), polynomial(t), 1e-12, scale)
    for order in (1, 2):
        expected = oracle.derivative(order)(t)
        assert_close(curve.derivative(t, order), expected, 1e-12, scale_of(expected))
    assert curve.elevate().extrapolate
    assert curve.hodograph().extrapolate
    with pytest.raises(ValueError, match="extrapolate=True"):
        sl.BezierCurve(points)(t)


def test_many_parameter_values_are_evaluated_in_blocks():
    rng = np.random.default_rng(12)
    t = np.sort(rng.uniform(0.0, 1.0, 70_000))
    for degree in (3, 5):
        points = rng.normal(size=(degree + 1, 2))
        assert_close(sl.BezierCurve(points)(t), bpoly(points)(t), 1e-12, scale_of(points))


def test_bezier_shapes_and_repr():
    curve = sl.BezierCurve(np.random.default_rng(1).normal(size=(5, 3)))
    assert curve(0.5).shape == (3,)
    assert curve([0.5]).shape == (1, 3)
    assert curve(T).shape == (T.size, 3)
    assert curve.derivative(0.5, 3).shape == (3,)
    assert curve.derivative(T, 9).shape == (T.size, 3)
    assert repr(curve) == "BezierCurve(degree=4, dimension=3)"


def test_a_single_control_point_is_a_constant_curve():
    point = np.array([[2.0, -3.0]])
    curve = sl.BezierCurve(point)
    assert curve.degree == 0
    assert_close(curve(T), np.repeat(point, T.size, axis=0), 0.0)
    assert_close(curve.derivative(T), np.zeros((T.size, 2)), 0.0)
    assert_close(curve.elevate()(T), curve(T), 0.0)
    left, right = curve.split(0.3)
    assert_close(left.control_points, point, 0.0)
    assert_close(right.control_points, point, 0.0)
