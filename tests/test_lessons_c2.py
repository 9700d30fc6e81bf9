"""Lesson 06's kernel-drawn explorer (the rational arc) draws
what the core computes: after .set its readouts agree with the core and
with scipy; bad arguments name themselves. The live figures: ``test_live_c2.py``."""

import math

import matplotlib
import numpy as np
import pytest
from explorer_helpers import assert_artists_finite, send_mouse, texts_cut_off

import splinelab as sl
from splinelab import widgets
from splinelab.widgets import (
    explore_rational_arc,
)
from splinelab.widgets.lessons_c2 import WAVE

FACTORIES = {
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


def test_the_strain_k_of_the_c2_families_is_clear():
    points = WAVE[:6]
    assert sl.KochanekBartels(points, tension=0.2).k == pytest.approx(0.4)
    assert sl.KochanekBartels(points).k == sl.catmull_rom(points).k == 0.5
    with pytest.raises(AttributeError, match="continuity = bias = 0"):
        _ = sl.KochanekBartels(points, bias=0.1).k
    with pytest.raises(AttributeError, match="differs from point to point"):
        _ = sl.KochanekBartels(points, tension=np.linspace(0, 0.5, 6)).k
    with pytest.raises(AttributeError, match="CubicSpline has no strain k"):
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
