"""In a real browser: the understanding questions work without a kernel and without network.

- a stored notebook opened in JupyterLab (untrusted, no kernel run): a choice opens and says
  whether it is right; a number shows its folded answer, and no script runs;
- after Run All (trusted output): a number gets its box, and Check says right, or names the
  mistake;
- a standalone page with every network request refused (as in the offline HTML edition):
  the same, and nothing is requested.
"""

from __future__ import annotations

import nbformat
import pytest
from nbclient import NotebookClient
from test_browser import (
    ARTIFACTS,
    _requirements,
    jupyter_lab,
    keep_failure,
    launch_chromium,
    open_notebook,
)

from splinelab.exercises import quiz

pytestmark = pytest.mark.browser

NUMBER, CHOICE = "02.singular_slope", "03.global"


def _stored_notebook(path, tmp_path):
    cells = [
        "from splinelab import exercises as ex",
        f'ex.quiz("{NUMBER}")',
        f'ex.quiz("{CHOICE}")',
    ]
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3"}
    NotebookClient(notebook, timeout=120, resources={"metadata": {"path": str(tmp_path)}}).execute()
    nbformat.write(notebook, path)  # unsigned: JupyterLab opens it untrusted


def _check(page, box, value):
    box.locator("input").fill(value)
    box.locator("button").click()
    return box.locator("span").last.inner_text()


def _choose(box, option):
    details = box.locator("details").nth(option)
    details.locator("summary").click()
    return details.inner_text()


def test_questions_in_jupyterlab_before_and_after_run_all(tmp_path):
    sync_playwright = _requirements()
    _stored_notebook(tmp_path / "quiz.ipynb", tmp_path)
    with jupyter_lab(tmp_path) as (base, token, _), sync_playwright() as playwright:
        context = launch_chromium(playwright, tmp_path / "chromium-profile")
        page = context.new_page()
        try:
            open_notebook(page, base, token, "quiz.ipynb")
            number = page.locator(".splinelab-quiz", has_text="no unique solution")
            choice = page.locator(".splinelab-quiz", has_text="inner control point")
            number.wait_for()
            # stored output, untrusted: no script ran, the folded answer is there instead
            assert number.locator("input").count() == 0
            assert number.locator("details").count() == 1
            assert "✘ Not this one." in _choose(choice, 0)
            assert "✔ Right." in _choose(choice, quiz(CHOICE).answer)

            page.evaluate("window.jupyterapp.commands.execute('runmenu:run-all')")
            number = page.locator(".splinelab-quiz", has_text="no unique solution")
            number.locator("input").wait_for()
            assert number.locator("details").count() == 0
            assert "is regular" in _check(page, number, "1/2")
            assert _check(page, number, "0.2113").startswith("✔ Right")
            choice = page.locator(".splinelab-quiz", has_text="inner control point")
            assert "✔ Right." in _choose(choice, quiz(CHOICE).answer)
        except Exception:
            keep_failure(page, tmp_path, "quiz-jupyterlab-failure")
            raise
        finally:
            context.close()


def test_questions_on_a_page_without_network(tmp_path):
    sync_playwright = _requirements()
    body = quiz(NUMBER)._repr_html_() + quiz(CHOICE)._repr_html_()
    (tmp_path / "page.html").write_text(f"<!doctype html><meta charset='utf-8'><body>{body}</body>")
    with sync_playwright() as playwright:
        context = launch_chromium(playwright, tmp_path / "chromium-profile")
        page = context.new_page()
        requested = []

        def refuse(route):
            requested.append(route.request.url)
            route.abort()

        page.route("http*://**", refuse)
        errors = []
        page.on("pageerror", lambda error: errors.append(str(error)))
        try:
            page.goto((tmp_path / "page.html").as_uri())
            number = page.locator(".splinelab-quiz", has_text="no unique solution")
            number.locator("input").wait_for()
            assert "Type a number" in _check(page, number, "four")
            assert "is regular" in _check(page, number, "1/2")
            assert _check(page, number, "0.2113").startswith("✔ Right")
            choice = page.locator(".splinelab-quiz", has_text="inner control point")
            assert "✘ Not this one." in _choose(choice, 2)
            assert requested == []
            assert errors == []
        except Exception:
            ARTIFACTS.mkdir(exist_ok=True)
            page.screenshot(path=str(ARTIFACTS / "quiz-page-failure.png"), full_page=True)
            raise
        finally:
            context.close()
