"""The machinery behind the lessons' self-checking exercises.

A check calls the student's function on fixed and seeded random cases and compares the
answer with the reference. When an answer is wrong it also compares it with the answers of
typical mistakes (swapped arguments, off-by-one nodes, a forgotten factor …), so the
verdict can say what probably went wrong, not only that something did. Nothing the
student's code does, raising included, escapes as a traceback: it becomes one line of the
verdict.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Case", "Mistake", "Verdict", "run_check"]


@dataclass(frozen=True)
class Case:
    """One call of the student's function: positional ``args`` and what it must return."""

    args: tuple
    expected: object
    note: str = ""  # why this case is interesting, e.g. "t = 1, the last node"


@dataclass(frozen=True)
class Mistake:
    """A typical wrong answer: ``answer(*args)`` computes it, ``hint`` explains it."""

    answer: Callable
    hint: str


@dataclass(frozen=True)
class Verdict:
    """The outcome of a check, shown as a short text (and a coloured box in JupyterLab)."""

    passed: bool
    message: str
    details: dict = field(default_factory=dict, compare=False)

    def __bool__(self) -> bool:
        return self.passed

    def __repr__(self) -> str:
        return self.message

    def _repr_html_(self) -> str:
        colour = "#1b7837" if self.passed else "#b2182b"
        background = "#e7f4e4" if self.passed else "#fbe3e0"
        text = html.escape(self.message).replace("\n", "<br>")
        return (
            f'<div style="border-left: 6px solid {colour}; background: {background}; '
            f'padding: 0.4em 0.8em; font-family: var(--jp-code-font-family, monospace);">'
            f"{text}</div>"
        )


def show(value) -> str:
    """A compact, deterministic rendering of a number, array or string for a verdict."""
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, bool | np.bool_):
        return str(bool(value))
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return repr(value)
    if array.ndim == 0:
        return f"{float(array):.6g}"
    if array.size > 16:  # too long to read in a verdict
        return f"<array of shape {array.shape}>"
    text = np.array2string(array, precision=4, suppress_small=True, separator=", ")
    return " ".join(text.split())


def _call(function, args):
    return function(*[np.array(a, copy=True) if isinstance(a, np.ndarray) else a for a in args])


def _as_answer(value, expected):
    """Convert a returned value to the type of the expected one, or say why it can't be."""
    if isinstance(expected, str):
        if not isinstance(value, str):
            return None, f"returned {show(value)} ({type(value).__name__}), expected a string"
        return value, None
    if isinstance(expected, bool):
        if not isinstance(value, bool | np.bool_):
            return None, f"returned {show(value)} ({type(value).__name__}), expected True or False"
        return bool(value), None
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return None, f"returned {value!r} ({type(value).__name__}), expected numbers"
    return array, None


def _matches(answer, expected, rtol: float, atol: float) -> bool:
    if isinstance(expected, str | bool):
        return answer == expected
    expected = np.asarray(expected, dtype=float)
    if answer.shape != expected.shape:
        return False
    return bool(np.all(np.isfinite(answer)) and np.allclose(answer, expected, rtol=rtol, atol=atol))


def _made(mistake: Mistake, case: Case, answer, rtol: float, atol: float) -> bool:
    """Whether ``answer`` is what ``mistake`` gives for ``case``."""
    try:
        wrong, _ = _as_answer(mistake.answer(*case.args), case.expected)
    except Exception:  # a mistake that does not apply to this case
        return False
    return wrong is not None and _matches(answer, wrong, rtol, atol)


def _diagnose(student, answer, failed: Case, cases, mistakes, rtol, atol) -> Mistake | None:
    """The typical mistake that best explains the student's answers, if any.

    Several mistakes can give the same wrong answer on one case (t = 1/3 with four points
    is a node for one and not for another), so ties are broken on the other cases.
    """
    candidates = [m for m in mistakes if _made(m, failed, answer, rtol, atol)]
    if len(candidates) <= 1:
        return candidates[0] if candidates else None
    answers = []
    for case in cases:
        try:
            value, _ = _as_answer(_call(student, case.args), case.expected)
        except Exception:  # the student's error is reported where it first happens
            value = None
        answers.append(value)
    score = [
        sum(
            a is not None and _made(m, c, a, rtol, atol)
            for a, c in zip(answers, cases, strict=True)
        )
        for m in candidates
    ]
    return candidates[score.index(max(score))]


def run_check(
    name: str,
    student,
    cases: Sequence[Case],
    mistakes: Sequence[Mistake] = (),
    *,
    signature: str,
    hint: str,
    rtol: float = 1e-9,
    atol: float = 1e-9,
) -> Verdict:
    """Run ``student`` on every case; the first failure becomes the verdict.

    ``signature`` shows the call with argument names, e.g. ``"lerp(a, b, t)"``, and
    ``hint`` is the general advice given when no typical mistake explains a wrong answer.
    """
    if not callable(student):
        return Verdict(
            False,
            f"✘ check_{name} needs your function itself, e.g. check_{name}({name}); "
            f"got {type(student).__name__} {show(student)}",
        )
    argument_names = signature[signature.index("(") + 1 : signature.rindex(")")].split(", ")
    for number, case in enumerate(cases, start=1):
        shown = ", ".join(
            f"{argument}={show(value)}"
            for argument, value in zip(argument_names, case.args, strict=False)
        )
        call = f"{name}({shown})"
        where = f" ({case.note})" if case.note else ""
        try:
            value = _call(student, case.args)
        except Exception as error:
            message = f"✘ {call}{where} raised {type(error).__name__}: {error}"
            return Verdict(False, f"{message}\n  Hint: {hint}", {"case": number})
        if value is None:
            return Verdict(
                False,
                f"✘ {call} returned None: write `return …` at the end of {name}"
                f" (or replace the `...` with your code).",
                {"case": number},
            )
        answer, problem = _as_answer(value, case.expected)
        if problem is None and _matches(answer, case.expected, rtol, atol):
            continue
        if problem is None:
            mistake = _diagnose(student, answer, case, cases, mistakes, rtol, atol)
            if mistake is not None:
                message = (
                    f"✘ {call}{where} returned {show(answer)}, expected {show(case.expected)}."
                )
                return Verdict(False, f"{message}\n  Hint: {mistake.hint}", {"case": number})
        if problem is None:
            expected = case.expected
            if not isinstance(expected, str | bool):
                expected_shape = np.shape(expected)
                if answer.shape != expected_shape:
                    problem = (
                        f"returned an array of shape {answer.shape}, expected shape "
                        f"{expected_shape}: {show(expected)}"
                    )
            if problem is None:
                problem = f"returned {show(answer)}, expected {show(expected)}"
        return Verdict(False, f"✘ {call}{where} {problem}.\n  Hint: {hint}", {"case": number})
    return Verdict(
        True, f"✔ Correct: {signature} passed all {len(cases)} test cases (fixed and random)."
    )
