#!/usr/bin/env python3
"""Plots a co-simulation CSV (columns `time` and `<component>.<variable>`).

contact  : Park & Kim Fig. 8 - body force, body torque, rotor inputs with their bounds.
tracking : Tognon & Franchi Fig. 5 - position, attitude error, rotor speeds with limits.
"""

import argparse
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(csv_path):
    with open(csv_path) as f:
        header = f.readline().strip().split(",")
    data = np.genfromtxt(csv_path, delimiter=",", skip_header=1)
    if data.ndim == 1:
        data = data[None, :]
    return {name: data[:, i] for i, name in enumerate(header)}


def channels(cols, prefix, count):
    return [cols[f"{prefix}[{i}]"] for i in range(1, count + 1) if f"{prefix}[{i}]" in cols]


def live_rotors(design):
    return len(design["rotors"])


def shade_phases(ax):
    for a, b, colour in [(0, 5, "#fff3b0"), (5, 15, "#d8f3dc"), (15, 25, "#dddddd")]:
        ax.axvspan(a, b, color=colour, alpha=0.5, lw=0)


def plot_contact(cols, design, out):
    t = cols["time"]
    n = live_rotors(design)
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for ax in axes:
        shade_phases(ax)
    for i, f in enumerate(channels(cols, "plant.body_force_B", 3)):
        axes[0].plot(t, f, label=["f_x", "f_y", "f_z"][i])
    axes[0].set_ylabel("body force [N]")
    for i, m in enumerate(channels(cols, "plant.body_torque_B", 3)):
        axes[1].plot(t, m, label=["τ_x", "τ_y", "τ_z"][i])
    axes[1].set_ylabel("body torque [N m]")
    for i, u in enumerate(channels(cols, "plant.thrust", n)):
        axes[2].plot(t, u, label=f"u_{i + 1}")
    umin = min(r["thrust_min"] for r in design["rotors"])
    umax = max(r["thrust_max"] for r in design["rotors"])
    for bound in (umin, umax):
        axes[2].axhline(bound, color="k", ls="--", lw=1)
    axes[2].set_ylabel("rotor input [N]")
    axes[2].set_xlabel("time [s]")
    for ax in axes:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Contact scenario: {design['name']}")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def plot_tracking(cols, design, out):
    t = cols["time"]
    n = live_rotors(design)
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for i, p in enumerate(channels(cols, "plant.true_p_W", 3)):
        axes[0].plot(t, p, label=["x", "y", "z"][i])
    for i, p in enumerate(channels(cols, "controller.ref_p_W", 3)):
        axes[0].plot(t, p, "--", color=f"C{i}", lw=1)
    axes[0].set_ylabel("position [m]")
    q = channels(cols, "plant.true_q_WB", 4)
    if len(q) == 4:
        w, x, y, z = q
        # z-axis of the body in the world frame: third column of R_WB.
        axes[1].plot(t, 2 * (x * z + w * y), label="z_B·x_W")
        axes[1].plot(t, 2 * (y * z - w * x), label="z_B·y_W")
        axes[1].plot(t, 1 - 2 * (x * x + y * y), label="z_B·z_W")
    axes[1].set_ylabel("body z-axis")
    c_f = design["rotors"][0]["thrust_coefficient"]
    for i, u in enumerate(channels(cols, "plant.thrust", n)):
        axes[2].plot(t, np.sqrt(np.maximum(u, 0) / c_f) / (2 * np.pi), label=f"w_{i + 1}")
    for r in design["rotors"][:1]:
        for thrust in (r["thrust_min"], r["thrust_max"]):
            axes[2].axhline(
                np.sqrt(thrust / r["thrust_coefficient"]) / (2 * np.pi), color="k", ls="--", lw=1
            )
    axes[2].set_ylabel("rotor speed [Hz]")
    axes[2].set_xlabel("time [s]")
    for ax in axes:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Tracking scenario: {design['name']}")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("kind", choices=["contact", "tracking"])
    parser.add_argument("csv")
    parser.add_argument("design")
    parser.add_argument("out")
    args = parser.parse_args()
    try:
        cols = load(args.csv)
        design = json.loads(Path(args.design).read_text())
    except (OSError, ValueError) as e:
        sys.exit(f"plot_cosim: {e}")
    if "time" not in cols:
        sys.exit(f"plot_cosim: {args.csv} has no 'time' column")
    (plot_contact if args.kind == "contact" else plot_tracking)(cols, design, args.out)
    print(args.out)


if __name__ == "__main__":
    main()
