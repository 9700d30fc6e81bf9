"""B-splines, against scipy.interpolate.BSpline (values, derivatives, basis functions).

splinelab's parameter t ∈ [0, 1] runs over the knot domain [u_p, u_n]: scipy is called at
u = u_p + t (u_n - u_p), and a derivative in t is (u_n - u_p)^k times scipy's in u. For
the default clamped knots u = t.
"""

import zlib

import numpy as np
import pytest
from conftest import assert_close, coordinate, scale_of
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.interpolate import BSpline as ScipyBSpline

import splinelab as sl

KINDS = ["clamped", "uniform", "general", "closed"]


def _knots(rng, n, degree, kind):
    """A knot vector of each kind; "general" has random inner knots, one of them repeated."""
    if kind in ("clamped", "uniform"):
        return sl.bspline_knots(n, degree, kind)
    inner = np.sort(rng.uniform(0.0, 1.0, n - degree - 1))
    if inner.size >= 2 and degree >= 2:
        inner[1] = inner[0]  # a double knot
    low, high = rng.uniform(0.0, 0.2), rng.uniform(0.8, 1.0)  # domain inside [0, 1]
    return np.concatenate([np.full(degree + 1, low), low + (high - low) * inner,
                           np.full(degree + 1, high)])  # fmt: skip


def _spline_and_oracle(rng, n, degree, kind, dimension=2):
    points = rng.normal(size=(n, dimension)) * 3
    if kind == "closed":
        spline = sl.BSpline(points, degree, closed=True)
        wrapped = points[np.arange(n + degree) % n]
        return spline, ScipyBSpline(spline.knots, wrapped, degree), points
    knots = _knots(rng, n, degree, kind)
    return sl.BSpline(points, degree, knots), ScipyBSpline(knots, points, degree), points


def _inside(spline, per_segment=5):
    """Parameters strictly inside every segment, where every derivative is continuous."""
    b = spline.breakpoints
    u = np.linspace(0.05, 0.95, per_segment)
    return (b[:-1, None] + np.diff(b)[:, None] * u).ravel()


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
def test_bspline_matches_scipy_values_and_derivatives(kind, degree):
    rng = np.random.default_rng(zlib.crc32(f"{kind} {degree}".encode()))
    for extra in (0, 1, 4, 9):
        n = max(degree + 1 + extra, 3)
        spline, oracle, points = _spline_and_oracle(rng, n, degree, kind, 1 + extra % 3)
        low, high = spline.domain
        assert (low, high) == (oracle.t[degree], oracle.t[-degree - 1])
        width = high - low
        t = np.linspace(0.0, 1.0, 97)
        scale = scale_of(points)
        assert_close(spline(t), oracle(low + t * width), 1e-13, scale)
        inside = _inside(spline)
        for order in range(1, degree + 2):
            # the order-th difference of the Bézier points over w^order: 2^order cancellation
            expected = oracle(low + inside * width, order) * width**order
            actual = spline.derivative(inside, order)
            assert_close(actual, expected, 1e-12 * 4**order, scale_of(expected, points))
        if kind != "general":  # simple knots: C^{p-1} everywhere, the breakpoints too
            for order in range(1, degree):
                expected = oracle(low + t * width, order) * width**order
                assert_close(spline.derivative(t, order), expected, 1e-11, scale_of(expected))


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_basis_matches_scipy_design_matrix_and_basis_elements(kind, degree):
    rng = np.random.default_rng(zlib.crc32(f"basis {kind} {degree}".encode()))
    n = degree + 5
    spline, oracle, points = _spline_and_oracle(rng, n, degree, kind)
    low, high = spline.domain
    t = np.concatenate([np.linspace(0.0, 1.0, 61), spline.breakpoints])
    u = np.minimum(low + t * (high - low), high)  # t = 1 may land an ulp past the end
    basis = spline.basis(t)
    full = ScipyBSpline.design_matrix(u, oracle.t, degree).toarray()
    if kind == "closed":  # the periodic basis: wrapped copies added to their originals
        full[:, :degree] += full[:, n:]
        full = full[:, :n]
    assert_close(basis, full, 1e-13)
    assert_close(basis @ points, spline(t), 1e-13, scale_of(points))
    # the stand-alone function, over the whole knot range (outside the domain too)
    everywhere = np.linspace(oracle.t[0], oracle.t[-1], 50)
    functions = sl.bspline_basis(spline.knots, degree, everywhere)
    for i in range(functions.shape[1]):
        element = ScipyBSpline.basis_element(spline.knots[i : i + degree + 2], extrapolate=False)
        expected = np.nan_to_num(element(everywhere))
        support = (everywhere >= spline.knots[i]) & (everywhere < spline.knots[i + degree + 1])
        assert_close(functions[support, i], expected[support], 1e-13)
        assert (functions[~support & (everywhere < spline.knots[-1]), i] == 0).all()


def test_bspline_basis_of_a_bezier_knot_vector_is_bernstein():
    t = np.linspace(0, 1, 11)
    for degree in range(1, 7):
        knots = np.r_[np.zeros(degree + 1), np.ones(degree + 1)]
        assert_close(sl.bspline_basis(knots, degree, t), sl.bernstein_basis(degree, t), 1e-14)


def test_de_boor_is_de_casteljau_for_a_single_clamped_segment():
    points = np.random.default_rng(1).normal(size=(5, 2))
    for t in (0.0, 0.3, 1.0):
        for ours, theirs in zip(sl.de_boor(points, t, degree=4), sl.de_casteljau(points, t)):
            assert_close(ours, theirs, 1e-14)


@pytest.mark.parametrize("kind", KINDS)
def test_de_boor_levels_are_lerps_of_the_active_control_points(kind):
    rng = np.random.default_rng(zlib.crc32(f"de boor {kind}".encode()))
    degree = 3
    spline, oracle, points = _spline_and_oracle(rng, 8, degree, kind)
    t = np.linspace(0.0, 1.0, 23)
    levels = spline.de_boor(t)
    assert [level.shape for level in levels] == [(23, degree + 1 - r, 2) for r in range(4)]
    span = spline.span(t)
    control = points[np.arange(len(points) + degree) % len(points)] if kind == "closed" else points
    knots = spline.knots
    u = spline.domain[0] + t * (spline.domain[1] - spline.domain[0])
    for m in range(t.size):
        j = span[m]
        assert knots[j] <= u[m] <= knots[j + 1]
        assert knots[j] < knots[j + 1]
        assert_close(levels[0][m], control[j - degree : j + 1], 0.0)
        for r in range(1, degree + 1):  # P_i^r = (1 - α) P_{i-1}^{r-1} + α P_i^{r-1}
            i = np.arange(j - degree + r, j + 1)
            alpha = ((u[m] - knots[i]) / (knots[i + degree + 1 - r] - knots[i]))[:, None]
            expected = (1 - alpha) * levels[r - 1][m][:-1] + alpha * levels[r - 1][m][1:]
            assert_close(levels[r][m], expected, 1e-14, scale_of(points))
    assert_close(levels[-1][:, 0], oracle(u), 1e-13, scale_of(points))
    if kind == "closed":
        for ours, theirs in zip(sl.de_boor(points, t, closed=True), levels):
            assert_close(ours, theirs, 0.0)
    one = spline.de_boor(0.4)
    assert [level.shape for level in one] == [(4 - r, 2) for r in range(4)]
    assert isinstance(spline.span(0.4), int)


@pytest.mark.parametrize("kind", KINDS)
def test_to_bezier_traces_every_segment(kind):
    rng = np.random.default_rng(zlib.crc32(f"bezier {kind}".encode()))
    for degree in (1, 2, 3, 4):
        spline, oracle, points = _spline_and_oracle(rng, degree + 6, degree, kind)
        bezier = spline.to_bezier()
        assert bezier.shape == (spline.n_segments, degree + 1, 2)
        low, high = spline.domain
        b = spline.breakpoints
        u = np.linspace(0, 1, 9)
        for i in range(spline.n_segments):
            t = b[i] + (b[i + 1] - b[i]) * u
            assert_close(sl.BezierCurve(bezier[i])(u), oracle(low + t * (high - low)), 1e-13,
                         scale_of(points))  # fmt: skip


def test_uniform_cubic_segments_have_their_bezier_points_at_thirds_of_the_legs():
    points = np.random.default_rng(7).normal(size=(7, 2))
    for spline, control in (
        (sl.BSpline(points, 3, sl.bspline_knots(7, 3, "uniform")), points),
        (sl.BSpline(points, closed=True), points[np.arange(10) % 7]),
    ):
        for i, segment in enumerate(spline.to_bezier()):
            a, b, c, d = control[i : i + 4]
            expected = [(a + 4 * b + c) / 6, (2 * b + c) / 3, (b + 2 * c) / 3, (b + 4 * c + d) / 6]
            assert_close(segment, np.array(expected), 1e-14, scale_of(points))


# -- properties -----------------------------------------------------------------------------


@st.composite
def bsplines(draw, kinds=tuple(KINDS), degrees=(1, 2, 3, 4, 5)):
    degree = draw(st.sampled_from(degrees))
    kind = draw(st.sampled_from(kinds))
    d = draw(st.integers(1, 3))
    if kind == "general":  # distinct inner knots, each repeated 1 … p times
        # at least min(p, 4) of them, so that every multiplicity up to min(p, 4) occurs
        values = draw(
            st.lists(st.integers(1, 11), unique=True, min_size=min(degree, 4), max_size=4)
        )
        offset = draw(st.integers(0, degree - 1))  # multiplicities cycle through 1 … p
        repeats = [1 + (offset + i) % degree for i in range(len(values))]
        inner = np.repeat(np.sort(np.array(values, dtype=float)) / 12, repeats)
        n = degree + 1 + inner.size
        knots = np.concatenate([np.zeros(degree + 1), inner, np.ones(degree + 1)])
        points = draw(arrays(np.float64, (n, d), elements=coordinate))
        return sl.BSpline(points, degree, knots), kind
    n = draw(st.integers(max(degree + 1, 3), degree + 8))
    points = draw(arrays(np.float64, (n, d), elements=coordinate))
    if kind == "closed":
        return sl.BSpline(points, degree, closed=True), kind
    return sl.BSpline(points, degree, sl.bspline_knots(n, degree, kind)), kind


def _multiplicities(spline):
    """Multiplicity of each inner breakpoint's knot."""
    low, high = spline.domain
    inner = low + spline.breakpoints[1:-1] * (high - low)
    return [int(np.count_nonzero(np.isclose(spline.knots, x, rtol=0, atol=1e-15))) for x in inner]


def test_basis_is_a_non_negative_partition_of_unity_with_local_support():
    reached = set()

    @given(bsplines(), st.lists(st.floats(0.0, 1.0), min_size=1, max_size=20), st.booleans())
    def check(case, t, at_knots):
        spline, kind = case
        t = np.array(t)
        if at_knots:  # exactly at the breakpoints, where fewer functions are non-zero
            t = np.concatenate([t, spline.breakpoints])
        basis = spline.basis(t)
        assert (basis >= -1e-15).all()
        assert_close(basis.sum(axis=1), np.ones(t.size), 1e-13)
        nonzero = np.count_nonzero(basis, axis=1)
        assert (nonzero <= spline.degree + 1).all()
        # the non-zero ones are P_{j-p} … P_j of the span (mod n for a closed curve)
        span = np.atleast_1d(spline.span(t))
        n = spline.control_points.shape[0]
        for row, j in zip(basis, span):
            active = np.arange(j - spline.degree, j + 1) % n
            outside = np.setdiff1d(np.arange(n), active)
            assert (row[outside] == 0).all()
        # well inside a span all p + 1 are positive (extremely near a knot, t^p underflows)
        gap = np.abs(t[:, None] - spline.breakpoints[None, :]).min(axis=1)
        strictly_inside = gap > 1e-6
        if strictly_inside.any():
            assert (nonzero[strictly_inside] == spline.degree + 1).all()
            reached.add(f"p + 1 non-zero, degree {spline.degree}")
        if at_knots:
            reached.add("at the knots")
        reached.add(kind)

    check()
    assert {f"p + 1 non-zero, degree {p}" for p in range(1, 6)} <= reached, reached
    assert set(KINDS) | {"at the knots"} <= reached, reached


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
def test_joins_are_c_p_minus_multiplicity(degree):
    reached = set()

    @given(bsplines(degrees=(degree,)))
    def check(case):
        spline, kind = case
        p = spline.degree
        scale = scale_of(spline.control_points)
        width = np.diff(spline.breakpoints)
        for i, multiplicity in enumerate(_multiplicities(spline), start=1):
            left, right = spline.segment(i - 1), spline.segment(i)
            # C^{p-m} at a knot of multiplicity m; in t, d/dt = (1 / w_i) d/du in segment i
            for order in range(p - multiplicity + 1):
                a = left.derivative(1.0, order) / width[i - 1] ** order
                b = right.derivative(0.0, order) / width[i] ** order
                assert_close(a, b, 1e-9, scale / min(width[i - 1], width[i]) ** order)
            reached.add(f"{kind}, multiplicity {multiplicity}")
        if kind == "closed":  # the join at t = 0 ≡ 1 as well
            for order in range(p):
                a, b = spline.derivative(0.0, order), spline.derivative(1.0, order)
                assert_close(a, b, 1e-9, scale * spline.n_segments**order)
            reached.add("closed join")

    check()
    expected = {f"{kind}, multiplicity 1" for kind in KINDS} | {"closed join"}
    expected |= {f"general, multiplicity {m}" for m in range(2, min(degree, 3) + 1)}
    assert expected <= reached, reached


@pytest.mark.parametrize("kind", KINDS)
def test_knot_insertion_leaves_the_curve_unchanged(kind):
    reached = set()

    @given(bsplines((kind,)), st.floats(0.01, 0.99), st.integers(1, 3))
    def check(case, where, times):
        spline, _ = case
        low, high = spline.domain
        knot = low + where * (high - low)
        present = int(np.count_nonzero(spline.knots == knot))
        if present + times > spline.degree:
            with pytest.raises(ValueError, match="would exceed multiplicity"):
                spline.insert_knot(knot, times)
            reached.add("refused")
            return
        refined = spline.insert_knot(knot, times)
        count = spline.control_points.shape[0] + (spline.degree if kind == "closed" else 0)
        assert refined.control_points.shape[0] == count + times
        assert np.count_nonzero(refined.knots == knot) == present + times
        assert refined.domain == spline.domain
        t = np.linspace(0.0, 1.0, 41)
        scale = scale_of(spline.control_points)
        assert_close(refined(t), spline(t), 1e-13, scale)
        reached.add(f"{kind}, {times}x")

    check()
    assert {f"{kind}, 1x", f"{kind}, 2x", "refused"} <= reached, reached


def test_knot_insertion_on_a_clamped_cubic_example():
    # one knot at 1/2 in the single segment: the new points are the midpoints of the legs
    points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]])
    refined = sl.BSpline(points).insert_knot(0.5)
    expected = np.vstack([points[:1], (points[:-1] + points[1:]) / 2, points[-1:]])
    assert_close(refined.control_points, expected, 0.0)
    assert refined.knots.tolist() == [0, 0, 0, 0, 0.5, 1, 1, 1, 1]


def test_sample_and_breakpoints_with_unequal_segments():
    points = np.random.default_rng(9).normal(size=(7, 2))
    knots = [0, 0, 0, 0, 0.1, 0.15, 0.7, 1, 1, 1, 1]
    spline = sl.BSpline(points, 3, knots)
    assert_close(spline.breakpoints, np.array([0, 0.1, 0.15, 0.7, 1]), 1e-15)
    for order in range(5):
        t = spline.sample_parameters(6)
        expected = spline.derivative(t, order)
        assert_close(spline.sample(6, order), expected, 1e-11, scale_of(expected))
    assert_close(spline.sample_parameters(2)[:3], np.array([0, 0.05, 0.1]), 1e-15)
    extra = sl.BSpline(points, 3, knots, extrapolate=True)
    oracle = ScipyBSpline(np.array(knots, float), points, 3)
    for t in (-0.2, 1.3):
        assert_close(extra(t), oracle(t), 1e-12, scale_of(points) * 10)
        assert_close(extra.derivative(t), oracle(t, 1), 1e-11, scale_of(points) * 100)


def test_a_triple_knot_in_a_cubic_makes_a_corner_through_a_control_point():
    points = np.array([[0, 0], [1, 2], [2, 2], [3, 0], [4, 2], [5, 2], [6, 0]], float)
    spline = sl.BSpline(points, 3, [0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1])
    assert_close(spline(0.5), points[3], 1e-15)
    left = spline.derivative(0.5 - 1e-12)
    right = spline.derivative(0.5 + 1e-12)
    assert not np.allclose(left / np.linalg.norm(left), right / np.linalg.norm(right))


def test_derivatives_above_the_degree_are_zero():
    spline = sl.BSpline(
        np.random.default_rng(2).normal(size=(6, 2)), 2, [0, 0, 0, 0.2, 0.3, 0.6, 1, 1, 1]
    )
    for order in (3, 4, 600):
        assert (spline.derivative(np.linspace(0, 1, 7), order) == 0).all()
        assert (spline.sample(4, order) == 0).all()


@pytest.mark.parametrize("scale", [1e-300, 1e300])
def test_any_scale_a_float_can_hold(scale):
    points = np.random.default_rng(3).normal(size=(6, 2))
    t = np.linspace(0, 1, 13)
    for closed in (False, True):
        unit, big = sl.BSpline(points, closed=closed), sl.BSpline(points * scale, closed=closed)
        assert_close(big.to_bezier() / scale, unit.to_bezier(), 1e-14, 4.0)
        assert_close(big.de_boor(t)[-1] / scale, unit.de_boor(t)[-1], 1e-14, 4.0)


def test_the_spline_owns_its_data():
    points = np.random.default_rng(4).normal(size=(6, 2))
    knots = np.array([0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1], float)
    spline = sl.BSpline(points, 3, knots)
    before = spline(np.linspace(0, 1, 9))
    points[2] += 10
    knots[4] = 0.1
    assert_close(spline(np.linspace(0, 1, 9)), before, 0.0)
    for array in (spline.control_points, spline.knots, spline.breakpoints):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 1.0
    bezier = spline.to_bezier()
    bezier[0] = 99.0  # a copy: the curve is not affected
    assert_close(spline(np.linspace(0, 1, 9)), before, 0.0)


def test_repr_and_knot_vectors():
    spline = sl.BSpline(np.zeros((5, 2)))
    assert repr(spline) == "BSpline(degree=3, control_points=5, knots=9, segments=2, dimension=2)"
    assert "closed" in repr(sl.BSpline(np.eye(3), 2, closed=True))
    assert sl.bspline_knots(4, 3, "closed").tolist() == (np.arange(11) / 10).tolist()
    assert sl.bspline_knots(4, 3).tolist() == [0, 0, 0, 0, 1, 1, 1, 1]


P = np.array([[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]], float)

BAD = [
    (lambda: sl.BSpline(P, 0), ValueError, r"degree must be at least 1, got 0"),
    (lambda: sl.BSpline(P, 2.5), TypeError, r"degree must be an integer, got float 2.5"),
    (
        lambda: sl.BSpline(P, 5),
        ValueError,
        r"a BSpline of degree 5 needs at least 6 points in control_points, got 5",
    ),
    (
        lambda: sl.BSpline(P, 3, [0, 0, 0, 0, 1, 1, 1, 1]),
        ValueError,
        r"knots must be a 1-D array of n \+ degree \+ 1 = 5 \+ 3 \+ 1 = 9 values, got shape \(8,\)",
    ),
    (
        lambda: sl.BSpline(P, 3, [0, 0, 0, 0, 0.5, 0.4, 1, 1, 1]),
        ValueError,
        r"knots must be non-decreasing, but knots\[4\] = 0.5 > knots\[5\] = 0.4",
    ),
    (
        lambda: sl.BSpline(P, 3, [0, 0, 0, 0, 0.5, 1, 1, 1, 2]),
        ValueError,
        r"knots must lie in \[0, 1\], got 2.0",
    ),
    (
        lambda: sl.BSpline(P, 3, [0, 0, 0, 0, np.nan, 1, 1, 1, 1]),
        ValueError,
        r"knots must be finite",
    ),
    (
        lambda: sl.BSpline(P, 1, [0, 0, 0.5, 0.5, 1, 1, 1]),
        ValueError,
        r"an inner knot may repeat at most 1 times for degree 1.*0.5 repeats 2 times",
    ),
    (
        lambda: sl.BSpline(P, 2, [0, 0, 0, 0, 0.5, 1, 1, 1]),
        ValueError,
        r"a knot may repeat at most 3 times for degree 2.*0.0 repeats 4 times",
    ),
    (
        lambda: sl.BSpline(P, 3, np.full(9, 0.5)),
        ValueError,
        r"domain \[knots\[3\], knots\[5\]\] = \[0.5, 0.5\] is empty",
    ),
    (lambda: sl.BSpline(P, 3, "clamped"), TypeError, r"knots must contain real numbers"),
    (lambda: sl.BSpline(P, closed="no"), TypeError, r"closed must be True or False, got str 'no'"),
    (lambda: sl.BSpline(P, extrapolate="no"), TypeError, r"extrapolate must be True or False"),
    (
        lambda: sl.BSpline(P, knots=sl.bspline_knots(5, 3), closed=True),
        ValueError,
        r"a closed BSpline uses the periodic knot vector",
    ),
    (
        lambda: sl.BSpline(P[:2], 1, closed=True),
        ValueError,
        r"a closed BSpline needs at least 3 points in control_points, got 2",
    ),
    (lambda: sl.BSpline(P)(1.5), ValueError, r"t must lie in the curve's domain \[0, 1\]"),
    (lambda: sl.BSpline(P).basis(-0.5), ValueError, r"t must lie in the curve's domain \[0, 1\]"),
    (
        lambda: sl.BSpline(P).insert_knot(1.0),
        ValueError,
        r"knot must lie strictly inside the domain \(0.0, 1.0\), got 1.0",
    ),
    (
        lambda: sl.BSpline(P).insert_knot(0.5, 3),
        ValueError,
        r"knot 0.5 is there 1 time\(s\) already; inserting it 3 more would exceed multiplicity 3",
    ),
    (lambda: sl.BSpline(P).insert_knot(0.3, 0), ValueError, r"times must be at least 1"),
    (lambda: sl.BSpline(P).insert_knot("0.3"), TypeError, r"knot must be a real number"),
    (lambda: sl.bspline_knots(3, 3), ValueError, r"n must be at least 4, got 3"),
    (
        lambda: sl.bspline_knots(5, 3, "periodic"),
        ValueError,
        r"kind must be one of 'clamped', 'uniform', 'closed'; got 'periodic'",
    ),
    (lambda: sl.bspline_knots(2, 3, "closed"), ValueError, r"n must be at least 3, got 2"),
    (
        lambda: sl.bspline_basis([0, 0, 1, 1], 1, 1.5),
        ValueError,
        r"x must lie within the knots, in \[0.0, 1.0\], got 1.5",
    ),
    (
        lambda: sl.bspline_basis([0, 1], 1, 0.5),
        ValueError,
        r"knots must be a 1-D array of at least degree \+ 2 = 3 values",
    ),
    (
        lambda: sl.bspline_basis([0, 0, 1, 1], 1, [[0.5]]),
        ValueError,
        r"x must be a number or a 1-D array",
    ),
    (
        lambda: sl.de_boor(P, 0.5, degree=3, knots=[0, 1]),
        ValueError,
        r"knots must be a 1-D array of n \+ degree \+ 1",
    ),
]


@pytest.mark.parametrize(("call", "error", "match"), BAD)
def test_bad_input_names_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()


# -- exact at any degree (the Bernstein form of every segment) ----------------------------


@st.composite
def high_degree_splines(draw):
    """Degree 1 … 60, a few more control points than the degree, random inner knots."""
    degree = draw(st.integers(1, 60))
    n = degree + 1 + draw(st.integers(0, 4))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    points = rng.normal(size=(n, 2))
    if draw(st.booleans()):  # alternating points: the worst case for monomial coefficients
        points[:, 0] = (-1.0) ** np.arange(n)
    inner = np.sort(rng.uniform(0.0, 1.0, n - degree - 1))
    knots = np.concatenate([np.zeros(degree + 1), inner, np.ones(degree + 1)])
    return points, degree, knots, rng.random(50)


@given(high_degree_splines(), st.integers(0, 2))
def test_bspline_values_and_derivatives_are_exact_at_any_degree(case, order):
    points, degree, knots, t = case
    spline = sl.BSpline(points, degree, knots)
    oracle = ScipyBSpline(knots, points, degree)  # de Boor's recursion: stable
    order = min(order, degree)
    derived = oracle.derivative(order) if order else oracle
    # a few ulps of the Bézier points of the order-th derivative, per unit of degree, plus
    # what an ulp of t itself moves the value (in a knot span 1e-6 wide that is 1e6 ulps
    # of its local parameter: the same for every method, the oracle's too)
    size = max(float(np.abs(derived.c).max()), 1e-300)
    at = np.append(t, spline.sample_parameters(3))
    steep = float(np.abs(derived.derivative(1)(at)).max()) if order < degree else 0.0
    rtol = 64 * (degree + 1) * 2.2e-16 + 8 * 2.2e-16 * steep / size
    assert_close(spline.derivative(t, order), derived(t), rtol, size)
    samples = spline.sample(3, order)
    expected = derived(spline.sample_parameters(3))
    assert_close(samples, expected, rtol, size)


def test_bspline_of_degree_60_matches_its_bezier_curve():
    # monomial coefficients gave [164.6, 6.4]; the exact value is [0, 1]
    points = [[(-1.0) ** i, 1.0] for i in range(61)]
    assert_close(sl.BSpline(points, 60)(0.5), np.array([0.0, 1.0]), 1e-13)
    assert_close(sl.BSpline(points, 60)(0.5), sl.BezierCurve(points)(0.5), 1e-13)
    # its one segment too (monomial coefficients were off by 4 at degree 40)
    assert_close(sl.BSpline(points, 60).segment(0)(0.5), np.array([0.0, 1.0]), 1e-13)


@given(st.integers(1, 9), st.integers(3, 5), st.integers(0, 2**32 - 1))
def test_closed_bspline_basis_reproduces_the_curve_at_any_degree(degree, n, seed):
    # degree > n failed with a bare numpy broadcast error in basis()
    points = np.random.default_rng(seed).normal(size=(n, 2))
    spline = sl.BSpline(points, degree, closed=True)
    t = np.linspace(0.0, 1.0, 11)
    basis = spline.basis(t)
    assert basis.shape == (11, n)
    assert_close(basis.sum(axis=1), np.ones(11), 1e-14)
    assert_close(basis @ points, spline(t), 1e-13, scale_of(points))


@given(st.lists(st.integers(1, 19), min_size=1, max_size=5, unique=True), st.integers(0, 99))
def test_one_sided_derivatives_see_a_c2_spline_as_c2_on_any_knots(twentieths, seed):
    # on knots [0,0,0,0,0.2,0.7,1,1,1,1] it reported second-derivative jumps of 7.97
    inner = np.sort(twentieths) / 20.0
    knots = np.concatenate([np.zeros(4), inner, np.ones(4)])
    points = np.random.default_rng(seed).normal(size=(inner.size + 4, 2))
    spline = sl.BSpline(points, 3, knots)
    for order in (1, 2):
        left, right = sl.geometry.one_sided_derivatives(spline, order)
        assert_close(right, left, 1e-9, scale_of(left, right))
    # and the third derivative does jump: the sides are measured, not made equal
    left, right = sl.geometry.one_sided_derivatives(spline, 3)
    oracle = ScipyBSpline(knots, points, 3).derivative(3)
    segments = spline.n_segments  # one_sided_derivatives divides by S^order
    for j, u in enumerate(inner):  # the domain is [0, 1]: u = t
        jump = oracle(u + 1e-9) - oracle(u - 1e-9)
        assert_close((right[j] - left[j]) * segments**3, jump, 1e-6, scale_of(jump))


@given(st.integers(4, 40), st.integers(0, 2**32 - 1))
def test_one_sided_derivatives_are_exact_at_high_degree(degree, seed):
    # from monomial coefficients the sides of a C^(p-1) join differed at degree 20 and up
    points = np.random.default_rng(seed).normal(size=(degree + 2, 2))
    knots = np.concatenate([np.zeros(degree + 1), [0.5], np.ones(degree + 1)])
    spline = sl.BSpline(points, degree, knots)
    oracle = ScipyBSpline(knots, points, degree)
    for order in (1, 2):
        left, right = sl.geometry.one_sided_derivatives(spline, order)
        expected = oracle(0.5, order) / spline.n_segments**order  # in units of 1 / S
        size = float(np.abs(oracle.derivative(order).c).max()) / spline.n_segments**order
        assert_close(left[0], expected, 64 * degree * 2.2e-16, size)
        assert_close(right[0], expected, 64 * degree * 2.2e-16, size)


def test_derivatives_in_a_narrow_knot_span_are_as_exact_as_de_boors():
    # a span 0.0025 wide: differencing its Bézier points twice divided their rounding by
    # 0.0025², so c″ was off by 2e-10 where scipy's derivative spline is exact to 1e-14
    knots = np.r_[np.zeros(5), 0.24616326, 0.67617878, 0.67869189, np.ones(5)]
    points = np.random.default_rng(11).normal(size=(8, 2))
    spline, oracle = sl.BSpline(points, 4, knots), ScipyBSpline(knots, points, 4)
    inside = np.linspace(0.67617878, 0.67869189, 41)
    for order in (1, 2, 3):
        expected = oracle.derivative(order)(inside)
        size = float(np.abs(expected).max())
        assert_close(spline.derivative(inside, order), expected, 64 * 5 * 2.2e-16, size)
        samples = spline.sample(4, order)
        assert_close(samples, oracle.derivative(order)(spline.sample_parameters(4)), 1e-13)
