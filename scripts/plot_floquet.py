#!/usr/bin/python3
"""Draw the paper's Floquet figures (Sec. 3.3) as PNG from the `floquet` command's output.

  Fig. 8:  vx, vz of the periodic orbit and the perturbed orbits x_Pi(0) + eps |x_i| e_i,
           and their distance to the orbit period by period      (from `floquet --perturbed CSV`)
  Fig. 9:  multipliers in the complex plane with the unit circle (from `floquet --json`)
  Fig. 10: max |mu| against nu                           (from `floquet --sweep --out CSV`)
  Fig. 11: every |mu| against nu                         (same CSV)

Example:
  ./build/unthrottled floquet scenarios/paper_landing.yaml --method paper --json \
      --perturbed out/perturbed.csv --periods 30 > out/floquet_3hz.json
  ./build/unthrottled floquet scenarios/paper_landing.yaml --sweep 0.3:5:0.01 --out out/sweep.csv
  scripts/plot_floquet.py --floquet out/floquet_3hz.json --sweep out/sweep.csv \
      --perturbed out/perturbed.csv --out-dir out

Uses /usr/bin/python3 (Debian's matplotlib) with the Agg backend; no display needed.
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
import numpy as np  # noqa: E402

STATE_NAMES = ["px", "pz", "vx", "vz", "theta", "q"]


def read_sweep(path):
    """Rows of the sweep CSV: (nu, exists, max_abs, [|mu_i|], [mu_i complex])."""
    rows = []
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        n = sum(1 for k in reader.fieldnames if k.endswith("_abs"))
        for r in reader:
            exists = r["orbit_exists"] == "1"
            mus = []
            if exists:
                for i in range(1, n + 1):
                    if r.get(f"mu{i}_re", "") != "":
                        mus.append(complex(float(r[f"mu{i}_re"]), float(r[f"mu{i}_im"])))
            rows.append((float(r["nu_hz"]), exists,
                         float(r["max_abs_multiplier"]) if exists else math.nan, mus))
    return rows


def fig8(path, floquet_json, out):
    """Left: vx, vz over the first period; right: |x^(i)(k Pi) - x_Pi(0)| against k."""
    d = np.genfromtxt(path, delimiter=",", names=True)
    orbits = sorted(set(int(o) for o in d["orbit"]))
    mu = period = None
    if floquet_json:
        with open(floquet_json) as f:
            j = json.load(f)
        if j.get("orbit_exists"):
            mu, period = j["max_abs_multiplier"], j["period_s"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    base = d[d["orbit"] == 0]
    if period is None:  # the orbit closes on itself: its first return to the start
        start = np.array([base[n][0] for n in STATE_NAMES])
        gaps = [np.linalg.norm([base[n][k] - start[i] for i, n in enumerate(STATE_NAMES)])
                for k in range(1, len(base))]
        period = base["t"][1 + int(np.argmin(gaps))]
    first = base["t"] <= period * (1 + 1e-9)
    for o in orbits[1:]:
        r = d[d["orbit"] == o]
        sel = r["t"] <= period * (1 + 1e-9)
        line, = axes[0].plot(r["vx"][sel], r["vz"][sel], lw=0.9, label=f"{STATE_NAMES[o - 1]} perturbed")
        axes[0].plot(r["vx"][0], r["vz"][0], "o", color=line.get_color(), mfc="none")
        axes[0].plot(r["vx"][sel][-1], r["vz"][sel][-1], "x", color=line.get_color())
        k_times = np.arange(0, round(r["t"][-1] / period) + 1) * period
        idx = [int(np.argmin(np.abs(r["t"] - tk))) for tk in k_times]
        dist = [np.linalg.norm([r[n][i] - base[n][0] for n in STATE_NAMES]) for i in idx]
        axes[1].semilogy(range(len(idx)), dist, ".-", color=line.get_color(), ms=3, lw=0.8,
                         label=STATE_NAMES[o - 1])
    axes[0].plot(base["vx"][first], base["vz"][first], "k--", lw=1.5, label="periodic orbit")
    axes[0].set_xlabel("v_x [m/s]")
    axes[0].set_ylabel("v_z [m/s]")
    axes[0].set_title("first period (o: start, x: after one period)")
    axes[0].grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    if mu is not None:
        k = np.arange(0, len(idx))
        last = dist[-1]
        axes[1].semilogy(k, last * mu ** (k - k[-1]), "k:", lw=1.2, label=f"max |mu|^k = {mu:.4f}^k")
    axes[1].set_xlabel("periods k")
    axes[1].set_ylabel("|x(k Pi) - x_Pi(0)|")
    axes[1].set_title("distance to the orbit at t = k Pi")
    axes[1].grid(alpha=0.3, which="both")
    axes[1].legend(fontsize=7)
    fig.suptitle("Fig. 8: perturbed orbits converging to the hover periodic orbit")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def fig9(paths, out):
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    t = [2 * math.pi * k / 400 for k in range(401)]
    ax.plot([math.cos(a) for a in t], [math.sin(a) for a in t], "k-", lw=0.8, label="unit circle")
    markers = "ox^sdv+*"
    for k, path in enumerate(paths):
        with open(path) as f:
            j = json.load(f)
        if not j.get("orbit_exists"):
            print(f"{path}: no periodic orbit at nu = {j.get('nu_hz')} Hz, skipped", file=sys.stderr)
            continue
        re = [m["re"] for m in j["multipliers"]]
        im = [m["im"] for m in j["multipliers"]]
        ax.plot(re, im, markers[k % len(markers)], ms=7, mfc="none",
                label=f"nu = {j['nu_hz']:g} Hz ({j.get('model', 'full')}, max |mu| = {j['max_abs_multiplier']:.4f})")
    ax.axhline(0, color="0.8", lw=0.5)
    ax.axvline(0, color="0.8", lw=0.5)
    ax.set_aspect("equal")
    ax.set_xlim(-1.15, 1.15)
    ax.set_ylim(-1.15, 1.15)
    ax.set_xlabel("Re(mu)")
    ax.set_ylabel("Im(mu)")
    ax.set_title("Fig. 9: Floquet multipliers of the hover orbit")
    ax.legend(loc="lower left", fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def fig10(rows, out):
    fig, ax = plt.subplots(figsize=(7, 4))
    nu = [r[0] for r in rows if r[1]]
    mx = [r[2] for r in rows if r[1]]
    ax.plot(nu, mx, "b.-", ms=3, lw=0.8, label="max |mu| (orbit exists)")
    missing = [r[0] for r in rows if not r[1]]
    if missing:
        ax.plot(missing, [0.0] * len(missing), "rx", ms=4, label="no periodic orbit")
        ax.axvline(min(nu) if nu else missing[-1], color="r", ls=":", lw=0.8)
    ax.axhline(1.0, color="k", ls="--", lw=0.8, label="|mu| = 1")
    ax.set_xlabel("oscillation frequency nu [Hz]")
    ax.set_ylabel("max |mu|")
    title = "Fig. 10: largest Floquet multiplier"
    if nu:
        title += f" (lowest nu with an orbit: {min(nu):g} Hz)"
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def fig11(rows, out):
    """Every |mu| against nu: linear scale (as the paper) above, log scale below."""
    fig, axes = plt.subplots(2, 1, figsize=(7, 6.5), sharex=True)
    n = max((len(r[3]) for r in rows), default=0)
    for ax, log in zip(axes, (False, True)):
        for i in range(n):
            nu = [r[0] for r in rows if r[1] and len(r[3]) > i]
            mag = [abs(r[3][i]) for r in rows if r[1] and len(r[3]) > i]
            ax.plot(nu, mag, ".", ms=2.5, label=f"|mu_{i + 1}|")
        ax.axhline(1.0, color="k", ls="--", lw=0.8)
        if log:
            ax.set_yscale("log")
        ax.set_ylabel("|mu| (sorted, descending)")
        ax.grid(alpha=0.3, which="both")
    axes[0].set_title("Fig. 11: all Floquet multipliers against nu")
    axes[0].legend(fontsize=7, ncol=4, markerscale=3)
    axes[1].set_xlabel("oscillation frequency nu [Hz]")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--floquet", nargs="*", default=[], help="`floquet --json` output file(s) for Fig. 9")
    p.add_argument("--sweep", help="`floquet --sweep ... --out` CSV for Fig. 10 and 11")
    p.add_argument("--perturbed", help="`floquet --perturbed` CSV for Fig. 8 (with --floquet: its max |mu|)")
    p.add_argument("--out-dir", default=".", help="where to write fig8/9/10/11_*.png")
    a = p.parse_args()
    if not a.floquet and not a.sweep and not a.perturbed:
        p.error("give --floquet JSON, --sweep CSV and/or --perturbed CSV")
    os.makedirs(a.out_dir, exist_ok=True)
    written = []
    if a.perturbed:
        written.append(os.path.join(a.out_dir, "fig8_perturbed_orbits.png"))
        fig8(a.perturbed, a.floquet[0] if a.floquet else None, written[-1])
    if a.floquet:
        written.append(os.path.join(a.out_dir, "fig9_multipliers.png"))
        fig9(a.floquet, written[-1])
    if a.sweep:
        rows = read_sweep(a.sweep)
        written.append(os.path.join(a.out_dir, "fig10_max_multiplier.png"))
        fig10(rows, written[-1])
        written.append(os.path.join(a.out_dir, "fig11_multipliers.png"))
        fig11(rows, written[-1])
    for w in written:
        print("wrote", w)


if __name__ == "__main__":
    main()
