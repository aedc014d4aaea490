"""Differential geometry of an axisymmetric meridian given at the spectral nodes."""

from __future__ import annotations

from functools import cached_property

import numpy as np

from ehdframe.numerics.spectral import SpectralMeridian


class Geometry:
    """Meridian (y(alpha), r(alpha)) at N + 1 nodes pole to pole and what derives from it.

    Outward normal n = (r', -y')/|x'| and tangent t = (y', r')/|x'| as (y, r) components
    (primes: d/dalpha).  Curvatures are positive for a sphere: meridional
    K_s = -(r' y'' - y' r'')/|x'|^3, azimuthal K_phi = n_r / r (limit n_r'/r' at the poles).
    """

    def __init__(self, spectral: SpectralMeridian, y: np.ndarray, r: np.ndarray):
        self.spectral = spectral
        self.y = np.asarray(y, dtype=float)
        self.r = np.array(r, dtype=float)
        self.r[[0, -1]] = 0.0
        sp = spectral
        self.y_a = sp.d_even @ self.y
        self.r_a = sp.d_odd @ self.r
        self.y_aa = sp.d_odd @ self.y_a
        self.r_aa = sp.d_even @ self.r_a
        self.metric = np.hypot(self.y_a, self.r_a)
        self.n_y = self.r_a / self.metric
        self.n_r = -self.y_a / self.metric
        self.t_y = -self.n_r
        self.t_r = self.n_y

    @property
    def n(self) -> int:
        return self.spectral.n

    @cached_property
    def curvature_s(self) -> np.ndarray:
        return -(self.r_a * self.y_aa - self.y_a * self.r_aa) / self.metric**3

    @cached_property
    def curvature_phi(self) -> np.ndarray:
        """n_r / r; at the poles, where the surface is umbilic, K_phi = K_s (the L'Hopital limit
        n_r'/r' converges more slowly: n_r is not band-limited)."""
        k_phi = self.divide_by_r(self.n_r, parity="odd")
        k_phi[[0, -1]] = self.curvature_s[[0, -1]]
        return k_phi

    @cached_property
    def mean_curvature(self) -> np.ndarray:
        """H = (K_s + K_phi)/2 (1 on the unit sphere)."""
        return 0.5 * (self.curvature_s + self.curvature_phi)

    def divide_by_r(self, f: np.ndarray, parity: str = "odd") -> np.ndarray:
        """f / r for an odd nodal field f (the result is even; L'Hopital f'/r' at the poles)."""
        out = np.empty_like(f)
        out[1:-1] = f[1:-1] / self.r[1:-1]
        deriv = (self.spectral.d_odd @ f)[[0, -1]]
        out[[0, -1]] = deriv / self.r_a[[0, -1]]
        return out

    def d_ds(self, f: np.ndarray, parity: str) -> np.ndarray:
        """Arc-length derivative df/ds = f'/|x'| of a nodal field of the given parity."""
        d = self.spectral.d_even if parity == "even" else self.spectral.d_odd
        return (d @ f) / self.metric

    @cached_property
    def area(self) -> float:
        return float(2.0 * np.pi * self.spectral.odd_weights @ (self.r * self.metric))

    @cached_property
    def volume(self) -> float:
        return float(-np.pi * self.spectral.odd_weights @ (self.r**2 * self.y_a))

    @cached_property
    def volume_gradient(self) -> tuple[np.ndarray, np.ndarray]:
        """(dV/dy, dV/dr) at the nodes: the gradient of the discrete volume, so that
        dV/dt = dV/dy . dy/dt + dV/dr . dr/dt exactly for nodes moving with (dy/dt, dr/dt)."""
        w = self.spectral.odd_weights
        return (-np.pi * self.spectral.d_even.T @ (w * self.r**2),
                -2.0 * np.pi * w * self.r * self.y_a)

    @cached_property
    def curvature_scale(self) -> np.ndarray:
        """kappa = sqrt((K_s^2 + K_phi^2)/2), the size of the curvature whatever its sign (1 on
        the unit sphere; a pointed tip has large K_s, a slender neck large K_phi)."""
        return np.sqrt(0.5 * (self.curvature_s**2 + self.curvature_phi**2))

    @cached_property
    def centroid_y(self) -> float:
        return float(-np.pi * self.spectral.odd_weights @ (self.r**2 * self.y * self.y_a)) / self.volume

    @cached_property
    def arc_length(self) -> float:
        """Meridian length pole to pole."""
        return float(np.pi * self.spectral.even_mean @ self.metric)

    def integrate(self, f: np.ndarray) -> float:
        """Surface integral Int f dS of an even nodal field f."""
        return float(2.0 * np.pi * self.spectral.odd_weights @ (f * self.r * self.metric))

    @cached_property
    def _fine(self) -> tuple[np.ndarray, np.ndarray]:
        even, odd = self.spectral.fine_interpolation(8 * self.n + 1)
        return even @ self.y, odd @ self.r

    @cached_property
    def deformation(self) -> float:
        """DD = (L - B)/(L + B): L the extent along the axis, B the largest diameter, both of
        the interpolated meridian (extrema between the nodes included)."""
        sp = self.spectral
        length = sp.maximum(self.y, "even") + sp.maximum(-self.y, "even")
        breadth = 2.0 * sp.maximum(self.r, "odd")
        return float((length - breadth) / (length + breadth))

    @cached_property
    def min_neck_radius(self) -> float:
        """Smallest radius away from the poles (pinch-off indicator)."""
        r_f = self._fine[1]
        inner = r_f[len(r_f) // 8: -len(r_f) // 8]
        return float(inner.min())


def initial_shape(spectral: SpectralMeridian, kind: str = "sphere", aspect: float = 1.0,
                  reduced_volume: float = 1.0):
    """Unit-volume-radius sphere or spheroid of axis ratio ``aspect`` (along y over equatorial
    diameter) with the same volume as the unit sphere; nodes at equal polar angle.  A
    ``reduced_volume`` v < 1 selects the prolate spheroid of that v (numerics/reduced_volume.py)."""
    if reduced_volume != 1.0:
        from ehdframe.numerics.reduced_volume import prolate_aspect

        aspect = prolate_aspect(reduced_volume)
    a = spectral.alpha
    if kind == "sphere" or aspect == 1.0:
        return Geometry(spectral, np.cos(a), np.sin(a))
    semi_r = aspect ** (-1.0 / 3.0)
    semi_y = aspect * semi_r
    return Geometry(spectral, semi_y * np.cos(a), semi_r * np.sin(a))
