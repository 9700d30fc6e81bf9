"""The shared tools of the lessons' figures (``splinelab.widgets._lessons_base``); the
figures themselves are drawn in the page (tests/test_live_*.py)."""

import numpy as np
import pytest

from splinelab.widgets._lessons_base import distance_to_polyline, html_matrix
from splinelab.widgets.live import format_readout


# ====================================================================== polyline tools
def test_distance_to_polyline_measures_to_the_legs():
    gap, nearest = distance_to_polyline([[0.5, 1.0], [3.0, 0.0]], [[0, 0], [1, 0], [2, 0]])
    np.testing.assert_allclose(gap, [1.0, 1.0])
    np.testing.assert_allclose(nearest, [[0.5, 0.0], [2.0, 0.0]])
    gap, _ = distance_to_polyline([[1.0, 1.0]], [[0.0, 0.0]])
    assert gap[0] == pytest.approx(np.sqrt(2))


def test_html_matrix_shows_rounding_noise_as_zero_and_labels_rows_and_columns():
    html = html_matrix([[1.0, 1e-17], [2.5, -3.0]], columns=["a", "b"], rows=["r₀", "r₁"])
    cells = [c.split(">")[-1] for c in html.split("</td>")[:-1]]
    assert cells == ["1", "0", "2.5", "-3"]
    assert html.count("<th") == 2 + 1 + 2  # the headers, the corner, the row names


def test_format_readout_rounds_as_a_person_would():
    assert format_readout(np.array([1.0, 2.5])) == "(1, 2.5)"
    assert format_readout(np.array([[1.0, 2.0], [3.0, 4.0]])) == "[(1, 2), (3, 4)]"
    assert format_readout(np.float64(1 / 3)) == "0.3333"
    assert format_readout(1.11e-14) == "0"  # c''(0) of a natural end, not 1.11e-14
    assert format_readout(-0.0) == "0"
    assert format_readout(np.array([5.3, 1e-15])) == "(5.3, 0)"
    assert format_readout(np.array([1e-20, 3e-20])) == "(0, 0)"
    assert format_readout(float("inf")) == "inf"
    assert format_readout(np.int64(3)) == "3"
    assert format_readout(np.True_) == "True"
    assert format_readout("C^1") == "C^1"
