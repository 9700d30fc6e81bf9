"""Run lessons top to bottom in a fresh kernel, as "Restart kernel and run all" does.

    python tests/lesson_runner.py lessons/*.ipynb [--offline]

Used where the test suite itself cannot run: CI runs it in a virtual environment made
from binder/requirements.txt alone (no test extras), and tests/test_offline.py runs it with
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


def run(path: Path, timeout: int = 600) -> float:
    """Execute one lesson (in memory: the file is not touched); return the seconds it took."""
    start = time.perf_counter()
    notebook = execute_lesson(path, timeout)
    seconds = time.perf_counter() - start
    for index, cell in enumerate(notebook.cells):
        for output in cell.get("outputs", []):
            if output.get("output_type") == "stream" and output.get("name") == "stderr":
                raise SystemExit(f"{path.name}, cell {index}: wrote to stderr: {output['text']}")
    return seconds


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("lessons", nargs="+", type=Path)
    parser.add_argument(
        "--offline", action="store_true", help="first check that the network is unreachable"
    )
    args = parser.parse_args(argv)
    if args.offline:
        assert_offline()
    failures = 0
    for path in args.lessons:
        try:
            seconds = run(path)
        except CellExecutionError as error:
            failures += 1
            print(f"FAILED {path.name}:\n{error}", file=sys.stderr)
            continue
        print(f"ran {path.name} in {seconds:.1f} s")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
