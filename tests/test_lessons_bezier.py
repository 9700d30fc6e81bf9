"""Lesson 03's explorers draw what the core computes, after .set, .move_point and
synthesized drags; degenerate inputs end in the status line, never in an artist."""

from unittest import mock

import ipywidgets
import matplotlib.colors
import numpy as np
import pytest
from explorer_helpers import assert_artists_finite, drag, send_mouse
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from test_widgets_properties import point_sets

import splinelab as sl
from splinelab import plotting
from splinelab.bezier import polygon_distance, subdivide
from splinelab.geometry import convex_hull, distance_outside, line_crossings
from splinelab.widgets import (
    DeCasteljauExplorer,
    Explorer,
    explore_affine,
    explore_bernstein,
    explore_bezier,
    explore_hodograph,
    explore_hull,
    explore_quadratic,
    explore_subdivision,
    explore_variation,
)
from splinelab.widgets._html import readout_name_html

P = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
Q = np.array([[0.0, 0.0], [2.0, 3.0], [4.0, 0.0]])
ZIGZAG = np.array([[0, 0], [1, 3], [2, -2], [3, 3], [4, 0]], float)


def samples_of(curve):
    return plotting.sample_curve(curve, 256)[1]


def assert_all_finite(explorer):
    """Lines, quivers, collections, patches, labels: nothing non-finite anywhere."""
    assert_artists_finite(explorer.figure)
    for ax in explorer.figure.axes:
        for patch in ax.patches:
            xy = patch.get_xy() if hasattr(patch, "get_xy") else np.zeros(2)
            assert np.isfinite(xy).all()
            if hasattr(patch, "get_height"):
                assert np.isfinite(patch.get_height())
        for text in ax.texts:
            assert np.isfinite(getattr(text, "xy", text.get_position())).all()
        for collection in ax.collections:
            assert np.isfinite(collection.get_offsets()).all()


# ----------------------------------------------------------------------- de Casteljau
def shown_labels(e, name="labels"):
    """The visible labels of a drawing after a full draw: [(text, window extent)]."""
    e.figure.canvas.draw()
    renderer = e.figure.canvas.get_renderer()
    texts = [t for t in e.drawings[name].texts if t.get_visible()]
    return [(t.get_text(), t.get_window_extent(renderer)) for t in texts]


def assert_readable(e, name="labels"):
    """No two labels overlap, each lies inside the axes and covers no control point."""
    labels = shown_labels(e, name)
    ax = e.figure.axes[0]
    frame = ax.bbox
    points = ax.transData.transform(e.points)
    for i, (text, box) in enumerate(labels):
        assert frame.x0 - 0.5 <= box.x0, text
        assert box.x1 <= frame.x1 + 0.5, text
        assert frame.y0 - 0.5 <= box.y0, text
        assert box.y1 <= frame.y1 + 0.5, text
        inside = (
            (points[:, 0] > box.x0) & (points[:, 0] < box.x1)
            & (points[:, 1] > box.y0) & (points[:, 1] < box.y1)
        )  # fmt: skip
        assert not inside.any(), f"{text} covers a control point"
        for other, second in labels[i + 1 :]:
            overlap = min(box.x1, second.x1) - max(box.x0, second.x0) > 0.5 and (
                min(box.y1, second.y1) - max(box.y0, second.y0) > 0.5
            )
            assert not overlap, f"{text} overlaps {other}"
    return [text for text, _ in labels]


def test_explore_bezier_is_the_lessons_explorer_with_play_and_labels():
    e = explore_bezier(P, t=0.25, mode="agg")
    assert isinstance(e, DeCasteljauExplorer)
    assert e.play in e.widget.children[0].children
    levels = sl.de_casteljau(P, 0.25)
    for line, level in zip(e.drawings["levels"].lines, levels[1:-1], strict=True):
        np.testing.assert_allclose(line.get_xydata(), level)
    np.testing.assert_allclose(e.drawings["levels"].point.get_xydata(), levels[-1])
    names = assert_readable(e)
    assert sorted(names) == sorted(
        [
            "$c(t)$",
            "$P_{0}$",
            "$P_{1}$",
            "$P_{2}$",
            "$P_{3}$",
            "$P_{0}^{(1)}$",
            "$P_{1}^{(1)}$",
            "$P_{2}^{(1)}$",
            "$P_{0}^{(2)}$",
            "$P_{1}^{(2)}$",
            "$c'(t)/N$",
        ]
    )  # fmt: skip: at t = 1/4 every point of the cubic's cascade has room for its name
    (c,) = [t for t in e.drawings["labels"].texts if t.get_text() == "$c(t)$"]
    np.testing.assert_allclose(c.xy, levels[-1][0])
    e.play.value = 60  # the play button drives t
    assert e.params["t"] == pytest.approx(0.6)
    assert e.controls["t"].value == pytest.approx(0.6)
    e.set(t=0.3)
    assert e.play.value == 30
    np.testing.assert_allclose(e.drawings["levels"].point.get_xydata(), [sl.BezierCurve(P)(0.3)])


def test_de_casteljau_labels_join_the_names_of_one_point_at_the_ends():
    e = explore_bezier(P, t=0.0, mode="agg")
    names = assert_readable(e)
    assert "$P_{0} = P_{0}^{(1)} = P_{0}^{(2)} = c(t)$" in names
    assert "$P_{3}$" in names
    e.set(t=1.0)
    names = assert_readable(e)
    assert "$P_{3} = P_{2}^{(1)} = P_{1}^{(2)} = c(t)$" in names
    assert "$P_{2} = P_{1}^{(1)} = P_{0}^{(2)}$" in names
    assert "$P_{1} = P_{0}^{(1)}$" in names
    quartic = explore_bezier(ZIGZAG6[:5], t=0.0, mode="agg")
    names = assert_readable(quartic)
    assert r"$P_{0} = P_{0}^{(1)} = \dots = P_{0}^{(3)} = c(t)$" in names  # long: shortened
    six = explore_bezier(ZIGZAG6, t=0.0, mode="agg")  # one label a level: P_0 and c(t)
    assert "$P_{0} = c(t)$" in assert_readable(six)


ZIGZAG6 = np.c_[np.arange(7.0), [0, 2, -1, 3, 0, 2, 0]]
ZIGZAG12 = np.c_[np.linspace(0, 6, 12), 2 * np.sin(np.arange(12))]


@pytest.mark.parametrize(
    ("points", "t"),
    [(P, 0.5), (ZIGZAG6, 0.0), (ZIGZAG6, 0.4), (ZIGZAG6, 1.0), (ZIGZAG12, 0.5), (ZIGZAG12, 0.97)],
)
def test_de_casteljau_labels_never_overlap(points, t):
    e = explore_bezier(points, t=t, mode="agg")
    names = assert_readable(e)
    assert any("c(t)" in name for name in names)  # c(t) is always named
    if len(points) > 5:  # one label a level, in the level's colour
        for text in e.drawings["labels"].texts:
            if text.get_visible() and text.get_text().startswith("level "):
                r = int(text.get_text().split()[1])
                assert text.get_color() == e.drawings["levels"].lines[r - 1].get_color()
    drag(e, 1, e.points[2] + [0.05, 0.05])  # a point dragged next to its neighbour
    assert_readable(e)
    e.set(levels=False)
    names = assert_readable(e)
    assert not any("^{(" in name or name.startswith("level") for name in names)


def test_explore_bezier_reaches_degree_8_by_clicks_and_labels_levels():
    e = explore_bezier(P, mode="agg")
    for xy in ((0.5, 0.2), (1.5, 0.4), (2.5, 0.6), (3.5, 0.2), (2.0, 1.0)):
        send_mouse(e, "button_press_event", xy)
        send_mouse(e, "button_release_event", xy)
    assert e.points.shape == (9, 2)
    levels = sl.de_casteljau(e.points, e.params["t"])
    assert len(e.drawings["levels"].lines) == 7
    for line, level in zip(e.drawings["levels"].lines, levels[1:-1], strict=True):
        np.testing.assert_allclose(line.get_xydata(), level)
    names = assert_readable(e)
    assert not any("^{(" in name for name in names)  # one label a level at high degree
    assert any(name.startswith("level ") for name in names)
    send_mouse(e, "button_press_event", e.points[4], shift=True)
    assert e.points.shape == (8, 2)


# ----------------------------------------------------------------------- quadratic
def html_values(widget):
    """The values of every HTML widget inside ``widget``."""
    if isinstance(widget, ipywidgets.HTML):
        yield widget.value
    for child in getattr(widget, "children", ()):
        yield from html_values(child)


def test_quadratic_expansion_follows_t_and_drags():
    e = explore_quadratic(Q, t=0.3, mode="agg")
    assert "0.49·(0, 0) + 0.42·(2, 3) + 0.09·(4, 0)" in e.expansion.value
    assert "(1.2, 1.26)" in e.expansion.value
    # every number once: beside the figure, not again in a table below it
    assert [v for v in html_values(e.widget) if "(1.2, 1.26)" in v] == [e.expansion.value]
    assert (
        "P<sub>0</sub><sup>(1)</sup> = (1−t) P<sub>0</sub> + t P<sub>1</sub>" in e.expansion.value
    )
    drag(e, 1, (2.5, 2.8))
    p = e.points
    np.testing.assert_allclose(p[1], [2.5, 2.8], atol=1e-9)
    e.set(t=0.6)
    w = np.array([0.16, 0.48, 0.36])
    np.testing.assert_allclose(e.readouts["weights (1-t)², 2t(1-t), t²"], w)
    np.testing.assert_allclose(e.readouts["c(t)"], w @ p)
    np.testing.assert_allclose(e.drawings["cursor"].marker.get_xydata(), [sl.BezierCurve(p)(0.6)])
    np.testing.assert_allclose(
        e.drawings["level"].items[0].get_xydata(), sl.de_casteljau(p, 0.6)[1]
    )
    # the arrows: c'(0)/2 = P_1 - P_0 leaving P_0, c'(1)/2 = P_2 - P_1 arriving at P_2
    quiver = e.drawings["tangents"].quiver
    np.testing.assert_allclose(np.c_[quiver.U, quiver.V], [p[1] - p[0], p[2] - p[1]])
    np.testing.assert_allclose(quiver.get_offsets(), p[:2])
    np.testing.assert_allclose(e.readouts["c'(0) = 2 (P_1 - P_0)"], 2 * (p[1] - p[0]))
    assert e.widget.children[1].children[1] is e.expansion
    assert not e.add_point((1.0, 1.0))  # three points, always
    assert_readable(e)


def test_quadratic_axes_fit_the_points_and_the_curve():
    e = explore_quadratic(Q, t=0.3, mode="agg")
    ax = e.figure.axes[0]
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    assert x0 < 0  # everything in view
    assert y0 < 0
    assert x1 > 4
    assert y1 > 3
    assert x1 - x0 < 1.5 * 4  # and no empty half of the axes
    assert y1 - y0 < 1.5 * 3


# ----------------------------------------------------------------------- Bernstein
def bar_heights(e) -> np.ndarray:
    """The heights of the bars the figure shows (the weights ``B_i^N(t)`` drawn)."""
    patches = e.drawings["bars"].items[:-1]
    return np.array([p.get_height() for p in patches if p.get_visible()])


def test_bernstein_bars_are_the_basis_and_sum_to_one():
    e = explore_bernstein(degree=3, t=0.3, mode="agg")
    np.testing.assert_allclose(bar_heights(e), sl.bernstein_basis(3, 0.3))
    assert e.readouts["sum of weights"] == pytest.approx(1.0)
    for degree in (1, 5, 8):
        e.set(degree=degree, t=0.7)
        assert e.points.shape == (degree + 1, 2)
        np.testing.assert_allclose(bar_heights(e), sl.bernstein_basis(degree, 0.7))
        assert bar_heights(e).sum() == pytest.approx(1.0)
        np.testing.assert_allclose(
            e.drawings["cursor"].marker.get_xydata(), [sl.BezierCurve(e.points)(0.7)]
        )
        assert len(e.drawings["bernstein"].lines) == degree + 1
    text = e.drawings["bars"].items[-1].get_text()
    assert text == "sum = 1"


def test_bernstein_keeps_each_degrees_polygon_and_clicks_change_the_degree():
    e = explore_bernstein(degree=3, mode="agg")
    drag(e, 1, (1.0, 4.0))
    dragged = e.points
    e.set(degree=5)
    e.set(degree=3)
    np.testing.assert_array_equal(e.points, dragged)
    assert e.add_point((2.0, 0.5))
    assert e.params["degree"] == 4
    assert e.controls["degree"].value == 4
    np.testing.assert_allclose(bar_heights(e), sl.bernstein_basis(4, e.params["t"]))
    assert e.remove_point(0)
    assert e.params["degree"] == 3
    halo = e.drawings["halo"].items[0]
    np.testing.assert_allclose(halo.get_offsets(), e.points)
    with pytest.raises(ValueError, match="degree"):
        explore_bernstein(degree=9)
    with pytest.raises(ValueError, match="degree \\+ 1 = 4"):
        explore_bernstein(degree=3, points=P[:3])


# ----------------------------------------------------------------------- hodograph
def test_hodograph_panel_is_the_derivative_curve():
    e = explore_hodograph(P, t=0.5, mode="agg")
    drag(e, 2, (3.5, 3.0))
    e.set(t=0.2)
    curve = sl.BezierCurve(e.points)
    hodograph = curve.hodograph()
    np.testing.assert_allclose(e.drawings["hodograph"].line.get_xydata(), samples_of(hodograph))
    np.testing.assert_allclose(
        e.drawings["hodograph points"].markers.get_xydata(), 3 * np.diff(e.points, axis=0)
    )
    np.testing.assert_allclose(
        e.drawings["derivative"].marker.get_xydata(), [curve.derivative(0.2)]
    )
    ends = e.drawings["ends"]
    np.testing.assert_allclose(
        np.c_[ends.quiver.U, ends.quiver.V] * 3, [curve.derivative(0.0), curve.derivative(1.0)]
    )
    e.remove_point(1)
    e.remove_point(1)  # a line: the hodograph is one point
    np.testing.assert_allclose(
        e.drawings["derivative"].marker.get_xydata(), [e.points[1] - e.points[0]]
    )


def test_hodograph_arrows_stay_in_view():
    """c'(1)/N starts at P_N and points away from the curve: its tip is in the view too."""
    e = explore_hodograph(P, t=0.5, mode="agg")
    drag(e, 2, (3.5, 2.4))
    ax = e.figure.axes[0]
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    for name in ("ends", "velocity"):
        quiver = e.drawings[name].quiver
        tips = quiver.get_offsets() + np.c_[quiver.U, quiver.V]
        assert ((tips[:, 0] >= x0) & (tips[:, 0] <= x1)).all(), (name, tips, (x0, x1))
        assert ((tips[:, 1] >= y0) & (tips[:, 1] <= y1)).all(), (name, tips, (y0, y1))
    ends = e.drawings["ends"].quiver
    p = e.points
    np.testing.assert_allclose(ends.get_offsets() + np.c_[ends.U, ends.V], [p[1], 2 * p[3] - p[2]])


# ----------------------------------------------------------------------- affine
@pytest.mark.parametrize(
    "params",
    [{}, {"angle": -135.0, "scale_x": 2.5, "scale_y": 0.25, "shear": -1.0, "tx": -8, "ty": 3}],
)
def test_affine_invariance_to_rounding(params):
    e = explore_affine(P, mode="agg", **params)
    drag(e, 1, (0.5, 3.0))
    assert e.readouts["max |curve(AP + b) - (A c + b)|"] <= 1e-12
    a, b = e.readouts["A"], e.readouts["b"]
    moved = sl.BezierCurve(e.points @ a.T + b)
    np.testing.assert_allclose(e.drawings["curve"].line.get_xydata(), samples_of(moved))
    dots = e.drawings["dots"].items[0].get_xydata()
    np.testing.assert_allclose(dots, samples_of(sl.BezierCurve(e.points))[::8] @ a.T + b)
    np.testing.assert_allclose(dots, moved(np.linspace(0, 1, 256))[::8], atol=1e-12)


# ----------------------------------------------------------------------- variation
def test_line_crossings_counts():
    zig = np.array([[0, 0], [1, 2], [2, 0], [3, 2], [4, 0]], float)
    assert line_crossings(zig, (0, 1), (4, 1))[0] == 4
    assert line_crossings(zig, (0, 2), (4, 2))[0] == 0  # touches the peaks only
    count, where = line_crossings(zig, (1, -1), (1, 5))  # through the vertex (1, 2): once
    assert count == 1
    np.testing.assert_allclose(where, [[1, 2]])
    assert line_crossings(zig, (1, 1), (1, 1))[0] == 0  # no line


def test_variation_known_configuration():
    e = explore_variation(ZIGZAG, line=[[0, 0.3], [4, 0.3]], mode="agg")
    assert e.readouts["crossings: control polygon"] == 4
    assert e.readouts["crossings: curve"] == 2
    assert e.readouts["curve ≤ polygon"] is True
    line = e.drawings["line"].items[0].get_xydata()
    xlim = e.figure.axes[0].get_xlim()
    assert line[:, 0].min() < xlim[0]
    assert line[:, 0].max() > xlim[1]
    np.testing.assert_allclose(line[:, 1], 0.3)
    drag(e, 6, (4.0, -1.0))  # the second handle: a sloping line
    np.testing.assert_allclose(e.handles[1], [4.0, -1.0], atol=1e-9)
    dense = sl.BezierCurve(ZIGZAG)(np.linspace(0, 1, 1024))
    assert e.readouts["crossings: curve"] == line_crossings(dense, *e.handles)[0]
    assert not e.remove_point(5)
    assert "handles" in e.status
    assert e.add_point((5.0, 1.0))
    assert e.control_points.shape == (6, 2)
    assert e.handles.shape == (2, 2)
    e.move_point(7, e.points[6])
    assert "coincide" in e.status


@settings(max_examples=40, deadline=None, derandomize=True)
@given(
    line=st.lists(st.floats(-4, 6, allow_nan=False), min_size=4, max_size=4),
    wiggle=st.lists(st.floats(-3, 3, allow_nan=False), min_size=5, max_size=5),
)
def test_variation_diminishing_under_any_line(line, wiggle):
    control = np.c_[np.arange(5.0), wiggle]
    a, b = np.reshape(line, (2, 2))
    dense = sl.BezierCurve(control)(np.linspace(0, 1, 1024))
    assert line_crossings(dense, a, b)[0] <= line_crossings(control, a, b)[0]


# ----------------------------------------------------------------------- hull
def test_convex_hull_monotone_chain():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.5, 0]])
    np.testing.assert_allclose(convex_hull(square), [[0, 0], [1, 0], [1, 1], [0, 1]])
    np.testing.assert_allclose(convex_hull([[0, 0], [1, 1], [2, 2]]), [[0, 0], [2, 2]])
    np.testing.assert_allclose(convex_hull([[3, 3], [3, 3]]), [[3, 3]])
    assert distance_outside([[2.0, 0.5]], square[:4]) == pytest.approx(1.0)
    assert distance_outside([[3.0, 4.0]], [[0.0, 0.0]]) == pytest.approx(5.0)
    assert distance_outside([[1.0, 1.0]], [[0.0, 0.0], [2.0, 0.0]]) == pytest.approx(1.0)


def test_hull_holds_the_curve_and_collinear_gives_constant_speed():
    e = explore_hull(P, mode="agg")
    assert e.readouts["curve inside the hull"] is True
    hull = e.drawings["hull"].items[0].get_xy()
    assert distance_outside(samples_of(sl.BezierCurve(P)), hull) <= 1e-12
    drag(e, 1, (-1.0, 3.0))
    assert e.readouts["curve inside the hull"] is True
    moved = e.points
    e.set(collinear=True)
    expected = P[0] + np.linspace(0, 1, 4)[:, None] * (P[-1] - P[0])
    np.testing.assert_allclose(e.points, expected)
    assert e.readouts["evenly spaced on a line"] is True
    speed = np.linalg.norm(P[-1] - P[0])
    assert e.readouts["speed |c'(t)|: min"] == pytest.approx(speed)
    assert e.readouts["speed |c'(t)|: max"] == pytest.approx(speed)
    ticks = e.drawings["ticks"].items[0].get_xydata()
    np.testing.assert_allclose(np.diff(ticks, axis=0), (P[-1] - P[0]) / 20 + 0 * ticks[1:])
    e.set(collinear=False)
    np.testing.assert_array_equal(e.points, moved)
    assert e.controls["collinear"].value is False
    snapped = explore_hull(P, collinear=True, mode="agg")
    np.testing.assert_allclose(snapped.points, expected)
    snapped.reset()
    np.testing.assert_allclose(snapped.points, expected)


def test_hull_dragging_a_snapped_point_unticks_collinear():
    e = explore_hull(P, collinear=True, mode="agg")
    assert e.controls["collinear"].value is True
    snapped = e.points
    drag(e, 1, (1.3, 0.5))
    assert e.params["collinear"] is False
    assert e.controls["collinear"].value is False  # the checkbox follows the points
    assert e.readouts["evenly spaced on a line"] is False
    np.testing.assert_allclose(e.points[1], [1.3, 0.5], atol=1e-9)
    np.testing.assert_allclose(e.points[[0, 2, 3]], snapped[[0, 2, 3]])
    e.controls["collinear"].value = True  # ticking again snaps the dragged points
    np.testing.assert_allclose(e.points, snapped)
    e.controls["collinear"].value = False  # and unticking brings the dragged ones back
    np.testing.assert_allclose(e.points[1], [1.3, 0.5], atol=1e-9)
    e.set(collinear=True)
    assert e.add_point((5.0, 1.0))  # a new point: not collinear any more
    assert e.controls["collinear"].value is False
    assert e.points.shape == (5, 2)


# ----------------------------------------------------------------------- subdivision
def test_subdivision_halves_trace_the_curve_and_elevation_changes_nothing():
    e = explore_subdivision(P, t=0.3, mode="agg")
    left, right = sl.BezierCurve(P).split(0.3)
    segments = e.drawings["pieces"].items[0].get_segments()
    np.testing.assert_allclose(segments[0], left.control_points)
    np.testing.assert_allclose(segments[1], right.control_points)
    for line, level in zip(e.drawings["levels"].lines, sl.de_casteljau(P, 0.3)[1:-1], strict=True):
        np.testing.assert_allclose(line.get_xydata(), level)
    e.set(depth=3, elevate=4)
    assert e.readouts["pieces"] == 16
    segments = e.drawings["pieces"].items[0].get_segments()
    assert len(segments) == 16
    for polygon, (_, a, b, _) in zip(segments, subdivide(sl.BezierCurve(P), 0.3, 3), strict=True):
        u = np.linspace(0, 1, 17)  # each drawn polygon's curve traces its part of the curve
        np.testing.assert_allclose(
            sl.BezierCurve(polygon)(u), sl.BezierCurve(P)(a + u * (b - a)), atol=1e-12
        )
    assert e.readouts["control points of the pieces"] == 64
    assert e.readouts["max distance elevated ↔ curve"] <= 1e-12
    elevated = sl.BezierCurve(P).elevate().elevate().elevate().elevate()
    np.testing.assert_allclose(
        e.drawings["elevated"].items[0].get_xydata(), elevated.control_points
    )
    assert e.readouts["control points after elevation"] == 8
    e.set(elevate=0)
    assert not e.drawings["elevated"].items[0].get_visible()


def test_subdivision_has_a_legend_and_says_what_depth_does():
    e = explore_subdivision(P, t=0.5, mode="agg")
    assert e.explanation in e.widget.children[0].children  # beside the sliders
    assert (
        "depth 0</b>: split at t, not halved further: 2 pieces of degree 3" in e.explanation.value
    )
    assert "8 control points in all" in e.explanation.value
    e.set(depth=2)
    assert "each part halved 2 times more" in e.explanation.value
    assert "8 pieces of degree 3, 32 control points in all" in e.explanation.value
    legend = e.figure.axes[0].get_legend()
    labels = [t.get_text() for t in legend.get_texts()]
    assert labels == [
        "the curve", "control polygon", "levels at t", "pieces of [0, t]",
        "pieces of [t, 1]", "elevated polygon",
    ]  # fmt: skip
    hexes = [matplotlib.colors.to_hex(h.get_color()) for h in legend.legend_handles]
    colors = dict(zip(labels, hexes, strict=True))
    segments = e.drawings["pieces"].items[0]
    left = matplotlib.colors.to_hex(segments.get_colors()[0])
    right = matplotlib.colors.to_hex(segments.get_colors()[-1])
    assert (left, right) == (colors["pieces of [0, t]"], colors["pieces of [t, 1]"])
    elevated = matplotlib.colors.to_hex(e.drawings["elevated"].items[0].get_color())
    assert elevated == colors["elevated polygon"]
    for line in e.drawings["levels"].lines:  # the levels never wear a piece's colour
        assert matplotlib.colors.to_hex(line.get_color()) == colors["levels at t"]
    assert len(set(colors.values())) == len(colors)
    e.figure.canvas.draw()  # the legend is inside the figure, not cut off
    box = legend.get_window_extent(e.figure.canvas.get_renderer())
    assert box.x1 <= e.figure.bbox.x1
    assert box.y1 <= e.figure.bbox.y1
    assert box.x0 >= e.figure.axes[0].bbox.x1  # beside the axes, over nothing


DISTANCE = "control polygons ↔ curve: max distance"
RATIO = "divided by, from one halving less"


def test_subdivision_shows_the_polygons_closing_in_about_four_times_a_depth():
    e = explore_subdivision(P, t=0.5, mode="agg")
    distances = []
    for depth in range(6):
        e.set(depth=depth)
        polygons = e.drawings["pieces"].items[0].get_segments()  # what the figure draws
        expected = max(polygon_distance(sl.BezierCurve(p)) for p in polygons)
        assert e.readouts[DISTANCE] == pytest.approx(expected, rel=1e-6)
        distances.append(e.readouts[DISTANCE])
        if depth:
            assert e.readouts[RATIO] == pytest.approx(distances[-2] / distances[-1])
            assert 3.9 <= e.readouts[RATIO] <= 4.3  # about 4: the square of the halving
        else:
            whole = polygon_distance(sl.BezierCurve(P))
            assert e.readouts[RATIO] == pytest.approx(whole / distances[0])
    assert distances[0] > 0.1  # the readout is not 0 at depth 0
    assert distances[-1] < 2e-4
    drag(e, 1, (1.0, 3.0))  # live with drags: the readout follows the new curve
    pieces = subdivide(sl.BezierCurve(e.points), 0.5, 5)
    expected = max(polygon_distance(piece) for piece, *_ in pieces)
    assert e.readouts[DISTANCE] == pytest.approx(expected, rel=1e-6)
    line = explore_subdivision(np.linspace([0, 0], [3, 1], 4), depth=2, mode="agg")
    assert line.readouts[DISTANCE] <= 1e-12  # a straight curve: nothing left to converge
    assert line.readouts[RATIO] == "—"


# ----------------------------------------------------------------------- the tangent
@pytest.mark.parametrize("points", [P, Q, ZIGZAG, P[:2]], ids=["cubic", "quadratic", "N=4", "N=1"])
def test_de_casteljau_draws_the_last_level_as_the_tangent_with_the_arrow_c_prime_over_n(points):
    e = explore_bezier(points, t=0.3, mode="agg")
    for t, target in ((0.3, None), (0.8, None), (0.8, (2.5, -1.0))):
        if target is not None:
            drag(e, 1, target)
        e.set(t=t)
        curve, n = sl.BezierCurve(e.points), len(e.points) - 1
        first, second = sl.de_casteljau(e.points, t)[-2]
        line, segment = e.drawings["tangent"].items
        np.testing.assert_allclose(segment.get_xydata(), [first, second])
        direction = np.diff(line.get_xydata(), axis=0)[0]  # the dashed line: along it
        chord = second - first
        cross = direction[0] * chord[1] - direction[1] * chord[0]
        assert abs(cross) <= 1e-9 * np.hypot(*direction) ** 2
        quiver = e.drawings["velocity"].quiver  # the arrow: c'(t)/N from c(t)
        np.testing.assert_allclose(quiver.get_offsets(), [curve(t)])
        np.testing.assert_allclose(np.c_[quiver.U, quiver.V], [curve.derivative(t) / n])
        readout = e.readouts["c'(t) = N (P_1^(N-1) - P_0^(N-1))"]
        np.testing.assert_allclose(readout, n * (second - first))
        np.testing.assert_allclose(e.readouts["c'(t)"], curve.derivative(t))
        assert e.readouts["|difference|"] <= 1e-12 * (np.abs(e.points).max() + 1) * n
        # the oracle: a central difference of the curve itself
        h = 1e-6
        by_difference = (curve(min(t + h, 1)) - curve(t - h)) / (min(t + h, 1) - t + h)
        np.testing.assert_allclose(readout, by_difference, rtol=1e-5, atol=1e-6)
    green = matplotlib.colors.to_hex(plotting.COLORS["tangent"])
    assert matplotlib.colors.to_hex(segment.get_color()) == green
    lines = e.drawings["levels"].lines
    if lines:  # the last level is green, no other level is
        assert matplotlib.colors.to_hex(lines[-1].get_color()) == green
        assert all(matplotlib.colors.to_hex(x.get_color()) != green for x in lines[:-1])
    (legend,) = e.figure.legends  # the arrow is explained under the figure
    texts = [t.get_text() for t in legend.get_texts()]
    assert texts == [
        "last level $P_0^{(N-1)}P_1^{(N-1)}$: the tangent at $c(t)$",
        "arrow $c'(t)/N = P_1^{(N-1)} - P_0^{(N-1)}$",
    ]
    e.set(levels=False)  # the levels hidden, the tangent stays
    assert segment.get_visible()
    assert line.get_visible()


def test_de_casteljau_names_the_arrow_without_covering_a_point():
    e = explore_bezier(P, t=0.25, mode="agg")
    names = assert_readable(e)
    assert "$c'(t)/N$" in names
    (arrow,) = [t for t in e.drawings["labels"].texts if t.get_text() == "$c'(t)/N$"]
    curve = sl.BezierCurve(P)
    np.testing.assert_allclose(arrow.xy, curve(0.25) + curve.derivative(0.25) / 3)
    assert arrow.get_color() == plotting.COLORS["tangent"]


# ----------------------------------------------------------------------- Bernstein legend
def test_bernstein_curves_keep_their_colours_and_a_legend_names_them():
    e = explore_bernstein(degree=3, t=0.3, mode="agg")
    seen = {}
    for degree in (3, 5, 8, 2, 3):
        e.set(degree=degree)
        basis = e.drawings["bernstein"]
        colors = [matplotlib.colors.to_hex(line.get_color()) for line in basis.lines]
        for i, color in enumerate(colors):  # B_i^N: one colour for every N
            assert seen.setdefault(i, color) == color
        assert len(set(colors)) == degree + 1
        cursor = matplotlib.colors.to_hex(basis.cursor.get_color())
        assert cursor not in colors  # the t marker: a colour no curve uses
        bars = [p for p in e.drawings["bars"].items[:-1] if p.get_visible()]
        assert [matplotlib.colors.to_hex(p.get_facecolor()) for p in bars] == colors
        (legend,) = e.figure.legends  # one legend, the current degree's
        texts = [t.get_text() for t in legend.get_texts()]
        assert texts == [f"$B_{{{i}}}^{{{degree}}}$" for i in range(degree + 1)] + [
            "$t$ (weights: the dots)"
        ]
        handles = [matplotlib.colors.to_hex(h.get_color()) for h in legend.legend_handles]
        assert handles == [*colors, cursor]
    e.figure.canvas.draw()  # the legend is inside the figure, under the axes
    box = e.figure.legends[0].get_window_extent(e.figure.canvas.get_renderer())
    assert e.figure.bbox.x0 <= box.x0
    assert box.x1 <= e.figure.bbox.x1
    assert box.y0 >= 0
    assert box.y1 <= min(ax.get_tightbbox().y0 for ax in e.figure.axes) + 1.0


# ----------------------------------------------------------------------- readout names
@pytest.mark.parametrize(
    ("name", "html"),
    [
        ("segments (P_i to P_i+1), i =", "segments (P<sub>i</sub> to P<sub>i+1</sub>), i ="),
        ("weights B_i^N(t)", "weights B<sub>i</sub><sup>N</sup>(t)"),
        ("c'(1) = N (P_N - P_N-1)", "c′(1) = N (P<sub>N</sub> − P<sub>N−1</sub>)"),
        ("P_0^(1) = (1-t) P_0", "P<sub>0</sub><sup>(1)</sup> = (1−t) P<sub>0</sub>"),
        ("q_0 … q_3 of the segment", "q<sub>0</sub> … q<sub>3</sub> of the segment"),
        ("x_{max} < 2", "x<sub>max</sub> &lt; 2"),
        ("ends='control': segments", "ends=&#x27;control&#x27;: segments"),
    ],
)  # fmt: skip
def test_readout_names_are_html_with_sub_and_superscripts(name, html):
    assert readout_name_html(name) == html


def test_readout_tables_show_the_names_with_subscripts():
    e = explore_hodograph(P, mode="agg")
    table = next(v for v in html_values(e.widget) if "data-readout" in v)
    assert ">c′(0) = N (P<sub>1</sub> − P<sub>0</sub>)</th>" in table
    assert "N (P<sub>i+1</sub> − P<sub>i</sub>)</th>" in table
    assert 'data-readout="hodograph: control points N (P_i+1 - P_i)"' in table  # keys: plain
    assert "P_i" not in table.replace(
        'data-readout="hodograph: control points N (P_i+1 - P_i)"', ""
    )


# ----------------------------------------------------------------------- degenerate inputs
FACTORIES = {
    "bezier": (lambda p, **o: explore_bezier(p, **o), 2, 12),
    "quadratic": (explore_quadratic, 3, 3),
    "bernstein": (lambda p, **o: explore_bernstein(len(p) - 1, points=p, **o), 2, 9),
    "hodograph": (explore_hodograph, 2, 9),
    "affine": (explore_affine, 2, 9),
    "variation": (explore_variation, 2, 9),
    "hull": (explore_hull, 2, 9),
    "subdivision": (explore_subdivision, 2, 9),
}
CHANGES = {
    "bezier": {"t": st.floats(0, 1)},
    "quadratic": {"t": st.floats(0, 1)},
    "bernstein": {"t": st.floats(0, 1), "degree": st.integers(1, 8)},
    "hodograph": {"t": st.floats(0, 1)},
    "affine": {"angle": st.floats(-180, 180), "scale_x": st.floats(0.25, 2.5)},
    "variation": {},
    "hull": {"collinear": st.booleans()},
    "subdivision": {"t": st.floats(0, 1), "depth": st.integers(0, 5), "elevate": st.integers(0, 5)},
}


def check(e):
    assert_all_finite(e)
    if e.error is not None:
        assert "last valid state" in e.status


@pytest.mark.parametrize("name", sorted(FACTORIES))
@settings(
    max_examples=3,
    deadline=None,
    derandomize=True,
    phases=[Phase.explicit, Phase.reuse, Phase.generate],
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(data=st.data())
def test_degenerate_points_never_escape_or_draw_nan(name, data):
    factory, low, high = FACTORIES[name]
    points = data.draw(point_sets(low, min(high, 6)), label="points")
    with mock.patch.object(Explorer, "_request_frame"):  # render once, at the end: fast
        try:
            e = factory(points, mode="agg")
        except ValueError as exc:
            message = str(exc)
            assert "too large" in message or "not finite" in message, message
            return
        exercise(e, name, data)
    try:
        e.figure.canvas.draw()  # the last state renders
    finally:
        e.close()


def exercise(e, name, data):
    check(e)
    drag(e, 0, e.points[1], steps=2)  # onto the neighbour
    check(e)
    e.move_point(-1, data.draw(point_sets(1, 1), label="target")[0])
    check(e)
    e.set(**data.draw(st.fixed_dictionaries(CHANGES[name]), label="params"))
    check(e)
    send_mouse(e, "button_press_event", e.points[0], shift=True)
    check(e)
    e.add_point(e.points.mean(axis=0) + 1e-3)
    check(e)
    e.reset()
    check(e)
