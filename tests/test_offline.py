"""The offline classroom: with splinelab installed, the lessons need no network.

Every lesson runs top to bottom in a fresh kernel inside a network namespace of its own
(``unshare --net``), where only the loopback device exists: every outbound connection is
refused, and the runner first checks that it is. Needs util-linux's unshare and iproute2's
ip (Debian has both) and the right to make the namespace (root, or unprivileged user
namespaces); without them the test is skipped, except in CI, where it fails. That run is
the session's one run of the lesson (tests/executed_lessons.py): the offline edition
(tests/test_offline_html.py) is built from the same executed notebooks.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LESSONS = sorted((ROOT / "lessons").glob("[0-9][0-9]_*.ipynb"))


def _missing(reason: str):
    if os.environ.get("CI"):
        pytest.fail(f"{reason} (CI is set: the offline test must run here)")
    pytest.skip(reason)


@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_every_lesson_runs_with_outbound_connections_refused(executed_lessons, lesson):
    # one lesson per test, so that the lessons run in parallel under pytest-xdist; the run
    # is the session's one of the lesson (tests/executed_lessons.py), which the offline
    # edition is built from too
    run = executed_lessons(lesson)
    if not run.offline:
        _missing(run.why_not_offline)
    assert run.returncode == 0, run.report
    assert "offline: connections to" in run.stdout, run.report
    assert f"ran {lesson.name}" in run.stdout, run.report


def test_the_runner_notices_a_network_that_answers(monkeypatch):
    # The check above is only worth something if the runner would notice a live network.
    sys.path.insert(0, str(ROOT / "tests"))
    try:
        import lesson_runner
    finally:
        sys.path.remove(str(ROOT / "tests"))

    class Connection:
        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return False

    monkeypatch.setattr(lesson_runner.socket, "create_connection", lambda *a, **k: Connection())
    with pytest.raises(SystemExit, match="not offline"):
        lesson_runner.assert_offline()


@pytest.mark.browser
def test_jupyterlab_runs_a_lesson_without_asking_the_network(lab, browser):
    # The browser side of the classroom: JupyterLab, the widgets and anywidget come from the
    # local server; every request to another host is recorded and refused.
    from browser_helpers import keep_failure, open_in_lab, run_all

    lesson = ROOT / "lessons" / "03_bezier.ipynb"
    copy = lab.folder_for("offline") / lesson.name
    shutil.copy(lesson, copy)
    explorers = lesson.read_text().count('"application/vnd.jupyter.widget-view+json"')
    refused = []

    def only_this_machine(route):
        host = route.request.url.split("/")[2].split(":")[0]
        if host in {"127.0.0.1", "localhost"}:
            route.continue_()
        else:
            refused.append(route.request.url)
            route.abort()

    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    try:
        context.route("**/*", only_this_machine)
        page = context.new_page()
        try:
            open_in_lab(page, lab, copy)
            run_all(page, explorers)
        except Exception:
            keep_failure(page, lab.folder, "offline-lab-failure")
            raise
        # every figure drew its canvases, with ink on them (drawn in the page from what
        # the local kernel sent)
        drawn = page.evaluate(
            """() => [...document.querySelectorAll('.splinelab-live')].filter((f) =>
                [...f.querySelectorAll('canvas')].some((c) => c.width > 0 && c.getContext('2d')
                    .getImageData(0, 0, c.width, c.height).data.some((v, i) => i % 4 === 3 && v))
            ).length"""
        )
        formulas = page.locator("mjx-container").count()
    finally:
        context.close()
    assert refused == [], f"JupyterLab asked the network for {refused}"
    assert drawn == explorers
    assert formulas > 0
