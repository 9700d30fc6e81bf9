"""In a real browser: a lesson presented as slides keeps its figures live (the keyboard
moves a slider on the slide, the figure's pixels and the kernel follow). Every live
figure's drags, keys and sliders in the notebook: tests/test_browser_live.py.

The JupyterLab server and the Chromium are the session's shared ones (tests/conftest.py,
tests/browser_helpers.py). Without Chromium at /usr/bin/chromium or without playwright the
tests are skipped, except in CI (the CI environment variable set), where they fail.
Screenshots and the server log of a failure are kept under test-artifacts/.
"""

from __future__ import annotations

import time

import nbformat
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

pytestmark = pytest.mark.browser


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
        deadline = time.monotonic() + 10  # the page tells the kernel after it has drawn
        while (k := kernel.value(f"float({explorer}.params['k'])")) != pytest.approx(0.55):
            assert time.monotonic() < deadline, f"the kernel's k is {k}, the slide's 0.55"
            time.sleep(0.1)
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
