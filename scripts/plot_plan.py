#!/usr/bin/python3
"""Draw a plan written by `unthrottled plan`: DIR/reference.csv -> DIR/plan.png.

Usage: scripts/plot_plan.py DIR [--out FILE]

Panels: the path (pz against px), the states against time and the inputs (delta_bar,
dT and the oscillation amplitude A). Angles are shown in degrees. A solid-motor plan
(columns tau, T, m) also shows its range [dT_min(t), 0] = [-(T - T a(A_max)), 0], taken from
the amplitude coupling with delta_bar = 0 as -T (1 - cos(delta_max))/2 with plan.json's
delta_max if given (else 30 deg), and marks the ignition on every time panel.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no samples")
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", help="plan directory (with reference.csv, plan.json)")
    parser.add_argument("--out", help="PNG file (default DIR/plan.png)")
    args = parser.parse_args()
    d = read_csv(os.path.join(args.dir, "reference.csv"))
    info = {}
    plan_json = os.path.join(args.dir, "plan.json")
    if os.path.exists(plan_json):
        with open(plan_json) as f:
            info = json.load(f)
    deg = 180.0 / math.pi
    t = d["t"]

    fig = plt.figure(figsize=(12, 9))
    title = info.get("scenario", args.dir)
    if info:
        title += (f"  ({info.get('transcription')}, N = {info.get('segments')}, "
                  f"{info.get('objective_kind')}, tf = {info.get('tf', 0):.3f} s, "
                  f"{info.get('iterations')} it, {info.get('solve_time_ms', 0):.0f} ms)")
    fig.suptitle(title)

    ax = fig.add_subplot(3, 2, 1)
    ax.plot(d["px"], d["pz"], "b-")
    ax.plot(d["px"][0], d["pz"][0], "go", label="start")
    ax.plot(d["px"][-1], d["pz"][-1], "rx", label="touchdown")
    ax.set_xlabel("px [m]")
    ax.set_ylabel("pz [m]")
    ax.set_title("path")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True)
    ax.legend()

    ax = fig.add_subplot(3, 2, 2)
    ax.plot(t, d["px"], label="px")
    ax.plot(t, d["pz"], label="pz")
    ax.set_ylabel("position [m]")
    ax.grid(True)
    ax.legend()

    ax = fig.add_subplot(3, 2, 3)
    ax.plot(t, d["vx"], label="vx")
    ax.plot(t, d["vz"], label="vz")
    ax.set_ylabel("velocity [m/s]")
    ax.grid(True)
    ax.legend()

    ax = fig.add_subplot(3, 2, 4)
    ax.plot(t, [v * deg for v in d["theta"]], label="theta [deg]")
    ax.plot(t, [v * deg for v in d["q"]], label="q [deg/s]")
    ax.set_ylabel("attitude")
    ax.grid(True)
    ax.legend()

    ax = fig.add_subplot(3, 2, 5)
    ax.plot(t, [v * deg for v in d["delta_bar"]], label="delta_bar")
    ax.plot(t, [v * deg for v in d["A"]], label="A")
    ax.plot(t, [(abs(b) + a) * deg for b, a in zip(d["delta_bar"], d["A"])], "k:",
            label="|delta_bar| + A")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("angle [deg]")
    ax.grid(True)
    ax.legend()

    ax = fig.add_subplot(3, 2, 6)
    ax.plot(t, d["dT"], label="dT")
    if "T" in d:
        delta_max = info.get("delta_max", math.radians(30.0))
        ax.plot(t, [-v * (1.0 - math.cos(delta_max)) / 2.0 for v in d["T"]], "k:",
                label="dT_min(t) (paper a)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("thrust increment [N]")
    ax.grid(True)
    ax.legend()

    if "ignition_time" in info:
        for axis in fig.axes[1:]:
            axis.axvline(info["ignition_time"], color="r", linestyle="--", linewidth=0.8)
        title += f"; ignition {info['ignition_time']:.3f} s at {info['ignition_altitude']:.2f} m"
        fig.suptitle(title)

    fig.tight_layout()
    out = args.out or os.path.join(args.dir, "plan.png")
    fig.savefig(out, dpi=80)
    print(out)


if __name__ == "__main__":
    main()
