"""The hidden tests of the graded assignments: made when the course is built, compared here.

When the course is built, :func:`hidden_tests` runs each exercise's check with its random
cases drawn afresh from the course's own seed (the fixed cases stay), keeps the inputs and
computes the expected values with the lecturer's reference solution (and makes sure the
check agrees with it). The inputs go into the assignment's hidden test cell; the expected
values go into ``grading/<assignment>.json`` in the course folder, never into a notebook.

When nbgrader autogrades, :class:`CompareAnswers` (a preprocessor that runs right after
the notebook has been executed, in nbgrader's process, not in the student's kernel) reads
the answers each hidden test recorded (``splinelab.exercises._grading.record``), compares
them with the expected values and replaces the cell's outputs with its verdict: nothing
else decides whether the exercise's points are given.
"""

from __future__ import annotations

import copy
import importlib
import json
from contextlib import contextmanager
from pathlib import Path

import numpy as np
from nbformat.v4 import new_output
from nbgrader.preprocessors import NbGraderPreprocessor
from traitlets import Float, Unicode

from splinelab.exercises import _checking, catalogue
from splinelab.exercises._checking import INVERSE, _as_answer, _matches, show
from splinelab.exercises._grading import MIME, decode, encode

__all__ = [
    "CompareAnswers",
    "GuardAnswers",
    "compare",
    "hidden_tests",
    "record_inputs",
    "write_expected",
]


class _Captured(Exception):
    """Carries a check's ``run_check`` arguments out of the check."""


@contextmanager
def _reseeded(seed: int):
    """``numpy.random.default_rng(s)`` gives the course's own stream for each seed ``s``."""
    original = np.random.default_rng

    def default_rng(entropy=None):
        return original([seed, 0 if entropy is None else int(entropy)])

    np.random.default_rng = default_rng
    try:
        yield
    finally:
        np.random.default_rng = original


def _captured(exercise, seed: int):
    module = importlib.import_module(exercise.check.__module__)

    def run_check(name, student, cases, mistakes=(), **options):
        raise _Captured(name, list(cases), options)

    original = module.run_check
    module.run_check = run_check
    try:
        with _reseeded(seed):
            exercise.check(None)
    except _Captured as captured:
        return captured.args
    finally:
        module.run_check = original
    raise LookupError(f"check_{exercise.name} did not call run_check")


def _kind(expected) -> str:
    if isinstance(expected, str):
        return "text"
    if isinstance(expected, bool):
        return "truth"
    return "numbers"


def _plain(answer):
    if isinstance(answer, np.ndarray):
        return {"shape": list(answer.shape), "values": answer.ravel().tolist()}
    return {"value": answer}


def hidden_tests(name: str, seed: int) -> dict:
    """The hidden cases of exercise ``name``: inputs, expected values and tolerances.

    Raises ValueError where the lecturer's reference and the check disagree on a case.
    """
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed: expected a whole number >= 0, got {seed!r}")
    exercises = {e.name: e for e in catalogue()}
    if name not in exercises:
        raise ValueError(f"name must be the name of an exercise, got {name!r}")
    exercise = exercises[name]
    if exercise.solution is None:
        raise LookupError(f"no reference solution of {name!r} (splinelab_course.references)")
    _, cases, options = _captured(exercise, seed)
    rtol, atol = options.get("rtol", 1e-9), options.get("atol", 1e-9)
    inputs, expected = [], []
    for number, case in enumerate(cases, start=1):
        encoded = [encode(a) for a in case.args]
        with _checking._quiet():  # on what the student's function will be given
            value = exercise.solution(*(decode(a) for a in copy.deepcopy(encoded)))
        answer, problem = _as_answer(value, case.expected)
        if problem is not None or not _matches(answer, case.expected, *case.tolerance(rtol, atol)):
            raise ValueError(
                f"{name}: the reference and check_{name} disagree on case {number}: "
                f"{problem or f'{show(answer)} vs {show(case.expected)}'}"
            )
        inputs.append(encoded)
        expected.append(_plain(_checking._plain(answer)))
    return {
        "name": name,
        "kind": _kind(cases[0].expected),
        "no_inverse": INVERSE in (options.get("forbid") or {}),
        "rtol": rtol,
        "atol": atol,
        "inputs": inputs,
        "expected": expected,
        "tolerances": [list(case.tolerance(rtol, atol)) for case in cases],
        "points": exercise.points,
    }


def record_inputs(spec: dict) -> str:
    """The JSON the hidden test cell passes to ``record``: inputs only."""
    keep = {"kind": spec["kind"], "no_inverse": spec["no_inverse"], "cases": spec["inputs"]}
    return json.dumps(keep, separators=(",", ":"))


def write_expected(directory: Path, assignment: str, specs: list[dict]) -> Path:
    """Write the expected values of one assignment's hidden tests (lecturer's eyes only)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    target = directory / f"{assignment}.json"
    target.write_text(json.dumps({spec["name"]: spec for spec in specs}))
    target.chmod(0o600)
    return target


def _answer(data, kind: str):
    """A recorded answer, read with no trust: ``None`` where it is not what it must be."""
    if not isinstance(data, dict):
        return None
    if kind == "numbers":
        shape, values = data.get("shape"), data.get("values")
        if not (isinstance(shape, list) and all(type(n) is int and n >= 0 for n in shape)):
            return None
        if not (isinstance(values, list) and all(type(v) in (int, float) for v in values)):
            return None
        if int(np.prod(shape)) != len(values):
            return None
        return np.array(values, dtype=float).reshape(shape)
    value = data.get("value")
    wanted = str if kind == "text" else bool
    return value if type(value) is wanted else None


def compare(spec: dict, recorded) -> tuple[bool, str]:
    """Whether the recorded answers of one exercise are all right, and the verdict's text."""
    name, kind = spec["name"], spec["kind"]
    expected = spec["expected"]
    answers = recorded.get("answers") if isinstance(recorded, dict) else None
    if not isinstance(answers, list) or len(answers) != len(expected):
        return False, f"✘ {name}: no answers were recorded (did the cell run to the end?)"
    tolerances = spec.get("tolerances") or [(spec["rtol"], spec["atol"])] * len(expected)
    for number, (data, want) in enumerate(zip(answers, expected, strict=True), start=1):
        where = f"✘ {name}: hidden case {number} of {len(expected)}"
        if isinstance(data, dict) and type(data.get("error")) is str:
            return False, f"{where}: your function {data['error'][:300]}"
        answer = _answer(data, kind)
        right = _answer(want, kind)
        if answer is None:
            return False, f"{where}: the answer could not be read"
        if not _matches(answer, right, *tolerances[number - 1]):
            return False, f"{where}: returned {show(answer)}, expected {show(right)}"
    return True, f"✔ {name}: all {len(expected)} hidden cases right"


_STASH = "splinelab_answer"


class GuardAnswers(NbGraderPreprocessor):
    """Before execution, each answer cell runs through ``_grading.run_answer``.

    An answer cell whose own code never finishes (even ignoring signals) is then skipped
    after ``run_answer``'s limit instead of hanging the kernel, which would cost the whole
    submission. The student's source is kept in the cell's metadata and put back by
    :class:`CompareAnswers`, so the feedback shows what the student wrote.
    """

    seconds = Float(
        10.0, help="Seconds an answer cell's own code may run (below Execute.timeout)"
    ).tag(config=True)

    def preprocess(self, nb, resources):
        for cell in nb.cells:
            meta = cell.metadata.get("nbgrader", {})
            if cell.cell_type != "code" or not meta.get("solution") or meta.get("grade"):
                continue
            cell.metadata[_STASH] = cell.source
            cell.source = (
                "__import__('splinelab.exercises._grading', fromlist=['run_answer'])"
                f".run_answer({cell.source!r}, globals(), {self.seconds!r});"
            )
        return nb, resources


class CompareAnswers(NbGraderPreprocessor):
    """After execution, grade each hidden test by its recorded answers, nothing else.

    Runs in nbgrader's process. Each graded cell ``check_<name>`` of an exercise with
    expected values keeps one output, its verdict: a stream when every answer is right,
    an error (nbgrader's "no points") otherwise. The student's kernel never sees the
    expected values, so it cannot make a wrong answer right.
    """

    grading_directory = Unicode(
        "grading", help="The folder of <assignment>.json with the expected values"
    ).tag(config=True)

    def preprocess(self, nb, resources):
        assignment = resources["nbgrader"]["assignment"]
        path = Path(self.grading_directory) / f"{assignment}.json"
        if not path.is_file():
            raise FileNotFoundError(f"no expected values for {assignment}: {path} is missing")
        specs = json.loads(path.read_text())
        for cell in nb.cells:
            if _STASH in cell.metadata:  # the student's own source, for the feedback
                cell.source = cell.metadata.pop(_STASH)
            meta = cell.metadata.get("nbgrader", {})
            grade_id = meta.get("grade_id", "")
            if not (meta.get("grade") and grade_id.startswith("check_")):
                continue
            spec = specs.get(grade_id.removeprefix("check_"))
            if spec is None or cell.cell_type != "code":
                continue
            recorded = [
                output.get("data", {}).get(MIME)
                for output in cell.get("outputs", [])
                if output.get("output_type") in ("display_data", "execute_result")
                and MIME in output.get("data", {})
            ]
            if len(recorded) == 1:
                passed, text = compare(spec, recorded[0])
                feedback = recorded[0].get("feedback") if isinstance(recorded[0], dict) else None
                if not passed and type(feedback) is str and feedback.startswith("✘"):
                    text += f"\nThe lesson's check says:\n{feedback[:600]}"
            else:
                passed, text = (
                    False,
                    f"✘ {spec['name']}: expected one recorded answer set, found {len(recorded)}",
                )
            cell.outputs = [
                new_output("stream", name="stdout", text=text + "\n")
                if passed
                else new_output("error", ename="WrongAnswer", evalue=text, traceback=[text])
            ]
        return nb, resources
