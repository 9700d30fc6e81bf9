"""Lesson 06's explorers draw what the core computes: after .set, .move_point and
synthesized drags (in any panel of the trilemma), their readouts agree with the core and
with scipy; bad arguments name themselves."""

import math
import re

import matplotlib
import numpy as np
import pytest
import scipy.interpolate
from explorer_helpers import assert_artists_finite, drag, send_mouse, texts_cut_off

import splinelab as sl
from splinelab import plotting, widgets
from splinelab.widgets import (
    explore_bspline_basis,
    explore_bspline_to_bezier,
    explore_de_boor,
    explore_end_conditions,
    explore_knot_multiplicity,
    explore_kochanek_bartels,
    explore_rational_arc,
    explore_spline_system,
    explore_trilemma,
)
from splinelab.widgets._html import readout_name_html
from splinelab.widgets.lessons_c2 import (
    CONTROL,
    TRILEMMA,
    WAVE,
    chord_tangents,
    multiplicity_knots,
    trilemma_curves,
)

FACTORIES = {
    "trilemma": explore_trilemma,
    "spline system": explore_spline_system,
    "end conditions": explore_end_conditions,
    "de Boor": explore_de_boor,
    "basis": explore_bspline_basis,
    "knot multiplicity": explore_knot_multiplicity,
    "to Bézier": explore_bspline_to_bezier,
    "Kochanek-Bartels": explore_kochanek_bartels,
    "rational arc": explore_rational_arc,
}


def line_data(line):
    return np.asarray(line.get_xydata(), dtype=float)


def all_line_data(figure):
    return [line_data(line).copy() for ax in figure.axes for line in ax.lines]


# ----------------------------------------------------------------------- every explorer
@pytest.mark.parametrize("name", FACTORIES)
@pytest.mark.parametrize("style", ["notebook", "projector"])
def test_every_explorer_builds_with_lesson_defaults_and_cuts_no_text(name, style):
    e = FACTORIES[name](mode="agg", style=style)
    assert e.status == ""
    assert_artists_finite(e.figure)
    assert texts_cut_off(e.figure) == []
    assert e.to_png().startswith(b"\x89PNG")
    width, height = e.figure.get_size_inches() * e.figure.dpi
    assert width <= 1000  # a laptop's window, with controls and readouts
    assert height <= 620
    assert FACTORIES[name].__name__ in widgets.__all__
    assert "lessons_c2" in widgets.__doc__


@pytest.mark.parametrize("name", FACTORIES)
def test_every_explorer_builds_on_the_ipympl_canvas(name):
    backend = matplotlib.get_backend()
    try:
        from ipympl.backend_nbagg import Canvas  # importing it switches the backend

        e = FACTORIES[name](mode="widget")
        assert isinstance(e.figure.canvas, Canvas)
        e.canvas.draw()
        e.close()
    finally:
        matplotlib.use(backend)  # the other test modules expect Agg


# ----------------------------------------------------------------------- 1. trilemma
def moved_shares(e) -> dict:
    """Each curve's share of samples moved in the last drag, as its readout shows (None
    before any drag)."""
    shares = (e.readouts[f"{name}: share moved"] for name, _ in TRILEMMA)
    return {
        name: (None if isinstance(v, str) else v)
        for (name, _), v in zip(TRILEMMA, shares, strict=True)
    }


def test_trilemma_draws_the_three_curves_of_the_core():
    e = explore_trilemma(mode="agg")
    t = trilemma_curves(e.points)  # Catmull-Rom, natural, uniform B-spline
    assert isinstance(t[1], sl.CubicSpline)
    assert isinstance(t[2], sl.BSpline)
    for i, curve in enumerate(t):
        (line,) = e.drawings[f"curve {i}"].items
        np.testing.assert_allclose(line_data(line), plotting.sample_curve(curve, 256)[1])
    # the B-spline is the uniform cubic with these control points: scipy agrees
    knots = sl.bspline_knots(len(WAVE), 3, "uniform")
    oracle = scipy.interpolate.BSpline(knots, WAVE, 3)
    u = np.linspace(knots[3], knots[len(WAVE)], 50)
    np.testing.assert_allclose(t[2]((u - u[0]) / (u[-1] - u[0])), oracle(u), atol=1e-12)
    assert moved_shares(e) == dict.fromkeys(moved_shares(e))  # no drag yet
    assert "1e-09 of the figure's size" in e.readouts["share moved counts"]


@pytest.mark.parametrize("panel", [0, 1, 2])
def test_a_drag_in_any_panel_moves_the_point_in_all_three(panel):
    e = explore_trilemma(mode="agg")
    ax = e.figure.axes[panel]
    start, target = e.points[4], e.points[4] + [0.3, 0.8]
    before = all_line_data(e.figure)

    def pixels(xy):
        return ax.transData.transform(xy)

    send_mouse(e, "button_press_event", pixels(start), pixels=True)
    for s in (0.5, 1.0):
        send_mouse(e, "motion_notify_event", pixels(start + (target - start) * s), pixels=True)
    send_mouse(e, "button_release_event", pixels(target), pixels=True)
    np.testing.assert_allclose(e.points[4], target, atol=1e-9)
    for i in range(3):
        np.testing.assert_allclose(e.drawings[f"points {i}"].markers.get_xydata(), e.points)
    assert any(not np.array_equal(a, b) for a, b in zip(before, all_line_data(e.figure)))
    shares = moved_shares(e)
    assert shares["uniform cubic B-spline"] < shares["natural cubic spline"]
    assert shares["Catmull-Rom"] < shares["natural cubic spline"]


def test_trilemma_moved_share_counts_the_samples_that_moved_in_the_whole_drag():
    e = explore_trilemma(mode="agg")
    curves_before = trilemma_curves(e.points)
    drag(e, 4, e.points[4] + [0.0, 1.0], steps=4)
    size = np.hypot(
        *np.ptp(
            plotting.extent_of(
                e.points, *(plotting.sample_curve(c, 256)[1] for c in trilemma_curves(e.points))
            ),
            axis=0,
        )
    )
    for (name, share), old, new in zip(
        moved_shares(e).items(), curves_before, trilemma_curves(e.points), strict=True
    ):
        a, b = plotting.sample_curve(old, 256)[1], plotting.sample_curve(new, 256)[1]
        expected = float((np.hypot(*(a - b).T) > 1e-9 * size).mean())
        assert share == pytest.approx(expected), name
    # a natural spline is global: all of it moves but the points it passes through (the
    # samples at the other eight points stay); the local curves move a part
    samples = len(
        plotting.sample_curve(trilemma_curves(e.points)[1], 256)[1]
    )  # 8 segments × 32 + 1
    assert moved_shares(e)["natural cubic spline"] == pytest.approx(1 - 8 / samples)
    assert 0.0 < moved_shares(e)["uniform cubic B-spline"] < 1.0
    # a toggle keeps the last drag's shares; the next drag starts afresh
    shares = moved_shares(e)
    e.set(comb=False)
    assert moved_shares(e) == shares
    assert not e.drawings["comb 0"].items[0].get_visible()
    drag(e, 0, e.points[0] + [0.0, 0.5])
    assert moved_shares(e)["uniform cubic B-spline"] < shares["uniform cubic B-spline"]


def test_trilemma_combs_share_one_scale():
    e = explore_trilemma(mode="agg")
    lengths = []
    t = np.linspace(0, 1, 121)
    for i, curve in enumerate(trilemma_curves(e.points)):
        teeth = np.array(e.drawings[f"comb {i}"].items[0].get_segments())
        length = np.hypot(*(teeth[:, 1] - teeth[:, 0]).T)
        kappa = np.abs(sl.curvature(curve, t))
        # at a join the curvature of a C¹ curve jumps: which side is taken is a convention
        joins = np.isclose(t[:, None], curve.breakpoints[None, :], atol=1e-12).any(axis=1)
        straight = kappa <= 1e-9 * kappa.max()  # an inflection: the ratio is rounding
        lengths.append((length / np.where(straight, np.nan, kappa))[~joins])
    ratios = np.concatenate(lengths)
    ratios = ratios[np.isfinite(ratios)]
    np.testing.assert_allclose(ratios, ratios[0], rtol=1e-6)


# ----------------------------------------------------------------------- 2. the system
def html_numbers(html, attribute):
    return {
        tuple(int(x) for x in key.split(",")): float(value)
        for key, value in re.findall(rf'data-{attribute}="([\d,]+)">([^<]+)<', html)
    }


@pytest.mark.parametrize("ends", ["natural", "clamped", "not-a-knot", "closed"])
def test_the_system_table_is_cubic_splines_system(ends):
    e = explore_spline_system(ends=ends, mode="agg")
    points = e.points
    if ends == "closed":
        spline = sl.CubicSpline(points, closed=True)
    elif ends == "clamped":
        spline = sl.CubicSpline(points, "clamped", chord_tangents(points))
    else:
        spline = sl.CubicSpline(points, ends)
    system = spline.system()
    np.testing.assert_allclose(e.frame.data["matrix"], system.matrix())
    np.testing.assert_allclose(e.frame.data["rhs"], system.rhs)
    html = e.system.value
    entries = html_numbers(html, "entry")
    matrix = system.matrix()
    assert len(entries) == matrix.size
    for (i, j), value in entries.items():
        assert value == pytest.approx(matrix[i, j], rel=1e-3)
    for (i, c), value in html_numbers(html, "rhs").items():
        assert value == pytest.approx(system.rhs[i, c], rel=1e-3, abs=1e-9)
    highlighted = re.findall(r'<tr style="background[^"]*" data-row="(\d+)"', html)
    if ends == "closed":
        assert highlighted == []
        assert "cyclic" in html
        assert matrix[0, -1] == 1.0
        assert matrix[-1, 0] == 1.0
    else:
        assert highlighted == ["0", str(len(points) - 1)]
        assert readout_name_html(system.first_row) in html
    assert e.system in e.widget.children[1].children  # beside the figure


def test_the_system_follows_a_drag_and_the_ends_choice():
    e = explore_spline_system(mode="agg")
    old = e.system.value
    drag(e, 2, e.points[2] + [0.0, 1.0])
    assert e.system.value != old
    np.testing.assert_allclose(e.frame.data["rhs"], sl.CubicSpline(e.points).system().rhs)
    e.controls["ends"].value = "closed"
    assert e.curve.closed
    assert "cyclic" in e.system.value
    # the drawn tangents are the solution of the system
    np.testing.assert_allclose(
        np.c_[e.drawings["tangents"].quiver.U, e.drawings["tangents"].quiver.V] * 3,
        e.curve.system().solve(),
    )


# ----------------------------------------------------------------------- 3. end conditions
def test_end_conditions_readouts_hold_what_each_condition_says():
    e = explore_end_conditions(mode="agg")
    r = e.readouts
    scale = np.abs(e.points).max()
    np.testing.assert_allclose(r["natural: c''(0), c''(1)"], 0.0, atol=1e-12 * scale * 25)
    np.testing.assert_allclose(r["clamped: c'(0), c'(1)"], r["clamped: given T_0, T_1"])
    np.testing.assert_allclose(
        r["not-a-knot: jump of c''' at P_1, P_n-2 (per u)"], 0.0, atol=1e-10 * scale
    )
    np.testing.assert_allclose(r["closed: c''(1) - c''(0)"], 0.0, atol=1e-10 * scale)
    # scipy's CubicSpline as the oracle for the natural and not-a-knot curves (t uniform)
    t = np.linspace(0, 1, len(e.points))
    grid = np.linspace(0, 1, 50)
    for name, bc in (("natural", "natural"), ("not_a_knot", "not-a-knot")):
        oracle = scipy.interpolate.CubicSpline(t, e.points, bc_type=bc)
        samples = line_data(e.drawings[name].items[0])
        np.testing.assert_allclose(
            samples[::1],
            plotting.sample_curve(sl.CubicSpline(e.points, bc.replace("_", "-")), 256)[1],
        )
        np.testing.assert_allclose(sl.CubicSpline(e.points, bc)(grid), oracle(grid), atol=1e-12)


def test_end_conditions_toggles_and_tangent_slider():
    e = explore_end_conditions(mode="agg")
    e.controls["closed"].value = False
    assert not e.drawings["closed"].items[0].get_visible()
    assert e.drawings["natural"].items[0].get_visible()
    before = line_data(e.drawings["clamped"].items[0]).copy()
    e.set(tangent=2.0)
    np.testing.assert_allclose(
        e.readouts["clamped: given T_0, T_1"], 2.0 * chord_tangents(e.points)
    )
    assert not np.allclose(line_data(e.drawings["clamped"].items[0]), before)
    np.testing.assert_allclose(
        line_data(e.drawings["natural"].items[0]),
        plotting.sample_curve(sl.CubicSpline(e.points), 256)[1],
    )
    e.set(clamped=False)
    assert not e.drawings["tangents"].quiver.get_visible()


# ----------------------------------------------------------------------- 4. de Boor
def test_de_boor_draws_the_levels_of_the_core_and_plays_t():
    e = explore_de_boor(t=0.3, mode="agg")
    spline = sl.BSpline(CONTROL)
    levels = sl.de_boor(CONTROL, 0.3)
    for line, level in zip(e.drawings["levels"].lines, levels[1:-1], strict=True):
        np.testing.assert_allclose(line_data(line), level)
    np.testing.assert_allclose(e.drawings["levels"].point.get_xydata(), levels[-1])
    j = spline.span(0.3)
    assert e.readouts["knot span j"] == j
    assert e.readouts["control points acting"] == f"P_{j - 3} … P_{j}"
    np.testing.assert_allclose(e.readouts["c(t) (de Boor)"], spline(0.3), atol=1e-14)
    oracle = scipy.interpolate.BSpline(spline.knots, CONTROL, 3)
    np.testing.assert_allclose(e.readouts["c(t) (de Boor)"], oracle(0.3), atol=1e-12)
    np.testing.assert_allclose(line_data(e.drawings["active"].items[0]), CONTROL[j - 3 : j + 1])
    e.figure.canvas.draw()  # labels are placed at draw time
    shown = [t.get_text() for t in e.drawings["labels"].texts if t.get_visible()]
    assert "$c(t)$" in shown
    assert "$P_{0}$" in shown
    assert e.play in e.widget.children[0].children
    e.play.value = 800  # Play drives t
    assert e.params["t"] == pytest.approx(0.8)
    np.testing.assert_allclose(e.drawings["levels"].point.get_xydata(), [spline(0.8)])


def test_de_boor_with_knots_and_degree():
    knots = [0, 0, 0, 0.2, 0.7, 1, 1, 1]
    points = CONTROL[:5]
    e = explore_de_boor(points, degree=2, knots=knots, t=0.5, mode="agg")
    assert not e.editable
    oracle = scipy.interpolate.BSpline(np.array(knots, float), points, 2)
    np.testing.assert_allclose(e.readouts["c(t) (de Boor)"], oracle(0.5), atol=1e-12)
    assert len(e.drawings["levels"].lines) == 1
    drag(e, 2, points[2] + [0.5, 0.5])
    assert e.points.shape == (5, 2)
    np.testing.assert_allclose(
        e.readouts["c(t) (the curve)"],
        scipy.interpolate.BSpline(np.array(knots, float), e.points, 2)(0.5),
        atol=1e-12,
    )


# ----------------------------------------------------------------------- 5. the basis
@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
def test_basis_agrees_with_scipy_and_sums_to_one(degree):
    e = explore_bspline_basis(degree=3, t=0.37, mode="agg")
    e.controls["degree"].value = degree
    knots = sl.bspline_knots(4 + degree, degree)
    n = len(knots) - degree - 1
    u = e.readouts["u"]
    oracle = np.array(
        [
            scipy.interpolate.BSpline.basis_element(knots[i : i + degree + 2], extrapolate=False)(u)
            for i in range(n)
        ]
    )
    oracle = np.nan_to_num(oracle)
    np.testing.assert_allclose(e.frame.data["at"], oracle, atol=1e-14)
    assert e.readouts["Σ_i N_i,p(u)"] == pytest.approx(1.0, abs=1e-14)
    nonzero = [int(i) for i in e.readouts["non-zero at u: i ="].split(", ")]
    assert nonzero == list(np.flatnonzero(oracle > 0))
    assert len(nonzero) == degree + 1
    visible = [line for line in e.lines if line.get_visible()]
    assert len(visible) == n
    for i, line in enumerate(visible):  # the same colour for N_i at every degree
        assert matplotlib.colors.to_hex(line.get_color()) == matplotlib.colors.to_hex(
            widgets.lessons_c2.index_color(i)
        )
        x, y = line.get_xdata(), line.get_ydata()
        np.testing.assert_allclose(y, sl.bspline_basis(knots, degree, x)[:, i], atol=1e-14)
    legend = e.figure.axes[0].get_legend()
    assert [t.get_text() for t in legend.get_texts()] == [f"$N_{{{i},{degree}}}$" for i in range(n)]


def test_basis_cursor_plays_and_knots_are_fixed():
    e = explore_bspline_basis(mode="agg")
    e.play.value = 500
    assert e.readouts["u"] == pytest.approx(0.5)
    np.testing.assert_allclose(line_data(e.drawings["cursor"].items[0])[:, 0], 0.5)
    send_mouse(e, "button_press_event", e.points[3])
    assert "knots" in e.status
    custom = explore_bspline_basis(degree=2, knots=[0, 0, 0, 0.3, 0.3, 0.8, 1, 1, 1], mode="agg")
    assert custom.frame.data["at"].shape == (6,)
    custom.set(degree=5)  # too few knots for degree 5: said, and the last state kept
    assert custom.error is not None
    assert custom.params["degree"] == 2


# ----------------------------------------------------------------------- 6. multiplicity
def test_knot_multiplicity_makes_a_corner_at_a_control_point():
    e = explore_knot_multiplicity(mode="agg")
    assert e.readouts["c(u*) is a control point"] == "no"
    np.testing.assert_allclose(e.readouts["c(0) - P_0"], 0.0, atol=1e-14)  # clamped ends
    e.controls["multiplicity"].value = 3
    knots = multiplicity_knots(7, "clamped", 3)
    np.testing.assert_allclose(e.knots, knots)
    assert np.count_nonzero(knots == 0.5) == 3
    assert e.readouts["c(u*) is a control point"] == "yes, P_3"
    left = e.curve.derivative(0.5 - 1e-9)
    right = e.curve.derivative(0.5 + 1e-9)
    cosine = left @ right / np.linalg.norm(left) / np.linalg.norm(right)
    assert cosine < 0.99  # a corner
    oracle = scipy.interpolate.BSpline(knots, CONTROL, 3)
    np.testing.assert_allclose(
        e.curve(np.linspace(0, 1, 33)), oracle(np.linspace(0, 1, 33)), atol=1e-12
    )
    e.controls["ends"].value = "open"
    assert np.linalg.norm(e.readouts["c(0) - P_0"]) > 0.1  # open ends: near, not at
    assert e.readouts["continuity at u*"].startswith("C^0")


@pytest.mark.parametrize("ends", ["clamped", "open"])
@pytest.mark.parametrize("m", [1, 2, 3])
def test_knot_marks_sit_on_the_curve_at_the_distinct_knots(ends, m):
    e = explore_knot_multiplicity(ends=ends, multiplicity=m, mode="agg")
    marks = line_data(e.drawings["knots"].items[0])
    low, high = e.curve.domain
    distinct = np.unique(e.knots[3 : len(e.points) + 1])
    np.testing.assert_allclose(marks, e.curve((distinct - low) / (high - low)), atol=1e-12)
    assert e.readouts["multiplicity m"] == m


# ----------------------------------------------------------------------- 7. Bézier form
def test_bspline_to_bezier_draws_to_bezier_at_thirds():
    e = explore_bspline_to_bezier(mode="agg")
    spline = sl.BSpline(CONTROL, 3, sl.bspline_knots(len(CONTROL), 3, "uniform"))
    q = spline.to_bezier()
    np.testing.assert_allclose(e.drawings["polygons"].items[0].get_segments(), q)
    np.testing.assert_allclose(e.drawings["inner"].items[0].get_offsets(), q[:, 1:3].reshape(-1, 2))
    assert e.readouts["max |to_bezier - thirds rule|"] < 1e-12
    assert e.readouts["max |Bézier segments - B-spline|"] < 1e-12
    colors = e.drawings["pieces"].items[0].get_colors()
    assert len({tuple(c) for c in colors}) == len(q)  # each segment its own colour
    drag(e, 3, CONTROL[3] + [0.0, 1.0])
    assert len(e.drawings["pieces"].items[0].get_segments()) == len(q)
    e.add_point((8.5, 0.0))
    assert len(e.drawings["pieces"].items[0].get_segments()) == len(q) + 1


# ----------------------------------------------------------------------- 8. Kochanek-Bartels
def test_kochanek_bartels_tangents_and_conventions():
    e = explore_kochanek_bartels(mode="agg")
    assert e.readouts["k of lesson 04: (1 − T)/2"] == 0.5
    assert e.readouts["max |KB - CardinalSpline(k)|"] < 1e-12
    assert "Catmull-Rom" in e.readouts["conventions"]
    assert "test_tension_alone_is_the_cardinal_spline" in e.readouts["conventions"]
    e.set(tension=0.4)
    assert e.readouts["k of lesson 04: (1 − T)/2"] == pytest.approx(0.3)
    cardinal = sl.CardinalSpline(e.points, 0.3)
    grid = np.linspace(0, 1, 40)
    np.testing.assert_allclose(e.curve(grid), cardinal(grid), atol=1e-12)
    assert e.readouts["inner joins C¹"].startswith("yes")
    e.set(continuity=0.5)
    assert e.readouts["k of lesson 04: (1 − T)/2"].startswith("none")
    assert e.readouts["inner joins C¹"].startswith("no")
    spline = sl.KochanekBartels(e.points, 0.4, 0.5, 0.0)
    quiver = e.drawings["outgoing"].quiver
    np.testing.assert_allclose(np.c_[quiver.U, quiver.V] * 3, spline.outgoing_tangents)
    quiver = e.drawings["incoming"].quiver
    np.testing.assert_allclose(np.c_[quiver.U, quiver.V] * 3, spline.incoming_tangents)
    np.testing.assert_allclose(quiver.get_offsets() + np.c_[quiver.U, quiver.V], spline.knots)
    e.catmull_rom_button.click()
    assert (e.params["tension"], e.params["continuity"], e.params["bias"]) == (0, 0, 0)


def test_the_strain_k_of_the_c2_families_is_clear():
    points = WAVE[:6]
    assert sl.KochanekBartels(points, tension=0.2).k == pytest.approx(0.4)
    assert sl.KochanekBartels(points).k == sl.catmull_rom(points).k == 0.5
    with pytest.raises(AttributeError, match="continuity = bias = 0"):
        _ = sl.KochanekBartels(points, bias=0.1).k
    with pytest.raises(AttributeError, match="differs from point to point"):
        _ = sl.KochanekBartels(points, tension=np.linspace(0, 0.5, 6)).k
    with pytest.raises(AttributeError, match=r"has no attribute .k."):
        _ = sl.CubicSpline(points).k
    assert not hasattr(sl.CubicSpline(points), "k")


# ----------------------------------------------------------------------- 9. rational arc
@pytest.mark.parametrize("theta", [0.3, math.pi / 2, 2.5])
def test_rational_arc_is_the_circle_only_at_cos_half_theta(theta):
    e = explore_rational_arc(theta=theta, mode="agg")
    w = math.cos(theta / 2)
    assert e.readouts["cos(θ/2)"] == pytest.approx(w)
    e.circle_button.click()
    assert e.readouts["w"] == pytest.approx(w, rel=1e-14)
    assert e.readouts["max radial error | |c(t)| − 1 |"] < 1e-12
    assert "circle" in e.readouts["the curve is"]
    samples = line_data(e.drawings["curve"].items[0])
    np.testing.assert_allclose(np.hypot(*samples.T), 1.0, atol=1e-12)
    np.testing.assert_allclose(
        e.points[[0, 2]],
        [[math.cos(theta / 2), -math.sin(theta / 2)], [math.cos(theta / 2), math.sin(theta / 2)]],
    )
    arc = sl.circular_arc(theta, start=-theta / 2)
    np.testing.assert_allclose(e.points, arc.control_points, atol=1e-12)
    for other in (w * 0.8, w * 1.25, 1.0, 50.0):
        e.set(log_weight=math.log10(other))
        assert e.readouts["max radial error | |c(t)| − 1 |"] > 1e-6
    e.set(weight_end="0")  # the chord
    assert e.readouts["w"] == 0.0
    samples = line_data(e.drawings["curve"].items[0])
    np.testing.assert_allclose(samples[:, 0], math.cos(theta / 2), atol=1e-12)
    e.set(weight_end="∞")  # the control polygon
    assert math.isinf(e.readouts["w"])
    assert e.readouts["max radial error | |c(t)| − 1 |"] == pytest.approx(1 / w - 1)
    np.testing.assert_allclose(e.drawings["shoulder"].marker.get_xydata(), [e.points[1]])
    assert_artists_finite(e.figure)


def test_rational_arc_theta_moves_the_points_and_they_are_fixed():
    e = explore_rational_arc(weight=math.inf, mode="agg")
    assert e.params["weight_end"] == "∞"
    e.set(theta=1.0)
    np.testing.assert_allclose(e.points[1], [1 / math.cos(0.5), 0.0])
    before = e.points
    send_mouse(e, "button_press_event", before[1])
    send_mouse(e, "motion_notify_event", before[1] + 0.3)
    send_mouse(e, "button_release_event", before[1] + 0.3)
    np.testing.assert_array_equal(e.points, before)
    assert "follow θ" in e.status
    assert explore_rational_arc(weight=0, mode="agg").readouts["w"] == 0.0


# ----------------------------------------------------------------------- bad arguments
@pytest.mark.parametrize(
    ("call", "error", "name"),
    [
        (lambda: explore_trilemma([[0, 0], [1, 1]]), ValueError, "points"),
        (lambda: explore_trilemma(np.zeros((6, 3))), ValueError, "points"),
        (lambda: explore_trilemma(comb="yes"), TypeError, "comb"),
        (lambda: explore_spline_system(ends="periodic"), ValueError, "ends"),
        (lambda: explore_end_conditions(tangent=5.0), ValueError, "tangent"),
        (lambda: explore_de_boor([[0, 0], [1, 1]]), ValueError, "control_points"),
        (lambda: explore_de_boor(degree=2.5), TypeError, "degree"),
        (lambda: explore_de_boor(degree=0), ValueError, "degree"),
        (lambda: explore_de_boor(knots=[0, 1, 0.5]), ValueError, "knots"),
        (lambda: explore_de_boor(t=1.5), ValueError, "t"),
        (lambda: explore_bspline_basis(degree=7), ValueError, "degree"),
        (lambda: explore_bspline_basis(knots=[1, 0, 0, 0, 0]), ValueError, "knots"),
        (lambda: explore_knot_multiplicity(CONTROL[:5]), ValueError, "control_points"),
        (lambda: explore_knot_multiplicity(multiplicity=4), ValueError, "multiplicity"),
        (lambda: explore_knot_multiplicity(ends="closed"), ValueError, "ends"),
        (lambda: explore_bspline_to_bezier("abc"), (ValueError, TypeError), "control_points"),
        (lambda: explore_kochanek_bartels(tension=2.0), ValueError, "tension"),
        (lambda: explore_kochanek_bartels(ends="open"), ValueError, "ends"),
        (lambda: explore_rational_arc(theta=3.5), ValueError, "theta"),
        (lambda: explore_rational_arc(theta="wide"), TypeError, "theta"),
        (lambda: explore_rational_arc(weight=-1.0), ValueError, "weight"),
        (lambda: explore_rational_arc(weight=1e3), ValueError, "weight"),
        (lambda: explore_rational_arc(weight=None), TypeError, "weight"),
    ],
)
def test_bad_arguments_name_themselves(call, error, name):
    with pytest.raises(error, match=name):
        call()


def test_degenerate_drags_end_in_the_status_line():
    e = explore_trilemma(mode="agg")
    for i in range(len(e.points)):  # every point onto one: no NaN reaches an artist
        e.move_point(i, (1.0, 1.0))
    assert_artists_finite(e.figure)
    e = explore_end_conditions(mode="agg")
    e.move_point(1, e.points[0])
    assert_artists_finite(e.figure)
    if e.error is not None:
        assert "last valid state" in e.status


def test_hovering_a_point_in_any_panel_lights_it_in_all_three():
    e = explore_trilemma(mode="agg")
    ax = e.figure.axes[2]
    send_mouse(e, "motion_notify_event", ax.transData.transform(e.points[3]), pixels=True)
    assert len(e._highlights) == 3
    for highlight in e._highlights:
        assert highlight.get_visible()
        np.testing.assert_allclose(highlight.get_xydata(), [e.points[3]])
    send_mouse(e, "motion_notify_event", (1.0, 1.0), pixels=True)  # outside every panel
    assert not any(h.get_visible() for h in e._highlights)
    # a click on empty space in the third panel adds a point there, in all three
    where = e.points[3] + [0.0, 2.5]
    send_mouse(e, "button_press_event", ax.transData.transform(where), pixels=True)
    assert not e.dragging
    assert len(e.points) == len(WAVE) + 1
    assert np.isclose(e.points, where).all(axis=1).any()
