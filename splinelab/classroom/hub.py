"""What a JupyterHub with the students' own accounts needs for nbgrader, made once as root.

- the exchange (:func:`make_exchange`), where ``release_assignment``, ``fetch_assignment``,
  ``submit``, ``collect`` and the feedback meet: a folder every account may write, with
  the sticky bit (nobody removes what another made), as nbgrader's documentation sets it
  up; nbgrader itself makes the course's folders in it with their own modes (``inbound``
  writable but not readable by the students, ``outbound`` readable, ``feedback``
  traversable only);
- the students' nbgrader configuration (:func:`write_students_config`): the course's id
  and the exchange, in the folder the students' servers read (``JUPYTER_CONFIG_PATH``,
  set by ``classroom/jupyterhub_config.py``), with the lecturer's tools (the formgrader,
  the course list, "create assignment") switched off in the students' JupyterLab.

Command line: ``python -m splinelab.classroom hub-setup``.
"""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

__all__ = [
    "EXCHANGE",
    "EXCHANGE_MODE",
    "STUDENTS_CONFIG",
    "check_exchange",
    "make_exchange",
    "students_config",
    "write_students_config",
]

#: nbgrader's default exchange
EXCHANGE = Path("/srv/nbgrader/exchange")
#: rwx for everyone (nbgrader's ``chmod ugo+rw``, and x to enter it), sticky: each
#: account may remove only what it made there (the course's folder is the lecturer's)
EXCHANGE_MODE = 0o1777
#: where the students' servers read their nbgrader configuration: a folder of their own
#: (the hub puts it on their JUPYTER_CONFIG_PATH), not Jupyter's system folder
#: /etc/jupyter, whose settings would switch the lecturer's formgrader off as well
STUDENTS_CONFIG = Path("/etc/splinelab/students")

#: the lecturer's parts of nbgrader, off in the students' servers and JupyterLab
LECTURER_SERVER_EXTENSIONS = (
    "nbgrader.server_extensions.formgrader",
    "nbgrader.server_extensions.course_list",
)
LECTURER_LAB_PLUGINS = (
    "@jupyter/nbgrader:formgrader",
    "@jupyter/nbgrader:course-list",
    "@jupyter/nbgrader:create-assignment",
)


def _check_course_id(course_id: str) -> None:
    if not course_id.replace("-", "").replace("_", "").isalnum():
        raise ValueError(f"course_id: expected letters, digits, '-' or '_', got {course_id!r}")


def make_exchange(root: Path = EXCHANGE) -> Path:
    """Create the exchange ``root`` (and its parents) with :data:`EXCHANGE_MODE`; an
    existing one gets that mode. Needs to run as root (or the folder's owner)."""
    root = Path(root)
    if not root.is_absolute():
        raise ValueError(f"exchange: expected an absolute path, got {str(root)!r}")
    root.mkdir(parents=True, exist_ok=True)
    root.chmod(EXCHANGE_MODE)  # mkdir's mode is cut by the umask
    return root


def check_exchange(root: Path = EXCHANGE) -> str | None:
    """Why ``root`` is not an exchange the students can use, or None when it is."""
    root = Path(root)
    try:
        info = os.stat(root)
    except FileNotFoundError:
        return f"the nbgrader exchange {root} does not exist"
    if not stat.S_ISDIR(info.st_mode):
        return f"the nbgrader exchange {root} is not a folder"
    mode = stat.S_IMODE(info.st_mode)
    if mode != EXCHANGE_MODE:
        return f"the nbgrader exchange {root} has mode {mode:o}, expected {EXCHANGE_MODE:o}"
    for parent in root.parents:  # every student must reach it
        if stat.S_IMODE(os.stat(parent).st_mode) & 0o001 == 0:
            return f"the nbgrader exchange {root}: other accounts cannot enter {parent}"
    return None


def students_config(course_id: str = "splinelab", exchange: Path = EXCHANGE) -> str:
    """The text of the students' ``nbgrader_config.py``."""
    _check_course_id(course_id)
    return f'''\
"""nbgrader in the students' servers (made by `python -m splinelab.classroom hub-setup`):
the course they fetch from and submit to, and the exchange the lecturer releases into."""

c = get_config()  # noqa: F821 (nbgrader provides it)

c.CourseDirectory.course_id = {course_id!r}
c.Exchange.root = {str(exchange)!r}
'''


def write_students_config(
    folder: Path = STUDENTS_CONFIG, course_id: str = "splinelab", exchange: Path = EXCHANGE
) -> list[Path]:
    """Write the students' nbgrader configuration into ``folder`` (readable by everyone,
    writable by its owner only): ``nbgrader_config.py``, and the server's and
    JupyterLab's settings that switch the lecturer's tools off. Return the files."""
    folder = Path(folder)
    text = students_config(course_id, exchange)
    folder.mkdir(parents=True, exist_ok=True)
    server = {
        "ServerApp": {"jpserver_extensions": dict.fromkeys(LECTURER_SERVER_EXTENSIONS, False)}
    }
    page = folder / "labconfig" / "page_config.json"  # other settings there are kept
    lab = json.loads(page.read_text()) if page.is_file() else {}
    lab.setdefault("disabledExtensions", {}).update(dict.fromkeys(LECTURER_LAB_PLUGINS, True))
    files = {
        folder / "nbgrader_config.py": text,
        folder / "jupyter_server_config.d" / "splinelab-students.json": json.dumps(server),
        page: json.dumps(lab, indent=1),
    }
    for path, content in files.items():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(content + ("\n" if not content.endswith("\n") else ""))
        path.chmod(0o644)
    for path in {folder, *(p.parent for p in files)}:
        path.chmod(0o755)
    return list(files)
