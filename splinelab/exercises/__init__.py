"""Self-checking exercises: ``check_<name>(your_function)`` tells you whether it is right.

Each check runs your function on fixed and random cases and returns a short verdict:
"correct", or the first input that failed with the expected and the returned value and a
hint aimed at the mistake it looks like. Your code's errors are reported in one line.
"""

from ._catalogue import Exercise, catalogue, check_modules, graded, solution, solution_source
from ._checking import Verdict, has_passed, reset_hints
from .quiz import quiz


def _checks() -> list[str]:
    """Every lesson's checks, found in the check modules (see ``_catalogue``), as names here."""
    names = []
    for module in check_modules():
        for name in module.__all__:
            globals()[name] = getattr(module, name)
            names.append(name)
    return names


__all__ = [
    "Verdict",
    "Exercise",
    "catalogue",
    "graded",
    "solution",
    "solution_source",
    "ready",
    "reset_hints",
    "quiz",
    *_checks(),  # check_inscribed_length, check_moved_pieces, … in lesson order
]


def ready(*functions) -> bool:
    """Whether each of your ``functions`` passed its check; if not, say which to finish.

    A lesson cell that builds on your functions starts with ``if ex.ready(lerp):``, so that
    Run All shows what to finish first instead of an error.
    """
    waiting = [f for f in functions if not has_passed(f)]
    for function in waiting:
        name = getattr(function, "__name__", repr(function))
        print(
            f"This cell uses your {name}: once ex.check_{name}({name}) says Correct, "
            "run this cell again."
        )
    return not waiting
