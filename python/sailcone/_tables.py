"""Tables of numpy columns returned by sailcone (equilibria_grid, trade)."""

import csv as _csv
import io as _io

import numpy as np


def _pandas(what):
    """pandas, or an ImportError that says how to install it (it stays optional)."""
    try:
        import pandas as pd
    except ImportError:
        raise ImportError(f"{what} needs pandas: install it (Debian: apt install python3-pandas; "
                          f"pip: pip install pandas)") from None
    return pd


class Table(dict):
    """A dict of equal-length numpy columns, also readable as attributes (``t.beta``)."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __len__(self):
        for v in self.values():
            if isinstance(v, np.ndarray):
                return len(v)
        return 0

    def __repr__(self):
        cols = ", ".join(k for k, v in self.items() if isinstance(v, np.ndarray))
        return f"<sailcone table: {len(self)} rows; {cols}>"

    #: How a 2-D column is split into 1-D ones (its name -> the names of its columns).
    split = {}

    def columns_1d(self):
        """The columns as a dict of 1-D arrays: each 2-D column split by ``split`` (or into
        ``name_0``, ``name_1``, ...)."""
        out = {}
        for k, v in self.items():
            if isinstance(v, np.ndarray) and v.ndim == 2:
                names = self.split.get(k) or [f"{k}_{i}" for i in range(v.shape[1])]
                for i, n in enumerate(names):
                    out[n] = v[:, i]
            elif isinstance(v, np.ndarray):
                out[k] = v
        return out

    def to_frame(self):
        """A pandas DataFrame of the columns, 2-D ones split (pandas is optional: an ImportError
        says how to install it)."""
        return _pandas("to_frame()").DataFrame(self.columns_1d())


class EquilibriumTable(Table):
    """Every equilibrium at every spin of a grid, one row per equilibrium.

    Columns (numpy): ``spin_index`` (row -> position in the grid given), ``spin_ratio``
    [-], ``type_code`` (index into ``sailcone.EQUILIBRIUM_IDS``; -1 unclassified),
    ``cos_beta_sign``, ``beta`` [rad], ``phi`` [rad], ``n_L`` (rows x 3, LVLH r, v, o),
    ``margins`` (rows x 2) [N m] closed-form margins in the order of the type's conditions
    (NaN when numerical), ``stable`` (bool, damped system). ``id`` and ``signed_id`` give the
    names as numpy string arrays, made once from the codes.
    """

    # As bifurcation.csv names them: n_L in LVLH (r, v, o), the margins with their unit.
    split = {"n_L": ["n_L_r", "n_L_v", "n_L_o"], "margins": ["margin_1_N_m", "margin_2_N_m"]}

    def columns_1d(self):
        out = super().columns_1d()
        out["id"] = self.id
        out["signed_id"] = self.signed_id
        return out

    @property
    def id(self):
        from . import EQUILIBRIUM_IDS
        names = np.array(EQUILIBRIUM_IDS + ("unclassified",))
        return names[self["type_code"]]

    @property
    def signed_id(self):
        ids = self.id
        sign = np.where(self["cos_beta_sign"] > 0, "+", np.where(self["cos_beta_sign"] < 0, "-", ""))
        type_iii = np.char.startswith(ids, "III")
        return np.where(type_iii, np.char.add(ids, sign), ids)

    def where(self, signed_id):
        """Boolean mask of the rows of one equilibrium, e.g. ``t.where("III.A.2+")``."""
        return self.signed_id == signed_id


def csv_columns(header, rows):
    """Columns of CSV text (a header line and row lines, as sailcone writes them) as numpy
    arrays under the file's own names: numbers as float64 (an empty cell NaN; "index" as int64),
    true/false as bool, the rest as str."""
    reader = _csv.reader(_io.StringIO(header + "".join(rows)))
    names = next(reader)
    cells = list(reader)
    out = {}
    for j, name in enumerate(names):
        values = [r[j] if j < len(r) else "" for r in cells]
        filled = [v for v in values if v != ""]
        if filled and all(v in ("true", "false") for v in filled):
            out[name] = np.array([v == "true" for v in values], dtype=bool)
            continue
        try:
            numbers = np.array([float(v) if v != "" else np.nan for v in values], dtype=np.float64)
        except ValueError:
            out[name] = np.array(values, dtype=str)
            continue
        out[name] = numbers.astype(np.int64) if name == "index" else numbers
    return out


def records_frame(columns):
    """The trade records as a pandas DataFrame when pandas is installed, else a numpy
    structured array (one field per column)."""
    try:
        import pandas as pd
    except ImportError:
        pd = None
    if pd is not None:
        return pd.DataFrame({k: v for k, v in columns.items()})
    arrays, names = [], []
    for k, v in columns.items():
        a = np.asarray(v)
        if a.dtype == object or a.dtype.kind == "U":
            a = np.asarray(v, dtype=str)
        arrays.append(a)
        names.append(k)
    return np.rec.fromarrays(arrays, names=names)
