"""sailcone.verify against `sailcone verify --json`."""

import pytest

import sailcone
from conftest import cli_json


def test_grid_totals_match_the_cli(case):
    doc = cli_json("verify", "--points", "41", "--json")
    r = sailcone.verify(case, points=41)
    assert r["totals"] == doc["totals"]
    assert r["totals"]["disagreements"] == 0 and r["totals"]["closed_form_only"] == 0


def test_random_mode_and_bad_mode(case):
    r = sailcone.verify(case, mode="random", random_sets=5, seed=3)
    assert r["totals"]["spins"] == 5 * 4
    with pytest.raises(ValueError, match="^mode: must be one of grid, random, got 'both'"):
        sailcone.verify(case, mode="both")
