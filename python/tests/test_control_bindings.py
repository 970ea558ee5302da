"""sailcone.min_gain and robust_gain against `sailcone min-gain --json`."""

import json

import numpy as np
import pytest

import sailcone
from conftest import cli, cli_json


def test_paper_orbit_raiser_k_min(case):
    # Sec. V.C with docs/corrections.md §10: III.A.2+ at beta = 0.524 needs k_n >= 3.816e-6 N m/rad (63a).
    d = sailcone.min_gain(case, target="III.A.2+", beta=0.524)
    assert d["k_min"]["value"] == pytest.approx(3.81603e-6, abs=1e-10)
    assert d["k_min"]["closed_form"]["binding_condition"] == "63a"
    assert d["k_min"]["agree"]
    doc = cli_json("min-gain", "--target", "III.A.2+", "--beta", "0.524", "--json")
    assert d == doc
    assert d["global_picture"]["gain"] == 2 * d["k_min"]["value"]


def test_branches_and_gain(case):
    d = sailcone.min_gain(case, target="III.A.2+", beta=0.524, gain=1e-4, branch_spin_ratios=np.linspace(-2, 2, 21))
    assert d["global_picture"]["gain"] == 1e-4 and d["global_picture"]["target_stable"]
    assert len(d["branches"]) >= 8
    grid = set(np.linspace(-2, 2, 21))
    for b in d["branches"]:  # each branch over the grid spins where it exists
        assert len(b["k_min"]) == len(b["spin_ratio"]) <= 21
        assert set(b["spin_ratio"]) <= grid
    assert {len(b["k_min"]) for b in d["branches"] if b["id"] in ("I.A", "I.B")} == {21}


def test_robust_gain_matches_the_cli(case, tmp_path):
    box = {"tau_am": {"relative": 0.2}, "tau_sm": {"relative": 0.1}}
    f = tmp_path / "box.json"
    f.write_text(json.dumps(box))
    d = sailcone.robust_gain(case, box, 5.0, target="III.A.2+", beta=0.524)
    doc = cli_json("min-gain", "--target", "III.A.2+", "--beta", "0.524", "--uncertainty", f, "--pointing-tol", "5",
                   "--json")
    assert d["robust"]["gain"] == doc["robust"]["gain"]
    assert d["robust"]["found"] and d["robust"]["confirmation"]["confirmed"]
    assert d["robust"]["gain"] >= d["k_min"]["value"]
    assert sailcone.robust_gain(case, f, 5.0, target="III.A.2+", beta=0.524)["robust"] == d["robust"]


def test_errors_name_the_argument(case):
    with pytest.raises(ValueError, match=r"^target: unknown type 'III.A.3'; did you mean"):
        sailcone.min_gain(case, target="III.A.3", beta=0.5)
    status, _, err = cli("min-gain", "--target", "III.A.3", "--beta", "0.5", check=False)
    assert status == 2 and "--target: unknown type 'III.A.3'" in err
    with pytest.raises(ValueError, match=r"^uncertainty\.tau_am"):
        sailcone.robust_gain(case, {"tau_am": {"relative": 2.0}}, 5.0, target="III.A.2+", beta=0.524)
    with pytest.raises(ValueError, match=r"^pointing_tol_deg"):
        sailcone.robust_gain(case, {}, 200.0, target="III.A.2+", beta=0.524)


def test_angles_in_degrees_as_the_cli_takes_them(case, tmp_path):
    # Issue 30: min_gain took no beta_deg, although the CLI has --beta-deg (30 deg: 3.8107e-6 N m/rad).
    d = sailcone.min_gain(case, target="III.A.2+", beta_deg=30)
    assert d == cli_json("min-gain", "--target", "III.A.2+", "--beta-deg", "30", "--json")
    assert d["k_min"]["value"] == pytest.approx(3.8107e-6, rel=1e-4)
    assert sailcone.min_gain(case, beta_deg=30, phi_deg=180) == cli_json("min-gain", "--beta-deg", "30", "--phi-deg",
                                                                          "180", "--json")
    with pytest.raises(ValueError, match=r"^beta: give beta or beta_deg, not both"):
        sailcone.min_gain(case, target="III.A.2+", beta=0.5, beta_deg=30)
    box = {"tau_am": {"relative": 0.2}}
    assert (sailcone.robust_gain(case, box, 5.0, target="III.A.2+", beta_deg=30)["robust"]
            == sailcone.robust_gain(case, box, 5.0, target="III.A.2+", beta=float(np.radians(30)))["robust"])
