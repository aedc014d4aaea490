"""The steady-state criterion ``dynamics.steady_criterion: remaining``: stop once the change
still to come, estimated from the observed decay of the state's changes, is below a tolerance
for the shape and for the electric unknowns.

The state is sampled at equally spaced times t_k (spacing ``dt``, from the integrator's dense
output).  For an exponentially settling approach x(t) = x_inf + A exp(-t/tau) the changes
d_k = max |x(t_k) - x(t_{k-1})| over a block of unknowns form a geometric sequence with ratio
q = exp(-dt/tau), and the change still to come after t_k is d_k q / (1 - q).  A block counts as
settling when its last two ratios are both below 1 and give the same decay time
tau_k = -dt / ln q_k within a factor TAU_SPREAD, and its estimated remaining change is

    R = max(d_k q / (1 - q),  |rate| tau,  (d_k / dt) (t_k - t_0)),
    q = max(q_k, q_{k-1}),  tau = -dt / ln q,

with |rate| the largest rate of change over the last accepted step and t_0 the first sample
time.  For one exponential the first two terms are equal; the second also covers a slow mode
that the samples do not resolve yet (a shape slaved to slow charging after its own fast
relaxation) and an oscillation that the samples alias.  The third bounds what a mode slower
than the whole observed window can still do: the present mean rate kept up for as long as the
run has been watched (without it, a small slow mode under a decaying fast one would pass
as settled once the fast one is gone).  The run is steady when every block
is settling with R below its tolerance (``dynamics.steady_shape_tol``,
``dynamics.steady_electric_tol``); a block that does not change at all (a frozen shape) counts
as settled.  When q exceeds Q_DOUBLE (dt much shorter than tau) the spacing doubles, keeping the
samples that fall on the coarser grid (only blocks that settle consistently count), so slow
approaches (membrane charging, t_cap ~ 500) are
followed with few samples.  The spacing is also kept at least the integrator's last step
(doubling as above): samples inside one step would all come from that step's interpolant, whose
changes look like a linear drift (q = 1) however fast the state decays.  A growing, oscillating
or linearly drifting state never satisfies the test (q >= 1 or the ratios disagree).

Pure bookkeeping: arrays in, a decision out; no I/O.
"""

from __future__ import annotations

import math

import numpy as np

from ehdframe.timeloop.observers import Observer

#: largest ratio of two successive decay-time estimates still taken as one exponential
TAU_SPREAD = 1.5
#: decay ratio above which the sampling interval doubles (dt below about tau / 6)
Q_DOUBLE = 0.85
#: samples kept (the test needs 3 intervals; the rest survive a doubling)
KEEP = 7


class SettlingDetector:
    """Samples a run and decides when it has settled.

    ``blocks``: name -> (indices or slice of the state vector, tolerance); ``dt``: first sampling
    interval; ``t0``: first sample time (no steady state is declared before it)."""

    def __init__(self, blocks: dict[str, tuple[np.ndarray | slice, float]], dt: float, t0: float = 0.0):
        self.blocks = blocks
        self.dt, self.next_t, self.t0 = float(dt), float(t0), float(t0)
        self.times: list[float] = []
        self.samples: list[np.ndarray] = []
        self.report: dict[str, float] = {}

    # -- sampling --------------------------------------------------------------------------
    def due(self, t: float) -> bool:
        """Whether a sample time lies at or before t."""
        return self.next_t <= t * (1 + 1e-12)

    def add(self, t: float, state: np.ndarray) -> None:
        """Record the state at the due sample time t."""
        self.times.append(float(t))
        self.samples.append(np.array(state, dtype=float, copy=True))
        del self.times[:-KEEP], self.samples[:-KEEP]
        self.next_t = float(t) + self.dt

    def _double(self) -> None:
        self.dt *= 2.0
        if not self.times:
            return
        self.times, self.samples = self.times[::-2][::-1], self.samples[::-2][::-1]
        self.next_t = self.times[-1] + self.dt

    def follow_step(self, h: float) -> None:
        """Double the spacing until it is at least the integrator's step h (before sampling
        the step), so that no two samples come from one step's interpolant."""
        while self.dt < h:
            self._double()

    # -- the test --------------------------------------------------------------------------
    def block_estimate(self, sl, rate: np.ndarray) -> tuple[float, float]:
        """(remaining change, decay ratio q) of one block; inf when it is not settling."""
        y = [s[sl] for s in self.samples[-4:]]
        d = [float(np.abs(b - a).max(initial=0.0)) for a, b in zip(y[:-1], y[1:])]
        peak_rate = float(np.abs(rate[sl]).max(initial=0.0))
        if max(d) == 0.0 and peak_rate == 0.0:
            return 0.0, 0.0  # the block does not move
        if d[0] == 0.0 or d[1] == 0.0:
            return math.inf, math.inf
        q1, q2 = d[1] / d[0], d[2] / d[1]
        q = max(q1, q2)
        if q >= 1.0:
            return math.inf, q
        tau1, tau2 = (self.dt / -math.log(x) if x > 0.0 else 0.0 for x in (q1, q2))
        if max(tau1, tau2) > TAU_SPREAD * min(tau1, tau2):
            return math.inf, q
        window = self.times[-1] - self.t0
        return max(d[2] * q / (1.0 - q), peak_rate * max(tau1, tau2),
                   d[2] / self.dt * window), q

    def settled(self, rate: np.ndarray) -> bool:
        """After :meth:`add`: whether every block's remaining change is below its
        tolerance (``rate``: the state's rate of change over the last accepted step)."""
        if len(self.samples) < 4:
            return False
        steady, q_max = True, 0.0
        self.report = {}
        for name, (sl, tol) in self.blocks.items():
            remaining, q = self.block_estimate(sl, rate)
            self.report[name] = remaining
            steady = steady and remaining < tol
            if math.isfinite(remaining):  # only a consistently settling block sets the pace
                q_max = max(q_max, q)
        if not steady and q_max > Q_DOUBLE and len(self.samples) >= 5:
            self._double()
        return steady

    def describe(self) -> str:
        parts = ", ".join(f"{name} {self.report.get(name, math.inf):.2g} < {tol:g}"
                          for name, (_, tol) in self.blocks.items())
        return f"estimated remaining change: {parts}; sampled every {self.dt:g}"

    # -- checkpoints -----------------------------------------------------------------------
    def state(self) -> dict:
        return {"dt": self.dt, "next_t": self.next_t, "t0": self.t0, "times": np.array(self.times),
                "samples": np.array(self.samples)}

    def restore(self, state: dict) -> None:
        self.dt, self.next_t = float(state["dt"]), float(state["next_t"])
        self.t0 = float(state["t0"])
        self.times = [float(t) for t in np.asarray(state["times"], dtype=float)]
        self.samples = [np.array(s, dtype=float) for s in np.asarray(state["samples"])]


def state_blocks(sim) -> dict[str, np.ndarray]:
    """Indices of the shape and of the electric unknowns in a simulation's state vector (a
    single surface, or every surface of a multi-surface scene)."""
    if hasattr(sim, "surfaces") and hasattr(sim, "_slices"):
        parts = [(s.discretisation, sl) for s, sl in zip(sim.surfaces, sim._slices())]
    else:
        disc = sim.discretisation
        parts = [(disc, slice(0, disc.state_size))]
    shape, electric = [], []
    for disc, sl in parts:
        base = np.arange(sl.start, sl.stop)
        shape.append(base[disc.shape_slice])
        electric.append(base[disc.electric_slice])
    return {"shape": np.concatenate(shape), "electric": np.concatenate(electric)}


class Settling(Observer):
    """The time-loop observer of ``steady_criterion: remaining``: samples the run at the
    detector's times (dense output of the last step) and sets ``steady`` and ``message``."""

    name = "settling"

    def __init__(self, detector: SettlingDetector):
        self.detector, self.steady, self.message = detector, False, ""

    def step(self, loop) -> None:
        det, solver = self.detector, loop.solver
        det.follow_step(loop.h)
        if not det.due(loop.t):
            return
        dense = None
        while det.due(loop.t):
            t_s = min(det.next_t, loop.t)
            if t_s == loop.t:
                det.add(t_s, solver.y)
            else:
                dense = dense or solver.dense_output()
                det.add(t_s, dense(t_s))
        if det.settled(loop.rate):
            self.steady, self.message = True, det.describe()

    def state(self) -> dict:
        return self.detector.state()

    def restore(self, state: dict) -> None:
        self.detector.restore(state)
