"""Helpers for the plotting and widget tests: headless matplotlib, synthesized mouse
events, every artist's data. (A plain module, not a conftest, to keep out of main's way.)"""

import matplotlib

matplotlib.use("agg")

import numpy as np
from matplotlib.backend_bases import MouseButton, MouseEvent
from matplotlib.collections import LineCollection
from matplotlib.quiver import Quiver
from matplotlib.text import Text


def send_mouse(explorer, name, xy, *, button=MouseButton.LEFT, shift=False, pixels=False):
    """Process one synthesized mouse event through the canvas callbacks.

    ``xy`` is in data coordinates of ``figure.axes[0]`` unless ``pixels``.
    """
    canvas = explorer.figure.canvas
    x, y = xy if pixels else explorer.figure.axes[0].transData.transform(xy)
    motion = name == "motion_notify_event"
    # like a browser, a motion event reports the buttons held: the left one while dragging
    held = {button} if motion and getattr(explorer, "_drag_index", None) is not None else set()
    event = MouseEvent(
        name,
        canvas,
        x,
        y,
        button=None if motion else button,
        key="shift" if shift else None,
        modifiers={"shift"} if shift else None,
        buttons=held if motion else None,
    )
    canvas.callbacks.process(name, event)
    return event


def drag(explorer, i, target, steps=5):
    """Press on point ``i``, move in ``steps`` to ``target`` (data), release."""
    start = explorer.points[i]
    send_mouse(explorer, "button_press_event", start)
    for s in range(1, steps + 1):
        send_mouse(
            explorer, "motion_notify_event", start + (np.asarray(target) - start) * s / steps
        )
    send_mouse(explorer, "button_release_event", target)


def artist_arrays(figure):
    """Every array of coordinates that any artist of ``figure`` holds."""
    for ax in figure.axes:
        yield np.array(ax.get_xlim() + ax.get_ylim())
        for line in ax.lines:
            yield np.asarray(line.get_xydata(), dtype=float)
        for collection in ax.collections:
            if isinstance(collection, Quiver):
                yield np.asarray(collection.get_offsets(), dtype=float)
                yield np.asarray(collection.U, dtype=float)
                yield np.asarray(collection.V, dtype=float)
            elif isinstance(collection, LineCollection):
                for segment in collection.get_segments():
                    yield np.asarray(segment, dtype=float)


def assert_artists_finite(figure):
    for array in artist_arrays(figure):
        assert np.isfinite(array).all(), f"non-finite data reached an artist: {array}"


POINTS5 = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0]])


def drawn_texts(figure):
    """Every text a draw shows: titles, labels, legends, marks and the tick labels in view
    (an axis keeps tick labels beyond its limits, which a draw leaves out)."""
    figure.canvas.draw()
    ticks, shown = set(), set()
    for ax in figure.axes:
        for axis in (ax.xaxis, ax.yaxis):
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                ticks.update((tick.label1, tick.label2))
            for tick in axis._update_ticks():  # the ones a draw draws
                shown.update((tick.label1, tick.label2))
    return [
        text
        for text in figure.findobj(Text)
        if text.get_visible() and text.get_text() and (text not in ticks or text in shown)
    ]


def texts_cut_off(figure):
    """The texts of ``figure`` whose window extent is not inside the figure."""
    renderer = figure.canvas.get_renderer()
    box = figure.bbox
    cut = []
    for text in drawn_texts(figure):
        e = text.get_window_extent(renderer)
        if not (box.x0 <= e.x0 and e.x1 <= box.x1 and box.y0 <= e.y0 and e.y1 <= box.y1):
            cut.append(text.get_text())
    return cut
