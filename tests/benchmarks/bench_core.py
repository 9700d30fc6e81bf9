"""Benchmark of the curve core against SciPy, measured in one run.

    python tests/benchmarks/bench_core.py [--repeat R]

Prints medians of repeated timings and the ratio splinelab / SciPy for:

* a cubic BezierCurve at m = 200, 1e4, 1e6 parameter values vs ``scipy.interpolate.BPoly``
  (targets: at m = 1e6 at most 0.5x BPoly; one evaluation at m = 200 under 20 µs);
* a Catmull-Rom spline through n = 10, 1e3, 1e5 points at 10 samples per segment, build +
  evaluate, vs ``CubicHermiteSpline`` with the same tangents on the same parameter values,
  both through ``sample(10)`` and through ``curve(t)`` (targets at n = 1e5: at most 0.5x
  through ``sample``, at most 1.5x through ``curve(t)``);
* the accuracy of BezierCurve up to degree 20 against de Casteljau.

The machine may be shared and noisy: read medians and ratios, not single timings.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
from scipy.interpolate import BPoly, CubicHermiteSpline

import splinelab as sl


def median_time(function, repeat: int) -> float:
    """Median wall time of ``function()`` in seconds, with inner loops for short calls."""
    function()  # warm caches
    start = time.perf_counter()
    function()
    once = time.perf_counter() - start
    inner = max(1, int(2e-3 / max(once, 1e-9)))  # at least ~2 ms per sample
    samples = []
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(inner):
            function()
        samples.append((time.perf_counter() - start) / inner)
    return statistics.median(samples)


def fmt(seconds: float) -> str:
    if seconds < 1e-3:
        return f"{seconds * 1e6:8.1f} µs"
    return f"{seconds * 1e3:8.2f} ms"


def row(label: str, ours: float, theirs: float, target: str = "") -> bool | None:
    ratio = ours / theirs
    verdict = ""
    ok = None
    if target:
        limit = float(target.split("x")[0].lstrip("<= "))
        ok = ratio <= limit
        verdict = f"target ≤{limit}x: {'met' if ok else 'MISSED'}"
    print(f"  {label:<34} {fmt(ours)}  {fmt(theirs)}  {ratio:6.2f}x  {verdict}")
    return ok


def bench_bezier(repeat: int, rng: np.random.Generator) -> list[bool]:
    print("Cubic Bézier curve, evaluation (splinelab BezierCurve vs scipy BPoly)")
    print(f"  {'m parameter values':<34} {'splinelab':>11}  {'BPoly':>11}  {'ratio':>7}")
    control = rng.normal(size=(4, 2))
    curve = sl.BezierCurve(control)
    oracle = BPoly(control[:, None, :], [0.0, 1.0])
    results = []
    for m in (200, 10_000, 1_000_000):
        t = rng.random(m)
        ours = median_time(lambda t=t: curve(t), repeat)
        theirs = median_time(lambda t=t: oracle(t), repeat)
        assert np.allclose(curve(t), oracle(t), rtol=0, atol=1e-12)
        ok = row(f"m = {m:>9,}", ours, theirs, "<=0.5x" if m == 1_000_000 else "")
        if ok is not None:
            results.append(ok)
        if m == 200:
            met = ours < 20e-6
            results.append(met)
            print(
                f"  {'':<34} one evaluation at m = 200: {fmt(ours)}, target < 20 µs: "
                f"{'met' if met else 'MISSED'}"
            )
    return results


def bench_catmull_rom(repeat: int, rng: np.random.Generator) -> list[bool]:
    print("\nCatmull-Rom spline, build + evaluate at 10 samples per segment")
    print("(splinelab catmull_rom vs scipy CubicHermiteSpline with the same tangents)")
    print(f"  {'n points, route':<34} {'splinelab':>11}  {'CHS':>11}  {'ratio':>7}")
    results = []
    for n in (10, 1_000, 100_000):
        points = np.cumsum(rng.normal(size=(n, 2)), axis=0)
        spline = sl.catmull_rom(points)
        t = spline.sample_parameters(10)
        knots_t = spline.breakpoints
        segments = spline.n_segments

        def oracle(points=points, t=t, knots_t=knots_t, segments=segments):
            tangents = 0.5 * (points[2:] - points[:-2]) * segments  # per unit of t
            return CubicHermiteSpline(knots_t, points[1:-1], tangents, axis=0)(t)

        def via_sample(points=points):
            return sl.catmull_rom(points).sample(10)

        def via_call(points=points, t=t):
            return sl.catmull_rom(points)(t)

        assert np.allclose(via_sample(), oracle(), rtol=0, atol=1e-9 * np.abs(points).max())
        assert np.allclose(via_call(), oracle(), rtol=0, atol=1e-9 * np.abs(points).max())
        theirs = median_time(oracle, repeat)
        big = n == 100_000
        ok1 = row(
            f"n = {n:>7,}, sample(10)",
            median_time(via_sample, repeat),
            theirs,
            "<=0.5x" if big else "",
        )
        ok2 = row(
            f"n = {n:>7,}, curve(t)", median_time(via_call, repeat), theirs, "<=1.5x" if big else ""
        )
        results += [ok for ok in (ok1, ok2) if ok is not None]
    return results


def bench_accuracy(rng: np.random.Generator) -> list[bool]:
    print("\nBézier accuracy against de Casteljau (max |difference| / max |P_i|)")
    t = np.linspace(0.0, 1.0, 1001)
    worst = 0.0
    for degree in range(1, 21):
        control = rng.normal(size=(degree + 1, 2)) * 10.0
        reference = sl.de_casteljau(control, t)[-1][:, 0, :]
        error = np.abs(sl.BezierCurve(control)(t) - reference).max() / np.abs(control).max()
        worst = max(worst, error)
    ok = worst <= 1e-12
    print(f"  degrees 1..20: worst {worst:.1e}, target ≤ 1e-12: {'met' if ok else 'MISSED'}")
    return [ok]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15, help="timing samples per case")
    args = parser.parse_args()
    rng = np.random.default_rng(2026)
    print(f"numpy {np.__version__}, median of {args.repeat} samples per case\n")
    results = bench_bezier(args.repeat, rng)
    results += bench_catmull_rom(args.repeat, rng)
    results += bench_accuracy(rng)
    print(f"\n{sum(results)} of {len(results)} targets met")


if __name__ == "__main__":
    main()
