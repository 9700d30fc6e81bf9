"""What subdivision converges and what a join keeps: ``polygon_distance`` against the
Hausdorff distance of scipy and a closed form, ``one_sided_derivatives`` against the
cardinal spline's closed-form jump, exact one-sided differences and each segment's own
derivatives."""

import numpy as np
import pytest
from conftest import examples, point_arrays
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st
from scipy.spatial.distance import directed_hausdorff

import splinelab as sl
from splinelab.bezier import polygon_distance, polygon_distances, subdivide
from splinelab.geometry import one_sided_derivatives

planar = point_arrays(min_points=2, max_points=6, dimension=2)


def dense_hausdorff(curve: sl.BezierCurve) -> float:
    """The Hausdorff distance of finely sampled curve and polygon (scipy)."""
    samples = curve(np.linspace(0.0, 1.0, 4001))
    p = curve.control_points
    s = np.linspace(0.0, 1.0, 801)[:, None, None]
    legs = (p[:-1] + s * (p[1:] - p[:-1])).reshape(-1, 2)
    return max(directed_hausdorff(samples, legs)[0], directed_hausdorff(legs, samples)[0])


# ---------------------------------------------------------------- polygon_distance
@given(planar)
@example(np.array([[0.0, 0.0], [0, 0], [-2, 0], [0, 0], [-1, 0]]))  # nearest: the end, c(1)
@example(np.array([[0.0, 1.0], [1, 0], [0, 0], [0, 0], [1, 0]]))  # the peak at a kink of a leg
@settings(max_examples=examples(40), deadline=None)
def test_polygon_distance_is_the_hausdorff_distance(points):
    curve = sl.BezierCurve(points)
    size = float(np.ptp(points, axis=0).max())
    assume(size > 1e-3)
    # dense point sets: scipy's distance is within a leg sample's spacing of the true one
    assert polygon_distance(curve) == pytest.approx(dense_hausdorff(curve), abs=2e-3 * size)


@given(st.floats(0.01, 100.0), st.floats(-5.0, 5.0), st.floats(-5.0, 5.0))
@settings(max_examples=examples(30), deadline=None)
def test_the_symmetric_quadratic_is_half_its_height_from_its_polygon(height, dx, dy):
    points = np.array([[-1.0, 0.0], [0.0, height], [1.0, 0.0]]) + [dx, dy]
    assert polygon_distance(sl.BezierCurve(points)) == pytest.approx(height / 2, rel=1e-4)


@given(planar, st.floats(-np.pi, np.pi), st.floats(0.1, 10.0))
@settings(max_examples=examples(30), deadline=None)
def test_polygon_distance_moves_with_rigid_maps_and_scales_with_the_points(points, angle, scale):
    rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    before = polygon_distance(sl.BezierCurve(points))
    after = polygon_distance(sl.BezierCurve(scale * points @ rotation.T + [3.0, -2.0]))
    size = float(np.abs(points).max()) + 1.0
    assert after == pytest.approx(scale * before, abs=1e-5 * scale * size)


def test_the_distance_peaks_between_leg_samples_are_found_to_the_tolerance():
    # along a leg the distance to the curve peaks at a kink, where the nearest point jumps;
    # the first 18 samples a leg miss it by about 1 %
    curve = sl.BezierCurve([[0.0, 1.0], [1, 0], [0, 0], [0, 0], [1, 0]])
    fine = polygon_distance(curve, tolerance=1e-8)
    assert polygon_distance(curve) == pytest.approx(fine, rel=1e-4)
    assert polygon_distance(curve, tolerance=0.5) <= fine + 1e-15
    samples = curve(np.linspace(0.0, 1.0, 40001))  # denser than dense_hausdorff's
    p = curve.control_points
    legs = p[:-1] + np.linspace(0.0, 1.0, 10001)[:, None, None] * np.diff(p, axis=0)
    assert fine == pytest.approx(directed_hausdorff(legs.reshape(-1, 2), samples)[0], abs=5e-5)
    assert fine > polygon_distances(curve.control_points[None], tolerance=0.5)[0] * (1 + 5e-3)
    for bad in (0.0, 1.0, -1e-3):
        with pytest.raises(ValueError, match=r"tolerance must be in \(0, 1\)"):
            polygon_distance(curve, tolerance=bad)
    with pytest.raises(TypeError, match="tolerance must be a real number"):
        polygon_distance(curve, tolerance="fine")


def test_a_polygon_evenly_spaced_on_a_line_is_the_curve():
    line = np.linspace([0.0, 1.0], [4.0, 3.0], 5)
    assert polygon_distance(sl.BezierCurve(line)) <= 1e-12
    assert polygon_distance(sl.BezierCurve(np.ones((4, 2)))) <= 1e-15  # one point: rounding


@given(point_arrays(min_points=3, max_points=6, dimension=2))
@example(np.array([[0.0, 0.0], [3, 0], [0, 0], [0, 0], [4, 3], [0, 0]]))  # 2.86
@settings(max_examples=examples(25), deadline=None)
def test_each_halving_divides_the_distance_by_about_four(points):
    curve = sl.BezierCurve(points)
    size = float(np.ptp(points, axis=0).max())
    speed = np.hypot(*curve.derivative(np.linspace(0.0, 1.0, 201)).T)
    assume(speed.min() > 0.05 * size)  # a regular curve: near a stop the rate differs
    distances = [
        polygon_distances([piece.control_points for piece, *_ in subdivide(curve, 0.5, depth)])
        for depth in (5, 6)
    ]
    assume(size > 1e-3)
    assume(distances[0].max() > 1e-5 * size)  # a bent curve (a straight one is at 0 already)
    # the largest piece's distance: about a quarter once the pieces are short (2.86 at
    # depths 5 and 6 for a curve that turns sharply, where the pieces are not yet short;
    # a first-order rate would be 2)
    assert 2.5 <= distances[0].max() / distances[1].max() <= 5.5
    # and each piece's polygon is within the distance of the whole curve's
    assert distances[1].max() <= polygon_distance(curve) + 1e-12 * size


def test_polygon_distance_refuses_what_is_not_a_bezier_curve():
    with pytest.raises(TypeError, match="curve must be a BezierCurve, got CardinalSpline"):
        polygon_distance(sl.CardinalSpline(np.eye(4, 2)))
    with pytest.raises(ValueError, match="samples"):
        polygon_distance(sl.BezierCurve(np.eye(3, 2)), samples=1)
    with pytest.raises(ValueError, match=r"polygons must have shape \(K, N \+ 1, d\)"):
        polygon_distances(np.eye(3, 2))
    with pytest.raises(ValueError, match="finite"):
        polygon_distances([[[0.0, 0.0], [np.nan, 1.0]]])
    with pytest.raises(TypeError, match="real numbers"):
        polygon_distances([[["a", "b"], ["c", "d"]]])


def test_polygon_distances_are_each_polygons_own():
    rng = np.random.default_rng(7)
    polygons = rng.normal(size=(40, 4, 2)) * rng.uniform(0.01, 100.0, size=(40, 1, 1))
    polygons[3] = 0.0  # one point: at distance 0
    together = polygon_distances(polygons)
    alone = [polygon_distance(sl.BezierCurve(p)) for p in polygons]
    np.testing.assert_allclose(together, alone, rtol=1e-12)
    assert together[3] == 0.0


# ---------------------------------------------------------------- one_sided_derivatives
def cardinal_jump(points, j, k):
    """c'' after the join at P_j minus c'' before it, in u: the closed form."""
    p = points
    return (6 - 8 * k) * (p[j + 1] - p[j - 1]) - 2 * k * (p[j + 2] - p[j - 2])


@given(point_arrays(min_points=5, max_points=9, dimension=2), st.floats(-0.5, 1.5))
@settings(max_examples=examples(40), deadline=None)
def test_the_jump_of_c2_at_a_cardinal_join_is_the_closed_form(points, k):
    spline = sl.CardinalSpline(points, k)  # ends="control": segment s from P_s+1 to P_s+2
    left, right = one_sided_derivatives(spline)
    assert left.shape == right.shape == (spline.n_segments - 1, 2)
    expected = np.array([cardinal_jump(points, j, k) for j in range(2, len(points) - 2)])
    scale = float(np.abs(points).max()) + 1.0
    np.testing.assert_allclose(right - left, expected, atol=1e-12 * scale)


@given(point_arrays(min_points=4, max_points=8, dimension=2), st.floats(0.0, 1.0))
@settings(max_examples=examples(40), deadline=None)
def test_one_sided_derivatives_are_the_one_sided_differences_of_the_velocity(points, k):
    # c' is quadratic on each segment and continuous at a join (C^1): the three-point
    # one-sided difference of c' is exact there, up to rounding
    spline = sl.CardinalSpline(points, k, ends="duplicate")
    n = spline.n_segments
    h = 0.25 / n
    left, right = one_sided_derivatives(spline)
    for j in range(1, n):
        t = j / n
        v = spline.derivative(np.array([t - 2 * h, t - h, t, t + h, t + 2 * h]))
        before = (3 * v[2] - 4 * v[1] + v[0]) / (2 * h)
        after = (-3 * v[2] + 4 * v[3] - v[4]) / (2 * h)
        scale = (float(np.abs(points).max()) + 1.0) * n * n
        np.testing.assert_allclose(left[j - 1] * n * n, before, atol=1e-9 * scale)
        np.testing.assert_allclose(right[j - 1] * n * n, after, atol=1e-9 * scale)


@given(
    st.integers(0, 5),
    st.integers(1, 5),
    st.integers(1, 3),
    st.integers(0, 4),
    st.booleans(),
    st.integers(0, 2**32 - 1),
)
@settings(max_examples=examples(40), deadline=None)
def test_one_sided_derivatives_are_the_segments_own(
    degree, segments, dimension, order, closed, seed
):
    coefficients = np.random.default_rng(seed).normal(size=(degree + 1, segments, dimension))
    curve = sl.PiecewisePolynomial(coefficients)
    left, right = one_sided_derivatives(curve, order, closed=closed)
    joins = segments if closed else segments - 1
    assert left.shape == right.shape == (joins, dimension)
    for j in range(joins):
        following = (j + 1) % segments
        np.testing.assert_allclose(
            left[j], curve.segment(j).derivative(1.0, order=order), atol=1e-10
        )
        np.testing.assert_allclose(
            right[j], curve.segment(following).derivative(0.0, order=order), atol=1e-10
        )


def test_a_closed_spline_has_a_join_at_its_start_and_catmull_rom_on_a_parabola_is_c2():
    closed = sl.CardinalSpline(np.array([[0, 0], [2, 0], [3, 1], [1, 2.0]]), closed=True)
    left, right = one_sided_derivatives(closed)
    assert left.shape == (4, 2)  # the fourth join: the last segment meets the first
    np.testing.assert_allclose(left[-1], closed.segment(-1).derivative(1.0, order=2))
    np.testing.assert_allclose(right[-1], closed.segment(0).derivative(0.0, order=2))
    # equal steps along a parabola: the jump of Catmull-Rom vanishes at every join,
    # that of any other k does not (not even on a line)
    i = np.arange(7.0)
    parabola = np.column_stack([i, 0.3 * i**2 - i])
    for points in (parabola, np.column_stack([i, 2 * i])):
        left, right = one_sided_derivatives(sl.catmull_rom(points))
        np.testing.assert_allclose(right - left, 0.0, atol=1e-12)
        left, right = one_sided_derivatives(sl.CardinalSpline(points, 0.3))
        assert np.abs(right - left).min(axis=1).max() > 0.1


def test_one_sided_derivatives_refuse_bad_input():
    with pytest.raises(TypeError, match="piecewise polynomial curve"):
        one_sided_derivatives(sl.BezierCurve(np.eye(3, 2)))
    spline = sl.catmull_rom(np.eye(5, 2))
    with pytest.raises(ValueError, match="order"):
        one_sided_derivatives(spline, -1)
    with pytest.raises(TypeError, match="closed"):
        one_sided_derivatives(spline, closed="yes")
