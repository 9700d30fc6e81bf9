"""Run the classroom JupyterHub (classroom/jupyterhub_config.py) on loopback and act as
its students: log in, follow the nbgitpuller link, pull, use the server's REST API.

Shared by tests/test_classroom_hub.py, tests/test_classroom_accounts.py and
tests/benchmarks/load_classroom.py. The hub runs in its demo mode (any user name, one
password, homes in a temporary folder) unless ``Hub(demo=False)``: then it is the
configuration for the machine's own accounts (PAM, each server as its student), whose
settings the caller gives. It listens on ports of 127.0.0.1 only; ``Hub.stop`` ends the
hub, its proxy, its services and every student's server it started.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path
from urllib.parse import parse_qsl, urlsplit

import psutil
import requests

ROOT = Path(__file__).resolve().parents[1]
CLASSROOM = ROOT / "classroom"
PROXY = CLASSROOM / "proxy" / "node_modules" / ".bin" / "configurable-http-proxy"
PASSWORD = "spline-lab-demo"


def ensure_proxy() -> Path:
    """configurable-http-proxy, installed by classroom/install-proxy if it is not yet."""
    if not PROXY.exists():
        subprocess.run([str(CLASSROOM / "install-proxy")], check=True, timeout=600)
    return PROXY


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


#: the account that grades the submissions (as the classroom README names it)
GRADER = "splinelab-grader"


def make_grading_account() -> str:
    """The grading account, created (as root) if it is missing; both classroom tests may
    make it at the same moment, so "already exists" (useradd's 9) counts as made."""
    import pwd

    try:
        pwd.getpwnam(GRADER)
    except KeyError:
        made = subprocess.run(
            ["useradd", "--system", "--no-create-home", "--shell", "/usr/sbin/nologin", GRADER],
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert made.returncode in (0, 9), made.stderr
        pwd.getpwnam(GRADER)
    return GRADER


def make_lessons_repository(folder: Path, lessons: list[str]) -> Path:
    """A local git repository holding lessons/README.md and the given lessons."""
    (folder / "lessons").mkdir(parents=True)
    for name in ["README.md", *lessons]:
        shutil.copy(ROOT / "lessons" / name, folder / "lessons" / name)
    git = ["git", "-C", str(folder), "-c", "user.name=splinelab", "-c", "user.email=ci@localhost"]
    subprocess.run([*git, "init", "-q", "-b", "main"], check=True)
    subprocess.run([*git, "add", "-A"], check=True)
    subprocess.run([*git, "commit", "-q", "-m", "the lessons"], check=True)
    return folder


class Hub:
    """The classroom hub in ``folder`` (its database, in demo mode the homes)."""

    def __init__(self, folder: Path, demo: bool = True, **settings: str):
        self.folder = folder
        self.demo = demo
        self.homes = folder / "homes"
        self.port, self.hub_port, self.api_port = free_port(), free_port(), free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.settings = settings
        self.process: psutil.Popen | None = None
        self.log = folder / "jupyterhub.log"
        self._started: set[int] = set()

    def environment(self) -> dict[str, str]:
        state = self.folder / "state"
        env = dict(os.environ)
        if self.demo:
            env.update(
                SPLINELAB_HUB_DEMO_HOMES=str(self.homes), SPLINELAB_HUB_DEMO_PASSWORD=PASSWORD
            )
        else:
            env.pop("SPLINELAB_HUB_DEMO_HOMES", None)
        env.update(
            JUPYTER_CONFIG_DIR=str(state / "config"),
            JUPYTER_DATA_DIR=str(state / "data"),
            IPYTHONDIR=str(state / "ipython"),
            MPLCONFIGDIR=str(state / "matplotlib"),
            PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")])),
        )
        env.update(self.settings)
        return env

    def start(self, timeout: float = 90) -> Hub:
        ensure_proxy()
        self.folder.mkdir(parents=True, exist_ok=True)
        command = [
            sys.executable,
            "-m",
            "jupyterhub",
            "-f",
            str(CLASSROOM / "jupyterhub_config.py"),
            f"--JupyterHub.bind_url={self.url}",
            f"--JupyterHub.hub_bind_url=http://127.0.0.1:{self.hub_port}",
            f"--ConfigurableHTTPProxy.api_url=http://127.0.0.1:{self.api_port}",
        ]
        with self.log.open("a") as log:
            self.process = psutil.Popen(
                command,
                cwd=self.folder,
                env=self.environment(),
                stdout=log,
                stderr=subprocess.STDOUT,
            )
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"the hub exited: {self.log.read_text()[-3000:]}")
            try:
                if requests.get(f"{self.url}/hub/api", timeout=5).ok:
                    self._remember()
                    return self
            except requests.ConnectionError:
                pass
            time.sleep(0.3)
        raise RuntimeError(f"the hub did not answer in {timeout} s: {self.log.read_text()[-3000:]}")

    def _remember(self) -> None:
        """Note every process the hub started, and theirs (a server outlives a restart of
        the hub, and starts kernels of its own)."""
        if self.process is not None and self.process.is_running():
            self._started.add(self.process.pid)
        for pid in list(self._started):
            try:
                self._started |= {p.pid for p in psutil.Process(pid).children(recursive=True)}
            except psutil.Error:
                self._started.discard(pid)

    def processes(self) -> list[psutil.Process]:
        """The hub and everything it started that still runs."""
        self._remember()
        alive = []
        for pid in sorted(self._started):
            try:
                alive.append(psutil.Process(pid))
            except psutil.NoSuchProcess:
                continue
        return alive

    def servers(self) -> dict[str, psutil.Process]:
        """The running single-user servers by user name."""
        found = {}
        for process in self.processes():
            try:
                if "jupyterhub.singleuser" in " ".join(process.cmdline()):
                    found[process.environ().get("JUPYTERHUB_USER", "?")] = process
            except psutil.Error:
                continue
        return found

    def stop_hub_only(self) -> None:
        """Stop the hub (and its proxy and culler); the students' servers keep running."""
        self._remember()
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(30)
            except psutil.TimeoutExpired:
                self.process.kill()
                self.process.wait(10)

    def stop(self) -> None:
        """Stop the hub and end every process it started (servers, kernels, proxy)."""
        self.stop_hub_only()
        for process in self.processes():
            try:
                for child in process.children(recursive=True):
                    child.kill()
                process.kill()
            except psutil.Error:
                continue
        psutil.wait_procs([p for p in self.processes()], timeout=10)


def execute_request(code: str, username: str, session: str) -> tuple[str, str]:
    """A kernel's execute_request for its websocket, as JupyterLab sends it: its id, and
    the message as JSON."""
    import uuid

    msg_id = uuid.uuid4().hex
    request = {
        "header": {
            "msg_id": msg_id,
            "msg_type": "execute_request",
            "username": username,
            "session": session,
            "version": "5.3",
            "date": "",
        },
        "parent_header": {},
        "metadata": {},
        "content": {
            "code": code,
            "silent": False,
            "store_history": True,
            "user_expressions": {},
            "allow_stdin": False,
            "stop_on_error": True,
        },
        "channel": "shell",
        "buffers": [],
    }
    return msg_id, json.dumps(request)


class Student:
    """One browser's worth of a student: a session with the hub's cookies, then a token."""

    def __init__(self, hub: Hub, name: str, password: str = PASSWORD):
        self.hub, self.name, self.password = hub, name, password
        self.session = requests.Session()
        self.token: str | None = None

    def _xsrf(self) -> str:
        """The hub's xsrf cookie (the student's server sets one of its own)."""
        return next(
            (c.value for c in self.session.cookies if c.name == "_xsrf" and c.path == "/hub/"), ""
        )

    def login(self) -> None:
        self.session.get(f"{self.hub.url}/hub/login", timeout=30)
        response = self.session.post(
            f"{self.hub.url}/hub/login?next=",
            data={
                "username": self.name,
                "password": self.password,
                "_xsrf": self._xsrf(),
            },
            allow_redirects=False,
            timeout=60,
        )
        if response.status_code != 302:
            raise RuntimeError(f"{self.name}: login answered {response.status_code}")

    def follow(self, link: str, timeout: float = 300) -> requests.Response:
        """Open the link as a browser does: through the spawn, to the server's page."""
        deadline = time.monotonic() + timeout
        while True:
            response = self.session.get(link, timeout=timeout)
            path = urlsplit(response.url).path
            if response.ok and path.startswith(f"/user/{self.name}/"):
                return response
            if time.monotonic() > deadline:
                raise RuntimeError(
                    f"{self.name}: {link} ended at {response.url} ({response.status_code})"
                )
            time.sleep(1)  # a spawn-pending page: the server is still starting

    def api_token(self) -> str:
        if self.token is None:
            response = self.session.post(
                f"{self.hub.url}/hub/api/users/{self.name}/tokens",
                headers={"X-XSRFToken": self._xsrf()},
                json={"note": "load test", "expires_in": 3600},
                timeout=60,
            )
            response.raise_for_status()
            self.token = response.json()["token"]
        return self.token

    def server_url(self, path: str = "") -> str:
        return f"{self.hub.url}/user/{self.name}/{path}"

    def api(self, method: str, path: str, **kwargs) -> requests.Response:
        headers = {"Authorization": f"token {self.api_token()}"}
        response = requests.request(
            method,
            self.server_url(path),
            headers=headers,
            timeout=kwargs.pop("timeout", 120),
            **kwargs,
        )
        response.raise_for_status()
        return response

    def pull(self, link: str) -> list[dict]:
        """What the link's page does in the browser: nbgitpuller's event stream, to the end."""
        query = dict(parse_qsl(urlsplit(link).query))
        response = self.api("GET", "git-pull/api", params=query, stream=True, timeout=300)
        events = []
        for line in response.iter_lines(decode_unicode=True):
            if line and line.startswith("data:"):
                events.append(json.loads(line[len("data:") :]))
                if events[-1].get("phase") in ("finished", "error"):
                    break
        return events

    def run(self, kernel: str, code: str, timeout: float = 120) -> str:
        """Run ``code`` in one of the student's kernels, over its websocket as JupyterLab
        does; what it printed."""
        import uuid

        import websocket

        url = self.server_url(f"api/kernels/{kernel}/channels").replace("http://", "ws://")
        connection = websocket.create_connection(
            url, header=[f"Authorization: token {self.api_token()}"], timeout=timeout
        )
        msg_id, request = execute_request(code, self.name, uuid.uuid4().hex)
        try:
            connection.send(request)
            printed = []
            while True:
                message = json.loads(connection.recv())
                if message.get("parent_header", {}).get("msg_id") != msg_id:
                    continue
                kind, content = message["header"]["msg_type"], message["content"]
                if kind == "stream":
                    printed.append(content["text"])
                elif kind == "error":
                    raise RuntimeError(f"{self.name}: {content['ename']}: {content['evalue']}")
                elif kind == "status" and content["execution_state"] == "idle":
                    return "".join(printed)
        finally:
            connection.close()
