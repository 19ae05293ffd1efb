#!/usr/bin/python3
"""Plots a landing window: scripts/plot_window.py DIR [--out FILE.png].

Reads DIR/window.csv and DIR/window.json written by `unthrottled window` and draws, for the
oscillatory law and for the plain TVC law side by side (and for the guided law and the
oracle when the window has them, `unthrottled window --guided --oracle`), a heat map over ignition-time error
(x) and thrust scale (y) of the touchdown speed, with the cells that land within the
scenario's criteria outlined. A spatial window (`"model": "spatial"` in window.json) is
drawn alike: its speed is |v| in 3-D, its criteria the horizontal distance, |v| and the tilt.
Writes DIR/window.png unless --out is given.
"""
import argparse
import csv
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402


def grid_of(rows, ni, nt, key):
    values = [[math.nan] * ni for _ in range(nt)]
    for k, r in enumerate(rows):
        i, j = divmod(k, nt)
        values[j][i] = float(r[key])
    return values


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir")
    parser.add_argument("--out")
    args = parser.parse_args()
    with open(os.path.join(args.dir, "window.json")) as f:
        summary = json.load(f)
    with open(os.path.join(args.dir, "window.csv")) as f:
        rows = list(csv.DictReader(f))
    g = summary["grid"]
    ni, nt = g["ignition_points"], g["thrust_points"]
    (e0, e1), (s0, s1) = g["ignition_error_s"], g["thrust_scale"]
    de = (e1 - e0) / (ni - 1) / 2
    ds = (s1 - s0) / (nt - 1) / 2
    extent = (e0 - de, e1 + de, s0 - ds, s1 + ds)
    laws = list(summary["laws"].keys())
    cols = min(len(laws), 2)
    rows_of_plots = (len(laws) + cols - 1) // cols
    fig, axes = plt.subplots(rows_of_plots, cols, figsize=(6 * cols, 5 * rows_of_plots),
                             sharey=True, squeeze=False)
    axes = [ax for row in axes for ax in row]
    speed_max = summary["touchdown"]["speed_max_m_s"]
    for ax, law in zip(axes, laws):
        mine = [r for r in rows if r["law"] == law]
        speed = grid_of(mine, ni, nt, "speed")
        landed = grid_of(mine, ni, nt, "landed")
        im = ax.imshow(speed, origin="lower", extent=extent, aspect="auto", cmap="viridis_r",
                       norm=LogNorm(vmin=0.05, vmax=30))
        ax.contour([[v for v in row] for row in landed], levels=[0.5], colors="white",
                   extent=(e0, e1, s0, s1), linewidths=2)
        info = summary["laws"][law]
        ax.set_title(f"{law}: {info['landed_cells']}/{info['cells']} cells land, "
                     f"area {info['area_s']:.4f} s")
        ax.set_xlabel("ignition error [s] (truth - planned)")
        ax.axvline(0, color="k", lw=0.5)
        ax.axhline(1, color="k", lw=0.5)
    for ax in axes[len(laws):]:
        ax.set_visible(False)
    for ax in axes[::cols]:
        ax.set_ylabel("thrust scale (truth / nominal)")
    fig.colorbar(im, ax=axes, label=f"touchdown speed [m/s] (white: lands, speed <= {speed_max})")
    ratio = summary["area_ratio"]
    lander = ", 3-D" if summary.get("model") == "spatial" else ""
    title = (f"{summary['scenario']} ({summary['motor']}{lander}): landing window, area ratio "
             + (f"{ratio:.2f}" if ratio is not None else "inf (plain lands nowhere)"))
    for other, value in summary.get("guided_cells_ratio", {}).items():
        if value is not None:
            title += f", guided / {other} cells {value:.2f}"
    fig.suptitle(title)
    out = args.out or os.path.join(args.dir, "window.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
