"""The real browser of the tests: JupyterLab on localhost and Debian's headless Chromium,
driven by Playwright (never Playwright's own browser download).

A test session starts ONE JupyterLab server and ONE Chromium, on first use, and shares
them across the browser tests (the ``lab`` and ``browser`` fixtures of conftest.py): each
test gets a folder of its own on the server, a workspace of its own (a fresh layout) and
a browser context of its own (a fresh profile); its kernels are shut down after it. The
browser tests run one after another (conftest.py keeps them together, and on one worker
under pytest-xdist), and the server and the browser stop after the last of them: a
running Playwright owns the thread's event loop, which the other tests need.

Without Chromium at /usr/bin/chromium or without playwright a browser test is skipped,
except in CI (the environment variable ``CI`` set, as ``.ci/run`` does), where it fails.
"""

from __future__ import annotations

import atexit
import importlib.util
import io
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
import uuid
from contextlib import contextmanager, suppress
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = Path("/usr/bin/chromium")
ARTIFACTS = ROOT / "test-artifacts"
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-dev-shm-usage",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    # a hidden tab must not slow its timers or frames down: measurements run in the page
    "--disable-background-timer-throttling",
    "--disable-renderer-backgrounding",
    "--disable-backgrounding-occluded-windows",
]
TIMEOUT_MS = 60_000
#: how long a JupyterLab server may take to answer after it was started, in seconds
STARTUP_S = 300
#: the kernel that presents: the lecturer's set-up (``SPLINELAB_STYLE=projector``)
PROJECTOR_KERNEL = "splinelab-projector"


# --------------------------------------------------------------------- requirements
def missing(reason: str):
    """Skip the test, or fail it in CI (where every browser test must run)."""
    if os.environ.get("CI"):
        pytest.fail(f"{reason} (CI is set: the browser tests must run here)")
    pytest.skip(reason)


def _sync_playwright():
    """``playwright.sync_api.sync_playwright``, once Chromium and playwright are found."""
    if not CHROMIUM.exists():
        missing(
            "Chromium not found at /usr/bin/chromium; install it with "
            "`apt-get install -y chromium chromium-driver` (Debian)"
        )
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        missing('playwright is not installed; `pip install -e ".[test]"` brings it')
    return sync_playwright


def requirements():
    """Like ``sync_playwright``: ``with requirements()() as playwright`` gives the session's
    Playwright (one per thread can run), left running for the next browser test; its
    ``launch_chromium`` is a new context on the session's Chromium."""
    _sync_playwright()

    @contextmanager
    def shared_playwright():
        SHARED.browser()
        yield SHARED.playwright

    return shared_playwright


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# ------------------------------------------------------------------------ JupyterLab
class JupyterLab:
    """A JupyterLab server on localhost: its state in ``folder``, its files under ``root``.

    ``start()`` waits until it answers; ``stop()`` ends it. Every notebook cell is attached
    to the page (windowing mode "none"), so that the tests can measure every figure.
    """

    def __init__(self, folder: Path, root: Path | None = None):
        self.folder = Path(folder)
        self.root = Path(root) if root is not None else self.folder
        self.port, self.token = free_port(), uuid.uuid4().hex
        self.base = f"http://127.0.0.1:{self.port}"
        self.state = {
            "JUPYTER_CONFIG_DIR": self.folder / "config",
            "JUPYTER_DATA_DIR": self.folder / "data",
            "JUPYTER_RUNTIME_DIR": self.folder / "runtime",
            "JUPYTERLAB_SETTINGS_DIR": self.folder / "lab-settings",
            "JUPYTERLAB_WORKSPACES_DIR": self.folder / "lab-workspaces",
            "IPYTHONDIR": self.folder / "ipython",
            "MPLCONFIGDIR": self.folder / "matplotlib",
        }
        self.runtime = self.state["JUPYTER_RUNTIME_DIR"]
        self.log_path = self.folder / "jupyter.log"
        self._server = None
        self._log = None

    def _write_settings(self) -> None:
        # no "get notified about Jupyter news?" prompt over the figure
        labconfig = self.state["JUPYTER_CONFIG_DIR"] / "labconfig"
        labconfig.mkdir(parents=True, exist_ok=True)
        (labconfig / "page_config.json").write_text(
            json.dumps(
                {"disabledExtensions": {"@jupyterlab/apputils-extension:announcements": True}}
            )
        )
        tracker = self.state["JUPYTERLAB_SETTINGS_DIR"] / "@jupyterlab" / "notebook-extension"
        tracker.mkdir(parents=True, exist_ok=True)
        (tracker / "tracker.jupyterlab-settings").write_text(json.dumps({"windowingMode": "none"}))
        # the lecturer's kernel: the same Python, started with the projector style
        kernel = self.state["JUPYTER_DATA_DIR"] / "kernels" / PROJECTOR_KERNEL
        kernel.mkdir(parents=True, exist_ok=True)
        (kernel / "kernel.json").write_text(
            json.dumps(
                {
                    "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
                    "display_name": "Python 3 (projector style)",
                    "language": "python",
                    "env": {"SPLINELAB_STYLE": "projector"},
                }
            )
        )

    def start(self) -> JupyterLab:
        self.root.mkdir(parents=True, exist_ok=True)
        self._write_settings()
        env = {**os.environ, **{k: str(v) for k, v in self.state.items()}}
        env.pop("MPLBACKEND", None)
        env.pop("SPLINELAB_STYLE", None)
        # the lessons' kernels see the lecturer's package (the reference solutions behind
        # ex.solution) as the tests do: from the checkout when it is not installed
        course = str(ROOT / "course")
        if importlib.util.find_spec("splinelab_course") is None or course in sys.path:
            env["PYTHONPATH"] = os.pathsep.join(filter(None, [course, env.get("PYTHONPATH")]))
        command = [
            sys.executable,
            "-m",
            "jupyter",
            "lab",
            "--no-browser",
            f"--port={self.port}",
            "--ip=127.0.0.1",
            f"--IdentityProvider.token={self.token}",
            f"--ServerApp.root_dir={self.root}",
            "--LabApp.expose_app_in_browser=True",
            "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
        ]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            command.append("--allow-root")
        self._log = self.log_path.open("w")
        self._server = subprocess.Popen(
            command, env=env, stdout=self._log, stderr=subprocess.STDOUT
        )
        # a loaded machine (several test runs on two cores) can take minutes to import the
        # server and its extensions: wait while the server lives, up to STARTUP_S
        deadline = time.monotonic() + STARTUP_S
        while True:
            try:
                self.api("GET", "status")
                return self
            except OSError:
                if self._server.poll() is not None or time.monotonic() > deadline:
                    self.stop()
                    raise RuntimeError(
                        "JupyterLab did not start:\n" + self.log_path.read_text()
                    ) from None
                time.sleep(0.3)

    def stop(self) -> None:
        if self._server is not None:
            self._server.terminate()
            try:
                self._server.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self._server.kill()
                self._server.wait()
            self._server = None
        if self._log is not None:
            self._log.close()
            self._log = None

    def api(self, method: str, path: str, body=None, timeout: float = 10):
        """One call of the server's REST API; the decoded JSON answer (None if empty)."""
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(
            f"{self.base}/api/{path}",
            data=data,
            method=method,
            headers={"Authorization": f"token {self.token}", "Content-Type": "application/json"},
        )
        with urllib.request.urlopen(request, timeout=timeout) as answer:
            text = answer.read()
        return json.loads(text) if text else None

    def url(self, path: str, workspace: str | None = None) -> str:
        """The address that opens ``path`` (relative to ``root``), in a fresh workspace."""
        workspace = workspace or f"test-{uuid.uuid4().hex[:12]}"
        return f"{self.base}/lab/workspaces/{workspace}/tree/{path}?token={self.token}"

    def folder_for(self, name: str) -> Path:
        """A new, empty folder under ``root`` for one test's notebooks."""
        folder = self.root / f"{name[:60]}-{uuid.uuid4().hex[:6]}"
        folder.mkdir(parents=True)
        return folder

    def kernel(self, notebook: str | Path | None = None) -> Kernel:
        """A second client on the kernel of ``notebook`` (of the only session if None)."""
        return Kernel(self.base, self.token, self.runtime, notebook, root=self.root)

    def shut_down_kernels(self, keep=()) -> None:
        """End every session's kernel but those of the session ids in ``keep``."""
        for session in self.api("GET", "sessions"):
            if session["id"] in keep:
                continue
            with suppress(OSError):
                self.api("DELETE", f"sessions/{session['id']}", timeout=30)

    def keep_log(self, stem: str) -> None:
        ARTIFACTS.mkdir(exist_ok=True)
        if self.log_path.exists():
            shutil.copy(self.log_path, ARTIFACTS / f"{stem}-jupyter.log")


@contextmanager
def jupyter_lab(tmp_path: Path):
    """A JupyterLab server of its own, serving ``tmp_path``: ``(base, token, runtime)``.

    Prefer the shared ``lab`` fixture; this starts a second server.
    """
    lab = JupyterLab(tmp_path).start()
    try:
        yield lab.base, lab.token, lab.runtime
    finally:
        lab.stop()


class Kernel:
    """A second client on a notebook's kernel, to read kernel-side values."""

    def __init__(self, base: str, token: str, runtime: Path, notebook=None, root=None):
        from jupyter_client import BlockingKernelClient

        with urllib.request.urlopen(f"{base}/api/sessions?token={token}", timeout=10) as r:
            sessions = json.load(r)
        if notebook is not None:
            wanted = Path(notebook)
            if root is not None and wanted.is_absolute():
                wanted = wanted.relative_to(root)
            sessions = [s for s in sessions if Path(s["path"]) == wanted]
        (session,) = sessions
        self.client = BlockingKernelClient(
            connection_file=str(runtime / f"kernel-{session['kernel']['id']}.json")
        )
        self.client.load_connection_file()
        self.client.start_channels()

    def run(self, code: str) -> str:
        """Run ``code`` in the notebook's namespace; what it printed."""
        out = []

        def hook(message):
            if message["msg_type"] == "stream":
                out.append(message["content"]["text"])

        reply = self.client.execute_interactive(code, output_hook=hook, timeout=30)
        assert reply["content"]["status"] == "ok", reply["content"]
        return "".join(out)

    def value(self, expression: str):
        """``expression`` evaluated in the notebook's namespace, through JSON."""
        return json.loads(self.run(f"import json as _json; print(_json.dumps({expression}))"))

    def close(self):
        self.client.stop_channels()


# --------------------------------------------------------------------------- Chromium
def launch_chromium(playwright, profile, *, args=(), width=1400, height=1000):
    """A fresh browser context of ``width`` × ``height``: on the session's Chromium when
    ``playwright`` is the session's (``profile`` and ``args`` unused), else a Chromium of its
    own with a persistent ``profile`` (a new folder)."""
    if playwright is SHARED.playwright:
        return SHARED.browser().new_context(viewport={"width": width, "height": height})
    return playwright.chromium.launch_persistent_context(
        str(profile),
        executable_path=str(CHROMIUM),
        headless=True,
        chromium_sandbox=False,
        args=[*FLAGS, *args],
        viewport={"width": width, "height": height},
    )


class Shared:
    """The session's one JupyterLab server and one Chromium, started on first use."""

    def __init__(self):
        self._manager = None
        self._playwright = None
        self._browser = None
        self._lab = None
        self._folder = None

    @property
    def playwright(self):
        return self._playwright

    def browser(self):
        if self._browser is None:
            sync_playwright = _sync_playwright()
            self._manager = sync_playwright()
            self._playwright = self._manager.start()
            self._browser = self._playwright.chromium.launch(
                executable_path=str(CHROMIUM),
                headless=True,
                chromium_sandbox=False,
                args=FLAGS,
            )
        return self._browser

    def lab(self) -> JupyterLab:
        if self._lab is None:
            _sync_playwright()
            self._folder = Path(tempfile.mkdtemp(prefix="splinelab-lab-"))
            self._lab = JupyterLab(self._folder, root=self._folder / "notebooks").start()
        return self._lab

    @property
    def running(self) -> bool:
        return self._browser is not None or self._lab is not None

    def close(self) -> None:
        if self._browser is not None:
            try:
                self._browser.close()
            finally:
                self._browser = None
                self._manager.__exit__(None, None, None)
                self._manager = self._playwright = None
        if self._lab is not None:
            self._lab.stop()
            self._lab = None
            shutil.rmtree(self._folder, ignore_errors=True)


SHARED = Shared()
atexit.register(SHARED.close)  # a script that forgets: no server left behind


# ----------------------------------------------------------------------- in the page
def open_notebook(page, base: str, token: str, name: str) -> None:
    """Show notebook ``name`` in JupyterLab on ``page`` and wait for its kernel."""
    page.set_default_timeout(TIMEOUT_MS)
    page.goto(f"{base}/lab/tree/{name}?token={token}")
    page.wait_for_selector(".jp-Notebook")
    wait_idle(page)


def open_in_lab(page, lab: JupyterLab, path) -> None:
    """Show notebook ``path`` (absolute, under ``lab.root``) in a fresh workspace."""
    page.set_default_timeout(TIMEOUT_MS)
    relative = Path(path).relative_to(lab.root).as_posix()
    page.goto(lab.url(relative))
    page.wait_for_selector(".jp-Notebook")
    wait_idle(page)


#: true once no cell waits or runs ("[*]") and at least ``n`` explorers show a figure
RAN_ALL = """(n) => {
    const prompts = [...document.querySelectorAll('.jp-Notebook .jp-InputPrompt')];
    const drawn = [...document.querySelectorAll('.splinelab-explorer')]
        .filter(e => e.querySelector('.splinelab-live-canvas') !== null);
    return !prompts.some(p => p.innerText.includes('*')) && drawn.length >= n;
}"""


def run_all(page, explorers: int = 1) -> None:
    """Run every cell; wait until all have run, ``explorers`` figures are drawn and the
    kernel is idle."""
    page.evaluate("window.jupyterapp.commands.execute('runmenu:run-all')")
    page.wait_for_function(RAN_ALL, arg=explorers, timeout=TIMEOUT_MS * 2)
    wait_idle(page)


def wait_idle(page) -> None:
    page.wait_for_function(
        "() => (document.querySelector('#jp-main-statusbar')?.innerText ?? '').includes('Idle')",
        timeout=TIMEOUT_MS,
    )


def pixels(locator) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(locator.screenshot())).convert("RGB"), dtype=int)


def readout(page, name: str) -> str:
    return page.locator(f'td[data-readout="{name}"]').inner_text().strip()


def wait_for_readout(page, name: str, expected: str) -> None:
    page.wait_for_function(
        """([name, expected]) => {
            const cell = document.querySelector(`td[data-readout="${name}"]`);
            return cell !== null && cell.innerText.trim() === expected;
        }""",
        arg=[name, expected],
        timeout=TIMEOUT_MS,
    )


def keep_failure(page, folder: Path, stem: str) -> None:
    """A full-page screenshot and the server's log (``folder/jupyter.log``), under
    test-artifacts/."""
    ARTIFACTS.mkdir(exist_ok=True)
    with suppress(Exception):  # a page that has crashed still leaves the log
        page.screenshot(path=str(ARTIFACTS / f"{stem}.png"), full_page=True)
    log = Path(folder) / "jupyter.log"
    if log.exists():
        shutil.copy(log, ARTIFACTS / f"{stem}-jupyter.log")


def notebook(path: Path, cells, kernel: str = "python3") -> Path:
    """Write a notebook of code cells (strings) or cells (nbformat nodes) to ``path``."""
    import nbformat

    made = [nbformat.v4.new_code_cell(c) if isinstance(c, str) else c for c in cells]
    nb = nbformat.v4.new_notebook(cells=made)
    set_kernel(nb, kernel)
    nbformat.write(nb, path)
    return path


def set_kernel(nb, kernel: str = "python3") -> None:
    nb.metadata["kernelspec"] = {
        "name": kernel,
        "display_name": "Python 3 (ipykernel)",
        "language": "python",
    }


# ------------------------------------------------------------ layout, in the page
#: Every visible explorer's drawn boxes, against the area it can be seen in.
#:
#: The visible area of a box is the viewport cut by every ancestor that clips it (its
#: overflow is not "visible"), following the containing blocks (an absolutely positioned
#: box is clipped only by positioned ancestors). For each explorer: its canvas (the
#: figure's panels), its controls (the figure's own and any ipywidgets beside it), its
#: readouts (the table and every cell), any element from the canvas up to the document
#: that scrolls sideways or can, the smallest text of the controls and readouts, and the
#: slide (the slideshow's panel, else the notebook's, as far as it is on screen).
MEASURE_EXPLORERS = """() => {
    const rect = (e) => {
        const b = e.getBoundingClientRect();
        return {left: b.left, right: b.right, top: b.top, bottom: b.bottom,
                width: b.width, height: b.height};
    };
    const shown = (e) => {
        if (e.offsetParent === null && getComputedStyle(e).position !== 'fixed') return false;
        const b = e.getBoundingClientRect();
        return b.width > 0 && b.height > 0 && getComputedStyle(e).visibility !== 'hidden';
    };
    const name = (e) => e.tagName.toLowerCase()
        + [...e.classList].filter(c => !c.startsWith('lm-')).slice(0, 3).map(c => '.' + c).join('');
    const visibleArea = (e) => {
        const area = {left: 0, top: 0, right: innerWidth, bottom: innerHeight};
        let position = getComputedStyle(e).position;
        for (let a = e.parentElement; a !== null; a = a.parentElement) {
            const style = getComputedStyle(a);
            if (position === 'fixed') break;
            const contains = style.position !== 'static' || style.transform !== 'none';
            if (position === 'absolute' && !contains) continue;  // not its containing block
            position = style.position;
            if (a === document.documentElement || a === document.body) continue;
            const b = a.getBoundingClientRect();
            if (style.overflowX !== 'visible') {
                area.left = Math.max(area.left, b.left + a.clientLeft);
                area.right = Math.min(area.right, b.left + a.clientLeft + a.clientWidth);
            }
            if (style.overflowY !== 'visible') {
                area.top = Math.max(area.top, b.top + a.clientTop);
                area.bottom = Math.min(area.bottom, b.top + a.clientTop + a.clientHeight);
            }
        }
        return area;
    };
    const overflow = (a) => `${name(a)} (${a.scrollWidth} px of content in ${a.clientWidth} px)`;
    const scrollsSideways = (from) => {
        const found = [];
        const check = (a) => {
            const style = getComputedStyle(a);
            const scrollable = ['auto', 'scroll'].includes(style.overflowX)
                || a === document.documentElement;
            if ((scrollable && a.scrollWidth > a.clientWidth + 1) || a.scrollLeft > 0)
                found.push(overflow(a));
        };
        for (let a = from; a !== null; a = a.parentElement) check(a);
        return found;
    };
    // the smallest text (sub- and superscripts aside): text nodes, and what a dropdown or
    // a slider's number box shows
    const smallestText = (elements) => {
        let smallest = null;
        const consider = (element, text) => {
            if (!text.trim() || element === null || !shown(element)) return;
            if (element.closest('sub, sup') !== null) return;
            const size = parseFloat(getComputedStyle(element).fontSize);
            if (smallest === null || size < smallest.px)
                smallest = {px: size, text: text.trim().slice(0, 30)};
        };
        for (const e of elements) {
            const walker = document.createTreeWalker(e, NodeFilter.SHOW_TEXT);
            for (let node = walker.nextNode(); node !== null; node = walker.nextNode()) {
                if (node.parentElement?.closest('select') == null)
                    consider(node.parentElement, node.textContent);
            }
            for (const field of e.querySelectorAll('select, input'))
                if (field.type !== 'checkbox') consider(field, field.value ?? '');
        }
        return smallest;
    };
    const boxOf = (label, e) => ({what: label, ...rect(e), area: visibleArea(e)});
    const CONTROLS = '.widget-inline-hbox, .widget-button, .widget-toggle-buttons, '
        + '.widget-play, .splinelab-live-control, .splinelab-live-button';
    return [...document.querySelectorAll('.splinelab-explorer')].map((root, index) => {
        if (!shown(root)) return null;
        const canvas = root.querySelector('.splinelab-live-panels')  // a live figure's panels
            ?? root.querySelector('canvas');
        const controls = [...root.querySelectorAll(CONTROLS)].filter(shown);
        const readouts = [...root.querySelectorAll('.splinelab-readouts')].filter(shown);
        const cells = readouts.flatMap(r => [...r.querySelectorAll('td, th')]).filter(shown);
        const cell = root.closest('.jp-Cell');
        const cells_ = [...document.querySelectorAll('.jp-Notebook .jp-Cell')];
        const output = root.closest('.jp-OutputArea-output') ?? root.parentElement;
        const inside = [...root.querySelectorAll('*')].filter(e =>
            ['auto', 'scroll'].includes(getComputedStyle(e).overflowX)
            && e.scrollWidth > e.clientWidth + 1 && shown(e));
        // the slide: the slideshow's panel (else the notebook's), as far as it is on screen
        const panel = root.closest('.jp-Deck') ?? root.closest('.jp-NotebookPanel');
        const slide = panel === null ? null : (() => {
            const b = panel.getBoundingClientRect();
            return {left: Math.max(0, b.left + panel.clientLeft),
                    right: Math.min(innerWidth, b.left + panel.clientLeft + panel.clientWidth),
                    top: Math.max(0, b.top), bottom: Math.min(innerHeight, b.bottom)};
        })();
        return {
            index,
            cell: cell === null ? null : cells_.indexOf(cell),
            slide,
            canvas: canvas === null || !shown(canvas) ? null : boxOf('canvas', canvas),
            output: rect(output),
            controls: controls.map(e => boxOf(name(e), e)),
            readouts: [...readouts, ...cells].map(e => boxOf(name(e), e)),
            sideways: [
                ...scrollsSideways(canvas ?? root),
                ...inside.map(overflow),
            ],
            text: smallestText([...controls, ...readouts]),
            viewport: {width: innerWidth, height: innerHeight},
            // a live figure: its bottom, and its panels' height at their own aspect (the
            // most the figure gives them when the room is there)
            figure: root.__splinelab === undefined ? null : (() => {
                const first = root.querySelector('canvas').getBoundingClientRect();
                // where its slide begins and ends: its first and last cells laid out (the
                // slideshow hides the others; it lays out a fragment before it shows it)
                const laid = cells_.map(c => c.getBoundingClientRect()).filter(b => b.height > 0);
                const start = laid[0] ?? {top: 0};
                const end = laid.length ? Math.max(...laid.map(b => b.bottom)) : 0;
                return {bottom: root.getBoundingClientRect().bottom, height: first.height,
                        natural: first.width * (root.__splinelab.scene.aspect || 0.6),
                        start: start.top, end};
            })(),
        };
    }).filter(e => e !== null);
}"""

#: resolves once every explorer is laid out for the area it has: for ``frames`` animation
#: frames in a row no figure drew a new frame (its ``data-frames`` counter, which the live
#: figure bumps on every frame it draws) and no canvas changed its size or place, and the
#: kernel is idle. A figure fits itself to a change of its area in the page, in the frame
#: the change is laid out in (a resize observer) or the next (the slideshow's class
#: changes): a few frames without a new one are the figure's signal that it is done, where
#: a fixed quiet time would be a guess at how long it takes.
SETTLED = """async ([frames, timeout]) => {
    const frame = () => new Promise(r => requestAnimationFrame(() => r()));
    const signature = () => [...document.querySelectorAll('.splinelab-explorer')]
        .map(explorer => `${explorer.dataset.frames ?? ''}:`
            + [...explorer.querySelectorAll('canvas')].map(c => {
                const b = c.getBoundingClientRect();
                return `${c.width}x${c.height}@${b.left.toFixed(0)},${b.width.toFixed(0)}`;
            }).join(','))
        .join(' ') + ` ${innerWidth}x${innerHeight}`;
    const idle = () => (document.querySelector('#jp-main-statusbar')?.innerText ?? '')
        .includes('Idle');
    const deadline = performance.now() + timeout;
    let last = signature(), same = 0;
    while (same < frames && performance.now() < deadline) {
        await frame();
        const now = signature();
        same = now === last && idle() ? same + 1 : 0;
        last = now;
    }
    return {settled: same >= frames, last};
}"""
#: resolves once the live figures have given the sidebar back after a slideshow ended:
#: they do it in a timeout of 150 ms set when the slideshow's mode attribute changes
#: (splinelab/widgets/live/figure.js, watchDeck); a timeout of the same delay set after
#: it runs after it, then one frame for the layout
AFTER_DECK_RESTORE = """() => new Promise(r =>
    setTimeout(() => requestAnimationFrame(() => r()), 150))"""
#: animation frames in a row without a change that count as settled
SETTLED_FRAMES = 3


def wait_settled(page, frames: int = SETTLED_FRAMES) -> None:
    """Wait until every figure is laid out for its area (no new frame, no canvas changing
    size or place, for ``frames`` animation frames in a row) and the kernel is idle."""
    result = page.evaluate(SETTLED, [frames, TIMEOUT_MS])
    assert result["settled"], f"the figures did not settle in {TIMEOUT_MS} ms: {result['last']}"


def set_sidebar(page, open_: bool) -> None:
    """Open the file browser in the left sidebar, or collapse the sidebar."""
    if open_:
        page.evaluate("window.jupyterapp.shell.activateById('filebrowser')")
    else:
        page.evaluate("window.jupyterapp.shell.collapseLeft()")
    page.wait_for_function("(open) => window.jupyterapp.shell.leftCollapsed === !open", arg=open_)
    if open_:  # and its tab drawn as the current one: what the live figures note when a
        # slideshow starts, to open again when it ends
        page.wait_for_function(
            """() => document.querySelector(
                '.jp-SideBar.jp-mod-left .lm-TabBar-tab.lm-mod-current[data-id="filebrowser"]')
                !== null"""
        )
