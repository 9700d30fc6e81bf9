"""The machinery behind the lessons' self-checking exercises.

A check calls the student's function on fixed and seeded random cases and compares the
answer with the reference. When an answer is wrong it also compares it with the answers of
typical mistakes (swapped arguments, off-by-one nodes, a forgotten factor …), so the
verdict can say what probably went wrong, not only that something did.

Hints come in two tiers. The first wrong answer of a check gets the *idea* (what to look
at, never the whole answer); a wrong answer from the same check again, in the same
session, gets the *formula* too. A correct answer starts the tiers over.

Nothing the student's code does escapes as a traceback or hangs the check: an exception
of any kind (``SystemExit`` and a press of *Interrupt* included), an error whose message
cannot be read, a value numpy cannot read, a function that never returns, even one that
ignores signals or sits in a long call into compiled code, all become one line of the
verdict, and a verdict is a few short lines however long the student's message is.

On Linux the student's function runs in a forked child process, which is killed after
:data:`TIME_LIMIT` seconds a call: the call, reading its value and describing its error all
happen there, and only plain data (JSON) comes back, so no ``__eq__``, ``__str__`` or
``__array__`` of the student's objects runs in the check. Elsewhere (Windows) the same work
runs in this process under an interval timer or in an abandoned thread. Verdicts format
numbers with Python's own float formatting, never numpy's printing, so they read the same
on every machine.
"""

from __future__ import annotations

import html
import importlib
import io
import json
import os
import select
import signal
import sys
import threading
import time
import traceback
import types
import warnings
import weakref
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from contextlib import contextmanager, suppress
from dataclasses import dataclass, field
from functools import partial

import numpy as np

__all__ = ["Case", "Mistake", "Verdict", "run_check", "reset_hints", "graded", "TIME_LIMIT"]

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
    #: This case's own tolerance, instead of the check's (``0.0`` and ``0.0``: exactly).
    rtol: float | None = None
    atol: float | None = None

    def tolerance(self, rtol: float, atol: float) -> tuple[float, float]:
        """``(rtol, atol)`` for this case: its own where it has one, else the check's."""
        return (
            rtol if self.rtol is None else self.rtol,
            atol if self.atol is None else self.atol,
        )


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


def graded() -> bool:
    """Whether this is a graded course: ``SPLINELAB_GRADED`` is set (and not ``0``).

    The hub's and the grader's environments set it; then a second wrong answer gets no
    formula and ``ex.solution`` shows no reference (the students' environment has none
    installed anyway: they are the lecturer's, see ``splinelab_course``).
    """
    return os.environ.get("SPLINELAB_GRADED", "").strip() not in ("", "0")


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


def _number(x: float, digits: int = 6, scale: float = 0.0) -> str:
    """``x`` to ``digits`` significant digits; rounding noise next to ``scale`` is ``0``.

    Python formats a float the same way on every machine, so a verdict does too; a value
    below ``1e-12 · scale`` (``-0.0``, a ``2e-17`` left by one machine's BLAS and not by
    another's) is shown as ``0``.
    """
    if x == 0 or abs(x) <= 1e-12 * scale:
        return "0"
    return f"{x:.{digits}g}"


def show(value, digits: int = 6) -> str:
    """A compact rendering of a number, array or string for a verdict, the same on every
    machine (never numpy's printing, whose last digits depend on the CPU)."""
    if isinstance(value, str):
        return _shorten(repr(str.__str__(value)), 60)
    if isinstance(value, bool | np.bool_):
        return str(bool(value))
    try:
        with _quiet():
            array = np.asarray(value, dtype=float)
    except (_TimeUp, KeyboardInterrupt):
        raise
    except BaseException:  # any other object: one of the check's own (a curve), never
        return _safe_repr(value)  # the student's (their answers arrive as plain data)
    if array.ndim == 0:
        return _number(float(array), digits)
    if array.size > 16:  # too long to read in a verdict
        return f"<array of shape {array.shape}>"
    finite = np.abs(array[np.isfinite(array)])
    scale = float(finite.max()) if finite.size else 0.0

    def nested(part) -> str:
        if part.ndim == 1:
            return "[" + ", ".join(_number(float(x), digits, scale) for x in part) + "]"
        return "[" + ", ".join(nested(row) for row in part) + "]"

    return _shorten(nested(array))


def _safe_repr(value) -> str:
    try:
        return _shorten(repr(value), 60)
    except Exception:  # a __repr__ that raises
        return f"<{_type_name(value)} object>"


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
    """``work()``, stopped with :class:`_TimeUp` after ``seconds`` (the fallback without fork).

    In the main thread of a POSIX system an interval timer interrupts even a plain
    ``while True: pass``; elsewhere (Windows, a worker thread) the work runs in a thread of
    its own that is abandoned, still running, when the time is up. Neither can stop code
    that swallows the exception or a long call into compiled code: the child process of
    :func:`_attempts_in_child` can, and is used wherever the platform forks.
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
    """What one call of the student's function gave: an answer, or why there is none.

    Only plain data: ``answer`` is a ``float`` array, an exact ``str`` or a ``bool`` made
    from what the student returned, never the returned object itself, so no ``__eq__`` or
    ``__str__`` of the student's is run by the comparison or the verdict.
    """

    answer: object = None
    problem: str | None = None  # the value could not be read as an answer: why
    error: str | None = None  # the call failed: how, in one line
    none: bool = False


def _type_name(value) -> str:
    """The name of ``value``'s class, read past any ``__name__`` a metaclass defines."""
    name = type.__dict__["__name__"].__get__(type(value))
    return name if type(name) is str else "object"


def _plain(answer):
    """A copy of a read answer in the plain types the comparison trusts."""
    if isinstance(answer, str):
        return str.__str__(answer)  # an exact str, whatever the subclass says
    if isinstance(answer, bool | np.bool_):
        return bool(answer)
    return np.array(answer, dtype=float, copy=True, subok=False)


def _attempt(student, case: Case) -> _Attempt:
    """Call the student's function once and read what it returned, all of it guarded.

    Describing an error and reading the value run the student's code too (``__str__``,
    ``__array__``, ``__float__`` …), so they are inside the same ``try`` as the call.
    """
    args = [np.array(a, copy=True) if isinstance(a, np.ndarray) else a for a in case.args]
    try:
        with _quiet():
            value = student(*args)
            if value is None:
                return _Attempt(none=True)
            answer, problem = _as_answer(value, case.expected)
            if problem is not None:
                return _Attempt(problem=_shorten(str.__str__(problem), 2 * QUOTE))
            return _Attempt(answer=_plain(answer))
    except _TimeUp:
        raise
    except KeyboardInterrupt:
        return _Attempt(error=_INTERRUPTED)
    except BaseException as error:  # the student's code, SystemExit too
        try:
            with _quiet():
                text = f"raised {_describe(error)}{_where(error)}"
            return _Attempt(error=_shorten(str.__str__(text), 2 * QUOTE))
        except _TimeUp:
            raise
        except BaseException:  # an error whose message cannot be read
            return _Attempt(error=f"raised {_type_name(error)} (its message could not be shown)")


_INTERRUPTED = "was interrupted (Kernel → Interrupt) before it returned"


def _too_slow(seconds: float) -> str:
    return (
        f"did not return within {seconds:.2g} seconds and was stopped "
        "(an endless loop? a loop whose condition never changes?)"
    )


@contextmanager
def _watching(forbid: Mapping[str, str], used: list[str], strict: bool = False):
    """While it is active, a call of a forbidden function is noted in ``used``.

    ``strict`` (graded answers): an inverting call also raises, so no number comes of it.
    """

    def inverted(name: str) -> None:
        used.append(name)
        if strict:
            raise RuntimeError(f"calls {name}: the rule is solve, never invert")

    patched = []
    for dotted in forbid:
        if dotted == INVERSE:  # every way of inverting, below
            continue
        module_name, attribute = dotted.rsplit(".", 1)
        try:
            module = importlib.import_module(module_name)
            original = getattr(module, attribute)
        except (ImportError, AttributeError):
            continue

        def spy(*args, _original=original, _dotted=dotted, **kwargs):
            used.append(_dotted)
            return _original(*args, **kwargs)

        setattr(module, attribute, spy)
        patched.append((module, attribute, original))
    try:
        if INVERSE in forbid:
            with suppress(ImportError):  # imported first, so that its inverses are guarded
                importlib.import_module("scipy.linalg")
            with _inversions(inverted):
                yield
        else:
            yield
    finally:
        for module, attribute, original in patched:
            setattr(module, attribute, original)


# -- what a graded answer may not call: an inverse, or the library that has the answer ------

#: The forbid key that stands for every way of inverting a matrix, not one function.
INVERSE = "numpy.linalg.inv"
#: What a sealed library function says when a graded answer calls it.
SEALED = (
    "is splinelab's own, not available to a graded answer: the exercise asks you to "
    "compute it yourself"
)
#: Modules that stay callable when the library is sealed: the check's own machinery.
_UNSEALED = ("splinelab.exercises._checking", "splinelab.exercises._grading")
_GUARD = "__splinelab_guard_{}__"
#: (module, function, which argument is a right-hand side) of every inverting call.
_INVERTING = [
    ("numpy.linalg", "inv", None),
    ("numpy.linalg", "pinv", None),
    ("numpy.linalg", "tensorinv", None),
    ("numpy.linalg", "matrix_power", "power"),
    ("numpy.linalg", "solve", 1),
    ("numpy.linalg", "lstsq", 1),
    ("scipy.linalg", "inv", None),
    ("scipy.linalg", "pinv", None),
    ("scipy.linalg", "pinvh", None),
    ("scipy.linalg", "solve", 1),
    ("scipy.linalg", "lstsq", 1),
    ("scipy.linalg", "lu_solve", 1),
    ("scipy.linalg", "cho_solve", 1),
    ("scipy.linalg", "solve_triangular", 1),
]


def _innermost(function):
    """The plain Python function behind numpy's dispatchers and scipy's decorators."""
    seen = 0
    while seen < 8:
        seen += 1
        inner = getattr(function, "_implementation", None) or getattr(function, "__wrapped__", None)
        if inner is None:
            break
        function = inner
    return function if isinstance(function, types.FunctionType) else None


def _is_identity(value) -> bool:
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return False
    return (
        array.ndim >= 2
        and array.shape[-1] == array.shape[-2]
        and bool(np.allclose(array, np.eye(array.shape[-1])))
    )


def _replace_code(function, code) -> Callable[[], None]:
    """Give ``function`` the body ``code``; return what puts the old one back."""
    original = function.__code__
    function.__code__ = code
    return lambda: setattr(function, "__code__", original)


def _guard(function, check: Callable) -> Callable[[], None] | None:
    """Every call of ``function``, through any name it is known by, runs ``check`` first."""
    if function.__code__.co_freevars:
        return None
    copy = types.FunctionType(
        function.__code__, function.__globals__, function.__name__, function.__defaults__
    )
    copy.__kwdefaults__ = function.__kwdefaults__
    key = _GUARD.format(id(function))
    function.__globals__[key] = (copy, check)
    source = (
        "def guard(*args, **kwargs):\n"
        f"    original, check = {key}\n"
        "    check(args, kwargs)\n"
        "    return original(*args, **kwargs)\n"
    )
    namespace: dict = {}
    exec(compile(source, "<splinelab guard>", "exec"), namespace)
    restore = _replace_code(function, namespace["guard"].__code__)

    def undo():
        restore()
        function.__globals__.pop(key, None)

    return undo


@contextmanager
def _inversions(on_use: Callable[[str], None]):
    """While active, every way of inverting a matrix calls ``on_use(name)`` first.

    ``inv`` and ``pinv`` however they were imported (numpy's, scipy's, ``np.matrix.I``,
    ``matrix_power(A, -1)``), and solving with the identity as right-hand side.
    """
    undo = []
    for module_name, name, rhs in _INVERTING:
        module = sys.modules.get(module_name)
        target = _innermost(getattr(module, name, None)) if module else None
        if target is None:
            continue
        dotted = f"{module_name}.{name}"

        def check(args, kwargs, _dotted=dotted, _rhs=rhs):
            if _rhs is None:
                on_use(_dotted)
            elif _rhs == "power":
                power = args[1] if len(args) > 1 else kwargs.get("n", 0)
                if isinstance(power, int | np.integer) and power < 0:
                    on_use(f"{_dotted} with a negative power")
            else:
                b = args[_rhs] if len(args) > _rhs else kwargs.get("b")
                if b is not None and _is_identity(b):
                    on_use(f"{_dotted} with the identity (an inverse)")

        restore = _guard(target, check)
        if restore is not None:
            undo.append(restore)
    try:
        yield
    finally:
        for restore in reversed(undo):
            restore()


def _blocker(freevars: tuple[str, ...], name: str):
    """The body of a sealed function: it raises, whatever it is called with."""
    message = f"{name} {SEALED}"
    lines = ["def outer():", *(f"    {v} = None" for v in freevars)]
    lines += ["    def sealed(*args, **kwargs):"]
    if freevars:
        lines.append(f"        ({', '.join(freevars)},)")
    lines += [f"        raise RuntimeError({message!r})", "    return sealed"]
    namespace: dict = {}
    exec(compile("\n".join(lines), "<splinelab seal>", "exec"), namespace)
    return namespace["outer"]().__code__


def _library_functions():
    """Every function defined in splinelab (and the lecturer's package), methods too."""
    for module_name, module in list(sys.modules.items()):
        if module is None or module_name in _UNSEALED:
            continue
        if not (
            module_name in ("splinelab", "splinelab_course")
            or module_name.startswith(("splinelab.", "splinelab_course."))
        ):
            continue
        for value in list(vars(module).values()):
            if isinstance(value, type) and value.__module__ == module_name:
                for member in list(vars(value).values()):
                    if isinstance(member, staticmethod | classmethod):
                        member = member.__func__
                    if isinstance(member, property):
                        yield from (f for f in (member.fget, member.fset) if f is not None)
                    elif isinstance(member, types.FunctionType):
                        yield member
            else:
                function = _innermost(value) if callable(value) else None
                if function is not None and function.__module__ == module_name:
                    yield function


def _seal() -> None:
    """Make every splinelab function raise (in a child process only: it is never undone)."""
    for function in _library_functions():
        name = f"splinelab's {function.__qualname__}"
        with suppress(ValueError, TypeError):
            function.__code__ = _blocker(function.__code__.co_freevars, name)
    for name in ("scipy.linalg",):  # imported now, so that its inverses are guarded
        with suppress(ImportError):
            importlib.import_module(name)


#: Whether the student's function runs in a child process (Linux: fork is cheap and safe
#: there); elsewhere it runs in this process under :func:`_with_time_limit`.
FORK = hasattr(os, "fork") and sys.platform.startswith("linux")
#: The most a child may send back about one call, in bytes (a verdict quotes little of it).
_MESSAGE_LIMIT = 1 << 22


def _attempts(student, cases: Sequence[Case], forbid: Mapping[str, str], seal: bool = False):
    """The student's attempt at every case, the forbidden functions it used and its output.

    Each call may take :data:`TIME_LIMIT` seconds and all of them :data:`TOTAL_TIME_LIMIT`;
    a call that is stopped leaves the later cases without an attempt (``None``). With
    ``seal`` (a graded answer, in a child process) splinelab's own functions raise and
    so does every inverting call where ``forbid`` has :data:`INVERSE`.
    """
    if FORK:
        try:
            return _attempts_in_child(student, cases, forbid, seal)
        except OSError:  # no more processes allowed: this process will do
            pass
    if seal:
        raise RuntimeError("a graded answer runs in a child process; this platform has none")
    return _attempts_here(student, cases, forbid)


def _attempts_here(student, cases, forbid):
    attempts: list[_Attempt | None] = [None] * len(cases)
    used: list[str] = []
    start = time.perf_counter()
    for number, case in enumerate(cases):
        limit = min(TIME_LIMIT, TOTAL_TIME_LIMIT - (time.perf_counter() - start))
        if limit <= 0:
            attempts[number] = _Attempt(error="was not run: the check's time was up")
            break
        try:
            with _watching(forbid, used):
                attempts[number] = _with_time_limit(partial(_attempt, student, case), limit)
        except _TimeUp:
            attempts[number] = _Attempt(error=_too_slow(limit))
            break
        except KeyboardInterrupt:
            attempts[number] = _Attempt(error=_INTERRUPTED)
            break
    return attempts, used, ""


def _child(student, cases, forbid, pipe: int, seal: bool = False) -> None:
    """The child process: every case, each attempt sent as one line of JSON."""
    captured = io.StringIO()
    streams = sys.stdout, sys.stderr, sys.stdin
    sys.stdout = sys.stderr = captured
    sys.stdin = io.StringIO()
    try:
        _child_cases(student, cases, forbid, pipe, seal, captured)
    finally:
        sys.stdout, sys.stderr, sys.stdin = streams


def _child_cases(student, cases, forbid, pipe: int, seal: bool, captured: io.StringIO) -> None:
    used: list[str] = []
    if seal:
        _seal()
    with _watching(forbid, used, strict=seal):
        for number, case in enumerate(cases):
            attempt = _attempt(student, case)
            answer = attempt.answer
            if isinstance(answer, np.ndarray):
                answer = {"shape": list(answer.shape), "values": answer.ravel().tolist()}
            message = {
                "case": number,
                "answer": answer,
                "problem": attempt.problem,
                "error": attempt.error,
                "none": attempt.none,
                "used": list(used),
                "output": captured.getvalue()[-QUOTE * 10 :],
            }
            captured.seek(0)
            captured.truncate()
            data = (json.dumps(message) + "\n").encode()
            while data:
                data = data[os.write(pipe, data) :]


def _read_attempt(line: bytes, number: int, expected) -> tuple[_Attempt, list[str], str]:
    """The attempt a child sent, checked to hold plain data of the expected kinds only."""
    broken = _Attempt(error="sent back something the check cannot read (it wrote to its pipe?)")
    try:
        message = json.loads(line)
    except ValueError:
        return broken, [], ""
    if not isinstance(message, dict) or message.get("case") != number:
        return broken, [], ""
    used = message.get("used")
    output = message.get("output")
    if not (isinstance(used, list) and all(type(u) is str for u in used)):
        return broken, [], ""
    output = output if type(output) is str else ""
    texts = [message.get(key) for key in ("problem", "error")]
    if not all(text is None or type(text) is str for text in texts):
        return broken, used, output
    problem, error = texts
    answer = message.get("answer")
    if isinstance(answer, dict) and not isinstance(expected, str | bool):
        try:
            answer = np.array(answer["values"], dtype=float).reshape(answer["shape"])
        except (KeyError, TypeError, ValueError):
            return broken, used, output
    elif answer is not None and type(answer) is not type(expected):
        return broken, used, output
    return _Attempt(answer, problem, error, message.get("none") is True), used, output


def _keep_only(pipe: int) -> None:
    """In the child, close every file descriptor but ``pipe`` and point 0-2 at /dev/null.

    The student's code then reaches none of the parent's channels: a kernel's sockets, a
    test runner's pipes (a line written into xdist's channel hangs the whole run).
    """
    null = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        if fd != pipe:
            os.dup2(null, fd)
    limit = os.sysconf("SC_OPEN_MAX") if hasattr(os, "sysconf") else 4096
    limit = min(limit if limit > 0 else 4096, 65536)
    os.closerange(3, pipe)
    os.closerange(pipe + 1, limit)
    if null > 2 and null != pipe:
        with suppress(OSError):
            os.close(null)


def _attempts_in_child(student, cases, forbid, seal=False):
    """:func:`_attempts` in a forked child, killed when a call takes too long.

    A child can be stopped whatever the student's code does: ignore or cancel signals,
    catch every exception, run a long call into compiled code. It sends back plain data
    only (JSON), so nothing the student's code returned is ever touched here.
    """
    read, write = os.pipe()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "this process is multi-threaded" (a kernel is)
        pid = os.fork()
    if pid == 0:  # the child: never returns, never runs this process's exit handlers
        try:
            os.close(read)
            _keep_only(write)
            os.setpgid(0, 0)  # a group of its own: whatever it starts is stopped with it
            signal.signal(signal.SIGALRM, signal.SIG_DFL)
            signal.setitimer(signal.ITIMER_REAL, 0)
            _child(student, cases, forbid, write, seal)
        finally:
            os._exit(0)
    os.close(write)
    with suppress(OSError):  # set on both sides: the group exists before either goes on
        os.setpgid(pid, pid)
    attempts: list[_Attempt | None] = [None] * len(cases)
    used: list[str] = []
    outputs: list[str] = []
    buffer = b""
    start = case_start = time.perf_counter()
    number = 0
    try:
        while number < len(cases):
            now = time.perf_counter()
            limit = min(TIME_LIMIT, TOTAL_TIME_LIMIT - (case_start - start))
            if limit <= 0:
                attempts[number] = _Attempt(error="was not run: the check's time was up")
                break
            left = case_start + limit - now
            if b"\n" not in buffer:
                if left <= 0 or not select.select([read], [], [], left)[0]:
                    attempts[number] = _Attempt(error=_too_slow(limit))
                    break
                chunk = os.read(read, 1 << 16)
                if not chunk:  # the child is gone before it answered
                    attempts[number] = _Attempt(error=_ended(pid))
                    pid = 0
                    break
                buffer += chunk
                if len(buffer) > _MESSAGE_LIMIT:
                    attempts[number] = _Attempt(error="returned more than the check can read")
                    break
                continue
            line, buffer = buffer.split(b"\n", 1)
            attempts[number], used, output = _read_attempt(line, number, cases[number].expected)
            outputs.append(output)
            number += 1
            case_start = time.perf_counter()
    except KeyboardInterrupt:
        attempts[number] = _Attempt(error=_INTERRUPTED)
    finally:
        os.close(read)
        if pid:
            with suppress(ProcessLookupError, PermissionError):
                os.killpg(pid, signal.SIGKILL)
            with suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
            with suppress(ChildProcessError):
                os.waitpid(pid, 0)
    return attempts, used, "".join(outputs)


def _ended(pid: int) -> str:
    """What became of a child that closed its pipe before it answered."""
    try:
        _, status = os.waitpid(pid, 0)
    except ChildProcessError:
        status = 0
    if os.WIFSIGNALED(status):
        name = signal.Signals(os.WTERMSIG(status)).name
        return f"crashed the Python process it ran in ({name}): a fault in compiled code?"
    code = os.WEXITSTATUS(status) if os.WIFEXITED(status) else status
    return f"ended the Python process it ran in (exit status {code}; os._exit?)"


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


def _diagnose(attempts, failed: int, cases, mistakes, rtol, atol):
    """The typical mistake that explains the student's answers, if one does.

    A mistake must give the failed case's answer, and the answers of at least half of the
    other cases the student got wrong: one coincidence (t = 0 where two formulas agree, a
    cubic that starts at the origin) is not a diagnosis. Of several, the one that explains
    the most cases wins.
    """
    first = attempts[failed].answer
    own = cases[failed].tolerance(rtol, atol)  # an exact case tells exact mistakes apart
    candidates = [m for m in mistakes if _made(m, cases[failed], first, *own)]
    if not candidates:
        return None
    wrong = [
        (case, attempt.answer)
        for number, (case, attempt) in enumerate(zip(cases, attempts, strict=True))
        if number != failed
        and attempt is not None
        and attempt.answer is not None
        and not _matches(attempt.answer, case.expected, *case.tolerance(rtol, atol))
    ]
    best, best_score = None, -1
    for mistake in candidates:
        score = sum(_made(mistake, c, a, *c.tolerance(rtol, atol)) for c, a in wrong)
        if score * 2 >= len(wrong) and score > best_score:
            best, best_score = mistake, score
    return best


def _near(answer, expected) -> bool:
    """Whether ``answer`` is a near miss: off by at most 1e-3 of the expected values' size."""
    expected = np.asarray(expected, dtype=float)
    if answer.shape != expected.shape or answer.size == 0:
        return False
    if not (np.all(np.isfinite(answer)) and np.all(np.isfinite(expected))):
        return False
    scale = max(1.0, float(np.abs(expected).max()))
    return bool(np.abs(answer - expected).max() <= 1e-3 * scale)


def _difference(answer, expected, rtol: float, atol: float) -> str:
    """Where a near miss is first off, with just enough digits to see the difference.

    The first index outside the tolerance, not the largest difference: two differences
    of the same size may compare either way by a rounding that depends on the machine.
    """
    expected = np.asarray(expected, dtype=float)
    off = ~np.isclose(answer, expected, rtol=rtol, atol=atol)
    if not off.any():
        return ""
    index = tuple(int(i) for i in np.argwhere(off)[0]) if off.ndim else ()
    got, want = float(answer[index]), float(expected[index])
    scale = float(np.abs(expected).max())
    for digits in range(6, 17):
        shown = _number(got, digits, scale), _number(want, digits, scale)
        if shown[0] != shown[1]:
            break
    else:  # a last digit: the shortest forms that tell the two floats apart
        shown = repr(got), repr(want)
    where = f"first off at index {index}: " if index else ""
    return f" ({where}{shown[0]} vs {shown[1]}, a difference of {abs(got - want):.2g})"


def _returned(answer, expected, rtol: float, atol: float) -> str:
    """``returned …, expected …``, with digits enough to tell the two apart, and for a
    near miss where it is first off."""
    got, want = show(answer), show(expected)
    numbers = not isinstance(expected, str | bool)
    if numbers and got == want and np.ndim(expected) == 0:
        got, want = show(answer, 12), show(expected, 12)
        if got == want and np.ndim(answer) == 0:  # they differ in a last digit
            got, want = repr(float(answer)), repr(float(expected))
    text = f"returned {got}, expected {want}"
    same_shape = numbers and np.shape(answer) == np.shape(expected)
    if same_shape and (got == want or _near(answer, expected)):
        text += _difference(answer, expected, rtol, atol)
    return text


# -- the check ---------------------------------------------------------------------------------


def run_check(
    name: str,
    student,
    cases: Sequence[Case],
    mistakes: Sequence[Mistake] = (),
    *,
    signature: str,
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
    idea : str
        General advice when no typical mistake explains a wrong answer, shown at every
        wrong answer: what to look at, not the answer.
    formula : str
        The second tier, from the second wrong answer of this check on: the formula
        (none for an exercise whose formula would be the whole answer).
    rtol, atol : float
        The tolerance of ``numpy.allclose`` between answer and expected value.
    forbid : mapping of str to str, optional
        Functions the exercise asks not to use (``"numpy.linalg.inv"``) and what to say
        when the student's function calls one, even if the answer is right.
    """
    if not callable(student):
        return Verdict(
            False,
            f"✘ check_{name} needs your function itself, e.g. check_{name}({name}); "
            f"got a {_type_name(student)}",
        )
    argument_names = signature[signature.index("(") + 1 : signature.rindex(")")].split(", ")
    forbid = dict(forbid or {})
    attempts, used, output = _attempts(student, cases, forbid)
    if output:  # what the student's function printed (it ran in a child process)
        print(output, end="" if output.endswith("\n") else "\n")

    def fail(text: str, number: int, mistake: Mistake | None = None) -> Verdict:
        _passed.pop(name, None)
        _wrong_answers[name] += 1
        repeated = _wrong_answers[name] > 1
        lines = [text]
        advice = mistake.hint if mistake is not None else idea
        if advice:
            lines.append(f"  Hint: {advice}")
        more = (mistake.formula if mistake is not None else "") or formula
        if repeated and more and more != advice:
            lines.append(
                "  Formula: off in this graded course (the hint above is yours)."
                if graded()
                else f"  Formula: {more}"
            )
        tier = "formula" if repeated else "idea"
        return Verdict(False, "\n".join(lines), {"case": number, "tier": tier})

    for number, case in enumerate(cases, start=1):
        shown = ", ".join(
            f"{argument}={show(value)}"
            for argument, value in zip(argument_names, case.args, strict=False)
        )
        call = f"{name}({shown})"
        where = f" ({case.note})" if case.note else ""
        attempt = attempts[number - 1]
        if attempt is None:  # not run: an earlier call was stopped (never reached)
            attempt = _Attempt(error="was not run")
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
        own = case.tolerance(rtol, atol)
        if problem is None and _matches(answer, case.expected, *own):
            continue
        expected = case.expected
        if problem is None:
            mistake = _diagnose(attempts, number - 1, cases, mistakes, rtol, atol)
            if mistake is not None:
                message = f"✘ {call}{where} {_returned(answer, expected, *own)}."
                return fail(message, number, mistake)
        if problem is None and not isinstance(expected, str | bool):
            expected_shape = np.shape(expected)
            if answer.shape != expected_shape:
                problem = (
                    f"returned an array of shape {answer.shape}, expected shape "
                    f"{expected_shape}: {show(expected)}"
                )
        if problem is None:
            problem = _returned(answer, expected, *own)
        return fail(f"✘ {call}{where} {problem}.", number)
    if used:
        used = used[0]
        return fail(
            f"✘ {signature} gives the right numbers, but calls {used}.",
            len(cases),
            Mistake(None, forbid.get(used) or forbid.get(INVERSE, "")),
        )
    _wrong_answers.pop(name, None)
    try:
        _passed[name] = weakref.ref(student)
    except TypeError:  # a callable without weak references (a builtin): not remembered
        _passed.pop(name, None)
    return Verdict(
        True, f"✔ Correct: {signature} passed all {len(cases)} test cases (fixed and random)."
    )
