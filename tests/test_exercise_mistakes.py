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


def nodes_over_n(points, t):  # t_i = i / n
    n = len(points)
    i = min(int(t * n), n - 2)
    return S.linear.lerp(points[i], points[i + 1], t * n - i)


def global_parameter(points, t):  # the right segment, but t as its parameter
    n = len(points)
    i = min(int(t * (n - 1)), n - 2)
    return S.linear.lerp(points[i], points[i + 1], t)


def no_last_segment(points, t):  # t = 1 runs off the end
    n = len(points)
    i = int(t * (n - 1))
    return S.linear.lerp(points[i], points[i + 1], t * (n - 1) - i)


def nearest_node(points, t):  # round() instead of floor
    n = len(points)
    i = min(round(t * (n - 1)), n - 2)
    return S.linear.lerp(points[i], points[i + 1], t * (n - 1) - i)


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


def q2_plus(points, i, k):  # the sign of q_2's offset
    q = S.cardinal.segment_bezier(points, i, k)
    q[2] = points[i + 1] + k / 3 * (points[i + 2] - points[i])
    return q


def full_tangent_handles(points, i, k):  # the handles at the whole tangent, not a third
    p = points
    return np.array(
        [p[i], p[i] + k * (p[i + 1] - p[i - 1]), p[i + 1] - k * (p[i + 2] - p[i]), p[i + 1]]
    )


def gauss_unmapped(segment):  # the nodes of [-1, 1] used as they are
    x, w = np.polynomial.legendre.leggauss(5)
    return np.sum(w / 2 * np.linalg.norm(segment.derivative(np.clip(x, 0, 1)), axis=1))


def sum_not_norm(segment):  # adds the coordinates of the velocity
    x, w = np.polynomial.legendre.leggauss(5)
    return np.sum(w / 2 * np.sum(segment.derivative((x + 1) / 2), axis=1))


def gauss_20(segment):  # a finer rule than asked for
    x, w = np.polynomial.legendre.leggauss(20)
    return np.sum(w / 2 * np.linalg.norm(segment.derivative((x + 1) / 2), axis=1))


def knots_alpha_after_sum(points, alpha):
    distances = np.linalg.norm(np.diff(points, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(distances) ** alpha])


def bernstein_comb_minus_one(n, i, t):
    return math.comb(n, i - 1) * (1 - t) ** (n - i) * t**i


# lesson 06: the natural spline's system built with a slip, as a student would
def natural_system_solved(points, first=(2, 1), last=(1, 2), chord_from=-1, three=3.0):
    n = len(points)
    A = np.zeros((n, n))
    rhs = np.zeros((n, 2))
    A[0, :2] = first
    rhs[0] = three * (points[1] - points[0])
    for i in range(1, n - 1):
        A[i, i - 1 : i + 2] = [1, 4, 1]
        rhs[i] = three * (points[i + 1] - points[i + chord_from])
    A[-1, -2:] = last
    rhs[-1] = three * (points[-1] - points[-2])
    return np.linalg.solve(A, rhs)


def natural_zero_ends(points):  # m_0 = m_{n-1} = 0
    n = len(points)
    A = np.eye(n)
    rhs = np.zeros((n, 2))
    for i in range(1, n - 1):
        A[i, i - 1 : i + 2] = [1, 4, 1]
        rhs[i] = 3 * (points[i + 1] - points[i - 1])
    return np.linalg.solve(A, rhs)


def basis_no_guard(knots, i, p, u):  # divides by zero at repeated knots
    if p == 0:
        return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
    rise = (u - knots[i]) / (knots[i + p] - knots[i])
    fall = (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1])
    return rise * basis_no_guard(knots, i, p - 1, u) + fall * basis_no_guard(knots, i + 1, p - 1, u)


def basis_closed_span(knots, i, p, u):  # u_i <= u <= u_{i+1}
    if p == 0:
        return 1.0 if knots[i] <= u <= knots[i + 1] else 0.0
    value = 0.0
    if knots[i + p] > knots[i]:
        rise = (u - knots[i]) / (knots[i + p] - knots[i])
        value += rise * basis_closed_span(knots, i, p - 1, u)
    if knots[i + p + 1] > knots[i + 1]:
        fall = (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1])
        value += fall * basis_closed_span(knots, i + 1, p - 1, u)
    return value


def basis_crossed(knots, i, p, u):  # the rising weight on N_{i+1}, the falling one on N_i
    if p == 0:
        return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
    value = 0.0
    if knots[i + p] > knots[i]:
        rise = (u - knots[i]) / (knots[i + p] - knots[i])
        value += rise * basis_crossed(knots, i + 1, p - 1, u)
    if knots[i + p + 1] > knots[i + 1]:
        fall = (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1])
        value += fall * basis_crossed(knots, i, p - 1, u)
    return value


def basis_short_second(knots, i, p, u):  # u_{i+p} where u_{i+p+1} belongs
    if p == 0:
        return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
    value = 0.0
    if knots[i + p] > knots[i]:
        rise = (u - knots[i]) / (knots[i + p] - knots[i])
        value += rise * basis_short_second(knots, i, p - 1, u)
    if knots[i + p] > knots[i + 1]:
        fall = (knots[i + p] - u) / (knots[i + p] - knots[i + 1])
        value += fall * basis_short_second(knots, i + 1, p - 1, u)
    return value


def basis_zero_if_any_gap(knots, i, p, u):  # one zero denominator drops both terms
    if p == 0:
        return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
    if knots[i + p] == knots[i] or knots[i + p + 1] == knots[i + 1]:
        return 0.0
    rise = (u - knots[i]) / (knots[i + p] - knots[i])
    fall = (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1])
    return rise * basis_zero_if_any_gap(knots, i, p - 1, u) + fall * basis_zero_if_any_gap(
        knots, i + 1, p - 1, u
    )


def de_boor_variant(control_points, knots, degree, u, alpha=None, top=None, span=None):
    p, n = degree, len(control_points)
    j = int(np.searchsorted(knots, u, side="right")) - 1 if span is None else span(knots, u)
    j = min(max(j, p), n - 1)
    level = control_points[j - p : j + 1]
    for r in range(1, p + 1):
        i = np.arange(j - p + r, j + 1)
        end = i + p + 1 - r if top is None else top(i, p, r)
        a = (u - knots[i]) / (knots[end] - knots[i]) if alpha is None else np.full(len(i), u)
        level = (1 - a[:, None]) * level[:-1] + a[:, None] * level[1:]
    return level


def kb_swapped(points, T, C, B):
    incoming, outgoing = S.c2.kb_tangents(points, T, C, B)
    return np.array([outgoing, incoming])


def uniform_through_points(points):  # thirds of the middle leg, ends at P_1 and P_2
    _, P1, P2, _ = points
    return np.array([P1, (2 * P1 + P2) / 3, (P1 + 2 * P2) / 3, P2])


def uniform_centroid_ends(points):
    P0, P1, P2, P3 = points
    return np.array([(P0 + P1 + P2) / 3, (2 * P1 + P2) / 3, (P1 + 2 * P2) / 3, (P1 + P2 + P3) / 3])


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
    (ex.check_lerp, lambda a, b, t: (1 - t) * b + t * a, "swapped"),
    (ex.check_lerp, lambda a, b, t: a + t * b, "direction of b"),
    (ex.check_lerp, lambda a, b, t: S.linear.lerp(a, b, np.clip(t, 0, 1)), "do not clamp"),
    (ex.check_lerp, lambda a, b, t: t * (b - a), "only the step"),
    (ex.check_lerp, lambda a, b, t: (a + b) / 2, "midpoint"),
    # piecewise_linear
    (ex.check_piecewise_linear, nodes_over_n, "n - 1 segments"),
    (ex.check_piecewise_linear, global_parameter, "local parameter"),
    (ex.check_piecewise_linear, no_last_segment, "IndexError"),
    (ex.check_piecewise_linear, nearest_node, "nearest node"),
    (
        ex.check_piecewise_linear,
        lambda p, t: p[min(int(t * (len(p) - 1)), len(p) - 2)],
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
    # bernstein_value
    (ex.check_bernstein_value, lambda n, i, t: (1 - t) ** (n - i) * t**i, "sum to 1"),
    (ex.check_bernstein_value, bernstein_comb_minus_one, "not C(n, i - 1)"),
    (
        ex.check_bernstein_value,
        lambda n, i, t: math.comb(n, i) * t ** (n - i) * (1 - t) ** i,
        "powers are swapped",
    ),
    (
        ex.check_bernstein_value,
        lambda n, i, t: math.comb(n, i) * (1 - t) ** (n - i - 1) * t**i,
        "add up to n",
    ),
    (
        ex.check_bernstein_value,
        lambda n, i, t: math.comb(n + 1, i) * (1 - t) ** (n - i) * t**i,
        "not C(n + 1, i)",
    ),
    # bezier_end_tangents
    (
        ex.check_bezier_end_tangents,
        lambda p: np.array([p[1] - p[0], p[-1] - p[-2]]),
        "too short",
    ),
    (
        ex.check_bezier_end_tangents,
        lambda p: len(p) * np.array([p[1] - p[0], p[-1] - p[-2]]),
        "one less than the number",
    ),
    (
        ex.check_bezier_end_tangents,
        lambda p: (len(p) - 1) * np.array([p[1] - p[0], p[-2] - p[-1]]),
        "arrives from P_{N-1}",
    ),
    (
        ex.check_bezier_end_tangents,
        lambda p: (len(p) - 1) * np.array([p[-1] - p[0], p[-1] - p[0]]),
        "next to that end",
    ),
    # lesson 04 · cardinal_tangents
    (ex.check_cardinal_tangents, lambda p, k: k * (p[2:] - p[1:-1]), "both neighbours"),
    (ex.check_cardinal_tangents, lambda p, k: 0.5 * (p[2:] - p[:-2]), "strain k"),
    (ex.check_cardinal_tangents, lambda p, k: 2 * k * np.gradient(p, axis=0), "n - 2 rows"),
    (ex.check_cardinal_tangents, lambda p, k: k * (p[:-2] - p[2:]), "forwards"),
    (ex.check_cardinal_tangents, lambda p, k: k / 2 * (p[2:] - p[:-2]), "no extra 1/2"),
    # hermite_weights
    (
        ex.check_hermite_weights,
        lambda t: S.cardinal.hermite_weights(t)[[0, 2, 1, 3]],
        "points first",
    ),
    (
        ex.check_hermite_weights,
        lambda t: S.cardinal.hermite_weights(t) * np.array([1, 1, 1, -1]),
        "negative inside",
    ),
    (ex.check_hermite_weights, lambda t: np.array([1 - t, t, 0, 0]), "lerp's weights"),
    (
        ex.check_hermite_weights,
        lambda t: S.cardinal.hermite_weights(t)[[0, 1, 3, 2]],
        "tangent weights are swapped",
    ),
    (
        ex.check_hermite_weights,
        lambda t: np.array([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t**2 * (1 - t), t**3]),
        "Bernstein",
    ),
    # segment_bezier
    (ex.check_segment_bezier, full_tangent_handles, "a third of the tangent"),
    (ex.check_segment_bezier, q2_plus, "behind P_{i+1}"),
    (
        ex.check_segment_bezier,
        lambda p, i, k: S.cardinal.segment_bezier(p, i, k)[1:3],
        "all four",
    ),
    (
        ex.check_segment_bezier,
        lambda p, i, k: S.cardinal.segment_bezier(p, i - 1, k),
        "indices",
    ),
    # lesson 05 · segment_length
    (ex.check_segment_length, lambda c: 2 * S.applications.segment_length(c), "w / 2"),
    (ex.check_segment_length, gauss_unmapped, "map the nodes"),
    (ex.check_segment_length, lambda c: np.linalg.norm(c(1.0) - c(0.0)), "straight distance"),
    (ex.check_segment_length, sum_not_norm, "length of the velocity"),
    (ex.check_segment_length, gauss_20, "more accurate"),
    (ex.check_segment_length, lambda c: sl.arc_length(c), "more accurate"),
    # constant_speed_parameters
    (
        ex.check_constant_speed_parameters,
        lambda lengths, s: np.interp(s, np.linspace(0, 1, len(lengths)), lengths),
        "looks x up in xp",
    ),
    (ex.check_constant_speed_parameters, lambda lengths, s: s / lengths[-1], "naive"),
    (
        ex.check_constant_speed_parameters,
        lambda lengths, s: np.interp(s, lengths, np.arange(len(lengths), dtype=float)),
        "not the indices",
    ),
    # knot_values
    (ex.check_knot_values, lambda p, a: S.applications.knot_values(p, a)[1:], "t_0 = 0"),
    (
        ex.check_knot_values,
        lambda p, a: np.concatenate(
            [[0.0], np.cumsum(np.sum(np.diff(p, axis=0) ** 2, axis=1) ** a)]
        ),
        "square root",
    ),
    (
        ex.check_knot_values,
        lambda p, a: np.concatenate([[0.0], np.linalg.norm(np.diff(p, axis=0), axis=1) ** a]),
        "np.cumsum",
    ),
    (ex.check_knot_values, knots_alpha_after_sum, "before adding"),
    # lesson 06 · natural_tangents
    (ex.check_natural_tangents, lambda p: natural_system_solved(p, (4, 1), (1, 4)), "not joins"),
    (ex.check_natural_tangents, lambda p: natural_system_solved(p, last=(2, 1)), "other way"),
    (ex.check_natural_tangents, lambda p: natural_system_solved(p, chord_from=0), "both segments"),
    (ex.check_natural_tangents, lambda p: natural_system_solved(p, three=1.0), "factor 3"),
    (ex.check_natural_tangents, natural_zero_ends, "clamped ends"),
    (
        ex.check_natural_tangents,
        lambda p: (len(p) - 1) * S.c2.natural_tangents(p),
        "per unit of a segment",
    ),
    (
        ex.check_natural_tangents,
        lambda p: np.gradient(p, axis=0),
        "one C² row for each inner point",
    ),
    # basis_value
    (ex.check_basis_value, basis_no_guard, "counts as 0"),
    (ex.check_basis_value, basis_closed_span, "half-open"),
    (ex.check_basis_value, basis_crossed, "crossed"),
    (ex.check_basis_value, basis_short_second, "second term's knots"),
    (ex.check_basis_value, basis_zero_if_any_gap, "its own term only"),
    # de_boor_point
    (
        ex.check_de_boor_point,
        lambda c, k, p, u: de_boor_variant(c, k, p, u, alpha="u")[0],
        "de Casteljau's lerp",
    ),
    (
        ex.check_de_boor_point,
        lambda c, k, p, u: de_boor_variant(c, k, p, u, top=lambda i, p, r: i + p)[0],
        "move closer",
    ),
    (
        ex.check_de_boor_point,
        lambda c, k, p, u: de_boor_variant(c, k, p, u, span=lambda k, u: 0)[0],
        "find the span",
    ),
    (
        ex.check_de_boor_point,
        lambda c, k, p, u: de_boor_variant(
            c, k, p, u, span=lambda k, u: int(np.searchsorted(k, u, side="right"))
        )[0],
        "off by one",
    ),
    (ex.check_de_boor_point, lambda c, k, p, u: de_boor_variant(c, k, p, u), "shape (1, 2)"),
    # kb_tangents
    (ex.check_kb_tangents, kb_swapped, "swapped"),
    (ex.check_kb_tangents, lambda p, T, C, B: S.c2.kb_tangents(p, T, C, -B), "sign of the bias"),
    (ex.check_kb_tangents, lambda p, T, C, B: S.c2.kb_tangents(p, -T, C, B), "shortens"),
    (ex.check_kb_tangents, lambda p, T, C, B: 2 * S.c2.kb_tangents(p, T, C, B), "1/2 is missing"),
    (
        ex.check_kb_tangents,
        lambda p, T, C, B: np.array([(1 - T) / 2 * (p[2] - p[0])] * 2),
        "two chords apart",
    ),
    # uniform_segment_bezier
    (ex.check_uniform_segment_bezier, uniform_through_points, "does not pass through"),
    (ex.check_uniform_segment_bezier, uniform_centroid_ends, "centroid"),
    (
        ex.check_uniform_segment_bezier,
        lambda p: S.cardinal.segment_bezier(p, 1, 0.5),
        "Catmull-Rom",
    ),
    (
        ex.check_uniform_segment_bezier,
        lambda p: S.c2.uniform_segment_bezier(p)[[0, 2, 1, 3]],
        "nearer P_1",
    ),
    (
        ex.check_uniform_segment_bezier,
        lambda p: S.c2.uniform_segment_bezier(p)[1:3],
        "all four",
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
    assert ex.check_piecewise_linear(lambda p, t: p[0]).details["tier"] == "idea"
    assert ex.check_lerp(lambda a, b, t: a).details["tier"] == "formula"


def test_an_unfinished_stub_does_not_use_up_the_first_tier():
    """Run All checks every stub once: the student's first real attempt still gets the idea."""
    ex.check_lerp(lambda a, b, t: None)
    assert ex.check_lerp(lambda a, b, t: a + t * b).details["tier"] == "idea"
