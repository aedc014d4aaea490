"""Target-specific quadrature of meridian integrals with a log-singular kernel.

For the target node alpha_i, Int_0^pi k(alpha; alpha_i) f(alpha) dalpha is split at alpha_i
into [0, alpha_i] and [alpha_i, pi] (at pi/2 for a pole target) and each piece is integrated by
the tanh-sinh (double-exponential) rule (Takahasi & Mori 1974), which converges
exponentially for integrands with logarithmic singularities at the ends of the interval and
resolves the near-singularities next to the poles: the mirror image of the target at
-alpha_i (and 2 pi - alpha_i), where the ring kernel has its second log singularity.
The density f is the spectral interpolant of its nodal values, so the rule is a matrix
acting on nodal values.  Points and interpolation matrices depend only on N: they are built
once per discretisation.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ehdframe.numerics.spectral import SpectralMeridian


def tanh_sinh(levels: int, u_max: float = 3.2) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tanh-sinh rule on [0, 1]: points x, weights w, and 1 - x (free of cancellation).

    ``levels`` points on each side of the centre: 2 * levels + 1 in all.
    """
    h = u_max / levels
    u = h * np.arange(-levels, levels + 1)
    arg = 0.5 * np.pi * np.sinh(u)
    x = 1.0 / (1.0 + np.exp(-2.0 * arg))        # (1 + tanh(arg)) / 2
    one_minus = 1.0 / (1.0 + np.exp(2.0 * arg))  # (1 - tanh(arg)) / 2
    w = h * 0.25 * np.pi * np.cosh(u) / np.cosh(arg) ** 2
    return x, w, one_minus


#: largest interpolation tensor (numbers) also kept transposed (interp_flat_t, half_flat_t):
#: 4 MB, N <= 40 for the full tensor, N <= 50 for a mirrored rule's half
FLAT_TRANSPOSED_MAX = 1 << 19


class _Interpolating:
    """Interpolation matrices from nodal values to the points (built once per N).

    A rule is ``mirrored`` when target N - i's points are the mirror images pi - alpha of
    target i's in reverse order.  The meridian's nodes are symmetric under alpha -> pi - alpha
    and so is the interpolation space of either parity, so interpolating a nodal field f at
    target N - i's point q is interpolating the reversed field f[::-1] at target i's point
    Q - 1 - q: interp[N - i, q, j] = interp[i, Q - 1 - q, N - j].  The boundary operators then
    read only the targets 0..N//2 (:meth:`half`), half the tensor and half its memory traffic.
    """

    spectral: SpectralMeridian
    points: np.ndarray
    #: set by rules whose points have the mirror symmetry above
    mirrored = False

    @property
    def size(self) -> int:
        return self.points.shape[1]

    @cached_property
    def interp_even(self) -> np.ndarray:
        """(N+1, Q, N+1): nodal values of an even field -> values at the points."""
        return self.spectral.interpolation(self.points, "even")

    @cached_property
    def interp_odd(self) -> np.ndarray:
        return self.spectral.interpolation(self.points, "odd")

    def interp_flat_t(self, parity: str) -> np.ndarray | None:
        """The interpolation of ``parity`` as one C-ordered (N+1, (N+1) Q) matrix,
        ``interp.reshape(-1, N+1).T``: fields @ it is a third of the time of interp @ fields
        (the product's long side is contiguous).  Cached while it holds at most
        FLAT_TRANSPOSED_MAX numbers (it doubles the tensor's memory); None above."""
        return self._flat_t("_interp_flat_t", parity, lambda: (
            self.interp_even if parity == "even" else self.interp_odd))

    def half(self, parity: str) -> np.ndarray:
        """(N//2 + 1, Q, N+1): the interpolation of ``parity`` for the targets 0..N//2 only
        (those of a ``mirrored`` rule; built without the full tensor, cached)."""
        cache = self.__dict__.setdefault("_half", {})
        if parity not in cache:
            cache[parity] = self.spectral.interpolation(
                self.points[:self.spectral.n // 2 + 1], parity)
        return cache[parity]

    def half_flat_t(self, parity: str) -> np.ndarray | None:
        """:meth:`half` as one C-ordered (N+1, (N//2 + 1) Q) matrix (see
        :meth:`interp_flat_t`), cached while it holds at most FLAT_TRANSPOSED_MAX numbers;
        None above."""
        return self._flat_t("_half_flat_t", parity, lambda: self.half(parity))

    def _flat_t(self, name: str, parity: str, tensor) -> np.ndarray | None:
        """``tensor()``.reshape(-1, N+1).T, C-ordered, cached under ``name`` while it holds at
        most FLAT_TRANSPOSED_MAX numbers (None above)."""
        cache = self.__dict__.setdefault(name, {})
        if parity not in cache:
            t = tensor()
            cache[parity] = (np.ascontiguousarray(t.reshape(-1, t.shape[2]).T)
                             if t.size <= FLAT_TRANSPOSED_MAX else None)
        return cache[parity]


def mirrored_values(quadrature, parity: str, fields: list[np.ndarray]) -> list[np.ndarray]:
    """The nodal fields of ``parity`` at every target's points of a mirrored rule, from its
    half tensor: targets 0..h = N//2 directly, target N - m as target m's values of the
    reversed field, its points reversed (one product for the fields and their reverses)."""
    n = fields[0].size - 1
    h, k = n // 2, len(fields)
    stack = np.stack(fields + [f[::-1] for f in fields])
    flat_t = quadrature.half_flat_t(parity)
    if flat_t is not None:
        values = stack @ flat_t
    else:
        values = (quadrature.half(parity).reshape(-1, n + 1) @ stack.T).T
    values = values.reshape(2 * k, h + 1, -1)
    out = []
    for a in range(k):
        full = np.empty((n + 1, values.shape[2]))
        full[:h + 1] = values[a]
        full[h + 1:] = values[k + a, n - h - 1::-1, ::-1]  # targets h+1..N: m = N-h-1..0
        out.append(full)
    return out


def mirrored_assembly(half: np.ndarray, kernels: list[np.ndarray],
                      weights: np.ndarray) -> list[np.ndarray]:
    """A_k[i, :] = sum_q w_iq k(i, q) interp[i, q, :] with the half tensor of a mirrored rule:
    target m <= N//2 and its mirror N - m (points reversed, result's columns reversed) share
    one product (2 kernels' rows x Q) @ half[m] (an even N's middle target has no partner:
    its second rows are zero and their products unused)."""
    n, k = weights.shape[0] - 1, len(kernels)
    h, partners = n // 2, n - n // 2  # targets h+1..N are the mirrors of m = partners-1..0
    stacked = np.empty((h + 1, 2 * k, weights.shape[1]))
    stacked[partners:, k:] = 0.0  # rows of no target (an even N's middle one has no mirror)
    for row, kernel in enumerate(kernels):
        np.multiply(kernel[:h + 1], weights[:h + 1], out=stacked[:, row])
        np.multiply(kernel[:h:-1, ::-1], weights[:h:-1, ::-1], out=stacked[:partners, k + row])
    product = np.matmul(stacked, half)
    out = np.empty((k, n + 1, n + 1))
    out[:, :h + 1] = product[:, :k].transpose(1, 0, 2)
    out[:, h + 1:] = product[partners - 1::-1, k:, ::-1].transpose(1, 0, 2)
    return list(out)


@dataclass
class TargetQuadrature(_Interpolating):
    """Quadrature points alpha_q (N+1, Q) and weights w_q for each target node, and the
    interpolation matrices from nodal values to those points for even and odd fields."""

    spectral: SpectralMeridian
    #: tanh-sinh points per half-interval side; None: 2 N (>= 24) up to N = 96, then 5 N / 4
    #: (memory: the interpolation tensors of targets 0..N//2 hold 2 (N//2 + 1) (N+1)
    #: (4 levels + 2) numbers).  With 2 N the
    #: density modes up to N/2 are integrated to ~1e-13 and the transmission system's
    #: condition number stays ~3 N; with 5 N / 4 the top modes lose accuracy (S[P_{N/2}] ~1e-9)
    levels: int | None = None

    def __post_init__(self):
        if self.levels is None:
            n = self.spectral.n
            self.levels = max(24, 2 * n) if n <= 96 else (5 * n) // 4
        alpha = self.spectral.alpha
        x, w, one_minus = tanh_sinh(self.levels)
        lo = alpha.copy()
        lo[0] = lo[-1] = 0.5 * np.pi  # pole targets: split the meridian at the equator
        # left piece [0, lo], right piece [lo, pi]; the target is the shared end point, and
        # offsets from it are formed directly so that no point rounds onto the target
        left = lo[:, None] - lo[:, None] * one_minus[None, :]
        right = lo[:, None] + (np.pi - lo)[:, None] * x[None, :]
        self.points = np.concatenate([left, right], axis=1)
        # alpha_q - alpha_i, formed without cancellation
        off_left = -lo[:, None] * one_minus[None, :]
        off_right = (np.pi - lo)[:, None] * x[None, :]
        off_left[0], off_right[0] = 0.5 * np.pi * x, 0.5 * np.pi + off_right[0]
        off_left[-1], off_right[-1] = -0.5 * np.pi - 0.5 * np.pi * one_minus, -0.5 * np.pi * one_minus
        self.offsets = np.concatenate([off_left, off_right], axis=1)
        self.weights = np.concatenate([lo[:, None] * w, (np.pi - lo)[:, None] * w], axis=1)
        # the tanh-sinh rule is symmetric (x_k = 1 - x_{-k}) and the targets' split points are
        # too, so target N - i's points mirror target i's in reverse order (each target keeps
        # its own weights: only the points' symmetry is used)
        self.mirrored = bool(np.abs(np.pi - self.points[::-1, ::-1] - self.points).max() < 1e-13)


@dataclass
class PanelQuadrature(_Interpolating):
    """The seed paper's rule, as a baseline: 16-point Gauss–Legendre on every element
    [alpha_j, alpha_j+1]; on the two elements next to the target the log singularity is
    smoothed by the substitution alpha = alpha_i +- h u^2 (graded towards the target).
    Same interface as :class:`TargetQuadrature` (points, weights, offsets, interpolation)."""

    spectral: SpectralMeridian
    order: int = 16

    def __post_init__(self):
        n, alpha = self.spectral.n, self.spectral.alpha
        u, w = np.polynomial.legendre.leggauss(self.order)
        u, w = 0.5 * (u + 1.0), 0.5 * w
        h = np.pi / n
        plain_off = (np.arange(n)[:, None] + u[None, :]) * h  # element j: alpha_j + u h
        points = np.broadcast_to(plain_off.ravel(), (n + 1, n * self.order)).copy()
        weights = np.full_like(points, 0.0) + np.tile(w * h, n)
        offsets = points - alpha[:, None]
        for i in range(n + 1):
            for j, side in ((i - 1, -1.0), (i, 1.0)):  # elements ending / starting at node i
                if not 0 <= j < n:
                    continue
                cols = slice(j * self.order, (j + 1) * self.order)
                offsets[i, cols] = side * h * u**2
                points[i, cols] = alpha[i] + offsets[i, cols]
                weights[i, cols] = 2.0 * h * u * w
        self.points, self.weights, self.offsets = points, weights, offsets
