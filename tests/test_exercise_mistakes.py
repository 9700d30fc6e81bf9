"""A catalogue of wrong answers, written as students write them: every one fails its check,
the first hint names the mistake without giving the answer away, and a second wrong answer
from the same check adds the formula.

The wrong functions below are independent of the checks' own list of typical mistakes: each
is what a student plausibly types (a swapped weight, ``np.vander``'s default order,
``math.comb(n, i - 1)``, ``==`` on floats …), and the words are what the hint must say
about it.
"""

import math
import re

import numpy as np
import pytest

import splinelab as sl
from splinelab import exercises as ex
from splinelab.exercises._checking import reset_hints
from splinelab_course import references as solutions
from splinelab_course.references import (  # noqa: F401  (each lesson's module, as S.<name>)
    applications,
    bezier,
    c2,
    cardinal,
    introduction,
    linear,
    polynomial,
)

S = solutions  # the references, to build wrong answers from right ones


@pytest.fixture(autouse=True)
def _fresh_hints():
    reset_hints()
    yield
    reset_hints()


# -- wrong answers that need more than a lambda ------------------------------------------------


def uniform_nodes(points, nodes, t):  # the given nodes ignored: i / (n - 1) on their range
    n = len(points)
    s = (t - nodes[0]) / (nodes[-1] - nodes[0]) * (n - 1)
    i = min(int(s), n - 2)
    return S.linear.lerp(points[i], points[i + 1], s - i)


def unscaled_parameter(points, nodes, t):  # u = t - t_i
    i = min(int(np.searchsorted(nodes, t, side="right")) - 1, len(nodes) - 2)
    return S.linear.lerp(points[i], points[i + 1], t - nodes[i])


def no_last_segment(points, nodes, t):  # t = t_{N-1} runs off the end
    i = int(np.searchsorted(nodes, t, side="right")) - 1
    return S.linear.lerp(points[i], points[i + 1], (t - nodes[i]) / (nodes[i + 1] - nodes[i]))


def whole_range(points, nodes, t):  # divided by t_{N-1} - t_0
    i = min(int(np.searchsorted(nodes, t, side="right")) - 1, len(nodes) - 2)
    return S.linear.lerp(points[i], points[i + 1], (t - nodes[i]) / (nodes[-1] - nodes[0]))


def nearest_node(points, nodes, t):  # the segment after the nearest node
    i = min(int(np.argmin(np.abs(np.asarray(nodes) - t))), len(nodes) - 2)
    return S.linear.lerp(points[i], points[i + 1], (t - nodes[i]) / (nodes[i + 1] - nodes[i]))


def ends_patched(a, b, t):  # t = 0 and t = 1 special-cased, the weights in between
    if t == 0:
        return a
    if t == 1:
        return b
    return (1 - t) * a + t * b


def exact_join(left, right):  # == on floats
    if (left == right).all():
        return "C1"
    a, b = np.linalg.norm(left), np.linalg.norm(right)
    if a > 0 and b > 0 and (left / a == right / b).all():
        return "G1"
    return "C0"


def cross_product_join(left, right):  # parallel either way counts as G1
    if np.allclose(left, right):
        return "C1"
    if abs(left[0] * right[1] - left[1] * right[0]) < 1e-9 and np.any(left):
        return "G1"
    return "C0"


def bezier_degree_is_count(points, t):  # Bernstein form with N = number of points
    n = len(points)
    return sum(math.comb(n, i) * (1 - t) ** (n - i) * t**i * points[i] for i in range(n))


def two_steps_only(points, t):
    return S.bezier.de_casteljau_step(S.bezier.de_casteljau_step(points, t), t)[0]


def midpoint_tangents_added(p, i, k):  # H_3(1/2) taken as +1/8
    return (p[i] + p[i + 1]) / 2 + k * (p[i + 1] - p[i - 1] + p[i + 2] - p[i]) / 8


def midpoint_quarter(p, i, k):  # H_2(1/2) = 1/4 by a slip
    return (p[i] + p[i + 1]) / 2 + k * (p[i + 1] - p[i - 1] - p[i + 2] + p[i]) / 4


def midpoint_bezier_handles(p, i, k):  # the handles' k/3 used as the tangents
    return (p[i] + p[i + 1]) / 2 + k / 3 * (p[i + 1] - p[i - 1] - p[i + 2] + p[i]) / 8


def every_reflected_tangent(p, k):  # all the tangents, phantoms and all
    extended = np.vstack([2 * p[0] - p[1], p, 2 * p[-1] - p[-2]])
    return k * (extended[2:] - extended[:-2])


def newton(segment, s, step, steps=20, clip=False):  # Newton's method with the step as derived
    t = s / S.applications.partial_length(segment, 1.0)
    for _ in range(steps):
        t = t - step(segment, t, s)
        if clip:  # kept in [0, 1], where the segment is defined
            t = min(max(t, 0.0), 1.0)
    return t


def missing(segment, t, s):
    return S.applications.partial_length(segment, t) - s


def speed(segment, t):
    return np.linalg.norm(segment.derivative(t))


def legs(points):
    return np.linalg.norm(np.diff(points, axis=0), axis=1)


def join_ratio_of_squares(points, alpha):  # |P_{i+1} - P_i|² where the distance belongs
    squares = np.sum(np.diff(points, axis=0) ** 2, axis=1)
    return (squares[1] / squares[0]) ** alpha


def join_ratio_of_knots(points, alpha):  # t_2 / t_1 for the knot intervals' ratio
    knots = np.concatenate([[0.0], np.cumsum(legs(points) ** alpha)])
    return knots[2] / knots[1]


# lesson 06: the natural spline's system built with a slip, as a student would
def thomas_rhs_untouched(lower, diagonal, upper, rhs):  # eliminates in the matrix only
    b, d = np.array(diagonal, float), np.array(rhs, float)
    for i in range(1, len(b)):
        b[i] -= lower[i] / b[i - 1] * upper[i - 1]
    x = np.empty_like(d)
    x[-1] = d[-1] / b[-1]
    for i in range(len(b) - 2, -1, -1):
        x[i] = (d[i] - upper[i] * x[i + 1]) / b[i]
    return x


def thomas_no_back_substitution(lower, diagonal, upper, rhs):  # x_i = d'_i / b'_i
    b, d = np.array(diagonal, float), np.array(rhs, float)
    for i in range(1, len(b)):
        w = lower[i] / b[i - 1]
        b[i] -= w * upper[i - 1]
        d[i] = d[i] - w * d[i - 1]
    return d / (b[:, None] if d.ndim == 2 else b)


def thomas_lengths_n_minus_1(lower, diagonal, upper, rhs):  # lower[i - 1] in row i
    a = np.r_[np.asarray(lower, float)[1:], 0.0]
    return S.c2.thomas(a, diagonal, upper, rhs)


def not_a_knot_raw(points, first, last):  # the c''' rows before eliminating, solved densely
    p = np.asarray(points, float)
    n = len(p)
    A = np.zeros((n, n))
    rhs = np.zeros_like(p)
    for i in range(1, n - 1):
        A[i, i - 1 : i + 2] = [1, 4, 1]
        rhs[i] = 3 * (p[i + 1] - p[i - 1])
    A[0, 0], A[0, 2] = 1, -1
    rhs[0] = first * (p[0] - 2 * p[1] + p[2])
    A[-1, -1], A[-1, -3] = 1, -1
    rhs[-1] = last * (p[-3] - 2 * p[-2] + p[-1])
    return np.linalg.solve(A, rhs)


def chord_dense(points, rhs_power=2, crossed=False, ends_h=True, total=False):
    p = np.asarray(points, float)
    d = np.diff(p, axis=0)
    h = np.linalg.norm(d, axis=1)
    n = len(p)
    A = np.zeros((n, n))
    rhs = np.zeros_like(p)
    for i in range(1, n - 1):
        left, right = (h[i], h[i - 1]) if crossed else (h[i - 1], h[i])
        A[i, i - 1 : i + 2] = [1 / left, 2 / h[i - 1] + 2 / h[i], 1 / right]
        rhs[i] = 3 * (d[i - 1] / h[i - 1] ** rhs_power + d[i] / h[i] ** rhs_power)
    A[0, :2], A[-1, -2:] = [2, 1], [1, 2]
    rhs[0] = 3 * d[0] / (h[0] if ends_h else 1.0)
    rhs[-1] = 3 * d[-1] / (h[-1] if ends_h else 1.0)
    m = np.linalg.solve(A, rhs)
    return m * h.sum() if total else m


def interpolating_dense(points, six=6.0, reflect=True, outer=True):  # all n + 2 rows at once
    p = np.asarray(points, float)
    n = len(p)
    A = np.zeros((n + 2, n + 2))
    rhs = np.zeros((n + 2, p.shape[1]))
    for i in range(n):
        A[i + 1, i : i + 3] = [1, 4, 1]
        rhs[i + 1] = six * p[i]
    if reflect:  # c'' = 0: D_{-1} - 2 D_0 + D_1 = 0
        A[0, :3], A[-1, -3:] = [1, -2, 1], [1, -2, 1]
    else:  # D_{-1} = D_0
        A[0, :2], A[-1, -2:] = [1, -1], [-1, 1]
    D = np.linalg.solve(A, rhs)
    return D if outer else D[1:-1]


def arc_with_handle(theta, h, sign=-1.0):
    end = np.array([np.cos(theta), np.sin(theta)])
    tangent = np.array([-np.sin(theta), np.cos(theta)])
    return np.array([[1.0, 0.0], [1.0, h], end + sign * h * tangent, end])


# lessons 00 to 02: the derivation exercises, slipped as a student would slip


def inscribed_open(r, m):  # m - 1 chords: the polygon left open
    side = 2 * r * np.sin(np.pi / m)
    return (m - 1) * side


def moved_like_a_polygon(n, j):  # the pieces that touch P_j
    return [i for i in (j - 1, j) if 0 <= i <= n - 2]


def speed_jump(points, i):  # the jump of |c'|, a number
    n = len(points)
    return (n - 1) * (
        np.linalg.norm(points[i + 1] - points[i]) - np.linalg.norm(points[i] - points[i - 1])
    )


def weights_from_the_wrong_side(t):  # solves A w = T(t) instead of A^T w = T(t)
    A = np.vander(np.arange(4) / 3, increasing=True)
    return np.linalg.solve(A, t ** np.arange(4))


def lagrange_numerators(t):
    nodes = np.arange(4) / 3
    return np.array([np.prod([t - nodes[k] for k in range(4) if k != i]) for i in range(4)])


def weights_at_quarters(t):
    A = np.vander(np.arange(4) / 4, increasing=True)
    return np.linalg.solve(A.T, t ** np.arange(4))


def weights_by_inverse(t):  # right numbers, the wrong method
    return t ** np.arange(4) @ np.linalg.inv(np.vander(np.arange(4) / 3, increasing=True))


def derivative_row_power_k(t, degree, order):  # j**k instead of j (j - 1) ...
    j = np.arange(degree + 1)
    return np.where(j >= order, j**order * t ** np.maximum(j - order, 0), 0.0)


def derivative_row_binomial(t, degree, order):  # Taylor's comb(j, k)
    return np.array(
        [math.comb(j, order) * t ** (j - order) if j >= order else 0.0 for j in range(degree + 1)]
    )


def derivative_row_nan(t, degree, order):  # 0 * t**negative at t = 0
    j = np.arange(degree + 1, dtype=float)
    falling = np.array([math.perm(int(k), order) for k in j], dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return falling * float(t) ** (j - order)


# -- the catalogue: (check, wrong function, words the first hint must contain) ---------------

WRONG = [
    # lesson 00 · inscribed_length
    (ex.check_inscribed_length, lambda r, m: 2 * np.pi * r, "circle's own length"),
    (ex.check_inscribed_length, lambda r, m: 2 * m * r * np.sin(2 * np.pi / m), "half of a side"),
    (ex.check_inscribed_length, lambda r, m: m * r * np.sin(np.pi / m), "only half a side"),
    (ex.check_inscribed_length, inscribed_open, "m sides"),
    (ex.check_inscribed_length, lambda r, m: 2 * m * r * math.sin(180 / m), "radians"),
    (ex.check_inscribed_length, lambda r, m: 2 * m * r**2 * np.sin(np.pi / m), "square"),
    # moved_pieces
    (ex.check_moved_pieces, moved_like_a_polygon, "as for a polygon"),
    (ex.check_moved_pieces, lambda n, j: list(range(max(j - 1, 0), min(j + 2, n - 2) + 1)), "turn"),
    (ex.check_moved_pieces, lambda n, j: [j - 2, j - 1, j, j + 1], "do not exist"),
    (ex.check_moved_pieces, lambda n, j: list(range(max(j - 2, 0), min(j, n - 2) + 1)), "j + 1"),
    (ex.check_moved_pieces, lambda n, j: len(S.introduction.moved_pieces(n, j)), "how many"),
    (ex.check_moved_pieces, lambda n, j: S.introduction.moved_pieces(n, j)[::-1], "increasing"),
    (ex.check_moved_pieces, lambda n, j: list(range(n - 1)), "global control"),
    # classify_join
    (
        ex.check_classify_join,
        lambda a, b: "C1" if np.allclose(a, b) else "C0",
        "lengths may differ",
    ),
    (ex.check_classify_join, cross_product_join, "same way"),
    (
        ex.check_classify_join,
        lambda a, b: "G1" if S.introduction.classify_join(a, b) != "C0" else "C0",
        "stronger name",
    ),
    (ex.check_classify_join, lambda a, b: "C^1" if np.allclose(a, b) else "C^0", "exactly"),
    (
        ex.check_classify_join,
        lambda a, b: S.introduction.classify_join(a, b).lower(),
        "exactly",
    ),
    (ex.check_classify_join, exact_join, "rounding noise"),
    # lesson 01 · lerp
    (ex.check_lerp, lambda a, b, t: a + t * (b - a), "need not land on b"),
    (ex.check_lerp, lambda a, b, t: b - (1 - t) * (b - a), "need not give a"),
    (ex.check_lerp, lambda a, b, t: (1 - t) * a + t * b, "errors need not cancel"),
    (ex.check_lerp, ends_patched, "errors need not cancel"),
    (ex.check_lerp, lambda a, b, t: (1 - t) * b + t * a, "swapped"),
    (ex.check_lerp, lambda a, b, t: a + t * b, "direction of b"),
    (ex.check_lerp, lambda a, b, t: S.linear.lerp(a, b, np.clip(t, 0, 1)), "do not clamp"),
    (ex.check_lerp, lambda a, b, t: t * (b - a), "only the step"),
    (ex.check_lerp, lambda a, b, t: (a + b) / 2, "midpoint"),
    # piecewise_linear
    (ex.check_piecewise_linear, uniform_nodes, "evenly spread"),
    (ex.check_piecewise_linear, unscaled_parameter, "only if the segment is 1 long"),
    (ex.check_piecewise_linear, whole_range, "whole range"),
    (ex.check_piecewise_linear, no_last_segment, "IndexError"),
    (ex.check_piecewise_linear, nearest_node, "nearest node"),
    (
        ex.check_piecewise_linear,
        lambda p, n, t: p[min(int(np.searchsorted(n, t, side="right")) - 1, len(p) - 2)],
        "node P_i",
    ),
    # velocity_jump
    (ex.check_velocity_jump, lambda p, i: -S.linear.velocity_jump(p, i), "after minus before"),
    (ex.check_velocity_jump, lambda p, i: p[i + 1] - 2 * p[i] + p[i - 1], "chain rule"),
    (
        ex.check_velocity_jump,
        lambda p, i: len(p) * (p[i + 1] - 2 * p[i] + p[i - 1]),
        "number of segments",
    ),
    (ex.check_velocity_jump, lambda p, i: (len(p) - 1) * (p[i + 1] - p[i]), "only the velocity"),
    (ex.check_velocity_jump, lambda p, i: (len(p) - 1) * (p[i + 1] - p[i - 1]), "adds the two"),
    (ex.check_velocity_jump, speed_jump, "jump of the speed"),
    # lesson 02 · cubic_weights
    (ex.check_cubic_weights, weights_from_the_wrong_side, "which side"),
    (ex.check_cubic_weights, lambda t: t ** np.arange(4), "row of powers"),
    (ex.check_cubic_weights, lagrange_numerators, "Divide by its value"),
    (ex.check_cubic_weights, lambda t: S.polynomial.cubic_weights(1 - t), "reverse"),
    (ex.check_cubic_weights, lambda t: np.array([1 - t, 0, 0, t]), "lerp weights"),
    (ex.check_cubic_weights, weights_at_quarters, "not i/4"),
    (ex.check_cubic_weights, weights_by_inverse, "never invert"),
    # derivative_row
    (ex.check_derivative_row, derivative_row_power_k, "brought down j every time"),
    (ex.check_derivative_row, derivative_row_binomial, "binomial"),
    (ex.check_derivative_row, lambda t, n, k: S.polynomial.derivative_row(t, n, 1), "first deriv"),
    (ex.check_derivative_row, lambda t, n, k: S.polynomial.derivative_row(t, n, k)[k:], "zeros"),
    (ex.check_derivative_row, derivative_row_nan, "nan"),
    # lesson 03 · de_casteljau_step
    (ex.check_de_casteljau_step, lambda p, t: t * p[:-1] + (1 - t) * p[1:], "swapped"),
    (
        ex.check_de_casteljau_step,
        lambda p, t: np.vstack([S.bezier.de_casteljau_step(p, t), p[-1:]]),
        "one point fewer",
    ),
    (ex.check_de_casteljau_step, S.bezier.de_casteljau_point, "whole cascade"),
    (ex.check_de_casteljau_step, lambda p, t: (p[:-1] + p[1:]) / 2, "midpoints"),
    (ex.check_de_casteljau_step, lambda p, t: S.bezier.de_casteljau_step(p, t).T, "one row"),
    # de_casteljau_point
    (ex.check_de_casteljau_point, S.bezier.de_casteljau_step, "keep going"),
    (
        ex.check_de_casteljau_point,
        lambda p, t: S.bezier.de_casteljau_point(p, 1 - t),
        "backwards",
    ),
    (ex.check_de_casteljau_point, lambda p, t: (1 - t) * p[0] + t * p[-1], "straight line"),
    (ex.check_de_casteljau_point, lambda p, t: p.mean(axis=0), "ignores t"),
    (ex.check_de_casteljau_point, bezier_degree_is_count, "number of control points"),
    (ex.check_de_casteljau_point, two_steps_only, "two steps"),
    (
        ex.check_de_casteljau_point,
        lambda p, t: S.bezier.de_casteljau_point(p, t)[None, :],
        "the point itself",
    ),
    # constant_velocity_points
    (
        ex.check_constant_velocity_points,
        lambda a, v, n: np.linspace(a, a + v, n),
        "n + 1 control points",
    ),
    (
        ex.check_constant_velocity_points,
        lambda a, v, n: a + np.arange(n + 1)[:, None] * v,
        "n times too fast",
    ),
    (
        ex.check_constant_velocity_points,
        lambda a, v, n: a + np.arange(n + 1)[:, None] / (n + 1) * v,
        "n edges apart",
    ),
    (
        ex.check_constant_velocity_points,
        lambda a, v, n: np.linspace(a + v, a, n + 1),
        "run backwards",
    ),
    (ex.check_constant_velocity_points, lambda a, v, n: np.array([a, a + v]), "two ends"),
    # bernstein_of_square
    (ex.check_bernstein_of_square, lambda n, t: t**2, "reproduces lines only"),
    (ex.check_bernstein_of_square, lambda n, t: t, "here the values are squared"),
    (
        ex.check_bernstein_of_square,
        lambda n, t: t**2 + t * (1 - t) / (n + 1),
        "one less than the number",
    ),
    (ex.check_bernstein_of_square, lambda n, t: t * t + t * (t - 1) / n, "check the sign"),
    (ex.check_bernstein_of_square, lambda n, t: (n - 1) / n * t**2, "dropped the constant"),
    (ex.check_bernstein_of_square, lambda n, t: t**2 + t / n, "end at the last value"),
    # lesson 04 · segment_midpoint
    (ex.check_segment_midpoint, lambda p, i, k: (p[i] + p[i + 1]) / 2, "midpoint of the chord"),
    (ex.check_segment_midpoint, midpoint_tangents_added, "same sign"),
    (ex.check_segment_midpoint, midpoint_quarter, "evaluate H_2"),
    (ex.check_segment_midpoint, midpoint_bezier_handles, "k/3 belongs"),
    (
        ex.check_segment_midpoint,
        lambda p, i, k: S.cardinal.segment_midpoint(p, i - 1, k),
        "indices",
    ),
    # hermite_to_bezier
    (
        ex.check_hermite_to_bezier,
        lambda p0, p1, m0, m1: np.array([p0, p0 + m0, p1 - m1, p1]),
        "three times too long",
    ),
    (
        ex.check_hermite_to_bezier,
        lambda p0, p1, m0, m1: np.array([p0, p0 + m0 / 3, p1 + m1 / 3, p1]),
        "behind p1",
    ),
    (
        ex.check_hermite_to_bezier,
        lambda p0, p1, m0, m1: np.array([p0, p0 + m0 / 4, p1 - m1 / 4, p1]),
        "not its number of control points",
    ),
    (
        ex.check_hermite_to_bezier,
        lambda p0, p1, m0, m1: np.array([p0, p0 + m0 / 3, p1 - m0 / 3, p1]),
        "q_2 is set by m1",
    ),
    (
        ex.check_hermite_to_bezier,
        lambda p0, p1, m0, m1: np.array([p0, p1, p0 + m0 / 3, p1 - m1 / 3]),
        "in the order of the curve",
    ),
    # reflected_end_tangents
    (
        ex.check_reflected_end_tangents,
        lambda p, k: k * np.array([p[1] - p[0], p[-1] - p[-2]]),
        "ends='duplicate'",
    ),
    (
        ex.check_reflected_end_tangents,
        lambda p, k: k * np.array([p[0] - p[1], p[-2] - p[-1]]),
        "the side away from P_1",
    ),
    (
        ex.check_reflected_end_tangents,
        lambda p, k: 2 * k * np.array([p[1] - p[0], p[-2] - p[-1]]),
        "still points forwards",
    ),
    (
        ex.check_reflected_end_tangents,
        lambda p, k: 2 * np.array([p[1] - p[0], p[-1] - p[-2]]),
        "use the strain k",
    ),
    (ex.check_reflected_end_tangents, every_reflected_tangent, "the two end tangents only"),
    # lesson 05 · exact_degree
    (ex.check_exact_degree, lambda n: n - 1, "fixed in advance"),
    (ex.check_exact_degree, lambda n: n, "count both"),
    (ex.check_exact_degree, lambda n: 2 * n, "the rule's own nodes, squared"),
    (ex.check_exact_degree, lambda n: 2 * n + 1, "d + 1 coefficients"),
    # parameter_at_length: Newton's step derived wrongly, or not repeated enough
    (
        ex.check_parameter_at_length,
        lambda c, s: newton(c, s, lambda c, t, s: -missing(c, t, s) / speed(c, t), clip=True),
        "direction",
    ),
    (
        ex.check_parameter_at_length,
        lambda c, s: newton(c, s, lambda c, t, s: missing(c, t, s) * speed(c, t), clip=True),
        "size",
    ),
    (
        ex.check_parameter_at_length,
        lambda c, s: newton(c, s, lambda c, t, s: missing(c, t, s) * speed(c, t)),
        "t must lie in the curve's domain",
    ),
    (
        ex.check_parameter_at_length,
        lambda c, s: newton(c, s, lambda c, t, s: missing(c, t, s) / speed(c, t), steps=2),
        "not a fixed number of times",
    ),
    # join_speed_ratio
    (ex.check_join_speed_ratio, lambda p, a: 1.0, "same share of t"),
    (ex.check_join_speed_ratio, lambda p, a: (legs(p)[0] / legs(p)[1]) ** a, "upside down"),
    (ex.check_join_speed_ratio, lambda p, a: legs(p)[1] / legs(p)[0], "raised to alpha"),
    (ex.check_join_speed_ratio, join_ratio_of_squares, "square root"),
    (ex.check_join_speed_ratio, join_ratio_of_knots, "knot intervals"),
    # lesson 06 · thomas
    (ex.check_thomas, thomas_rhs_untouched, "right-hand side too"),
    (ex.check_thomas, thomas_no_back_substitution, "back substitution"),
    (ex.check_thomas, lambda a, b, c, d: S.c2.thomas(c, b, a, d), "other way round"),
    (ex.check_thomas, thomas_lengths_n_minus_1, "not lower[i - 1]"),
    (
        ex.check_thomas,
        lambda a, b, c, d: np.linalg.solve(np.diag(b) + np.diag(a[1:], -1) + np.diag(c[:-1], 1), d),
        "O(n) elimination",
    ),
    # not_a_knot_tangents
    (ex.check_not_a_knot_tangents, lambda p: sl.CubicSpline(p).tangents, "natural spline"),
    (ex.check_not_a_knot_tangents, lambda p: not_a_knot_raw(p, 2, -2), "a sign"),
    (ex.check_not_a_knot_tangents, lambda p: not_a_knot_raw(p, -1, 1), "factor 2"),
    (ex.check_not_a_knot_tangents, lambda p: not_a_knot_raw(p, -2, -2), "copies the first"),
    # chord_natural_tangents
    (ex.check_chord_natural_tangents, lambda p: sl.CubicSpline(p).tangents, "uniform rows"),
    (ex.check_chord_natural_tangents, lambda p: chord_dense(p, total=True), "not divided"),
    (ex.check_chord_natural_tangents, lambda p: chord_dense(p, rhs_power=1), "square"),
    (ex.check_chord_natural_tangents, lambda p: chord_dense(p, crossed=True), "crossed"),
    (ex.check_chord_natural_tangents, lambda p: chord_dense(p, ends_h=False), "end rows"),
    # interpolating_control_points
    (
        ex.check_interpolating_control_points,
        lambda p: np.vstack([2 * p[0] - p[1], p, 2 * p[-1] - p[-2]]),
        "misses them",
    ),
    (ex.check_interpolating_control_points, lambda p: interpolating_dense(p, six=1.0), "6 P_i"),
    (
        ex.check_interpolating_control_points,
        lambda p: interpolating_dense(p, reflect=False),
        "not a natural end",
    ),
    (
        ex.check_interpolating_control_points,
        lambda p: interpolating_dense(p, outer=False),
        "all n + 2",
    ),
    # cubic_arc
    (ex.check_cubic_arc, lambda t: arc_with_handle(t, 4 / 3 * np.tan(t / 2)), "half angle"),
    (ex.check_cubic_arc, lambda t: arc_with_handle(t, np.tan(t / 4)), "3/8"),
    (ex.check_cubic_arc, lambda t: arc_with_handle(t, 0.5523), "depends on θ"),
    (ex.check_cubic_arc, lambda t: arc_with_handle(t, 2 / 3 * np.tan(t / 2)), "parabola"),
    (
        ex.check_cubic_arc,
        lambda t: arc_with_handle(t, 4 / 3 * np.tan(t / 4), sign=1.0),
        "behind P_3",
    ),
]

IDS = [f"{check.__name__.removeprefix('check_')}:{words}" for check, _, words in WRONG]


def test_the_catalogue_is_large_and_covers_every_exercise():
    assert len(WRONG) >= 60
    from test_new_exercises import WRONG as NEW_WRONG  # the later exercises' wrong answers

    checked = {check for check, _, _ in WRONG} | {check for check, _ in NEW_WRONG.values()}
    assert checked == {exercise.check for exercise in ex.catalogue()}


def _hint(message: str) -> str:
    lines = [line.strip() for line in message.splitlines()]
    hints = [line for line in lines if line.startswith("Hint:")]
    assert len(hints) == 1, message
    return hints[0]


@pytest.mark.parametrize(("check", "wrong", "words"), WRONG, ids=IDS)
def test_a_wrong_answer_fails_with_a_hint_that_names_it(check, wrong, words):
    verdict = check(wrong)
    assert not verdict.passed
    assert verdict.details["tier"] == "idea"
    first = verdict.message.splitlines()[0]
    assert "expected" in first or "raised" in first or "calls" in first, first
    assert words in _hint(verdict.message) or words in first, verdict.message
    assert "Formula:" not in verdict.message
    assert len(verdict.message.splitlines()) <= 3


@pytest.mark.parametrize(("check", "wrong", "words"), WRONG, ids=IDS)
def test_the_same_check_failing_again_adds_the_formula(check, wrong, words):
    check(wrong)
    again = check(wrong)
    assert not again.passed
    assert again.details["tier"] == "formula"
    assert words in again.message  # the idea is still there
    lines = again.message.splitlines()
    assert lines[-1].strip().startswith("Formula:"), again.message
    assert len(lines) <= 3


def _normalised(code: str) -> str:
    return re.sub(r"\s+", "", code)


@pytest.mark.parametrize(("check", "wrong", "words"), WRONG, ids=IDS)
def test_no_first_hint_gives_the_answer_away(check, wrong, words):
    """The first tier never holds the reference's return expression."""
    name = check.__name__.removeprefix("check_")
    source = ex.solution_source(name)
    returns = [line.split("return", 1)[1] for line in source.splitlines() if "return " in line]
    message = _normalised(check(wrong).message)
    for expression in returns:
        expression = _normalised(expression)
        if len(expression) > 12:  # `points[0]` is no give-away
            assert expression not in message, (name, expression)


def test_a_correct_answer_starts_the_tiers_over():
    wrong = lambda a, b, t: a + t * b
    ex.check_lerp(wrong)
    assert ex.check_lerp(wrong).details["tier"] == "formula"
    assert ex.check_lerp(S.linear.lerp).passed
    assert ex.check_lerp(wrong).details["tier"] == "idea"


def test_tiers_are_counted_per_check():
    ex.check_lerp(lambda a, b, t: a)
    assert ex.check_piecewise_linear(lambda p, n, t: p[0]).details["tier"] == "idea"
    assert ex.check_lerp(lambda a, b, t: a).details["tier"] == "formula"


def test_an_unfinished_stub_does_not_use_up_the_first_tier():
    """Run All checks every stub once: the student's first real attempt still gets the idea."""
    ex.check_lerp(lambda a, b, t: None)
    assert ex.check_lerp(lambda a, b, t: a + t * b).details["tier"] == "idea"
