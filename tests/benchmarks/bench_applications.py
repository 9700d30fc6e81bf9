"""Benchmark: one time step and one drag step of ``explore_rollercoaster``, against the floor.

    python tests/benchmarks/bench_applications.py [--repeat 40]

For closed tracks of 12 and 50 points, medians over ``--repeat`` runs of:

* floor: ``set_data`` on the two carts, the cursor and the speed dots with precomputed
  data, plus one ``canvas.draw()``: what any frame of this figure costs at least;
* time step: ``.set(time=...)`` (one ``table.parameter`` query, two evaluations,
  ``set_data``, one ``canvas.draw()``), and the same without the render (``compute`` +
  ``apply``: what the kernel does per Play tick in widget mode before the front end asks
  for a draw);
* drag step: a synthesized motion event during a drag (a new spline, a new
  ``ArcLengthTable``, samples, comb and joins), blitted, and its share without rendering.

Target: a time step without rendering well under 16 ms (60 frames per second) for 50
points; a time step with the render close to the floor. The machine may be shared: read
the ratios rather than the milliseconds.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("agg")

import numpy as np
from matplotlib.backend_bases import MouseEvent

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from splinelab.widgets import explore_rollercoaster


def track(n: int) -> np.ndarray:
    angle = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([4 * np.cos(angle), 2.5 * np.sin(angle) + 0.6 * np.sin(3 * angle)])


def median_ms(run, repeat: int) -> float:
    times = []
    for i in range(repeat):
        start = time.perf_counter()
        run(i)
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times)


def mouse(explorer, name, xy):
    canvas = explorer.figure.canvas
    x, y = explorer.figure.axes[0].transData.transform(xy)
    event = MouseEvent(name, canvas, x, y, button=1 if name != "motion_notify_event" else None)
    canvas.callbacks.process(name, event)


def bench(n: int, repeat: int) -> dict:
    points = track(n)
    ex = explore_rollercoaster(points, mode="agg")
    canvas, d = ex.figure.canvas, ex.drawings
    times = np.linspace(0.01, 0.99, repeat)
    frames = [ex._compute(points, {**ex.params, "time": float(t)}) for t in times]

    def floor(i):
        f = frames[i]
        d["naive"].marker.set_data(*f.data["carts"][:1].T)
        d["constant"].marker.set_data(*f.data["carts"][1:].T)
        ex._cursor.set_data([times[i]] * 2, [0.0, 1.0])
        ex._speed_dots.set_data([times[i]] * 2, f.data["speeds"])
        canvas.draw()

    r = {"floor (set_data + draw)": median_ms(floor, repeat)}
    r["time step (.set, with draw)"] = median_ms(lambda i: ex.set(time=float(times[i])), repeat)

    def no_render(i):
        frame = ex._compute(ex._points, {**ex.params, "time": float(times[i])})
        ex.apply(frame)

    r["time step (compute + apply, no draw)"] = median_ms(no_render, repeat)

    angle = np.linspace(0, 2 * np.pi, repeat)
    start = points[1].copy()
    targets = start + 0.3 * np.column_stack([np.cos(angle), np.sin(angle)])
    mouse(ex, "button_press_event", start)
    r["drag step (motion event, blit)"] = median_ms(
        lambda i: mouse(ex, "motion_notify_event", targets[i]), repeat
    )
    mouse(ex, "button_release_event", targets[-1])

    def drag_no_render(i):
        moved = ex._points.copy()
        moved[1] = targets[i]
        ex._cache = None  # as a drag does: new points, new track
        ex.apply(ex._compute(moved, ex.params))

    r["drag step (compute + apply, no draw)"] = median_ms(drag_no_render, repeat)
    ex.close()
    return r


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=40)
    repeat = parser.parse_args().repeat
    print(f"rollercoaster benchmark: Agg, median of {repeat}\n")
    for n in (12, 50):
        r = bench(n, repeat)
        floor = r["floor (set_data + draw)"]
        print(f"  closed track of {n} points")
        for name, value in r.items():
            print(f"    {name:40s} {value:8.2f} ms   {value / floor:5.2f}x floor")
        step = r["time step (compute + apply, no draw)"]
        verdict = "ok" if step < 16.0 / 4 else "MISSED"
        print(f"    {'time step without draw < 4 ms (≪ 16 ms)':40s} {verdict}\n")


if __name__ == "__main__":
    main()
