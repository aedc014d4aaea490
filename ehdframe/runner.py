"""The time loop: scipy.integrate step by step, snapshots at exact output times (dense
output), failure and interrupt handling, checkpoints.  Every result written so far is kept
whatever ends the run: the time series is flushed per step, snapshots and checkpoints are
rewritten atomically.  SIGINT/SIGTERM finish the current step, write a checkpoint and end with
status ``interrupted`` (a second SIGINT stops at once); ``resume=True`` continues from the
checkpoint and reproduces the uninterrupted run."""

from __future__ import annotations

import logging
import signal
import sys
import threading
import time

import numpy as np
from scipy import integrate

from ehdframe.errors import ConfigError, NumericalFailure
from ehdframe.config.units import charge_relaxation_time
from ehdframe.io import checkpoint
from ehdframe.io.writer import RunWriter

log = logging.getLogger("ehdframe")


class Runner:
    """Drives a :class:`~ehdframe.simulation.Simulation` and writes its run directory."""

    def __init__(self, simulation, cfg, resolved: dict, outdir, quiet: bool = False,
                 resume: bool = False):
        self.sim, self.cfg, self.quiet, self.outdir = simulation, cfg, quiet, outdir
        self.stats = {"dd_max": -np.inf, "t_dd_max": 0.0, "dd_min": np.inf, "t_dd_min": 0.0}
        self.evaluations = 0
        self.jacobians = 0
        self.stop_requested = False
        self.saved = None
        # SI input: times also reported in seconds (t_e = eps_out eps0 / sigma_out)
        self.time_unit = charge_relaxation_time(cfg.units) if cfg.units is not None else None
        if resume:
            try:
                self.saved = checkpoint.load(outdir)
            except Exception as exc:  # missing, truncated or corrupt: never a traceback
                raise ConfigError(f"--resume: no usable checkpoint in {str(outdir)!r} ({exc})") from None
            self.writer = RunWriter(outdir, resume_at=self.saved["runner"]["t"])
        else:
            self.writer = RunWriter(outdir)
            self.writer.write_config(resolved)

    #: a run whose last STALL_STEPS steps advanced less than STALL_FRACTION * t_H is at a
    #: numerical singularity (the seed paper's "breakup"): the step size has collapsed
    STALL_STEPS, STALL_FRACTION = 500, 1e-3

    def _check_progress(self, steps: int, t: float) -> None:
        history = self.__dict__.setdefault("_times", [])
        history.append(t)
        if len(history) > self.STALL_STEPS:
            history.pop(0)
            advanced = t - history[0]
            if advanced < self.STALL_FRACTION * self.sim.t_h:
                raise NumericalFailure(
                    f"time step collapsed at t = {t:.6g} (last {self.STALL_STEPS} steps advanced "
                    f"{advanced:.3g}): numerical singularity", "breakup")

    def _request_stop(self, signum, frame):
        if self.stop_requested and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.stop_requested = True

    def _save_checkpoint(self, solver, steps, outputs, wall):
        self.writer.flush()
        state = {"t": solver.t, "steps": steps, "outputs": list(outputs), "stats": self.stats,
                 "evaluations": self.evaluations, "jacobians": self.jacobians, "wall": wall}
        checkpoint.save(self.outdir, state, solver)

    def _rhs(self, t, state):
        self.evaluations += 1
        return self.sim.rhs(t, state)

    def _jacobian(self, t, state):
        self.jacobians += 1
        return self.sim.jacobian(t, state)

    def _record(self, t, state, snapshot: bool) -> None:
        if snapshot:
            ev = self.sim.evaluate(state, need_velocity=True)
            geometry = ev.geometry
            self.writer.add_snapshot({"t": t, **ev.fields})
        else:
            geometry, _ = self.sim.unpack(state)
        dd = geometry.deformation
        if dd > self.stats["dd_max"]:
            self.stats.update(dd_max=dd, t_dd_max=t)
        if dd < self.stats["dd_min"]:
            self.stats.update(dd_min=dd, t_dd_min=t)
        row = {"t": t, "dd": dd, "volume": geometry.volume, "area": geometry.area,
               "centroid_y": geometry.centroid_y}
        if self.time_unit is not None:
            row["t_s"] = t * self.time_unit
        self.writer.append_row(row)

    @property
    def horizon(self) -> float:
        dyn = self.cfg.dynamics
        return dyn.t_max if dyn.t_end == "steady" else dyn.t_end

    @property
    def steady_tol(self) -> float:
        dyn = self.cfg.dynamics
        return dyn.steady_tol or (1e-7 if dyn.t_end == "steady" else 0.0)

    def _make_solver(self, state):
        dyn, t_end = self.cfg.dynamics, self.horizon
        if dyn.method == "Euler":
            return ExplicitEuler(self._rhs, state, t_end, dyn.dt)
        method = getattr(integrate, dyn.method)
        first = min(1e-2 * self.sim.t_h, self.cfg.output.every, t_end)
        implicit = dyn.method in ("BDF", "Radau", "LSODA")
        frozen_jac = self.cfg.numerics.jacobian == "frozen"
        extra = {"jac": self._jacobian} if implicit and frozen_jac else {}
        return method(self._rhs, 0.0, state, t_end, rtol=dyn.rtol, atol=dyn.atol,
                      max_step=dyn.dt_max or np.inf, first_step=first, **extra)

    def run(self) -> dict:
        sim, dyn, every = self.sim, self.cfg.dynamics, self.cfg.output.every
        wall0 = time.perf_counter()
        t, state, steps = 0.0, sim.initial_state(), 0
        t_end, steady_tol = self.horizon, self.steady_tol
        status, message = "completed", f"reached t_end = {t_end:g}"
        if dyn.t_end == "steady":
            status, message = "failed", f"no steady state before t_max = {t_end:g}"
        main_thread = threading.current_thread() is threading.main_thread()
        handlers = ({sig: signal.signal(sig, self._request_stop)
                     for sig in (signal.SIGINT, signal.SIGTERM)} if main_thread else {})
        try:
            solver = self._make_solver(state)
            if self.saved is None:
                self._record(0.0, state, snapshot=True)
                outputs = list(np.arange(every, t_end, every)) + [t_end]
            else:
                saved = self.saved["runner"]
                checkpoint.restore_solver(solver, self.saved["solver"])
                t, state, steps, outputs = solver.t, solver.y, saved["steps"], saved["outputs"]
                self.stats, self.evaluations = saved["stats"], saved["evaluations"]
                self.jacobians = saved["jacobians"]
                wall0 -= saved["wall"]
            while solver.status == "running":
                if self.stop_requested:
                    self._save_checkpoint(solver, steps, outputs, time.perf_counter() - wall0)
                    status, message = "interrupted", (f"interrupted at t = {t:.6g}; continue "
                                                      f"with ehdframe run --resume")
                    break
                if steps >= dyn.max_steps:
                    status, message = "failed", f"max_steps = {dyn.max_steps} reached at t = {t:.6g}"
                    break
                t_old, y_old = solver.t, solver.y.copy()
                message_step = solver.step()
                if solver.status == "failed":
                    # a step size below the spacing of floats is the collapse of the time step
                    # at a numerical singularity, like the stall detected below
                    # (unless the right-hand side itself is no longer finite: NaN is a failure)
                    finite = np.all(np.isfinite(self._rhs(solver.t, solver.y)))
                    kind = "breakup" if finite and "step size" in str(message_step) else "failed"
                    what = "" if finite else " (non-finite right-hand side)"
                    raise NumericalFailure(f"integrator failed at t = {solver.t:.6g}: "
                                           f"{message_step}{what}", kind)
                steps += 1
                t, state = solver.t, solver.y
                self._check_progress(steps, t)
                rate = (state - y_old) / max(t - t_old, 1e-300)
                sim.check(t, state, rate)
                dense = None
                while outputs and outputs[0] <= t * (1 + 1e-12):
                    t_out = outputs.pop(0)
                    dense = dense or solver.dense_output()
                    self._record(t_out, state if t_out == t else dense(t_out), snapshot=True)
                if dense is None:
                    self._record(t, state, snapshot=False)
                elif solver.status == "running" and self.writer.up_to_date:
                    # checkpoint whenever the snapshots on disk are complete, so that a
                    # resumed run finds every snapshot up to the checkpoint
                    self._save_checkpoint(solver, steps, outputs, time.perf_counter() - wall0)
                self._progress(t, t - t_old, steps, wall0)
                if steady_tol > 0 and np.abs(rate).max() < steady_tol:
                    status = "steady"
                    message = f"steady state (max rate < {steady_tol:g}) at t = {t:.6g}"
                    self._record(t, state, snapshot=True)
                    break
        except NumericalFailure as exc:
            status, message = exc.status, str(exc)
        except KeyboardInterrupt:
            status, message = "interrupted", f"interrupted at t = {t:.6g} (no checkpoint of this step)"
        finally:
            for sig, handler in handlers.items():
                signal.signal(sig, handler)
        return self._finish(status, message, t, state, steps, wall0)

    def _finish(self, status, message, t, state, steps, wall0) -> dict:
        geometry, _ = self.sim.unpack(state)
        dd = geometry.deformation  # the final state counts in the extremes too
        if dd > self.stats["dd_max"]:
            self.stats.update(dd_max=dd, t_dd_max=t)
        if dd < self.stats["dd_min"]:
            self.stats.update(dd_min=dd, t_dd_min=t)
        volume0 = self.sim.initial.volume
        summary = {"status": status, "message": message, "t_final": t, "steps": steps,
                   "wall_s": time.perf_counter() - wall0, "dd_final": geometry.deformation,
                   **self.stats, "volume_drift": (geometry.volume - volume0) / volume0,
                   "rhs_evaluations": self.evaluations, "jacobians": self.jacobians}
        if self.time_unit is not None:
            summary.update(time_unit_s=self.time_unit, t_final_s=t * self.time_unit,
                           t_dd_max_s=self.stats["t_dd_max"] * self.time_unit,
                           t_dd_min_s=self.stats["t_dd_min"] * self.time_unit)
        self.writer.write_summary(summary)
        self.writer.close()
        if not self.quiet:
            print(f"\n{status}: {message}; {steps} steps, {summary['wall_s']:.2f} s",
                  file=sys.stderr)
        return summary

    def _progress(self, t, h, steps, wall0):
        if self.quiet or steps % 20:
            return
        t_end = self.horizon
        wall = time.perf_counter() - wall0
        eta = wall * (t_end - t) / max(t, 1e-30)
        print(f"\rt = {t:10.4g} / {t_end:g}  dt = {h:9.3g}  steps = {steps:7d}  "
              f"wall = {wall:7.1f} s  eta = {eta:7.1f} s", end="", file=sys.stderr)


class ExplicitEuler:
    """Fixed-step explicit Euler x(t + dt) = x(t) + dt f(x(t)) (the seed paper's scheme),
    with the step/dense_output interface of scipy's OdeSolver (linear dense output)."""

    def __init__(self, rhs, y0, t_bound, dt):
        self.rhs, self.y, self.t, self.t_bound, self.dt = rhs, np.asarray(y0, float), 0.0, t_bound, dt
        self.status, self.nfev = "running", 0
        self._prev = (self.t, self.y)

    def step(self):
        h = min(self.dt, self.t_bound - self.t)
        self._prev = (self.t, self.y)
        self.y = self.y + h * self.rhs(self.t, self.y)
        self.nfev += 1
        self.t = self.t_bound if self.t_bound - (self.t + h) < 1e-12 * self.dt else self.t + h
        if self.t >= self.t_bound:
            self.status = "finished"
        return None

    def dense_output(self):
        (t0, y0), t1, y1 = self._prev, self.t, self.y
        return lambda t: y0 + (t - t0) / max(t1 - t0, 1e-300) * (y1 - y0)

