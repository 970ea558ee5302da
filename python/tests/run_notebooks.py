"""Runs every notebook of examples/notebooks/ headless (nbclient, the python3 kernel) and fails
on any error, naming the notebook and the cell. The notebooks are left as they are: nothing is
written back.

    python3 run_notebooks.py SOURCE_DIR

Exit 77 (CTest: skipped) when nbclient or ipykernel is not installed (Debian python3-nbclient,
python3-ipykernel, installed by scripts/install-deps.sh).
"""
import os
import pathlib
import sys

try:
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError
    import ipykernel  # noqa: F401  (the kernel the notebooks run in)
except ImportError as e:
    print(f"SKIPPED: {e}: the notebooks did not run")
    sys.exit(77)


def main():
    src = pathlib.Path(sys.argv[1]).resolve()
    books = sorted((src / "examples" / "notebooks").glob("*.ipynb"))
    if not books:
        print("FAIL: no notebook in examples/notebooks")
        return 1
    # The kernel's own matplotlib backend (inline) puts each figure in the cell's output; a
    # backend forced for the other tests (MPLBACKEND=Agg) would draw them nowhere.
    os.environ.pop("MPLBACKEND", None)
    os.environ["SAILCONE_SOURCE_DIR"] = str(src)
    failed = 0
    for path in books:
        nb = nbformat.read(path, as_version=4)
        client = NotebookClient(nb, timeout=600, kernel_name="python3",
                                resources={"metadata": {"path": str(path.parent)}})
        try:
            client.execute()
        except CellExecutionError as e:
            failed += 1
            print(f"FAIL: {path.name}: {str(e).splitlines()[0] if str(e) else e}")
            print(e)
            continue
        figures = sum(1 for c in nb.cells if c.cell_type == "code"
                      for o in c.get("outputs", []) if "image/png" in o.get("data", {}))
        print(f"ok   {path.name}: {len(nb.cells)} cells, {figures} figures")
        if figures == 0:
            failed += 1
            print(f"FAIL: {path.name} drew no figure")
    print(f"{len(books)} notebooks, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
