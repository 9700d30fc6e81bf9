"""Run lessons top to bottom in a fresh kernel, as "Restart kernel and run all" does.

    python tests/lesson_runner.py lessons/*.ipynb [--offline] [--write]
        [--widget-state] [--save-to FOLDER]

With ``--write`` it saves each executed lesson back in place (sources, cell metadata and
slideshow settings kept; outputs replaced; no widget state): the way to store a lesson
after editing it, the same as "Restart kernel and run all" and save in JupyterLab.
With ``--widget-state`` every live figure also saves its state at the other values of its
choices, as the offline edition needs, and ``--save-to`` writes the executed lessons, with
their widgets' state, into a folder: the run that the tests share (tests/executed_lessons.py).

It also runs the lessons where the test suite cannot: CI runs it in a virtual environment
made from binder/requirements.txt alone (no test extras), and tests/test_offline.py with
every outbound connection refused (``--offline`` first checks that they are). A lesson
fails on an error in any cell or on anything written to stderr. Needs only splinelab and
what it depends on (nbclient comes with JupyterLab).
"""

from __future__ import annotations

import argparse
import socket
import sys
import time
from pathlib import Path

import nbformat
from nbclient.exceptions import CellExecutionError

from splinelab.offline_html import execute_lesson

# Addresses outside this machine that answer on any normal network.
PROBES = [("1.1.1.1", 443), ("8.8.8.8", 53), ("pypi.org", 443)]


def assert_offline() -> None:
    """Fail unless every outbound connection is refused (or unreachable)."""
    for host, port in PROBES:
        try:
            with socket.create_connection((host, port), timeout=3):
                pass
        except OSError:
            continue
        raise SystemExit(f"not offline: a connection to {host}:{port} succeeded")
    print(f"offline: connections to {', '.join(f'{h}:{p}' for h, p in PROBES)} refused")


def run(
    path: Path,
    timeout: int = 600,
    write: bool = False,
    widget_state: bool = False,
    save_to: Path | None = None,
) -> float:
    """Execute one lesson (in memory, unless ``write`` or ``save_to``); return the seconds
    it took."""
    start = time.perf_counter()
    notebook = execute_lesson(path, timeout, widget_state=widget_state)
    seconds = time.perf_counter() - start
    for index, cell in enumerate(notebook.cells):
        for output in cell.get("outputs", []):
            if output.get("output_type") == "stream" and output.get("name") == "stderr":
                raise SystemExit(f"{path.name}, cell {index}: wrote to stderr: {output['text']}")
    if save_to is not None:
        save_to.mkdir(parents=True, exist_ok=True)
        nbformat.write(notebook, save_to / path.name)
    if write:
        notebook.metadata.pop("widgets", None)
        nbformat.write(notebook, path)
    return seconds


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("lessons", nargs="+", type=Path)
    parser.add_argument(
        "--offline", action="store_true", help="first check that the network is unreachable"
    )
    parser.add_argument(
        "--write", action="store_true", help="save the executed lessons back in place"
    )
    parser.add_argument(
        "--widget-state",
        action="store_true",
        help="save the widgets' state, at every value of each figure's choices",
    )
    parser.add_argument(
        "--save-to", type=Path, default=None, help="write the executed lessons into this folder"
    )
    args = parser.parse_args(argv)
    if args.offline:
        assert_offline()
    failures = 0
    for path in args.lessons:
        try:
            seconds = run(
                path, write=args.write, widget_state=args.widget_state, save_to=args.save_to
            )
        except CellExecutionError as error:
            failures += 1
            print(f"FAILED {path.name}:\n{error}", file=sys.stderr)
            continue
        print(f"ran {path.name} in {seconds:.1f} s")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
