"""Property tests: over parameter ranges and degenerate point sets (coincident, collinear,
huge, tiny, the fewest points), no exception escapes an explorer and no NaN reaches an
artist; where the state is drawable the drawing is the core's."""

import numpy as np
import pytest
from explorer_helpers import assert_artists_finite, drag, send_mouse
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from test_widgets import assert_draws_core

from splinelab.cardinal import ENDS
from splinelab.widgets import (
    explore_bezier,
    explore_cardinal,
    explore_linear,
    explore_polynomial,
)

SETTINGS = settings(
    max_examples=12,
    # each example draws several figures (~1 s); a shrink could take minutes
    phases=[Phase.explicit, Phase.reuse, Phase.generate],
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    derandomize=True,  # the same examples every run: CI and laptops agree
)

KINDS = ("random", "coincident", "collinear", "huge", "tiny")
SCALES = {"huge": (1e40, 1e100, 1e149, 1e200, 1e300), "tiny": (1e-150, 1e-300, 1e-310)}


@st.composite
def point_sets(draw, minimum, maximum=7):
    n = draw(st.integers(minimum, maximum))
    kind = draw(st.sampled_from(KINDS))
    unit = arrays(float, (n, 2), elements=st.floats(-1.0, 1.0, allow_nan=False))
    if kind == "random":
        return draw(arrays(float, (n, 2), elements=st.floats(-1e3, 1e3, allow_nan=False)))
    if kind == "coincident":
        point = draw(arrays(float, (2,), elements=st.floats(-10, 10, allow_nan=False)))
        points = np.tile(point, (n, 1))
        if draw(st.booleans()):  # all but one in the same place
            points[draw(st.integers(0, n - 1))] += 1.0
        return points
    if kind == "collinear":
        s = draw(arrays(float, (n, 1), elements=st.floats(-2.0, 2.0, allow_nan=False)))
        return np.array([1.0, -2.0]) + s * np.array([3.0, 0.5])
    return draw(unit) * draw(st.sampled_from(SCALES[kind]))


PARAMS = {
    "linear": {"t": st.floats(0, 1)},
    "polynomial": {
        "t": st.floats(0, 1),
        "nodes": st.sampled_from(("uniform", "chebyshev")),
        "method": st.sampled_from(("vandermonde", "barycentric")),
    },
    "bezier": {"t": st.floats(0, 1), "levels": st.booleans()},
    "cardinal": {
        "k": st.floats(-0.5, 1.5),
        "ends": st.sampled_from(ENDS),
        "closed": st.booleans(),
        "t": st.floats(0, 1),
        "comb": st.booleans(),
    },
}
FACTORIES = {
    "linear": (explore_linear, 2),
    "polynomial": (explore_polynomial, 2),
    "bezier": (explore_bezier, 2),
    "cardinal": (explore_cardinal, 4),  # 4 covers every ends/closed choice
}


def check_state(explorer):
    assert_artists_finite(explorer.figure)
    if explorer.error is None:
        assert_draws_core(explorer)
    else:
        assert "last valid state" in explorer.status


def exercise(family, data):
    factory, minimum = FACTORIES[family]
    points = data.draw(point_sets(minimum), label="points")
    params = data.draw(st.fixed_dictionaries(PARAMS[family]), label="params")
    try:
        explorer = factory(points, mode="agg", **params)
    except ValueError as exc:  # only a configuration that cannot be drawn at all
        message = str(exc)
        assert "too large" in message or "not finite" in message, message
        return
    try:
        check_state(explorer)
        # drag a point onto its neighbour (coincident), then somewhere far away
        drag(explorer, 0, explorer.points[1], steps=2)
        check_state(explorer)
        explorer.move_point(-1, data.draw(point_sets(1, 1), label="target")[0])
        check_state(explorer)
        explorer.set(**data.draw(st.fixed_dictionaries(PARAMS[family]), label="new params"))
        check_state(explorer)
        # click on a point with shift (remove, unless at the minimum), then click to add
        send_mouse(explorer, "button_press_event", explorer.points[0], shift=True)
        check_state(explorer)
        explorer.add_point(explorer.points.mean(axis=0) + 1e-3)
        check_state(explorer)
        explorer.reset()
        check_state(explorer)
    finally:
        explorer.close()


@pytest.mark.parametrize("family", sorted(FACTORIES))
@SETTINGS
@given(data=st.data())
def test_no_exception_escapes_and_no_nan_is_drawn(family, data):
    exercise(family, data)


@pytest.mark.parametrize("family", sorted(FACTORIES))
def test_the_fewest_points(family):
    factory, minimum = FACTORIES[family]
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]])[:minimum]
    explorer = factory(points, mode="agg")
    check_state(explorer)
    assert not explorer.remove_point(0)
    assert "needs at least" in explorer.status
    check_state(explorer)
