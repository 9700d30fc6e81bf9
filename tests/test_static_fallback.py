"""A saved lesson still shows its figures where there is no widget front end: an executed
notebook keeps a PNG beside the widget view, and an HTML export shows that PNG."""

import base64
import io

import nbformat
import pytest
from nbclient import NotebookClient
from nbconvert import HTMLExporter
from PIL import Image

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


@pytest.fixture
def isolated(tmp_path, monkeypatch):
    for name in ("JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "IPYTHONDIR", "MPLCONFIGDIR"):
        monkeypatch.setenv(name, str(tmp_path / name.lower()))
    monkeypatch.delenv("MPLBACKEND", raising=False)
    return tmp_path


def _run(backend: str | None, path):
    cells = [
        f"%matplotlib {backend}" if backend else "# the lessons' setup: no backend chosen",
        "import numpy as np\nfrom splinelab.widgets import explore_bezier\n"
        "explore_bezier(np.array([[0, 0], [1, 2], [3, 3], [4, 0]]), t=0.25)",
    ]
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3"}
    # Saved as JupyterLab saves by default: without the widget state. nbconvert (and
    # nbviewer) then skip the widget view and show the next richest output: our PNG.
    client = NotebookClient(
        notebook,
        timeout=120,
        kernel_name="python3",
        store_widget_state=False,
        resources={"metadata": {"path": str(path)}},
    )
    client.execute()
    return notebook


@pytest.mark.parametrize("backend", [None, "inline"])
def test_executed_notebook_keeps_a_png_and_html_shows_it(isolated, backend):
    notebook = _run(backend, isolated)
    outputs = notebook.cells[1].outputs
    assert len(outputs) == 1, "exactly one output: no second figure from pyplot"
    data = outputs[0]["data"]
    assert WIDGET_VIEW in data
    assert "text/html" not in data  # nbval compares text/html; it must not hold a PNG
    assert data["text/plain"] == "DeCasteljauExplorer(4 points, t=0.25, levels=True)"
    image = Image.open(io.BytesIO(base64.b64decode(data["image/png"])))
    assert image.size[0] == 900
    html, _ = HTMLExporter().from_notebook_node(notebook)
    assert "data:image/png;base64," + data["image/png"][:64] in html
