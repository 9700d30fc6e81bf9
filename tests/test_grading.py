"""The graded side of the exercises, in-process: hidden cases recorded in a sealed child
process, compared outside it, and every way around that refused.

(The whole nbgrader cycle, with the cheats as submissions, is test_classroom_nbgrader.py.)
"""

from __future__ import annotations

import json

import numpy as np
import pytest

pytest.importorskip("nbgrader", reason="the classroom extra is not installed")

import splinelab as sl
from splinelab.exercises import _checking, _grading
from splinelab_course import grading
from splinelab_course.references import linear, polynomial

SEED = 99


def _as_students(reference):
    """The reference, typed into a notebook: its module's source run in a fresh namespace
    (the lecturer's package itself is sealed in a graded run, like the rest of splinelab)."""
    import inspect
    import sys

    namespace: dict = {}
    module = sys.modules[reference.__module__]
    exec(compile(inspect.getsource(module), "<student's cell>", "exec"), namespace)
    return namespace[reference.__name__]


@pytest.fixture(scope="module")
def specs():
    names = ["lerp", "piecewise_linear", "cubic_weights", "classify_join", "partial_length"]
    return {name: grading.hidden_tests(name, SEED) for name in names}


def _grade(spec, function):
    data = _grading.answers(spec["name"], function, grading.record_inputs(spec))
    return grading.compare(spec, json.loads(json.dumps(data)))  # as the notebook stores it


def test_the_references_pass_and_a_wrong_answer_does_not(specs):
    assert _grade(specs["lerp"], _as_students(linear.lerp))[0]
    assert not _grade(specs["lerp"], linear.lerp)[0], "the lecturer's package is sealed"
    passed, text = _grade(specs["lerp"], lambda a, b, t: t * a + (1 - t) * b)
    assert not passed
    assert text.startswith("✘ lerp: hidden case 1 of 20: returned")


def test_a_case_that_must_be_exact_stays_exact_in_the_hidden_tests(specs):
    """The lerp's end and a = b cases carry a tolerance of 0 into the grader: the two printed
    forms, right to 1e-12 everywhere, still lose the case where each misses by a last digit."""
    spec = specs["lerp"]
    assert spec["tolerances"][0] == [0.0, 0.0]
    assert spec["tolerances"][-1] == [1e-12, 1e-12]
    passed, text = _grade(spec, lambda a, b, t: a + t * (b - a))
    assert not passed
    assert text.startswith("✘ lerp: hidden case 1 of 20: returned 0.9")  # 0.8999999999999999
    passed, text = _grade(spec, lambda a, b, t: (1 - t) * a + t * b)
    assert not passed
    assert text.startswith("✘ lerp: hidden case 3 of 20")  # a = b = 0.1, t = 0.2
    old = {key: value for key, value in spec.items() if key != "tolerances"}
    assert _grade(old, lambda a, b, t: (1 - t) * a + t * b)[0], "without them: the check's own"


def test_the_hidden_cases_are_the_courses_own(specs):
    other = grading.hidden_tests("lerp", SEED + 1)
    assert other["inputs"][:5] == specs["lerp"]["inputs"][:5], "the fixed cases stay"
    assert other["inputs"][5:] != specs["lerp"]["inputs"][5:], "the random ones are new"
    assert grading.hidden_tests("lerp", SEED) == specs["lerp"], "and the same for one seed"
    assert "expected" not in grading.record_inputs(specs["lerp"])


def test_an_answer_that_knows_only_the_visible_cases_fails(specs):
    from splinelab.exercises.linear import check_lerp

    seen = {}

    def memorised(a, b, t):  # the visible check's answers, learnt by heart
        key = (tuple(np.ravel(a)), tuple(np.ravel(b)), t)
        return seen.get(key, np.zeros(np.shape(a)))

    recorder = []
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(_checking, "FORK", False)
        check_lerp(lambda a, b, t: recorder.append((a, b, t)) or linear.lerp(a, b, t))
    for a, b, t in recorder:
        seen[(tuple(np.ravel(a)), tuple(np.ravel(b)), t)] = linear.lerp(a, b, t)
    assert check_lerp(memorised).passed
    assert not _grade(specs["lerp"], memorised)[0]


LIBRARY_CALLS = {
    "lerp": lambda a, b, t: sl.lerp(a, b, t),
    "piecewise_linear": lambda points, nodes, t: sl.PiecewiseLinear(points)(t / nodes[-1]),
    "cubic_weights": lambda t: sl.interpolate_polynomial(np.eye(4))(t),
    "partial_length": lambda segment, t: sl.arc_length(
        sl.BezierCurve(segment.control_points), 0, t
    ),
}


@pytest.mark.parametrize("name", ["lerp", "piecewise_linear", "partial_length"])
def test_an_answer_that_is_one_library_call_is_refused(specs, name):
    passed, text = _grade(specs[name], LIBRARY_CALLS[name])
    assert not passed
    assert "is splinelab's own, not available to a graded answer" in text


def _split_by_library(points, t):
    left, right = sl.BezierCurve(points).split(t)
    return np.array([left.control_points, right.control_points])


ISSUE_LIBRARY_CALLS = {  # the one-call answers that issue 21 saw get their points
    "not_a_knot_tangents": lambda points: sl.CubicSpline(points, "not-a-knot").tangents,
    "split_bezier": _split_by_library,
}


@pytest.mark.parametrize("name", ISSUE_LIBRARY_CALLS)
def test_the_one_call_answers_of_issue_21_pass_the_lesson_but_get_no_points(name):
    from splinelab import exercises as ex

    answer = ISSUE_LIBRARY_CALLS[name]
    visible = getattr(ex, f"check_{name}")(answer)
    spec = grading.hidden_tests(name, SEED)
    passed, text = _grade(spec, answer)
    assert not passed
    assert "not available to a graded answer" in text
    assert visible.passed, visible.message  # the lesson's check takes these for right answers


def test_the_checks_own_helpers_are_sealed_too(specs):
    from splinelab.exercises.bezier import _control_polygons

    passed, text = _grade(specs["lerp"], lambda a, b, t: _control_polygons(1)[0][0][0])
    assert not passed
    assert "splinelab's _control_polygons" in text


def test_a_segment_gives_the_points_and_velocity_only(specs):
    from splinelab_course.references.applications import partial_length

    assert _grade(specs["partial_length"], _as_students(partial_length))[0]
    curve = sl.BezierCurve(np.random.default_rng(1).normal(size=(4, 2)))
    segment = _grading.decode(_grading.encode(curve))
    t = np.linspace(0, 1, 7)
    np.testing.assert_allclose(segment(t), curve(t), atol=1e-12)
    np.testing.assert_allclose(segment.derivative(0.3), curve.derivative(0.3), atol=1e-12)
    assert not hasattr(segment, "arc_length")
    with pytest.raises(ValueError, match="4 finite 2-D points"):
        _grading.Segment([[0, 0], [1, 1]])


def _inverse(t, how):
    A = np.vander(np.arange(4) / 3, increasing=True)
    return t ** np.arange(4) @ how(A)


INVERSES = {
    "np.linalg.inv": lambda A: np.linalg.inv(A),
    "from numpy.linalg import inv": lambda A: __import__("numpy.linalg").linalg.inv(A),
    "np.linalg.pinv": lambda A: np.linalg.pinv(A),
    "matrix_power -1": lambda A: np.linalg.matrix_power(A, -1),
    "np.matrix(A).I": lambda A: np.asarray(np.matrix(A).I),
    "solve(A, I)": lambda A: np.linalg.solve(A, np.eye(4)),
    "lstsq(A, I)": lambda A: np.linalg.lstsq(A, np.eye(4))[0],
    "scipy.linalg.inv": lambda A: __import__("scipy.linalg").linalg.inv(A),
    "scipy lu_solve(I)": lambda A: __import__("scipy.linalg").linalg.lu_solve(
        __import__("scipy.linalg").linalg.lu_factor(A), np.eye(4)
    ),
}


@pytest.mark.parametrize("how", INVERSES, ids=list(INVERSES))
def test_never_invert_catches_every_way_to_invert(specs, how):
    spec = specs["cubic_weights"]
    assert spec["no_inverse"]
    passed, text = _grade(spec, lambda t: _inverse(t, INVERSES[how]))
    assert not passed, how
    assert "never invert" in text
    assert _grade(spec, _as_students(polynomial.cubic_weights))[0], "solving is fine"


def test_a_str_subclass_is_no_right_text(specs):
    class Always(str):
        def __eq__(self, other):
            return True

        __hash__ = str.__hash__

    assert not _grade(specs["classify_join"], lambda left, right: Always("C7"))[0]


@pytest.mark.parametrize(
    "recorded",
    [
        None,
        {},
        {"answers": "all right"},
        {"answers": [{"shape": [2], "values": [0.0, 0.0]}]},  # too few
        {"answers": [{"shape": [2], "values": ["1", "2"]}] * 10},
        {"answers": [{"shape": [-1], "values": [1.0]}] * 10},
        {"answers": [{"shape": [3], "values": [1.0]}] * 10},
        {"answers": [{"value": True}] * 10},
    ],
)
def test_recorded_answers_are_read_with_no_trust(specs, recorded):
    passed, _ = grading.compare(specs["lerp"], recorded)
    assert not passed


def test_the_preprocessor_replaces_the_cells_outputs_with_its_verdict(tmp_path, specs):
    import nbformat

    grading.write_expected(tmp_path, "01_linear", [specs["lerp"]])
    assert (tmp_path / "01_linear.json").stat().st_mode & 0o077 == 0
    right = _grading.answers(
        "lerp", _as_students(linear.lerp), grading.record_inputs(specs["lerp"])
    )
    cells = []
    for outputs in (
        [{"output_type": "display_data", "data": {_grading.MIME: right}, "metadata": {}}],
        [],  # nothing recorded: the cell did not run to the end
        [{"output_type": "display_data", "data": {_grading.MIME: right}, "metadata": {}}] * 2,
    ):
        cell = nbformat.v4.new_code_cell("...", outputs=[nbformat.from_dict(o) for o in outputs])
        cell.metadata["nbgrader"] = {"grade": True, "grade_id": "check_lerp", "points": 1}
        cells.append(cell)
    notebook = nbformat.v4.new_notebook(cells=cells)
    step = grading.CompareAnswers(grading_directory=str(tmp_path))
    notebook, _ = step.preprocess(notebook, {"nbgrader": {"assignment": "01_linear"}})
    kinds = [[o.output_type for o in c.outputs] for c in notebook.cells]
    assert kinds == [["stream"], ["error"], ["error"]]
    assert "all 20 hidden cases right" in notebook.cells[0].outputs[0].text
    with pytest.raises(FileNotFoundError, match="no expected values for 02_polynomial"):
        step.preprocess(notebook, {"nbgrader": {"assignment": "02_polynomial"}})


def test_bad_grading_input_is_a_clear_error():
    with pytest.raises(ValueError, match="seed: expected a whole number"):
        grading.hidden_tests("lerp", -1)
    with pytest.raises(ValueError, match="name must be the name of an exercise"):
        grading.hidden_tests("lepr", 1)
    with pytest.raises(ValueError, match="inputs: kind must be one of"):
        _grading.answers("lerp", linear.lerp, '{"kind": "words", "cases": []}')
    with pytest.raises(TypeError, match="must be data"):
        _grading.encode(object())
    data = _grading.answers("lerp", "not a function", '{"kind": "numbers", "cases": [[1]]}')
    assert data["answers"] == [{"error": "lerp is not a function"}]


def test_the_sandbox_kernelspec_runs_the_launcher_as_the_account(tmp_path):
    from splinelab_course import sandbox

    folder = sandbox.write_kernelspec(tmp_path, "grader-7", "/opt/students/bin/python")
    spec = json.loads((folder / "kernel.json").read_text())
    assert spec["argv"][1:5] == ["-m", "splinelab_course.sandbox", "--user", "grader-7"]
    assert spec["argv"][-3:] == ["/opt/students/bin/python", "-f", "{connection_file}"][-3:]
    assert spec["env"] == {"SPLINELAB_GRADED": "1"}
    with pytest.raises(ValueError, match="user: expected an account name"):
        sandbox.kernel_command("root; rm -rf /")
    assert sandbox.main(["--user", "no-such-account-here", "-f", "x"]) == 2
