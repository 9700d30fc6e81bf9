"""The figures added to lessons 00 and 02: the G² join, cond(A) past 1/ε, the
vertical-only drag. Each is checked against the core or a closed form, after .set
and .move_point. (The figures drawn in the page: ``test_live_linear``
and ``test_live_intro``.)"""

import numpy as np
import pytest
from conftest import examples
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import splinelab as sl
from splinelab.bezier import match_curvature
from splinelab.widgets import explore_runge
from splinelab.widgets.lessons_polynomial import UNRESOLVED_CONDITION, resolved_condition

POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.5]])
SEVEN = np.array([[0, 0], [1, 1.5], [2, 0.5], [3, 2], [4, 1], [5, 2.5], [6, 1]], float)
UNEVEN = np.array([[0, 0], [0.5, 1], [3, 2], [4, 0.5], [7, 1]], float)


def cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


# ====================================================================== core: G²
def bezier_end_curvature(points, end):
    """Closed form from the derivatives of the Bernstein form, independent of the core."""
    p = np.asarray(points, float)
    n = len(p) - 1
    if end == 0:
        d1, d2 = n * (p[1] - p[0]), n * (n - 1) * (p[2] - 2 * p[1] + p[0])
    else:
        d1, d2 = n * (p[-1] - p[-2]), n * (n - 1) * (p[-1] - 2 * p[-2] + p[-3])
    return cross(d1, d2) / np.hypot(*d1) ** 3


coordinate = st.floats(-5, 5, allow_nan=False)
SIGNS: set = set()
point = st.tuples(coordinate, coordinate).map(np.array)


@settings(max_examples=examples(60), deadline=None)
@given(
    left=st.lists(point, min_size=3, max_size=5).map(np.array),
    rest=st.lists(point, min_size=2, max_size=4).map(np.array),
    reach=st.floats(0.2, 3.0),
)
def test_match_curvature_gives_both_pieces_the_same_curvature(left, rest, reach):
    leg = left[-1] - left[-2]
    scale = max(1.0, np.abs(left).max())
    before = left[-2] - left[-3]
    # a tangent at the join, and a curvature that rounding does not decide
    assume(np.hypot(*leg) > 1e-2 * scale)
    assume(np.hypot(*before) > 1e-2 * scale)
    q1 = left[-1] + reach * leg / np.hypot(*leg)
    right = np.vstack([left[-1], q1, rest])
    matched = match_curvature(left, right)
    np.testing.assert_array_equal(np.delete(matched, 2, axis=0), np.delete(right, 2, axis=0))
    tangent = leg / np.hypot(*leg)
    # q_2 keeps its place along the tangent: it only moved across it
    assert np.dot(matched[2] - right[2], tangent) == pytest.approx(0.0, abs=1e-9 * scale)
    kappa = bezier_end_curvature(left, 1)
    SIGNS.add(np.sign(kappa))
    assert sl.curvature(sl.BezierCurve(left), 1.0) == pytest.approx(kappa, rel=1e-7, abs=1e-9)
    assert sl.curvature(sl.BezierCurve(matched), 0.0) == pytest.approx(kappa, rel=1e-7, abs=1e-9)
    n = len(right) - 1
    h = cross(tangent, matched[2] - matched[0])
    assert h == pytest.approx(n / (n - 1) * kappa * reach**2, rel=1e-9, abs=1e-9)


def test_the_property_test_reached_both_turns():
    test_match_curvature_gives_both_pieces_the_same_curvature()
    assert {-1.0, 1.0} <= SIGNS


def test_match_curvature_reaches_g2_where_the_join_was_only_g1():
    left = np.array([[0, 0], [0.8, 1.6], [2.2, 2.0], [3.0, 1.2]])
    right = np.array([[3.0, 1.2], [3.6, 0.6], [5.0, 1.0], [6.0, 1.4]])
    assert sl.continuity(sl.BezierCurve(left), sl.BezierCurve(right)).geometric == 1
    matched = sl.BezierCurve(match_curvature(left, right))
    assert sl.continuity(sl.BezierCurve(left), matched).geometric == 2
    # the lesson's closed form for cubics: h = 1.5 κ |q_1 - q_0|²
    kappa = sl.curvature(sl.BezierCurve(left), 1.0)
    tangent = (right[1] - right[0]) / np.hypot(*(right[1] - right[0]))
    h = cross(tangent, matched.control_points[2] - right[0])
    assert h == pytest.approx(1.5 * kappa * np.sum((right[1] - right[0]) ** 2))


def test_match_curvature_refuses_what_has_no_curvature():
    left = np.array([[0, 0], [1, 1], [2, 1], [2, 1]], float)
    right = np.array([[2, 1], [3, 1], [4, 2], [5, 0]], float)
    with pytest.raises(ValueError, match="left\\[-1\\] - left\\[-2\\] has zero length"):
        match_curvature(left, right)
    with pytest.raises(ValueError, match="right\\[1\\] - right\\[0\\] has zero length"):
        match_curvature(right[::-1], np.array([[2, 1], [2, 1], [4, 2]], float))
    with pytest.raises(ValueError, match="in the plane"):
        match_curvature(np.zeros((4, 3)), np.ones((4, 3)))
    with pytest.raises(ValueError, match="at least 3 points"):
        match_curvature(left[:2], right)


# ====================================================================== lesson 02
def test_condition_beyond_one_over_epsilon_is_said_not_printed():
    assert pytest.approx(4.5036e15, rel=1e-4) == UNRESOLVED_CONDITION
    assert resolved_condition(12.5) == 12.5
    for value in (UNRESOLVED_CONDITION, 1.67e19, np.inf, np.nan):
        assert resolved_condition(value).startswith("≥ 1/ε ≈ 4.5e+15")
    figure = explore_runge(n=30)  # drawn in the page (tests/test_live_polynomial.py)
    assert figure.all_readouts["cond(A)"].startswith("≥ 1/ε")
    figure.set(n=6)
    cond = np.linalg.cond(sl.vandermonde(np.linspace(0, 1, 6)))
    assert figure.all_readouts["cond(A)"] == pytest.approx(cond, rel=1e-6)
