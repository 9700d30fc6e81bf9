"""The page's interpreter of a live figure's scene (``scene.js``), run under Node.js.

``page_evaluate(cases)`` evaluates ``[(scene, points, params, memory), ...]`` in one Node
process, as the page does, and returns each case's layers and readouts as numpy arrays:
the tests hold them to the kernel's interpreter and to the core.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

SCENE_JS = Path(__file__).resolve().parents[1] / "splinelab" / "widgets" / "live" / "scene.js"

RUNNER = r"""
const url = require("url").pathToFileURL(process.argv[1]).href;
let input = "";
process.stdin.on("data", (d) => (input += d));
process.stdin.on("end", async () => {
  const scene = await import(url);
  const out = [];
  for (const c of JSON.parse(input)) {
    const P = { rows: c.points.length, cols: 2, data: new Float64Array(c.points.flat()) };
    let memory = null;
    if (c.memory) {
      memory = {};
      for (const k in c.memory) memory[k] = new Float64Array(c.memory[k]);
    }
    const moved = scene.applyConstraint(c.scene, P, c.params);
    const r = scene.evaluateScene(c.scene, moved, c.params, memory);
    const layers = {};
    for (const name in r.layers) {
      layers[name] = {};
      for (const key of ["at", "from", "values"]) {
        const a = r.layers[name][key];
        if (a) layers[name][key] = { rows: a.rows, cols: a.cols, data: Array.from(a.data) };
      }
    }
    const readouts = {};
    for (const name in r.readouts) {
      const a = r.readouts[name];
      if (a) readouts[name] = { rows: a.rows, cols: a.cols, data: Array.from(a.data) };
    }
    out.push({ layers, readouts, changed: r.ctx.changed,
               points: Array.from(moved.data) });
  }
  process.stdout.write(JSON.stringify(out));
});
"""


def node() -> str:
    found = shutil.which("node")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail(
                "Node.js is needed to run the page's scene interpreter (apt-get install nodejs)"
            )
        pytest.skip("Node.js is not installed")
    return found


def _array(spec: dict) -> np.ndarray:
    return np.array(spec["data"], dtype=float).reshape(spec["rows"], spec["cols"])


def page_evaluate(cases) -> list[dict]:
    """Evaluate ``(scene, points, params, memory)`` cases with ``scene.js``."""
    payload = []
    for scene, points, params, memory in cases:
        payload.append({
            "scene": scene,
            "points": np.asarray(points, dtype=float).tolist(),
            "params": params,
            "memory": None if memory is None else {
                k: np.asarray(v, dtype=float).ravel().tolist() for k, v in memory.items()
            },
        })  # fmt: skip
    folder = Path(tempfile.mkdtemp(prefix="splinelab-scene-"))
    module = folder / "scene.mjs"  # an ES module by its name, as the page loads it
    shutil.copy(SCENE_JS, module)
    result = subprocess.run(
        [node(), "-e", RUNNER, str(module)],
        input=json.dumps(payload),
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    shutil.rmtree(folder, ignore_errors=True)
    if result.returncode != 0:
        raise RuntimeError(f"scene.js failed:\n{result.stderr}")
    out = []
    for item in json.loads(result.stdout):
        out.append({
            "layers": {
                name: {key: _array(a) for key, a in layer.items()}
                for name, layer in item["layers"].items()
            },
            "readouts": {name: _array(a) for name, a in item["readouts"].items()},
            "changed": item["changed"],
            "points": np.array(item["points"]).reshape(-1, 2),
        })  # fmt: skip
    return out


RNG = np.random.default_rng(20261223)


def random_points(n: int, rng=RNG) -> np.ndarray:
    """A wandering polygon of ``n`` points: distinct, mostly left to right, like a
    student's, at a scale of 1e-3, 1 or 50."""
    steps = np.column_stack([rng.uniform(0.3, 1.5, n), rng.normal(0, 1.0, n)])
    return np.cumsum(steps, axis=0) * rng.choice([1e-3, 1.0, 50.0])


def close(a, b, rtol=1e-12, size=1e-300) -> bool:
    """``a`` equals ``b`` (same shape) to ``rtol`` of their largest entry (or of ``size``,
    a drawing's)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(size, float(np.abs(a).max(initial=0.0)), float(np.abs(b).max(initial=0.0)))
    return a.shape == b.shape and bool(np.abs(a - b).max(initial=0.0) <= rtol * scale)


def assert_page_draws_the_kernels(cases) -> list[dict]:
    """Every case ``(figure, memory)``: what the page's interpreter draws (its points, every
    layer, every array readout) is the kernel's, to 1e-12; returns the page's results."""
    from splinelab.widgets.live import evaluate_scene

    page = page_evaluate([(f.current_scene, f.points, f.params, memory) for f, memory in cases])
    for (figure, memory), drawn in zip(cases, page, strict=True):
        names = [layer["name"] for layer in figure.current_scene["layers"]]
        assert len(names) == len(set(names)), names  # a layer hidden by its namesake
        kernel = evaluate_scene(figure.current_scene, figure.points, figure.params, memory)
        assert close(drawn["points"], figure.points)  # a constraint keeps the kernel's points
        assert set(drawn["layers"]) == set(kernel["layers"])
        for layer, arrays in kernel["layers"].items():
            for key, array in arrays.items():
                expected = array.reshape(-1, array.shape[-1]) if array.ndim else array
                assert close(drawn["layers"][layer][key], expected), (
                    type(figure).__name__, layer, key, figure.params,
                )  # fmt: skip
        for readout, value in kernel["readouts"].items():
            if isinstance(value, np.ndarray):
                shown = drawn["readouts"][readout]
                assert close(shown, value.reshape(np.shape(shown))), readout
    return page
