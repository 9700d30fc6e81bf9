"""The lessons' figures as a student sees them (lessons 00-02): legends outside the points'
way, a word when a locked point is clicked, figures that fit a laptop's window, the
toolbar off the figure. Headless (Agg), with the lessons' own default arguments."""

import matplotlib
import numpy as np
import pytest
from explorer_helpers import drag, send_mouse, texts_cut_off

from splinelab.widgets import (
    explore_cubic_system,
    explore_point_count,
    explore_polynomial,
    explore_runge,
    explore_tangents,
)
from splinelab.widgets.explorers import explore_linear  # the generic kernel-drawn one

POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.5]])
SEVEN = np.array([[0, 0], [1, 1.5], [2, 0.5], [3, 2], [4, 1], [5, 2.5], [6, 1]], float)
FIVE = np.array([[0, 0], [1, 2], [2, 1.5], [3, 2.5], [4, 0]], float)
CUBIC = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])

#: The explorers of lessons 00-02, made as the lessons make them.
LESSON_FIGURES = {
    "cubic system": lambda: explore_cubic_system(CUBIC, mode="agg"),
    "point count": lambda: explore_point_count(FIVE, mode="agg"),
    "polynomial": lambda: explore_polynomial(FIVE, mode="agg"),
    "tangents": lambda: explore_tangents(mode="hermite", display="agg"),
    "runge": lambda: explore_runge(n=11, nodes="uniform", mode="agg"),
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


def test_a_click_on_a_runge_node_says_why():
    ex = explore_runge(n=7, mode="agg")
    send_mouse(ex, "button_press_event", ex.points[3])
    assert "samples of f" in ex.status


@pytest.mark.parametrize("name", ["runge"])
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
            lambda: explore_runge(mode="widget"),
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
