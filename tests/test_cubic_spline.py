"""C² interpolating cubic splines, against scipy.interpolate.CubicSpline.

The oracle gets matching knots: splinelab shares t ∈ [0, 1] uniformly between the S
segments, so scipy is called with x = segment index (0 … S) and t = x / S; a derivative
in t is S^k times scipy's derivative in x. Closed curves are scipy's "periodic" splines
through the points and P_0 again.
"""

import zlib

import numpy as np
import pytest
from conftest import assert_close, coordinate, scale_of
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.interpolate import CubicSpline as ScipyCubicSpline
from scipy.linalg import solve_banded

import splinelab as sl

CONDITIONS = ["natural", "clamped", "not-a-knot", "closed"]


def _spline_and_oracle(points, condition, rng):
    n = len(points)
    if condition == "closed":
        spline = sl.CubicSpline(points, closed=True)
        oracle = ScipyCubicSpline(
            np.arange(n + 1), np.vstack([points, points[:1]]), bc_type="periodic"
        )
        return spline, oracle, n
    segments = n - 1
    if condition == "clamped":
        tangents = rng.normal(size=(2, points.shape[1])) * 3
        spline = sl.CubicSpline(points, "clamped", tangents)
        # scipy's end derivatives are in x = S t: dc/dx = (dc/dt) / S
        ends = ((1, tangents[0] / segments), (1, tangents[1] / segments))
        return spline, ScipyCubicSpline(np.arange(n), points, bc_type=ends), segments
    spline = sl.CubicSpline(points, condition)
    return spline, ScipyCubicSpline(np.arange(n), points, bc_type=condition), segments


@pytest.mark.parametrize("condition", CONDITIONS)
@pytest.mark.parametrize("dimension", [1, 2, 3])
def test_cubic_spline_matches_scipy_for_every_shared_end_condition(condition, dimension):
    rng = np.random.default_rng(zlib.crc32(f"{condition} {dimension}".encode()))
    for n in [2, 3, 4, 5, 8, 17, 64] if condition != "closed" else [3, 4, 5, 8, 17, 64]:
        points = rng.normal(size=(n, dimension)) * 5
        spline, oracle, segments = _spline_and_oracle(points, condition, rng)
        assert spline.n_segments == segments
        x = np.linspace(0.0, segments, 8 * segments + 1)
        t = x / segments
        scale = scale_of(points, spline.tangents) * 4
        assert_close(spline(t), oracle(x), 1e-13, scale)
        # C²: value, velocity and acceleration agree at the breakpoints too
        for order in (1, 2):
            expected = oracle(x, order) * segments**order
            assert_close(spline.derivative(t, order), expected, 1e-12, scale * segments**order)
        inside = ((np.arange(segments)[:, None] + np.linspace(0.05, 0.95, 5)) / segments).ravel()
        expected = oracle(inside * segments, 3) * segments**3
        assert_close(spline.derivative(inside, 3), expected, 1e-11, scale * segments**3)
        # the unknowns of the system are scipy's derivatives at the knots (in x)
        knots_x = np.arange(segments + 1)
        assert_close(spline.tangents, oracle(knots_x, 1), 1e-12, scale)


@pytest.mark.parametrize("condition", CONDITIONS)
def test_end_conditions_hold(condition):
    rng = np.random.default_rng(zlib.crc32(condition.encode()))
    points = rng.normal(size=(7, 2))
    spline, _, segments = _spline_and_oracle(points, condition, rng)
    ends = np.array([0.0, 1.0])
    scale = scale_of(points) * segments**3
    if condition == "natural":
        assert_close(spline.derivative(ends, 2), np.zeros((2, 2)), 1e-12, scale)
    elif condition == "clamped":
        assert_close(spline.derivative(ends), spline.end_tangents, 1e-12, scale)
    elif condition == "not-a-knot":  # the third derivative does not jump at P_1, P_{n-2}
        for i in (1, segments - 1):
            left, right = spline.segment(i - 1), spline.segment(i)
            jump = left.derivative(1.0, 3) - right.derivative(0.0, 3)
            assert_close(jump, np.zeros(2), 1e-11, scale)
    else:  # closed: C² across t = 0 ≡ 1 as well
        for order in (0, 1, 2):
            assert_close(spline.derivative(0.0, order), spline.derivative(1.0, order), 1e-12, scale)


def test_not_a_knot_through_two_and_three_points_is_the_line_and_the_parabola():
    line = sl.CubicSpline([[0.0, 1.0], [2.0, 5.0]], "not-a-knot")
    t = np.linspace(0, 1, 11)
    assert_close(line(t), np.column_stack([2 * t, 1 + 4 * t]), 1e-15)
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 4.0]])
    parabola = sl.CubicSpline(points, "not-a-knot")
    assert_close(parabola(t), np.column_stack([2 * t, (2 * t) ** 2]), 1e-14)
    assert "parabola" in parabola.system().first_row


@pytest.mark.parametrize("condition", CONDITIONS)
def test_the_system_is_the_one_solved_and_reads_like_the_lecture(condition):
    rng = np.random.default_rng(zlib.crc32(f"system {condition}".encode()))
    points = rng.normal(size=(6, 2))
    spline, _, _ = _spline_and_oracle(points, condition, rng)
    system = spline.system()
    matrix = system.matrix()
    unknowns = spline.tangents[:-1] if condition == "closed" else spline.tangents
    assert_close(matrix @ unknowns, system.rhs, 1e-13, scale_of(system.rhs))
    assert_close(np.linalg.solve(matrix, system.rhs), unknowns, 1e-12, scale_of(unknowns))
    assert_close(system.solve(), unknowns, 1e-13, scale_of(unknowns))
    # the rows of the inner points: m_{i-1} + 4 m_i + m_{i+1} = 3 (P_{i+1} - P_{i-1})
    inner = range(6) if condition == "closed" else range(1, 5)
    for i in inner:
        row = np.zeros(6)
        row[[(i - 1) % 6, i, (i + 1) % 6]] = [1.0, 4.0, 1.0]
        assert_close(matrix[i], row, 0.0)
        assert_close(system.rhs[i], 3 * (points[(i + 1) % 6] - points[i - 1]), 1e-15, 10.0)
    assert system.cyclic == (condition == "closed")
    assert "m_i" in system.unknowns
    assert "C²" in system.inner_rows
    first = {"natural": "natural", "clamped": "clamped", "not-a-knot": "not-a-knot"}
    assert first.get(condition, "modulo") in system.first_row
    assert system.size == 6


def test_the_system_in_the_units_of_the_points_at_any_scale():
    points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]]) * 1e200
    system = sl.CubicSpline(points).system()
    assert_close(system.rhs[0], 3 * (points[1] - points[0]), 1e-15, 1e201)
    assert_close(system.solve(), sl.CubicSpline(points).tangents, 1e-14, 1e201)


def test_dense_matrix_is_for_small_systems_only():
    spline = sl.CubicSpline(np.random.default_rng(0).normal(size=(2001, 2)))
    with pytest.raises(ValueError, match=r"up to n = 2000; this one has n = 2001"):
        spline.system().matrix()
    assert spline.system().solve().shape == (2001, 2)


# -- the O(n) solver against scipy's banded LAPACK solver ----------------------------------


@st.composite
def dominant_systems(draw):
    n = draw(st.integers(1, 200))
    k = draw(st.integers(1, 3))
    elements = st.floats(-1.0, 1.0)
    lower = draw(arrays(np.float64, n, elements=elements))
    upper = draw(arrays(np.float64, n, elements=elements))
    extra = draw(arrays(np.float64, n, elements=st.floats(0.01, 4.0)))
    sign = draw(st.sampled_from([1.0, -1.0]))
    diagonal = sign * (np.abs(lower) + np.abs(upper) + extra)
    rhs = draw(arrays(np.float64, (n, k), elements=coordinate))
    return lower, diagonal, upper, rhs


def test_solve_tridiagonal_matches_lapack_on_diagonally_dominant_systems():
    reached = set()

    @given(dominant_systems(), st.booleans())
    def check(system, cyclic):
        lower, diagonal, upper, rhs = system
        n = diagonal.shape[0]
        matrix = np.diag(diagonal)
        if n > 1:
            matrix += np.diag(lower[1:], -1) + np.diag(upper[:-1], 1)
        if cyclic:
            matrix[0, -1] += lower[0]
            matrix[-1, 0] += upper[-1]
        else:
            lower, upper = lower.copy(), upper.copy()
            lower[0] = upper[-1] = 0.0
        x = sl.solve_tridiagonal(lower, diagonal, upper, rhs, cyclic=cyclic)
        if cyclic:
            expected = np.linalg.solve(matrix, rhs)
        else:
            banded = np.zeros((3, n))
            banded[0, 1:], banded[1], banded[2, :-1] = upper[:-1], diagonal, lower[1:]
            expected = solve_banded((1, 1), banded, rhs)
        assert_close(x, expected, 1e-11, scale_of(expected, rhs))
        # one right-hand side as a vector gives a vector
        single = sl.solve_tridiagonal(lower, diagonal, upper, rhs[:, 0], cyclic=cyclic)
        assert single.shape == (n,)
        reached.add(
            ("cyclic" if cyclic else "open", "n<=2" if n <= 2 else "odd" if n % 2 else "even")
        )
        if n >= 64:
            reached.add("six or more levels of reduction")

    check()
    expected = {(c, s) for c in ("cyclic", "open") for s in ("n<=2", "odd", "even")}
    assert expected | {"six or more levels of reduction"} <= reached, reached


def test_cyclic_systems_of_one_and_two_unknowns_wrap_onto_the_band():
    # n = 2: row 0 is lower[0] x_1 + diagonal[0] x_0 + upper[0] x_1 (both neighbours are x_1)
    x = sl.solve_tridiagonal([1.0, 2.0], [5.0, 6.0], [0.5, 0.25], [3.0, 4.0], cyclic=True)
    assert_close(np.array([[5.0, 1.5], [2.25, 6.0]]) @ x, np.array([3.0, 4.0]), 1e-15)
    one = sl.solve_tridiagonal([1.0], [4.0], [1.0], [[6.0, 12.0]], cyclic=True)
    assert_close(one, np.array([[1.0, 2.0]]), 1e-15)


@st.composite
def any_systems(draw):
    """Tridiagonal systems with small integer entries, dominant or not (zeros too)."""
    n = draw(st.integers(2, 40))
    entry = st.integers(-4, 4).map(float)
    lower, diagonal, upper = (
        np.array(draw(st.lists(entry, min_size=n, max_size=n))) for _ in range(3)
    )
    rhs = np.array(draw(st.lists(entry, min_size=n, max_size=n)))
    return lower, diagonal, upper, rhs


def _dense(lower, diagonal, upper, cyclic):
    matrix = np.diag(diagonal) + np.diag(lower[1:], -1) + np.diag(upper[:-1], 1)
    if cyclic:
        matrix[0, -1] += lower[0]
        matrix[-1, 0] += upper[-1]
    return matrix


def _assert_solves(matrix, x, rhs, condition):
    """``x`` solves a system near ``matrix x = rhs`` and, if that is well conditioned, is
    numpy's solution (a singular system with a consistent ``rhs`` may be solved too)."""
    residual = np.abs(matrix @ x - rhs).max()
    assert residual <= 1e-12 * (np.abs(matrix) @ np.abs(x) + np.abs(rhs)).max(), residual
    if condition < 1e10:
        expected = np.linalg.solve(matrix, rhs)
        assert_close(x, expected, 1e-14 * condition, scale_of(expected))


def _solution_or_message(lower, diagonal, upper, rhs, cyclic):
    try:
        return sl.solve_tridiagonal(lower, diagonal, upper, rhs, cyclic=cyclic), ""
    except ValueError as error:
        return None, str(error)


def test_solve_tridiagonal_pivots_where_elimination_without_pivoting_fails():
    # the fuzz case of the issue: the odd-even reduction without pivoting gave 1, 1.33, 4, 4.33
    x = sl.solve_tridiagonal([0, 1, 2, 1], [-3, -3, 1, -3], [2, -2, 1, 0], [1, -11, 11, -9])
    assert_close(x, np.array([1.0, 2.0, 3.0, 4.0]), 1e-13)


@given(any_systems())
def test_open_systems_are_solved_right_or_refused_as_singular(system):
    lower, diagonal, upper, rhs = system
    lower[0] = upper[-1] = 0.0
    matrix = _dense(lower, diagonal, upper, False)
    condition = np.linalg.cond(matrix)
    x, message = _solution_or_message(lower, diagonal, upper, rhs, False)
    if x is None:  # only for a matrix singular to working precision
        assert "singular to working precision" in message
        assert condition > 1e12, condition
        return
    _assert_solves(matrix, x, rhs, condition)


@given(any_systems())
def test_cyclic_systems_are_solved_right_or_refused(system):
    lower, diagonal, upper, rhs = system
    if diagonal.shape[0] < 3:
        return
    matrix = _dense(lower, diagonal, upper, True)
    condition = np.linalg.cond(matrix)
    x, message = _solution_or_message(lower, diagonal, upper, rhs, True)
    if x is None:
        assert "cyclic tridiagonal system is singular to working precision" in message
        return
    _assert_solves(matrix, x, rhs, condition)


@given(st.integers(-300, 300), st.integers(3, 12))
def test_cyclic_solver_is_exact_at_any_scale(exponent, n):
    # 1e160 made the corner product overflow, 1e-170 made it underflow: [1.2, 1.2, 0]
    scale = 10.0**exponent
    ones = np.ones(n)
    x = sl.solve_tridiagonal(
        ones * scale, 4 * ones * scale, ones * scale, 6 * ones * scale, cyclic=True
    )
    assert_close(x, ones, 1e-14)


SOLVER_ERRORS = [
    (([0, 1], [4, 4, 4], [1, 0], [1, 1, 1]), ValueError, r"lower must be a 1-D array of 3"),
    (([0, 1, 1], [4, 4, 4], [1, 1, 0], [1, 1]), ValueError, r"rhs must have shape \(3,\) or"),
    (([1, 1, 1], [4, 4, 4], [1, 1, 0], [1, 1, 1]), ValueError, r"lower\[0\] and upper\[-1\]"),
    (([0, 1, 1], [4, np.nan, 4], [1, 1, 0], [1, 1, 1]), ValueError, r"diagonal must be finite"),
    (([0, 1], [1, 1], [1, 0], [1, 1]), ValueError, r"system is singular to working"),
    (([], [], [], []), ValueError, r"diagonal must hold at least one value"),
    (([0], [["a"]], [0], [1]), TypeError, r"diagonal must contain real numbers"),
]


@pytest.mark.parametrize(("args", "error", "match"), SOLVER_ERRORS)
def test_solve_tridiagonal_rejects_bad_input(args, error, match):
    with pytest.raises(error, match=match):
        sl.solve_tridiagonal(*args)


def test_solve_tridiagonal_cyclic_flag_is_strict():
    with pytest.raises(TypeError, match=r"cyclic must be True or False, got str 'yes'"):
        sl.solve_tridiagonal([0, 1], [4, 4], [1, 0], [1, 1], cyclic="yes")


# -- properties of the spline ------------------------------------------------------------


@st.composite
def spline_cases(draw, condition):
    fewest = 3 if condition == "closed" else 2
    # the fewest points and one more (special rows) often, and long splines
    n = draw(st.sampled_from([fewest, fewest + 1]) | st.integers(fewest, 16))
    d = draw(st.integers(1, 3))
    points = draw(arrays(np.float64, (n, d), elements=coordinate))
    tangents = draw(arrays(np.float64, (2, d), elements=coordinate))
    return points, tangents


def _make(condition, points, tangents):
    if condition == "closed":
        return sl.CubicSpline(points, closed=True)
    if condition == "clamped":
        return sl.CubicSpline(points, "clamped", tangents)
    return sl.CubicSpline(points, condition)


@pytest.mark.parametrize("condition", CONDITIONS)
def test_every_cubic_spline_interpolates_and_is_c2_at_its_joins(condition):
    reached = set()

    @given(spline_cases(condition))
    def check(case):
        points, tangents = case
        spline = _make(condition, points, tangents)
        knots_t = spline.breakpoints
        expected = np.vstack([points, points[:1]]) if condition == "closed" else points
        scale = scale_of(points, tangents) * 8
        assert_close(spline(knots_t), expected, 1e-13, scale)
        for i in range(1, spline.n_segments):
            left, right = spline.segment(i - 1), spline.segment(i)
            for order in (0, 1, 2):  # per unit of u, the same in both segments
                jump = left.derivative(1.0, order) - right.derivative(0.0, order)
                assert_close(jump, np.zeros_like(jump), 1e-12, scale)
        fewest = 3 if condition == "closed" else 2
        reached.add(min(len(points) - fewest, 2))  # 0: fewest, 1: one more, 2: longer
        if spline.n_segments >= 10:
            reached.add("10+ segments")

    check()
    assert {0, 1, 2, "10+ segments"} <= reached, reached


def test_moving_one_point_moves_the_whole_spline_by_a_decaying_amount():
    # global, not local: the influence of P_j decays by about 2 - √3 per segment
    points = np.zeros((41, 1))
    bumped = points.copy()
    bumped[20] = 1.0
    spline = sl.CubicSpline(bumped)
    tangents = np.abs(spline.tangents[:, 0])
    ratios = tangents[22:30] / tangents[21:29]
    assert_close(ratios, np.full(8, 2 - np.sqrt(3)), 1e-6)
    assert (tangents > 0).all() or tangents[20] == 0  # every tangent but the symmetric one
    assert (np.abs(sl.CubicSpline(points)(np.linspace(0, 1, 9))) == 0).all()


def test_to_bezier_and_segments_trace_the_spline():
    rng = np.random.default_rng(5)
    points = rng.normal(size=(6, 3))
    for spline in (sl.CubicSpline(points), sl.CubicSpline(points, closed=True)):
        bezier = spline.to_bezier()
        assert bezier.shape == (spline.n_segments, 4, 3)
        u = np.linspace(0, 1, 11)
        for i in range(spline.n_segments):
            t = (i + u) / spline.n_segments
            assert_close(sl.BezierCurve(bezier[i])(u), spline(t), 1e-14, scale_of(points))


def test_sample_agrees_with_evaluation_and_orders_above_three_are_zero():
    spline = sl.CubicSpline(np.random.default_rng(2).normal(size=(9, 2)), "not-a-knot")
    for order in (0, 1, 2, 3):
        t = spline.sample_parameters(7)
        expected = spline.derivative(t, order)
        assert_close(spline.sample(7, order), expected, 1e-12, scale_of(expected))
    for order in (4, 5, 700):
        assert (spline.derivative(np.linspace(0, 1, 5), order) == 0).all()
        assert (spline.sample(3, order) == 0).all()
        assert spline.sample(3, order).shape == (25, 2)


@pytest.mark.parametrize("scale", [1e-300, 1e-150, 1e150, 1e300])
@pytest.mark.parametrize("condition", CONDITIONS)
def test_any_scale_a_float_can_hold(scale, condition):
    rng = np.random.default_rng(11)
    points = rng.normal(size=(6, 2))
    tangents = rng.normal(size=(2, 2))
    unit = _make(condition, points, tangents)
    scaled = _make(condition, points * scale, tangents * scale)
    t = np.linspace(0, 1, 21)
    assert_close(scaled(t) / scale, unit(t), 1e-14, scale_of(unit(t)))
    assert_close(scaled.tangents / scale, unit.tangents, 1e-14, scale_of(unit.tangents))


def test_the_spline_owns_its_data():
    points = np.random.default_rng(3).normal(size=(5, 2))
    tangents = np.ones((2, 2))
    spline = sl.CubicSpline(points, "clamped", tangents)
    before = spline(np.linspace(0, 1, 9))
    points[2] += 10.0
    tangents[0] = 5.0
    assert_close(spline(np.linspace(0, 1, 9)), before, 0.0)
    system = spline.system()
    arrays_ = (spline.points, spline.knots, spline.tangents, spline.end_tangents)
    for array in (*arrays_, system.lower, system.diagonal, system.upper, system.rhs):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 1.0


def test_extrapolation_continues_the_end_segments():
    points = np.random.default_rng(4).normal(size=(5, 2))
    spline = sl.CubicSpline(points, extrapolate=True)
    first, last = (
        sl.PolynomialCurve(spline.segment(i).coefficients, extrapolate=True) for i in (0, -1)
    )
    assert_close(spline(-0.1), first(-0.4), 1e-13, scale_of(points) * 10)
    assert_close(spline(1.2), last(1.8), 1e-13, scale_of(points) * 10)
    with pytest.raises(ValueError, match=r"t must lie in the curve's domain \[0, 1\]"):
        sl.CubicSpline(points)(1.5)


def test_repr_names_the_end_condition():
    points = np.zeros((4, 2)) + np.arange(4)[:, None]
    assert repr(sl.CubicSpline(points)) == (
        "CubicSpline(ends='natural', points=4, segments=3, dimension=2)"
    )
    assert "closed" in repr(
        sl.CubicSpline(points[:3] * [[1, 0]] + [[0, 0], [0, 1], [1, 1]], closed=True)
    )


P = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]])

BAD = [
    (
        lambda: sl.CubicSpline(P, "periodic"),
        ValueError,
        r"ends must be one of 'natural', 'clamped'",
    ),
    (
        lambda: sl.CubicSpline(P, "clamped"),
        ValueError,
        r"ends='clamped' needs tangents=\[T_0, T_1\]",
    ),
    (
        lambda: sl.CubicSpline(P, tangents=[[1, 0], [1, 0]]),
        ValueError,
        r"tangents apply to ends='clamped' only, not to ends='natural'",
    ),
    (
        lambda: sl.CubicSpline(P, "clamped", [[1, 0], [1, 0]], closed=True),
        ValueError,
        r"not to a closed curve",
    ),
    (
        lambda: sl.CubicSpline(P, "clamped", [[1, 0, 0], [1, 0, 0]]),
        ValueError,
        r"tangents must have shape \(2, 2\).*got shape \(2, 3\)",
    ),
    (
        lambda: sl.CubicSpline(P, "clamped", [[1, 0]]),
        ValueError,
        r"tangents must have shape \(2, 2\).*got shape \(1, 2\)",
    ),
    (
        lambda: sl.CubicSpline(P, "clamped", [[1, np.nan], [1, 0]]),
        ValueError,
        r"tangents must be finite",
    ),
    (
        lambda: sl.CubicSpline(P, closed="no"),
        TypeError,
        r"closed must be True or False, got str 'no'",
    ),
    (
        lambda: sl.CubicSpline(P, closed=np.array([True, False])),
        TypeError,
        r"closed must be True or False, got an array",
    ),
    (
        lambda: sl.CubicSpline(P, extrapolate=1),
        TypeError,
        r"extrapolate must be True or False, got int 1",
    ),
    (
        lambda: sl.CubicSpline(P[:1]),
        ValueError,
        r"CubicSpline needs at least 2 points in points, got 1",
    ),
    (
        lambda: sl.CubicSpline(P[:2], closed=True),
        ValueError,
        r"a closed CubicSpline needs at least 3 points",
    ),
    (
        lambda: sl.CubicSpline([0.0, 1.0, 2.0]),
        ValueError,
        r"points must have shape \(n, d\).*got shape \(3,\)",
    ),
    (
        lambda: sl.CubicSpline([[0.0, 1.0], [np.inf, 0.0]]),
        ValueError,
        r"points must be finite, got inf at index \(1, 0\)",
    ),
    (lambda: sl.CubicSpline(P).derivative(0.5, -1), ValueError, r"order must be at least 0"),
]


@pytest.mark.parametrize(("call", "error", "match"), BAD)
def test_bad_input_names_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()
