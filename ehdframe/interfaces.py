"""Abstract base classes of the pluggable parts.

Every pluggable part is a small class with a unique ``name``, a pydantic ``Params`` model
(``extra="forbid"``, every field described) and one or two methods that implement an equation.
Arrays are nodal values on the meridian, ``N + 1`` nodes from the north pole (alpha = 0, +y) to
the south pole (alpha = pi), poles included.  Tractions are given by their normal and
tangential components ``(f_n, f_t)`` with ``n`` the outward normal and ``t`` the unit tangent in
the direction of increasing alpha (north to south).  Tractions are forces per area exerted *on
the fluids* by the interface or the field, scaled by the scene's stress scale.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from pydantic import BaseModel, ConfigDict

if TYPE_CHECKING:  # pragma: no cover
    from ehdframe.numerics.geometry import Geometry
    from ehdframe.numerics.mirror import StateMirror
    from ehdframe.numerics.operators import BoundaryOperators

    #: the boundary operators of one shape, as a discretisation provides them
    SurfaceOperators = BoundaryOperators


class Params(BaseModel):
    """Base of every plugin's parameter model: unknown keys are rejected, types are strict (no
    string-to-number or ``'yes'``-to-bool coercion; an integer is a valid float) and every
    float is finite.  Give each float field an upper bound too (``le=``)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    def unused_fields(self) -> dict[str, str]:
        """Fields that these values make irrelevant, mapped to why (e.g. a flow capillary
        number without an imposed flow): a config that sets one of them is rejected, and the
        resolved config leaves it out.  Default: none."""
        return {}


class Plugin(ABC):
    """Common part of every pluggable class: a name, a description and a Params model."""

    name: ClassVar[str]
    description: ClassVar[str] = ""
    Params: ClassVar[type[Params]] = Params
    #: nodal fields this component adds to every snapshot: name -> meaning and scaling
    snapshot_fields: ClassVar[dict[str, str]] = {}

    def __init__(self, params: Params | None = None):
        self.params = params if params is not None else self.Params()


@dataclass
class ElectricResult:
    """Surface electric state produced by an :class:`ElectrostaticsModel` (nodal arrays)."""

    phi_m: np.ndarray
    e_n_in: np.ndarray
    e_n_out: np.ndarray
    e_t_in: np.ndarray
    e_t_out: np.ndarray
    tau_n: np.ndarray
    tau_t: np.ndarray
    dstate_dt: np.ndarray  # shape (k, N + 1), k = len(model.state_names)
    extra: dict = field(default_factory=dict)


class ElectrostaticsModel(Plugin):
    """Electric field around the interface and the Maxwell traction it exerts.

    The model owns an electric state of ``k`` nodal fields (``state_names``), e.g. the
    transmembrane potential and the interfacial free charge, integrated in time with the shape.
    """

    #: names of the nodal state fields this model integrates in time
    state_names: ClassVar[tuple[str, ...]] = ()
    #: the fields of every :class:`ElectricResult` (a model adds its ``extra`` ones)
    result_fields: ClassVar[dict[str, str]] = {
        "phi_m": "transmembrane potential phi_in - phi_out (0 without a membrane), E_0 a",
        "e_n_in": "normal electric field inside, E_0", "e_n_out": "normal field outside, E_0",
        "e_t_in": "tangential electric field inside, E_0",
        "e_t_out": "tangential electric field outside, E_0",
        "tau_n": "normal Maxwell traction on the fluids, scene stress scale",
        "tau_t": "tangential Maxwell traction on the fluids, scene stress scale",
    }
    #: False for models that need no field solve at all (``none``)
    needs_field_solve: ClassVar[bool] = True
    #: the sign each state field takes under the reflection of the interface in its equatorial
    #: plane with the applied field reversed: -1 for fields odd in the field (potentials,
    #: charges), +1 for even ones (a pore density).  A model that leaves a state field out
    #: makes no claim, and the Jacobian then does not use the mirror (ehdframe.jacobian).
    mirror_signs: ClassVar[dict[str, int]] = {}
    #: E(t)/E_0 of the applied field at the current evaluation (the simulation sets it from
    #: the run's :class:`Waveform` before :meth:`evaluate`); the model applies the potential
    #: phi_inf = -E(t) y, so its fields scale with it and the Maxwell traction with E(t)^2
    field_amplitude: float = 1.0
    #: dE/dt / E_0 at the current evaluation (per t_e; 0 for a steady field): the applied
    #: field's displacement current, for models that keep the fluids' displacement currents
    field_rate: float = 0.0

    @abstractmethod
    def initial_state(self, geometry: Geometry) -> np.ndarray:
        """Electric state at t = 0, shape (k, N + 1)."""

    @abstractmethod
    def evaluate(self, geometry: Geometry, operators: SurfaceOperators,
                 state: np.ndarray) -> ElectricResult:
        """Fields, Maxwell traction and d(state)/dt at fixed shape."""

    def transport(self, geometry: Geometry, state: np.ndarray, u_n: np.ndarray,
                  u_t: np.ndarray, v_t: np.ndarray) -> np.ndarray | None:
        """Extra d(state)/dt from the motion of the interface (e.g. convection of surface
        charge), given the velocity (u_n, u_t) of the interface's material and the nodes'
        tangential velocity v_t, all in time units; None (the default) when the state does not
        move with the interface.  For scenes whose nodes are material points (capsules) the
        material velocity is the node velocity, so u_t = v_t there."""
        return None


class MembraneLaw(Plugin):
    """Hyperelastic in-plane law of a capsule membrane, stresses scaled by E_s (surface Young
    modulus at small strain).  ``ls``, ``lp`` are the meridional and azimuthal principal
    stretches."""

    @abstractmethod
    def energy(self, ls: np.ndarray, lp: np.ndarray) -> np.ndarray:
        """Strain energy per unit reference area, W(ls, lp), scaled by E_s."""

    @abstractmethod
    def tensions(self, ls: np.ndarray, lp: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Principal Cauchy tensions (force per deformed length) T_s = (1/lp) dW/dls and
        T_phi = (1/ls) dW/dlp, scaled by E_s."""


class BendingModel(Plugin):
    """Bending resistance of the interface."""

    #: False when the model does no work at all (``none``): the scene then skips it
    active: ClassVar[bool] = True

    @abstractmethod
    def traction(self, geometry: Geometry) -> tuple[np.ndarray, np.ndarray]:
        """Bending traction (f_n, f_t) on the fluids."""


class PreparedFlow(ABC):
    """A flow solver bound to one shape (see :meth:`FlowSolver.prepare`): everything that
    depends only on the shape (assembled matrices, factorisations) is computed once and reused
    by every solve on that shape (the right-hand side, Jacobian columns, a vesicle's tension
    modes)."""

    def __init__(self, geometry: Geometry):
        self.geometry = geometry

    @abstractmethod
    def velocity(self, f_n: np.ndarray, f_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Interfacial velocity (u_y, u_r) driven by the traction (f_n, f_t) on the fluids,
        in units of (stress scale) * a / mu, imposed flow included."""

    def field_velocity(self, y: np.ndarray, r: np.ndarray, f_n: np.ndarray,
                       f_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Velocity (u_y, u_r) at points (y, r) off the interface, same units."""
        raise NotImplementedError(f"{type(self).__name__} has no off-surface velocity")

    def velocity_matrix(self, f_n: np.ndarray, f_t: np.ndarray) -> np.ndarray:
        """The linear part of :meth:`velocity` for several tractions at once: columns of
        (f_n, f_t), shape (N+1, M), to columns [u_y; u_r] (2 (N+1), M) of velocity minus the
        velocity at zero traction (the imposed flow).  Default: one :meth:`velocity` per
        column; solvers override it with one matrix product."""
        zero = np.zeros(f_n.shape[0])
        base = np.concatenate(self.velocity(zero, zero))
        return np.column_stack([np.concatenate(self.velocity(f_n[:, k], f_t[:, k])) - base
                                for k in range(f_n.shape[1])])


class FlowSolver(Plugin):
    """Stokes flow driven by a traction jump on the interface."""

    #: the imposed far-field flow (``flow.imposed``), set by :meth:`bind_imposed`; None: none
    imposed: ImposedFlow | None = None
    #: prepared solvers kept by :meth:`prepared` (a right-hand side, or a Jacobian column,
    #: uses one shape at a time)
    PREPARED_CACHE: ClassVar[int] = 4
    #: whether :meth:`prepare` reads the operators' ``stokes_single``: a simulation in a field
    #: then has the shape's operators assemble it with the Laplace layers (one product)
    uses_single_layer: ClassVar[bool] = False

    def bind_imposed(self, imposed: ImposedFlow | None) -> None:
        """Add the imposed flow ``imposed`` (None or an inactive one: no imposed flow)."""
        self.imposed = imposed if imposed is not None and imposed.active else None

    def prepare(self, geometry: Geometry, operators: SurfaceOperators) -> PreparedFlow:
        """Bind the solver to a shape: assemble and factorise what depends on it only.
        Subclasses implement this (or, for a solver with nothing to reuse, only
        :meth:`velocity`, which the default then wraps)."""
        if type(self).velocity is FlowSolver.velocity:
            raise TypeError(f"flow solver {type(self).__name__} implements neither prepare() "
                            "nor velocity()")
        return _BoundVelocity(self, geometry, operators)

    def prepared(self, geometry: Geometry, operators: SurfaceOperators) -> PreparedFlow:
        """:meth:`prepare`, cached on this solver for the PREPARED_CACHE most recent (shape,
        operators) pairs.  Not on the operators: the prepared solver refers to them, and the
        reference cycle would be freed only by the garbage collector's rare full passes (the
        canonical run's peak memory grew by ~100 MB)."""
        cache = self.__dict__.setdefault("_prepared_flows", {})
        key = (id(geometry), id(operators))
        entry = cache.pop(key, None)
        if entry is None or entry[0] is not geometry or entry[1] is not operators:
            entry = (geometry, operators, self.prepare(geometry, operators))
        cache[key] = entry  # most recent last
        while len(cache) > self.PREPARED_CACHE:
            cache.pop(next(iter(cache)))
        return entry[2]

    @property
    def prepares_by_assembly(self) -> bool:
        """Whether :meth:`prepare` on a new shape only assembles operators from the ring pairs
        the shape's electric operators share (no system to factorise): the Jacobian then gives
        its shape columns their own flow (``numerics.jacobian_shape_flow: auto``).  Default
        False, the frozen flow."""
        return False

    def forget(self, geometry: Geometry, operators: SurfaceOperators) -> None:
        """Drop the prepared solver of (geometry, operators) from :meth:`prepared`'s cache: a
        shape used once (a Jacobian column's) would otherwise keep its operators alive."""
        self.__dict__.get("_prepared_flows", {}).pop((id(geometry), id(operators)), None)

    def velocity(self, geometry: Geometry, operators: SurfaceOperators,
                 f_n: np.ndarray, f_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Interfacial velocity (u_y, u_r) driven by (f_n, f_t): the prepared solver's."""
        return self.prepared(geometry, operators).velocity(f_n, f_t)


class _BoundVelocity(PreparedFlow):
    """A solver that only implements ``velocity(geometry, operators, f_n, f_t)``, bound."""

    def __init__(self, solver: FlowSolver, geometry: Geometry, operators: SurfaceOperators):
        super().__init__(geometry)
        self.solver, self.operators = solver, operators

    def velocity(self, f_n, f_t):
        return self.solver.velocity(self.geometry, self.operators, f_n, f_t)


class Discretisation(Plugin):
    """The surface representation: state layout, geometry, quadrature, velocity filter and a
    cache of boundary operators.

    Models and solvers see only what it returns: a geometry (nodal coordinates, normals,
    curvatures, surface integration, d/ds; :class:`~ehdframe.numerics.geometry.Geometry`) and
    the boundary operators of a shape (``laplace_single``, ``laplace_double``,
    ``stokes_single``, ``stokes_double``, ``transmission(a_in, a_out)``; the layout of
    :class:`~ehdframe.numerics.operators.BoundaryOperators`).  The state vector is
    ``[shape unknowns, electric state]``; :meth:`pack` / :meth:`unpack` and the slices are the
    only places that know its layout.
    """

    #: number of surface nodes that carry nodal fields
    n_nodes: int
    #: number of shape unknowns in the state vector
    shape_size: int

    def bind(self, n_electric: int) -> None:
        """Fix the number of electric nodal fields carried in the state."""
        self.n_electric = n_electric

    @property
    def state_size(self) -> int:
        return self.shape_size + self.n_electric * self.n_nodes

    @property
    def shape_slice(self) -> slice:
        return slice(0, self.shape_size)

    @property
    def electric_slice(self) -> slice:
        return slice(self.shape_size, self.state_size)

    @abstractmethod
    def surface(self, y: np.ndarray, r: np.ndarray) -> Geometry:
        """Geometry of the shape with nodal coordinates (y, r)."""

    @abstractmethod
    def initial_surface(self, kind: str = "sphere", aspect: float = 1.0,
                        reduced_volume: float = 1.0) -> Geometry:
        """Initial shape of unit equivalent-volume radius (sphere or spheroid)."""

    @abstractmethod
    def operators(self, geometry: Geometry) -> SurfaceOperators:
        """Boundary operators of a shape (built once per geometry object, then cached)."""

    @abstractmethod
    def pack(self, geometry: Geometry, electric: np.ndarray) -> np.ndarray:
        """State vector of a shape and its electric state (shape (k, n_nodes))."""

    @abstractmethod
    def unpack(self, state: np.ndarray) -> tuple[Geometry, np.ndarray]:
        """(geometry, electric state (k, n_nodes)) of a state vector."""

    @abstractmethod
    def shape_rate(self, v_y: np.ndarray, v_r: np.ndarray) -> np.ndarray:
        """Rate of the shape unknowns from the nodal velocity (v_y, v_r)."""

    def filter_velocity(self, v_y: np.ndarray, v_r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The node-velocity filter (identity unless the discretisation has one)."""
        return v_y, v_r

    def velocity_filter_matrix(self) -> np.ndarray:
        """Matrix of :meth:`filter_velocity` acting on [v_y; v_r] (identity by default)."""
        return np.eye(2 * self.n_nodes)

    def volume_correction(self, geometry: Geometry, v_y: np.ndarray, v_r: np.ndarray,
                          ) -> tuple[np.ndarray, np.ndarray]:
        """The node velocity before the filter plus the uniform normal velocity c n with which
        the filtered velocity conserves the discrete volume (identity without a filter).
        Applied to scenes whose nodes are not material, in the filtered and the unfiltered
        right-hand side alike (so both have the same steady states)."""
        return v_y, v_r

    def node_velocity(self, scene, geometry: Geometry, u_y: np.ndarray, u_r: np.ndarray,
                      apply_filter: bool) -> tuple[np.ndarray, np.ndarray]:
        """The node velocity of ``scene`` on this discretisation: the scene's own, then (nodes
        that are not material) :meth:`volume_correction`, then, if ``apply_filter``,
        :meth:`filter_velocity`; a scene that filters its velocity itself gets neither."""
        v_y, v_r = scene.node_velocity(geometry, u_y, u_r)
        if scene.filters_velocity:
            return v_y, v_r
        if not scene.material_nodes:
            v_y, v_r = self.volume_correction(geometry, v_y, v_r)
        if apply_filter:
            v_y, v_r = self.filter_velocity(v_y, v_r)
        return v_y, v_r

    def node_density(self, geometry: Geometry) -> np.ndarray | None:
        """Target node density per unit arc length at the nodes, for scenes whose nodes slide
        tangentially (drops, vesicles); None: equal arc length."""
        return None

    def frozen_modes(self) -> tuple[np.ndarray, np.ndarray] | None:
        """(frozen, free) projectors on the shape unknowns when the filter removes modes
        entirely (they keep their initial values; the steady solver pins them), else None."""
        return None

    def mirror(self, electric_signs: tuple[int, ...]) -> StateMirror | None:
        """The reflection of the state in the interface's equatorial plane
        (:class:`~ehdframe.numerics.mirror.StateMirror`), the electric state's fields taking
        the signs ``electric_signs``; None (the default) when the discretisation knows none.
        The Jacobian then computes every column."""
        return None


class ImposedFlow(Plugin):
    """Undisturbed far-field flow u_inf(y, r) the interface sits in (``flow.imposed``), an
    axisymmetric Stokes flow in units of (stress scale) * a / mu, so that its strength is the
    flow capillary number ``flow.ca``.  The flow solver adds 2 u_inf / (1 + lambda) to the
    interfacial equation (docs/theory.md §5); the figures evaluate the same u_inf off the surface.
    """

    #: False when the model has no flow at all (``none``): the flow solver skips it
    active: ClassVar[bool] = True

    @abstractmethod
    def velocity(self, y: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(u_y, u_r) of the undisturbed flow at the points (y, r), y measured from the flow's
        centre (:meth:`centre`); arrays of any matching shape."""

    def streamfunction(self, y: np.ndarray, r: np.ndarray) -> np.ndarray:
        """Stokes streamfunction psi with u_y = (1/r) dpsi/dr, u_r = -(1/r) dpsi/dy (for
        streamline figures); models without one raise NotImplementedError."""
        raise NotImplementedError(f"imposed flow {self.name!r} has no streamfunction")

    def centre(self, geometry: Geometry) -> float:
        """Axial position of the flow's centre for the interface ``geometry``: 0 (the origin)
        unless the model follows the interface (e.g. a stagnation point on the centroid)."""
        return 0.0

    def surface_velocity(self, geometry: Geometry) -> tuple[np.ndarray, np.ndarray]:
        """u_inf at the interface nodes, the flow centred by :meth:`centre`."""
        return self.velocity(geometry.y - self.centre(geometry), geometry.r)


class Scene(Plugin):
    """Kind of interface (drop, capsule, vesicle): its restoring force and its kinematics.

    The simulation calls :meth:`bind` once with the other components and the reference
    (initial) geometry, then :meth:`interface_traction` and :meth:`node_velocity` per step.
    """

    #: True when nodes are material points (capsules): no tangential redistribution
    material_nodes: ClassVar[bool] = False
    #: the scene's stress scale for SI input (the ``units`` block): (key of the modulus in
    #: ``units``, power p of the radius) so that stress scale * a = units.<key> * a^p, in N/m
    #: (capsule: E_s; drop: gamma; vesicle: kappa / a^2)
    stress_scale: ClassVar[tuple[str, int]] = ("surface_modulus", 0)

    @classmethod
    def check_config(cls, cfg: Any) -> list[str]:
        """Constraints the scene puts on the rest of a validated RunConfig, as error lines
        that name the config path and what is allowed (checked before anything runs)."""
        return []

    #: the simulation's discretisation (set before :meth:`bind`)
    discretisation: Discretisation | None = None

    def bind(self, membrane: MembraneLaw | None, bending: BendingModel,
             reference: Geometry) -> None:
        self.membrane, self.bending, self.reference = membrane, bending, reference

    #: True when :meth:`interface_velocity` already applies the discretisation's velocity
    #: filter (a constrained velocity that must satisfy its constraint after filtering); the
    #: simulation then does not filter the node velocity again
    filters_velocity: ClassVar[bool] = False

    @abstractmethod
    def interface_traction(self, geometry: Geometry) -> tuple[np.ndarray, np.ndarray, dict]:
        """Restoring traction (f_n, f_t) of the interface on the fluids, and named nodal
        diagnostics (e.g. membrane tensions) for the outputs."""

    def interface_velocity(self, geometry: Geometry, operators: SurfaceOperators,
                           flow: FlowSolver, f_n: np.ndarray,
                           f_t: np.ndarray) -> tuple[np.ndarray, np.ndarray, dict]:
        """Fluid velocity (u_y, u_r) at the interface under the total traction (f_n, f_t), and
        named diagnostics.  Default: the flow solver's velocity; scenes with a constraint
        (vesicles: an inextensible membrane's tension) override this."""
        u_y, u_r = flow.velocity(geometry, operators, f_n, f_t)
        return u_y, u_r, {}

    @property
    def has_constraint(self) -> bool:
        """Whether the scene solves for a constraint in :meth:`interface_velocity` (a vesicle's
        tension), i.e. overrides the plain flow solve."""
        return type(self).interface_velocity is not Scene.interface_velocity

    def constraint_traction(self, geometry: Geometry, operators: SurfaceOperators,
                            flow: FlowSolver, f_n: np.ndarray,
                            f_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Traction of the scene's constraint (a vesicle's tension) under the total traction
        (f_n, f_t), so that the flow of f + constraint traction is the interface's flow (the
        off-surface figures use it); zero for unconstrained scenes."""
        return np.zeros_like(f_n), np.zeros_like(f_t)

    def node_velocity(self, geometry: Geometry, u_y: np.ndarray,
                      u_r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Velocity of the nodes given the fluid velocity at them (material nodes: equal)."""
        return u_y, u_r


class Waveform(Plugin):
    """Time dependence of the applied field, E(t)/E_0 (``field.waveform: {kind: <name>,
    ...}``).  A subclass implements :meth:`shape` in its input time unit (t_e, or seconds with a
    ``units`` block: then ``time_unit`` is t_e in seconds) and declares its discontinuities of
    E or dE/dt (:meth:`input_edges`), a largest step (:meth:`input_max_step`) and its period
    (:meth:`input_period`); the methods without ``input_`` convert them to t_e."""

    #: seconds per t_e for SI input (set from the ``units`` block), 1 for dimensionless input
    time_unit: float = 1.0

    @abstractmethod
    def shape(self, t_in: float) -> float:
        """E/E_0 at the time ``t_in`` in input units."""

    def input_edges(self) -> list[float]:
        """Times (input units) where E or dE/dt jumps: the integrator stops and restarts."""
        return []

    def input_max_step(self) -> float | None:
        """Largest time step (input units) the waveform allows; None: no limit."""
        return None

    def input_period(self) -> float | None:
        """Period (input units) of a periodic waveform, else None."""
        return None

    def input_rate(self, t_in: float) -> float:
        """dE/dt / E_0 per input time unit at ``t_in`` (right-sided at an edge; a jump of E
        itself contributes nothing: the state is continuous across it).  Default 0."""
        return 0.0

    def rate(self, t: float) -> float:
        """dE/dt / E_0 per t_e at the time t (units of t_e)."""
        return float(self.input_rate(t * self.time_unit) * self.time_unit)

    def amplitude(self, t: float) -> float:
        """E(t)/E_0 at the time t in units of t_e."""
        return float(self.shape(t * self.time_unit))

    def edges(self) -> list[float]:
        """:meth:`input_edges` in units of t_e, sorted."""
        return sorted(e / self.time_unit for e in self.input_edges())

    def max_step(self) -> float | None:
        step = self.input_max_step()
        return None if step is None else step / self.time_unit

    def period(self) -> float | None:
        period = self.input_period()
        return None if period is None else period / self.time_unit
