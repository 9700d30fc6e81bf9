"""splinelab.widgets: every explorer draws what the core computes, after .set, .move_point
and synthesized mouse events; failures show in the status line; redraws are coalesced."""

import base64
import io
import json
import re
import time
import warnings
from html import escape

import matplotlib as mpl
import numpy as np
import pytest
from explorer_helpers import POINTS5, assert_artists_finite, drag, send_mouse
from matplotlib.backend_bases import MouseButton, MouseEvent
from PIL import Image

import splinelab as sl
from splinelab import plotting
from splinelab.widgets import (
    DRAG_NOTICE,
    explore_bezier,
    explore_linear,
    explore_polynomial,
    format_value,
)
from splinelab.widgets import _explorer as explorer_module
from splinelab.widgets._html import readout_name_html
from splinelab.widgets.explorers import CardinalExplorer


def explore_cardinal(points, **options):
    """The generic kernel-drawn cardinal explorer (lesson 04's figures are drawn in the page)."""
    return CardinalExplorer(points, **options)


def core_curve(explorer):
    """The curve the core gives for the explorer's state, built independently."""
    p, params = explorer.points, explorer.params
    # the generic explorer a lesson's explorer extends (e.g. DeCasteljauExplorer)
    name = next(c.__name__ for c in type(explorer).__mro__ if c.__module__.endswith(".explorers"))
    if name == "LinearExplorer":
        return sl.PiecewiseLinear(p)
    if name == "PolynomialExplorer":
        nodes = np.linspace(0, 1, len(p)) if params["nodes"] == "uniform" else None
        if nodes is None:
            nodes = sl.chebyshev_nodes(len(p))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", sl.IllConditionedWarning)
            return sl.interpolate_polynomial(p, nodes, params["method"])
    if name == "BezierExplorer":
        return sl.BezierCurve(p)
    return sl.CardinalSpline(p, params["k"], params["ends"], params["closed"])


def assert_draws_core(explorer):
    """The first axes show the core's curve, the points and c(t)."""
    curve = core_curve(explorer)
    drawings = explorer.drawings
    _, samples = plotting.sample_curve(curve, 256)
    np.testing.assert_allclose(drawings["curve"].line.get_xydata(), samples, rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(drawings["points"].markers.get_xydata(), explorer.points)
    t = explorer.params["t"]
    cursor = (
        drawings["levels"].point if "levels" in drawings else drawings["cursor"].marker
    ).get_xydata()
    np.testing.assert_allclose(cursor, [curve(t)], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(explorer.readouts["c(t)"], curve(t), rtol=1e-12, atol=1e-12)
    assert explorer.figure.axes[0] is drawings["points"].markers.axes


FACTORIES = [explore_linear, explore_polynomial, explore_bezier, explore_cardinal]


@pytest.fixture(params=FACTORIES, ids=lambda f: f.__name__)
def explorer(request):
    made = request.param(POINTS5, mode="agg")
    yield made
    made.close()


def test_initial_figure_draws_the_core(explorer):
    assert_draws_core(explorer)
    assert explorer.status == ""
    assert explorer.error is None


def test_set_t_moves_the_cursor_and_the_slider(explorer):
    explorer.set(t=0.2)
    assert explorer.params["t"] == 0.2
    assert explorer.controls["t"].value == 0.2
    assert explorer.readouts["t"] == 0.2
    assert_draws_core(explorer)


def test_move_point_redraws_from_the_core(explorer):
    before = explorer.drawings["curve"].line.get_xydata().copy()
    explorer.move_point(2, (2.5, -1.0))
    np.testing.assert_array_equal(explorer.points[2], [2.5, -1.0])
    assert not np.allclose(explorer.drawings["curve"].line.get_xydata(), before)
    assert_draws_core(explorer)


def test_mouse_drag_moves_the_point(explorer):
    drag(explorer, 1, (1.5, 2.5))
    np.testing.assert_allclose(explorer.points[1], [1.5, 2.5], atol=1e-9)
    assert_draws_core(explorer)
    assert explorer.points.shape == (5, 2)  # a drag adds nothing


def test_dragging_updates_continuously(explorer):
    send_mouse(explorer, "button_press_event", explorer.points[3])
    send_mouse(explorer, "motion_notify_event", (4.5, 0.5))
    np.testing.assert_allclose(explorer.points[3], [4.5, 0.5], atol=1e-9)  # before release
    assert_draws_core(explorer)
    send_mouse(explorer, "motion_notify_event", (5.0, 1.0))
    np.testing.assert_allclose(explorer.points[3], [5.0, 1.0], atol=1e-9)
    send_mouse(explorer, "button_release_event", (5.0, 1.0))
    send_mouse(explorer, "motion_notify_event", (5.5, 1.0))  # released: no longer dragging
    np.testing.assert_allclose(explorer.points[3], [5.0, 1.0], atol=1e-9)


def test_drag_outside_the_axes_follows_the_mouse(explorer):
    ax = explorer.figure.axes[0]
    send_mouse(explorer, "button_press_event", explorer.points[0])
    x0, x1 = ax.get_xlim()
    beyond = (x0 - 0.5 * (x1 - x0), 0.0)  # left of the axes: event.inaxes is None
    send_mouse(explorer, "motion_notify_event", beyond)
    # outside any axes an event has only whole pixels: the point is within one of them
    pixels = ax.transData.transform(np.array([explorer.points[0], beyond]))
    np.testing.assert_allclose(pixels[0], pixels[1], atol=1.0)
    send_mouse(explorer, "button_release_event", beyond)
    new_x0, _ = ax.get_xlim()
    assert new_x0 < beyond[0]  # on release the view grows to show the point
    assert_draws_core(explorer)


def test_press_far_from_points_grabs_nothing(explorer):
    explorer.editable = False
    before = explorer.points
    send_mouse(explorer, "button_press_event", (2.0, 0.5))
    send_mouse(explorer, "motion_notify_event", (2.5, 0.7))
    send_mouse(explorer, "button_release_event", (2.5, 0.7))
    np.testing.assert_array_equal(explorer.points, before)


def test_pick_radius_is_in_pixels(explorer):
    ax = explorer.figure.axes[0]
    x, y = ax.transData.transform(explorer.points[1])
    send_mouse(explorer, "button_press_event", (x + 11, y), pixels=True)  # radius 12 px
    send_mouse(explorer, "motion_notify_event", (x + 31, y), pixels=True)
    send_mouse(explorer, "button_release_event", (x + 31, y), pixels=True)
    moved = ax.transData.transform(explorer.points[1])
    np.testing.assert_allclose(moved, (x + 31, y), atol=1e-6)


def test_right_button_does_nothing(explorer):
    before = explorer.points
    send_mouse(explorer, "button_press_event", explorer.points[1], button=MouseButton.RIGHT)
    send_mouse(explorer, "motion_notify_event", (2.0, 2.0))
    send_mouse(explorer, "button_release_event", (2.0, 2.0), button=MouseButton.RIGHT)
    np.testing.assert_array_equal(explorer.points, before)


def test_hover_highlights_the_nearest_point(explorer):
    highlight = explorer._highlight
    send_mouse(explorer, "motion_notify_event", explorer.points[2] + 0.01)
    assert highlight.get_visible()
    np.testing.assert_array_equal(highlight.get_xydata(), [explorer.points[2]])
    send_mouse(explorer, "motion_notify_event", (2.0, 0.8))  # far from every point
    assert not highlight.get_visible()
    send_mouse(explorer, "motion_notify_event", explorer.points[2])
    explorer._on_leave(None)
    assert not highlight.get_visible()


def test_click_adds_and_shift_click_removes(explorer):
    send_mouse(explorer, "button_press_event", (3.5, 1.5))  # near the leg P_2 - P_3
    send_mouse(explorer, "button_release_event", (3.5, 1.5))
    assert explorer.points.shape == (6, 2)
    np.testing.assert_allclose(explorer.points[3], [3.5, 1.5], atol=1e-9)
    assert_draws_core(explorer)
    send_mouse(explorer, "button_press_event", explorer.points[3], shift=True)
    send_mouse(explorer, "button_release_event", explorer.points[3], shift=True)
    np.testing.assert_array_equal(explorer.points, POINTS5)
    assert_draws_core(explorer)


def test_added_point_goes_where_the_polygon_grows_least(explorer):
    assert explorer.add_point((-1.0, -0.5))  # beyond P_0
    np.testing.assert_array_equal(explorer.points[0], [-1.0, -0.5])
    assert explorer.add_point((7.0, 1.5))  # beyond P_{n-1}
    np.testing.assert_array_equal(explorer.points[-1], [7.0, 1.5])
    assert explorer.add_point((0.5, 1.0), index=2)
    np.testing.assert_array_equal(explorer.points[2], [0.5, 1.0])
    with pytest.raises(ValueError, match=r"index must be in \[0, 8\], got 9"):
        explorer.add_point((0, 0), index=9)


def test_not_editable_ignores_clicks(explorer):
    explorer.editable = False
    send_mouse(explorer, "button_press_event", (3.5, 1.5))
    send_mouse(explorer, "button_press_event", explorer.points[1], shift=True)
    np.testing.assert_array_equal(explorer.points, POINTS5)


def test_cannot_remove_below_the_minimum():
    explorer = explore_bezier(POINTS5[:2], mode="agg")
    assert not explorer.remove_point(0)
    assert "needs at least 2" in explorer.status
    np.testing.assert_array_equal(explorer.points, POINTS5[:2])


def test_cannot_add_beyond_the_maximum():
    explorer = explore_bezier(np.c_[np.arange(12.0), np.zeros(12)], mode="agg")
    assert not explorer.add_point((3.0, 1.0))
    assert "at most 12 points" in explorer.status


def test_reset_restores_points_params_and_controls(explorer):
    explorer.set(t=0.9)
    explorer.move_point(0, (-2.0, -2.0))
    explorer.add_point((2.0, 4.0))
    explorer.reset()
    np.testing.assert_array_equal(explorer.points, POINTS5)
    assert explorer.params["t"] == 0.5
    assert explorer.controls["t"].value == 0.5
    assert_draws_core(explorer)


def test_moving_the_slider_widget_updates_the_figure(explorer):
    explorer.controls["t"].value = 0.8
    assert explorer.params["t"] == 0.8
    assert_draws_core(explorer)


def test_set_rejects_unknown_names_and_bad_values(explorer):
    with pytest.raises(TypeError, match=r"has no parameter 'tt'; its parameters are .*t"):
        explorer.set(tt=0.5)
    with pytest.raises(ValueError, match=r"t must lie in \[0.0, 1.0\], got 1.5"):
        explorer.set(t=1.5)
    with pytest.raises(TypeError, match="t must be a real number, got str"):
        explorer.set(t="half")
    assert explorer.params["t"] == 0.5


def test_choice_and_toggle_values_are_checked():
    explorer = explore_cardinal(POINTS5, mode="agg")
    with pytest.raises(ValueError, match="ends must be one of 'control', 'duplicate', 'reflect'"):
        explorer.set(ends="clamped")
    with pytest.raises(TypeError, match="closed must be True or False, got 1"):
        explorer.set(closed=1)
    explorer.set(closed=np.True_)
    assert explorer.params["closed"] is True
    with pytest.raises(TypeError, match="t must be a real number"):
        explorer.set(t=None)
    assert explorer.controls["k"].description == "k"


def test_move_point_rejects_a_bad_index(explorer):
    with pytest.raises(IndexError, match=r"point index i must be in \[0, 4\], got 5"):
        explorer.move_point(5, (0, 0))
    with pytest.raises(ValueError, match="xy must have 2 coordinates like the others, got 3"):
        explorer.move_point(0, (0, 0, 0))


def test_overflow_is_shown_and_the_last_good_state_kept(explorer):
    explorer.move_point(1, (1.5, 2.5))
    good = [line.get_xydata().copy() for line in explorer.figure.axes[0].lines]
    explorer.move_point(1, (1e200, 1e200))
    assert isinstance(explorer.error, ValueError)
    assert "last valid state" in explorer.status
    assert "too large" in explorer.status or "not finite" in explorer.status
    np.testing.assert_array_equal(explorer.points[1], [1.5, 2.5])
    for line, data in zip(explorer.figure.axes[0].lines, good, strict=True):
        np.testing.assert_array_equal(line.get_xydata(), data)
    assert_artists_finite(explorer.figure)
    assert "splinelab-status" in explorer._status_html._dom_classes
    assert "last valid state" in explorer._status_html.value
    explorer.move_point(1, (1.0, 2.0))  # a good move clears the status
    assert explorer.status == ""
    assert explorer.error is None


def test_failing_configuration_reverts_the_control():
    explorer = explore_cardinal(POINTS5[:3], ends="duplicate", mode="agg")
    explorer.controls["ends"].value = "control"  # needs 4 points
    assert "needs at least 4 points" in explorer.status
    assert explorer.params["ends"] == "duplicate"
    assert explorer.controls["ends"].value == "duplicate"
    explorer.set(ends="control")
    assert explorer.params["ends"] == "duplicate"


def test_bad_initial_points_raise_clearly():
    with pytest.raises(ValueError, match=r"points must be 2-D, shape \(n, 2\).*\(5, 3\)"):
        explore_bezier(np.zeros((5, 3)), mode="agg")
    with pytest.raises(ValueError, match="with ends='control' needs at least 4 points"):
        explore_cardinal(POINTS5[:3], mode="agg")
    with pytest.raises(ValueError, match="takes at most 12 points, got 13"):
        explore_bezier(np.zeros((13, 2)), mode="agg")
    with pytest.raises(TypeError, match="has no parameter 'degree'"):
        explore_bezier(POINTS5, mode="agg", degree=3)
    with pytest.raises(ValueError, match="mode must be one of 'auto', 'widget'"):
        explore_bezier(POINTS5, mode="svg")


# ------------------------------------------------------------------ readouts per family
def test_linear_readouts():
    explorer = explore_linear(POINTS5, t=0.3, mode="agg")
    r = explorer.readouts
    np.testing.assert_allclose(r["c'(t)"], 4 * (POINTS5[2] - POINTS5[1]))
    assert r["segment"].startswith("1 (P_1 to P_2)")
    assert r["continuity"].startswith("C^0, G^0")
    velocity = explorer.drawings["velocity"].quiver
    np.testing.assert_allclose([velocity.U[0], velocity.V[0]], POINTS5[2] - POINTS5[1])
    panel = explorer.drawings["derivative"]
    np.testing.assert_allclose(panel.lines[0].get_ydata()[0], 4 * (POINTS5[1, 0] - POINTS5[0, 0]))


def test_linear_collinear_equal_steps_are_c1():
    explorer = explore_linear([[0, 0], [1, 1], [2, 2]], mode="agg")
    assert explorer.readouts["continuity"].startswith("C^2, G^2")  # one straight line
    explorer.remove_point(1)
    assert explorer.readouts["continuity"] == "one segment: no joins"


def test_polynomial_readouts_are_the_vandermonde_solution():
    explorer = explore_polynomial(POINTS5, mode="agg")
    nodes = np.linspace(0, 1, 5)
    matrix = sl.vandermonde(nodes)
    np.testing.assert_allclose(
        explorer.readouts["coefficients a_0 … a_N-1"], np.linalg.solve(matrix, POINTS5)
    )
    assert explorer.readouts["condition number"] == pytest.approx(np.linalg.cond(matrix))
    np.testing.assert_array_equal(explorer.readouts["nodes t_i"], nodes)
    assert explorer.readouts["degree"] == 4
    np.testing.assert_array_equal(explorer._node_x.get_xydata(), np.c_[nodes, POINTS5[:, 0]])


def test_polynomial_chebyshev_and_barycentric():
    explorer = explore_polynomial(POINTS5, mode="agg")
    explorer.set(nodes="chebyshev", method="barycentric")
    np.testing.assert_allclose(explorer.readouts["nodes t_i"], sl.chebyshev_nodes(5))
    assert type(explorer.curve).__name__ == "BarycentricPolynomial"
    assert_draws_core(explorer)


def test_polynomial_shows_ill_conditioning_in_the_status():
    points = np.c_[np.linspace(0, 1, 20), np.sin(np.arange(20))]
    explorer = explore_polynomial(points, mode="agg")
    assert "condition number" in explorer.status
    assert explorer.error is None  # a warning, not an error: the figure is drawn
    explorer.set(method="barycentric")
    assert "condition number" not in explorer.status


def test_bezier_readouts_and_levels():
    explorer = explore_bezier(POINTS5, t=0.25, mode="agg")
    r = explorer.readouts
    np.testing.assert_allclose(r["c'(0) = N (P_1 - P_0)"], 4 * (POINTS5[1] - POINTS5[0]))
    np.testing.assert_allclose(r["c'(1) = N (P_N - P_N-1)"], 4 * (POINTS5[4] - POINTS5[3]))
    np.testing.assert_allclose(r["c'(t)"], sl.BezierCurve(POINTS5).derivative(0.25))
    np.testing.assert_allclose(r["weights B_i^N(t)"], sl.bernstein_basis(4, 0.25))
    levels = sl.de_casteljau(POINTS5, 0.25)
    for line, level in zip(explorer.drawings["levels"].lines, levels[1:-1], strict=True):
        np.testing.assert_allclose(line.get_xydata(), level)
        assert line.get_visible()
    explorer.set(levels=False)
    assert not any(line.get_visible() for line in explorer.drawings["levels"].lines)
    explorer.add_point((7, 3))
    assert len(explorer.drawings["bernstein"].lines) == 6  # degree 5 now


def test_cardinal_readouts_tangents_and_handles():
    explorer = explore_cardinal(POINTS5, k=0.25, t=0.1, mode="agg")
    r = explorer.readouts
    np.testing.assert_allclose(r["tangents m_i"], sl.cardinal_tangents(POINTS5, 0.25))
    spline = sl.CardinalSpline(POINTS5, 0.25)
    np.testing.assert_allclose(r["Bézier q_0 … q_3 of the segment"], spline.to_bezier()[0])
    quiver = explorer.drawings["tangents"].quiver
    np.testing.assert_allclose(np.c_[quiver.U, quiver.V], spline.tangents / 3)
    np.testing.assert_allclose(
        explorer.drawings["handles"].markers.get_xydata(), spline.to_bezier()[0]
    )
    assert r["continuity"].startswith("C^1, G^1")
    explorer.set(k=0.0)
    assert explorer.readouts["continuity"].startswith("C^1, G^0")  # zero tangents: a stop


def test_cardinal_closed_and_comb():
    explorer = explore_cardinal(POINTS5, mode="agg")
    explorer.set(closed=True, comb=True)
    assert explorer.curve.closed
    assert explorer.curve.n_segments == 5
    np.testing.assert_array_equal(explorer.drawings["points"].polygon.get_xydata()[-1], POINTS5[0])
    comb = explorer.drawings["comb"]
    assert comb.envelope.get_visible()
    _, tips = plotting.curvature_comb(explorer.curve, 121)
    np.testing.assert_allclose(comb.envelope.get_xydata(), tips)
    assert_draws_core(explorer)
    explorer.set(comb=False)
    assert not comb.envelope.get_visible()


def test_cardinal_minimum_depends_on_ends():
    explorer = explore_cardinal(POINTS5[:4], mode="agg")
    assert not explorer.remove_point(0)
    explorer.set(ends="reflect")
    assert explorer.remove_point(0)
    assert explorer.remove_point(0)
    assert explorer.points.shape == (2, 2)


def test_format_value():
    assert format_value(np.array([1.0, 2.5])) == "(1, 2.5)"
    assert format_value(np.array([[1.0, 2.0], [3.0, 4.0]])) == "[(1, 2), (3, 4)]"
    assert format_value(np.float64(1 / 3)) == "0.3333"
    assert format_value(float("inf")) == "inf"
    assert format_value(np.int64(3)) == "3"
    assert format_value(np.True_) == "True"
    assert format_value("C^1") == "C^1"


def test_readout_html_holds_the_kernel_values(explorer):
    explorer.move_point(1, (1.25, 2.5))
    html = explorer._readout_html.value
    assert f'data-readout="c(t)"><code>{format_value(explorer.readouts["c(t)"])}</code>' in html
    assert "splinelab-readouts" in explorer._readout_html._dom_classes


# ------------------------------------------------------------------ display and modes
def test_mimebundle_leaves_a_png_and_no_html(explorer):
    bundle = explorer._repr_mimebundle_()
    image = Image.open(io.BytesIO(base64.b64decode(bundle["image/png"])))
    width, height = explorer.figure.get_size_inches() * explorer.figure.dpi
    assert image.size == (round(width), round(height))
    view = bundle["application/vnd.jupyter.widget-view+json"]
    assert view["model_id"] == explorer.widget.model_id
    assert bundle["text/plain"] == repr(explorer)
    assert "text/html" not in bundle


def test_repr_names_the_state():
    explorer = explore_cardinal(POINTS5, k=0.3, mode="agg")
    assert repr(explorer) == (
        "CardinalExplorer(5 points, k=0.3, ends='control', closed=False, t=0.5, comb=False)"
    )


def test_inline_mode_renders_images_and_says_once(monkeypatch):
    monkeypatch.setattr(explorer_module, "_inline_notice_shown", False)
    first = explore_bezier(POINTS5, mode="inline")
    second = explore_cardinal(POINTS5, mode="inline")
    assert DRAG_NOTICE in first._notice_html.value
    assert second._notice_html.value == ""
    before = bytes(first._image.value)
    assert before.startswith(b"\x89PNG")
    first.set(t=0.9)
    assert bytes(first._image.value) != before
    np.testing.assert_array_equal(
        np.asarray(Image.open(io.BytesIO(bytes(first._image.value)))),
        np.asarray(Image.open(io.BytesIO(first.to_png()))),
    )


def test_auto_mode_follows_the_backend(monkeypatch):
    assert explore_linear(POINTS5).mode == "inline"  # Agg in the tests
    monkeypatch.setattr(mpl, "get_backend", lambda: "module://ipympl.backend_nbagg")
    explorer = explore_linear(POINTS5)
    assert explorer.mode == "widget"
    from ipympl.backend_nbagg import Canvas

    assert isinstance(explorer.figure.canvas, Canvas)
    assert explorer.figure.canvas in explorer.widget.children
    explorer.close()


def test_projector_style_makes_thicker_lines():
    notebook = explore_bezier(POINTS5, mode="agg", style="notebook")
    projector = explore_bezier(POINTS5, mode="agg", style="projector")
    assert projector.drawings["curve"].line.get_linewidth() == 3.0
    assert notebook.drawings["curve"].line.get_linewidth() == 2.0


def test_agg_mode_pixels_change_with_the_state():
    explorer = explore_cardinal(POINTS5, mode="agg")
    before = np.asarray(explorer.figure.canvas.buffer_rgba()).copy()
    explorer.move_point(2, (3.0, 4.0))
    after = np.asarray(explorer.figure.canvas.buffer_rgba())
    assert (before != after).any()


# ------------------------------------------------------------------ coalescing (ipympl)
@pytest.fixture
def widget_explorer():
    explorer = explore_bezier(POINTS5, mode="widget")
    canvas = explorer.canvas
    for message in ("initialized", "refresh"):  # shown in a browser: the first frame
        canvas._handle_message(canvas, {"type": message}, [])
    yield explorer
    explorer.close()


def browser_answers(explorer):
    """The browser has the frame in flight: it answers ipympl's "draw" event with a "draw"
    request, as its canvas model does."""
    canvas = explorer.canvas
    canvas._handle_message(canvas, {"type": "draw"}, [])


def record_messages(canvas, monkeypatch):
    """What the canvas sends the browser: ``("binary", png)`` or ``(type, message)``."""
    sent = []

    def send(content, buffers=None):
        message = json.loads(content["data"])
        sent.append(("binary", buffers[0]) if buffers else (message["type"], message))

    monkeypatch.setattr(canvas, "send", send)
    return sent


def test_a_burst_of_motion_keeps_one_frame_in_flight(widget_explorer, monkeypatch):
    explorer = widget_explorer
    canvas = explorer.canvas
    # a frozen clock: on a loaded machine 50 events can outlast the stale-frame timeout
    monkeypatch.setattr("splinelab.widgets._canvas.time.perf_counter", lambda: 100.0)
    browser_answers(explorer)  # the fixture's frame arrived
    sent = record_messages(canvas, monkeypatch)
    start = explorer.points[1]
    send_mouse(explorer, "button_press_event", start)
    # the press's frame (the highlight) is drawn and sent at once, then the "draw" event
    # that the browser answers once it has it
    assert [kind for kind, _ in sent] == ["binary", "draw"]
    del sent[:]
    computed = []
    compute = explorer.compute
    monkeypatch.setattr(explorer, "compute", lambda *a: computed.append(1) or compute(*a))
    readouts = explorer._readout_html.value
    coalesced = explorer.canvas.frames_coalesced
    for s in range(1, 51):
        send_mouse(explorer, "motion_notify_event", start + np.array([0.02, 0.01]) * s)
    assert sent == []  # a frame is in flight: nothing is drawn or sent
    assert explorer.canvas.frames_coalesced == coalesced + 50
    assert computed == []  # latest wins: nothing is computed before the frame is due
    np.testing.assert_array_equal(explorer.points[1], start)
    assert explorer._readout_html.value == readouts  # readouts wait for the figure
    browser_answers(explorer)  # the press's frame arrived: the newest state goes
    assert computed == [1]
    assert [kind for kind, _ in sent] == ["binary", "draw"]
    np.testing.assert_allclose(explorer.points[1], start + np.array([1.0, 0.5]), atol=1e-9)
    assert explorer._readout_html.value != readouts
    assert_draws_core(explorer)
    del sent[:]
    browser_answers(explorer)  # nothing new: nothing is sent
    assert sent == []
    send_mouse(explorer, "motion_notify_event", start + np.array([1.1, 0.6]))
    assert [kind for kind, _ in sent] == ["binary", "draw"]  # nothing in flight: at once
    del sent[:]
    send_mouse(explorer, "button_release_event", start + np.array([1.1, 0.6]))
    assert [kind for kind, _ in sent] == ["binary", "draw"]  # the release: always at once


def test_a_frame_whose_answer_is_lost_is_sent_again(widget_explorer):
    explorer = widget_explorer
    canvas = explorer.canvas
    sent = canvas.frames_sent
    explorer.set(t=0.1)  # the fixture's frame is in flight, its answer never comes
    explorer.set(t=0.2)
    assert canvas.frames_sent == sent
    canvas._pending_since -= 1.0  # longer ago than STALE_FRAME_SECONDS
    explorer.set(t=0.3)
    assert canvas.frames_sent == sent + 1
    assert 'data-readout="t"><code>0.3<' in explorer._readout_html.value


def test_a_due_frame_is_sent_without_an_answer_or_more_input(widget_explorer, monkeypatch):
    import asyncio

    explorer = widget_explorer
    canvas = explorer.canvas
    monkeypatch.setattr("splinelab.widgets._canvas.STALE_FRAME_SECONDS", 0.05)

    async def last_input_then_silence():
        canvas._pending_since = time.perf_counter()  # the fixture's frame: just sent
        sent = canvas.frames_sent
        explorer.controls["t"].value = 0.25  # the last input; no answer, nothing more
        assert canvas.frames_sent == sent
        await asyncio.sleep(0.3)
        return canvas.frames_sent - sent

    assert asyncio.run(last_input_then_silence()) == 1
    assert explorer.params["t"] == 0.25
    assert 'data-readout="t"><code>0.25<' in explorer._readout_html.value


def test_widget_mode_ignores_the_mouse_while_zooming(widget_explorer):
    explorer = widget_explorer
    explorer.figure.canvas.toolbar.mode = "zoom rect"
    before = explorer.points
    drag(explorer, 1, (2.0, 2.0))
    np.testing.assert_array_equal(explorer.points, before)


def test_widget_mode_scales_the_pick_radius_with_the_pixel_ratio(widget_explorer):
    explorer = widget_explorer
    explorer.figure.canvas._device_pixel_ratio = 2.0
    assert explorer._pixel_radius() == 2 * explorer.pick_radius


def test_handler_errors_go_to_the_status_line(explorer, monkeypatch):
    def broken(event):
        raise RuntimeError("boom")

    monkeypatch.setattr(explorer, "_on_press", broken)
    send_mouse(explorer, "button_press_event", explorer.points[0])
    assert explorer.status.startswith("RuntimeError: boom")


def test_a_release_outside_the_figure_ends_the_drag():
    # ipympl reports the pressed buttons with every motion; a release outside the canvas
    # sends no release event, so the next motion without the button must end the drag
    explorer = explore_linear(POINTS5, mode="agg")
    start = explorer.points[1].copy()
    send_mouse(explorer, "button_press_event", start)
    canvas = explorer.figure.canvas
    x, y = explorer.figure.axes[0].transData.transform(start + 0.5)
    held = MouseEvent("motion_notify_event", canvas, x, y, buttons={MouseButton.LEFT})
    canvas.callbacks.process("motion_notify_event", held)
    np.testing.assert_allclose(explorer.points[1], start + 0.5)
    x, y = explorer.figure.axes[0].transData.transform(start + 1.0)
    free = MouseEvent("motion_notify_event", canvas, x, y, buttons=set())
    canvas.callbacks.process("motion_notify_event", free)
    np.testing.assert_allclose(explorer.points[1], start + 0.5)  # no longer glued to the mouse
    assert explorer._drag_index is None


def test_a_resize_lays_the_figure_out_again(monkeypatch):
    from matplotlib.backend_bases import ResizeEvent

    explorer = explore_linear(POINTS5, mode="agg")
    figure = explorer.figure
    layouts = []
    monkeypatch.setattr(explorer._layout, "execute", lambda fig: layouts.append(fig))
    figure.set_size_inches(4.0, 3.0)  # what ipympl does when the notebook is narrower
    figure.canvas.callbacks.process("resize_event", ResizeEvent("resize_event", figure.canvas))
    assert layouts
    assert all(f is figure for f in layouts)
    assert explorer.status == ""


def test_widget_mode_saves_the_figure_image_for_pages_without_a_kernel(widget_explorer):
    # The saved widget state (the offline HTML edition) draws the canvas from _data_url.
    widget_explorer.move_point(1, (1.5, 2.5))
    bundle = widget_explorer._repr_mimebundle_()
    canvas = widget_explorer.figure.canvas
    prefix = "data:image/png;base64,"
    assert canvas._data_url == prefix + bundle["image/png"]
    image = Image.open(io.BytesIO(base64.b64decode(canvas._data_url[len(prefix) :])))
    assert np.allclose(canvas._size, image.size)
    state = canvas.get_state()
    assert state["_data_url"] == canvas._data_url


@pytest.mark.parametrize("factory", [explore_linear, explore_polynomial, explore_cardinal])
def test_every_explorer_ends_a_drag_that_leaves_the_figure_and_refits(factory):
    from matplotlib.backend_bases import LocationEvent

    explorer = factory(POINTS5, mode="agg")
    ax = explorer.figure.axes[0]
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    send_mouse(explorer, "button_press_event", explorer.points[-1])
    edge = (x1 + 0.05 * (x1 - x0), explorer.points[-1][1])  # past the axes' right edge
    send_mouse(explorer, "motion_notify_event", edge)
    assert explorer.dragging
    x, y = ax.transData.transform(edge)
    leave = LocationEvent("figure_leave_event", explorer.figure.canvas, x + 40, y)
    explorer.figure.canvas.callbacks.process("figure_leave_event", leave)
    assert not explorer.dragging  # no release comes from outside the canvas
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    low, high = explorer.points.min(axis=0), explorer.points.max(axis=0)
    assert x0 <= low[0]
    assert y0 <= low[1]
    assert high[0] <= x1
    assert high[1] <= y1
    assert explorer.status == ""


@pytest.mark.parametrize("factory", [explore_linear, explore_cardinal])
def test_readout_names_carry_sub_and_superscripts_and_keys_stay_plain(factory):
    explorer = factory(POINTS5, mode="agg")
    html = explorer._readout_html.value
    headers = re.findall(r"<th[^>]*>(.*?)</th>", html)
    assert headers == [readout_name_html(name) for name in explorer.readouts]
    typeset = [name for name in explorer.readouts if any(c in name for c in "_^'")]
    assert typeset, "the explorer shows no name with a script or a prime"
    for name in typeset:
        assert readout_name_html(name) != escape(name)  # P_i as P<sub>i</sub>, c' as c′
        assert f'data-readout="{escape(name)}"' in html


def test_a_long_control_label_is_not_cut_to_an_ellipsis():
    from splinelab.widgets._controls import Choice, Slider

    long = Slider("fov", 20.0, 160.0, 5.0, 70.0, "view angle °").make_widget(70.0)
    assert long.description == "view angle °"
    assert long.style.description_width == "initial"  # as wide as the text
    short = Slider("t", 0.0, 1.0, 0.01, 0.5).make_widget(0.5)
    assert short.description == "t"
    assert short.style.description_width == ""  # the shared label column: rows align
    dropdown = Choice("curve", ("a", "b"), "a", "the parametrization").make_widget("a")
    assert dropdown.style.description_width == "initial"


@pytest.mark.parametrize("factory", [explore_linear, explore_cardinal])
def test_a_drag_past_the_canvas_follows_the_pointer_and_refits_once_at_the_release(factory):
    # in the page the canvas captures the pointer for a drag: moves keep coming from
    # beyond its edges, in pixels outside the figure, and the release too
    from splinelab.widgets._layout import view_limits

    explorer = factory(POINTS5, mode="agg")
    ax = explorer.figure.axes[0]
    before = view_limits(explorer.figure)
    width = explorer.figure.bbox.width
    x, y = ax.transData.transform(explorer.points[-1])
    send_mouse(explorer, "button_press_event", (x, y), pixels=True)
    for step in range(1, 5):
        pointer = (width + 80.0 * step, y - 30.0 * step)  # right of the figure, and lower
        send_mouse(explorer, "motion_notify_event", pointer, pixels=True)
        assert explorer.dragging
        assert view_limits(explorer.figure) == before  # the view holds during the drag
        np.testing.assert_allclose(ax.transData.transform(explorer.points[-1]), pointer, atol=1.0)
        assert explorer._highlight.get_visible()  # the ring shows it, past the axes too
    target = explorer.points[-1]
    send_mouse(explorer, "button_release_event", pointer, pixels=True)
    assert not explorer.dragging
    np.testing.assert_allclose(explorer.points[-1], target)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    low, high = explorer.points.min(axis=0), explorer.points.max(axis=0)
    assert x0 <= low[0]
    assert high[0] <= x1
    assert y0 <= low[1]
    assert high[1] <= y1
    assert explorer.status == ""


def test_the_readme_example_of_a_new_explorer_runs_and_follows_its_slider_and_points():
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    section = text.split("### The widgets, and how to write a new explorer", 1)[1]
    code = section.split("```python\n", 1)[1].split("```", 1)[0]
    code = code.replace("]])  # show it", "]], mode='agg')  # show it")
    names: dict = {}
    exec(compile(code, "README.md", "exec"), names)
    explorer = names["explorer"]
    explorer.set(t=1.25)  # beyond b: extrapolation
    np.testing.assert_allclose(explorer.readouts["c"], [5.0, 2.5])
    explorer.move_point(1, (5.0, 1.0))
    np.testing.assert_allclose(explorer.readouts["c"], [6.25, 1.25])
    assert explorer.status == ""
    assert explorer.blits + explorer.draws >= 2
