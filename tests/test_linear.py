"""lerp and PiecewiseLinear, against numpy.interp and the segment formula."""

import numpy as np
import pytest
from conftest import (
    assert_close,
    central_difference,
    coordinate,
    parameter,
    point_arrays,
    scale_of,
)
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import splinelab as sl
from splinelab.polynomial import PolynomialCurve

# --- lerp -----------------------------------------------------------------------------------


@given(point_arrays(2, 2), st.floats(-2.0, 3.0))
def test_lerp_matches_the_weighted_mean_and_is_exact_at_the_ends(points, t):
    a, b = points
    assert np.array_equal(sl.lerp(a, b, 0.0), a)
    assert np.array_equal(sl.lerp(a, b, 1.0), b)
    assert_close(sl.lerp(a, b, t), a + t * (b - a), 1e-14, scale_of(a, b) * (1 + abs(t)))


@given(point_arrays(2, 2), arrays(np.float64, st.integers(0, 6), elements=st.floats(-1, 2)))
def test_lerp_of_an_array_of_t_stacks_one_point_per_value(points, t):
    a, b = points
    out = sl.lerp(a, b, t)
    assert out.shape == (t.size, a.size)
    for row, value in zip(out, t, strict=True):
        assert_close(row, sl.lerp(a, b, float(value)), 0.0)


def test_lerp_of_numbers_and_of_matrices():
    assert sl.lerp(2.0, 6.0, 0.25) == pytest.approx(3.0, abs=0)
    assert sl.lerp(2.0, 6.0, [0.0, 0.5, 1.0]).tolist() == [2.0, 4.0, 6.0]
    a, b = np.zeros((2, 3)), np.arange(6.0).reshape(2, 3)
    assert sl.lerp(a, b, [0.5, 1.0]).shape == (2, 2, 3)
    assert_close(sl.lerp(a, b, 0.5), b / 2, 0.0)


def test_lerp_extrapolates_along_the_same_line():
    a, b = np.array([1.0, 2.0]), np.array([4.0, -2.0])
    assert_close(sl.lerp(a, b, 2.0), 2 * b - a, 1e-15)
    assert_close(sl.lerp(a, b, -1.0), 2 * a - b, 1e-15)


# --- PiecewiseLinear: oracles ---------------------------------------------------------------


def _interp_oracle(points, t):
    """numpy.interp per coordinate on the nodes i/(n-1)."""
    nodes = np.linspace(0.0, 1.0, points.shape[0])
    return np.column_stack([np.interp(t, nodes, points[:, c]) for c in range(points.shape[1])])


@given(point_arrays(2, 12))
def test_piecewise_linear_passes_its_points_at_the_nodes(points):
    curve = sl.PiecewiseLinear(points)
    n = points.shape[0]
    nodes = np.arange(n) / (n - 1)
    assert_close(curve.nodes, nodes, 1e-15)
    assert_close(curve(nodes), points, 1e-14, scale_of(points))
    assert np.array_equal(curve(0.0), points[0])
    assert_close(curve(1.0), points[-1], 1e-15, scale_of(points))


@given(point_arrays(2, 12), arrays(np.float64, 20, elements=parameter))
def test_piecewise_linear_agrees_with_numpy_interp(points, t):
    curve = sl.PiecewiseLinear(points)
    assert_close(curve(t), _interp_oracle(points, t), 1e-13, scale_of(points))


def test_piecewise_linear_segments_are_lerps_and_the_derivative_is_the_scaled_chord():
    rng = np.random.default_rng(11)
    points = rng.normal(size=(6, 3))
    curve = sl.PiecewiseLinear(points)
    segments = points.shape[0] - 1
    assert curve.n_segments == segments
    assert curve.degree == 1
    u = np.linspace(0.0, 1.0, 9)
    for i in range(segments):
        segment = curve.segment(i)
        assert isinstance(segment, PolynomialCurve)
        assert_close(segment(u), sl.lerp(points[i], points[i + 1], u), 1e-15, 4.0)
        inside = (i + np.array([0.1, 0.5, 0.9])) / segments
        chord = segments * (points[i + 1] - points[i])
        assert_close(curve.derivative(inside), np.tile(chord, (3, 1)), 1e-13)
        assert_close(curve.derivative(inside, 2), np.zeros((3, 3)), 0.0)
    assert_close(curve.segment(-1)(u), curve.segment(segments - 1)(u), 0.0)
    # at t = 1 the derivative is the last segment's
    assert_close(curve.derivative(1.0), segments * (points[-1] - points[-2]), 1e-13)


def test_piecewise_linear_derivative_at_an_exact_node_is_that_of_the_segment_starting_there():
    points = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 2.0], [4.0, 2.0], [4.0, 6.0]])
    curve = sl.PiecewiseLinear(points)  # 4 segments: the nodes i/4 are exact binary fractions
    for i in range(4):
        assert_close(curve.derivative(i / 4), 4 * (points[i + 1] - points[i]), 1e-15)


@given(point_arrays(2, 6), st.integers(0, 100), st.floats(0.05, 0.95))
def test_piecewise_linear_derivative_matches_central_differences(points, which, u):
    curve = sl.PiecewiseLinear(points)
    segments = curve.n_segments
    t = (which % segments + u) / segments
    h = 1e-6 / segments
    expected = central_difference(curve, [t], h)
    assert_close(curve.derivative([t]), expected, 1e-6, scale_of(points) * segments)


def test_shapes_scalar_array_and_zero_dimensional_t():
    curve = sl.PiecewiseLinear(np.random.default_rng(0).normal(size=(4, 2)))
    assert curve(0.3).shape == (2,)
    assert curve(np.float64(0.3)).shape == (2,)
    assert curve(np.array(0.3)).shape == (2,)
    assert curve([0.3]).shape == (1, 2)
    assert curve(np.linspace(0, 1, 7)).shape == (7, 2)
    assert curve(np.array([])).shape == (0, 2)
    assert curve.derivative(0.3).shape == (2,)
    assert curve.derivative([0.1, 0.3], order=2).shape == (2, 2)
    assert_close(curve(np.array(0.3)), curve([0.3])[0], 0.0)


@given(point_arrays(2, 6), st.integers(1, 9))
def test_sample_equals_the_curve_at_sample_parameters(points, per_segment):
    curve = sl.PiecewiseLinear(points)
    t = curve.sample_parameters(per_segment)
    assert t.shape == (curve.n_segments * per_segment + 1,)
    assert_close(t, np.linspace(0, 1, t.size), 1e-15)
    assert_close(curve.sample(per_segment), curve(t), 1e-13, scale_of(points))


@given(point_arrays(2, 6), st.floats(0.0, 2.0))
def test_extrapolation_continues_the_first_and_last_segments(points, beyond):
    curve = sl.PiecewiseLinear(points, extrapolate=True)
    segments = curve.n_segments
    first = PolynomialCurve(curve.segment(0).coefficients, extrapolate=True)
    last = PolynomialCurve(curve.segment(-1).coefficients, extrapolate=True)
    before, after = -beyond, 1.0 + beyond
    scale = scale_of(points) * (1 + segments * beyond)
    assert_close(curve(before), first(segments * before), 1e-13, scale)
    assert_close(curve(after), last(segments * after - (segments - 1)), 1e-13, scale)
    # the same line as lerp past the end points
    assert_close(curve(before), sl.lerp(points[0], points[1], segments * before), 1e-12, scale)
    assert_close(
        curve.derivative(after), segments * (points[-1] - points[-2]), 1e-12, scale * segments
    )


def test_without_extrapolate_t_outside_the_domain_raises():
    curve = sl.PiecewiseLinear([[0.0], [1.0]])
    for bad in (-1e-9, 1.0 + 1e-9, [0.5, 2.0]):
        with pytest.raises(ValueError, match=r"t must lie in the curve's domain \[0, 1\]"):
            curve(bad)
        with pytest.raises(ValueError, match=r"extrapolate=True"):
            curve.derivative(bad)


@given(arrays(np.float64, (1, 2), elements=coordinate), st.integers(2, 5))
def test_coincident_points_give_a_constant_curve(point, n):
    points = np.repeat(point, n, axis=0)
    curve = sl.PiecewiseLinear(points)
    t = np.linspace(0, 1, 11)
    assert_close(curve(t), np.repeat(point, 11, axis=0), 0.0)
    assert_close(curve.derivative(t), np.zeros((11, 2)), 0.0)


def test_piecewise_polynomial_from_coefficients_and_its_repr():
    # two quadratic segments of (u, u²) in 1-D and 2-D ...
    coefficients = np.zeros((3, 2, 2))
    coefficients[1, :, 0] = 1.0
    coefficients[2, :, 1] = 1.0
    coefficients[0, 1] = [1.0, 1.0]  # ... the second shifted by (1, 1)
    curve = sl.PiecewisePolynomial(coefficients)
    assert (curve.degree, curve.n_segments, curve.dimension) == (2, 2, 2)
    assert repr(curve) == "PiecewisePolynomial(degree=2, segments=2, dimension=2)"
    assert_close(curve.breakpoints, [0.0, 0.5, 1.0], 0.0)
    assert_close(curve.coefficients, coefficients, 0.0)
    u = 0.3
    assert_close(curve(u / 2), [u, u**2], 1e-15)
    assert_close(curve((1 + u) / 2), [1 + u, 1 + u**2], 1e-15)
    assert_close(curve.derivative((1 + u) / 2), 2 * np.array([1.0, 2 * u]), 1e-14)
    assert_close(curve.derivative(0.25, 2), [0.0, 8.0], 1e-14)
    assert_close(curve.derivative(0.25, 3), [0.0, 0.0], 0.0)
    assert repr(sl.PiecewiseLinear([[0], [1], [2]])).startswith("PiecewiseLinear(degree=1")


@given(st.integers(1, 400), st.data())
def test_a_node_starts_its_segment_however_t_times_s_rounds(segments, data):
    # at t = 15/22 the product t·22 rounds to 14.999…: segment 14's velocity was reported
    i = data.draw(st.integers(0, segments - 1))
    x = np.arange(segments + 1.0)
    curve = sl.PiecewiseLinear(np.column_stack([x, x**2]))  # segment k has velocity (1, 2k+1)·S
    velocity = curve.derivative(i / segments) / segments
    assert velocity.tolist() == [1.0, 2.0 * i + 1.0]
    assert curve.locate(i / segments)[0] == i
