"""Benchmark: what lesson 05's live figures cost the kernel while a student drags.

    python tests/benchmarks/bench_applications.py [--repeat 30]

The page draws every drag step and every step of the time slider itself; the kernel
answers the page's newest state, spaced by what its answer costs so that it is busy at
most ``KERNEL_SHARE`` (5 %) of the time (``figure.js``). For each figure of lesson 05, for
tracks of 12 and 32 points, medians over ``--repeat`` answers of:

* drag: the page sends moved points; the kernel checks them, rebuilds what is not linear
  in the points (constant speed, the camera's tables, the knots, the joins' classes) and
  answers with its arrays and readouts;
* slider: the page sends a new time (``t``); the kernel answers with the readouts only;

and the interval between two answers that keeps the kernel at 5 % of one core during a
drag (at least the page's 150 ms).
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from splinelab.widgets import (
    explore_camera,
    explore_joins,
    explore_parametrization,
    explore_rollercoaster,
)

KERNEL_SHARE = 0.05
SYNC_MIN_MS = 150.0


def track(n: int) -> np.ndarray:
    angle = np.linspace(0, 2 * np.pi, n, endpoint=False) + 0.2 * np.sin(np.arange(n))
    radius = 4 + 0.6 * np.cos(3 * np.arange(n))
    return np.column_stack([radius * np.cos(angle), 0.7 * radius * np.sin(angle)])


FIGURES = {
    "rollercoaster": (lambda p: explore_rollercoaster(p, comb=True), "time"),
    "joins": (lambda p: explore_joins(p[:24]), None),
    "camera": (lambda p: explore_camera(p), "t"),
    "parametrization": (lambda p: explore_parametrization(p[:8]), None),
}


def answer(figure, points=None, **params) -> float:
    """The kernel's answer to one state from the page, in ms."""
    view = figure.widget
    start = time.perf_counter()
    with view.hold_trait_notifications():
        if points is not None:
            view.points = np.asarray(points, float).tolist()
        view.params = {**view.params, **params}
    view.revision = view.revision + 1
    return 1000.0 * (time.perf_counter() - start)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=30)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(5)
    print(f"{'figure':16} {'points':>6} {'drag ms':>9} {'slider ms':>10} {'interval ms':>12}")
    for name, (make, slider) in FIGURES.items():
        for n in (12, 32):
            figure = make(track(n))
            drags, slides = [], []
            for _ in range(args.repeat):
                points = figure.points
                points[2] += rng.normal(0, 0.05, 2)
                drags.append(answer(figure, points))
                if slider is not None:
                    slides.append(answer(figure, **{slider: float(rng.uniform(0, 1))}))
            drag = statistics.median(drags)
            slide = f"{statistics.median(slides):10.1f}" if slides else f"{'-':>10}"
            interval = max(SYNC_MIN_MS, drag / KERNEL_SHARE)
            count = figure.points.shape[0]
            print(f"{name:16} {count:6d} {drag:9.1f} {slide} {interval:12.0f}")
            figure.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
