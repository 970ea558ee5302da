"""The package's namespace is its API (issue 30 item 4): every name of __all__ exists, nothing
public is missing from it (no np, re or functools), and importing from an interpreter that
cannot load the module says which interpreter it was built for."""

import subprocess
import sys

import sailcone


def test_the_namespace_is_all_and_all_is_the_namespace():
    public = {n for n in dir(sailcone) if not n.startswith("_")}
    assert set(sailcone.__all__) <= set(dir(sailcone)) | {"__version__"}
    assert public <= set(sailcone.__all__), sorted(public - set(sailcone.__all__))
    for leaked in ("np", "re", "functools", "sys"):
        assert not hasattr(sailcone, leaked), leaked


def test_a_missing_numpy_names_the_interpreter_it_was_built_for():
    # numpy hidden (None in sys.modules makes its import fail) as on an interpreter without it.
    code = "import sys; sys.modules['numpy'] = None; import sailcone"
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert p.returncode != 0
    assert "ImportError: sailcone was built for " in p.stderr, p.stderr
    assert sys.executable in p.stderr and "python3-numpy" in p.stderr, p.stderr
