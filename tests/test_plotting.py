"""splinelab.plotting: every drawing holds the core's numbers, and updates in place."""

import matplotlib as mpl
import numpy as np
import pytest
from matplotlib.figure import Figure

import splinelab as sl
from splinelab import plotting

POINTS5 = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0]])


@pytest.fixture
def ax():
    return Figure().add_subplot()


def test_palette_is_okabe_ito():
    assert plotting.PALETTE["vermillion"] == "#D55E00"
    assert plotting.PALETTE["bluish_green"] == "#009E73"
    assert len(set(plotting.PALETTE.values())) == 8


@pytest.mark.parametrize("name", ["notebook", "projector"])
def test_use_style_sets_rcparams(name):
    with mpl.rc_context():
        applied = plotting.use_style(name)
        assert mpl.rcParams["lines.linewidth"] == applied["lines.linewidth"]
        assert mpl.rcParams["font.size"] == applied["font.size"]
        colors = mpl.rcParams["axes.prop_cycle"].by_key()["color"]
        assert colors[0] == plotting.PALETTE["blue"]


def test_switching_styles_back_lands_on_the_same_rcparams():
    # projector sets keys that notebook does not (tick and legend sizes): they must not
    # survive a switch back to notebook.
    keys = {key for style in plotting.STYLES.values() for key in style}
    with mpl.rc_context():
        plotting.use_style("notebook")
        first = {key: mpl.rcParams[key] for key in keys}
        plotting.use_style("projector")
        assert mpl.rcParams["xtick.labelsize"] == plotting.STYLES["projector"]["xtick.labelsize"]
        plotting.use_style("notebook")
        assert {key: mpl.rcParams[key] for key in keys} == first
        assert mpl.rcParams["legend.fontsize"] == mpl.rcParamsDefault["legend.fontsize"]


def test_projector_is_larger_than_notebook():
    projector, notebook = plotting.STYLES["projector"], plotting.STYLES["notebook"]
    for key in ("font.size", "lines.linewidth", "lines.markersize"):
        assert projector[key] > notebook[key]


def test_unknown_style_names_the_choices():
    with pytest.raises(ValueError, match=r"name must be one of 'notebook', 'projector'"):
        plotting.use_style("poster")


def test_sample_curve_of_piecewise_curve_hits_every_breakpoint():
    spline = sl.catmull_rom(POINTS5, ends="duplicate")
    t, points = plotting.sample_curve(spline, 256)
    assert t.size >= 256
    assert set(spline.breakpoints) <= set(t)
    np.testing.assert_allclose(points, spline(t), atol=1e-12)


def test_sample_curve_of_bezier_is_uniform():
    curve = sl.BezierCurve(POINTS5)
    t, points = plotting.sample_curve(curve, 11)
    np.testing.assert_allclose(t, np.linspace(0, 1, 11))
    np.testing.assert_allclose(points, curve(t))


def test_sample_curve_rejects_a_non_curve():
    with pytest.raises(TypeError, match=r"curve must be a splinelab curve.*got ndarray"):
        plotting.sample_curve(POINTS5)


def test_draw_curve_holds_the_samples_and_updates_in_place(ax):
    curve = sl.BezierCurve(POINTS5)
    drawing = plotting.draw_curve(ax, curve, samples=200)
    np.testing.assert_allclose(drawing.line.get_xydata(), curve(np.linspace(0, 1, 200)))
    moved = sl.BezierCurve(POINTS5 * 2)
    drawing.update(moved)
    assert list(ax.lines) == [drawing.line]  # same artist, new data
    np.testing.assert_allclose(drawing.line.get_xydata(), moved(np.linspace(0, 1, 200)))
    assert drawing.artists == (drawing.line,)


def test_draw_curve_rejects_a_non_axes():
    with pytest.raises(TypeError, match="ax must be a matplotlib Axes, got list"):
        plotting.draw_curve([], sl.BezierCurve(POINTS5))


def test_control_polygon_open_and_closed(ax):
    drawing = plotting.draw_control_polygon(ax, POINTS5)
    np.testing.assert_array_equal(drawing.markers.get_xydata(), POINTS5)
    np.testing.assert_array_equal(drawing.polygon.get_xydata(), POINTS5)
    drawing.update(POINTS5[:3], closed=True)
    np.testing.assert_array_equal(drawing.polygon.get_xydata(), POINTS5[[0, 1, 2, 0]])
    assert len(drawing.artists) == 2


def test_control_polygon_needs_2d_points(ax):
    with pytest.raises(ValueError, match=r"points must be 2-D points of shape \(n, 2\).*\(2, 3\)"):
        plotting.draw_control_polygon(ax, np.zeros((2, 3)))


def test_draw_point(ax):
    drawing = plotting.draw_point(ax, [1.0, 2.0])
    np.testing.assert_array_equal(drawing.marker.get_xydata(), [[1.0, 2.0]])
    drawing.update((3, 4))
    np.testing.assert_array_equal(drawing.artists[0].get_xydata(), [[3.0, 4.0]])


def test_draw_vectors_scales_and_changes_count(ax):
    origins, vectors = POINTS5[:2], np.array([[1.0, 0.0], [0.0, 2.0]])
    drawing = plotting.draw_vectors(ax, origins, vectors, scale=0.5)
    np.testing.assert_array_equal(drawing.quiver.get_offsets(), origins)
    np.testing.assert_array_equal(drawing.quiver.U, [0.5, 0.0])
    np.testing.assert_array_equal(drawing.quiver.V, [0.0, 1.0])
    drawing.update(POINTS5, np.ones((5, 2)))  # more arrows: a new quiver replaces the old
    assert drawing.quiver.N == 5
    assert list(ax.collections) == [drawing.quiver]
    with pytest.raises(ValueError, match="origins and vectors must have the same shape"):
        drawing.update(POINTS5, np.ones((4, 2)))


def test_de_casteljau_levels(ax):
    levels = sl.de_casteljau(POINTS5, 0.3)
    drawing = plotting.draw_de_casteljau(ax, levels)
    assert len(drawing.lines) == 3  # levels 1..3 of a quartic
    for line, level in zip(drawing.lines, levels[1:-1], strict=True):
        np.testing.assert_allclose(line.get_xydata(), level)
    np.testing.assert_allclose(drawing.point.get_xydata(), [sl.BezierCurve(POINTS5)(0.3)])
    drawing.update(sl.de_casteljau(POINTS5[:3], 0.3))
    assert len(drawing.lines) == 1
    drawing.update(levels)
    assert len(drawing.lines) == 3
    assert len(drawing.artists) == 4


def test_bernstein_panel(ax):
    drawing = plotting.draw_bernstein(ax, 3, 0.25, samples=51)
    grid = np.linspace(0, 1, 51)
    for i, line in enumerate(drawing.lines):
        np.testing.assert_allclose(line.get_xydata()[:, 1], sl.bernstein(3, i, grid))
    np.testing.assert_allclose(drawing.dots.get_xydata()[:, 1], sl.bernstein_basis(3, 0.25))
    np.testing.assert_array_equal(drawing.cursor.get_xdata(), [0.25, 0.25])
    drawing.update(5, 0.75)
    assert len(drawing.lines) == 6
    assert drawing.dots.get_xydata()[:, 1].sum() == pytest.approx(1.0)
    with pytest.raises(ValueError, match=r"t must lie in the curve's domain \[0, 1\]"):
        drawing.update(5, 1.5)
    assert len(drawing.artists) == 8


def test_curvature_comb_of_a_circle_arc_is_uniform():
    # The classic cubic for a quarter circle of radius 1: curvature within 2.5% of 1.
    c = 4 / 3 * (np.sqrt(2) - 1)
    arc = sl.BezierCurve([[1, 0], [1, c], [c, 1], [0, 1]])
    base, tips = plotting.curvature_comb(arc, 21, scale=1.0)
    length = np.linalg.norm(tips - base, axis=1)
    np.testing.assert_allclose(length, 1.0, atol=0.025)
    # teeth stand outside the bend: away from the centre (origin)
    assert (np.linalg.norm(tips, axis=1) > np.linalg.norm(base, axis=1)).all()


def test_curvature_comb_survives_a_stop():
    # coincident control points: c'(0) = 0, curvature undefined there
    stop = sl.BezierCurve([[0, 0], [0, 0], [1, 1], [2, 0]])
    base, tips = plotting.curvature_comb(stop, 11)
    assert np.isfinite(tips).all()
    np.testing.assert_array_equal(tips[0], base[0])


def test_curvature_comb_of_a_line_is_flat(ax):
    line = sl.BezierCurve([[0, 0], [1, 1]])
    drawing = plotting.draw_curvature_comb(ax, line, 5)
    np.testing.assert_allclose(drawing.envelope.get_xydata(), line(np.linspace(0, 1, 5)))
    assert len(drawing.teeth.get_segments()) == 5
    assert len(drawing.artists) == 2


def test_derivative_panel_of_a_polygon_is_a_staircase(ax):
    polygon = sl.PiecewiseLinear(POINTS5)
    drawing = plotting.draw_derivative_panel(ax, polygon, 1, t=0.6)
    grid, _ = plotting.sample_curve(polygon, 256)
    values = polygon.derivative(grid)
    np.testing.assert_allclose(drawing.lines[0].get_xydata(), np.column_stack([grid, values[:, 0]]))
    # y'(t) = 4 (y_{i+1} - y_i) on each of the 4 segments: 8, 4, -12, 4
    assert set(np.round(drawing.lines[1].get_ydata(), 12)) == {8.0, 4.0, -12.0}
    assert drawing.cursor.get_visible()
    np.testing.assert_array_equal(drawing.cursor.get_xdata(), [0.6, 0.6])
    drawing.update(polygon, None)
    assert not drawing.cursor.get_visible()
    assert len(drawing.artists) == 3


def test_derivative_panel_labels_high_orders(ax):
    drawing = plotting.draw_derivative_panel(ax, sl.BezierCurve(POINTS5), 4)
    assert drawing.lines[0].get_label() == "$x^{(4)}(t)$"


def test_use_style_switches_the_figures_made_afterwards():
    from splinelab.widgets import explore_linear  # a live figure: its look is the page's

    points = [[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]]
    try:
        plotting.use_style("notebook")
        notebook = explore_linear(points)
        plotting.use_style("projector")
        assert plotting.current_style() == "projector"
        projector = explore_linear(points)
        explicit = explore_linear(points, style="notebook")
    finally:
        plotting.use_style("notebook")
    assert (notebook.widget.look, projector.widget.look) == ("notebook", "projector")
    assert explicit.widget.look == "notebook"
