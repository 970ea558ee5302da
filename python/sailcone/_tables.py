"""Tables of numpy columns returned by sailcone (equilibria_grid, trade)."""

import numpy as np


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


class EquilibriumTable(Table):
    """Every equilibrium at every spin of a grid, one row per equilibrium.

    Columns (numpy): ``spin_index`` (row -> position in the grid given), ``spin_ratio``
    [-], ``type_code`` (index into ``sailcone.EQUILIBRIUM_IDS``; -1 unclassified),
    ``cos_beta_sign``, ``beta`` [rad], ``phi`` [rad], ``n_L`` (rows x 3, LVLH r, v, o),
    ``margins`` (rows x 2) [N m] closed-form margins in the order of the type's conditions
    (NaN when numerical), ``stable`` (bool, damped system). ``id`` and ``signed_id`` give the
    names as numpy string arrays, made once from the codes.
    """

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
