"""The shape maths that the figures need, in the core: subdivision, the phantom points of
a cardinal spline's ends, one-sided curvatures at the joins. Checked against independent
oracles (evaluation of the whole curve, the curvature of each segment, the tangents the
spline takes) over many inputs."""

import numpy as np
import pytest
from conftest import examples
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import splinelab as sl
from splinelab.bezier import subdivide
from splinelab.cardinal import phantom_points
from splinelab.geometry import one_sided_curvatures

coordinates = st.floats(-10.0, 10.0, allow_nan=False)


def polygons(low=2, high=7):
    return st.integers(low, high).flatmap(lambda n: arrays(float, (n, 2), elements=coordinates))


# ------------------------------------------------------------------ subdivision
@settings(max_examples=examples(60), deadline=None)
@given(points=polygons(2, 7), t=st.floats(0.0, 1.0), depth=st.integers(0, 3))
def test_subdivided_pieces_trace_the_curve(points, t, depth):
    curve = sl.BezierCurve(points)
    pieces = subdivide(curve, t, depth)
    assert len(pieces) == 2 ** (depth + 1)
    s = np.linspace(0.0, 1.0, 7)
    scale = 1.0 + np.abs(points).max()
    previous_end = 0.0
    for k, (piece, a, b, side) in enumerate(pieces):
        assert a == previous_end
        assert a <= b
        previous_end = b
        # the first half of the pieces divide [0, t], the second [t, 1] (at t = 0 or 1,
        # one half is a point)
        assert side == (0 if k < 2**depth else 1)
        assert (b <= t) if side == 0 else (a >= t)
        assert piece.degree == curve.degree
        np.testing.assert_allclose(piece(s), curve(a + s * (b - a)), atol=1e-9 * scale)
    assert previous_end == 1.0


def test_subdivided_polygons_converge_to_the_curve():
    curve = sl.BezierCurve([[0.0, 0.0], [1.0, 3.0], [3.0, -1.0], [4.0, 2.0]])
    gaps = []
    for depth in range(5):
        polygon = np.vstack([piece.control_points for piece, *_ in subdivide(curve, 0.5, depth)])
        samples = curve(np.linspace(0.0, 1.0, 2001))
        gaps.append(max(np.min(np.hypot(*(samples - p).T)) for p in polygon))
    assert all(later < earlier for earlier, later in zip(gaps, gaps[1:], strict=False))
    assert gaps[-1] < 0.01 * gaps[0]


@pytest.mark.parametrize(
    ("arguments", "error", "match"),
    [
        (([[0, 0], [1, 1]], 0.5, 1), TypeError, "BezierCurve"),
        ((None, 1.5, 1), ValueError, r"t must lie in \[0, 1\]"),
        ((None, 0.5, -1), ValueError, "depth"),
        ((None, 0.5, 1.5), TypeError, "depth"),
    ],
)
def test_subdivide_refuses_bad_input_clearly(arguments, error, match):
    curve, t, depth = arguments
    curve = sl.BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]) if curve is None else curve
    with pytest.raises(error, match=match):
        subdivide(curve, t, depth)


# ------------------------------------------------------------------ phantom points
@settings(max_examples=examples(60), deadline=None)
@given(points=polygons(3, 7), k=st.floats(-1.0, 1.0))
def test_phantom_points_are_where_the_end_tangents_come_from(points, k):
    # the oracle: a spline with ends="control" through [phantom, P..., phantom] has the
    # same inner tangents as the spline with those ends
    for ends in ("duplicate", "reflect"):
        phantom = phantom_points(points, ends)
        assert phantom.shape == (2, 2)
        extended = np.vstack([phantom[:1], points, phantom[1:]])
        expected = sl.CardinalSpline(extended, k, ends="control").tangents
        spline = sl.CardinalSpline(points, k, ends=ends)
        scale = 1.0 + np.abs(extended).max()
        np.testing.assert_allclose(spline.tangents, expected, atol=1e-9 * scale)
    assert phantom_points(points, "control").shape == (0, 2)
    reflect = phantom_points(points, "reflect")
    np.testing.assert_allclose((reflect[0] + points[1]) / 2.0, points[0], atol=1e-12 * scale)


def test_phantom_points_refuse_bad_input_clearly():
    with pytest.raises(ValueError, match="ends"):
        phantom_points([[0.0, 0.0], [1.0, 1.0]], "mirror")
    with pytest.raises(ValueError, match="at least 2"):
        phantom_points([[0.0, 0.0]], "reflect")


# ------------------------------------------------------------------ curvature at the joins
@settings(max_examples=examples(60), deadline=None)
@given(points=polygons(3, 7), k=st.floats(-0.5, 1.0))
def test_one_sided_curvatures_are_each_segments_curvature(points, k):
    spline = sl.CardinalSpline(points, k, closed=True)
    left, right, defined = one_sided_curvatures(spline)
    segments = spline.n_segments
    assert left.shape == right.shape == defined.shape == (segments,)
    scale = np.abs(points).max()
    for j in range(segments):
        before, after = spline.segment(j - 1), spline.segment(j)
        for value, segment, u in ((left[j], before, 1.0), (right[j], after, 0.0)):
            speed = np.linalg.norm(segment.derivative(u))
            if speed > 1e-6 * (1.0 + scale):
                expected = sl.curvature(segment, u)
                assert value == pytest.approx(expected, rel=1e-6, abs=1e-9)
        if defined[j]:
            assert np.isfinite(left[j])
            assert np.isfinite(right[j])
        else:
            assert left[j] == 0.0 or right[j] == 0.0


def test_one_sided_curvatures_of_a_circle_like_loop_agree_across_the_joins():
    angle = np.linspace(0.0, 2.0 * np.pi, 24, endpoint=False)
    spline = sl.catmull_rom(np.column_stack([np.cos(angle), np.sin(angle)]), closed=True)
    left, right, defined = one_sided_curvatures(spline)
    assert defined.all()
    np.testing.assert_allclose(left, right, rtol=1e-9)  # each join is a mirror line
    np.testing.assert_allclose(left, 1.0, rtol=0.1)  # about the circle's curvature
    uneven = sl.catmull_rom([[0, 0], [3, 0], [3, 1], [1, 3], [0, 2]], closed=True)
    left, right, _ = one_sided_curvatures(uneven)
    assert not np.allclose(left, right, rtol=1e-3)  # Catmull-Rom is C^1, not G^2


def test_one_sided_curvatures_say_where_a_side_has_no_direction():
    # the tangents at P_1 and P_3 are k (P_2 - P_0) = 0: the curve stops there
    points = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.0, 1.0]])
    spline = sl.CardinalSpline(points, 0.5, closed=True)
    left, right, defined = one_sided_curvatures(spline)
    assert not defined[1]
    assert defined[0]
    assert left[1] == right[1] == 0.0


def test_one_sided_curvatures_refuse_other_curves_clearly():
    with pytest.raises(TypeError, match="piecewise polynomial"):
        one_sided_curvatures(np.zeros((3, 2)))
    spatial = sl.CardinalSpline(np.eye(3) * [1.0, 2.0, 3.0], 0.5, closed=True)
    with pytest.raises(ValueError, match="2-D"):
        one_sided_curvatures(spatial)
