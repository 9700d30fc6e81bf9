"""The machinery behind the lessons' self-checking exercises.

A check calls the student's function on fixed and seeded random cases and compares the
answer with the reference. When an answer is wrong it also compares it with the answers of
typical mistakes (swapped arguments, off-by-one nodes, a forgotten factor …), so the
verdict can say what probably went wrong, not only that something did.

Hints come in two tiers. The first wrong answer of a check gets the *idea* (what to look
at, never the whole answer); a wrong answer from the same check again, in the same
session, gets the *formula* too. A correct answer starts the tiers over.

Nothing the student's code does escapes as a traceback: an exception of any kind
(``SystemExit`` and a press of *Interrupt* included), a value numpy cannot read, a
function that never returns (stopped after :data:`TIME_LIMIT` seconds) all become one line
of the verdict, and a verdict is a few short lines however long the student's message is.
"""

from __future__ import annotations

import html
import importlib
import os
import signal
import threading
import time
import traceback
import warnings
import weakref
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Case", "Mistake", "Verdict", "run_check", "reset_hints", "TIME_LIMIT"]

#: Seconds one call of the student's function may take before the check stops it.
TIME_LIMIT = 3.0
#: Seconds a whole check may spend in the student's function (diagnosis included).
TOTAL_TIME_LIMIT = 10.0
#: The longest error message or value a verdict quotes, in characters.
QUOTE = 160

_PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_NUMPY = os.path.dirname(os.path.abspath(np.__file__))


@dataclass(frozen=True)
class Case:
    """One call of the student's function: positional ``args`` and what it must return."""

    args: tuple
    expected: object
    note: str = ""  # why this case is interesting, e.g. "t = 1, the last node"


@dataclass(frozen=True)
class Mistake:
    """A typical wrong answer and what to say about it.

    ``answer(*args)`` computes the wrong answer; a student's answer equal to it (within the
    check's tolerance) is diagnosed as this mistake. For a mistake that is not one number,
    give ``when(answer, *args) -> bool`` instead (``answer`` may then be ``None``).

    ``hint`` names the mistake and is shown at the first wrong answer; it must not give
    the whole answer away. ``formula``, shown from the second wrong answer on, may: it is
    the fix, spelled out. Without one the check's own ``formula`` is shown.
    """

    answer: Callable | None
    hint: str
    formula: str = ""
    when: Callable | None = None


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


# -- what the session remembers: wrong answers per check, functions that passed -------------

_wrong_answers: Counter = Counter()
_passed: dict[str, weakref.ref] = {}  # exercise name -> the function that last passed


def reset_hints() -> None:
    """Forget earlier wrong answers: the next wrong answer of every check gets the idea."""
    _wrong_answers.clear()


def has_passed(function) -> bool:
    """Whether ``function`` (this very object) passed the last check of its exercise."""
    name = getattr(function, "__name__", None)
    reference = _passed.get(name) if name is not None else None
    return reference is not None and reference() is function


# -- quoting values and errors ---------------------------------------------------------------


def _shorten(text: str, limit: int = QUOTE) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 1] + "…"


def show(value, digits: int = 6) -> str:
    """A compact, deterministic rendering of a number, array or string for a verdict."""
    if isinstance(value, str):
        return _shorten(repr(value), 60)
    if isinstance(value, bool | np.bool_):
        return str(bool(value))
    try:
        with _quiet():
            array = np.asarray(value, dtype=float)
    except (_TimeUp, KeyboardInterrupt):
        raise
    except BaseException:  # any object a student returns
        return _safe_repr(value)
    if array.ndim == 0:
        return f"{float(array):.{digits}g}"
    if array.size > 16:  # too long to read in a verdict
        return f"<array of shape {array.shape}>"
    if digits <= 6:
        # fixed point at this precision: what rounds to zero prints as 0, never as "-0."
        # (whether a solver leaves -1e-17 or 0 there depends on the CPU's kernels)
        with np.errstate(all="ignore"):
            array = np.round(array, max(digits - 2, 4)) + 0.0
    text = np.array2string(
        array, precision=max(digits - 2, 4), suppress_small=digits <= 6, separator=", "
    )
    return _shorten(" ".join(text.split()))


def _safe_repr(value) -> str:
    try:
        return _shorten(repr(value), 60)
    except BaseException:  # a __repr__ that raises
        return f"<{type(value).__name__} object>"


def _where(error: BaseException) -> str:
    """`` (line N: `code`)`` of the student's line that raised, if it can be told."""
    frames = [
        f
        for f in traceback.extract_tb(error.__traceback__)
        if not os.path.abspath(f.filename).startswith((_PACKAGE, _NUMPY))
    ]
    if not frames or not frames[-1].line:
        return ""
    frame = frames[-1]
    return f" (line {frame.lineno}: `{_shorten(frame.line, 60)}`)"


def _describe(error: BaseException) -> str:
    message = str(error).strip().splitlines()
    first = _shorten(message[0]) if message else ""
    return f"{type(error).__name__}: {first}" if first else type(error).__name__


# -- calling the student's function ------------------------------------------------------------


class _TimeUp(BaseException):
    """Raised inside the student's function when its time is up (never seen by them)."""


@contextmanager
def _quiet():
    """No warnings on screen while the student's code runs: the verdict says what matters."""
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        yield


def _with_time_limit(work: Callable, seconds: float):
    """``work()``, stopped with :class:`_TimeUp` after ``seconds``.

    In the main thread of a POSIX system an interval timer interrupts even a plain
    ``while True: pass``; elsewhere (Windows, a worker thread) the work runs in a thread of
    its own that is abandoned, still running, when the time is up.
    """
    if hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread():

        def time_up(signum, frame):
            raise _TimeUp

        previous = signal.signal(signal.SIGALRM, time_up)
        earlier = signal.setitimer(signal.ITIMER_REAL, seconds)
        try:
            return work()
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
            if earlier[0] > 0:  # someone else's timer: give it back what is left
                signal.setitimer(signal.ITIMER_REAL, *earlier)
    outcome: dict = {}

    def run():
        try:
            outcome["value"] = work()
        except BaseException as error:  # handed to the caller
            outcome["error"] = error

    worker = threading.Thread(target=run, daemon=True)
    worker.start()
    worker.join(seconds)
    if worker.is_alive():
        raise _TimeUp
    if "error" in outcome:
        raise outcome["error"]
    return outcome["value"]


@dataclass
class _Attempt:
    """What one call of the student's function gave: an answer, or why there is none."""

    value: object = None
    answer: object = None
    problem: str | None = None  # the value could not be read as an answer: why
    error: str | None = None  # the call failed: how, in one line
    none: bool = False


class _Caller:
    """Calls the student's function within the time limits, with forbidden calls watched."""

    def __init__(self, student, forbid: Mapping[str, str]):
        self.student = student
        self.forbid = dict(forbid)
        self.spent = 0.0
        self.used: list[str] = []  # the forbidden functions the student called

    @contextmanager
    def _watching(self):
        patched = []
        for dotted in self.forbid:
            module_name, attribute = dotted.rsplit(".", 1)
            try:
                module = importlib.import_module(module_name)
                original = getattr(module, attribute)
            except (ImportError, AttributeError):
                continue

            def spy(*args, _original=original, _dotted=dotted, **kwargs):
                self.used.append(_dotted)
                return _original(*args, **kwargs)

            setattr(module, attribute, spy)
            patched.append((module, attribute, original))
        try:
            yield
        finally:
            for module, attribute, original in patched:
                setattr(module, attribute, original)

    def __call__(self, case: Case) -> _Attempt:
        remaining = TOTAL_TIME_LIMIT - self.spent
        if remaining <= 0:
            return _Attempt(error="took too long")
        limit = min(TIME_LIMIT, remaining)
        args = [np.array(a, copy=True) if isinstance(a, np.ndarray) else a for a in case.args]
        start = time.perf_counter()

        def work():
            value = self.student(*args)
            if value is None:
                return value, None, None
            answer, problem = _as_answer(value, case.expected)
            return value, answer, problem

        try:
            with self._watching(), _quiet():
                value, answer, problem = _with_time_limit(work, limit)
        except _TimeUp:
            return _Attempt(
                error=f"did not return within {limit:.0g} seconds and was stopped "
                "(an endless loop? a loop whose condition never changes?)"
            )
        except KeyboardInterrupt:
            return _Attempt(error="was interrupted (Kernel → Interrupt) before it returned")
        except BaseException as error:  # the student's code, SystemExit too
            return _Attempt(error=f"raised {_describe(error)}{_where(error)}")
        finally:
            self.spent += time.perf_counter() - start
        if value is None:
            return _Attempt(none=True)
        return _Attempt(value=value, answer=answer, problem=problem)


# -- reading and comparing answers -----------------------------------------------------------


def _as_answer(value, expected):
    """Convert a returned value to the type of the expected one, or say why it can't be."""
    kind = type(value).__name__
    if isinstance(expected, str):
        if not isinstance(value, str):
            return None, f"returned {show(value)} ({kind}), expected a string"
        return value, None
    if isinstance(expected, bool):
        if not isinstance(value, bool | np.bool_):
            return None, f"returned {show(value)} ({kind}), expected True or False"
        return bool(value), None
    return _as_numbers(value)


def _as_numbers(value):
    """``value`` as a float array, refusing strings, booleans and complex numbers."""
    kind = type(value).__name__
    if isinstance(value, str | bytes):
        return None, f"returned the string {_shorten(repr(value), 40)}, expected numbers"
    try:
        array = np.asarray(value)
    except (_TimeUp, KeyboardInterrupt):
        raise
    except BaseException as error:  # an __array__ or __len__ that raises
        return None, f"returned a {kind} that numpy cannot read ({_describe(error)})"
    items = array.ravel().tolist() if array.dtype == object else []
    if array.dtype.kind in "USV" or any(isinstance(x, str | bytes) for x in items):
        return None, f"returned text ({show(value)}), expected numbers"
    if any(x is None for x in items):
        return None, f"returned {show(value)}, with None among the numbers"
    if array.dtype.kind == "b" or any(isinstance(x, bool | np.bool_) for x in items):
        return None, f"returned True/False ({show(value)}), expected numbers"
    if array.dtype.kind == "c" or any(isinstance(x, complex | np.complexfloating) for x in items):
        return None, (f"returned complex numbers ({_shorten(repr(value), 60)}), expected real ones")
    if array.dtype.kind in "mM":
        return None, f"returned dates or times ({show(value)}), expected numbers"
    try:
        return array.astype(float), None
    except OverflowError:
        return None, "returned a number too large for a float (more than 1.8e308)"
    except (_TimeUp, KeyboardInterrupt):
        raise
    except BaseException:  # None inside a list, ragged lists, odd objects
        return None, f"returned {show(value)} ({kind}), expected numbers"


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
        with _quiet():
            if mistake.when is not None:
                return bool(mistake.when(answer, *case.args))
            wrong, _ = _as_answer(mistake.answer(*case.args), case.expected)
    except Exception:  # a mistake that does not apply to this case
        return False
    return wrong is not None and _matches(answer, wrong, rtol, atol)


def _diagnose(caller, first: _Attempt, failed: Case, cases, mistakes, rtol, atol):
    """The typical mistake that explains the student's answers, if one does.

    A mistake must give the failed case's answer, and the answers of at least half of the
    other cases the student got wrong: one coincidence (t = 0 where two formulas agree, a
    cubic that starts at the origin) is not a diagnosis. Of several, the one that explains
    the most cases wins.
    """
    candidates = [m for m in mistakes if _made(m, failed, first.answer, rtol, atol)]
    if not candidates:
        return None
    wrong = []
    for case in cases:
        if case is failed:
            continue
        attempt = caller(case)
        if attempt.answer is None:
            continue
        if not _matches(attempt.answer, case.expected, rtol, atol):
            wrong.append((case, attempt.answer))
    best, best_score = None, -1
    for mistake in candidates:
        score = sum(_made(mistake, c, a, rtol, atol) for c, a in wrong)
        if score * 2 >= len(wrong) and score > best_score:
            best, best_score = mistake, score
    return best


def _difference(answer, expected) -> str:
    """How far a near miss is, when the rounded values look alike."""
    expected = np.asarray(expected, dtype=float)
    if answer.shape != expected.shape or not np.all(np.isfinite(answer)):
        return ""
    gap = np.abs(answer - expected)
    index = np.unravel_index(int(np.argmax(gap)), gap.shape) if gap.ndim else ()
    where = f" at index {tuple(int(i) for i in index)}" if gap.ndim else ""
    got, want = float(answer[index]), float(expected[index])
    return f" (the largest difference is {gap.max():.2g}{where}: {got!r} vs {want!r})"


# -- the check ---------------------------------------------------------------------------------


def run_check(
    name: str,
    student,
    cases: Sequence[Case],
    mistakes: Sequence[Mistake] = (),
    *,
    signature: str,
    hint: str = "",
    idea: str = "",
    formula: str = "",
    rtol: float = 1e-9,
    atol: float = 1e-9,
    forbid: Mapping[str, str] | None = None,
) -> Verdict:
    """Run ``student`` on every case; the first failure becomes the verdict.

    Parameters
    ----------
    name : str
        The exercise's name, which is also the name of the student's function.
    student : callable
        The student's function.
    cases : sequence of Case
        The calls to make, fixed ones first (the first failure is reported).
    mistakes : sequence of Mistake
        Typical wrong answers, each with its hint (and optionally its formula).
    signature : str
        The call with argument names, e.g. ``"lerp(a, b, t)"``.
    hint : str
        General advice when no typical mistake explains a wrong answer. With neither
        ``idea`` nor ``formula`` it is shown at every wrong answer (the one-tier form).
    idea : str
        The first tier of the general advice: what to look at, not the answer.
    formula : str
        The second tier, from the second wrong answer of this check on: the formula.
    rtol, atol : float
        The tolerance of ``numpy.allclose`` between answer and expected value.
    forbid : mapping of str to str, optional
        Functions the exercise asks not to use (``"numpy.linalg.inv"``) and what to say
        when the student's function calls one, even if the answer is right.
    """
    first_idea = idea or hint
    full_formula = formula or (hint if idea else "")
    if not callable(student):
        return Verdict(
            False,
            f"✘ check_{name} needs your function itself, e.g. check_{name}({name}); "
            f"got {type(student).__name__} {show(student)}",
        )
    argument_names = signature[signature.index("(") + 1 : signature.rindex(")")].split(", ")
    caller = _Caller(student, forbid or {})

    def fail(text: str, number: int, mistake: Mistake | None = None) -> Verdict:
        _passed.pop(name, None)
        _wrong_answers[name] += 1
        repeated = _wrong_answers[name] > 1
        lines = [text]
        advice = mistake.hint if mistake is not None else first_idea
        if advice:
            lines.append(f"  Hint: {advice}")
        more = (mistake.formula if mistake is not None else "") or full_formula
        if repeated and more and more != advice:
            lines.append(f"  Formula: {more}")
        tier = "formula" if repeated else "idea"
        return Verdict(False, "\n".join(lines), {"case": number, "tier": tier})

    for number, case in enumerate(cases, start=1):
        shown = ", ".join(
            f"{argument}={show(value)}"
            for argument, value in zip(argument_names, case.args, strict=False)
        )
        call = f"{name}({shown})"
        where = f" ({case.note})" if case.note else ""
        attempt = caller(case)
        if attempt.error is not None:
            return fail(f"✘ {call}{where} {attempt.error}.", number)
        if attempt.none:
            _passed.pop(name, None)
            return Verdict(
                False,
                f"✘ {call} returned None: write `return …` at the end of {name}"
                f" (or replace the `...` with your code).",
                {"case": number, "tier": None},
            )
        answer, problem = attempt.answer, attempt.problem
        if problem is None and _matches(answer, case.expected, rtol, atol):
            continue
        expected = case.expected
        if problem is None:
            mistake = _diagnose(caller, attempt, case, cases, mistakes, rtol, atol)
            if mistake is not None:
                message = f"✘ {call}{where} returned {show(answer)}, expected {show(expected)}."
                return fail(message, number, mistake)
        if problem is None and not isinstance(expected, str | bool):
            expected_shape = np.shape(expected)
            if answer.shape != expected_shape:
                problem = (
                    f"returned an array of shape {answer.shape}, expected shape "
                    f"{expected_shape}: {show(expected)}"
                )
        if problem is None:
            got, want = show(answer), show(expected)
            if got == want and not isinstance(expected, str | bool):
                if np.ndim(expected) == 0:
                    got, want = show(answer, 12), show(expected, 12)
                problem = f"returned {got}, expected {want}{_difference(answer, expected)}"
            else:
                problem = f"returned {got}, expected {want}"
        return fail(f"✘ {call}{where} {problem}.", number)
    if caller.used:
        used = caller.used[0]
        return fail(
            f"✘ {signature} gives the right numbers, but calls {used}.",
            len(cases),
            Mistake(None, caller.forbid[used]),
        )
    _wrong_answers.pop(name, None)
    try:
        _passed[name] = weakref.ref(student)
    except TypeError:  # a callable without weak references (a builtin): not remembered
        _passed.pop(name, None)
    return Verdict(
        True, f"✔ Correct: {signature} passed all {len(cases)} test cases (fixed and random)."
    )
