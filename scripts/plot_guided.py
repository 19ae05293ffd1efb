#!/usr/bin/python3
"""Plots a guided flight written by `unthrottled fly SCENARIO --dispersed-run K`: the
pre-flight and re-planned references over the flown path, the open-loop flight of the same
draw, and the thrust-scale estimate of each re-plan. Usage: plot_guided.py FLY_DIR."""
import argparse
import csv
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) if k != "status" else r[k] for r in rows] for k in rows[0]} if rows else {}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("dir")
    args = parser.parse_args()
    plan = read(os.path.join(args.dir, "plan", "reference.csv"))
    guided = read(os.path.join(args.dir, "guided", "trajectory.csv"))
    open_loop = read(os.path.join(args.dir, "guided", "open_loop_trajectory.csv"))
    replans = read(os.path.join(args.dir, "guided", "replans.csv"))
    fig, (ax_path, ax_k) = plt.subplots(1, 2, figsize=(12, 4.5))
    ax_path.plot(plan["px"], plan["pz"], "k--", label="pre-flight plan")
    ax_path.plot(open_loop["px"], open_loop["pz"], color="tab:red", label="flown open-loop")
    ax_path.plot(guided["px"], guided["pz"], color="tab:blue", label="flown guided")
    if replans:
        t, px, pz = guided["t"], guided["px"], guided["pz"]
        for ta, applied in zip(replans["t_active"], replans["applied"]):
            if applied:
                i = min(range(len(t)), key=lambda k: abs(t[k] - ta))
                ax_path.plot(px[i], pz[i], "o", color="tab:blue", ms=4)
    ax_path.set_xlabel("px [m]")
    ax_path.set_ylabel("pz [m]")
    ax_path.set_title("path (dots: a re-plan takes over)")
    ax_path.legend()
    ax_path.grid(True)
    if replans:
        ax_k.errorbar(replans["t"], replans["thrust_scale"], yerr=replans["thrust_scale_sigma"],
                      fmt="o-", label="thrust scale estimate")
        failed = [(t, k) for t, k, s in zip(replans["t"], replans["thrust_scale"], replans["status"])
                  if s != "solved"]
        if failed:
            ax_k.plot(*zip(*failed), "x", color="tab:red", ms=9, label="re-plan failed (kept)")
        if "burn_time_stretch" in replans and any(s != 1.0 for s in replans["burn_time_stretch"]):
            ax_k.errorbar(replans["t"], replans["burn_time_stretch"],
                          yerr=replans["burn_time_stretch_sigma"], fmt="s--",
                          label="burn-time stretch estimate (solid motor)")
    ax_k.set_xlabel("t [s]")
    ax_k.set_ylabel("k = (T/m) / (T_nom/m_nom); s")
    ax_k.set_title("estimate at each re-plan")
    ax_k.legend()
    ax_k.grid(True)
    fig.tight_layout()
    out = os.path.join(args.dir, "guided.png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
