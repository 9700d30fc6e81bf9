"""Lecture mode: every lesson can be presented as slides, a section at a time; the
lecturer's notes live in one file beside the lessons (lessons/lecturer-notes.md), never in
a notebook; the projector style can be chosen without editing a lesson.

(The real-browser test that presents a lesson with live figures is in test_browser.py.)
"""

import json
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LESSONS = ROOT / "lessons"
NOTEBOOKS = sorted(LESSONS.glob("[0-9][0-9]_*.ipynb"))
#: None continues the current slide: nbconvert and RISE read it as "-", and
#: jupyterlab-slideshow reads only that form (it hides a cell whose slide_type is "-")
SLIDE_TYPES = {"slide", "subslide", "fragment", "skip", "notes", None}
MARKER = "**Lecturer's notes.**"
NOTES = LESSONS / "lecturer-notes.md"
ROUTES = "## Routes"
#: a lecture's length, in minutes
LECTURE = 90


def text(cell) -> str:
    return "".join(cell["source"])


def slide_type(cell):
    return cell["metadata"].get("slideshow", {}).get("slide_type")


def heading(cell) -> str:
    return re.sub(r"^#+ ", "", text(cell).split("\n", 1)[0]).strip()


def lecturer_notes() -> dict[str, dict[str, str]]:
    """{lesson title: {"": title-slide notes, section heading: notes}} from the notes file."""
    notes: dict[str, dict[str, str]] = {}
    lesson = section = None
    for line in NOTES.read_text().splitlines():
        if line == ROUTES:
            lesson = section = None  # the routes are no lesson's: see lecture_routes()
        elif line.startswith("## "):
            lesson, section = line[3:].strip(), ""
            notes[lesson] = {"": ""}
        elif line.startswith("### ") and lesson is not None:
            section = line[4:].strip()
            notes[lesson][section] = ""
        elif lesson is not None:
            notes[lesson][section] += line + "\n"
    return notes


def lecture_routes() -> dict[str, dict]:
    """{lecture heading: {"rows": [(minutes, lesson, slide)], "in class": ..., "self-study": ...}}
    from the routes at the top of the notes file (a table per lecture)."""
    text = NOTES.read_text()
    start = text.index(f"\n{ROUTES}\n")
    block = text[start : text.index("\n## ", start + 1)]
    routes = {}
    for part in block.split("\n### ")[1:]:
        title, body = part.split("\n", 1)
        rows = re.findall(r"^\| (\d+) \| (\d\d|—) \| ([^|]+?) \|", body, re.M)
        in_class = re.search(r"^\*\*In class:\*\* (.+?) \((\d\d)[,)]", body, re.M)
        study = re.search(r"^\*\*Self-study:\*\* \S", body, re.M)
        routes[title.strip()] = {
            "rows": [(int(m), lesson, slide) for m, lesson, slide in rows],
            "in class": in_class and in_class.groups(),
            "self-study": study is not None,
        }
    return routes


def lesson_headings() -> dict[str, tuple[str, list[str], str]]:
    """{"NN": (title, the slides' headings, the lesson's markdown)} of every lesson."""
    found = {}
    for path in NOTEBOOKS:
        cells = json.loads(path.read_text())["cells"]
        slides = [heading(c) for c in cells[1:] if slide_type(c) == "slide"]
        markdown = "\n".join(text(c) for c in cells if c["cell_type"] == "markdown")
        found[path.stem[:2]] = (heading(cells[0]), slides, markdown)
    return found


@pytest.fixture(params=NOTEBOOKS, ids=lambda p: p.stem)
def cells(request):
    return json.loads(request.param.read_text())["cells"]


@pytest.fixture(params=NOTEBOOKS, ids=lambda p: p.stem)
def lesson(request):
    return request.param, json.loads(request.param.read_text())["cells"]


def test_every_cell_has_a_slide_type_and_the_first_opens_a_slide(cells):
    kinds = [slide_type(c) for c in cells]
    assert "-" not in kinds, "the slideshow would hide these cells: leave slide_type unset"
    assert set(kinds) <= SLIDE_TYPES, set(kinds) - SLIDE_TYPES
    for cell in cells:
        assert "slideshow" not in cell["metadata"] or slide_type(cell) is not None
    assert kinds[0] == "slide"


def test_every_section_heading_starts_a_slide_and_subheadings_a_subslide(cells):
    for cell in cells:
        if cell["cell_type"] != "markdown":
            continue
        if re.match(r"#{1,2} ", text(cell)):
            assert slide_type(cell) == "slide", text(cell)[:60]
        elif text(cell).startswith("### "):
            assert slide_type(cell) == "subslide", text(cell)[:60]
        else:
            assert slide_type(cell) != "slide", f"a slide without a heading: {text(cell)[:60]}"


def test_no_notes_and_no_solutions_in_a_notebook(cells):
    """A student's Run All renders every markdown cell: a note in a notebook would show."""
    for cell in cells:
        assert not text(cell).startswith(MARKER), text(cell)[:60]
        assert slide_type(cell) != "notes", text(cell)[:60]
        tags = cell["metadata"].get("tags", [])
        assert "lecture-notes" not in tags
        assert "solution" not in tags
        assert not cell["metadata"].get("jupyter", {}).get("source_hidden"), text(cell)[:60]


def test_every_section_of_every_lesson_has_its_notes_entry(lesson):
    path, cells = lesson
    notes = lecturer_notes()
    title = heading(cells[0])
    assert title in notes, f"{NOTES.name} has no section ## {title}"
    entry = notes[title]
    assert f"]({path.name})" in entry[""], "a link to the lesson under its title"
    sections = [heading(c) for c in cells[1:] if slide_type(c) == "slide"]
    assert len(sections) >= 5
    assert set(entry) - {""} == set(sections), "one ### entry per slide, named as its heading"
    for section in ["", *sections]:
        note = entry[section]
        where = f"{title} / {section or 'title slide'}"
        assert re.search(r"\*\*(Drag|Show):\*\* \S", note), where
        assert "**Ask the room:**" in note, where
        assert "?" in note, f"{where}: no question for the room"
        assert "**Land:**" in note, where
    order = [s for s in entry if s]
    assert order == sections, "the entries follow the lesson"


def test_the_routes_fit_lectures_and_name_only_real_slides():
    routes = lecture_routes()
    lessons = lesson_headings()
    assert len(routes) >= 4, "a route per lecture"
    covered = []
    for title, route in routes.items():
        rows = route["rows"]
        assert rows, f"{title}: no table of slides and minutes"
        total = sum(minutes for minutes, _, _ in rows)
        assert total <= LECTURE, f"{title}: {total} minutes"
        assert any(lesson == "—" for _, lesson, _ in rows), f"{title}: no buffer"
        slides = [(lesson, slide) for _, lesson, slide in rows if lesson != "—"]
        for lesson, slide in slides:
            assert lesson in lessons, f"{title}: no lesson {lesson}"
            assert slide == "title slide" or slide in lessons[lesson][1], (
                f"{title}: lesson {lesson} has no slide {slide!r}"
            )
        for lesson in {lesson for lesson, _ in slides}:  # in the lesson's order
            own = [s for name, s in slides if name == lesson and s != "title slide"]
            assert own == [s for s in lessons[lesson][1] if s in own], title
        assert route["in class"], f"{title}: no **In class:** exercise (NN, ...)"
        exercise, lesson = route["in class"]
        assert f"### {exercise}" in lessons[lesson][2], f"{title}: {lesson} has no {exercise}"
        assert route["self-study"], f"{title}: no **Self-study:**"
        covered += slides
    numbered = {(code, s) for code, (_, all_, _) in lessons.items() for s in all_ if s[0].isdigit()}
    assert numbered <= set(covered), f"sections in no route: {sorted(numbered - set(covered))}"


def test_the_routes_give_every_lessons_self_study_time():
    text = NOTES.read_text()
    block = text[text.index(f"\n{ROUTES}\n") : text.index("\n## ", text.index(ROUTES) + 1)]
    times = dict(re.findall(r"^\| (\d\d) \| [^|]+ \| [^|]+ \| (\d+) minutes \|$", block, re.M))
    assert set(times) == set(lesson_headings()), "a self-study row per lesson"
    assert all(15 <= int(minutes) <= 240 for minutes in times.values()), times


def test_the_notes_file_holds_the_lessons_in_order():
    titles = [heading(json.loads(p.read_text())["cells"][0]) for p in NOTEBOOKS]
    assert list(lecturer_notes()) == titles


def test_notes_differ_from_section_to_section():
    notes = [n for entry in lecturer_notes().values() for n in entry.values()]
    assert len(set(notes)) == len(notes)


def test_the_notes_say_how_to_show_a_solution_and_never_that_one_is_folded():
    text_ = NOTES.read_text()
    assert 'ex.solution("' in text_
    assert "fold" not in text_.lower()


def test_setup_and_solutions_are_off_the_slides_and_every_figure_is_on_them(cells):
    code = [c for c in cells if c["cell_type"] == "code"]
    assert slide_type(code[0]) == "skip", "the setup cell is not a slide"
    for cell in code:
        if text(cell).startswith("ex.check_"):
            assert slide_type(cell) == "skip", text(cell)[:60]
        if "sw.explore_" in text(cell):
            assert slide_type(cell) in {"subslide", None, "fragment"}, text(cell)[:60]


def test_every_figure_has_a_subslide_of_its_own(cells):
    """Two live figures never share a (sub)slide: one fills a projector screen."""
    on_this_slide = 0
    for cell in cells:
        if slide_type(cell) in {"slide", "subslide"}:
            on_this_slide = 0
        if cell["cell_type"] == "code" and "sw.explore_" in text(cell):
            on_this_slide += 1
            assert on_this_slide == 1, text(cell)[:60]


def test_the_lecture_extra_brings_the_presenter_and_the_tests_use_it():
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"
    ]
    (presenter,) = extras["lecture"]
    assert presenter.startswith("jupyterlab-slideshow")
    assert presenter in extras["test"]


def test_the_lecturers_guide_covers_every_lesson():
    guide = (LESSONS / "README.md").read_text()
    assert 'pip install -e ".[lecture]"' in guide
    assert "SPLINELAB_STYLE=projector" in guide
    section = guide[guide.index("## For the lecturer") :]
    for path in NOTEBOOKS:
        assert f"]({path.name})" in section, path.name
    assert f"]({NOTES.name})" in section, "the guide points to the notes"


def _style_at_import(value):
    env = {k: v for k, v in os.environ.items() if k != "SPLINELAB_STYLE"}
    if value is not None:
        env["SPLINELAB_STYLE"] = value
    env["MPLBACKEND"] = "agg"
    return subprocess.run(
        [
            sys.executable,
            "-c",
            "import matplotlib as mpl; from splinelab import plotting; "
            "print(plotting.current_style(), mpl.rcParams['lines.linewidth'])",
        ],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_the_environment_chooses_the_projector_style_at_import():
    projector = _style_at_import("projector")
    assert projector.returncode == 0, projector.stderr
    assert projector.stdout.split() == ["projector", "3.0"]
    default = _style_at_import(None)
    style, width = default.stdout.split()
    assert style == "notebook"
    assert float(width) != 3.0, "without the variable nothing changes"


def test_an_unknown_style_in_the_environment_is_a_clear_error():
    result = _style_at_import("poster")
    assert result.returncode != 0
    assert "SPLINELAB_STYLE must be one of 'notebook', 'projector'; got 'poster'" in (result.stderr)


def test_style_from_environment_applies_and_reports(monkeypatch):
    from splinelab import plotting

    monkeypatch.setenv("SPLINELAB_STYLE", " projector ")
    assert plotting.style_from_environment() == "projector"
    assert plotting.current_style() == "projector"
    monkeypatch.setenv("SPLINELAB_STYLE", "")
    assert plotting.style_from_environment() is None
    assert plotting.current_style() == "projector"  # unset leaves the style alone


def test_every_lesson_grows_its_slide_text_with_the_slide():
    """The slideshow's text grows with the slide (the slideshow's own per-notebook style,
    jupyterlab-fonts metadata, applied only while presenting); the notebook keeps
    JupyterLab's size. The browser's slide-fit test measures what it gives."""
    styles = {}
    for path in NOTEBOOKS:
        meta = json.loads(path.read_text())["metadata"].get("@deathbeds/jupyterlab-fonts")
        assert meta is not None, f"{path.stem} has no slideshow text style"
        ((selector, rules),) = meta["styles"][""].items()
        assert selector == "body[data-jp-deck-mode='presenting'] &", (path.stem, selector)
        assert "vw" in rules["--jp-content-font-size1"], (path.stem, rules)
        styles[path.stem] = meta
    assert len({json.dumps(m, sort_keys=True) for m in styles.values()}) == 1, styles
