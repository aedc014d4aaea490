"""Regression check of a benchmark's set-up: the vesicle benchmark (benchmarks/perf_vesicle.py)
builds its simulation at each N it fits the exponent over (a shared helper had fixed every case
at N = 32, so the fit saw one size five times)."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_vesicle_benchmark_measures_every_size(monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT / "benchmarks"))
    import perf_vesicle

    seen = []
    real = perf_vesicle.simulation

    def spy(*args, **kwargs):
        sim, state = real(*args, **kwargs)
        seen.append(sim.cfg.geometry.n)
        return sim, state

    monkeypatch.setattr(perf_vesicle, "simulation", spy)
    monkeypatch.setattr(perf_vesicle, "median_cpu", lambda function, repeat: 1.0)
    perf_vesicle.worker(ROOT, 1)
    assert seen == list(perf_vesicle.SIZES)
