"""sailcone.trade against `sailcone trade` (records and summary), and Ctrl-C."""

import _thread
import json
import threading

import numpy as np
import pytest

import sailcone
from conftest import assert_frame_is_csv, cli


def small(analysis, altitudes=6, offsets=5):
    cfg = json.loads((analysis / "trade-paper-design.json").read_text())
    cfg["trade"]["sweep"]["altitude"]["count"] = altitudes
    cfg["trade"]["sweep"]["cm_offset"]["count"] = offsets
    return cfg


def test_records_and_summary_match_the_cli(analysis, tmp_path):
    cfg = small(analysis)
    f = tmp_path / "t.json"
    f.write_text(json.dumps(cfg))
    records, summary = sailcone.trade(f, threads=2)
    cli("trade", f, "--out", tmp_path / "out", "--threads", "2")
    doc = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary == doc
    lines = (tmp_path / "out" / "points.jsonl").read_text().splitlines()[1:]
    assert len(records) == len(lines) == 30
    # Issue 30: the columns are exactly points.csv's, under its names (with their units), and
    # every cell is the file's: the same text, read the same way.
    csv = assert_frame_is_csv(records, tmp_path / "out" / "points.csv")
    assert len(csv.columns) > 40
    for i, line in enumerate(lines):
        rec = json.loads(line)
        row = records.iloc[i]
        assert row["index"] == rec["index"] == i
        assert row["altitude_m"] == rec["inputs"]["altitude"]
        assert row["cm_offset_m"] == rec["inputs"]["cm_offset"]
        assert row["tau_am_N_m"] == rec["coefficients"]["tau_am"]
        assert row["class"] == rec["class"]
        assert row["target_k_min_N_m_per_rad"] == rec["target"]["k_min"]


def test_structured_array_without_pandas(analysis, no_pandas):
    records, _ = sailcone.trade(small(analysis, 3, 2))
    assert isinstance(records, np.recarray)
    assert records.dtype.names[:2] == ("index", "altitude_m")
    assert records["altitude_m"].dtype == np.float64 and len(records) == 6


def test_ctrl_c_and_bad_input(analysis):
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sailcone.trade(small(analysis, 400, 400), threads=2)
    timer.cancel()
    cfg = small(analysis)
    cfg["trade"]["sweep"]["altitude"]["count"] = 0
    with pytest.raises(ValueError, match=r"^trade\.sweep\.altitude\.count"):
        sailcone.trade(cfg)
    with pytest.raises(ValueError, match=r"^threads: must be an integer in \[1, 1024\]"):
        sailcone.trade(small(analysis), threads=0)
