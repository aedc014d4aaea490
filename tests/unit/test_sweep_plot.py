"""``ehdframe plot SWEEP_DIR --kind dd|times``: the sweep's results against the swept key."""

import pytest

from ehdframe.cli import main
from ehdframe.visuals.sweep_figures import varied_keys
from ehdframe.sweep import load_results

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
HEADER = "index,run_dir,field.sigma_r,field.ca,status,message,dd_max,dd_min,dd_final," \
         "t_dd_max,t_dd_min\n"


@pytest.fixture
def sweep_dir(tmp_path):
    lines = [HEADER]
    for i, (sr, ca) in enumerate((s, c) for s in (0.1, 10.0) for c in (0.1, 0.2, 0.3)):
        status = "breakup" if ca == 0.3 and sr == 0.1 else "completed"
        lines.append(f"{i},runs/{i:04d},{sr},{ca},{status},,{ca},{-ca},{ca / 2},{10 * ca},1.0\n")
    (tmp_path / "results.csv").write_text("".join(lines))
    return tmp_path


def test_swept_keys_are_the_parameter_columns(sweep_dir):
    assert varied_keys(load_results(sweep_dir)) == ["field.sigma_r", "field.ca"]


@pytest.mark.parametrize("kind", ["dd", "times"])
def test_plot_sweep_writes_a_png_against_ca(sweep_dir, kind, capsys):
    assert main(["plot", str(sweep_dir), "--kind", kind]) == 0
    path = sweep_dir / f"sweep_{kind}_vs_field.ca.png"
    assert capsys.readouterr().out.strip() == str(path)
    assert path.read_bytes().startswith(PNG_MAGIC)


def test_plot_sweep_unknown_kind_is_exit_2(sweep_dir, capsys):
    assert main(["plot", str(sweep_dir), "--kind", "shapes"]) == 2
    assert "error:" in capsys.readouterr().err


CYCLE_HEADER = ("index,run_dir,field.waveform.frequency,dynamics.t_end,status,message,"
                "dd_max,dd_min,dd_final,t_dd_max,t_dd_min,dd_cycle_max,dd_cycle_mean\n")


@pytest.fixture
def ac_sweep_dir(tmp_path):
    """A frequency sweep whose t_end is scaled with the frequency (a ``list`` sweep)."""
    lines = [CYCLE_HEADER]
    for i, f in enumerate((1e-3, 1e-2, 1e-1)):
        lines.append(f"{i},runs/{i:04d},{f},{250 + 1 / f},completed,,0.3,0.0,0.1,1.0,2.0,"
                     f"{0.3 - i * 0.1},{0.1 - i * 0.1}\n")
    (tmp_path / "results.csv").write_text("".join(lines))
    return tmp_path


def test_plot_sweep_cycle_against_frequency_on_a_log_axis(ac_sweep_dir, capsys):
    from ehdframe.visuals.sweep_figures import plan_sweep_plot

    res = load_results(ac_sweep_dir)
    # t_end follows the frequency (one value each): one curve, not one per t_end
    assert plan_sweep_plot(res, "cycle") == ("field.waveform.frequency", "log", [])
    assert plan_sweep_plot(res, "cycle", xscale="linear")[1] == "linear"
    assert main(["plot", str(ac_sweep_dir), "--kind", "cycle"]) == 0
    path = ac_sweep_dir / "sweep_cycle_vs_field.waveform.frequency.png"
    assert capsys.readouterr().out.strip() == str(path)
    assert path.read_bytes().startswith(PNG_MAGIC)


def test_plot_sweep_cycle_without_the_columns_is_exit_2(sweep_dir, capsys):
    from ehdframe.visuals.sweep_figures import plan_sweep_plot

    # the paper-style sweep: Ca on a linear axis, one curve per sigma_r
    assert plan_sweep_plot(load_results(sweep_dir), "dd") == ("field.ca", "linear",
                                                              ["field.sigma_r"])
    assert main(["plot", str(sweep_dir), "--kind", "cycle"]) == 2
    assert "dd_cycle_mean" in capsys.readouterr().err


def test_ended_runs_are_marked_at_their_larger_extremum_by_status(tmp_path):
    """A run that broke up in the oblate state is marked at DD_min (its largest |DD|), not at
    DD_max; a failed run (a guard such as the volume guard) is marked as failed, not as a
    breakup."""
    import numpy as np

    from ehdframe.visuals.sweep_figures import end_marks

    lines = [HEADER,
             "0,runs/0,0.1,0.4,steady,,0.14,-0.38,0.14,300,27\n",
             "1,runs/1,0.1,0.5,breakup,,0.01,-0.46,-0.46,0,66\n",
             "2,runs/2,0.1,0.6,failed,volume,0.02,-0.57,-0.57,0,63\n",
             "3,runs/3,10.0,0.6,breakup,,0.8,-0.01,0.8,19,0\n"]
    (tmp_path / "results.csv").write_text("".join(lines))
    results = load_results(tmp_path)
    rows = np.ones(results.n_points, dtype=bool)
    assert end_marks(results, rows, "dd", "field.ca") == [
        ("breakup", 0.5, -0.46), ("failed", 0.6, -0.57), ("breakup", 0.6, 0.8)]
    assert end_marks(results, rows, "times", "field.ca") == [
        ("breakup", 0.5, 66.0), ("failed", 0.6, 63.0), ("breakup", 0.6, 19.0)]
    assert main(["plot", str(tmp_path), "--kind", "dd"]) == 0


def test_extrema_at_t0_and_final_dd_of_ended_runs_are_not_drawn(tmp_path):
    """Fig. 18's curves: a stretching capsule's DD_min is its initial DD (t_dd_min = 0), a run
    that broke up while oblate has its DD_max at t = 0, and an ended run has no steady DD: none
    of these is drawn."""
    import numpy as np

    from ehdframe.visuals.sweep_figures import curve_values

    lines = [HEADER,
             "0,runs/0,0.1,0.4,steady,,0.14,-0.38,0.14,300,27\n",
             "1,runs/1,0.1,0.5,breakup,,0.0,-0.46,-0.46,0,66\n",
             "2,runs/2,10.0,0.4,steady,,0.3,0.0,0.15,19,0\n"]
    (tmp_path / "results.csv").write_text("".join(lines))
    results = load_results(tmp_path)
    rows = np.ones(results.n_points, dtype=bool)
    assert np.array_equal(curve_values(results, rows, "dd_max"), [0.14, np.nan, 0.3],
                          equal_nan=True)
    assert np.array_equal(curve_values(results, rows, "dd_min"), [-0.38, -0.46, np.nan],
                          equal_nan=True)
    assert np.array_equal(curve_values(results, rows, "dd_final"), [0.14, np.nan, 0.15],
                          equal_nan=True)
    assert np.array_equal(curve_values(results, rows, "t_dd_min"), [27.0, 66.0, np.nan],
                          equal_nan=True)
