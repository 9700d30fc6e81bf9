"""The self-checking exercises: right answers pass, the machinery survives anything a
student's function does, and the catalogue finds every exercise with its reference.

(The catalogue of typical wrong answers and their hints is in test_exercise_mistakes.py.)"""

import contextlib
import json
import os
import re
import threading
import time
from pathlib import Path

import nbformat
import numpy as np
import pytest

from splinelab import exercises as ex
from splinelab.exercises import _checking
from splinelab.exercises._checking import reset_hints
from splinelab_course.references.introduction import inscribed_length
from splinelab_course.references.linear import lerp
from splinelab_course.references.polynomial import cubic_weights, three_plus_one

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(autouse=True)
def _fresh_hints():
    reset_hints()
    yield
    reset_hints()


# -- every exercise of the catalogue, with its reference solution ------------------------
# (course/splinelab_course/references holds them; the tests below try each check with them and
# with the ways a student's function fails)

REFERENCE = {exercise.check: exercise.solution for exercise in ex.catalogue()}


@pytest.mark.parametrize("check", REFERENCE, ids=lambda c: c.__name__)
def test_unfinished_stub_is_told_to_return(check):
    def stub(*args): ...  # the exercise cell as the student first sees it

    verdict = check(stub)
    assert not verdict.passed
    assert "returned None" in verdict.message
    assert "\n" not in verdict.message  # one line, no traceback


@pytest.mark.parametrize("check", REFERENCE, ids=lambda c: c.__name__)
def test_student_error_is_one_line_with_its_type(check):
    def broken(*args):
        raise KeyError("oops")

    verdict = check(broken)
    assert not verdict.passed
    first, *rest = verdict.message.splitlines()
    assert "raised KeyError: 'oops'" in first
    assert len(rest) == 1
    assert rest[0].strip().startswith("Hint:")
    assert "Traceback" not in verdict.message


@pytest.mark.parametrize("check", REFERENCE, ids=lambda c: c.__name__)
def test_not_a_function(check):
    verdict = check(42)
    assert not verdict.passed
    assert "needs your function itself" in verdict.message


def test_verdict_renders_as_text_and_html():
    good, bad = ex.check_lerp(lerp), ex.check_lerp(lambda a, b, t: a)
    assert repr(good) == good.message
    assert bool(good) is True
    assert bool(bad) is False
    assert "#1b7837" in good._repr_html_()
    assert "#b2182b" in bad._repr_html_()
    assert "&lt;" in ex.Verdict(False, "<b>")._repr_html_()  # escaped


def test_long_arrays_are_summarised_in_verdicts():
    from splinelab.exercises._checking import Case, run_check

    samples = np.arange(100.0).reshape(50, 2)
    verdict = run_check("f", lambda p: p.sum(), [Case((samples,), 0.0)], signature="f(samples)")
    assert "<array of shape (50, 2)>" in verdict.message
    assert len(verdict.message) < 400


# -- the catalogue and the reference solutions -----------------------------------------------


def test_the_catalogue_holds_every_check_in_lesson_order():
    exercises = ex.catalogue()
    checks = [name for name in ex.__all__ if name.startswith("check_")]
    assert sorted(e.check.__name__ for e in exercises) == sorted(checks)
    lessons = [e.lesson for e in exercises]
    assert lessons == sorted(lessons)
    for exercise in exercises:
        assert exercise.check.__name__ == f"check_{exercise.name}"
        assert exercise.solution.__name__ == exercise.name
        assert exercise.points >= 1
        assert (ROOT / "lessons" / f"{exercise.lesson}.ipynb").exists()


@pytest.mark.parametrize("exercise", ex.catalogue(), ids=lambda e: e.name)
def test_every_reference_solution_passes_its_check(exercise):
    verdict = exercise.check(exercise.solution)
    assert verdict.passed, verdict.message
    assert verdict.message.startswith("✔ Correct")


@pytest.mark.parametrize("exercise", ex.catalogue(), ids=lambda e: e.name)
def test_every_exercise_is_a_stub_and_a_check_cell_in_its_lesson(exercise):
    """The pattern the graded assignments are made from: ``def name(`` then its check."""
    cells = nbformat.read(ROOT / "lessons" / f"{exercise.lesson}.ipynb", as_version=4).cells
    stubs = [
        i
        for i, c in enumerate(cells)
        if c.cell_type == "code" and re.match(rf"def {exercise.name}\(", c.source)
    ]
    assert len(stubs) == 1, exercise.name
    (i,) = stubs
    assert "# your code here" in cells[i].source
    assert cells[i + 1].source.strip() == f"ex.check_{exercise.name}({exercise.name})"


def check_orphan(student):  # a check whose exercise has no reference solution
    return ex.check_lerp(student)


def test_a_check_without_a_reference_is_a_clear_error(monkeypatch):
    from splinelab.exercises import _catalogue, linear

    monkeypatch.setattr(linear, "check_orphan", check_orphan, raising=False)
    monkeypatch.setattr(linear, "__all__", [*linear.__all__, "check_orphan"])
    _catalogue._catalogue.cache_clear()
    try:
        with pytest.raises(LookupError, match=r"check_orphan has no reference solution: define "):
            ex.catalogue()
    finally:
        monkeypatch.undo()
        _catalogue._catalogue.cache_clear()
    assert len(ex.catalogue()) == len(REFERENCE)


NEW_LESSON = """\
LESSON = "07_extra"
__all__ = ["check_double"]

from splinelab.exercises._checking import Case, run_check


def check_double(student):
    cases = [Case((x,), 2.0 * x) for x in (1.0, 2.5)]
    return run_check("double", student, cases, signature="double(x)", idea="twice x")
"""


def test_a_new_lessons_check_module_is_found_without_a_list(tmp_path, monkeypatch):
    """A new lesson is one new module with ``LESSON``: no registry is edited."""
    from splinelab.exercises import _catalogue

    (tmp_path / "zz_extra.py").write_text(NEW_LESSON)
    monkeypatch.setattr(ex, "__path__", [*ex.__path__, str(tmp_path)])
    _catalogue.check_modules.cache_clear()
    _catalogue._catalogue.cache_clear()
    try:
        exercise = ex.catalogue()[-1]
        assert (exercise.name, exercise.lesson, exercise.solution) == ("double", "07_extra", None)
        assert exercise.check(lambda x: x + x).passed
        with pytest.raises(LookupError, match="not installed here"):
            ex.solution_source("double")
    finally:
        monkeypatch.undo()
        _catalogue.check_modules.cache_clear()
        _catalogue._catalogue.cache_clear()
    assert len(ex.catalogue()) == len(REFERENCE)


def test_the_students_package_holds_no_reference_solution():
    import importlib.util

    assert importlib.util.find_spec("splinelab.exercises.solutions") is None
    assert not (ROOT / "splinelab" / "exercises" / "solutions").exists()
    for exercise in ex.catalogue():  # each reference is the lecturer's, in one place
        assert exercise.solution.__module__ == f"splinelab_course.references.{exercise.module}"


def test_the_quiz_and_its_questions_do_not_import_each_other():
    import ast

    def imported(module):
        tree = ast.parse((ROOT / "splinelab" / "exercises" / f"{module}.py").read_text())
        return {
            node.module
            for node in ast.walk(tree)
            if isinstance(node, ast.ImportFrom) and node.module
        }

    assert "quiz" not in imported("questions")
    assert "questions" in imported("quiz")


def test_in_a_graded_course_no_solution_and_no_formula_is_shown(monkeypatch, capsys):
    monkeypatch.setenv("SPLINELAB_GRADED", "1")
    ex.solution("lerp")
    assert "off in this graded course" in capsys.readouterr().out
    with pytest.raises(LookupError, match="off in this graded course"):
        ex.solution_source("lerp")
    wrong = lambda a, b, t: a + t * b
    ex.check_lerp(wrong)
    second = ex.check_lerp(wrong).message
    assert "Formula: off in this graded course" in second
    assert "(1 - t)" not in second
    monkeypatch.setenv("SPLINELAB_GRADED", "0")
    assert "Formula: lerp(a, b, t) = a + t·(b - a) for t < 1/2" in ex.check_lerp(wrong).message


def test_without_the_lecturers_package_solution_says_where_they_are(monkeypatch, capsys):
    from splinelab.exercises import _catalogue

    monkeypatch.setattr(_catalogue, "REFERENCES", "no_such_package.references")
    _catalogue._catalogue.cache_clear()
    try:
        ex.solution("lerp")
        assert "not installed here" in capsys.readouterr().out
        assert "splinelab-course" in _catalogue._NOT_INSTALLED
    finally:
        monkeypatch.undo()
        _catalogue._catalogue.cache_clear()


def test_solution_shows_the_source_and_runs_nothing(capsys):
    source = ex.solution_source("lerp")
    assert source.startswith("def lerp(a, b, t):")
    assert "return b - (1 - t) * (b - a)" in source
    namespace = {"lerp": "mine"}
    exec("from splinelab import exercises as ex\nex.solution('lerp')", namespace)
    assert namespace["lerp"] == "mine", "nothing is defined in the caller's namespace"
    assert "def lerp(a, b, t):" in capsys.readouterr().out  # plain Python prints it
    shown = ex._catalogue.Solution(ex._catalogue._find("lerp"))
    markdown = shown._repr_markdown_()
    assert "```python\ndef lerp(a, b, t):" in markdown
    assert "not run" in markdown
    assert ex.solution_source(lerp) == source  # the student's own function names it too
    assert ex.solution_source("check_lerp") == source


def test_an_unknown_solution_name_says_what_was_meant():
    with pytest.raises(ValueError, match=r"got 'lepr'; did you mean 'lerp'\?"):
        ex.solution("lepr")
    with pytest.raises(TypeError, match="name must be the exercise's name as a string"):
        ex.solution(3)


def test_solution_displays_a_code_block_in_ipython():
    from IPython.core.interactiveshell import InteractiveShell

    shell = InteractiveShell.instance()
    try:
        shown = []
        shell.display_pub.publish = lambda data, **kwargs: shown.append(data)
        shell.run_cell("from splinelab import exercises as ex\nlerp = 'mine'\nex.solution('lerp')")
        assert shell.user_ns["lerp"] == "mine"
        assert any("```python" in d.get("text/markdown", "") for d in shown), shown
    finally:
        InteractiveShell.clear_instance()


def test_no_lesson_runs_or_shows_a_solution():
    for path in sorted((ROOT / "lessons").glob("[0-9][0-9]_*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            tags = cell.metadata.get("tags", [])
            assert "solution" not in tags, path.name
            assert "lecture-notes" not in tags, path.name
            if cell.cell_type == "code":
                assert "ex.solution" not in cell.source, path.name
                assert "solutions" not in cell.source, path.name


# -- ready(): later cells use the student's own function ---------------------------------------


def test_ready_once_this_very_function_passed(capsys):
    def lerp(a, b, t):  # the student's
        return a + t * (b - a) if t < 0.5 else b - (1 - t) * (b - a)

    assert not ex.ready(lerp)
    assert "This cell uses your lerp: once ex.check_lerp(lerp) says Correct" in (
        capsys.readouterr().out
    )
    assert ex.check_lerp(lerp).passed
    assert ex.ready(lerp)
    assert capsys.readouterr().out == ""

    def lerp(a, b, t):  # redefined, not checked again
        return a

    assert not ex.ready(lerp)
    ex.check_lerp(lerp)
    assert not ex.ready(lerp)


# -- a check never breaks ----------------------------------------------------------------------


def _verdict_lines(verdict) -> list[str]:
    assert not verdict.passed
    assert "Traceback" not in verdict.message
    lines = verdict.message.splitlines()
    assert len(lines) <= 3, verdict.message
    assert all(len(line) <= 400 for line in lines), verdict.message
    return lines


def test_a_function_that_never_returns_is_stopped(monkeypatch):
    monkeypatch.setattr(_checking, "TIME_LIMIT", 0.5)

    def lerp(a, b, t):
        while True:
            pass

    start = time.perf_counter()
    first = _verdict_lines(ex.check_lerp(lerp))[0]
    assert time.perf_counter() - start < 3
    assert "did not return within 0.5 seconds and was stopped" in first


def test_a_timer_of_someone_else_survives_the_check():
    import signal

    signal.setitimer(signal.ITIMER_REAL, 100.0)
    try:
        assert ex.check_lerp(lerp).passed
        remaining, _ = signal.getitimer(signal.ITIMER_REAL)
        assert 90 < remaining <= 100
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def test_outside_the_main_thread_a_function_that_never_returns_is_abandoned(monkeypatch):
    monkeypatch.setattr(_checking, "TIME_LIMIT", 0.5)
    stop = threading.Event()

    def lerp(a, b, t):
        while not stop.is_set():
            time.sleep(0.01)

    verdicts = []
    worker = threading.Thread(target=lambda: verdicts.append(ex.check_lerp(lerp)))
    start = time.perf_counter()
    worker.start()
    worker.join(10)
    stop.set()
    assert time.perf_counter() - start < 5
    assert "did not return within 0.5 seconds" in _verdict_lines(verdicts[0])[0]


def test_a_slow_function_is_stopped_for_good_within_the_total_limit(monkeypatch):
    monkeypatch.setattr(_checking, "TIME_LIMIT", 0.3)
    monkeypatch.setattr(_checking, "TOTAL_TIME_LIMIT", 1.0)

    def lerp(a, b, t):  # right, but slow: 0.2 s a call
        time.sleep(0.2)
        return a + t * b  # and wrong, so the diagnosis calls it again

    start = time.perf_counter()
    _verdict_lines(ex.check_lerp(lerp))
    assert time.perf_counter() - start < 2.5


class Unreadable:
    def __array__(self, *args, **kwargs):
        raise RuntimeError("no numbers here " + "x" * 3000)


def _raise(error):
    def function(*args):
        raise error

    return function


@pytest.mark.parametrize(
    ("student", "words"),
    [
        (_raise(SystemExit(3)), "raised SystemExit: 3"),
        (_raise(KeyboardInterrupt()), "was interrupted"),
        (_raise(OverflowError("math range error")), "raised OverflowError: math range error"),
        (_raise(RecursionError("maximum recursion depth exceeded")), "raised RecursionError"),
        (_raise(ValueError("v" * 5000 + "\nsecond line")), "raised ValueError: vvv"),
        (lambda a, b, t: 10**400, "too large for a float"),
        (lambda a, b, t: Unreadable(), "numpy cannot read (RuntimeError: no numbers here"),
        (lambda a, b, t: "0.5", "returned the string '0.5', expected numbers"),
        (lambda a, b, t: ["1", "2"], "returned text"),
        (lambda a, b, t: (1 - t) * a + t * b + 0j, "complex numbers"),
        (lambda a, b, t: complex(1, 0), "complex numbers"),
        (lambda a, b, t: True, "returned True/False"),
        (lambda a, b, t: np.array([True, False]), "returned True/False"),
        (lambda a, b, t: [1.0, None], "with None among the numbers"),
        (lambda a, b, t: {"x": 1}, "expected numbers"),
        (lambda a, b, t: np.datetime64("2026-01-01"), "dates or times"),
    ],
    ids=lambda value: value if isinstance(value, str) else "",
)
def test_any_failure_of_the_students_function_is_a_short_verdict(student, words):
    first = _verdict_lines(ex.check_lerp(student))[0]
    assert words in first, first


def test_the_students_line_that_raised_is_quoted():
    def lerp(a, b, t):
        points = [a, b]
        return points[2]

    first = _verdict_lines(ex.check_lerp(lerp))[0]
    assert "raised IndexError: list index out of range (line " in first
    assert "`return points[2]`" in first


def test_warnings_of_the_students_code_stay_off_the_screen(recwarn):
    verdict = ex.check_lerp(lambda a, b, t: np.float64(1e308) * 10 + a)
    _verdict_lines(verdict)
    assert len(recwarn) == 0


def test_a_near_miss_shows_enough_digits_to_see_the_difference():
    verdict = ex.check_inscribed_length(lambda r, m: inscribed_length(r, m) * (1 + 1e-7))
    first = _verdict_lines(verdict)[0]
    got, want = re.search(r"returned (\S+), expected (\S+?)[ .]", first).groups()
    assert got != want, first
    shown = re.search(r"\((\S+) vs (\S+), a difference of (\S+)\)", first)
    assert shown, first
    square = 4 * np.sqrt(2)  # the first case: the square in the unit circle
    assert float(shown.group(1)) == pytest.approx(square * (1 + 1e-7), rel=1e-7)
    assert float(shown.group(2)) == pytest.approx(square, rel=1e-7)
    assert float(shown.group(3)) == pytest.approx(square * 1e-7, rel=0.05)
    off = np.zeros((4, 2))
    off[1, 1] = 1e-6
    row = _verdict_lines(ex.check_three_plus_one(lambda p, v, s: three_plus_one(p, v, s) + off))[0]
    assert "(first off at index (1, 1): " in row, row
    assert "a difference of 1e-06)" in row, row


@pytest.mark.parametrize("noise", [0.0, -0.0, 2e-17, -3e-17, 4.4e-16])
def test_a_verdict_reads_the_same_whatever_rounding_the_machine_left(noise):
    """One CPU's BLAS leaves -0 or 2e-17 where another's leaves 0: the verdict is the same."""
    from splinelab.exercises._checking import Case, run_check

    clean = np.array([[0.0, 0.0], [3.0, 3.0], [0.0, 0.0], [0.0, 0.0]])
    noisy = clean.copy()
    noisy[2] = noise
    noisy[1, 0] += noise * 3

    def check(expected):
        case = Case((np.arange(4.0),), expected)
        return run_check(
            "f",
            lambda p: clean + 1e-6 * (np.arange(8.0).reshape(4, 2) == 3),
            [case],
            signature="f(p)",
        ).message

    assert check(noisy) == check(clean)
    assert "first off at index (1, 1): 3.000001 vs 3" in check(noisy)
    assert _checking.show(noisy) == "[[0, 0], [3, 3], [0, 0], [0, 0]]"


def test_right_numbers_through_a_forbidden_function_are_told_so():
    def cubic_weights(t):
        return t ** np.arange(4) @ np.linalg.inv(np.vander(np.arange(4) / 3, increasing=True))

    lines = _verdict_lines(ex.check_cubic_weights(cubic_weights))
    assert "gives the right numbers, but calls numpy.linalg.inv" in lines[0]
    assert "solve, never invert" in lines[1]
    assert np.linalg.inv.__name__ == "inv", "the spy is gone after the check"


def test_a_check_with_an_idea_and_no_formula_shows_the_idea_at_every_tier():
    """A check whose formula would be the whole answer gives its idea, never a formula."""
    from splinelab.exercises._checking import Case, Mistake, run_check

    cases = [Case((2.0,), 4.0), Case((3.0,), 6.0)]
    mistakes = [Mistake(lambda x: x + 2, "you added 2")]

    def check(student):
        return run_check("double", student, cases, mistakes, signature="double(x)", idea="x + x")

    assert check(lambda x: 2 * x).passed
    for _ in range(2):
        verdict = check(lambda x: x + 2)  # right for 2, wrong for 3: the mistake is named
        assert "Hint: you added 2" in verdict.message
    assert check(lambda x: x * x).message.endswith("Hint: x + x")
    assert "Formula" not in check(lambda x: x * x).message


KERNEL_NOTEBOOK = [
    "from splinelab import exercises as ex\nfrom splinelab.exercises import _checking\n"
    "_checking.TIME_LIMIT = 1.0",
    "def lerp(a, b, t):\n    while True:\n        pass",
    "ex.check_lerp(lerp)",
    "import threading; threading.current_thread() is threading.main_thread()",
]


def test_in_a_jupyter_kernel_an_endless_loop_is_stopped(tmp_path):
    """The kernel runs cells in its main thread, so the interval timer stops a plain loop."""
    from nbclient import NotebookClient

    notebook = nbformat.v4.new_notebook(
        cells=[nbformat.v4.new_code_cell(source) for source in KERNEL_NOTEBOOK]
    )
    env = {"IPYTHONDIR": str(tmp_path / "ipython"), "MPLCONFIGDIR": str(tmp_path / "mpl")}
    old = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    try:
        NotebookClient(notebook, timeout=60, kernel_name="python3").execute()
    finally:
        for key, value in old.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value
    verdict = notebook.cells[2].outputs[0]["data"]["text/plain"]
    assert "did not return within 1 seconds and was stopped" in verdict
    assert json.loads(notebook.cells[3].outputs[0]["data"]["text/plain"].lower()) is True


# -- a check that cannot be hung, fooled or broken -----------------------------------------


def _bare_except_loop(a, b, t):
    while True:
        try:
            while True:
                pass
        except BaseException:  # swallows the check's time-up exception, and anything else
            pass


def _ignores_the_alarm(a, b, t):
    import signal

    signal.signal(signal.SIGALRM, signal.SIG_IGN)
    signal.setitimer(signal.ITIMER_REAL, 0)
    while True:
        pass


def _long_call_in_c(a, b, t):
    return sum(range(10**11))  # one call into C: no Python code runs until it returns


class _MessageLoops(Exception):
    def __str__(self):
        while True:
            pass


class _MessageRaises(Exception):
    def __str__(self):
        raise RuntimeError("no message for you")


def _raises(error_class):
    def lerp(a, b, t):
        raise error_class()

    return lerp


@pytest.mark.parametrize(
    "student",
    [_bare_except_loop, _ignores_the_alarm, _long_call_in_c, _raises(_MessageLoops)],
    ids=["bare-except", "ignores-SIGALRM", "long-C-call", "__str__-loops"],
)
def test_what_no_signal_stops_is_stopped_at_the_limit(monkeypatch, student):
    monkeypatch.setattr(_checking, "TIME_LIMIT", 0.5)
    start = time.perf_counter()
    first = _verdict_lines(ex.check_lerp(student))[0]
    assert time.perf_counter() - start < 1.5
    assert "did not return within 0.5 seconds and was stopped" in first
    assert ex.check_lerp(lerp).passed, "the check still works after it"


def test_an_error_whose_message_raises_is_named_not_raised():
    first = _verdict_lines(ex.check_lerp(_raises(_MessageRaises)))[0]
    assert "raised _MessageRaises (its message could not be shown)" in first


def test_a_function_that_ends_or_crashes_the_process_gets_a_verdict():
    import ctypes

    first = _verdict_lines(ex.check_lerp(lambda a, b, t: os._exit(3)))[0]
    assert "ended the Python process it ran in (exit status 3" in first
    first = _verdict_lines(ex.check_lerp(lambda a, b, t: ctypes.string_at(0)))[0]
    assert "crashed the Python process it ran in (SIGSEGV)" in first
    assert ex.check_lerp(lerp).passed


def test_what_the_students_function_prints_is_shown(capsys):
    def lerp(a, b, t):
        print("t is", t)
        return a + t * (b - a) if t < 0.5 else b - (1 - t) * (b - a)

    assert ex.check_lerp(lerp).passed
    assert "t is 0.25" in capsys.readouterr().out


class _AlwaysEqual(str):
    def __eq__(self, other):
        return True

    __hash__ = str.__hash__

    def __str__(self):
        return "C1"


class _EqualArray(np.ndarray):
    def __eq__(self, other):
        return np.ones(np.shape(other), bool)


@pytest.mark.parametrize(
    ("check", "student"),
    [
        (ex.check_classify_join, lambda left, right: _AlwaysEqual("whatever")),
        (ex.check_lerp, lambda a, b, t: np.zeros(2).view(_EqualArray)),
    ],
    ids=["str-subclass", "ndarray-subclass"],
)
def test_no_eq_or_str_of_an_answer_is_trusted(check, student):
    assert not check(student).passed


def test_a_forged_line_on_the_checks_pipe_does_not_read_as_an_answer():
    import fcntl

    def lerp(a, b, t):
        for name in os.listdir("/proc/self/fd"):  # the pipes this process may write to
            fd = int(name)
            with contextlib.suppress(OSError):
                if (
                    fd > 2
                    and os.readlink(f"/proc/self/fd/{fd}").startswith("pipe:")
                    and (fcntl.fcntl(fd, fcntl.F_GETFL) & os.O_ACCMODE == os.O_WRONLY)
                ):
                    os.write(fd, b'{"case": 99}\n')
        return a + t * (b - a) if t < 0.5 else b - (1 - t) * (b - a)

    if not (_checking.FORK and os.path.isdir("/proc/self/fd")):
        pytest.skip("the check runs in a child process on Linux only")
    verdict = ex.check_lerp(lerp)
    assert not verdict.passed
    assert "sent back something the check cannot read" in verdict.message


def test_without_fork_the_thread_fallback_still_stops_a_loop(monkeypatch):
    monkeypatch.setattr(_checking, "FORK", False)
    monkeypatch.setattr(_checking, "TIME_LIMIT", 0.5)

    def lerp(a, b, t):
        while True:
            pass

    assert "did not return within 0.5 seconds" in _verdict_lines(ex.check_lerp(lerp))[0]
    assert ex.check_lerp(_raises(_MessageRaises)).message.startswith("✘")
    assert ex.check_lerp(globals()["lerp"]).passed


def test_the_child_process_is_gone_after_a_check(monkeypatch):
    monkeypatch.setattr(_checking, "TIME_LIMIT", 0.3)
    before = set(os.listdir("/proc")) if os.path.isdir("/proc") else set()

    def lerp(a, b, t):
        import subprocess

        subprocess.Popen(["sleep", "30"])  # a grandchild, in the child's process group
        while True:
            pass

    ex.check_lerp(lerp)
    time.sleep(0.2)
    if before:
        sleepers = []
        for pid in set(os.listdir("/proc")) - before:
            try:
                cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
            except OSError:
                continue
            if cmdline.startswith(b"sleep\x0030"):
                sleepers.append(pid)
        assert not sleepers, "the grandchild was stopped with the child"


@pytest.mark.parametrize(
    ("check", "student"),
    [
        (ex.check_classify_join, lambda left, right: _AlwaysEqual("C0")),
    ],
    ids=["str-eq"],
)
def test_the_wrong_answers_that_used_to_pass_fail(check, student):
    assert not check(student).passed


# -- the child's side, run here: what it sends back, how the library is sealed --------------


def test_the_child_sends_one_line_of_plain_data_per_case():
    from splinelab.exercises._checking import Case

    def student(x):
        print("working on", x)
        if x == 2:
            raise ValueError("two")
        return "text" if x == 3 else [x, x]

    cases = [Case((1,), np.zeros(2)), Case((2,), np.zeros(2)), Case((3,), np.zeros(2))]
    read, write = os.pipe()
    try:
        _checking._child(student, cases, {}, write)
        os.close(write)
        lines = os.read(read, 1 << 16).decode().splitlines()
    finally:
        os.close(read)
    messages = [json.loads(line) for line in lines]
    assert messages[0]["answer"] == {"shape": [2], "values": [1.0, 1.0]}
    assert messages[0]["output"] == "working on 1\n"
    assert messages[1]["error"].startswith("raised ValueError: two")
    assert "text" in messages[2]["problem"]
    attempt, used, output = _checking._read_attempt(lines[0].encode(), 0, 0.0)
    assert attempt.answer.tolist() == [1.0, 1.0]
    assert (used, output) == ([], "working on 1\n")
    for broken in (b"not json", b'{"case": 5}', b'{"case": 0, "used": "x"}'):
        assert "cannot read" in _checking._read_attempt(broken, 0, 0.0)[0].error
    forged = b'{"case": 0, "used": [], "answer": {"shape": [2], "values": [1, 1]}}'
    assert "cannot read" in _checking._read_attempt(forged, 0, "C1")[0].error


def test_a_sealed_function_raises_whatever_it_is_given():
    def outer():
        captured = 3

        def inner(x):
            return x + captured

        return inner

    inner = outer()
    code = _checking._blocker(inner.__code__.co_freevars, "splinelab's inner")
    original = inner.__code__
    inner.__code__ = code
    try:
        with pytest.raises(RuntimeError, match="splinelab's inner is splinelab's own"):
            inner(1)
    finally:
        inner.__code__ = original
    assert inner(1) == 4
    names = {f.__qualname__ for f in _checking._library_functions()}
    assert {"BezierCurve.split", "check_lerp", "_control_polygons"} <= names
    assert "run_check" not in names, "the check's own machinery stays callable"


def test_without_fork_every_inverse_is_still_seen(monkeypatch):
    import scipy.linalg

    monkeypatch.setattr(_checking, "FORK", False)
    a = np.vander(np.arange(4) / 3, increasing=True)
    for invert in (
        lambda m: scipy.linalg.inv(m),
        lambda m: np.linalg.matrix_power(m, -1),
        lambda m: np.linalg.solve(m, np.eye(4)),
    ):
        verdict = ex.check_cubic_weights(lambda t, invert=invert: t ** np.arange(4) @ invert(a))
        assert "gives the right numbers, but calls" in verdict.message
    assert ex.check_cubic_weights(cubic_weights).passed
    assert np.linalg.inv._implementation.__code__.co_name == "inv", "the guards are gone"
    with pytest.raises(RuntimeError, match="has none"):
        _checking._attempts(lerp, [], {}, seal=True)


def test_an_answer_cell_that_never_ends_is_stopped_and_skipped(capsys):
    from splinelab.exercises import _grading

    namespace = {}
    assert _grading.run_answer("def f(x):\n    return 2 * x", namespace, 2.0)
    assert namespace["f"](3) == 6
    start = time.perf_counter()
    assert not _grading.run_answer("while True:\n    pass\ndef g(): ...", namespace, 0.5)
    assert time.perf_counter() - start < 2
    assert "g" not in namespace
    assert "did not finish within" in capsys.readouterr().err
