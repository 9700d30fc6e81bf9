"""The offline HTML edition: every lesson as a web page that needs neither kernel nor network.

    python -m splinelab.offline_html [OUTPUT] [--lessons DIR]

runs each lesson top to bottom in a fresh kernel, saves the widgets' state with it, and
writes ``OUTPUT/<lesson>.html`` (default ``build/offline-html``) with an ``index.html``.
The pages show every figure and every control as the lesson left them. Every figure is a
live figure (``splinelab.widgets.live``, an anywidget widget) that carries its own code and
state and keeps recomputing in the page as points are dragged and sliders moved; a readout
only Python can compute says it is from the saved state. The JavaScript the pages need
(the widget renderer, anywidget's front end, RequireJS and MathJax) is copied
beside them into ``_static/``, so the folder can be zipped, copied to a USB stick or put on
any static web server, and opened with no network at all.

Those files come from the npm registry, fetched once at pinned versions, checked against the
registry's sha512 and kept in a cache (``--cache``, default ``~/.cache/splinelab/npm``).
On a machine without the registry, fill the cache elsewhere with ``--fetch-only``
and copy it over.
"""

from __future__ import annotations

import argparse
import base64
import hashlib
import os
import re
import shutil
import sys
import tarfile
import tempfile
import time
import urllib.request
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["ASSETS", "Asset", "build", "execute_lesson", "fetch_assets", "main"]

REGISTRY = "https://registry.npmjs.org"


@dataclass(frozen=True)
class Asset:
    """One npm package the pages need, and the files taken from it."""

    name: str
    version: str
    integrity: str  # the registry's dist.integrity
    licence: str
    files: tuple[tuple[str, str], ...]  # (glob inside the package, folder under _static)

    @property
    def tarball(self) -> str:
        base = self.name.rsplit("/", 1)[-1]
        return f"{self.name}/-/{base}-{self.version}.tgz"


ASSETS = (
    Asset(
        "requirejs",
        "2.3.8",
        "sha512-7/cTSLOdYkNBNJcDMWf+luFvMriVm7eYxp4BcFCsAX0wF421Vyce5SXP17c+Jd5otXKGNehIonFlyQXSowL6Mw==",
        "MIT",
        (("require.js", "."),),
    ),
    Asset(
        # The widget renderer of ipywidgets 8 (widget protocol 2), with its fonts.
        "@jupyter-widgets/html-manager",
        "1.0.15",
        "sha512-5thBIV6ymNgmPVOHvzx+gGy8ZSKmSazhtGw4/c4xJDVzRhG9PTeQsRjF3FUTopvFi//SABeNz1yp47bCrJ3CQA==",
        "BSD-3-Clause",
        # Its modules are named @jupyter-widgets/...: RequireJS maps that prefix to
        # _static/widgets/, and the bundled fonts are looked up beside the module that
        # asks for them (@jupyter-widgets/ and @jupyter-widgets/html-manager/dist/).
        (
            ("dist/embed-amd.js", "widgets/html-manager/dist"),
            ("dist/embed.js.LICENSE.txt", "widgets/html-manager/dist"),
            ("dist/*.woff2", "widgets/html-manager/dist"),
            ("dist/*.woff", "widgets/html-manager/dist"),
            ("dist/*.woff2", "widgets"),
            ("dist/*.woff", "widgets"),
        ),
    ),
    Asset(
        # anywidget's front end (an AMD module), for the live figures (splinelab.widgets.live):
        # the Python package asks for the same version (anywidget._version), and the figure's
        # own JavaScript travels in the saved widget state (_esm), loaded from a blob: URL.
        "anywidget",
        "0.11.0",
        "sha512-LHZgW2j5UjyerZSZcO+BtZPXGMSORQV2bUT480hOR5x/BXS8sOradi/71amJfMueSEnKX0dqPwTfsOGHTsyZpQ==",
        "MIT",
        (("dist/index.js", "anywidget"), ("LICENSE", "anywidget")),
    ),
    Asset(
        # One file with every TeX extension and SVG output: no fonts to fetch.
        "mathjax",
        "3.2.2",
        "sha512-Bt+SSVU8eBG27zChVewOicYs7Xsdt40qm4+UpHyX7k0/O9NliPc+x77k1/FEsPsjKPZGJvtRZM1vO+geW0OhGw==",
        "Apache-2.0",
        (("es5/tex-svg-full.js", "mathjax"), ("LICENSE", "mathjax")),
    ),
)

TEMPLATE = Path(__file__).with_name("_offline_html")
LESSON = re.compile(r"^\d\d_[\w-]+\.ipynb$")
BANNER = (
    "Offline edition, with no Python kernel behind the page. Every figure recomputes here "
    "as you drag its points, press keys or move its sliders; what only Python can compute "
    "(some readouts and choices) keeps the saved state. To explore those too, open the "
    "lesson in JupyterLab or on Binder."
)


def _default_cache() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "splinelab" / "npm"


def _check_integrity(data: bytes, asset: Asset) -> None:
    algorithm, _, expected = asset.integrity.partition("-")
    digest = base64.b64encode(hashlib.new(algorithm, data).digest()).decode()
    if digest != expected:
        raise ValueError(
            f"{asset.name}@{asset.version}: the tarball's {algorithm} is {digest}, "
            f"the pinned integrity is {expected}"
        )


def fetch_assets(cache: Path | None = None, registry: str = REGISTRY) -> dict[Asset, Path]:
    """The pinned npm tarballs, downloaded once into ``cache`` and checked.

    Raises ``OSError`` (one sentence, with what to do) if the registry cannot be reached
    or the cache is not a folder, and ``ValueError`` if a tarball fails its check.
    """
    cache = Path(cache) if cache is not None else _default_cache()
    if cache.exists() and not cache.is_dir():
        raise NotADirectoryError(f"the npm cache {cache} is a file, not a folder")
    found = {}
    for asset in ASSETS:
        path = cache / asset.tarball.replace("/", "__")
        if path.exists():
            _check_integrity(path.read_bytes(), asset)
        else:
            url = f"{registry.rstrip('/')}/{asset.tarball}"
            try:
                with urllib.request.urlopen(url, timeout=120) as response:
                    data = response.read()
            except (OSError, ValueError) as error:
                reason = str(getattr(error, "reason", error))
                raise OSError(
                    f"cannot fetch {url} ({reason}); fill the cache {cache} on a machine "
                    "that reaches the npm registry (--fetch-only) and copy it here"
                ) from error
            _check_integrity(data, asset)
            cache.mkdir(parents=True, exist_ok=True)
            partial = path.with_suffix(".part")
            partial.write_bytes(data)
            partial.replace(path)
        found[asset] = path
    return found


def _install_assets(tarballs: dict[Asset, Path], static: Path) -> None:
    static.mkdir(parents=True, exist_ok=True)
    notices = ["# Third-party files in this folder", ""]
    for asset, tarball in tarballs.items():
        with tarfile.open(tarball, "r:gz") as archive:
            members = [m for m in archive.getmembers() if m.isfile()]
            for pattern, folder in asset.files:
                matched = [
                    m
                    for m in members
                    if Path(m.name).relative_to("package").match(pattern)
                    and Path(m.name).parent.relative_to("package") == Path(pattern).parent
                ]
                if not matched:
                    raise FileNotFoundError(f"{asset.name}@{asset.version} has no {pattern}")
                for member in matched:
                    target = static / folder / Path(member.name).name
                    target.parent.mkdir(parents=True, exist_ok=True)
                    source = archive.extractfile(member)
                    if source is None:  # pragma: no cover - members are regular files
                        raise FileNotFoundError(f"{asset.name}: cannot read {member.name}")
                    with source:
                        target.write_bytes(source.read())
        notices.append(
            f"- `{asset.name}` {asset.version} ({asset.licence}), "
            f"https://www.npmjs.com/package/{asset.name}"
        )
    (static / "THIRD-PARTY.md").write_text("\n".join(notices) + "\n")


def _need_offline_extra() -> None:
    try:
        import nbclient  # noqa: F401
        import nbconvert  # noqa: F401
        import nbformat  # noqa: F401
    except ImportError as error:
        raise ImportError(
            f"the offline HTML edition needs nbconvert, nbclient and nbformat ({error}); "
            "install them with: python -m pip install 'splinelab[offline]'"
        ) from None


#: Run after a lesson for the offline edition (its widget state keeps what it sets).
OFFLINE_CELL = (
    "import splinelab.widgets.live as _splinelab_live\n"
    "_splinelab_live.save_offline_variants()\n"
    "del _splinelab_live"
)


def execute_lesson(path: Path | str, timeout: int = 600, widget_state: bool = False) -> Any:
    """Run a lesson top to bottom in a fresh kernel, in its own folder; the executed notebook.

    What "Restart kernel and run all" does, with the widgets' state saved into the
    notebook's metadata when ``widget_state`` is true (after the lesson, every live
    figure saves its scenes at the other values of its discrete parameters:
    :func:`splinelab.widgets.live.save_offline_variants`). An error in a cell raises nbclient's
    ``CellExecutionError``, naming the cell.
    """
    _need_offline_extra()
    import nbformat
    from nbclient import NotebookClient

    path = Path(path)
    notebook = nbformat.read(path, as_version=4)
    cells = list(notebook.cells)
    if widget_state:
        # once the lesson has run: every live figure saves its scenes at the other values
        # of its discrete parameters, so that the page without a kernel can switch them
        notebook.cells.append(nbformat.v4.new_code_cell(OFFLINE_CELL))
    client = NotebookClient(
        notebook,
        timeout=timeout,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
        store_widget_state=widget_state,
    )
    client.execute()
    notebook.cells = cells  # the lesson as it is, with the saved state of every widget
    return notebook


def _execute_with_state(path: Path, timeout: int) -> Any:
    """:func:`execute_lesson` with the widgets' state: how the edition runs a lesson."""
    return execute_lesson(path, timeout, widget_state=True)


def _title(notebook: Any, fallback: str) -> str:
    for cell in notebook.cells:
        if cell.cell_type == "markdown":
            match = re.search(r"^#\s+(.+)$", cell.source, re.M)
            if match:
                return re.sub(r"[*_`$]", "", match.group(1)).strip()
    return fallback


def _relink(page: str, repository: str | None = None) -> str:
    """Links between lessons point at the pages; the lessons' index at index.html.

    Links that leave the lessons' folder (``../``) point at the repository online, when
    its address is known: they are links to follow, never loaded by the page itself.
    """
    page = re.sub(r'href="(\d\d_[\w-]+)\.ipynb(#[^"]*)?"', r'href="\1.html\2"', page)
    page = re.sub(r'href="(?:\./)?README\.md(#[^"]*)?"', r'href="index.html\1"', page)
    if repository:
        page = re.sub(r'href="\.\./([^"]+)"', rf'href="{repository}/blob/HEAD/\1"', page)
    return page


def _repository() -> str | None:
    """The repository's address, from the installed package's metadata."""
    from importlib.metadata import PackageNotFoundError, metadata

    try:
        entries = metadata("splinelab").get_all("Project-URL") or []
    except PackageNotFoundError:  # pragma: no cover - a checkout that is not installed
        return None
    for entry in entries:
        label, _, url = entry.partition(",")
        if label.strip().lower() == "repository":
            return url.strip()
    return None  # pragma: no cover


def _index_notebook(lessons: Path, titles: list[tuple[str, str]]) -> Any:
    """The lessons' README (or else a list of the lessons) as a notebook of one cell."""
    import nbformat

    readme = lessons / "README.md"
    if readme.exists():
        text = readme.read_text(encoding="utf-8")
    else:
        text = "# splinelab lessons\n\n" + "".join(
            f"1. [{title}]({name})\n" for name, title in titles
        )
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(text)])
    notebook.metadata["title"] = "splinelab lessons (offline edition)"
    return notebook


def build(
    output: Path | str = "build/offline-html",
    lessons: Path | str | None = None,
    cache: Path | None = None,
    registry: str = REGISTRY,
    timeout: int = 600,
    log: Callable[[str], Any] = print,
    execute: Callable[[Path, int], Any] | None = None,
) -> list[Path]:
    """Write the offline edition into ``output``; return the pages written (index last).

    Each lesson is run by ``execute(path, timeout)``, which returns the executed notebook
    with its widgets' state (by default :func:`execute_lesson` with ``widget_state=True``;
    the tests hand in the run they made once for every check that needs it).

    Nothing is left half-made: the files it needs are fetched first, the pages are
    written into a temporary folder beside ``output``, and only a complete edition
    replaces ``output`` (an existing edition there is replaced). Raises
    ``NotADirectoryError`` if ``output`` is a file, ``OSError`` if the npm files cannot
    be fetched, ``ImportError`` without the ``offline`` extra, and nbclient's
    ``CellExecutionError`` if a lesson fails.
    """
    _need_offline_extra()

    lessons = Path(lessons) if lessons is not None else Path.cwd() / "lessons"
    paths = sorted(p for p in lessons.glob("*.ipynb") if LESSON.match(p.name))
    if not paths:
        raise ValueError(f"lessons must be a folder of lesson notebooks, found none in {lessons}")
    output = Path(output)
    if output.exists() and not output.is_dir():
        raise NotADirectoryError(
            f"the output {output} is a file, not a folder: give a folder to write the edition into"
        )
    tarballs = fetch_assets(cache, registry)  # before anything is written

    parent = output.absolute().parent
    created = [p for p in [parent, *parent.parents] if not p.exists()]  # innermost first
    output.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{output.name}-", dir=output.parent))
    try:
        if execute is None:
            execute = _execute_with_state
        names = _write_edition(staging, paths, lessons, tarballs, timeout, log, output, execute)
        if output.exists():
            old = staging.with_name(staging.name + "-old")
            output.rename(old)
            staging.rename(output)
            shutil.rmtree(old)
        else:
            staging.rename(output)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        for folder in created:  # the parent folders this call made, innermost first
            try:
                folder.rmdir()
            except OSError:
                break
        raise
    log(f"wrote {output / 'index.html'}; open it in a browser, no server or network needed")
    return [output / name for name in names]


def _write_edition(
    folder: Path,
    paths: list[Path],
    lessons: Path,
    tarballs: dict[Asset, Path],
    timeout: int,
    log: Callable[[str], Any],
    output: Path,
    execute: Callable[[Path, int], Any],
) -> list[str]:
    """Every page and ``_static/`` into ``folder``; the pages' names, index last."""
    from nbconvert import HTMLExporter
    from nbconvert.preprocessors import TagRemovePreprocessor

    _install_assets(tarballs, folder / "_static")
    exporter = HTMLExporter(
        template_name="splinelab-offline",
        extra_template_basedirs=[str(TEMPLATE)],
    )
    # The lecturer's notes and the reference solutions live outside the notebooks
    # (lessons/lecturer-notes.md, splinelab.exercises.solutions); a cell still tagged as
    # one, say from an old copy of a lesson, stays out of the students' pages all the same.
    exporter.register_preprocessor(
        TagRemovePreprocessor(remove_cell_tags={"lecture-notes", "solution"}), enabled=True
    )
    resources = {"splinelab_banner": BANNER, "static": "_static"}
    repository = _repository()
    names, titles = [], []
    for path in paths:
        start = time.perf_counter()
        notebook = execute(path, timeout)
        page, _ = exporter.from_notebook_node(notebook, resources=dict(resources))
        target = folder / path.with_suffix(".html").name
        target.write_text(_relink(page, repository), encoding="utf-8")
        names.append(target.name)
        titles.append((target.name, _title(notebook, path.stem)))
        seconds = time.perf_counter() - start
        size = target.stat().st_size // 1024
        log(f"wrote {output / target.name} ({size} KiB, {seconds:.1f} s)")
    page, _ = exporter.from_notebook_node(
        _index_notebook(lessons, titles), resources=dict(resources)
    )
    (folder / "index.html").write_text(_relink(page, repository), encoding="utf-8")
    names.append("index.html")
    return names


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m splinelab.offline_html",
        description="Export every lesson to HTML that needs neither kernel nor network.",
    )
    parser.add_argument("output", nargs="?", default="build/offline-html", type=Path)
    parser.add_argument("--lessons", type=Path, default=Path("lessons"), help="lesson folder")
    parser.add_argument("--cache", type=Path, default=None, help="npm tarball cache")
    parser.add_argument("--registry", default=REGISTRY, help="npm registry to fetch from")
    parser.add_argument(
        "--fetch-only", action="store_true", help="only fill the cache, export nothing"
    )
    args = parser.parse_args(argv)
    try:
        if args.fetch_only:
            for asset, path in fetch_assets(args.cache, args.registry).items():
                print(f"{asset.name}@{asset.version}: {path}")
            return 0
        build(args.output, args.lessons, args.cache, args.registry)
    except KeyboardInterrupt:
        print(f"{parser.prog}: interrupted; nothing was written", file=sys.stderr)
        return 130
    except Exception as error:  # one line for the user, never a traceback
        message = " ".join(str(error).split()) or type(error).__name__
        print(f"{parser.prog}: error: {message}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
