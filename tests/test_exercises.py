"""The self-checking exercises: reference solutions pass, typical mistakes get their hint."""

import math

import numpy as np
import pytest

from splinelab import exercises as ex

# -- reference solutions, as a student would write them -------------------------------------


def polyline_length(points):
    return np.linalg.norm(np.diff(points, axis=0), axis=1).sum()


def classify_join(left, right):
    if np.allclose(left, right):
        return "C1"
    a, b = np.linalg.norm(left), np.linalg.norm(right)
    if a > 0 and b > 0 and np.allclose(left / a, right / b):
        return "G1"
    return "C0"


def moved_fraction(before, after):
    return np.mean(np.linalg.norm(after - before, axis=1) > 1e-9)


def lerp(a, b, t):
    return (1 - t) * a + t * b


def piecewise_linear(points, t):
    n = len(points)
    i = min(int(t * (n - 1)), n - 2)
    u = t * (n - 1) - i
    return lerp(points[i], points[i + 1], u)


def polyline_velocity(points, t):
    n = len(points)
    i = min(int(t * (n - 1)), n - 2)
    return (n - 1) * (points[i + 1] - points[i])


def vandermonde_matrix(nodes):
    return np.vander(nodes, increasing=True)


def cubic_coefficients(points):
    return np.linalg.solve(vandermonde_matrix(np.arange(4) / 3), points)


def derivative_row(t, degree):
    return np.array([j * t ** (j - 1) if j else 0.0 for j in range(degree + 1)])


def de_casteljau_step(points, t):
    return (1 - t) * points[:-1] + t * points[1:]


def de_casteljau_point(points, t):
    while len(points) > 1:
        points = de_casteljau_step(points, t)
    return points[0]


def bernstein_value(n, i, t):
    return math.comb(n, i) * (1 - t) ** (n - i) * t**i


def bezier_end_tangents(points):
    n = len(points) - 1
    return np.array([n * (points[1] - points[0]), n * (points[-1] - points[-2])])


def cardinal_tangents(points, k):
    return k * (points[2:] - points[:-2])


def hermite_weights(t):
    return np.array(
        [2 * t**3 - 3 * t**2 + 1, -2 * t**3 + 3 * t**2, t**3 - 2 * t**2 + t, t**3 - t**2]
    )


def segment_bezier(points, i, k):
    p = points
    q1 = p[i] + k / 3 * (p[i + 1] - p[i - 1])
    q2 = p[i + 1] - k / 3 * (p[i + 2] - p[i])
    return np.array([p[i], q1, q2, p[i + 1]])


def segment_length(segment):
    x, w = np.polynomial.legendre.leggauss(5)
    return np.sum(w / 2 * np.linalg.norm(segment.derivative((x + 1) / 2), axis=1))


def constant_speed_parameters(lengths, s):
    return np.interp(s, lengths, np.linspace(0, 1, len(lengths)))


def knot_values(points, alpha):
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1) ** alpha
    return np.concatenate([[0.0], np.cumsum(steps)])


# -- typical wrong answers that need more than a lambda ------------------------------------


def nodes_over_n(points, t):  # t_i = i / n
    n = len(points)
    i = min(int(t * n), n - 2)
    return lerp(points[i], points[i + 1], t * n - i)


def global_parameter(points, t):  # the right segment, but t as its parameter
    n = len(points)
    i = min(int(t * (n - 1)), n - 2)
    return lerp(points[i], points[i + 1], t)


def no_last_segment(points, t):  # t = 1 runs off the end
    n = len(points)
    i = int(t * (n - 1))
    return lerp(points[i], points[i + 1], t * (n - 1) - i)


def q2_plus(points, i, k):  # the sign of q_2's offset
    q = segment_bezier(points, i, k)
    q[2] = points[i + 1] + k / 3 * (points[i + 2] - points[i])
    return q


def sum_not_norm(segment):  # adds the coordinates of the velocity
    x, w = np.polynomial.legendre.leggauss(5)
    return np.sum(w / 2 * np.sum(segment.derivative((x + 1) / 2), axis=1))


REFERENCE = {
    ex.check_polyline_length: polyline_length,
    ex.check_classify_join: classify_join,
    ex.check_moved_fraction: moved_fraction,
    ex.check_lerp: lerp,
    ex.check_piecewise_linear: piecewise_linear,
    ex.check_polyline_velocity: polyline_velocity,
    ex.check_vandermonde_matrix: vandermonde_matrix,
    ex.check_cubic_coefficients: cubic_coefficients,
    ex.check_derivative_row: derivative_row,
    ex.check_de_casteljau_step: de_casteljau_step,
    ex.check_de_casteljau_point: de_casteljau_point,
    ex.check_bernstein_value: bernstein_value,
    ex.check_bezier_end_tangents: bezier_end_tangents,
    ex.check_cardinal_tangents: cardinal_tangents,
    ex.check_hermite_weights: hermite_weights,
    ex.check_segment_bezier: segment_bezier,
    ex.check_segment_length: segment_length,
    ex.check_constant_speed_parameters: constant_speed_parameters,
    ex.check_knot_values: knot_values,
}


@pytest.mark.parametrize("check", REFERENCE, ids=lambda c: c.__name__)
def test_reference_solution_passes(check):
    verdict = check(REFERENCE[check])
    assert verdict.passed, verdict.message
    assert verdict.message.startswith("✔ Correct")


@pytest.mark.parametrize("check", REFERENCE, ids=lambda c: c.__name__)
def test_unfinished_stub_is_told_to_return(check):
    def stub(*args): ...  # the exercise cell as the student first sees it

    verdict = check(stub)
    assert not verdict.passed
    assert "returned None" in verdict.message
    assert "\n" not in verdict.message  # one line, no traceback


@pytest.mark.parametrize("check", REFERENCE, ids=lambda c: c.__name__)
def test_student_error_is_one_line_with_its_type(check):
    def broken(*args):
        raise KeyError("oops")

    verdict = check(broken)
    assert not verdict.passed
    first, *rest = verdict.message.splitlines()
    assert "raised KeyError: 'oops'" in first
    assert len(rest) == 1
    assert rest[0].strip().startswith("Hint:")
    assert "Traceback" not in verdict.message


@pytest.mark.parametrize("check", REFERENCE, ids=lambda c: c.__name__)
def test_not_a_function(check):
    verdict = check(42)
    assert not verdict.passed
    assert "needs your function itself" in verdict.message


# -- typical wrong answers: (check, wrong function, words the hint must contain) -----------

WRONG = [
    # lesson 00
    (ex.check_polyline_length, lambda p: (np.diff(p, axis=0) ** 2).sum(), "square root"),
    (
        ex.check_polyline_length,
        lambda p: polyline_length(np.vstack([p, p[:1]])),
        "closed the polygon",
    ),
    (
        ex.check_polyline_length,
        lambda p: np.linalg.norm(np.diff(p, axis=0), axis=1),
        "length of every segment",
    ),
    (ex.check_polyline_length, lambda p: np.linalg.norm(p[-1] - p[0]), "straight distance"),
    (
        ex.check_classify_join,
        lambda a, b: "C1" if np.allclose(a, b) else "C0",
        "lengths may differ",
    ),
    (
        ex.check_classify_join,
        lambda a, b: (
            "C1"
            if np.allclose(a, b)
            else ("G1" if abs(a[0] * b[1] - a[1] * b[0]) < 1e-9 and np.any(a) else "C0")
        ),
        "same way",
    ),
    (
        ex.check_classify_join,
        lambda a, b: "G1" if classify_join(a, b) != "C0" else "C0",
        "stronger name",
    ),
    (ex.check_classify_join, lambda a, b: "C^1" if np.allclose(a, b) else "C^0", "exactly"),
    (ex.check_moved_fraction, lambda b, a: 1 - moved_fraction(b, a), "stayed put"),
    (
        ex.check_moved_fraction,
        lambda b, a: np.sum(np.linalg.norm(a - b, axis=1) > 1e-9),
        "divide by the number",
    ),
    (ex.check_moved_fraction, lambda b, a: np.mean(np.any(a != b, axis=1)), "tolerance"),
    # lesson 01
    (ex.check_lerp, lambda a, b, t: (1 - t) * b + t * a, "swapped"),
    (ex.check_lerp, lambda a, b, t: a + t * b, "a + t·(b - a)"),
    (ex.check_lerp, lambda a, b, t: lerp(a, b, np.clip(t, 0, 1)), "do not clamp"),
    (ex.check_piecewise_linear, nodes_over_n, "i / (n - 1)"),
    (ex.check_piecewise_linear, global_parameter, "local parameter"),
    (ex.check_piecewise_linear, no_last_segment, "IndexError"),
    (ex.check_piecewise_linear, lambda p, t: p[0], "find the segment"),
    (
        ex.check_polyline_velocity,
        lambda p, t: polyline_velocity(p, t) / (len(p) - 1),
        "chain rule",
    ),
    (ex.check_polyline_velocity, lambda p, t: -polyline_velocity(p, t), "not P_i - P_{i+1}"),
    (
        ex.check_polyline_velocity,
        lambda p, t: polyline_velocity(p, t) * len(p) / (len(p) - 1),
        "number of segments",
    ),
    # lesson 02
    (ex.check_vandermonde_matrix, lambda t: np.vander(t), "increasing=True"),
    (ex.check_vandermonde_matrix, lambda t: np.vander(t, increasing=True).T, "transpose"),
    (
        ex.check_vandermonde_matrix,
        lambda t: np.asarray(t)[:, None] ** np.arange(1, len(t) + 1),
        "t⁰ = 1",
    ),
    (
        ex.check_vandermonde_matrix,
        lambda t: np.vander(t, len(t) - 1, increasing=True),
        "square",
    ),
    (
        ex.check_cubic_coefficients,
        lambda p: np.linalg.solve(np.vander(np.arange(4) / 4, increasing=True), p),
        "not i / 4",
    ),
    (ex.check_cubic_coefficients, lambda p: cubic_coefficients(p).T, "shape (4, 2)"),
    (ex.check_cubic_coefficients, lambda p: np.polyfit(np.arange(4) / 3, p, 3), "polyfit"),
    (
        ex.check_cubic_coefficients,
        lambda p: vandermonde_matrix(np.arange(4) / 3) @ p,
        "np.linalg.solve",
    ),
    (ex.check_derivative_row, lambda t, n: derivative_row(t, n)[1:], "leading 0"),
    (
        ex.check_derivative_row,
        lambda t, n: np.concatenate([[0.0], t ** np.arange(n)]),
        "forgot the factor j",
    ),
    (
        ex.check_derivative_row,
        lambda t, n: np.arange(n + 1) * t ** np.arange(n + 1),
        "drops by one",
    ),
    # lesson 03
    (ex.check_de_casteljau_step, lambda p, t: t * p[:-1] + (1 - t) * p[1:], "swapped"),
    (
        ex.check_de_casteljau_step,
        lambda p, t: np.vstack([de_casteljau_step(p, t), p[-1:]]),
        "one point fewer",
    ),
    (ex.check_de_casteljau_step, de_casteljau_point, "whole cascade"),
    (ex.check_de_casteljau_point, de_casteljau_step, "keep going"),
    (ex.check_de_casteljau_point, lambda p, t: de_casteljau_point(p, 1 - t), "backwards"),
    (ex.check_de_casteljau_point, lambda p, t: (1 - t) * p[0] + t * p[-1], "straight line"),
    (ex.check_de_casteljau_point, lambda p, t: p.mean(axis=0), "ignores t"),
    (ex.check_bernstein_value, lambda n, i, t: (1 - t) ** (n - i) * t**i, "math.comb"),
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
        ex.check_bezier_end_tangents,
        lambda p: np.array([p[1] - p[0], p[-1] - p[-2]]),
        "degree N as a factor",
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
    # lesson 04
    (ex.check_cardinal_tangents, lambda p, k: k * (p[2:] - p[1:-1]), "both neighbours"),
    (ex.check_cardinal_tangents, lambda p, k: 0.5 * (p[2:] - p[:-2]), "strain k"),
    (ex.check_cardinal_tangents, lambda p, k: 2 * k * np.gradient(p, axis=0), "n - 2 rows"),
    (ex.check_cardinal_tangents, lambda p, k: k * (p[:-2] - p[2:]), "forwards"),
    (ex.check_hermite_weights, lambda t: hermite_weights(t)[[0, 2, 1, 3]], "points first"),
    (
        ex.check_hermite_weights,
        lambda t: hermite_weights(t) * np.array([1, 1, 1, -1]),
        "negative inside",
    ),
    (ex.check_hermite_weights, lambda t: np.array([1 - t, t, 0, 0]), "lerp's weights"),
    (ex.check_segment_bezier, lambda p, i, k: segment_bezier(p, i, 3 * k), "k/3"),
    (ex.check_segment_bezier, q2_plus, "behind P_{i+1}"),
    (ex.check_segment_bezier, lambda p, i, k: segment_bezier(p, i, k)[1:3], "all four"),
    (ex.check_segment_bezier, lambda p, i, k: segment_bezier(p, i - 1, k), "indices"),
    # lesson 05
    (ex.check_segment_length, lambda c: 2 * segment_length(c), "w / 2"),
    (ex.check_segment_length, lambda c: np.linalg.norm(c(1.0) - c(0.0)), "straight distance"),
    (ex.check_segment_length, sum_not_norm, "length of the velocity"),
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
    (ex.check_knot_values, lambda p, a: knot_values(p, a)[1:], "t_0 = 0"),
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
        "cumsum",
    ),
]


@pytest.mark.parametrize(
    ("check", "wrong", "words"), WRONG, ids=[f"{c.__name__}:{w}" for c, _, w in WRONG]
)
def test_typical_mistake_gets_its_hint(check, wrong, words):
    verdict = check(wrong)
    assert not verdict.passed
    assert words in verdict.message
    assert "expected" in verdict.message or "raised" in verdict.message


def test_verdict_renders_as_text_and_html():
    good, bad = ex.check_lerp(lerp), ex.check_lerp(lambda a, b, t: a)
    assert repr(good) == good.message
    assert bool(good) is True
    assert bool(bad) is False
    assert "#1b7837" in good._repr_html_()
    assert "#b2182b" in bad._repr_html_()
    assert "&lt;" in ex.Verdict(False, "<b>")._repr_html_()  # escaped


def test_long_arrays_are_summarised_in_verdicts():
    verdict = ex.check_moved_fraction(lambda b, a: np.mean(np.any(a != b, axis=1)))
    assert "<array of shape (50, 2)>" in verdict.message
    assert len(verdict.message) < 400
