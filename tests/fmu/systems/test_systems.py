"""The papers' scenarios run by the bundled master on the built .ssp systems."""

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

SOURCE = Path(os.environ.get("AEROWRENCH_SOURCE_DIR", Path(__file__).resolve().parents[3]))
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", SOURCE / "build"))
COSIM = BUILD / "fmu/master/aerowrench-cosim"
SYSTEMS = BUILD / "systems"
sys.path.insert(0, str(SOURCE / "scripts"))
sys.path.insert(0, str(SOURCE / "fmu/systems"))
sys.path.insert(0, str(SOURCE / "tests/support"))
import generate_ssd  # noqa: E402
import summarise_runs  # noqa: E402
from reference_designs import design  # noqa: E402

from aerowrench import metrics  # noqa: E402

NAMES = [
    "pk_contact",
    "pk_contact_isotropic",
    "pk_contact_realistic",
    "tf_tracking",
    "tf_tracking_nonoptimised",
    "tf_tracking_nonideal",
    "tf_tracking_realistic",
    "tf_tracking_n8",
    "tf_failure_n8",
    "tf_failure_n8_unaware",
    "tf_failure_n8_fault_tolerant",
    "tf_failure_n7",
]


def run(system, tmp_path, *args):
    out = tmp_path / f"{system}.csv"
    proc = subprocess.run(
        [str(COSIM), str(SYSTEMS / f"{system}.ssp"), "-o", str(out), "--no-progress", *args],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    return metrics.load_csv(out)


@pytest.mark.parametrize("name", NAMES)
def test_checked_in_ssd_is_the_generator_output(name):
    spec = json.loads((SOURCE / f"fmu/systems/{name}.system.json").read_text())
    assert (
        generate_ssd.generate(spec, SOURCE / "modelDescription")
        == (SOURCE / f"fmu/systems/{name}.ssd").read_text()
    )


def spec_with(plant=None, controller=None):
    spec = json.loads((SOURCE / "fmu/systems/tf_tracking.system.json").read_text())
    spec["plant"].update(plant or {})
    spec["controller"].update(controller or {})
    return spec


def test_bindings_are_what_fmpy_simulate_ssp_reads_as_written():
    """Enumerations as the ssv:Integer of the item named in the spec; a Boolean bound only where
    it differs from the FMU's start (false is its start), and true, since simulate_ssp takes any
    Boolean binding as true."""
    text = generate_ssd.generate(
        spec_with({"wall_enabled": True, "tool_enabled": False}), SOURCE / "modelDescription"
    )
    assert (
        '<ssv:Parameter name="allocator"><ssv:Integer value="2"/></ssv:Parameter>'
        "<!-- null_space_shift -->" in text
    )
    assert '<ssv:Parameter name="wall_enabled"><ssv:Boolean value="true"/>' in text
    assert "tool_enabled" not in text and "ssv:String" not in text
    with pytest.raises(SystemExit, match="'fastest' is not an item of allocator"):
        generate_ssd.generate(
            spec_with(controller={"allocator": "fastest"}), SOURCE / "modelDescription"
        )


def test_a_boolean_binding_of_false_over_a_true_start_is_refused(tmp_path):
    models = tmp_path / "models"
    models.mkdir()
    for name in ("DronePlant", "DroneController"):
        text = (SOURCE / f"modelDescription/{name}.xml").read_text()
        (models / f"{name}.xml").write_text(
            text.replace('<Boolean start="false"/>', '<Boolean start="true"/>')
        )
    with pytest.raises(SystemExit, match="wall_enabled = false differs from its start"):
        generate_ssd.generate(spec_with({"wall_enabled": False}), models)


def window(cols, a, b):
    return (cols["time"] >= a) & (cols["time"] <= b)


@pytest.mark.parametrize(
    "system, design_file",
    [
        ("pk_contact", "park_kim_optimised.json"),
        ("pk_contact_isotropic", "park_kim_isotropic.json"),
    ],
)
def test_park_kim_contact_scenario(system, design_file, tmp_path):
    cols = run(system, tmp_path)
    d = design(design_file)
    mg = d["mass"] * d["gravity"]
    hold = window(cols, 15.0, 25.0)
    assert cols["time"][-1] == pytest.approx(25.0)
    fc = cols["plant.ft_force_B[1]"][hold]
    assert abs(fc.mean() - 45.0) <= 0.01 * 45.0, fc.mean()
    final = window(cols, 20.0, 25.0)
    f_B = np.stack([cols[f"plant.body_force_B[{i}]"][final] for i in (1, 2, 3)], axis=1).mean(
        axis=0
    )
    assert f_B == pytest.approx([45.0, 0.0, mg], abs=0.02 * 45.0)
    n = len(d["rotors"])
    cmd = np.stack([cols[f"controller.thrust_cmd[{i}]"] for i in range(1, n + 1)], axis=1)
    assert cmd.min() >= d["rotors"][0]["thrust_min"] - 1e-9
    assert cmd.max() <= d["rotors"][0]["thrust_max"] + 1e-9
    tracking = metrics.tracking_metrics(cols)
    assert tracking["max_attitude_error"] < math.sin(math.radians(1.0))
    print(
        f"{system}: mean contact force 15-25 s {fc.mean():.4f} N, body force 20-25 s {f_B.round(4)}, "
        f"thrust {cmd.min():.4f}..{cmd.max():.4f} N, max attitude error {tracking['max_attitude_error']:.2e}"
    )


def rotor_speeds_hz(cols, d):
    n = len(d["rotors"])
    thrust = np.stack([cols[f"plant.thrust[{i}]"] for i in range(1, n + 1)], axis=1)
    return np.sqrt(np.maximum(thrust, 0) / d["rotors"][0]["thrust_coefficient"]) / (2 * math.pi)


def test_tognon_tracking_with_the_optimised_design(tmp_path):
    cols = run("tf_tracking", tmp_path)
    d = design("tognon_n7_optimised.json")
    speed = rotor_speeds_hz(cols, d)
    assert speed.min() >= 16.0 - 1e-6 and speed.max() <= 130.0 + 1e-6, (speed.min(), speed.max())
    assert cols["controller.saturated"].max() == 0.0
    m = metrics.tracking_metrics(cols)
    assert m["max_position_error_m"] < 0.01
    assert m["max_attitude_error"] < math.sin(math.radians(1.0))
    print(
        f"tf_tracking: rotor speed {speed.min():.2f}..{speed.max():.2f} Hz, max |e_p| "
        f"{m['max_position_error_m']:.2e} m, max |e_R| {m['max_attitude_error']:.2e}"
    )


def test_tognon_tracking_with_the_n8_design_as_well_as_n7(tmp_path):
    """Tech. report Fig. 8: the n = 8 design flies the same trajectory as well as n = 7. Bounds:
    within the rotor limits and unsaturated, and each error below twice the n = 7 run's (itself
    below the n = 7 test's 0.01 m and sin 1 deg)."""
    n7 = summarise_runs.tracking_figures(
        run("tf_tracking", tmp_path), design("tognon_n7_optimised.json")
    )
    d = design("tognon_n8_optimised.json")
    cols = run("tf_tracking_n8", tmp_path)
    f = summarise_runs.tracking_figures(cols, d)
    speed = rotor_speeds_hz(cols, d)
    assert speed.min() >= 16.0 - 1e-6 and speed.max() <= 130.0 + 1e-6, (speed.min(), speed.max())
    assert f["saturated_fraction"] == 0.0
    for key in ("max_position_error_m", "max_attitude_error", "e_p_mean_m2", "e_R_mean"):
        assert f[key] < 2.0 * n7[key], (key, f[key], n7[key])
    print(
        f"tf_tracking_n8: rotor speed {speed.min():.2f}..{speed.max():.2f} Hz, max |e_p| "
        f"{f['max_position_error_m']:.2e} m (n = 7: {n7['max_position_error_m']:.2e}), max |e_R| "
        f"{f['max_attitude_error']:.2e} (n = 7: {n7['max_attitude_error']:.2e})"
    )


def test_tognon_tracking_with_the_non_optimised_design_needs_more(tmp_path):
    """Fig. 6 / report Sec. G: flown without saturation (its limit lifted to 1000 Hz), the
    non-optimised design (the 130 Hz design's directions) tracks the trajectory as the optimised
    one does, but needs rotor speeds beyond 130 Hz for the whole run; the optimised design stays
    within 16..130 Hz (test above)."""
    d = design("tognon_n7_nonoptimised_unsaturated.json")
    limited = design("tognon_n7_nonoptimised.json")
    for r, s in zip(d["rotors"], limited["rotors"]):
        assert r["direction"] == s["direction"] and r["thrust_max"] > s["thrust_max"]
    cols = run("tf_tracking_nonoptimised", tmp_path)
    speed = rotor_speeds_hz(cols, d)
    assert cols["controller.saturated"].max() == 0.0
    m = metrics.tracking_metrics(cols)
    assert m["max_position_error_m"] < 0.01
    assert m["max_attitude_error"] < math.sin(math.radians(1.0))
    assert np.all(speed.max(axis=1) > 130.0), speed.max(axis=1).min()
    assert speed.max() > 2 * 130.0
    print(
        f"tf_tracking_nonoptimised: rotor speed up to {speed.max():.2f} Hz, the fastest rotor "
        f"at least {speed.max(axis=1).min():.2f} Hz, max |e_p| {m['max_position_error_m']:.2e} m"
    )


def test_realistic_contact_hits_the_wall_from_a_gap_and_saturates_often(tmp_path):
    d = design("park_kim_optimised.json")
    ideal = summarise_runs.contact_figures(run("pk_contact", tmp_path), d)
    cols = run("pk_contact_realistic", tmp_path)
    f = summarise_runs.contact_figures(cols, d)
    # The tip starts 5 cm from the wall: it touches only once the force ramp (from 5 s) drives
    # the vehicle forward, and hits with a force far above the one asked for then.
    assert 5.0 < f["first_contact_s"] < 8.0, f
    at_impact = cols["controller.ref_contact_force_W[1]"][cols["time"] >= f["first_contact_s"]][0]
    assert at_impact < 5.0 and f["impact_peak_force_N"] > 10.0, (at_impact, f)
    hold = summarise_runs.window_mask(cols["time"], summarise_runs.HOLD_S)
    assert cols["plant.in_contact"][hold].min() == 1.0
    assert abs(f["hold_force_mean_N"] - 45.0) < 0.05 * 45.0, f
    # The optimised design has almost no thrust margin at the contact point: with the motor lag
    # the allocator saturates for much of the run, more than in the ideal run.
    assert f["saturated_fraction"] > 0.3 and f["saturated_fraction"] > ideal["saturated_fraction"]
    print(
        f"pk_contact_realistic: first contact {f['first_contact_s']:.3f} s, impact peak "
        f"{f['impact_peak_force_N']:.2f} N, hold {f['hold_force_mean_N']:.3f} +- "
        f"{f['hold_force_std_N']:.3f} N, saturated {f['saturated_fraction']:.3f} of the run "
        f"(ideal {ideal['saturated_fraction']:.3f})"
    )


@pytest.mark.parametrize(
    "system, max_position_error_m",
    [("tf_tracking_nonideal", 0.05), ("tf_tracking_realistic", 0.01)],
)
def test_non_ideal_tracking_stays_close_without_larger_inputs(
    system, max_position_error_m, tmp_path
):
    """Tech. report Sec. B: the tracking error stays small and the inputs do not increase
    with respect to the ideal case (here: the peak rotor speed within 10 %)."""
    d = design("tognon_n7_optimised.json")
    ideal = summarise_runs.tracking_figures(run("tf_tracking", tmp_path), d)
    f = summarise_runs.tracking_figures(run(system, tmp_path), d)
    assert f["max_position_error_m"] < max_position_error_m, f
    assert f["max_attitude_angle_deg"] < 3.0, f
    assert f["saturated_fraction"] == 0.0
    assert f["max_speed_Hz"] < 1.1 * ideal["max_speed_Hz"], (f, ideal)
    print(
        f"{system}: max |e_p| {f['max_position_error_m']:.3e} m, max attitude error "
        f"{f['max_attitude_angle_deg']:.3f} deg, rotor speed {f['min_speed_Hz']:.2f}.."
        f"{f['max_speed_Hz']:.2f} Hz (ideal ..{ideal['max_speed_Hz']:.2f} Hz)"
    )


def run_failing(system, tmp_path, *args):
    proc = subprocess.run(
        [str(COSIM), str(SYSTEMS / f"{system}.ssp"), "-o", str(tmp_path / "x.csv"), "--no-progress"]
        + list(args),
        capture_output=True,
        text=True,
        timeout=600,
    )
    return proc.returncode, proc.stderr


def test_the_bundled_master_sets_the_motor_model(tmp_path):
    """tf_tracking_nonideal (noisy commands, tau = 0.08 s) with the thrust lag instead of the
    default rotor-speed lag gives other thrusts; without lag the models give the same run."""
    thrust = lambda cols: metrics.vector(cols, "plant.thrust", 7)
    stop = ["--stop", "1.0"]
    speed_model = run("tf_tracking_nonideal", tmp_path, *stop, "--set", "plant.motor_model=0")
    thrust_model = run("tf_tracking_nonideal", tmp_path, *stop, "--set", "plant.motor_model=1")
    assert np.abs(thrust(thrust_model) - thrust(speed_model)).max() > 0.01
    ideal = run("tf_tracking", tmp_path, *stop)
    ideal_thrust_model = run("tf_tracking", tmp_path, *stop, "--set", "plant.motor_model=1")
    assert np.array_equal(thrust(ideal), thrust(ideal_thrust_model))
    code, message = run_failing("tf_tracking", tmp_path, *stop, "--set", "plant.motor_model=2")
    assert code != 0 and "motor_model" in message, message


def test_model_errors_reach_the_plant_fmu(tmp_path):
    """Through the bundled master and the plant FMU: a centre of mass at c turns the rotor wrench
    about the centre into [f; tau - c x f] from the first step (the same thrusts: tau - c x f
    against the run without it), and turned rotor directions change the force for a given seed
    only (the same seed gives the same run)."""

    def first_wrench(*sets):
        args = ["--stop", "0.002"] + [a for s in sets for a in ("--set", s)]
        cols = run("tf_tracking", tmp_path, *args)
        f = np.array([cols[f"plant.body_force_B[{k}]"][1] for k in (1, 2, 3)])
        tau = np.array([cols[f"plant.body_torque_B[{k}]"][1] for k in (1, 2, 3)])
        thrust = np.array([cols[f"plant.thrust[{i}]"][1] for i in range(1, 8)])
        return f, tau, thrust

    f0, tau0, u0 = first_wrench()
    c = np.array([0.05, -0.02, 0.01])
    f, tau, u = first_wrench(*(f"plant.com_offset_B[{k + 1}]={c[k]}" for k in range(3)))
    assert np.array_equal(u, u0) and np.allclose(f, f0, atol=1e-12)
    assert np.allclose(tau, tau0 - np.cross(c, f0), atol=1e-12), (tau, tau0 - np.cross(c, f0))
    turned = first_wrench("plant.rotor_direction_error=0.05", "plant.seed=3")
    again = first_wrench("plant.rotor_direction_error=0.05", "plant.seed=3")
    other = first_wrench("plant.rotor_direction_error=0.05", "plant.seed=4")
    assert np.array_equal(turned[0], again[0]) and np.array_equal(turned[2], u0)
    assert np.linalg.norm(turned[0] - f0) > 1e-3 and np.linalg.norm(other[0] - turned[0]) > 1e-3
