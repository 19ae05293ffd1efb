#!/usr/bin/python3
"""Overlay closed-loop runs written by `unthrottled simulate` (or `track`).

    scripts/plot_simulation.py DIR [DIR ...] [--out OUTDIR]

Each DIR holds trajectory.csv and summary.json. Writes OUTDIR/states.png (like the paper's
Fig. 6: px, pz, vx, vz, theta, q against time) and OUTDIR/inputs.png (like Fig. 7: the
gimbal angle with its mean, the thrust increment split into its feed-forward, pz and vz
parts, and the mean angle split into its per-state parts). OUTDIR defaults to the first DIR.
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

STATES = [("px", "p_x [m]", 1.0), ("pz", "p_z [m]", 1.0), ("vx", "v_x [m/s]", 1.0),
          ("vz", "v_z [m/s]", 1.0), ("theta", "theta [deg]", 180 / math.pi),
          ("q", "q [deg/s]", 180 / math.pi)]
STYLES = {"full": dict(color="C0", lw=1.0), "averaged": dict(color="k", lw=1.2, ls="--"),
          "actuator": dict(color="C3", lw=0.9, alpha=0.8)}


def load(directory):
    csv = os.path.join(directory, "trajectory.csv")
    summary = os.path.join(directory, "summary.json")
    if not os.path.exists(csv) or not os.path.exists(summary):
        sys.exit(f"plot_simulation.py: {directory}: no trajectory.csv and summary.json there")
    data = np.genfromtxt(csv, delimiter=",", names=True)
    with open(summary) as f:
        meta = json.load(f)
    return data, meta


def label(meta):
    return meta.get("model", "?")


def write(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)
    plt.close(fig)


def plot_states(runs, out):
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for data, meta in runs:
        style = STYLES.get(meta.get("model"), {})
        for ax, (name, ylabel, scale) in zip(axes.flat, STATES):
            ax.plot(data["t"], data[name] * scale, label=label(meta), **style)
            ax.set_ylabel(ylabel)
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    axes[0, 0].legend()
    fig.suptitle(f"{runs[0][1].get('scenario', '')}: states (nu = {runs[0][1].get('nu_hz')} Hz)")
    fig.tight_layout()
    write(fig, os.path.join(out, "states.png"))


def plot_inputs(runs, out):
    fig, axes = plt.subplots(3, 1, figsize=(11, 9), sharex=True)
    deg = 180 / math.pi
    for data, meta in runs:
        style = STYLES.get(meta.get("model"), {})
        axes[0].plot(data["t"], data["delta"] * deg, label=f"delta ({label(meta)})", **style)
    data, meta = runs[0]
    axes[0].plot(data["t"], data["delta_bar"] * deg, color="C2", lw=1.5,
                 label=f"mean delta_sf ({label(meta)})")
    axes[0].set_ylabel("delta [deg]")
    law = meta.get("law")
    axes[1].plot(data["t"], data["dT"], color="k", lw=1.5, label="dT (saturated)")
    axes[2].plot(data["t"], data["delta_bar"] * deg, color="k", lw=1.5, label="delta_sf")
    if law:
        names = [s[0] for s in STATES]
        e = {n: law["setpoint"][i] - data[n] for i, n in enumerate(names)}
        axes[1].axhline(law["dT_feedforward"], color="C7", ls=":", label="dT0 = m g - T")
        for i, n in enumerate(names):
            if abs(law["K_dT"][i]) > 1e-9:
                axes[1].plot(data["t"], law["K_dT"][i] * e[n], lw=1, label=f"K_dT[{n}] e_{n}")
            if abs(law["K_delta"][i]) > 1e-9:
                axes[2].plot(data["t"], law["K_delta"][i] * e[n] * deg, lw=1,
                             label=f"K_delta[{n}] e_{n}")
    axes[1].set_ylabel("dT [N]")
    axes[2].set_ylabel("delta_sf parts [deg]")
    axes[2].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right", ncol=2)
    fig.suptitle(f"{meta.get('scenario', '')}: inputs")
    fig.tight_layout()
    write(fig, os.path.join(out, "inputs.png"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", nargs="+")
    parser.add_argument("--out")
    args = parser.parse_args()
    runs = [load(d) for d in args.dirs]
    out = args.out or args.dirs[0]
    os.makedirs(out, exist_ok=True)
    plot_states(runs, out)
    plot_inputs(runs, out)


if __name__ == "__main__":
    main()
