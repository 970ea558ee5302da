"""`cmake --install` puts the package into the prefix's site-packages, importable from there."""

import os
import pathlib
import subprocess
import sys

import pytest


@pytest.mark.skipif("SAILCONE_BUILD_DIR" not in os.environ, reason="run from CTest (needs the build directory)")
def test_installed_package_imports(tmp_path):
    build = os.environ["SAILCONE_BUILD_DIR"]
    subprocess.run(["cmake", "--install", build, "--prefix", str(tmp_path)], check=True, capture_output=True)
    site = tmp_path / os.environ["SAILCONE_PYTHON_INSTALL_DIR"]
    assert (site / "__init__.py").exists()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site.parent)
    p = subprocess.run([sys.executable, "-c", "import sailcone; print(sailcone.__file__, "
                        "len(sailcone.equilibria(sailcone.paper_example(), -1.036)))"],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    path, count = p.stdout.split()
    assert pathlib.Path(path).is_relative_to(tmp_path) and count == "6"
