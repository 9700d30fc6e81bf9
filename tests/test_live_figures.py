"""The live figures of lesson 04: what the page draws is the core's curve.

Three interpreters meet here: the core (``CardinalSpline`` and friends), the kernel's
interpreter of the scene (``_scene.py``) and the page's (``scene.js``, under Node.js). For
random states of every figure, the page's layers equal the kernel's to 1e-12 relative, and
the kernel's layers equal the core's curves, tangents, Bézier points, combs and
one-sided derivatives. The kernel's half (its state, the page's messages) is tested as a
page drives it.
"""

from __future__ import annotations

import numpy as np
import pytest
from live_helpers import assert_page_draws_the_kernels, close, random_points

import splinelab as sl
from splinelab import plotting
from splinelab import widgets as sw
from splinelab.geometry import one_sided_derivatives
from splinelab.widgets import lessons_cardinal as lc
from splinelab.widgets.lessons_hermite import explore_hermite, hermite
from splinelab.widgets.live import curve_map, linear_map
from splinelab.widgets.live._scene import coefficients

FACTORIES = {
    "hermite": lambda p, rng: explore_hermite(p[:4], t=float(rng.uniform(0, 1)), comb=True),
    "cardinal": lambda p, rng: lc.explore_cardinal(
        p,
        k=float(rng.uniform(-0.5, 1.5)),
        t=float(rng.uniform(0, 1)),
        ends=str(rng.choice(lc.ENDS)),
        closed=bool(rng.random() < 0.3),
        comb=True,
    ),
    "segment": lambda p, rng: lc.explore_segment(p[:4], k=float(rng.uniform(-0.5, 1.5))),
    "local": lambda p, rng: lc.explore_local_control(
        p, k=float(rng.uniform(-0.5, 1.5)), ends=str(rng.choice(lc.ENDS))
    ),
    "equivalence": lambda p, rng: lc.explore_bezier_equivalence(
        p, k=float(rng.uniform(-0.5, 1.5)), segment=int(rng.integers(0, 8))
    ),
    "ends": lambda p, rng: lc.explore_ends(p, k=float(rng.uniform(-0.5, 1.5))),
    "second": lambda p, rng: lc.explore_second_derivative(
        p[:12], k=float(rng.uniform(-0.5, 1.5)), parabola=bool(rng.random() < 0.4)
    ),
}


def states(name: str, count: int = 24):
    rng = np.random.default_rng(abs(hash(name)) % 2**32)
    out = []
    for _ in range(count):
        figure = FACTORIES[name](random_points(int(rng.integers(4, 13)), rng), rng)
        memory = None
        if name == "local":  # a drag from this state: the moved segments light up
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
    if name == "local":  # the drags reached segments that changed and ones that did not
        changed = [len(d["changed"]["c"]) for d in page]
        assert max(changed) >= 3
        assert min(changed) <= 4


def test_states_reach_every_end_convention():
    seen = {(f.params["ends"], f.params["closed"]) for f, _ in states("cardinal")}
    assert {e for e, closed in seen if not closed} == set(lc.ENDS)
    assert any(closed for _, closed in seen)


@pytest.mark.parametrize("trial", range(12))
def test_the_cardinal_figure_draws_the_core_spline(trial):
    rng = np.random.default_rng(trial)
    figure = FACTORIES["cardinal"](random_points(int(rng.integers(4, 13)), rng), rng)
    p = figure.params
    spline = sl.CardinalSpline(figure.points, p["k"], p["ends"], p["closed"])
    samples = figure.layer("curve c")
    t = np.linspace(0.0, 1.0, samples.shape[0])
    assert close(samples, spline(t))
    assert close(figure.layer("cursor"), spline(p["t"])[None])
    assert close(figure.layer("tangents"), spline.tangents)
    assert close(figure.layer("tangents", "from"), spline.knots)
    segment = min(int(np.floor(p["t"] * spline.n_segments)), spline.n_segments - 1)
    assert close(figure.layer("handles"), spline.to_bezier()[segment])
    base, tips = plotting.curvature_comb(spline, 121)
    assert close(figure.layer("comb tips"), tips)
    assert close(figure.layer("comb teeth"), np.stack([base, tips], axis=1).reshape(-1, 2))
    readouts = figure.all_readouts
    assert close(readouts["c(t)"], spline(p["t"])[None])
    assert "weakest join" in readouts["continuity"] or "no joins" in readouts["continuity"]


def test_the_other_figures_draw_the_core():
    p = random_points(7)
    segment = lc.explore_segment(p[:4], k=0.3)
    assert close(segment.layer("curve c"), sl.CardinalSpline(p[:4], 0.3)(np.linspace(0, 1, 257)))
    assert close(segment.layer("tangents"), 0.3 * np.array([p[2] - p[0], p[3] - p[1]]))

    eq = lc.explore_bezier_equivalence(p, k=0.8, segment=2)
    q = sl.CardinalSpline(p, 0.8).to_bezier()
    assert close(eq.layer("polygons"), q.reshape(-1, 2))
    assert close(eq.layer("labels"), q[2])
    eq.set(segment=22)  # more than there are: the last one is labelled
    assert close(eq.layer("labels"), q[-1])
    assert eq.all_readouts["labelled segment"] == q.shape[0] - 1

    ends = lc.explore_ends(p, k=0.7)
    for i, (_, e, closed) in enumerate(lc.PANELS):
        spline = sl.CardinalSpline(p, 0.7, e, closed)
        assert close(ends.layer(f"start {i}"), spline(0.0)[None])
        if not closed:
            assert close(ends.layer(f"phantoms {i}"), lc.phantom_points(p, e))

    second = lc.explore_second_derivative(p, k=0.3)
    before, after = one_sided_derivatives(sl.CardinalSpline(p, 0.3, "duplicate"), 2)
    assert close(second.layer("before"), before)
    assert close(second.layer("after"), after)
    assert second.layer("smooth").shape == (0, 2)  # k = 0.3: no join is C²


def test_catmull_rom_on_a_parabola_is_c2_at_every_inner_join():
    p = random_points(8)
    figure = lc.explore_second_derivative(p, k=0.5, parabola=True)
    assert close(figure.points, lc.parabola_steps(p))
    # the two ends of a "duplicate" spline are not C²; every other join is
    assert figure.layer("smooth").shape[0] == p.shape[0] - 4
    figure.set(k=0.3)
    assert figure.layer("smooth").shape[0] == 0
    figure.move_point(3, figure.points[3] + [0.5, 2.0])  # the constraint holds while dragging
    assert close(figure.points, lc.parabola_steps(figure.points))


def test_local_control_lights_the_segments_the_core_says_moved():
    p = random_points(10)
    figure = lc.explore_local_control(p, k=0.5)
    before = sl.CardinalSpline(p, 0.5)
    figure.remember_drag()
    figure.move_point(5, p[5] + [0.3, -0.7])
    after = sl.CardinalSpline(figure.points, 0.5)
    expected = lc.changed_segments(before, after)
    assert len(expected) == 4
    assert figure.changed == [s + 1 for s in expected]
    assert figure.layer("changed").shape[0] == 4 * (figure.current_scene["layers"][0]["group"])
    figure.end_drag()
    assert figure.changed == []


def test_matrices_that_are_not_linear_in_a_page_parameter_are_refused():
    with pytest.raises(ValueError, match="not linear in k"):
        curve_map(lambda p, k: sl.CardinalSpline(p * (1 + k * k), 0.5), 5, {"k": 0.5})
    with pytest.raises(ValueError, match="not linear in k"):
        linear_map(lambda p, k: p * k * k, 5, {"k": 0.5})


def test_curve_maps_keep_only_the_points_a_segment_depends_on():
    curve = curve_map(lambda p, k: sl.CardinalSpline(p, k), 20, {"k": 0.5})
    assert curve["w"] == 4  # local control: four points a segment
    p = random_points(20)
    ours = coefficients(curve, p, {"k": 0.25})
    assert close(ours, np.moveaxis(sl.CardinalSpline(p, 0.25).coefficients, 1, 0))


# --------------------------------------------------------------------------- the kernel's half
def page_sends(figure, points=None, **params):
    """What the page does after a drag or a slider step: new state, next revision."""
    view = figure.widget
    with view.hold_trait_notifications():
        if points is not None:
            view.points = np.asarray(points, float).tolist()
        view.params = {**view.params, **params}
    view.revision = view.revision + 1


def test_the_kernel_ends_with_the_page_state_and_answers_with_readouts():
    p = random_points(6)
    figure = lc.explore_cardinal(p)
    moved = p.copy()
    moved[2] += [0.5, 0.5]
    page_sends(figure, moved, k=0.25, t=0.8)
    assert close(figure.points, moved)
    assert figure.params["k"] == 0.25
    assert figure.params["t"] == 0.8
    view = figure.widget
    assert view.computed == view.revision
    assert dict(view.kernel_readouts)["continuity"] == lc._weakest_join(
        sl.CardinalSpline(moved, 0.25)
    )
    assert view.cost > 0


def test_a_kernel_parameter_from_the_page_rebuilds_the_scene():
    p = random_points(6)
    figure = lc.explore_cardinal(p)
    segments = figure.widget.scene["curves"]["c"]["S"]
    page_sends(figure, ends="duplicate")
    assert figure.widget.scene["curves"]["c"]["S"] == segments + 2
    page_sends(figure, closed=True)
    assert figure.widget.scene["curves"]["c"]["S"] == 6


def test_a_state_the_curve_cannot_take_is_said_and_the_page_goes_back():
    p = random_points(4)
    figure = lc.explore_cardinal(p, ends="duplicate")
    epoch = figure.widget.epoch
    page_sends(figure, p[:3], ends="control")  # control ends need four points
    assert "needs at least 4 points" in figure.status
    assert figure.widget.status_error
    assert figure.widget.epoch == epoch + 1  # the page adopts the last valid state
    assert close(figure.points, p)
    assert figure.params["ends"] == "duplicate"
    page_sends(figure, p, k=7.0)  # out of the slider's range
    assert "k must lie in" in figure.status
    page_sends(figure, np.full((4, 2), np.nan))
    assert "finite" in figure.status


def test_the_page_messages_add_and_remove_points_and_answer_pings():
    figure = lc.explore_local_control(random_points(6))
    sent = []
    figure.widget.send = sent.append
    figure._on_message(figure.widget, {"type": "ping"}, [])
    assert sent == [{"type": "pong"}]
    figure._on_message(figure.widget, {"type": "add", "xy": [100.0, 100.0]}, [])
    assert figure.points.shape[0] == 7
    figure._on_message(figure.widget, {"type": "remove", "index": 0}, [])
    assert figure.points.shape[0] == 6
    figure._on_message(figure.widget, {"type": "remove", "index": 99}, [])
    assert "out of range" in figure.status  # shown beside the figure, never raised
    for _ in range(3):
        figure.remove_point(0)
    assert figure.points.shape[0] == 4
    assert not figure.remove_point(0)
    assert "needs at least 4 points" in figure.status


def test_segment_figure_shows_the_system_beside_it():
    figure = lc.explore_segment(random_points(4), k=0.5)
    html = figure.widget.side_html
    assert html.count("<tr>") == 5
    assert "c′(0) = k(P₂−P₀)" in html
    assert not figure.add_point([0.0, 0.0])  # exactly four points
    assert "cannot be added" in figure.status
    readouts = figure.all_readouts
    assert readouts["max |a (solved) − spline.segment(0).coefficients|"] < 1e-12


@pytest.mark.parametrize(
    ("call", "error", "match"),
    [
        (lambda: lc.explore_cardinal([[0, 0], [1, 1], [2, 0]]), ValueError, "at least 4"),
        (lambda: lc.explore_cardinal(np.zeros((5, 3))), ValueError, "2-D"),
        (lambda: lc.explore_cardinal(random_points(5), k=9), ValueError, "k must lie in"),
        (lambda: lc.explore_cardinal(random_points(5), q=1), TypeError, "no parameter 'q'"),
        (lambda: lc.explore_cardinal(random_points(5), editable="yes"), TypeError, "editable"),
        (lambda: lc.explore_cardinal(random_points(5) * 1e120), ValueError, "too large"),
        (lambda: lc.explore_cardinal(random_points(5)).move_point(9, [0, 0]), IndexError, "range"),
        (lambda: lc.explore_cardinal(random_points(5)).move_point(1, [0]), ValueError, "xy"),
        (lambda: lc.explore_cardinal(random_points(5)).set(z=1), TypeError, "no parameter 'z'"),
    ],
)
def test_bad_input_is_a_clear_error(call, error, match):
    with pytest.raises(error, match=match):
        call()


def test_reset_and_repr_and_the_static_image():
    p = random_points(5)
    figure = lc.explore_cardinal(p, k=0.3)
    figure.move_point(1, [0.0, 9.0])
    figure.set(k=1.0)
    figure.reset()
    assert close(figure.points, p)
    assert figure.params["k"] == 0.3
    assert repr(figure).startswith("CatmullRomExplorer(5 points, k=0.3")
    bundle = figure._repr_mimebundle_()
    assert bundle["image/png"]
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert "text/html" not in bundle  # nbval would compare it


def test_a_hermite_segment_with_draggable_handles_is_one_small_module():
    """The base carries a new figure: one module of at most about 100 lines, drawing the
    core's segment, using no private name of the base."""
    import inspect

    from splinelab.widgets import lessons_hermite

    source = inspect.getsource(lessons_hermite)
    assert len(source.splitlines()) <= 100
    p = random_points(4)
    figure = explore_hermite(p, t=0.3)
    segment = hermite(p)
    assert close(figure.layer("curve"), segment(np.linspace(0.0, 1.0, 129)))
    assert close(figure.layer("velocity"), segment.derivative(0.3)[None])
    assert close(figure.layer("velocity", "from"), segment(0.3)[None])
    assert close(segment.derivative(0.0), 3 * (p[1] - p[0]))  # the handle is m_0 / 3


@pytest.mark.parametrize("module", ["lessons_cardinal", "lessons_hermite"])
def test_lesson_modules_use_no_private_name_of_the_base(module):
    import importlib
    import inspect
    import re

    from splinelab.widgets.live._figure import LiveFigure

    base = set(re.findall(r"self\.(_\w+)", inspect.getsource(LiveFigure)))
    assert {"_points", "_params", "_memory"} <= base  # the test sees the base's state
    source = inspect.getsource(importlib.import_module(f"splinelab.widgets.{module}"))
    used = set(re.findall(r"self\.(_\w+)", source))
    assert not used & base, sorted(used & base)


def test_a_constraint_ticked_in_the_page_moves_the_pages_points():
    """Ticking "equal steps on a parabola" in the page: the kernel puts the points on the
    parabola and the page adopts them (a new epoch), with the constraint in the scene."""
    p = random_points(7)
    figure = lc.explore_second_derivative(p, k=0.5)
    epoch = figure.widget.epoch
    page_sends(figure, p, parabola=True)
    assert figure.widget.epoch == epoch + 1
    assert close(figure.widget.points, lc.parabola_steps(p))
    assert "constraint" in figure.widget.scene
    readouts = dict(figure.widget.kernel_readouts)
    assert readouts["C² at"] == "P₂, P₃, P₄"  # every inner join but the two at the ends


def test_the_readme_example_of_a_new_figure_runs_and_the_page_draws_it():
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    section = text.split("### Live figures: drawn in the page", 1)[1]
    code = section.split("```python\n", 1)[1].split("```", 1)[0]
    names: dict = {}
    exec(compile(code, "README.md", "exec"), names)
    figure = names["figure"]
    figure.set(t=1.25)  # beyond b: extrapolation
    assert close(figure.all_readouts["c(t)"], [[5.0, 2.5]])
    figure.move_point(1, (5.0, 1.0))
    assert close(figure.all_readouts["c(t)"], [[6.25, 1.25]])
    assert figure.all_readouts["|b - a|"] == pytest.approx(np.hypot(5.0, 1.0))
    assert figure.status == ""
    assert_page_draws_the_kernels([(figure, None)])


# ------------------------------------------------------------- saved for a page offline
_P = np.array([[0, 0], [1, 2], [3, 2.5], [4, 0.5]], float)
_TRACK = np.array([[4, 0], [3, 2], [0, 3], [-3, 2], [-4, 0], [-2, -2], [2, -2.5]], float)
#: a figure of every lesson with parameters the kernel computes, as the lessons make them
WITH_KERNEL_CHOICES = {
    "00 shape": lambda: sw.explore_shape(_TRACK),
    "00 continuity": lambda: sw.explore_continuity(mode="G1"),
    "02 point count": lambda: sw.explore_point_count(_TRACK[:5]),
    "02 polynomial": lambda: sw.explore_polynomial(_TRACK[:5]),
    "02 tangents": lambda: sw.explore_tangents(mode="hermite"),
    "02 runge": lambda: sw.explore_runge(n=11),
    "03 subdivision": lambda: sw.explore_subdivision(_P),
    "03 hull": lambda: sw.explore_hull(_P),
    "03 bernstein": lambda: sw.explore_bernstein(degree=3, t=0.3),
    "06 basis": lambda: sw.explore_bspline_basis(degree=3),
    "04 cardinal": lambda: lc.explore_cardinal(random_points(6, np.random.default_rng(3)), k=0.3),
    "04 local control": lambda: sw.explore_local_control(_TRACK),
    "04 second derivative": lambda: sw.explore_second_derivative(_TRACK),
    "05 joins": lambda: sw.explore_joins(_TRACK),
    "05 camera": lambda: sw.explore_camera(_TRACK),
    "05 parametrization": lambda: sw.explore_parametrization(_TRACK[:4]),
    "06 system": lambda: sw.explore_spline_system(),
    "06 knot multiplicity": lambda: sw.explore_knot_multiplicity(),
    "06 kochanek-bartels": lambda: sw.explore_kochanek_bartels(),
    "06 rational arc": lambda: sw.explore_rational_arc(),
}


@pytest.mark.parametrize("make", WITH_KERNEL_CHOICES.values(), ids=WITH_KERNEL_CHOICES.keys())
def test_each_saved_variant_is_the_state_the_kernel_would_take(make):
    figure = make()
    variants = figure.offline_variants()
    assert variants, "nothing saved"
    params, points = figure.params, figure.points
    for variant in variants:
        again = make()
        again.set(**{variant["param"]: variant["value"]})
        assert again.status == "", again.status
        assert variant["params"] == again.params
        assert figure.variant_scene(figure.current_scene, variant) == again.current_scene
        expected_points = figure.variant_points(figure.current_scene, variant)
        expected_points = points if expected_points is None else expected_points
        np.testing.assert_array_equal(expected_points, again.points)
        kernel = again.widget.kernel_readouts
        assert variant["readouts"] == kernel
    assert (figure.params, figure.points.tolist()) == (params, points.tolist())  # untouched


def test_saved_variants_keep_to_the_budget_and_leave_long_sliders_to_the_kernel():
    arc = sw.explore_rational_arc()  # theta and the weight: hundreds of values each
    saved = {v["param"] for v in arc.offline_variants()}
    assert saved == {"weight_end"}, saved
    figure = lc.explore_cardinal(random_points(6, np.random.default_rng(4)))
    everything = figure.offline_variants()
    assert {v["param"] for v in everything} == {"ends", "closed"}
    # all of a parameter's values or none: a budget for the smaller one only
    closed = [v for v in everything if v["param"] == "closed"]
    import json

    small = figure.offline_variants(budget=len(json.dumps(closed)))
    assert [v["param"] for v in small] == ["closed"]
    assert figure.offline_variants(budget=10) == []
    assert figure.save_offline_variants() == len(everything) == len(figure.widget.variants)


def test_a_saved_variant_names_the_layers_it_keeps_and_every_degree_fits():
    # the degree sliders of the two basis figures: every degree saved (their graphs are
    # lerp cascades and curves of the core's coefficients, not sampled arrays)
    for figure, low, high in (
        (sw.explore_bernstein(degree=3, t=0.3), 1, 8),
        (sw.explore_bspline_basis(degree=3), 1, 5),
    ):
        degrees = {v["value"] for v in figure.offline_variants() if v["param"] == "degree"}
        assert degrees == set(range(low, high + 1)) - {3}, (type(figure).__name__, degrees)
    # a mode of the continuity figure changes its constraint, not its drawing: the saved
    # variant names the layers it keeps and carries only those that differ
    figure = sw.explore_continuity(mode="G1")
    base = {layer["name"]: layer for layer in figure.current_scene["layers"]}
    for variant in figure.offline_variants():
        layers = variant["scene_patch"].get("layers", [])
        kept = [x for x in layers if isinstance(x, str)]
        assert kept
        assert set(kept) <= set(base)
        for layer in layers:
            if not isinstance(layer, str):
                assert base.get(layer["name"]) != layer
