"""sailcone.equilibria and equilibria_grid against the command line's JSON (the C++ results)."""

import numpy as np
import pytest

import sailcone
from conftest import cli_json


def test_equilibria_match_the_cli_document(case):
    doc = cli_json("equilibria", "--spin", "-1.036", "--json")
    eqs = sailcone.equilibria(case, -1.036)
    assert len(eqs) == len(doc["equilibria"]) == 6  # Sec. V.B
    for e, j in zip(eqs, doc["equilibria"]):
        assert e.type == j["type"] and e.id == j["id"]
        assert e.cos_beta_sign == j["cos_beta_sign"]
        assert e.beta == j["beta"] and e.phi == j["phi"]
        assert isinstance(e.n_L, np.ndarray) and e.n_L.shape == (3,)
        assert list(e.n_L) == j["n_L"]
        assert e.margins == j["margins"]
        assert e.verdict == j["verdict"] and e.stable == j["stable"]
        assert e.method == "closed_form"
    # Fact (iii): III.A.1- at beta = 2.0604 rad, stable.
    a1 = next(e for e in eqs if e.signed_id == "III.A.1-")
    assert a1.beta == pytest.approx(2.060440112184, abs=1e-9) and a1.stable


def test_verify_adds_the_numerical_check(case):
    for e in sailcone.equilibria(case, -1.036, verify=True):
        assert e.numerical["found"] and e.numerical["agree"]
        assert e.numerical["location_error"] < 1e-6


def test_grid_rows_are_the_equilibria_at_each_spin(case):
    spins = np.linspace(-3.0, 3.0, 61)
    t = sailcone.equilibria_grid(case, spins)
    assert t.method == "closed_form"
    n = len(t)
    assert t["spin_ratio"].dtype == np.float64 and t["beta"].shape == (n,)
    assert t["n_L"].shape == (n, 3) and t["margins"].shape == (n, 2)
    assert t["stable"].dtype == np.bool_ and t["type_code"].dtype == np.int8
    for i in (0, 13, 30, 47, 60):
        rows = np.flatnonzero(t["spin_index"] == i)
        eqs = sailcone.equilibria(case, spins[i])
        assert len(rows) == len(eqs)
        for r, e in zip(rows, eqs):
            assert t.signed_id[r] == e.signed_id
            assert t["beta"][r] == e.beta and t["phi"][r] == e.phi
            assert list(t["n_L"][r]) == list(e.n_L)
            assert list(t["margins"][r]) == list(e.margins.values())
            assert bool(t["stable"][r]) == e.stable
    assert np.all(t.where("I.A") == (t.id == "I.A"))


def test_grid_refuses_bad_spins(case):
    with pytest.raises(ValueError, match=r"^spin_ratios\[2\]: must be a finite number"):
        sailcone.equilibria_grid(case, [0.0, 1.0, np.nan])
    with pytest.raises(ValueError, match="one-dimensional"):
        sailcone.equilibria_grid(case, np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"^damping_gain:"):
        sailcone.equilibria(case, 1.0, damping_gain=-1.0)


def test_help_reads_like_the_readme():
    doc = sailcone.equilibria.__doc__
    for word in ("spin_ratio", "omega_no/omega_o", "[rad]", "Eqs. 28-31", "damping_gain"):
        assert word in doc
    assert "numpy" in sailcone.equilibria_grid.__doc__


def test_a_grid_goes_into_pandas_with_its_vectors_split(request):
    # Issue 30: pd.DataFrame(equilibria_grid(...)) failed on the 2-D n_L and margins; to_frame()
    # splits them under bifurcation.csv's names.
    pd = pytest.importorskip("pandas")
    t = sailcone.equilibria_grid(sailcone.paper_example(), np.linspace(-2.0, 2.0, 9))
    f = t.to_frame()
    assert isinstance(f, pd.DataFrame) and len(f) == len(t)
    for name in ("n_L_r", "n_L_v", "n_L_o", "margin_1_N_m", "margin_2_N_m", "id", "signed_id", "beta", "stable"):
        assert name in f.columns, name
    assert np.array_equal(f["n_L_o"].to_numpy(), t.n_L[:, 2])
    assert list(f["signed_id"]) == list(t.signed_id)
    request.getfixturevalue("no_pandas")  # from here on, pandas cannot be imported
    with pytest.raises(ImportError, match="python3-pandas"):
        t.to_frame()
