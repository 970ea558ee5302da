"""The bifurcation diagram of Fig. 4 with matplotlib (optional dependency)."""

import numpy as np


def plot_bifurcation(result, ax=None, y="cos_beta"):
    """Draw ``result`` (sailcone.Bifurcation) on ``ax`` (a new figure when None): stable
    branches black, unstable gray, the branch ends (Eqs. 31a-f) and type I thresholds
    (57, 58) marked, type II at zero spin. ``y``: "cos_beta" or "beta" [rad]. Returns ax."""
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the machine
        raise ImportError("Bifurcation.plot needs matplotlib (Debian: python3-matplotlib)") from e
    if y not in ("cos_beta", "beta"):
        raise ValueError(f"y: must be one of cos_beta, beta, got '{y}'")
    if ax is None:
        _, ax = plt.subplots(figsize=(10, 6))
    if not result.branches and result.table is not None:
        t = result.table
        yv = np.clip(t["n_L"][:, 2], -1, 1) if y == "cos_beta" else t["beta"]
        st = t["stable"]
        ax.plot(t["spin_ratio"][~st], yv[~st], ".", color="0.6", ms=2, label="unstable")
        ax.plot(t["spin_ratio"][st], yv[st], ".", color="k", ms=2, label="stable")
    for b in result.branches:
        x, yy, st = b["spin_ratio"], b[y], b["stable"]
        # Segment i runs from sample i to i + 1 with the verdict stable[i]; runs of one verdict
        # are drawn as one line.
        i, n = 0, len(x)
        while i < n - 1:
            j = i
            while j + 1 < n - 1 and st[j + 1] == st[i]:
                j += 1
            ax.plot(x[i:j + 2], yy[i:j + 2], "-" if st[i] else "--",
                    color="k" if st[i] else "0.6", lw=1.8 if st[i] else 1.2)
            i = j + 1
        if len(x) and b["id"].startswith("III") and b["id"] != "III.B(-pi/2)":
            # A different fraction along each family, so branches sharing a region do not share a label spot.
            frac = {"III.A.1": 0.62, "III.A.2": 0.42}.get(b["id"], 0.8)
            k = min(len(x) - 1, int(frac * (len(x) - 1)))
            if b["cos_beta_sign"] < 0:
                k = len(x) - 1 - k
            ax.annotate(b["signed_id"], (x[k], yy[k]), fontsize=8, xytext=(3, 3), textcoords="offset points")
        if b.get("end_inside"):
            ax.plot([b["end_spin_ratio"]], [b["cos_beta_sign"] if y == "cos_beta" else (0 if b["cos_beta_sign"] > 0 else np.pi)],
                    "o", mfc="none", color="firebrick")
        if b.get("threshold_spin_ratio") is not None:
            yt = b["cos_beta_sign"] if y == "cos_beta" else (0 if b["cos_beta_sign"] > 0 else np.pi)
            ax.plot([b["threshold_spin_ratio"]], [yt], "s", mfc="none", color="tab:blue")
    if result.zero_spin_inside:
        ax.plot([0], [0 if y == "cos_beta" else np.pi / 2], "D", color="k", ms=5)
    ax.set_xlabel(r"$\omega_{no}/\omega_o$")
    ax.set_ylabel(r"$\cos\beta$" if y == "cos_beta" else r"$\beta$ [rad]")
    ax.set_xlim(result.spin_ratio_min, result.spin_ratio_max)
    ax.set_title("Equilibria of the sail normal vs spin (" + result.method.replace("_", " ") + ")")
    return ax
