"""The project's own promises: lint-clean code, and CI running the README's test command."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _readme_commands() -> list[str]:
    text = (ROOT / "README.md").read_text()
    block = re.search(r"```bash\n(.*?)```", text, re.S)
    assert block, "README.md must open with a bash code block of set-up commands"
    return [line for line in block.group(1).splitlines() if line.strip()]


def test_readme_opens_with_exactly_two_commands():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert lines[0].startswith("# ")
    assert next(line for line in lines[1:] if line.strip()) == "```bash"  # first, after the title
    commands = _readme_commands()
    assert len(commands) == 2
    assert "jupyter lab" in commands[0]
    assert ".[test]" in commands[1]
    assert "pytest" in commands[1]


def test_ci_runs_the_readme_test_command():
    # .ci/run extracts the command with awk/sed: check that it yields exactly the README's.
    script = (
        "awk '/^```bash$/{inside=1; next} /^```$/{if (inside) exit} inside' README.md | sed -n 2p"
    )
    assert script in (ROOT / ".ci" / "run").read_text()
    got = subprocess.run(
        ["bash", "-c", script], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.strip()
    assert got == _readme_commands()[1]


@pytest.mark.parametrize("command", [["check"], ["format", "--check"]])
def test_ruff_is_clean(command):
    ruff = shutil.which("ruff") or str(Path(sys.executable).with_name("ruff"))
    if not Path(ruff).exists():
        pytest.skip("ruff is not installed (it is in the test extra)")
    result = subprocess.run(
        # no cache: a cached verdict of an unchanged file can outlive a change that matters
        # to it (a new module at the root changes how its imports sort), as on a clean clone
        [ruff, *command, "--no-cache", "."],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, result.stdout + result.stderr


def test_one_lesson_runs_alone_on_several_workers(tmp_path):
    # the way a lecturer checks one edited lesson: its cells stay on one worker (one kernel,
    # in order), and the whole command's coverage threshold does not fail a run of lessons
    lesson = min((ROOT / "lessons").glob("*.ipynb"), key=lambda p: p.stat().st_size)
    environment = {
        **os.environ,
        **{name: str(tmp_path / name) for name in ("JUPYTER_CONFIG_DIR", "IPYTHONDIR")},
        "MPLCONFIGDIR": str(tmp_path / "mpl"),
    }
    # not a part of this run's coverage: the run below keeps its data apart (it would erase
    # this run's data files where they are)
    environment.pop("COV_CORE_SOURCE", None)
    environment["COVERAGE_FILE"] = str(tmp_path / "coverage")
    result = subprocess.run(
        [sys.executable, "-m", "pytest", str(lesson.relative_to(ROOT)), "-n", "2",
         "-p", "no:cacheprovider", "-q"],
        cwd=ROOT, capture_output=True, text=True, check=False, env=environment, timeout=600,
    )  # fmt: skip
    summary = result.stdout.strip().splitlines()[-1]
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-2000:]
    assert "passed" in summary, summary
    assert "failed" not in summary, summary


def test_ci_runs_the_thorough_property_tests_from_the_versions_seed(tmp_path):
    # a step of its own after the test command: the thorough profile, the same examples on
    # every run (a seed made of the package's version, no example database)
    ci = (ROOT / ".ci" / "run").read_text()
    step = "HYPOTHESIS_PROFILE=thorough timeout 1800 python -m pytest"
    assert step in ci
    assert ci.index('eval "$test_command"') < ci.index(step) < ci.index("load_classroom.py")
    probe = tmp_path / "test_probe.py"
    probe.write_text(
        "from hypothesis import core, given, settings, strategies as st\n"
        "seen = []\n"
        "@given(st.floats(allow_nan=False))\n"
        "def test_draw(x):\n"
        "    seen.append(x)\n"
        "def test_show():\n"
        "    print('SEED', core.global_force_seed, settings.default.database, seen[:20])\n"
    )
    # the profiles of tests/conftest.py, loaded as a plugin
    path = os.pathsep.join([str(ROOT / "tests"), os.environ.get("PYTHONPATH", "")])
    environment = {**os.environ, "HYPOTHESIS_PROFILE": "thorough", "PYTHONPATH": path}
    environment.pop("COV_CORE_SOURCE", None)
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-p", "conftest",
         "-q", "-s", "--rootdir", str(tmp_path), "-c", os.devnull, str(probe)],
        cwd=tmp_path, capture_output=True, text=True, check=False, env=environment,
        timeout=120,
    )  # fmt: skip
    assert result.returncode == 0, result.stdout + result.stderr
    (line,) = [line for line in result.stdout.splitlines() if "SEED" in line]
    from splinelab import __version__

    # hypothesis draws the same examples from the same seed (its promise); here: the seed
    # is the version's, and no database replays an earlier run's examples
    assert f"SEED splinelab {__version__} None [" in line, line
