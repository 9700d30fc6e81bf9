"""The recipe for The Littlest JupyterHub (classroom/tljh/) fits TLJH as it is.

TLJH cannot run here (it installs itself as root, with systemd and Traefik), so the
tests use its own code, kept verbatim in tests/data/tljh-2.0.0/ (tests/data/README.md):
every ``tljh-config`` setting of classroom/tljh/setup passes TLJH's config schema and
names a setting TLJH has, and TLJH's own jupyterhub_config.py, run with those settings,
loads the recipe's jupyterhub_config.d snippets without a change to its proxy (Traefik).
The one-server hub's configuration, dropped in instead, does change it (the control).
"""

from __future__ import annotations

import asyncio
import importlib.util
import re
import shlex
import shutil
import sys
import types
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml", reason="the classroom extra is not installed")
# NativeAuthenticator's own code calls locale.getdefaultlocale (deprecated in Python 3.11)
pytestmark = pytest.mark.filterwarnings(
    "ignore:'locale.getdefaultlocale' is deprecated:DeprecationWarning"
)
jsonschema = pytest.importorskip("jsonschema", reason="the classroom extra is not installed")

ROOT = Path(__file__).resolve().parents[1]
RECIPE = ROOT / "classroom" / "tljh"
SETUP = (RECIPE / "setup").read_text()
TLJH_VERSION = "2.0.0"
TLJH = ROOT / "tests" / "data" / f"tljh-{TLJH_VERSION}"
HUB_CONFIG = (ROOT / "classroom" / "jupyterhub_config.py").read_text()


def parse_value(text: str):
    """A value on tljh-config's command line, as TLJH reads it (tljh/config.py's
    ``parse_value``): a whole number, a decimal, true or false, else a string."""
    if re.fullmatch(r"\d+", text):
        return int(text)
    if re.fullmatch(r"\d+\.\d*", text):
        return float(text)
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    return text


def setup_commands() -> list[tuple[str, str, str]]:
    """The ``tljh-config set/add-item KEY VALUE`` lines of classroom/tljh/setup, with its
    shell variables' defaults filled in."""
    defaults = dict(re.findall(r'^(\w+)="\$\{\w+:-([^}]*)\}"$', SETUP, flags=re.MULTILINE))
    commands = []
    for line in SETUP.splitlines():
        if not line.startswith("tljh-config "):
            continue
        words = shlex.split(line, comments=True)
        if words[1] not in ("set", "add-item"):
            continue
        action, key, value = words[1:4]
        value = re.sub(r"\$(\w+)", lambda m: defaults[m[1]], value)
        commands.append((action, key, value))
    return commands


def tljh_config_yaml() -> dict:
    """The config.yaml that running those commands writes."""
    config: dict = {}
    for action, key, value in setup_commands():
        *parents, last = key.split(".")
        section = config
        for part in parents:
            section = section.setdefault(part, {})
        if action == "set":
            section[last] = parse_value(value)
        elif value not in section.setdefault(last, []):
            section[last].append(parse_value(value))
    return config


def _load_tljh_module(name: str, monkeypatch):
    spec = importlib.util.spec_from_file_location(f"tljh.{name}", TLJH / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, f"tljh.{name}", module)
    spec.loader.exec_module(module)
    return module


def test_the_settings_pass_tljhs_schema_and_name_tljhs_settings(monkeypatch):
    monkeypatch.setitem(sys.modules, "tljh", types.ModuleType("tljh"))
    schema = _load_tljh_module("config_schema", monkeypatch).config_schema
    config = tljh_config_yaml()
    jsonschema.validate(config, schema)
    # the schema leaves "auth" open: these keys must be TLJH's defaults ...
    defaults = _fake_tljh(monkeypatch, Path("/nonexistent")).default
    for action, key, _ in setup_commands():
        if key.startswith("auth."):
            continue
        section = defaults
        for part in key.split("."):
            assert isinstance(section, dict), key
            assert part in section, key
            section = section[part]
        assert isinstance(section, list) == (action == "add-item"), key
    # ... and the authenticator's settings its traits
    from nativeauthenticator import NativeAuthenticator

    assert config["auth"]["type"] == "nativeauthenticator.NativeAuthenticator"
    traits = NativeAuthenticator.class_traits(config=True)
    for name, value in config["auth"]["NativeAuthenticator"].items():
        assert name in traits, name
        traits[name].validate(None, value)


def test_the_schema_rejects_a_misspelt_setting(monkeypatch):
    """The check can fail: a setting TLJH does not have is refused, as tljh-config does."""
    monkeypatch.setitem(sys.modules, "tljh", types.ModuleType("tljh"))
    schema = _load_tljh_module("config_schema", monkeypatch).config_schema
    config = tljh_config_yaml()
    config["limits"]["memory_limit"] = config["limits"].pop("memory")
    with pytest.raises(jsonschema.ValidationError, match="memory_limit"):
        jsonschema.validate(config, schema)
    config = tljh_config_yaml()
    config["services"]["cull"]["timeout"] = "1h"
    with pytest.raises(jsonschema.ValidationError, match="'1h' is not of type 'integer'"):
        jsonschema.validate(config, schema)


def test_the_settings_match_the_single_server():
    config = tljh_config_yaml()
    (memory,) = re.findall(r'env\("SPLINELAB_HUB_MEM_LIMIT", "([^"]+)"\)', HUB_CONFIG)
    (idle,) = re.findall(r'env\("SPLINELAB_HUB_IDLE_TIMEOUT", "(\d+)"\)', HUB_CONFIG)
    assert config["limits"]["memory"] == memory
    assert config["services"]["cull"]["timeout"] == int(idle)
    assert config["users"]["admin"] == ["lecturer"]
    assert config["auth"]["NativeAuthenticator"]["open_signup"] is False


def _fake_tljh(monkeypatch, prefix: Path):
    """The package ``tljh`` as TLJH's jupyterhub_config.py imports it, installed in
    ``prefix``: its own configurer (verbatim), the rest what a test needs."""
    from jupyterhub.spawner import LocalProcessSpawner

    monkeypatch.setitem(sys.modules, "tljh", types.ModuleType("tljh"))
    config = types.ModuleType("tljh.config")
    config.INSTALL_PREFIX = str(prefix)
    config.HUB_ENV_PREFIX = str(prefix / "hub")
    config.USER_ENV_PREFIX = str(prefix / "user")
    config.STATE_DIR = str(prefix / "state")
    config.CONFIG_DIR = str(prefix / "config")
    config.CONFIG_FILE = str(prefix / "config" / "config.yaml")
    monkeypatch.setitem(sys.modules, "tljh.config", config)
    tljh_yaml = types.ModuleType("tljh.yaml")
    tljh_yaml.yaml = types.SimpleNamespace(load=yaml.safe_load)  # TLJH's is ruamel's
    monkeypatch.setitem(sys.modules, "tljh.yaml", tljh_yaml)
    spawner = types.ModuleType("tljh.user_creating_spawner")
    spawner.UserCreatingSpawner = type("UserCreatingSpawner", (LocalProcessSpawner,), {})
    monkeypatch.setitem(sys.modules, "tljh.user_creating_spawner", spawner)
    utils = types.ModuleType("tljh.utils")
    no_plugins = types.SimpleNamespace(tljh_custom_jupyterhub_config=lambda c: None)
    utils.get_plugin_manager = lambda: types.SimpleNamespace(hook=no_plugins)
    monkeypatch.setitem(sys.modules, "tljh.utils", utils)
    return _load_tljh_module("configurer", monkeypatch)


PROXY_CLASSES = ("ConfigurableHTTPProxy", "TraefikProxy", "TraefikFileProviderProxy", "Proxy")
PROXY_KEYS = ("proxy_class", "bind_url", "ip", "port", "hub_bind_url", "hub_ip", "hub_port")


def proxy_settings(config) -> dict:
    """Every setting that decides the proxy or where the hub and the proxy listen."""
    settings = {f"JupyterHub.{key}": config.JupyterHub.get(key) for key in PROXY_KEYS}
    for name in PROXY_CLASSES:
        settings |= {f"{name}.{key}": value for key, value in config.get(name, {}).items()}
    return settings


@pytest.fixture
def tljh_hub(tmp_path, monkeypatch):
    """``load(*snippets)``: the configuration TLJH's jupyterhub_config.py makes with the
    recipe's tljh-config settings and these files in jupyterhub_config.d."""
    from traitlets.config import PyFileConfigLoader

    prefix = tmp_path / "opt-tljh"
    (prefix / "config").mkdir(parents=True)
    (prefix / "state").mkdir()
    (prefix / "state" / "traefik-api.secret").write_text("the proxy's API password")
    (prefix / "config" / "config.yaml").write_text(yaml.safe_dump(tljh_config_yaml()))
    _fake_tljh(monkeypatch, prefix)

    def load(*snippets: Path):
        folder = prefix / "config" / "jupyterhub_config.d"
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir()
        for snippet in snippets:
            shutil.copy(snippet, folder)
        loader = PyFileConfigLoader("jupyterhub_config.py", path=str(TLJH))
        return loader.load_config()

    return load


SNIPPETS = sorted((RECIPE / "jupyterhub_config.d").glob("*.py"))


def test_the_snippets_load_in_tljh_and_leave_its_proxy_alone(tljh_hub):
    from jupyterhub.spawner import Spawner

    assert [path.name for path in SNIPPETS] == ["10-splinelab-admins.py", "20-splinelab.py"]
    base = tljh_hub()
    config = tljh_hub(*SNIPPETS)
    assert base.JupyterHub.proxy_class == "traefik_file"
    assert proxy_settings(config) == proxy_settings(base)
    assert "ConfigurableHTTPProxy" not in config
    # what the recipe sets, as the hub reads it
    assert config.JupyterHub.authenticator_class.__name__ == "SplinelabAuthenticator"
    assert config.Authenticator.admin_users == {"lecturer"}
    assert config.NativeAuthenticator.open_signup is False
    assert config.Spawner.mem_limit == "1G"
    assert config.Spawner.default_url == "/lab"
    environment = Spawner(config=config).environment
    for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        assert environment[variable] == "1"
    (culler,) = config.JupyterHub.services
    assert "--timeout=3600" in culler["command"]


def test_the_one_server_config_would_replace_tljhs_proxy(tljh_hub, tmp_path, monkeypatch):
    """The control: classroom/jupyterhub_config.py in jupyterhub_config.d changes the
    proxy TLJH runs (configurable-http-proxy instead of Traefik), which stops the hub."""
    fake = tmp_path / "bin" / "configurable-http-proxy"
    fake.parent.mkdir()
    fake.write_text("#!/bin/sh\n")
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{fake.parent}:{Path(sys.executable).parent}:/usr/bin:/bin")
    base = tljh_hub()
    # the one server's config in its demo mode (real accounts need hub-setup's files first)
    monkeypatch.setenv("SPLINELAB_HUB_DEMO_HOMES", str(tmp_path / "homes"))
    monkeypatch.setenv("SPLINELAB_HUB_DEMO_PASSWORD", "a password for the demo only")
    config = tljh_hub(ROOT / "classroom" / "jupyterhub_config.py")
    changed = {
        key
        for key in proxy_settings(config).keys() | proxy_settings(base).keys()
        if proxy_settings(config).get(key) != proxy_settings(base).get(key)
    }
    assert "ConfigurableHTTPProxy.api_url" in changed
    assert "JupyterHub.bind_url" in changed


def test_the_lecturer_of_tljh_logs_in_and_nobody_can_sign_up_as_the_lecturer(
    tljh_hub, tmp_path, monkeypatch
):
    from jupyterhub import orm

    config = tljh_hub(*SNIPPETS)
    authenticator_class = config.JupyterHub.authenticator_class
    monkeypatch.setattr(authenticator_class, "admin_passwords", tmp_path)
    (tmp_path / "lecturer").write_text("a passphrase for the whole term\n")
    db = orm.new_session_factory("sqlite://")()
    hub = authenticator_class(config=config, _deprecated_db_session=db)

    def login(name, password):
        return asyncio.run(hub.authenticate(None, {"username": name, "password": password}))

    assert login("lecturer", "a passphrase for the whole term") == "lecturer"
    assert hub.create_user("lecturer", "a stranger's password") is None
    assert hub.create_user("grace", "compilers since 1952") is not None
    assert login("grace", "compilers since 1952") is None  # until the lecturer approves


def test_the_setup_installs_what_the_hub_and_the_students_read():
    assert SETUP.startswith("#!/usr/bin/env bash\n")
    assert "set -euo pipefail" in SETUP
    assert (
        'install -m 0644 "$here"/jupyterhub_config.d/*.py "$tljh/config/jupyterhub_config.d/"'
        in (SETUP)
    )
    assert "/etc/splinelab/admins" in SETUP
    assert 'ADMIN_PASSWORDS = Path("/etc/splinelab/admins")' in SNIPPETS[0].read_text()
    nbgrader = (RECIPE / "nbgrader_config.py").read_text()
    (root,) = re.findall(r'c\.Exchange\.root = "([^"]+)"', nbgrader)
    assert f"install -d -m 0777 {root}" in SETUP
    assert '"$tljh/user/etc/jupyter/nbgrader_config.py"' in SETUP
    # nothing of the one-server hub's proxy
    for text in [SETUP, nbgrader]:
        assert "install-proxy" not in text
        assert "ConfigurableHTTPProxy" not in text
    guide = (ROOT / "classroom" / "README.md").read_text()
    assert "sudo classroom/tljh/setup" in guide
    assert f"--version {TLJH_VERSION}" in guide


def test_the_students_and_the_course_use_the_same_exchange():
    students = (RECIPE / "nbgrader_config.py").read_text()
    course = (ROOT / "splinelab" / "classroom" / "course.py").read_text()
    from splinelab.classroom import course as course_module
    from splinelab.classroom import hub

    (root,) = re.findall(r'c\.Exchange\.root = "([^"]+)"', students)
    assert root == course_module.EXCHANGE == str(hub.EXCHANGE)
    assert "c.Exchange.root = {str(exchange)!r}" in course  # the course's own setting
    (course_id,) = re.findall(r'c\.CourseDirectory\.course_id = "([^"]+)"', students)
    command = (ROOT / "splinelab" / "classroom" / "__main__.py").read_text()
    assert set(re.findall(r'"--course-id", default="([^"]+)"', command)) == {course_id}
