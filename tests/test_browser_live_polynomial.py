"""Lesson 02's live figures in JupyterLab in Chromium, where the page does more than draw:
a vertical-only drag keeps x in the page, the a₃ slider shows with 3 points only and a
new case brings its title, a click adds a point (the degree rises), and a switch of the
tangents' mode brings that mode's points, Runge's nodes stay where f puts them; the
kernel ends with the page's state."""

from __future__ import annotations

import numpy as np
import pytest
from browser_helpers import notebook, open_in_lab, run_all, wait_idle

pytestmark = pytest.mark.browser

FIGURES = "[...document.querySelectorAll('.splinelab-live')].map(e => e.__splinelab)"
POINTS = f"(i) => Array.from({FIGURES}[i].P.data)"
WHERE = f"""([i, j]) => {{
    const f = {FIGURES}[i];
    const box = f.panels[0].canvas.getBoundingClientRect();
    const [x, y] = f.pixel(0, f.P.data[2 * j], f.P.data[2 * j + 1]);
    return [box.left + x, box.top + y];
}}"""
ANSWERED = f"(i) => {{ const f = {FIGURES}[i]; return f.model.get('computed') >= f.revision; }}"

CELLS = [
    "import numpy as np\nfrom splinelab import widgets as sw\n"
    "five = np.array([[0, 0], [1, 2], [2, 1.5], [3, 2.5], [4, 0]], float)",
    "cubic = sw.explore_cubic_system(five[:4])\ncubic",
    "count = sw.explore_point_count(five)\ncount",
    "poly = sw.explore_polynomial(five[:4])\npoly",
    "tangents = sw.explore_tangents()\ntangents",
    "runge = sw.explore_runge(n=7)\nrunge",
]


def _settle(page, i: int) -> None:
    wait_idle(page)
    page.wait_for_function(ANSWERED, arg=i)
    wait_idle(page)


def _drag(page, i: int, j: int, dx: float, dy: float) -> None:
    x, y = page.evaluate(WHERE, [i, j])
    page.mouse.move(x, y)
    page.mouse.down()
    for s in range(1, 11):
        page.mouse.move(x + dx * s / 10, y + dy * s / 10)
    page.mouse.up()


def test_lesson_02_figures_in_the_page(lab, page):
    path = notebook(lab.folder_for("live-02-extras") / "extras.ipynb", CELLS)
    open_in_lab(page, lab, path)
    run_all(page, explorers=5)
    kernel = lab.kernel(path)
    figures = page.locator(".splinelab-live")
    try:
        # vertical drag only: the page keeps x, the kernel agrees
        figures.nth(0).scroll_into_view_if_needed()
        figures.nth(0).locator("input[type=checkbox]").check()
        _settle(page, 0)
        before = page.evaluate(POINTS, 0)
        _drag(page, 0, 1, 40, -30)
        _settle(page, 0)
        after = page.evaluate(POINTS, 0)
        assert after[2] == before[2]  # x of P_1
        assert after[3] != before[3]  # its y moved
        assert kernel.value("cubic.points.ravel().tolist()") == after
        assert kernel.value("cubic.params['vertical']") is True

        # the point count: the a3 slider with 3 points only, the title of each case
        figures.nth(1).scroll_into_view_if_needed()
        slider = figures.nth(1).locator("input[type=range]")
        assert slider.is_visible()
        figures.nth(1).locator("select").select_option("5")
        _settle(page, 1)
        page.wait_for_function(
            "() => document.querySelectorAll('.splinelab-live')[1]"
            ".querySelector('.splinelab-live-title').textContent === '5 points: least squares'"
        )
        assert not slider.is_visible()
        assert kernel.value("count.params['points']") == 5
        legend = figures.nth(1).locator(".splinelab-live-legend").inner_text()
        assert "residuals" in legend

        # a click on empty space adds a point: the degree rises
        figures.nth(2).scroll_into_view_if_needed()
        box = figures.nth(2).locator("canvas[tabindex]").bounding_box()
        page.mouse.click(box["x"] + box["width"] * 0.5, box["y"] + box["height"] * 0.12)
        page.wait_for_function(f"() => {FIGURES}[2].P.rows === 5")
        _settle(page, 2)
        assert kernel.value("poly.points.shape[0]") == 5
        assert kernel.value("poly.all_readouts['degree']") == 4

        # the tangents: another mode brings its own points, and back again
        figures.nth(3).scroll_into_view_if_needed()
        hermite = page.evaluate(POINTS, 3)
        figures.nth(3).locator("select").select_option("3 points + 1 derivative")
        page.wait_for_function(f"(p) => {FIGURES}[3].P.data[2] !== p", arg=hermite[2])
        _settle(page, 3)
        other = kernel.value("tangents.points.ravel().tolist()")
        assert page.evaluate(POINTS, 3) == other
        assert other == np.array([[0, 0], [2, 2], [4, 0], [4, 2]], float).ravel().tolist()
        figures.nth(3).locator("select").select_option("hermite")
        page.wait_for_function(f"(p) => {FIGURES}[3].P.data[2] === p", arg=hermite[2])
        _settle(page, 3)
        assert page.evaluate(POINTS, 3) == hermite

        # Runge's nodes are samples of f: a click says so, the keys move none of them
        figures.nth(4).scroll_into_view_if_needed()
        nodes = page.evaluate(POINTS, 4)
        page.mouse.click(*page.evaluate(WHERE, [4, 3]))
        status = figures.nth(4).locator(".splinelab-live-status")
        assert "samples of f" in status.inner_text()
        figures.nth(4).locator("canvas[tabindex]").first.focus()
        for key in ("]", "ArrowUp", "Shift+ArrowRight"):
            page.keyboard.press(key)
        assert page.evaluate(POINTS, 4) == nodes
        page.keyboard.press("Escape")
        everything = "(cubic, count, poly, tangents, runge)"
        assert kernel.value(f"[f.status for f in {everything}]") == [""] * 5
    finally:
        kernel.close()
