"""Every lesson follows the house anatomy and is stored executed, top to bottom.

(nbval, in the same test command, re-runs each lesson and compares the outputs of the
cells tagged ``nbval-check-output``.)
"""

import json
import re
from pathlib import Path

import pytest

LESSONS = Path(__file__).resolve().parents[1] / "lessons"
NOTEBOOKS = sorted(LESSONS.glob("[0-9][0-9]_*.ipynb"))
MAX_BYTES = 2 * 1024 * 1024


def load(path):
    return json.loads(path.read_text())


def text(cell) -> str:
    return "".join(cell["source"])


def tags(cell) -> list:
    return cell.get("metadata", {}).get("tags", [])


def output_text(cell) -> str:
    parts = []
    for output in cell.get("outputs", []):
        parts += output.get("text", [])
        parts += output.get("data", {}).get("text/plain", [])
    return "".join(parts)


def test_the_lessons_are_there():
    names = [path.stem for path in NOTEBOOKS]
    assert names[:3] == ["00_introduction", "01_linear", "02_polynomial"]


@pytest.fixture(params=NOTEBOOKS, ids=lambda p: p.stem)
def lesson(request):
    return request.param, load(request.param)


def test_anatomy_title_goals_what_you_learned_next(lesson):
    path, nb = lesson
    markdown = [text(c) for c in nb["cells"] if c["cell_type"] == "markdown"]
    first = markdown[0]
    assert re.match(r"# \d\d · \S", first), "the first cell opens with the lesson's title"
    assert "**After this lesson you can**" in first
    assert len(re.findall(r"^- ", first, re.M)) >= 3, "a goals list of at least three items"
    assert "**You need**" in first, "prerequisites"
    learned = [m for m in markdown if m.startswith("## What you learned")]
    assert len(learned) == 1
    assert len(re.findall(r"^- ", learned[0], re.M)) >= 3
    assert "[All lessons](README.md)" in learned[0] or "[all lessons](README.md)" in learned[0]
    number = int(path.stem[:2])
    following = sorted(LESSONS.glob(f"{number + 1:02d}_*.ipynb"))
    if following:
        assert f"]({following[0].name})" in learned[0], "a link to the next lesson"


def test_every_relative_link_resolves(lesson):
    path, nb = lesson
    for cell in nb["cells"]:
        if cell["cell_type"] != "markdown":
            continue
        for target in re.findall(r"\]\(([^)#]+)\)", text(cell)):
            if "://" in target:
                continue
            assert (path.parent / target).exists(), f"{path.name} links to missing {target}"


def test_at_least_three_exercises_each_with_a_check_and_a_solution_on_request(lesson):
    """The stub runs and says so; the reference stays in the package until asked for."""
    from splinelab import exercises as ex

    _, nb = lesson
    cells = nb["cells"]
    exercises = 0
    for i, cell in enumerate(cells):
        if cell["cell_type"] != "code" or "# your code here" not in text(cell):
            continue
        exercises += 1
        name = re.search(r"def (\w+)\(", text(cell)).group(1)
        check = cells[i + 1]
        assert f"ex.check_{name}({name})" in text(check)
        assert "nbval-check-output" in tags(check)
        assert "returned None" in output_text(check), "the unfinished exercise runs and says so"
        assert "Correct" not in output_text(check)
        assert f"def {name}(" in ex.solution_source(name)
        later = [text(c) for c in cells[i + 2 :] if c["cell_type"] == "code"]
        assert not any(f"def {name}(" in source for source in later), "no second definition"
    assert exercises >= 3
    intro = [text(c) for c in cells if text(c).startswith("## Exercises")]
    assert len(intro) == 1
    assert re.search(r'`ex\.solution\("\w+"\)`', intro[0]), "says how to ask for a solution"


def test_stored_executed_top_to_bottom_without_errors(lesson):
    path, nb = lesson
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    counts = [c["execution_count"] for c in code]
    assert counts == list(range(1, len(code) + 1)), "run once, top to bottom, from a fresh kernel"
    for cell in code:
        for output in cell.get("outputs", []):
            assert output["output_type"] != "error", text(cell)
            if output["output_type"] == "stream":
                assert output["name"] != "stderr", f"stderr in: {text(cell)[:60]}"
    assert path.stat().st_size < MAX_BYTES


def test_every_explorer_cell_ignores_its_output_and_leaves_a_picture(lesson):
    _, nb = lesson
    explorers = [c for c in nb["cells"] if c["cell_type"] == "code" and "sw.explore_" in text(c)]
    assert explorers, "every lesson has live figures"
    for cell in explorers:
        assert "nbval-ignore-output" in tags(cell), text(cell)
        kinds = {key for output in cell["outputs"] for key in output.get("data", {})}
        assert "image/png" in kinds, f"no static picture for GitHub/nbviewer: {text(cell)}"


def test_no_lesson_draws_a_figure_in_the_kernel(lesson):
    """Every figure is drawn in the page: no ipympl backend, no matplotlib canvas widget."""
    _, nb = lesson
    for cell in nb["cells"]:
        if cell["cell_type"] != "code":
            continue
        assert "%matplotlib" not in text(cell), text(cell)
        assert "ipympl" not in text(cell), text(cell)
    widgets = nb["metadata"].get("widgets", {}).get("application/vnd.jupyter.widget-state+json")
    names = {m["model_module"] for m in (widgets or {}).get("state", {}).values()}
    assert "jupyter-matplotlib" not in names, names


def test_the_index_lists_every_lesson():
    index = (LESSONS / "README.md").read_text()
    for path in NOTEBOOKS:
        assert f"]({path.name})" in index
