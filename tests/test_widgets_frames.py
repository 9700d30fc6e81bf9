"""The explorers' frames: blitting, latest-wins input, layout only when needed, fitting
the page, options checked, points added or removed during a drag."""

import io

import matplotlib
import numpy as np
import pytest
from explorer_helpers import send_mouse
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from PIL import Image

from splinelab.widgets._canvas import diff_region, encode_png
from splinelab.widgets._layout import FIT_SCRIPT, FRAME_PX, MIN_HEIGHT, fit_size, layout_key

# the generic kernel-drawn polygon explorer (lesson 01's figure is drawn in the page)
from splinelab.widgets.explorers import BezierExplorer, CardinalExplorer, explore_linear

POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0], [7.0, 2.5]])


def explore_cardinal(points, **options):
    """The generic kernel-drawn cardinal explorer (lesson 04's figures are drawn in the page)."""
    return CardinalExplorer(points, **options)


def explore_bezier(points, t: float = 0.5, levels: bool = True, **options):
    """The generic kernel-drawn Bézier explorer (lesson 03's figures are drawn in the page)."""
    return BezierExplorer(points, t=t, levels=levels, **options)


# ------------------------------------------------------------------ options
@pytest.mark.parametrize("value", ["no", 1, None, np.array([True])])
def test_editable_and_blit_must_be_bools(value):
    with pytest.raises(TypeError, match="editable must be True or False"):
        explore_linear(POINTS, mode="agg", editable=value)
    with pytest.raises(TypeError, match="blit must be True or False"):
        explore_linear(POINTS, mode="agg", blit=value)


@pytest.mark.parametrize("radius", [-5, 0, 0.0, float("nan"), float("inf")])
def test_pick_radius_must_be_a_positive_number(radius):
    with pytest.raises(ValueError, match=r"pick_radius must be (a positive number|finite).*got"):
        explore_linear(POINTS, mode="agg", pick_radius=radius)


def test_pick_radius_of_another_type_names_the_argument():
    with pytest.raises(TypeError, match="pick_radius"):
        explore_linear(POINTS, mode="agg", pick_radius="far")


# ------------------------------------------------------------------ blitting
def full_frame(explorer) -> np.ndarray:
    """The pixels of the same state drawn in full."""
    explorer.canvas.invalidate()
    explorer.canvas.draw()
    return np.asarray(explorer.canvas.buffer_rgba()).copy()


def test_a_slider_that_moves_only_drawn_artists_blits_the_same_pixels():
    explorer = explore_cardinal(POINTS, mode="agg")
    explorer.set(t=0.3)  # the first change may refit once
    draws, blits = explorer.draws, explorer.blits
    for t in (0.35, 0.6, 0.9):
        explorer.set(t=t)
    assert explorer.draws == draws  # no full draw: the background is kept
    assert explorer.blits == blits + 3
    blitted = np.asarray(explorer.canvas.buffer_rgba()).copy()
    np.testing.assert_array_equal(blitted, full_frame(explorer))


def test_a_change_beyond_the_moving_artists_draws_in_full():
    explorer = explore_cardinal(POINTS, mode="agg", k=0.5)
    explorer.set(t=0.3)
    draws = explorer.draws
    explorer.set(k=0.0)  # the curve and its arrows move: drawn over the background
    assert explorer.draws == draws
    explorer.figure.axes[0].set_xlim(-5.0, 20.0)  # the toolbar's zoom: new ticks
    explorer.set(t=0.4)
    assert explorer.draws == draws + 1
    blitted = np.asarray(explorer.canvas.buffer_rgba()).copy()
    np.testing.assert_array_equal(blitted, full_frame(explorer))


def test_without_blit_every_frame_is_drawn_in_full():
    explorer = explore_cardinal(POINTS, mode="agg", blit=False)
    draws = explorer.draws
    explorer.set(t=0.3)
    explorer.set(t=0.4)
    assert explorer.blits == 0
    assert explorer.draws == draws + 2


def test_a_drag_blits_and_its_frames_match_a_full_draw():
    explorer = explore_bezier(POINTS[:4], mode="agg")
    start = explorer.points[1]
    send_mouse(explorer, "button_press_event", start)
    blits = explorer.blits
    for step in range(1, 4):
        send_mouse(explorer, "motion_notify_event", start + 0.1 * step)
    assert explorer.blits == blits + 3
    np.testing.assert_allclose(explorer.points[1], start + 0.3)
    blitted = np.asarray(explorer.canvas.buffer_rgba()).copy()
    np.testing.assert_array_equal(blitted, full_frame(explorer))


# ------------------------------------------------------------------ layout
def test_updates_lay_out_only_when_the_tick_labels_change(monkeypatch):
    explorer = explore_cardinal(POINTS, mode="agg")
    layouts = []
    monkeypatch.setattr(explorer._layout, "execute", lambda figure: layouts.append(figure))
    for t in np.linspace(0.1, 0.9, 5):
        explorer.set(t=float(t))
    assert layouts == []  # the same view, the same ticks: no layout pass
    explorer.move_point(4, (60.0, -40.0))  # a much larger view: longer tick labels
    assert layouts, "new tick labels (a minus sign, two digits) need room"


def test_layout_key_follows_the_tick_labels_and_the_size():
    explorer = explore_linear(POINTS, mode="agg")
    figure, ax = explorer.figure, explorer.figure.axes[0]
    key = layout_key(figure)
    ax.set_xlim(-1000.0, 1000.0)
    assert layout_key(figure) != key
    ax.set_xlim(-1000.5, 1000.5)  # same labels, other limits
    wide = layout_key(figure)
    assert layout_key(figure) == wide
    figure.set_size_inches(5.0, 3.0)
    assert layout_key(figure) != wide


# ------------------------------------------------------------------ latest wins (ipympl)
def shown_in_a_browser(explorer):
    """The browser shows the canvas: it says it is there, then asks for the whole image."""
    canvas = explorer.canvas
    for message in ("initialized", "refresh"):
        canvas._handle_message(canvas, {"type": message}, [])


@pytest.fixture
def widget():
    explorer = explore_cardinal(POINTS, mode="widget")
    matplotlib.use("agg")  # importing ipympl made it the backend: not for the other tests
    shown_in_a_browser(explorer)
    yield explorer
    explorer.close()


def test_no_frame_is_drawn_before_a_browser_shows_the_canvas():
    explorer = explore_cardinal(POINTS, mode="widget")  # as in a notebook run by nbval
    matplotlib.use("agg")
    canvas = explorer.canvas
    explorer.controls["t"].value = 0.8
    explorer.controls["k"].value = 0.1
    assert canvas.frames_sent == 0  # nowhere to go: nothing drawn, nothing encoded
    assert explorer.params["t"] == 0.5  # the input waits for the first frame
    shown_in_a_browser(explorer)
    assert canvas.frames_sent == 1  # the browser's refresh: the newest state, at once
    assert explorer.params == {**explorer.params, "t": 0.8, "k": 0.1}
    explorer.close()


def test_widget_slider_input_is_computed_when_the_frame_is_drawn(widget, monkeypatch):
    computed = []
    compute = widget.compute
    monkeypatch.setattr(widget, "compute", lambda *a: computed.append(a[1]) or compute(*a))
    readouts = widget._readout_html.value
    for value in (0.2, 0.25, 0.3):
        widget.controls["t"].value = value
    widget.controls["k"].value = 0.1
    assert computed == []
    assert widget.params["t"] == 0.5
    assert widget._readout_html.value == readouts
    widget.canvas.draw()  # the browser asks for the frame
    assert [c["t"] for c in computed] == [0.3]
    assert computed[0]["k"] == 0.1
    assert widget.params == {**widget.params, "t": 0.3, "k": 0.1}
    assert 'data-readout="t"><code>0.3<' in widget._readout_html.value
    assert widget.controls["t"].value == 0.3


def test_widget_input_that_fails_is_reported_at_its_frame(widget, monkeypatch):
    compute = widget.compute

    def failing(points, params):
        if params["t"] > 0.8:
            raise ValueError("no such state")
        return compute(points, params)

    monkeypatch.setattr(widget, "compute", failing)
    widget.controls["t"].value = 0.9
    assert widget.status == ""  # nothing computed yet
    widget.canvas.draw()
    assert widget.status.startswith("ValueError: no such state")
    assert widget.params["t"] == 0.5
    assert widget.controls["t"].value == 0.5  # the slider shows the state drawn


def test_scripted_changes_apply_pending_input_first(widget):
    start = widget.points[2]
    send_mouse(widget, "button_press_event", start)
    send_mouse(widget, "motion_notify_event", start + 0.5)
    np.testing.assert_array_equal(widget.points[2], start)  # waiting for its frame
    widget.set(t=0.2)  # applies the drag's newest position, then t
    np.testing.assert_allclose(widget.points[2], start + 0.5)
    assert widget.params["t"] == 0.2
    send_mouse(widget, "button_release_event", start + 0.5)
    assert not widget.dragging


# ------------------------------------------------------------------ what the browser is sent
def decoded(png: bytes) -> np.ndarray:
    """A PNG decoded by PIL (the oracle), as RGBA bytes."""
    with Image.open(io.BytesIO(png)) as image:
        return np.asarray(image.convert("RGBA")).copy()


@settings(max_examples=60, deadline=None)
@given(
    pixels=arrays(
        np.uint8,
        st.tuples(st.integers(1, 40), st.integers(1, 40), st.just(4)),
        elements=st.sampled_from([0, 0, 0, 1, 127, 254, 255, 255]) | st.integers(0, 255),
    ),
    level=st.integers(0, 9),
)
def test_encode_png_gives_the_pixels_back(pixels, level):
    png = encode_png(pixels, level)
    np.testing.assert_array_equal(decoded(png), pixels)
    as_words = pixels.view(np.uint32).squeeze(2)  # an Agg buffer seen as 32-bit pixels
    assert encode_png(as_words, level) == png


@pytest.mark.parametrize(
    ("pixels", "message"),
    [
        (np.zeros((3, 4, 3), np.uint8), r"pixels must be RGBA.*got uint8 of shape \(3, 4, 3\)"),
        (np.zeros((3, 4), np.float64), r"pixels must be RGBA.*got float64 of shape \(3, 4\)"),
        (np.zeros((0, 4, 4), np.uint8), r"at least one pixel, got shape \(0, 4, 4\)"),
    ],
)
def test_encode_png_refuses_what_is_not_an_image(pixels, message):
    with pytest.raises(ValueError, match=message):
        encode_png(pixels)


def rgba(words: np.ndarray) -> np.ndarray:
    """32-bit pixels as RGBA bytes."""
    return words.view(np.uint8).reshape((*words.shape, 4))


def over(shown: np.ndarray, image: np.ndarray) -> np.ndarray:
    """``image`` drawn over ``shown`` at the top left corner, as the browser draws a diff
    image (its pixels are opaque or fully transparent)."""
    result = shown.copy()
    height, width = image.shape[:2]
    opaque = image[:, :, 3] == 255
    result[:height, :width][opaque] = image[opaque]
    return result


@settings(max_examples=60, deadline=None)
@given(
    shape=st.tuples(st.integers(1, 30), st.integers(1, 30)),
    changes=st.lists(st.tuples(st.integers(0, 29), st.integers(0, 29), st.integers(0, 2**24 - 1))),
)
def test_a_diff_image_drawn_over_the_last_frame_gives_the_new_one(shape, changes):
    rng = np.random.default_rng(len(changes))
    last = rng.integers(0, 2**24, shape, dtype=np.uint32) | np.uint32(0xFF000000)  # opaque
    new = last.copy()
    for y, x, rgb in changes:
        new[y % shape[0], x % shape[1]] = np.uint32(0xFF000000 | rgb)
    image = diff_region(new, last)
    drawn = over(rgba(last), decoded(encode_png(image)))
    np.testing.assert_array_equal(drawn, rgba(new))
    changed = np.argwhere(new != last)
    if changed.size == 0:
        assert image.shape == (1, 1)
        assert image[0, 0] == 0  # one transparent pixel
    else:  # cut at the last changed row and column
        assert image.shape == (changed[:, 0].max() + 1, changed[:, 1].max() + 1)


def test_a_changed_pixel_that_is_not_opaque_needs_a_full_image():
    last = np.full((4, 5), 0xFFFFFFFF, np.uint32)
    new = last.copy()
    new[2, 3] = 0x80FFFFFF  # half transparent
    assert diff_region(new, last) is None
    new[2, 3] = 0  # transparent black: "unchanged" in a diff image
    assert diff_region(new, last) is None


def test_the_images_sent_add_up_to_the_figure(widget, monkeypatch):
    """What the browser shows, rebuilt from the images sent (full ones replace the
    picture, diff ones are drawn over it), is the figure, frame after frame."""
    canvas = widget.canvas
    images = []

    def send(content, buffers=None):
        if buffers:
            images.append((canvas._current_image_mode, buffers[0]))

    monkeypatch.setattr(canvas, "send", send)
    canvas._force_full = True  # the browser's refresh: a full image first
    shown = None

    def frame():
        nonlocal shown
        canvas._handle_message(canvas, {"type": "draw"}, [])  # the last frame arrived
        for mode, png in images:
            shown = decoded(png) if mode == "full" else over(shown, decoded(png))
        images.clear()
        np.testing.assert_array_equal(shown, np.asarray(canvas.buffer_rgba()))

    widget.canvas.draw()
    frame()
    start = widget.points[2]
    send_mouse(widget, "button_press_event", start)
    frame()
    for step in range(1, 4):
        send_mouse(widget, "motion_notify_event", start + 0.3 * step)
        frame()
    send_mouse(widget, "button_release_event", start + 0.9)
    frame()
    for k in (0.2, 0.9, -0.4):  # the curve, the tangents, the title; the view at -0.4
        widget.controls["k"].value = k
        frame()
    canvas.resize_css(640, 320)  # a new size: a full image
    frame()
    assert widget.draws >= 2  # both kinds of frames were sent
    assert widget.blits >= 5


# ------------------------------------------------------------------ a drag and an edit
@settings(max_examples=40, deadline=None)
@given(
    n=st.integers(4, 8),
    held=st.integers(0, 7),
    other=st.integers(0, 8),
    add=st.booleans(),
    widget_mode=st.booleans(),
)
def test_adding_or_removing_a_point_during_a_drag_keeps_the_held_point(
    n, held, other, add, widget_mode
):
    held, other = held % n, other % (n + 1 if add else n)
    points = np.column_stack([np.arange(n, dtype=float) * 2.0, np.sin(np.arange(n))])
    explorer = explore_linear(points, mode="widget" if widget_mode else "agg")
    matplotlib.use("agg")
    explorer.canvas.draw_idle = lambda: None
    grabbed = points[held].copy()
    send_mouse(explorer, "button_press_event", grabbed)
    assert explorer.dragging
    if add:
        assert explorer.add_point((-5.0, 7.0), index=other)
    else:
        removed = explorer.remove_point(other)
        assert removed
        if other == held:  # the held point is gone: the drag is over, nothing else moves
            assert not explorer.dragging
            assert explorer.status == ""
            before = explorer.points
            send_mouse(explorer, "motion_notify_event", grabbed + 0.5)
            explorer.canvas.draw()
            np.testing.assert_array_equal(explorer.points, before)
            return
    target = grabbed + np.array([0.3, 0.4])
    send_mouse(explorer, "motion_notify_event", target)
    explorer.canvas.draw()  # the frame (widget mode) draws the newest position
    moved = explorer.points
    assert explorer.status == ""
    matches = np.flatnonzero(np.all(np.isclose(moved, target), axis=1))
    assert matches.size == 1  # the held point, and no other, followed the mouse
    others = np.delete(moved, matches[0], axis=0)
    expected = np.delete(points, held, axis=0)
    if add:
        assert any(np.allclose(row, (-5.0, 7.0)) for row in others)
        others = others[~np.all(np.isclose(others, (-5.0, 7.0)), axis=1)]
    else:
        expected = np.delete(points, [held, other], axis=0)
    np.testing.assert_allclose(others, expected)
    explorer.close()


# ------------------------------------------------------------------ fitting the page
def test_fit_size_takes_the_width_and_keeps_the_readouts_on_screen():
    frame = FRAME_PX
    assert fit_size((9.0, 4.5), 1200.0 + frame, 2000.0) == (1200.0, 600.0)  # the aspect
    assert fit_size((9.0, 4.5), 1920.0 + frame, 500.0) == (1920.0, 500.0)  # the height left
    assert fit_size((9.0, 4.5), 1920.0 + frame, 100.0) == (1920.0, float(MIN_HEIGHT))
    # a slide whose controls and readouts alone fill the screen: the smallest figure
    assert fit_size((9.0, 4.5), 1920.0 + frame, -80.0) == (1920.0, float(MIN_HEIGHT))
    assert fit_size((9.0, 4.5), 0.0, 500.0) is None  # not shown
    assert fit_size((9.0, 4.5), float("nan"), 500.0) is None


def test_the_reported_width_resizes_the_figure():
    explorer = explore_linear(POINTS, mode="agg")
    explorer._size_probe.value = f"{1400 + FRAME_PX} 2000"
    np.testing.assert_allclose(explorer.figure.bbox.size, (1400.0, 700.0))
    assert explorer.frame.extent.min() >= explorer.figure.axes[0].get_xlim()[0]
    explorer._size_probe.value = "not a size"  # ignored
    np.testing.assert_allclose(explorer.figure.bbox.size, (1400.0, 700.0))


def test_widget_mode_resizes_through_ipympl(widget):
    sent = []
    widget.canvas.send_json = lambda content: sent.append(content)
    widget._size_probe.value = f"{1000 + FRAME_PX} 900"
    assert any(m["type"] == "resize" for m in sent)
    np.testing.assert_allclose(widget.figure.bbox.size, (1000.0, 500.0))


def test_explorers_carry_the_page_script_and_the_projector_style():
    notebook = explore_linear(POINTS, mode="agg", style="notebook")
    projector = explore_linear(POINTS, mode="agg", style="projector")
    assert FIT_SCRIPT in notebook._fit_html.value
    assert "ResizeObserver" in FIT_SCRIPT
    assert "//" not in FIT_SCRIPT.replace("data:,", "")  # one line: a comment would end it
    assert "http" not in FIT_SCRIPT
    assert FIT_SCRIPT.count("onerror=") == 2  # the fitting, and the page's slideshow watch
    assert "splinelab-projector" in projector.widget._dom_classes
    assert "--jp-widgets-font-size: 18px" in projector._fit_html.value
    assert "--jp-widgets-font-size" not in notebook._fit_html.value


def test_no_explorer_overrides_a_private_method_of_the_base():
    """An explorer drawn in the kernel uses the base's public hooks, never its private methods."""
    import inspect

    import splinelab.widgets as widgets
    from splinelab.widgets import _explorer

    private = {
        name
        for name, value in vars(_explorer.Explorer).items()
        if name.startswith("_") and not name.startswith("__") and callable(value)
    }
    modules = [m for name, m in vars(widgets).items() if inspect.ismodule(m)]
    explorers = {
        cls
        for module in modules
        for cls in vars(module).values()
        if inspect.isclass(cls) and issubclass(cls, _explorer.Explorer)
    }
    explorers.discard(_explorer.Explorer)
    assert len(explorers) >= 4  # the generic explorers still drawn in the kernel are looked at
    overrides = sorted(
        f"{cls.__module__}.{cls.__name__}.{name}"
        for cls in explorers
        for klass in cls.__mro__
        if klass is not _explorer.Explorer and klass.__module__.startswith("splinelab")
        for name in vars(klass)
        if name in private
    )
    assert overrides == []


# ------------------------------------------------------------------ settled layouts
#: explorers of every lesson module: these with the points of this module, the others
#: with their defaults
NEEDS_POINTS = ("explore_linear",)
SETTLED = [
    *NEEDS_POINTS,
]


def _made(name: str):
    import splinelab.widgets as sw

    factory = explore_linear if name == "explore_linear" else getattr(sw, name)
    return factory(POINTS) if name in NEEDS_POINTS else factory()


def _boxes(figure) -> np.ndarray:
    """Every axes' box in pixels."""
    return np.array([ax.get_position().bounds for ax in figure.axes]) * np.tile(figure.bbox.size, 2)


@pytest.mark.parametrize("name", sorted(SETTLED))
@pytest.mark.parametrize("width", [None, 620, 1400], ids=["as-made", "620px", "1400px"])
def test_an_explorer_is_laid_out_as_a_fresh_constrained_layout_would(name, width):
    """The axes sit where a fresh constrained layout puts them (to the pixel), once the
    explorer is made and once the page reports the width of its output area: no tick
    label cut off or crowded by a layout made for other labels or another size."""
    from matplotlib.layout_engine import ConstrainedLayoutEngine

    explorer = _made(name)
    if width is not None:
        explorer._size_probe.value = f"{width + FRAME_PX} 900"
        np.testing.assert_allclose(explorer.figure.bbox.size[0], width)
    laid_out = _boxes(explorer.figure)
    ConstrainedLayoutEngine().execute(explorer.figure)
    np.testing.assert_allclose(_boxes(explorer.figure), laid_out, atol=1.0)
    explorer.close()
