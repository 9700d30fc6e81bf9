"""The polyline tools of the lessons' figures (``splinelab.widgets._lessons_base``); the
figures themselves are drawn in the page (tests/test_live_*.py)."""

import numpy as np
import pytest

from splinelab.widgets._lessons_base import distance_to_polyline, moved_segments


# ====================================================================== polyline tools
def test_distance_to_polyline_measures_to_the_legs():
    gap, nearest = distance_to_polyline([[0.5, 1.0], [3.0, 0.0]], [[0, 0], [1, 0], [2, 0]])
    np.testing.assert_allclose(gap, [1.0, 1.0])
    np.testing.assert_allclose(nearest, [[0.5, 0.0], [2.0, 0.0]])
    gap, _ = distance_to_polyline([[1.0, 1.0]], [[0.0, 0.0]])
    assert gap[0] == pytest.approx(np.sqrt(2))


def test_moved_segments_are_the_runs_of_moved_samples():
    samples = np.c_[np.arange(6.0), np.zeros(6)]
    runs = moved_segments(samples, np.array([0, 1, 1, 0, 1, 0], bool))
    assert [run[:, 0].tolist() for run in runs] == [[1.0, 2.0], [4.0]]
