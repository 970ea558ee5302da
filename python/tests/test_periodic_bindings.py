"""periodic, continue_response, min_damping, season, params and init against the command line:
the same config gives the same JSON document (numbers to 1e-12 relative), and bad input is
refused with the command's message (issue 30 items 1 and 6)."""

import json
import math

import pytest

import sailcone
from conftest import cli, cli_json

# Keys that are not reproducible between two runs (wall times).
VOLATILE = {"seconds", "elapsed_seconds", "wall_seconds"}


def same(a, b, path="document"):
    """Two JSON trees equal, numbers to 1e-12 relative, a value's key path in the message."""
    if isinstance(a, dict):
        assert isinstance(b, dict), path
        ka, kb = set(a) - VOLATILE, set(b) - VOLATILE
        assert ka == kb, f"{path}: keys differ: {sorted(ka ^ kb)}"
        for k in ka:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths {len(a)} and {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        if isinstance(a, (int, float)) and isinstance(b, (int, float)) and math.isfinite(a):
            assert abs(a - b) <= 1e-12 * max(abs(a), abs(b), 1e-300), f"{path}: {a!r} != {b!r}"
        else:
            assert a == b, f"{path}: {a!r} != {b!r}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


def strip_origin(doc):
    """The config's origin as each reader names it (a path on both sides here)."""
    return doc


def test_periodic_is_the_commands_document(analysis):
    cfg = analysis / "fig8-robust-sun-offset-spin-error.json"
    doc = cli_json("periodic", cfg, "--json")
    same(sailcone.periodic(str(cfg)), doc)
    # The starts on one thread or two: the same document, and the command's with --threads 1.
    one = sailcone.periodic(str(cfg), threads=1)
    same(one, doc)
    same(one, cli_json("periodic", cfg, "--threads", "1", "--json"))
    with pytest.raises(ValueError, match=r"threads: must be an integer in \[1, 1024\], got '0'"):
        sailcone.periodic(str(cfg), threads=0)


def test_continue_response_is_the_commands_document(analysis):
    cfg = analysis / "fig7-misaligned-minus-6deg.json"
    key = "simulation.controls.damping_gain"
    py = sailcone.continue_response(str(cfg), key, 6e-3, 1e-3, start="III.A.2+")
    same(py, cli_json("continue", cfg, "--parameter", key, "--from", "6e-3", "--to", "1e-3", "--start", "III.A.2+",
                      "--json"))
    assert [b["type"] for b in py["bifurcations"]] == ["hopf"]
    # The -6 deg point of the minimum-damping boundary (docs/how-to/periodic-responses.md).
    assert py["bifurcations"][0]["parameter"] == pytest.approx(3.9226e-3, rel=1e-4)


def test_switching_at_a_period_doubling_is_the_commands_document_with_its_doubled_branch(analysis):
    cfg = analysis / "period-doubling-slow-spin.json"
    key = "simulation.controls.damping_gain"
    py = sailcone.continue_response(str(cfg), key, 1e-3, 2e-4, switch_at_period_doubling=True)
    same(py, cli_json("continue", cfg, "--parameter", key, "--from", "1e-3", "--to", "2e-4",
                      "--switch-at-period-doubling", "--json"))
    (pd,) = py["bifurcations"]
    assert pd["type"] == "period_doubling" and pd["criticality"] == "subcritical"
    (doubled,) = py["doubled_branches"]
    assert doubled["subharmonic"] == 2 and doubled["stop_reason"] == "reached the end"
    assert [b["type"] for b in doubled["bifurcations"]] == ["fold"]
    frame = py.to_frame()
    assert sorted(set(frame["period_orbits"])) == [1, 2]
    assert (frame["period_orbits"] == 2).sum() == len(doubled["points"])
    with pytest.raises(ValueError, match="switch_at_period_doubling"):
        sailcone.continue_response(str(cfg), key, 1e-3, 2e-4, all_branches=True, switch_at_period_doubling=True)


def test_min_damping_is_the_commands_document_in_radians_or_degrees(analysis):
    cfg = analysis / "fig7-potential-control.json"
    doc = cli_json("min-damping", cfg, "--rotation-from", "-6", "--rotation-to", "6", "--points", "3", "--json")
    same(sailcone.min_damping(str(cfg), rotation_from_deg=-6, rotation_to_deg=6, points=3), doc)
    same(sailcone.min_damping(str(cfg), rotation_from=math.radians(-6), rotation_to=math.radians(6), points=3), doc)
    with pytest.raises(ValueError, match="give both"):
        sailcone.min_damping(str(cfg), rotation_from_deg=-6)


def test_season_is_the_commands_document(analysis):
    cfg = analysis / "season-fig8-dawn-dusk.json"
    args = ("--from", "2027-03-01", "--to", "2027-04-01", "--step-days", "10")
    same(sailcone.season(str(cfg), step_days=10, from_="2027-03-01", to="2027-04-01"),
         cli_json("season", cfg, *args, "--json"))


def test_season_of_a_tilted_torque_is_the_commands_tori(analysis):
    cfg = analysis / "season-fig10-dawn-dusk.json"
    args = ("--from", "2027-03-20", "--to", "2027-04-19", "--step-days", "30")
    doc = sailcone.season(str(cfg), step_days=30, from_="2027-03-20", to="2027-04-19")
    same(doc, cli_json("season", cfg, *args, "--json"))
    assert doc["quasi_periodic"] is True
    assert [r["torus"]["termination"] for r in doc["records"]] == ["converged", "converged"]


def test_params_and_init_are_the_commands(analysis):
    case = sailcone.Case.from_file(str(analysis / "paper-example.json"))
    same(sailcone.params(case), cli_json("params", "--config", analysis / "paper-example.json", "--json"))
    for kind in sailcone._sailcone.TEMPLATE_KINDS:
        assert sailcone.init(kind) == cli("init", kind)[1]
        json.loads(sailcone.init(kind))


def test_init_writes_a_file_once(tmp_path):
    f = tmp_path / "sim.json"
    command = sailcone.init("simulation", f)
    assert str(f) in command and command.startswith("sailcone simulate")
    assert f.read_text() == sailcone.init("simulation")
    with pytest.raises(FileExistsError):
        sailcone.init("simulation", f)


def test_bad_input_is_the_commands_message(analysis):
    cfg = analysis / "fig7-misaligned-minus-6deg.json"
    code, _, err = cli("continue", cfg, "--parameter", "simulation.controls.dampng_gain", "--from", "1e-3", "--to",
                       "2e-3", check=False)
    assert code == 2
    with pytest.raises(ValueError) as e:
        sailcone.continue_response(str(cfg), "simulation.controls.dampng_gain", 1e-3, 2e-3)
    assert str(e.value) in err
    with pytest.raises(ValueError, match="did you mean 'damping_gain'"):
        sailcone.continue_response(str(cfg), "simulation.controls.dampng_gain", 1e-3, 2e-3)


def test_long_calls_report_progress_and_stop_when_it_raises(analysis):
    # Issue 30 item 3: progress(done, total) on every long call; an exception it raises stops
    # the call and comes out as it is.
    calls = []
    sailcone.periodic(analysis / "fig8-robust-sun-offset-spin-error.json", progress=lambda d, t: calls.append((d, t)))
    assert calls and calls[-1][0] == calls[-1][1] and all(t == calls[0][1] for _, t in calls)
    assert [d for d, _ in calls] == sorted(d for d, _ in calls)

    class Stop(Exception):
        pass

    def stop(done, total):
        raise Stop(f"{done}/{total}")

    with pytest.raises(Stop):
        sailcone.continue_response(analysis / "fig8-robust-sun-offset-spin-error.json",
                                   "simulation.imperfections.sun_offset_deg", 40, 50, progress=stop)
    seen = []
    cfg = json.loads((analysis / "trade-paper-design.json").read_text())
    cfg["trade"]["sweep"]["altitude"]["count"] = 4
    cfg["trade"]["sweep"]["cm_offset"]["count"] = 3
    records, _ = sailcone.trade(cfg, threads=2, progress=lambda d, t: seen.append((d, t)))
    assert len(records) == 12 and seen and seen[-1] == (12, 12)
