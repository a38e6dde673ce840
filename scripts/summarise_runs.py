#!/usr/bin/env python3
"""Prints the figures of the demo's runs next to the papers' claims: each task's ideal run,
its realistic variant and (tracking) the tech. report's standard non-ideal case and the n = 8
design (tech. report Fig. 8) side by side.

summarise_runs.py RESULTS_DIR
"""

import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
from aerowrench import metrics  # noqa: E402
from aerowrench.attitude import rotation_angle_rad  # noqa: E402

HOLD_S = (15.0, 25.0)  # Park & Kim: the contact wrench is held from 15 s to 25 s
IMPACT_WINDOW_S = 1.0  # the impact transient: the first second after the first contact

CONTACT_RUNS = [
    ("pk_contact", "park_kim_optimised.json", "ideal"),
    ("pk_contact_realistic", "park_kim_optimised.json", "realistic"),
    ("pk_contact_isotropic", "park_kim_isotropic.json", "isotropic, ideal"),
]
TRACKING_RUNS = [
    ("tf_tracking", "tognon_n7_optimised.json", "ideal"),
    ("tf_tracking_realistic", "tognon_n7_optimised.json", "realistic"),
    ("tf_tracking_nonideal", "tognon_n7_optimised.json", "report Sec. B"),
    ("tf_tracking_n8", "tognon_n8_optimised.json", "n = 8, ideal"),
    ("tf_tracking_nonoptimised", "tognon_n7_nonoptimised_unsaturated.json", "non-optimised"),
]

CONTACT_ROWS = [
    ("first_contact_s", "first contact [s]", "{:.3f}"),
    (
        "impact_peak_force_N",
        f"peak F/T force {IMPACT_WINDOW_S:g} s after first contact [N]",
        "{:.2f}",
    ),
    ("contact_lost_count", "contact lost after first contact [times]", "{:d}"),
    ("hold_force_mean_N", "F/T force x mean 15-25 s [N] (target 45)", "{:.4f}"),
    ("hold_force_std_N", "F/T force x std 15-25 s [N]", "{:.4f}"),
    ("body_force_x_N", "body force x mean 20-25 s [N] (target 45)", "{:.3f}"),
    ("body_force_z_N", "body force z mean 20-25 s [N] (target mg)", "{:.3f}"),
    ("min_thrust_N", "rotor thrust min [N]", "{:.4f}"),
    ("max_thrust_N", "rotor thrust max [N]", "{:.4f}"),
    ("thrust_max_N", "rotor thrust bound [N]", "{:.4f}"),
    ("saturated_fraction", "allocator saturated [fraction of the run]", "{:.3f}"),
    ("hold_saturated_fraction", "allocator saturated [fraction of 15-25 s]", "{:.3f}"),
    ("max_attitude_error", "max attitude error |e_R| (eq. 1)", "{:.2e}"),
    ("max_attitude_angle_deg", "max attitude error angle [deg]", "{:.3f}"),
    ("max_position_error_yz_m", "max position error y, z (pose-controlled) [m]", "{:.2e}"),
]
TRACKING_ROWS = [
    ("e_p_mean_m2", "mean e_p = |p_d - p|^2 [m^2]", "{:.2e}"),
    ("e_p_std_m2", "std e_p [m^2]", "{:.2e}"),
    ("e_R_mean", "mean e_R = |e_R|^2", "{:.2e}"),
    ("e_R_std", "std e_R", "{:.2e}"),
    ("max_position_error_m", "max |p_d - p| [m]", "{:.2e}"),
    ("max_attitude_error", "max |e_R|", "{:.2e}"),
    ("max_attitude_angle_deg", "max attitude error angle [deg]", "{:.3f}"),
    ("min_speed_Hz", "rotor speed ω/2π min [Hz] (limit 16)", "{:.2f}"),
    ("max_speed_Hz", "rotor speed ω/2π max [Hz] (limit 130; non-optimised 1000)", "{:.2f}"),
    ("mean_speed_Hz", "rotor speed ω/2π mean [Hz]", "{:.2f}"),
    ("saturated_fraction", "allocator saturated [fraction of the run]", "{:.3f}"),
]


def design(name):
    return json.loads((ROOT / "design/designs" / name).read_text())


def thrusts(cols, d):
    return metrics.vector(cols, "plant.thrust", len(d["rotors"]))


def max_attitude_angle_deg(cols):
    q = metrics.vector(cols, "plant.true_q_WB", 4)
    q_d = metrics.vector(cols, "controller.ref_q_WB", 4)
    return float(np.degrees(rotation_angle_rad(q, q_d)).max())


def fraction_of_time(flag, t):
    """Time fraction of [t[0], t[-1]] with flag > 0.5 (trapezoidal, as metrics does)."""
    if len(t) < 2:
        return float("nan")
    return float(metrics.integrate(flag > 0.5, t) / (t[-1] - t[0]))


def window_mask(t, window):
    return (t >= window[0]) & (t <= window[1])


def contact_figures(cols, d):
    """The contact task's figures: impact, force held over HOLD_S, thrust use, saturation."""
    t = cols["time"]
    force_x = cols["plant.ft_force_B[1]"]
    touching = cols["plant.in_contact"] > 0.5
    out = {}
    if touching.any():
        first = int(np.argmax(touching))
        out["first_contact_s"] = float(t[first])
        impact = (t >= t[first]) & (t <= t[first] + IMPACT_WINDOW_S)
        out["impact_peak_force_N"] = float(force_x[impact].max())
        after = touching[first:].astype(int)
        out["contact_lost_count"] = int(np.count_nonzero(np.diff(after) < 0))
    hold = window_mask(t, HOLD_S)
    if hold.any():
        out["hold_force_mean_N"] = float(force_x[hold].mean())
        out["hold_force_std_N"] = float(force_x[hold].std())
        saturated = cols.get("controller.saturated")
        if saturated is not None:
            out["hold_saturated_fraction"] = fraction_of_time(saturated[hold], t[hold])
    final = t >= 20.0
    if final.any():
        out["body_force_x_N"] = float(cols["plant.body_force_B[1]"][final].mean())
        out["body_force_z_N"] = float(cols["plant.body_force_B[3]"][final].mean())
    u = thrusts(cols, d)
    out["min_thrust_N"] = float(u.min())
    out["max_thrust_N"] = float(u.max())
    out["thrust_max_N"] = float(min(r["thrust_max"] for r in d["rotors"]))
    if "controller.saturated" in cols:
        out["saturated_fraction"] = fraction_of_time(cols["controller.saturated"], t)
    m = metrics.tracking_metrics(cols)
    out["max_attitude_error"] = m["max_attitude_error"]
    out["max_attitude_angle_deg"] = max_attitude_angle_deg(cols)
    # x is force-controlled (Park & Kim Sec. IV-B: S_p = diag(0, 1, 1, 1, 1, 1)).
    e_p = metrics.vector(cols, "controller.ref_p_W", 3) - metrics.vector(cols, "plant.true_p_W", 3)
    out["max_position_error_yz_m"] = float(np.linalg.norm(e_p[:, 1:], axis=1).max())
    return out


def tracking_figures(cols, d):
    """The tracking task's figures: the tech. report's eq. 1 metrics, rotor speeds, saturation."""
    t = cols["time"]
    m = metrics.tracking_metrics(cols)
    out = {key: m[key] for key in ("e_p_mean_m2", "e_p_std_m2", "e_R_mean", "e_R_std")}
    out["max_position_error_m"] = m["max_position_error_m"]
    out["max_attitude_error"] = m["max_attitude_error"]
    out["max_attitude_angle_deg"] = max_attitude_angle_deg(cols)
    c_f = np.array([r["thrust_coefficient"] for r in d["rotors"]])
    speed = np.sqrt(np.maximum(thrusts(cols, d), 0.0) / c_f) / (2 * math.pi)
    out["min_speed_Hz"] = float(speed.min())
    out["max_speed_Hz"] = float(speed.max())
    out["mean_speed_Hz"] = float(speed.mean())
    if "controller.saturated" in cols:
        out["saturated_fraction"] = fraction_of_time(cols["controller.saturated"], t)
    return out


def table(title, columns, rows):
    """Text table: one line per row, one column per (label, figures); '-' where a figure is
    missing (run not made, or no such event)."""
    width = max(len(label) for _, label, _ in rows) + 2
    cell = max(14, *(len(label) + 2 for label, _ in columns))
    lines = [title, " " * width + "".join(f"{label:>{cell}}" for label, _ in columns)]
    for key, label, fmt in rows:
        cells = []
        for _, figures in columns:
            value = figures.get(key) if figures is not None else None
            cells.append(f"{'-' if value is None else fmt.format(value):>{cell}}")
        lines.append(f"  {label:<{width - 2}}" + "".join(cells))
    return "\n".join(lines)


def figures_of(results, runs, compute):
    columns = []
    for system, design_name, label in runs:
        path = results / f"{system}.csv"
        figures = compute(metrics.load_csv(path), design(design_name)) if path.exists() else None
        columns.append((label, figures))
    return columns


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    results = Path(sys.argv[1])
    names = ", ".join(f"{label} = {system}" for system, _, label in CONTACT_RUNS)
    print(
        table(
            f"Park & Kim contact ({names})",
            figures_of(results, CONTACT_RUNS, contact_figures),
            CONTACT_ROWS,
        )
    )
    print()
    names = ", ".join(f"{label} = {system}" for system, _, label in TRACKING_RUNS)
    print(
        table(
            f"Tognon & Franchi tracking ({names})",
            figures_of(results, TRACKING_RUNS, tracking_figures),
            TRACKING_ROWS,
        )
    )


if __name__ == "__main__":
    main()
