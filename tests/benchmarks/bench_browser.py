"""Benchmark: key press (or mouse step) to new pixels, measured in the page, in JupyterLab.

    python tests/benchmarks/bench_browser.py [--repeat 12] [--holds 10]

One JupyterLab server and one headless Chromium (Debian's, as in the browser tests) run,
in one session:

* the kernel-drawn cardinal explorer (``explorers.CardinalExplorer(points, k=0.5)``
  with lesson 04's points; lesson 04's own figures are drawn in the page now, see
  ``bench_live.py``): one press of → or ← on the k slider and on the t slider, and one mouse step of
  a drag of P₃ under way (after its first step);
* the bare baseline: an ipympl figure of the same size with the same curve, a
  FloatSlider whose observer calls ``set_data`` and ``draw_idle``;
* ``ipywidgets.interact`` with an inline plot of the same curve (a notebook of its own,
  ``%matplotlib inline``).

Each latency is measured in the page: from the event's time stamp (keydown, mousemove)
to the first animation frame in which the figure's pixels differ (the canvas is read in
``requestAnimationFrame``; for ``interact``, the new image decoded). The subjects take
turns, round after round, so that a change of load on a shared machine hits all alike;
read the ratios. Then an arrow key is held for 10 presses (auto-repeat every 33 ms) on
each slider: the time from the first press until the figure stops changing; once it has
settled, the slider, the explorer's readouts, the kernel and the figure must show the
same state (the figure: its pixels equal those of a full redraw of the kernel's state).

With each latency the benchmark counts what went over the page's websockets from the
event until the figure settled: the messages the page received, and among them ipympl's
PNG images (full or diff) and their size, so that a subject that sends more, or more
often, shows.

Targets (issue 11): slider ≤ 1.0× and drag ≤ 0.7× the bare ipympl press, hold settles
≤ 1.2× the bare hold; aim for under 80 ms (slider) and 50 ms (drag) on an idle machine.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

import nbformat

TESTS = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(TESTS))
from browser_helpers import (  # noqa: E402
    ROOT,
    SHARED,
    TIMEOUT_MS,
    notebook,
    wait_idle,
)

AUTO_REPEAT_MS = 33
QUIET_MS = 400  # a figure that has not changed for this long has settled (one press)
HOLD_QUIET_MS = 1500  # ... after a held key

#: what the page needs: change detectors on a figure, armed before the event
PAGE_SCRIPT = """
window.bench = (() => {
    const canvasOf = (root) => root.querySelector('.jupyter-matplotlib-canvas-div canvas')
        ?? root.querySelector('canvas');
    // a function returning the figure's current look, and one comparing two looks
    const watch = (root) => {
        const canvas = canvasOf(root);
        if (canvas !== null) {
            const context = canvas.getContext('2d');
            const read = () => new Uint32Array(
                context.getImageData(0, 0, canvas.width, canvas.height).data.buffer);
            const same = (a, b) => {
                if (a.length !== b.length) return false;
                for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
                return true;
            };
            return {read, same};
        }
        // interact: the output's <img>, once decoded
        const read = () => {
            const img = root.querySelector('img');
            return img !== null && img.complete && img.naturalWidth > 0 ? img.src : null;
        };
        return {read, same: (a, b) => a === b};
    };
    let armed = null;
    return {
        // start watching: the next keydown or mousemove is t0, the first frame that
        // looks different is t1
        arm(selector, events) {
            const root = document.querySelector(selector);
            const {read, same} = watch(root);
            const before = read();
            const state = armed = {t0: null, t1: null, done: false, timedOut: false};
            const start = (event) => { if (state.t0 === null) state.t0 = event.timeStamp; };
            for (const name of events)
                document.addEventListener(name, start, {capture: true, once: true});
            const began = performance.now();
            const frame = () => {
                const now = performance.now();
                if (state.t0 !== null) {
                    const look = read();
                    if (look !== null && !same(look, before)) {
                        state.t1 = now; state.done = true; return;
                    }
                }
                if (now - began > 30000) { state.done = state.timedOut = true; return; }
                requestAnimationFrame(frame);
            };
            requestAnimationFrame(frame);
        },
        result() { return armed; },
        // resolve once the figure has not changed for `quiet` ms and the kernel is idle
        // (after a first change, if `changeFirst`): the time of its last change (null if
        // none), and the first keydown since the call
        settle(selector, quiet, changeFirst = false) {
            const root = document.querySelector(selector);
            const {read, same} = watch(root);
            const idle = () => (document.querySelector('#jp-main-statusbar')?.innerText ?? '')
                .includes('Idle');
            let last = read();
            let changed = null, first = null;
            const start = (event) => { if (first === null) first = event.timeStamp; };
            document.addEventListener('keydown', start, {capture: true});
            return new Promise((resolve) => {
                const began = performance.now();
                let since = began;
                const frame = () => {
                    const now = performance.now();
                    const look = read();
                    if (look !== null && !same(look, last)) {
                        last = look; since = now; changed = now;
                    }
                    if (!idle()) since = now;
                    const waiting = changeFirst && changed === null && now - began < 30000;
                    if (!waiting && now - since >= quiet) {
                        document.removeEventListener('keydown', start, {capture: true});
                        resolve({changed, first});
                    } else requestAnimationFrame(frame);
                };
                requestAnimationFrame(frame);
            });
        },
        // a fingerprint of what the figure shows now
        pixels(selector) {
            const {read} = watch(document.querySelector(selector));
            const look = read();
            if (look === null || typeof look === 'string') return look;
            let hash = 7;
            for (let i = 0; i < look.length; i++) hash = (Math.imul(hash, 31) + look[i]) >>> 0;
            return `${look.length}:${hash}`;
        },
    };
})();
"""


def _lesson_explorer_cell() -> str:
    """Lesson 04's cardinal explorer cell, its explorer kept as ``ex``."""
    lesson = nbformat.read(ROOT / "lessons" / "04_cardinal.ipynb", as_version=4)
    (source,) = [c.source for c in lesson.cells if "sw.explore_cardinal(" in c.source]
    source = source.replace(
        "sw.explore_cardinal(", "ex = sw.explorers.CardinalExplorer("
    )  # the kernel-drawn explorer, with the lesson's points
    return source + "\nex"


def _notebooks(folder: Path) -> tuple[Path, Path]:
    setup = (
        "%matplotlib widget\n"
        "import ipywidgets as w\nimport matplotlib.pyplot as plt\nimport numpy as np\n\n"
        "import splinelab as sl\nfrom splinelab import widgets as sw"
    )
    bare = """\
# the bare baseline: the same curve in an ipympl figure of the same size, set_data + draw_idle
u = np.linspace(0, 1, 256)
with plt.ioff():
    figure, axes = plt.subplots(figsize=ex.figure.get_size_inches())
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
    interact = """\
%matplotlib inline
import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np

import splinelab as sl

points = np.array(POINTS, float)
u = np.linspace(0, 1, 256)


def show(k):
    figure, axes = plt.subplots(figsize=SIZE)
    axes.plot(*sl.CardinalSpline(points, k=k)(u).T)
    axes.plot(*points.T, "o")
    plt.show()


box = w.interactive(show, k=w.FloatSlider(value=0.5, min=-0.5, max=1.5, step=0.05))
box.add_class("bench-interact")
box"""
    explorers = notebook(folder / "explorers.ipynb", [setup, _lesson_explorer_cell(), bare])
    return explorers, interact


class Traffic:
    """What the pages' websockets received: binary frames (ipympl's images) and bytes."""

    def __init__(self):
        self.images = 0
        self.image_bytes = 0
        self.messages = 0

    def watch(self, page) -> None:
        page.on("websocket", lambda ws: ws.on("framereceived", self._received))

    #: image messages say so: ipympl's in their content (``{"type": "binary"}``, as JSON in
    #: JSON), an inline plot's in its output's data, whatever the kernel websocket protocol
    #: (v1 sends every message as bytes)
    IMAGES = ('\\"type\\": \\"binary\\"', '"image/png"')

    def _received(self, payload) -> None:
        self.messages += 1
        text = payload.decode("latin-1") if isinstance(payload, bytes) else payload
        if any(marker in text for marker in self.IMAGES):
            self.images += 1
            self.image_bytes += len(payload)

    def mark(self) -> tuple:
        return (self.images, self.image_bytes, self.messages)


def _slider(page, root: str, label: str):
    """The slider labelled ``label`` inside ``root``."""
    sliders = page.locator(f"{root} .widget-slider")
    for i in range(sliders.count()):
        slider = sliders.nth(i)
        if slider.locator(".widget-label").inner_text().strip() == label:
            return slider
    raise LookupError(f"no slider {label!r} in {root}")


def _settle(page, selector: str, quiet: int = QUIET_MS):
    wait_idle(page)
    return page.evaluate("([s, q]) => window.bench.settle(s, q)", [selector, quiet])


def press_latency(page, selector: str, slider, key: str) -> float:
    """ms from keydown to the first frame with different pixels."""
    slider.locator(".noUi-handle").focus()
    page.evaluate("([s]) => window.bench.arm(s, ['keydown'])", [selector])
    page.keyboard.press(key)
    page.wait_for_function("() => window.bench.result().done", timeout=TIMEOUT_MS)
    result = page.evaluate("() => window.bench.result()")
    _settle(page, selector)
    if result["timedOut"]:
        raise RuntimeError(f"{selector}: {key} changed nothing")
    return result["t1"] - result["t0"]


def hold_settles(page, selector: str, slider, key: str, presses: int = 10) -> float:
    """ms from the first of ``presses`` auto-repeated keydowns to the last change."""
    slider.locator(".noUi-handle").focus()
    page.evaluate("() => { window.settled = null; }")
    page.evaluate(
        "([s, q]) => { window.bench.settle(s, q, true).then(r => { window.settled = r; }); }",
        [selector, HOLD_QUIET_MS],
    )
    for _ in range(presses):
        page.keyboard.down(key)
        page.wait_for_timeout(AUTO_REPEAT_MS)
    page.keyboard.up(key)
    page.wait_for_function("() => window.settled !== null", timeout=TIMEOUT_MS)
    result = page.evaluate("() => window.settled")
    wait_idle(page)
    if result["changed"] is None or result["first"] is None:
        raise RuntimeError(f"{selector}: holding {key} changed nothing")
    return result["changed"] - result["first"]


def drag_step(page, kernel, selector: str, i: int) -> float:
    """Press on the explorer's P₃ and take a first step (the drag under way), settle, then
    ms from the next mouse step (8 px, alternately out and back) to the first frame with
    different pixels; release."""
    canvas = page.locator(f"{selector} .jupyter-matplotlib-canvas-div canvas").first
    box = canvas.bounding_box()
    x, y, width, height = kernel.value(
        "[*ex.figure.axes[0].transData.transform(ex.points[3]).tolist(),"
        " *ex.figure.bbox.size.tolist()]"
    )
    scale = box["width"] / width
    start = (box["x"] + x * scale, box["y"] + (height - y) * scale)
    step = 8 if i % 2 == 0 else -8
    page.mouse.move(*start)
    page.mouse.down()
    _settle(page, selector)
    page.mouse.move(start[0] + step / 2, start[1] - step / 2)
    _settle(page, selector)
    page.evaluate("([s]) => window.bench.arm(s, ['mousemove'])", [selector])
    page.mouse.move(start[0] + step, start[1] - step)
    page.wait_for_function("() => window.bench.result().done", timeout=TIMEOUT_MS)
    result = page.evaluate("() => window.bench.result()")
    _settle(page, selector)
    page.mouse.up()
    _settle(page, selector)
    if result["timedOut"]:
        raise RuntimeError("a mouse step of the drag changed nothing")
    return result["t1"] - result["t0"]


def front(page) -> None:
    """Bring ``page``'s tab to the front: Chromium gives a tab behind another few frames
    (input waits for one: a mouse step behind the interact tab took about a second), so
    every subject is measured in the tab in front."""
    page.bring_to_front()
    page.wait_for_function("() => document.visibilityState === 'visible' && document.hasFocus()")


def _slider_value(slider) -> float:
    return float(slider.locator(".widget-readout").inner_text().strip())


def _consistent(page, kernel, slider, selector: str, expected: float) -> list[str]:
    """Once settled: slider, readouts, kernel and figure in the same state, the one the
    presses asked for (or what is not)."""
    problems = []
    value = _slider_value(slider)
    if abs(value - expected) > 1e-9:
        problems.append(f"slider at {value}, {expected} asked for")
    readout = page.locator(f'{selector} td[data-readout="k"]').inner_text().strip()
    kernel_k = kernel.value("float(ex.params['k'])")
    if abs(value - kernel_k) > 1e-9:
        problems.append(f"slider at {value}, kernel at k = {kernel_k}")
    if abs(float(readout) - kernel_k) > 1e-9:
        problems.append(f"readout k = {readout}, kernel at k = {kernel_k}")
    shown = page.evaluate("([s]) => window.bench.pixels(s)", [selector])
    kernel.run("ex.figure.canvas.draw()")
    _settle(page, selector)
    redrawn = page.evaluate("([s]) => window.bench.pixels(s)", [selector])
    if shown != redrawn:
        problems.append("the figure differs from a full redraw of the kernel's state")
    return problems


def _median(values) -> float:
    return statistics.median(values)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=12, help="presses per subject (≥ 10)")
    parser.add_argument("--holds", type=int, default=10, help="held keys per slider")
    args = parser.parse_args(argv)

    lab = SHARED.lab()
    browser = SHARED.browser()
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    try:
        explorers_path, interact_source = _notebooks(lab.folder_for("bench"))
        traffic = Traffic()
        page = context.new_page()
        traffic.watch(page)
        page.set_default_timeout(TIMEOUT_MS)
        page.goto(lab.url(explorers_path.relative_to(lab.root).as_posix()))
        page.wait_for_selector(".jp-Notebook")
        wait_idle(page)
        page.evaluate("window.jupyterapp.shell.collapseLeft()")
        page.evaluate("window.jupyterapp.commands.execute('runmenu:run-all')")
        page.wait_for_selector(".bench-bare canvas")
        page.wait_for_selector(".splinelab-explorer canvas")
        wait_idle(page)
        page.add_script_tag(content=PAGE_SCRIPT)
        kernel = lab.kernel(explorers_path)
        size = kernel.value("ex.figure.get_size_inches().tolist()")
        points = kernel.value("points.tolist()")

        # interact in a notebook of its own (the inline backend), in a second tab
        interact_path = explorers_path.with_name("interact.ipynb")
        notebook(
            interact_path,
            [
                interact_source.replace("POINTS", json.dumps(points)).replace(
                    "SIZE", repr(tuple(size))
                )
            ],
        )
        other = context.new_page()
        traffic.watch(other)
        other.set_default_timeout(TIMEOUT_MS)
        other.goto(lab.url(interact_path.relative_to(lab.root).as_posix()))
        other.wait_for_selector(".jp-Notebook")
        wait_idle(other)
        other.evaluate("window.jupyterapp.shell.collapseLeft()")
        other.evaluate("window.jupyterapp.commands.execute('runmenu:run-all')")
        other.wait_for_selector(".bench-interact img")
        wait_idle(other)
        other.add_script_tag(content=PAGE_SCRIPT)

        explorer, bare, inter = ".splinelab-explorer", ".bench-bare", ".bench-interact"
        k_slider = _slider(page, explorer, "k")
        t_slider = _slider(page, explorer, "t")
        bare_slider = _slider(page, bare, "bare k")
        inter_slider = _slider(other, inter, "k")
        for p, s in ((page, explorer), (page, bare), (other, inter)):
            p.locator(s).first.scroll_into_view_if_needed()
            _settle(p, s)

        presses = {"k slider": [], "t slider": [], "drag step": [], "bare": [], "interact": []}
        sent = {name: [] for name in presses}  # (images, bytes, messages) per press

        def measured(name, run, *args):
            before = traffic.mark()
            presses[name].append(run(*args))
            after = traffic.mark()
            sent[name].append(tuple(b - a for a, b in zip(before, after, strict=True)))

        for i in range(args.repeat):
            key = "ArrowRight" if i % 2 == 0 else "ArrowLeft"
            front(page)
            page.locator(explorer).first.scroll_into_view_if_needed()
            measured("k slider", press_latency, page, explorer, k_slider, key)
            measured("t slider", press_latency, page, explorer, t_slider, key)
            measured("drag step", drag_step, page, kernel, explorer, i)
            page.locator(bare).first.scroll_into_view_if_needed()
            measured("bare", press_latency, page, bare, bare_slider, key)
            front(other)
            measured("interact", press_latency, other, inter, inter_slider, key)

        holds = {"k slider": [], "bare": [], "interact": []}
        problems = []
        for i in range(args.holds):
            key = "ArrowRight" if i % 2 == 0 else "ArrowLeft"
            front(page)
            page.locator(explorer).first.scroll_into_view_if_needed()
            start = _slider_value(k_slider)
            holds["k slider"].append(hold_settles(page, explorer, k_slider, key))
            asked = min(1.5, max(-0.5, start + (0.5 if key == "ArrowRight" else -0.5)))
            problems += [
                f"hold {i + 1}: {p}"
                for p in _consistent(page, kernel, k_slider, explorer, round(asked, 2))
            ]
            page.locator(bare).first.scroll_into_view_if_needed()
            holds["bare"].append(hold_settles(page, bare, bare_slider, key))
            front(other)
            holds["interact"].append(hold_settles(other, inter, inter_slider, key))
        kernel.close()
    finally:
        context.close()
        SHARED.close()

    print(f"key press (or mouse step) to new pixels, median of {args.repeat}, in one session:")
    base = _median(presses["bare"])
    for name, values in presses.items():
        m = _median(values)
        print(
            f"  {name:10s} {m:7.1f} ms  ({min(values):.0f}–{max(values):.0f})"
            f"  {m / base:5.2f}× bare ipympl  {m / _median(presses['interact']):5.2f}× interact"
        )
    print("received per press (a drag step: press, two steps and release), median:")
    for name, counts in sent.items():
        images, size, messages = (_median([c[j] for c in counts]) for j in range(3))
        print(
            f"  {name:10s} {images:4.0f} images  {size / 1024:7.1f} KiB  {messages:4.0f} messages"
        )
    print(f"holding an arrow key for 10 presses until settled, median of {args.holds}:")
    hold_base = _median(holds["bare"])
    for name, values in holds.items():
        m = _median(values)
        print(f"  {name:10s} {m:7.1f} ms  ({min(values):.0f}–{max(values):.0f})"
              f"  {m / hold_base:5.2f}× bare ipympl")  # fmt: skip
    targets = [
        ("k slider ≤ 1.0× bare", _median(presses["k slider"]) <= base),
        ("t slider ≤ 1.0× bare", _median(presses["t slider"]) <= base),
        ("drag step ≤ 0.7× bare", _median(presses["drag step"]) <= 0.7 * base),
        ("hold settles ≤ 1.2× bare", _median(holds["k slider"]) <= 1.2 * hold_base),
        ("slider, readouts and figure agree once settled", not problems),
    ]
    for name, met in targets:
        print(f"  {'met' if met else 'NOT met':7s}  {name}")
    for problem in problems:
        print(f"    {problem}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
