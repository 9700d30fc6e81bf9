"""In a real browser, lesson by lesson: a student sees no lecturer's note and no reference
solution after *Run All* and after *Restart Kernel and Run All*, and every explorer fits
the screen it is shown on.

JupyterLab in headless Chromium runs each lesson twice, in one page, the way a class uses
it: *Run All* in the students' notebook style, then the kernel changed to the lecturer's
projector style (``SPLINELAB_STYLE=projector``) and *Restart Kernel and Run All*. After
each run:

- hidden means hidden (tests/hidden_helpers.py): in the notebook and on every slide from
  the title to the last, no line of the lesson's lecturer's notes, no reference solution
  and no "✔ Correct"; the checks and every later cell saw the student's own (unfinished)
  function, and no reference ran.

On the notebook-style run the tests measure the drawn boxes of every explorer's canvas,
controls and readouts against the area they can be seen in (the viewport, cut by every
ancestor that clips them):

- at 1024 × 768, 1280 × 800, 1366 × 768 and 1920 × 1080, with the file browser open and
  closed, every box is whole on screen horizontally and nothing from the figure up to the
  notebook scrolls sideways;
- the figures are laid out again when the area changes: the canvas fills the width of
  its output area, shrinks with it when the window narrows or the file browser opens,
  and grows back when the room comes back.

On the projector-style run, in the slideshow (jupyterlab-slideshow), at 1024 × 768,
1280 × 720, 1366 × 768 and 1920 × 1080, every explorer on its slide is whole on screen
with nothing scrolling sideways and its text at least 16 px high; at 1920 × 1080 the
figure takes at least 70 % of the slide's width and the readouts are on the same screen.
And when Esc ends the slideshow, the file browser it closed is open again and the
notebook shows the cell of the slide that was on screen.

The sizes are set one after another on the page: every size after the first is also a
change of the area that the figures must follow. The tests of a lesson run in the order
they are written here (``RUN_BY_LESSON``, tests/conftest.py); each asks the workbench for
the run it needs, so a test run on its own makes that run first.
"""

from __future__ import annotations

import time
from pathlib import Path

import hidden_helpers as hidden
import nbformat
import pytest
from browser_helpers import (
    AFTER_DECK_RESTORE,
    ARTIFACTS,
    MEASURE_EXPLORERS,
    PROJECTOR_KERNEL,
    SHARED,
    TIMEOUT_MS,
    keep_failure,
    missing,
    set_sidebar,
    wait_idle,
    wait_settled,
)
from browser_helpers import RAN_ALL as DRAWN

pytestmark = pytest.mark.browser

#: tests/conftest.py runs this module's tests lesson by lesson, in the order written here
RUN_BY_LESSON = True

LESSONS = hidden.LESSONS
NOTEBOOK_SIZES = [(1024, 768), (1280, 800), (1366, 768), (1920, 1080)]
SLIDE_SIZES = [(1024, 768), (1280, 720), (1366, 768), (1920, 1080)]
#: a box may pass the edge of its area by this much (sub-pixel rounding of the layout)
SLACK = 1.0
#: seconds a figure may take to follow a change of its area (on a loaded machine the
#: browser's resize and the kernel's new frame can come after a quiet moment)
FOLLOW_S = 30
#: the canvas fills its output area: at least this share of its width
FILLS = 0.9
#: in the slideshow at 1920 × 1080: the figure's share of the slide's width at least
SLIDE_SHARE = 0.7
#: projector style: the smallest text of the controls and readouts, in CSS pixels
PROJECTOR_TEXT_PX = 16.0
#: the least height of a figure's panels on a slide (splinelab/widgets/live/figure.js)
LEAST_ON_SLIDE_PX = 160
#: what a figure's subslide reveals under it, at most this share of the slide's height,
#: has its room on the slide (longer fragments start a subslide of their own)
SHORT_FRAGMENTS = 0.3
#: the text of a slide grows with it: a paragraph at least this share of the slide's width
#: high (the lessons' slideshow style), never below JupyterLab's 14 px
SLIDE_TEXT_VW = 0.0115
#: the font size of the first paragraph the slide shows (None: it shows none)
SLIDE_TEXT_PX = """() => {
    const shown = [...document.querySelectorAll('.jp-Deck .jp-RenderedMarkdown p')]
        .find(p => p.getBoundingClientRect().height > 0);
    return shown ? parseFloat(getComputedStyle(shown).fontSize) : null;
}"""
#: a figure held below its panels' aspect leaves at most this much of its slide's height
#: free (the figure keeps 40 px from the slide's bottom edge)
SLIDE_MARGIN_PX = 80
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
#: the runs of a lesson, in the order the workbench makes them
RUNS = ("opened", "run all", "projector")


def _size_id(size) -> str:
    return f"{size[0]}x{size[1]}"


def _explorers_stored(lesson: Path) -> int:
    notebook = nbformat.read(lesson, as_version=4)
    return sum(
        1
        for cell in notebook.cells
        for output in cell.get("outputs", [])
        if WIDGET_VIEW in output.get("data", {})
    )


#: change the notebook's kernel to another kernelspec (a new kernel; outputs stay)
CHANGE_KERNEL = """async (name) => {
    const panel = window.jupyterapp.shell.currentWidget;
    await panel.sessionContext.changeKernel({name});
}"""


class Workbench:
    """One page of the session's browser, JupyterLab loaded once, one lesson open at a
    time, a copy of it in a folder of the server's: as opened, after *Run All* in the
    students' notebook style, or after the kernel was changed to the lecturer's projector
    style and *Restart Kernel and Run All* ran."""

    def __init__(self, browser, lab):
        self.lab = lab
        self.context = browser.new_context(viewport={"width": 1366, "height": 768})
        self.page = self.context.new_page()
        self.page.set_default_timeout(TIMEOUT_MS)
        self.lesson: Path | None = None
        self.run: str | None = None  # one of RUNS
        self.path: Path | None = None  # the copy on the server
        self.loaded = False
        self.presenting = False
        self.explorer_cells: list[int] = []

    def _relative(self, path: Path) -> str:
        return path.relative_to(self.lab.root).as_posix()

    def open(self, lesson: Path):
        """A fresh copy of ``lesson`` opened in the page (notebook kernel), no cell run."""
        self._close()
        self.path = hidden.copy_lesson(self.lab, lesson)
        relative = self._relative(self.path)
        page = self.page
        if not self.loaded:
            page.goto(self.lab.url(relative))
            self.loaded = True
        else:
            page.evaluate("(path) => window.jupyterapp.commands.execute('docmanager:open', {path})",
                          relative)  # fmt: skip
        page.wait_for_function(
            """(path) => {
                const panel = window.jupyterapp?.shell.currentWidget;
                const kernel = panel?.sessionContext?.session?.kernel;
                return panel?.context?.path === path && kernel?.status === 'idle'
                    && panel.content.widgets.length > 0;
            }""",
            arg=relative,
            timeout=TIMEOUT_MS,
        )
        self.lesson, self.run = lesson, "opened"
        # a slideshow left running elsewhere would present this notebook too
        if page.locator(".jp-Deck").count():
            page.evaluate("window.jupyterapp.commands.execute('deck:stop')")
            page.wait_for_function("() => document.querySelector('.jp-Deck') === null")
        return page

    def advance(self, run: str):
        """Make the next run of the open lesson: ``"run all"`` (Run All, notebook style) or
        ``"projector"`` (the kernel changed to the projector style, then Restart Kernel and
        Run All)."""
        assert RUNS.index(run) == RUNS.index(self.run) + 1, (self.run, run)
        page = self.page
        self._stop_presenting()
        if run == "run all":
            hidden.run_command(page, "runmenu:run-all")
        else:
            page.evaluate(CHANGE_KERNEL, PROJECTOR_KERNEL)
            wait_idle(page)
            hidden.run_command(page, "notebook:restart-run-all")
        explorers = _explorers_stored(self.lesson)
        page.wait_for_function(DRAWN, arg=explorers, timeout=TIMEOUT_MS * 2)
        wait_idle(page)
        self.run = run
        self.explorer_cells = page.evaluate(
            """() => [...document.querySelectorAll('.jp-Notebook .jp-Cell')]
                .map((cell, i) => cell.querySelector('.splinelab-explorer') ? i : -1)
                .filter(i => i >= 0)"""
        )
        assert len(self.explorer_cells) == explorers, self.explorer_cells
        return page

    def at(self, lesson: Path, run: str):
        """The page with ``lesson`` after ``run``: the runs still missing are made, from a
        fresh copy if the page is past ``run`` or shows another lesson."""
        if self.lesson != lesson or RUNS.index(self.run) > RUNS.index(run):
            self.open(lesson)
        while self.run != run:
            self.advance(RUNS[RUNS.index(self.run) + 1])
        return self.page

    def notebook(self, lesson: Path, size, sidebar: bool):
        """``lesson`` after Run All in the notebook style, at ``size``, the file browser
        open or not."""
        page = self.at(lesson, "run all")
        page.set_viewport_size({"width": size[0], "height": size[1]})
        set_sidebar(page, sidebar)
        wait_settled(page)
        _wait_until_followed(page)
        return page

    def deck(self, lesson: Path, size):
        """``lesson`` presented as slides in the projector style, at ``size``."""
        page = self.at(lesson, "projector")
        if not page.evaluate("window.jupyterapp.commands.hasCommand('deck:start')"):
            missing('jupyterlab-slideshow is not installed; `pip install -e ".[lecture]"`')
        page.set_viewport_size({"width": size[0], "height": size[1]})
        if not self.presenting:
            page.evaluate("window.jupyterapp.shell.currentWidget.content.activeCellIndex = 0")
            page.evaluate("window.jupyterapp.commands.execute('deck:start')")
            page.wait_for_selector(".jp-Deck")
            self.presenting = True
        return page

    def show_cell(self, index: int) -> None:
        """Go to the slide that shows cell ``index`` and wait for its figure to settle."""
        page = self.page
        page.evaluate(f"window.jupyterapp.shell.currentWidget.content.activeCellIndex = {index}")
        page.wait_for_function(
            """(i) => {
                const cell = document.querySelectorAll('.jp-Notebook .jp-Cell')[i];
                const explorer = cell?.querySelector('.splinelab-explorer canvas');
                return explorer != null && explorer.offsetParent !== null;
            }""",
            arg=index,
        )
        wait_settled(page)

    def _stop_presenting(self) -> None:
        if self.presenting:
            self.page.evaluate("window.jupyterapp.commands.execute('deck:stop')")
            self.page.wait_for_function("() => document.querySelector('.jp-Deck') === null")
            self.page.evaluate(AFTER_DECK_RESTORE)  # the figures have given the sidebar back
            self.presenting = False

    def _close(self) -> None:
        if self.lesson is None:
            return
        page = self.page
        self._stop_presenting()
        # dispose of the tab without the "save your changes?" dialog, then end its kernel
        page.evaluate("window.jupyterapp.shell.currentWidget.dispose()")
        relative = self._relative(self.path)
        for session in self.lab.api("GET", "sessions"):
            if session["path"] == relative:
                self.lab.api("DELETE", f"sessions/{session['id']}", timeout=30)
        self.lesson = self.run = None

    def close(self) -> None:
        try:
            self._close()
        finally:
            self.context.close()


@pytest.fixture(scope="module")
def workbench():
    bench = Workbench(SHARED.browser(), SHARED.lab())
    yield bench
    bench.close()


@pytest.fixture(autouse=True)
def _keep_failure(request, workbench):
    yield
    report = getattr(request.node, "report_call", None)
    if report is not None and report.failed:
        keep_failure(workbench.page, workbench.lab.folder, f"lessons-{request.node.name}")


# --------------------------------------------------------------------- the checks
def _where(lesson: Path, explorer: dict) -> str:
    return f"{lesson.stem}, explorer in cell {explorer['cell']}"


def _outside(box: dict, vertical: bool = False) -> str | None:
    """How ``box`` passes the edges of its visible area, or None if it is whole inside."""
    area = box["area"]
    if area["right"] - area["left"] <= 0 or (vertical and area["bottom"] - area["top"] <= 0):
        return "not visible at all"
    cut = []
    if box["left"] < area["left"] - SLACK:
        cut.append(f"{area['left'] - box['left']:.0f} px cut off on the left")
    if box["right"] > area["right"] + SLACK:
        cut.append(f"{box['right'] - area['right']:.0f} px cut off on the right")
    if vertical and box["top"] < area["top"] - SLACK:
        cut.append(f"{area['top'] - box['top']:.0f} px above the screen")
    if vertical and box["bottom"] > area["bottom"] + SLACK:
        cut.append(f"{box['bottom'] - area['bottom']:.0f} px below the screen")
    return ", ".join(cut) or None


def _whole_on_screen(lesson: Path, explorer: dict) -> list[str]:
    """Every box whole horizontally, nothing scrolling sideways: what is wrong."""
    where = _where(lesson, explorer)
    problems = []
    if explorer["canvas"] is None:
        return [f"{where}: no canvas drawn"]
    boxes = [explorer["canvas"], *explorer["controls"], *explorer["readouts"]]
    for box in boxes:
        cut = _outside(box)
        if cut:
            problems.append(f"{where}: {box['what']} {box['width']:.0f} px wide, {cut}")
    problems += [f"{where}: {e} scrolls sideways" for e in explorer["sideways"]]
    return problems


def _measure(page) -> list[dict]:
    return page.evaluate(MEASURE_EXPLORERS)


def _followed(explorer: dict) -> bool:
    canvas, output = explorer["canvas"], explorer["output"]
    return canvas is None or output is None or canvas["width"] <= output["width"] + SLACK


def _wait_until_followed(page) -> None:
    """Until every figure is no wider than its output area, for FOLLOW_S at most (the
    tests then measure, and say what does not fit)."""
    deadline = time.monotonic() + FOLLOW_S
    while not all(_followed(e) for e in _measure(page)) and time.monotonic() < deadline:
        time.sleep(0.25)
        wait_settled(page)


# ------------------------------------------------------------ hidden means hidden
@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_after_run_all_a_student_sees_no_note_and_no_solution(workbench, lesson):
    page = workbench.open(lesson)
    if not page.evaluate("window.jupyterapp.commands.hasCommand('deck:start')"):
        missing('jupyterlab-slideshow is not installed; `pip install -e ".[lecture]"`')
    forbidden = hidden.forbidden_for(lesson)
    hidden.assert_nothing_hidden_shows(page, forbidden, f"{lesson.stem} as opened")
    workbench.advance("run all")
    hidden.assert_hidden_after(page, workbench.lab, lesson, workbench.path, "Run All")
    exercises = page.locator(".jp-Cell", has_text="write your function in the first cell")
    exercises.first.scroll_into_view_if_needed()
    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / f"hidden-{lesson.stem}-run-all.png"))


# ---------------------------------------------------------------------- notebook
@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
@pytest.mark.parametrize("sidebar", [True, False], ids=["file-browser-open", "file-browser-closed"])
@pytest.mark.parametrize("size", NOTEBOOK_SIZES, ids=_size_id)
def test_every_explorer_is_whole_on_screen_in_the_notebook(workbench, lesson, size, sidebar):
    page = workbench.notebook(lesson, size, sidebar)
    explorers = _measure(page)
    assert len(explorers) == len(workbench.explorer_cells)
    problems = [p for explorer in explorers for p in _whole_on_screen(lesson, explorer)]
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_explorers_follow_their_area_when_it_changes(workbench, lesson):
    wide = (1920, 1080)
    stages = [("wide", wide, False), ("narrow", (1024, 768), True), ("wide again", wide, False)]
    measured = {}
    for stage, size, sidebar in stages:
        measured[stage] = _measure(workbench.notebook(lesson, size, sidebar))
        assert len(measured[stage]) == len(workbench.explorer_cells), stage
    problems = []
    for first, narrow, again in zip(*measured.values()):
        where = _where(lesson, first)
        if None in (first["canvas"], narrow["canvas"], again["canvas"]):
            problems.append(f"{where}: no canvas drawn")
            continue
        for stage, explorer in zip(measured, (first, narrow, again)):
            canvas, output = explorer["canvas"]["width"], explorer["output"]["width"]
            if canvas > output + SLACK:
                problems.append(f"{where}, {stage}: canvas {canvas:.0f} px in {output:.0f} px")
            elif canvas < FILLS * output:
                problems.append(
                    f"{where}, {stage}: canvas {canvas:.0f} px fills {canvas / output:.0%}"
                    f" of its {output:.0f} px output area (at least {FILLS:.0%})"
                )
        grew_back = again["canvas"]["width"] - first["canvas"]["width"]
        if abs(grew_back) > 2 * SLACK:
            problems.append(
                f"{where}: {first['canvas']['width']:.0f} px wide at first,"
                f" {again['canvas']['width']:.0f} px once the room came back"
            )
    assert not problems, "\n".join(problems)


# ------------------------------------------- hidden after Restart Kernel and Run All
@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_after_restart_and_run_all_a_student_sees_no_note_and_no_solution(workbench, lesson):
    """The same page after Run All: the kernel changed to the projector style (what a
    lecturer presents with), then Restart Kernel and Run All."""
    page = workbench.at(lesson, "run all")
    workbench.advance("projector")
    hidden.assert_hidden_after(page, workbench.lab, lesson, workbench.path, "Restart & Run All")


# --------------------------------------------------------------------- slideshow
@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
@pytest.mark.parametrize("size", SLIDE_SIZES, ids=_size_id)
def test_every_explorer_fits_its_slide_in_the_projector_style(workbench, lesson, size):
    page = workbench.deck(lesson, size)
    problems = []
    for index in workbench.explorer_cells:
        workbench.show_cell(index)
        shown = [e for e in _measure(page) if e["cell"] == index]
        assert len(shown) == 1, f"{lesson.stem}: cell {index} shows {len(shown)} explorers"
        (explorer,) = shown
        if _whole_on_screen(lesson, explorer) or any(
            _outside(box, vertical=True) for box in explorer["readouts"]
        ):  # the deck may still be scrolling to the slide: what stays so is a problem
            page.wait_for_timeout(600)
            wait_settled(page)
            (explorer,) = [e for e in _measure(page) if e["cell"] == index]
        where = _where(lesson, explorer)
        problems += _whole_on_screen(lesson, explorer)
        text_px = page.evaluate(SLIDE_TEXT_PX)
        if text_px is not None and text_px < max(14.0, SLIDE_TEXT_VW * size[0]) - 0.5:
            problems.append(f"{where}: the slide's text {text_px:.1f} px high at {size[0]} px wide")
        text = explorer["text"]
        if text is not None and text["px"] < PROJECTOR_TEXT_PX - 0.01:
            problems.append(
                f"{where}: text {text['px']:.1f} px high ({text['text']!r}),"
                f" at least {PROJECTOR_TEXT_PX:.0f} px in the projector style"
            )
        figure = explorer["figure"]
        if figure is not None and figure["height"] < min(figure["natural"], 0.9 * size[1]) - 4:
            # held below its aspect: only where the slide, from its first cell to its
            # last (the fragments it keeps room for under the figure), is full to its
            # bottom margin, or overflows
            slide = explorer["slide"]
            used = max(figure["bottom"], figure["end"]) - figure["start"]
            room = (slide["bottom"] - slide["top"]) - used
            if room > SLIDE_MARGIN_PX:
                problems.append(
                    f"{where}: panels {figure['height']:.0f} px high (at their aspect"
                    f" {figure['natural']:.0f} px) with {room:.0f} px of the slide free below"
                )
        if figure is not None:
            # what the figure's subslide reveals under it (the slideshow lays it out
            # before it shows it) appears with the figure whole: it is short, and it has
            # its room on the slide, unless the figure is as small as a slide lets a
            # figure be already; what is longer comes on a subslide of its own
            slide = explorer["slide"]
            height = slide["bottom"] - slide["top"]
            after = figure["end"] - figure["bottom"]
            overflows = figure["end"] - figure["start"] > height
            if after > SHORT_FRAGMENTS * height - 4:
                problems.append(
                    f"{where}: its subslide reveals {after:.0f} px under it,"
                    f" {after / height:.0%} of the slide (at most {SHORT_FRAGMENTS:.0%}):"
                    " the rest belongs on a subslide of its own"
                )
            elif after > 0 and overflows and figure["height"] > LEAST_ON_SLIDE_PX + 4:
                problems.append(
                    f"{where}: the {after:.0f} px revealed under it scroll the slide"
                    f" ({figure['end'] - figure['start']:.0f} px of content on {height:.0f})"
                )
        if size == (1920, 1080) and explorer["canvas"] is not None:
            canvas = explorer["canvas"]
            slide = explorer["slide"]["right"] - explorer["slide"]["left"]
            if canvas["width"] < SLIDE_SHARE * slide:
                problems.append(
                    f"{where}: figure {canvas['width']:.0f} px, {canvas['width'] / slide:.0%}"
                    f" of the {slide:.0f} px slide (at least {SLIDE_SHARE:.0%})"
                )
            for box in explorer["readouts"]:
                cut = _outside(box, vertical=True)
                if cut:
                    problems.append(f"{where}: readout {box['what']}: {cut}")
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("lesson", LESSONS[4:5], ids=[p.stem for p in LESSONS[4:5]])
def test_leaving_the_slideshow_returns_to_the_notebook_as_it_was(workbench, lesson):
    """Esc: the sidebar as it was before the slideshow, the last slide's cell on screen."""
    page = workbench.deck(lesson, (1366, 768))
    workbench._stop_presenting()  # start from the notebook, the file browser open
    set_sidebar(page, True)
    wait_settled(page)
    first, last = workbench.explorer_cells[0], workbench.explorer_cells[-1]
    assert last > first + 5, workbench.explorer_cells  # far enough to need a scroll back
    page.evaluate(f"window.jupyterapp.shell.currentWidget.content.activeCellIndex = {first}")
    page.evaluate("window.jupyterapp.commands.execute('deck:start')")
    page.wait_for_selector(".jp-Deck")
    workbench.presenting = True
    page.wait_for_function("() => window.jupyterapp.shell.leftCollapsed")
    workbench.show_cell(last)
    page.locator(".jp-Deck-Remote").first.press("Escape")  # the slideshow's own key
    page.wait_for_function("() => document.querySelector('.jp-Deck') === null")
    workbench.presenting = False
    page.wait_for_function(
        "() => !window.jupyterapp.shell.leftCollapsed", timeout=10_000
    )  # fmt: skip
    wait_settled(page)
    where = page.evaluate(
        """() => {
            const panel = window.jupyterapp.shell.currentWidget;
            const cell = panel.content.activeCell.node;
            const area = cell.closest('.jp-WindowedPanel-outer').getBoundingClientRect();
            const box = cell.getBoundingClientRect();
            const tab = document.querySelector('.jp-SideBar.jp-mod-left .lm-mod-current');
            return {index: panel.content.activeCellIndex, top: box.top - area.top,
                    height: area.height, tab: tab?.dataset.id ?? null};
        }"""
    )
    assert where["tab"] == "filebrowser", where
    assert where["index"] == last, where
    assert -SLACK <= where["top"] <= 0.25 * where["height"], where  # at the top, not past it
    # and it stays open: the slideshow collapses the sidebars once more a second after it
    # starts, which an early Esc comes before
    page.wait_for_timeout(3000)
    tab = "document.querySelector('.jp-SideBar.jp-mod-left .lm-mod-current')?.dataset.id ?? null"
    assert page.evaluate(f"() => {tab}") == "filebrowser"


@pytest.mark.parametrize("lesson", LESSONS[4:5], ids=[p.stem for p in LESSONS[4:5]])
def test_a_slideshow_slow_to_start_gives_the_sidebar_back_too(workbench, lesson):
    """The slideshow collapses the sidebars once its first slide is up and again a second
    later. On a busy machine the first slide takes seconds: here its collapses come 2 s
    late, the slideshow ends between the two, and the second one, after the end, must not
    keep the sidebar collapsed."""
    page = workbench.deck(lesson, (1366, 768))
    workbench._stop_presenting()
    set_sidebar(page, True)
    wait_settled(page)
    page.evaluate(
        """() => {
            const shell = window.jupyterapp.shell, late = (window.splinelabLate = []);
            for (const name of ['collapseLeft', 'collapseRight']) {
                const own = shell[name].bind(shell);
                shell[name] = () => setTimeout(() => {
                    late.push({name, presenting: document.querySelector('.jp-Deck') !== null});
                    own();
                }, 2000);
            }
        }"""
    )
    try:
        page.evaluate("window.jupyterapp.commands.execute('deck:start')")
        page.wait_for_selector(".jp-Deck")
        workbench.presenting = True
        page.wait_for_function("() => window.jupyterapp.shell.leftCollapsed", timeout=20_000)
        page.evaluate("window.jupyterapp.commands.execute('deck:stop')")
        page.wait_for_function("() => document.querySelector('.jp-Deck') === null")
        workbench.presenting = False
        # the second collapse, after the end: the state this test is about
        page.wait_for_function(
            "() => window.splinelabLate.some((c) => c.name === 'collapseLeft' && !c.presenting)",
            timeout=20_000,
        )
    finally:
        page.evaluate(
            """() => { delete window.jupyterapp.shell.collapseLeft;
                       delete window.jupyterapp.shell.collapseRight; }"""
        )
    page.wait_for_function("() => !window.jupyterapp.shell.leftCollapsed", timeout=10_000)
    page.wait_for_timeout(500)  # and it stays open
    tab = "document.querySelector('.jp-SideBar.jp-mod-left .lm-mod-current')?.dataset.id ?? null"
    assert page.evaluate(f"() => {tab}") == "filebrowser"
