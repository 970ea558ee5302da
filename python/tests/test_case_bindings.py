"""sailcone.Case: the same cases, derived quantities and messages as the command line."""

import json
import math

import pytest

import sailcone
from conftest import cli, cli_json


def test_paper_example_params_match_the_cli(case):
    doc = cli_json("params", "--json")
    assert case.params() == doc["derived"]
    assert case.source == "physical"
    # Eq. (17) for the paper example, against the independent reference of the C++ tests.
    assert case.coefficients["tau_am"] == pytest.approx(1.2207536470157375e-05, rel=1e-12)
    assert case.coefficients["orbit_rate"] == pytest.approx(0.0010602064484506297, rel=1e-12)


def test_from_file_and_from_dict_agree(analysis):
    a = sailcone.Case.from_file(analysis / "paper-example.json")
    b = sailcone.Case.from_dict(json.loads((analysis / "paper-example.json").read_text()))
    assert a.coefficients == b.coefficients == sailcone.paper_example().coefficients
    assert b.origin == "<dict>"


def test_bad_value_gives_the_cli_message(tmp_path, analysis):
    cfg = json.loads((analysis / "paper-example.json").read_text())
    cfg["sailcraft"]["specular_fraction"] = 1.3
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(cfg))
    status, _, err = cli("params", "--config", f, check=False)
    assert status == 2
    message = err.strip().removeprefix("sailcone: error: ")
    assert message == "sailcraft.specular_fraction: must be in [0, 1], got 1.3"
    with pytest.raises(ValueError) as e:
        sailcone.Case.from_dict(cfg)
    assert str(e.value) == message
    with pytest.raises(ValueError) as e2:
        sailcone.Case.from_file(f)
    assert str(e2.value) == message


def test_nan_unknown_keys_and_missing_files(analysis):
    cfg = json.loads((analysis / "paper-example.json").read_text())
    cfg["orbit"]["altitude"] = math.nan
    with pytest.raises(ValueError, match=r"orbit\.altitude"):
        sailcone.Case.from_dict(cfg)
    cfg = json.loads((analysis / "paper-example.json").read_text())
    cfg["orbit"]["altitud"] = 700e3
    with pytest.raises(ValueError, match=r"did you mean 'altitude'"):
        sailcone.Case.from_dict(cfg)
    with pytest.raises(FileNotFoundError):
        sailcone.Case.from_file(analysis / "no-such-case.json")
    with pytest.raises(ValueError, match="keys must be strings"):
        sailcone.Case.from_dict({1: 2})
