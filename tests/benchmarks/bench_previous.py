"""Speed beside a previous commit and SciPy, measured in one run (one process).

    git worktree add --detach /tmp/previous main     # the commit to compare with
    python tests/benchmarks/bench_previous.py --previous /tmp/previous [--repeat R]

The previous checkout's ``splinelab`` is imported a second time, under the name
``splinelab_previous``, so that both versions and SciPy are timed alternately, sample by
sample, under the same load (see ``bench_c2.paired_medians``). Prints medians and ratios
for:

* a Catmull-Rom spline through 1e5 points, build + ``sample(10)``, vs
  ``scipy.interpolate.CubicHermiteSpline`` with the same tangents (target: at most 0.5x);
* a cubic Bézier curve at 1e6 parameter values vs ``scipy.interpolate.BPoly`` (target:
  at most 0.5x);
* a cubic B-spline with 1,000 control points at 1e6 parameter values, ``curve(t)`` and
  ``sample``, vs ``scipy.interpolate.BSpline`` (target: at most 1x) and vs the previous
  commit (the stable Bernstein evaluation: at most 1.5x), on clamped uniform and on
  random knots; and for information at degree 5.

The machine may be shared and noisy: read medians and ratios, not single timings.
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import time
from pathlib import Path
from types import ModuleType

import numpy as np
from scipy.interpolate import BPoly, CubicHermiteSpline
from scipy.interpolate import BSpline as ScipyBSpline

import splinelab as sl

sys.path.insert(0, str(Path(__file__).parent))
from bench_core import row  # one way of printing a ratio for every benchmark


def load_previous(checkout: Path) -> ModuleType:
    """The ``splinelab`` package of another checkout, imported as ``splinelab_previous``."""
    package = checkout / "splinelab" / "__init__.py"
    spec = importlib.util.spec_from_file_location(
        "splinelab_previous", package, submodule_search_locations=[str(package.parent)]
    )
    if spec is None or spec.loader is None:
        raise SystemExit(f"no splinelab package in {checkout}")
    module = importlib.util.module_from_spec(spec)
    sys.modules["splinelab_previous"] = module
    spec.loader.exec_module(module)
    return module


def medians(functions, repeat: int) -> list[float]:
    """Median wall times of every function, timed in turn within each sample.

    The order rotates from sample to sample: a call that follows another one finds the
    memory that one freed (large outputs cost page faults where they do not), so a fixed
    order would favour some functions.
    """
    inner = []
    for function in functions:
        function()  # warm caches
        start = time.perf_counter()
        function()
        inner.append(max(1, int(2e-3 / max(time.perf_counter() - start, 1e-9))))
    samples: list[list[float]] = [[] for _ in functions]
    for r in range(repeat):
        for k in range(len(functions)):  # each function in each position as often
            j = (k + r) % len(functions)
            start = time.perf_counter()
            for _ in range(inner[j]):
                functions[j]()
            samples[j].append((time.perf_counter() - start) / inner[j])
    return [statistics.median(times) for times in samples]


def header(title: str, baseline: str) -> None:
    print(title)
    print(f"  {'case':<34} {'splinelab':>11}  {baseline:>11}  {'ratio':>7}")


def bench_catmull_rom(previous: ModuleType, repeat: int, rng: np.random.Generator) -> list[bool]:
    points = np.cumsum(rng.normal(size=(100_000, 2)), axis=0)
    spline = sl.catmull_rom(points)
    t, knots_t, segments = spline.sample_parameters(10), spline.breakpoints, spline.n_segments

    def oracle():
        tangents = 0.5 * (points[2:] - points[:-2]) * segments  # per unit of t
        return CubicHermiteSpline(knots_t, points[1:-1], tangents, axis=0)(t)

    def ours():
        return sl.catmull_rom(points).sample(10)

    def before():
        return previous.catmull_rom(points).sample(10)

    assert np.allclose(ours(), oracle(), rtol=0, atol=1e-9 * np.abs(points).max())
    assert np.array_equal(ours(), before())
    new, old, scipy = medians([ours, before, oracle], repeat)
    header("Catmull-Rom, n = 100,000, build + sample(10)", "CHS")
    results = [bool(row("this commit", new, scipy, "<=0.5x"))]
    row("previous commit", old, scipy, "<=0.5x")
    row("this commit / previous", new, old)
    return results


def bench_bezier(previous: ModuleType, repeat: int, rng: np.random.Generator) -> list[bool]:
    control = rng.normal(size=(4, 2))
    t = rng.random(1_000_000)
    curve, old_curve = sl.BezierCurve(control), previous.BezierCurve(control)
    oracle = BPoly(control[:, None, :], [0.0, 1.0])
    assert np.allclose(curve(t), oracle(t), rtol=0, atol=1e-12)
    new, old, scipy = medians([lambda: curve(t), lambda: old_curve(t), lambda: oracle(t)], repeat)
    header("\nCubic Bézier curve, m = 1,000,000", "BPoly")
    results = [bool(row("this commit", new, scipy, "<=0.5x"))]
    row("previous commit", old, scipy, "<=0.5x")
    row("this commit / previous", new, old)
    return results


def bench_bspline(previous: ModuleType, repeat: int, rng: np.random.Generator) -> list[bool]:
    results = []
    t = rng.random(1_000_000)
    for degree, kind in ((3, "clamped"), (3, "random"), (5, "clamped")):
        n = 1_000
        points = rng.normal(size=(n, 2))
        if kind == "random":
            inner = np.sort(rng.random(n - degree - 1))
            knots = np.concatenate([np.zeros(degree + 1), inner, np.ones(degree + 1)])
        else:
            knots = sl.bspline_knots(n, degree)
        spline = sl.BSpline(points, degree, knots)
        old_spline = previous.BSpline(points, degree, knots)
        oracle = ScipyBSpline(knots, points, degree)
        assert np.allclose(spline(t), oracle(t), rtol=0, atol=1e-12)
        per = 1_000_000 // spline.n_segments
        assert np.allclose(spline.sample(per), oracle(spline.sample_parameters(per)), atol=1e-12)
        calls = [lambda c=curve: c(t) for curve in (spline, old_spline, oracle)]
        new, old, scipy = medians(calls, repeat)
        samples = [lambda c=curve, per=per: c.sample(per) for curve in (spline, old_spline)]
        new_sample, old_sample = medians(samples, repeat)
        lessons = degree == 3  # the degree the lessons use
        header(f"\nB-spline, degree {degree}, {kind} knots, 1,000 points, m = 1e6", "scipy")
        ok = row("curve(t)", new, scipy, "<=1x" if lessons else "")
        row("previous commit, curve(t)", old, scipy)
        print(f"  {'':<34} {'this':>11}  {'previous':>11}")
        ok2 = row("curve(t) / previous", new, old, "<=1.5x" if lessons else "")
        ok3 = row("sample / previous", new_sample, old_sample, "<=1.5x" if lessons else "")
        results += [bool(x) for x in (ok, ok2, ok3) if x is not None]
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--previous", type=Path, required=True, help="a checkout to compare")
    parser.add_argument("--repeat", type=int, default=15, help="timing samples per case")
    args = parser.parse_args()
    previous = load_previous(args.previous)
    rng = np.random.default_rng(2022)
    print(f"numpy {np.__version__}, median of {args.repeat} samples per case")
    print(f"this: {Path(sl.__file__).parent}, previous: {Path(previous.__file__).parent}\n")
    results = bench_catmull_rom(previous, args.repeat, rng)
    results += bench_bezier(previous, args.repeat, rng)
    if hasattr(previous, "BSpline"):  # an older commit may have none
        results += bench_bspline(previous, args.repeat, rng)
    print(f"\ntargets met: {sum(results)} of {len(results)}")


if __name__ == "__main__":
    main()
