#!/usr/bin/env python3
"""Rotor speeds of tracking runs side by side on one scale (Tognon & Franchi Fig. 6 against
Fig. 5): one panel per run, each with its design's speed limits, and the speed limits of the
first run's design across every panel, so that a design asking for more than it (the
non-optimised one flown without saturation) shows where it does.

  plot_rotor_speed_comparison.py OUT.png CSV DESIGN [CSV DESIGN ...]

Prints per run the design, its cond(F), the peak rotor speed and the fraction of time any rotor
is above the first design's w_max.
"""

import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from aerowrench.metrics import load_csv
from aerowrench.plot import plot_traces, rotor_speeds_hz, speed_limits_hz


def run_figures(cols, design, reference_max_hz):
    """Peak rotor speed [Hz] and the fraction of the samples with a rotor above reference_max_hz."""
    speed = np.stack(rotor_speeds_hz(cols, design), axis=1)
    return float(speed.max()), float(np.mean(speed.max(axis=1) > reference_max_hz))


def checked_run(csv, design_path):
    """(columns, design) of one run; ValueError naming the file when it lacks what the figure
    needs (a time column and every rotor's plant.thrust, the design's rotors and cond(F))."""
    cols = load_csv(csv)
    design = json.loads(Path(design_path).read_text())
    try:
        rotors = design["rotors"]
        speed_limits_hz(design)
        float(design["analysis"]["cond_F"])
        design["name"]
    except (KeyError, TypeError, IndexError, ValueError) as e:
        raise ValueError(f"{design_path}: not a design file with rotors and an analysis ({e})")
    missing = [
        k
        for k in ["time"] + [f"plant.thrust[{i}]" for i in range(1, len(rotors) + 1)]
        if k not in cols
    ]
    if missing:
        raise ValueError(f"{csv}: no column {missing[0]} (run with the plant's thrust outputs)")
    return cols, design


def main(argv):
    if len(argv) < 4 or len(argv) % 2 != 0:
        sys.exit(f"usage: {Path(argv[0]).name} OUT.png CSV DESIGN [CSV DESIGN ...]")
    out = Path(argv[1])
    try:
        runs = [checked_run(argv[i], argv[i + 1]) for i in range(2, len(argv), 2)]
    except (OSError, ValueError) as e:
        sys.exit(f"plot_rotor_speed_comparison: {e}")
    reference_min, reference_max = speed_limits_hz(runs[0][1])
    fig, axes = plt.subplots(len(runs), 1, figsize=(10, 3.6 * len(runs)), sharex=True, sharey=True)
    for ax, (cols, design) in zip(np.atleast_1d(axes), runs):
        speed = rotor_speeds_hz(cols, design)
        plot_traces(ax, cols["time"], speed, [f"w_{i + 1}" for i in range(len(speed))])
        w_min, w_max = speed_limits_hz(design)
        ax.axhline(
            reference_max,
            color="C3",
            ls="--",
            lw=1.2,
            label=f"{reference_max:.0f} Hz ({runs[0][1]['name']})",
        )
        ax.axhline(reference_min, color="k", ls=":", lw=1, label=f"w_min {reference_min:.0f} Hz")
        peak, above = run_figures(cols, design, reference_max)
        cond = design["analysis"]["cond_F"]
        ax.set_title(
            f"{design['name']}: cond(F) = {float(cond):.2f}, its w_max {w_max:.0f} Hz\n"
            f"peak {peak:.0f} Hz; a rotor above {reference_max:.0f} Hz {100 * above:.0f} % of the time",
            fontsize=9,
        )
        ax.set_ylabel("rotor speed ω/2π [Hz] (FMU: rad/s)")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
        print(
            f"{design['name']}: cond(F) {float(cond):.4g}, peak rotor speed {peak:.1f} Hz, above {reference_max:.0f} Hz {above:.3f} of the time"
        )
    np.atleast_1d(axes)[-1].set_xlabel("time [s]")
    fig.suptitle(
        "Rotor speeds on the Tognon & Franchi trajectory (Fig. 5 vs Fig. 6)", x=0.02, ha="left"
    )
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main(sys.argv)
