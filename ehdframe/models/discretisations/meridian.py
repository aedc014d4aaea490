"""Shared part of the nodal meridian discretisations: the state layout and the velocity filter.

The meridian carries N + 1 nodes from the north pole (alpha = 0, +y) to the south pole
(alpha = pi).  State vector: y at the N + 1 nodes, r at the N - 1 interior nodes (r = 0 at the
poles), then the electrostatics model's k nodal fields, node-major per field.  A subclass gives
the meridian representation (``meridian``: differentiation, interpolation and integration
matrices with the interface of :class:`~ehdframe.numerics.spectral.SpectralMeridian`) and the
boundary operators of a shape.
"""

from __future__ import annotations

import weakref

import numpy as np

from ehdframe.interfaces import Discretisation
from ehdframe.numerics.geometry import Geometry, initial_shape
from ehdframe.numerics.mirror import StateMirror


class MeridianDiscretisation(Discretisation):
    """Nodal (y, r) meridian with a per-shape cache of boundary operators."""

    #: the meridian representation (set by the subclass' __init__)
    meridian = None
    #: whether the node velocity is filtered (subclasses with a filter set it from Params)
    filtered = False

    @property
    def n(self) -> int:
        return self.meridian.n

    @property
    def n_nodes(self) -> int:
        return self.n + 1

    @property
    def shape_size(self) -> int:
        return 2 * self.n

    def surface(self, y, r) -> Geometry:
        return Geometry(self.meridian, y, r)

    def initial_surface(self, kind="sphere", aspect=1.0, reduced_volume=1.0) -> Geometry:
        return initial_shape(self.meridian, kind, aspect, reduced_volume)

    def operators(self, geometry: Geometry):
        # cached by weak reference: the operators refer to the geometry, so a strong one would
        # make a reference cycle, freed only by the garbage collector's rare full passes
        # (with the cycles the canonical run to t = 300 peaked at 209 MB RSS, without them 120 MB)
        ref = geometry.__dict__.get("_operators")
        ops = ref() if ref is not None else None
        if ops is None:
            ops = self.build_operators(geometry)
            geometry.__dict__["_operators"] = weakref.ref(ops)
        return ops

    def build_operators(self, geometry: Geometry):
        """Boundary operators of a shape (uncached)."""
        raise NotImplementedError

    def pack(self, geometry, electric) -> np.ndarray:
        return np.concatenate([geometry.y, geometry.r[1:-1], np.asarray(electric).ravel()])

    def unpack(self, state) -> tuple[Geometry, np.ndarray]:
        n1 = self.n_nodes
        r = np.zeros(n1)
        r[1:-1] = state[n1:2 * n1 - 2]
        electric = state[2 * n1 - 2:].reshape(self.n_electric, n1)
        return Geometry(self.meridian, state[:n1], r), electric

    def mirror(self, electric_signs) -> StateMirror:
        """Node i <-> node N - i (alpha -> pi - alpha): y changes sign about the plane of the
        reflection, r keeps it, electric field k takes ``electric_signs[k]``."""
        n1 = self.n_nodes
        nodes = np.arange(n1)[::-1]
        perm = [nodes, n1 + nodes[2:]] + [2 * n1 - 2 + k * n1 + nodes
                                          for k in range(self.n_electric)]
        sign = [-np.ones(n1), np.ones(n1 - 2)] + [np.full(n1, float(s)) for s in electric_signs]
        axial = np.zeros(self.state_size)
        axial[:n1] = 1.0
        return StateMirror(np.concatenate(perm), np.concatenate(sign), axial)

    def shape_rate(self, v_y, v_r) -> np.ndarray:
        return np.concatenate([v_y, v_r[1:-1]])

    def filter_velocity(self, v_y, v_r):
        if not self.filtered:
            return v_y, v_r
        return (self.meridian.filter_matrix("even") @ v_y,
                self.meridian.filter_matrix("odd") @ v_r)

    def volume_correction(self, geometry, v_y, v_r):
        """v + c n with c = -(dV . F v) / (dV . F n), dV the gradient of the discrete volume
        (Geometry.volume_gradient) and F the filter: the filtered node velocity then leaves
        the discrete volume unchanged, as the continuous flow does and as the steady solver
        imposes.  Without it the volume moves with the flow's quadrature error, with what the
        filter removes and with the aliasing of the tangential redistribution, a drift that no
        steady state balances once the steady shape has content in the damped modes (pointed
        tips): volume and shape then creep for ever.  The flow's own flux error, the sign of
        an unresolved shape, is watched by the ``flux`` guard (ehdframe.timeloop.guards)."""
        if not self.filtered:
            return v_y, v_r
        g = geometry
        d_y, d_r = g.volume_gradient
        f_y, f_r = self.filter_velocity(v_y, v_r)
        n_y, n_r = self.filter_velocity(g.n_y, g.n_r)
        c = -(d_y @ f_y + d_r @ f_r) / (d_y @ n_y + d_r @ n_r)
        return v_y + c * g.n_y, v_r + c * g.n_r

    def velocity_filter_matrix(self) -> np.ndarray:
        n1 = self.n_nodes
        out = np.eye(2 * n1)
        if self.filtered:
            out[:n1, :n1] = self.meridian.filter_matrix("even")
            out[n1:, n1:] = self.meridian.filter_matrix("odd")
        return out
