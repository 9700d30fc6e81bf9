"""pytest settings for the lessons, also when they are run alone (here, not in ``lessons/``,
which students see).

``python -m pytest lessons/03_bezier.ipynb`` is the way to check one edited lesson: nbval
runs the notebook's cells in one kernel, in order, so on several workers they stay on one,
as in the whole test command. The coverage the project requires (``--cov-fail-under``) is
a measure of the whole test command; a run of lessons alone does not fail for it.
"""

from pathlib import Path

import pytest

LESSONS = Path(__file__).resolve().parent / "lessons"


def pytest_configure(config):
    # run on the controller too, where pytest-cov decides whether the run failed
    asked = [Path(str(arg).split("::")[0]).resolve() for arg in config.args]
    coverage = config.pluginmanager.get_plugin("_cov")  # pytest-cov's plugin
    if asked and coverage is not None and all(LESSONS in (a, *a.parents) for a in asked):
        coverage.options.cov_fail_under = None


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.path.suffix == ".ipynb" and item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(item.path.name))
