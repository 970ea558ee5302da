"""The typed results (issue 30 item 2): each job's Result is its command's JSON document
(to_dict() equal to --json), prints what the command prints, and to_frame() has exactly the
columns and cells of the CSV file the command writes."""

import json
import math

import numpy as np
import pytest

import sailcone
from conftest import assert_frame_is_csv, cli

pd = pytest.importorskip("pandas")


def check(result, kind, args, out, csv_name, json_name=None):
    """The Result against `sailcone ARGS --out OUT` (its text and CSV) and `ARGS --json` (or,
    without it, the JSON file `json_name` that `--out` writes)."""
    assert isinstance(result, kind)
    if json_name is None:
        assert result.to_dict() == json.loads(cli(*args, "--json")[1])
    def steady(t):  # the lines a rerun reproduces (not the wall-clock "computed in 0.36 s")
        return "\n".join(line for line in t.splitlines() if " computed in " not in line)

    text = steady(cli(*args, "--out", out)[1])
    assert text.startswith(steady(repr(result)))  # the summary, then what it wrote
    if json_name is not None:
        assert result.to_dict() == json.loads((out / json_name).read_text())
    assert_frame_is_csv(result.to_frame(), out / csv_name)


def test_periodic(analysis, tmp_path):
    f = analysis / "fig8-robust-sun-offset-spin-error.json"
    r = sailcone.periodic(f)
    check(r, sailcone.PeriodicResult, ("periodic", f), tmp_path / "p", "periodic.csv")
    assert r.periodic_orbits is r["periodic_orbits"]  # attributes are the document's fields
    with pytest.raises(AttributeError, match="has no field 'orbits'"):
        r.orbits


def test_periodic_of_a_tilt_is_the_invariant_torus_and_the_long_simulation(analysis, tmp_path):
    f = analysis / "fig10-torque-misalignment.json"
    r = sailcone.periodic(f)
    check(r, sailcone.QuasiPeriodicResult, ("periodic", f), tmp_path / "q", "periodic.csv")
    assert r.schema == "sailcone.quasi_periodic"
    assert r.converged and r.verdict == "stable"
    assert "invariant torus" in r.method["summary"] and "long simulation" in r.method["summary"]
    assert "invariant torus: converged" in repr(r)
    t = r.torus
    assert t["converged"] and t["stable"] and t["termination"] == "converged"
    assert len(t["normal_exponents_per_orbit"]) == 5 and max(t["normal_exponents_per_orbit"]) < 0
    assert len(t["circle"]) == t["nodes"]
    # the torus's statistics are the long simulation's (the C++ tests state the tolerances)
    assert abs(t["pointing_error_mean_deg"] - r.pointing_error_mean_deg) < 0.01


def test_continue_of_a_tilt_follows_the_invariant_torus(analysis, tmp_path):
    f = analysis / "fig10-torque-misalignment.json"
    key = "simulation.controls.damping_gain"
    r = sailcone.continue_response(f, key, 5e-3, 4e-3, points=3)
    check(r, sailcone.TorusContinuationResult,
          ("continue", f, "--parameter", key, "--from", "5e-3", "--to", "4e-3", "--points", "3"),
          tmp_path / "t", "continuation.csv")
    assert r.schema == "sailcone.torus_continuation"
    assert [p["parameter"] for p in r.points] == pytest.approx([5e-3, 4.5e-3, 4e-3])
    assert all(p["stable"] for p in r.points) and r.stability_changes == []
    frame = r.to_frame()
    assert list(frame["nodes"]) == [p["nodes"] for p in r.points]


def test_min_damping_of_a_tilt_is_its_torus(analysis, tmp_path):
    f = analysis / "fig10-torque-misalignment.json"
    m = sailcone.min_damping(f, gain_from=1e-3, gain_to=2e-3)
    check(m, sailcone.MinDampingResult, ("min-damping", f, "--gain-from", "1e-3", "--gain-to", "2e-3"),
          tmp_path / "m", "min_damping.csv")
    p = m.points[0]
    assert p["target_kind"] == "invariant_torus" and p["status"] == "located"
    assert p["loss"] == "torus_neimark_sacker" and 1e-3 < p["damping_gain_min"] < 2e-3


def test_continuation_min_damping_season_monte_carlo(analysis, tmp_path):
    f8 = analysis / "fig8-robust-sun-offset-spin-error.json"
    c = sailcone.continue_response(f8, "simulation.imperfections.sun_offset_deg", 40, 50)
    check(c, sailcone.ContinuationResult,
          ("continue", f8, "--parameter", "simulation.imperfections.sun_offset_deg", "--from", "40", "--to", "50"),
          tmp_path / "c", "continuation.csv")
    f7 = analysis / "fig7-potential-control.json"
    m = sailcone.min_damping(f7, gain_to=1e-2)
    check(m, sailcone.MinDampingResult, ("min-damping", f7, "--gain-to", "1e-2"), tmp_path / "m", "min_damping.csv")
    fs = analysis / "season-fig8-dawn-dusk.json"
    s = sailcone.season(fs, step_days=60)
    check(s, sailcone.SeasonResult, ("season", fs, "--step-days", "60"), tmp_path / "s", "season.csv")
    fm = analysis / "monte-carlo-fig8.json"
    mc = sailcone.monte_carlo(fm, runs=4, threads=2)
    check(mc, sailcone.MonteCarloResult, ("simulate", fm, "--monte-carlo", "--runs", "4", "--threads", "2"),
          tmp_path / "mc", "monte_carlo.csv", json_name="monte_carlo.json")


def test_all_branches(analysis, tmp_path):
    # Issue 27 item 2 through Python (issue 30 item 1): continue_response(all_branches=True) is
    # `continue --all-branches`: its document, its text and all_branches.csv.
    f5 = analysis / "fig5-type-IA-acquisition.json"
    d = sailcone.continue_response(f5, "simulation.initial.spin_ratio", -3, 1.5, all_branches=True)
    check(d, sailcone.EquilibriumBranchesResult,
          ("continue", f5, "--parameter", "simulation.initial.spin_ratio", "--from", "-3", "--to", "1.5",
           "--all-branches"), tmp_path / "ab", "all_branches.csv")
    assert len(d.branches) == 5
    assert {e["type"] for e in d.events} == {"border_collision", "branch_point", "border_crossing", "nonsmooth_fold"}
    one = sailcone.continue_response(f5, "simulation.initial.spin_ratio", -3, 1.5, start="I.A", all_branches=True)
    assert one.starts == ["I.A"]
    with pytest.raises(ValueError, match="no equilibrium 'III.A.1\\+' at"):
        sailcone.continue_response(f5, "simulation.initial.spin_ratio", -3, 1.5, start="III.A.1+", all_branches=True)


def test_hopf_curve(analysis, tmp_path):
    # Issue 27 item 4 through Python: continue_response(parameter2=..., follow="hopf") is
    # `continue --parameter2 K2 --follow hopf`: its document, its text and bifurcation_curve.csv.
    f = analysis / "fig7-misaligned-minus-6deg.json"
    c = sailcone.continue_response(f, "simulation.controls.damping_gain", 6e-3, 1e-3, start="III.A.2+",
                                   parameter2="simulation.imperfections.misalign_rotation_deg", follow="hopf",
                                   from2=-7, to2=-5)
    check(c, sailcone.BifurcationCurveResult,
          ("continue", f, "--parameter", "simulation.controls.damping_gain", "--from", "6e-3", "--to", "1e-3",
           "--start", "III.A.2+", "--parameter2", "simulation.imperfections.misalign_rotation_deg",
           "--follow", "hopf", "--from2", "-7", "--to2", "-5"), tmp_path / "hc", "bifurcation_curve.csv")
    assert all(p["lyapunov_coefficient"] < 0 for p in c.points)
    with pytest.raises(ValueError, match="parameter2: follow, from2 and to2 need it"):
        sailcone.continue_response(f, "simulation.controls.damping_gain", 6e-3, 1e-3, follow="hopf")


def test_fold_curve(analysis, tmp_path):
    # `continue --follow fold` through Python: the shipped fold followed to its cusp at phi = pi.
    f = analysis / "fold-target-off-plane.json"
    c = sailcone.continue_response(f, "sailcraft.cm_offset", 0.22, 0.18, parameter2="simulation.controls.target.phi",
                                   follow="fold", from2=2.9, to2=3.4)
    check(c, sailcone.BifurcationCurveResult,
          ("continue", f, "--parameter", "sailcraft.cm_offset", "--from", "0.22", "--to", "0.18", "--parameter2",
           "simulation.controls.target.phi", "--follow", "fold", "--from2", "2.9", "--to2", "3.4"),
          tmp_path / "fc", "bifurcation_curve.csv")
    assert [x["type"] for x in c.codim2] == ["cusp"]
    assert c.codim2[0]["p2"] == pytest.approx(math.pi, abs=1e-4)
    assert all(p["fold_coefficient"] is not None and p["lyapunov_coefficient"] is None for p in c.points)


def test_nonsmooth_fold_curve(analysis, tmp_path):
    # `continue --follow nonsmooth_fold` through Python: the shipped fold's case turns back on the
    # drag kink near -29.95 deg of rotation; followed in (rotation, cm offset) it is a curve of
    # equilibria on n.v = 0, nonsmooth folds above a boundary fold at 0.1544 m, border crossings below.
    f = analysis / "fold-target-off-plane.json"
    c = sailcone.continue_response(f, "simulation.imperfections.misalign_rotation_deg", 0, -40,
                                   parameter2="sailcraft.cm_offset", follow="nonsmooth_fold", from2=0.1, to2=0.6)
    check(c, sailcone.BifurcationCurveResult,
          ("continue", f, "--parameter", "simulation.imperfections.misalign_rotation_deg", "--from", "0", "--to",
           "-40", "--parameter2", "sailcraft.cm_offset", "--follow", "nonsmooth_fold", "--from2", "0.1", "--to2",
           "0.6"),
          tmp_path / "nf", "bifurcation_curve.csv")
    assert [x["type"] for x in c.codim2] == ["boundary_fold"]
    cm = c.codim2[0]["p2"]
    assert cm == pytest.approx(0.15439, abs=1e-4)
    assert all(p["type"] == ("nonsmooth_fold" if p["p2"] > cm else "border_crossing") for p in c.points)
    assert all(len(p["eigenvalues_negative_side"]) == 4 for p in c.points)
    assert set(c.to_frame()["kind"]) == {"nonsmooth_fold", "border_crossing"}


def test_neimark_sacker_curve(analysis, tmp_path):
    # `continue --follow neimark_sacker` through Python: Fig. 10's forced case with the rotation
    # alone, its target's Neimark-Sacker point followed in (k_d, rotation).
    f = analysis / "fig10-rotation-only.json"
    c = sailcone.continue_response(f, "simulation.controls.damping_gain", 1e-2, 1e-3,
                                   parameter2="simulation.imperfections.misalign_rotation_deg",
                                   follow="neimark_sacker", from2=-7, to2=-5)
    check(c, sailcone.BifurcationCurveResult,
          ("continue", f, "--parameter", "simulation.controls.damping_gain", "--from", "1e-2", "--to", "1e-3",
           "--parameter2", "simulation.imperfections.misalign_rotation_deg", "--follow", "neimark_sacker",
           "--from2", "-7", "--to2", "-5"), tmp_path / "nc", "bifurcation_curve.csv")
    assert len(c.points) >= 3
    for p in c.points:
        assert p["type"] == "neimark_sacker"
        assert min(abs(math.hypot(*m) - 1) for m in p["multipliers"]) < 1e-8
        assert p["lyapunov_coefficient"] < 0 and p["criticality"] == "supercritical"
    assert c.to_frame().columns[2] == "theta_rad"


def test_period_doubling_curve(analysis, tmp_path):
    # `continue --follow period_doubling` through Python: the shipped doubling of the slowly
    # spinning sail followed in (k_d, sun offset), through its generalized period doubling.
    f = analysis / "period-doubling-slow-spin.json"
    c = sailcone.continue_response(f, "simulation.controls.damping_gain", 1e-3, 2e-4,
                                   parameter2="simulation.imperfections.sun_offset_deg",
                                   follow="period_doubling", from2=38.5, to2=40.5)
    check(c, sailcone.BifurcationCurveResult,
          ("continue", f, "--parameter", "simulation.controls.damping_gain", "--from", "1e-3", "--to", "2e-4",
           "--parameter2", "simulation.imperfections.sun_offset_deg", "--follow", "period_doubling",
           "--from2", "38.5", "--to2", "40.5"), tmp_path / "pdc", "bifurcation_curve.csv")
    assert len(c.points) >= 3
    for p in c.points:
        assert p["type"] == "period_doubling" and p["multiplier"] == pytest.approx(-1, abs=1e-7)
        assert p["criticality"] == ("supercritical" if p["lyapunov_coefficient"] > 0 else "subcritical")
    assert [x["type"] for x in c.codim2] == ["generalized_period_doubling"]
    assert c.to_frame().columns[2] == "mu"


def test_cycle_fold_curve(analysis, tmp_path):
    # `continue --follow fold` in the forced case through Python: Fig. 8's fold of its
    # response in the spin set point error, followed in the sun offset.
    f = analysis / "fig8-robust-sun-offset-spin-error.json"
    c = sailcone.continue_response(f, "simulation.imperfections.spin_setpoint_error", 2.0, 2.4,
                                   parameter2="simulation.imperfections.sun_offset_deg", follow="fold",
                                   from2=39.5, to2=40.5)
    check(c, sailcone.BifurcationCurveResult,
          ("continue", f, "--parameter", "simulation.imperfections.spin_setpoint_error", "--from", "2.0", "--to",
           "2.4", "--parameter2", "simulation.imperfections.sun_offset_deg", "--follow", "fold", "--from2", "39.5",
           "--to2", "40.5"), tmp_path / "lpc", "bifurcation_curve.csv")
    for p in c.points:
        assert min(math.hypot(m[0] - 1, m[1]) for m in p["multipliers"]) < 1e-6
    assert list(c.to_frame().columns[2:3]) == ["fold_coefficient"]


def test_verify(case):
    # Issue 30 item 2: verify returns a VerificationResult: --json's document, printed as the
    # command prints it (the totals, any disagreement, the verdict line).
    v = sailcone.verify(case, points=41)
    assert isinstance(v, sailcone.VerificationResult)
    assert v.to_dict() == json.loads(cli("verify", "--points", "41", "--json")[1])
    assert repr(v) == cli("verify", "--points", "41")[1].rstrip("\n")
    assert v.totals["all_agree"] and repr(v).endswith("verification: all agree")
    with pytest.raises(TypeError, match="writes no CSV"):
        v.to_frame()


def test_equilibria_and_the_bifurcation_document(case, tmp_path):
    # Issue 30 item 2 for the paper's jobs: equilibria is a list of Equilibrium whose to_dict()
    # is `equilibria --spin R --json` and which prints as the command; a Bifurcation's to_dict()
    # is the bifurcation.json the command writes.
    e = sailcone.equilibria(case, -1.036)
    assert isinstance(e, sailcone.EquilibriaResult) and isinstance(e, list) and e[0].signed_id
    assert e.to_dict() == json.loads(cli("equilibria", "--spin", "-1.036", "--json")[1])
    assert repr(e) == cli("equilibria", "--spin", "-1.036")[1].rstrip("\n")
    with pytest.raises(TypeError, match="writes no CSV"):
        e.to_frame()
    b = sailcone.bifurcation(case, points=201)
    cli("bifurcation", "--points", "201", "--out", tmp_path / "b")
    assert b.to_dict() == json.loads((tmp_path / "b" / "bifurcation.json").read_text())


def test_min_gain_and_the_bifurcation_diagram(case, tmp_path):
    m = sailcone.min_gain(case, target="III.A.2+", beta=0.524)
    assert isinstance(m, sailcone.MinGainResult) and m.k_min["value"] == m["k_min"]["value"]
    assert m.to_dict() == json.loads(cli("min-gain", "--target", "III.A.2+", "--beta", "0.524", "--json")[1])
    assert cli("min-gain", "--target", "III.A.2+", "--beta", "0.524")[1].startswith(repr(m))
    with pytest.raises(TypeError, match="writes no CSV"):
        m.to_frame()
    d = sailcone.bifurcation(case, points=401)
    text = cli("bifurcation", "--points", "401", "--out", tmp_path / "b")[1]
    assert text.startswith(repr(d))
    csv = pd.read_csv(tmp_path / "b" / "bifurcation.csv", keep_default_na=False, na_values=[""],
                      float_precision="round_trip")
    frame = d.to_frame()
    assert list(frame.columns) == list(csv.columns) and len(frame) == len(csv) > 0
    assert np.array_equal(frame["beta_rad"].to_numpy(), csv["beta_rad"].to_numpy(), equal_nan=True)


def test_params_and_the_trade_summary(case, analysis, tmp_path):
    p = sailcone.params(case)
    assert isinstance(p, sailcone.Params) and p.to_dict() == json.loads(cli("params", "--json")[1])
    assert repr(p) == cli("params")[1].rstrip("\n")
    cfg = json.loads((analysis / "trade-paper-design.json").read_text())
    cfg["trade"]["sweep"]["altitude"]["count"] = 3
    cfg["trade"]["sweep"]["cm_offset"]["count"] = 2
    f = tmp_path / "t.json"
    f.write_text(json.dumps(cfg))
    _, summary = sailcone.trade(f, threads=2)
    assert isinstance(summary, sailcone.TradeSummary)
    text = cli("trade", f, "--threads", "2", "--out", tmp_path / "t")[1]
    assert text.startswith(repr(summary))
    assert summary.to_dict() == json.loads((tmp_path / "t" / "summary.json").read_text())
