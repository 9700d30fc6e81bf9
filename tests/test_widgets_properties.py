"""Property tests: over parameter ranges and degenerate point sets (coincident, collinear,
huge, tiny, the fewest points), no exception escapes an explorer and no NaN reaches an
artist; where the state is drawable the drawing is the core's.

Each step's outcome is a hypothesis ``event`` (``--hypothesis-show-statistics`` lists
them) and is counted: a run must reach drawn states, of every kind of point set, and not
only refusals and kept last valid states.
"""

from collections import Counter

import numpy as np
import pytest
from explorer_helpers import assert_artists_finite, drag, send_mouse
from hypothesis import HealthCheck, Phase, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from test_widgets import assert_draws_core

from splinelab.cardinal import ENDS

# the generic kernel-drawn explorers (the lessons' figures are drawn in the page)
from splinelab.widgets.explorers import (
    BezierExplorer,
    CardinalExplorer,
    PolynomialExplorer,
    explore_linear,
)

SETTINGS = settings(
    max_examples=3,  # for each kind of point set: 15 examples per explorer
    # each example draws several figures (~1 s); a shrink could take minutes
    phases=[Phase.explicit, Phase.reuse, Phase.generate],
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    derandomize=True,  # the same examples every run: CI and laptops agree
)

KINDS = ("random", "coincident", "collinear", "huge", "tiny")
SCALES = {"huge": (1e40, 1e100, 1e149, 1e200, 1e300), "tiny": (1e-150, 1e-300, 1e-310)}


def explore_cardinal(points, **options):
    """The generic kernel-drawn cardinal explorer (lesson 04's figures are drawn in the page)."""
    return CardinalExplorer(points, **options)


def explore_bezier(points, t: float = 0.5, levels: bool = True, **options):
    """The generic kernel-drawn Bézier explorer (lesson 03's figures are drawn in the page)."""
    return BezierExplorer(points, t=t, levels=levels, **options)


def explore_polynomial(points, **options):
    """The generic kernel-drawn polynomial explorer (lesson 02's is drawn in the page)."""
    return PolynomialExplorer(points, **options)


@st.composite
def point_sets(draw, minimum, maximum=7, kind=None):
    """``n`` points in the plane, ``minimum <= n <= maximum``, of ``kind`` (one of
    ``KINDS``, drawn if None)."""
    n = draw(st.integers(minimum, maximum))
    if kind is None:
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


#: what a step can end in
OUTCOMES = ("drawn", "last valid state", "refused")
#: the steps of one example, in order (``exercise``)
STEPS = ("built", "dragged onto a neighbour", "moved far", "set", "shift-clicked", "added",
         "reset")  # fmt: skip


def check_state(explorer, step="", outcomes=None):
    """The figure is finite and, when drawn, the core's; the outcome is an event and counted
    in ``outcomes`` under ``(step, "drawn" or "last valid state")``."""
    assert_artists_finite(explorer.figure)
    if explorer.error is None:
        assert_draws_core(explorer)
        outcome = "drawn"
    else:
        assert "last valid state" in explorer.status
        outcome = "last valid state"
    if step:
        event(f"{step}: {outcome}")
    if outcomes is not None:
        outcomes[step, outcome] += 1
    return outcome


def exercise(family, data, outcomes=None, kind=None):
    """One example: build an explorer of points of ``kind`` (drawn if None), edit it step by
    step, check every state. ``outcomes`` counts ``(step, outcome)`` and ``(kind of points,
    outcome of the build)``."""
    outcomes = Counter() if outcomes is None else outcomes
    factory, minimum = FACTORIES[family]
    if kind is None:
        kind = data.draw(st.sampled_from(KINDS), label="kind of points")
    event(f"points: {kind}")
    points = data.draw(point_sets(minimum, kind=kind), label="points")
    params = data.draw(st.fixed_dictionaries(PARAMS[family]), label="params")
    try:
        explorer = factory(points, mode="agg", **params)
    except ValueError as exc:  # only a configuration that cannot be drawn at all
        message = str(exc)
        assert "too large" in message or "not finite" in message, message
        event("built: refused")
        outcomes["built", "refused"] += 1
        outcomes[kind, "refused"] += 1
        return
    try:
        outcomes[kind, check_state(explorer, "built", outcomes)] += 1
        # drag a point onto its neighbour (coincident), then somewhere far away
        drag(explorer, 0, explorer.points[1], steps=2)
        check_state(explorer, "dragged onto a neighbour", outcomes)
        explorer.move_point(-1, data.draw(point_sets(1, 1), label="target")[0])
        check_state(explorer, "moved far", outcomes)
        explorer.set(**data.draw(st.fixed_dictionaries(PARAMS[family]), label="new params"))
        check_state(explorer, "set", outcomes)
        # click on a point with shift (remove, unless at the minimum), then click to add
        send_mouse(explorer, "button_press_event", explorer.points[0], shift=True)
        check_state(explorer, "shift-clicked", outcomes)
        explorer.add_point(explorer.points.mean(axis=0) + 1e-3)
        check_state(explorer, "added", outcomes)
        explorer.reset()
        check_state(explorer, "reset", outcomes)
    finally:
        explorer.close()


def _examples(family, kind, outcomes):
    """The property for one explorer and one kind of point set, counting into ``outcomes``."""

    @SETTINGS
    @given(data=st.data())
    def every_example(data):
        exercise(family, data, outcomes, kind=kind)

    return every_example


@pytest.mark.parametrize("family", sorted(FACTORIES))
def test_no_exception_escapes_and_no_nan_is_drawn(family):
    outcomes: Counter = Counter()
    for kind in KINDS:  # every kind of point set is tried, whatever hypothesis draws
        _examples(family, kind, outcomes)()
    # the property reached what it claims to test: drawn states after every step, and from
    # every kind of point set but the huge ones (which may be refused), not only refusals
    # and kept last valid states
    report = dict(sorted(outcomes.items()))
    assert outcomes["built", "drawn"] >= len(KINDS) * SETTINGS.max_examples // 3, report
    for step in STEPS:
        assert outcomes[step, "drawn"] >= 1, (step, report)
    for kind in KINDS:
        reached = sum(outcomes[kind, outcome] for outcome in OUTCOMES)
        assert reached >= 1, (kind, report)
        assert kind == "huge" or outcomes[kind, "drawn"] >= 1, (kind, report)


@pytest.mark.parametrize("family", sorted(FACTORIES))
def test_the_fewest_points(family):
    factory, minimum = FACTORIES[family]
    points = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]])[:minimum]
    explorer = factory(points, mode="agg")
    check_state(explorer)
    assert not explorer.remove_point(0)
    assert "needs at least" in explorer.status
    check_state(explorer)
