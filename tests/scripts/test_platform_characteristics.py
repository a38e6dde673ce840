"""scripts/platform_characteristics against a hand case, the LP's dual solved by vertex
enumeration, the design files' own zero-torque force reach, and the momentum-theory closed form."""

import importlib.machinery
import importlib.util
import itertools
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts/platform_characteristics"
_loader = importlib.machinery.SourceFileLoader("platform_characteristics", str(SCRIPT))
_spec = importlib.util.spec_from_loader("platform_characteristics", _loader)
pc = importlib.util.module_from_spec(_spec)
_loader.exec_module(pc)

DESIGNS = ROOT / "design/designs"


def quad_all_up(t_max=10.0):
    """Four rotors pointing up on a square, alternating spin: zero torque at equal thrusts."""
    rotors = []
    for i, (x, y) in enumerate([(0.3, 0), (0, 0.3), (-0.3, 0), (0, -0.3)]):
        rotors.append(
            {
                "position": [x, y, 0.0],
                "direction": [0.0, 0.0, 1.0],
                "spin": (-1) ** i,
                "drag_ratio": 0.02,
                "thrust_min": 0.0,
                "thrust_max": t_max,
            }
        )
    return {
        "name": "quad",
        "mass": 2.0,
        "gravity": 9.81,
        "rotors": rotors,
        "hover_thrust": [2.0 * 9.81 / 4] * 4,
    }


def dual_support(F, bounds, d, torque):
    """The LP's dual, min_y sum_i max(lo_i c_i, hi_i c_i) with c = F_a^T d + F_b^T y: a convex
    piecewise-linear function of y in R^3, least at a vertex where three c_i vanish."""
    a, b = (F[3:], F[:3]) if torque else (F[:3], F[3:])
    lo, hi = np.array(bounds).T
    g, H = a.T @ d, b.T
    best = math.inf
    for idx in itertools.combinations(range(F.shape[1]), 3):
        M = H[list(idx)]
        if abs(np.linalg.det(M)) < 1e-9:
            continue
        y = np.linalg.solve(M, -g[list(idx)])
        c = g + H @ y
        best = min(best, float(np.maximum(lo * c, hi * c).sum()))
    return best


def test_rotors_pointing_up_give_the_sum_of_limits_upwards_and_nothing_sideways():
    d = quad_all_up(10.0)
    F = pc.allocation_matrix(d)
    bounds = pc.thrust_bounds(d)
    assert pc.support(F, bounds, np.array([0.0, 0.0, 1.0]), torque=False) == pytest.approx(40.0)
    assert pc.support(F, bounds, np.array([1.0, 0.0, 0.0]), torque=False) == pytest.approx(
        0.0, abs=1e-9
    )
    assert pc.support(F, bounds, np.array([0.0, 0.0, -1.0]), torque=False) == pytest.approx(
        0.0, abs=1e-9
    )
    # Roll torque with zero force: no thrust change is possible without a net force change.
    assert pc.support(F, bounds, np.array([1.0, 0.0, 0.0]), torque=True) == pytest.approx(
        0.0, abs=1e-9
    )
    row = pc.characteristics(d, pc.sphere_directions(50), 0.15)
    assert row["force_max_N"] == pytest.approx(40.0, rel=1e-3)
    assert row["force_min_N"] == pytest.approx(0.0, abs=1e-9)
    assert row["thrust_to_weight_max"] == pytest.approx(40.0 / (2.0 * 9.81), rel=1e-3)


@pytest.mark.parametrize("name", ["tognon_n7_optimised.json", "tognon_n8_optimised.json"])
@pytest.mark.parametrize("torque", [False, True])
def test_support_function_equals_the_dual_by_vertex_enumeration(name, torque):
    d = pc.load_design(DESIGNS / name)
    F, bounds = pc.allocation_matrix(d), pc.thrust_bounds(d)
    for e in pc.sphere_directions(12):
        assert pc.support(F, bounds, e, torque) == pytest.approx(
            dual_support(F, bounds, e, torque), rel=1e-7, abs=1e-9
        )


@pytest.mark.parametrize("name", ["tognon_n7_optimised.json", "tognon_n8_optimised.json"])
def test_support_along_an_axis_bounds_the_designs_radial_reach(name):
    """The design file's max_force_zero_torque_N (hyperplane shifting, design/) is the radial
    extent max{s : s e in AW}: never more than the support function along e."""
    d = pc.load_design(DESIGNS / name)
    F, bounds = pc.allocation_matrix(d), pc.thrust_bounds(d)
    axes = {
        "+x": [1, 0, 0],
        "-x": [-1, 0, 0],
        "+y": [0, 1, 0],
        "-y": [0, -1, 0],
        "+z": [0, 0, 1],
        "-z": [0, 0, -1],
    }
    for key, s in d["analysis"]["max_force_zero_torque_N"].items():
        assert pc.support(F, bounds, np.array(axes[key], float), False) >= s - 1e-6


def test_hover_power_is_the_momentum_theory_closed_form():
    d = quad_all_up()
    r = 0.1
    row = pc.characteristics(d, pc.sphere_directions(6), r)
    t = 2.0 * 9.81 / 4
    assert row["hover_power_W"] == pytest.approx(
        4 * t**1.5 / math.sqrt(2 * 1.225 * math.pi * r * r)
    )
    assert row["hover_cost_N1_5"] == pytest.approx(4 * t**1.5)


def test_trajectory_energy_integrates_the_power(tmp_path):
    d = quad_all_up()
    run = tmp_path / "run.csv"
    t = np.linspace(0.0, 2.0, 201)
    thrust = 4.0 + t  # per rotor: P = (4 + t)^1.5 / sqrt(2 rho A)
    header = "time," + ",".join(f"plant.thrust[{i}]" for i in range(1, 5))
    np.savetxt(run, np.column_stack([t] + [thrust] * 4), delimiter=",", header=header, comments="")
    row = pc.characteristics(d, pc.sphere_directions(6), 0.1, run)
    k = 4 / math.sqrt(2 * 1.225 * math.pi * 0.01)
    exact = k * (6.0**2.5 - 4.0**2.5) / 2.5
    assert row["trajectory_energy_J"] == pytest.approx(exact, rel=1e-4)
    assert row["trajectory_mean_power_W"] == pytest.approx(exact / 2.0, rel=1e-4)
    assert row["trajectory_max_power_W"] == pytest.approx(k * 6.0**1.5)


def test_bad_inputs_name_the_cause(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"mass": 1.0, "gravity": 9.81}))
    run = tmp_path / "run.csv"
    run.write_text("time,plant.thrust[1]\n0,1\n1,1\n")
    good = DESIGNS / "tognon_n7_optimised.json"
    cases = [
        ([str(bad)], "has no 'rotors'"),
        ([str(tmp_path / "missing.json")], "cannot read the design"),
        ([str(good), "--trajectory", str(run)], "no column 'plant.thrust[2]'"),
        ([str(good), "--directions", "3"], "--directions must be at least 6"),
        ([str(good), "--rotor-radius", "0"], "--rotor-radius must be positive"),
        (["--trajectory", str(run)], "must follow a design"),
    ]
    for args, message in cases:
        proc = subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True)
        assert proc.returncode != 0 and message in proc.stderr, (args, proc.stderr)


def test_writes_the_csv_table(tmp_path):
    out = tmp_path / "table.csv"
    proc = subprocess.run(
        [
            sys.executable,
            str(SCRIPT),
            str(DESIGNS / "tognon_n8_optimised.json"),
            "--directions",
            "20",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    assert "max force, worst direction [N]" in proc.stdout
    lines = out.read_text().splitlines()
    assert lines[0].startswith("design,n,force_min_N") and lines[1].startswith(
        "tognon-n8-optimised,8,"
    )


def test_directions_are_unit_vectors_with_the_axes_first():
    e = pc.sphere_directions(40)
    assert e.shape == (40, 3)
    assert np.linalg.norm(e, axis=1) == pytest.approx(np.ones(40))
    assert e[:6] == pytest.approx(np.vstack([np.eye(3), -np.eye(3)]))
    assert e[6:].mean(axis=0) == pytest.approx(np.zeros(3), abs=0.05)
