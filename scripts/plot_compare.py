#!/usr/bin/python3
"""Planned versus flown, from the folder `unthrottled fly` writes, or a flight log over the plan.

    scripts/plot_compare.py DIR [--out OUTDIR]
    scripts/plot_compare.py --log LOGDIR [--out OUTDIR]

DIR holds plan/reference.csv and one folder per flown model (full/, averaged/, actuator/)
with trajectory.csv. Writes OUTDIR/path.png (the x-z path with the vehicle's attitude every
~0.5 s), OUTDIR/states.png and OUTDIR/inputs.png (planned mean angle vs flown gimbal angle
with its oscillation, planned vs achieved dT). OUTDIR defaults to DIR.

With --log, LOGDIR is the folder `unthrottled compare REFERENCE LOG.csv --columns ... --out
LOGDIR` writes (compare.json, log_on_plan.csv: the log on the plan's clock at the plan's
samples). Writes OUTDIR/log_states.png (each mapped state, log over plan), when px and pz
are mapped OUTDIR/log_path.png and, for a spatial plan's log with px and py,
OUTDIR/log_ground_track.png. OUTDIR defaults to LOGDIR.
"""
import json
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DEG = 180 / math.pi
STATES = [("px", "p_x [m]", 1.0), ("pz", "p_z [m]", 1.0), ("vx", "v_x [m/s]", 1.0),
          ("vz", "v_z [m/s]", 1.0), ("theta", "theta [deg]", DEG), ("q", "q [deg/s]", DEG)]
# A spatial log's compared components besides the planar names (sx, sy: the tilt vector).
SPATIAL_STATES = [("px", "p_x [m]", 1.0), ("py", "p_y [m]", 1.0), ("pz", "p_z [m]", 1.0),
                  ("vx", "v_x [m/s]", 1.0), ("vy", "v_y [m/s]", 1.0), ("vz", "v_z [m/s]", 1.0),
                  ("sx", "tilt s_x [deg]", DEG), ("sy", "tilt s_y [deg]", DEG)]
MODELS = [("full", dict(color="C0", lw=1.0)), ("averaged", dict(color="C2", lw=1.0, ls="--")),
          ("actuator", dict(color="C3", lw=0.9, alpha=0.8))]
PLANNED = dict(color="k", lw=2.0, alpha=0.6)


def read(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def write(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)
    plt.close(fig)


def draw_attitude(ax, data, style, every_s=0.5, length=0.25):
    """Body axis every `every_s` seconds: theta > 0 tilts the nose toward -x (eq. 12)."""
    next_t = data["t"][0]
    for i in range(len(data)):
        if data["t"][i] + 1e-9 < next_t:
            continue
        next_t += every_s
        th = data["theta"][i]
        x, z = data["px"][i], data["pz"][i]
        dx, dz = -math.sin(th) * length, math.cos(th) * length
        ax.plot([x - dx / 2, x + dx / 2], [z - dz / 2, z + dz / 2], color=style["color"], lw=2.5,
                solid_capstyle="round")


def plot_log(log_dir, out):
    """Log over plan from `compare ... --out LOG_DIR`."""
    csv_path = os.path.join(log_dir, "log_on_plan.csv")
    json_path = os.path.join(log_dir, "compare.json")
    for path in (csv_path, json_path):
        if not os.path.exists(path):
            sys.exit(f"plot_compare.py: {path}: not found (run `unthrottled compare ... --columns ... --out`)")
    data = read(csv_path)
    with open(json_path) as f:
        summary = json.load(f)
    log = summary["log"]
    title = (f"{os.path.basename(log['file'])} over the plan, aligned at {log['align']}: "
             f"offset {log['time_offset_s']:+.3f} s")
    spatial = any(name in data.dtype.names for name in ("py_log", "vy_log", "sx_log"))
    mapped = [s for s in (SPATIAL_STATES if spatial else STATES) if s[0] + "_log" in data.dtype.names]
    os.makedirs(out, exist_ok=True)
    rows = (len(mapped) + 1) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(11, 2.7 * rows + 0.6), sharex=True, squeeze=False)
    for a, (col, ylabel, scale) in zip(axes.flat, mapped):
        a.plot(data["t"], data[col + "_plan"] * scale, label="planned", **PLANNED)
        a.plot(data["t"], data[col + "_log"] * scale, label="log", color="C1", lw=1.0)
        a.set_ylabel(ylabel)
        a.grid(alpha=0.3)
    for a in axes.flat[len(mapped):]:
        a.set_visible(False)
    for a in axes[-1]:
        a.set_xlabel("t [s] (plan's clock)")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    write(fig, os.path.join(out, "log_states.png"))
    if "px_log" in data.dtype.names and "pz_log" in data.dtype.names:
        plot_pair(data, ("px", "p_x [m]"), ("pz", "p_z [m]"), (10, 6), title, os.path.join(out, "log_path.png"))
    if "px_log" in data.dtype.names and "py_log" in data.dtype.names:
        plot_pair(data, ("px", "p_x [m]"), ("py", "p_y [m]"), (8, 7), title + " (ground track)",
                  os.path.join(out, "log_ground_track.png"))


def plot_pair(data, x, y, size, title, path):
    """The log over the plan in the plane of two components, to scale."""
    fig, ax = plt.subplots(figsize=size)
    ax.plot(data[x[0] + "_plan"], data[y[0] + "_plan"], label="planned", **PLANNED)
    ax.plot(data[x[0] + "_log"], data[y[0] + "_log"], label="log", color="C1", lw=1.0)
    ax.set_xlabel(x[1])
    ax.set_ylabel(y[1])
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(title)
    fig.tight_layout()
    write(fig, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", nargs="?", help="folder of `unthrottled fly`")
    parser.add_argument("--log", help="folder of `unthrottled compare ... --columns ... --out`")
    parser.add_argument("--out")
    args = parser.parse_args()
    if args.log:
        if args.dir:
            parser.error("give DIR or --log LOGDIR, not both")
        return plot_log(args.log, args.out or args.log)
    if not args.dir:
        parser.error("DIR (a `fly` folder) or --log LOGDIR is required")
    ref_path = os.path.join(args.dir, "plan", "reference.csv")
    if not os.path.exists(ref_path):
        sys.exit(f"plot_compare.py: {ref_path}: not found (run `unthrottled fly` first)")
    ref = read(ref_path)
    flights = []
    for name, style in MODELS:
        path = os.path.join(args.dir, name, "trajectory.csv")
        if os.path.exists(path):
            flights.append((name, style, read(path)))
    out = args.out or args.dir
    os.makedirs(out, exist_ok=True)

    fig, ax = plt.subplots(figsize=(10, 6))
    ax.plot(ref["px"], ref["pz"], label="planned", **PLANNED)
    draw_attitude(ax, ref, PLANNED)
    for name, style, data in flights:
        ax.plot(data["px"], data["pz"], label=f"flown ({name})", **style)
        draw_attitude(ax, data, style)
    ax.set_xlabel("p_x [m]")
    ax.set_ylabel("p_z [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("path in the x-z plane, body axis every 0.5 s")
    fig.tight_layout()
    write(fig, os.path.join(out, "path.png"))

    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for a, (col, ylabel, scale) in zip(axes.flat, STATES):
        a.plot(ref["t"], ref[col] * scale, label="planned", **PLANNED)
        for name, style, data in flights:
            a.plot(data["t"], data[col] * scale, label=name, **style)
        a.set_ylabel(ylabel)
        a.grid(alpha=0.3)
    for a in axes[-1]:
        a.set_xlabel("t [s]")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle("planned vs flown: states")
    fig.tight_layout()
    write(fig, os.path.join(out, "states.png"))

    fig, axes = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    for name, style, data in flights:
        axes[0].plot(data["t"], data["delta"] * DEG, label=f"delta flown ({name})", **style)
    axes[0].plot(ref["t"], ref["delta_bar"] * DEG, label="delta_bar planned", **PLANNED)
    axes[0].set_ylabel("gimbal angle [deg]")
    axes[1].plot(ref["t"], ref["dT"], label="dT planned", **PLANNED)
    for name, style, data in flights:
        axes[1].plot(data["t"], data["dT"], label=f"dT commanded ({name})", **style)
    axes[1].set_ylabel("dT [N]")
    axes[1].set_xlabel("t [s]")
    for a in axes:
        a.grid(alpha=0.3)
        a.legend(fontsize=8, loc="upper right")
    fig.suptitle("planned vs flown: inputs")
    fig.tight_layout()
    write(fig, os.path.join(out, "inputs.png"))


if __name__ == "__main__":
    main()
