"""In a real browser, as a student: a student who solves an exercise sees the later cells
use their function, and a solution asked for on purpose is shown without replacing it.

That no lecturer's note and no reference solution shows after *Run All* and after
*Restart Kernel and Run All*, in the notebook and in the slideshow, is tested lesson by
lesson in tests/test_browser_lessons.py, on the same runs that the layout is measured on
(tests/hidden_helpers.py has the checks).
"""

from __future__ import annotations

import nbformat
import pytest
from browser_helpers import ARTIFACTS
from hidden_helpers import (
    LESSONS,
    cell_outputs,
    copy_lesson,
    open_lesson,
    run_command,
)

pytestmark = pytest.mark.browser


SOLVED = """def inscribed_length(radius, m):
    # mine: walk round the corners, not the reference's closed form
    angles = np.linspace(0, 2 * np.pi, m + 1)
    corners = radius * np.column_stack([np.cos(angles), np.sin(angles)])
    return float(sum(np.hypot(*(q - p)) for p, q in zip(corners[:-1], corners[1:])))"""


def test_a_solved_exercise_is_what_the_later_cells_use(lab, page):
    path = LESSONS[0]
    cells = nbformat.read(path, as_version=4).cells
    (stub,) = [i for i, c in enumerate(cells) if c.source.startswith("def inscribed_length(")]
    (later,) = [i for i, c in enumerate(cells) if "ex.ready(inscribed_length)" in c.source]
    copy = copy_lesson(lab, path)
    kernel = None
    try:
        open_lesson(page, lab, copy)
        page.evaluate(
            "([i, source]) => window.jupyterapp.shell.currentWidget.content.widgets[i]"
            ".model.sharedModel.setSource(source)",
            [stub, SOLVED],
        )
        run_command(page, "notebook:restart-run-all")
        outputs = cell_outputs(page)
        assert "✔ Correct" in outputs[stub + 1]
        assert "m =  6: the polygon is 2.83e-01 shorter than the circle" in outputs[later]
        assert "This cell uses your" not in outputs[later]
        kernel = lab.kernel(copy)
        assert "# mine" in kernel.value("__import__('inspect').getsource(inscribed_length)")
        assert kernel.value("ex.has_passed(inscribed_length)") is True
        # asking for the solution on purpose shows it, and changes nothing
        page.evaluate(
            """() => { const panel = window.jupyterapp.shell.currentWidget;
                panel.content.activeCellIndex = panel.content.widgets.length - 1;
                return window.jupyterapp.commands.execute('notebook:insert-cell-below'); }"""
        )
        page.evaluate(
            """() => { const panel = window.jupyterapp.shell.currentWidget;
                panel.content.activeCell.model.sharedModel.setSource(
                    'ex.solution("inscribed_length")');
                return window.jupyterapp.commands.execute('notebook:run-cell'); }"""
        )
        shown = page.locator(".jp-RenderedMarkdown", has_text="Reference solution of")
        shown.last.wait_for(state="visible")
        assert "side = 2 * radius * np.sin(np.pi / m)" in shown.last.inner_text()
        assert "# mine" in kernel.value("__import__('inspect').getsource(inscribed_length)")
        shown.last.scroll_into_view_if_needed()
        ARTIFACTS.mkdir(exist_ok=True)
        page.screenshot(path=str(ARTIFACTS / "hidden-solution-on-request.png"))
    finally:
        if kernel is not None:
            kernel.close()
