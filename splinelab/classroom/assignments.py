"""nbgrader assignments generated from the lessons' exercises.

Every lesson ends with exercises in one pattern: a statement (markdown), a stub cell
``def <name>(...)`` and a check cell ``ex.check_<name>(<name>)``. The assignment of a lesson
is made of exactly those cells, so there is no second copy to keep in step:

- the stub becomes an nbgrader *solution* cell holding the reference solution between
  ``### BEGIN SOLUTION`` and ``### END SOLUTION``; nbgrader puts the lesson's stub text
  (``# your code here`` / ``...``) back in the student version;
- the check cell keeps the line the student runs in the lesson, so the student sees the
  same verdict, and becomes a locked, graded cell worth the exercise's points. Its hidden
  test does not re-run that check: it records what the student's function returns on the
  hidden cases (``splinelab.exercises._grading.record``), and the grader compares those
  answers, outside the student's kernel, with expected values computed when the course
  was built (``splinelab_course.grading``);
- the lesson's setup cell (imports) comes first, locked, without the widgets' import:
  the live figures stay in the lesson, so grading needs no
  widget front end (and each graded kernel starts faster).

Cells that use the lesson's own curves after an exercise, the figures and the
lecturer's notes are left out. The reference solutions come from the lecturer's package
(``splinelab_course.references``, through the exercise catalogue) where it is installed,
otherwise from the lesson's cells tagged ``solution``; the points from the catalogue.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from pathlib import Path

import nbformat

from splinelab import exercises

__all__ = [
    "BEGIN_SOLUTION",
    "CODE_STUB",
    "DEFAULT_POINTS",
    "LessonExercise",
    "assignment_name",
    "assignment_notebook",
    "lesson_exercises",
    "reference_solution",
]

BEGIN_SOLUTION = "### BEGIN SOLUTION"
END_SOLUTION = "### END SOLUTION"
BEGIN_HIDDEN = "### BEGIN HIDDEN TESTS"
END_HIDDEN = "### END HIDDEN TESTS"
#: what nbgrader writes in place of a solution: the lessons' own stub
CODE_STUB = "# your code here\n..."
#: points of an exercise when the package's catalogue does not give any
DEFAULT_POINTS = 1

_CHECK = re.compile(r"^\s*ex\.check_(?P<name>\w+)\((?P=name)\)\s*$")
_STUB = re.compile(r"^\s*def (?P<name>\w+)\s*\(", re.MULTILINE)
# lines of a lesson's setup cell that only its live figures need
_FIGURES = re.compile(
    r"^\s*(%matplotlib\b|from splinelab import widgets\b|import splinelab\.widgets\b)"
)
_INTRO = (
    "Write each function where it says `# your code here`, then run the check below it "
    "and read the verdict, as in the lesson; repeat until it says ✔ Correct. The checks "
    "you see are the ones that grade your work: each exercise's points go to a function "
    "that passes its check. Save (and *Validate*, if your JupyterLab shows the button) "
    "before you submit."
)


@dataclass(frozen=True)
class LessonExercise:
    """One exercise of a lesson: where its cells are and what it is worth."""

    name: str
    statement: tuple[int, ...]  # markdown cells before the stub
    stub: int
    check: int
    points: float


def _tags(cell) -> list[str]:
    return cell.get("metadata", {}).get("tags", [])


def _catalogue() -> dict:
    """The package's exercise catalogue by name, or nothing if it has none."""
    catalogue = getattr(exercises, "catalogue", None)
    return {entry.name: entry for entry in catalogue()} if catalogue else {}


def reference_solution(name: str, notebook) -> str:
    """The reference solution of exercise ``name``: its source, without the check call.

    Taken from the lecturer's reference solutions (the catalogue's entry) where they are
    installed, otherwise from the lesson's code cell tagged ``solution`` that defines
    ``name``.
    """
    entry = _catalogue().get(name)
    if entry is not None and getattr(entry, "solution", None) is not None:
        source = entry.source
    else:
        defines = re.compile(rf"^def {re.escape(name)}\s*\(", re.MULTILINE)
        cells = [
            cell.source
            for cell in notebook.cells
            if cell.cell_type == "code"
            and "solution" in _tags(cell)
            and defines.search(cell.source)
        ]
        if len(cells) != 1:
            raise ValueError(
                f"exercise {name!r}: expected one code cell tagged 'solution' defining it, "
                f"found {len(cells)}"
            )
        source = cells[0]
    kept = [line for line in source.splitlines() if not _CHECK.match(line)]
    return "\n".join(kept).strip("\n")


def _default_inputs(exercise: LessonExercise) -> str:
    from splinelab_course.grading import hidden_tests, record_inputs

    return record_inputs(hidden_tests(exercise.name, 0))


def lesson_exercises(notebook) -> list[LessonExercise]:
    """The exercises of a lesson, in order: every check cell and the stub before it."""
    points = {name: entry.points for name, entry in _catalogue().items()}
    found = []
    for index, cell in enumerate(notebook.cells):
        match = _CHECK.match(cell.source) if cell.cell_type == "code" else None
        if not match or "solution" in _tags(cell):
            continue
        name = match["name"]
        stub = next(
            (
                i
                for i in range(index - 1, -1, -1)
                if notebook.cells[i].cell_type == "code"
                and "solution" not in _tags(notebook.cells[i])
                and any(m["name"] == name for m in _STUB.finditer(notebook.cells[i].source))
            ),
            None,
        )
        if stub is None:
            raise ValueError(f"check cell {index} ({name!r}): no stub cell 'def {name}(' above it")
        statement = []
        for i in range(stub - 1, -1, -1):
            before = notebook.cells[i]
            if before.cell_type != "markdown":
                break
            if "lecture-notes" in _tags(before):
                continue
            statement.insert(0, i)
            if re.search(r"^##+ ", before.source, re.MULTILINE):
                break  # the exercise's heading: its statement starts here
        found.append(
            LessonExercise(name, tuple(statement), stub, index, points.get(name, DEFAULT_POINTS))
        )
    return found


def _solution_cell_source(name: str, solution: str) -> str:
    """The solution with the body of ``def name`` between the solution markers.

    The signature (and a docstring) stay visible to the student; other top-level
    statements of the solution (helpers, imports) are solution regions of their own.
    """
    tree = ast.parse(solution)
    lines = solution.splitlines()
    functions = [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == name]
    if len(functions) != 1:
        raise ValueError(f"the reference solution of {name!r} must define `def {name}(...)` once")
    function = functions[0]
    body = function.body
    if (
        len(body) > 1
        and isinstance(body[0], ast.Expr)
        and isinstance(body[0].value, ast.Constant)
        and isinstance(body[0].value.value, str)
    ):
        body = body[1:]  # the docstring stays visible
    first = min([function.lineno] + [d.lineno for d in function.decorator_list]) - 1
    start = body[0].lineno - 1
    while start - 1 > function.lineno - 1 and lines[start - 1].lstrip().startswith("#"):
        start -= 1  # comments just above the first statement belong to the solution
    indent = re.match(r"\s*", lines[body[0].lineno - 1]).group(0)

    def region(chunk: list[str], pad: str = "") -> list[str]:
        return [pad + BEGIN_SOLUTION, *chunk, pad + END_SOLUTION] if chunk else []

    before = "\n".join(lines[:first]).strip("\n")
    after = "\n".join(lines[function.end_lineno :]).strip("\n")
    out = region(before.splitlines())
    if out:
        out.append("")
    out += lines[first:start] + region(lines[start : function.end_lineno], indent)
    if after:
        out += ["", *region(after.splitlines())]
    return "\n".join(out)


def _test_cell_source(check_line: str, name: str, inputs: str) -> str:
    """The check the student runs, then (hidden) the recording of the hidden cases."""
    return "\n".join(
        [
            check_line.strip(),
            BEGIN_HIDDEN,
            "from splinelab.exercises._grading import record as _record",
            f"_record({name!r}, {name}, {inputs!r}, ex.check_{name})",
            END_HIDDEN,
        ]
    )


def _nbgrader(grade_id: str, *, grade=False, solution=False, locked=False, points=None) -> dict:
    meta = {
        "grade": grade,
        "grade_id": grade_id,
        "locked": locked,
        "schema_version": 3,
        "solution": solution,
        "task": False,
    }
    if points is not None:
        meta["points"] = points
    return {"nbgrader": meta}


def _points(points: float) -> str:
    value = int(points) if float(points).is_integer() else points
    return f"{value} point" + ("" if value == 1 else "s")


def _with_points(markdown: str, points: float) -> str:
    """The exercise heading (``### ...``) with its points, e.g. ``(2 points)``."""
    lines = markdown.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("### "):
            lines[i] = f"{line.rstrip()} ({_points(points)})"
            break
    return "\n".join(lines)


def _without_intro(markdown: str) -> str:
    """The ``## Exercises`` cell without the lesson's how-to paragraph (it speaks of the
    folded reference solutions, which the assignment does not have)."""
    head, _, rest = markdown.partition("\n### ")
    if not head.lstrip().startswith("## ") or not rest:
        return markdown
    return f"{head.splitlines()[0]}\n\n{_INTRO}\n\n### {rest}"


def assignment_name(lesson: Path) -> str:
    """The nbgrader assignment of a lesson is named after its notebook: ``01_linear``."""
    return Path(lesson).stem


def assignment_notebook(lesson: Path, inputs: dict[str, str] | None = None):
    """The nbgrader source notebook (solutions and hidden tests in it) of one lesson.

    ``inputs`` gives each exercise's hidden cases (JSON, see
    ``splinelab_course.grading.record_inputs``); by default they are made with seed 0.
    Raises ValueError if the lesson has no exercises or its exercises do not follow the
    pattern (statement, stub ``def <name>(...)``, check ``ex.check_<name>(<name>)``).
    """
    lesson = Path(lesson)
    notebook = nbformat.read(lesson, as_version=4)
    found = lesson_exercises(notebook)
    if not found:
        raise ValueError(f"{lesson.name}: no exercise (a cell `ex.check_<name>(<name>)`)")
    title = next(
        (
            c.source.splitlines()[0].lstrip("# ")
            for c in notebook.cells
            if c.cell_type == "markdown"
        ),
        lesson.stem,
    )
    setup = next(c for c in notebook.cells if c.cell_type == "code")
    setup_source = "\n".join(
        line for line in setup.source.splitlines() if not _FIGURES.match(line)
    ).strip("\n")
    total = sum(exercise.points for exercise in found)
    first = notebook.cells[found[0].statement[0]].source if found[0].statement else ""
    # a lesson whose first exercise sits in a section has no "## Exercises" intro before it
    how_to = "" if first.lstrip().startswith("## ") else f"\n\n{_INTRO}"
    cells = [
        nbformat.v4.new_markdown_cell(
            f"# Exercises · {title}\n\n"
            f"The exercises of the lesson *{title}* (`lessons/{lesson.name}`; its figures are "
            f"there), graded: {len(found)} exercises, {_points(total)} in all.{how_to}",
            metadata=_nbgrader("title", locked=True),
        ),
        nbformat.v4.new_code_cell(setup_source, metadata=_nbgrader("setup", locked=True)),
    ]
    # in the catalogue's order, which the exercises' numbers follow: an exercise that sits
    # in the section it practises may come before the ## Exercises cell in the lesson
    order = list(_catalogue())
    found = sorted(found, key=lambda e: order.index(e.name) if e.name in order else len(order))
    for exercise in found:
        statement = [notebook.cells[i].source for i in exercise.statement]
        # the ## Exercises cell; an exercise may also sit in the section it practises
        if statement and statement[0].lstrip().startswith("## Exercises"):
            statement[0] = _without_intro(statement[0])
        if statement:
            statement[-1] = _with_points(statement[-1], exercise.points)
        cells += [nbformat.v4.new_markdown_cell(source) for source in statement]
        solution = reference_solution(exercise.name, notebook)
        cells.append(
            nbformat.v4.new_code_cell(
                _solution_cell_source(exercise.name, solution),
                metadata=_nbgrader(exercise.name, solution=True),
            )
        )
        cells.append(
            nbformat.v4.new_code_cell(
                _test_cell_source(
                    notebook.cells[exercise.check].source,
                    exercise.name,
                    inputs[exercise.name] if inputs is not None else _default_inputs(exercise),
                ),
                metadata=_nbgrader(
                    f"check_{exercise.name}", grade=True, locked=True, points=exercise.points
                ),
            )
        )
    assignment = nbformat.v4.new_notebook(cells=cells)
    assignment.metadata = {
        key: notebook.metadata[key]
        for key in ("kernelspec", "language_info")
        if key in notebook.metadata
    }
    return assignment
