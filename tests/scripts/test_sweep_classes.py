"""Classes through a real sweep of tf_tracking (the bundled master and the built FMUs): each case
is chosen on one side of a margin predicted by aerowrench-margins, so its class is known."""

import csv
import json

from conftest import DESIGN, REPO, SYSTEMS, run_sweep

PRESET = REPO / "fmu" / "systems" / "report_gains.ssv"


def sweep(tmp_path, name, parameter, values, parameter_sets=None, motor_model=None):
    study = {
        "name": name,
        "system": str(SYSTEMS / "tf_tracking.ssp"),
        "design": str(DESIGN),
        "stop": 40.0,
        "axes": [{"label": parameter, "values": values}],
        "set": {parameter: "x"},
    }
    if motor_model is not None:
        study["set"]["plant.motor_model"] = str(motor_model)
    if parameter_sets:
        study["parameter_sets"] = parameter_sets
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(study))
    p = run_sweep(["--study", path, "--out", tmp_path / name, "--jobs", "2"], tmp_path)
    assert p.returncode == 0, p.stderr
    with open(tmp_path / name / "metrics.csv") as f:
        return {float(r["x"]): r for r in csv.DictReader(f)}


def test_classes_on_both_sides_of_the_predicted_margins(built, tmp_path):
    # report_gains: lag margin 0.100 s (the same for the lag on rotor speed, the default, and on
    # thrust: T = c_f w^2 linearises to the same first-order lag). At 0.09 the loop is stable. At
    # 0.105 the rotor-speed model turns the vehicle over; the thrust model's oscillation grows at
    # about +0.13 1/s and stays far from any amplitude limit for a while.
    preset = {"controller": [str(PRESET)]}
    lag = sweep(tmp_path, "lag", "plant.motor_time_constant", [0.09, 0.105], preset)
    assert lag[0.09]["class"] == "stable"
    assert float(lag[0.09]["attitude_angle_growth_per_s"]) < 0.0
    assert lag[0.105]["class"] in ("lost_control", "diverged")
    assert float(lag[0.105]["max_attitude_angle_deg"]) > 90.0
    thrust_lag = sweep(
        tmp_path, "thrust_lag", "plant.motor_time_constant", [0.105], preset, motor_model=1
    )
    assert thrust_lag[0.105]["class"] == "growing"
    assert float(thrust_lag[0.105]["attitude_angle_growth_per_s"]) > 0.1
    # Default gains: delay margin 0.043 s. At 0.05 the oscillation is held by the thrust bounds;
    # at 0.06 the vehicle turns over (the angle reaches 180 degrees, ||e_R|| of eq. 1 folds back).
    delay = sweep(tmp_path, "delay", "plant.motor_delay", [0.04, 0.05, 0.06])
    assert delay[0.04]["class"] == "stable"
    assert delay[0.05]["class"] == "saturated"
    assert float(delay[0.05]["saturated_time_fraction"]) > 0.5
    assert delay[0.06]["class"] == "lost_control"
    assert float(delay[0.06]["max_attitude_angle_deg"]) > 90.0
    assert float(delay[0.06]["max_attitude_error"]) <= 1.0
