"""Benchmark: lesson 04's live figures in JupyterLab, against a bare ipympl figure.

    python tests/benchmarks/bench_live.py [--rounds 15] [--drag-seconds 5]

One JupyterLab server and one headless Chromium (Debian's, as in the browser tests) run,
in one page, in one session:

* ``live``: lesson 04's cardinal explorer as the lesson makes it, with its curvature comb
  on (the heaviest of the lesson's figures: curve, comb, tangents, handles, cursor);
* ``kernel-drawn``: the same curve in the kernel-drawn explorer (``explorers.
  CardinalExplorer``, ipympl), what lesson 04 showed before;
* ``bare``: an ipympl figure of the same curve, a FloatSlider whose observer calls
  ``set_data`` and ``draw_idle``: the baseline.

Latency is measured in the page, from the event's time stamp (keydown, mousemove) to the
first animation frame in which the figure's canvas pixels differ, for a mouse step of a
drag under way, an arrow key on the figure (the live one moves its selected point), and an
arrow key on the k slider. The subjects take turns, round after round (a change of load
on a shared machine hits all alike): read the medians and the ratios to the bare press.

Then each explorer is dragged continuously for ``--drag-seconds`` (a pointer step every
16 ms): the benchmark counts the pointer events and the frames drawn, and the CPU time
the kernel spent meanwhile (its share of one core).

Targets (issue 20): drag step, key press and slider step of the live figure at most 0.1×
the bare figure's slider press; every pointer event of a drag drawn; the kernel at most
5 % of a core while a student drags.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

TESTS = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(TESTS))
sys.path.insert(0, str(TESTS / "benchmarks"))
from bench_browser import PAGE_SCRIPT, front  # noqa: E402
from browser_helpers import SHARED, TIMEOUT_MS, notebook, open_in_lab, wait_idle  # noqa: E402

POINTS = [[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1.5], [7, 0]]

SETUP = (
    "%matplotlib widget\nimport os\nimport ipywidgets as w\nimport matplotlib.pyplot as plt\n"
    "import numpy as np\nimport splinelab as sl\nfrom splinelab import widgets as sw\n"
    "from splinelab.widgets.explorers import CardinalExplorer\n"
    f"points = np.array({POINTS}, float)"
)
LIVE = (
    "live = sw.explore_cardinal(points, k=0.5, comb=True)\n"
    "live.widget.add_class('bench-live')\nlive"
)
KERNEL = (
    "old = CardinalExplorer(points, k=0.5, comb=True)\nold.widget.add_class('bench-kernel')\nold"
)
BARE = """\
u = np.linspace(0, 1, 256)
with plt.ioff():
    figure, axes = plt.subplots(figsize=old.figure.get_size_inches())
(line,) = axes.plot(*sl.CardinalSpline(points, k=0.5)(u).T)
axes.plot(*points.T, "o")
bare = w.FloatSlider(value=0.5, min=-0.5, max=1.5, step=0.05, description="bare k")


def follow(change):
    line.set_data(*sl.CardinalSpline(points, k=change["new"])(u).T)
    figure.canvas.draw_idle()


bare.observe(follow, "value")
box = w.VBox([bare, figure.canvas])
box.add_class("bench-bare")
box"""

SUBJECTS = {"live": ".bench-live", "kernel-drawn": ".bench-kernel", "bare": ".bench-bare"}


def _settle(page, selector: str) -> None:
    wait_idle(page)
    page.evaluate("([s, q]) => window.bench.settle(s, q)", [selector, 300])


def _measure(page, selector: str, events: list, act) -> float:
    page.evaluate("([s, e]) => window.bench.arm(s, e)", [selector, events])
    act()
    page.wait_for_function("() => window.bench.result().done", timeout=TIMEOUT_MS)
    result = page.evaluate("() => window.bench.result()")
    _settle(page, selector)
    if result["timedOut"]:
        raise RuntimeError(f"{selector}: nothing changed")
    return result["t1"] - result["t0"]


def _point_on_screen(page, kernel, selector: str, i: int) -> tuple:
    if selector == ".bench-live":
        return tuple(page.evaluate(
            """(i) => { const f = document.querySelector('.bench-live').__splinelab;
                const b = f.panels[0].canvas.getBoundingClientRect();
                const [x, y] = f.pixel(0, f.P.data[2 * i], f.P.data[2 * i + 1]);
                return [b.left + x, b.top + y]; }""", i))  # fmt: skip
    canvas = page.locator(f"{selector} .jupyter-matplotlib-canvas-div canvas").first
    box = canvas.bounding_box()
    x, y, width, height = kernel.value(
        f"[*old.figure.axes[0].transData.transform(old.points[{i}]).tolist(),"
        " *old.figure.bbox.size.tolist()]"
    )
    scale = box["width"] / width
    return box["x"] + x * scale, box["y"] + (height - y) * scale


def drag_step(page, kernel, selector: str, step: int) -> float:
    start = _point_on_screen(page, kernel, selector, 3)
    page.mouse.move(*start)
    page.mouse.down()
    page.mouse.move(start[0] + step / 2, start[1] - step / 2)
    _settle(page, selector)
    if selector == ".bench-live" and not page.evaluate(
        "() => document.querySelector('.bench-live').__splinelab.drag !== null"
    ):
        page.mouse.up()
        raise RuntimeError(f"the press at {start} took no point of the live figure")
    # t0 is the pointer event (a live figure's press cancels the mouse events that follow)
    ms = _measure(
        page,
        selector,
        ["pointermove", "mousemove"],
        lambda: page.mouse.move(start[0] + step, start[1] - step),
    )
    page.mouse.up()
    _settle(page, selector)
    return ms


def slider_press(page, selector: str, key: str) -> float:
    if selector == ".bench-live":
        handle = page.locator(f"{selector} input[type=range]").first
    else:
        handle = page.locator(f"{selector} .noUi-handle").first
    handle.focus()
    return _measure(page, selector, ["keydown"], lambda: page.keyboard.press(key))


def key_move(page, key: str) -> float:
    page.locator(".bench-live canvas[tabindex]").focus()
    return _measure(page, ".bench-live", ["keydown"], lambda: page.keyboard.press(key))


def continuous_drag(page, kernel, selector: str, seconds: float) -> dict:
    """Drag for ``seconds`` with a step every 16 ms: steps, frames, the kernel's CPU."""
    start = _point_on_screen(page, kernel, selector, 2)
    frames = (
        "() => Number(document.querySelector('.bench-live').dataset.frames)"
        if selector == ".bench-live" else None
    )  # fmt: skip
    before = page.evaluate(frames) if frames else None
    cpu = kernel.value("sum(os.times()[:2])")
    wall = time.perf_counter()
    page.mouse.move(*start)
    page.mouse.down()
    steps = 0
    while time.perf_counter() - wall < seconds:
        steps += 1
        phase = (steps % 60) / 60 * 2 * math.pi  # round and round, 40 by 25 px
        page.mouse.move(start[0] + 40 * (1 - math.cos(phase)), start[1] - 25 * math.sin(phase))
        page.wait_for_timeout(16)
    page.mouse.up()
    elapsed = time.perf_counter() - wall
    wait_idle(page)
    used = kernel.value("sum(os.times()[:2])") - cpu
    drawn = page.evaluate(frames) - before if frames else None
    return {"steps": steps, "frames": drawn, "kernel_share": used / elapsed}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--drag-seconds", type=float, default=5.0)
    args = parser.parse_args(argv)
    lab = SHARED.lab()
    path = notebook(lab.folder_for("bench-live") / "bench.ipynb", [SETUP, LIVE, KERNEL, BARE])
    page = SHARED.browser().new_context(viewport={"width": 1400, "height": 1000}).new_page()
    try:
        open_in_lab(page, lab, path)
        page.evaluate("window.jupyterapp.commands.execute('runmenu:run-all')")
        for selector in SUBJECTS.values():
            page.wait_for_selector(f"{selector} canvas", timeout=TIMEOUT_MS)
        wait_idle(page)
        page.wait_for_timeout(1500)
        page.evaluate(PAGE_SCRIPT)
        front(page)
        kernel = lab.kernel(path)
        times: dict[str, list] = {}
        for r in range(args.rounds):
            for name, selector in SUBJECTS.items():
                page.evaluate("(s) => document.querySelector(s).scrollIntoView()", selector)
                key = "ArrowRight" if r % 2 == 0 else "ArrowLeft"
                times.setdefault(f"{name} slider press", []).append(
                    slider_press(page, selector, key)
                )
                if name != "bare":
                    step = 8 if r % 2 == 0 else -8
                    times.setdefault(f"{name} drag step", []).append(
                        drag_step(page, kernel, selector, step)
                    )
                if name == "live":
                    times.setdefault("live key moves a point", []).append(key_move(page, key))
        baseline = statistics.median(times["bare slider press"])
        print(f"{'what':34} {'median ms':>10} {'× bare press':>13}  (n = {args.rounds})")
        for what, values in times.items():
            median = statistics.median(values)
            print(f"{what:34} {median:10.1f} {median / baseline:13.3f}")
        for name in ("live", "kernel-drawn"):
            selector = SUBJECTS[name]
            page.evaluate("(s) => document.querySelector(s).scrollIntoView()", selector)
            drag = continuous_drag(page, kernel, selector, args.drag_seconds)
            frames = "" if drag["frames"] is None else f", {drag['frames']} frames drawn"
            print(
                f"{name}: a {args.drag_seconds:.0f} s drag of {drag['steps']} pointer steps"
                f"{frames}; the kernel busy {100 * drag['kernel_share']:.1f} % of a core"
            )
        kernel.close()
    finally:
        SHARED.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
