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
