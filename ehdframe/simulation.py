"""A simulation assembled from a validated config: the right-hand side of one scene.

The discretisation (``numerics.discretisation``) owns the state layout, the geometry of the
surface, the quadrature, the node-velocity filter and the boundary operators; this module only
composes the components.  One right-hand-side evaluation: geometry -> boundary operators
(cached per shape) -> electric fields and Maxwell traction -> interface traction -> prepared
Stokes solver -> node velocity (filtered once) / t_H.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ehdframe.numerics.geometry import Geometry


@dataclass
class Evaluation:
    """Everything computed in one right-hand-side evaluation."""

    geometry: Geometry
    rate: np.ndarray
    fields: dict


class Simulation:
    """Right-hand side and diagnostics of one scene; ``components`` from config.resolve."""

    def __init__(self, cfg, components):
        self.cfg, self.components = cfg, components
        c = components
        self.discretisation = disc = c.discretisation
        disc.bind(len(c.electrostatics.state_names))
        self.n_states = disc.n_electric
        self.initial = disc.initial_surface(cfg.geometry.initial, cfg.geometry.aspect,
                                            cfg.geometry.reduced_volume)
        self.t_h = cfg.fluid.t_h
        self.frozen = cfg.dynamics.frozen_shape
        self.reference = self.initial  # stress-free shape of a membrane
        if cfg.geometry.reference == "sphere":  # pre-stretched initial shape
            radius = (3.0 * self.initial.volume / (4.0 * np.pi)) ** (1.0 / 3.0)
            unit = disc.initial_surface()
            self.reference = disc.surface(radius * unit.y, radius * unit.r)
        c.scene.discretisation = disc
        c.scene.bind(c.membrane, c.bending, self.reference)
        c.flow.bind_imposed(c.imposed)
        #: E(t)/E_0 of the applied field (None: the steady field E_0)
        self.waveform = getattr(c, "waveform", None)
        #: a moving shape in a field whose flow reads the single layer asks every shape for the
        #: Laplace layers and the Stokeslet: they are assembled together
        self._layers_together = (not self.frozen and c.electrostatics.needs_field_solve
                                 and c.flow.uses_single_layer)

    def field_amplitude(self, t: float | None) -> float:
        """E(t)/E_0 at time t (1 when t is None: the steady field E_0)."""
        return 1.0 if t is None or self.waveform is None else self.waveform.amplitude(t)

    def _set_field(self, t: float | None) -> None:
        """Give the electrostatics model E(t)/E_0 and dE/dt / E_0 at time t."""
        model = self.components.electrostatics
        model.field_amplitude = self.field_amplitude(t)
        model.field_rate = 0.0 if t is None or self.waveform is None else self.waveform.rate(t)

    #: nodal fields of every snapshot, whatever the components
    CORE_FIELDS = {"y": "axial node coordinate, a", "r": "radial node coordinate, a",
                   "u_n": "normal fluid velocity at the interface, a / t_e",
                   "u_t": "tangential fluid velocity at the interface, a / t_e"}

    def snapshot_fields(self) -> dict[str, str]:
        """Every nodal field a snapshot of this simulation holds: name -> meaning and scale,
        as declared by the simulation and its components."""
        c = self.components
        out = dict(self.CORE_FIELDS) | type(c.electrostatics).result_fields
        for part in (c.electrostatics, c.scene, c.membrane, c.bending, c.flow,
                     c.discretisation):
            if part is not None:
                out |= type(part).snapshot_fields
        return out

    # -- the discretisation's layout, under the names used by scripts and tests ---------------
    @property
    def spectral(self):
        """The meridian representation of a nodal discretisation."""
        return self.discretisation.meridian

    @property
    def quadrature(self):
        return getattr(self.discretisation, "quadrature", None)

    @property
    def filtered(self) -> bool:
        return bool(getattr(self.discretisation, "filtered", False))

    def initial_state(self) -> np.ndarray:
        g = self.initial
        return self.discretisation.pack(g, self.components.electrostatics.initial_state(g))

    def pack(self, y, r, electric) -> np.ndarray:
        disc = self.discretisation
        return disc.pack(disc.surface(y, r), electric)

    def unpack(self, state: np.ndarray) -> tuple[Geometry, np.ndarray]:
        return self.discretisation.unpack(state)

    # -- right-hand side ------------------------------------------------------------------------
    def evaluate(self, state: np.ndarray, need_velocity: bool | None = None,
                 filtered: bool | None = None, t: float | None = None) -> Evaluation:
        """Rate of change of the state and the surface fields (snapshot contents) at time t
        (the field's waveform; None: the steady field E_0); ``filtered=False`` leaves out the
        spectral filter of the node velocity."""
        c = self.components
        self._set_field(t)
        geometry, electric = self.unpack(state)
        operators = self._operators(geometry)
        zero = np.zeros(geometry.n + 1)
        es = c.electrostatics.evaluate(geometry, operators, electric)
        fields = {"phi_m": es.phi_m, "e_n_in": es.e_n_in, "e_n_out": es.e_n_out,
                  "e_t_in": es.e_t_in, "e_t_out": es.e_t_out, "tau_n": es.tau_n,
                  "tau_t": es.tau_t, **es.extra}
        move = not self.frozen if need_velocity is None else need_velocity
        apply_filter = self.filtered if filtered is None else filtered
        shape_rate = np.zeros(self.discretisation.shape_size)
        u_n = u_t = zero
        electric_rate = es.dstate_dt
        if move:
            f_n, f_t, extra = c.scene.interface_traction(geometry)
            fields.update(extra)
            u_y, u_r, extra = c.scene.interface_velocity(geometry, operators, c.flow,
                                                          f_n + es.tau_n, f_t + es.tau_t)
            fields.update(extra)
            u_n = u_y * geometry.n_y + u_r * geometry.n_r
            u_t = u_y * geometry.t_y + u_r * geometry.t_r
            if not self.frozen:
                shape_rate, electric_rate = self._moving_rate(geometry, electric, es, u_y, u_r,
                                                              apply_filter)
        fields.update(u_n=u_n / self.t_h, u_t=u_t / self.t_h, r=geometry.r, y=geometry.y)
        rate = np.concatenate([shape_rate, electric_rate.ravel()])
        return Evaluation(geometry, rate, fields)

    def surface_traction(self, state: np.ndarray):
        """(geometry, prepared flow solver, f_n, f_t): the total traction on the fluids of a
        state (interface, field and constraint), whose flow is the interface's flow;
        ``prepared.field_velocity(y, r, f_n, f_t) / t_H`` is its velocity off the interface in
        the time units of the snapshots."""
        c = self.components
        geometry, electric = self.unpack(state)
        operators = self._operators(geometry)
        es = c.electrostatics.evaluate(geometry, operators, electric)
        f_n, f_t, _ = c.scene.interface_traction(geometry)
        f_n, f_t = f_n + es.tau_n, f_t + es.tau_t
        k_n, k_t = c.scene.constraint_traction(geometry, operators, c.flow, f_n, f_t)
        return geometry, c.flow.prepared(geometry, operators), f_n + k_n, f_t + k_t

    @property
    def corrects_volume(self) -> bool:
        """Whether the node velocity carries the discretisation's volume correction (sliding
        nodes, a filter, a moving shape): the flow's own flux is then watched separately."""
        c = self.components
        return (not self.frozen and not c.scene.filters_velocity
                and not c.scene.material_nodes and self.filtered)

    def volume_flux(self, state: np.ndarray, t: float | None = None) -> float:
        """Int u . n dS / V of the fluid velocity at the interface (time units): zero for the
        exact flow, its quadrature error for the discrete one (one right-hand side)."""
        ev = self.evaluate(state, t=t)
        return ev.geometry.integrate(ev.fields["u_n"]) / ev.geometry.volume

    def rhs(self, t: float, state: np.ndarray) -> np.ndarray:
        return self.evaluate(state, t=t).rate

    def _operators(self, geometry: Geometry):
        """Boundary operators of the shape (the discretisation's, cached per shape), told to
        assemble the Laplace layers with the Stokeslet where every shape needs both; a frozen
        shape keeps one set for the whole run (its matrices and factorisations are then
        computed once)."""
        if not self.frozen:
            operators = self.discretisation.operators(geometry)
            if self._layers_together and hasattr(operators, "expect_stokes"):
                operators.expect_stokes()  # both on every shape: one assembly
            return operators
        if getattr(self, "_frozen_operators", None) is None:
            self._frozen_operators = self.discretisation.operators(geometry)
        return self._frozen_operators

    # -- approximate Jacobian for implicit integrators -----------------------------------------
    def _moving_rate(self, geometry, electric, es, u_y, u_r, apply_filter: bool):
        """(shape rate, electric rate) of a moving shape whose interface velocity is (u_y, u_r):
        the node velocity (volume correction, filter) and the electric state's transport by the
        membrane's motion relative to the nodes (the electrostatics model's ``transport``)."""
        c = self.components
        v_y, v_r = self.discretisation.node_velocity(c.scene, geometry, u_y, u_r, apply_filter)
        shape_rate = self.discretisation.shape_rate(v_y, v_r) / self.t_h
        v_t = (v_y * geometry.t_y + v_r * geometry.t_r) / self.t_h
        if c.scene.material_nodes:
            # the nodes *are* the membrane's material points (capsules): the membrane moves
            # with the node velocity, filter included, so nothing is relabelled
            m_n, m_t = (v_y * geometry.n_y + v_r * geometry.n_r) / self.t_h, v_t
        else:
            m_n = (u_y * geometry.n_y + u_r * geometry.n_r) / self.t_h
            m_t = (u_y * geometry.t_y + u_r * geometry.t_r) / self.t_h
        electric_rate = es.dstate_dt
        extra_rate = c.electrostatics.transport(geometry, electric, m_n, m_t, v_t)
        if extra_rate is not None:
            electric_rate = electric_rate + extra_rate
        return shape_rate, electric_rate

    def _frozen_flow_rate(self, geometry, operators, electric, es, traction=None) -> np.ndarray:
        """The right-hand side with the Stokes operators ``operators`` (of another shape) and the
        electric solution ``es``; ``traction``: the scene's (f_n, f_t) of ``geometry`` when
        already known."""
        c = self.components
        f_n, f_t = traction if traction is not None else c.scene.interface_traction(geometry)[:2]
        u_y, u_r, _ = c.scene.interface_velocity(geometry, operators, c.flow, f_n + es.tau_n,
                                                 f_t + es.tau_t)
        shape_rate, electric_rate = self._moving_rate(geometry, electric, es, u_y, u_r,
                                                      self.filtered)
        return np.concatenate([shape_rate, electric_rate.ravel()])

    def jacobian(self, t: float, state: np.ndarray) -> np.ndarray:
        """The Jacobian of the right-hand side for Newton's iterations
        (:func:`ehdframe.jacobian.frozen_flow_jacobian`), its shape columns re-solving the
        electric problem and moving the flow's operators as ``numerics.jacobian_shape_electric``
        and ``numerics.jacobian_shape_flow`` say."""
        from ehdframe.jacobian import frozen_flow_jacobian

        numerics, c = self.cfg.numerics, self.components
        small = self.cfg.geometry.n <= numerics.jacobian_resolve_max_n
        electric, flow = numerics.jacobian_shape_electric, numerics.jacobian_shape_flow
        # a new shape's flow pays off only where it is an assembly (a vesicle's tension system,
        # or the double layer, costs more per column than the Newton iterations it saves)
        cheap_flow = c.flow.prepares_by_assembly and not c.scene.has_constraint
        return frozen_flow_jacobian(
            self, t, state,
            resolve_electric=electric == "resolve" or (electric == "auto" and small),
            resolve_flow=flow == "resolve" or (flow == "auto" and small and cheap_flow),
            mirror=self.state_mirror)

    @cached_property
    def state_mirror(self):
        """The reflection of the state in the interface's equatorial plane
        (:class:`~ehdframe.numerics.mirror.StateMirror`) for the Jacobian, or None: with
        ``numerics.jacobian_mirror: false``, or when the discretisation or the electrostatics
        model does not define it."""
        if not self.cfg.numerics.jacobian_mirror:
            return None
        model = self.components.electrostatics
        signs = [model.mirror_signs.get(name) for name in model.state_names]
        if None in signs:
            return None
        return self.discretisation.mirror(tuple(signs))


def run_simulation(cfg, components, resolved: dict, outdir, quiet: bool = False,
                   resume: bool = False) -> dict:
    """Run a config to t_end (or steady state / failure) writing the run directory; with
    ``resume`` continue from the run directory's checkpoint."""
    if getattr(cfg, "surfaces", None):  # several interfaces: ehdframe.multisurface
        from ehdframe.multisurface.output import run_multi_simulation

        return run_multi_simulation(cfg, resolved, outdir, quiet=quiet, resume=resume)
    from ehdframe.runner import Runner

    return Runner(Simulation(cfg, components), cfg, resolved, outdir, quiet=quiet,
                  resume=resume).run()
