"""Lesson 06's live figures (all nine): what the page draws is the core's curve.

For random states of every ported figure, the page's layers (``scene.js`` under Node.js)
equal the kernel's interpreter to 1e-12 relative, and the kernel's layers equal the core
(``CubicSpline``, ``BSpline``, ``KochanekBartels``) and independent oracles (scipy).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import scipy.interpolate
from live_helpers import assert_page_draws_the_kernels, close, random_points

import splinelab as sl
from splinelab import plotting
from splinelab.rational import RationalBezierCurve
from splinelab.widgets import lessons_c2 as c2
from splinelab.widgets.live import multilinear_map
from splinelab.widgets.live._scene import label_texts


def _tcb(rng):
    return {name: float(rng.uniform(-1, 1)) for name in ("tension", "continuity", "bias")}


FACTORIES = {
    "trilemma": lambda p, rng: c2.explore_trilemma(p, comb=bool(rng.random() < 0.7)),
    "system": lambda p, rng: c2.explore_spline_system(p[:9], ends=str(rng.choice(c2.SPLINE_ENDS))),
    "ends": lambda p, rng: c2.explore_end_conditions(
        p, tangent=float(rng.uniform(0, 3)), closed=bool(rng.random() < 0.7)
    ),
    "de Boor": lambda p, rng: c2.explore_de_boor(
        p, degree=int(rng.integers(1, 5)) if p.shape[0] > 5 else 3, t=float(rng.uniform(0, 1))
    ),
    "to Bézier": lambda p, rng: c2.explore_bspline_to_bezier(p, thirds=bool(rng.random() < 0.5)),
    "multiplicity": lambda p, rng: c2.explore_knot_multiplicity(
        p if p.shape[0] >= 7 else np.vstack([p, p + 1.5]),
        ends=str(rng.choice(c2.KNOT_ENDS)),
        multiplicity=int(rng.integers(1, 4)),
    ),
    "basis": lambda p, rng: c2.explore_bspline_basis(
        degree=int(rng.integers(1, 6)), t=round(float(rng.uniform(0, 1)), 2)
    ),
    "rational arc": lambda p, rng: c2.explore_rational_arc(
        theta=float(rng.uniform(0.1, 2.8)),
        weight=float(rng.choice([0.0, math.inf, 10 ** rng.uniform(-2, 2)])),
    ),
    "Kochanek-Bartels": lambda p, rng: c2.explore_kochanek_bartels(
        p, ends=str(rng.choice(c2.ENDS)), **_tcb(rng)
    ),
}


def states(name: str, count: int = 16):
    rng = np.random.default_rng(sum(map(ord, name)))
    out = []
    for _ in range(count):
        figure = FACTORIES[name](random_points(int(rng.integers(5, 13)), rng), rng)
        memory = None
        if name == "trilemma":  # a drag from this state: the moved segments light up
            figure.remember_drag()
            memory = figure.drag_baseline
            i = int(rng.integers(0, figure.points.shape[0]))
            figure.move_point(i, figure.points[i] + rng.normal(0, 1, 2))
        out.append((figure, memory))
    return out


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_the_page_draws_what_the_kernel_computes(name):
    cases = states(name)
    page = assert_page_draws_the_kernels(cases)
    assert [f.status for f in [f for f, _ in cases]] == [""] * len(cases)
    if name == "trilemma":  # Catmull-Rom and the B-spline move locally, the natural one not
        moved = [d["changed"] for d in page]
        assert max(len(m["c1"]) for m in moved) >= 5
        assert min(len(m["c0"]) for m in moved) <= 4
        assert all(len(m["c2"]) <= 4 for m in moved)


@pytest.mark.parametrize("trial", range(6))
def test_the_trilemma_draws_the_three_curves_of_the_core(trial):
    rng = np.random.default_rng(trial)
    p = random_points(int(rng.integers(5, 12)), rng)
    figure = c2.explore_trilemma(p)
    for i, curve in enumerate(c2.trilemma_curves(p)):
        samples = figure.layer(f"curve c{i}")
        assert close(samples, curve(np.linspace(0.0, 1.0, samples.shape[0])))
        base, tips = plotting.curvature_comb(curve, 121)
        assert close(figure.layer(f"comb c{i}"), np.stack([base, tips], axis=1).reshape(-1, 2))
    # the natural spline is scipy's natural cubic spline through the points at t = i/(n-1)
    t = np.linspace(0.0, 1.0, p.shape[0])
    oracle = scipy.interpolate.CubicSpline(t, p, bc_type="natural")
    samples = figure.layer("curve c1")
    assert close(samples, oracle(np.linspace(0.0, 1.0, samples.shape[0])), rtol=1e-10)


def test_a_drag_lights_the_segments_that_moved_and_only_those():
    figure = c2.explore_trilemma()
    figure.remember_drag()
    figure.move_point(4, figure.points[4] + [0.0, 1.0])
    readouts = figure.all_readouts
    assert readouts["Catmull-Rom: segments moved"] == 4
    assert readouts["uniform cubic B-spline: segments moved"] == 4
    assert (
        readouts["natural cubic spline: segments moved"]
        == readouts["natural cubic spline: segments"]
    )
    assert figure.current_scene["drag_panels"] == [0, 1, 2]


@pytest.mark.parametrize("ends", c2.SPLINE_ENDS)
def test_the_system_figure_draws_the_solved_tangents_and_the_table(ends):
    p = random_points(6)
    figure = c2.explore_spline_system(p, ends=ends)
    curve = c2.cubic_spline(p, ends)
    system = curve.system()
    m = system.solve()
    assert close(figure.layer("tangents"), m)
    assert close(figure.layer("tangents", "from"), p)
    samples = figure.layer("curve c")
    assert close(samples, curve(np.linspace(0.0, 1.0, samples.shape[0])))
    html = figure.widget.side_html
    assert html.count("data-row=") == system.size
    assert f"ends = {ends}" in html
    assert figure.all_readouts["max |A m - rhs|"] < 1e-9 * np.abs(p).max()
    if ends == "natural":  # the tangents are scipy's natural spline's derivatives
        t = np.arange(p.shape[0])
        oracle = scipy.interpolate.CubicSpline(t, p, bc_type="natural")
        assert close(m, oracle(t, 1), rtol=1e-10)


def test_end_conditions_follow_the_tangent_slider_and_the_toggles():
    p = random_points(7)
    figure = c2.explore_end_conditions(p, tangent=2.5)
    tangents = 2.5 * c2.chord_tangents(p)
    for (name, _, *_), curve in zip(c2.END_CURVES, figure.curves, strict=True):
        samples = figure.layer(f"curve {name}")
        assert close(samples, curve(np.linspace(0.0, 1.0, samples.shape[0])))
    clamped = sl.CubicSpline(p, "clamped", tangents)
    samples = figure.layer("curve clamped")
    assert close(samples, clamped(np.linspace(0, 1, samples.shape[0])))
    assert close(figure.layer("tangents"), tangents / 6)
    r = figure.all_readouts
    assert close(r["clamped: c′(0), c′(1)"], tangents)
    assert np.all(r["natural: c″(0), c″(1)"] == 0)  # rounding noise reads as 0
    assert np.all(r["not-a-knot: jump of c‴ at P₁, Pₙ₋₂ (per u)"] == 0)
    assert np.all(r["closed: c″(1) − c″(0)"] == 0)
    oracle = scipy.interpolate.CubicSpline(np.arange(7), p, bc_type="not-a-knot")
    knot = figure.layer("curve not_a_knot")
    assert close(knot, oracle(np.linspace(0, 6, knot.shape[0])), rtol=1e-10)
    figure.set(clamped=False)
    scene = figure.current_scene
    assert {layer["name"]: layer.get("when") for layer in scene["layers"]}["tangents"] == "clamped"
    assert [item["dash"] for item in scene["legend"]] == [False, False, False, True]


@pytest.mark.parametrize("degree", [1, 2, 3, 4])
@pytest.mark.parametrize("t", [0.0, 0.13, 0.5, 0.77, 1.0])
def test_de_boor_draws_the_cascade_of_the_core(degree, t):
    p = random_points(8)
    figure = c2.explore_de_boor(p, degree=degree, t=t)
    spline = sl.BSpline(p, degree)
    levels = spline.de_boor(t)
    for r in range(1, degree):
        assert close(figure.layer(f"level {r}"), levels[r])
    assert close(figure.layer("c(t)"), levels[-1].reshape(1, 2))
    j = spline.span(t)
    assert close(figure.layer("active"), p[j - degree : j + 1])
    oracle = scipy.interpolate.BSpline(spline.knots, p, degree)
    assert close(figure.layer("c(t)")[0], oracle(t), rtol=1e-10)
    samples = figure.layer("curve c")
    assert close(samples, spline(np.linspace(0.0, 1.0, samples.shape[0])))
    assert close(figure.layer("knots"), spline(spline.breakpoints))
    layer = next(x for x in figure.current_scene["layers"] if x["name"] == "cascade labels")
    names = label_texts(layer, figure.params)
    assert names[0] == "c(t)"
    if degree == 3:
        assert names[1:4] == [f"P{c2._subscript(i)}⁽¹⁾" for i in range(j - 2, j + 1)]
    readouts = figure.all_readouts
    assert readouts["knot span j"] == j
    assert (
        readouts["control points acting"] == f"P{c2._subscript(j - degree)} … P{c2._subscript(j)}"
    )


def test_de_boor_with_unequal_knots_is_drawn_from_the_kernel():
    knots = [0, 0, 0, 0.2, 0.7, 1, 1, 1]
    points = c2.CONTROL[:5]
    figure = c2.explore_de_boor(points, degree=2, knots=knots, t=0.5)
    assert not figure.editable
    assert "t" not in figure.page_parameters
    oracle = scipy.interpolate.BSpline(np.array(knots, float), points, 2)
    assert close(figure.layer("c(t)")[0], oracle(0.5), rtol=1e-12)
    figure.set(t=0.9)
    assert close(figure.layer("c(t)")[0], oracle(0.9), rtol=1e-12)
    figure.move_point(2, points[2] + [0.5, 0.5])
    moved = scipy.interpolate.BSpline(np.array(knots, float), figure.points, 2)
    assert close(figure.layer("c(t)")[0], moved(0.9), rtol=1e-12)
    assert not figure.add_point([9.0, 9.0])


def test_de_boor_plays_t():
    figure = c2.explore_de_boor()
    play = figure.widget.controls[0]
    assert play["kind"] == "play"
    assert play["param"] == "t"


def test_bspline_to_bezier_draws_to_bezier_at_thirds():
    p = random_points(8)
    figure = c2.explore_bspline_to_bezier(p)
    q = c2.uniform_cubic(p).to_bezier()
    for s in range(q.shape[0]):
        assert close(figure.layer(f"Bézier polygon {s}"), q[s])
        assert close(figure.layer(f"inner {s}"), q[s, 1:3])
        u = np.linspace(0.0, 1.0, 65)
        assert close(figure.layer(f"segment {s}"), sl.BezierCurve(q[s])(u))
    assert close(figure.layer("joins"), np.vstack([q[:, 0], q[-1:, 3]]))
    legs = figure.layer("thirds")
    assert close(legs[: p.shape[0] - 1], (2 * p[:-1] + p[1:]) / 3)
    r = figure.all_readouts
    assert r["max |Bézier segments − B-spline|"] < 1e-12 * np.abs(p).max()
    assert r["max |to_bezier − thirds rule|"] < 1e-12 * np.abs(p).max()


@pytest.mark.parametrize("trial", range(8))
def test_kochanek_bartels_draws_the_core_at_every_tension_continuity_bias(trial):
    rng = np.random.default_rng(trial)
    p = random_points(7, rng)
    tcb = _tcb(rng)
    ends = str(rng.choice(c2.ENDS))
    figure = c2.explore_kochanek_bartels(p, ends=ends, **tcb)
    spline = sl.KochanekBartels(p, tcb["tension"], tcb["continuity"], tcb["bias"], ends)
    samples = figure.layer("curve c")
    assert close(samples, spline(np.linspace(0.0, 1.0, samples.shape[0])))
    assert close(figure.layer("outgoing"), spline.outgoing_tangents)
    assert close(figure.layer("incoming"), spline.incoming_tangents)
    assert close(figure.layer("incoming", "from"), spline.knots - spline.incoming_tangents / 3)
    # the page's sliders: the same scene at other T, C, B is the core's there too
    figure.set(tension=0.3, continuity=-0.4, bias=0.8)
    other = sl.KochanekBartels(p, 0.3, -0.4, 0.8, ends)
    assert close(figure.layer("curve c"), other(np.linspace(0.0, 1.0, samples.shape[0])))


def test_kochanek_bartels_readouts_speak_lesson_04():
    figure = c2.explore_kochanek_bartels()
    r = figure.all_readouts
    assert r["k of lesson 04: (1 − T)/2"] == 0.5
    assert r["max |KB − CardinalSpline(k)|"] < 1e-12
    assert r["inner joins C¹"].startswith("yes")
    assert "tests/" not in r["conventions"]  # no test ids in a student's readout
    figure.set(continuity=0.5)
    r = figure.all_readouts
    assert r["k of lesson 04: (1 − T)/2"].startswith("none")
    assert r["inner joins C¹"].startswith("no")
    button = next(c for c in figure.widget.controls if c["kind"] == "button")
    assert button["set"] == {"tension": 0.0, "continuity": 0.0, "bias": 0.0}


@pytest.mark.parametrize("ends", c2.KNOT_ENDS)
@pytest.mark.parametrize("m", [1, 2, 3])
def test_knot_multiplicity_draws_the_core_b_spline(ends, m):
    p = random_points(8)
    figure = c2.explore_knot_multiplicity(p, ends=ends, multiplicity=m)
    knots = c2.multiplicity_knots(8, ends, m)
    assert close(figure.knots, knots)
    spline = sl.BSpline(p, 3, knots)
    low, high = spline.domain
    oracle = scipy.interpolate.BSpline(knots, p, 3)
    samples = figure.layer("curve")
    grid = spline.sample_parameters(c2._per_segment(spline.n_segments))
    assert close(samples, oracle(low + grid * (high - low)), rtol=1e-10)
    distinct = np.unique(knots[3:9])
    assert close(figure.layer("knots"), spline((distinct - low) / (high - low)))
    r = figure.all_readouts
    assert r["multiplicity m"] == m
    assert r["continuity at u*"].startswith("C" + "⁰¹²"[3 - m])
    star = figure.layer("u*")[0]
    corner = np.flatnonzero(np.hypot(*(p - star).T) <= 1e-9 * np.abs(p).max())
    assert (r["c(u*) is a control point"] == "no") == (corner.size == 0)
    if m == 3:
        assert r["c(u*) is a control point"] == f"yes, P{c2._subscript(int(corner[0]))}"
    if ends == "clamped":
        assert np.all(r["c(0) − P₀"] == 0)  # through the first point, noise shown as 0
    else:
        assert np.linalg.norm(r["c(0) − P₀"]) > 1e-6 * np.abs(p).max()
    figure.move_point(2, p[2] + [1.0, -1.0])  # a drag: the same knots, the page's points
    moved = scipy.interpolate.BSpline(knots, figure.points, 3)
    assert close(figure.layer("curve"), moved(low + grid * (high - low)), rtol=1e-10)


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
def test_the_basis_agrees_with_scipy_at_every_step_of_t(degree):
    figure = c2.explore_bspline_basis(degree=degree, t=0.37)
    knots = sl.bspline_knots(4 + degree, degree)
    n = len(knots) - degree - 1

    def oracle(u):
        values = [
            scipy.interpolate.BSpline.basis_element(knots[i : i + degree + 2], extrapolate=False)(u)
            for i in range(n)
        ]
        return np.nan_to_num(np.array(values))

    scene = figure.current_scene
    assert scene["legend"] == [
        {"label": f"N{c2._subscript(i)},{c2._subscript(degree)}", "color": c2.index_color(i)}
        for i in range(n)
    ]  # the same colour for N_i at every degree
    for i in range(n):
        graph = figure.layer(f"N {i}")
        assert close(graph[:, 1], sl.bspline_basis(knots, degree, graph[:, 0])[:, i])
    for t in (0.0, 0.37, 0.5, 0.99, 1.0):
        figure.set(t=t)
        dots = np.vstack([figure.layer(f"N {i} at u") for i in range(n)])
        assert close(dots[:, 0], np.full(n, t))  # clamped on [0, 1]: u = t
        # scipy's basis elements are open on the right: at u = 1 the last one is 1
        expected = oracle(t) if t < 1 else np.eye(n)[-1]
        assert np.abs(dots[:, 1] - expected).max() <= 1e-14
        assert close(figure.layer("cursor")[:, 0], [t, t])
        r = figure.all_readouts
        assert abs(r["Σ_i N_i,p(u)"] - 1.0) <= 1e-14
        nonzero = [int(i) for i in r["non-zero at u: i ="].split(", ")]
        # the page's dots are the core's polynomials (Horner): zero to rounding
        assert nonzero == list(np.flatnonzero(dots[:, 1] > 1e-14))
        assert len(nonzero) <= degree + 1


def test_the_basis_marks_are_the_fixed_knots_and_a_bad_degree_is_said():
    figure = c2.explore_bspline_basis()
    assert close(figure.points[:, 0], [0, 0.25, 0.5, 0.75, 1])
    assert figure.current_scene["fixed"] == [0, 1, 2, 3, 4]
    assert "knots" in figure.current_scene["locked_message"]
    assert figure.current_scene["layers"][-1]["text"] == ["×4", "×4"]  # clamped ends, p = 3
    play = figure.widget.controls[0]
    assert (play["param"], play["steps"], play["stride"]) == ("t", 100, 1)  # the slider's steps
    custom = c2.explore_bspline_basis(degree=2, knots=[0, 0, 0, 0.3, 0.3, 0.8, 1, 1, 1])
    assert len([x for x in custom.current_scene["layers"] if x["name"].endswith("at u")]) == 6
    custom.set(degree=5)  # too few knots for degree 5: said, and the last state kept
    assert custom.error is not None
    assert custom.params["degree"] == 2
    size = len(json.dumps(c2.explore_bspline_basis(degree=5).current_scene))
    assert size < 100_000  # the cursor's values at every step of t stay small


@pytest.mark.parametrize("theta", [0.3, math.pi / 2, 2.5])
def test_the_rational_arc_is_the_circle_only_at_cos_half_theta(theta):
    figure = c2.explore_rational_arc(theta=theta)
    w = math.cos(theta / 2)
    arc = sl.circular_arc(theta, start=-theta / 2)
    assert close(figure.control_points, arc.control_points, rtol=1e-12)
    assert close(figure.layer("control points"), arc.control_points, rtol=1e-12)
    r = figure.all_readouts
    assert r["cos(θ/2)"] == pytest.approx(w)
    assert r["the curve is"] == "a parabola"  # weight 1
    button = next(c for c in figure.widget.controls if c["kind"] == "button")
    figure.set(**button["set"])
    r = figure.all_readouts
    assert r["w"] == pytest.approx(w, rel=1e-14)
    assert r["max radial error | |c(t)| − 1 |"] < 1e-12
    assert "circle" in r["the curve is"]
    assert close(np.hypot(*figure.layer("curve").T), np.ones(513), rtol=1e-12)
    assert close(figure.layer("curve"), arc(np.linspace(0, 1, 513)), rtol=1e-12)
    for other in (w * 0.8, w * 1.25, 1.0, 50.0):
        figure.set(weight_end="slider", log_weight=math.log10(other))
        assert figure.all_readouts["max radial error | |c(t)| − 1 |"] > 1e-6
    figure.set(weight_end="0")  # the chord
    assert figure.all_readouts["w"] == 0.0
    assert close(figure.layer("curve")[:, 0], np.full(513, math.cos(theta / 2)))
    figure.set(weight_end="∞")  # the control polygon
    r = figure.all_readouts
    assert r["w"] == "∞"
    assert r["max radial error | |c(t)| − 1 |"] == pytest.approx(1 / w - 1)
    assert close(figure.layer("c(1/2)"), figure.control_points[1:2])


def test_the_rational_arc_follows_theta_and_reads_degrees_as_a_person_would():
    figure = c2.explore_rational_arc(weight=math.inf)
    assert figure.params["weight_end"] == "∞"
    assert figure.all_readouts["θ (degrees)"] == "90.0°"
    figure.set(theta=1.57)  # the slider's step next to π/2
    assert figure.all_readouts["θ (degrees)"] == "90.0°"
    figure.set(theta=1.0)
    assert close(figure.layer("control points")[1], [1 / math.cos(0.5), 0.0])
    assert figure.current_scene["drag_panels"] == []  # the points follow θ
    assert not figure.editable
    assert c2.explore_rational_arc(weight=0).all_readouts["w"] == 0.0


def test_the_strain_k_of_the_c2_families_is_clear():
    points = c2.WAVE[:6]
    assert sl.KochanekBartels(points, tension=0.2).k == pytest.approx(0.4)
    assert sl.KochanekBartels(points).k == sl.catmull_rom(points).k == 0.5
    with pytest.raises(AttributeError, match="continuity = bias = 0"):
        _ = sl.KochanekBartels(points, bias=0.1).k
    with pytest.raises(AttributeError, match="differs from point to point"):
        _ = sl.KochanekBartels(points, tension=np.linspace(0, 0.5, 6)).k
    with pytest.raises(AttributeError, match=r"has no attribute .k."):
        _ = sl.CubicSpline(points).k
    assert not hasattr(sl.CubicSpline(points), "k")


def test_maps_that_are_not_multilinear_are_refused():
    with pytest.raises(ValueError, match="not multilinear in a, b"):
        multilinear_map(lambda p, a, b: p * a * a * b, 4, ("a", "b"))
    product = multilinear_map(lambda p, a, b: p * (1 - a) * (1 + b), 3, ("a", "b"))
    assert sorted(tuple(sorted(t["p"])) for t in product["terms"]) == [
        (), ("a",), ("a", "b"), ("b",),
    ]  # fmt: skip


@pytest.mark.parametrize(
    ("call", "error", "name"),
    [
        (lambda: c2.explore_trilemma([[0, 0], [1, 1]]), ValueError, "points"),
        (lambda: c2.explore_trilemma(np.zeros((6, 3))), ValueError, "points"),
        (lambda: c2.explore_trilemma(comb="yes"), TypeError, "comb"),
        (lambda: c2.explore_spline_system(ends="periodic"), ValueError, "ends"),
        (lambda: c2.explore_end_conditions(tangent=5.0), ValueError, "tangent"),
        (lambda: c2.explore_de_boor([[0, 0], [1, 1]]), ValueError, "control_points"),
        (lambda: c2.explore_de_boor(degree=2.5), TypeError, "degree"),
        (lambda: c2.explore_de_boor(degree=0), ValueError, "degree"),
        (lambda: c2.explore_de_boor(knots=[0, 1, 0.5]), ValueError, "knots"),
        (lambda: c2.explore_de_boor(t=1.5), ValueError, "t"),
        (lambda: c2.explore_bspline_to_bezier("abc"), (ValueError, TypeError), "control_points"),
        (lambda: c2.explore_kochanek_bartels(tension=2.0), ValueError, "tension"),
        (lambda: c2.explore_kochanek_bartels(ends="open"), ValueError, "ends"),
        (lambda: c2.explore_kochanek_bartels(q=1), TypeError, "no parameter 'q'"),
        (lambda: c2.explore_bspline_basis(degree=7), ValueError, "degree"),
        (lambda: c2.explore_bspline_basis(knots=[1, 0, 0, 0, 0]), ValueError, "knots"),
        (lambda: c2.explore_knot_multiplicity(c2.CONTROL[:5]), ValueError, "control_points"),
        (lambda: c2.explore_knot_multiplicity(multiplicity=4), ValueError, "multiplicity"),
        (lambda: c2.explore_knot_multiplicity(ends="closed"), ValueError, "ends"),
        (lambda: c2.explore_rational_arc(theta=3.5), ValueError, "theta"),
        (lambda: c2.explore_rational_arc(theta="wide"), TypeError, "theta"),
        (lambda: c2.explore_rational_arc(weight=-1.0), ValueError, "weight"),
        (lambda: c2.explore_rational_arc(weight=1e3), ValueError, "weight"),
        (lambda: c2.explore_rational_arc(weight=None), TypeError, "weight"),
    ],
)
def test_bad_arguments_name_themselves(call, error, name):
    with pytest.raises(error, match=name):
        call()


LESSON_DEFAULTS = {
    "trilemma": c2.explore_trilemma,
    "system": c2.explore_spline_system,
    "ends": c2.explore_end_conditions,
    "de Boor": c2.explore_de_boor,
    "basis": c2.explore_bspline_basis,
    "multiplicity": c2.explore_knot_multiplicity,
    "to Bézier": c2.explore_bspline_to_bezier,
    "Kochanek-Bartels": c2.explore_kochanek_bartels,
    "rational arc": c2.explore_rational_arc,
}


@pytest.mark.parametrize("name", sorted(LESSON_DEFAULTS))
@pytest.mark.parametrize("style", ["notebook", "projector"])
def test_every_figure_builds_with_the_lesson_defaults(name, style):
    from splinelab import widgets

    figure = LESSON_DEFAULTS[name](style=style)
    assert figure.status == ""
    assert figure.widget.look == style
    assert figure._repr_mimebundle_()["image/png"].startswith("iVBOR")  # a PNG
    assert getattr(widgets, type(figure).__name__) is type(figure)
    assert LESSON_DEFAULTS[name].__name__ in widgets.__all__
    for value in figure.all_readouts.values():  # as a person reads them: no 1e-15
        if isinstance(value, str):
            assert "e-1" not in value, value


def test_the_lesson_module_uses_no_private_name_of_the_base():
    import inspect
    import re

    from splinelab.widgets.live._figure import LiveFigure

    base = set(re.findall(r"self\.(_\w+)", inspect.getsource(LiveFigure)))
    live = [
        c
        for c in vars(c2).values()
        if isinstance(c, type) and issubclass(c, LiveFigure) and c.__module__ == c2.__name__
    ]
    assert len(live) >= 6
    used = {name for c in live for name in re.findall(r"self\.(_\w+)", inspect.getsource(c))}
    assert not used & base, sorted(used & base)


def test_the_page_names_the_cascade_points_as_the_kernel_does():
    """``text_by`` labels (the names of de Boor's points change with the span of t): the
    page's ``labelTexts`` (scene.js, under Node.js) picks the kernel's ``label_texts``."""
    import shutil
    import subprocess
    import tempfile
    from pathlib import Path

    from live_helpers import SCENE_JS, node

    figure = c2.explore_de_boor(random_points(9), degree=3)
    layer = next(x for x in figure.current_scene["layers"] if x["name"] == "cascade labels")
    ts = [0.0, 0.1, 0.16, 1 / 6, 0.3, 0.4, 0.6, 0.75, 0.9, 0.99, 1.0]
    folder = Path(tempfile.mkdtemp(prefix="splinelab-labels-"))
    module = folder / "scene.mjs"
    shutil.copy(SCENE_JS, module)
    script = (
        "import(require('url').pathToFileURL(process.argv[1]).href).then((s) => "
        "process.stdout.write(JSON.stringify(JSON.parse(process.argv[2]).map((t) => "
        "s.labelTexts(JSON.parse(process.argv[3]), {t})))))"
    )
    result = subprocess.run(
        [node(), "-e", script, str(module), json.dumps(ts), json.dumps(layer["text_by"])],
        capture_output=True, text=True, timeout=60, check=True,
    )  # fmt: skip
    shutil.rmtree(folder, ignore_errors=True)
    page = json.loads(result.stdout)
    kernel = [label_texts(layer, {**figure.params, "t": t}) for t in ts]
    assert page == kernel
    assert len({tuple(names) for names in kernel}) == 6  # every span of the curve


@pytest.mark.parametrize("theta", [0.1, 1.0, math.pi / 2, 2.8])
def test_the_page_draws_the_arc_at_any_theta_and_weight_as_the_core(theta):
    """θ and w are the page's: its rational_arc (scene.js, under Node.js) draws the
    kernel's, which is the core's RationalBezierCurve, in every weight mode."""
    figure = c2.explore_rational_arc(theta=theta, weight=0.3)
    assert {"theta", "log_weight"} <= set(figure.page_parameters)
    cases = []
    for end in (c2.CIRCLE, "slider", "0", "∞"):
        state = c2.explore_rational_arc(theta=theta, weight=0.3)
        state.set(weight_end=end)
        cases.append((state, None))
        if end != "∞":
            w = state.weight(state.params)
            core = RationalBezierCurve(c2.arc_points(theta), [1.0, w, 1.0])
            assert close(state.layer("curve"), core(np.linspace(0.0, 1.0, 513)))
            assert close(state.layer("c(1/2)"), core(0.5)[None])
    assert_page_draws_the_kernels(cases)
    circle = cases[0][0].layer("curve")
    assert np.abs(np.hypot(*circle.T) - 1.0).max() < 1e-14
