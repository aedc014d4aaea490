"""The time loop: adaptive steps, snapshots at exact output times, failure and interrupt
handling.  Every result written so far is kept whatever ends the run."""

from __future__ import annotations

import logging
import signal
import sys
import time

import numpy as np

from ehdframe.errors import NumericalFailure
from ehdframe.integrators import BogackiShampine
from ehdframe.io.writer import RunWriter

log = logging.getLogger("ehdframe")


class Runner:
    """Drives a :class:`~ehdframe.simulation.Simulation` and writes its run directory."""

    def __init__(self, simulation, cfg, resolved: dict, outdir, quiet: bool = False):
        self.sim, self.cfg, self.quiet = simulation, cfg, quiet
        self.writer = RunWriter(outdir)
        self.writer.write_config(resolved)
        self.stats = {"dd_max": -np.inf, "t_dd_max": 0.0, "dd_min": np.inf, "t_dd_min": 0.0}

    def _record(self, t, evaluation, snapshot: bool):
        g = evaluation.geometry
        dd = g.deformation
        if dd > self.stats["dd_max"]:
            self.stats.update(dd_max=dd, t_dd_max=t)
        if dd < self.stats["dd_min"]:
            self.stats.update(dd_min=dd, t_dd_min=t)
        self.writer.append_row({"t": t, "dd": dd, "volume": g.volume, "area": g.area,
                                "centroid_y": g.centroid_y})
        if snapshot:
            self.writer.add_snapshot({"t": t, **evaluation.fields})
        return dd

    def run(self) -> dict:
        sim, dyn = self.sim, self.cfg.dynamics
        every = self.cfg.output.every
        stepper = BogackiShampine(sim.rhs, dyn.rtol, dyn.atol)
        wall0 = time.perf_counter()
        t, state, steps = 0.0, sim.initial_state(), 0
        status, message = "completed", f"reached t_end = {dyn.t_end:g}"
        volume0 = sim.reference.volume
        previous = signal.signal(signal.SIGTERM, _raise_interrupt)
        try:
            ev = sim.evaluate(state, need_velocity=True)
            dd = self._record(t, ev, snapshot=True)
            rate = ev.rate if not sim.frozen else sim.evaluate(state).rate
            dt = min(1e-2 * sim.t_h, every, dyn.dt_max or np.inf)
            next_out = every
            while t < dyn.t_end * (1 - 1e-12):
                if steps >= dyn.max_steps:
                    status, message = "failed", f"max_steps = {dyn.max_steps} reached at t = {t:.6g}"
                    break
                target = min(next_out, dyn.t_end)
                h = min(dt, target - t, dyn.dt_max or np.inf)
                if h < 1e-12 * max(1.0, t):
                    raise NumericalFailure(f"step size underflow at t = {t:.6g}", "failed")
                result = stepper.step(t, state, rate, h)
                dt = stepper.next_dt(h, result.error)
                if result.error > 1.0:
                    continue
                t, state, rate, steps = t + h, result.y, result.rate, steps + 1
                sim.check(t, state, rate)
                at_output = t >= target * (1 - 1e-12)
                if at_output:
                    t = target
                    next_out = min(next_out + every, dyn.t_end) if t >= next_out * (1 - 1e-12) else next_out
                ev = sim.evaluate(state, need_velocity=True) if at_output else None
                if ev is None:
                    g, _ = sim.unpack(state)
                    dd = self._record_light(t, g)
                else:
                    dd = self._record(t, ev, snapshot=True)
                self._progress(t, h, steps, wall0)
                if dyn.steady_tol > 0 and np.abs(rate).max() < dyn.steady_tol:
                    status, message = "steady", f"steady state (max rate < {dyn.steady_tol:g}) at t = {t:.6g}"
                    if not at_output:
                        self._record(t, sim.evaluate(state, need_velocity=True), snapshot=True)
                    break
        except NumericalFailure as exc:
            status, message = exc.status, str(exc)
        except KeyboardInterrupt:
            status, message = "interrupted", f"interrupted at t = {t:.6g}"
        finally:
            signal.signal(signal.SIGTERM, previous)
        g, _ = sim.unpack(state)
        summary = {"status": status, "message": message, "t_final": t, "steps": steps,
                   "wall_s": time.perf_counter() - wall0, "dd_final": g.deformation,
                   **self.stats, "volume_drift": (g.volume - volume0) / volume0,
                   "rhs_evaluations": stepper.evaluations}
        self.writer.write_summary(summary)
        self.writer.close()
        if not self.quiet:
            print(f"\n{status}: {message}; {steps} steps, {summary['wall_s']:.2f} s", file=sys.stderr)
        return summary

    def _record_light(self, t, geometry):
        class _Ev:  # timeseries only, no field evaluation
            pass
        ev = _Ev()
        ev.geometry = geometry
        return self._record(t, ev, snapshot=False)

    def _progress(self, t, h, steps, wall0):
        if self.quiet or steps % 50:
            return
        t_end = self.cfg.dynamics.t_end
        wall = time.perf_counter() - wall0
        eta = wall * (t_end - t) / max(t, 1e-30)
        print(f"\rt = {t:10.4g} / {t_end:g}  dt = {h:9.3g}  steps = {steps:7d}  "
              f"wall = {wall:7.1f} s  eta = {eta:7.1f} s", end="", file=sys.stderr)


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt
