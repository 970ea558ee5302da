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


def test_the_stubs_match_the_functions():
    # Issue 30 item 4: the .pyi stubs beside the module give every public function with the
    # parameters it really takes (names and order), so that mypy --strict checks real calls.
    import ast
    import inspect
    import pathlib
    stub = ast.parse((pathlib.Path(sailcone.__file__).with_name("__init__.pyi")).read_text())
    stubbed = {n.name: [a.arg for a in n.args.args + n.args.kwonlyargs] for n in stub.body
               if isinstance(n, ast.FunctionDef)}
    classes = {n.name for n in stub.body if isinstance(n, ast.ClassDef)}
    for name in sailcone.__all__:
        obj = getattr(sailcone, name)
        if inspect.isclass(obj):
            assert name in classes, f"{name} has no stub"
            continue
        if not callable(obj):
            continue
        assert name in stubbed, f"{name} has no stub"
        if inspect.isfunction(obj):
            assert stubbed[name] == list(inspect.signature(obj).parameters), name
    assert (pathlib.Path(sailcone.__file__).with_name("py.typed")).exists()
