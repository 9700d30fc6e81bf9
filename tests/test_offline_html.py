"""The offline HTML edition: built with one command, opened with the network blocked.

The build runs every lesson with its widget state and fetches the pinned npm files once
(from the registry, checked against their sha512). Each page is then opened from disk in
headless Chromium with every request that is not a local file aborted and recorded: no
request may leave the machine, no local file may be missing, and every figure, control and
formula must be drawn.
"""

from __future__ import annotations

import base64
import contextlib
import hashlib
import html
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import numpy as np
import pytest

from splinelab import offline_html
from splinelab import widgets as sw
from splinelab.widgets.live import _figure as live_figure

ROOT = Path(__file__).resolve().parents[1]
LESSONS = sorted((ROOT / "lessons").glob("[0-9][0-9]_*.ipynb"))
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


@pytest.fixture(scope="module")
def edition(tmp_path_factory, executed_lessons):
    output = tmp_path_factory.mktemp("offline-html")
    cache = tmp_path_factory.mktemp("npm-cache")
    messages = []
    # each lesson's page from the session's one run of it (tests/executed_lessons.py,
    # the run that tests/test_offline.py checks was offline), as build() runs it
    pages = offline_html.build(
        output,
        ROOT / "lessons",
        cache=cache,
        log=messages.append,
        execute=lambda path, timeout: executed_lessons(path).notebook(),
    )
    return output, pages, messages, cache


def _explorer_outputs(lesson: Path) -> int:
    """How many outputs of the stored lesson are explorers (a widget view with a PNG)."""
    notebook = nbformat.read(lesson, as_version=4)
    return sum(
        1
        for cell in notebook.cells
        for output in cell.get("outputs", [])
        if WIDGET_VIEW in output.get("data", {}) and "image/png" in output.get("data", {})
    )


# ------------------------------------------------------------------------ the build
def test_build_writes_a_page_per_lesson_and_an_index(edition):
    output, pages, messages, _ = edition
    assert [p.name for p in pages] == [p.with_suffix(".html").name for p in LESSONS] + [
        "index.html"
    ]
    index = (output / "index.html").read_text()
    for lesson in LESSONS:
        assert f'href="{lesson.with_suffix(".html").name}"' in index
    assert len(messages) == len(pages)


def test_pages_keep_the_widget_state_and_load_scripts_only_from_beside_them(edition):
    output, pages, _, _ = edition
    for page in pages[:-1]:
        text = page.read_text()
        assert 'type="application/vnd.jupyter.widget-state+json"' in text, page.name
        sources = re.findall(r"<script[^>]*\ssrc=\"([^\"]+)\"", text)
        sources += re.findall(r"\.src\s*=\s*\"([^\"]+)\"", text)
        sources += re.findall(r"<link[^>]*\shref=\"([^\"]+)\"", text)
        assert sources, page.name
        for source in sources:
            assert not re.match(r"[a-z]+:", source), f"{page.name} loads {source}"
            assert (output / source).is_file(), f"{page.name} loads {source}: missing"
        assert "cdn" not in " ".join(sources).lower()


def test_lecturers_notes_and_solutions_stay_out_of_the_students_pages(edition):
    from splinelab import exercises as ex

    _, pages, _, _ = edition
    notes = (ROOT / "lessons" / "lecturer-notes.md").read_text()
    lines = [line for line in notes.splitlines() if line.startswith("- **Land:**")]
    assert lines, "the notes file has notes to leave out"
    for page in pages:
        text = html.unescape(page.read_text())
        assert "Lecturer's notes" not in text
        for line in lines:
            assert line.removeprefix("- **Land:** ") not in text, page.name
        for exercise in ex.catalogue():
            body = exercise.source.split("\n", 1)[1].strip()
            assert body not in text, f"{page.name} shows the solution of {exercise.name}"


def test_links_between_lessons_point_at_the_pages(edition):
    _, pages, _, _ = edition
    for page in pages[:-1]:
        text = page.read_text()
        assert not re.search(r'href="[^"]*\.ipynb', text), page.name
        for target in re.findall(r'href="(\d\d_[\w-]+\.html)', text):
            assert (page.parent / target).exists(), f"{page.name} links {target}"


def test_the_pinned_live_figure_front_end_is_the_one_anywidget_asks_for():
    import anywidget
    from anywidget._version import _ANYWIDGET_SEMVER_VERSION as wanted

    (asset,) = [a for a in offline_html.ASSETS if a.name == "anywidget"]
    assert asset.version == anywidget.__version__, "the npm and the PyPI package are one release"
    # the widgets ask for "~0.11.*": the same major and minor version
    assert wanted.startswith("~"), wanted
    major, minor, _ = asset.version.split(".")
    assert wanted[1:].split(".")[:2] == [major, minor], f"anywidget asks for {wanted}"
    assert ("dist/index.js", "anywidget") in asset.files
    assert ("LICENSE", "anywidget") in asset.files
    template = (offline_html.TEMPLATE / "splinelab-offline" / "index.html.j2").read_text()
    assert '"anywidget": "{{ resources.static }}/anywidget/index"' in template


def test_live_figures_carry_their_code_in_the_saved_state_and_blob_urls_are_allowed(edition):
    output, *_ = edition
    text = (output / "04_cardinal.html").read_text()
    state = json.loads(_saved_state(text))["state"]
    live = [m for m in state.values() if m["model_module"] == "anywidget"]
    assert len(live) == _explorer_outputs(ROOT / "lessons" / "04_cardinal.ipynb")
    for model in live:
        assert model["model_name"] == "AnyModel"
        assert model["state"]["_view_name"] == "AnyView"
        assert "export default" in model["state"]["_esm"]  # the figure's own code, inline
    # anywidget imports that code from a blob: URL: a Content-Security-Policy, if the page
    # had one, would have to allow it
    for policy in re.findall(r"Content-Security-Policy[^>]*content=\"([^\"]*)\"", text, re.I):
        assert "blob:" in policy, policy
    assert (output / "_static" / "anywidget" / "index.js").is_file()
    assert "anywidget` 0.11.0 (MIT)" in (output / "_static" / "THIRD-PARTY.md").read_text()


def test_live_figures_save_their_states_at_each_value_of_a_choice_small(edition):
    """The scenes at the other values of the kernel's discrete parameters, at most 100 KB
    of JSON per figure, each at the points it was computed from."""
    output, *_ = edition
    saved = {}
    for lesson in LESSONS:
        state = json.loads(_saved_state((output / lesson.with_suffix(".html").name).read_text()))
        for model in state["state"].values():
            if model["model_module"] != "anywidget":
                continue
            variants = model["state"].get("variants", [])
            assert len(json.dumps(variants)) <= live_figure.OFFLINE_BUDGET, lesson.name
            for variant in variants:
                assert variant["value"] != model["state"]["params"][variant["param"]]
                assert variant["params"][variant["param"]] == variant["value"]
                scene = live_figure.LiveFigure.variant_scene(model["state"]["scene"], variant)
                assert scene["layers"], lesson.name
            saved.setdefault(lesson.stem, set()).update(v["param"] for v in variants)
    # lesson 04's ends and closed, lesson 06's end conditions and knot multiplicity, ...
    assert {"ends", "closed"} <= saved["04_cardinal"], saved
    assert {"ends", "multiplicity"} <= saved["06_c2_splines"], saved
    assert {"n", "nodes", "method"} <= saved["02_polynomial"], saved  # Runge's every n
    assert sum(map(len, saved.values())) >= 15, saved


def _saved_state(text: str) -> str:
    state = re.search(
        r'<script type="application/vnd.jupyter.widget-state\+json">\s*(\{.*?\})\s*</script>',
        text,
        re.S,
    )
    assert state, "no saved widget state"
    return state.group(1)


def test_widget_state_is_protocol_2_which_the_pinned_renderer_reads(edition):
    _, pages, _, _ = edition
    (renderer,) = [a for a in offline_html.ASSETS if a.name == "@jupyter-widgets/html-manager"]
    assert renderer.version.startswith("1.")  # html-manager 1.x renders widget protocol 2
    assert json.loads(_saved_state(pages[0].read_text()))["version_major"] == 2


def test_a_tarball_that_does_not_match_its_pin_is_refused(tmp_path):
    asset = offline_html.ASSETS[0]
    (tmp_path / asset.tarball.replace("/", "__")).write_bytes(b"not the package")
    with pytest.raises(ValueError, match=rf"{asset.name}@{asset.version}: the tarball's sha512"):
        offline_html.fetch_assets(tmp_path, registry="http://127.0.0.1:9/")


def test_an_unreachable_registry_says_how_to_fill_the_cache(tmp_path):
    with pytest.raises(OSError, match=r"cannot fetch .* fill the cache .*\(--fetch-only\)"):
        offline_html.fetch_assets(tmp_path, registry="http://127.0.0.1:9/")


def test_integrity_is_checked_with_the_registry_format():
    data = b"splinelab"
    digest = base64.b64encode(hashlib.sha512(data).digest()).decode()
    asset = offline_html.Asset("x", "1.0.0", f"sha512-{digest}", "MIT", ())
    offline_html._check_integrity(data, asset)  # no error
    with pytest.raises(ValueError, match=r"x@1\.0\.0"):
        offline_html._check_integrity(data + b"!", asset)


def test_no_lessons_is_a_clear_error(tmp_path):
    with pytest.raises(ValueError, match="lessons must be a folder of lesson notebooks"):
        offline_html.build(tmp_path / "out", tmp_path, cache=tmp_path)


# ------------------------------------------------------------- in the browser, offline
# The share of a figure's canvas pixels that are ink (all its panels' canvases).
INK = """(canvases) => {
    let ink = 0, area = 0;
    for (const c of canvases) {
        const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        for (let i = 0; i < data.length; i += 4) {
            if (data[i + 3] > 0 && (data[i] < 200 || data[i + 1] < 200 || data[i + 2] < 200)) ink++;
        }
        area += c.width * c.height;
    }
    return area ? ink / area : 0;
}"""
FIGURES = f"""() => {{
    const ink = {INK};
    return [...document.querySelectorAll('.splinelab-live')]
        .map(figure => ink([...figure.querySelectorAll('canvas')]));
}}"""
# Every figure there that drew a frame
DRAWN = (
    "[...document.querySelectorAll('.splinelab-live')]"
    "     .filter(f => f.__splinelab && f.__splinelab.frames > 0 && f.querySelector('canvas'))"
    "     .length"
)


@contextlib.contextmanager
def _offline_page(browser, page_path: Path, figures: int):
    """A page opened from disk with every non-file request aborted, once it has drawn
    ``figures`` figures and its formulas; and what left it (``left``, ``failed``, ``errors``)."""
    seen: dict = {"left": [], "failed": [], "errors": []}

    def only_local_files(route):
        if route.request.url.startswith("file://"):
            route.continue_()
        else:
            seen["left"].append(route.request.url)
            route.abort()

    context = browser.new_context(viewport={"width": 1200, "height": 900})
    try:
        context.route("**/*", only_local_files)
        page = context.new_page()
        page.on("requestfailed", lambda request: seen["failed"].append(request.url))
        page.on("console", lambda m: seen["errors"].append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda error: seen["errors"].append(str(error)))
        page.goto(page_path.as_uri())
        page.wait_for_function(
            f"{DRAWN} >= {figures} && document.querySelectorAll('mjx-container').length > 0",
            timeout=60_000,
        )
        page.wait_for_timeout(500)  # the saved images decode
        yield page, seen
    finally:
        context.close()


def _shown(page, seen: dict) -> dict:
    """What an offline page shows: its figures' ink, formulas, sliders and links."""
    return {
        **seen,
        "ink": page.evaluate(FIGURES),
        "formulas": page.locator("mjx-container").count(),
        "math_errors": page.locator("mjx-merror").count(),
        "sliders": page.locator(
            ".widget-slider, .widget-hslider, .splinelab-live input[type=range]"
        ).count(),
        "links": page.eval_on_selector_all("a[href]", "a => a.map(e => e.href)"),
    }


def _open_offline(browser, page_path: Path, explorers: int) -> dict:
    """Open a page from disk with every non-file request aborted; what it drew."""
    with _offline_page(browser, page_path, explorers) as (page, seen):
        return _shown(page, seen)


def _assert_nothing_left_the_machine(seen: dict) -> None:
    assert seen["left"] == [], f"requests left the machine: {seen['left']}"
    assert seen["failed"] == [], f"local files missing: {seen['failed']}"
    assert seen["errors"] == [], seen["errors"]
    assert seen["formulas"] > 0
    assert seen["math_errors"] == 0


@pytest.mark.browser
@pytest.mark.parametrize("lesson", LESSONS, ids=[p.stem for p in LESSONS])
def test_page_shows_every_figure_and_moves_every_slider_with_the_network_blocked(
    browser, edition, lesson
):
    """Every figure drawn with ink; then every slider of every figure recomputes it,
    switches it to a state the page saved, or says that it needs Python (and draws
    nothing it cannot compute)."""
    output, *_ = edition
    explorers = _explorer_outputs(lesson)
    with _offline_page(browser, output / lesson.with_suffix(".html").name, explorers) as (
        page,
        seen,
    ):
        shown = _shown(page, seen)
        _assert_nothing_left_the_machine(shown)
        ink = shown["ink"]
        assert len(ink) == explorers, f"{len(ink)} canvases drawn, {explorers} explorers saved"
        assert all(share > 0.005 for share in ink), f"blank figures: {ink}"
        if explorers:
            assert shown["sliders"] > 0
            _every_slider_recomputes_or_says_it_needs_python(page, lesson)
    _assert_nothing_left_the_machine(seen | {"formulas": 1, "math_errors": 0})


# What the page's first live figure drew: its points, frames, selected point and pixels
LIVE = """() => {
    const figure = document.querySelector('.splinelab-live').__splinelab;
    let hash = 0;
    for (const canvas of figure.root.querySelectorAll('canvas')) {
        const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
        for (let i = 0; i < data.length; i++) hash = (Math.imul(hash, 31) + data[i]) | 0;
    }
    return {points: Array.from(figure.P.data), frames: figure.frames, hash,
            selected: figure.selected, params: figure.params};
}"""
SAVED_STATE_NOTE = "from the saved state (no Python here)"
# Set a control of the page's first live figure as a student would; what it drew then
SET_CONTROL = """([name, value]) => {
    const figure = document.querySelector('.splinelab-live').__splinelab;
    const {input, c} = figure.inputs[name];
    if (c.kind === 'toggle') input.checked = value; else input.value = value;
    input.dispatchEvent(new Event('change'));
    let hash = 0;
    for (const canvas of figure.root.querySelectorAll('canvas')) {
        const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
        for (let i = 0; i < data.length; i++) hash = (Math.imul(hash, 31) + data[i]) | 0;
    }
    return {params: figure.params, status: figure.statusBox.textContent, hash,
            points: Array.from(figure.P.data),
            curve: Array.from(figure.result.layers['curve c'].at.data)};
}"""


@pytest.mark.browser
def test_live_figures_recompute_in_the_page_with_the_network_blocked(browser, edition):
    output, *_ = edition
    lesson = ROOT / "lessons" / "04_cardinal.ipynb"
    figures = _explorer_outputs(lesson)
    with _offline_page(browser, output / "04_cardinal.html", figures) as (page, seen):
        # every live figure drew its canvases, with ink on them
        live = page.locator(".splinelab-live")
        assert live.count() == figures
        ink = page.evaluate(
            f"() => [...document.querySelectorAll('.splinelab-live')]"
            f".map(f => ({INK})([...f.querySelectorAll('canvas')]))"
        )
        assert all(share > 0.005 for share in ink), f"blank live figures: {ink}"

        # the mouse drags a point of the first figure: up and to the right
        figure = live.first
        canvas = figure.locator("canvas[tabindex]").first
        canvas.scroll_into_view_if_needed()
        before = page.evaluate(LIVE)
        i = 1
        x, y = page.evaluate(
            """(i) => {
                const figure = document.querySelector('.splinelab-live').__splinelab;
                const panel = (figure.scene.drag_panels || [0])[0];
                const [x, y] = figure.pixel(panel, figure.P.data[2 * i], figure.P.data[2 * i + 1]);
                const box = figure.panels[panel].canvas.getBoundingClientRect();
                return [box.left + x, box.top + y];
            }""",
            i,
        )
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x + 40, y - 25, steps=5)
        page.mouse.up()
        page.wait_for_timeout(200)
        dragged = page.evaluate(LIVE)
        assert dragged["points"][2 * i] > before["points"][2 * i] + 1e-6, "not dragged right"
        assert dragged["points"][2 * i + 1] > before["points"][2 * i + 1] + 1e-6, "not up"
        assert [p for k, p in enumerate(dragged["points"]) if k // 2 != i] == [
            p for k, p in enumerate(before["points"]) if k // 2 != i
        ], "only the dragged point moves"
        assert dragged["frames"] > before["frames"]
        assert dragged["hash"] != before["hash"], "the canvas was not redrawn"

        # a slider of the figure recomputes it
        name, slider_id, further = page.evaluate(
            """() => {
                const figure = document.querySelector('.splinelab-live').__splinelab;
                const [name, {input}] = Object.entries(figure.inputs)
                    .find(([, {c}]) => c.kind === 'slider' && c.page);
                const up = Number(input.value) < Number(input.max);
                const further = up ? 'ArrowRight' : 'ArrowLeft';
                return [name, input.id, further];
            }"""
        )
        figure.locator(f"#{slider_id}").focus()
        for _ in range(5):
            page.keyboard.press(further)
        page.wait_for_timeout(200)
        slid = page.evaluate(LIVE)
        assert slid["params"][name] != dragged["params"][name], f"the slider left {name}"
        assert slid["frames"] > dragged["frames"]
        assert slid["hash"] != dragged["hash"], "the slider did not redraw the figure"

        # the keyboard: Tab to the canvas, ] picks the next point, → moves it right
        canvas.focus()
        page.keyboard.press("]")
        picked = page.evaluate(LIVE)["selected"]
        assert picked is not None
        page.keyboard.press("ArrowRight")
        page.wait_for_timeout(200)
        keyed = page.evaluate(LIVE)
        assert keyed["points"][2 * picked] > slid["points"][2 * picked], "→ did not move it"
        assert keyed["points"][2 * picked + 1] == pytest.approx(slid["points"][2 * picked + 1])
        assert keyed["hash"] != slid["hash"]

        # a choice the kernel computes (the ends): the saved page holds the figure at each
        # value, drawn at the points the student left, as the kernel draws it there
        switched = page.evaluate(SET_CONTROL, ["ends", "reflect"])
        assert switched["params"]["ends"] == "reflect"
        assert switched["status"] == "", switched["status"]
        assert switched["hash"] != keyed["hash"], "the figure did not change with its ends"
        points = np.array(switched["points"]).reshape(-1, 2)
        params = {k: v for k, v in switched["params"].items() if k != "comb"}
        kernel = sw.explore_cardinal(points, **params)
        np.testing.assert_allclose(
            np.array(switched["curve"]).reshape(-1, 2),
            kernel.layer("curve c"),
            rtol=1e-12,
            atol=1e-12 * np.abs(points).max(),
        )
        # two of the kernel's parameters away from the saved state: the page says so
        closed = page.evaluate(SET_CONTROL, ["closed", True])
        assert "needs Python" in closed["status"], closed["status"]
        assert closed["params"]["closed"] is False, "the toggle shows what is not drawn"
        assert closed["hash"] == switched["hash"], "a state the page cannot compute was drawn"
        back = page.evaluate(SET_CONTROL, ["ends", "control"])
        assert back["params"]["ends"] == "control"
        assert back["status"] == ""

        # the readouts only Python computes say where their values come from
        note = figure.locator(".splinelab-live-note").first
        note.wait_for(timeout=10_000)
        assert SAVED_STATE_NOTE in note.inner_text(), "the page did not know it has no kernel"
    _assert_nothing_left_the_machine(seen | {"formulas": 1, "math_errors": 0})


# Set Runge's n (lesson 02) as a student's slider would; what the figure shows then
SET_RUNGE_N = """(value) => {
    const figure = [...document.querySelectorAll('.splinelab-live')]
        .map(root => root.__splinelab).find(f => f.inputs.n && f.inputs.method);
    const {input} = figure.inputs.n;
    input.value = value;
    input.dispatchEvent(new Event('input'));
    return {params: figure.params, status: figure.statusBox.textContent,
            points: Array.from(figure.P.data), fixed: figure.scene.fixed,
            interpolant: Array.from(figure.result.layers.interpolant.at.data),
            current: Array.from(figure.result.layers.current.at.data),
            limits: figure.scene.panels[0].limits,
            readouts: figure.variant ? figure.variant.readouts : null};
}"""


@pytest.mark.browser
def test_runges_n_recomputes_in_the_page_as_the_kernel_draws_it(browser, edition):
    """Lesson 02 with no kernel: every n of Runge's figure is drawn from the saved
    coefficients as the kernel draws it (its Horner values, bit for bit), at its nodes,
    with the kernel's readouts; back at the saved n, the saved state."""
    output, *_ = edition
    lesson = ROOT / "lessons" / "02_polynomial.ipynb"
    with _offline_page(browser, output / "02_polynomial.html", _explorer_outputs(lesson)) as (
        page,
        seen,
    ):
        saved = page.evaluate(SET_RUNGE_N, 11)
        for n in (2, 3, 12, 35, 59, 60):
            shown = page.evaluate(SET_RUNGE_N, n)
            assert shown["status"] == "", (n, shown["status"])
            kernel = sw.explore_runge(n=n)
            assert shown["params"] == kernel.params
            np.testing.assert_array_equal(np.array(shown["points"]).reshape(-1, 2), kernel.points)
            for name in ("interpolant", "current"):
                drawn = np.array(shown[name]).reshape(-1, 2)
                np.testing.assert_array_equal(drawn, kernel.layer(name))
            assert shown["limits"] == kernel.current_scene["panels"][0]["limits"]
            assert shown["fixed"] == "all"
            assert shown["readouts"] == kernel.widget.kernel_readouts
        back = page.evaluate(SET_RUNGE_N, 11)
        assert back["interpolant"] == saved["interpolant"]
        assert back["points"] == saved["points"]
        assert back["readouts"] is None  # the saved state's own readouts again
    _assert_nothing_left_the_machine(seen | {"formulas": 1, "math_errors": 0})


# Every slider of every live figure on the page: [figure, name, computed in the page?, key]
SLIDERS = """() => [...document.querySelectorAll('.splinelab-live')].flatMap((root, i) =>
    Object.entries(root.__splinelab.inputs)
        .filter(([, {c, input}]) => c.kind === 'slider'
            && (input.closest('label') || input).style.display !== 'none')
        .map(([name, {input, c}]) => [i, name, Boolean(c.page),
            Number(input.value) < Number(input.max) ? 'ArrowRight' : 'ArrowLeft']))"""
# What figure i shows: a hash of its pixels, its frames, its parameters and status
SHOWS = """(i) => {
    const figure = [...document.querySelectorAll('.splinelab-live')][i].__splinelab;
    let hash = 0;
    for (const canvas of figure.root.querySelectorAll('canvas')) {
        const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
        for (let k = 0; k < data.length; k += 3) hash = (Math.imul(hash, 31) + data[k]) | 0;
    }
    return {hash, frames: figure.frames, params: figure.params,
            status: figure.statusBox.textContent};
}"""


#: The sliders a page without a kernel cannot follow (their states are not linear in
#: the figure's points and too many to save within the budget): they say they need Python.
NEED_PYTHON: dict[str, set[str]] = {}


def _every_slider_recomputes_or_says_it_needs_python(page, lesson: Path) -> None:
    """A key on every slider of every live figure on ``page``: a slider the page computes
    redraws its figure, one the kernel computes switches to a saved state or says that it
    needs Python and goes back; only those of :data:`NEED_PYTHON` do."""
    sliders = page.evaluate(SLIDERS)
    assert sliders, f"{lesson.stem} has no slider"
    computed = 0
    needing = set()
    for i, name, in_page, key in sliders:
        figure = page.locator(".splinelab-live").nth(i)
        figure.scroll_into_view_if_needed()
        before = page.evaluate(SHOWS, i)
        slider = page.evaluate(
            "([i, name]) => [...document.querySelectorAll('.splinelab-live')][i]"
            ".__splinelab.inputs[name].input.id",
            [i, name],
        )
        figure.locator(f"#{slider}").focus()
        page.keyboard.press(key)
        page.wait_for_timeout(150)
        after = page.evaluate(SHOWS, i)
        where = f"{lesson.stem}, figure {i}, slider {name}"
        moved = after["params"][name] != before["params"][name]
        if in_page or moved:  # the page computes it, or holds its state for the value
            computed += in_page
            assert moved, where
            assert after["frames"] > before["frames"], f"{where}: not redrawn"
            assert after["hash"] != before["hash"], f"{where}: the figure did not change"
            assert after["status"] == "", f"{where}: {after['status']!r}"
            if not in_page:  # back to the saved state, where the next slider starts
                page.keyboard.press("ArrowLeft" if key == "ArrowRight" else "ArrowRight")
                page.wait_for_timeout(150)
                assert page.evaluate(SHOWS, i)["params"] == before["params"], where
        else:  # the kernel's: its value goes back, and the page says why
            assert "needs Python" in after["status"], f"{where}: {after['status']!r}"
            assert after["hash"] == before["hash"], f"{where}: drew what it cannot compute"
            needing.add(name)
    assert computed, f"{lesson.stem}: no slider the page computes"
    assert needing == NEED_PYTHON.get(lesson.stem, set()), (lesson.stem, needing)


# Lesson 05's parametrization figure: move a point by (dx, dy) and set α; what it shows
KNOTS = """([alpha, move]) => {
    const figure = [...document.querySelectorAll('.splinelab-live')]
        .map((root) => root.__splinelab).find((f) => f.inputs.ends && f.inputs.alpha);
    if (move) {  // [i, dx, dy], or [i, j]: onto point j
        const [i, dx, dy] = move;
        const at = (k) => [figure.P.data[2 * k], figure.P.data[2 * k + 1]];
        figure.movePoint(i, dy === undefined ? at(dx) : [at(i)[0] + dx, at(i)[1] + dy]);
    }
    if (alpha !== null) {
        const {input} = figure.inputs.alpha;
        input.value = alpha;
        input.dispatchEvent(new Event('input'));
    }
    const layer = (name) => Array.from(figure.result.layers[name].at.data);
    return {params: figure.params, status: figure.statusBox.textContent, stale: figure.stale,
            points: Array.from(figure.P.data), curve: layer('curve'), loops: layer('loops')};
}"""


@pytest.mark.browser
def test_lesson_05s_knot_spacing_is_computed_in_the_page_offline(browser, edition):
    """α moves in the page with no kernel: at the saved points the saved cusps and loops
    of that α come with it; after a drag the curves still follow the points and α, and
    the kernel's layers are faded and said to be from the saved state."""
    output, *_ = edition
    lesson = ROOT / "lessons" / "05_applications.ipynb"
    with _offline_page(browser, output / "05_applications.html", _explorer_outputs(lesson)) as (
        page,
        seen,
    ):

        def kernel(shown, **params):
            points = np.array(shown["points"]).reshape(-1, 2)
            return sw.explore_parametrization(points, **{**shown["params"], **params})

        def same(drawn, expected):
            expected = np.asarray(expected).reshape(-1, 2)
            np.testing.assert_allclose(
                np.array(drawn).reshape(-1, 2), expected, rtol=0,
                atol=1e-12 * max(1.0, np.abs(expected).max(initial=0.0)),
            )  # fmt: skip

        at_saved = page.evaluate(KNOTS, [0.5, None])
        assert at_saved["params"]["alpha"] == 0.5
        assert at_saved["status"] == "", at_saved["status"]
        assert not at_saved["stale"]
        figure = kernel(at_saved)
        same(at_saved["curve"], figure.layer("curve"))
        same(at_saved["loops"], figure.layer("loops"))  # the saved variant's

        dragged = page.evaluate(KNOTS, [None, [1, 0.3, -0.2]])
        assert dragged["stale"]
        assert "Faded" in dragged["status"], dragged["status"]
        assert "from the saved state" in dragged["status"]
        same(dragged["curve"], kernel(dragged).layer("curve"))  # followed the drag
        same(dragged["loops"], at_saved["loops"])  # the kernel's: as they were

        chordal = page.evaluate(KNOTS, [1.0, None])
        assert chordal["params"]["alpha"] == 1.0
        assert "needs Python" not in chordal["status"]
        assert "Faded" in chordal["status"]
        same(chordal["curve"], kernel(chordal).layer("curve"))

        # onto its neighbour: no knot interval, as the core says; the figure stays as it was
        onto = page.evaluate(KNOTS, [None, [2, 1]])
        assert "ValueError: consecutive points must be distinct" in onto["status"]
        assert "last valid state" in onto["status"]
        assert onto["points"] == chordal["points"], "a point moved where nothing is drawn"
        assert onto["curve"] == chordal["curve"]
        again = page.evaluate(KNOTS, [None, [2, 0.1, 0.1]])
        assert "ValueError" not in again["status"]
        same(again["curve"], kernel(again).layer("curve"))
    _assert_nothing_left_the_machine(seen | {"formulas": 1, "math_errors": 0})


@pytest.mark.browser
def test_index_page_links_every_lesson_with_the_network_blocked(browser, edition):
    output, *_ = edition
    seen = _open_offline(browser, output / "index.html", explorers=0)
    _assert_nothing_left_the_machine(seen)
    local = {link.rsplit("/", 1)[-1] for link in seen["links"] if link.startswith("file://")}
    assert {lesson.with_suffix(".html").name for lesson in LESSONS} <= local


def test_fetch_only_fills_the_cache_and_names_every_file(edition, tmp_path, capsys):
    *_, source = edition
    cache = tmp_path / "cache"
    # the cache the edition was built from holds every tarball: copy it, no network needed
    cache.mkdir()
    for tarball in source.iterdir():
        (cache / tarball.name).write_bytes(tarball.read_bytes())
    registry = "http://127.0.0.1:9/"  # would refuse: everything must come from the cache
    assert offline_html.main(["--fetch-only", "--cache", str(cache), "--registry", registry]) == 0
    printed = capsys.readouterr().out.splitlines()
    assert [line.split(":")[0] for line in printed] == [
        f"{a.name}@{a.version}" for a in offline_html.ASSETS
    ]


# ----------------------------------------------------- the command line, when it fails
def _run_command(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    environment = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run(
        [sys.executable, "-m", "splinelab.offline_html", *args],
        cwd=cwd,
        env=environment,
        capture_output=True,
        text=True,
        timeout=120,
    )


def _one_clear_line(result: subprocess.CompletedProcess, match: str) -> None:
    assert result.returncode != 0
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr  # one line, no traceback
    assert "Traceback" not in result.stderr
    assert re.search(match, lines[0]), lines[0]


def test_an_output_path_that_is_a_file_is_one_clear_line_and_stays_as_it_was(tmp_path):
    target = tmp_path / "edition.html"
    target.write_text("keep me")
    result = _run_command(str(target), "--lessons", str(ROOT / "lessons"), cwd=tmp_path)
    _one_clear_line(result, r"error: the output .*edition\.html is a file, not a folder")
    assert target.read_text() == "keep me"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["edition.html"]


def test_without_network_it_is_one_clear_line_and_writes_nothing(tmp_path):
    # an empty cache and a registry that refuses every connection: no network
    output = tmp_path / "build" / "offline-html"
    result = _run_command(
        str(output),
        "--lessons",
        str(ROOT / "lessons"),
        "--cache",
        str(tmp_path / "cache"),
        "--registry",
        "http://127.0.0.1:9",
        cwd=tmp_path,
    )
    _one_clear_line(result, r"error: cannot fetch http://127\.0\.0\.1:9/.* \(--fetch-only\)")
    assert list(tmp_path.iterdir()) == []  # no output folder, no empty cache


def test_fetch_only_without_network_is_one_clear_line(tmp_path):
    result = _run_command(
        "--fetch-only",
        "--cache",
        str(tmp_path / "c"),
        "--registry",
        "http://127.0.0.1:9",
        cwd=tmp_path,
    )
    _one_clear_line(result, r"error: cannot fetch")


def test_a_lesson_that_fails_leaves_no_half_made_edition(tmp_path, monkeypatch):
    lessons = tmp_path / "lessons"
    lessons.mkdir()
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("1 / 0")])
    nbformat.write(notebook, lessons / "00_broken.ipynb")
    output = tmp_path / "out" / "edition"
    # the npm files are not needed to show this: an empty set of them
    monkeypatch.setattr(offline_html, "fetch_assets", lambda *a, **k: {})
    with pytest.raises(Exception, match="ZeroDivisionError"):
        offline_html.build(output, lessons, log=lambda message: None)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lessons"]


def test_a_finished_edition_replaces_the_previous_one_whole(tmp_path, monkeypatch):
    lessons = tmp_path / "lessons"
    lessons.mkdir()
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("# One")])
    nbformat.write(notebook, lessons / "00_one.ipynb")
    output = tmp_path / "edition"
    output.mkdir()
    (output / "stale.html").write_text("from an older build")
    monkeypatch.setattr(offline_html, "fetch_assets", lambda *a, **k: {})
    pages = offline_html.build(output, lessons, log=lambda message: None)
    assert [p.name for p in pages] == ["00_one.html", "index.html"]
    assert sorted(p.name for p in output.iterdir()) == ["00_one.html", "_static", "index.html"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["edition", "lessons"]
