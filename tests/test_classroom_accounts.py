"""The classroom hub with real accounts: the whole nbgrader cycle, through the hub.

Two students and a lecturer are accounts of this machine (made here with useradd, their
passwords set with chpasswd, removed afterwards); they log in through PAM, the hub's
configuration for real accounts (classroom/jupyterhub_config.py without the demo mode).
The exchange and the students' nbgrader configuration are made by `python -m
splinelab.classroom hub-setup`; the course folder (lesson 01) is built by the lecturer,
whose formgrader is a service of the hub and grades each submission as splinelab-grader
through the lecturer's sudo rule (classroom/README.md, step 4). Then, as in a course: the
lecturer generates and releases the assignment in the formgrader; each student fetches it
in their own server (which runs as them), answers (one the reference, one with a wrong
exercise) and submits; the lecturer collects, autogrades, generates and releases the
feedback; each student fetches their feedback; the lecturer exports the grades. Every
step is a request to the hub, as JupyterLab's Assignments tab and the formgrader make it;
only the export (no page for it) is the lecturer's command line. Everything listens on
127.0.0.1.

Creating accounts needs root: CI runs as root; elsewhere the test is skipped (under CI=1
it fails instead). Without sudo (outside CI) the lecturer grades as themself.
"""

from __future__ import annotations

import csv
import json
import os
import pwd
import secrets
import shutil
import stat
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlsplit

import pytest

pytest.importorskip("jupyterhub", reason="the classroom extra is not installed")
pytest.importorskip("nbgrader", reason="the classroom extra is not installed")

import nbformat
import requests
from classroom_hub import GRADER, ROOT, Hub, Student, ensure_proxy, free_port, make_grading_account

from splinelab.classroom import __main__ as cli
from splinelab.classroom import lesson_exercises, nbgrader_config, reference_solution
from splinelab.classroom.hub import (
    EXCHANGE_MODE,
    check_exchange,
    make_exchange,
    write_students_config,
)

LESSON = ROOT / "lessons" / "01_linear.ipynb"
NAME = "01_linear"
NOTEBOOK = f"{NAME}_exercises.ipynb"
COURSE_ID = "splines-101"
TIMEOUT = 5  # seconds a cell may run when grading

WRONG_VELOCITY = """\
import os
import pwd

print("graded as", pwd.getpwuid(os.getuid()).pw_name)


def velocity_jump(points, i):
    return points[i + 1] - 2 * points[i] + points[i - 1]  # the factor N - 1 forgotten"""


#: the students' Python, which their servers run: one every account can run (this one may
#: be under /root), with splinelab and the classroom extra; .ci/run makes it
STUDENT_PYTHON = os.environ.get("SPLINELAB_STUDENT_PYTHON", sys.executable)


def _run(command: list[str], **kwargs) -> subprocess.CompletedProcess:
    """A command that must succeed, with a deadline."""
    result = subprocess.run(
        command, capture_output=True, text=True, timeout=kwargs.pop("timeout", 120), **kwargs
    )
    assert result.returncode == 0, f"{' '.join(command)}: {result.stderr[-2000:]}"
    return result


def _need_root() -> None:
    if os.geteuid() == 0:
        return
    reason = "creating the students' and the lecturer's accounts needs root (CI runs as root)"
    if os.environ.get("CI"):
        pytest.fail(f"under CI: {reason}")
    pytest.skip(reason)


@dataclass
class Classroom:
    base: Path
    hub: Hub
    course: Path
    exchange: Path
    students_config: Path
    lecturer: str
    students: list[str]
    passwords: dict[str, str]
    python: str  # the lecturer's
    grader: str | None  # the account that runs the submissions (None: the lecturer)
    results: dict = field(default_factory=dict)

    def home(self, name: str) -> Path:
        return Path(pwd.getpwnam(name).pw_dir)

    def as_user(self, name: str, code: str) -> str:
        """Run Python ``code`` as the account ``name``; what it printed."""
        return _run(["runuser", "-u", name, "--", STUDENT_PYTHON, "-c", code], cwd="/").stdout


def _make_accounts(base: Path, tag: str) -> tuple[str, list[str], dict[str, str], list[str]]:
    students_group, lecturers_group = f"sl{tag}students", f"sl{tag}lecturers"
    groups = [students_group, lecturers_group]
    for group in groups:
        _run(["groupadd", group])
    lecturer, students = f"sl{tag}lec", [f"sl{tag}ana", f"sl{tag}ben"]
    passwords = {}
    homes = base / "homes"
    homes.mkdir(mode=0o755)
    for name, group in [(lecturer, lecturers_group)] + [(s, students_group) for s in students]:
        home = homes / name
        _run(["useradd", "--create-home", "--home-dir", str(home), "--groups", group, name])
        home.chmod(0o700)  # nobody else's
        passwords[name] = secrets.token_urlsafe(12)
    lines = "".join(f"{name}:{password}\n" for name, password in passwords.items())
    _run(["chpasswd"], input=lines)
    runs = subprocess.run(
        ["runuser", "-u", students[0], "--", STUDENT_PYTHON, "-c", "import jupyterhub, nbgrader"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd="/",
    )
    if runs.returncode != 0:
        pytest.fail(
            f"a student's account cannot run {STUDENT_PYTHON} with jupyterhub and nbgrader "
            f"({runs.stderr.strip()[-300:]}): set SPLINELAB_STUDENT_PYTHON to a Python with "
            "splinelab's classroom extra that every account can run (.ci/run makes one)"
        )
    return lecturer, students, passwords, groups


def _lecturer_python(base: Path, lecturer: str) -> str:
    """The lecturer's Python: this one with a private copy of splinelab and the lecturer's
    package first on its path (this clone may be where other accounts cannot read)."""
    own = base / "lecturer"
    lib = own / "lib"
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copytree(ROOT / "splinelab", lib / "splinelab", ignore=ignore)
    shutil.copytree(ROOT / "course" / "splinelab_course", lib / "splinelab_course", ignore=ignore)
    python = own / "python"
    python.write_text(
        "#!/bin/sh\n"
        f"PATH={Path(STUDENT_PYTHON).parent}:$PATH\n"
        f"PYTHONPATH={lib}${{PYTHONPATH:+:$PYTHONPATH}}\n"
        f'export PATH PYTHONPATH\nexec {STUDENT_PYTHON} "$@"\n'
    )
    python.chmod(0o700)
    account = pwd.getpwnam(lecturer)
    for path in [own, *own.rglob("*")]:
        os.chown(path, account.pw_uid, account.pw_gid, follow_symlinks=False)
    own.chmod(0o700)  # the references are the lecturer's alone
    return str(python)


def _sandbox(lecturer: str, sudoers: Path) -> str | None:
    """The grading account, and the lecturer's sudo rule for it (README, step 4): the
    formgrader runs as the lecturer and starts every grading kernel as that account.
    Without sudo (outside CI) the course is graded as the lecturer: None."""
    if shutil.which("sudo") is None:
        if os.environ.get("CI"):
            pytest.fail("under CI: grading as splinelab-grader needs sudo (.ci/run installs it)")
        return None
    make_grading_account()
    sudoers.write_text(f"{lecturer} ALL=({GRADER}) NOPASSWD: ALL\n")
    sudoers.chmod(0o440)
    _run(["visudo", "-cf", str(sudoers)])
    _run(["runuser", "-u", GRADER, "--", STUDENT_PYTHON, "-c", "import numpy"], cwd="/")
    return GRADER


def _build_course_as(
    lecturer: str, python: str, course: Path, exchange: Path, grader: str | None
) -> None:
    """build-course as the lecturer, with the lecturer's Python (README, step 4)."""
    account = pwd.getpwnam(lecturer)
    lesson = Path(python).parent / LESSON.name  # a copy the lecturer can read
    shutil.copy(LESSON, lesson)
    course.mkdir()
    for path in (lesson, course):
        os.chown(path, account.pw_uid, account.pw_gid)
    command = [
        *("runuser", "-u", lecturer, "--", python, "-m", "splinelab.classroom", "build-course"),
        *(str(course), str(lesson), "--course-id", COURSE_ID, "--timeout", str(TIMEOUT)),
        *("--exchange", str(exchange), "--grading-account", grader or "none"),
        *("--grading-python", STUDENT_PYTHON),
    ]
    _run(command, cwd=course, timeout=300)


def _end_processes_of(accounts: list[str]) -> None:
    """Kill what still runs as these accounts (by process id), so userdel can remove them."""
    import psutil

    uids = set()
    for name in accounts:
        try:
            uids.add(pwd.getpwnam(name).pw_uid)
        except KeyError:
            continue
    left = [
        p for p in psutil.process_iter(["uids"]) if p.info["uids"] and p.info["uids"].real in uids
    ]
    for process in left:
        try:
            process.kill()
        except psutil.Error:
            continue
    psutil.wait_procs(left, timeout=10)


@pytest.fixture(scope="module")
def classroom():
    _need_root()
    tag = secrets.token_hex(3)
    base = Path(tempfile.mkdtemp(prefix="splinelab-accounts-"))
    base.chmod(0o755)  # the students' servers must reach the exchange and their homes
    lecturer, students, groups = None, [], []
    hub = None
    sudoers = Path("/etc/sudoers.d") / f"splinelab-test-{tag}"
    try:
        lecturer, students, passwords, groups = _make_accounts(base, tag)
        exchange, students_config = (
            base / "srv" / "exchange",
            base / "etc" / "splinelab" / "students",
        )
        assert (
            cli.main(
                [
                    "hub-setup",
                    "--course-id",
                    COURSE_ID,
                    "--exchange",
                    str(exchange),
                    "--config-dir",
                    str(students_config),
                ]
            )
            == 0
        )
        course = base / "course"
        python = _lecturer_python(base, lecturer)
        grader = _sandbox(lecturer, sudoers)
        _build_course_as(lecturer, python, course, exchange, grader)
        hub = Hub(
            base / "hub",
            demo=False,
            SPLINELAB_HUB_PYTHON=STUDENT_PYTHON,
            SPLINELAB_HUB_STUDENTS_GROUP=groups[0],
            SPLINELAB_HUB_LECTURERS_GROUP=groups[1],
            SPLINELAB_HUB_EXCHANGE=str(exchange),
            SPLINELAB_HUB_STUDENTS_CONFIG=str(students_config),
            SPLINELAB_HUB_COURSE=str(course),
            SPLINELAB_HUB_LECTURER=lecturer,
            SPLINELAB_HUB_LECTURER_PYTHON=python,
            SPLINELAB_HUB_FORMGRADER_URL=f"http://127.0.0.1:{free_port()}",
        )
        hub.start()
        yield Classroom(
            base,
            hub,
            course,
            exchange,
            students_config,
            lecturer,
            students,
            passwords,
            python,
            grader,
        )
    finally:
        if hub is not None:
            hub.stop()
        accounts = [name for name in [lecturer, *students] if name]
        _end_processes_of(accounts)  # the accounts were made here: all theirs are ours
        for name in accounts:
            if name:
                subprocess.run(
                    ["userdel", "--force", "--remove", name], capture_output=True, timeout=60
                )
        for group in groups:
            subprocess.run(["groupdel", group], capture_output=True, timeout=60)
        sudoers.unlink(missing_ok=True)
        shutil.rmtree(base, ignore_errors=True)


def _formgrader(session: requests.Session, hub: Hub, path: str) -> dict:
    """One of the formgrader's actions, as its page calls it; its answer (it must say
    success)."""
    response = session.post(
        f"{hub.url}/services/formgrader/formgrader/api/{path}",
        headers={"X-XSRFToken": session.cookies.get("_xsrf", path="/services/formgrader/") or ""},
        timeout=300,
    )
    response.raise_for_status()
    answer = response.json()
    assert answer.get("success", True), (
        f"formgrader {path}: {answer.get('log', '')[-3000:]}\n{answer.get('error', answer)}\n"
        f"the hub's log: {hub.log.read_text()[-4000:]}"
    )
    return answer


def _assignments(student: Student, action: str, course: dict[str, str]) -> list[dict]:
    """An action of the Assignments tab in the student's server (fetch, submit,
    fetch_feedback); the assignments it lists afterwards."""
    answer = student.api("POST", f"assignments/{action}", data=course).json()
    assert answer["success"], f"{student.name}: {action} failed: {answer['value'][-2000:]}"
    return answer["value"]


def _answers(name: str, lesson) -> dict[str, str]:
    reference = {e.name: reference_solution(e.name, lesson) for e in lesson_exercises(lesson)}
    if name.endswith("ben"):  # the second student gets one exercise wrong
        reference["velocity_jump"] = WRONG_VELOCITY
    return reference


def _open_formgrader(session: requests.Session, hub: Hub) -> requests.Response:
    """The formgrader's page, as a browser opens it: through the hub's OAuth."""
    return session.get(f"{hub.url}/services/formgrader/formgrader", timeout=120)


@pytest.fixture(scope="module")
def cycle(classroom):
    """release → fetch → submit → collect → autograde → feedback → fetch_feedback → export."""
    room, hub = classroom, classroom.hub
    results = room.results
    started = time.monotonic()
    lecturer = Student(hub, room.lecturer, room.passwords[room.lecturer])
    lecturer.login()
    page = _open_formgrader(lecturer.session, hub)
    assert page.status_code == 200, (
        f"{page.url} answered {page.status_code}; the hub's log: {hub.log.read_text()[-3000:]}"
    )
    results["formgrader page"] = page
    _formgrader(lecturer.session, hub, f"assignment/{NAME}/assign")
    _formgrader(lecturer.session, hub, f"assignment/{NAME}/release")
    lesson = nbformat.read(LESSON, as_version=4)
    students = {name: Student(hub, name, room.passwords[name]) for name in room.students}
    course = {"course_id": COURSE_ID, "assignment_id": NAME}
    for name, student in students.items():
        student.login()
        student.follow(f"{hub.url}/hub/spawn", timeout=120)
        listed = _assignments(student, "fetch", course)
        fetched = [a for a in listed if a["assignment_id"] == NAME and a["status"] == "fetched"]
        assert fetched, f"{name} did not fetch {NAME}: {listed} (the server's log: {hub.log})"
        path = f"{NAME}/{NOTEBOOK}"
        model = student.api("GET", f"api/contents/{path}").json()
        notebook = nbformat.from_dict(model["content"])
        answers = _answers(name, lesson)
        for cell in notebook.cells:
            grade_id = cell.metadata.get("nbgrader", {}).get("grade_id")
            if grade_id in answers:
                cell.source = answers[grade_id]
        student.api(
            "PUT", f"api/contents/{path}", json={"type": "notebook", "content": notebook}
        )  # as JupyterLab saves it
        _assignments(student, "submit", course)
    _formgrader(lecturer.session, hub, f"assignment/{NAME}/collect")
    for name in students:
        _formgrader(lecturer.session, hub, f"submission/{NAME}/{name}/autograde")
    _formgrader(lecturer.session, hub, f"assignment/{NAME}/generate_feedback")
    _formgrader(lecturer.session, hub, f"assignment/{NAME}/release_feedback")
    for student in students.values():
        _assignments(student, "fetch_feedback", course)
    _run(
        ["runuser", "-u", room.lecturer, "--", room.python, "-m", "nbgrader", "export"],
        cwd=room.course,
        timeout=120,
    )
    with (room.course / "grades.csv").open() as table:
        results["grades"] = {row["student_id"]: row for row in csv.DictReader(table)}
    results["points"] = {e.name: e.points for e in lesson_exercises(lesson)}
    results["students"] = students
    results["lecturer"] = lecturer
    results["seconds"] = time.monotonic() - started
    return room


def test_each_student_gets_the_exact_grade_of_their_answers(cycle):
    grades, points = cycle.results["grades"], cycle.results["points"]
    ana, ben = cycle.students
    assert set(grades) == {ana, ben}
    assert float(grades[ana]["score"]) == float(grades[ana]["max_score"]) == sum(points.values())
    assert float(grades[ben]["score"]) == sum(points.values()) - points["velocity_jump"]
    print(f"the cycle took {cycle.results['seconds']:.1f} s")


def test_each_server_runs_as_its_student_and_each_submits_as_themself(cycle):
    servers = cycle.hub.servers()
    for name in cycle.students:
        assert servers[name].username() == name
        environment = servers[name].environ()
        assert environment["JUPYTER_CONFIG_PATH"] == str(cycle.students_config)
        assert environment["SPLINELAB_GRADED"] == "1"  # a graded course: no solutions
    submitted = sorted((cycle.course / "submitted").iterdir())
    assert [p.name for p in submitted] == sorted(cycle.students)  # nobody as root
    inbound = cycle.exchange / COURSE_ID / "inbound"
    owners = {pwd.getpwuid(p.stat().st_uid).pw_name: p.name for p in inbound.iterdir()}
    assert set(owners) == set(cycle.students)
    for name, folder in owners.items():
        student_id, assignment, _timestamp, random = folder.split("+")
        assert (student_id, assignment) == (name, NAME)
        assert len(random) >= 12, "the submission's name cannot be guessed"


def test_each_students_files_are_their_own(cycle):
    for name in cycle.students:
        uid = pwd.getpwnam(name).pw_uid
        home = cycle.home(name)
        assert stat.S_IMODE(home.stat().st_mode) == 0o700
        fetched = home / NAME / NOTEBOOK
        feedback = sorted((home / NAME / "feedback").glob(f"*/{NAME}_exercises.html"))
        assert len(feedback) == 1, f"{name} fetched no feedback"
        for path in (fetched, feedback[0], *fetched.parent.rglob("*")):
            assert path.stat().st_uid == uid, path
        assert "Score" in feedback[0].read_text()


def test_the_submissions_are_graded_as_the_grading_account(cycle):
    """The formgrader (the lecturer's account) starts each grading kernel as
    splinelab-grader through the lecturer's sudo rule."""
    if cycle.grader is None:
        pytest.skip("no sudo here: graded as the lecturer (CI installs sudo)")
    ben = cycle.students[1]
    feedback = cycle.course / "feedback" / ben / NAME / f"{NAME}_exercises.html"
    assert f"graded as {GRADER}" in feedback.read_text()


def test_a_student_cannot_read_the_others_work_or_the_course(cycle):
    ana, ben = cycle.students
    targets = {
        "the other's home copy": cycle.home(ben) / NAME / NOTEBOOK,
        "the other's home": cycle.home(ben),
        "the exchange's inbound": cycle.exchange / COURSE_ID / "inbound",
        "the exchange's feedback": cycle.exchange / COURSE_ID / "feedback",
        "the course's source": cycle.course / "source" / NAME / NOTEBOOK,
        "the course's submissions": cycle.course / "submitted" / ben / NAME / NOTEBOOK,
        "the expected values": cycle.course / "grading" / f"{NAME}.json",
        "the lecturer's references": cycle.base / "lecturer" / "lib" / "splinelab_course",
    }
    code = (
        "import json, os, sys\n"
        "for path in json.loads(sys.argv[1]):\n"
        "    try:\n"
        "        os.listdir(path) if os.path.isdir(path) else open(path).read()\n"
        "        print('read', path)\n"
        "    except PermissionError:\n"
        "        print('denied', path)\n"
    )
    paths = [str(p) for p in targets.values()]
    printed = _run(
        ["runuser", "-u", ana, "--", STUDENT_PYTHON, "-c", code, json.dumps(paths)], cwd="/"
    ).stdout
    assert printed.split("\n")[:-1] == [f"denied {p}" for p in paths]
    # and the same reads as ben's own account work: the test reads what exists
    mine = cycle.as_user(
        ben, f"print(len(open({str(cycle.home(ben) / NAME / NOTEBOOK)!r}).read()))"
    )
    assert int(mine) > 0


def test_the_formgrader_answers_the_lecturer_and_refuses_a_student(cycle):
    page = cycle.results["formgrader page"]
    assert urlsplit(page.url).path.startswith("/services/formgrader/formgrader")
    assert "Manage Assignments" in page.text
    for student in cycle.results["students"].values():
        refused = _open_formgrader(student.session, cycle.hub)
        assert refused.status_code == 403, (refused.url, refused.status_code)
        # nor with a token of the student's
        api = requests.get(
            f"{cycle.hub.url}/services/formgrader/formgrader/api/assignments",
            headers={"Authorization": f"token {student.api_token()}"},
            timeout=60,
        )
        assert api.status_code == 403
        # and the students' own servers have no formgrader
        own = requests.get(
            student.server_url("formgrader"),
            headers={"Authorization": f"token {student.api_token()}"},
            timeout=60,
        )
        assert own.status_code == 404
    service = next(
        p for p in cycle.hub.processes() if "--ServerApp.root_dir" in " ".join(p.cmdline())
    )
    assert service.username() == cycle.lecturer


def test_the_exchange_has_nbgraders_permissions(cycle):
    assert stat.S_IMODE(cycle.exchange.stat().st_mode) == EXCHANGE_MODE == 0o1777
    assert check_exchange(cycle.exchange) is None
    modes = {
        part: stat.S_IMODE((cycle.exchange / COURSE_ID / part).stat().st_mode)
        for part in ("inbound", "outbound", "feedback")
    }
    assert modes["inbound"] & 0o777 == 0o733  # the students write, nobody lists
    assert modes["outbound"] == 0o755
    assert modes["feedback"] & 0o777 == 0o711
    for part in ("nbgrader_config.py", "labconfig/page_config.json"):
        assert stat.S_IMODE((cycle.students_config / part).stat().st_mode) == 0o644


def _load_hub_config(**settings: str) -> subprocess.CompletedProcess:
    """classroom/jupyterhub_config.py loaded as JupyterHub loads it, without a hub."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("SPLINELAB_HUB_")}
    env.update(settings)
    hub_config = ROOT / "classroom" / "jupyterhub_config.py"
    return subprocess.run(
        [sys.executable, "-c", LOAD_CONFIG, str(hub_config)],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )


def test_the_hub_refuses_to_start_without_the_exchange_or_the_students_config(tmp_path):
    ensure_proxy()  # the configuration looks for it first
    base = Path(tempfile.mkdtemp(prefix="splinelab-hub-setup-"))
    try:
        base.chmod(0o755)
        exchange, config = base / "exchange", base / "etc"
        settings = {
            "SPLINELAB_HUB_EXCHANGE": str(exchange),
            "SPLINELAB_HUB_STUDENTS_CONFIG": str(config),
        }
        for step, message in [
            ("nothing", "no students' nbgrader configuration"),
            ("config", "does not exist: run python -m splinelab.classroom hub-setup --exchange"),
            ("loose", "has mode 755, expected 1777"),
            ("exchange", None),
        ]:
            if step == "config":
                write_students_config(config, exchange=exchange)
            elif step == "loose":
                exchange.mkdir()
                exchange.chmod(0o755)
            elif step == "exchange":
                make_exchange(exchange)
            result = _load_hub_config(**settings)
            if message is None:  # all there: the configuration loads
                assert result.returncode == 0, result.stderr[-1500:]
            else:
                assert result.returncode != 0
                assert message in result.stderr, result.stderr[-1500:]
        # the formgrader's settings
        for more, message in [
            ({"SPLINELAB_HUB_COURSE": str(base)}, "needs SPLINELAB_HUB_LECTURER"),
            (
                {"SPLINELAB_HUB_COURSE": str(base), "SPLINELAB_HUB_LECTURER": "root"},
                "is no course folder (build-course makes one)",
            ),
        ]:
            result = _load_hub_config(**settings, **more)
            assert result.returncode != 0
            assert message in result.stderr, result.stderr[-1500:]
    finally:
        shutil.rmtree(base)
    # an exchange the students cannot reach (pytest's folders are private)
    write_students_config(tmp_path / "etc", exchange=make_exchange(tmp_path / "exchange"))
    result = _load_hub_config(
        SPLINELAB_HUB_EXCHANGE=str(tmp_path / "exchange"),
        SPLINELAB_HUB_STUDENTS_CONFIG=str(tmp_path / "etc"),
    )
    assert "other accounts cannot enter" in result.stderr, result.stderr[-1500:]


# the hub's config file, loaded as JupyterHub loads it (without starting a hub)
LOAD_CONFIG = """
import sys
from traitlets.config.loader import PyFileConfigLoader
from pathlib import Path
path = Path(sys.argv[1])
PyFileConfigLoader(path.name, path=str(path.parent)).load_config()
"""


def test_hub_setup_refuses_a_bad_course_id_and_changes_nothing(tmp_path, capsys):
    arguments = ["hub-setup", "--course-id", "a course", "--exchange", str(tmp_path / "x")]
    assert cli.main([*arguments, "--config-dir", str(tmp_path / "etc")]) == 2
    assert "course_id: expected" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
    assert cli.main(["hub-setup", "--exchange", "relative/x"]) == 2
    assert "exchange: expected an absolute path" in capsys.readouterr().err


def test_the_students_config_keeps_other_settings_and_the_exchange_check_says_why(tmp_path):
    page = tmp_path / "etc" / "labconfig" / "page_config.json"
    page.parent.mkdir(parents=True)
    page.write_text(json.dumps({"disabledExtensions": {"x:y": True}, "other": 1}))
    written = write_students_config(tmp_path / "etc", "splines-101", Path("/srv/x"))
    assert json.loads(page.read_text()) == {
        "disabledExtensions": {
            "x:y": True,
            "@jupyter/nbgrader:formgrader": True,
            "@jupyter/nbgrader:course-list": True,
            "@jupyter/nbgrader:create-assignment": True,
        },
        "other": 1,
    }
    config = (tmp_path / "etc" / "nbgrader_config.py").read_text()
    assert "c.CourseDirectory.course_id = 'splines-101'" in config
    assert "c.Exchange.root = '/srv/x'" in config
    assert all(stat.S_IMODE(p.stat().st_mode) == 0o644 for p in written)
    server = json.loads(
        (tmp_path / "etc" / "jupyter_server_config.d" / "splinelab-students.json").read_text()
    )
    assert server["ServerApp"]["jpserver_extensions"] == {
        "nbgrader.server_extensions.formgrader": False,
        "nbgrader.server_extensions.course_list": False,
    }
    assert "does not exist" in check_exchange(tmp_path / "none")
    (tmp_path / "file").write_text("")
    assert "is not a folder" in check_exchange(tmp_path / "file")
    loose = tmp_path / "open" / "exchange"
    loose.mkdir(parents=True)
    loose.chmod(0o777)
    assert "has mode 777, expected 1777" in check_exchange(loose)
    with pytest.raises(ValueError, match="exchange: expected an absolute path"):
        make_exchange(Path("relative"))
    with pytest.raises(ValueError, match="exchange: expected an absolute path"):
        nbgrader_config(exchange="relative")
    assert "c.Exchange.root = '/srv/x'" in nbgrader_config(exchange="/srv/x")
    hidden = make_exchange(tmp_path / "private" / "exchange")
    (tmp_path / "private").chmod(0o700)
    assert "other accounts cannot enter" in check_exchange(hidden)


def test_the_hub_the_formgrader_and_the_students_servers_listen_on_loopback_only(cycle):
    listening = [
        connection.laddr
        for process in cycle.hub.processes()
        for connection in process.net_connections(kind="inet")
        if connection.status == "LISTEN"
    ]
    formgrader_port = int(cycle.hub.settings["SPLINELAB_HUB_FORMGRADER_URL"].rsplit(":", 1)[1])
    assert {address.port for address in listening} >= {cycle.hub.port, formgrader_port}
    assert {address.ip for address in listening} == {"127.0.0.1"}
