"""Benchmark: the kernel-side cost of one explorer update, before and after, in one run.

    python tests/benchmarks/bench_explorers.py [--repeat 30] [--before PATH]

A lesson-sized figure: the kernel-drawn cardinal explorer (``explorers.CardinalExplorer``,
what lesson 04 showed before its figures moved to the page; a curve of 256 samples, its
control polygon, the knot tangents, the Bézier handles of one segment, the comb, the
``c(t)`` cursor), rendered with Agg. Measured with the explorers' public interface only,
so that the same script measures another checkout (``--before``, e.g. a clone of main):
both trees run in subprocesses, alternately, in chunks, so that a change of load on a
shared machine hits both alike. Read the ratios rather than the milliseconds.

* ``full draw``: one Agg draw of the whole figure (every artist), the baseline;
* ``slider t`` / ``slider k``: ``explorer.set(...)`` of a slider, all of it (compute,
  artists, layout if any, the frame);
* ``drag step (agg)``: one synthesized motion event of a drag, drawn at once;
* ``widget: motion while pending``: one motion event of a drag under ipympl (no
  browser) while a frame is already asked for;
* ``widget: frame on request``: the frame the browser then asks for (and its PNG).

Lesson 06's kernel-drawn figures, each against one full draw of its own figure in the
same run (skipped in a tree that does not have them: an older ``--before``, or a tree
where they are drawn in the page, which ``bench_live.py --every-lesson`` measures):

* ``06 de Boor: slider t``: ``explore_de_boor().set(t=...)``, the cascade, its labels
  and the lit span;
* ``06 trilemma: drag step (agg)``: one motion event of a drag in the trilemma's second
  panel (three curves, three combs, the moved parts), drawn at once.

Targets: slider update <= 1.2x full draw (lesson 04's and lesson 06's de Boor); motion
while pending < 1 ms.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve()
TARGETS = {"slider t": 1.2, "slider k": 1.2, "06 de Boor: slider t": 1.2}
#: The full draw each variant is read against (lesson 04's figure unless named here).
BASELINES = {
    "06 de Boor: full draw": "06 de Boor: full draw",
    "06 de Boor: slider t": "06 de Boor: full draw",
    "06 trilemma: full draw": "06 trilemma: full draw",
    "06 trilemma: drag step (agg)": "06 trilemma: full draw",
}


def _measure(repeat: int) -> dict:
    """Raw milliseconds of every variant, round-robin (run inside the tree measured)."""
    import matplotlib

    matplotlib.use("agg")
    import numpy as np
    from matplotlib.backend_bases import MouseEvent
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from splinelab.widgets.explorers import CardinalExplorer as explore_cardinal

    points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0], [7.0, 2.5]])

    def mouse(explorer, name, xy):
        canvas = explorer.figure.canvas
        x, y = explorer.figure.axes[0].transData.transform(xy)
        motion = name == "motion_notify_event"
        event = MouseEvent(
            name, canvas, x, y, button=None if motion else 1, buttons={1} if motion else None
        )
        canvas.callbacks.process(name, event)

    angle = np.linspace(0, 2 * np.pi, repeat)
    targets = points[2] + 0.3 * np.column_stack([np.cos(angle), np.sin(angle)])
    ts = np.linspace(0.05, 0.95, repeat)
    ks = np.linspace(-0.5, 0.9, repeat)

    full = explore_cardinal(points, mode="agg")
    animated = [a for a in full.figure.findobj() if a.get_animated()]

    def full_setup(i):
        for artist in animated:  # every artist in the normal draw: the whole figure
            artist.set_animated(False)

    def full_draw(i):
        FigureCanvasAgg.draw(full.figure.canvas)

    def full_teardown(i):
        for artist in animated:
            artist.set_animated(True)

    slider = explore_cardinal(points, mode="agg")
    agg_drag = explore_cardinal(points, mode="agg")
    mouse(agg_drag, "button_press_event", points[2])

    widget = explore_cardinal(points, mode="widget")
    # as a browser shows it: its canvas says it is there (ipympl stops saving the image)
    widget.canvas._handle_message(widget.canvas, {"type": "initialized"}, [])
    widget.figure.canvas.draw()  # the front end's first frame
    widget.figure.canvas.draw_idle = lambda: None  # no browser: the request goes nowhere
    mouse(widget, "button_press_event", points[2])
    pending = explore_cardinal(points, mode="widget")
    pending.figure.canvas.draw()
    pending.figure.canvas.draw_idle = lambda: None
    mouse(pending, "button_press_event", points[2])

    variants = {
        "full draw": (full_draw, full_setup, full_teardown),
        "slider t": (lambda i: slider.set(t=float(ts[i])), None, None),
        "slider k": (lambda i: slider.set(k=float(ks[i])), None, None),
        "drag step (agg)": (
            lambda i: mouse(agg_drag, "motion_notify_event", targets[i]),
            None,
            None,
        ),
        "widget: motion while pending": (
            lambda i: mouse(pending, "motion_notify_event", targets[i]),
            # one event asks for the frame; the one timed arrives while it is pending
            lambda i: mouse(pending, "motion_notify_event", targets[i - 1]),
            None,
        ),
        "widget: frame on request": (
            lambda i: widget.figure.canvas.draw(),
            lambda i: mouse(widget, "motion_notify_event", targets[i]),
            None,
        ),
    }
    variants.update(_lesson06_variants(repeat))
    times = {name: [] for name in variants}
    for i in range(repeat):
        for name, (run, setup, teardown) in variants.items():
            if setup is not None:
                setup(i)
            start = time.perf_counter()
            run(i)
            times[name].append(1e3 * (time.perf_counter() - start))
            if teardown is not None:
                teardown(i)
    return times


def _full_draw_variant(explorer) -> tuple:
    """One Agg draw of every artist of ``explorer``'s figure (the moving ones too)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    animated = [a for a in explorer.figure.findobj() if a.get_animated()]

    def setup(i):
        for artist in animated:
            artist.set_animated(False)

    def teardown(i):
        for artist in animated:
            artist.set_animated(True)

    return (lambda i: FigureCanvasAgg.draw(explorer.figure.canvas), setup, teardown)


def _lesson06_variants(repeat: int) -> dict:
    """Lesson 06's de Boor slider and trilemma drag, or nothing in a tree without them."""
    import numpy as np

    try:
        from splinelab.widgets import explore_de_boor, explore_trilemma
    except ImportError:
        return {}
    from splinelab.widgets import Explorer

    ts = np.linspace(0.05, 0.95, repeat)
    slider = explore_de_boor()
    if not isinstance(slider, Explorer):  # drawn in the page: bench_live.py measures them
        return {}
    slider = explore_de_boor(mode="agg")
    trilemma = explore_trilemma(mode="agg")
    ax = trilemma.figure.axes[1]  # a drag in the second panel: all three follow
    start = trilemma.points[4]
    angle = np.linspace(0, 2 * np.pi, repeat)
    targets = start + 0.4 * np.column_stack([np.cos(angle), np.sin(angle)])

    def press_in_panel(xy):
        from matplotlib.backend_bases import MouseEvent

        canvas = trilemma.figure.canvas
        x, y = ax.transData.transform(xy)
        canvas.callbacks.process(
            "button_press_event", MouseEvent("button_press_event", canvas, x, y, button=1)
        )

    def move_in_panel(xy):
        from matplotlib.backend_bases import MouseEvent

        canvas = trilemma.figure.canvas
        x, y = ax.transData.transform(xy)
        event = MouseEvent("motion_notify_event", canvas, x, y, buttons={1})
        canvas.callbacks.process("motion_notify_event", event)

    press_in_panel(start)
    return {
        "06 de Boor: full draw": _full_draw_variant(explore_de_boor(mode="agg")),
        "06 de Boor: slider t": (lambda i: slider.set(t=float(ts[i])), None, None),
        "06 trilemma: full draw": _full_draw_variant(explore_trilemma(mode="agg")),
        "06 trilemma: drag step (agg)": (lambda i: move_in_panel(targets[i]), None, None),
    }


def _run_tree(tree: Path, repeat: int) -> dict:
    env = {**os.environ, "PYTHONPATH": str(tree), "MPLBACKEND": "agg"}
    out = subprocess.run(
        [sys.executable, str(HERE), "--child", "--repeat", str(repeat)],
        env=env,
        capture_output=True,
        text=True,
        check=True,
        cwd=tree,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=30)
    parser.add_argument("--before", type=Path, default=None, help="a checkout to compare")
    parser.add_argument("--chunks", type=int, default=3)
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(_measure(args.repeat)))
        return
    trees = {"after": HERE.parents[2]}
    if args.before is not None:
        trees = {"before": args.before.resolve(), **trees}
    samples = {label: {} for label in trees}
    per_chunk = max(3, -(-args.repeat // args.chunks))
    for _ in range(args.chunks):  # alternately, so that both see the same load
        for label, tree in trees.items():
            for name, values in _run_tree(tree, per_chunk).items():
                samples[label].setdefault(name, []).extend(values)
    print(
        f"explorer benchmark: lesson 04's cardinal explorer, Agg, median of "
        f"{args.chunks * per_chunk} rounds per tree\n"
    )
    medians = {
        label: {name: statistics.median(v) for name, v in s.items()} for label, s in samples.items()
    }
    header = "".join(f"{label:>22s}" for label in trees)
    print(f"  {'':34s}{header}")
    for name in medians["after"]:
        row = ""
        for label in trees:
            m = medians[label].get(name)
            base = medians[label].get(BASELINES.get(name, "full draw"))
            row += f"{'—':>22s}" if m is None else f"{m:10.2f} ms {m / base:6.2f}x  "
        print(f"  {name:34s}{row}")
    print("  (each ratio against the full draw of its own figure: lesson 04's, or the 06 one)")
    print()
    after = medians["after"]
    for name, target in TARGETS.items():
        if name not in after:
            continue
        ratio = after[name] / after[BASELINES.get(name, "full draw")]
        verdict = "ok" if ratio <= target else "MISSED"
        print(f"  {name + ' / full draw':42s} {ratio:5.2f}  (target <= {target})  {verdict}")
    pending = after["widget: motion while pending"]
    verdict = "ok" if pending < 1.0 else "MISSED"
    print(
        f"  {'motion event while a frame is pending':42s} {pending:5.3f} ms (target < 1)  {verdict}"
    )


if __name__ == "__main__":
    main()
