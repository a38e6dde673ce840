"""The demo summary's figures on synthetic runs whose answers are known by hand."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))
import summarise_runs

STEP = 0.001
DESIGN = {
    "rotors": [
        {"thrust_coefficient": 2.0e-5, "thrust_min": 0.0, "thrust_max": 25.0} for _ in range(6)
    ]
}


def pose_columns(t, position_error_m):
    cols = {"time": t}
    for k in (1, 2, 3):
        cols[f"plant.true_p_W[{k}]"] = np.zeros_like(t)
        cols[f"controller.ref_p_W[{k}]"] = np.full_like(t, position_error_m if k == 1 else 0.0)
    for k in (1, 2, 3, 4):
        value = 1.0 if k == 1 else 0.0
        cols[f"plant.true_q_WB[{k}]"] = np.full_like(t, value)
        cols[f"controller.ref_q_WB[{k}]"] = np.full_like(t, value)
    for i in range(1, 7):
        cols[f"plant.thrust[{i}]"] = np.full_like(t, float(i))
    return cols


def contact_run():
    """First contact at 6 s, lost from 6.1 s to 6.2 s, an 80 N impact peak at 6.05 s, then
    45 + 2 sin(2 pi t) N over the hold; saturated from 20 s on."""
    t = np.round(np.arange(0.0, 25.0 + STEP / 2, STEP), 9)
    cols = pose_columns(t, 0.01)
    touching = (t >= 6.0) & ~((t > 6.1) & (t < 6.2))
    cols["plant.in_contact"] = touching.astype(float)
    force = np.where(t >= 6.0, 45.0 + 2.0 * np.sin(2 * math.pi * t), 0.0)
    force[np.isclose(t, 6.05)] = 80.0
    cols["plant.ft_force_B[1]"] = force
    cols["plant.body_force_B[1]"] = np.full_like(t, 45.0)
    cols["plant.body_force_B[2]"] = np.zeros_like(t)
    cols["plant.body_force_B[3]"] = np.full_like(t, 34.335)
    cols["controller.saturated"] = (t >= 20.0).astype(float)
    return cols


def test_contact_figures():
    f = summarise_runs.contact_figures(contact_run(), DESIGN)
    assert f["first_contact_s"] == pytest.approx(6.0)
    assert f["impact_peak_force_N"] == pytest.approx(80.0)
    assert f["contact_lost_count"] == 1
    assert f["hold_force_mean_N"] == pytest.approx(45.0, abs=1e-9)
    assert f["hold_force_std_N"] == pytest.approx(math.sqrt(2.0), rel=1e-4)  # 2 / sqrt(2)
    assert f["body_force_x_N"] == pytest.approx(45.0)
    assert f["body_force_z_N"] == pytest.approx(34.335)
    assert (f["min_thrust_N"], f["max_thrust_N"], f["thrust_max_N"]) == (1.0, 6.0, 25.0)
    # Saturated 5 s of 25 s, 5 s of the 10 s hold (the trapezoid adds half a step).
    assert f["saturated_fraction"] == pytest.approx(5.0 / 25.0, abs=STEP)
    assert f["hold_saturated_fraction"] == pytest.approx(0.5, abs=STEP)
    # The 1 cm error is along x, force-controlled: not a position error of the contact task.
    assert f["max_position_error_yz_m"] == 0.0
    assert f["max_attitude_error"] == pytest.approx(0.0, abs=1e-15)
    assert f["max_attitude_angle_deg"] == pytest.approx(0.0, abs=1e-6)


def test_contact_figures_without_contact_leave_the_impact_out():
    cols = contact_run()
    cols["plant.in_contact"] = np.zeros_like(cols["time"])
    f = summarise_runs.contact_figures(cols, DESIGN)
    assert "first_contact_s" not in f and "contact_lost_count" not in f


def test_tracking_figures():
    t = np.round(np.arange(0.0, 4.0 + STEP / 2, STEP), 9)
    cols = pose_columns(t, 0.02)
    cols["controller.saturated"] = (t < 1.0).astype(float)
    f = summarise_runs.tracking_figures(cols, DESIGN)
    assert f["e_p_mean_m2"] == pytest.approx(4e-4)
    assert f["e_p_std_m2"] == pytest.approx(0.0, abs=1e-12)
    assert f["max_position_error_m"] == pytest.approx(0.02)
    assert f["max_attitude_angle_deg"] == pytest.approx(0.0, abs=1e-6)
    speeds = [math.sqrt(i / 2.0e-5) / (2 * math.pi) for i in range(1, 7)]
    assert f["min_speed_Hz"] == pytest.approx(speeds[0])
    assert f["max_speed_Hz"] == pytest.approx(speeds[-1])
    assert f["mean_speed_Hz"] == pytest.approx(sum(speeds) / 6)
    assert f["saturated_fraction"] == pytest.approx(0.25, abs=STEP)


def test_table_puts_runs_side_by_side_and_marks_missing_ones():
    rows = [("a", "figure a", "{:.2f}"), ("b", "figure b", "{:d}")]
    text = summarise_runs.table("T", [("ideal", {"a": 1.234, "b": 3}), ("realistic", None)], rows)
    lines = text.splitlines()
    assert lines[0] == "T"
    assert lines[1].split() == ["ideal", "realistic"]
    assert lines[2].split() == ["figure", "a", "1.23", "-"]
    assert lines[3].split() == ["figure", "b", "3", "-"]


def test_summary_of_a_results_folder(tmp_path, capsys, monkeypatch):
    """Only the ideal contact run exists: its column has numbers, the others '-'."""
    cols = contact_run()
    names = list(cols)
    data = np.stack([cols[n] for n in names], axis=1)
    np.savetxt(
        tmp_path / "pk_contact.csv", data, delimiter=",", header=",".join(names), comments=""
    )
    monkeypatch.setattr(sys, "argv", ["summarise_runs.py", str(tmp_path)])
    summarise_runs.main()
    out = capsys.readouterr().out
    line = next(x for x in out.splitlines() if "contact lost after first contact" in x)
    assert line.split()[-3:] == ["1", "-", "-"]
