"""Velocity, pressure and Stokes streamfunction off the interface (viscosity ratio 1).

With equal viscosities the flow everywhere, inside and outside, is the single layer of the
interface force density f (force per area the interface exerts on the fluids; the imposed
flow is zero):
    u(x0) = (1/(8 pi)) Int G(x0, x) f(x) dS(x),   p(x0) = (1/(8 pi)) Int Pi(x0, x) . f(x) dS(x),
G = I/|xh| + xh xh/|xh|^3, Pi = 2 xh/|xh|^3, xh = x0 - x (Pozrikidis 1992, §2.2, §7.2), in units
of the stress scale times a / mu.  The azimuth is integrated by the ring kernels
(:class:`~ehdframe.numerics.ring_kernels.RingPairs`).  Along the meridian each field point
gets its own rule: the integral is split at the parameter alpha* of the nearest interface
point and both pieces are integrated by tanh-sinh, which clusters points double-exponentially
at alpha* (where the kernel is nearly log-singular, ~ln(d), for a point at distance d) and at
the poles (the near-singular mirror image of points close to the axis).  Geometry and density
are the spectral interpolants of their nodal values.  One split point per field point: a point
close to two distant parts of the interface at once (a thin neck) is not resolved as well.
"""

from __future__ import annotations

import numpy as np

from ehdframe.numerics.geometry import Geometry
from ehdframe.numerics.quadrature import tanh_sinh
from ehdframe.numerics.ring_kernels import RingPairs

#: field points per block (memory ~ CHUNK * 4 (2 levels + 1) * 2N floats)
CHUNK = 128


class FlowField:
    """Flow of the interface force density (f_n, f_t) (nodal, outward normal n, tangent t)."""

    def __init__(self, geometry: Geometry, f_n, f_t, levels: int | None = None):
        g = self.geometry = geometry
        self.f_y = f_n * g.n_y + f_t * g.t_y
        self.f_r = f_n * g.n_r + f_t * g.t_r
        #: tanh-sinh points per side and piece: 4 levels + 2 per field point in all
        self.levels = levels or max(64, 2 * g.n)
        self._even = np.stack([g.y, g.r_a, self.f_y], axis=-1)
        self._odd = np.stack([g.r, g.y_a, self.f_r], axis=-1)

    @classmethod
    def from_surface_velocity(cls, geometry: Geometry, u_n, u_t, **kwargs) -> FlowField:
        """The flow with the given interface velocity: solves the first-kind equation
        S f = 8 pi u for the force density (its null space, a uniform normal force, fixed by
        Int f . n dS = 0; it changes the pressure inside by a constant only)."""
        from ehdframe.numerics.operators import BoundaryOperators
        from ehdframe.numerics.quadrature import TargetQuadrature

        g, n1 = geometry, geometry.n + 1
        stokes = BoundaryOperators(g, TargetQuadrature(g.spectral)).stokes_single / (8 * np.pi)
        rot = np.block([[np.diag(g.n_y), np.diag(g.t_y)], [np.diag(g.n_r), np.diag(g.t_r)]])
        mat = stokes @ rot  # (u_y, u_r) from (f_n, f_t)
        keep = np.r_[np.arange(n1), n1 + np.arange(1, n1 - 1)]  # u_r = 0 at the poles
        w = 2 * np.pi * g.spectral.odd_weights * g.r * g.metric
        rows = np.vstack([mat[keep], np.r_[w, np.zeros(n1)]])
        rhs = np.r_[(u_n * g.n_y + u_t * g.t_y), (u_n * g.n_r + u_t * g.t_r)[1:-1], 0.0]
        cols = np.r_[np.arange(n1), n1 + np.arange(1, n1 - 1)]  # f_t = 0 at the poles
        sol = np.zeros(2 * n1)
        sol[cols] = np.linalg.lstsq(rows[:, cols], rhs, rcond=None)[0]
        return cls(g, sol[:n1], sol[n1:], **kwargs)

    # -- nearest interface point ------------------------------------------------------------------
    def nearest(self, y0, r0) -> tuple[np.ndarray, np.ndarray]:
        """(alpha*, distance) of the nearest interface point to each field point (flat arrays)."""
        g, sp = self.geometry, self.geometry.spectral
        y0, r0 = np.ravel(y0).astype(float), np.abs(np.ravel(r0)).astype(float)
        fine = np.linspace(0.0, np.pi, 16 * g.n + 1)
        yf, rf = sp.interpolation(fine, "even") @ g.y, sp.interpolation(fine, "odd") @ g.r
        alpha = fine[np.argmin((yf - y0[:, None]) ** 2 + (rf - r0[:, None]) ** 2, axis=1)]
        step = fine[1]
        coarse = alpha.copy()
        for _ in range(8):  # Newton on (x - x0) . x' = 0
            ie, io = sp.interpolation(alpha, "even"), sp.interpolation(alpha, "odd")
            y, r, ya, ra = ie @ g.y, io @ g.r, io @ g.y_a, ie @ g.r_a
            yaa, raa = ie @ g.y_aa, io @ g.r_aa
            grad = (y - y0) * ya + (r - r0) * ra
            hess = ya**2 + ra**2 + (y - y0) * yaa + (r - r0) * raa
            move = np.where(hess > 0, -grad / np.where(hess > 0, hess, 1.0), 0.0)
            alpha = np.clip(alpha + np.clip(move, -step, step), coarse - step, coarse + step)
            alpha = np.clip(alpha, 0.0, np.pi)
        ie, io = sp.interpolation(alpha, "even"), sp.interpolation(alpha, "odd")
        return alpha, np.hypot(ie @ g.y - y0, io @ g.r - r0)

    # -- integration ------------------------------------------------------------------------------
    def _blocks(self, y0, r0):
        """Per block of field points: (slice, flat y0, r0, pairs, dl-weighted f_y, f_r)."""
        sp = self.geometry.spectral
        x, w, one_minus = tanh_sinh(self.levels)
        y0, r0 = np.ravel(y0).astype(float), np.abs(np.ravel(r0)).astype(float)
        split, _ = self.nearest(y0, r0)
        for start in range(0, y0.size, CHUNK):
            sl = slice(start, start + CHUNK)
            a = split[sl, None]
            pts = np.concatenate([a - a * one_minus, a + (np.pi - a) * x], axis=1)
            wts = np.concatenate([a * w, (np.pi - a) * w], axis=1)
            ve = sp.interpolation(pts, "even") @ self._even
            vo = sp.interpolation(pts, "odd") @ self._odd
            dl = wts * np.hypot(vo[..., 1], ve[..., 1])  # |x'| = hypot(y', r')
            yy, rr = ve[..., 0], vo[..., 0]
            pairs = RingPairs(np.broadcast_to(y0[sl, None], yy.shape),
                              np.broadcast_to(r0[sl, None], yy.shape), yy, rr)
            yield sl, pairs, dl * ve[..., 2], dl * vo[..., 2]

    def velocity(self, y, r) -> tuple[np.ndarray, np.ndarray]:
        """(u_y, u_r) at the field points (y, r) (any matching shapes; r >= 0)."""
        y, r = np.broadcast_arrays(np.asarray(y, float), np.asarray(r, float))
        u_y, u_r = np.empty(y.size), np.empty(y.size)
        for sl, pairs, fy, fr in self._blocks(y, r):
            m_yy, m_yr, m_ry, m_rr = pairs.stokeslet
            u_y[sl] = np.sum(m_yy * fy + m_yr * fr, axis=1) / (8 * np.pi)
            u_r[sl] = np.sum(m_ry * fy + m_rr * fr, axis=1) / (8 * np.pi)
        u_r[np.ravel(r) == 0.0] = 0.0
        return u_y.reshape(y.shape), u_r.reshape(y.shape)

    def pressure(self, y, r) -> np.ndarray:
        """Pressure at the field points (zero at infinity; it jumps across the interface).
        Its kernel is one order more singular than the velocity's (sphere, N = 32: relative
        error 1e-12 at distance 1e-2 from the interface, 1e-9 at 1e-3, 3e-8 at 1e-4)."""
        y, r = np.broadcast_arrays(np.asarray(y, float), np.asarray(r, float))
        p = np.empty(y.size)
        for sl, pairs, fy, fr in self._blocks(y, r):
            pi_y, pi_r = _pressure_kernel(pairs)
            p[sl] = np.sum(pi_y * fy + pi_r * fr, axis=1) / (8 * np.pi)
        return p.reshape(y.shape)

    def streamfunction(self, y, r, n_gauss: int = 24) -> np.ndarray:
        """Stokes streamfunction psi(y, r) = Int_0^r r' u_y(y, r') dr' (u_y = psi_r / r,
        u_r = -psi_y / r, psi = 0 on the axis), by Gauss-Legendre on the segments between the
        interface crossings of the radial line (where u has a kink)."""
        g, sp = self.geometry, self.geometry.spectral
        y, r = np.broadcast_arrays(np.asarray(y, float), np.asarray(r, float))
        fine = np.linspace(0.0, np.pi, 16 * g.n + 1)
        yf = sp.interpolation(fine, "even") @ g.y
        xg, wg = np.polynomial.legendre.leggauss(n_gauss)
        ys, rs, ws, owner = [], [], [], []
        for k, (yk, rk) in enumerate(zip(y.ravel(), r.ravel())):
            cuts = [0.0, *(c for c in _crossings(g, fine, yf, yk) if 0.0 < c < rk), rk]
            for lo, hi in zip(cuts[:-1], cuts[1:]):
                rq = 0.5 * (hi + lo) + 0.5 * (hi - lo) * xg
                ys.append(np.full(n_gauss, yk)), rs.append(rq)
                ws.append(0.5 * (hi - lo) * wg * rq), owner.append(np.full(n_gauss, k))
        if not ys:
            return np.zeros(y.shape)
        u_y, _ = self.velocity(np.concatenate(ys), np.concatenate(rs))
        psi = np.bincount(np.concatenate(owner), np.concatenate(ws) * u_y, minlength=y.size)
        return psi.reshape(y.shape)


def _crossings(g: Geometry, fine, yf, y0) -> list[float]:
    """Radii where the meridian crosses the line y = y0 (bisection on the interpolant)."""
    sp, out = g.spectral, []
    sign = np.sign(yf - y0)
    for i in np.flatnonzero(sign[:-1] * sign[1:] <= 0):
        lo, hi = fine[i], fine[i + 1]
        f_lo = yf[i] - y0
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            f_mid = float(sp.interpolation(mid, "even") @ g.y) - y0
            lo, hi, f_lo = (mid, hi, f_mid) if f_lo * f_mid > 0 else (lo, mid, f_lo)
        out.append(float(sp.interpolation(0.5 * (lo + hi), "odd") @ g.r))
    return out


def _pressure_kernel(pairs: RingPairs) -> tuple[np.ndarray, np.ndarray]:
    """Ring pressure kernels (Pi_y, Pi_r): Int_0^2pi r dphi 2 xh . e_b / |xh|^3, xh = x0 - x,
    e_b = e_y or e_r(phi) at the ring: Pi_y = -2 r yh I_30, Pi_r = 2 r (r0 I_31 - r I_30)."""
    near, far = pairs.near_axis, ~pairs.near_axis
    yh, r, r0, s = pairs.yh, pairs.r, pairs.r0, pairs.s
    pi_y, pi_r = np.empty_like(s), np.empty_like(s)
    i30, i31 = pairs.series(3, 0), pairs.series(3, 1)
    pi_y[near] = -2 * r[near] * yh[near] * i30
    pi_r[near] = 2 * r[near] * (r0[near] * i31 - r[near] * i30)
    p, e_d2 = np.sqrt(pairs.p2[far]), pairs.E / pairs.d2[far]
    pi_y[far] = -8 * r[far] * yh[far] * e_d2 / p
    pi_r[far] = 4 * (-pairs.K + (s[far] - 2 * r[far] ** 2) * e_d2) / p
    return pi_y, pi_r
