"""Each lesson run once per test session for every check that needs only its executed
result: the offline proof (tests/test_offline.py) and the offline edition
(tests/test_offline_html.py).

The run is ``tests/lesson_runner.py --offline --widget-state``: the lesson top to bottom in
a fresh kernel, as *Restart kernel and run all* does, inside a network namespace of its own
(``unshare --net``, only the loopback device), where the runner first checks that every
outbound connection is refused; then every live figure saves its state at the other
values of its choices, as the offline edition needs. The executed notebook and what the
runner printed are kept in a folder that the session's xdist workers share; a file lock
per lesson makes the first worker that asks run it and the others wait for its result.

Without unshare and ip, or without the right to make the namespace, the lesson runs on
the normal network: the edition is built all the same, and the offline proof is skipped
(outside CI) or fails (in CI).
"""

from __future__ import annotations

import fcntl
import json
import os
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
RUNNER = ROOT / "tests" / "lesson_runner.py"
#: seconds one lesson may take on a loaded machine
TIMEOUT_S = 1800


def offline_shell() -> tuple[list[str], str | None]:
    """The command prefix that runs a command with every outbound connection refused, and
    None; or ``[]`` and why this machine cannot."""
    unshare, ip = shutil.which("unshare"), shutil.which("ip") or "/usr/sbin/ip"
    if unshare is None or not Path(ip).exists():
        return [], "needs unshare (util-linux) and ip (iproute2)"
    probe = subprocess.run(
        [unshare, "--net", "--map-root-user", "true"], capture_output=True, check=False
    )
    if probe.returncode != 0:
        return [], f"cannot make a network namespace here: {probe.stderr.decode().strip()}"
    shell = [unshare, "--net", "--map-root-user", "sh", "-c", f'{ip} link set lo up && exec "$@"']
    return [*shell, "sh"], None


@dataclass(frozen=True)
class Run:
    """One lesson's run: the command, its status and output, and whether it was offline."""

    lesson: Path
    command: list[str]
    returncode: int
    stdout: str
    stderr: str
    offline: bool
    why_not_offline: str | None
    executed: Path

    @property
    def report(self) -> str:
        return f"$ {shlex.join(self.command)}\n{self.stdout}\n{self.stderr[-5000:]}"

    def notebook(self):
        """The executed notebook, with its widgets' state."""
        assert self.returncode == 0, f"{self.lesson.name} did not run:\n{self.report}"
        return nbformat.read(self.executed, as_version=4)


class ExecutedLessons:
    """The session's runs of the lessons, in ``folder`` (shared by the xdist workers)."""

    def __init__(self, folder: Path):
        self.folder = folder
        folder.mkdir(parents=True, exist_ok=True)

    def __call__(self, lesson: Path) -> Run:
        lesson = Path(lesson).resolve()
        record = self.folder / f"{lesson.stem}.json"
        executed = self.folder / lesson.name
        with open(self.folder / f"{lesson.stem}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file is closed
            if not record.exists():
                record.write_text(json.dumps(self._run(lesson, executed)))
        fields = json.loads(record.read_text())
        return Run(lesson=lesson, executed=executed, **fields)

    @staticmethod
    def _run(lesson: Path, executed: Path) -> dict:
        shell, why_not = offline_shell()
        command = [*shell, sys.executable, str(RUNNER), "--widget-state"]
        command += ["--offline"] if not why_not else []
        command += ["--save-to", str(executed.parent), str(lesson)]
        result = subprocess.run(
            command, cwd=ROOT, capture_output=True, text=True, check=False, timeout=TIMEOUT_S
        )
        return {
            "command": command,
            "returncode": result.returncode,
            "stdout": result.stdout,
            "stderr": result.stderr,
            "offline": why_not is None,
            "why_not_offline": why_not,
        }


def shared_folder(tmp_path_factory) -> Path:
    """``executed-lessons`` in the session's temporary folder, the same for every worker."""
    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent  # a worker's folder is inside the session's
    return base / "executed-lessons"
