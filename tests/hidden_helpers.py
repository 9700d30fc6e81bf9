"""What a student must never see, and how the browser tests look for it (used by
tests/test_browser_lessons.py and tests/test_browser_hidden.py).

A lesson's *forbidden* texts are the lines of its entry in lessons/lecturer-notes.md, the
bodies of its exercises' reference solutions and a "✔ Correct" (no reference may have
run); ``assert_nothing_hidden_shows`` looks for them in the text of every cell on screen,
``present_all`` walks the slideshow from the title to the last slide and looks on every
slide, and ``assert_the_students_functions_were_used`` asks the kernel whether the checks
and the later cells saw the student's own (unfinished) function.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import time
import urllib.request
from contextlib import suppress
from pathlib import Path

import nbformat
from browser_helpers import ROOT, open_in_lab

from splinelab import exercises as ex

LESSONS = sorted((ROOT / "lessons").glob("[0-9][0-9]_*.ipynb"))
NOTES = ROOT / "lessons" / "lecturer-notes.md"
#: a lesson's Run All on a loaded machine: generous
TIMEOUT_MS = 180_000

#: indices of the notebook's cells on screen (a slideshow hides the others)
VISIBLE = """() => [...document.querySelectorAll(
        '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook .jp-Cell')]
    .map((cell, i) => [i, cell.offsetParent !== null
        && getComputedStyle(cell).visibility !== 'hidden'])
    .filter(([, shown]) => shown).map(([i]) => i)"""

#: the text of the cells on screen, in order
VISIBLE_TEXT = """() => [...document.querySelectorAll(
        '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook .jp-Cell')]
    .filter(cell => cell.offsetParent !== null
        && getComputedStyle(cell).visibility !== 'hidden')
    .map(cell => cell.innerText).join('\\n')"""

#: every code cell ran once since the counts were cleared, and the kernel is idle
FINISHED = """() => {
    const panel = window.jupyterapp.shell.currentWidget;
    const code = panel.content.widgets.filter(c => c.model.type === 'code');
    const status = panel.sessionContext.session?.kernel?.status;
    const prompts = [...panel.node.querySelectorAll('.jp-InputPrompt')];
    return status === 'idle' && code.every(c => c.model.executionCount !== null)
        && prompts.every(p => !p.innerText.includes('*'));
}"""

CLEAR_COUNTS = """() => {
    const panel = window.jupyterapp.shell.currentWidget;
    for (const cell of panel.content.widgets) {
        if (cell.model.type === 'code') { cell.model.executionCount = null; }
    }
}"""


def _squash(text: str) -> str:
    return re.sub(r"\s+", "", text)


def _lesson_notes(title: str) -> list[str]:
    """The lines of the lesson's entry in the notes file that a student must never see."""
    text = NOTES.read_text()
    start = text.index(f"## {title}\n")
    end = text.find("\n## ", start + 1)
    block = text[start : end if end > 0 else None]
    return [
        line.split(":**", 1)[1].strip()
        for line in block.splitlines()
        if line.startswith(("- **Land:**", "- **Show:**", "- **Drag:**"))
    ]


def forbidden_for(path: Path) -> dict[str, str]:
    """{what: squashed text} that must never be on a student's screen for this lesson."""
    title = nbformat.read(path, as_version=4).cells[0].source.split("\n", 1)[0][2:].strip()
    forbidden = {"the notes marker": _squash("Lecturer's notes"), "a pass": "✔Correct"}
    for number, line in enumerate(_lesson_notes(title)):
        forbidden[f"note line {number}"] = _squash(line)[:80]
    for exercise in ex.catalogue():
        if exercise.lesson == path.stem:
            body = exercise.source.split("\n", 1)[1]
            forbidden[f"the solution of {exercise.name}"] = _squash(body)
    return forbidden


def assert_nothing_hidden_shows(page, forbidden: dict[str, str], where: str) -> None:
    _assert_none_in(page.evaluate(VISIBLE_TEXT), forbidden, where)


def _assert_none_in(text: str, forbidden: dict[str, str], where: str) -> None:
    shown = _squash(text)
    for what, hidden in forbidden.items():
        assert hidden not in shown, f"{where}: {what} is on screen"


def log(message: str) -> None:
    if os.environ.get("SPLINELAB_BROWSER_LOG"):
        print(f"{time.strftime('%H:%M:%S')} {message}", flush=True)


def run_command(page, command: str) -> None:
    log(f"start {command}")
    page.evaluate(CLEAR_COUNTS)
    # not awaited: the restart waits for its dialog, which is answered below
    page.evaluate(f"() => {{ window.jupyterapp.commands.execute('{command}'); }}")
    if command == "notebook:restart-run-all":
        page.locator(".jp-Dialog .jp-mod-accept").click()
    page.wait_for_function(FINISHED, timeout=TIMEOUT_MS, polling=500)
    log(f"done {command}")


def cell_outputs(page) -> list[str]:
    return page.evaluate(
        """() => window.jupyterapp.shell.currentWidget.content.widgets.map(cell =>
            cell.model.type !== 'code' ? '' : [...Array(cell.model.outputs.length).keys()]
              .map(i => JSON.stringify(cell.model.outputs.get(i).toJSON())).join('\\n'))"""
    )


def _exercise_names(path: Path) -> list[str]:
    return [e.name for e in ex.catalogue() if e.lesson == path.stem]


def assert_the_students_functions_were_used(page, kernel, path: Path, where: str) -> None:
    cells = nbformat.read(path, as_version=4).cells
    outputs = cell_outputs(page)
    for name in _exercise_names(path):
        (i,) = [k for k, c in enumerate(cells) if c.source.startswith(f"ex.check_{name}(")]
        assert "returned None" in outputs[i], f"{where}: the check of {name} saw no stub"
        assert "Correct" not in outputs[i]
        source = kernel.value(f"__import__('inspect').getsource({name})")
        assert "# your code here" in source, f"{where}: {name} is not the student's stub"
        assert kernel.value(f"ex.has_passed({name})") is False
    assert kernel.value("'splinelab_course' in __import__('sys').modules") is False
    for i, cell in enumerate(cells):  # later cells built on the student's functions say so
        if cell.cell_type == "code" and "ex.ready(" in cell.source:
            assert "This cell uses your" in outputs[i], f"{where}: cell {i}"


#: after the next frame has been drawn: the slide that a command moved to is laid out
NEXT_FRAME = "() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))"


def _deck(page, command: str, args: str = "{}") -> None:
    """Run a jupyterlab-slideshow command and wait for it (its promise) and the next frame."""
    page.evaluate(f"() => window.jupyterapp.commands.execute('{command}', {args})")
    page.evaluate(NEXT_FRAME)


def _slideshow_stored_as_running(lab) -> bool:
    """jupyterlab-slideshow's setting "active", as the server stores it."""
    request = urllib.request.Request(
        f"{lab.base}/lab/api/settings/jupyterlab-slideshow:plugin",
        headers={"Authorization": f"token {lab.token}"},
    )
    with urllib.request.urlopen(request, timeout=10) as answer:
        return bool(json.load(answer)["settings"].get("active"))


def _stop_slideshow(page, lab) -> None:
    """End a running slideshow (Esc's command) and wait until JupyterLab has stored that
    it ended: a running one is remembered for the next notebook opened, in any workspace."""
    with suppress(Exception):  # a page that has crashed has no slideshow to end
        page.evaluate("() => window.jupyterapp?.commands.execute('deck:stop')")
    deadline = time.monotonic() + TIMEOUT_MS / 1000
    while _slideshow_stored_as_running(lab):
        assert time.monotonic() < deadline, "the slideshow is still stored as running"
        time.sleep(0.1)


#: one step of the slideshow (a jupyterlab-slideshow command, awaited, and the next frame
#: drawn), then what is on screen: the indices and the text of the cells shown. One call
#: into the page per step.
STEP = f"""async ([command, args]) => {{
    if (command !== null) {{
        await window.jupyterapp.commands.execute(command, args);
        await ({NEXT_FRAME})();
    }}
    return [({VISIBLE})(), ({VISIBLE_TEXT})()];
}}"""


def present_all(page, lab, forbidden: dict[str, str], where: str, last: int) -> set[int]:
    """Present from the title to the end; return the indices of the cells shown."""
    page.evaluate("window.jupyterapp.shell.currentWidget.content.activeCellIndex = 0")
    seen: set[int] = set()
    try:
        _deck(page, "deck:start")
        page.wait_for_selector(".jp-Deck")
        page.wait_for_function(
            f"() => document.body.dataset.jpDeckMode === 'presenting' && ({VISIBLE})().includes(0)",
            timeout=TIMEOUT_MS,
        )
        unchanged = 0
        step = [None, {}]  # the first slide: as it is
        for _ in range(150):
            visible, text = page.evaluate(STEP, step)
            _assert_none_in(text, forbidden, f"{where}, slide at cells {visible}")
            unchanged = unchanged + 1 if set(visible) <= seen else 0
            seen.update(visible)
            if last in visible and unchanged >= 3:  # the last slide, and no step goes further
                break
            step = ["deck:go", {"direction": "down", "alternate": "forward"}]
    finally:
        _stop_slideshow(page, lab)
    page.wait_for_function("() => document.body.dataset.jpDeckMode === undefined")
    log(f"slideshow: {len(seen)} cells seen")
    return seen


def copy_lesson(lab, path: Path) -> Path:
    """The lesson, copied into a new folder on the shared server."""
    copy = lab.folder_for(f"hidden-{path.stem}") / path.name
    shutil.copy(path, copy)
    return copy


def open_lesson(page, lab, path: Path) -> None:
    open_in_lab(page, lab, path)
    page.set_default_timeout(TIMEOUT_MS)


def last_slide(path: Path) -> int:
    """The index of the lesson's last slide ("What you learned")."""
    cells = nbformat.read(path, as_version=4).cells
    return max(i for i, c in enumerate(cells) if c.source.startswith("## What you learned"))


def meant_for_slides(path: Path) -> set[int]:
    """The indices of the cells that the slideshow is meant to show."""
    cells = nbformat.read(path, as_version=4).cells
    return {
        i
        for i, c in enumerate(cells)
        if c.metadata.get("slideshow", {}).get("slide_type") not in {"skip", "notes"}
    }


def assert_hidden_after(page, lab, lesson: Path, copy: Path, where: str) -> None:
    """After a run of ``copy`` (of ``lesson``) in ``page``: nothing forbidden on screen, the
    checks and the later cells saw the student's stubs, and no slide from the title to the
    last shows anything forbidden; every cell meant for a slide was on one."""
    forbidden = forbidden_for(lesson)
    assert_nothing_hidden_shows(page, forbidden, f"{lesson.stem} after {where}")
    kernel = lab.kernel(copy)
    try:
        assert_the_students_functions_were_used(page, kernel, lesson, where)
    finally:
        kernel.close()
    last = last_slide(lesson)
    seen = present_all(page, lab, forbidden, f"{lesson.stem} slideshow after {where}", last)
    assert last in seen, "the slideshow reached the last slide"
    missed = meant_for_slides(lesson) - seen
    assert not missed, f"cells never on a slide: {sorted(missed)}"
