"""The ``remaining`` steady criterion (ehdframe/timeloop/settling.py) when one integrator step
spans several sampling intervals: samples inside one step come from that step's interpolant,
their changes are equal (a linear drift to the criterion: decay ratio 1), and the sampling
interval never doubled (only a block seen settling set the pace), so a decaying state was never
declared steady.  Seen in the neo-Hookean sigma_r = 10 runs at N = 48 and 64 of
tools/breakup_brackets.py (docs/breakup_brackets.json: the unsettled records, sample changes
equal to seven digits, sampling interval 16 against steps of about 300).  The spacing now
follows the step.  Arrays and a stand-in for the time loop, no run."""

from types import SimpleNamespace

import numpy as np

from ehdframe.timeloop.settling import Settling, SettlingDetector

TAU, DT, TOL = 700.0, 16.0, 1e-4


def exact(t):
    return 1e-3 * np.exp(-t / TAU) * np.ones(4)


def rate(t):
    return -exact(t) / TAU


def first_steady(step: float, t_max: float = 20000.0):
    """Drive the Settling observer through steps of length ``step`` whose dense output is the
    linear interpolant between the step's ends (as late in a BDF run); the time it declares
    steady, or None."""
    observer = Settling(SettlingDetector({"shape": (slice(0, 4), TOL)}, dt=DT, t0=0.0))
    t = 0.0
    while t < t_max:
        t_old, t = t, t + step
        y_old, y = exact(t_old), exact(t)

        def dense(s, t_old=t_old, t=t, y_old=y_old, y=y):
            return y_old + (y - y_old) * (s - t_old) / (t - t_old)

        loop = SimpleNamespace(t=t, h=step, rate=rate(t),
                               solver=SimpleNamespace(y=y, dense_output=lambda d=dense: d))
        observer.step(loop)
        if observer.steady:
            return t
    return None


def test_steps_shorter_than_the_sampling_interval_settle():
    t_stop = first_steady(step=4.0)
    assert t_stop is not None and np.abs(exact(t_stop)).max() < TOL


def test_steps_longer_than_the_sampling_interval_settle():
    """Steps of 300 against a sampling interval of 16: steady once the remaining change, about
    1e-3 exp(-t/700), is below the tolerance (it was never declared)."""
    t_stop = first_steady(step=300.0)
    assert t_stop is not None
    assert np.abs(exact(t_stop)).max() < TOL
    assert np.abs(exact(t_stop)).max() > TOL / 100  # and not long after
