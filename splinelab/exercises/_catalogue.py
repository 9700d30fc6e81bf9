"""The exercises of all lessons, found by a naming convention, and their reference solutions.

A lesson's check module is a module ``splinelab.exercises.<module>`` that names its lesson
notebook in ``LESSON`` (``LESSON = "01_linear"``); each ``check_<name>`` in its ``__all__``
is an exercise ``<name>``. A new exercise is a new check in such a module, a new lesson a
new module: nothing else lists them.

The reference solutions are not part of this package: they are the lecturer's
(``splinelab_course.references.<module>``, installed with ``splinelab-course``, never in
a graded course's student environment). Where they are missing, or the course is graded
(:func:`graded`), ``solution`` says so instead of showing one.
"""

from __future__ import annotations

import difflib
import importlib
import inspect
import pkgutil
import textwrap
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from types import ModuleType

from ._checking import graded

__all__ = ["Exercise", "catalogue", "check_modules", "graded", "solution", "solution_source"]

#: Where the lecturer's package keeps the reference solutions, one module per check module.
REFERENCES = "splinelab_course.references"


@dataclass(frozen=True)
class Exercise:
    """One exercise: its name, its lesson, its check and (lecturer side) its reference.

    ``lesson`` is the stem of the lesson notebook (``"01_linear"``); in the notebook the
    exercise is a cell ``def <name>(...)`` followed by a cell ``ex.check_<name>(<name>)``.
    ``points`` is its weight in a graded assignment (a check module may set ``POINTS``).
    ``solution`` is ``None`` where the lecturer's package is not installed.
    """

    name: str
    lesson: str
    check: Callable
    solution: Callable | None
    points: int = 1
    module: str = ""

    @property
    def source(self) -> str:
        """The reference solution's source code (LookupError where there is none)."""
        if self.solution is None:
            raise LookupError(_NOT_INSTALLED.format(name=self.name))
        return textwrap.dedent(inspect.getsource(self.solution)).strip() + "\n"


_NOT_INSTALLED = (
    "the reference solution of {name!r} is not installed here: the reference solutions "
    "are the lecturer's (pip install splinelab-course)"
)
_GRADED = (
    "reference solutions are off in this graded course: your check's hints are there to "
    "help, and your lecturer shows the solutions after the deadline"
)


@cache
def check_modules() -> tuple[ModuleType, ...]:
    """Every lesson's check module (a module of this package with ``LESSON``), in lesson order."""
    package = importlib.import_module("splinelab.exercises")
    found = []
    for info in pkgutil.iter_modules(package.__path__):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{package.__name__}.{info.name}")
        lesson = getattr(module, "LESSON", None)
        if lesson is None:
            continue
        if not isinstance(lesson, str) or not lesson[:2].isdigit():
            raise TypeError(
                f"{module.__name__}.LESSON must be a lesson notebook's stem such as "
                f"'01_linear', got {lesson!r}"
            )
        found.append((lesson, module))
    return tuple(module for _, module in sorted(found, key=lambda item: item[0]))


def _reference(module: str, name: str) -> Callable | None:
    try:
        references = importlib.import_module(f"{REFERENCES}.{module}")
    except ImportError:
        return None
    reference = getattr(references, name, None)
    if not callable(reference):
        raise LookupError(
            f"check_{name} has no reference solution: define {name}(...) in "
            f"{REFERENCES.replace('.', '/')}/{module}.py"
        )
    return reference


@cache
def _catalogue() -> tuple[Exercise, ...]:
    found = []
    for module in check_modules():
        short = module.__name__.rsplit(".", 1)[-1]
        points = getattr(module, "POINTS", {})
        checks = [getattr(module, n) for n in module.__all__ if n.startswith("check_")]
        for check in sorted(checks, key=lambda c: inspect.getsourcelines(c)[1]):
            name = check.__name__.removeprefix("check_")
            reference = _reference(short, name)
            found.append(
                Exercise(name, module.LESSON, check, reference, points.get(name, 1), short)
            )
    return tuple(found)


def catalogue() -> tuple[Exercise, ...]:
    """Every exercise of every lesson, in lesson order and, within a lesson, in check order."""
    return _catalogue()


def _find(name) -> Exercise:
    if callable(name) and hasattr(name, "__name__"):
        name = name.__name__  # the student's own function, ex.solution(lerp)
    if not isinstance(name, str):
        raise TypeError(
            f'name must be the exercise\'s name as a string, e.g. "lerp"; got '
            f"{type(name).__name__} {name!r}"
        )
    exercises = {exercise.name: exercise for exercise in catalogue()}
    if name.removeprefix("check_") in exercises:
        return exercises[name.removeprefix("check_")]
    close = difflib.get_close_matches(name, exercises, n=1)
    suggestion = f"; did you mean {close[0]!r}?" if close else ""
    raise ValueError(f"name must be the name of an exercise, got {name!r}{suggestion}")


def solution_source(name) -> str:
    """The source code of the reference solution of exercise ``name`` (e.g. ``"lerp"``).

    Raises LookupError in a graded course and where the lecturer's package is missing.
    """
    exercise = _find(name)
    if graded():
        raise LookupError(_GRADED)
    return exercise.source


class Solution:
    """A reference solution for display: a code block, never run."""

    def __init__(self, exercise: Exercise):
        self.exercise = exercise

    def __repr__(self) -> str:
        return self.exercise.source

    def _repr_markdown_(self) -> str:
        exercise = self.exercise
        return (
            f"**Reference solution of `{exercise.name}`** (lesson {exercise.lesson[:2]}). "
            f"Shown, not run: your own `{exercise.name}` is unchanged.\n\n"
            f"```python\n{exercise.source}```\n"
        )


class _Off:
    """What ``solution`` shows when there is no reference to show, and why."""

    def __init__(self, reason: str):
        self.reason = reason

    def __repr__(self) -> str:
        return f"No reference solution: {self.reason}."

    def _repr_markdown_(self) -> str:
        return f"**No reference solution:** {self.reason}."


def solution(name) -> None:
    """Show the reference solution of exercise ``name`` as a code block, where there is one.

    Nothing runs and nothing is defined: your own function stays the one the check and the
    rest of the lesson use. Type it in a new cell, e.g. ``ex.solution("lerp")``. In a
    graded course, or where the lecturer's package is not installed, it says so instead.
    """
    exercise = _find(name)
    if graded():
        shown: object = _Off(_GRADED)
    elif exercise.solution is None:
        shown = _Off(_NOT_INSTALLED.format(name=exercise.name))
    else:
        shown = Solution(exercise)
    try:
        from IPython import get_ipython
        from IPython.display import display
    except ImportError:  # plain Python
        print(repr(shown))
        return
    if get_ipython() is None:
        print(repr(shown))
    else:
        display(shown)
