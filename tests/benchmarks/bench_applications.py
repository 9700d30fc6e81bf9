"""Benchmark: one time step and one drag step of ``explore_rollercoaster``, against the floor.

    python tests/benchmarks/bench_applications.py [--repeat 40]

For closed tracks of 12 and 50 points, medians over ``--repeat`` runs of:

* floor: ``set_data`` on the two carts, the cursor and the speed dots with precomputed
  data, plus one ``canvas.draw()``: what any fully redrawn frame of this figure costs at
  least (a blitted one draws only those artists, over a kept background);
* time step: ``.set(time=...)`` (one ``table.parameter`` query, two evaluations,
  ``set_data``, and the render: blitted, as a change of the time alone is), and the same
  without the render (``compute`` +
  ``apply``: what the kernel does per Play tick in widget mode before the front end asks
  for a draw);
* drag step: a synthesized motion event during a drag (a new spline, a new
  ``ArcLengthTable``, samples, comb and joins), blitted, and its share without rendering;
* Play frame: one step of the Play button (``play.value += stride``: the slider, one
  ``table.parameter`` query, ``set_data`` on the moving artists and the render), blitted
  over the kept background, against the same frames with ``blit=False`` (a full Agg
  redraw each) measured in the same run, and their ratio;
* widget Play frame: the same on ipympl's canvas, kernel side, with what the front end's
  draw request runs after it (the blit or full render, and the PNG of the changed pixels
  that ipympl sends): the kernel's share of a frame in the notebook.

Target: a Play frame at most 16.7 ms (60 frames per second) on Agg for 50 points; a time
step without rendering well under that. The machine may be shared: read the ratios
rather than the milliseconds.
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
from matplotlib.backend_bases import MouseButton, MouseEvent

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
    motion = name == "motion_notify_event"  # during a drag: with the left button held
    event = MouseEvent(
        name, canvas, x, y, button=None if motion else MouseButton.LEFT,
        buttons={MouseButton.LEFT} if motion else None,
    )  # fmt: skip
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
    r["time step (.set, blitted)"] = median_ms(lambda i: ex.set(time=float(times[i])), repeat)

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
    assert np.allclose(ex.points[1], targets[-1]), "the drag did not move the point"
    mouse(ex, "button_release_event", targets[-1])

    def drag_no_render(i):
        moved = ex._points.copy()
        moved[1] = targets[i]
        ex._cache = None  # as a drag does: new points, new track
        ex.apply(ex._compute(moved, ex.params))

    r["drag step (compute + apply, no draw)"] = median_ms(drag_no_render, repeat)
    ex.close()
    for blit in (True, False):
        name = "Play frame (blit)" if blit else "Play frame (full redraw, blit=False)"
        r[name] = play_frame_ms(points, repeat, blit=blit)
    for blit in (True, False):
        name = (
            "widget Play frame (blit, PNG diff)" if blit else "widget Play frame (full, PNG diff)"
        )
        r[name] = widget_frame_ms(points, repeat, blit=blit)
    return r


def widget_frame_ms(points: np.ndarray, repeat: int, *, blit: bool) -> float:
    """One Play step on ipympl's canvas, kernel side: the tick, then what the front end's
    draw request runs (the blit or the full render, the PNG of the changed pixels)."""
    ex = explore_rollercoaster(points, mode="widget", blit=blit)
    canvas = ex.figure.canvas
    canvas._closed = False
    canvas.syncing_data_url = False  # as once a front end is there: only diffs are sent
    play = ex.play

    def frame(i):
        play.value = (i + 2) * play.step
        canvas.draw()

    frame(-1)
    result = median_ms(frame, repeat)
    ex.close()
    return result


def play_frame_ms(points: np.ndarray, repeat: int, *, blit: bool) -> float:
    """Median time of one Play step, as the button's ticks drive it (after a first one)."""
    ex = explore_rollercoaster(points, mode="agg", blit=blit)
    play = ex.play
    play.value = play.step  # the first frame renders the background
    result = median_ms(lambda i: setattr(play, "value", (i + 2) * play.step), repeat)
    assert ex.blits >= (repeat if blit else 0)
    assert ex.blit_backgrounds == int(blit)
    ex.close()
    return result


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
        print(f"    {'time step without draw < 4 ms (≪ 16 ms)':40s} {verdict}")
        blit, full = r["Play frame (blit)"], r["Play frame (full redraw, blit=False)"]
        verdict = "ok" if blit <= 16.7 else "MISSED"
        print(f"    {'Play frame blit / full redraw':40s} {blit / full:8.3f}")
        print(f"    {'Play frame (blit) <= 16.7 ms (60 fps)':40s} {verdict}\n")


if __name__ == "__main__":
    main()
