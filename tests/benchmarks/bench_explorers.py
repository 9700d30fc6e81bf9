"""Benchmark: the kernel-side cost of one explorer update, against two baselines.

    python tests/benchmarks/bench_explorers.py [--repeat 40]

A lesson-sized figure: ``explore_cardinal`` on one axes with a curve of 256 samples, its
control polygon, the knot tangents, the Bézier handles of one segment and the ``c(t)``
cursor (6 visible artists), rendered with Agg. Measured in one run:

* floor: ``set_data`` (and friends) on the same artists with precomputed data, plus one
  ``canvas.draw()``: what any update of this figure must cost at least;
* re-plot: a new figure with the same artists per change, as ``interact`` does under the
  inline backend: plotted, drawn and encoded to PNG (the target's baseline); also
  without the PNG, for comparison;
* the explorer: a slider change (``.set(t=...)``), one drag step (a synthesized motion
  event) with blitting and without, and the widget mode's costs (ipympl canvas, no
  browser): one motion event without rendering, and the render the front end asks for.

It also counts the redraws queued for a burst of motion events in widget mode. Targets:
update <= 1.2x floor and <= 0.4x re-plot; at most one redraw queued; stretch: a blitted
drag step <= 0.5x floor. Medians over ``--repeat`` rounds in which every variant runs once
(round-robin, so that a change of load on a shared machine hits all of them alike): read
the ratios rather than the milliseconds.
"""

from __future__ import annotations

import argparse
import io
import statistics
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("agg")

import numpy as np
from matplotlib.backend_bases import MouseEvent
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
import splinelab as sl
from splinelab import plotting
from splinelab.widgets import explore_cardinal

POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0], [7.0, 2.5]])


def interleaved_ms(variants: dict, repeat: int) -> dict:
    """Median milliseconds of each variant, run round-robin so that all see the same load.

    ``variants`` maps a name to ``(run, setup)``; ``run(i)`` is timed, ``setup(i)`` (or
    None) prepares repetition ``i`` outside the timing.
    """
    times = {name: [] for name in variants}
    for i in range(repeat):
        for name, (run, setup) in variants.items():
            if setup is not None:
                setup(i)
            start = time.perf_counter()
            run(i)
            times[name].append(time.perf_counter() - start)
    return {name: 1e3 * statistics.median(values) for name, values in times.items()}


def mouse(explorer, name, xy):
    canvas = explorer.figure.canvas
    x, y = explorer.figure.axes[0].transData.transform(xy)
    event = MouseEvent(name, canvas, x, y, button=1 if name != "motion_notify_event" else None)
    canvas.callbacks.process(name, event)


def drag_targets(repeat: int) -> np.ndarray:
    angle = np.linspace(0, 2 * np.pi, repeat)
    return POINTS[2] + 0.4 * np.column_stack([np.cos(angle), np.sin(angle)])


def replot(points, t, *, png: bool) -> None:
    """What an ``interact`` callback does per change: a new figure, all artists again."""
    spline = sl.catmull_rom(points)
    figure = Figure(figsize=(9.0, 4.5), layout="constrained")
    FigureCanvasAgg(figure)  # a bare Figure's canvas would not draw at all
    ax = figure.add_subplot()
    _, samples = plotting.sample_curve(spline, 256)
    ax.plot(samples[:, 0], samples[:, 1], lw=2)
    ax.plot(points[:, 0], points[:, 1], "--o")
    m = spline.tangents / 3
    ax.quiver(*spline.knots.T, *m.T, angles="xy", scale_units="xy", scale=1)
    q = spline.to_bezier()[min(int(t * spline.n_segments), spline.n_segments - 1)]
    ax.plot(q[:, 0], q[:, 1], "-o")
    ax.plot(*spline(t), "o", ms=9)
    ax.set_title("cardinal spline")
    if png:
        figure.savefig(io.BytesIO(), format="png")
    else:
        figure.canvas.draw()


def floor_variant(repeat: int):
    """set_data on an explorer's own artists with precomputed data, then one draw."""
    ex = explore_cardinal(POINTS, mode="agg")
    canvas, d = ex.figure.canvas, ex.drawings
    ts = np.linspace(0.05, 0.95, repeat)
    frames = [ex._compute(POINTS, {**ex.params, "t": t}) for t in ts]

    def run(i):
        f = frames[i]
        d["curve"].line.set_data(*f.data["samples"].T)
        d["points"].markers.set_data(*f.data["points"].T)
        d["points"].polygon.set_data(*f.data["points"].T)
        d["tangents"].quiver.set_offsets(f.data["knots"])
        d["tangents"].quiver.set_UVC(*(f.data["tangents"] / 3).T)
        d["handles"].markers.set_data(*f.data["bezier"].T)
        d["handles"].polygon.set_data(*f.data["bezier"].T)
        d["cursor"].marker.set_data(*f.data["position"][:, None])
        canvas.draw()

    return run, None


def dragging(explorer, targets):
    """A drag in progress on P_2: each run is one motion event towards the next target."""
    mouse(explorer, "button_press_event", explorer.points[2])
    return (lambda i: mouse(explorer, "motion_notify_event", targets[i])), None


def bench(repeat: int) -> dict:
    ts = np.linspace(0.05, 0.95, repeat)
    targets = drag_targets(repeat)
    slider = explore_cardinal(POINTS, mode="agg")
    inline = explore_cardinal(POINTS, mode="inline")
    widget = explore_cardinal(POINTS, mode="widget")
    widget.figure.canvas.draw()  # the front end's first draw
    widget_drag, _ = dragging(explore_cardinal(POINTS, mode="widget"), targets)
    mouse(widget, "button_press_event", widget.points[2])
    variants = {
        "floor": floor_variant(repeat),
        "slider": (lambda i: slider.set(t=float(ts[i])), None),
        "drag (blit)": dragging(explore_cardinal(POINTS, mode="agg"), targets),
        "drag (full redraw)": dragging(explore_cardinal(POINTS, mode="agg", blit=False), targets),
        "re-plot (draw)": (lambda i: replot(POINTS, ts[i], png=False), None),
        "re-plot (draw + PNG)": (lambda i: replot(POINTS, ts[i], png=True), None),
        "inline slider (draw + PNG)": (lambda i: inline.set(t=float(ts[i])), None),
        "widget: motion event": (widget_drag, None),
        # the render the front end asks for after an event: a blit plus ipympl's diff PNG
        "widget: render on request (blit + PNG)": (
            lambda i: widget.figure.canvas.draw(),
            lambda i: mouse(widget, "motion_notify_event", targets[i]),
        ),
    }
    results = interleaved_ms(variants, repeat)

    burst = explore_cardinal(POINTS, mode="widget")
    burst.figure.canvas.draw()
    sent = []
    burst.figure.canvas.draw_idle = lambda: sent.append(1)
    mouse(burst, "button_press_event", burst.points[2])
    for target in drag_targets(50):
        mouse(burst, "motion_notify_event", target)
    results["burst: motion events"] = 50
    results["burst: redraws queued"] = len(sent)
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=40)
    repeat = parser.parse_args().repeat
    r = bench(repeat)
    floor, replot = r["floor"], r["re-plot (draw + PNG)"]
    print(f"explorer benchmark: lesson-sized cardinal figure, Agg, median of {repeat} rounds\n")
    for name, value in r.items():
        if name.startswith("burst"):
            continue
        print(f"  {name:42s} {value:8.2f} ms   {value / floor:5.2f}x floor")
    print()
    widget_step = r["widget: motion event"] + r["widget: render on request (blit + PNG)"]
    checks = [
        ("slider update / floor", r["slider"] / floor, 1.2),
        ("drag step (full redraw) / floor", r["drag (full redraw)"] / floor, 1.2),
        ("slider update / re-plot", r["slider"] / replot, 0.4),
        (
            "inline slider update (with PNG) / re-plot",
            r["inline slider (draw + PNG)"] / replot,
            0.4,
        ),
        ("widget drag step (event + render) / re-plot", widget_step / replot, 0.4),
        ("slider update / re-plot without PNG [info]", r["slider"] / r["re-plot (draw)"], 0.4),
        ("drag step (blit) / floor [stretch]", r["drag (blit)"] / floor, 0.5),
    ]
    for name, ratio, target in checks:
        verdict = "ok" if ratio <= target else "MISSED"
        print(f"  {name:42s} {ratio:5.2f}  (target <= {target})  {verdict}")
    queued = r["burst: redraws queued"]
    verdict = "ok" if queued <= 1 else "MISSED"
    print(f"  {'redraws queued for 50 motion events':42s} {queued:5d}  (target <= 1)     {verdict}")


if __name__ == "__main__":
    main()
