"""In a real browser: JupyterLab runs a notebook with an explorer, headless Chromium moves a
slider with the keyboard and drags a control point with the mouse, and the figure's pixels
and the readouts follow the kernel; a lesson presented as slides keeps its figures live.

The JupyterLab server and the Chromium are the session's shared ones (tests/conftest.py,
tests/browser_helpers.py). Without Chromium at /usr/bin/chromium or without playwright the
tests are skipped, except in CI (the CI environment variable set), where they fail.
Screenshots and the server log of a failure are kept under test-artifacts/.
"""

from __future__ import annotations

import nbformat
import numpy as np
import pytest
from browser_helpers import (  # noqa: F401  (ROOT … launch_chromium: imported from here)
    ARTIFACTS,
    CHROMIUM,
    FLAGS,
    ROOT,
    TIMEOUT_MS,
    Kernel,
    free_port,
    jupyter_lab,
    keep_failure,
    launch_chromium,
    missing,
    notebook,
    open_in_lab,
    open_notebook,
    pixels,
    readout,
    requirements,
    run_all,
    wait_for_readout,
    wait_idle,
)

# the helpers' earlier names, for the browser tests that import them from this module
_free_port, _missing, _requirements = free_port, missing, requirements
_pixels, _readout, _wait_for_readout, _wait_idle = pixels, readout, wait_for_readout, wait_idle

POINTS = [[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0]]

pytestmark = pytest.mark.browser


def _notebook(path):
    return notebook(
        path,
        [
            "%matplotlib widget",
            # the kernel-drawn explorer (ipympl), as lessons 00-03, 05 and 06 use it
            "import numpy as np\nfrom splinelab.widgets.explorers import CardinalExplorer",
            f"ex = CardinalExplorer(np.array({POINTS}), k=0.5, t=0.3)\nex",
        ],
    )


def test_slider_and_drag_in_jupyterlab(lab, page):
    path = _notebook(lab.folder_for("explorers") / "explorers.ipynb")
    open_in_lab(page, lab, path)
    run_all(page)
    canvas = page.locator(".splinelab-explorer canvas").last
    canvas.wait_for(state="visible")
    _wait_for_readout(page, "k", "0.5")
    _wait_idle(page)
    # one persistent figure: no second canvas below the first, no pyplot copy
    assert page.locator(".jupyter-matplotlib-figure").count() == 1
    kernel = lab.kernel(path)
    try:
        page.wait_for_timeout(500)  # let the first image arrive
        before = _pixels(canvas)

        # the keyboard moves the first slider (k) by one step
        handle = page.locator(".splinelab-explorer .noUi-handle").first
        handle.focus()
        page.keyboard.press("ArrowRight")
        _wait_for_readout(page, "k", "0.55")
        assert kernel.value("ex.params['k']") == pytest.approx(0.55)
        page.wait_for_timeout(500)
        after_slider = _pixels(canvas)
        assert (after_slider != before).any(axis=2).sum() > 100  # the tangents grew

        # the mouse drags P_2 by (+60, +40) screen pixels
        # figure pixels (origin bottom left, dpi scaled by the device pixel ratio)
        x, y, height, ratio = kernel.value(
            "[*ex.figure.axes[0].transData.transform(ex.points[2]).tolist(),"
            " ex.figure.bbox.height, ex.figure.dpi / 100]"
        )
        box = canvas.bounding_box()
        start = (box["x"] + x / ratio, box["y"] + (height - y) / ratio)
        c_before = _readout(page, "c(t)")
        page.mouse.move(*start)
        page.mouse.down()
        for s in range(1, 11):
            page.mouse.move(start[0] + 6 * s, start[1] - 4 * s)
            page.wait_for_timeout(30)
        page.mouse.up()
        _wait_idle(page)
        page.wait_for_timeout(500)
        moved = np.array(kernel.value("ex.points.tolist()"))
        assert not np.allclose(moved[2], POINTS[2]), "the drag did not reach the kernel"
        kernel.run("from splinelab.widgets._explorer import format_value")
        expected = kernel.value("format_value(ex.readouts['c(t)'])")
        assert expected != c_before
        _wait_for_readout(page, "c(t)", expected)
        after_drag = _pixels(canvas)
        assert (after_drag != after_slider).any(axis=2).sum() > 100
        assert page.locator(".jupyter-matplotlib-figure").count() == 1
        assert kernel.value("ex.status") == ""
        ARTIFACTS.mkdir(exist_ok=True)
        page.screenshot(path=str(ARTIFACTS / "browser-final.png"))
    finally:
        kernel.close()


#: the indices of the cells on screen (a slideshow hides the others)
VISIBLE_CELLS = """[...document.querySelectorAll('.jp-Notebook .jp-Cell')]
    .map((cell, i) => [i, cell.offsetParent !== null
        && getComputedStyle(cell).visibility !== 'hidden'])
    .filter(([, shown]) => shown).map(([i]) => i)"""


def _visible_cells(page) -> list[int]:
    return page.evaluate(f"() => {VISIBLE_CELLS}")


def test_a_lesson_as_slides_keeps_its_figures_live(lab, page):
    """Lecture mode: lesson 04's first section, presented with jupyterlab-slideshow."""
    lesson = nbformat.read(ROOT / "lessons" / "04_cardinal.ipynb", as_version=4)
    starts = [i for i, c in enumerate(lesson.cells) if c.source.startswith("## ")]
    lesson.cells = lesson.cells[: starts[1]]  # title, setup and section 1
    path = lab.folder_for("lecture") / "lecture.ipynb"
    nbformat.write(lesson, path)
    kernel = None
    try:
        open_in_lab(page, lab, path)
        if not page.evaluate("window.jupyterapp.commands.hasCommand('deck:start')"):
            _missing('jupyterlab-slideshow is not installed; `pip install -e ".[lecture]"`')
        page.evaluate("window.jupyterapp.commands.execute('runmenu:run-all')")
        canvas = page.locator(".splinelab-explorer canvas").last
        canvas.wait_for(state="visible")
        _wait_for_readout(page, "k", "0.5")
        _wait_idle(page)
        kernel = lab.kernel(path)

        # present from the first cell: the title alone, no figure
        page.evaluate("window.jupyterapp.shell.currentWidget.content.activeCellIndex = 0")
        page.evaluate("window.jupyterapp.commands.execute('deck:start')")
        page.wait_for_selector(".jp-Deck")
        page.wait_for_function(f"() => {VISIBLE_CELLS}.join() === '0'")
        assert not canvas.is_visible()
        shown = set(_visible_cells(page))
        for _ in range(6):  # Space: to the next fragment, subslide or slide
            page.evaluate(
                "window.jupyterapp.commands.execute('deck:go',"
                " {direction: 'down', alternate: 'forward'})"
            )
            page.wait_for_timeout(700)
            shown.update(_visible_cells(page))
            if canvas.is_visible():
                break
        assert canvas.is_visible(), "no slide showed the explorer"
        assert 0 not in _visible_cells(page), "the title is still on screen"
        page.wait_for_timeout(500)
        before = _pixels(canvas)

        # on the slide, the keyboard moves the k slider and the figure follows (drawn in
        # the page; the kernel hears of it)
        handle = page.locator(".splinelab-explorer input[type=range]").first
        handle.focus()
        page.keyboard.press("ArrowRight")
        _wait_for_readout(page, "k", "0.55")
        explorer = "[v for v in Out.values() if hasattr(v, 'params')][-1]"
        page.wait_for_timeout(800)
        assert kernel.value(f"float({explorer}.params['k'])") == pytest.approx(0.55)
        after = _pixels(canvas)
        assert (after != before).any(axis=2).sum() > 100, "the figure did not change"
        assert page.locator(".jp-Deck").count() >= 1, "the slideshow ended"
        for _ in range(3):  # the rest of the section: every cell meant for the room
            page.evaluate(
                "window.jupyterapp.commands.execute('deck:go',"
                " {direction: 'down', alternate: 'forward'})"
            )
            page.wait_for_timeout(700)
            shown.update(_visible_cells(page))
        hidden = {"skip", "notes"}
        meant = {
            i
            for i, c in enumerate(lesson.cells)
            if c.metadata.get("slideshow", {}).get("slide_type") not in hidden
        }
        assert meant <= shown, f"cells never on a slide: {sorted(meant - shown)}"
        ARTIFACTS.mkdir(exist_ok=True)
        page.screenshot(path=str(ARTIFACTS / "browser-lecture.png"))
    finally:
        # end with Esc's command: JupyterLab remembers a running slideshow for the next
        # notebook it opens, even in another test's workspace
        page.evaluate("window.jupyterapp?.commands.execute('deck:stop')")
        if kernel is not None:
            kernel.close()


#: the canvas's focus ring as drawn: outline style and width of the focused element
FOCUS_RING = """() => {
    const element = document.activeElement;
    const style = getComputedStyle(element);
    return [element.className, style.outlineStyle, style.outlineWidth];
}"""


def test_a_drag_goes_on_past_the_canvas_and_leaves_no_focus_frame(lab, page):
    path = _notebook(lab.folder_for("drag-past") / "drag.ipynb")
    open_in_lab(page, lab, path)
    run_all(page)
    canvas = page.locator(".splinelab-explorer .jupyter-matplotlib-canvas-div canvas").last
    canvas.wait_for(state="visible")
    _wait_for_readout(page, "k", "0.5")
    kernel = lab.kernel(path)
    try:
        # a keyboard step first: after one, the browser rings a focused element
        page.locator(".splinelab-explorer .noUi-handle").first.focus()
        page.keyboard.press("ArrowRight")
        _wait_for_readout(page, "k", "0.55")
        x, y, width, height = kernel.value(
            "[*ex.figure.axes[0].transData.transform(ex.points[4]).tolist(),"
            " *ex.figure.bbox.size.tolist()]"
        )
        x_max = kernel.value("ex.figure.axes[0].get_xlim()[1]")
        box = canvas.bounding_box()
        scale = box["width"] / width
        start = (box["x"] + x * scale, box["y"] + (height - y) * scale)
        page.mouse.move(*start)
        page.mouse.down()
        right = box["x"] + box["width"]
        steps = 12
        for s in range(1, steps + 1):  # on to 150 px past the canvas's right edge
            page.mouse.move(start[0] + (right + 150 - start[0]) * s / steps, start[1])
            page.wait_for_timeout(30)
        _wait_idle(page)
        page.wait_for_timeout(300)
        _wait_idle(page)
        assert kernel.value("ex.dragging"), "the drag ended at the edge of the canvas"
        held = kernel.value("ex.points[4].tolist()")
        assert held[0] > x_max  # past the view, in one motion
        assert kernel.value("ex.figure.axes[0].get_xlim()[1]") == pytest.approx(x_max)
        page.mouse.up()
        _wait_idle(page)
        page.wait_for_timeout(300)
        assert not kernel.value("ex.dragging")
        assert kernel.value("ex.points[4].tolist()") == pytest.approx(held)
        assert kernel.value("ex.figure.axes[0].get_xlim()[1]") > held[0]  # refitted
        name, outline, outline_width = page.evaluate(FOCUS_RING)
        assert "jupyter-matplotlib-canvas-div" in name  # ipympl focused its canvas ...
        assert outline == "none" or outline_width == "0px"  # ... and no frame is drawn
        ARTIFACTS.mkdir(exist_ok=True)
        page.screenshot(path=str(ARTIFACTS / "browser-drag-past.png"))
    finally:
        kernel.close()
