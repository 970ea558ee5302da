"""sailcone.report against `sailcone report`: the same page, byte for byte."""

import pytest

import sailcone
from conftest import cli


def test_the_report_is_the_commands(analysis, tmp_path, monkeypatch):
    # The page states its date: fixed for both (SOURCE_DATE_EPOCH), they must then be the same bytes.
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    cfg = str(analysis / "fig7-potential-control.json")
    steps = []
    r = sailcone.report(cfg, tmp_path / "py", points=201, progress=lambda d, t: steps.append((d, t)))
    cli("report", cfg, "--out", tmp_path / "cli", "--points", "201")
    page = (tmp_path / "py" / "report.html").read_bytes()
    assert page == (tmp_path / "cli" / "report.html").read_bytes()
    assert r["path"] == str(tmp_path / "py" / "report.html") and r["files"][-1] == "report.html"
    assert r["simulation"] and not r["trade"] and r["figures"] >= 5
    assert steps[0][0] == 0 and steps[-1][0] == steps[-1][1]
    assert b"Verdict: target III.A.2+" in page


def test_bad_input(analysis, tmp_path):
    with pytest.raises(ValueError, match=r"^config: the report reads a config file"):
        sailcone.report({"case": 1}, tmp_path)
    with pytest.raises(ValueError, match=r"^points: must be in \[2, 100000\], got 1"):
        sailcone.report(analysis / "paper-example.json", tmp_path, points=1)
    with pytest.raises(ValueError, match=r"^threads: must be an integer in \[1, 1024\]"):
        sailcone.report(analysis / "paper-example.json", tmp_path, threads=0)
