"""Membrane-law contract (ehdframe.testing.membrane_contract) over every registered law."""

from __future__ import annotations

import importlib

import numpy as np
import pluggy
import pytest

from ehdframe import hookspecs
from ehdframe.interfaces import MembraneLaw
from ehdframe.plugins import Registry
from ehdframe.testing.membrane_contract import (check_membrane_law, check_params_reject,
                                                uniaxial_small_strain)

MODULES = [f"ehdframe.models.membranes.{m}"
           for m in ("skalak", "neo_hookean", "mooney_rivlin", "hookean")]


def _local_registry() -> Registry:
    """Registry of the membrane modules alone (independent of plugins.DEFAULT_PLUGINS)."""
    pm = pluggy.PluginManager("ehdframe")
    pm.add_hookspecs(hookspecs)
    for name in MODULES:
        pm.register(importlib.import_module(name), name=name)
    return Registry.from_plugin_manager(pm)


LAWS = _local_registry().classes["membrane_law"]

#: name -> [(params, expected small-strain Poisson ratio)]
CASES = {
    "skalak": [({}, 0.5), ({"C": 1.0}, 0.5), ({"C": 0.1}, 0.1 / 1.1), ({"C": 10.0}, 10 / 11)],
    "neo_hookean": [({}, 0.5)],
    "mooney_rivlin": [({}, 0.5), ({"alpha": 0.0}, 0.5), ({"alpha": 0.5}, 0.5)],
    "hookean": [({}, 0.5), ({"poisson_ratio": 0.0}, 0.0), ({"poisson_ratio": 0.3}, 0.3),
                ({"poisson_ratio": -0.5}, -0.5), ({"poisson_ratio": 0.95}, 0.95)],
}

INVALID = {
    "skalak": [{"C": 0.0}, {"C": -1.0}, {"C": "soft"}, {"c": 1.0}],
    "neo_hookean": [{"alpha": 1.0}],
    "mooney_rivlin": [{"alpha": -0.01}, {"alpha": 1.01}, {"G": 1.0}],
    "hookean": [{"poisson_ratio": 1.0}, {"poisson_ratio": -1.0}, {"poisson_ratio": 2.0},
                {"nu": 0.3}],
}


def test_all_laws_registered():
    assert set(LAWS) == set(CASES) == set(INVALID)
    for name, cls in LAWS.items():
        assert issubclass(cls, MembraneLaw) and cls.name == name


@pytest.mark.parametrize("name,params,nu", [(n, p, nu) for n, cs in CASES.items()
                                            for p, nu in cs])
def test_contract(name, params, nu):
    cls = LAWS[name]
    report = check_membrane_law(cls(cls.Params(**params)), expected_poisson=nu,
                                invalid_params=INVALID[name])
    assert report.young_modulus == pytest.approx(1.0, rel=1e-6)
    assert report.poisson_ratio == pytest.approx(nu, abs=1e-6)


@pytest.mark.parametrize("name", sorted(INVALID))
def test_params_reject_out_of_range(name):
    check_params_reject(LAWS[name], INVALID[name])


def test_neo_hookean_is_mooney_rivlin_alpha_1():
    ls, lp = np.meshgrid(np.linspace(0.6, 1.8, 7), np.linspace(0.6, 1.8, 5))
    nh, mr = LAWS["neo_hookean"](), LAWS["mooney_rivlin"]()
    np.testing.assert_allclose(nh.tensions(ls, lp), mr.tensions(ls, lp), rtol=1e-14)
    np.testing.assert_allclose(nh.energy(ls, lp), mr.energy(ls, lp), rtol=1e-14)


def test_paper_formulas_in_units_of_G():
    """T_s from the seed paper's formulas, with G_SK = E_s (1+C)/(2(1+2C)), G_MR = E_s/3."""
    ls, lp, c = 1.3, 0.8, 2.0
    g_sk = (1 + c) / (2 * (1 + 2 * c))
    ts_sk = g_sk / (ls * lp) * (ls**2 * (ls**2 - 1) + c * (ls * lp) ** 2 * ((ls * lp) ** 2 - 1))
    assert LAWS["skalak"](LAWS["skalak"].Params(C=c)).tensions(ls, lp)[0] == pytest.approx(ts_sk)
    a = 0.3
    ts_mr = (1 / 3) / (ls * lp) * (ls**2 - 1 / (ls * lp) ** 2) * (a + lp**2 * (1 - a))
    mr = LAWS["mooney_rivlin"](LAWS["mooney_rivlin"].Params(alpha=a))
    assert mr.tensions(ls, lp)[0] == pytest.approx(ts_mr)


def test_hookean_nominal_tension_is_linear():
    law = LAWS["hookean"](LAWS["hookean"].Params(poisson_ratio=0.3))
    ls, lp = np.array([0.7, 1.4]), np.array([1.6, 0.9])
    ts, tp = law.tensions(ls, lp)
    k = 1 / (1 - 0.3**2)
    np.testing.assert_allclose(ts * lp, k * ((ls - 1) + 0.3 * (lp - 1)), rtol=1e-14)
    np.testing.assert_allclose(tp * ls, k * ((lp - 1) + 0.3 * (ls - 1)), rtol=1e-14)


# --- the contract has teeth: broken laws must fail it --------------------------------------

class _Broken(MembraneLaw):
    name = "broken"
    description = "deliberately wrong law"
    kind = "scale"

    def energy(self, ls, lp):
        extra = 0.05 * (np.asarray(ls, float) - 1) ** 2 if self.kind == "anisotropic" else 0.0
        return LAWS["neo_hookean"]().energy(ls, lp) + extra

    def tensions(self, ls, lp):
        ts, tp = LAWS["neo_hookean"]().tensions(ls, lp)
        ls, lp = np.asarray(ls, float), np.asarray(lp, float)
        if self.kind == "scale":  # scaled by G_MR instead of E_s, energy consistent
            return 3 * ts, 3 * tp
        if self.kind == "nominal":  # forgot the 1/l_j: nominal instead of Cauchy tensions
            return ts * lp, tp * ls
        if self.kind == "anisotropic":  # consistent with its energy, but not isotropic
            return ts + 0.1 * (ls - 1) / lp, tp
        raise AssertionError


@pytest.mark.parametrize("kind,match", [("scale", "not the strain-energy derivatives"),
                                        ("nominal", "not the strain-energy derivatives"),
                                        ("anisotropic", r"T_s\(a, b\) != T_phi\(b, a\)")])
def test_contract_rejects_broken_laws(kind, match):
    law = _Broken()
    law.kind = kind
    with pytest.raises(AssertionError, match=match):
        check_membrane_law(law)


def test_contract_rejects_wrong_modulus_and_poisson():
    class Soft(type(LAWS["hookean"]())):
        name = "soft"

        def energy(self, ls, lp):
            return 0.5 * super().energy(ls, lp)

        def principal_tension(self, li, lj):
            return 0.5 * super().principal_tension(li, lj)

    with pytest.raises(AssertionError, match="Young modulus"):
        check_membrane_law(Soft())
    assert uniaxial_small_strain(Soft())[0] == pytest.approx(0.5, rel=1e-6)
    with pytest.raises(AssertionError, match="Poisson ratio"):
        check_membrane_law(LAWS["hookean"](), expected_poisson=0.3)


# --- the default registry, once plugins.DEFAULT_PLUGINS lists the membrane modules ---------

def test_default_registry(monkeypatch):
    monkeypatch.setenv("EHDFRAME_NO_ENTRYPOINTS", "1")
    import ehdframe.plugins as plugins

    monkeypatch.setattr(plugins, "_DEFAULT_REGISTRY", None)  # restored after the test
    try:
        registry = plugins.get_registry(refresh=True)
    except ImportError as exc:  # other built-in modules not written yet
        pytest.skip(f"default plugin manager does not import yet: {exc}")
    laws = registry.classes["membrane_law"]
    assert set(CASES) <= set(laws)
    for name, cls in laws.items():
        expected = CASES[name][0][1] if name in CASES else None
        check_membrane_law(cls(), expected_poisson=expected)
