"""Lesson 05's live figures: rollercoaster, joins, camera, parametrizations.

What the page draws is the kernel's (``scene.js`` under Node.js against ``_scene.py`` at
random states), and what the kernel draws is the core's, checked against values computed
here independently (scipy's quadrature for lengths, ``sl.continuity``, ``sl.unit_tangent``,
the speeds of ``derivative``).
"""

from __future__ import annotations

import inspect
import re

import numpy as np
import pytest
from conftest import examples, point_sets
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from live_helpers import assert_page_draws_the_kernels, close
from scipy.integrate import quad

import splinelab as sl
from splinelab.widgets import (
    CameraExplorer,
    explore_camera,
    explore_joins,
    explore_parametrization,
    explore_rollercoaster,
)
from splinelab.widgets import lessons_applications as la
from splinelab.widgets.live import evaluate_scene

ANGLE = np.linspace(0, 2 * np.pi, 12, endpoint=False)
TRACK = np.column_stack([4 * np.cos(ANGLE), 2.5 * np.sin(ANGLE) + 0.6 * np.sin(3 * ANGLE)])
LOPSIDED = np.array([[0.0, 0.0], [4.0, 0.0], [4.3, 0.4], [4.0, 3.0], [0.5, 2.5], [-1.0, 1.2]])
SHARP = np.array([[2.4, -1.0], [2.7, 2.4], [2.8, 2.8], [-1.1, 2.6]])
LESSON_SHARP = np.array([[2.4, -1.0], [2.7, 2.4], [2.9, 2.8], [-1.1, 2.1]])
LESSON_POINTS = np.array([[0, 0], [1, 3], [1.3, 3], [2.5, 0], [4, 1]], float)
#: times on the Play's steps (the tabulated carts and camera sit exactly there)
TIMES = (0.0, 0.13, 0.5, 0.872, 1.0)


def length(curve, start=0.0, stop=1.0) -> float:
    """The arc length by scipy's adaptive quadrature, segment by segment."""
    n = curve.n_segments
    edges = np.clip(np.arange(n + 1) / n, start, stop)
    speed = lambda t: float(np.linalg.norm(curve.derivative(t)))
    return sum(quad(speed, a, b, limit=200, epsabs=1e-13)[0] for a, b in zip(edges, edges[1:]))


def random_track(rng, n=None) -> np.ndarray:
    n = int(rng.integers(4, 13)) if n is None else n
    angle = np.sort(rng.uniform(0, 2 * np.pi, n))
    radius = rng.uniform(2.0, 5.0, n)
    return np.column_stack([radius * np.cos(angle), radius * np.sin(angle)]) * rng.choice(
        [1e-2, 1.0, 30.0]
    )


# --------------------------------------------------------------------------- page = kernel
FACTORIES = {
    "rollercoaster": lambda p, rng: explore_rollercoaster(
        p,
        time=float(rng.uniform(0, 1)),
        alpha=float(rng.choice([0.0, 0.05, 0.5, 1.0, round(rng.uniform(0, 1), 2)])),
        comb=bool(rng.random() < 0.5),
    ),
    "joins": lambda p, rng: explore_joins(
        p, family=str(rng.choice(la.FAMILIES)), comb=bool(rng.random() < 0.5)
    ),
    "camera": lambda p, rng: explore_camera(
        p,
        t=float(rng.uniform(0, 1)),
        look=str(rng.choice(la.LOOKS)),
        fov=float(rng.choice([20.0, 70.0, 160.0])),
        constant_speed=bool(rng.random() < 0.5),
        camera_view=bool(rng.random() < 0.7),
    ),
    "parametrization": lambda p, rng: explore_parametrization(
        p[: int(rng.integers(4, 9))],
        alpha=float(rng.choice([0.0, 0.1, 0.5, 0.85, 1.0])),
        ends=str(rng.choice(["control", "reflect"])),
    ),
}


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_the_page_draws_what_the_kernel_computes(name):
    rng = np.random.default_rng(abs(hash(name)) % 2**32)
    figures = [FACTORIES[name](random_track(rng), rng) for _ in range(10)]
    assert_page_draws_the_kernels([(f, None) for f in figures])
    assert [f.status for f in figures] == [""] * len(figures)


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_every_figure_keeps_its_saved_state_small(name):
    import json

    rng = np.random.default_rng(7)
    figure = FACTORIES[name](random_track(rng, 24), rng)
    assert len(json.dumps(figure.current_scene)) < 100_000


# --------------------------------------------------------------------------- rollercoaster
@pytest.mark.parametrize("alpha", [0.0, 0.5, 1.0])
def test_the_track_and_the_carts_are_the_cores(alpha):
    coaster = explore_rollercoaster(LOPSIDED, alpha=alpha)
    curve = sl.catmull_rom(LOPSIDED, alpha=alpha, closed=True)
    assert close(coaster.layer("track"), curve.sample(la.PER_SEGMENT))
    L = length(curve)
    for time in TIMES:
        coaster.set(time=time)
        assert close(coaster.layer("cart at t = time"), curve(time)[None], size=4.0)
        # the constant-speed cart has covered time · L of the track (scipy, not the table)
        cart = coaster.layer("cart at constant speed")[0]
        u = coaster.all_readouts["t of the constant-speed cart"]
        assert close(cart, curve(u), 1e-12, size=4.0)
        assert length(curve, 0.0, u) == pytest.approx(time * L, rel=1e-9, abs=1e-12)
        dots = coaster.layer("speed dots")
        assert close(dots, [[time, np.linalg.norm(curve.derivative(time))], [time, L]], 1e-9)
        assert close(coaster.layer("cursor")[:, 0], [time, time])
        r = coaster.all_readouts
        assert r["track length L"] == pytest.approx(L, rel=1e-10)
        assert r["speed at constant speed, L"] == pytest.approx(L, rel=1e-10)
        assert r["speed at t = time, |c′(t)|"] == pytest.approx(
            np.linalg.norm(curve.derivative(time)), rel=1e-12
        )


def test_the_speed_panel_draws_the_core_speeds():
    coaster = explore_rollercoaster(TRACK, alpha=0.5)
    curve = sl.catmull_rom(TRACK, alpha=0.5, closed=True)
    speed = coaster.layer("speed at t = time")
    assert close(speed[:, 1], np.linalg.norm(curve.derivative(speed[:, 0]), axis=1))
    assert speed[0, 0] == 0.0
    assert speed[-1, 0] == 1.0
    scene = coaster.current_scene
    assert scene["panels"][1]["equal"] is False
    assert scene["panels"][1]["xlabel"] == "time (one lap = 1)"


def test_g2_break_markers_where_one_sided_curvatures_differ():
    for points in (TRACK, LOPSIDED):
        coaster = explore_rollercoaster(points)
        curve = sl.catmull_rom(points, closed=True)
        n = curve.n_segments
        left = np.array([sl.curvature(curve.segment(j - 1), 1.0) for j in range(n)])
        right = np.array([sl.curvature(curve.segment(j), 0.0) for j in range(n)])
        jumps = np.abs(left - right) > 1e-6 * np.maximum(np.abs(left), np.abs(right))
        assert close(coaster.layer("G2 breaks"), points[jumps])
        assert coaster.all_readouts["G² breaks"].startswith(f"{jumps.sum()} of {n} joins")
        levels = [sl.continuity(curve.segment(j - 1), curve.segment(j)) for j in range(n)]
        assert [c.geometric < 2 for c in levels] == list(jumps)


def test_symmetric_track_breaks_g2_at_four_joins():
    coaster = explore_rollercoaster(TRACK)
    assert coaster.all_readouts["G² breaks"] == "4 of 12 joins (P₂, P₄, P₈, P₁₀)"


def test_one_sided_curvatures_of_a_stop_are_undefined():
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [1.0, 1.0]])
    curve = sl.catmull_rom(points, closed=True)
    left, right, defined = la.one_sided_curvatures(curve)
    assert not defined[0]
    assert la.g2_breaks(left, right, defined, 1.0)[0]


def test_the_comb_is_the_cores_at_every_alpha():
    for alpha in (0.0, 0.5):
        coaster = explore_rollercoaster(TRACK, alpha=alpha, comb=True)
        curve = sl.catmull_rom(TRACK, alpha=alpha, closed=True)
        base, tips = sl.plotting.curvature_comb(curve, la.COMB_TEETH)
        assert close(coaster.layer("comb tips"), tips, 1e-9)
        assert close(coaster.layer("comb teeth")[::2], base, 1e-9)
        layers = {layer["name"]: layer for layer in coaster.current_scene["layers"]}
        assert layers["comb tips"]["when"] == "comb"


def test_play_and_the_knot_spacing_drive_the_page_and_the_g2_breaks_come_from_the_kernel():
    coaster = explore_rollercoaster(TRACK)
    assert set(coaster.page_parameters) == {"time", "alpha", "comb"}
    assert coaster.scene_parameters == ("alpha",)  # the kernel's layers follow α
    play = coaster.widget.controls[0]
    assert play["kind"] == "play"
    assert play["param"] == "time"
    assert 1000 / play["interval"] >= 50  # 60 frames per second
    alpha = next(c for c in coaster.widget.controls if c.get("name") == "alpha")
    assert alpha["page"]
    assert alpha["kernel_layers"]
    kernel = {layer["name"] for layer in coaster.current_scene["layers"] if layer.get("kernel")}
    assert kernel == {"G2 breaks"}


def page_sends(figure, points=None, **params):
    view = figure.widget
    with view.hold_trait_notifications():
        if points is not None:
            view.points = np.asarray(points, float).tolist()
        view.params = {**view.params, **params}
    view.revision = view.revision + 1


def test_a_drag_in_the_page_brings_the_kernels_new_arrays():
    coaster = explore_rollercoaster(LOPSIDED, time=0.5)
    moved = LOPSIDED.copy()
    moved[2] = [6.0, -1.0]
    page_sends(coaster, moved)
    assert close(coaster.points, moved)
    curve = sl.catmull_rom(moved, closed=True)
    table = sl.ArcLengthTable(curve)
    scene = coaster.widget.scene
    values = evaluate_scene(scene, moved, coaster.params)["layers"]
    assert close(
        values["cart at constant speed"]["at"], curve(table.parameter(0.5 * table.length))[None]
    )
    assert coaster.widget.computed == coaster.widget.revision


def test_clicking_inserts_on_the_closing_leg():
    coaster = explore_rollercoaster(LOPSIDED)
    coaster.add_point([-0.8, 0.5])  # on the leg from P_5 back to P_0
    assert coaster.points.shape[0] == 7
    assert close(coaster.points[6], [-0.8, 0.5])


def test_centripetal_track_refuses_coincident_points_in_the_status_line():
    coaster = explore_rollercoaster(LOPSIDED)
    coaster.move_point(1, LOPSIDED[0])
    coaster.set(alpha=0.5)
    assert "coincide" in coaster.status
    assert coaster.params["alpha"] == 0.0  # the last valid state


# --------------------------------------------------------------------------- joins
@pytest.mark.parametrize("family", la.FAMILIES)
def test_join_classes_are_the_cores(family):
    figure = explore_joins(LOPSIDED, family=family)
    curve = la.closed_curve(LOPSIDED, family)
    n = len(LOPSIDED)
    levels = [sl.continuity(curve.segment(j - 1), curve.segment(j)) for j in range(n)]
    assert figure.all_readouts["joins"] == n
    assert close(figure.layer("curve"), curve.sample(la.PER_SEGMENT))
    layers = {layer["name"]: layer for layer in figure.current_scene["layers"]}
    text = layers["join labels"]["text"]
    sup = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
    for j, level in enumerate(levels):
        assert (
            text[j]
            == f"C{str(level.parametric).translate(sup)} G{str(level.geometric).translate(sup)}"
        )
        assert (
            f"P{str(j).translate(str.maketrans('0123456789', '₀₁₂₃₄₅₆₇₈₉'))}"
            in (figure.all_readouts["classes"].split(str(level) + ":")[1].split(";")[0])
        )
    drawn = sum(len(figure.layer(name)) for name in layers if name.startswith("joins "))
    assert drawn == n
    weakest = min(levels, key=lambda c: (c.parametric, c.geometric))
    assert figure.all_readouts["weakest join"].startswith(str(weakest))


def test_families_show_distinct_classes():
    seen = {}
    figure = explore_joins(LOPSIDED)
    for family in la.FAMILIES:
        figure.set(family=family)
        seen[family] = figure.all_readouts["weakest join"].split(" at ")[0]
    assert seen == {
        "Catmull-Rom (uniform)": "C^1, G^1",
        "centripetal": "C^0, G^1",
        "piecewise linear": "C^0, G^0",
        "cardinal k = 0": "C^1, G^0",
    }
    uniform = explore_joins(TRACK)
    assert "C^1, G^2" in uniform.all_readouts["classes"]
    assert close(uniform.layer("joins C² or G²"), TRACK[[0, 1, 3, 5, 6, 7, 9, 11]])


def test_joins_follow_drags_and_the_number_of_points():
    figure = explore_joins(LOPSIDED, family="centripetal")
    moved = LOPSIDED.copy()
    moved[2] = [5.0, 1.0]
    page_sends(figure, moved)
    curve = la.closed_curve(moved, "centripetal")
    assert close(figure.layer("curve"), curve.sample(la.PER_SEGMENT))
    figure.add_point([2.0, -0.5])
    assert len(figure.current_scene["layers"][-1]["text"]) == 7
    figure.remove_point(0)
    figure.remove_point(0)
    assert len(figure.current_scene["layers"][-1]["text"]) == 5


# --------------------------------------------------------------------------- camera
@pytest.mark.parametrize("constant_speed", [True, False])
def test_camera_frame_is_the_cores(constant_speed):
    camera = explore_camera(LOPSIDED, constant_speed=constant_speed)
    curve = sl.catmull_rom(LOPSIDED, closed=True)
    table = sl.ArcLengthTable(curve)
    for t in (0.0, 0.3, 0.77):
        camera.set(t=t)
        u = table.parameter(t * table.length) if constant_speed else t
        position = curve(u)
        tangent, normal = sl.unit_tangent(curve, u), sl.unit_normal(curve, u)
        for name, expected in (("T", tangent), ("N", normal), ("view", tangent)):
            assert close(camera.layer(name, "from"), position[None], 1e-10)
            assert close(camera.layer(name), expected[None], 1e-9)
        r = camera.all_readouts
        assert close(r["T"], tangent, 1e-9)
        assert close(r["N"], normal, 1e-9)
        assert r["curvature κ"] == pytest.approx(sl.curvature(curve, u), rel=1e-9)
        assert r["arc length s"] == pytest.approx(length(curve, 0.0, u), rel=1e-9, abs=1e-12)
        if constant_speed:
            assert r["arc length s"] == pytest.approx(t * length(curve), rel=1e-9, abs=1e-12)
        assert close(camera.layer("camera")[0], position, 1e-10)
    assert close(camera.points[:-1], LOPSIDED)
    assert close(camera.points[-1], LOPSIDED.mean(axis=0))


def test_camera_looks_at_the_draggable_target_and_sees_what_is_in_view():
    camera = explore_camera(LOPSIDED, t=0.3, look="at the target", fov=90.0)
    curve = sl.catmull_rom(LOPSIDED, closed=True)
    table = sl.ArcLengthTable(curve)
    target = np.array([9.0, 9.0])
    camera.move_point(-1, target)
    position = curve(table.parameter(0.3 * table.length))
    sight = (target - position) / np.linalg.norm(target - position)
    assert close(camera.layer("view"), sight[None], 1e-9)
    assert close(camera.layer("sight"), [position, target], 1e-9)
    # what it sees: the points within 45° of the sight line, at -tan(angle)/tan(45°)
    seen = camera.layer("seen points")
    shown = seen[seen[:, 1] >= 0]
    expected = []
    for p in LOPSIDED:
        r = p - position
        angle = np.arctan2(sight[0] * r[1] - sight[1] * r[0], r @ sight)
        if abs(angle) <= np.pi / 4:
            expected.append([-np.tan(angle), np.linalg.norm(r)])
    assert close(np.array(sorted(map(tuple, shown))), np.array(sorted(map(tuple, expected))), 1e-9)
    assert camera.all_readouts["track points in view"] == len(expected)
    target_seen = camera.layer("seen target")
    assert close(target_seen, [[0.0, np.linalg.norm(target - position)]], 1e-9)


@pytest.mark.parametrize("fov", [20.0, 75.0, 160.0])
def test_the_view_angle_turns_the_cameras_edges_and_what_it_sees_in_the_page(fov):
    camera = explore_camera(LOPSIDED, t=0.3, look="at the target")
    assert "fov" in camera.page_parameters  # the page turns and projects: no kernel needed
    camera.set(fov=fov)
    position, view = camera.layer("view", "from")[0], camera.layer("view")[0]
    half = np.radians(fov) / 2
    for edge, sign in ((camera.layer("rays")[0], 1), (camera.layer("rays")[2], -1)):
        turned = np.array([[np.cos(sign * half), -np.sin(sign * half)],
                           [np.sin(sign * half), np.cos(sign * half)]]) @ view  # fmt: skip
        direction = (edge - position) / np.linalg.norm(edge - position)
        assert close(direction, turned, 1e-12)
    seen = camera.layer("seen points")
    shown = seen[seen[:, 1] >= 0]
    expected = []
    for p in LOPSIDED:
        r = p - position
        angle = np.arctan2(view[0] * r[1] - view[1] * r[0], r @ view)
        if abs(angle) <= half:
            expected.append([-np.tan(angle) / np.tan(half), np.linalg.norm(r)])
    expected = np.array(sorted(map(tuple, expected))).reshape(-1, 2)
    assert close(np.array(sorted(map(tuple, shown))).reshape(-1, 2), expected, 1e-9)
    assert camera.all_readouts["track points in view"] == len(expected)


def test_camera_target_stays_last_and_cannot_be_removed():
    camera = explore_camera(LOPSIDED, target=[9.0, 9.0], camera_view=False)
    assert len(camera.current_scene["panels"]) == 1
    assert not camera.remove_point(-1)
    assert "target" in camera.status
    camera.add_point([9.0, 8.5])  # nearest the target, yet it goes into the track
    assert close(camera.points[-1], [9.0, 9.0])
    assert camera.points.shape[0] == 8
    assert camera.remove_point(0)
    assert camera.points.shape[0] == 7
    assert isinstance(camera, CameraExplorer)


def test_camera_at_a_stop_uses_the_acceleration():
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [1.0, 1.0]])  # stops at P_0
    camera = explore_camera(points, t=0.0, constant_speed=False)
    r = camera.all_readouts
    assert r["curvature κ"] == "undefined (c′ = 0)"
    assert "stops" in r["note"]
    assert np.linalg.norm(r["T"]) == pytest.approx(1.0)
    camera.set(t=0.3)
    assert "note" not in camera.all_readouts


def test_play_drives_the_camera_over_its_tabulated_steps():
    camera = explore_camera(LOPSIDED)
    play = camera.widget.controls[0]
    assert play["param"] == "t"
    assert play["steps"] == la.CAMERA_STEPS
    reach = camera.current_scene["panels"][1]["limits"][3]
    camera.set(t=0.5)
    assert camera.current_scene["panels"][1]["limits"][3] == reach  # holds still in a lap


# --------------------------------------------------------------------------- parametrization
def test_sharp_turn_loops_for_uniform_and_not_for_centripetal():
    figure = explore_parametrization(SHARP, alpha=0.0)
    assert len(figure.layer("loops")) + len(figure.layer("cusps")) >= 1
    r = figure.all_readouts
    assert r["alpha"] == "0 (uniform)"
    assert r["uniform (α = 0)"].startswith("0 cusps, 1 loop,")
    assert r["centripetal (α = 0.5)"].startswith("0 cusps, 0 loops,")
    assert r["chordal (α = 1)"].startswith("0 cusps, 0 loops,")
    u = np.linspace(0, 1, 4001)
    for name, alpha in la.NAMED_ALPHAS.items():
        speed = np.linalg.norm(sl.catmull_rom(SHARP, alpha=alpha).derivative(u), axis=1)
        smallest = float(r[f"{name} (α = {alpha:g})"].rsplit(" ", 1)[1])
        assert smallest == pytest.approx(speed[1:-1].min(), rel=1e-2)  # 3 digits shown
    figure.set(alpha=0.5)
    assert figure.all_readouts["alpha"] == "0.5 (centripetal)"
    assert len(figure.layer("loops")) == len(figure.layer("cusps")) == 0


@pytest.mark.parametrize("alpha", [0.0, 0.35, 1.0])
def test_curves_drawn_are_the_cores(alpha):
    figure = explore_parametrization(LESSON_POINTS, alpha=alpha)
    curve = sl.catmull_rom(LESSON_POINTS, alpha=alpha)
    assert close(figure.layer("curve"), curve.sample(2 * la.PER_SEGMENT))
    for name, named in la.NAMED_ALPHAS.items():
        other = sl.catmull_rom(LESSON_POINTS, alpha=named)
        assert close(figure.layer(name), other.sample(2 * la.PER_SEGMENT))
        speed = figure.layer(f"{name} speed")
        assert close(speed[:, 1], np.linalg.norm(other.derivative(speed[:, 0]), axis=1), 1e-9)


@pytest.mark.parametrize(("alpha", "mark"), [(0.0, "loops"), (0.1, "cusps")])
def test_the_zoom_magnifies_the_loop_and_the_cusp(alpha, mark):
    figure = explore_parametrization(LESSON_SHARP, alpha=alpha)
    found = figure.layer(mark)
    assert len(found) == 1
    assert close(figure.layer(f"zoomed {mark}"), found)
    zoomed = figure.layer("zoomed")
    box = figure.layer("zoom box")
    assert (zoomed.min(axis=0) >= box.min(axis=0)).all()
    assert (zoomed.max(axis=0) <= box.max(axis=0)).all()
    assert (box.min(axis=0) <= found[0]).all()
    assert (found[0] <= box.max(axis=0)).all()
    title = figure.current_scene["panels"][1]["title"]
    assert title.startswith("P₁ to P₂ magnified ×")


def test_coincident_points_leave_out_the_curves_they_cannot_make():
    points = np.array([[0.0, 0.0], [1.0, 1.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]])
    figure = explore_parametrization(points)
    assert figure.all_readouts["chordal (α = 1)"] == "not defined (coincident points)"
    names = {layer["name"] for layer in figure.current_scene["layers"]}
    assert "uniform" in names
    assert "chordal" not in names
    figure.set(alpha=0.5)
    assert "coincide" in figure.status
    assert figure.params["alpha"] == 0.0


def test_readouts_round_as_a_person_would():
    found = la.Defects(np.zeros((0, 2)), np.zeros((0, 2)), 1e-15, np.zeros(2), np.zeros(2))
    assert la.describe_defects(found) == "0 cusps, 0 loops, smallest speed 0"
    assert la.alpha_name(0.5) == "0.5 (centripetal)"
    assert la.alpha_name(0.3) == "0.3"


# --------------------------------------------------------------------------- all
@pytest.mark.parametrize(
    ("call", "error", "match"),
    [
        (lambda: explore_rollercoaster(LOPSIDED[:2]), ValueError, "closed track"),
        (lambda: explore_rollercoaster(LOPSIDED, time=2.0), ValueError, "time"),
        (lambda: explore_rollercoaster(LOPSIDED, alpha=-1), ValueError, "α|alpha"),
        (lambda: explore_rollercoaster(LOPSIDED, mode="agg"), TypeError, "no parameter 'mode'"),
        (lambda: explore_joins(LOPSIDED, family="bezier"), ValueError, "family|curve"),
        (lambda: explore_camera(np.zeros(4)), ValueError, "shape"),
        (lambda: explore_camera(LOPSIDED, look="up"), ValueError, "look"),
        (lambda: explore_camera(LOPSIDED, camera_view="yes"), TypeError, "camera_view"),
        (lambda: explore_camera(LOPSIDED, fov=500), ValueError, "fov|view angle"),
        (lambda: explore_parametrization(SHARP[:3]), ValueError, "at least 4"),
        (lambda: explore_parametrization(SHARP, ends="duplicate"), ValueError, "ends"),
        (lambda: explore_rollercoaster(LOPSIDED * 1e120), ValueError, "too large"),
    ],
)
def test_bad_input_is_a_clear_error(call, error, match):
    with pytest.raises(error, match=match):
        call()


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_the_static_image_and_reset(name):
    rng = np.random.default_rng(3)
    figure = FACTORIES[name](random_track(rng, 6), rng)
    before = figure.points
    figure.move_point(0, before[0] + 0.5)
    figure.reset()
    assert close(figure.points, before)
    bundle = figure._repr_mimebundle_()
    assert bundle["image/png"]
    assert "application/vnd.jupyter.widget-view+json" in bundle


def test_the_lesson_module_uses_no_private_name_of_the_base():
    from splinelab.widgets.live._figure import LiveFigure

    base = set(re.findall(r"self\.(_\w+)", inspect.getsource(LiveFigure)))
    used = set(re.findall(r"self\.(_\w+)", inspect.getsource(la)))
    assert not used & base, sorted(used & base)


# --------------------------------------------------------------------------- degenerate input
SETTINGS = settings(
    max_examples=examples(12),
    phases=[Phase.explicit, Phase.reuse, Phase.generate],
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
ALLOWED = ("too large", "not finite", "coincide")
PROPERTIES = {
    "rollercoaster": (
        explore_rollercoaster,
        3,
        {"time": st.floats(0, 1), "alpha": st.sampled_from([0.0, 0.5, 1.0]), "comb": st.booleans()},
    ),
    "joins": (explore_joins, 3, {"family": st.sampled_from(la.FAMILIES), "comb": st.booleans()}),
    "camera": (
        explore_camera,
        3,
        {"t": st.floats(0, 1), "look": st.sampled_from(la.LOOKS), "constant_speed": st.booleans()},
    ),
    "parametrization": (
        explore_parametrization,
        4,
        {"alpha": st.floats(0, 1), "ends": st.sampled_from(["control", "reflect"])},
    ),
}


def finite(figure) -> None:
    values = evaluate_scene(figure.current_scene, figure.points, figure.params)["layers"]
    for name, arrays in values.items():
        for array in arrays.values():
            assert np.isfinite(array).all(), name
    if figure.error is not None:
        assert figure.status


@pytest.mark.parametrize("name", sorted(PROPERTIES))
@SETTINGS
@given(data=st.data())
def test_degenerate_inputs_never_raise_nor_draw_nan(name, data):
    factory, minimum, params = PROPERTIES[name]
    points = data.draw(point_sets(minimum, 6), label="points")
    try:
        figure = factory(points, **data.draw(st.fixed_dictionaries(params)))
    except ValueError as exc:  # only a configuration that cannot be drawn at all
        refused = str(exc)
        assert any(word in refused for word in ALLOWED), refused
        return
    finite(figure)
    figure.move_point(0, figure.points[1])  # onto its neighbour: coincident
    finite(figure)
    figure.move_point(-1, data.draw(point_sets(1, 1), label="target")[0])
    finite(figure)
    figure.set(**data.draw(st.fixed_dictionaries(params), label="new params"))
    finite(figure)
    figure.remove_point(0)
    finite(figure)
    figure.reset()
    finite(figure)


def test_a_scene_of_the_points_is_rebuilt_when_they_move_and_only_then():
    from splinelab.widgets.lessons_cardinal import explore_cardinal

    coaster = explore_rollercoaster(LOPSIDED)
    before = coaster.current_scene
    coaster.set(time=0.25)  # a page parameter: the same scene
    assert coaster.current_scene is before
    coaster.move_point(1, [4.0, -0.5])
    assert coaster.current_scene is not before
    # a figure linear in its points keeps its scene through a drag
    cardinal = explore_cardinal(LESSON_POINTS)
    scene = cardinal.current_scene
    cardinal.move_point(1, [1.0, 2.0])
    assert cardinal.current_scene is scene


def test_a_state_the_figure_cannot_draw_is_refused_when_it_is_made():
    """Two coincident points and a third 1e-302 from the origin: the comb's teeth divide
    by a speed that underflows (found by the thorough profile). The figure says so when
    it is made, as it does when a drag leads there, instead of sending NaN to the page."""
    points = np.array([[1.40435085e-302, -6.66281607e-001], [0, 0], [0, 0]])
    with pytest.raises(ValueError, match="comb teeth came out not finite"):
        explore_joins(points, family="cardinal k = 0", comb=False)
    figure = explore_joins(np.array([[0.0, 0.0], [2.0, 0.0], [1.0, 1.5]]), family="cardinal k = 0")
    for i in range(3):
        figure.move_point(i, points[i])
    assert "not finite" in figure.status
    assert np.isfinite(figure.points).all()


# --------------------------------------------------------------------------- α in the page
def knot_spacing_cases(rng, count=60):
    """Random points (scales 1e-3, 1, 50), α in {0, 0.05, 0.5, 1, random}, every ends
    convention the core takes and closed curves."""
    from live_helpers import random_points

    shapes = [("control", False), ("reflect", False), ("duplicate", False), ("control", True)]
    for k in range(count):
        ends, closed = shapes[k % len(shapes)]
        alpha = [0.0, 0.05, 0.5, 1.0, float(rng.uniform(0, 1))][k % 5]
        if ends == "duplicate":
            alpha = 0.0  # the core refuses a repeated end point for α > 0
        yield random_points(int(rng.integers(4, 10)), rng), alpha, ends, closed


def test_the_pages_catmull_rom_at_any_knot_spacing_is_the_cores():
    """The page's one step that is not linear in the points (knots from their distances,
    Barry and Goldman's tangents) gives the core's coefficients, samples, derivatives and,
    on the core's intervals, its arc length and constant-speed parameter, to 1e-12."""
    from live_helpers import page_evaluate

    from splinelab.widgets.live import arc_length_op, catmull_rom_curve, encode

    rng = np.random.default_rng(5)
    cases, cores = [], []
    for points, alpha, ends, closed in knot_spacing_cases(rng):
        spline = sl.catmull_rom(points, alpha=alpha, ends=ends, closed=closed)
        table = sl.ArcLengthTable(spline)
        fraction = float(rng.uniform(0, 1))
        scene = {
            "curves": {"c": catmull_rom_curve(len(points), {"param": "alpha"}, ends=ends,
                                              closed=closed)},
            "data": {"arc edges": encode(table.edges)},
            "layers": [
                {"name": "bezier", "at": {"op": "bezier", "curve": "c"}},
                {"name": "points", "at": {"op": "sample", "curve": "c", "per": 7}},
                {"name": "velocity", "at": {"op": "sample", "curve": "c", "per": 7, "order": 1}},
                {"name": "L", "at": arc_length_op("c", table)},
                {"name": "t", "at": arc_length_op("c", table, "parameter", {"param": "s"})},
                {"name": "cart", "at": arc_length_op("c", table, "point", {"param": "s"})},
            ],
        }  # fmt: skip
        cases.append((scene, points, {"alpha": alpha, "s": fraction}, None))
        cores.append((spline, table, fraction))
    for drawn, (spline, table, fraction) in zip(page_evaluate(cases), cores, strict=True):
        layers = {name: layer["at"] for name, layer in drawn["layers"].items()}
        assert close(layers["bezier"], spline.to_bezier().reshape(-1, 2))
        assert close(layers["points"], spline.sample(7))
        assert close(layers["velocity"], spline.sample(7, order=1))
        assert layers["L"][0, 0] == pytest.approx(table.length, rel=1e-12)
        t = table.parameter(fraction * table.length)
        assert layers["t"][0, 0] == pytest.approx(t, rel=1e-12, abs=1e-12)
        assert close(layers["cart"], spline(t)[None])


@pytest.mark.parametrize(
    ("ends", "closed", "same"),
    [("control", False, 2), ("reflect", False, 1), ("reflect", False, 5), ("control", True, 0)],
)
def test_coincident_points_are_refused_in_the_page_as_the_core_refuses_them(ends, closed, same):
    """For α > 0 a zero distance gives a zero knot interval: the page throws the core's
    ValueError, word for word (figure.js keeps the last valid drawing and shows it); at
    α = 0, and with points merely close, it draws the core's curve, never NaN."""
    from live_helpers import page_evaluate

    from splinelab.widgets.live import catmull_rom_curve

    points = np.array([[0, 0], [1, 2], [2, 2.5], [3, 1], [4, 1.5], [5, 0]], float)
    points[same] = points[same - 1]  # P_{same} on its neighbour (P_5 on P_4, P_0 on P_5)
    scene = {
        "curves": {"c": catmull_rom_curve(6, {"param": "alpha"}, ends=ends, closed=closed)},
        "layers": [{"name": "curve", "at": {"op": "sample", "curve": "c", "per": 5}}],
    }
    with pytest.raises(ValueError, match="coincide") as refused:
        sl.catmull_rom(points, alpha=0.5, ends=ends, closed=closed)
    with pytest.raises(RuntimeError) as thrown:
        page_evaluate([(scene, points, {"alpha": 0.5}, None)])
    assert f"ValueError: {refused.value}" in str(thrown.value)
    near = points.copy()
    near[same] += 1e-9  # distinct again, barely
    cases = [(scene, points, {"alpha": 0.0}, None), (scene, near, {"alpha": 0.5}, None)]
    for drawn, (_, p, params, _) in zip(page_evaluate(cases), cases, strict=True):
        core = sl.catmull_rom(p, alpha=params["alpha"], ends=ends, closed=closed).sample(5)
        assert np.isfinite(drawn["layers"]["curve"]["at"]).all()
        assert close(drawn["layers"]["curve"]["at"], core)


#: The lesson's track and sharp turn (lessons/05_applications.ipynb).
LESSON_ANGLE = np.array([0, 0.4, 1.0, 1.3, 2.1, 2.6, 3.0, 3.5, 4.3, 4.6, 5.2, 5.8])
LESSON_RADIUS = np.array([4, 3.6, 4.2, 3.0, 3.8, 4.4, 3.5, 4.0, 3.2, 4.5, 3.9, 4.1])
LESSON_TRACK = np.column_stack(
    [LESSON_RADIUS * np.cos(LESSON_ANGLE), 0.7 * LESSON_RADIUS * np.sin(LESSON_ANGLE)]
)
KNOT_SPACING = {
    "rollercoaster": (lambda p, **k: explore_rollercoaster(p, comb=True, **k), LESSON_TRACK),
    "parametrization": (explore_parametrization, LESSON_SHARP),
}
#: What the page draws at once after an α step or a drag, from the points alone.
FOLLOWS = {
    "rollercoaster": {"track", "comb teeth", "comb tips", "cart at t = time",
                      "speed at t = time"},
    "parametrization": {"curve", "polygon", "uniform", "centripetal", "chordal", "speed",
                        "uniform speed", "centripetal speed", "chordal speed", "zoomed points"},
}  # fmt: skip
#: ... and what it draws on the core's arc-length intervals of the scene it holds.
ON_THE_TABLE = {"rollercoaster": {"cart at constant speed", "constant speed L", "speed dots"}}


@pytest.mark.parametrize("name", sorted(KNOT_SPACING))
def test_an_alpha_step_or_a_drag_is_drawn_in_the_page_before_the_kernel_answers(name):
    """The scene the page holds, made at one α and at the points before, drawn at another
    α and moved points: what the page computes is what the kernel draws there, the
    curves to 1e-12, the constant-speed cart on the old table's intervals to 1e-9."""
    from live_helpers import page_evaluate

    make, points = KNOT_SPACING[name]
    rng = np.random.default_rng(11)
    cases, kernels = [], []
    for alpha, new_alpha in [(0.0, 0.5), (0.5, 1.0), (1.0, 0.05), (0.35, 0.0), (0.0, 0.0)]:
        figure = make(points, alpha=alpha)
        moved = points + rng.normal(0, 0.05, points.shape) * np.ptp(points, axis=0)
        fresh = make(moved, alpha=new_alpha)
        assert fresh.status == ""
        params = {**figure.params, "alpha": new_alpha}
        cases.append((figure.current_scene, moved, params, None))
        kernels.append(evaluate_scene(fresh.current_scene, moved, params)["layers"])
    for drawn, kernel in zip(page_evaluate(cases), kernels, strict=True):
        for layer in FOLLOWS[name]:
            assert close(drawn["layers"][layer]["at"], kernel[layer]["at"]), layer
        for layer in ON_THE_TABLE.get(name, ()):
            assert close(drawn["layers"][layer]["at"], kernel[layer]["at"], 1e-9), layer


@pytest.mark.parametrize("name", sorted(KNOT_SPACING))
def test_the_kernel_answers_an_alpha_step_with_its_layers_at_that_alpha(name):
    """Online, an α step from the page brings a new scene: the kernel's layers at that α,
    and every layer the page draws then is the kernel's."""
    make, points = KNOT_SPACING[name]
    figure = make(points, alpha=0.0)
    before = figure.widget.scene
    page_sends(figure, alpha=0.5)
    assert figure.params["alpha"] == 0.5
    assert figure.widget.computed == figure.widget.revision
    assert figure.widget.scene != before
    fresh = make(points, alpha=0.5)
    assert figure.widget.scene == fresh.current_scene
    assert figure.all_readouts == fresh.all_readouts
    assert_page_draws_the_kernels([(figure, None)])
    if name == "rollercoaster":
        curve = sl.catmull_rom(points, alpha=0.5, closed=True)
        breaks = la.g2_breaks(*la.one_sided_curvatures(curve), la._diagonal(points))
        assert close(figure.layer("G2 breaks"), curve.knots[:-1][breaks])
    else:
        found = sl.geometry.segment_defects(sl.catmull_rom(points, alpha=0.5), la.DEFECT_SAMPLES)
        assert close(figure.layer("loops"), found.loops.reshape(-1, 2))
        assert close(figure.layer("cusps"), found.cusps.reshape(-1, 2))


@pytest.mark.parametrize("name", sorted(KNOT_SPACING))
def test_every_alpha_is_saved_for_a_page_without_a_kernel_and_small(name):
    """The offline edition: every α on the slider but the saved one has its kernel layers
    saved, the variants of a figure well within the budget, and each drawn by the page
    is what the kernel draws at that α."""
    import json

    from live_helpers import page_evaluate

    from splinelab.widgets.live._figure import OFFLINE_BUDGET, LiveFigure

    make, points = KNOT_SPACING[name]
    figure = make(points, alpha=0.0)
    variants = [v for v in figure.offline_variants() if v["param"] == "alpha"]
    slider = next(p for p in figure.parameters if p.name == "alpha")
    steps = round((slider.high - slider.low) / slider.step) + 1
    assert steps > 12  # more than a slider the kernel computes alone may save
    expected = [round(slider.low + i * slider.step, 12) for i in range(1, steps)]
    assert [v["value"] for v in variants] == pytest.approx(expected, abs=1e-12)
    size = len(json.dumps(figure.offline_variants()))
    assert size <= 0.6 * OFFLINE_BUDGET, size  # with margin
    cases, kernels = [], []
    for variant in variants:
        assert variant["at_points"]
        scene = LiveFigure.variant_scene(figure.current_scene, variant)
        at = LiveFigure.variant_points(figure.current_scene, variant)
        at = figure.points if at is None else at
        cases.append((scene, at, variant["params"], None))
        fresh = make(np.array(at), alpha=variant["value"])
        kernels.append(evaluate_scene(fresh.current_scene, fresh.points, fresh.params))
        assert variant["readouts"] == [[k, la_format(v)] for k, v in fresh.readouts(
            fresh.points, fresh.params).items()]  # fmt: skip
    for drawn, kernel in zip(page_evaluate(cases), kernels, strict=True):
        assert set(drawn["layers"]) == set(kernel["layers"])
        for layer, arrays in kernel["layers"].items():
            assert close(drawn["layers"][layer]["at"], arrays["at"]), layer


def la_format(value):
    from splinelab.widgets.live import format_readout

    return format_readout(value)
