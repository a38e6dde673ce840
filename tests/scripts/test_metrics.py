"""Sweep metrics and helpers against hand-derived values."""

import math

import numpy as np
import pytest

from aerowrench import metrics, study
from aerowrench.errors import SweepError


def test_time_mean_and_std_of_a_ramp():
    t = np.linspace(0.0, 2.0, 2001)
    mean, std = metrics.time_mean_std(t, t)
    assert mean == pytest.approx(1.0, abs=1e-12)
    assert std == pytest.approx(math.sqrt(1.0 / 3.0), abs=1e-6)  # variance of U(0, 2)


def test_rotation_and_attitude_error_about_z():
    theta = np.array([0.0, 0.3, -1.2])
    q = np.stack([np.cos(theta / 2), 0 * theta, 0 * theta, np.sin(theta / 2)], axis=1)
    R = metrics.rotation_matrices(q)
    assert R[1] == pytest.approx(
        np.array([[math.cos(0.3), -math.sin(0.3), 0], [math.sin(0.3), math.cos(0.3), 0], [0, 0, 1]])
    )
    e = metrics.attitude_error(np.repeat(np.eye(3)[None], 3, axis=0), R)
    assert e[:, 2] == pytest.approx(np.sin(theta))
    assert np.abs(e[:, :2]).max() == 0.0


def synthetic(position_error, angle=lambda t: 0 * t, t_end=10.0, axis=0):
    """Position error along world axis `axis`, attitude error `angle` [rad] about x."""
    t = np.linspace(0.0, t_end, int(100 * t_end) + 1)
    cols = {"time": t}
    for i in range(3):
        cols[f"plant.true_p_W[{i + 1}]"] = position_error(t) if i == axis else 0 * t
        cols[f"controller.ref_p_W[{i + 1}]"] = 0 * t
    a = angle(t)
    for i, v in enumerate([np.cos(a / 2), np.sin(a / 2), 0 * t, 0 * t]):
        cols[f"plant.true_q_WB[{i + 1}]"] = v
        cols[f"controller.ref_q_WB[{i + 1}]"] = (1.0 if i == 0 else 0.0) + 0 * t
    return cols


def test_tracking_metrics_of_a_constant_error():
    m = metrics.tracking_metrics(synthetic(lambda t: 0.01 + 0 * t))
    assert m["e_p_mean_m2"] == pytest.approx(1e-4)
    assert m["e_p_std_m2"] == pytest.approx(0.0, abs=1e-15)
    assert m["e_R_mean"] == 0.0


@pytest.mark.parametrize(
    "error, ok, expected",
    [
        (lambda t: 0.001 + 0 * t, True, "stable"),
        (lambda t: 0.1 * np.sin(5 * t), True, "oscillating"),
        (lambda t: 0.9 * np.exp(-(t - 5.0) / 2) * (t > 5.0), True, "stable"),  # large but decaying
        (lambda t: np.exp(t - 5.0), True, "diverged"),
        (lambda t: 0 * t, False, "diverged"),
    ],
)
def test_classification(error, ok, expected):
    cols = synthetic(error)
    cls, last_good = metrics.classify(ok, 10.0, cols, metrics.tracking_metrics(cols))
    assert cls == expected
    if expected == "diverged" and ok:
        assert last_good == pytest.approx(5.0, abs=0.011)  # exp(t - 5) <= 1 up to t = 5


def test_growth_rate_of_an_exponential_envelope():
    t = np.linspace(0.0, 40.0, 40001)
    for rate in (0.1, -0.2, 0.0):
        e = 1e-3 * np.exp(rate * t) * np.sin(11.5 * t)
        # The peak of each 1 s window follows the envelope to within one period's phase.
        assert metrics.growth_rate(t, e) == pytest.approx(rate, abs=0.01)


@pytest.mark.parametrize(
    "error, angle, expected",
    [
        # A growing oscillation far below the amplitude limits is unstable: not "stable".
        (lambda t: 1e-4 * np.exp(0.1 * t) * np.sin(10 * t), lambda t: 0 * t, "growing"),
        (lambda t: 0 * t, lambda t: 1e-4 * np.exp(0.1 * t) * np.sin(33 * t), "growing"),
        # The same sinusoid decaying is stable, and a sustained one above the limits oscillates.
        (lambda t: 0.04 * np.exp(-0.1 * t) * np.sin(10 * t), lambda t: 0 * t, "stable"),
        (lambda t: 0 * t, lambda t: 0.2 * np.sin(20 * t), "oscillating"),
        # Turned past 90 degrees and back within 1 m of the reference: lost control.
        (
            lambda t: 0.3 + 0 * t,
            lambda t: np.radians(102.0) * np.exp(-((t - 20.0) ** 2)),
            "lost_control",
        ),
    ],
)
def test_classes_by_growth_and_attitude_angle(error, angle, expected):
    cols = synthetic(error, angle, t_end=40.0)
    cls, _ = metrics.classify(True, 40.0, cols, metrics.tracking_metrics(cols))
    assert cls == expected


def test_an_error_growing_with_the_reference_is_not_growing():
    # The reference accelerates over the last half: p_d = t^3 / 300 along y, the vehicle lags it
    # by 1 % of the reference speed (0.01 t^2 / 100, growing as fast as the demand).
    cols = synthetic(lambda t: 1e-4 * t**2, t_end=20.0)
    cols["controller.ref_p_W[2]"] = cols["time"] ** 3 / 300.0
    cols["plant.true_p_W[2]"] = cols["controller.ref_p_W[2]"]
    m = metrics.tracking_metrics(cols)
    assert m["position_error_growth_per_s"] > 0.05
    assert m["reference_demand_growth_per_s"] == pytest.approx(
        m["position_error_growth_per_s"], rel=0.02
    )
    assert metrics.classify(True, 20.0, cols, m)[0] == "stable"
    cols["controller.ref_p_W[2]"] = 0 * cols["time"]  # the same error with a reference at rest
    cols["plant.true_p_W[2]"] = 0 * cols["time"]
    assert metrics.classify(True, 20.0, cols, metrics.tracking_metrics(cols))[0] == "growing"


def test_a_transient_that_rose_and_decays_is_not_growing():
    # A response to a reference ramp ending at 15 s in a 25 s run: it rises over 12.5-15 s, then
    # decays; the fitted slope over the last half is positive, the envelope is not largest at the end.
    def error(t):
        return (
            1e-5
            * np.sin(20 * t)
            * np.where(t < 15.0, np.exp(2.0 * (t - 15.0)), np.exp(-0.1 * (t - 15.0)))
        )

    cols = synthetic(error, t_end=25.0)
    m = metrics.tracking_metrics(cols)
    assert m["position_error_growth_per_s"] > 0.04
    assert metrics.classify(True, 25.0, cols, m)[0] == "stable"


def test_a_sustained_oscillation_held_by_the_thrust_bounds_is_saturated():
    cols = synthetic(lambda t: 0 * t, lambda t: 0.5 * np.sin(20 * t), t_end=40.0)
    cols["controller.saturated"] = (np.sin(20 * cols["time"]) ** 2 > 0.2).astype(float)
    cls, _ = metrics.classify(True, 40.0, cols, metrics.tracking_metrics(cols))
    assert cls == "saturated"
    cols["controller.saturated"] = 0 * cols["time"]
    cls, _ = metrics.classify(True, 40.0, cols, metrics.tracking_metrics(cols))
    assert cls == "oscillating"


def test_attitude_angle_does_not_fold_past_90_degrees():
    angles = np.radians([10.0, 80.0, 100.0, 170.0])
    cols = synthetic(lambda t: 0 * t, lambda t: np.interp(t, [0, 1, 2, 3], angles), t_end=3.0)
    m = metrics.tracking_metrics(cols)
    at = [0, 100, 200, 300]
    assert m["_angle"][at] == pytest.approx(angles, abs=1e-9)
    assert m["_e_R_norm"][at] == pytest.approx(np.sin(angles), abs=1e-9)  # eq. 1 folds back
    assert m["max_attitude_angle_deg"] == pytest.approx(170.0, abs=1e-6)
    assert m["max_attitude_error"] == pytest.approx(1.0, abs=1e-4)  # sin 90 deg on the way


def test_position_error_counts_only_the_position_axes():
    cols = synthetic(lambda t: 0.2 + 0 * t, axis=0)  # 0.2 m along the force-controlled x_W
    assert metrics.tracking_metrics(cols)["e_p_mean_m2"] == pytest.approx(0.04)
    m = metrics.tracking_metrics(cols, position_axes=(2, 3))
    assert m["e_p_mean_m2"] == 0.0
    assert m["max_position_error_m"] == 0.0


@pytest.mark.parametrize("samples", [2, 3, 5])
def test_runs_of_a_few_samples_are_classified(samples):
    cols = synthetic(lambda t: 0.01 + 0 * t, t_end=0.01 * (samples - 1))
    m = metrics.tracking_metrics(cols)
    assert m["position_error_growth_per_s"] == 0.0 or samples > 2
    assert metrics.classify(True, cols["time"][-1], cols, m)[0] == "stable"


def test_worst_class():
    assert metrics.worst(["stable", "growing", "oscillating"]) == "growing"
    assert metrics.worst(["lost_control", "diverged"]) == "diverged"


def test_rotor_and_contact_metrics():
    t = np.linspace(0, 1, 11)
    cols = {
        "time": t,
        "plant.thrust[1]": 4.0 + 0 * t,
        "plant.thrust[2]": 9.0 + 0 * t,
        "controller.saturated": (t >= 0.5).astype(float),
        "plant.ft_force_B[1]": 44.0 + 2 * t,
    }
    design = {"rotors": [{"thrust_coefficient": 1.0 / (2 * math.pi) ** 2}] * 2}
    r = metrics.rotor_metrics(cols, design)
    assert r["peak_thrust_N"] == 9.0
    assert r["peak_rotor_speed_Hz"] == pytest.approx(3.0)  # T = c_f (2 pi f)^2
    assert r["saturated_time_fraction"] == pytest.approx(0.55, abs=1e-12)  # trapezoid on the step
    c = metrics.contact_metrics(cols, (0.0, 1.0), 45.0)
    assert c["contact_force_error_mean_N"] == pytest.approx(0.0, abs=1e-12)
    assert c["contact_force_error_rms_N"] == pytest.approx(math.sqrt(np.mean((2 * t - 1) ** 2)))


def test_truncated_csv_keeps_complete_rows(tmp_path):
    p = tmp_path / "r.csv"
    p.write_text("time,a\n0,1\n0.001,2\n0.002,")
    cols = metrics.load_csv(p)
    assert list(cols["a"]) == [1.0, 2.0]


def test_empty_cells_of_complete_lines_are_nan_and_every_row_is_read(tmp_path):
    """A telemetry CSV: rows without one component's message leave its cells empty."""
    p = tmp_path / "t.csv"
    rows = [f"{0.02 * k:g},{k if k % 3 else ''},{2 * k}" for k in range(1128)]
    p.write_text("time,a.x,b.y\r\n" + "\r\n".join(rows) + "\r\n")
    cols = metrics.load_csv(p)
    assert len(cols["time"]) == 1128 and list(cols) == ["time", "a.x", "b.y"]
    assert np.isnan(cols["a.x"][::3]).all() and cols["a.x"][1] == 1.0
    assert cols["b.y"][-1] == 2 * 1127
    header_only = tmp_path / "h.csv"
    header_only.write_text("time,a\n")
    assert metrics.load_csv(header_only)["a"].size == 0


@pytest.mark.parametrize(
    "body, message",
    [
        ("0,1\n0.001\n0.002,3\n", "line 3 has 1 cells, the header 2"),
        ("0,1\n0.001,x\n0.002,3\n", "line 3: "),
    ],
)
def test_a_broken_line_before_the_last_is_an_error_naming_it(tmp_path, body, message):
    p = tmp_path / "b.csv"
    p.write_text("time,a\n" + body)
    with pytest.raises(ValueError, match=f"b.csv: {message}"):
        metrics.load_csv(p)


def test_sweep_helpers():
    assert study.expand_range("plant.thrust_cmd[1..3]") == [
        "plant.thrust_cmd[1]",
        "plant.thrust_cmd[2]",
        "plant.thrust_cmd[3]",
    ]
    assert study.parse_values("0:1:5") == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert study.parse_values("0.01,0.03") == [0.01, 0.03]
    with pytest.raises(SweepError):
        study.parse_values("a:b")
    with pytest.raises(SweepError, match="count must be 1 to"):
        study.parse_values("0:1:1000000000")
    args = study.master_arguments(
        {"@step": 0.002, "@delay:plant.thrust_cmd[1..2]": 0.05, "plant.seed": 3}
    )
    assert args == [
        "--step",
        "0.002",
        "--delay",
        "plant.thrust_cmd[1]=0.05",
        "--delay",
        "plant.thrust_cmd[2]=0.05",
        "--set",
        "plant.seed=3",
    ]
    with pytest.raises(SweepError):
        study.master_arguments({"@bogus": 1.0})
    # An expression's whole-number result reaches the master without a fraction: an Integer
    # parameter (plant.motor_model) refuses "1.0". Other floats keep every digit.
    assert study.master_arguments({"plant.motor_model": 1.0}) == ["--set", "plant.motor_model=1"]
    assert study.format_value(-3.0) == "-3"
    assert study.format_value(0.1 + 0.2) == "0.30000000000000004"
    assert study.format_value(2.0**53) == "9007199254740992.0"
    assert study.format_value(True) == "true"
