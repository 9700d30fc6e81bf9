"""The toolbar of a figure drawn in the kernel (the generic explorers): above the figure,
off the points' way. The lessons' figures are drawn in the page (tests/test_live_*.py)."""

import matplotlib
import numpy as np

from splinelab.widgets.explorers import explore_linear  # the generic kernel-drawn one

POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.5]])


def test_the_toolbar_sits_above_the_figure_on_every_explorer():
    backend = matplotlib.get_backend()
    try:  # importing ipympl's backend switches to it
        for make in (lambda: explore_linear(POINTS, mode="widget"),):
            explorer = make()
            canvas = explorer.figure.canvas
            assert canvas.toolbar_position == "top"
            assert canvas.toolbar_visible == "visible"
            assert canvas.header_visible  # the strip the toolbar sits in, above the figure
            assert canvas._figure_label.strip() == ""
            assert not canvas.footer_visible
            explorer.close()
    finally:
        matplotlib.use(backend)  # the other test modules expect Agg
