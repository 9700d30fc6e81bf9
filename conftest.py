"""pytest settings for the lessons, also when they are run alone (here, not in ``lessons/``,
which students see).

``python -m pytest lessons/03_bezier.ipynb`` is the way to check one edited lesson: nbval
runs the notebook's cells in one kernel, in order, so on several workers they stay on one,
as in the whole test command. The coverage the project requires (``--cov-fail-under``) is
a measure of the whole test command: a run of a part (some files or tests named, or a
selection by ``-k`` or ``-m``) reports its coverage but does not fail for it.
"""

from pathlib import Path

import pytest


def _a_part(config) -> bool:
    """Whether this run is a part of the test command rather than the whole of it."""
    named = config.args_source == pytest.Config.ArgsSource.ARGS
    if named:
        asked = {Path(str(arg)).resolve() for arg in config.args}
        whole = {config.rootpath / path for path in config.getini("testpaths")}
        named = asked != whole and asked != {config.rootpath}
    return named or bool(config.option.keyword) or bool(config.option.markexpr)


def pytest_configure(config):
    # run on the controller too, where pytest-cov decides whether the run failed
    coverage = config.pluginmanager.get_plugin("_cov")  # pytest-cov's plugin
    if coverage is not None and _a_part(config):
        coverage.options.cov_fail_under = None


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.path.suffix == ".ipynb" and item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(item.path.name))
