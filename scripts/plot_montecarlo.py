#!/usr/bin/python3
"""Plots a Monte Carlo campaign: scripts/plot_montecarlo.py DIR [--out FILE.png].

Reads DIR/runs.csv and DIR/summary.json written by `unthrottled montecarlo` and draws the
touchdown scatter (signed position error against vertical speed, the success region of the
scenario's criteria shaded) and histograms of position error, speed and maximum tilt.
Writes DIR/montecarlo.png unless --out is given.
"""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir")
    parser.add_argument("--out")
    args = parser.parse_args()
    with open(os.path.join(args.dir, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(args.dir, "runs.csv")) as f:
        rows = list(csv.DictReader(f))
    crit = summary["criteria"]
    target = summary["target_px_m"]
    down = [r for r in rows if r["stop_reason"] == "touchdown"]
    ok = [r for r in down if r["success"] == "1"]
    bad = [r for r in down if r["success"] != "1"]

    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    ax = axes[0][0]
    for group, color, label in ((ok, "tab:blue", "success"), (bad, "tab:red", "failure")):
        ax.scatter([float(r["px"]) - target for r in group], [float(r["vz"]) for r in group],
                   s=6, color=color, alpha=0.6, label=f"{label} ({len(group)})")
    r_max, s_max = crit["position_error_max_m"], crit["speed_max_m_s"]
    ax.add_patch(plt.Rectangle((-r_max, -s_max), 2 * r_max, s_max, color="tab:green",
                               alpha=0.12, label="|dpx| and |vz| within the criteria (|v| is judged)"))
    ax.set_xlabel("touchdown px - target [m]")
    ax.set_ylabel("touchdown vz [m/s]")
    ax.set_title(f"{summary['scenario']}: {summary['runs']} runs, success "
                 f"{100 * summary['success_rate']:.1f}%")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)

    def hist(ax, values, bound, xlabel, key, note=""):
        ax.hist(values, bins=40, color="tab:blue", alpha=0.8)
        ax.axvline(bound, color="tab:red", ls="--", label=f"criterion {bound:g}" + note)
        p = summary.get(key)
        if isinstance(p, dict):
            for name, style in (("p50", ":"), ("p95", "-."), ("p99", "-")):
                if p.get(name) is not None:
                    ax.axvline(p[name], color="k", ls=style, lw=1, label=f"{name} {p[name]:.3g}")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("runs")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)

    hist(axes[0][1], [float(r["position_error_m"]) for r in down], r_max,
         "touchdown position error [m]", "touchdown_position_error_m")
    hist(axes[1][0], [float(r["speed_m_s"]) for r in down], s_max, "touchdown speed [m/s]",
         "touchdown_speed_m_s")
    hist(axes[1][1], [float(r["max_tilt_deg"]) for r in rows], crit["tilt_max_deg"],
         "max tilt over the flight [deg]", None, " (at touchdown)")
    fig.tight_layout()
    out = args.out or os.path.join(args.dir, "montecarlo.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
