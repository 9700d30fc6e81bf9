"""python -m splinelab.classroom build-course <dir> | hub-setup | link <hub>"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .course import DEFAULT_TIMEOUT, EXCHANGE, build_course
from .hub import STUDENTS_CONFIG, make_exchange, students_config, write_students_config
from .links import REPOSITORY, nbgitpuller_link


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m splinelab.classroom")
    commands = parser.add_subparsers(dest="command", required=True)
    build = commands.add_parser(
        "build-course",
        help="write the nbgrader course folder: config and one assignment per lesson",
    )
    build.add_argument("directory", type=Path)
    build.add_argument("lessons", nargs="*", type=Path, help="lesson notebooks (default: all)")
    build.add_argument("--course-id", default="splinelab")
    build.add_argument(
        "--timeout", type=int, default=DEFAULT_TIMEOUT, help="seconds a cell may run when grading"
    )
    build.add_argument(
        "--seed",
        type=int,
        default=None,
        help="the hidden cases' random seed (default: the course's own, kept in grading/seed)",
    )
    build.add_argument(
        "--grading-account",
        default="splinelab-grader",
        help="the account that runs the submissions when grading ('none': the lecturer's, "
        "for a trial only)",
    )
    build.add_argument(
        "--grading-python",
        default=None,
        help="the students' Python that runs the submissions (default: this one)",
    )
    build.add_argument(
        "--exchange", default=EXCHANGE, help=f"the hub's nbgrader exchange (default {EXCHANGE})"
    )
    setup = commands.add_parser(
        "hub-setup",
        help="as root, once: create the nbgrader exchange and write the students' nbgrader "
        "configuration",
    )
    setup.add_argument("--course-id", default="splinelab")
    setup.add_argument("--exchange", type=Path, default=Path(EXCHANGE))
    setup.add_argument(
        "--config-dir",
        type=Path,
        default=STUDENTS_CONFIG,
        help=f"where the students' servers read it (default {STUDENTS_CONFIG}; another "
        "folder: set SPLINELAB_HUB_STUDENTS_CONFIG for the hub)",
    )
    link = commands.add_parser("link", help="print the nbgitpuller link for a JupyterHub")
    link.add_argument("hub", help="the hub's address, e.g. https://hub.example.edu")
    link.add_argument("--repo", default=REPOSITORY)
    link.add_argument("--branch", default="main")
    link.add_argument("--lesson", help="open this lesson, e.g. 01_linear.ipynb")
    args = parser.parse_args(argv)
    try:
        if args.command == "build-course":
            for path in build_course(
                args.directory,
                args.lessons or None,
                args.course_id,
                args.timeout,
                args.seed,
                None if args.grading_account == "none" else args.grading_account,
                args.grading_python,
                args.exchange,
            ):
                print(path)
            print(f"nbgrader course folder: {args.directory} (run nbgrader inside it)")
        elif args.command == "hub-setup":
            students_config(args.course_id, args.exchange)  # a bad id changes nothing
            print(f"nbgrader exchange: {make_exchange(args.exchange)}")
            for path in write_students_config(args.config_dir, args.course_id, args.exchange):
                print(path)
        else:
            print(nbgitpuller_link(args.hub, args.repo, args.branch, args.lesson))
    except (ValueError, ImportError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
