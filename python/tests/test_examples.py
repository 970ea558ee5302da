"""The examples under examples/python run headless and write their figures."""

import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = {"fig4_and_min_gain.py": ["fig4.png", "min_gain_branches.png"],
            "trade_map.py": ["trade_k_min_map.png"],
            "simulation_pointing.py": ["fig8_pointing_error.png"]}


@pytest.mark.parametrize("script", sorted(EXAMPLES))
def test_example_runs(script, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "python" / script), str(tmp_path)],
                       capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    for f in EXAMPLES[script]:
        assert (tmp_path / f).stat().st_size > 5000, f
