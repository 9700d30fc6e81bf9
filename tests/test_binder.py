"""Binder: what repo2docker builds from binder/ is what the tests saw.

CI also builds a fresh virtual environment from binder/requirements.txt alone and runs every
lesson in it (see .ci/run); these tests check the files themselves and the Dockerfile that
repo2docker writes for them, without Docker.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.specifiers import SpecifierSet
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parents[1]
BINDER = ROOT / "binder"
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
LESSONS = sorted(p.name for p in (ROOT / "lessons").glob("[0-9][0-9]_*.ipynb"))


def _requirement_lines() -> list[str]:
    lines = (BINDER / "requirements.txt").read_text().splitlines()
    return [line.split("#")[0].strip() for line in lines if line.split("#")[0].strip()]


def _pins() -> dict[str, str]:
    pins = {}
    for line in _requirement_lines():
        if line == ".":
            continue
        requirement = Requirement(line)
        (spec,) = requirement.specifier  # exactly one specifier: a pin
        assert spec.operator == "==", f"{line!r} is not pinned with =="
        pins[canonicalize_name(requirement.name)] = spec.version
    return pins


def _runtime_python() -> str:
    text = (BINDER / "runtime.txt").read_text().strip()
    match = re.fullmatch(r"python-(3\.\d+)", text)
    assert match, f"binder/runtime.txt must read python-3.X, not {text!r}"
    return match.group(1)


def test_requirements_end_with_the_package_itself():
    lines = _requirement_lines()
    assert lines[-1] == "."
    assert lines.count(".") == 1


def test_every_runtime_dependency_is_pinned_inside_its_range():
    pins = _pins()
    for line in PYPROJECT["project"]["dependencies"]:
        requirement = Requirement(line)
        name = canonicalize_name(requirement.name)
        assert name in pins, f"{requirement.name} (a runtime dependency) is not pinned"
        assert requirement.specifier.contains(pins[name]), (
            f"{requirement.name}=={pins[name]} is outside pyproject's {requirement.specifier}"
        )


def test_optional_extras_that_binder_offers_are_pinned_inside_their_range():
    # Binder offers the lecture mode too: the lecture extra's packages, where pinned, agree.
    pins = _pins()
    extras = PYPROJECT["project"]["optional-dependencies"]
    for line in extras.get("lecture", []):
        requirement = Requirement(line)
        name = canonicalize_name(requirement.name)
        assert name in pins, f"{requirement.name} (the lecture extra) is not pinned for Binder"
        assert requirement.specifier.contains(pins[name])


def test_runtime_python_is_one_the_project_supports():
    version = _runtime_python()
    assert SpecifierSet(PYPROJECT["project"]["requires-python"]).contains(f"{version}.0")


def test_widget_state_setting_exists_in_the_installed_widget_manager():
    overrides = json.loads((BINDER / "overrides.json").read_text())
    settings = overrides["@jupyter-widgets/jupyterlab-manager:plugin"]
    assert settings == {"saveState": True}
    schema = (
        Path(sys.prefix)
        / "share/jupyter/labextensions/@jupyter-widgets/jupyterlab-manager/schemas"
        / "@jupyter-widgets/jupyterlab-manager/plugin.json"
    )
    if not schema.exists():
        pytest.skip(f"jupyterlab_widgets' settings schema not found at {schema}")
    properties = json.loads(schema.read_text())["properties"]
    assert set(settings) <= set(properties)
    assert properties["saveState"]["type"] == "boolean"


def test_post_build_installs_the_settings_where_jupyterlab_reads_them(tmp_path):
    script = BINDER / "postBuild"
    assert os.access(script, os.X_OK), "binder/postBuild must be executable"
    env = {**os.environ, "NB_PYTHON_PREFIX": str(tmp_path)}
    subprocess.run([str(script)], cwd=ROOT, env=env, check=True)
    installed = tmp_path / "share/jupyter/lab/settings/overrides.json"
    assert json.loads(installed.read_text()) == json.loads((BINDER / "overrides.json").read_text())


def _dockerfile() -> str:
    repo2docker = shutil.which("repo2docker") or str(Path(sys.executable).with_name("repo2docker"))
    if not Path(repo2docker).exists():
        pytest.skip("repo2docker is not installed (jupyter-repo2docker, in the test extra)")
    result = subprocess.run(
        [repo2docker, "--no-build", "--debug", str(ROOT)],
        capture_output=True,
        text=True,
        check=False,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    return result.stdout + result.stderr


def test_repo2docker_uses_the_named_python_and_installs_requirements_and_package():
    dockerfile = _dockerfile()
    version = _runtime_python()
    assert f"python={version}" in dockerfile
    lines = dockerfile.splitlines()
    pip = [
        i
        for i, line in enumerate(lines)
        if 'pip install --no-cache-dir -r "binder/requirements.txt"' in line
    ]
    assert len(pip) == 1, "repo2docker does not install binder/requirements.txt"
    # The requirements name the package itself ("."): the whole repository must be in the
    # image before they are installed.
    copy_all = [
        i for i, line in enumerate(lines) if re.match(r"COPY .*src/ \$\{REPO_DIR\}/$", line)
    ]
    assert copy_all
    assert copy_all[0] < pip[0]
    post_build = [i for i, line in enumerate(lines) if line.strip() == "RUN ./binder/postBuild"]
    assert post_build
    assert post_build[0] > pip[0]


def _repository() -> str:
    url = PYPROJECT["project"]["urls"]["Repository"]
    match = re.fullmatch(r"https://github\.com/([\w.-]+/[\w.-]+)", url)
    assert match, url
    return match.group(1)


def test_readme_has_a_launch_badge_for_the_course():
    readme = (ROOT / "README.md").read_text()
    base = f"https://mybinder.org/v2/gh/{_repository()}/HEAD"
    badge = re.search(
        r"\[!\[[^\]]*\]\(https://mybinder\.org/badge_logo\.svg\)\]\(([^)]+)\)", readme
    )
    assert badge, "README.md has no Binder badge"
    assert badge.group(1) == f"{base}?urlpath=lab/tree/lessons/README.md"


@pytest.mark.parametrize("lesson", LESSONS)
def test_readme_links_each_lesson_on_binder(lesson):
    readme = (ROOT / "README.md").read_text()
    url = f"https://mybinder.org/v2/gh/{_repository()}/HEAD?urlpath=lab/tree/lessons/{lesson}"
    assert f"]({url})" in readme
    assert (ROOT / "lessons" / lesson).exists()


def test_readme_links_no_lesson_that_does_not_exist():
    readme = (ROOT / "README.md").read_text()
    linked = set(re.findall(r"urlpath=lab/tree/lessons/([^)\s]+)", readme))
    assert linked == {*LESSONS, "README.md"}
