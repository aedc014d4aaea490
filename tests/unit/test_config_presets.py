"""Presets that override or report the conflict, recorded in the resolved config (unit tests)."""

from pathlib import Path

import pytest
import yaml

from ehdframe.config import ConfigError, load_config, resolve, validate_config

CANONICAL = Path(__file__).resolve().parents[2] / "configs/paper/canonical_skalak_sr0.1.yaml"
REFERENCE = {"geometry.n": 64, "numerics.quadrature": "tanh_sinh", "numerics.filter": True,
             "dynamics.method": "BDF", "dynamics.rtol": 1e-9, "dynamics.atol": 1e-10}


def round_trip(cfg):
    """The resolved config, and that it loads back to the same resolved config."""
    _, resolved = resolve(cfg)
    again = validate_config(yaml.safe_load(yaml.safe_dump(resolved, sort_keys=False)))
    assert resolve(again)[1] == resolved
    return resolved


def test_preset_named_with_set_overrides_the_file():
    cfg = load_config(CANONICAL, ["numerics.preset=reference"])
    assert cfg.geometry.n == 64 and cfg.dynamics.rtol == 1e-9 and cfg.dynamics.atol == 1e-10
    assert cfg.numerics.preset_applied == REFERENCE
    assert round_trip(cfg)["numerics"]["preset_applied"] == REFERENCE


def test_set_key_wins_over_the_preset():
    cfg = load_config(CANONICAL, ["numerics.preset=reference", "geometry.n=48"])
    assert cfg.geometry.n == 48 and cfg.dynamics.rtol == 1e-9
    assert "geometry.n" not in cfg.numerics.preset_applied
    round_trip(cfg)


def test_preset_in_the_file_contradicted_by_the_file_is_an_error(tmp_path):
    path = tmp_path / "run.yaml"
    path.write_text(CANONICAL.read_text() + "numerics: {preset: reference}\n")
    with pytest.raises(ConfigError) as info:
        load_config(path)
    lines = str(info.value).splitlines()
    assert [line.split(":")[0] for line in lines] == ["geometry.n", "dynamics.rtol",
                                                      "dynamics.atol"]
    assert lines[0] == ("geometry.n: 18 — numerics.preset 'reference' sets 64; allowed: "
                        "remove geometry.n (or give it with --set, which overrides the preset), "
                        "or remove numerics.preset")
    cfg = load_config(path, ["geometry.n=32", "dynamics.rtol=1e-6", "dynamics.atol=1e-7"])
    assert cfg.geometry.n == 32 and cfg.numerics.preset_applied == {
        "numerics.quadrature": "tanh_sinh", "numerics.filter": True, "dynamics.method": "BDF"}


def test_preset_in_the_file_with_agreeing_keys(tmp_path):
    path = tmp_path / "run.yaml"
    path.write_text("scene: drop\ngeometry: {n: 64}\nnumerics: {preset: reference}\n")
    assert load_config(path).numerics.preset_applied == REFERENCE


def test_without_a_preset_explicit_keys_win_silently():
    cfg = validate_config({"scene": "drop", "geometry": {"n": 48}})
    assert cfg.geometry.n == 48 and cfg.numerics.preset == "default"
    assert "geometry.n" not in cfg.numerics.preset_applied
    assert cfg.numerics.preset_applied["dynamics.rtol"] == 1e-6
    round_trip(cfg)


def test_edited_record_is_reported():
    cfg = load_config(CANONICAL, ["numerics.preset=reference"])
    resolved = resolve(cfg)[1]
    resolved["geometry"]["n"] = 48
    with pytest.raises(ConfigError, match=r"^geometry.n: 48 — numerics.preset 'reference' "
                                          r"sets 64 \(numerics.preset_applied records it\)"):
        validate_config(resolved)
    resolved["geometry"]["n"] = 64
    resolved["numerics"]["preset"] = "default"
    with pytest.raises(ConfigError, match=r"numerics.preset_applied.geometry.n: 64 — not what "
                                          r"numerics.preset 'default' sets"):
        validate_config(resolved)


def test_sweep_points_win_over_the_base_preset(tmp_path):
    from ehdframe.sweep.spec import build_sweep

    base = {"scene": "drop", "numerics": {"preset": "reference"}}
    sweep = build_sweep({"base": base, "grid": {"geometry.n": [16, 64]}}, tmp_path)
    assert [p.resolved["geometry"]["n"] for p in sweep.points] == [16, 64]
    for point in sweep.points:  # what a worker validates again, knowing nothing of the point
        assert validate_config(point.config).geometry.n == point.params["geometry.n"]


def test_units_config_round_trips(tmp_path):
    path = tmp_path / "run.yaml"
    path.write_text("scene: capsule\nfield: {model: capacitor}\nunits: {radius: 1.0e-6, "
                    "viscosity_out: 1.0e-3, conductivity_in: 0.1, conductivity_out: 1.0, "
                    "permittivity_in: 80, permittivity_out: 80, field_strength: 1.0e5, "
                    "surface_modulus: 1.0e-4}\n")
    round_trip(load_config(path))
