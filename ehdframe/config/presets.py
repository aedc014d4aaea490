"""Numerical presets (``numerics.preset``): defaults for the discretisation knobs that a user
did not set explicitly.  Any key set in the config wins over its preset value.

- ``paper``: the seed paper's method as a baseline — 60 intervals pole to pole, 16-point
  Gauss–Legendre per element (``numerics.quadrature: gauss_panels``), explicit Euler with a
  fixed step, no spectral filter.
- ``default``: fast and accurate — 32 intervals, target-specific tanh-sinh quadrature,
  implicit BDF with rtol 1e-6, atol 1e-7 (the state is dimensionless and of order 1).
  Measured on the canonical case against the ``reference`` preset: atol 1e-9 took 1.3x the
  steps (608 vs 477) for no gain in DD (error 9.5e-7 vs 4.1e-7: the spatial error of N = 32
  dominates); atol 1e-6 cut the steps by another 17 % but doubled the integrator error of
  the shipped drop example (6.4e-6 vs 3.4e-6 in DD).
- ``reference``: converged, for error measurement — 64 intervals, BDF with rtol 1e-9,
  atol 1e-10.
"""

from __future__ import annotations

from typing import Any

PRESETS: dict[str, dict[str, dict[str, Any]]] = {
    "paper": {
        "geometry": {"n": 60},
        "numerics": {"quadrature": "gauss_panels", "filter": False},
        "dynamics": {"method": "Euler", "dt": 0.01},
    },
    "default": {
        "geometry": {"n": 32},
        "numerics": {"quadrature": "tanh_sinh", "filter": True},
        "dynamics": {"method": "BDF", "rtol": 1e-6, "atol": 1e-7},
    },
    "reference": {
        "geometry": {"n": 64},
        "numerics": {"quadrature": "tanh_sinh", "filter": True},
        "dynamics": {"method": "BDF", "rtol": 1e-9, "atol": 1e-10},
    },
}


def apply_preset(data: Any) -> Any:
    """Fill the preset's values into a raw config mapping where the user gave none."""
    if not isinstance(data, dict):
        return data
    numerics = data.get("numerics")
    name = numerics.get("preset", "default") if isinstance(numerics, dict) else "default"
    preset = PRESETS.get(name) if isinstance(name, str) else None
    if preset is None:  # the schema reports the bad name or type
        return data
    out = dict(data)
    for section, values in preset.items():
        given = out.get(section, {})
        if not isinstance(given, dict):
            continue
        out[section] = {**values, **given}
    return out
