#!/usr/bin/env python3
"""Draws rotor-failure runs side by side, one column per run: the position error ||p_d - p||,
the attitude error angle (of R_d^T R), the rotor speeds with Tognon & Franchi's 16..130 Hz
limits, and the rotor health (the plant's, solid; the controller's input, dashed, when the CSV
has it, black dashed for a rotor that failed), the failure time marked in every panel.

  plot_failure.py OUT.png LABEL=RUN.csv [LABEL=RUN.csv ...] --failure-time T [--title TEXT]

The number of live rotors is the CSV's plant.rotor_count, else the rotor speed channels that
are not zero throughout.
"""

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from aerowrench import metrics

SPEED_LIMITS_HZ = (16.0, 130.0)  # Tognon & Franchi Sec. VII
ERROR_FLOOR_M = 1e-6  # the log axis of the position error starts here


def rotor_count(cols):
    if "plant.rotor_count" in cols and len(cols["plant.rotor_count"]):
        return int(cols["plant.rotor_count"][0])
    return sum(
        1
        for i in range(1, 13)
        if f"plant.rotor_speed[{i}]" in cols and np.any(cols[f"plant.rotor_speed[{i}]"] != 0)
    )


def parse_runs(texts):
    runs = []
    for text in texts:
        label, sep, path = text.partition("=")
        if not sep or not label or not path:
            raise SystemExit(f"plot_failure: '{text}' is not LABEL=RUN.csv")
        runs.append((label, Path(path)))
    return runs


def plot(runs, out, failure_time_s, title=None):
    """runs: [(label, {column: array})]. Returns the figure's path."""
    fig, axes = plt.subplots(
        4, len(runs), figsize=(4.2 * len(runs), 9.5), sharex=True, sharey="row", squeeze=False
    )
    for j, (label, cols) in enumerate(runs):
        t = cols["time"]
        n = rotor_count(cols)
        tracking = metrics.tracking_metrics(cols)
        ax_p, ax_r, ax_w, ax_h = axes[:, j]
        ax_p.semilogy(t, np.maximum(tracking["_e_p_norm"], ERROR_FLOOR_M), color="C0")
        ax_r.plot(t, np.degrees(tracking["_angle"]), color="C1")
        for i in range(1, n + 1):
            style = {"color": f"C{(i - 1) % 10}", "lw": 0.8}
            speed = cols.get(f"plant.rotor_speed[{i}]")
            if speed is not None:
                ax_w.plot(t, speed / (2 * math.pi), label=f"{i}", **style)
            health = cols[f"plant.rotor_health[{i}]"]
            ax_h.plot(t, health, **style)
            seen = cols.get(f"controller.rotor_health[{i}]")
            if seen is not None and np.any(health < 1):  # what the controller got of a fault
                ax_h.plot(t, seen, color="k", ls="--", lw=1.4, zorder=5, label=f"controller's {i}")
        for limit in SPEED_LIMITS_HZ:
            ax_w.axhline(limit, color="k", ls=":", lw=0.8)
        state = cols.get("controller.actuation_state")
        after = t >= failure_time_s
        heading = label
        if state is not None and after.any():
            heading += f"\nactuation_state after t_f: {int(state[after].max())}"
        ax_p.set_title(heading, fontsize=9)
        for ax in axes[:, j]:
            ax.axvline(failure_time_s, color="C3", ls="--", lw=1.0)
            ax.grid(alpha=0.3)
        ax_h.set_xlabel("time [s]")
        ax_w.legend(fontsize=6, ncol=4, title="rotor", title_fontsize=6, loc="upper left")
        if ax_h.get_legend_handles_labels()[0]:
            ax_h.legend(fontsize=7, loc="center right")
    axes[0, 0].set_ylabel("‖p_d − p‖ [m]")
    axes[1, 0].set_ylabel("attitude error angle [°]")
    axes[1, 0].set_ylim(0, 185)
    axes[2, 0].set_ylabel("rotor speed ω/2π [Hz] (FMU: rad/s)")
    axes[3, 0].set_ylabel("rotor health")
    axes[3, 0].set_ylim(-0.05, 1.1)
    fig.suptitle(title or f"Rotor failure at t_f = {failure_time_s:g} s (red dashed)")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def main():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("out", help="the figure (PNG)")
    parser.add_argument("runs", nargs="+", help="LABEL=RUN.csv")
    parser.add_argument("--failure-time", type=float, required=True, help="t_f [s]")
    parser.add_argument("--title")
    args = parser.parse_args()
    runs = [(label, metrics.load_csv(path)) for label, path in parse_runs(args.runs)]
    print(plot(runs, args.out, args.failure_time, args.title))


if __name__ == "__main__":
    main()
