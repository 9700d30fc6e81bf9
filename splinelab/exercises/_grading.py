"""What a graded assignment's hidden test runs in the student's kernel: record, not judge.

The hidden test of an exercise calls :func:`record` with the student's function and the
inputs of its hidden cases (no expected value is ever in the notebook or the kernel). The
function runs in a child process with the check's time limits, splinelab's own functions
sealed (an answer that is one library call raises) and every inverting call refused where
the exercise says so; what it returned goes into the cell's output as plain data. The
grader (``splinelab_course.grading.CompareAnswers``, outside the kernel) compares those
answers with the expected values it computed when the course was built, so nothing the
student's code does in the kernel (patch a module, walk the stack, replace ``ex.check_*``
or this very function) can change a grade: it can only emit answers, which must be right.
"""

from __future__ import annotations

import io
import json
import sys
from contextlib import suppress

import numpy as np

from . import _checking
from ._checking import INVERSE, Case, _attempts

__all__ = ["MIME", "Segment", "answers", "decode", "encode", "record", "run_answer"]

#: The output's media type that carries a hidden test's answers to the grader.
MIME = "application/vnd.splinelab.answers+json"
_KINDS = {"text": "", "truth": False, "numbers": 0.0}


class Segment:
    """A cubic segment of a hidden case, as plain data: ``segment(t)``, ``derivative(t)``.

    The exercises that take a curve segment (lesson 05) get this in a graded run instead
    of splinelab's curve, whose functions are sealed there: it evaluates the segment and
    its velocity (what the exercise asks you to build on) and offers nothing else, no
    arc length. ``control_points`` are its four Bézier points.
    """

    def __init__(self, control_points):
        points = np.array(control_points, dtype=float)
        if points.shape != (4, 2) or not np.all(np.isfinite(points)):
            raise ValueError(
                f"control_points must be 4 finite 2-D points, got shape {points.shape}"
            )
        self.control_points = points
        self.degree, self.dimension = 3, 2

    @staticmethod
    def _weights(t, derivative: bool):
        t = np.asarray(t, dtype=float)
        s = 1.0 - t
        if derivative:
            return 3.0 * np.stack([-(s**2), s**2 - 2 * s * t, 2 * s * t - t**2, t**2], -1)
        return np.stack([s**3, 3 * s**2 * t, 3 * s * t**2, t**3], -1)

    def __call__(self, t):
        """The point(s) at ``t``: shape ``(2,)`` for a number, ``(len(t), 2)`` for an array."""
        return self._weights(t, False) @ self.control_points

    def derivative(self, t):
        """The velocity ``c′(t)``, shaped as ``segment(t)``."""
        return self._weights(t, True) @ self.control_points

    def __repr__(self) -> str:
        return "Segment(degree=3, dimension=2)"


def _as_segment(value):
    """The four Bézier points of one of splinelab's cubic segments, or ``None``."""
    points = getattr(value, "control_points", None)
    if points is None and all(hasattr(value, n) for n in ("p0", "p1", "m0", "m1")):
        p0, p1, m0, m1 = (np.asarray(getattr(value, n), float) for n in ("p0", "p1", "m0", "m1"))
        points = np.array([p0, p0 + m0 / 3, p1 - m1 / 3, p1])
    if points is None or np.shape(points) != (4, 2):
        return None
    return np.asarray(points, float)


def encode(value):
    """An argument of a case as JSON data (arrays, numbers, strings, lists, tuples and
    cubic segments, which :func:`decode` makes a :class:`Segment`)."""
    if isinstance(value, Segment):
        return {"segment": value.control_points.tolist()}
    if isinstance(value, np.ndarray):
        return {"array": value.tolist(), "dtype": value.dtype.str}
    if isinstance(value, tuple):
        return {"tuple": [encode(v) for v in value]}
    if isinstance(value, list):
        return {"list": [encode(v) for v in value]}
    if isinstance(value, bool | int | float | str) or value is None:
        return value
    if isinstance(value, np.generic):
        return encode(value.item())
    segment = _as_segment(value)
    if segment is not None:
        return {"segment": segment.tolist()}
    raise TypeError(f"a hidden case's argument must be data, got {type(value).__name__}")


def decode(data):
    """The argument :func:`encode` wrote."""
    if isinstance(data, dict):
        if "array" in data:
            return np.array(data["array"], dtype=np.dtype(data["dtype"]))
        if "tuple" in data:
            return tuple(decode(v) for v in data["tuple"])
        if "list" in data:
            return [decode(v) for v in data["list"]]
        if "segment" in data:
            return Segment(data["segment"])
        raise ValueError(f"not an encoded argument: {sorted(data)}")
    return data


def record(name: str, function, inputs: str, check=None) -> None:
    """Output what :func:`answers` gives for the grader (and never pass by itself)."""
    from IPython.display import display

    data = answers(name, function, inputs, check)
    display({MIME: data, "text/plain": f"{name}: answers recorded for grading"}, raw=True)
    # the grader replaces this cell's outputs with its verdict; without it (a course
    # whose config lost CompareAnswers) the cell must not read as passed
    raise _NotGradedHere(f"{name}: the grader compares these answers (CompareAnswers)")


class _NotGradedHere(Exception):
    """A recorded hidden test is graded by the grader, never by the cell itself."""


def answers(name: str, function, inputs: str, check=None) -> dict:
    """Run ``function`` on the hidden cases ``inputs`` (JSON); its answers as plain data.

    Parameters
    ----------
    name : str
        The exercise's name.
    function : callable
        The student's function.
    inputs : str
        JSON: ``{"kind": "numbers" | "text" | "truth", "no_inverse": bool,
        "cases": [[argument, ...], ...]}`` with arguments as :func:`encode` writes them.
    check : callable, optional
        The exercise's visible check: its verdict goes along as feedback (it is not the
        grade: a wrong answer's feedback then has the lesson's diagnosis).
    """
    spec = json.loads(inputs)
    if spec.get("kind") not in _KINDS:
        raise ValueError(f"inputs: kind must be one of {sorted(_KINDS)}, got {spec.get('kind')!r}")
    expected = _KINDS[spec["kind"]]
    cases = [Case(tuple(decode(a) for a in args), expected) for args in spec["cases"]]
    found: list[dict] = []
    if callable(function):
        forbid = {INVERSE: "solve, never invert"} if spec.get("no_inverse") else {}
        attempts, used, _ = _attempts(function, cases, forbid, seal=True)
        for attempt in attempts:
            if attempt is None:
                found.append({"error": "was not run"})
            elif attempt.error is not None or attempt.problem is not None:
                found.append({"error": attempt.error or attempt.problem})
            elif attempt.none:
                found.append({"error": "returned None"})
            elif isinstance(attempt.answer, np.ndarray) and not np.all(np.isfinite(attempt.answer)):
                found.append({"error": "returned a value that is not finite (nan or inf)"})
            elif isinstance(attempt.answer, np.ndarray):
                answer = attempt.answer
                found.append({"shape": list(answer.shape), "values": answer.ravel().tolist()})
            else:
                found.append({"value": attempt.answer})
        if used:
            found = [{"error": f"calls {used[0]}: the rule is solve, never invert"}] * len(cases)
    else:
        found = [{"error": f"{name} is not a function"}] * len(cases)
    data = {"exercise": name, "answers": found}
    if check is not None:
        try:
            data["feedback"] = str(check(function).message)[:600]
        except Exception as error:  # feedback only: it never stops the recording
            data["feedback"] = f"(the check could not run: {type(error).__name__})"
    return data


#: Seconds an answer cell's own top-level code may run when graded.
CELL_LIMIT = 10.0


def run_answer(source: str, namespace: dict, seconds: float = CELL_LIMIT) -> bool:
    """Run an answer cell's code when graded, unless it would not finish in ``seconds``.

    The code runs first in a forked child process, which is killed at the limit (an
    endless loop that ignores signals included); only if it finished there does it run
    here, in ``namespace``. An answer cell that never ends then costs its exercise only:
    its function stays undefined, and the rest of the notebook is graded. Returns whether
    the code ran here. Where there is no fork it just runs.
    """
    code = source
    try:
        from IPython import get_ipython

        shell = get_ipython()
        if shell is not None:
            code = shell.transform_cell(source)  # magics, as the cell would have them
    except ImportError:
        pass
    if _checking.FORK:
        import os
        import signal
        import time

        pid = os.fork()
        if pid == 0:  # the dry run: its output and effects are thrown away
            try:
                os.setpgid(0, 0)
                sys.stdout = sys.stderr = io.StringIO()
                exec(compile(code, "<answer cell>", "exec"), namespace)
            finally:
                os._exit(0)
        deadline = time.monotonic() + seconds
        finished = False
        try:
            while time.monotonic() < deadline:
                if os.waitpid(pid, os.WNOHANG)[0]:
                    finished = True
                    break
                time.sleep(0.02)
        finally:
            if not finished:  # the limit, or an interrupt: the child goes either way
                for kill in (os.killpg, os.kill):
                    with suppress(OSError):
                        kill(pid, signal.SIGKILL)
                with suppress(ChildProcessError):
                    os.waitpid(pid, 0)
        if not finished:
            print(
                f"This cell did not finish within {seconds:.0f} seconds and was stopped; it "
                "was not run, so the exercises that need it get no points.",
                file=sys.stderr,
            )
            return False
    exec(compile(code, "<answer cell>", "exec"), namespace)
    return True
