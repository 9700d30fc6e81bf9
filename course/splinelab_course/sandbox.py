"""Start a grading kernel as an account that cannot read the course folder.

nbgrader starts the kernel of every submission it autogrades through the kernelspec
``splinelab-sandbox`` (see :func:`write_kernelspec`), whose command is this module::

    python -m splinelab_course.sandbox --user splinelab-grader -f {connection_file}

It runs as the lecturer (root, or with a sudo rule for the account, see the README),
copies the connection file into a fresh private folder owned by ``--user``, drops to that
account (no supplementary groups) and replaces itself with the kernel, started in that
folder. The account has no access to the course folder (``build-course`` makes it
``0700``): the solutions in ``source/``, the expected values in ``grading/`` and the other
students' submissions are out of its reach. The kernel's Python path loses every entry
from which the lecturer's package (``splinelab_course``) would import.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import pwd
import shutil
import sys
import tempfile
from pathlib import Path

__all__ = ["KERNEL_NAME", "USER", "kernel_command", "write_kernelspec"]

#: The kernelspec's name, which the course's nbgrader_config.py tells nbgrader to use.
KERNEL_NAME = "splinelab-sandbox"
#: The account the grading kernels run as, unless the course says otherwise.
USER = "splinelab-grader"


def kernel_command(user: str = USER, python: str | None = None) -> list[str]:
    """The kernelspec's ``argv``: this launcher, then the students' Python as ``user``."""
    if not user or not user.replace("-", "").replace("_", "").isalnum():
        raise ValueError(f"user: expected an account name, got {user!r}")
    command = [sys.executable, "-m", "splinelab_course.sandbox", "--user", user]
    if python is not None:
        command += ["--python", str(python)]
    return [*command, "-f", "{connection_file}"]


def write_kernelspec(directory: Path, user: str = USER, python: str | None = None) -> Path:
    """Write ``<directory>/kernels/splinelab-sandbox/kernel.json``; return its folder.

    Put ``directory`` on ``JUPYTER_PATH`` (the course's nbgrader_config.py does).
    """
    folder = Path(directory) / "kernels" / KERNEL_NAME
    folder.mkdir(parents=True, exist_ok=True)
    spec = {
        "argv": kernel_command(user, python),
        "display_name": "Python 3 (splinelab grading sandbox)",
        "language": "python",
        "interrupt_mode": "signal",
        "env": {"SPLINELAB_GRADED": "1"},
    }
    (folder / "kernel.json").write_text(json.dumps(spec, indent=1) + "\n")
    return folder


def _path_without_lecturer(path: str) -> str:
    """``PYTHONPATH`` without the entries that hold the lecturer's package."""
    kept = [p for p in path.split(os.pathsep) if p and not (Path(p) / "splinelab_course").exists()]
    return os.pathsep.join(kept)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m splinelab_course.sandbox")
    parser.add_argument("--user", default=USER)
    parser.add_argument("--python", default=sys.executable)
    parser.add_argument("-f", dest="connection_file", required=True)
    args = parser.parse_args(argv)
    try:
        account = pwd.getpwnam(args.user)
    except KeyError:
        print(f"error: no account {args.user!r}: create it (useradd --system)", file=sys.stderr)
        return 2
    if account.pw_uid == 0:
        print("error: the grading account must not be root", file=sys.stderr)
        return 2
    connection = json.loads(Path(args.connection_file).read_text())
    home = Path(tempfile.mkdtemp(prefix="splinelab-grading-"))
    copy = home / "kernel.json"
    copy.write_text(json.dumps(connection))
    env = {
        key: value
        for key, value in os.environ.items()
        if key in ("PATH", "LANG", "LC_ALL", "PYTHONPATH", "TZ")
    }
    env.update(
        HOME=str(home),
        IPYTHONDIR=str(home / "ipython"),
        MPLCONFIGDIR=str(home / "matplotlib"),
        JUPYTER_RUNTIME_DIR=str(home / "runtime"),
        SPLINELAB_GRADED="1",
        PYTHONNOUSERSITE="1",
    )
    if "PYTHONPATH" in env:
        env["PYTHONPATH"] = _path_without_lecturer(env["PYTHONPATH"])
    command = [args.python, "-m", "ipykernel_launcher", "-f", str(copy)]
    if os.geteuid() == 0:
        for path in (home, copy):
            os.chown(path, account.pw_uid, account.pw_gid)
        os.chmod(home, 0o700)
        os.chmod(copy, 0o600)
        os.chdir(home)
        os.setgroups([])
        os.setgid(account.pw_gid)
        os.setuid(account.pw_uid)
    else:  # the lecturer's sudo rule runs the kernel as the account (see the README)
        sudo = shutil.which("sudo")
        if sudo is None:
            print("error: not root and no sudo: cannot switch accounts", file=sys.stderr)
            return 2
        os.chmod(home, 0o711)
        os.chmod(copy, 0o644)
        os.chdir(home)
        command = [sudo, "-n", "-u", args.user, "--", "env", *_assignments(env), *command]
    os.execvpe(command[0], command, env)
    return 1  # not reached


def _assignments(env: dict[str, str]) -> list[str]:
    return [f"{key}={value}" for key, value in env.items()]


def lecturer_package_visible() -> bool:
    """Whether this Python can import the lecturer's package (it must not, when grading)."""
    return importlib.util.find_spec("splinelab_course") is not None


if __name__ == "__main__":
    sys.exit(main())
