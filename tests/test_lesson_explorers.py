"""splinelab.widgets lesson explorers (lesson 00's; lesson 02's are drawn in the page,
tested in test_live_polynomial.py): every figure draws what the core
computes, after .set, .move_point and synthesized mouse drags; degenerate inputs end in
the status line, never in an exception or a NaN on an artist."""

import io
import warnings
from contextlib import contextmanager

import numpy as np
import pytest
from explorer_helpers import POINTS5, assert_artists_finite, drag, send_mouse
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import splinelab as sl
from splinelab import plotting
from splinelab.widgets import (
    Explorer,
    explore_continuity,
    explore_control,
    explore_extrapolation,
    explore_fit,
    explore_shape,
)
from splinelab.widgets._lessons_base import (
    distance_to_polyline,
    moved_segments,
)
from splinelab.widgets.lessons_intro import ROUNDING_TOLERANCE, constrain_join

SEVEN = np.array([[0, 0], [1, 1.5], [2, 0.5], [3, 2], [4, 1], [5, 2.5], [6, 1]], float)


@pytest.fixture(autouse=True)
def no_full_renders(monkeypatch):
    """Skip the full Agg render and relayout after every change: these tests check the
    artists' data, which ``apply`` sets before any render, and a render costs ~0.1 s.
    Rendering itself is checked by ``test_every_explorer_renders`` and the hypothesis
    tests (one full draw per example); drags still render their blit background."""
    monkeypatch.setattr(Explorer, "_request_frame", lambda self, **kw: None)
    monkeypatch.setattr(Explorer, "_relayout", lambda self: None)


def drawn(line):
    return np.asarray(line.get_xydata(), dtype=float)


def samples_of(curve):
    return plotting.sample_curve(curve, 256)[1]


# ====================================================================== polyline tools
def test_distance_to_polyline_measures_to_the_legs():
    gap, nearest = distance_to_polyline([[0.5, 1.0], [3.0, 0.0]], [[0, 0], [1, 0], [2, 0]])
    np.testing.assert_allclose(gap, [1.0, 1.0])
    np.testing.assert_allclose(nearest, [[0.5, 0.0], [2.0, 0.0]])
    gap, _ = distance_to_polyline([[1.0, 1.0]], [[0.0, 0.0]])
    assert gap[0] == pytest.approx(np.sqrt(2))


def test_moved_segments_are_the_runs_of_moved_samples():
    samples = np.c_[np.arange(6.0), np.zeros(6)]
    runs = moved_segments(samples, np.array([0, 1, 1, 0, 1, 0], bool))
    assert [run[:, 0].tolist() for run in runs] == [[1.0, 2.0], [4.0]]


# ====================================================================== explore_fit
def test_fit_draws_both_curves_of_the_same_points():
    explorer = explore_fit(POINTS5, mode="agg")
    drag(explorer, 2, (3.0, 4.0), steps=2)
    points = explorer.points
    np.testing.assert_allclose(points[2], (3.0, 4.0), atol=1e-9)
    spline, bezier = sl.catmull_rom(points, ends="duplicate"), sl.BezierCurve(points)
    d = explorer.drawings
    np.testing.assert_allclose(drawn(d["interpolating"].line), samples_of(spline), atol=1e-12)
    np.testing.assert_allclose(drawn(d["approximating"].line), samples_of(bezier), atol=1e-12)
    np.testing.assert_array_equal(drawn(d["control"].markers), points)  # the right panel
    assert d["control"].markers.axes is explorer.figure.axes[1]
    assert explorer.readouts["max distance, Catmull-Rom"] == pytest.approx(0.0, abs=1e-12)
    dense = bezier(np.linspace(0, 1, 20001))
    largest = max(np.hypot(*(dense - p).T).min() for p in points)
    assert explorer.readouts["max distance, Bézier"] == pytest.approx(largest, rel=1e-3)
    assert explorer.readouts["max distance, Bézier"] > 0.5


def test_fit_ignores_presses_in_the_mirror_panel():
    explorer = explore_fit(POINTS5, mode="agg")
    ax = explorer.figure.axes[1]
    x, y = ax.transData.transform(POINTS5[1])
    send_mouse(explorer, "button_press_event", (x, y), pixels=True)
    send_mouse(explorer, "motion_notify_event", (x + 30, y), pixels=True)
    send_mouse(explorer, "button_release_event", (x + 30, y), pixels=True)
    np.testing.assert_array_equal(explorer.points, POINTS5)


# ====================================================================== extrapolation
def test_extrapolation_draws_solid_inside_dashed_outside():
    explorer = explore_extrapolation(POINTS5[:4], mode="agg")
    explorer.move_point(3, (4.5, 1.0))
    curve = sl.interpolate_polynomial(explorer.points, extrapolate=True)
    np.testing.assert_allclose(drawn(explorer.drawings["curve"].line), samples_of(curve))
    np.testing.assert_allclose(drawn(explorer._before), curve(np.linspace(-0.5, 0, 128)))
    np.testing.assert_allclose(drawn(explorer._after), curve(np.linspace(1, 1.5, 128)))
    assert explorer._after.get_linestyle() == "--"
    np.testing.assert_allclose(drawn(explorer._ends), explorer.points[[0, 3]], atol=1e-12)
    np.testing.assert_allclose(drawn(explorer.drawings["cursor"].marker), [curve(1.2)])
    np.testing.assert_allclose(explorer.readouts["c(t)"], curve(1.2))


def test_extrapolation_readout_flips_at_the_ends():
    explorer = explore_extrapolation(POINTS5[:4], t=0.5, mode="agg")
    assert explorer.readouts["region"] == "interpolating"
    explorer.set(t=1.0)
    assert explorer.readouts["region"] == "interpolating"
    explorer.set(t=1.01)
    assert explorer.readouts["region"] == "extrapolating"
    explorer.controls["t"].value = -0.01
    assert explorer.readouts["region"] == "extrapolating"
    with pytest.raises(ValueError, match=r"t must lie in \[-0.5, 1.5\]"):
        explorer.set(t=2.0)
    assert not explorer.add_point((1, 1))  # a cubic takes exactly 4 points


def test_extrapolation_legend_dot_takes_the_colour_of_the_cursor():
    explorer = explore_extrapolation(POINTS5[:4], t=1.2, mode="agg")
    legend = explorer.figure.axes[0].get_legend()
    texts = [t.get_text() for t in legend.get_texts()]
    key = legend.legend_handles[texts.index("$c(t)$")]
    cursor = explorer.drawings["cursor"].marker
    vermillion, orange = plotting.PALETTE["vermillion"], plotting.COLORS["cursor"]
    assert key.get_color() == cursor.get_color() == vermillion
    explorer.set(t=0.5)
    assert key.get_color() == cursor.get_color() == orange
    explorer.set(t=-0.2)
    assert key.get_color() == vermillion


# ====================================================================== explore_shape
def figure_eight(n=8):
    theta = np.pi / n + 2 * np.pi * np.arange(n) / n  # no point on the crossing itself
    return np.c_[2 * np.cos(theta), np.sin(2 * theta)]


def test_shape_counts_the_crossing_of_a_figure_eight():
    explorer = explore_shape(figure_eight(), closed=True, mode="agg")
    r = explorer.readouts
    assert r["shape"] == "closed"
    assert r["self-intersections"] == 1
    np.testing.assert_allclose(drawn(explorer._crossings), [[0.0, 0.0]], atol=1e-6)
    curve = sl.catmull_rom(figure_eight(), ends="duplicate", closed=True)
    assert r["length"] == pytest.approx(sl.arc_length(curve))
    np.testing.assert_allclose(drawn(explorer.drawings["curve"].line), samples_of(curve))


def test_shape_of_a_convex_closed_curve_and_open_curves():
    theta = 2 * np.pi * np.arange(6) / 6
    explorer = explore_shape(np.c_[np.cos(theta), np.sin(theta)], closed=True, mode="agg")
    assert explorer.readouts["self-intersections"] == 0
    assert drawn(explorer._crossings).shape == (0, 2)
    explorer.set(closed=False)
    assert explorer.readouts["shape"] == "open"
    assert explorer.readouts["self-intersections"] == 0
    open_curve = sl.catmull_rom(explorer.points, ends="duplicate")
    assert explorer.readouts["length"] == pytest.approx(sl.arc_length(open_curve))
    # drag the last point across the first leg: the open curve crosses itself
    drag(explorer, 5, (1.5, 0.5), steps=2)
    assert explorer.readouts["self-intersections"] == 1
    assert drawn(explorer._crossings).shape == (1, 2)


def test_shape_closed_needs_three_points():
    explorer = explore_shape(POINTS5[:2], mode="agg")
    explorer.set(closed=True)
    assert "needs at least 3 points" in explorer.status
    assert explorer.params["closed"] is False


# ====================================================================== explore_control
def assert_shading_matches(explorer, before):
    """The orange runs are exactly the samples that moved compared with ``before``."""
    for family in explorer.families:
        now = drawn(explorer.drawings[family].line)
        extent = np.vstack(
            [explorer.points, *(drawn(explorer.drawings[f].line) for f in explorer.families)]
        )
        tolerance = ROUNDING_TOLERANCE * np.hypot(*np.ptp(extent, axis=0))
        mask = np.hypot(*(now - before[family]).T) > tolerance
        shaded = explorer._shades[family].get_segments()
        joined = np.vstack(shaded) if len(shaded) else np.empty((0, 2))
        np.testing.assert_allclose(joined, now[mask])
        assert explorer.readouts[f"share moved, {family}"] == pytest.approx(mask.mean())


def test_control_shades_what_moved_since_the_drag_began():
    explorer = explore_control(SEVEN, mode="agg")
    before = {f: drawn(explorer.drawings[f].line).copy() for f in explorer.families}
    assert set(explorer.readouts.values()) == {0.0}
    assert set(explorer.readouts) == {
        f"share moved{how}, {family}"
        for how in ("", " visibly")
        for family in ("polynomial", "cardinal")
    }
    send_mouse(explorer, "button_press_event", SEVEN[0])
    for target in ((0.2, 0.5), (0.4, 1.0), (0.5, 1.2)):
        send_mouse(explorer, "motion_notify_event", target)
    assert_shading_matches(explorer, before)  # against the start, not the last motion
    send_mouse(explorer, "button_release_event", (0.5, 1.2))
    assert_shading_matches(explorer, before)  # it stays after the release
    r = explorer.readouts
    assert 0.0 < r["share moved, cardinal"] < 0.4  # local control: the first segments only
    assert r["share moved, polynomial"] > 1.4 * r["share moved, cardinal"]
    far = explorer._shades["polynomial"].get_segments()[-1]  # global control: the far end
    assert far[:, 0].max() > 5.0
    assert explorer._shades["cardinal"].get_segments()[-1][:, 0].max() < 3.0
    cardinal = sl.catmull_rom(explorer.points, ends="duplicate")
    np.testing.assert_allclose(drawn(explorer.drawings["cardinal"].line), samples_of(cardinal))
    polynomial = sl.interpolate_polynomial(explorer.points)
    np.testing.assert_allclose(drawn(explorer.drawings["polynomial"].line), samples_of(polynomial))
    np.testing.assert_array_equal(drawn(explorer.drawings["points 1"].markers), explorer.points)
    assert explorer._ghosts["cardinal"].get_visible()
    # the next change starts from here
    before = {f: drawn(explorer.drawings[f].line).copy() for f in explorer.families}
    explorer.move_point(6, (6.0, 2.0))
    assert_shading_matches(explorer, before)
    explorer.reset()
    assert explorer.readouts["share moved, cardinal"] == 0.0
    assert not explorer._ghosts["cardinal"].get_visible()


def test_control_with_one_family_and_bad_families():
    explorer = explore_control(SEVEN, families=("polynomial",), mode="agg")
    assert len(explorer.figure.axes) == 1
    assert list(explorer.readouts) == ["share moved, polynomial", "share moved visibly, polynomial"]
    explorer.move_point(3, (3.0, 3.0))
    assert explorer.readouts["share moved, polynomial"] > 0.7
    with pytest.raises(ValueError, match="families must be distinct names among"):
        explore_control(SEVEN, families=("hermite",), mode="agg")
    with pytest.raises(ValueError, match="families must be distinct"):
        explore_control(SEVEN, families=(), mode="agg")
    with pytest.raises(TypeError, match="families must be a tuple"):
        explore_control(SEVEN, families=3, mode="agg")


def test_control_editable_add_point_restarts_the_shading():
    explorer = explore_control(SEVEN, mode="agg", editable=True)
    assert explorer.add_point((6.5, 0.0))
    assert explorer.readouts["share moved, cardinal"] == 0.0


# ====================================================================== continuity
def pieces(explorer):
    p = explorer.points
    return sl.BezierCurve(p[:4]), sl.BezierCurve(np.vstack([p[3], p[4:]]))


REQUIRED = {"C0": (0, 0), "G1": (0, 1), "C1": (1, 1), "G2": (0, 2), "C2": (2, 2)}


@pytest.mark.parametrize("mode", ["C0", "G1", "C1", "G2", "C2"])
def test_continuity_modes_hold_after_drags(mode):
    explorer = explore_continuity(mode=mode, display="agg")
    drag(explorer, 2, (2.0, 2.6), steps=2)
    drag(explorer, 1, (1.2, 1.0))
    explorer.move_point(3, (3.2, 1.0))
    left, right = pieces(explorer)
    measured = sl.continuity(left, right)
    parametric, geometric = REQUIRED[mode]
    assert measured.parametric >= parametric
    assert measured.geometric >= geometric
    assert explorer.readouts["measured continuity"] == str(measured)
    np.testing.assert_allclose(explorer.readouts["c'(0.5-), left"], 2 * left.derivative(1.0))
    np.testing.assert_allclose(explorer.readouts["c'(0.5+), right"], 2 * right.derivative(0.0))
    d = explorer.drawings
    np.testing.assert_allclose(drawn(d["left"].line), plotting.sample_curve(left, 128)[1])
    np.testing.assert_allclose(drawn(d["right"].line), plotting.sample_curve(right, 128)[1])
    quiver = d["right velocity"].quiver
    np.testing.assert_allclose([quiver.U[0], quiver.V[0]], 2 * right.derivative(0.0) / 6)
    u = np.linspace(0, 1, 129)
    speed = drawn(d["left speed"].line)
    np.testing.assert_allclose(speed, np.c_[u / 2, np.hypot(*(2 * left.derivative(u)).T)])
    heading = drawn(d["right angle"].line)[:, 1]
    direction = sl.unit_tangent(right, u[1:-1])
    np.testing.assert_allclose(
        np.cos(np.radians(heading[1:-1])), direction[:, 0], atol=1e-9
    )  # the unwrapped angle is the unit tangent's


def test_continuity_g1_slides_q1_along_the_tangent():
    explorer = explore_continuity(display="agg")
    p = explorer.points
    drag(explorer, 4, p[4] + (0.0, 0.8), steps=2)  # off the line: projected back onto it
    p = explorer.points
    direction = (p[3] - p[2]) / np.hypot(*(p[3] - p[2]))
    offset = p[4] - p[3]
    cross = direction[0] * offset[1] - direction[1] * offset[0]
    assert cross == pytest.approx(0.0, abs=1e-12)
    assert np.dot(direction, offset) > 0
    assert explorer.readouts["measured continuity"].endswith("G^1")
    explorer.set(mode="C1")
    assert explorer.readouts["measured continuity"] == "C^1, G^1"
    np.testing.assert_allclose(explorer.points[4], 2 * p[3] - p[2])


def test_continuity_constrained_points_cannot_be_grabbed():
    explorer = explore_continuity(mode="C2", display="agg")
    before = explorer.points
    drag(explorer, 5, before[5] + (0.5, 0.5), steps=2)  # q2 is set by the C2 condition
    np.testing.assert_array_equal(explorer.points, before)
    np.testing.assert_array_equal(drawn(explorer.drawings["fixed"].line), before[[4, 5]])
    drag(explorer, 6, before[6] + (0.5, 0.5), steps=2)  # q3 is free
    np.testing.assert_allclose(explorer.points[6], before[6] + 0.5, atol=1e-9)
    p = explorer.points
    np.testing.assert_allclose(p[5], p[1] - 4 * p[2] + 4 * p[3])


def test_continuity_degenerate_tangent_says_so():
    explorer = explore_continuity(display="agg")
    explorer.move_point(2, explorer.points[3])
    assert "no direction" in explorer.status
    assert explorer.error is None
    assert_artists_finite(explorer.figure)
    with pytest.raises(ValueError, match="mode must be one of"):
        explore_continuity(mode="G3", display="agg")
    p, _ = constrain_join(np.arange(14.0).reshape(7, 2), "C0")
    np.testing.assert_array_equal(p, np.arange(14.0).reshape(7, 2))


# ====================================================================== rendering
def test_every_explorer_renders(monkeypatch):
    monkeypatch.undo()  # real renders and layout here
    from PIL import Image

    for name, (factory, _, _) in FACTORIES.items():
        explorer = factory()
        image = Image.open(io.BytesIO(explorer.to_png()))
        assert image.size[0] > 500, name
        assert "image/png" in explorer._repr_mimebundle_()


# ====================================================================== degenerate input
@contextmanager
def one_draw(explorer):
    """Updates without rendering (and without the costly relayout), then one full draw."""
    render, relayout = explorer._request_frame, explorer._relayout
    explorer._request_frame = explorer._relayout = lambda **kw: None
    try:
        yield
    finally:
        explorer._request_frame, explorer._relayout = render, relayout
    explorer.figure.canvas.draw()


def degenerate(n):
    """Point sets that break naive code: coincident, collinear, tiny, huge, random."""
    coordinate = st.floats(-1e3, 1e3, allow_nan=False)
    base = st.lists(st.tuples(coordinate, coordinate), min_size=n, max_size=n).map(np.array)
    kind = st.sampled_from(["as is", "coincident", "collinear", "pair", "tiny", "huge", "overflow"])

    def shape(args):
        points, how = args
        points = points.astype(float)
        if how == "coincident":
            points[:] = points[0]
        elif how == "collinear":
            points[:, 1] = 2.0 * points[:, 0] + 1.0
        elif how == "pair":
            points[1] = points[0]
        elif how == "tiny":
            points *= 1e-12
        elif how == "huge":
            points *= 1e9
        elif how == "overflow":
            points *= 1e200
        return points

    return st.tuples(base, kind).map(shape)


FACTORIES = {
    "fit": (lambda: explore_fit(POINTS5, mode="agg"), 5, {}),
    "extrapolation": (lambda: explore_extrapolation(POINTS5[:4], mode="agg"), 4, {}),
    "shape": (lambda: explore_shape(POINTS5, mode="agg"), 5, {"closed": [False, True]}),
    "control": (lambda: explore_control(SEVEN, mode="agg"), 7, {}),
    "continuity": (
        lambda: explore_continuity(display="agg"),
        7,
        {"mode": ["C0", "G1", "C1", "G2", "C2"]},
    ),
}
_made = {}


@pytest.mark.parametrize("name", list(FACTORIES))
@settings(
    max_examples=4,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(data=st.data())
def test_degenerate_points_never_escape(name, data):
    factory, n, choices = FACTORIES[name]
    explorer = _made.get(name) or _made.setdefault(name, factory())
    points = data.draw(degenerate(n))
    params = {key: data.draw(st.sampled_from(values)) for key, values in choices.items()}
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # and nothing printed to the notebook either
        with one_draw(explorer):
            explorer.set(**params)
            for i in range(n):
                explorer.move_point(i, points[i])
            send_mouse(explorer, "button_press_event", explorer.points[0])
            send_mouse(explorer, "motion_notify_event", explorer.points[-1])
            send_mouse(explorer, "button_release_event", explorer.points[-1])
    assert explorer.error is None or explorer.status.endswith("the last valid state.")
    assert_artists_finite(explorer.figure)
    for value in explorer.readouts.values():
        if not isinstance(value, str):
            assert np.isfinite(np.asarray(value, dtype=float)).all()


def test_a_failing_prepare_goes_to_the_status_line(monkeypatch):
    explorer = explore_continuity(display="agg")
    before = explorer.points

    def broken(points, params):
        raise RuntimeError("no constraint")

    monkeypatch.setattr(explorer, "prepare", broken)
    explorer.move_point(0, (1.0, 1.0))
    assert explorer.status.startswith("RuntimeError: no constraint")
    np.testing.assert_array_equal(explorer.points, before)


def test_control_of_a_bezier_curve_is_global_except_at_its_ends():
    points = np.array([[0, 0], [1, 2], [2, 0], [3, 2], [4, 0], [5, 2]], float)
    explorer = explore_control(points, families=("bezier",), mode="agg")
    explorer.move_point(2, (2.0, 1.0))
    share = explorer.readouts["share moved, bezier"]
    before, after = sl.BezierCurve(points), sl.BezierCurve(explorer.points)
    t = np.linspace(0, 1, 257)
    moved = np.linalg.norm(after(t) - before(t), axis=1)
    assert moved[0] == 0
    assert moved[-1] == 0
    assert share > 0.8  # all but the samples near the two ends


def test_control_compares_each_drag_with_the_curve_when_it_began():
    explorer = explore_control(SEVEN, mode="agg")
    drag(explorer, 0, (0.0, 1.0))
    first = explorer.readouts["share moved, cardinal"]
    drag(explorer, 3, (3.0, 3.0))
    second = explorer.readouts["share moved, cardinal"]
    # moving P_3 of 7 touches the four segments around it; the first drag is not counted
    spline = sl.catmull_rom
    t = np.linspace(0, 1, 600)
    before = explorer.points.copy()
    before[3] = SEVEN[3]
    moved = np.linalg.norm(
        spline(explorer.points, ends="duplicate")(t) - spline(before, ends="duplicate")(t), axis=1
    )
    assert second == pytest.approx(np.mean(moved > 1e-9), abs=0.08)  # (a tolerance of 0.1 %)
    assert second < 0.75
    assert first < 0.5


@pytest.mark.parametrize("mode", ["C0", "G1", "C1", "C2"])
def test_continuity_legend_names_the_fixed_points_only_when_there_are_some(mode):
    explorer = explore_continuity(mode="C2", display="agg")
    explorer.set(mode=mode)  # the legend follows a change of mode, not only the start
    legend = explorer.figure.axes[0].get_legend()
    shown = {
        text.get_text(): text.get_visible() and handle.get_visible()
        for text, handle in zip(legend.get_texts(), legend.legend_handles, strict=True)
    }
    fixed = list(explorer.fixed_indices(explorer.params))
    assert shown["set by the join condition"] == bool(fixed)
    assert shown["control points (drag)"]
