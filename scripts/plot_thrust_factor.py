#!/usr/bin/python3
"""Draw the paper's thrust-factor figures (Sec. 2.3.1) as PNG from `thrust-factor` tables.

  Fig. 2: cos(A sin tau) against a + b cos 2 tau (eq. 23) and sin(A sin tau) against
          c sin tau (eq. 24) over one period at A = delta_max  (`thrust-factor --waveform`)
  Fig. 3: least obtainable mean thrust T a(A) against A: the approximation (25) and the
          full integral (22)                                      (`thrust-factor`)
  Fig. 4: relative error of the approximation against the integral (same table)

Example:
  build/unthrottled thrust-factor scenarios/paper_landing.yaml --out out/tf.csv
  build/unthrottled thrust-factor scenarios/paper_landing.yaml --waveform --out out/wave.csv
  scripts/plot_thrust_factor.py --table out/tf.csv --waveform out/wave.csv --out-dir out

Uses /usr/bin/python3 (Debian's matplotlib) with the Agg backend; no display needed.
"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print("wrote", path)


def fig2(path, out):
    w = np.genfromtxt(path, delimiter=",", names=True)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    ticks = [-math.pi, -math.pi / 2, 0, math.pi / 2, math.pi]
    labels = ["-pi", "-pi/2", "0", "pi/2", "pi"]
    axes[0].plot(w["tau"], w["sin_exact"], "k-", label="sin(A sin tau)")
    axes[0].plot(w["tau"], w["sin_approx"], "C3--", label="sin A sin tau (eq. 24)")
    axes[1].plot(w["tau"], w["cos_exact"], "k-", label="cos(A sin tau)")
    axes[1].plot(w["tau"], w["cos_approx"], "C3--", label="(1 + cos A + (1 - cos A) cos 2 tau)/2 (eq. 23)")
    amplitude = math.degrees(math.asin(max(w["sin_approx"])))
    for ax in axes:
        ax.set_xticks(ticks, labels)
        ax.set_xlabel("tau = w t")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower center")
    fig.suptitle(f"Fig. 2: trigonometric approximations at A = {amplitude:.4g} deg")
    save(fig, out)


def fig3_fig4(path, out3, out4):
    t = np.genfromtxt(path, delimiter=",", names=True)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ax.plot(t["A_deg"], t["thrust_mean_integral_n"], "k-", lw=2.5, alpha=0.5,
            label="full integral (22), numerical")
    ax.plot(t["A_deg"], t["thrust_mean_paper_n"], "C3--", label="approximation T (1 + cos A)/2 (25)")
    ax.set_xlabel("oscillation amplitude A [deg]")
    ax.set_ylabel("least mean thrust [N]")
    ax.set_title("Fig. 3: least obtainable mean thrust")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out3)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ax.plot(t["A_deg"], 100 * t["relative_error"], "k-")
    worst = int(np.argmax(np.abs(t["relative_error"])))
    ax.set_xlabel("oscillation amplitude A [deg]")
    ax.set_ylabel("relative error of (25) [%]")
    ax.set_title(f"Fig. 4: relative error, at most {100 * abs(t['relative_error'][worst]):.3g} % "
                 f"(A = {t['A_deg'][worst]:g} deg)")
    ax.grid(alpha=0.3)
    save(fig, out4)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--table", help="`thrust-factor --out` CSV for Fig. 3 and 4")
    p.add_argument("--waveform", help="`thrust-factor --waveform --out` CSV for Fig. 2")
    p.add_argument("--out-dir", default=".", help="where to write fig2/3/4_*.png")
    a = p.parse_args()
    if not a.table and not a.waveform:
        p.error("give --table CSV and/or --waveform CSV")
    os.makedirs(a.out_dir, exist_ok=True)
    if a.waveform:
        fig2(a.waveform, os.path.join(a.out_dir, "fig2_approximations.png"))
    if a.table:
        fig3_fig4(a.table, os.path.join(a.out_dir, "fig3_mean_thrust.png"),
                  os.path.join(a.out_dir, "fig4_relative_error.png"))


if __name__ == "__main__":
    main()
