"""ehdframe.blas: the command line's single-threaded BLAS and the Python API's advice."""

import logging

import pytest

from ehdframe import blas


@pytest.fixture
def no_variables(monkeypatch):
    for variable in blas.VARIABLES:
        monkeypatch.delenv(variable, raising=False)
    monkeypatch.setattr(blas.os, "cpu_count", lambda: 2)
    monkeypatch.setattr(blas, "_warned", False)


def test_limit_keeps_values_already_set(no_variables, monkeypatch):
    monkeypatch.setenv("OMP_NUM_THREADS", "3")
    blas.limit_blas_threads()
    assert [blas.os.environ[v] for v in blas.VARIABLES] == ["1", "3", "1"]


def test_warning_only_without_the_variables_on_several_cpus(no_variables, monkeypatch):
    assert "OPENBLAS_NUM_THREADS=1" in blas.threads_warning()
    monkeypatch.setattr(blas.os, "cpu_count", lambda: 1)
    assert blas.threads_warning() is None
    monkeypatch.setattr(blas.os, "cpu_count", lambda: 2)
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "4")  # the user chose: no advice
    assert blas.threads_warning() is None


def test_python_api_logs_the_advice_once(no_variables, caplog):
    import ehdframe

    config = {"scene": "drop", "geometry": {"n": 8}, "field": {"model": "none"},
              "dynamics": {"t_end": 0.1, "frozen_shape": True}}
    with caplog.at_level(logging.WARNING, logger="ehdframe.blas"):
        ehdframe.run(config)
        ehdframe.run(config)
    advice = [r for r in caplog.records if r.name == "ehdframe.blas"]
    assert len(advice) == 1 and "OPENBLAS_NUM_THREADS=1" in advice[0].getMessage()
