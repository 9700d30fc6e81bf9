"""JupyterHub for a splinelab course on one server.

    jupyterhub -f classroom/jupyterhub_config.py

Run it from the folder where the hub keeps its state (jupyterhub.sqlite, the cookie
secret), with the Python environment that has splinelab and its classroom extra
(`pip install -e ".[classroom]"`); the students' servers run with the same Python unless
SPLINELAB_HUB_PYTHON names another (it must be one every student's account can run).
configurable-http-proxy comes from `classroom/install-proxy` (or from PATH).

Students are the server's own accounts (PAM: their own passwords) in the group
`students`; members of `lecturers` are hub admins. Each student's server runs as their
own account, in their home. Every student gets JupyterLab, nbgitpuller (the link in the
README puts the lessons into their home) and nbgrader's assignment list, configured by
`python -m splinelab.classroom hub-setup` (the exchange, the students' nbgrader_config.py;
the hub refuses to start without them). With SPLINELAB_HUB_COURSE the lecturer's
formgrader runs as a hub service, `/services/formgrader/`, for the lecturer only. The
steps, in order, are in classroom/README.md.

Settings from the environment (defaults in brackets):

SPLINELAB_HUB_URL [http://127.0.0.1:8000]  where the hub listens (put TLS in front of it)
SPLINELAB_HUB_MEM_LIMIT [1G]  memory per process of a student (server, each kernel)
SPLINELAB_HUB_IDLE_TIMEOUT [3600]  seconds without activity before a server is stopped
SPLINELAB_HUB_ACTIVITY_INTERVAL [300]  seconds between activity reports to the hub
SPLINELAB_HUB_THREADS [1]  threads of numpy's linear algebra (BLAS, OpenMP) per kernel
SPLINELAB_HUB_PYTHON [the hub's]  the Python of the students' servers and kernels
SPLINELAB_HUB_STUDENTS_GROUP [students], SPLINELAB_HUB_LECTURERS_GROUP [lecturers]
    the accounts' groups: who may log in, who is a hub admin
SPLINELAB_HUB_EXCHANGE [/srv/nbgrader/exchange]  nbgrader's exchange (hub-setup makes it)
SPLINELAB_HUB_STUDENTS_CONFIG [/etc/splinelab/students]  where the students' servers
    read their nbgrader_config.py (hub-setup --config-dir writes it)
SPLINELAB_HUB_GRADED [1]  a graded course: the students' kernels give no reference
    solutions and no formula after a second wrong answer (0: practice only)
SPLINELAB_HUB_COURSE  the course folder (build-course) of the lecturer's formgrader
SPLINELAB_HUB_LECTURER  the account that owns it and runs the formgrader, the only
    account with the role `formgrader` (with SPLINELAB_HUB_COURSE)
SPLINELAB_HUB_LECTURER_PYTHON [the hub's]  the formgrader's Python: the lecturer's, with
    splinelab-course, which the students' Python must not have
SPLINELAB_HUB_FORMGRADER_URL [http://127.0.0.1:9999]  where the formgrader listens
SPLINELAB_HUB_DEMO_HOMES  a folder: try the hub without accounts; any user name logs in
    with the password SPLINELAB_HUB_DEMO_PASSWORD and gets a home <folder>/<name>.
    Only for a trial on one's own machine (the tests use it): no isolation at all.
"""

import os
import resource
import shutil
import stat
import sys
import tempfile
from pathlib import Path

from jupyterhub.spawner import LocalProcessSpawner, SimpleLocalProcessSpawner

c = get_config()  # noqa: F821 (JupyterHub provides it)
env = os.environ.get
here = Path(__file__).resolve().parent

c.JupyterHub.bind_url = env("SPLINELAB_HUB_URL", "http://127.0.0.1:8000")
c.JupyterHub.hub_bind_url = "http://127.0.0.1:8081"
c.ConfigurableHTTPProxy.api_url = "http://127.0.0.1:8001"

# configurable-http-proxy: the copy classroom/install-proxy installs, else the one on PATH
proxy = here / "proxy" / "node_modules" / ".bin" / "configurable-http-proxy"
if proxy.exists():
    c.ConfigurableHTTPProxy.command = [str(proxy)]
elif shutil.which("configurable-http-proxy") is None:
    raise SystemExit(
        "configurable-http-proxy not found: run classroom/install-proxy (it installs it "
        f"into {proxy.parent.parent}) or put it on PATH"
    )

# A restart of the hub (new settings, an update) leaves the students' servers and
# kernels running: the hub finds them again by the process ids in its database.
c.JupyterHub.cleanup_servers = False


#: A Unix socket's address holds at most 107 bytes (Linux's sun_path, less its NUL), and
#: a kernel's sockets are <runtime folder>/kernel-<36-character id>-ipc-<n>.
SOCKET_PATH_MAX = 107
KERNEL_SOCKET_NAME = len("/kernel-") + 36 + len("-ipc-99")


def runtime_folder(env: dict) -> Path:
    """Where a server started with ``env`` keeps its kernels' connection files (and, over
    IPC, their sockets): what ``jupyter --runtime-dir`` would print in that environment."""
    if env.get("JUPYTER_RUNTIME_DIR"):
        return Path(env["JUPYTER_RUNTIME_DIR"])
    if env.get("JUPYTER_DATA_DIR"):
        return Path(env["JUPYTER_DATA_DIR"], "runtime")
    data = env.get("XDG_DATA_HOME") or Path(env.get("HOME", "~"), ".local", "share")
    return Path(data, "jupyter", "runtime")


class ClassroomSpawner:
    """What every student's server gets on a shared machine.

    * ``mem_limit`` on each of the student's processes (the server and every kernel it
      starts inherit it) as a limit on their data memory, RLIMIT_DATA: a notebook that
      allocates past it gets a MemoryError instead of starving the others. Local
      processes have no per-user total; Kubernetes enforces one (classroom/helm).
    * Kernels talk to their server over Unix sockets in the student's own runtime folder
      (mode 0700), not over TCP ports. Each server picks free ports for its kernels on its
      own, and in the first minute of a lecture, with a class starting kernels at once,
      two servers pick the same port: the kernel that loses never answers, and its
      student waits for a kernel that never comes. Sockets have no such race, and no
      other account can reach them. Where the usual runtime folder is too deep for a
      socket's address, the server gets a private one in the temporary folder.
    """

    private_runtime: str | None = None

    def get_env(self):
        env = super().get_env()
        self.private_runtime = None
        if len(os.fsencode(runtime_folder(env))) + KERNEL_SOCKET_NAME > SOCKET_PATH_MAX:
            short = Path(tempfile.gettempdir(), f"splinelab-runtime-{self.user.name}")
            if len(os.fsencode(short)) + KERNEL_SOCKET_NAME > SOCKET_PATH_MAX:
                raise RuntimeError(
                    f"no runtime folder short enough for a kernel's sockets: {short} "
                    f"(at most {SOCKET_PATH_MAX - KERNEL_SOCKET_NAME} characters); "
                    "set TMPDIR to a shorter folder"
                )
            env["JUPYTER_RUNTIME_DIR"] = self.private_runtime = str(short)
        return env

    def make_preexec_fn(self, name):
        inner = super().make_preexec_fn(name)
        limit = self.mem_limit
        private = self.private_runtime  # get_env ran first (Spawner.start)

        def preexec():
            if inner is not None:
                inner()  # now the student's account
            if limit:
                resource.setrlimit(resource.RLIMIT_DATA, (limit, limit))
            if private:  # the student's own, or no server: never a folder someone else made
                os.makedirs(private, mode=0o700, exist_ok=True)
                info = os.lstat(private)
                if (
                    not stat.S_ISDIR(info.st_mode)
                    or info.st_uid != os.getuid()
                    or info.st_mode & 0o077
                ):
                    raise PermissionError(f"{private} is not a private folder of this account")

        return preexec


class StudentSpawner(ClassroomSpawner, LocalProcessSpawner):
    """A student's server as their own account, with the memory limit."""


class DemoSpawner(ClassroomSpawner, SimpleLocalProcessSpawner):
    """A trial: every server as the hub's account, homes in one folder."""


# the students' Python: one their accounts can run (not one under /root), with splinelab
# and its classroom extra, and never the lecturer's package (the reference solutions)
students_python = env("SPLINELAB_HUB_PYTHON", sys.executable)
c.Spawner.cmd = [students_python, "-m", "jupyterhub.singleuser"]


def path_with(python: str) -> str:
    """PATH with ``python``'s folder first: its commands (jupyter, nbgrader's alembic)."""
    return os.pathsep.join([os.path.dirname(python), os.environ.get("PATH", os.defpath)])


c.Spawner.args = ["--KernelManager.transport=ipc"]  # see ClassroomSpawner
c.Spawner.default_url = "/lab"
c.Spawner.mem_limit = env("SPLINELAB_HUB_MEM_LIMIT", "1G")
# a lecture: many servers start at once on a busy machine
c.Spawner.start_timeout = 180
c.Spawner.http_timeout = 120
c.JupyterHub.concurrent_spawn_limit = 100

activity = int(env("SPLINELAB_HUB_ACTIVITY_INTERVAL", "300"))
c.Spawner.environment = {
    "JUPYTERHUB_ACTIVITY_INTERVAL": str(activity),
    "PATH": path_with(students_python),
}
# A few BLAS threads per kernel, not one per core: a class shares the cores (two hundred
# kernels with a thread per core each only fight over them), and every thread of OpenBLAS
# reserves its own buffer, about 40 MB of data memory, so that on a 32-core server the
# reservation alone passes the memory limit and numpy's first matrix product fails
# ("OpenBLAS error: Memory allocation still failed").
threads = env("SPLINELAB_HUB_THREADS", "1")
if not threads.isdigit() or int(threads) < 1:
    raise SystemExit(f"SPLINELAB_HUB_THREADS: expected a whole number >= 1, got {threads!r}")
for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    c.Spawner.environment[variable] = threads
c.JupyterHub.last_activity_interval = activity

demo_homes = env("SPLINELAB_HUB_DEMO_HOMES")
if demo_homes:
    c.JupyterHub.spawner_class = DemoSpawner
    c.DemoSpawner.home_dir_template = str(Path(demo_homes) / "{username}")
    c.JupyterHub.authenticator_class = "shared-password"
    c.SharedPasswordAuthenticator.user_password = env("SPLINELAB_HUB_DEMO_PASSWORD") or sys.exit(
        "SPLINELAB_HUB_DEMO_HOMES needs SPLINELAB_HUB_DEMO_PASSWORD"
    )
    c.Authenticator.allow_all = True
    if os.geteuid() == 0:  # every demo server runs as the hub's account
        c.Spawner.args = [*c.Spawner.args, "--allow-root"]
else:
    c.JupyterHub.spawner_class = StudentSpawner
    c.JupyterHub.authenticator_class = "pam"
    students = env("SPLINELAB_HUB_STUDENTS_GROUP", "students")
    lecturers = env("SPLINELAB_HUB_LECTURERS_GROUP", "lecturers")
    c.PAMAuthenticator.allowed_groups = {students, lecturers}
    c.PAMAuthenticator.admin_groups = {lecturers}

# The idle culler stops a server nobody has used for SPLINELAB_HUB_IDLE_TIMEOUT seconds
# (its kernels with it); the student's files stay, the next login starts a new one.
idle = int(env("SPLINELAB_HUB_IDLE_TIMEOUT", "3600"))
c.JupyterHub.services = [
    {
        "name": "idle-culler",
        "command": [
            sys.executable,
            "-m",
            "jupyterhub_idle_culler",
            f"--timeout={idle}",
            f"--cull-every={max(idle // 4, 5)}",
        ],
    }
]
c.JupyterHub.load_roles = [
    {
        "name": "idle-culler",
        "scopes": ["list:users", "read:users:activity", "read:servers", "delete:servers"],
        "services": ["idle-culler"],
    }
]


def _fail(message: str) -> None:
    raise SystemExit(f"classroom/jupyterhub_config.py: {message}")


def students_nbgrader(folder: Path, exchange: Path) -> None:
    """The students' servers read their nbgrader configuration in ``folder``: check that
    hub-setup wrote it there and that the exchange it names is the hub's, and usable."""
    from traitlets.config.loader import PyFileConfigLoader

    from splinelab.classroom.hub import check_exchange

    setup = "python -m splinelab.classroom hub-setup"
    config_file = folder / "nbgrader_config.py"
    if not config_file.is_file():
        _fail(f"no students' nbgrader configuration {config_file}: run {setup}")
    named = PyFileConfigLoader(config_file.name, path=str(folder)).load_config()
    if str(named.Exchange.root) != str(exchange):
        _fail(
            f"{config_file} names the exchange {named.Exchange.root}, the hub "
            f"{exchange} (SPLINELAB_HUB_EXCHANGE): run {setup} --exchange {exchange}"
        )
    problem = check_exchange(exchange)
    if problem:
        _fail(f"{problem}: run {setup} --exchange {exchange}")


def formgrader(course: Path, lecturer: str, python: str, url: str) -> None:
    """nbgrader's formgrader for the course folder, a service of the hub: a Jupyter server
    as the lecturer's account, in the course folder, behind the hub's login, reachable
    only by the accounts with the role ``formgrader`` (the lecturer) and the admins."""
    import pwd

    try:
        owner = pwd.getpwnam(lecturer)
    except KeyError:
        _fail(f"SPLINELAB_HUB_LECTURER: no account {lecturer!r}")
    if not (course / "nbgrader_config.py").is_file():
        _fail(f"SPLINELAB_HUB_COURSE: {course} is no course folder (build-course makes one)")
    if course.stat().st_uid != owner.pw_uid:
        _fail(f"SPLINELAB_HUB_COURSE: {course} belongs to another account than {lecturer}")
    if shutil.which(python) is None:
        _fail(f"SPLINELAB_HUB_LECTURER_PYTHON: no Python {python}")
    c.JupyterHub.services.append(
        {
            "name": "formgrader",
            "url": url,
            "user": lecturer,
            "cwd": str(course),
            "command": [
                python,
                "-m",
                "jupyterhub.singleuser",
                f"--ServerApp.root_dir={course}",
            ],
            "environment": {"JUPYTERHUB_DEFAULT_URL": "/formgrader", "PATH": path_with(python)},
            "oauth_no_confirm": True,
        }
    )
    c.JupyterHub.load_roles.append(
        {
            "name": "formgrader",
            "scopes": ["access:services!service=formgrader"],
            "users": [lecturer],
        }
    )


if not demo_homes:
    exchange = Path(env("SPLINELAB_HUB_EXCHANGE", "/srv/nbgrader/exchange"))
    students_config = Path(env("SPLINELAB_HUB_STUDENTS_CONFIG", "/etc/splinelab/students"))
    students_nbgrader(students_config, exchange)
    # the students' servers read it there, before their homes' and the system's settings
    c.Spawner.environment["JUPYTER_CONFIG_PATH"] = str(students_config)
    c.Spawner.environment["SPLINELAB_GRADED"] = env("SPLINELAB_HUB_GRADED", "1")
    if env("SPLINELAB_HUB_COURSE"):
        formgrader(
            Path(env("SPLINELAB_HUB_COURSE")).resolve(),
            env("SPLINELAB_HUB_LECTURER")
            or _fail("SPLINELAB_HUB_COURSE needs SPLINELAB_HUB_LECTURER"),
            env("SPLINELAB_HUB_LECTURER_PYTHON", sys.executable),
            env("SPLINELAB_HUB_FORMGRADER_URL", "http://127.0.0.1:9999"),
        )
