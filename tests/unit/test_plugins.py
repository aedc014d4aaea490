"""Registry construction, hook documentation, and the default (built-in) registry."""

import importlib
import inspect
import re
from pathlib import Path

import pluggy
import pytest

import ehdframe
from ehdframe import hookspecs, interfaces as itf, plugins
from ehdframe.errors import PluginError

DOCS = Path(__file__).resolve().parents[2] / "docs"


def registry_with(*objects):
    pm = pluggy.PluginManager("ehdframe")
    pm.add_hookspecs(hookspecs)
    for i, obj in enumerate(objects):
        pm.register(obj, name=f"p{i}")
    return plugins.Registry.from_plugin_manager(pm)


def flow_plugin(*classes):
    class P:
        @ehdframe.hookimpl
        def ehdframe_register_flow_solvers(self):
            return list(classes)
    return P()


class Solver(itf.FlowSolver):
    name = "stokes"

    def velocity(self, geometry, operators, f_n, f_t):
        raise NotImplementedError


def test_registry_by_kind():
    reg = registry_with(flow_plugin(Solver))
    assert reg.names("flow_solver") == ["stokes"] and reg.names("scene") == []
    assert reg.get("flow_solver", "stokes") is Solver
    with pytest.raises(PluginError, match="unknown flow_solver 'bem'; registered: stokes"):
        reg.get("flow_solver", "bem")


def test_duplicate_name_fails_loudly():
    class Other(Solver):
        pass
    with pytest.raises(PluginError, match="duplicate flow_solver 'stokes'"):
        registry_with(flow_plugin(Solver), flow_plugin(Other))


@pytest.mark.parametrize("bad", [int, "stokes", itf.MembraneLaw])
def test_non_subclass_fails(bad):
    with pytest.raises(PluginError, match="not a subclass of FlowSolver"):
        registry_with(flow_plugin(bad))


def test_nameless_class_fails():
    class Nameless(itf.FlowSolver):
        def velocity(self, geometry, operators, f_n, f_t):
            raise NotImplementedError
    with pytest.raises(PluginError, match="has no name"):
        registry_with(flow_plugin(Nameless))


def hook_names():
    return sorted(name for name, obj in inspect.getmembers(hookspecs, inspect.isfunction)
                  if name.startswith("ehdframe_"))


def test_kinds_cover_all_hooks():
    assert sorted(hook for hook, _ in plugins.KINDS.values()) == hook_names()


def test_every_hook_documented():
    headings = re.findall(r"^## (\w+)", (DOCS / "hooks.md").read_text(), re.M)
    assert sorted(h for h in headings if h.startswith("ehdframe_")) == hook_names()


def _default_registry():
    try:
        for name in plugins.DEFAULT_PLUGINS:
            importlib.import_module(name)
    except ModuleNotFoundError as exc:
        pytest.skip(f"built-in models not written yet ({exc.name})")
    return plugins.get_registry(refresh=True)


def test_default_registry_has_builtins():
    reg = _default_registry()
    assert "drop" in reg.names("scene")
    assert {"none", "perfect_dielectric", "leaky_dielectric"} <= set(reg.names("electrostatics"))
    assert "stokes" in reg.names("flow_solver") and "none" in reg.names("bending")
    for table in reg.classes.values():
        for name, klass in table.items():
            assert klass.name == name and klass.Params.model_config.get("extra") == "forbid"
            for fname, info in klass.Params.model_fields.items():
                assert info.description, f"{name}.Params.{fname} has no description"


def test_default_registry_resolves_default_config():
    _default_registry()
    from ehdframe.config import resolve, validate_config
    for model in ("none", "perfect_dielectric", "leaky_dielectric"):
        comps, resolved = resolve(validate_config({"scene": "drop",
                                                   "field": {"model": model}}))
        assert comps.electrostatics.name == model and resolved["scene"] == "drop"


def test_hooks_md_example_plugin_registers():
    code = re.findall(r"```python\n(.*?)```", (DOCS / "hooks.md").read_text(), re.S)[0]
    module = type(ehdframe)("example_plugin")
    exec(compile(code, "hooks.md", "exec"), module.__dict__)  # noqa: S102
    reg = registry_with(module)
    law = reg.get("membrane_law", "gent")(None)
    t_s, _ = law.tensions(1.2, 0.95)
    h = 1e-6
    dw = (law.energy(1.2 + h, 0.95) - law.energy(1.2 - h, 0.95)) / (2 * h)
    assert abs(t_s - dw / 0.95) < 1e-6


def test_existing_builtins_resolve_through_config(make_registry):
    """Built-in modules already written are registered and resolved like any plugin."""
    from ehdframe.config import ConfigError, resolve, validate_config

    modules = []
    for name in plugins.DEFAULT_PLUGINS:
        try:
            modules.append(importlib.import_module(name))
        except ModuleNotFoundError:
            continue
    real, fake = registry_with(*modules), make_registry(with_law=False)
    reg = plugins.Registry({k: fake.classes[k] | real.classes[k] for k in plugins.KINDS})
    laws = reg.names("membrane_law")
    if "skalak" not in laws:
        pytest.skip("built-in membrane laws not written yet")
    for law in laws:
        comps, resolved = resolve(validate_config({"scene": "capsule",
                                                   "membrane": {"law": law}}), reg)
        assert comps.membrane.name == law
        assert set(resolved["membrane"]["params"]) == set(reg.get("membrane_law", law)
                                                         .Params.model_fields)
    with pytest.raises(ConfigError, match=r"membrane.params.C: -1 — out of range; allowed: "
                                          r"C > 0"):
        resolve(validate_config({"scene": "capsule", "membrane": {"params": {"C": -1}}}), reg)
