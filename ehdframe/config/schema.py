"""Pydantic schema of a run configuration (the YAML file of ``ehdframe run``).

Every model forbids unknown keys and is strict (no silent string-to-number coercion); every
float is finite.  Each field's ``description`` ends with ``Allowed: ...``, also stored as
``json_schema_extra["allowed"]`` for error messages and the generated ``docs/config.md``.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import (BaseModel, ConfigDict, Field, PrivateAttr, ValidationInfo,
                      field_validator, model_validator)

from ehdframe.config.presets import apply_preset
from ehdframe.config.units import UnitsConfig, apply_units

#: A finite float (NaN and +-inf rejected).
Finite = Annotated[float, Field(allow_inf_nan=False)]
PositiveFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegativeFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
ParamsDict = dict[str, Any]


def spec(default: Any, text: str, allowed: str, **constraints: Any) -> Any:
    """``Field`` whose description states meaning/units and the allowed range."""
    kw = {"default_factory": default} if callable(default) else {"default": default}
    return Field(**kw, description=f"{text} Allowed: {allowed}.",
                 json_schema_extra={"allowed": allowed}, **constraints)


class Section(BaseModel):
    """Base of every config block: unknown keys rejected, strict types."""

    model_config = ConfigDict(extra="forbid", strict=True, validate_default=True)


class GeometryConfig(Section):
    """Discretisation and initial shape of the interface."""

    n: int = spec(32, "Number of meridian intervals from pole to pole (nodes = n + 1); "
                  "dimensionless.", "integer, 4 <= n <= 1024", ge=4, le=1024)
    initial: Literal["sphere", "spheroid"] = spec(
        "sphere", "Initial shape (unit equivalent-volume radius).", "sphere, spheroid")
    aspect: PositiveFloat = spec(
        1.0, "Spheroid aspect ratio: axis along y (the field direction) over the equatorial "
        "diameter; dimensionless; only meaningful with initial: spheroid.",
        "aspect > 0; must be 1 with initial: sphere")

    @field_validator("aspect")
    @classmethod
    def _aspect_needs_spheroid(cls, v: float, info: ValidationInfo) -> float:
        if v != 1.0 and info.data.get("initial", "sphere") == "sphere":
            raise ValueError("aspect != 1 requires initial: spheroid")
        return v

    reference: Literal["initial", "sphere"] = spec(
        "initial", "Stress-free reference shape of a capsule membrane: the initial shape, or the "
        "sphere of the same volume (the initial shape is then pre-stretched and relaxes back; "
        "material point j sits at polar angle pi j / n on the reference sphere).",
        "initial, sphere")
    reduced_volume: float = spec(
        1.0, "Reduced volume v = 3 V / (4 pi R_A^3), R_A the area-equivalent radius: the "
        "initial shape is the prolate spheroid of this v (its aspect found by root-finding; "
        "lengths still scaled by the volume-equivalent radius, so the area is "
        "4 pi v^(-2/3)); dimensionless; only with initial: spheroid, instead of aspect.",
        "0.5 < reduced_volume <= 1; != 1 requires initial: spheroid and aspect: 1", gt=0.5,
        le=1.0, allow_inf_nan=False)

    @field_validator("reduced_volume")
    @classmethod
    def _reduced_volume_needs_spheroid(cls, v: float, info: ValidationInfo) -> float:
        if v != 1.0 and info.data.get("initial", "sphere") == "sphere":
            raise ValueError("reduced_volume != 1 requires initial: spheroid")
        if v != 1.0 and info.data.get("aspect", 1.0) != 1.0:
            raise ValueError("give either aspect or reduced_volume, not both")
        return v


class FluidConfig(Section):
    """Properties of the two fluids."""

    viscosity_ratio: NonNegativeFloat = spec(
        1.0, "Inner/outer viscosity ratio; dimensionless.", "0 <= viscosity_ratio <= 1e4",
        le=1e4)
    t_h: PositiveFloat = spec(1.0, "Hydrodynamic time over the charge relaxation time; "
                              "dimensionless.", "t_h > 0")


class FieldConfig(Section):
    """Applied electric field and electrical properties (``field.model`` selects the model)."""

    model: str = spec("none", "Name of a registered electrostatics model (e.g. none, "
                      "perfect_dielectric, leaky_dielectric).", "a registered name")
    ca: NonNegativeFloat = spec(0.25, "Electric capillary number; dimensionless.", "ca >= 0")
    sigma_r: PositiveFloat = spec(1.0, "Inner/outer conductivity ratio; dimensionless.",
                                  "sigma_r > 0")
    eps_r: PositiveFloat = spec(1.0, "Inner/outer permittivity ratio; dimensionless.",
                                "eps_r > 0")
    c_m: PositiveFloat = spec(50.0, "Membrane capacitance a C_m / (eps_e eps_0); "
                              "dimensionless.", "c_m > 0")
    g_m: NonNegativeFloat = spec(0.0, "Membrane conductance a G_m / sigma_e; dimensionless.",
                                 "g_m >= 0")
    params: ParamsDict = spec(dict, "Extra parameters of the selected model, validated by its "
                              "Params (see `ehdframe plugins`).", "keys of the model's Params")
    waveform: ParamsDict = spec(lambda: {"kind": "dc"}, "Time dependence of the applied field "
                                "E(t)/E_0: {kind: <registered waveform>, <its params>} (dc, ac, "
                                "pulse, pulse_train, table; times in t_e, or s and Hz with a "
                                "units block).", "kind: a registered waveform; its Params' keys")

    @field_validator("waveform")
    @classmethod
    def _waveform_kind(cls, v: dict) -> dict:
        kind = v.get("kind", "dc")
        if not isinstance(kind, str):
            raise ValueError("waveform.kind must be the name of a registered waveform")
        return {"kind": kind, **{k: x for k, x in v.items() if k != "kind"}}


class MembraneConfig(Section):
    """Elastic membrane of a capsule (``membrane.law`` selects the constitutive law)."""

    law: str = spec("skalak", "Name of a registered membrane law.", "a registered name")
    params: ParamsDict = spec(dict, "Parameters of the law, validated by its Params.",
                              "keys of the law's Params")


class BendingConfig(Section):
    """Bending resistance of the interface."""

    model: str = spec("none", "Name of a registered bending model.", "a registered name")
    kappa_b: NonNegativeFloat = spec(0.0, "Bending modulus in units of the scene's stress "
                                     "scale times a^2; dimensionless.", "kappa_b >= 0")


class FlowConfig(Section):
    """Stokes flow solver."""

    solver: str = spec("stokes", "Name of a registered flow solver.", "a registered name")
    imposed: str = spec(
        "none", "Name of a registered imposed far-field flow: none, extensional "
        "(u = G (y e_y - (r/2) e_r)), compressional (its reverse), uniform (u = U e_y).",
        "a registered name (ehdframe plugins: imposed_flow)")
    ca: NonNegativeFloat = spec(
        0.0, "Flow capillary number mu G a / gamma (drops; mu G a / E_s for capsules) of the "
        "imposed flow (uniform: mu U / gamma); dimensionless.", "ca >= 0")
    imposed_params: ParamsDict = spec(dict, "Parameters of the imposed flow beyond ca, "
                                      "validated by its Params.", "keys of the flow's Params")
    params: ParamsDict = spec(dict, "Parameters of the solver, validated by its Params.",
                              "keys of the solver's Params")


class GuardsConfig(Section):
    """Thresholds of the guards that end a run as breakup or failed (ehdframe.timeloop.guards)."""

    metric_ratio: PositiveFloat = spec(
        0.02, "Breakup when the smallest meridian metric x'(alpha) falls below this fraction of "
        "the mean (nodes collapsed); dimensionless.", "0 < metric_ratio < 1", lt=1)
    neck_radius: PositiveFloat = spec(
        0.02, "Breakup when an interior neck radius falls below this; units of the radius.",
        "neck_radius > 0")
    volume_drift: PositiveFloat = spec(
        0.01, "Failed when the relative volume change V/V(0) - 1 exceeds this in magnitude "
        "(the shape is no longer resolved), and (guard flux: drops with the filter, whose "
        "nodes conserve the volume) when the flow's accumulated volume flux error does; "
        "dimensionless.", "volume_drift > 0")
    speed: PositiveFloat = spec(
        1e3, "Breakup when the largest node speed times t_H exceeds this (runaway "
        "interface); dimensionless.", "speed > 0")
    stall_steps: int = spec(
        500, "Stall detector window: breakup when the last stall_steps accepted steps "
        "advanced less than stall_fraction * t_H (collapsed time step).", "stall_steps >= 1",
        ge=1)
    stall_fraction: PositiveFloat = spec(
        1e-3, "Stall detector: the advance, in units of t_H, below which stall_steps steps "
        "count as a collapsed time step.", "stall_fraction > 0")
    contact_gap: PositiveFloat = spec(
        0.02, "Scenes of several surfaces (surfaces): status contact when the gap between two "
        "interfaces falls below this; units of the first surface's radius.",
        "contact_gap > 0")


class DynamicsConfig(Section):
    """Time integration."""

    t_end: float | str = spec(
        10.0, "Final time, in units of the outer charge relaxation time t_e = eps_e eps0 / "
        "sigma_e (the kinematics are dx/dt = u / t_H); or 'steady': run until the state stops "
        "changing (dynamics.steady_criterion) or dynamics.t_max.", "t_end > 0 or 'steady'")
    t_max: PositiveFloat = spec(1e5, "Time limit of a t_end: steady run; time units.",
                                "t_max > 0")

    @field_validator("t_end", mode="before")
    @classmethod
    def _t_end_number_or_steady(cls, v: Any) -> Any:
        if v == "steady":
            return v
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ValueError("must be a number > 0 or 'steady'")
        if not math.isfinite(v):
            raise ValueError("not a finite number")
        if v <= 0:
            raise ValueError("must be > 0 (or 'steady')")
        return float(v)
    method: Literal["RK23", "RK45", "DOP853", "BDF", "Radau", "LSODA", "Euler"] = spec(
        "BDF", "Time integrator: scipy.integrate's explicit RK23/RK45/DOP853, implicit BDF/"
        "Radau/LSODA with a finite-difference Jacobian (stiff capsules, long runs), or "
        "fixed-step explicit Euler (the paper's method, dynamics.dt).",
        "RK23, RK45, DOP853, BDF, Radau, LSODA, Euler")
    frozen_shape: bool = spec(False, "Hold the shape fixed; only the electric state evolves.",
                              "true, false")
    rtol: PositiveFloat = spec(1e-6, "Relative local error tolerance of the adaptive "
                               "integrator; dimensionless.", "0 < rtol <= 0.1", le=0.1)
    atol: PositiveFloat = spec(1e-7, "Absolute local error tolerance of the adaptive "
                               "integrator, on the dimensionless state (node coordinates in "
                               "units of the radius, electric unknowns of order 1).",
                               "atol > 0")
    dt_max: PositiveFloat | None = spec(None, "Largest time step (time units); null: no limit.",
                                        "dt_max > 0 or null")
    dt: PositiveFloat = spec(0.01, "Fixed step of the explicit Euler method (method: Euler); "
                             "time units.", "dt > 0")
    max_steps: int = spec(200000, "Maximum number of accepted time steps.", "max_steps >= 1",
                          ge=1)
    steady_tol: NonNegativeFloat = spec(
        0.0, "Steady-state tolerance on the interface velocity (interpreted by the "
        "simulation): if > 0 the run stops with status steady once the shape stops changing; "
        "0 disables.", "steady_tol >= 0")
    steady_criterion: Literal["auto", "rate", "remaining"] = spec(
        "auto", "When a run is steady: rate (max |d state/dt| < steady_tol, 1e-7 if 0), "
        "remaining (the change still to come, estimated from the observed exponential decay "
        "of the state's changes, below steady_shape_tol for the node coordinates and "
        "steady_electric_tol for the electric unknowns; docs/outputs.md), or auto (rate when "
        "steady_tol > 0, else remaining for t_end: steady, else no steady stop).",
        "auto, rate, remaining")
    steady_shape_tol: PositiveFloat = spec(
        1e-5, "steady_criterion remaining: bound on the estimated remaining change of the "
        "node coordinates (max over nodes); units of the radius.", "steady_shape_tol > 0")
    steady_electric_tol: PositiveFloat = spec(
        1e-2, "steady_criterion remaining: bound on the estimated remaining change of the "
        "electric unknowns (transmembrane potential, free charge; max over nodes); units of "
        "E0 a (potentials) and eps_e eps0 E0 (charges).", "steady_electric_tol > 0")
    steady_sample_dt: PositiveFloat = spec(
        1.0, "steady_criterion remaining: first interval at which the state is sampled (it "
        "doubles while the changes decay slowly, and until it is at least the integrator's last "
        "step); time units.", "steady_sample_dt > 0")
    guards: GuardsConfig = spec(GuardsConfig, "Breakup and failure guards.", "a mapping")


class NumericsConfig(Section):
    """Discretisation knobs; ``preset`` fills the ones not given (ehdframe.config.presets)."""

    preset: Literal["default", "paper", "reference"] = spec(
        "default", "Numerical preset: paper (the seed's method, the baseline), default (fast "
        "and accurate), reference (converged).", "default, paper, reference")
    discretisation: str = spec(
        "spectral_meridian", "Name of a registered discretisation of the interface: it takes "
        "geometry.n and the quadrature and filter keys of this block.", "a registered name")
    quadrature: Literal["tanh_sinh", "gauss_panels"] = spec(
        "tanh_sinh", "Meridian quadrature: target-specific tanh-sinh (spectral), or 16-point "
        "Gauss–Legendre per element as in the paper.", "tanh_sinh, gauss_panels")
    quadrature_levels: int | None = spec(
        None, "tanh-sinh points per half-interval side; null: max(24, 2 n) up to n = 96, "
        "then 5 n / 4 (integer division).",
        "8 <= quadrature_levels <= 4096 or null", ge=8, le=4096)
    filter: bool = spec(True, "Exponential spectral filter (top modes) of the node velocity.",
                        "true, false")
    node_spacing: Literal["arc_length", "curvature"] = spec(
        "arc_length", "Where the sliding nodes of drops and vesicles settle along the meridian: "
        "equal arc length, or a node density per arc length proportional to 1 + "
        "curvature_weight * kappa with kappa = sqrt((K_s^2 + K_phi^2)/2) (more nodes at "
        "pointed tips and slender necks; the time integration and the steady solver share "
        "it).", "arc_length, curvature")
    curvature_weight: PositiveFloat = spec(
        3.0, "Weight of the curvature in the node density of node_spacing: curvature; units of "
        "the radius (kappa is in 1/radius).", "0 < curvature_weight <= 1000; only with "
        "node_spacing: curvature", le=1e3)
    preset_applied: dict[str, bool | int | Finite | str] | None = spec(
        None, "Record of what the preset set, dotted path -> value (written to config.yaml; "
        "a config that carries it is taken as resolved, see ehdframe.config.presets).",
        "a mapping of the preset's keys to its values, or null")
    jacobian: Literal["frozen", "finite_difference"] = spec(
        "frozen", "Jacobian for the implicit integrators: frozen Stokes operators with the "
        "electric problem re-solved on each perturbed shape (cheap, approximate) or full "
        "finite differences of the right-hand side (one evaluation per unknown).",
        "frozen, finite_difference")
    jacobian_refresh: Literal["newton_failure", "slow_convergence"] = spec(
        "newton_failure", "When dynamics.method: Radau recomputes the frozen Jacobian: only "
        "when Newton fails to converge (newton_failure: the Jacobian is kept across steps, "
        "scipy BDF's policy; a Jacobian costs about 2N right-hand sides), or also after every "
        "step whose Newton iteration converged slowly (slow_convergence: scipy Radau's own "
        "policy, more than 2 iterations at a rate above 1e-3).  BDF and LSODA keep their own "
        "policies.", "newton_failure, slow_convergence")
    jacobian_shape_electric: Literal["auto", "resolve", "hold"] = spec(
        "auto", "Shape columns of the frozen Jacobian: re-solve the electric problem on each "
        "perturbed shape (resolve: one Laplace assembly per column, O(N^3) per Jacobian, fewer "
        "Newton failures and Jacobians), or hold the electric solution and its traction "
        "(hold: O(N^2) per Jacobian); auto: resolve up to n = "
        "jacobian_resolve_max_n, hold above.", "auto, resolve, hold")
    jacobian_shape_flow: Literal["auto", "resolve", "hold"] = spec(
        "auto", "Shape columns of the frozen Jacobian: the flow with each perturbed shape's "
        "Stokes operators (resolve: one Stokeslet assembly per column on the ring pairs the "
        "electric re-solve shares, fewer Newton iterations and Jacobians, most at tight "
        "tolerances), or with the current shape's (hold: the frozen-flow Jacobian); auto: "
        "resolve up to n = jacobian_resolve_max_n when the flow solver prepares a new shape by "
        "assembly alone (the Stokes solver at viscosity ratio 1) and the scene has no "
        "constraint (a vesicle's tension system or the double layer costs more per column "
        "than the Newton iterations it saves), hold otherwise.", "auto, resolve, hold")
    jacobian_resolve_max_n: int = spec(
        48, "Largest geometry.n at which jacobian_shape_electric: auto and "
        "jacobian_shape_flow: auto re-solve the electric problem and the flow in the "
        "Jacobian's shape columns.", "1 <= jacobian_resolve_max_n <= 4096",
        ge=1, le=4096)
    jacobian_mirror: bool = spec(
        True, "Frozen Jacobian at a state symmetric about the interface's equatorial plane: "
        "compute the columns of one half of the nodes and mirror them onto the other half "
        "(true: when the discretisation and the electrostatics model define the reflection, "
        "the state is symmetric to 1e-7 and the right-hand side is symmetric there; about "
        "half the columns' cost), or compute every column (false).", "true, false")


class OutputConfig(Section):
    """Where and how often results are written."""

    dir: str = spec("run", "Run directory, relative to the working directory (overridden by "
                    "`ehdframe run -o`).", "a non-empty path without NUL characters")

    @field_validator("dir")
    @classmethod
    def _dir_is_a_path(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("an empty path (the run would write into the working directory)")
        if "\0" in v:
            raise ValueError("a path cannot hold a NUL character")
        return v

    every: PositiveFloat = spec(1.0, "Snapshot interval, in time units.", "every > 0")


class WrittenBy(Section):
    """Provenance of a config written by a run (``config.yaml``)."""

    version: str = spec("", "ehdframe version (ehdframe.__version__).", "a string")
    git_commit: str | None = spec(None, "Commit of the source checkout, null when unknown.",
                                  "a string or null")


class SurfaceConfig(Section):
    """One interface of a multi-surface scene (an item of the top-level ``surfaces``); its
    blocks override the top-level ones for this surface (ehdframe.multisurface.config)."""

    scene: str = spec("drop", "Scene of this surface.", "drop, capsule")
    geometry: ParamsDict = spec(dict, "This surface's geometry keys: the top-level ones plus "
                                "center_y (centroid on the axis) and radius (equivalent-volume "
                                "radius in units of the first surface's).", "geometry keys, "
                                "center_y, radius > 0")
    fluid: ParamsDict = spec(dict, "This surface's inner fluid: viscosity_ratio.",
                             "viscosity_ratio")
    field: ParamsDict = spec(dict, "This surface's material keys (its inside fluid and "
                             "membrane relative to the suspending fluid).",
                             "sigma_r, eps_r, c_m, g_m")
    membrane: ParamsDict = spec(dict, "This surface's membrane block.", "membrane keys")
    bending: ParamsDict = spec(dict, "This surface's bending block.", "bending keys")


class RunConfig(Section):
    """A complete run configuration."""

    scene: str = Field(description="Name of a registered scene (drop, capsule, vesicle). "
                       "Allowed: a registered name; required.",
                       json_schema_extra={"allowed": "a registered name; required"})
    geometry: GeometryConfig = spec(GeometryConfig, "Discretisation and initial shape.",
                                    "a mapping")
    fluid: FluidConfig = spec(FluidConfig, "Fluid properties.", "a mapping")
    field: FieldConfig = spec(FieldConfig, "Electric field and electrostatics model.",
                              "a mapping")
    membrane: MembraneConfig = spec(MembraneConfig, "Capsule membrane law.", "a mapping")
    bending: BendingConfig = spec(BendingConfig, "Bending model.", "a mapping")
    flow: FlowConfig = spec(FlowConfig, "Flow solver.", "a mapping")
    dynamics: DynamicsConfig = spec(DynamicsConfig, "Time integration.", "a mapping")
    numerics: NumericsConfig = spec(NumericsConfig, "Discretisation and presets.", "a mapping")
    output: OutputConfig = spec(OutputConfig, "Outputs.", "a mapping")
    surfaces: list[SurfaceConfig] | None = spec(
        None, "Several interfaces in one scene (coaxial drops or capsules, compound drops); "
        "the top-level blocks give the defaults and the shared field.model, field.ca, flow, "
        "dynamics, output.", "a list of surface mappings, or null")

    written_by: WrittenBy | None = Field(
        None, description="The ehdframe that wrote this config (recorded in a run's "
        "config.yaml; ignored by the physics): loading it with another version or commit "
        "logs a warning that the code differs. Allowed: a mapping or null.")

    units: UnitsConfig | None = Field(
        None, description="Optional SI inputs from which field.ca, field.sigma_r, field.eps_r, "
        "fluid.viscosity_ratio, fluid.t_h (and field.c_m, field.g_m, bending.kappa_b when "
        "given) are computed (ehdframe.config.units); those keys must then not be set. "
        "Allowed: a mapping or null.")

    #: block -> the keys the input mapping set in it (before presets and units filled any)
    _given: dict[str, frozenset] = PrivateAttr(default_factory=dict)
    #: dotted paths given as overrides (``--set``, sweep points): ``context["overrides"]``
    _overrides: tuple[str, ...] = PrivateAttr(default=())

    @model_validator(mode="wrap")
    @classmethod
    def _fill_preset(cls, data: Any, handler: Any, info: ValidationInfo) -> Any:
        if not isinstance(data, dict):
            return handler(data)
        overrides = tuple((info.context or {}).get("overrides", ()))
        given = {k: frozenset(v) for k, v in data.items() if isinstance(v, dict)}
        cfg = handler(apply_units(apply_preset(data, overrides)))
        cfg._given, cfg._overrides = given, overrides
        return cfg
