"""splinelab.widgets lesson explorers (lessons 00 and 02; the live ones: test_live_intro):
every figure draws what the core computes, after .set, .move_point and synthesized mouse
drags; degenerate inputs end in the status line, never in an exception or a NaN."""

import io
import warnings
from contextlib import contextmanager

import matplotlib
import numpy as np
import pytest
from explorer_helpers import assert_artists_finite, drag, send_mouse
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import splinelab as sl
from splinelab import plotting
from splinelab.widgets import (
    Explorer,
    explore_cubic_system,
    explore_point_count,
    explore_runge,
    explore_tangents,
)
from splinelab.widgets._lessons_base import (
    distance_to_polyline,
    moved_segments,
)
from splinelab.widgets.lessons_polynomial import FAMILY_A3, runge_function, runge_points

SEVEN = np.array([[0, 0], [1, 1.5], [2, 0.5], [3, 2], [4, 1], [5, 2.5], [6, 1]], float)
FIVE = np.array([[0, 0], [1, 2], [2, 1.5], [3, 2.5], [4, 0]], float)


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


# ====================================================================== cubic system
def test_cubic_system_shows_the_live_solution():
    explorer = explore_cubic_system(FIVE[:4], mode="agg")
    drag(explorer, 0, (0.0, 1.0), steps=2)
    points = explorer.points
    matrix = sl.vandermonde(np.arange(4) / 3)
    solution = np.linalg.solve(matrix, points)
    np.testing.assert_allclose(explorer.readouts["coefficients X = [a_j, b_j]"], solution)
    np.testing.assert_allclose(
        drawn(explorer.drawings["curve"].line), samples_of(sl.interpolate_polynomial(points))
    )
    html = explorer.system_html.value
    assert "a_j (x)" in html
    assert "t³" in html
    for table in (solution, matrix):  # rounding noise next to the entries shows as 0
        shown = np.where(np.abs(table) <= 1e-12 * np.abs(table).max(), 0.0, table)
        for value in shown.ravel():
            assert sl.widgets.format_value(float(value)) in html
    assert explorer.system_html in explorer.widget.children[1].children  # beside the figure
    assert [t.get_text() for t in explorer.drawings["labels"].texts][1] == "$P_1$, $t = 1/3$"


# ====================================================================== point count
def test_point_count_three_points_give_a_family():
    explorer = explore_point_count(FIVE, mode="agg")
    explorer.set(a3=6.0)
    used = FIVE[:3]
    assert explorer.readouts["case"].startswith("more unknowns than equations")
    curve = explorer.curve
    np.testing.assert_allclose(curve.coefficients[3], [6.0, 6.0])
    np.testing.assert_allclose(curve(np.array([0, 0.5, 1])), used, atol=1e-12)
    members = explorer._family.get_segments()
    assert len(members) == len(FAMILY_A3)  # the selected one is not among them
    for member in members:  # sampled at 257 equal steps: 0, 1/2 and 1 are samples
        np.testing.assert_allclose(member[[0, 128, 256]], used, atol=1e-9)
    assert explorer.readouts["residual norm"] == pytest.approx(0.0, abs=1e-12)
    assert explorer.controls["a3"].layout.display is None
    np.testing.assert_array_equal(drawn(explorer.drawings["unused"].line), FIVE[3:])


def test_point_count_four_and_five_points():
    explorer = explore_point_count(FIVE, count=4, mode="agg")
    assert explorer.readouts["case"].startswith("as many equations as unknowns")
    cubic = sl.interpolate_polynomial(FIVE[:4])
    np.testing.assert_allclose(drawn(explorer.drawings["curve"].line), samples_of(cubic))
    assert explorer.controls["a3"].layout.display == "none"
    explorer.set(points=5)
    explorer.move_point(2, (2.0, 0.5))
    points = explorer.points
    fit = sl.fit_polynomial(points, 3)
    assert explorer.readouts["case"].startswith("over-determined")
    np.testing.assert_allclose(drawn(explorer.drawings["curve"].line), samples_of(fit))
    quartic = sl.interpolate_polynomial(points)
    np.testing.assert_allclose(drawn(explorer.drawings["quartic"].line), samples_of(quartic))
    segments = np.array(explorer._residuals.get_segments())
    np.testing.assert_allclose(segments[:, 0], points)
    np.testing.assert_allclose(segments[:, 1], points + fit.residuals)
    assert explorer.readouts["residual norm"] == pytest.approx(np.linalg.norm(fit.residuals))
    with pytest.raises(ValueError, match="points must be one of 3, 4, 5; got 6"):
        explorer.set(points=6)
    with pytest.raises(ValueError, match="points must be one of"):
        explore_point_count(FIVE, count=2, mode="agg")
    explorer.reset()
    assert explorer.params["points"] == 4


# ====================================================================== tangents
def test_tangents_hermite_handles_set_the_derivatives():
    explorer = explore_tangents(display="agg")
    drag(explorer, 2, (1.5, 2.5), steps=2)  # the tip of M_0's handle
    p = explorer.points
    m0, m1 = 3 * (p[2] - p[0]), 3 * (p[3] - p[1])
    curve = sl.polynomial_from_constraints([(0, 0, p[0]), (1, 0, p[1]), (0, 1, m0), (1, 1, m1)])
    np.testing.assert_allclose(explorer.readouts["coefficients [a_j, b_j]"], curve.coefficients)
    np.testing.assert_allclose(curve.derivative(0.0), m0)
    np.testing.assert_allclose(drawn(explorer.drawings["curve"].line), samples_of(curve))
    quiver = explorer.drawings["tangents"].quiver
    np.testing.assert_allclose(np.c_[quiver.U, quiver.V], [m0 / 3, m1 / 3])
    np.testing.assert_allclose(
        explorer.readouts["system rows"], [[1, 0, 0, 0], [1, 1, 1, 1], [0, 1, 0, 0], [0, 1, 2, 3]]
    )


def test_tangents_three_points_and_one_derivative():
    explorer = explore_tangents(mode="hermite", display="agg")
    explorer.move_point(1, (4.0, 1.0))
    hermite = explorer.points
    explorer.set(mode="3 points + 1 derivative")
    np.testing.assert_allclose(explorer.readouts["system rows"][3], [0, 1, 1, 0.75])
    p = explorer.points
    m = 3 * (p[3] - p[1])
    curve = sl.polynomial_from_constraints(
        [(0, 0, p[0]), (0.5, 0, p[1]), (1, 0, p[2]), (0.5, 1, m)]
    )
    np.testing.assert_allclose(explorer.readouts["coefficients [a_j, b_j]"], curve.coefficients)
    np.testing.assert_allclose(curve(0.5), p[1])
    assert explorer.drawings["tangents"].quiver.N == 1
    explorer.set(mode="hermite")  # each mode keeps its points
    np.testing.assert_array_equal(explorer.points, hermite)
    explorer.reset()
    np.testing.assert_array_equal(explorer.points[1], [4.0, 0.0])
    explorer = explore_tangents(mode="3 points + 1 derivative", points=FIVE[:4], display="agg")
    np.testing.assert_array_equal(explorer.points, FIVE[:4])
    assert repr(explorer).startswith("TangentsExplorer(4 points, mode='3 points + 1 derivative'")


# ====================================================================== runge
def test_runge_draws_the_interpolant_and_the_errors():
    explorer = explore_runge(n=11, mode="agg")
    grid = np.linspace(0, 1, 513)
    points = runge_points(11)
    np.testing.assert_allclose(explorer.points, points)
    curve = sl.interpolate_polynomial(points, points[:, 0])
    y = curve(grid)[:, 1]
    np.testing.assert_allclose(drawn(explorer.drawings["interpolant"].line), np.c_[grid, y])
    r = explorer.readouts
    assert r["max error"] == pytest.approx(np.abs(y - runge_function(grid)).max())
    assert r["cond(A)"] == pytest.approx(np.linalg.cond(sl.vandermonde(points[:, 0])))
    assert r["max |vandermonde - barycentric|"] < 1e-6
    np.testing.assert_allclose(drawn(explorer.drawings["current"].line), [[11, r["max error"]]])
    errors = drawn(explorer.drawings["error barycentric"].line)
    assert errors.shape == (59, 2)  # n = 2 … 60
    assert errors[9, 0] == 11
    assert errors[9, 1] == pytest.approx(r["max error"], rel=1e-6)
    assert explorer.figure.axes[1].get_yscale() == "log"
    drag(explorer, 3, (0.5, 0.5), steps=2)  # the nodes are samples of f: they do not move
    np.testing.assert_allclose(explorer.points, points)


def test_runge_chebyshev_tames_the_error():
    explorer = explore_runge(n=21, nodes="uniform", method="barycentric", mode="agg")
    uniform = explorer.readouts["max error"]
    explorer.set(nodes="chebyshev")
    np.testing.assert_allclose(explorer.points[:, 0], sl.chebyshev_nodes(21))
    assert explorer.readouts["max error"] < uniform / 100
    explorer.set(n=5)
    assert explorer.points.shape == (5, 2)


def test_runge_ill_conditioning_goes_to_the_status_line():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # nothing may reach the notebook output
        explorer = explore_runge(n=30, mode="agg")
        assert explorer.status.startswith("Warning:")
        assert "condition number" in explorer.status
        assert explorer.error is None
        explorer.set(method="barycentric")
        assert explorer.status.startswith("(The Vandermonde comparison")
        explorer.set(n=5)
        assert explorer.status == ""
    assert_artists_finite(explorer.figure)


# ====================================================================== rendering
def test_every_explorer_renders(monkeypatch):
    monkeypatch.undo()  # real renders and layout here
    from PIL import Image

    for name, (factory, _, _) in FACTORIES.items():
        explorer = factory()
        image = Image.open(io.BytesIO(explorer.to_png()))
        assert image.size[0] > 500, name
        assert "image/png" in explorer._repr_mimebundle_()
    explorer = explore_runge(mode="agg")
    assert explorer.to_png().startswith(b"\x89PNG")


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
    "cubic system": (lambda: explore_cubic_system(FIVE[:4], mode="agg"), 4, {}),
    "point count": (lambda: explore_point_count(FIVE, mode="agg"), 5, {"points": [3, 4, 5]}),
    "tangents": (
        lambda: explore_tangents(display="agg"),
        4,
        {"mode": ["hermite", "3 points + 1 derivative"]},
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


def test_runge_every_n_and_choice_is_finite():
    explorer = explore_runge(mode="agg")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for kind in ("uniform", "chebyshev"):
            for method in ("vandermonde", "barycentric"):
                for n in range(2, 31):
                    frame = explorer._compute(
                        runge_points(n, kind), {"n": n, "nodes": kind, "method": method}
                    )
                    for array in frame.data.values():
                        arrays = array.values() if isinstance(array, dict) else [array]
                        assert all(np.isfinite(a).all() for a in arrays)
        explorer.set(n=2, nodes="chebyshev")
    assert explorer.error is None
    assert_artists_finite(explorer.figure)


def test_widget_mode_puts_the_system_beside_the_canvas():
    backend = matplotlib.get_backend()
    try:
        from ipympl.backend_nbagg import Canvas  # importing it switches the backend

        explorer = explore_cubic_system(FIVE[:4], mode="widget")
        row = explorer.widget.children[1]
        assert isinstance(row.children[0], Canvas)
        assert row.children[1] is explorer.system_html
        explorer.close()
    finally:
        matplotlib.use(backend)  # the other test modules expect Agg


def _ring_marks_the_point_under(explorer, pointer) -> bool:
    """The hover ring is on the point within the pick radius of ``pointer`` (pixels), or
    hidden if none is; True if it is shown."""
    ring = explorer._highlight
    screen = explorer.figure.axes[0].transData.transform(explorer.points)
    distance = np.hypot(*(screen - pointer).T)
    if distance.min() > explorer.pick_radius:
        assert not ring.get_visible()
        return False
    assert ring.get_visible()
    np.testing.assert_allclose(ring.get_xydata(), [explorer.points[np.argmin(distance)]])
    return True


def test_tangents_a_mode_switch_moves_the_hover_ring_to_the_point_under_the_mouse():
    explorer = explore_tangents(mode="hermite", display="agg")
    explorer.VIEW_HOLDS = 0.0  # the view stays: only the points move under the mouse
    pointer = send_mouse(explorer, "motion_notify_event", explorer.points[2])
    pointer = np.array([pointer.x, pointer.y])
    assert _ring_marks_the_point_under(explorer, pointer)
    shown = []
    for mode in ["3 points + 1 derivative", "hermite", "3 points + 1 derivative"]:
        explorer.set(mode=mode)  # each mode its own points: index 1 is elsewhere now
        shown.append(_ring_marks_the_point_under(explorer, pointer))
        here = explorer.points[2]  # P_2 of this mode, under the mouse next
        event = send_mouse(explorer, "motion_notify_event", here)
        pointer = np.array([event.x, event.y])
        assert _ring_marks_the_point_under(explorer, pointer)
    assert True in shown  # a switch left a point under the mouse: the ring moved to it
    assert False in shown  # and one left none: the ring went
