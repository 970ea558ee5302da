"""Shared helpers: the command-line tool (the C++ results to compare with) and the sources."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("SAILCONE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SAILCONE_CLI", str(SOURCE_DIR / "build" / "release" / "sailcone"))


def cli(*args, check=True):
    """Runs the sailcone executable; returns (exit status, stdout, stderr)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        raise AssertionError(f"sailcone {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args)[1])


@pytest.fixture
def analysis():
    return SOURCE_DIR / "analysis"


@pytest.fixture
def case():
    import sailcone
    return sailcone.paper_example()


@pytest.fixture
def no_pandas(monkeypatch):
    """An interpreter without pandas: importing it raises ImportError (pandas is optional)."""
    import builtins
    real = builtins.__import__

    def refuse(name, *a, **k):
        if name == "pandas":
            raise ImportError("no pandas here")
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", refuse)


def assert_frame_is_csv(frame, path):
    """A DataFrame against the CSV file the command wrote: the same columns in the same order,
    the same rows, and every cell the file's (read back exactly: round_trip, empty cells NaN)."""
    import numpy as np
    import pandas as pd
    csv = pd.read_csv(path, keep_default_na=False, na_values=[""], float_precision="round_trip")
    assert list(frame.columns) == list(csv.columns) and len(frame) == len(csv)
    for name in csv.columns:
        a, b = frame[name].to_numpy(), csv[name].to_numpy()
        if a.dtype.kind == "f":
            assert np.array_equal(a, b.astype(float), equal_nan=True), name
        elif a.dtype.kind == "b":
            assert [bool(x) for x in a] == [str(x).lower() == "true" for x in b], name
        elif a.dtype.kind in "iu":
            assert list(a) == list(b), name
        else:
            assert [str(x) for x in a] == ["" if isinstance(x, float) and np.isnan(x) else str(x) for x in b], name
    return csv
