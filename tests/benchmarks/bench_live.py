"""Benchmark: the lessons' live figures in JupyterLab, against a bare ipympl figure.

    python -m pip install -e ".[bench]"  # ipympl, for the bare baseline
    python tests/benchmarks/bench_live.py [--rounds 15] [--drag-seconds 5]
    python tests/benchmarks/bench_live.py --every-lesson [--rounds 15] [--drag-seconds 5]

One JupyterLab server and one headless Chromium (Debian's, as in the browser tests) run,
in one page, in one session:

* ``live``: lesson 04's cardinal explorer as the lesson makes it, with its curvature comb
  on (the heaviest of the lesson's figures: curve, comb, tangents, handles, cursor);
* ``bare``: an ipympl figure of the same curve, a FloatSlider whose observer calls
  ``set_data`` and ``draw_idle``: the baseline.

Latency is measured in the page, from the event's time stamp (keydown, mousemove) to the
first animation frame in which the figure's canvas pixels differ, for a mouse step of a
drag under way, an arrow key on the figure (the live one moves its selected point), and an
arrow key on the k slider. The subjects take turns, round after round (a change of load
on a shared machine hits all alike): read the medians and the ratios to the bare press.

Then each explorer is dragged continuously for ``--drag-seconds`` (pointer steps as fast
as the browser takes them): the benchmark counts the pointer events and the frames drawn,
and the CPU time the kernel spent meanwhile (its share of one core).

``--every-lesson`` measures instead the heaviest figure of each lesson (``LESSONS``, as the
lesson makes it) beside the bare figure, in the same way: a drag step, a key that moves a
point and a step of a slider the page computes, each against the bare figure's press,
and, with ``--drag-seconds``, a continuous drag of each (frames drawn, the kernel's share).
Beside them, the browser's own floor for a drag step: a bare canvas in the same page that
draws at the pointer event, with no figure and no kernel (a drag step cannot show sooner).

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
from browser_helpers import SHARED, TIMEOUT_MS, notebook, open_in_lab, wait_idle  # noqa: E402
from page_timing import PAGE_SCRIPT, front  # noqa: E402

POINTS = [[0, 0], [1, 2], [3, 2.5], [4, 0.5], [6, 1.5], [7, 0]]

SETUP = (
    "%matplotlib widget\nimport os\nimport ipywidgets as w\nimport matplotlib.pyplot as plt\n"
    "import numpy as np\nimport splinelab as sl\nfrom splinelab import widgets as sw\n"
    f"points = np.array({POINTS}, float)"
)
LIVE = (
    "live = sw.explore_cardinal(points, k=0.5, comb=True)\n"
    "live.widget.add_class('bench-live')\nlive"
)
BARE = """\
u = np.linspace(0, 1, 256)
with plt.ioff():
    figure, axes = plt.subplots(figsize=(9, 5.4))  # as wide as a lesson's figure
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

SUBJECTS = {"live": ".bench-live", "bare": ".bench-bare"}

_OVAL = (
    "angle = np.array([0, 0.4, 1.0, 1.3, 2.1, 2.6, 3.0, 3.5, 4.3, 4.6, 5.2, 5.8])\n"
    "radius = np.array([4, 3.6, 4.2, 3.0, 3.8, 4.4, 3.5, 4.0, 3.2, 4.5, 3.9, 4.1])\n"
    "oval = np.column_stack([radius * np.cos(angle), 0.7 * radius * np.sin(angle)])\n"
)
_WAVE = "wave = np.array([[0, 0], [1, 1.6], [2, 0.6], [3, 2.2], [4, 1], [5, 2.4], [6, 0.8]])\n"
#: the heaviest figure of each lesson, as the lesson makes it (the most panels and layers)
LESSONS = {
    "00 the G2 join": "sw.explore_continuity(mode='G2')",
    "01 the speed's jumps": "sw.explore_speed_jump(np.array("
    "[[0, 0], [0.5, 1], [3, 2], [4, 0.5], [7, 1]], float))",
    "02 the polynomial, x(t), y(t)": "sw.explore_polynomial(points[:5])",
    "03 de Casteljau": "sw.explore_bezier(points[:4], t=0.25)",
    "04 cardinal with its comb": "sw.explore_cardinal(points, k=0.5, comb=True)",
    "05 the rollercoaster": _OVAL + "sw.explore_rollercoaster(oval, comb=True)",
    "06 the trilemma": _WAVE + "sw.explore_trilemma(wave)",
}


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


def _is_live(selector: str) -> bool:
    return selector.startswith(".bench-live")


def _free_point(page, selector: str, i: int) -> int:
    """The i-th point of a live figure that can be dragged (counting round)."""
    return page.evaluate(
        """([s, i]) => { const f = document.querySelector(s).__splinelab;
            const fixed = new Set(f.scene.fixed || []);
            const free = [...Array(f.P.rows).keys()].filter((j) => !fixed.has(j));
            return free[i % free.length]; }""",
        [selector, i],
    )


def _point_on_screen(page, kernel, selector: str, i: int) -> tuple:
    if _is_live(selector):
        point = _free_point(page, selector, i)
        return tuple(page.evaluate(
            """([s, i]) => { const f = document.querySelector(s).__splinelab;
                const panel = (f.scene.drag_panels || [0])[0];
                const b = f.panels[panel].canvas.getBoundingClientRect();
                const [x, y] = f.pixel(panel, f.P.data[2 * i], f.P.data[2 * i + 1]);
                return [b.left + x, b.top + y]; }""", [selector, point]))  # fmt: skip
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
    if _is_live(selector) and not page.evaluate(
        "(s) => document.querySelector(s).__splinelab.drag !== null", selector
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


#: the browser's own floor for a drag step: a bare canvas in the same page that draws a
#: square where the pointer is, at the pointer event itself (no figure, no kernel)
FLOOR_CANVAS = """() => {
    const box = document.createElement('div');
    box.className = 'bench-floor';
    box.style.cssText = 'position: fixed; right: 8px; bottom: 8px; z-index: 10000;';
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = 160;
    canvas.style.cssText = 'width: 160px; height: 160px; background: #fff; touch-action: none;';
    box.append(canvas);
    document.body.append(box);
    const context = canvas.getContext('2d');
    let down = null;
    const draw = (e) => {
        context.fillStyle = '#fff'; context.fillRect(0, 0, 160, 160);
        context.fillStyle = '#d55e00'; context.fillRect(e.offsetX - 6, e.offsetY - 6, 12, 12);
    };
    canvas.addEventListener('pointerdown', (e) => {
        down = e.pointerId; canvas.setPointerCapture(e.pointerId); e.preventDefault(); draw(e);
    });
    canvas.addEventListener('pointerup', () => { down = null; });
    const move = (e) => { if (down === e.pointerId) draw(e); };
    const raw = 'onpointerrawupdate' in window ? 'pointerrawupdate' : 'pointermove';
    canvas.addEventListener(raw, move);
}"""


def floor_step(page, step: int) -> float:
    """A drag step of the bare canvas (:data:`FLOOR_CANVAS`): the first animation frame
    after a mouse step, as the browser schedules it."""
    box = page.locator(".bench-floor canvas").bounding_box()
    start = (box["x"] + 80, box["y"] + 80)
    page.mouse.move(*start)
    page.mouse.down()
    page.mouse.move(start[0] + step / 2, start[1] - step / 2)
    _settle(page, ".bench-floor")
    ms = _measure(
        page,
        ".bench-floor",
        ["pointermove", "mousemove"],
        lambda: page.mouse.move(start[0] + step, start[1] - step),
    )
    page.mouse.up()
    return ms


def slider_press(page, selector: str, key: str) -> float:
    if _is_live(selector):  # a slider the page computes (t, k, …)
        slider = page.evaluate(
            """(s) => { const f = document.querySelector(s).__splinelab;
                const found = Object.values(f.inputs)
                    .find(({c}) => c.kind === 'slider' && c.page);
                return found ? found.input.id : null; }""",
            selector,
        )
        if slider is None:
            return math.nan
        handle = page.locator(f"#{slider}")
    else:
        handle = page.locator(f"{selector} .noUi-handle").first
    handle.focus()
    return _measure(page, selector, ["keydown"], lambda: page.keyboard.press(key))


def key_move(page, key: str, selector: str = ".bench-live") -> float:
    page.locator(f"{selector} canvas[tabindex]").first.focus()
    if page.evaluate("(s) => document.querySelector(s).__splinelab.selected === null", selector):
        page.keyboard.press("]")  # every point fixed: no key moves one
        if page.evaluate(
            "(s) => document.querySelector(s).__splinelab.selected === null", selector
        ):
            return math.nan
        _settle(page, selector)
    return _measure(page, selector, ["keydown"], lambda: page.keyboard.press(key))


def continuous_drag(page, kernel, selector: str, seconds: float) -> dict:
    """Drag for ``seconds`` with a step every 16 ms: steps, frames, the kernel's CPU."""
    start = _point_on_screen(page, kernel, selector, 2)
    frames = (
        f"() => Number(document.querySelector('{selector}').dataset.frames)"
        if _is_live(selector) else None
    )  # fmt: skip
    before = page.evaluate(frames) if frames else None
    cpu = kernel.value("sum(os.times()[:2])")
    wall = time.perf_counter()
    page.mouse.move(*start)
    page.mouse.down()
    steps = 0
    while time.perf_counter() - wall < seconds:  # as fast as the browser takes them
        steps += 4
        phase = (steps % 240) / 240 * 2 * math.pi  # round and round, 40 by 25 px
        x, y = start[0] + 40 * (1 - math.cos(phase)), start[1] - 25 * math.sin(phase)
        page.mouse.move(x, y, steps=4)
    page.mouse.up()
    elapsed = time.perf_counter() - wall
    wait_idle(page)
    used = kernel.value("sum(os.times()[:2])") - cpu
    drawn = page.evaluate(frames) - before if frames else None
    return {"steps": steps, "frames": drawn, "kernel_share": used / elapsed}


def every_lesson(rounds: int, drag_seconds: float = 0.0) -> None:
    """The heaviest figure of every lesson beside the bare figure, round after round."""
    lab = SHARED.lab()
    cells = [SETUP]
    for k, make in enumerate(LESSONS.values()):
        *before, last = make.split("\n")
        cells.append(
            "\n".join(
                [*before, f"f{k} = {last}", f"f{k}.widget.add_class('bench-live-{k}')", f"f{k}"]
            )
        )
    cells.append(BARE)
    path = notebook(lab.folder_for("bench-lessons") / "bench.ipynb", cells)
    page = SHARED.browser().new_context(viewport={"width": 1400, "height": 1000}).new_page()
    subjects = {name: f".bench-live-{k}" for k, name in enumerate(LESSONS)}
    try:
        open_in_lab(page, lab, path)
        page.evaluate("window.jupyterapp.commands.execute('runmenu:run-all')")
        for selector in [*subjects.values(), ".bench-bare"]:
            page.wait_for_selector(f"{selector} canvas", timeout=TIMEOUT_MS)
        wait_idle(page)
        page.wait_for_timeout(1500)
        page.evaluate(PAGE_SCRIPT)
        page.evaluate(FLOOR_CANVAS)
        front(page)
        kernel = lab.kernel(path)
        times: dict[str, dict[str, list]] = {name: {} for name in [*subjects, "bare"]}
        for r in range(rounds):
            key = "ArrowRight" if r % 2 == 0 else "ArrowLeft"
            page.evaluate("() => document.querySelector('.bench-bare').scrollIntoView()")
            times["bare"].setdefault("slider", []).append(slider_press(page, ".bench-bare", key))
            times["bare"].setdefault("floor", []).append(floor_step(page, 8 if r % 2 == 0 else -8))
            for name, selector in subjects.items():
                page.evaluate("(s) => document.querySelector(s).scrollIntoView()", selector)
                row = times[name]
                row.setdefault("drag", []).append(
                    drag_step(page, kernel, selector, 8 if r % 2 == 0 else -8)
                )
                row.setdefault("key", []).append(key_move(page, key, selector))
                row.setdefault("slider", []).append(slider_press(page, selector, key))
        drags = {}
        for name, selector in subjects.items():  # then a continuous drag of each
            if drag_seconds > 0:
                page.evaluate("(s) => document.querySelector(s).scrollIntoView()", selector)
                _settle(page, selector)
                drags[name] = continuous_drag(page, kernel, selector, drag_seconds)
        kernel.close()
    finally:
        SHARED.close()
    baseline = statistics.median(times["bare"]["slider"])
    floor = statistics.median(times["bare"]["floor"])
    print(f"bare ipympl figure, slider press: {baseline:.1f} ms (median of {rounds})")
    print(
        f"the browser's floor, a bare canvas drawn at the pointer event: {floor:.1f} ms"
        f" ({floor / baseline:.3f}×; a drag step cannot show sooner)"
    )
    print(f"{'figure':32} {'drag step':>16} {'key moves a point':>20} {'slider step':>16}")
    for name in subjects:
        shown = []
        for what in ("drag", "key", "slider"):
            values = [v for v in times[name][what] if not math.isnan(v)]
            if not values:
                shown.append(f"{'—':>16}")
                continue
            median = statistics.median(values)
            shown.append(f"{median:7.1f} ({median / baseline:5.3f}×)")
        print(f"{name:32} {shown[0]:>16} {shown[1]:>20} {shown[2]:>16}")
    for name, drag in drags.items():
        print(
            f"{name}: a {drag_seconds:.0f} s drag of {drag['steps']} pointer steps,"
            f" {drag['frames']} frames drawn; the kernel busy"
            f" {100 * drag['kernel_share']:.1f} % of a core"
        )


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--drag-seconds", type=float, default=5.0)
    parser.add_argument("--every-lesson", action="store_true")
    args = parser.parse_args(argv)
    if args.every_lesson:
        every_lesson(args.rounds, args.drag_seconds)
        return 0
    lab = SHARED.lab()
    path = notebook(lab.folder_for("bench-live") / "bench.ipynb", [SETUP, LIVE, BARE])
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
        for name in ("live",):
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
