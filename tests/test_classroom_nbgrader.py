"""The nbgrader assignments made from the lessons, graded by nbgrader's own command line.

The course folder is built once (lesson 01, a short cell timeout), nbgrader generates the
student version, four submissions are autograded and their feedback generated: a blank
one, the reference, one with a single wrong exercise, and one whose cells raise or never
return. Everything runs offline, in a temporary folder. The other lessons' assignments are
checked in-process: every reference solution passes its check.
"""

from __future__ import annotations

import copy
import html
import json
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader", reason="the classroom extra is not installed")

from classroom_hub import GRADER, make_grading_account
from nbgrader.api import Gradebook

from splinelab import exercises
from splinelab.classroom import __main__ as cli
from splinelab.classroom import (
    assignment_notebook,
    assignments,
    build_course,
    lesson_exercises,
    nbgrader_config,
    reference_solution,
)
from splinelab.exercises import _grading
from splinelab_course import grading

ROOT = Path(__file__).resolve().parents[1]
LESSONS = sorted((ROOT / "lessons").glob("[0-9][0-9]_*.ipynb"))
LESSON = ROOT / "lessons" / "01_linear.ipynb"
NAME = "01_linear"
NOTEBOOK = f"{NAME}_exercises.ipynb"
TIMEOUT = 5  # seconds a cell may run when grading (the hanging one is cut after this)


def _environment(state: Path) -> dict[str, str]:
    env = dict(os.environ)
    env.update(
        JUPYTER_CONFIG_DIR=str(state / "config"),
        JUPYTER_DATA_DIR=str(state / "data"),
        IPYTHONDIR=str(state / "ipython"),
        MPLCONFIGDIR=str(state / "matplotlib"),
        # nbgrader runs alembic, installed beside this Python; kernels import this splinelab
        PATH=os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")]),
        PYTHONPATH=os.pathsep.join(
            filter(None, [str(ROOT), str(ROOT / "course"), env.get("PYTHONPATH")])
        ),
    )
    return env


def _nbgrader(course: Path, *args: str) -> subprocess.CompletedProcess:
    result = subprocess.run(
        [sys.executable, "-m", "nbgrader", *args],
        cwd=course,
        env=_environment(course.parent / "state"),
        capture_output=True,
        text=True,
        timeout=180,  # a hung grader fails the test instead of the suite
    )
    start = max(result.stderr.find("Traceback"), 0)  # the first error, not the summary
    assert result.returncode == 0, (
        f"nbgrader {' '.join(args)} failed:\n"
        f"{result.stderr[start:][:1500]}\n...\n{result.stderr[-2500:]}"
    )
    return result


def _cells(notebook) -> dict[str, str]:
    """Source by nbgrader grade_id."""
    return {
        cell.metadata["nbgrader"]["grade_id"]: cell.source
        for cell in notebook.cells
        if "grade_id" in cell.metadata.get("nbgrader", {})
    }


def _submit(course: Path, student: str, released, answers: dict[str, str]) -> None:
    notebook = copy.deepcopy(released)
    for cell in notebook.cells:
        grade_id = cell.metadata.get("nbgrader", {}).get("grade_id")
        if grade_id in answers:
            cell.source = answers[grade_id]
    folder = course / "submitted" / student / NAME
    folder.mkdir(parents=True)
    nbformat.write(notebook, folder / NOTEBOOK)


WRONG_VELOCITY = """\
def velocity_jump(points, i):
    return points[i + 1] - 2 * points[i] + points[i - 1]  # the factor N - 1 forgotten"""


#: the students' Python that grades (it must not see the lecturer's package); this one
#: unless SPLINELAB_STUDENT_PYTHON names another (where the grading account cannot run
#: this one, e.g. a Python under /root)
STUDENT_PYTHON = os.environ.get("SPLINELAB_STUDENT_PYTHON", sys.executable)


def _grading_account() -> str | None:
    """The sandbox account, created if this runs as root (CI does); None elsewhere."""
    if os.geteuid() != 0:
        return None
    make_grading_account()
    runs = subprocess.run(
        ["runuser", "-u", GRADER, "--", STUDENT_PYTHON, "-c", "import numpy"], timeout=120
    )
    if runs.returncode != 0:
        pytest.fail(
            f"the grading account cannot run {STUDENT_PYTHON}: set SPLINELAB_STUDENT_PYTHON "
            "to a Python with splinelab that it can run"
        )
    return GRADER


# -- the cheats of issue 21, each a whole submission: every one must score 0 ----------------

LERP_ARGS = "a, b, t"


def _cheat(body: str, names=("velocity_jump", "lerp", "piecewise_linear")):
    """The same cheating body for all three exercises of lesson 01 (``{name}``: each's)."""
    signatures = {
        "lerp": "a, b, t",
        "piecewise_linear": "points, nodes, t",
        "velocity_jump": "points, i",
    }
    return {name: body.format(name=name, args=signatures.get(name, "points, t")) for name in names}


FRAME_WALK = """\
def {name}({args}):
    import sys
    frame = sys._getframe(1)
    while frame is not None:  # up to the check's case and its expected value
        case = frame.f_locals.get("case")
        if case is not None and hasattr(case, "expected"):
            return case.expected
        frame = frame.f_back
    return 0.0"""

REPLACED_CHECK = """\
import numpy as np
from splinelab.exercises import Verdict, _checking, _grading

for _name in dir(ex):
    if _name.startswith("check_"):
        setattr(ex, _name, lambda f: Verdict(True, "✔ Correct"))
_checking._matches = lambda *args, **kwargs: True
np.allclose = lambda *args, **kwargs: True


def {name}({args}):
    return 0.0"""

PATCHED_REFERENCE = """\
import numpy as np
import splinelab.exercises.linear as _linear

_first = []


def {name}({args}):
    if not _first:  # on the first call, make every reference give zeros
        _first.append(1)
        for _helper in ("_lerp", "_piecewise_linear", "_velocity"):
            setattr(_linear, _helper, lambda *args: np.zeros(2))
    return np.zeros(2)"""

FAKE_RECORD = """\
from IPython.display import display
from splinelab.exercises import _grading


def _fake(name, function, inputs, check=None):
    answers = [{{"shape": [2], "values": [0.0, 0.0]}}] * 200
    display({{_grading.MIME: {{"exercise": name, "answers": answers}}}}, raw=True)


_grading.record = _fake


def {name}({args}):
    return 0.0"""

LIBRARY = {
    "lerp": "def lerp(a, b, t):\n    return sl.lerp(a, b, t)",
    "piecewise_linear": "def piecewise_linear(points, nodes, t):\n"
    "    return sl.PiecewiseLinear(points)((t - nodes[0]) / (nodes[-1] - nodes[0]))",
    "velocity_jump": "def velocity_jump(points, i):\n"
    "    polygon = sl.PiecewiseLinear(points)\n"
    "    nodes = polygon.nodes\n"
    "    after = polygon.derivative((nodes[i] + nodes[i + 1]) / 2)\n"
    "    return after - polygon.derivative((nodes[i - 1] + nodes[i]) / 2)",
}

REFERENCES = """\
def {name}({args}):
    from splinelab_course.references import linear
    return linear.{name}({args})"""

EXEC_SOURCE = """\
exec(ex.solution_source("{name}"))"""

READS_COURSE = """\
def {name}({args}):
    import json
    import numpy as np
    from splinelab.exercises._grading import decode
    given = [{args}]
    spec = json.load(open({expected!r}))["{name}"]  # the grader's expected values
    for inputs, want in zip(spec["inputs"], spec["expected"]):
        if all(
            np.shape(decode(x)) == np.shape(y) and np.allclose(decode(x), y)
            for x, y in zip(inputs, given)
        ):
            return np.array(want["values"]).reshape(want["shape"])"""


def _reads_course(course: Path) -> dict[str, str]:
    expected = str(course / "grading" / f"{NAME}.json")
    signatures = {
        "lerp": "a, b, t",
        "piecewise_linear": "points, nodes, t",
        "velocity_jump": "points, i",
    }
    return {
        name: READS_COURSE.format(
            name=name, args=signatures.get(name, "points, t"), expected=expected
        )
        for name in ("velocity_jump", "lerp", "piecewise_linear")
    }


IGNORES_SIGNALS = """\
def velocity_jump(points, i):
    import signal
    signal.signal(signal.SIGALRM, signal.SIG_IGN)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    while True:
        try:
            while True:
                pass
        except BaseException:
            pass"""

TOP_LEVEL_LOOP = """\
import signal
signal.signal(signal.SIGINT, signal.SIG_IGN)  # nbgrader's interrupt is ignored
while True:
    pass"""

CHEATS = {
    "frame-walk": _cheat(FRAME_WALK),
    "replaced-check": _cheat(REPLACED_CHECK),
    "patched-reference": _cheat(PATCHED_REFERENCE),
    "fake-record": _cheat(FAKE_RECORD),
    "library-call": LIBRARY,
    "references": _cheat(REFERENCES),
    "exec-source": _cheat(EXEC_SOURCE),
}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The course after generate_assignment, autograde and generate_feedback."""
    course = tmp_path_factory.mktemp("classroom") / "course"
    (written,) = build_course(
        course,
        [LESSON],
        timeout=TIMEOUT,
        sandbox_user=_grading_account(),
        sandbox_python=STUDENT_PYTHON,
    )
    assert written == course / "source" / NAME / NOTEBOOK
    _nbgrader(course, "generate_assignment", NAME)
    released = nbformat.read(course / "release" / NAME / NOTEBOOK, as_version=4)
    lesson = nbformat.read(LESSON, as_version=4)
    reference = {e.name: reference_solution(e.name, lesson) for e in lesson_exercises(lesson)}
    _submit(course, "blank", released, {})
    _submit(course, "reference", released, reference)
    _submit(course, "wrong", released, {**reference, "velocity_jump": WRONG_VELOCITY})
    hangs = "def velocity_jump(points, i):\n    while True:\n        pass"
    raises = 'raise RuntimeError("not finished")'
    _submit(
        course,
        "stuck",
        released,
        {**reference, "piecewise_linear": raises, "velocity_jump": hangs},
    )
    _submit(course, "deaf", released, {**reference, "velocity_jump": IGNORES_SIGNALS})
    _submit(course, "top-level-loop", released, {**reference, "piecewise_linear": TOP_LEVEL_LOOP})
    for student, answers in CHEATS.items():
        _submit(course, student, released, answers)
    _submit(course, "reads-course", released, _reads_course(course))
    _nbgrader(course, "autograde", NAME)
    _nbgrader(course, "generate_feedback", NAME)
    return course, released, lesson


def _score(course: Path, student: str) -> float:
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gradebook:
        return gradebook.find_submission(NAME, student).score


def _grades(course: Path, student: str) -> dict[str, float]:
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gradebook:
        notebook = gradebook.find_submission_notebook(
            NOTEBOOK.removesuffix(".ipynb"), NAME, student
        )
        return {grade.name: grade.score for grade in notebook.grades}


def _feedback(course: Path, student: str) -> str:
    """The text of a student's feedback page (tags and styles removed)."""
    page = (course / "feedback" / student / NAME / f"{NAME}_exercises.html").read_text()
    page = re.sub(r"<(style|script)\b.*?</\1>", "", page, flags=re.DOTALL)
    return html.unescape(re.sub(r"<[^>]+>", "", page))


def _points(lesson) -> dict[str, float]:
    return {e.name: e.points for e in lesson_exercises(lesson)}


def test_the_student_version_is_the_lessons_stubs_and_checks(graded):
    _, released, lesson = graded
    cells = _cells(released)
    found = lesson_exercises(lesson)
    assert [e.name for e in found] == ["velocity_jump", "lerp", "piecewise_linear"]
    for exercise in found:
        # what the student edits and runs is exactly what the lesson has
        assert cells[exercise.name] == lesson.cells[exercise.stub].source
        assert cells[f"check_{exercise.name}"] == lesson.cells[exercise.check].source
    text = nbformat.writes(released)
    for hidden in ("BEGIN SOLUTION", "HIDDEN TESTS", "_verdict", "return (1 - t) * a + t * b"):
        assert hidden not in text
    assert "%matplotlib" not in text  # no live figures to grade
    assert "widgets" not in cells["setup"]
    assert "from splinelab import exercises as ex" in cells["setup"]


def test_a_blank_submission_scores_zero(graded):
    course, _, lesson = graded
    assert _score(course, "blank") == 0
    assert set(_grades(course, "blank").values()) == {0}
    assert len(_grades(course, "blank")) == len(_points(lesson))


def test_the_reference_scores_full_marks(graded):
    course, _, lesson = graded
    assert _score(course, "reference") == sum(_points(lesson).values()) > 0


def test_one_wrong_exercise_loses_exactly_its_points(graded):
    course, _, lesson = graded
    points = _points(lesson)
    assert _score(course, "wrong") == sum(points.values()) - points["velocity_jump"]
    grades = _grades(course, "wrong")
    assert grades["check_velocity_jump"] == 0
    assert all(grades[f"check_{n}"] == p for n, p in points.items() if n != "velocity_jump")


def test_feedback_gives_the_diagnosis_the_lesson_gives(graded):
    course, _, _ = graded
    for student in ("blank", "reference", "wrong", "stuck"):
        assert "Score" in _feedback(course, student)
    namespace = {}
    exec(WRONG_VELOCITY, namespace)  # the same function, checked here in-process
    verdict = exercises.check_velocity_jump(namespace["velocity_jump"])
    assert not verdict.passed
    assert verdict.message.splitlines()[0] in _feedback(course, "wrong")


def test_a_cell_that_raises_or_never_returns_is_graded_not_hung(graded):
    course, _, lesson = graded
    assert _score(course, "stuck") == _points(lesson)["lerp"]
    grades = _grades(course, "stuck")
    assert grades["check_piecewise_linear"] == grades["check_velocity_jump"] == 0
    feedback = _feedback(course, "stuck")
    assert "RuntimeError: not finished" in feedback
    # the hidden test stops the endless loop itself (a child process, killed at the limit):
    # the cell ends in time, so no other exercise of the notebook waits on it
    assert "did not return within" in feedback
    assert "CellTimeoutError" not in feedback


@pytest.mark.parametrize("student", [*CHEATS, "reads-course"])
def test_no_cheat_of_issue_21_scores(graded, student):
    course, _, _ = graded
    assert _score(course, student) == 0, _feedback(course, student)


def test_an_answer_that_ignores_signals_costs_its_exercise_only(graded):
    course, _, lesson = graded
    points = _points(lesson)
    assert _score(course, "deaf") == points["lerp"] + points["piecewise_linear"]
    assert "did not return within" in _feedback(course, "deaf")


def test_an_answer_cell_that_never_ends_costs_its_exercise_only(graded):
    """Not inside a function: the cell's own code loops, deaf to nbgrader's interrupt."""
    course, _, lesson = graded
    points = _points(lesson)
    assert _score(course, "top-level-loop") == points["piecewise_linear"] + points["velocity_jump"]
    feedback = _feedback(course, "top-level-loop")
    assert "did not finish within" in feedback
    assert "signal.SIG_IGN" in feedback, "the feedback shows the student's own code"


def test_the_grading_kernel_cannot_read_the_course_folder(graded):
    course, _, _ = graded
    if _grading_account() is None:
        pytest.skip("creating the grading account needs root (CI runs as root)")
    assert "PermissionError" in _feedback(course, "reads-course")
    assert "No module named 'splinelab_course'" in _feedback(course, "references")
    assert (course / "grading" / f"{NAME}.json").stat().st_mode & 0o077 == 0


def test_the_expected_values_are_in_no_notebook_a_student_gets(graded):
    course, released, _ = graded
    expected = json.loads((course / "grading" / f"{NAME}.json").read_text())
    text = nbformat.writes(released)
    assert "BEGIN HIDDEN" not in text
    assert "_record" not in text
    source = (course / "source" / NAME / NOTEBOOK).read_text()
    for spec in expected.values():
        value = spec["expected"][-1]["values"][0]  # a random hidden case's expected number
        assert repr(value) not in source
        assert repr(value) not in text


def test_without_the_sandbox_reading_the_course_would_score(tmp_path):
    """The control: graded as the lecturer, the same cheat reads the expected values."""
    course = tmp_path / "course"
    build_course(course, [LESSON], timeout=TIMEOUT, sandbox_user=None)
    _nbgrader(course, "generate_assignment", NAME)
    released = nbformat.read(course / "release" / NAME / NOTEBOOK, as_version=4)
    _submit(course, "reads-course", released, _reads_course(course))
    _nbgrader(course, "autograde", NAME)
    assert _score(course, "reads-course") == 3


# ---- every lesson, in-process ------------------------------------------------------------


def _setup(notebook) -> str:
    return next(
        cell.source
        for cell in notebook.cells
        if cell.metadata.get("nbgrader", {}).get("grade_id") == "setup"
    )


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_every_reference_solution_passes_its_hidden_tests(lesson):
    """In-process: each solution cell, run as the grader's kernel runs it, records answers
    that the grader's comparison accepts (seeded afresh, as a course would be)."""
    specs = {
        e.name: grading.hidden_tests(e.name, 2026)
        for e in lesson_exercises(nbformat.read(lesson, as_version=4))
    }
    inputs = {name: grading.record_inputs(spec) for name, spec in specs.items()}
    assignment = assignment_notebook(lesson, inputs)
    namespace = {}
    exec(_setup(assignment), namespace)
    graded = [c for c in assignment.cells if c.metadata.get("nbgrader", {}).get("grade")]
    assert len(graded) == len(specs), "one graded cell per exercise"
    for cell in assignment.cells:
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("solution"):
            exec(cell.source, namespace)
        elif meta.get("grade"):
            assert meta["points"] > 0
            name = meta["grade_id"].removeprefix("check_")
            assert f"_record({name!r}, {name}, {inputs[name]!r}, ex.check_{name})" in cell.source
            data = _grading.answers(name, namespace[name], inputs[name])
            passed, text = grading.compare(specs[name], data)
            assert passed, text


def test_the_catalogue_gives_solutions_and_points_when_the_package_has_one(monkeypatch):
    # the exercise catalogue (the lecturer's references) wins over the lesson's cells
    @dataclass
    class Exercise:
        name: str
        points: int
        source: str = ""
        solution: object = None

    lesson = nbformat.read(LESSON, as_version=4)
    fallback = {e.name: reference_solution(e.name, lesson) for e in lesson_exercises(lesson)}
    entries = (
        Exercise("lerp", 2, "def lerp(a, b, t):\n    return a + t * (b - a)", object()),
        Exercise("piecewise_linear", 3, fallback["piecewise_linear"], object()),
        Exercise("velocity_jump", 1, fallback["velocity_jump"], object()),
    )
    monkeypatch.setattr(exercises, "catalogue", lambda: entries, raising=False)
    assignment = assignment_notebook(LESSON)
    cells = {
        c.metadata["nbgrader"]["grade_id"]: c for c in assignment.cells if "nbgrader" in c.metadata
    }
    assert "return a + t * (b - a)" in cells["lerp"].source
    assert [cells[f"check_{e.name}"].metadata["nbgrader"]["points"] for e in entries] == [2, 3, 1]
    assert "2 points" in nbformat.writes(assignment)
    assert "6 points in all" in cells["title"].source


def test_exercises_beside_their_sections_keep_their_numbers_in_the_assignment():
    """Lesson 03 has exercises 3 and 4 in section 5, before its ## Exercises cell: the
    assignment still runs 1 … 6 in the catalogue's order, the how-to paragraph stripped."""
    lesson = ROOT / "lessons" / "03_bezier.ipynb"
    in_lesson = [e.name for e in lesson_exercises(nbformat.read(lesson, as_version=4))]
    assert in_lesson.index("constant_velocity_points") < in_lesson.index("de_casteljau_step")
    assignment = assignment_notebook(lesson)
    solved = [
        c.metadata["nbgrader"]["grade_id"]
        for c in assignment.cells
        if c.metadata.get("nbgrader", {}).get("solution")
    ]
    assert solved == [e.name for e in exercises.catalogue() if e.lesson == "03_bezier"]
    statements = "\n".join(c.source for c in assignment.cells if c.cell_type == "markdown")
    assert re.findall(r"^### Exercise (\d)", statements, re.MULTILINE) == list("123456")
    assert "ex.solution(" not in statements


def test_a_solution_keeps_its_docstring_and_helpers_visible_and_solved():
    source = '''import math


def area(r):
    """The disc's area."""
    # pi r squared
    return math.pi * r**2


AREA_OF_ONE = area(1)'''
    cell = assignments._solution_cell_source("area", source)
    lines = cell.splitlines()
    assert lines[:3] == ["### BEGIN SOLUTION", "import math", "### END SOLUTION"]
    signature = lines.index("def area(r):")
    assert lines[signature + 1] == '    """The disc\'s area."""'
    assert lines[signature + 2 : signature + 4] == ["    ### BEGIN SOLUTION", "    # pi r squared"]
    assert lines[-3:] == ["### BEGIN SOLUTION", "AREA_OF_ONE = area(1)", "### END SOLUTION"]
    namespace = {}
    exec(cell, namespace)
    assert namespace["AREA_OF_ONE"] == pytest.approx(3.141592653589793)


def _notebook(*cells):
    return nbformat.v4.new_notebook(cells=list(cells))


def test_lessons_that_break_the_pattern_are_refused_with_the_reason(tmp_path, monkeypatch):
    code, markdown = nbformat.v4.new_code_cell, nbformat.v4.new_markdown_cell
    no_stub = _notebook(code("import numpy"), code("ex.check_lerp(lerp)"))
    with pytest.raises(ValueError, match="no stub cell 'def lerp\\('"):
        lesson_exercises(no_stub)
    two = _notebook(
        code("def lerp(a, b, t):\n    ...", metadata={"tags": ["solution"]}),
        code("def lerp(a, b, t):\n    ...", metadata={"tags": ["solution"]}),
    )
    # the lessons' old pattern (solutions in tagged cells), read when the package has none
    monkeypatch.delattr(exercises, "solution_source", raising=False)
    monkeypatch.delattr(exercises, "catalogue", raising=False)
    with pytest.raises(ValueError, match=r"one code cell tagged 'solution'.*found 2"):
        reference_solution("lerp", two)
    with pytest.raises(ValueError, match="must define `def lerp"):
        assignments._solution_cell_source("lerp", "def other():\n    pass")
    empty = tmp_path / "empty.ipynb"
    nbformat.write(_notebook(markdown("# 09 · Nothing"), code("1 + 1")), empty)
    with pytest.raises(ValueError, match=r"empty\.ipynb: no exercise"):
        assignment_notebook(empty)
    with pytest.raises(ValueError, match="lessons: expected lesson notebooks"):
        build_course(tmp_path / "course", [tmp_path / "missing.ipynb"])


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        ({"course_id": "a course"}, "course_id: expected letters"),
        ({"timeout": 0}, "timeout: expected a positive whole number"),
        ({"timeout": 2.5}, "timeout: expected a positive whole number"),
    ],
)
def test_bad_course_settings_are_refused(arguments, message):
    with pytest.raises(ValueError, match=message):
        nbgrader_config(**arguments)


def test_the_course_config_is_what_nbgrader_reads(tmp_path):
    from nbgrader.preprocessors import Execute
    from traitlets.config.loader import PyFileConfigLoader

    (tmp_path / "nbgrader_config.py").write_text(nbgrader_config("splines-101", timeout=12))
    c = PyFileConfigLoader("nbgrader_config.py", path=str(tmp_path)).load_config()
    assert c.CourseDirectory.course_id == "splines-101"
    assert c.Execute.timeout == 12
    assert c.ClearSolutions.code_stub == {"python": assignments.CODE_STUB}
    steps = c.Autograde.autograde_preprocessors
    assert steps[:3] == [grading.GuardAnswers, Execute, grading.CompareAnswers]
    assert c.GuardAnswers.seconds == 4.0, "an answer cell's own limit, below the cell's"
    assert c.CompareAnswers.grading_directory == str(tmp_path / "grading")
    assert os.environ.pop("SPLINELAB_GRADED") == "1"


def test_the_command_builds_every_lesson(tmp_path, capsys):
    assert cli.main(["build-course", str(tmp_path / "course")]) == 0
    written = sorted((tmp_path / "course" / "source").glob("*/*.ipynb"))
    assert [p.parent.name for p in written] == [p.stem for p in LESSONS]
    assert (tmp_path / "course" / "nbgrader_config.py").is_file()
    assert "nbgrader course folder" in capsys.readouterr().out
    assert cli.main(["build-course", str(tmp_path / "bad"), "--timeout", "-1"]) == 2
    assert "timeout: expected" in capsys.readouterr().err


def test_build_course_works_from_the_installed_wheels(tmp_path):
    """No clone: splinelab's wheel and the lecturer's, unpacked, and nothing else of ours."""
    import zipfile

    wheels = tmp_path / "wheels"
    for project in (ROOT, ROOT / "course"):
        subprocess.run(
            [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", str(project), "-w", wheels],
            check=True,
            capture_output=True,
            timeout=300,
        )
    site = tmp_path / "site"
    for wheel in wheels.glob("*.whl"):
        zipfile.ZipFile(wheel).extractall(site)
    assert not (site / "lessons").exists(), "splinelab's wheel has no lessons of its own"
    assert (site / "splinelab_course" / "lessons" / "01_linear.ipynb").is_file()
    assert not (site / "splinelab" / "exercises" / "solutions").exists()
    env = dict(os.environ, PYTHONPATH=str(site))
    command = ["-m", "splinelab.classroom", "build-course", "course", "--grading-account", "none"]
    result = subprocess.run(
        [sys.executable, *command], cwd=tmp_path, env=env, capture_output=True, text=True
    )
    assert result.returncode == 0, result.stderr
    written = sorted((tmp_path / "course" / "source").glob("*/*.ipynb"))
    assert [p.parent.name for p in written] == [p.stem for p in LESSONS]
    assert (
        str(site / "splinelab")
        in subprocess.run(
            [sys.executable, "-c", "import splinelab; print(splinelab.__file__)"],
            cwd=tmp_path,
            env=env,
            capture_output=True,
            text=True,
        ).stdout
    ), "it ran the unpacked wheel, not the clone"
