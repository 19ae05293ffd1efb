#!/usr/bin/python3
"""Plot spatial closed-loop runs written by `unthrottled simulate` on a spatial scenario.

    scripts/plot_spatial.py DIR [DIR ...] [--plan REFERENCE.csv] [--out OUTDIR]

Each DIR holds trajectory.csv and summary.json of one model (`simulate`, or a model's folder
of `fly`). Writes OUTDIR/path.png (the 3-D path and the ground track, setpoint marked) and
OUTDIR/attitude.png (tilt and roll, both gimbal angles with their means, the thrust
increment and the amplitude against time). With --plan (a spatial `plan`'s reference.csv,
e.g. fly's DIR/plan/reference.csv) the planned path, tilt and mean angles are drawn too.
OUTDIR defaults to the first DIR.
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DEG = 180 / math.pi
STYLES = {"full": dict(color="C0", lw=1.0), "averaged": dict(color="k", lw=1.2, ls="--"),
          "actuator": dict(color="C3", lw=0.9, alpha=0.8)}


def load(directory):
    csv = os.path.join(directory, "trajectory.csv")
    summary = os.path.join(directory, "summary.json")
    if not os.path.exists(csv) or not os.path.exists(summary):
        sys.exit(f"plot_spatial.py: {directory}: no trajectory.csv and summary.json there")
    with open(summary) as f:
        meta = json.load(f)
    if meta.get("lander") != "spatial":
        sys.exit(f"plot_spatial.py: {summary}: not a spatial flight (use plot_simulation.py)")
    return np.genfromtxt(csv, delimiter=",", names=True), meta


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", nargs="+")
    parser.add_argument("--plan", help="a spatial plan's reference.csv")
    parser.add_argument("--out")
    args = parser.parse_args()
    runs = [load(d) for d in args.dirs]
    plan = None
    if args.plan:
        plan = np.genfromtxt(args.plan, delimiter=",", names=True)
        if "delta_bar_1" not in plan.dtype.names:
            sys.exit(f"plot_spatial.py: {args.plan}: not a spatial plan's reference.csv")
    planned = dict(color="g", lw=1.6, alpha=0.6, label="plan")
    out = args.out or args.dirs[0]
    os.makedirs(out, exist_ok=True)

    fig = plt.figure(figsize=(11, 5))
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ground = fig.add_subplot(1, 2, 2)
    for data, meta in runs:
        style = STYLES.get(meta["model"], {})
        ax3.plot(data["px"], data["py"], data["pz"], label=meta["model"], **style)
        ground.plot(data["px"], data["py"], label=meta["model"], **style)
    if plan is not None:
        ax3.plot(plan["px"], plan["py"], plan["pz"], **planned)
        ground.plot(plan["px"], plan["py"], **planned)
    setpoint = runs[0][1]["law"]["reference"][:3]
    ax3.scatter([setpoint[0]], [setpoint[1]], [setpoint[2]], marker="x", color="g", label="setpoint")
    ground.plot([setpoint[0]], [setpoint[1]], "gx", ms=10, label="setpoint")
    ax3.set_xlabel("p_x [m]")
    ax3.set_ylabel("p_y [m]")
    ax3.set_zlabel("p_z [m]")
    ground.set_xlabel("p_x [m]")
    ground.set_ylabel("p_y [m]")
    ground.set_title("ground track")
    ground.set_aspect("equal", adjustable="datalim")
    ground.grid(True, alpha=0.3)
    ground.legend()
    fig.suptitle(f"{runs[0][1]['scenario']}: path ({runs[0][1]['oscillation']} oscillation)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "path.png"), dpi=110)

    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    for data, meta in runs:
        style = STYLES.get(meta["model"], {})
        m = meta["model"]
        axes[0].plot(data["t"], data["tilt"] * DEG, label=f"tilt ({m})", **style)
        axes[0].plot(data["t"], np.unwrap(data["roll"]) * DEG, label=f"roll ({m})",
                     **dict(style, ls=":"))
        axes[1].plot(data["t"], data["delta_1"] * DEG, label=f"delta_1 ({m})", **style)
        axes[1].plot(data["t"], data["delta_bar_1"] * DEG, label=f"mean ({m})", **dict(style, lw=2, alpha=0.5))
        axes[2].plot(data["t"], data["delta_2"] * DEG, label=f"delta_2 ({m})", **style)
        axes[2].plot(data["t"], data["delta_bar_2"] * DEG, label=f"mean ({m})", **dict(style, lw=2, alpha=0.5))
        axes[3].plot(data["t"], data["dT"], label=f"dT ({m})", **style)
        axes[3].plot(data["t"], data["A"] * DEG, label=f"A [deg] ({m})", **dict(style, ls=":"))
    if plan is not None:
        axes[0].plot(plan["t"], np.hypot(plan["sx"], plan["sy"]) * DEG, **dict(planned, label="tilt (plan)"))
        axes[1].plot(plan["t"], plan["delta_bar_1"] * DEG, **dict(planned, label="mean (plan)"))
        axes[2].plot(plan["t"], plan["delta_bar_2"] * DEG, **dict(planned, label="mean (plan)"))
        axes[3].plot(plan["t"], plan["dT"], **dict(planned, label="dT (plan)"))
    labels = ["tilt, roll [deg]", "delta_1 (outer, about x) [deg]", "delta_2 (inner, about y) [deg]",
              "dT [N], A [deg]"]
    for ax, label in zip(axes, labels):
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=3)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "attitude.png"), dpi=110)
    print(f"plots: {out}/path.png {out}/attitude.png")


if __name__ == "__main__":
    main()
