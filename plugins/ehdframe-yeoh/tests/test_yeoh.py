"""Tests of the ehdframe-yeoh plugin: the shared membrane contract and the entry point."""

from __future__ import annotations

import importlib.metadata

import numpy as np
import pluggy
import pytest

import ehdframe_yeoh
from ehdframe import hookspecs
from ehdframe.plugins import Registry
from ehdframe.testing.membrane_contract import check_membrane_law, check_params_reject
from ehdframe_yeoh import Yeoh, YeohParams

INVALID = [{"c3": -0.1}, {"c2": -1.0, "c3": 0.2}, {"c2": -0.5, "c3": 0.0}, {"c2": 1000.0},
           {"c4": 1.0}]


@pytest.mark.parametrize("params", [{}, {"c2": 0.0, "c3": 0.0}, {"c2": 0.5, "c3": 0.1},
                                    {"c2": -0.3, "c3": 0.05}, {"c2": 2.0, "c3": 1.0}])
def test_contract(params):
    report = check_membrane_law(Yeoh(YeohParams(**params)), expected_poisson=0.5,
                                invalid_params=INVALID)
    assert report.name == "yeoh"
    assert report.young_modulus == pytest.approx(1.0, rel=1e-6)


def test_params_reject():
    check_params_reject(Yeoh, INVALID)


def test_reduces_to_neo_hookean():
    ls, lp = np.meshgrid(np.linspace(0.6, 1.8, 6), np.linspace(0.6, 1.8, 4))
    ts, tp = Yeoh(YeohParams(c2=0.0, c3=0.0)).tensions(ls, lp)
    j = ls * lp
    np.testing.assert_allclose(ts, (ls**2 - 1 / j**2) / (3 * j), rtol=1e-14)
    np.testing.assert_allclose(tp, (lp**2 - 1 / j**2) / (3 * j), rtol=1e-14)


def test_strain_hardening():
    soft, hard = Yeoh(YeohParams(c2=0.0, c3=0.0)), Yeoh(YeohParams(c2=0.5, c3=0.1))
    assert hard.tensions(1.5, 1.0)[0] > 1.5 * soft.tensions(1.5, 1.0)[0]


def test_hookimpl_registers_with_a_plugin_manager():
    pm = pluggy.PluginManager("ehdframe")
    pm.add_hookspecs(hookspecs)
    pm.register(ehdframe_yeoh, name="ehdframe_yeoh")
    assert Registry.from_plugin_manager(pm).get("membrane_law", "yeoh") is Yeoh


def test_entry_point_registry():
    eps = importlib.metadata.entry_points(group="ehdframe", name="yeoh")
    if not eps:
        pytest.skip("ehdframe-yeoh is not installed (pip install -e plugins/ehdframe-yeoh)")
    assert next(iter(eps)).value == "ehdframe_yeoh"
    from ehdframe.plugins import get_plugin_manager
    try:
        pm = get_plugin_manager(load_entrypoints=True)
    except ImportError as exc:  # a built-in module of the core is not available
        pytest.skip(f"ehdframe's default plugin manager does not import: {exc}")
    registry = Registry.from_plugin_manager(pm)
    assert registry.get("membrane_law", "yeoh") is Yeoh
    check_membrane_law(registry.get("membrane_law", "yeoh")(), expected_poisson=0.5)
