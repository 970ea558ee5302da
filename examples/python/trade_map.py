"""A small trade study over altitude and c.m. offset, and a map of the target's k_min from the
records' DataFrame.

    PYTHONPATH=build/release/python python3 examples/python/trade_map.py [OUT_DIR]
"""

import json
import pathlib
import sys

import matplotlib.pyplot as plt
import numpy as np

import sailcone

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)
root = pathlib.Path(__file__).resolve().parents[2]
config = json.loads((root / "analysis" / "trade-paper-design.json").read_text())
config["trade"]["sweep"]["altitude"]["count"] = 11
config["trade"]["sweep"]["cm_offset"]["count"] = 10

records, summary = sailcone.trade(config)
grid = records.pivot(index="cm_offset_m", columns="altitude_m", values="target_k_min_N_m_per_rad")
fig, ax = plt.subplots(figsize=(9, 6))
mesh = ax.pcolormesh(grid.columns / 1e3, grid.index, grid.values, shading="nearest")
fig.colorbar(mesh, label=r"$k_{min}$ of III.A.2 at 30 deg [N m/rad]")
ax.set_xlabel("altitude [km]")
ax.set_ylabel("c.m. offset r_c [m]")
ax.set_title(f"{summary['points']} design points; stable classes: {summary['stable_class_counts']}", fontsize=9)
fig.savefig(out / "trade_k_min_map.png", dpi=120)
print(records[["altitude_m", "cm_offset_m", "class", "target_k_min_N_m_per_rad"]].head())
print("least k_min:", summary["target"]["least_k_min"]["k_min"], "N m/rad at point", summary["target"]["least_k_min"]["index"])
