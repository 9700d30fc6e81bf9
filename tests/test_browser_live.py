"""The lessons' live figures in JupyterLab in Chromium: what the page drew is the core's.

For every figure of every lesson in ``LIVE_LESSONS``: after mouse drags, keyboard moves and
slider steps (where a figure has points to drag, sliders), the arrays the page drew equal
the kernel's layers at the kernel's state to 1e-12 (relative), and the kernel ends with
the page's points; every pointer event of a drag is drawn; the keyboard selects and moves
points, Esc hands the keys back, a mouse drag takes no focus.
"""

from __future__ import annotations

import json

import nbformat
import numpy as np
import pytest
from browser_helpers import ROOT, open_in_lab, run_all, wait_idle

pytestmark = pytest.mark.browser

#: the lessons with live figures (drawn in the page): each of them is checked
LIVE_LESSONS = [
    "00_introduction",
    "01_linear",
    "02_polynomial",
    "03_bezier",
    "04_cardinal",
    "05_applications",
    "06_c2_splines",
]

FIGURES = "[...document.querySelectorAll('.splinelab-live')].map(e => e.__splinelab)"

#: the arrays figure i drew last: {layer: {at, from}} as nested lists, and its points
DRAWN = f"""(i) => {{
    const f = {FIGURES}[i];
    const out = {{}};
    for (const [name, v] of Object.entries(f.result.layers)) {{
        out[name] = {{}};
        for (const key of ['at', 'from', 'values'])
            if (v[key]) out[name][key] = Array.from(v[key].data);
    }}
    return {{layers: out, points: Array.from(f.P.data), frames: f.frames,
             revision: f.revision}};
}}"""

#: where point j of figure i is on the screen
WHERE = f"""([i, j]) => {{
    const f = {FIGURES}[i];
    const panel = f.panels.findIndex(p => p.draggable);
    const box = f.panels[panel].canvas.getBoundingClientRect();
    const [x, y] = f.pixel(panel, f.P.data[2 * j], f.P.data[2 * j + 1]);
    return [box.left + x, box.top + y];
}}"""


def _lesson(lab, name: str) -> tuple:
    lesson = nbformat.read(ROOT / "lessons" / f"{name}.ipynb", as_version=4)
    figures = [c for c in lesson.cells if c.cell_type == "code" and "sw.explore_" in c.source]
    for cell in figures:  # name each figure: the kernel is asked about it by name
        cell.source = cell.source.replace("sw.explore_", "figure = sw.explore_", 1)
        # a figure another lesson's port owns may still be kernel-drawn: only live ones
        cell.source += "\nif isinstance(figure, LiveFigure):\n    FIGURES.append(figure)\nfigure"
    setup = next(c for c in lesson.cells if c.cell_type == "code")
    setup.source += (
        "\nfrom splinelab.widgets.live import LiveFigure\n"
        "FIGURES = []\n"
        "def drawn(f):\n"
        "    from splinelab.widgets.live import evaluate_scene\n"
        "    layers = evaluate_scene(f.current_scene, f.points, f.params)['layers']\n"
        "    return {'points': f.points.ravel().tolist(), 'layers': {n: {k: v.ravel().tolist()"
        " for k, v in layer.items()} for n, layer in layers.items()},"
        "            'baseline': [l['name'] for l in f.current_scene['layers']"
        "                         if any(f'\"op\": \"{op}\"' in __import__('json').dumps(l)"
        "                                for op in ('changed', 'moved'))]}"
    )
    path = lab.folder_for(f"live-{name}") / "live.ipynb"
    nbformat.write(lesson, path)
    return path, len(figures)


def _agree(page, kernel, i: int) -> None:
    """The page's drawing of figure ``i`` is the kernel's, at the kernel's state."""
    wait_idle(page)
    page.wait_for_function(
        f"(i) => {{ const f = {FIGURES}[i]; return f.model.get('computed') >= f.revision; }}",
        arg=i,
    )
    drawn = page.evaluate(DRAWN, i)
    expected = kernel.value(f"drawn(FIGURES[{i}])")
    np.testing.assert_array_equal(drawn["points"], expected["points"])  # the page's points
    scale = max(1.0, float(np.abs(expected["points"]).max()))
    for name, layer in expected["layers"].items():
        if name in expected["baseline"]:  # compared with the drag's start: only the page
            continue  # holds it
        for key, values in layer.items():
            np.testing.assert_allclose(
                drawn["layers"][name][key], values, rtol=1e-12, atol=1e-12 * scale,
                err_msg=f"figure {i}, layer {name}",
            )  # fmt: skip


def _slider_step(page, i: int) -> None:
    """A step of figure ``i``'s first visible slider, by the keyboard (if it has one)."""
    sliders = page.locator(".splinelab-live").nth(i).locator("input[type=range]:visible")
    if sliders.count():
        sliders.first.focus()
        page.keyboard.press("ArrowLeft")


@pytest.mark.parametrize("name", LIVE_LESSONS)
def test_every_figure_draws_the_kernels_state(lab, page, name):
    path, count = _lesson(lab, name)
    open_in_lab(page, lab, path)
    run_all(page, explorers=count)
    kernel = lab.kernel(path)
    rng = np.random.default_rng(4)
    try:
        count = kernel.value("len(FIGURES)")  # the live ones
        assert count > 0
        assert page.evaluate(f"() => {FIGURES}.length") == count
        # with a kernel, a figure waits for its answers: it never says it has none
        assert page.evaluate(f"() => {FIGURES}.map(f => f.offline)") == [False] * count
        for i in range(count):
            page.evaluate(f"(i) => {FIGURES}[i].root.scrollIntoView()", i)
            wait_idle(page)
            n = len(page.evaluate(DRAWN, i)["points"]) // 2
            fixed = kernel.value(f"FIGURES[{i}].current_scene['fixed']")
            fixed = set(range(n)) if fixed == "all" else set(fixed)  # "all": none drags
            free = [j for j in range(n) if j not in fixed]
            draggable = page.evaluate(f"(i) => {FIGURES}[i].panels.some(p => p.draggable)", i)
            if free and draggable:
                _drag_and_keys(page, kernel, i, free, rng)
            _slider_step(page, i)
            _agree(page, kernel, i)
        status = kernel.value("[f.status for f in FIGURES]")
        assert status == [""] * count, json.dumps(status)
    finally:
        kernel.close()


def _drag_and_keys(page, kernel, i: int, free: list, rng) -> None:
    """A mouse drag of a free point of figure ``i``, then the keyboard moves one."""
    # a continuous drag of 30 pointer steps: every one is drawn
    j = int(rng.choice(free))
    start = page.evaluate(WHERE, [i, j])
    frames = page.evaluate(DRAWN, i)["frames"]
    page.mouse.move(*start)
    page.mouse.down()
    for s in range(1, 31):
        page.mouse.move(start[0] + 2 * s, start[1] - 1.5 * s)
    page.mouse.up()
    drawn = page.evaluate(DRAWN, i)
    assert drawn["frames"] - frames >= 30, f"figure {i}: not every step was drawn"
    assert page.evaluate(f"(i) => document.activeElement !== {FIGURES}[i].panels[0].canvas", i), (
        "a mouse drag took the focus (Space and Esc would not reach the slideshow)"
    )
    _agree(page, kernel, i)
    # the keyboard: Tab to the figure, ] picks the next point, the arrows move it
    canvas = page.locator(".splinelab-live").nth(i).locator("canvas[tabindex]").first
    canvas.focus()
    before = page.evaluate(DRAWN, i)["points"]
    page.keyboard.press("]")
    page.keyboard.press("ArrowRight")
    page.keyboard.press("Shift+ArrowUp")
    after = page.evaluate(DRAWN, i)["points"]
    assert sum(a != b for a, b in zip(before, after)) == 2, (
        f"figure {i}: the keys moved no point, or more than one"
    )
    label = canvas.get_attribute("aria-activedescendant")
    assert label, "no point is selected for a screen reader"
    # the point's name (P₀, a, q₁, …) and its coordinates
    assert " at (" in page.locator(f"#{label}").text_content()
    page.keyboard.press("Escape")
    assert page.evaluate("() => document.activeElement?.tagName") != "CANVAS"
