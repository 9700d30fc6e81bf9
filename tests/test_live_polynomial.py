"""The live figures of lesson 02: what the page draws is the core's polynomial.

As for lesson 04 (``test_live_figures.py``): at random states of every figure the page's
interpreter (``scene.js`` under Node.js) draws what the kernel's does, to 1e-12 relative,
and the kernel's layers are the core's curves, checked against independent oracles
(numpy's least squares and polynomial fits, closed forms, scipy's barycentric
interpolator).
"""

from __future__ import annotations

import numpy as np
import pytest
from live_helpers import assert_page_draws_the_kernels, close, page_evaluate, random_points

import splinelab as sl
from splinelab.widgets import lessons_polynomial as lp
from splinelab.widgets.live import const, horner_values, line
from splinelab.widgets.live._scene import _Context, _evaluate, encode

T = np.linspace(0.0, 1.0, 257)


def monomials(coefficients, t) -> np.ndarray:
    """An independent evaluation: ``Σ_j a_j t^j`` with numpy's polyval."""
    coefficients = np.asarray(coefficients)
    return np.column_stack([np.polynomial.polynomial.polyval(t, c) for c in coefficients.T])


FACTORIES = {
    "cubic system": lambda p, rng: lp.explore_cubic_system(
        p[:4], vertical=bool(rng.random() < 0.5)
    ),
    "point count": lambda p, rng: lp.explore_point_count(
        p[:5], count=int(rng.choice([3, 4, 5])), a3=float(rng.uniform(-20, 20))
    ),
    "polynomial": lambda p, rng: lp.explore_polynomial(
        p[: int(rng.integers(2, 9))],
        t=float(rng.uniform(0, 1)),
        nodes=str(rng.choice(["uniform", "chebyshev"])),
        method=str(rng.choice(["vandermonde", "barycentric"])),
    ),
    "tangents": lambda p, rng: lp.explore_tangents(
        mode=str(rng.choice(lp.TANGENT_MODES)), points=p[:4]
    ),
    "runge": lambda p, rng: lp.explore_runge(
        n=int(rng.integers(2, 61)),
        nodes=str(rng.choice(["uniform", "chebyshev"])),
        method=str(rng.choice(lp.METHODS)),
    ),
}


def states(name: str, count: int = 16):
    rng = np.random.default_rng(abs(hash(name)) % 2**32)
    return [FACTORIES[name](random_points(10, rng), rng) for _ in range(count)]


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_the_page_draws_what_the_kernel_computes(name):
    figures = states(name, 6 if name == "runge" else 16)
    assert_page_draws_the_kernels([(f, None) for f in figures])


def test_the_columns_operation_makes_graphs_in_both_interpreters():
    rng = np.random.default_rng(1)
    a, b = rng.normal(size=(7, 2)), rng.normal(size=(9, 2))
    expr = {"op": "columns", "x": {"op": "const", "m": encode(a)}, "xcol": 1,
            "y": {"op": "const", "m": encode(b)}}  # fmt: skip
    scene = {"curves": {}, "layers": [{"name": "g", "kind": "line", "at": expr}]}
    kernel = _evaluate(expr, _Context(scene, np.zeros((2, 2)), {}, None))
    assert close(kernel, np.column_stack([a[:, 1], b[:7, 0]]))  # as many rows as the shorter
    drawn = page_evaluate([(scene, np.zeros((2, 2)), {}, None)])[0]
    assert close(drawn["layers"]["g"]["at"], kernel)


def test_the_horner_operation_is_the_cores_horner_bit_for_bit_in_both_interpreters():
    rng = np.random.default_rng(2)
    grid = np.column_stack([np.linspace(0, 1, 513), rng.normal(size=513)])
    cases, expected = [], []
    for degree, d, clip in [(0, 1, None), (1, 2, None), (7, 2, 3.0), (30, 1, None), (59, 1, 1e3)]:
        scales = 10.0 ** rng.uniform(-2, 14, (degree + 1, 1))
        coefficients = rng.normal(size=(degree + 1, d)) * scales
        t = grid if degree % 2 else np.vstack([grid, rng.uniform(-1.5, 1.5, (9, 2))])
        expr = horner_values(const(coefficients), {"op": "data", "key": "t"}, clip=clip)
        scene = {"data": {"t": encode(t)}, "layers": [line("p", expr)]}
        values = sl.curve.horner(coefficients, t[:, 0])  # the core, on the first column
        values = values if clip is None else np.clip(values, -clip, clip)
        kernel = _evaluate(expr, _Context(scene, np.zeros((2, 2)), {}, None))
        np.testing.assert_array_equal(kernel, values.reshape(-1, d))
        cases.append((scene, np.zeros((2, 2)), {}, None))
        expected.append(values.reshape(-1, d))
    assert np.abs(expected[-1]).max() == 1e3  # degree 59's values are huge: clipped
    for drawn, values in zip(page_evaluate(cases), expected, strict=True):
        np.testing.assert_array_equal(drawn["layers"]["p"]["at"], values)


def test_the_linspace_operation_is_numpys_bit_for_bit_in_both_interpreters():
    counts = list(range(0, 70)) + [257, 513]
    expr = {"op": "linspace", "start": {"param": "a"}, "stop": 1.0, "count": {"param": "n"}}
    scene = {"layers": [line("x", expr)]}
    cases = [(scene, np.zeros((2, 2)), {"n": n, "a": a}, None) for n in counts for a in (0.0, -2.5)]
    for (_, _, params, _), drawn in zip(cases, page_evaluate(cases), strict=True):
        expected = np.linspace(params["a"], 1.0, params["n"])
        kernel = _evaluate(expr, _Context(scene, np.zeros((2, 2)), params, None))
        np.testing.assert_array_equal(kernel[:, 0], expected)
        page = drawn["layers"]["x"].get("at", np.zeros((0, 1)))
        np.testing.assert_array_equal(page.reshape(-1), expected)


@pytest.mark.parametrize("trial", range(8))
def test_the_cubic_system_draws_the_solution_of_a_x_equals_p(trial):
    rng = np.random.default_rng(trial)
    p = random_points(4, rng)
    figure = lp.explore_cubic_system(p)
    x = np.linalg.solve(np.vander(np.arange(4) / 3, 4, increasing=True), p)
    assert close(figure.layer("curve"), monomials(x, T), 1e-10)
    assert close(figure.all_readouts["coefficients X = [a_j, b_j]"], x, 1e-10)
    assert close(figure.layer("curve")[[0, -1]], p[[0, 3]], 1e-10)  # c(t_i) = P_i
    html = figure.system_html
    assert html.count("<table") == 3
    assert "A X = P" in html


def test_vertical_drag_only_keeps_x_and_the_x_column():
    p = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    figure = lp.explore_cubic_system(p, vertical=True)
    assert figure.current_scene["keep_x_when"] == "vertical"  # the page keeps x too
    before = figure.all_readouts["coefficients X = [a_j, b_j]"][:, 0].copy()
    figure.move_point(0, [2.5, 1.0])
    assert figure.points[0].tolist() == [0.0, 1.0]
    after = figure.all_readouts["coefficients X = [a_j, b_j]"]
    np.testing.assert_array_equal(after[:, 0], before)
    assert after[0, 1] == pytest.approx(1.0)  # b_0 = y(0) = y_0
    figure.set(vertical=False)
    figure.move_point(0, [2.5, 1.0])
    assert figure.points[0].tolist() == [2.5, 1.0]


@pytest.mark.parametrize("trial", range(10))
def test_point_count_draws_the_family_the_cubic_and_least_squares(trial):
    rng = np.random.default_rng(100 + trial)
    p = random_points(5, rng)
    a3 = float(rng.uniform(-20, 20))
    three = lp.explore_point_count(p, count=3, a3=a3)
    # the cubic through P_0, P_1, P_2 at 0, 1/2, 1 with a_3 = b_3 = a3, by hand
    rows = np.vstack([np.vander([0.0, 0.5, 1.0], 4, increasing=True), [0, 0, 0, 1]])
    coefficients = np.linalg.solve(rows, np.vstack([p[:3], [a3, a3]]))
    assert close(three.layer("cubic"), monomials(coefficients, T), 1e-9)
    assert close(three.all_readouts["coefficients [a_j, b_j] of the cubic"], coefficients, 1e-9)
    family = three.layer("family").reshape(len(lp.FAMILY_A3), T.size, 2)
    for a, member in zip(lp.FAMILY_A3, family, strict=True):
        assert close(member[[0, 128, 256]], p[:3], 1e-9)  # every member passes the points
        c = np.linalg.solve(rows, np.vstack([p[:3], [a, a]]))
        assert close(member, monomials(c, T), 1e-9)
    assert three.all_readouts["residual norm"] < 1e-9 * np.abs(p).max()
    assert three.current_scene["point_style"]["hollow"] == [3, 4]

    four = lp.explore_point_count(p, count=4)
    x = np.linalg.solve(np.vander(np.arange(4) / 3, 4, increasing=True), p[:4])
    assert close(four.layer("cubic"), monomials(x, T), 1e-9)

    five = lp.explore_point_count(p, count=5)
    nodes = np.linspace(0, 1, 5)
    fit = np.linalg.lstsq(np.vander(nodes, 4, increasing=True), p, rcond=None)[0]
    assert close(five.layer("cubic"), monomials(fit, T), 1e-9)
    assert close(five.layer("fitted"), monomials(fit, nodes), 1e-9)
    residuals = monomials(fit, nodes) - p
    assert five.all_readouts["residual norm"] == pytest.approx(np.linalg.norm(residuals))
    quartic = np.linalg.solve(np.vander(nodes, 5, increasing=True), p)
    assert close(five.layer("quartic"), monomials(quartic, T), 1e-8)
    assert close(five.layer("residuals"), np.stack([p, p + residuals], 1).reshape(-1, 2), 1e-9)


def test_point_count_cases_title_legend_and_the_slider():
    p = np.array([[0, 0], [1, 2], [2, 1.5], [3, 2.5], [4, 0]], float)
    figure = lp.explore_point_count(p)
    assert figure.current_scene["panels"][0]["title"] == "3 points: a family of cubics"
    slider = next(c for c in figure.widget.controls if c.get("name") == "a3")
    assert slider["page"]
    assert slider["shown_when"] == ["points", 3]
    figure.widget.params = {**figure.widget.params, "points": "5"}  # the page's dropdown
    figure.widget.revision += 1
    assert figure.params["points"] == 5
    assert "least squares" in figure.current_scene["panels"][0]["title"]
    labels = [item["label"] for item in figure.current_scene["legend"]]
    assert "residuals c(tᵢ) − Pᵢ" in labels
    assert "other cubics of the family" not in labels
    assert figure.all_readouts["equations, unknowns per coordinate"] == "5, 4"
    with pytest.raises(ValueError, match="points must be one of"):
        lp.explore_point_count(p, count=2)


@pytest.mark.parametrize("trial", range(10))
def test_the_polynomial_figure_draws_the_interpolant_and_its_graphs(trial):
    from scipy.interpolate import BarycentricInterpolator

    rng = np.random.default_rng(200 + trial)
    figure = FACTORIES["polynomial"](random_points(10, rng), rng)
    p, params = figure.points, figure.params
    n = p.shape[0]
    nodes = np.linspace(0, 1, n) if params["nodes"] == "uniform" else sl.chebyshev_nodes(n)
    oracle = BarycentricInterpolator(nodes, p)(T)
    assert close(figure.layer("curve"), oracle, 1e-8)
    assert close(figure.layer("cursor"), BarycentricInterpolator(nodes, p)([params["t"]]), 1e-8)
    assert close(figure.layer("x(t)"), np.column_stack([T, figure.layer("curve")[:, 0]]))
    assert close(figure.layer("y(t)"), np.column_stack([T, figure.layer("curve")[:, 1]]))
    assert close(figure.layer("nodes y"), np.column_stack([nodes, p[:, 1]]))
    assert close(figure.layer("y(t) at t"), [[params["t"], figure.layer("cursor")[0, 1]]])
    readouts = figure.all_readouts
    assert readouts["degree"] == n - 1
    assert close(readouts["nodes t_i"], nodes)


def test_adding_a_point_raises_the_degree():
    figure = lp.explore_polynomial(np.array([[0, 0], [1, 2], [2, 1.5], [3, 2.5]], float))
    assert figure.add_point([5.0, 1.0])
    assert figure.all_readouts["degree"] == 4
    assert figure.current_scene["curves"]["c"]["deg"] == 4
    for _ in range(3):
        assert figure.remove_point(0)
    assert not figure.remove_point(0)
    assert "at least 2 points" in figure.status


@pytest.mark.parametrize("mode", lp.TANGENT_MODES)
def test_tangents_draw_the_cubic_of_the_constraints(mode):
    rng = np.random.default_rng(7)
    p = random_points(4, rng)
    figure = lp.explore_tangents(mode=mode, points=p)
    if mode == "hermite":  # closed form: the Hermite basis
        m0, m1 = 3 * (p[2] - p[0]), 3 * (p[3] - p[1])
        t = T[:, None]
        expected = (
            (2 * t**3 - 3 * t**2 + 1) * p[0] + (t**3 - 2 * t**2 + t) * m0
            + (-2 * t**3 + 3 * t**2) * p[1] + (t**3 - t**2) * m1
        )  # fmt: skip
        tangents = np.array([m0, m1])
        bases = p[[0, 1]]
    else:
        rows = np.vstack([np.vander([0, 0.5, 1], 4, increasing=True), [0, 1, 1, 0.75]])
        tangents = 3 * (p[3] - p[1])[None]
        expected = monomials(np.linalg.solve(rows, np.vstack([p[:3], tangents])), T)
        bases = p[[1]]
    assert close(figure.layer("curve"), expected, 1e-9)
    assert close(figure.layer("tangents"), tangents)
    assert close(figure.layer("tangents", "from"), bases)
    readouts = figure.all_readouts
    assert close(readouts["tangents M"], tangents)
    if mode != "hermite":
        assert readouts["system rows"][3].tolist() == [0, 1, 1, 0.75]
    markers = figure.current_scene["point_style"]["markers"]
    assert markers == (["o", "o", "D", "D"] if mode == "hermite" else ["o", "o", "o", "D"])


def test_each_tangent_mode_keeps_its_points():
    figure = lp.explore_tangents(mode="hermite")
    figure.move_point(2, [2.0, 3.0])
    moved = figure.points
    figure.set(mode="3 points + 1 derivative")
    assert close(figure.points, lp.TANGENT_POINTS["3 points + 1 derivative"])
    # from the page: the new mode with the old points; the page adopts the mode's own
    view = figure.widget
    epoch = view.epoch
    view.params = {**view.params, "mode": "hermite"}
    view.revision += 1
    assert close(figure.points, moved)
    assert view.epoch == epoch + 1
    figure.reset()
    assert close(figure.points, lp.TANGENT_POINTS["hermite"])
    with pytest.raises(ValueError, match="mode must be one of"):
        lp.explore_tangents(mode="bezier")


def test_runge_draws_the_interpolant_the_errors_and_the_nodes():
    figure = lp.explore_runge(n=11)
    nodes = np.linspace(0, 1, 11)
    f = lp.runge_function
    assert close(figure.points, np.column_stack([nodes, f(nodes)]))
    assert figure.current_scene["fixed"] == "all"
    grid = figure.layer("interpolant")[:, 0]
    coefficients = np.polynomial.polynomial.polyfit(nodes, f(nodes), 10)
    y = np.polynomial.polynomial.polyval(grid, coefficients)
    assert close(figure.layer("interpolant")[:, 1], y, 1e-7)
    readouts = figure.all_readouts
    assert readouts["max error"] == pytest.approx(np.abs(y - f(grid)).max(), rel=1e-6)
    assert readouts["cond(A)"] == pytest.approx(np.linalg.cond(np.vander(nodes, increasing=True)))
    ring = figure.layer("current")
    assert ring.tolist() == [[11.0, pytest.approx(np.log10(readouts["max error"]))]]
    errors = figure.layer("error vandermonde")
    assert errors.shape == (59, 2)
    assert errors[9, 0] == 11
    assert errors[9, 1] == pytest.approx(np.log10(readouts["max error"]))
    assert "cannot be dragged" in figure.current_scene["locked_message"]


def test_runge_n_from_the_page_moves_the_nodes_and_chebyshev_tames_the_error():
    figure = lp.explore_runge(n=11)
    view = figure.widget
    epoch = view.epoch
    view.params = {**view.params, "n": 21, "nodes": "chebyshev", "method": "barycentric"}
    view.revision += 1
    assert figure.points.shape == (21, 2)
    assert view.epoch == epoch + 1
    assert close(figure.points[:, 0], sl.chebyshev_nodes(21))
    assert figure.all_readouts["max error"] < 0.02
    figure.set(nodes="uniform", n=30, method="vandermonde")
    readouts = figure.all_readouts
    assert readouts["cond(A)"].startswith("≥ 1/ε")
    assert "condition number" in readouts["Vandermonde warning"]
    assert figure.status == ""  # a warning is a readout, not an error


def test_runge_saves_every_n_for_the_page_without_a_kernel_and_the_page_draws_the_kernels():
    import json

    from splinelab.widgets.live import evaluate_scene
    from splinelab.widgets.live._figure import OFFLINE_BUDGET

    figure = lp.explore_runge(n=11)
    saved = figure.current_scene
    variants = figure.offline_variants()
    assert len(json.dumps(variants)) <= 0.85 * OFFLINE_BUDGET  # a margin under the budget
    by_n = {v["value"]: v for v in variants if v["param"] == "n"}
    assert set(by_n) == set(range(2, 61)) - {11}
    assert {v["param"] for v in variants} == {"n", "nodes", "method"}
    cases, kernels = [], []
    for n, variant in sorted(by_n.items()):
        scene = figure.variant_scene(saved, variant)
        points = figure.variant_points(saved, variant)
        kernel = lp.explore_runge(n=n)
        assert scene == kernel.current_scene
        np.testing.assert_array_equal(points, kernel.points)  # the page's own linspace
        np.testing.assert_array_equal(points, lp.runge_points(n))
        # the page evaluates the rebuilt scene, and the points its "points" expression makes
        probe = {**scene, "layers": [*scene["layers"], line("points", scene["points"])]}
        cases.append((probe, points, variant["params"], None))
        kernels.append(kernel)
    for kernel, drawn in zip(kernels, page_evaluate(cases), strict=True):
        n = kernel.params["n"]
        np.testing.assert_array_equal(drawn["layers"]["points"]["at"], kernel.points)
        expected = evaluate_scene(kernel.current_scene, kernel.points, kernel.params)["layers"]
        for name, arrays in expected.items():
            assert close(drawn["layers"][name]["at"], arrays["at"]), (n, name)
        # the interpolant is the core's Horner evaluation of the kernel's coefficients
        drawn_y = drawn["layers"]["interpolant"]["at"][:, 1]
        core = sl.curve.horner(kernel.curve.coefficients[:, 1], lp._FINE)
        np.testing.assert_array_equal(drawn_y, np.clip(core, -1e3, 1e3))
        # and the readout is its error (the lesson's words), the ring a row of the table
        error = float(np.abs(core - lp.runge_function(lp._FINE)).max())
        assert kernel.all_readouts["max error"] == error
        assert drawn["layers"]["current"]["at"].tolist() == [[n, np.log10(max(error, 1e-17))]]
    assert error > 1.0  # n = 60: Runge's swing, drawn as the kernel computes it
    assert by_n[60]["readouts"] == kernels[-1].widget.kernel_readouts
    assert (
        "digits of the coefficients can be trusted"
        in dict(by_n[60]["readouts"])["Vandermonde warning"]
    )


@pytest.mark.parametrize(
    ("call", "error", "match"),
    [
        (lambda: lp.explore_cubic_system(np.zeros((3, 2))), ValueError, "at least 4"),
        (lambda: lp.explore_cubic_system(np.zeros((5, 2))), ValueError, "at most 4"),
        (lambda: lp.explore_point_count(np.zeros((4, 2))), ValueError, "at least 5"),
        (lambda: lp.explore_point_count(np.eye(5, 2), a3=30), ValueError, "a3 must lie in"),
        (lambda: lp.explore_polynomial(np.eye(3, 2), t=2), ValueError, "t must lie in"),
        (lambda: lp.explore_polynomial(np.eye(3, 2), nodes="random"), ValueError, "nodes"),
        (lambda: lp.explore_polynomial(np.eye(3, 2), q=1), TypeError, "no parameter 'q'"),
        (lambda: lp.explore_runge(n=61), ValueError, "n must lie in"),
        (lambda: lp.explore_runge(n=2.5), TypeError, "n"),
        (lambda: lp.explore_runge(method="qr"), ValueError, "method must be one of"),
        (lambda: lp.explore_tangents(points=np.zeros((3, 2))), ValueError, "at least 4"),
    ],
)
def test_bad_input_is_a_clear_error(call, error, match):
    with pytest.raises(error, match=match):
        call()


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_static_image_and_repr(name):
    figure = states(name, 1)[0]
    bundle = figure._repr_mimebundle_()
    assert bundle["image/png"]
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert repr(figure).startswith(type(figure).__name__)


def test_the_module_uses_no_private_name_of_the_base():
    import inspect
    import re

    from splinelab.widgets.live._figure import LiveFigure

    base = set(re.findall(r"self\.(_\w+)", inspect.getsource(LiveFigure)))
    used = set(re.findall(r"self\.(_\w+)", inspect.getsource(lp)))
    assert not used & base, sorted(used & base)
