"""Plots a co-simulation CSV (columns `time` and `<component>.<variable>`).

contact  : Park & Kim Fig. 8 - desired and measured contact force, body force, body torque,
           rotor inputs with their bounds; the scenario's phases shaded.
tracking : Tognon & Franchi Fig. 5 - position with its reference, tracking errors, body z-axis,
           rotor speeds with limits.

Traces that coincide (Park & Kim's rotors come in pairs, y and z of the trajectory) are told
apart by their line styles; a panel whose values are constant to round-off is drawn with a
readable span and says so.
"""

import argparse
import json
import sys
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Patch

from .attitude import rotation_angle_rad
from .metrics import load_csv

# Park & Kim Sec. IV-B: hover, quintic ramp of the contact wrench, hold.
CONTACT_PHASES = [
    (0, 5, "#fff3b0", "hover"),
    (5, 15, "#d8f3dc", "ramp"),
    (15, 25, "#dddddd", "hold"),
]
LINE_STYLES = ["-", "--", ":", "-."]


def channels(cols, prefix, count):
    return [cols[f"{prefix}[{i}]"] for i in range(1, count + 1) if f"{prefix}[{i}]" in cols]


def line_style(i):
    """Trace i: its colour, a line style, and a width that shrinks with i, so that a trace
    drawn over an equal one leaves the earlier visible around it."""
    return {
        "color": f"C{i % 10}",
        "ls": LINE_STYLES[i % len(LINE_STYLES)],
        "lw": max(0.7, 2.8 - 0.35 * i),
    }


def rotor_speeds_hz(cols, design):
    """Each rotor's speed from its thrust, T = c_f w^2 (w in rad/s), in Hz."""
    c_f = [r["thrust_coefficient"] for r in design["rotors"]]
    thrust = channels(cols, "plant.thrust", len(c_f))
    return [np.sqrt(np.maximum(u, 0) / c_f[i]) / (2 * np.pi) for i, u in enumerate(thrust)]


def speed_limits_hz(design):
    """(w_min, w_max) in Hz of the design's first rotor."""
    r = design["rotors"][0]
    return tuple(
        float(np.sqrt(r[k] / r["thrust_coefficient"]) / (2 * np.pi))
        for k in ("thrust_min", "thrust_max")
    )


def plot_traces(ax, t, traces, labels):
    for i, (y, label) in enumerate(zip(traces, labels)):
        ax.plot(t, y, label=label, **line_style(i))


def readable_span(ax, traces, min_span):
    """Keeps a panel whose traces span less than min_span from being scaled to round-off:
    the axis then spans min_span around the values and the panel says how flat they are."""
    if not traces:
        return
    values = np.concatenate([np.asarray(y, float) for y in traces])
    values = values[np.isfinite(values)]
    if values.size == 0:
        return
    low, high = float(values.min()), float(values.max())
    if high - low >= min_span:
        return
    middle = 0.5 * (low + high)
    ax.set_ylim(middle - min_span, middle + min_span)
    ax.text(
        0.99,
        0.04,
        f"every value within {high - low:.1e} of every other (axis spans ±{min_span:g})",
        transform=ax.transAxes,
        ha="right",
        fontsize=8,
    )


def shade_phases(ax, phases):
    for a, b, colour, _ in phases:
        ax.axvspan(a, b, color=colour, alpha=0.5, lw=0)


def phase_legend(fig, phases):
    handles = [
        Patch(color=colour, alpha=0.5, label=f"{name} {a:g}-{b:g} s")
        for a, b, colour, name in phases
    ]
    fig.legend(handles=handles, loc="upper right", ncol=len(handles), fontsize=8, title="phase")


def finish(fig, axes, title, out):
    for ax in axes:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title, x=0.02, ha="left")
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(out, dpi=120)


def plot_contact(cols, design, out):
    t = cols["time"]
    n = len(design["rotors"])
    fig, axes = plt.subplots(4, 1, figsize=(10, 12), sharex=True)
    for ax in axes:
        shade_phases(ax, CONTACT_PHASES)
    force = [
        cols[c] for c in ("controller.ref_contact_force_W[1]", "plant.ft_force_B[1]") if c in cols
    ]
    plot_traces(
        axes[0], t, force, ["desired f_d,x (world)", "measured F/T f_x (body)"][: len(force)]
    )
    axes[0].set_ylabel("contact force [N]")
    body_force = channels(cols, "plant.body_force_B", 3)
    plot_traces(axes[1], t, body_force, ["f_x", "f_y", "f_z"])
    readable_span(axes[1], body_force, 1e-3)
    axes[1].set_ylabel("body force [N]")
    body_torque = channels(cols, "plant.body_torque_B", 3)
    plot_traces(axes[2], t, body_torque, ["τ_x", "τ_y", "τ_z"])
    readable_span(axes[2], body_torque, 1e-3)
    axes[2].set_ylabel("body torque [N m]")
    thrust = channels(cols, "plant.thrust", n)
    plot_traces(axes[3], t, thrust, [f"u_{i + 1}" for i in range(len(thrust))])
    umin = min(r["thrust_min"] for r in design["rotors"])
    umax = max(r["thrust_max"] for r in design["rotors"])
    for bound, name in ((umin, "u_min"), (umax, "u_max")):
        axes[3].axhline(bound, color="k", ls="--", lw=1, label=name)
    axes[3].set_ylabel("rotor input [N]")
    phase_legend(fig, CONTACT_PHASES)
    finish(fig, axes, f"Contact scenario: {design['name']}", out)


def plot_tracking(cols, design, out):
    t = cols["time"]
    fig, axes = plt.subplots(5, 1, figsize=(10, 14), sharex=True)
    position = channels(cols, "plant.true_p_W", 3)
    reference = channels(cols, "controller.ref_p_W", 3)
    plot_traces(axes[0], t, position, ["x", "y", "z"])
    for i, r in enumerate(reference):
        axes[0].plot(t, r, color="k", ls=LINE_STYLES[i], lw=0.8, label=f"{'xyz'[i]}_d")
    axes[0].set_ylabel("position [m]")
    if len(position) == 3 and len(reference) == 3:
        error = [r - p for r, p in zip(reference, position)]
        plot_traces(axes[1], t, error, ["x_d - x", "y_d - y", "z_d - z"])
        axes[1].plot(
            t, np.linalg.norm(np.stack(error, axis=1), axis=1), color="k", lw=0.8, label="|p_d - p|"
        )
        readable_span(axes[1], error, 1e-6)
    axes[1].set_ylabel("position error [m]")
    q = channels(cols, "plant.true_q_WB", 4)
    q_d = channels(cols, "controller.ref_q_WB", 4)
    if len(q) == 4 and len(q_d) == 4:
        angle = np.degrees(rotation_angle_rad(np.stack(q, axis=1), np.stack(q_d, axis=1)))
        plot_traces(axes[2], t, [angle], ["angle of R_d^T R"])
        readable_span(axes[2], [angle], 1e-6)
    axes[2].set_ylabel("attitude error [deg]")
    if len(q) == 4:
        w, x, y, z = q
        # z-axis of the body in the world frame: third column of R_WB.
        plot_traces(
            axes[3],
            t,
            [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)],
            ["z_B·x_W", "z_B·y_W", "z_B·z_W"],
        )
    axes[3].set_ylabel("body z-axis")
    speed = rotor_speeds_hz(cols, design)
    plot_traces(axes[4], t, speed, [f"w_{i + 1}" for i in range(len(speed))])
    for limit_hz, name in zip(speed_limits_hz(design), ("w_min", "w_max")):
        axes[4].axhline(limit_hz, color="k", ls="--", lw=1, label=name)
    axes[4].set_ylabel("rotor speed ω/2π [Hz] (FMU: rad/s)")
    finish(fig, axes, f"Tracking scenario: {design['name']}", out)


def main():
    """aerowrench-plot-cosim KIND CSV DESIGN OUT.png (scripts/plot_cosim.py)."""
    matplotlib.use("Agg")
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("kind", choices=["contact", "tracking"])
    parser.add_argument("csv")
    parser.add_argument("design")
    parser.add_argument("out")
    args = parser.parse_args()
    try:
        cols = load_csv(args.csv)
        design = json.loads(Path(args.design).read_text())
    except (OSError, ValueError) as e:
        sys.exit(f"plot_cosim: {e}")
    if "time" not in cols:
        sys.exit(f"plot_cosim: {args.csv} has no 'time' column")
    (plot_contact if args.kind == "contact" else plot_tracking)(cols, design, args.out)
    print(args.out)


if __name__ == "__main__":
    main()
