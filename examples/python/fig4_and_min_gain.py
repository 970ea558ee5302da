"""Fig. 4 (every equilibrium against spin) and k_min along every branch, with matplotlib.

    PYTHONPATH=build/release/python python3 examples/python/fig4_and_min_gain.py [OUT_DIR]
"""

import pathlib
import sys

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

import sailcone

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)
case = sailcone.paper_example()

diagram = sailcone.bifurcation(case, points=2001)
ax = diagram.plot()
ax.figure.savefig(out / "fig4.png", dpi=120)
thresholds = diagram.type_i_thresholds
assert thresholds is not None  # the closed forms' diagram (None from the numerical engine)
print("Fig. 4:", diagram, "- I.A stable above", round(thresholds["I.A"]["stable_above"], 4))

spins = np.linspace(-3.0, 3.0, 601)
gains = sailcone.min_gain(case, target="III.A.2+", beta=0.524, branch_spin_ratios=spins)
fig, ax = plt.subplots(figsize=(10, 6))
for b in gains["branches"]:
    k = np.array(b["k_min"], dtype=float)
    k[k <= 0] = np.nan  # stable without control: no point on a log axis
    if np.isfinite(k).any():
        ax.semilogy(b["spin_ratio"], k, label=b["id"] + ("+" if b["cos_beta_sign"] > 0 else "-"))
ax.axvline(gains["target"]["spin_ratio"], color="k", ls=":", lw=1)
ax.set_xlabel(r"$\omega_{no}/\omega_o$")
ax.set_ylabel(r"$k_{min}$ [N m/rad]")
ax.set_title(f"k_min along every branch; target III.A.2+ at beta = 0.524: {gains['k_min']['value']:.4g} N m/rad")
ax.legend(fontsize=8)
fig.savefig(out / "min_gain_branches.png", dpi=120)
print("k_min of III.A.2+ at beta = 0.524:", gains["k_min"]["value"], "N m/rad, binding", gains["k_min"]["closed_form"]["binding_condition"])
print("backend:", matplotlib.get_backend())
