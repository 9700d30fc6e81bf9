"""The Helm values for Kubernetes agree with what the load test measured on this machine.

classroom/load-test.json holds the figures of the last
``python tests/benchmarks/load_classroom.py --write classroom/load-test.json``; the load
test itself (run by CI) also fails if its fresh figures exceed these values.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml", reason="the classroom extra is not installed")

ROOT = Path(__file__).resolve().parents[1]
VALUES = yaml.safe_load((ROOT / "classroom" / "helm" / "values.yaml").read_text())
MEASURED = json.loads((ROOT / "classroom" / "load-test.json").read_text())
HUB_CONFIG = (ROOT / "classroom" / "jupyterhub_config.py").read_text()
MB = 2**20


def _bytes(quantity: str) -> int:
    """A Kubernetes quantity (512M, 1G, 1.5Gi) or a JupyterHub byte size, in bytes."""
    match = re.fullmatch(r"(\d+(?:\.\d+)?)([KMGT]i?)?", str(quantity))
    if not match:
        raise ValueError(f"quantity: expected e.g. 512M or 1Gi, got {quantity!r}")
    number, unit = float(match[1]), match[2] or ""
    # JupyterHub's ByteSpecification reads K, M, G, T as powers of 1024, like Ki, Mi, Gi, Ti
    power = {"": 0, "K": 1, "M": 2, "G": 3, "T": 4}[unit.rstrip("i")]
    return int(number * 1024**power)


def test_quantities_are_read_as_kubernetes_and_jupyterhub_do():
    assert _bytes("512M") == 512 * MB
    assert _bytes("1Gi") == _bytes("1G") == 1024 * MB
    assert _bytes("1.5G") == 1536 * MB
    with pytest.raises(ValueError, match="quantity: expected"):
        _bytes("a lot")


def test_the_load_test_measured_a_class():
    assert MEASURED["students"] >= 20
    assert MEASURED["hub_restart"]["notebooks_intact"] == MEASURED["students"]
    assert MEASURED["culler"]["stopped"] == MEASURED["students"]


def test_the_memory_guarantee_covers_a_student_running_a_lesson_without_waste():
    memory = MEASURED["memory_per_active_student_mb"]
    guarantee = _bytes(VALUES["singleuser"]["memory"]["guarantee"]) / MB
    # what the scheduler reserves per student covers the heaviest measured student with a
    # quarter to spare (a pod's cgroup counts shared pages that PSS splits) ...
    assert guarantee >= 1.25 * memory["peak_while_running"]
    # ... but not so much that a node holds far fewer students than it could
    assert guarantee <= 3 * memory["peak_while_running"]


def test_the_memory_limit_leaves_room_to_experiment_and_matches_the_single_server():
    memory = MEASURED["memory_per_active_student_mb"]
    limit = _bytes(VALUES["singleuser"]["memory"]["limit"])
    assert limit >= _bytes(VALUES["singleuser"]["memory"]["guarantee"])
    assert limit / MB >= 2 * memory["peak_while_running"]
    # the one-server hub limits each process of a student to the same amount
    (default,) = re.findall(r'env\("SPLINELAB_HUB_MEM_LIMIT", "([^"]+)"\)', HUB_CONFIG)
    assert _bytes(default) == limit


def test_the_culler_and_the_lecture_settings():
    (idle,) = re.findall(r'env\("SPLINELAB_HUB_IDLE_TIMEOUT", "(\d+)"\)', HUB_CONFIG)
    assert VALUES["cull"]["enabled"] is True
    assert VALUES["cull"]["timeout"] == int(idle)
    assert VALUES["scheduling"]["userPlaceholder"]["enabled"] is True
    assert VALUES["prePuller"]["continuous"]["enabled"] is True
    assert VALUES["singleuser"]["defaultUrl"] == "/lab"


def test_kernels_get_as_many_blas_threads_as_on_the_single_server():
    (threads,) = re.findall(r'env\("SPLINELAB_HUB_THREADS", "(\d+)"\)', HUB_CONFIG)
    extra = VALUES["singleuser"]["extraEnv"]
    for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        assert extra[variable] == threads, variable
        assert variable in HUB_CONFIG
    assert int(threads) <= VALUES["singleuser"]["cpu"]["limit"]


def test_the_documents_quote_the_measured_figures():
    memory = MEASURED["memory_per_active_student_mb"]
    seconds = MEASURED["lesson_seconds"]
    guide = (ROOT / "classroom" / "README.md").read_text()
    values = (ROOT / "classroom" / "helm" / "values.yaml").read_text()
    for text in (guide, values):
        assert f"{memory['median']} MB" in text
        assert f"{memory['peak_while_running']} MB" in text
    assert f"{seconds['alone']} s / {seconds['together_median']} s median" in guide
    assert f"freed {MEASURED['culler']['freed_mb']} MB" in guide


# --- the chart's own values schema -----------------------------------------------------

#: the chart version the values are written for (classroom/README.md installs this one);
#: tests/data/README.md says where its schema and default values come from
CHART_VERSION = "4.3.3"
DATA = ROOT / "tests" / "data"


def _yaml(path: Path):
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    return yaml.load(path.read_text(), Loader=loader)  # noqa: S506 (a safe loader)


def helm_merge(defaults, overrides):
    """The values Helm renders with: the chart's defaults under the user's values (maps
    merged key by key, anything else replaced, a null deleting the key), as ``helm
    install --values`` coalesces them before validating against values.schema.json."""
    if not (isinstance(defaults, dict) and isinstance(overrides, dict)):
        return overrides
    merged = dict(defaults)
    for key, value in overrides.items():
        if value is None:
            merged.pop(key, None)
        else:
            merged[key] = helm_merge(defaults.get(key), value)
    return merged


@pytest.fixture(scope="module")
def chart_schema():
    jsonschema = pytest.importorskip("jsonschema", reason="the classroom extra is not installed")
    schema = _yaml(DATA / f"z2jh-{CHART_VERSION}-values.schema.yaml")
    validator = jsonschema.Draft7Validator(schema)
    defaults = _yaml(DATA / f"z2jh-{CHART_VERSION}-values.yaml")
    validator.validate(defaults)  # the chart's own defaults pass its schema

    def errors(values):
        rendered = helm_merge(defaults, values)
        return sorted(validator.iter_errors(rendered), key=lambda error: list(error.path))

    return errors


def _paths(errors) -> list[str]:
    return [".".join(map(str, error.path)) + ": " + error.message for error in errors]


def test_the_values_pass_the_charts_own_schema(chart_schema):
    assert _paths(chart_schema(VALUES)) == []


def _renamed(path: tuple[str, ...], new_name: str) -> dict:
    values = json.loads(json.dumps(VALUES))  # a deep copy
    *parents, old_name = path
    section = values
    for key in parents:
        section = section[key]
    section[new_name] = section.pop(old_name)
    return values


@pytest.mark.parametrize(
    ("path", "new_name"),
    [
        (("hub", "concurrentSpawnLimit"), "concurrentSpawnLimits"),
        (("hub", "concurrentSpawnLimit"), "concurrent_spawn_limit"),
        (("singleuser", "storage", "capacity"), "size"),
        (("singleuser", "memory", "guarantee"), "request"),
    ],
)
def test_the_schema_rejects_a_misspelt_key(chart_schema, path, new_name):
    errors = chart_schema(_renamed(path, new_name))
    assert len(errors) == 1, _paths(errors)
    (error,) = errors
    assert list(error.path) == list(path[:-1])
    assert error.validator == "additionalProperties"
    assert repr(new_name) in error.message


def test_the_schema_rejects_a_value_of_the_wrong_type(chart_schema):
    values = json.loads(json.dumps(VALUES))
    values["singleuser"]["startTimeout"] = "five minutes"
    values["cull"]["timeout"] = "1h"
    assert [list(error.path) for error in chart_schema(values)] == [
        ["cull", "timeout"],
        ["singleuser", "startTimeout"],
    ]


def test_the_chart_version_is_the_one_the_documents_install():
    guide = (ROOT / "classroom" / "README.md").read_text()
    values = (ROOT / "classroom" / "helm" / "values.yaml").read_text()
    for text in (guide, values):
        versions = set(re.findall(r"jupyterhub/jupyterhub --version (\S+)", text))
        assert versions == {CHART_VERSION}
    note = (DATA / "README.md").read_text()
    assert f"tag {CHART_VERSION}" in note
