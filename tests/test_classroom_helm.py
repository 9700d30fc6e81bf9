"""The Helm values for Kubernetes agree with what the load test measured on this machine.

classroom/load-test.json holds the figures of the last
``python tests/benchmarks/load_classroom.py --write classroom/load-test.json``; the load
test itself (run by CI) also fails if its fresh figures exceed these values.
"""

from __future__ import annotations

import importlib.util
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml", reason="the classroom extra is not installed")
# NativeAuthenticator's own code calls locale.getdefaultlocale (deprecated in Python 3.11)
pytestmark = pytest.mark.filterwarnings(
    "ignore:'locale.getdefaultlocale' is deprecated:DeprecationWarning"
)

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
    return yaml.load(path.read_text(), Loader=loader)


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


# --- the login: NativeAuthenticator, the admins' accounts from a Secret -------------------

ADMINS_SNIPPET = ROOT / "classroom" / "tljh" / "jupyterhub_config.d" / "10-splinelab-admins.py"
LECTURER_PASSWORD = "correct horse battery staple"


def test_the_login_is_not_dummy_and_admins_come_from_the_secret():
    hub = VALUES["hub"]
    assert hub["config"]["JupyterHub"]["authenticator_class"] == "native"
    assert hub["config"]["NativeAuthenticator"]["open_signup"] is False
    admins = hub["config"]["Authenticator"]["admin_users"]
    assert admins == ["lecturer"]
    # the hub reads the admins' passwords from the Secret, mounted where the code looks
    (volume,) = hub["extraVolumes"]
    (mount,) = hub["extraVolumeMounts"]
    assert volume["secret"]["secretName"] == "splinelab-admins" == volume["name"] == mount["name"]
    assert mount["mountPath"] == "/etc/splinelab/admins"
    assert f'ADMIN_PASSWORDS = Path("{mount["mountPath"]}")' in ADMINS_SNIPPET.read_text()
    assert volume["secret"]["defaultMode"] == 0o440
    # the hub runs as user 1000, not root, in the group the files get: it can read them
    defaults = _yaml(DATA / f"z2jh-{CHART_VERSION}-values.yaml")["hub"]
    rendered = helm_merge(defaults, hub)
    assert rendered["podSecurityContext"]["fsGroup"] == 1000
    assert rendered["containerSecurityContext"]["runAsUser"] == 1000
    # one code for Kubernetes and The Littlest JupyterHub
    assert hub["extraConfig"]["10-splinelab-admins.py"] == ADMINS_SNIPPET.read_text()
    guide = (ROOT / "classroom" / "README.md").read_text()
    assert "kubectl create secret generic splinelab-admins" in guide


def run_as_extra_config(code: str, values: dict):
    """Run ``code`` as the chart's hub runs an entry of ``hub.extraConfig``: ``exec`` in
    the namespace of its jupyterhub_config.py (jupyterhub/files/hub/ at the pinned tag),
    where ``c`` is the hub's configuration and ``get_config`` is no longer traitlets' but
    z2jh.py's, ``get_config(key, default=None)``, which reads the chart's values."""
    from traitlets.config import Config

    def get_config(key, default=None):
        value = values
        for level in key.split("."):
            if not isinstance(value, dict) or level not in value:
                return default
            value = value[level]
        return value

    namespace = {"c": Config(), "get_config": get_config, "__name__": "__main__"}
    exec(compile(code, "jupyterhub_config.py", "exec"), namespace)
    return namespace["c"]


def test_the_extra_config_runs_in_the_charts_namespace():
    config = run_as_extra_config(VALUES["hub"]["extraConfig"]["10-splinelab-admins.py"], VALUES)
    assert config.JupyterHub.authenticator_class.__name__ == "SplinelabAuthenticator"
    # the control: the usual first line of a config file fails there
    with pytest.raises(TypeError, match="key"):
        run_as_extra_config("c = get_config()\n", VALUES)


@pytest.fixture
def hub_login(tmp_path, monkeypatch):
    """``make(**config)``: the hub's authenticator as the values configure it, on a fresh
    JupyterHub database, with the admins' password files in ``tmp_path / "admins"``."""
    pytest.importorskip("nativeauthenticator", reason="the classroom extra is not installed")
    import asyncio

    from jupyterhub import orm
    from traitlets.config import Config

    code = VALUES["hub"]["extraConfig"]["10-splinelab-admins.py"]
    authenticator_class = run_as_extra_config(code, VALUES).JupyterHub.authenticator_class
    admins = tmp_path / "admins"
    admins.mkdir()
    monkeypatch.setattr(authenticator_class, "admin_passwords", admins)
    db = orm.new_session_factory("sqlite://")()

    class Login:
        folder = admins
        session = db
        snippets_class = authenticator_class

        @staticmethod
        def make(cls=authenticator_class):
            config = Config()
            for section, settings in VALUES["hub"]["config"].items():
                if section != "JupyterHub":
                    config[section].update(settings)
            return cls(config=config, _deprecated_db_session=db)

        @staticmethod
        def login(authenticator, name, password):
            return asyncio.run(
                authenticator.authenticate(None, {"username": name, "password": password})
            )

    return Login


def test_the_lecturer_logs_in_with_the_secrets_password_and_nobody_can_claim_the_name(
    hub_login,
):
    (hub_login.folder / "lecturer").write_text(LECTURER_PASSWORD + "\n")
    hub = hub_login.make()
    assert hub.admin_users == {"lecturer"}
    assert hub_login.login(hub, "lecturer", LECTURER_PASSWORD) == "lecturer"
    assert hub_login.login(hub, "lecturer", "lecturer") is None
    # the sign-up form refuses the admin's name, however it is typed
    for name in ("lecturer", "Lecturer", " lecturer"):
        assert hub.create_user(name, "another long password") is None
    assert hub_login.login(hub, "lecturer", "another long password") is None
    # a student signs up and waits for the lecturer's approval
    assert hub.create_user("ada", "analytical engine 1843") is not None
    assert hub_login.login(hub, "ada", "analytical engine 1843") is None
    hub.get_user("ada").is_authorized = True
    hub_login.session.commit()
    assert hub_login.login(hub, "ada", "analytical engine 1843") == "ada"
    assert "ada" not in hub.admin_users


def test_a_name_signed_up_before_is_taken_back_and_the_file_sets_the_password(hub_login):
    from nativeauthenticator import NativeAuthenticator

    assert hub_login.snippets_class.__mro__[1] is NativeAuthenticator
    # the control: NativeAuthenticator alone approves whoever signs up as an admin
    (hub_login.folder / "lecturer").write_text(LECTURER_PASSWORD)
    plain = hub_login.make(NativeAuthenticator)
    assert plain.create_user("lecturer", "a stranger's password") is not None
    assert hub_login.login(plain, "lecturer", "a stranger's password") == "lecturer"
    # the next start of the hub takes the account back
    hub = hub_login.make()
    assert hub_login.login(hub, "lecturer", "a stranger's password") is None
    assert hub_login.login(hub, "lecturer", LECTURER_PASSWORD) == "lecturer"
    # a changed Secret is the new password at the next start
    (hub_login.folder / "lecturer").write_text("a new passphrase for the term")
    hub = hub_login.make()
    assert hub_login.login(hub, "lecturer", LECTURER_PASSWORD) is None
    assert hub_login.login(hub, "lecturer", "a new passphrase for the term") == "lecturer"


def test_the_hub_does_not_start_without_a_strong_password_for_each_admin(hub_login):
    with pytest.raises(SystemExit, match="admin 'lecturer' has no password file"):
        hub_login.make()
    (hub_login.folder / "lecturer").write_text("password")
    with pytest.raises(SystemExit, match="too weak"):
        hub_login.make()
    (hub_login.folder / "lecturer").write_text(LECTURER_PASSWORD)
    hub = hub_login.make()
    assert hub_login.login(hub, "lecturer", LECTURER_PASSWORD) == "lecturer"


# --- nbgrader's exchange: ngshare --------------------------------------------------------

NGSHARE_CHART_VERSION = "0.6.0"
NGSHARE_VALUES = yaml.safe_load((ROOT / "classroom" / "helm" / "ngshare-values.yaml").read_text())


def _leaf_paths(tree: dict, prefix: tuple = ()) -> set[tuple]:
    paths = set()
    for key, value in tree.items():
        if isinstance(value, dict) and value:
            paths |= _leaf_paths(value, prefix + (key,))
        else:
            paths.add(prefix + (key,))
    return paths


def test_the_ngshare_values_are_keys_of_ngshares_chart():
    chart = yaml.safe_load(
        (DATA / f"ngshare-{NGSHARE_CHART_VERSION}-chart-values.yaml").read_text()
    )
    # Kubernetes objects passed through as they are
    free_form = {("deployment", "resources"), ("deployment", "strategy")}
    for path in _leaf_paths(NGSHARE_VALUES):
        if path[:2] in free_form:
            continue
        section = chart
        for key in path:
            assert isinstance(section, dict), ".".join(path)
            assert key in section, ".".join(path)
            section = section[key]
    # the token is never written down: it comes from the hub's Secret at install time
    assert "hub_api_token" not in NGSHARE_VALUES["ngshare"]
    assert "apiToken" not in VALUES["hub"]["services"]["ngshare"]
    assert "hub.services.ngshare.apiToken" in (ROOT / "classroom" / "README.md").read_text()


def test_the_hub_the_students_and_ngshare_agree_on_its_address():
    port = NGSHARE_VALUES["deployment"]["port"]
    service = VALUES["hub"]["services"]["ngshare"]
    assert service["url"] == f"http://ngshare:{port}"
    assert NGSHARE_VALUES["ngshare"]["hub_api_url"] == "http://hub:8081/hub/api"
    # ngshare's admins create the course: the hub's admins, whose names nobody can claim
    assert set(NGSHARE_VALUES["ngshare"]["admins"]) <= set(
        VALUES["hub"]["config"]["Authenticator"]["admin_users"]
    )
    # the students' pods may reach ngshare's pod on that port, through the network policy
    (rule,) = VALUES["singleuser"]["networkPolicy"]["egress"]
    assert rule["to"] == [{"podSelector": {"matchLabels": {"app.kubernetes.io/name": "ngshare"}}}]
    assert rule["ports"] == [{"port": port, "protocol": "TCP"}]
    nbgrader = VALUES["singleuser"]["extraFiles"]["nbgrader-config"]
    assert nbgrader["mountPath"] == "/etc/jupyter/nbgrader_config.py"
    assert f'configureExchange(c, "{service["url"]}/services/ngshare")' in nbgrader["stringData"]


#: the students' image installs it so (classroom/README.md): its last release pins
#: jupyter-core below what JupyterLab 4 needs, so it cannot be one of the test extras
NGSHARE_EXCHANGE = ["ngshare-exchange==0.5.3", "rapidfuzz>=3"]


@pytest.fixture(scope="session")
def ngshare_exchange_path(tmp_path_factory):
    """A folder that holds ngshare-exchange, without its dependencies, as the students'
    image has it: the environment's own if it has one, else installed for this run."""
    if importlib.util.find_spec("ngshare_exchange") is not None:
        return None
    target = tmp_path_factory.mktemp("ngshare-exchange")
    done = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(target)]
        + NGSHARE_EXCHANGE,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert done.returncode == 0, f"pip could not install {NGSHARE_EXCHANGE}:\n{done.stderr}"
    return target


def test_the_students_nbgrader_config_selects_ngshares_exchange_for_the_course(
    tmp_path, monkeypatch, ngshare_exchange_path
):
    if ngshare_exchange_path is not None:
        monkeypatch.syspath_prepend(str(ngshare_exchange_path))
    # ngshare_exchange reads the student's name when it is imported, as in their server
    monkeypatch.setenv("JUPYTERHUB_USER", "ada")
    from traitlets.config import PyFileConfigLoader

    (tmp_path / "nbgrader_config.py").write_text(
        VALUES["singleuser"]["extraFiles"]["nbgrader-config"]["stringData"]
    )
    config = PyFileConfigLoader("nbgrader_config.py", path=str(tmp_path)).load_config()
    exchange = config.ExchangeFactory.exchange
    assert exchange.__module__ == "ngshare_exchange.exchange"
    assert exchange._ngshare_url == "http://ngshare:8080/services/ngshare"
    # the course python -m splinelab.classroom build-course makes
    command = (ROOT / "splinelab" / "classroom" / "__main__.py").read_text()
    (course_id,) = set(re.findall(r'"--course-id", default="([^"]+)"', command))
    assert config.CourseDirectory.course_id == course_id


# --- the release: the image and the lessons of this version ------------------------------


def test_the_image_and_the_lessons_are_this_release():
    import tomllib

    from splinelab.classroom.links import REPOSITORY

    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert VALUES["singleuser"]["image"]["tag"] == version
    (shell, flag, script) = VALUES["singleuser"]["lifecycleHooks"]["postStart"]["exec"]["command"]
    assert (shell, flag) == ("sh", "-c")
    pull, fallback = script.split(" || ")
    assert pull.split() == ["gitpuller", REPOSITORY, f"release/{version}", '"$HOME/splinelab"']
    assert fallback.startswith("echo ")  # a failed pull never stops the student's server
    guide = (ROOT / "classroom" / "README.md").read_text()
    assert f"singleuser:{version}" in guide
    assert f"--branch release/{version}" in guide
