"""A known limit of the ``remaining`` steady criterion (ehdframe/timeloop/settling.py), marked
xfail(strict): late in a long run one integrator step can span several sampling intervals, so
the samples come from that step's interpolant.  With a linear interpolant their changes are
equal, the decay ratio is 1, the block counts as a linear drift, and the sampling interval
never doubles (only a block seen settling sets the pace): a decaying state is never declared
steady.  Seen in the neo-Hookean sigma_r = 10 runs at N = 64 of tools/breakup_brackets.py
(docs/breakup_brackets.json: ``settling`` of the unsettled records, sample changes equal to
seven digits, sampling interval 16 against steps of about 300).  The decaying state itself is
declared steady when sampled exactly (first test), so the second test fails only through the
interpolation.  Arrays only, no run."""

import numpy as np
import pytest

from ehdframe.timeloop.settling import SettlingDetector

TAU, T0, T1, DT = 700.0, 916.0, 1211.0, 16.0


def exact(t):
    return 1e-6 * np.exp(-t / TAU) * np.ones(4)


def one_step_interpolant(t):
    return exact(T0) + (exact(T1) - exact(T0)) * (t - T0) / (T1 - T0)


def settles(state_at) -> bool:
    det = SettlingDetector({"shape": (slice(0, 4), 1e-4)}, dt=DT, t0=0.0)
    det.next_t = T0 + 4.0
    steady = False
    while det.next_t <= T1 and not steady:
        det.add(det.next_t, state_at(det.next_t))
        steady = det.settled(np.full(4, 1e-12))
    return steady


def test_a_decaying_state_sampled_exactly_settles():
    assert settles(exact)


@pytest.mark.xfail(strict=True, reason="samples inside one integrator step look like a linear "
                   "drift to the remaining-change criterion (see the module docstring)")
def test_a_decaying_state_sampled_inside_one_step_settles():
    assert settles(one_step_interpolant)
