"""sailcone.bifurcation: the branches of Fig. 4 against the command line's sailcone.bifurcation
document, their verdicts against equilibria() at interior samples, and the plot."""

import json

import numpy as np
import pytest

import sailcone
from conftest import cli


def test_ends_and_thresholds_match_the_cli(case, tmp_path):
    cli("bifurcation", "--points", "201", "--out", tmp_path / "b")
    doc = json.loads((tmp_path / "b" / "bifurcation.json").read_text())
    b = sailcone.bifurcation(case, points=201)
    assert b.method == "closed_form"
    assert len(b.grid) == doc["grid"]["points"]
    assert [b.spin_ratio_min, b.spin_ratio_max] == [doc["grid"]["spin_ratio_min"], doc["grid"]["spin_ratio_max"]]
    th = doc["type_I_thresholds"]
    assert b.type_i_thresholds["I.A"] == {"stable_above": th["I.A"]["stable_above_spin_ratio"],
                                          "binding": th["I.A"]["binding_condition"]}
    assert b.type_i_thresholds["I.B"] == {"stable_below": th["I.B"]["stable_below_spin_ratio"],
                                          "binding": th["I.B"]["binding_condition"]}
    assert b.type_i_thresholds["I.A"]["binding"] == "57a" and b.type_i_thresholds["I.B"]["binding"] == "58a"
    # Eqs. (31a-f), against the independent reference values of the C++ tests.
    ends = {"III.A.1+": 0.72, "III.A.1-": -2.202795107537, "III.A.2+": -1.196547030614,
            "III.A.2-": -0.286248076923, "III.B(+pi/2)+": -1.728901399922, "III.B(+pi/2)-": 0.246106292385}
    for k, v in ends.items():
        assert b.branch_ends[k]["spin_ratio"] == pytest.approx(v, abs=1e-9), k
    for br in doc["branches"]:
        key = br["id"] + ("+" if br["cos_beta_sign"] > 0 else "-")
        assert b.branch_ends[key]["end_equation"] == br["end_equation"]
        assert b.branch_ends[key]["exists"] == br["exists_for_some_spin"]
        if br["exists_for_some_spin"]:
            assert [b.branch_ends[key]["spin_ratio_lo"], b.branch_ends[key]["spin_ratio_hi"]] == br["spin_ratio_interval"]
    a2p = b.branch("III.A.2+")
    assert a2p["spin_ratio"][0] == pytest.approx(-1.196547030614, abs=1e-9)
    assert a2p["cos_beta"][0] == pytest.approx(1.0, abs=1e-9)
    # Fig. 4 at zero spin: II.A.1 (velocity) stable, II.A.2 (antivelocity) unstable.
    assert b.type_ii_stable["II.A.1"] and not b.type_ii_stable["II.A.2"]


def test_branch_verdicts_are_the_equilibria_verdicts(case):
    b = sailcone.bifurcation(case, points=121)
    checked = 0
    for br in b.branches:
        x, st = br["spin_ratio"], br["stable"]
        for i in range(1, len(x) - 1):
            if st[i] != st[i - 1] or x[i] == 0.0:
                continue  # a verdict change or type II at zero spin
            e = [q for q in sailcone.equilibria(case, x[i]) if q.signed_id == br["signed_id"]]
            assert len(e) == 1, (br["signed_id"], x[i])
            assert e[0].stable == bool(st[i]), (br["signed_id"], x[i])
            assert e[0].n_L[2] == pytest.approx(br["cos_beta"][i], abs=1e-12)
            checked += 1
    assert checked > 300


def test_plot_and_numerical_case(case, tmp_path, analysis):
    import matplotlib
    matplotlib.use("Agg")
    b = sailcone.bifurcation(case, points=101)
    ax = b.plot()
    assert len(ax.lines) > 10
    ax.figure.savefig(tmp_path / "fig4.png")
    assert (tmp_path / "fig4.png").stat().st_size > 1000
    cfg = json.loads((analysis / "paper-example.json").read_text())
    cfg["sun_direction"] = "anti_orbit_normal"
    n = sailcone.bifurcation(sailcone.Case.from_dict(cfg), points=11)
    assert n.method == "numerical" and n.branches == [] and len(n.table) > 0
    assert n.plot().lines


def test_messages_name_the_arguments(case):
    with pytest.raises(ValueError, match=r"^spin_min: must be < `spin_max`"):
        sailcone.bifurcation(case, spin_min=1.0, spin_max=-1.0)
    with pytest.raises(ValueError, match=r"^points:"):
        sailcone.bifurcation(case, points=1)
