"""sailcone.linearize and sailcone.root_locus against the command line (the same documents)
and against what the arrays must satisfy (A = A_open - B K, the eigenvalues of A)."""

import numpy as np
import pytest

import sailcone
from conftest import cli_json


def relclose(a, b, rel=1e-12):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return np.all(np.abs(a - b) <= rel * np.maximum(np.abs(b), np.max(np.abs(b))))


def test_linearize_returns_the_models_as_arrays_and_the_clis_document(analysis):
    cfg = analysis / "fig7-potential-control.json"
    r = sailcone.linearize(str(cfg), target="III.A.2+")
    doc = cli_json("linearize", cfg, "--target", "III.A.2+", "--json")
    assert len(r["equilibria"]) == 1
    e = r["equilibria"][0]
    assert e["id"] == "III.A.2+" and e["stable"]
    assert e["A"].shape == (4, 4) and e["B"].shape == (4, 2) and e["C"].shape == (2, 4)
    assert np.allclose(e["A"], e["A_open"] - e["B"] @ e["K"], rtol=0, atol=1e-8 * np.abs(e["A"]).max())
    mine = doc["equilibria"][0]["model"]
    for key in ("A", "B", "C", "D", "A_open", "K"):
        assert relclose(e[key], np.array(mine[key])), key
    ev = np.sort_complex(np.linalg.eigvals(e["A"]))
    assert np.allclose(np.sort_complex(e["modes"]["eigenvalue"]), ev, rtol=1e-9, atol=0)
    assert list(e["modes"]["name"]).count("nutation") == 2
    assert r["document"]["schema"] == "sailcone.linear"
    assert r["document"]["equilibria"][0]["modes"] == doc["equilibria"][0]["modes"]


def test_root_locus_crossing_matches_the_cli(analysis):
    cfg = analysis / "fig7-potential-control.json"
    r = sailcone.root_locus(str(cfg), "potential_gain", 1e-7, 1e-3, points=40)
    doc = cli_json("root-locus", cfg, "--gain", "potential_gain", "--from", "1e-7", "--to", "1e-3", "--points", "40",
                   "--json")
    assert r["eigenvalues"].shape == (40, 4)
    assert len(r["crossings"]) == 1 and r["crossings"][0]["kind"] == "real"
    assert abs(r["crossings"][0]["gain"] - doc["crossings"][0]["gain"]) <= 1e-12 * doc["crossings"][0]["gain"]
    assert np.allclose(r["gain"], [p["gain"] for p in doc["points"]], rtol=1e-15, atol=0)


def test_bad_arguments_raise_value_error_naming_them(analysis):
    cfg = str(analysis / "fig7-potential-control.json")
    with pytest.raises(ValueError, match="^gain:"):
        sailcone.root_locus(cfg, "damping", 1e-4, 1e-2)
    with pytest.raises(ValueError, match="^target: no equilibrium"):
        sailcone.linearize(cfg, target="II.A.1")


def test_the_results_print_and_tabulate_as_the_commands(analysis, tmp_path):
    from conftest import cli
    pd = pytest.importorskip("pandas")
    cfg = analysis / "fig7-potential-control.json"
    lin = sailcone.linearize(cfg)
    assert isinstance(lin, sailcone.Linearization) and lin.equilibria is lin["equilibria"]
    assert cli("linearize", cfg, "--out", tmp_path / "l")[1].startswith(repr(lin))
    modes = pd.read_csv(tmp_path / "l" / "modes.csv", keep_default_na=False, na_values=[""])
    assert list(lin.to_frame().columns) == list(modes.columns) and len(lin.to_frame()) == len(modes)
    rl = sailcone.root_locus(cfg, "damping_gain", 1e-4, 1e-1, points=30)
    assert isinstance(rl, sailcone.RootLocus)
    args = ("root-locus", cfg, "--gain", "damping_gain", "--from", "1e-4", "--to", "1e-1", "--points", "30")
    assert cli(*args, "--out", tmp_path / "r")[1].startswith(repr(rl))
    table = pd.read_csv(tmp_path / "r" / "root_locus.csv", keep_default_na=False, na_values=[""])
    assert list(rl.to_frame().columns) == list(table.columns) and len(rl.to_frame()) == len(table)
