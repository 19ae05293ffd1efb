#!/usr/bin/python3
"""A solid motor's thrust curve with the intervals in which the oscillation can hold hover.

    scripts/plot_motor.py MOTOR.json [--out PNG]
    unthrottled motor FILE.eng --scenario S.yaml --json | scripts/plot_motor.py - --out m.png

Reads the output of `unthrottled motor --json` (a file, or `-` for stdin). Draws the thrust
curve (its knots and the sampled curve), the weight band m(t) g .. m(t) g / a(delta_max) that
the thrust must lie in to hover (with the mass depletion), shades the hover-capable intervals
and, on a second axis, the thrust over the ignition weight. Without a scenario only the curve is drawn.
OUT defaults to the input's name with .png (motor.png for stdin).
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def write(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", help="output of `unthrottled motor --json`, or - for stdin")
    parser.add_argument("--out", help="PNG to write")
    args = parser.parse_args()
    if args.json == "-":
        data = json.load(sys.stdin)
        out = args.out or "motor.png"
    else:
        with open(args.json) as f:
            data = json.load(f)
        out = args.out or os.path.splitext(args.json)[0] + ".png"

    samples = data["samples"]
    t = [s["time_s"] for s in samples]
    thrust = [s["thrust_n"] for s in samples]
    knots_t = [p["time_s"] for p in data["curve"]]
    knots_thrust = [p["thrust_n"] for p in data["curve"]]

    fig, ax = plt.subplots(figsize=(9, 5))
    ax.plot(t, thrust, color="C0", lw=1.6, label="thrust T(t)")
    ax.plot(knots_t, knots_thrust, "o", color="C0", ms=3)
    title = "%s (%s): %.1f N s, burn %.2f s, average %.1f N, peak %.1f N" % (
        data["name"], data["manufacturer"], data["total_impulse_ns"], data["burn_time_s"],
        data["average_thrust_n"], data["peak_thrust_n"])
    hover = data.get("hover_intervals")
    if hover is not None:
        g = data["gravity_m_s2"]
        r = data["hover_thrust_to_weight_max"]
        weight = [s["mass_kg"] * g for s in samples]
        ax.plot(t, weight, color="k", lw=1.0, ls="--", label="weight m(t) g")
        ax.plot(t, [w * r for w in weight], color="k", lw=1.0, ls=":",
                label="m(t) g / a(delta_max) = %.4f m(t) g" % r)
        for i, h in enumerate(hover):
            ax.axvspan(h["start_s"], h["end_s"], color="C2", alpha=0.25, lw=0,
                       label="hover possible (%.2f s total)" % data["hover_time_s"]
                       if i == 0 else None)
        # A second scale: T/W at the ignition mass (the mass changes little over the burn;
        # the exact band with the depletion is drawn as the weight lines above).
        ax2 = ax.twinx()
        ax2.set_ylabel("T / (m_loaded g)")
        title += "\nvehicle of %s: %.3g kg -> %.3g kg, T/W %.3f .. %.3f, hover band (1, %.4f)" % (
            data["scenario"], data["loaded_mass_kg"], data["burnout_mass_kg"],
            data["thrust_to_weight_min"], data["thrust_to_weight_max"], r)
    ax.set_xlabel("time since ignition [s]")
    ax.set_ylabel("thrust [N]")
    ax.set_xlim(0, 1.02 * data["burn_time_s"])
    ax.set_ylim(0, 1.1 * data["peak_thrust_n"])
    if hover is not None:
        ax2.set_ylim(0, 1.1 * data["peak_thrust_n"] / (data["loaded_mass_kg"] * g))
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    write(fig, out)
    print(out)


if __name__ == "__main__":
    main()
