"""Shared hypothesis settings, strategies and numerical helpers for the splinelab tests.

The oracles are independent implementations (scipy.interpolate, numpy.polynomial,
scipy.integrate); the helpers here only build inputs and compare arrays.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

# The lecturer's package (course/: the reference solutions and the hidden tests) is not
# part of the students' splinelab; the tests use it from the checkout when it is not
# installed.
_COURSE = Path(__file__).resolve().parents[1] / "course"
try:
    import splinelab_course  # noqa: F401
except ImportError:
    sys.path.insert(0, str(_COURSE))

# Hypothesis profiles, not counts in code. A deadline makes numerical tests flaky on a
# loaded machine. The default profile ("splinelab", the test command) is quick and
# derandomized: CI and laptops run the same examples every time, 60 per property unless a
# test asks for fewer or more with ``examples(n)``. ``HYPOTHESIS_PROFILE=thorough`` (CI's
# own step after the test command, see .ci/run) runs ten times as many, at least 1000 per
# property, from a seed made of the package's version: the same examples on every run and
# every machine until the next release changes the seed (``--hypothesis-seed=N`` explores
# elsewhere), and no example database, so a run cannot replay another's.
THOROUGH = os.environ.get("HYPOTHESIS_PROFILE") == "thorough"
settings.register_profile(
    "splinelab",
    deadline=None,
    max_examples=60,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "thorough",
    parent=settings.get_profile("splinelab"),
    max_examples=1000,
    derandomize=False,
    database=None,
)


def thorough_seed() -> str:
    """The thorough profile's seed: a new one with each release of the package."""
    from splinelab import __version__

    return f"splinelab {__version__}"


@pytest.hookimpl(tryfirst=True)  # before hypothesis's plugin reads the option
def pytest_configure(config):
    if THOROUGH and config.getoption("hypothesis_seed", None) is None:
        config.option.hypothesis_seed = thorough_seed()


def examples(count: int) -> int:
    """The examples a property test asks for: ``count`` in the test command, ten times as
    many (at least 1000) in the thorough profile."""
    return max(10 * count, 1000) if THOROUGH else count


settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "splinelab"))


#: Coordinates of generated points: moderate magnitudes, so that tolerances relative to
#: ``max |P|`` are meaningful (subnormal and tiny values are still generated).
coordinate = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False, width=64)

dimensions = st.integers(1, 3)

#: A parameter value in the curve's domain.
parameter = st.floats(0.0, 1.0, allow_nan=False)

#: A parameter value well inside (0, 1), where central differences fit.
inner_parameter = st.floats(0.01, 0.99, allow_nan=False)


@st.composite
def point_arrays(draw, min_points: int = 1, max_points: int = 8, dimension=None):
    """An ``(n, d)`` float array with ``min_points <= n <= max_points``."""
    n = draw(st.integers(min_points, max_points))
    d = draw(dimensions) if dimension is None else dimension
    return draw(arrays(np.float64, (n, d), elements=coordinate))


@st.composite
def affine_maps(draw, dimension: int):
    """A pair ``(A, b)``: the map ``x ↦ A x + b`` on ``R^dimension`` (A may be singular)."""
    matrix = draw(arrays(np.float64, (dimension, dimension), elements=st.floats(-3.0, 3.0)))
    shift = draw(arrays(np.float64, (dimension,), elements=coordinate))
    return matrix, shift


#: the kinds of degenerate point sets a figure must survive, and the scales of the extreme ones
KINDS = ("random", "coincident", "collinear", "huge", "tiny")
SCALES = {"huge": (1e40, 1e100, 1e149, 1e200, 1e300), "tiny": (1e-150, 1e-300, 1e-310)}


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


def scale_of(*arrays_) -> float:
    """``max(1, max |x|)`` over the arrays: the scale that tolerances are relative to."""
    return max([1.0] + [float(np.max(np.abs(a))) for a in arrays_ if np.size(a)])


def assert_close(actual, expected, rtol: float = 1e-12, scale: float | None = None) -> None:
    """``|actual - expected| <= rtol · scale`` elementwise, ``scale = max(1, |expected|)``."""
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, (actual.shape, expected.shape)
    if scale is None:
        scale = scale_of(expected)
    error = float(np.max(np.abs(actual - expected))) if actual.size else 0.0
    assert error <= rtol * scale, f"max error {error:.3e} > {rtol:.1e} · {scale:.3e}"


def central_difference(function, t, h: float):
    """``(f(t + h) - f(t - h)) / (2h)`` for a vector-valued ``f`` of an array ``t``."""
    t = np.asarray(t, dtype=float)
    return (function(t + h) - function(t - h)) / (2.0 * h)


def well_spread_nodes(rng: np.random.Generator, n: int) -> np.ndarray:
    """``n`` distinct sorted nodes in [0, 1]: jittered equispaced points (both ends kept)."""
    if n == 1:
        return np.array([rng.uniform(0.0, 1.0)])
    nodes = np.linspace(0.0, 1.0, n)
    nodes[1:-1] += rng.uniform(-0.3, 0.3, n - 2) / (n - 1)
    return nodes


def bpoly(control_points, extrapolate: bool = False):
    """scipy's Bernstein polynomial on the single interval [0, 1]: the Bézier oracle."""
    from scipy.interpolate import BPoly

    points = np.asarray(control_points, dtype=float)
    return BPoly(points[:, None, :], [0.0, 1.0], extrapolate=extrapolate)


@pytest.fixture(autouse=True)
def _notebook_style_after_each_test():
    """A test that switches to the projector style must not restyle later tests' figures."""
    yield
    from splinelab import plotting

    if plotting.current_style() != "notebook":
        plotting.use_style("notebook")


@pytest.fixture(scope="session")
def executed_lessons(tmp_path_factory):
    """``executed_lessons(path)``: the session's one run of a lesson, offline, with its
    widgets' state (tests/executed_lessons.py), made by the first test that asks for it on
    any worker."""
    from executed_lessons import ExecutedLessons, shared_folder

    return ExecutedLessons(shared_folder(tmp_path_factory))


# ------------------------------------------------------------------ the real browser
# One JupyterLab server and one Chromium per worker (tests/browser_helpers.py), shared by
# the browser tests of its group. The browser tests run in two groups, which pytest-xdist
# runs side by side on two workers, each worker with its server and browser: the lessons'
# layout and hidden-notes tests, lesson by lesson ("browser-lessons"), and the others
# ("browser"); within a group they run one after another. Each lesson notebook's cells
# stay together on one worker, in order (nbval runs them in one kernel), and so do the
# tests of a module that share a module-scoped fixture.
BROWSER_GROUP = "browser"
#: browser modules with a group (so a worker, a server and a browser) of their own
BROWSER_GROUP_OF = {"test_browser_lessons.py": "browser-lessons"}


def _is_browser_test(item) -> bool:
    return item.get_closest_marker("browser") is not None


def _is_browser_group(group) -> bool:
    return group is not None and (group == BROWSER_GROUP or group in BROWSER_GROUP_OF.values())


def _shares_a_wider_fixture(item) -> bool:
    info = getattr(item, "_fixtureinfo", None)
    if info is None:
        return False
    return any(
        definition.scope in ("module", "class", "package")
        for definitions in info.name2fixturedefs.values()
        for definition in definitions
    )


def _run_by_lesson(items) -> None:
    """The tests of a module with ``RUN_BY_LESSON = True``, lesson by lesson (their
    parameter ``lesson``), each lesson's in the order the module writes them: one page
    makes a lesson's runs once, in that order, for all of them."""
    positions = [
        k
        for k, item in enumerate(items)
        if getattr(getattr(item, "module", None), "RUN_BY_LESSON", False)
    ]

    def key(k):
        item = items[k]
        return (item.callspec.params["lesson"].name, item.function.__code__.co_firstlineno, k)

    for k, item in zip(positions, [items[j] for j in sorted(positions, key=key)]):
        items[k] = item


@pytest.hookimpl(trylast=True)  # after pytest's own reordering
def pytest_collection_modifyitems(config, items):
    _run_by_lesson(items)
    browser_modules = {item.path for item in items if _is_browser_test(item)}
    shared_modules = {item.path for item in items if _shares_a_wider_fixture(item)}
    for item in items:
        if item.path in browser_modules and (_is_browser_test(item) or item.path in shared_modules):
            group = BROWSER_GROUP_OF.get(item.path.name, BROWSER_GROUP)
        elif item.path.suffix == ".ipynb" or item.path in shared_modules:
            group = item.path.name
        else:
            continue
        item.add_marker(pytest.mark.xdist_group(group))
    # the browser tests last, each group's one after another, so that a group's server and
    # browser stop after its last test (in one process, -n0)
    in_browser = [item for item in items if _is_browser_group(_group(item))]
    if in_browser:
        order = {group: k for k, group in enumerate(dict.fromkeys(map(_group, in_browser)))}
        in_browser.sort(key=lambda item: order[_group(item)])  # stable: keeps each order
        items[:] = [item for item in items if not _is_browser_group(_group(item))] + in_browser


def _group(item):
    mark = item.get_closest_marker("xdist_group")
    return mark.args[0] if mark is not None and mark.args else None


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    setattr(item, f"report_{report.when}", report)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_teardown(item, nextitem):
    yield
    from browser_helpers import SHARED

    # the group's last test: its server and browser stop (the next group starts its own)
    if SHARED.running and (nextitem is None or _group(nextitem) != _group(item)):
        SHARED.close()


def pytest_sessionfinish(session):
    import sys

    helpers = sys.modules.get("browser_helpers")
    if helpers is not None:
        helpers.SHARED.close()


@pytest.fixture
def lab():
    """The session's JupyterLab server (started on first use); the kernels the test started
    are shut down after it."""
    from browser_helpers import SHARED

    server = SHARED.lab()
    before = {session["id"] for session in server.api("GET", "sessions")}
    yield server
    server.shut_down_kernels(keep=before)


@pytest.fixture
def browser():
    """The session's headless Chromium (a Playwright ``Browser``, started on first use)."""
    from browser_helpers import SHARED

    return SHARED.browser()


@pytest.fixture
def page(request, browser, lab):
    """A page of a fresh browser context (1400 × 1000) on the shared browser; on failure
    a screenshot and the server's log are kept under test-artifacts/."""
    from browser_helpers import TIMEOUT_MS, keep_failure

    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    tab = context.new_page()
    tab.set_default_timeout(TIMEOUT_MS)
    yield tab
    report = getattr(request.node, "report_call", None)
    if report is not None and report.failed:
        keep_failure(tab, lab.folder, request.node.name.replace("/", "_"))
    context.close()
