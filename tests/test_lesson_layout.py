"""The lessons' figures as a student sees them (lessons 00-02; lesson 02's are drawn in
the page, see test_live_polynomial.py): legends outside the points'
way, a word when a locked point is clicked, figures that fit a laptop's window, the
toolbar off the figure. Headless (Agg), with the lessons' own default arguments."""

import matplotlib
import numpy as np
import pytest
from explorer_helpers import drag, send_mouse, texts_cut_off

from splinelab.widgets import (
    explore_continuity,
    explore_control,
    explore_extrapolation,
    explore_fit,
    explore_lerp,
    explore_linear,
    explore_pieces,
    explore_shape,
    explore_speed_jump,
)

POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.5]])
SEVEN = np.array([[0, 0], [1, 1.5], [2, 0.5], [3, 2], [4, 1], [5, 2.5], [6, 1]], float)

#: The explorers of lessons 00-02, made as the lessons make them.
LESSON_FIGURES = {
    "fit": lambda: explore_fit(POINTS, mode="agg"),
    "extrapolation": lambda: explore_extrapolation(POINTS[:4], t=1.2, mode="agg"),
    "shape": lambda: explore_shape(POINTS, mode="agg"),
    "control": lambda: explore_control(SEVEN, mode="agg"),
    "continuity": lambda: explore_continuity(mode="G1", display="agg"),
    "pieces": lambda: explore_pieces(POINTS, t=0.3, mode="agg"),
    "continuity, G2": lambda: explore_continuity(mode="G2", display="agg"),
    "lerp": lambda: explore_lerp((0.0, 0.0), (4.0, 2.0), t=0.3, mode="agg"),
    "linear": lambda: explore_linear(POINTS, t=0.3, mode="agg"),
    "speed jump": lambda: explore_speed_jump(
        np.array([[0, 0], [0.5, 1], [3, 2], [4, 0.5], [7, 1]], float), mode="agg"
    ),
    "control, polynomial": lambda: explore_control(SEVEN, families=("polynomial",), mode="agg"),
}


def covered_points(explorer):
    """The points (of the first axes, where they are dragged) under some legend."""
    figure = explorer.figure
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    legends = [*figure.legends, *(ax.get_legend() for ax in figure.axes)]
    boxes = [legend.get_window_extent(renderer) for legend in legends if legend is not None]
    screen = figure.axes[0].transData.transform(explorer.points)
    return [i for i, xy in enumerate(screen) if any(box.contains(*xy) for box in boxes)]


@pytest.mark.parametrize("name", LESSON_FIGURES)
def test_no_legend_covers_a_point_even_after_a_drag(name):
    explorer = LESSON_FIGURES[name]()
    assert covered_points(explorer) == []
    ax = explorer.figure.axes[0]
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    free = [i for i in range(len(explorer.points)) if i not in _fixed(explorer)]
    if not free:
        return  # the Runge nodes: nothing to drag
    # the corners where legends used to sit: drag a point into each
    for corner in ((x0, y1), (x1, y1)):
        target = np.array(corner) + 0.04 * np.array([x1 - x0, y0 - y1]) * np.sign(
            [1 if corner[0] == x0 else -1, 1]
        )
        drag(explorer, free[0], target)
        assert covered_points(explorer) == [], f"a legend covers a point dragged to {corner}"


def _fixed(explorer):
    fixed = getattr(explorer, "fixed_indices", None)
    return fixed(explorer.params) if fixed else ()


@pytest.mark.parametrize("name", LESSON_FIGURES)
def test_lesson_figures_cut_no_text(name):
    assert texts_cut_off(LESSON_FIGURES[name]().figure) == []


@pytest.mark.parametrize(("join", "locked", "name"), [("C1", 4, "q_1"), ("C2", 5, "q_2")])
def test_a_click_on_a_locked_point_says_why(join, locked, name):
    ex = explore_continuity(mode=join, display="agg")
    before = ex.points
    send_mouse(ex, "button_press_event", before[locked])
    send_mouse(ex, "motion_notify_event", before[locked] + 0.5)
    send_mouse(ex, "button_release_event", before[locked] + 0.5)
    np.testing.assert_array_equal(ex.points, before)  # nothing moved
    assert ex.status.startswith(f"{name} is locked in {join} mode")
    assert "choose the join C0, G1 or G2" in ex.status
    # a free point still drags, and the message goes with the next change
    drag(ex, 1, before[1] + [0.2, 0.1])
    np.testing.assert_allclose(ex.points[1], before[1] + [0.2, 0.1])
    assert "locked" not in ex.status


def test_a_click_beside_the_locked_point_says_nothing():
    ex = explore_continuity(mode="C1", display="agg")
    far = ex.points[4] + [0.0, 0.6]  # well outside the pick radius
    send_mouse(ex, "button_press_event", far)
    assert ex.status == ""


@pytest.mark.parametrize("name", ["continuity"])
def test_tall_figures_fit_a_laptop_window(name):
    """The figure leaves room in a 1000 px window for the controls and the readouts."""
    figure = LESSON_FIGURES[name]().figure
    width, height = figure.get_size_inches() * figure.dpi
    assert height <= 620
    assert width <= 1000


def test_the_toolbar_sits_above_the_figure_on_every_explorer():
    backend = matplotlib.get_backend()
    try:  # importing ipympl's backend switches to it
        for make in (
            lambda: explore_linear(POINTS, mode="widget"),
            lambda: explore_continuity(display="widget"),
        ):
            explorer = make()
            canvas = explorer.figure.canvas
            assert canvas.toolbar_position == "top"
            assert canvas.toolbar_visible == "visible"
            assert canvas.header_visible  # the strip the toolbar sits in, above the figure
            assert canvas._figure_label.strip() == ""
            assert not canvas.footer_visible
            explorer.close()
    finally:
        matplotlib.use(backend)  # the other test modules expect Agg


def legends_over_axes(figure):
    """(legend's first label, axes' title) for every legend that overlaps some axes."""
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    legends = [*figure.legends, *(ax.get_legend() for ax in figure.axes)]
    return [
        (legend.get_texts()[0].get_text(), ax.get_title())
        for legend in legends
        if legend is not None
        for ax in figure.axes
        if legend.get_window_extent(renderer).overlaps(ax.get_window_extent(renderer))
    ]


@pytest.mark.parametrize("name", LESSON_FIGURES)
def test_every_legend_is_outside_every_axes(name):
    """No legend over any panel's curves either (the derivative panels of lessons 01-02)."""
    assert legends_over_axes(LESSON_FIGURES[name]().figure) == []
