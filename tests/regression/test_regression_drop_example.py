"""Regression: a fresh run of the shipped example ``configs/examples/drop_leaky_dielectric.yaml``
against its stored DD(t) curve (``data/drop_leaky_dielectric_dd.csv``, written by
``make_reference.py`` in this directory, which also runs the example exactly as this test does).

Tolerance: 10 x rtol of the shipped config in DD (absolute; 1e-5 for rtol = 1e-6).  When the
reference was generated, the global integrator error of the shipped settings, measured against
the same config at rtol 1e-9 (column ``dd_converged``), was 3.4e-6 in DD (atol 1e-7; 2.9e-6 with
the earlier atol 1e-9); a rerun of unchanged
code reproduces the stored curve to rounding.  DD rises to 0.0254 by t = 10, so the bound is
4e-4 relative: a 0.1% change of the physics fails it.  Volume drift of the shipped settings:
2.7e-7 (bound 1e-6).
If the example config was changed on purpose, regenerate the reference
(``python tests/regression/make_reference.py``) and say why in the commit.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
_spec = importlib.util.spec_from_file_location("ehdframe_make_reference",
                                               HERE / "make_reference.py")
make_reference = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(make_reference)


@pytest.fixture(scope="module")
def reference():
    meta, curve = make_reference.read_csv(make_reference.CURVE)
    _, shape = make_reference.read_csv(make_reference.SHAPE)
    return meta, curve, shape


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    return make_reference.run_example(tmp_path_factory.mktemp("example") / "run")


def test_reference_matches_shipped_config(reference, fresh):
    meta, curve, _ = reference
    assert meta["config_sha256"] == make_reference.config_sha256(), (
        "configs/examples/drop_leaky_dielectric.yaml changed: regenerate the reference with "
        "python tests/regression/make_reference.py")
    dyn = fresh["cfg"].dynamics
    assert (meta["method"], float(meta["rtol"]), float(meta["atol"])) == (
        dyn.method, dyn.rtol, dyn.atol), "integrator defaults changed: regenerate the reference"


def test_dd_curve_matches_reference(reference, fresh):
    meta, curve, _ = reference
    tol = 10 * fresh["cfg"].dynamics.rtol
    assert fresh["summary"]["status"] == "completed"
    assert np.allclose(fresh["t"], curve["t"], rtol=0, atol=1e-12)
    assert np.allclose(fresh["row_t"], fresh["t"], rtol=0, atol=1e-12)
    dev = np.abs(fresh["dd"] - curve["dd"]).max()
    assert dev < tol, f"DD(t) deviates from the stored curve by {dev:.3g} (tolerance {tol:g})"
    # and from the converged curve (the stored one is itself accurate to that tolerance)
    dev_conv = np.abs(fresh["dd"] - curve["dd_converged"]).max()
    assert dev_conv < tol, f"DD(t) deviates from the converged curve by {dev_conv:.3g}"
    assert np.abs(curve["dd"] - curve["dd_converged"]).max() < tol
    # prolate, monotone approach to the steady state
    assert np.all(np.diff(fresh["dd"]) > 0) and fresh["dd"][-1] > 0.025


def test_volume_area_and_final_shape_match_reference(reference, fresh):
    _, curve, shape = reference
    tol = 10 * fresh["cfg"].dynamics.rtol
    assert np.abs(fresh["volume"] - curve["volume"]).max() < tol * curve["volume"][0]
    assert np.abs(fresh["area"] - curve["area"]).max() < tol * curve["area"][0]
    assert abs(fresh["summary"]["volume_drift"]) < 1e-6
    assert np.abs(fresh["y"] - shape["y"]).max() < tol
    assert np.abs(fresh["r"] - shape["r"]).max() < tol
    assert np.abs(fresh["y"] - shape["y_converged"]).max() < tol
    assert np.abs(fresh["r"] - shape["r_converged"]).max() < tol
