"""Vandermonde systems, Chebyshev nodes, interpolation, constraints and least squares.

Oracles: numpy.polynomial (polyvander, polyder, polyval, Chebyshev), numpy.polyfit,
a Horner loop in Python floats (curve.horner's order, bit for bit),
numpy.linalg.cond, scipy's BarycentricInterpolator, KroghInterpolator and
BPoly.from_derivatives.
"""

import math
import warnings

import numpy as np
import numpy.polynomial.polynomial as npoly
import pytest
from conftest import assert_close, central_difference, point_arrays, scale_of, well_spread_nodes
from hypothesis import given
from hypothesis import strategies as st
from numpy.polynomial import Chebyshev
from scipy.interpolate import BarycentricInterpolator, BPoly, KroghInterpolator

import splinelab as sl
from splinelab.curve import horner
from splinelab.polynomial import IllConditionedWarning, condition_note

T = np.linspace(0.0, 1.0, 41)


def _quiet_barycentric(nodes, values):
    # scipy divides by the node spread, which is 0 for a single node: harmless here
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return BarycentricInterpolator(nodes, values)


# --- vandermonde ----------------------------------------------------------------------------


@pytest.mark.parametrize("degree", [0, 1, 3, 6])
@pytest.mark.parametrize("derivative", [0, 1, 2, 3, 7])
def test_vandermonde_rows_are_derivatives_of_the_monomials(degree, derivative):
    t = np.random.default_rng(degree + 10 * derivative).uniform(-1.5, 1.5, 5)
    matrix = sl.vandermonde(t, degree, derivative=derivative)
    assert matrix.shape == (5, degree + 1)
    for j in range(degree + 1):
        monomial = np.zeros(j + 1)
        monomial[j] = 1.0
        column = npoly.polyval(t, npoly.polyder(monomial, derivative))
        assert_close(matrix[:, j], column, 1e-13, scale_of(column))
    if derivative == 0:
        assert_close(matrix, npoly.polyvander(t, degree), 1e-15, scale_of(matrix))


def test_vandermonde_cubic_tangent_row_is_0_1_2t_3t2():
    t = np.random.default_rng(5).uniform(0, 1, 4)
    rows = sl.vandermonde(t, 3, derivative=1)
    assert_close(rows, np.column_stack([0 * t, 0 * t + 1, 2 * t, 3 * t**2]), 1e-15)


def test_vandermonde_defaults_to_a_square_matrix_and_takes_a_scalar():
    nodes = np.linspace(0, 1, 5)
    assert_close(sl.vandermonde(nodes), np.vander(nodes, increasing=True), 0.0)
    assert sl.vandermonde(0.5, 2).shape == (1, 3)


# --- chebyshev_nodes ------------------------------------------------------------------------


@pytest.mark.parametrize("n", [1, 2, 3, 4, 7, 16, 33])
def test_chebyshev_nodes_of_the_first_kind_are_the_roots_of_t_n(n):
    nodes = sl.chebyshev_nodes(n, kind=1)
    i = np.arange(n)
    expected = np.sort((1.0 - np.cos(np.pi * (2 * i + 1) / (2 * n))) / 2.0)
    assert_close(nodes, expected, 1e-15)
    assert np.all(np.diff(nodes) > 0)
    assert np.all((nodes > 0) & (nodes < 1))
    assert_close(nodes + nodes[::-1], np.ones(n), 1e-15)
    t_n = Chebyshev.basis(n)
    assert_close(t_n(2 * nodes - 1), np.zeros(n), 1e-12 * n)


@pytest.mark.parametrize("n", [2, 3, 4, 7, 16, 33])
def test_chebyshev_nodes_of_the_second_kind_are_the_extrema_of_t_n_minus_1(n):
    nodes = sl.chebyshev_nodes(n)  # kind=2 is the default
    assert_close(nodes, sl.chebyshev_nodes(n, kind=2), 0.0)
    i = np.arange(n)
    expected = (1.0 - np.cos(np.pi * i / (n - 1))) / 2.0
    assert_close(nodes, expected, 1e-15)
    assert nodes[0] == 0.0
    assert nodes[-1] == 1.0
    assert np.all(np.diff(nodes) > 0)
    assert np.array_equal(nodes + nodes[::-1], np.ones(n))  # exactly symmetric
    t_m = Chebyshev.basis(n - 1)
    assert_close(np.abs(t_m(2 * nodes - 1)), np.ones(n), 1e-12)
    assert_close(t_m.deriv()(2 * nodes[1:-1] - 1), np.zeros(n - 2), 1e-10 * n**2)


# --- PolynomialCurve ------------------------------------------------------------------------


@given(point_arrays(1, 8), st.integers(0, 9))
def test_polynomial_curve_and_its_derivatives_match_numpy_polyval(coefficients, order):
    curve = sl.PolynomialCurve(coefficients)
    assert curve.degree == coefficients.shape[0] - 1
    derived = npoly.polyder(coefficients, order) if order else coefficients
    expected = npoly.polyval(T, derived).T
    scale = scale_of(coefficients) * max(1, math.factorial(min(order, curve.degree)) * 8**order)
    assert_close(curve.derivative(T, order), expected, 1e-13, scale)
    if order == 0:
        assert_close(curve(T), expected, 1e-13, scale)


def test_polynomial_curve_extrapolates_only_when_asked():
    coefficients = np.array([[1.0, 0.0], [-2.0, 1.0], [0.5, 3.0]])
    t = np.array([-1.5, 2.5])
    curve = sl.PolynomialCurve(coefficients, extrapolate=True)
    assert_close(curve(t), npoly.polyval(t, coefficients).T, 1e-14)
    assert_close(curve.derivative(t), npoly.polyval(t, npoly.polyder(coefficients)).T, 1e-14)
    with pytest.raises(ValueError, match="extrapolate=True"):
        sl.PolynomialCurve(coefficients)(t)
    assert repr(curve) == "PolynomialCurve(degree=2, dimension=2)"
    assert curve.nodes is None
    assert curve.condition_number is None


# --- horner ---------------------------------------------------------------------------------


def _horner_by_hand(coefficients, t: float) -> float:
    """An independent Horner loop in Python floats, in the order curve.horner promises."""
    value = t * coefficients[-1] if len(coefficients) > 1 else coefficients[0]
    for a in coefficients[-2:0:-1]:
        value = (value + a) * t
    return value + coefficients[0] if len(coefficients) > 1 else value


@pytest.mark.parametrize("degree", [0, 1, 2, 5, 20, 59])
def test_horner_is_numpy_polyval_bit_for_bit_and_the_curve_to_rounding(degree):
    rng = np.random.default_rng(900 + degree)
    # huge coefficients that cancel, as a Vandermonde solve of degree 59 gives
    scales = 10.0 ** rng.uniform(-3, 14, (degree + 1, 1))
    coefficients = rng.normal(0.0, 1.0, (degree + 1, 2)) * scales
    t = np.concatenate([np.linspace(0.0, 1.0, 513), rng.uniform(-1.2, 1.2, 40)])
    values = horner(coefficients, t)
    assert values.shape == (t.size, 2)
    # numpy's polyval is Horner's rule with the same operations (c0 = a_j + c0 * t)
    np.testing.assert_array_equal(values, npoly.polyval(t, coefficients).T)
    for i in range(0, t.size, 37):
        for c in range(2):
            assert values[i, c] == _horner_by_hand(list(coefficients[:, c]), float(t[i]))
    # one coordinate: shape (m,); a scalar t: one value per coordinate
    np.testing.assert_array_equal(horner(coefficients[:, 1], t), values[:, 1])
    assert horner(coefficients, float(t[3])).tolist() == values[3].tolist()
    assert isinstance(horner(coefficients[:, 0], 0.25), float | np.floating)
    # the curve's own evaluation sums in another order: equal to rounding of the terms
    inside = t[(t >= 0) & (t <= 1)]
    terms = np.abs(npoly.polyval(np.abs(inside), np.abs(coefficients)).T)
    curve = sl.PolynomialCurve(coefficients)(inside)
    assert np.all(np.abs(curve - horner(coefficients, inside)) <= 1e-13 * (terms + 1e-300))


def test_horner_is_exact_where_every_step_is():
    # (1 + t)^k with binomial coefficients at t = 2 is 3^k, in integers below 2^53
    for k in (1, 7, 30):
        coefficients = np.array([math.comb(k, j) for j in range(k + 1)], dtype=float)
        assert horner(coefficients, 2.0) == 3.0**k
    assert horner([[4.0, -1.0]], np.array([0.0, 1e300])).tolist() == [[4.0, -1.0]] * 2


@pytest.mark.parametrize(
    ("coefficients", "t", "error", "match"),
    [
        ([], 0.5, ValueError, "coefficients must have shape"),
        (np.zeros((2, 2, 2)), 0.5, ValueError, "coefficients must have shape"),
        ([1.0, math.nan], 0.5, ValueError, "coefficients must be finite"),
        (["a", "b"], 0.5, TypeError, "coefficients must contain real numbers"),
        ([1.0, 2.0], np.zeros((2, 2)), ValueError, "t must be a number or a 1-D array"),
        ([1.0, 2.0], math.inf, ValueError, "t must be finite"),
        ([1.0, 2.0], "x", TypeError, "t must contain real numbers"),
        ([0.0, 0.0, 1e200], 1e100, ValueError, "p\\(t\\) at t=1e\\+100"),
    ],
)
def test_horner_refuses_bad_input_naming_the_argument(coefficients, t, error, match):
    with pytest.raises(error, match=match):
        horner(coefficients, t)


# --- interpolate_polynomial -----------------------------------------------------------------


@pytest.mark.filterwarnings("ignore:invalid value:RuntimeWarning:scipy")  # scipy at its nodes
@pytest.mark.parametrize("method", ["vandermonde", "barycentric"])
@pytest.mark.parametrize("n", [1, 2, 3, 5, 8])
def test_interpolate_polynomial_matches_scipy_barycentric_interpolator(method, n):
    rng = np.random.default_rng(100 + n)
    points = rng.normal(size=(n, 2))
    nodes = well_spread_nodes(rng, n)
    curve = sl.interpolate_polynomial(points, nodes, method=method)
    oracle = _quiet_barycentric(nodes, points)
    assert curve.degree == n - 1
    assert_close(curve.nodes, nodes, 0.0)
    # solving the Vandermonde system loses digits in proportion to its condition number
    rtol = 1e-12 if method == "barycentric" else max(1e-12, 1e-15 * curve.condition_number)
    assert_close(curve(nodes), points, rtol, scale_of(points))
    assert_close(curve(T), oracle(T), rtol, scale_of(oracle(T)))
    for order in range(1, n + 2):
        expected = oracle.derivative(T, order) if order < n else np.zeros((T.size, 2))
        derivative_scale = scale_of(expected, oracle(T))
        assert_close(curve.derivative(T, order), expected, 1e-9, derivative_scale)


@given(point_arrays(2, 7))
def test_both_methods_give_the_same_polynomial_with_default_nodes(points):
    n = points.shape[0]
    vandermonde = sl.interpolate_polynomial(points)
    barycentric = sl.interpolate_polynomial(points, method="barycentric")
    assert isinstance(vandermonde, sl.PolynomialCurve)
    assert isinstance(barycentric, sl.BarycentricPolynomial)
    assert_close(barycentric.nodes, np.linspace(0, 1, n), 1e-15)
    assert_close(vandermonde(barycentric.nodes), points, 1e-10, scale_of(points))
    assert_close(barycentric(barycentric.nodes), points, 0.0)  # exactly at the nodes
    assert_close(vandermonde(T), barycentric(T), 1e-10, scale_of(points))
    assert_close(barycentric.coefficients, vandermonde.coefficients, 1e-9, scale_of(points))
    assert barycentric.condition_number == pytest.approx(vandermonde.condition_number)


def test_barycentric_form_is_finite_and_quiet_at_and_next_to_its_nodes():
    points = np.array([[1.0, -1.0], [2.0, 0.0], [5.0, 4.0]])  # nodes 0, 1/2, 1
    curve = sl.interpolate_polynomial(points, method="barycentric")
    oracle = sl.interpolate_polynomial(points)  # the Vandermonde solution, for reference
    t = np.array([0.0, 5e-324, 1e-310, 1e-300, 0.5, 0.5 + 1e-17, 1.0 - 1e-16, 1.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no 0/0 or overflow warnings either
        values = curve(t)
        slopes = curve.derivative(t)
    assert np.isfinite(values).all()
    assert_close(values, oracle(t), 1e-14, scale_of(points))
    assert_close(slopes, oracle.derivative(t), 1e-13, scale_of(points))
    assert_close(curve(curve.nodes), points, 0.0)


@pytest.mark.parametrize("n", [1, 2, 6])
def test_barycentric_polynomial_made_directly_uses_the_default_nodes(n):
    points = np.random.default_rng(n).normal(size=(n, 2))
    curve = sl.BarycentricPolynomial(points)
    assert_close(curve.nodes, np.linspace(0.0, 1.0, n) if n > 1 else [0.0], 0.0)
    assert_close(curve(curve.nodes), points, 0.0)
    assert_close(curve(T), sl.interpolate_polynomial(points)(T), 1e-12, scale_of(points))
    assert repr(curve) == f"BarycentricPolynomial(degree={n - 1}, dimension=2)"


@pytest.mark.parametrize("method", ["vandermonde", "barycentric"])
def test_interpolation_extrapolates_the_same_polynomial(method):
    rng = np.random.default_rng(7)
    points = rng.normal(size=(5, 3))
    curve = sl.interpolate_polynomial(points, method=method, extrapolate=True)
    oracle = BarycentricInterpolator(np.linspace(0, 1, 5), points)
    t = np.array([-0.5, -0.1, 1.2, 1.7])
    assert_close(curve(t), oracle(t), 1e-10, scale_of(oracle(t)))
    assert_close(curve.derivative(t), oracle.derivative(t), 1e-9, scale_of(oracle.derivative(t)))
    with pytest.raises(ValueError, match="extrapolate=True"):
        sl.interpolate_polynomial(points, method=method)(t)


@given(point_arrays(2, 6), st.floats(0.05, 0.95))
def test_barycentric_derivatives_match_central_differences(points, t):
    curve = sl.interpolate_polynomial(points, method="barycentric")
    for order in (1, 2):
        expected = central_difference(lambda s, k=order: curve.derivative(s, k - 1), [t], 1e-5)
        scale = scale_of(points) * (4.0 * points.shape[0]) ** (order + 2)
        assert_close(curve.derivative([t], order), expected, 1e-7, scale)


@pytest.mark.parametrize("n", [2, 4, 9, 15])
def test_condition_number_is_numpy_cond_of_the_vandermonde_matrix(n):
    nodes = well_spread_nodes(np.random.default_rng(n), n)
    points = np.random.default_rng(n).normal(size=(n, 1))
    expected = np.linalg.cond(np.vander(nodes, increasing=True))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sl.IllConditionedWarning)
        for method in ("vandermonde", "barycentric"):
            curve = sl.interpolate_polynomial(points, nodes, method=method)
            # both are SVD ratios; the smallest singular value is only known to ~eps·σ_max
            rel = max(1e-9, 1e-14 * expected)
            assert curve.condition_number == pytest.approx(expected, rel=rel)


def test_an_ill_conditioned_warning_for_25_equispaced_points_but_not_for_4():
    rng = np.random.default_rng(3)
    with pytest.warns(sl.IllConditionedWarning, match=r"condition number is .*e\+\d\d"):
        curve = sl.interpolate_polynomial(rng.normal(size=(25, 2)))
    assert curve.condition_number > 1e10
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sl.interpolate_polynomial(rng.normal(size=(4, 2)))
        # the stable form does not solve the system, so it does not warn
        sl.interpolate_polynomial(rng.normal(size=(25, 2)), method="barycentric")


def test_chebyshev_nodes_tame_the_vandermonde_and_runge():
    n = 15
    runge = 1.0 / (1.0 + 25.0 * (2.0 * T - 1.0) ** 2)
    errors = {}
    for name, nodes in [("equispaced", np.linspace(0, 1, n)), ("chebyshev", sl.chebyshev_nodes(n))]:
        values = (1.0 / (1.0 + 25.0 * (2.0 * nodes - 1.0) ** 2))[:, None]
        curve = sl.interpolate_polynomial(values, nodes, method="barycentric")
        errors[name] = np.abs(curve(T)[:, 0] - runge).max()
    assert errors["chebyshev"] < errors["equispaced"] / 10


# --- polynomial_from_constraints ------------------------------------------------------------


def _krogh_constraints(rng, nodes, multiplicities, dimension):
    """Constraints c^(k)(x_j) = v for k < m_j and the matching KroghInterpolator."""
    constraints, xi, yi = [], [], []
    for x, m in zip(nodes, multiplicities, strict=True):
        for order in range(m):
            value = rng.normal(size=dimension)
            constraints.append((x, order, value))
            xi.append(x)
            yi.append(value)
    return constraints, KroghInterpolator(xi, np.array(yi))


@pytest.mark.parametrize(
    ("nodes", "multiplicities"),
    [
        ([0.0, 1.0], [2, 2]),  # cubic Hermite
        ([0.0, 0.5, 1.0], [1, 2, 1]),  # 3 points + 1 derivative
        ([0.0, 1.0], [3, 3]),  # quintic Hermite
        ([0.2], [4]),  # a Taylor polynomial
        ([0.0, 0.3, 0.7, 1.0], [2, 1, 3, 1]),
    ],
)
def test_constraints_match_krogh_interpolator(nodes, multiplicities):
    rng = np.random.default_rng(sum(multiplicities))
    constraints, oracle = _krogh_constraints(rng, nodes, multiplicities, 2)
    rng.shuffle(constraints)  # order of the constraints must not matter
    curve = sl.polynomial_from_constraints(constraints)
    assert curve.degree == len(constraints) - 1
    for t, order, value in constraints:
        assert_close(curve.derivative(t, order), value, 1e-10, scale_of(value) * 10**order)
    for order in range(curve.degree + 2):
        expected = oracle.derivative(T, order)
        assert_close(curve.derivative(T, order), expected, 1e-9, scale_of(expected, oracle(T)))
    assert curve.condition_number >= 1.0


def test_hermite_constraints_match_bpoly_from_derivatives_and_cubic_hermite():
    rng = np.random.default_rng(8)
    p0, p1, m0, m1 = rng.normal(size=(4, 3))
    curve = sl.polynomial_from_constraints([(0, 0, p0), (1, 0, p1), (0, 1, m0), (1, 1, m1)])
    oracle = BPoly.from_derivatives([0.0, 1.0], [[p0, m0], [p1, m1]])
    for order in range(4):
        assert_close(curve.derivative(T, order), oracle.derivative(order)(T), 1e-12, 10.0)
    hermite = sl.CubicHermite(p0, p1, m0, m1)
    assert_close(curve.coefficients, hermite.coefficients, 1e-13, scale_of(hermite.coefficients))


def test_constraints_with_an_explicit_degree_and_scalar_values():
    curve = sl.polynomial_from_constraints([(0.25, 0, 2.0)], degree=0)
    assert curve.dimension == 1
    assert_close(curve(T), np.full((T.size, 1), 2.0), 0.0)
    line = sl.polynomial_from_constraints([([0.5], 0, 1.0), (np.float32(0.5), 1, 3.0)], degree=1)
    assert_close(line([0.0, 1.0]), [[-0.5], [2.5]], 1e-15)


def test_too_few_constraints_explain_the_count():
    with pytest.raises(
        ValueError,
        match=r"3 coefficients .* only 2 constraints .*"
        r"more unknowns than equations.*add 1 constraint or",
    ):
        sl.polynomial_from_constraints([(0, 0, 1.0), (1, 0, 2.0)], degree=2)
    with pytest.raises(ValueError, match=r"more unknowns than equations.*add 2 constraints"):
        sl.polynomial_from_constraints([(0, 0, 1.0)], degree=2)


def test_too_many_constraints_explain_the_count():
    with pytest.raises(
        ValueError,
        match=r"2 coefficients .* 3 constraints .*over-determined"
        r".*fit_polynomial",
    ):
        sl.polynomial_from_constraints([(0, 0, 1.0), (0.5, 0, 0.0), (1, 0, 2.0)], degree=1)


@pytest.mark.parametrize(
    ("constraints", "match"),
    [
        ([(0.5, 0, 1.0), (0.5, 0, 2.0)], r"constraints\[0\] and constraints\[1\] .*singular"),
        ([(0, 1, 1.0), (1, 1, 2.0)], r"singular.*at least one point constraint"),
        ([(0, 1, 1.0), (0.5, 1, 2.0), (1, 2, 0.0)], r"singular.*constant term is free"),
        (
            [(0, 0, 1.0), (1, 2, 2.0)],
            r"constraints\[1\] fixes derivative order 2.*degree-1 polynomial is zero",
        ),
    ],
)
def test_singular_constraint_sets_raise(constraints, match):
    with pytest.raises(ValueError, match=match):
        sl.polynomial_from_constraints(constraints)


def test_ill_conditioned_constraints_warn():
    nodes = np.linspace(0, 1, 16)  # cond ≈ 3e12: unreliable digits, but not singular
    constraints = [(t, 0, float(np.sin(5 * t))) for t in nodes]
    with pytest.warns(sl.IllConditionedWarning, match="solving 16 constraints"):
        curve = sl.polynomial_from_constraints(constraints)
    assert curve.condition_number > 1e10


# --- fit_polynomial -------------------------------------------------------------------------


@given(point_arrays(3, 12), st.integers(0, 4))
def test_fit_polynomial_equals_numpy_polyfit(points, degree):
    n = points.shape[0]
    if n < degree + 1:
        degree = n - 1
    curve = sl.fit_polynomial(points, degree)
    nodes = np.linspace(0, 1, n)
    expected = np.column_stack(
        [np.polyfit(nodes, points[:, c], degree)[::-1] for c in range(points.shape[1])]
    )
    assert_close(curve.coefficients, expected, 1e-8, scale_of(points))
    assert_close(curve.nodes, nodes, 0.0)
    assert_close(curve.residuals, curve(nodes) - points, 1e-12, scale_of(points))
    # the normal equations: the residual is orthogonal to every column of the matrix
    matrix = np.vander(nodes, degree + 1, increasing=True)
    assert_close(
        matrix.T @ curve.residuals,
        np.zeros((degree + 1, points.shape[1])),
        1e-10,
        scale_of(points) * n,
    )
    assert curve.condition_number == pytest.approx(np.linalg.cond(matrix), rel=1e-6)


@given(point_arrays(1, 7))
def test_fit_polynomial_interpolates_when_there_are_degree_plus_one_points(points):
    n = points.shape[0]
    nodes = sl.chebyshev_nodes(n, kind=1)
    curve = sl.fit_polynomial(points, n - 1, nodes)
    assert_close(curve(nodes), points, 1e-11, scale_of(points))
    assert_close(curve.residuals, np.zeros_like(points), 1e-11, scale_of(points))
    oracle = _quiet_barycentric(nodes, points)
    assert_close(curve(T), oracle(T), 1e-9, scale_of(oracle(T)))


def test_fit_polynomial_warns_when_ill_conditioned():
    points = np.random.default_rng(2).normal(size=(40, 1))
    with pytest.warns(sl.IllConditionedWarning, match="fitting a degree-20 polynomial"):
        sl.fit_polynomial(points, 20)


def test_fit_polynomial_with_too_few_points_explains_the_count():
    with pytest.raises(
        ValueError, match=r"degree=3 needs at least 4 points, got 3.*more unknowns than equations"
    ):
        sl.fit_polynomial(np.zeros((3, 2)), 3)


def test_condition_note_counts_the_digits_the_warning_quotes():
    # relative error about cond * eps: 16 - log10(cond) digits left, never fewer than 0
    for condition in (1.0, 3.0e5, 1e10, 2.5e12, 1e16, 1e30, math.inf):
        note = condition_note(condition)
        digits = 0 if condition == math.inf else max(0, math.floor(16 - math.log10(condition)))
        assert f"only about {digits} digits" in note, (condition, note)
    nodes = np.linspace(0, 1, 30)
    with pytest.warns(IllConditionedWarning) as caught:
        curve = sl.interpolate_polynomial(np.column_stack([nodes, np.cos(9 * nodes)]))
    assert condition_note(curve.condition_number) in str(caught[0].message)


@pytest.mark.parametrize(
    ("value", "error"),
    [("big", TypeError), (None, TypeError), (True, TypeError), (0.5, ValueError),
     (math.nan, ValueError), (-math.inf, ValueError)],
)  # fmt: skip
def test_condition_note_refuses_what_is_not_a_condition_number(value, error):
    with pytest.raises(error, match="condition"):
        condition_note(value)
