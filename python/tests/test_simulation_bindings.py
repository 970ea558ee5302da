"""sailcone.simulate and monte_carlo against `sailcone simulate`, with Ctrl-C and the GIL."""

import _thread
import json
import threading
import time

import numpy as np
import pytest

import sailcone
from conftest import cli


def test_fig8_metrics_match_the_cli(analysis, tmp_path):
    cfg = analysis / "fig8-robust-sun-offset-spin-error.json"
    r = sailcone.simulate(cfg)
    cli("simulate", cfg, "--out", tmp_path / "s")
    metrics = json.loads((tmp_path / "s" / "metrics.json").read_text())
    assert r["metrics"] == metrics
    n = len(r["t"])
    assert n == 20 * 100 + 1
    for k in ("beta", "phi", "omega_n", "t_orbits", "pointing_error"):
        assert r[k].shape == (n,) and r[k].dtype == np.float64
    for k in ("n_L", "tau_aero", "tau_solar", "tau_gravity", "tau_spin", "tau_damping", "tau_potential"):
        assert r[k].shape == (n, 3)
    # Fig. 8: the pointing error settles at a few degrees (paper: offset about 4 deg).
    steady = np.degrees(r["pointing_error"][-300:])
    assert steady.mean() == pytest.approx(np.degrees(metrics["steady"]["mean_pointing_error"]), abs=0.05)
    csv = np.loadtxt(tmp_path / "s" / "trajectory.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(csv[:, 1], r["beta"])
    # A Simulation prints what the command prints, and to_frame() is its trajectory.csv.
    assert isinstance(r, sailcone.Simulation)
    assert cli("simulate", cfg, "--out", tmp_path / "s2")[1].startswith(repr(r))
    pd = pytest.importorskip("pandas")
    header = (tmp_path / "s" / "trajectory.csv").read_text().splitlines()[0].split(",")
    frame = r.to_frame()
    assert isinstance(frame, pd.DataFrame) and list(frame.columns) == header and len(frame) == n
    np.testing.assert_array_equal(frame.iloc[:, 1].to_numpy(), csv[:, 1])


def small_mc(analysis, **changes):
    cfg = json.loads((analysis / "monte-carlo-fig8.json").read_text())
    cfg["simulation"].update(changes)
    return cfg


def test_monte_carlo_matches_the_cli(analysis, tmp_path):
    cfg = small_mc(analysis, duration_orbits=1.0)
    f = tmp_path / "mc.json"
    f.write_text(json.dumps(cfg))
    d = sailcone.monte_carlo(cfg, runs=6, seed=4, threads=2)
    cli("simulate", f, "--monte-carlo", "--runs", "6", "--seed", "4", "--threads", "2", "--out", tmp_path / "m")
    doc = json.loads((tmp_path / "m" / "monte_carlo.json").read_text())
    doc["case"].pop("origin", None)
    d["case"].pop("origin", None)
    assert d == doc
    assert len(d["run_records"]) == 6


def test_ctrl_c_stops_a_long_monte_carlo(analysis):
    cfg = small_mc(analysis, duration_orbits=2.0)
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        sailcone.monte_carlo(cfg, runs=100000, threads=2)
    assert time.monotonic() - t0 < 10.0  # 10^5 runs would take minutes
    timer.cancel()


def test_the_gil_is_released(analysis):
    cfg = small_mc(analysis, duration_orbits=2.0)
    ticks = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    th = threading.Thread(target=count)
    th.start()
    t0 = time.monotonic()
    # Long enough that the counter's ticks say something (0.15 s for 300 runs with RKF78).
    sailcone.monte_carlo(cfg, runs=1000, threads=1)
    elapsed = time.monotonic() - t0
    stop.set()
    th.join()
    # Holding the GIL for the whole call would allow the counter a tick or two; released, it
    # ticks about once a millisecond.
    assert elapsed > 0.2
    assert ticks[0] > 0.25 * elapsed / 0.001


def test_a_failed_analysis_is_an_analysis_error(analysis):
    cfg = json.loads((analysis / "fig5-type-IA-acquisition.json").read_text())
    cfg["simulation"]["controls"]["damping_gain"] = 1e30  # overflows the equations
    with pytest.raises(sailcone.AnalysisError, match=r"^simulate: the state became non-finite at t = "):
        sailcone.simulate(cfg)
    assert issubclass(sailcone.AnalysisError, RuntimeError)


def test_bad_config_gives_the_key_path(analysis):
    cfg = small_mc(analysis)
    cfg["simulation"]["controls"]["damping_gain"] = -1
    with pytest.raises(ValueError, match=r"^simulation\.controls\.damping_gain: must be >= 0"):
        sailcone.simulate(cfg)
    with pytest.raises(ValueError, match=r"^monte_carlo: the config has no simulation.monte_carlo object"):
        sailcone.monte_carlo(analysis / "fig8-robust-sun-offset-spin-error.json")
    with pytest.raises(ValueError, match=r"^config: must be a dict or a path"):
        sailcone.simulate(42)
