#!/usr/bin/env python3
"""The solar-cycle study: the paper's design and the three mission presets over the solar cycle.

For each design (analysis/paper-example.json, nanosail-d2.json, lightsail-2.json, acs3.json) its
density is taken from the NRLMSISE-00 atmosphere (environment.atmosphere "nrlmsise00"; the orbit
as the design places it) at solar activity F10.7 = F10.7A from 65 to 250 sfu, Ap on the line
through the ECSS long-term levels (minimum 65/0, mean 140/15, maximum 250/45). At each activity,
with the sailcone CLI only:
  * `sailcone bifurcation`: which type III branches exist, their closed-form stability and
    their far ends (Eqs. 31a-f, in omega_no/omega_o);
  * `sailcone min-gain --target III.A.2+ --beta-deg 30 --json`: k_min of the orbit-raising target;
  * `sailcone trade` at the three levels: equilibria at omega_no/omega_o = -1 with their
    verdicts and raising rates, the target's raising rate.
Writes DIR/solar_cycle.csv (one row per design and activity), DIR/levels.json (the three
levels in full), DIR/solar_cycle_k_min.png/.svg and DIR/solar_cycle_branch_ends.png/.svg.

Usage: analysis/solar-cycle.py [--sailcone PATH] [--out DIR] [--points N]
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DESIGNS = ["paper-example", "nanosail-d2", "lightsail-2", "acs3"]
LEVELS = {"minimum": (65.0, 0.0), "mean": (140.0, 15.0), "maximum": (250.0, 45.0)}
ENDS = ["31a", "31b", "31c", "31d", "31e", "31f"]


def ap_at(f107):
    """Ap on the piecewise-linear path through the three levels."""
    (f0, a0), (f1, a1), (f2, a2) = LEVELS["minimum"], LEVELS["mean"], LEVELS["maximum"]
    if f107 <= f1:
        return a0 + (a1 - a0) * (f107 - f0) / (f1 - f0)
    return a1 + (a2 - a1) * (f107 - f1) / (f2 - f1)


def design_at(name, f107):
    with open(os.path.join(HERE, name + ".json"), encoding="utf-8") as f:
        c = json.load(f)
    env = c["environment"]
    for key in ("density", "atmosphere", "harris_priester_exponent", "extrapolate_above_table"):
        env.pop(key, None)
    env["atmosphere"] = "nrlmsise00"
    env["solar_activity"] = {"f107": f107, "f107a": f107, "ap": round(ap_at(f107), 6)}
    c.pop("simulation", None)
    return c


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in (0, 1):
        sys.exit(f"{' '.join(cmd)}: exit {r.returncode}\n{r.stderr}")
    return r


def study_point(sailcone, tmp, name, f107):
    cfg = os.path.join(tmp, f"{name}-{f107:g}.json")
    with open(cfg, "w", encoding="utf-8") as f:
        json.dump(design_at(name, f107), f)
    out = os.path.join(tmp, "bif")
    run([sailcone, "bifurcation", "--config", cfg, "--out", out, "--points", "201", "--force"])
    with open(os.path.join(out, "bifurcation.json"), encoding="utf-8") as f:
        bif = json.load(f)
    row = {"design": name, "f107": f107, "f107a": f107, "ap": ap_at(f107),
           "density_kg_per_m3": bif["case"]["environment"]["density"],
           # The ratio's own key in the document (a KeyError here, not an empty column, if it moves).
           "tau_am_ratio": bif["derived"]["ratios"]["tau_am/(omega_o^2 I_n)"]}
    for b in bif["branches"]:
        end = b["end_equation"]
        if end not in ENDS:
            continue
        lo, hi = b["spin_ratio_interval"] if b["exists_for_some_spin"] else (None, None)
        far = None if lo is None else (lo if abs(lo) > abs(hi) else hi)
        row[f"end_{end}"] = far
        row[f"verdict_{end}"] = b["verdict"] if b["exists_for_some_spin"] else "none"
    mg = run([sailcone, "min-gain", "--config", cfg, "--target", "III.A.2+", "--beta-deg", "30", "--json"])
    try:
        row["k_min_N_m_per_rad"] = json.loads(mg.stdout)["k_min"]["value"]
    except (ValueError, KeyError):
        row["k_min_N_m_per_rad"] = None
    return row


def level_trade(sailcone, tmp, name):
    """At each level (its own Ap): a one-point trade at omega_no/omega_o = -1 with the target."""
    levels = {}
    for level in ("minimum", "mean", "maximum"):
        c = design_at(name, LEVELS[level][0])
        c["environment"]["solar_activity"] = {"level": level}
        c["trade"] = {"sweep": {"spin_ratio": -1.0, "target_beta_deg": 30.0}, "target": "III.A.2"}
        cfg = os.path.join(tmp, f"{name}-{level}-trade.json")
        with open(cfg, "w", encoding="utf-8") as f:
            json.dump(c, f)
        out = os.path.join(tmp, f"{name}-{level}-trade")
        run([sailcone, "trade", cfg, "--out", out, "--force", "--threads", "1"])
        with open(os.path.join(out, "points.jsonl"), encoding="utf-8") as f:
            rec = [json.loads(line) for line in f if line.strip()][1]
        levels[level] = {"inputs": rec["inputs"], "equilibria": rec.get("equilibria"),
                         "best_raising": rec.get("best_raising"), "target": rec.get("target")}
    return levels


class Progress:
    """A progress line with the time left, on standard error when it is a terminal (as the
    sailcone commands draw theirs); silent otherwise, so that logs and CI stay clean."""

    def __init__(self, total):
        self.total, self.done, self.start = total, 0, time.monotonic()
        self.on = sys.stderr.isatty()

    def step(self, what):
        self.done += 1
        if not self.on:
            return
        spent = time.monotonic() - self.start
        left = spent / self.done * (self.total - self.done)
        width = 30
        bar = "#" * (width * self.done // self.total)
        sys.stderr.write(f"\r[{bar:<{width}}] {self.done}/{self.total} {what:<28.28} {left:5.0f} s left")
        if self.done == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def gnuplot(script):
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sailcone", default=os.environ.get("SAILCONE", "sailcone"))
    ap.add_argument("--out", default="out/solar-cycle")
    ap.add_argument("--points", type=int, default=38, help="activities from 65 to 250 sfu")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    grid = [65.0 + (250.0 - 65.0) * i / (a.points - 1) for i in range(a.points)]
    rows, levels = [], {}
    progress = Progress(len(DESIGNS) * (len(grid) + 1))
    with tempfile.TemporaryDirectory() as tmp:
        for name in DESIGNS:
            for f107 in grid:
                rows.append(study_point(a.sailcone, tmp, name, f107))
                progress.step(f"{name}, F10.7 {f107:.0f}")
            levels[name] = level_trade(a.sailcone, tmp, name)
            progress.step(f"{name}, the three levels")
    fields = ["design", "f107", "f107a", "ap", "density_kg_per_m3", "tau_am_ratio", "k_min_N_m_per_rad"]
    fields += [f"end_{e}" for e in ENDS] + [f"verdict_{e}" for e in ENDS]
    tmp_csv = os.path.join(a.out, "solar_cycle.csv.tmp")
    with open(tmp_csv, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in fields})
    os.replace(tmp_csv, os.path.join(a.out, "solar_cycle.csv"))
    tmp_json = os.path.join(a.out, "levels.json.tmp")
    with open(tmp_json, "w", encoding="utf-8") as f:
        json.dump({"levels": {k: {"f107": v[0], "f107a": v[0], "ap": v[1]} for k, v in LEVELS.items()},
                   "designs": levels}, f, indent=1)
    os.replace(tmp_json, os.path.join(a.out, "levels.json"))
    # Plots: one data file per design, columns as in the CSV.
    for name in DESIGNS:
        with open(os.path.join(a.out, f".{name}.dat"), "w", encoding="utf-8") as f:
            for r in rows:
                if r["design"] != name:
                    continue
                vals = [r["f107"], r.get("k_min_N_m_per_rad")] + [r.get(f"end_{e}") for e in ENDS]
                f.write(" ".join("NaN" if v is None else repr(float(v)) for v in vals) + "\n")
    # The house style (plots/style.gp, the one every sailcone figure loads), one Okabe & Ito colour
    # per design and per branch end, the keys beside the plots instead of on their curves.
    style = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "plots", "style.gp")
    palette = ["#000000", "#E69F00", "#56B4E9", "#009E73", "#F0E442", "#0072B2", "#D55E00", "#CC79A7"]
    # A design whose k_min is 0 at every activity (stable without control) has no point on the
    # log axis: its key says so instead of leaving it out silently.
    zero = {n for n in DESIGNS
            if all((r.get("k_min_N_m_per_rad") or 0.0) == 0.0 for r in rows if r["design"] == n)}
    for term, ext in (("pngcairo size 1000,640 font ',11'", "png"), ("svg size 1000,640 font ',11'", "svg")):
        plots = ", ".join(
            (f"NaN with lines lc rgb '{palette[i]}' title '{n} (k_{{min}} = 0: stable without control)'" if n in zero
             else f"'{a.out}/.{n}.dat' using 1:($2 > 0 ? $2 : NaN) with linespoints lc rgb '{palette[i]}' pt {5 + i} "
                  f"title '{n}'")
            for i, n in enumerate(DESIGNS))
        gnuplot(f"set terminal {term}\nset output '{a.out}/solar_cycle_k_min.{ext}'\nload '{style}'\n"
                f"set logscale y\nset format y '10^{{%L}}'\n"
                f"set title 'k_{{min}} of III.A.2+ at {{/Symbol b}} = 30° against solar activity (NRLMSISE-00)'\n"
                f"set xlabel 'F10.7 = F10.7A [sfu]'\nset ylabel 'k_{{min}} [N m/rad]'\n"
                f"set key outside below center horizontal maxcols 2\nplot {plots}\n")
        panels = []
        for n in DESIGNS:
            lines = ", ".join(f"'{a.out}/.{n}.dat' using 1:{3 + i} with lines lw 2 lc rgb '{palette[i + 1]}' "
                              f"title '({e})'" for i, e in enumerate(ENDS))
            panels.append(f"set title '{n}'\nplot {lines}\n")
        gnuplot(f"set terminal {term}\nset output '{a.out}/solar_cycle_branch_ends.{ext}'\nload '{style}'\n"
                f"set multiplot layout 2,2 title 'type III branch ends (Eqs. 31a-f) against F10.7'\n"
                f"set xlabel 'F10.7 [sfu]'\nset ylabel '{{/Symbol w}}_{{no}} / {{/Symbol w}}_o'\n"
                f"set key outside right top vertical font ',9'\n"
                + "".join(panels) + "unset multiplot\n")
    for n in sorted(zero):
        print(f"{n}: k_min = 0 at every activity (stable without control): no curve on the log axis, said in its key")
    for name in DESIGNS:
        os.remove(os.path.join(a.out, f".{name}.dat"))
    print(f"wrote {a.out}/solar_cycle.csv, levels.json, solar_cycle_k_min.png/.svg, solar_cycle_branch_ends.png/.svg")


if __name__ == "__main__":
    main()
