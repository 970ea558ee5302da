"""The Fig. 8 simulation (sun 40 deg off the orbit normal, spin setpoint 50 % high) and its
pointing error against time.

    PYTHONPATH=build/release/python python3 examples/python/simulation_pointing.py [OUT_DIR]
"""

import pathlib
import sys

import matplotlib.pyplot as plt
import numpy as np

import sailcone

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)
root = pathlib.Path(__file__).resolve().parents[2]
run = sailcone.simulate(root / "analysis" / "fig8-robust-sun-offset-spin-error.json")

fig, ax = plt.subplots(figsize=(10, 5))
ax.plot(run["t_orbits"], np.degrees(run["pointing_error"]), lw=1.2)
for tol in (2, 5, 10):
    ax.axhline(tol, color="0.7", ls=":", lw=1)
window = run["metrics"]["steady"]["window_orbits"]
ax.axvspan(run["t_orbits"][-1] - window, run["t_orbits"][-1], color="0.9", label="steady window")
ax.set_xlabel("t [orbits]")
ax.set_ylabel("pointing error to the target [deg]")
ax.set_title("Fig. 8: mean %.2f deg, ripple %.2f deg peak-to-peak" % (
    np.degrees(run["metrics"]["steady"]["mean_pointing_error"]),
    np.degrees(run["metrics"]["steady"]["ripple_peak_to_peak"])))
ax.legend()
fig.savefig(out / "fig8_pointing_error.png", dpi=120)
print("steady mean error %.3f deg" % np.degrees(run["metrics"]["steady"]["mean_pointing_error"]))
