"""The course folder a lecturer gives to nbgrader: its config and one assignment per lesson."""

from __future__ import annotations

import os
import secrets
from pathlib import Path

import nbformat

from .assignments import CODE_STUB, assignment_name, assignment_notebook, lesson_exercises

__all__ = ["DEFAULT_TIMEOUT", "LESSONS", "build_course", "lessons_folder", "nbgrader_config"]

#: the lessons of the package's repository (a clone); an installed lecturer's package
#: carries a copy (see :func:`lessons_folder`)
LESSONS = Path(__file__).resolve().parents[2] / "lessons"


def lessons_folder() -> Path:
    """The lesson notebooks: the clone's ``lessons/``, else the lecturer's package's copy.

    ``splinelab-course`` ships the lessons (``splinelab_course/lessons``), so that
    ``build-course`` works where splinelab and it are installed from wheels.
    """
    if LESSONS.is_dir():
        return LESSONS
    try:
        import splinelab_course
    except ImportError:
        return LESSONS
    return Path(splinelab_course.__file__).resolve().parent / "lessons"


#: the hub's nbgrader exchange, unless the course says otherwise
EXCHANGE = "/srv/nbgrader/exchange"

#: seconds one cell of a submission may run before the grader interrupts it
DEFAULT_TIMEOUT = 30


def nbgrader_config(
    course_id: str = "splinelab",
    timeout: int = DEFAULT_TIMEOUT,
    sandbox: bool = True,
    exchange: str = EXCHANGE,
) -> str:
    """The text of the course's ``nbgrader_config.py``.

    ``exchange`` is the hub's nbgrader exchange (the students' configuration names the
    same one, see :mod:`splinelab.classroom.hub`).

    With ``sandbox`` every submission runs in the kernel ``splinelab-sandbox`` (an account
    without access to the course folder, see ``splinelab_course.sandbox``).
    """
    if not course_id.replace("-", "").replace("_", "").isalnum():
        raise ValueError(f"course_id: expected letters, digits, '-' or '_', got {course_id!r}")
    if isinstance(timeout, bool) or not isinstance(timeout, int) or timeout <= 0:
        raise ValueError(f"timeout: expected a positive whole number of seconds, got {timeout!r}")
    if not os.path.isabs(exchange):
        raise ValueError(f"exchange: expected an absolute path, got {str(exchange)!r}")
    return f'''\
"""nbgrader's configuration for the splinelab course (made by
`python -m splinelab.classroom build-course`; run nbgrader from this folder)."""

c = get_config()  # noqa: F821 (nbgrader provides it)

c.CourseDirectory.course_id = {course_id!r}
# Where release_assignment, fetch_assignment, submit and collect meet: a folder that the
# lecturer can write and every student can read (on a JupyterHub, one folder for all).
c.Exchange.root = {str(exchange)!r}

# What the student version has in place of a solution: the lessons' own stub, so a
# student's check says "returned None: write `return ...`" exactly as in the lesson.
c.ClearSolutions.code_stub = {{"python": {CODE_STUB!r}}}

# Grading: a cell that runs longer than this is interrupted and graded (0 points for
# the exercise it belongs to); a cell that raises is graded too (nbgrader always goes
# on to the next cell).
c.Execute.timeout = {timeout}
c.Execute.interrupt_on_timeout = True

# The hidden tests only record the students' answers; right after the notebook has run,
# CompareAnswers (here, in nbgrader's process, never in a student's kernel) compares them
# with the expected values in grading/ and decides each exercise's points.
import os  # noqa: E402

from nbgrader.converters.autograde import Autograde  # noqa: E402
from splinelab_course.grading import CompareAnswers, GuardAnswers  # noqa: E402

# GuardAnswers first: an answer cell that never ends is stopped and skipped, so it costs
# its exercise only, not the whole submission
_steps = list(Autograde.class_traits()["autograde_preprocessors"].default())
c.Autograde.autograde_preprocessors = [GuardAnswers, _steps[0], CompareAnswers, *_steps[1:]]
c.GuardAnswers.seconds = {max(1.0, timeout / 3)!r}
c.CompareAnswers.grading_directory = os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "grading"
)
# the kernels that grade are a graded course's: no reference solution, no formula tier
os.environ["SPLINELAB_GRADED"] = "1"
''' + (_SANDBOX if sandbox else "")


_SANDBOX = """
# Each submission runs as the grading account, which cannot read this folder (its
# solutions, expected values and the other students' work): the kernelspec in jupyter/.
_here = os.path.dirname(os.path.abspath(__file__))
os.environ["JUPYTER_PATH"] = os.pathsep.join(
    filter(None, [os.path.join(_here, "jupyter"), os.environ.get("JUPYTER_PATH")])
)
c.Execute.kernel_name = "splinelab-sandbox"
"""


def build_course(
    directory: Path,
    lessons: list[Path] | None = None,
    course_id: str = "splinelab",
    timeout: int = DEFAULT_TIMEOUT,
    seed: int | None = None,
    sandbox_user: str | None = "splinelab-grader",
    sandbox_python: str | None = None,
    exchange: str = EXCHANGE,
) -> list[Path]:
    """Write ``nbgrader_config.py`` and ``source/<lesson>/<lesson>_exercises.ipynb`` for
    every lesson with exercises into ``directory``; return the notebooks written.

    Each exercise's hidden cases are drawn with the course's ``seed`` (a random one, kept
    in ``grading/seed``, when none is given); their expected values are computed with the
    lecturer's reference solutions (``splinelab_course``, which must be installed) and
    written to ``grading/<lesson>.json``, outside every notebook. Submissions are graded
    as ``sandbox_user`` (``None``: as the lecturer, who can read everything, for a trial
    only) with the students' Python ``sandbox_python`` (default: this one; it must not
    see ``splinelab_course``); the folder is made private (``0700``). ``exchange`` is the
    hub's nbgrader exchange. The folder is ready for ``nbgrader generate_assignment
    <lesson>`` (run inside it). Files already there are
    replaced; nbgrader's own folders are left alone.
    """
    try:
        from splinelab_course.grading import hidden_tests, record_inputs, write_expected
    except ImportError as error:
        raise ImportError(
            "build-course needs the lecturer's package with the reference solutions: "
            "pip install splinelab-course (never in the students' environment)"
        ) from error
    directory = Path(directory)
    grading = directory / "grading"
    if seed is None:
        kept = grading / "seed"
        seed = int(kept.read_text()) if kept.is_file() else secrets.randbelow(2**32)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed: expected a whole number >= 0, got {seed!r}")
    if lessons is None:
        folder = lessons_folder()
        lessons = sorted(folder.glob("[0-9][0-9]_*.ipynb"))
        if not lessons:
            raise ValueError(f"lessons: none given and none found in {folder}")
    config = nbgrader_config(
        course_id, timeout, sandbox=sandbox_user is not None, exchange=exchange
    )
    written = []
    for lesson in map(Path, lessons):
        if not lesson.is_file():
            raise ValueError(f"lessons: expected lesson notebooks, {str(lesson)!r} is not a file")
        name = assignment_name(lesson)
        specs = [
            hidden_tests(exercise.name, seed)
            for exercise in lesson_exercises(nbformat.read(lesson, as_version=4))
        ]
        notebook = assignment_notebook(lesson, {s["name"]: record_inputs(s) for s in specs})
        write_expected(grading, name, specs)
        target = directory / "source" / name / f"{name}_exercises.ipynb"
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(notebook, target)
        written.append(target)
    (directory / "nbgrader_config.py").write_text(config)
    (grading / "seed").write_text(f"{seed}\n")
    grading.chmod(0o700)  # the expected values are the lecturer's alone
    if sandbox_user is not None:
        from splinelab_course.sandbox import write_kernelspec

        write_kernelspec(directory / "jupyter", sandbox_user, sandbox_python)
    directory.chmod(0o700)
    return written
