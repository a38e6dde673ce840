#!/usr/bin/env python3
"""Prints the figures of the demo's runs next to the papers' claims.

summarise_runs.py RESULTS_DIR
"""

import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from aerowrench_py import metrics  # noqa: E402


def design(name):
    return json.loads((ROOT / "design/designs" / name).read_text())


def thrusts(cols, d):
    return np.stack([cols[f"plant.thrust[{i}]"] for i in range(1, len(d["rotors"]) + 1)], axis=1)


def contact(results, system, design_name):
    path = results / f"{system}.csv"
    if not path.exists():
        return
    cols, d = metrics.load_csv(path), design(design_name)
    t = cols["time"]
    hold = (t >= 15.0) & (t <= 25.0)
    f = np.stack([cols[f"plant.body_force_B[{i}]"][t >= 20.0] for i in (1, 2, 3)], axis=1).mean(
        axis=0
    )
    u = thrusts(cols, d)
    m = metrics.tracking_metrics(cols)
    print(f"{system} ({d['name']}):")
    print(
        f"  mean contact force 15-25 s: {cols['plant.ft_force_B[1]'][hold].mean():.4f} N (target 45 N)"
    )
    print(
        f"  body force 20-25 s: [{f[0]:.3f}, {f[1]:.3f}, {f[2]:.3f}] N (target [45, 0, mg = {d['mass'] * d['gravity']:.3f}])"
    )
    print(
        f"  rotor thrust range: {u.min():.4f} .. {u.max():.4f} N (bounds {d['rotors'][0]['thrust_min']} .. {d['rotors'][0]['thrust_max']} N)"
    )
    print(
        f"  max attitude error |e_R|: {m['max_attitude_error']:.2e}, max position error {m['max_position_error_m']:.2e} m"
    )
    if "controller.saturated" in cols:
        print(
            f"  allocator saturated: {metrics.integrate(cols['controller.saturated'], t) / (t[-1] - t[0]):.3f} of the time"
        )


def tracking(results, system, design_name):
    path = results / f"{system}.csv"
    if not path.exists():
        return
    cols, d = metrics.load_csv(path), design(design_name)
    speed = np.sqrt(np.maximum(thrusts(cols, d), 0) / d["rotors"][0]["thrust_coefficient"]) / (
        2 * math.pi
    )
    m = metrics.tracking_metrics(cols)
    print(f"{system} ({d['name']}, cond F = {d['analysis'].get('cond_F', float('nan')):.3f}):")
    print(f"  rotor speed range: {speed.min():.2f} .. {speed.max():.2f} Hz (limits 16 .. 130 Hz)")
    print(
        f"  max |p_d - p| = {m['max_position_error_m']:.2e} m, mean e_p = {m['e_p_mean_m2']:.2e} m^2, "
        f"max |e_R| = {m['max_attitude_error']:.2e}"
    )


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    results = Path(sys.argv[1])
    contact(results, "pk_contact", "park_kim_optimised.json")
    contact(results, "pk_contact_isotropic", "park_kim_isotropic.json")
    tracking(results, "tf_tracking", "tognon_n7_optimised.json")


if __name__ == "__main__":
    main()
