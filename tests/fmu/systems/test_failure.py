"""Rotor-failure systems (tf_failure_*) in the bundled master: rotor 3 stops at t = 10 s on the
Tognon trajectory. The plant's health drops at the fault time, the fault-aware controller gets
it and reports whether full actuation is kept; the fault-unaware system leaves its input at 1."""

import csv
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

SOURCE = Path(os.environ.get("AEROWRENCH_SOURCE_DIR", Path(__file__).resolve().parents[3]))
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", SOURCE / "build"))
COSIM = BUILD / "fmu/master/aerowrench-cosim"
SYSTEMS = BUILD / "systems"
sys.path.insert(0, str(SOURCE / "fmu/systems"))
import generate_ssd  # noqa: E402

from aerowrench import metrics, study  # noqa: E402

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
FAILED, T_FAIL_S, STEP_S = 3, 10.0, 0.001
FAULT_TOLERANT = SOURCE / "design/designs/tognon_n8_fault_tolerant.json"
COLUMNS = [
    "plant.true_p_W[1..3]",
    "plant.true_q_WB[1..4]",
    "plant.thrust[1..8]",
    "plant.rotor_health[1..8]",
    "controller.ref_p_W[1..3]",
    "controller.ref_q_WB[1..4]",
    "controller.thrust_cmd[1..8]",
    "controller.actuation_state",
    "controller.saturated",
    "controller.rotor_health[1..8]",
]


def columns():
    return ",".join(c for pattern in COLUMNS for c in study.expand_range(pattern))


def run(system, tmp_path, stop):
    out = tmp_path / f"{system}.csv"
    proc = subprocess.run(
        [str(COSIM), str(SYSTEMS / f"{system}.ssp"), "-o", str(out), "--no-progress"]
        + ["--stop", str(stop), "--output", columns()],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    return metrics.load_csv(out)


def connections(name):
    root = ET.parse(SOURCE / f"fmu/systems/{name}.ssd").getroot()
    return {
        (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
        for c in root.iter(f"{SSD}Connection")
    }


def test_the_failure_systems_stop_rotor_3_at_10_s():
    for name in (
        "tf_failure_n8",
        "tf_failure_n8_unaware",
        "tf_failure_n8_fault_tolerant",
        "tf_failure_n7",
    ):
        plant = json.loads((SOURCE / f"fmu/systems/{name}.system.json").read_text())["plant"]
        assert (plant["fault_rotor[1]"], plant["fault_kind[1]"], plant["fault_start[1]"]) == (
            FAILED,
            1,
            T_FAIL_S,
        )


def test_the_unaware_system_leaves_out_exactly_the_rotor_health_connections():
    aware, unaware = connections("tf_failure_n8"), connections("tf_failure_n8_unaware")
    health = {
        ("plant", f"rotor_health[{i}]", "controller", f"rotor_health[{i}]") for i in range(1, 13)
    }
    assert health <= aware
    assert unaware == aware - health
    assert connections("tf_tracking_n8") == aware  # the fault does not change the wiring


def test_an_unconnected_entry_must_name_an_input():
    spec = json.loads((SOURCE / "fmu/systems/tf_failure_n8_unaware.system.json").read_text())
    spec["unconnected"] = ["controller.no_such_input"]
    with pytest.raises(SystemExit, match="no_such_input"):
        generate_ssd.generate(spec, SOURCE / "modelDescription")


def after(cols, t):
    return cols["time"] >= t - 1e-9


def test_fault_aware_n8_gets_the_health_and_holds_its_position_at_first(tmp_path):
    cols = run("tf_failure_n8", tmp_path, 12.5)
    t = cols["time"]
    h = cols[f"plant.rotor_health[{FAILED}]"]
    # The plant's output at t = 10 s is the first with the fault (it acts on the steps from 10 s).
    assert h[~after(cols, T_FAIL_S)].min() == 1.0 and h[after(cols, T_FAIL_S)].max() == 0.0
    assert cols[f"plant.thrust[{FAILED}]"][after(cols, T_FAIL_S)].max() == 0.0
    for i in set(range(1, 9)) - {FAILED}:
        assert cols[f"plant.rotor_health[{i}]"].min() == 1.0
    # The controller reads the plant's outputs at t_k for its step from t_k (Gauss-Seidel, it
    # goes first), so its actuation_state at t_k + h is the first to see the failure.
    state = cols["controller.actuation_state"]
    assert state[t <= T_FAIL_S + 1e-9].max() == 0
    assert np.all(state[after(cols, T_FAIL_S + STEP_S)] == 1)  # no 7 of these 8 are omniplus
    seen = cols[f"controller.rotor_health[{FAILED}]"]
    assert seen[after(cols, T_FAIL_S + STEP_S)].max() == 0.0
    # The failed rotor is commanded its minimum from then on.
    cmd = cols[f"controller.thrust_cmd[{FAILED}]"][after(cols, T_FAIL_S + STEP_S)]
    design = json.loads((SOURCE / "design/designs/tognon_n8_optimised.json").read_text())
    assert cmd == pytest.approx(design["rotors"][FAILED - 1]["thrust_min"], abs=1e-12)
    # Force has priority: the position error stays bounded over the first 0.5 s after the
    # failure (0.09 m), while the n = 7 design falls (test below). Later the trajectory asks for
    # wrenches the seven rotors cannot reach and the vehicle is lost (results/studies).
    e_p = metrics.tracking_metrics(cols)["_e_p_norm"]
    window = after(cols, T_FAIL_S) & (t <= T_FAIL_S + 0.5 + 1e-9)
    assert e_p[~after(cols, T_FAIL_S)].max() < 1e-4
    assert e_p[window].max() < 0.2, e_p[window].max()
    print(f"tf_failure_n8: max |e_p| over 10-10.5 s {e_p[window].max():.3e} m")


def test_fault_unaware_n8_keeps_commanding_the_stopped_rotor(tmp_path):
    cols = run("tf_failure_n8_unaware", tmp_path, 12.5)
    h = cols[f"plant.rotor_health[{FAILED}]"]
    assert h[after(cols, T_FAIL_S)].max() == 0.0
    for i in range(1, 9):  # the controller's input keeps its start value
        assert np.all(cols[f"controller.rotor_health[{i}]"] == 1.0)
    assert np.all(cols["controller.actuation_state"] == 0)
    cmd = cols[f"controller.thrust_cmd[{FAILED}]"][after(cols, T_FAIL_S + STEP_S)]
    assert cmd.max() > 1.0  # commanded as if it worked
    assert cols[f"plant.thrust[{FAILED}]"][after(cols, T_FAIL_S)].max() == 0.0


def test_n7_loses_full_actuation(tmp_path):
    cols = run("tf_failure_n7", tmp_path, 10.5)
    t = cols["time"]
    assert cols[f"plant.rotor_health[{FAILED}]"][after(cols, T_FAIL_S)].max() == 0.0
    state = cols["controller.actuation_state"]
    assert state[t <= T_FAIL_S + 1e-9].max() == 0
    assert np.all(state[after(cols, T_FAIL_S + STEP_S)] == 1)
    for i in set(range(1, 8)) - {FAILED}:
        assert cols[f"plant.rotor_health[{i}]"].min() == 1.0
    # Without rotor 3 the other six cannot produce the force asked for: it falls.
    e_p = metrics.tracking_metrics(cols)["_e_p_norm"]
    assert e_p[-1] > 0.5, e_p[-1]
    print(f"tf_failure_n7: |e_p| at 10.5 s {e_p[-1]:.3f} m")


def test_the_fault_tolerant_n8_design_keeps_tracking_after_its_tolerated_failure(tmp_path):
    """The shipped fault-tolerant design tolerates rotor 3's failure (its provenance, and its own
    analysis of the seven rotors left: omniplus); the controller then reports full actuation and
    the vehicle keeps tracking the trajectory to the end of the run."""
    design = json.loads(FAULT_TOLERANT.read_text())
    tolerated = design["provenance"]["tolerated_failures"]
    assert [t["rotor"] for t in tolerated] == [FAILED] and tolerated[0]["null_margin"] > 0.29
    single = design["analysis"]["rotor_failures"]["single"]["failures"]
    assert next(f for f in single if f["failed_rotors"] == [FAILED - 1])["omniplus"]
    cols = run("tf_failure_n8_fault_tolerant", tmp_path, 40.0)
    assert cols["time"][-1] == pytest.approx(40.0)
    assert cols[f"plant.rotor_health[{FAILED}]"][after(cols, T_FAIL_S)].max() == 0.0
    assert np.all(cols["controller.actuation_state"][after(cols, T_FAIL_S + STEP_S)] == 0)
    tracking = metrics.tracking_metrics(cols)
    f = metrics.failure_metrics(cols, T_FAIL_S, tracking)
    assert f["full_actuation_kept"]
    assert f["post_failure_tracking_kept_s"] == pytest.approx(30.0, abs=0.01), f
    assert f["post_failure_max_position_error_m"] < 0.01, f
    assert f["post_failure_max_attitude_angle_deg"] < 1.0, f
    print(f"tf_failure_n8_fault_tolerant: {f}")


def test_the_runner_writes_the_table_and_the_figure(tmp_path):
    proc = subprocess.run(
        [sys.executable, str(SOURCE / "scripts/failure_scenarios"), "--out", str(tmp_path)]
        + ["--stop", "10.5", "tf_failure_n8", "tf_failure_n8_unaware", "tf_failure_n7"],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "AEROWRENCH_BUILD_DIR": str(BUILD)},
    )
    assert proc.returncode == 0, proc.stderr
    rows = {r["system"]: r for r in csv.DictReader(open(tmp_path / "failure_table.csv"))}
    assert set(rows) == {"tf_failure_n8", "tf_failure_n8_unaware", "tf_failure_n7"}
    assert rows["tf_failure_n8"]["post_failure_actuation_state"] == "1"
    assert rows["tf_failure_n7"]["post_failure_actuation_state"] == "1"
    assert rows["tf_failure_n8_unaware"]["post_failure_actuation_state"] == "0"
    assert float(rows["tf_failure_n8_unaware"]["controller_health_of_failed_rotor"]) == 1.0
    assert float(rows["tf_failure_n8"]["controller_health_of_failed_rotor"]) == 0.0
    for r in rows.values():
        assert float(r["failure_start_s"]) == T_FAIL_S and r["failed_rotor"] == "3"
        assert float(r["post_failure_max_position_error_m"]) >= float(
            r["post_failure_rms_position_error_m"]
        )
    assert (tmp_path / "failure.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "| tf_failure_n8_unaware | 3 | 10 |" in (tmp_path / "failure_table.md").read_text()


@pytest.mark.parametrize("ending", ["exit 2", "kill -9 $$"])
def test_a_master_that_did_not_finish_files_no_outcome(ending, tmp_path):
    """A usage error or a killed master is not a physical outcome: the runner stops (exit 1)
    and leaves no table or figure, not even an earlier one."""
    fake = tmp_path / "cosim"
    fake.write_text(f"#!/bin/sh\necho 'aerowrench-cosim: error: no' >&2\n{ending}\n")
    fake.chmod(0o755)
    out = tmp_path / "out"
    out.mkdir()
    (out / "failure_table.csv").write_text("stale")
    proc = subprocess.run(
        [sys.executable, str(SOURCE / "scripts/failure_scenarios"), "--out", str(out)]
        + ["--cosim", str(fake), "tf_failure_n8"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 1 and "the master failed" in proc.stderr, proc.stderr
    assert not (out / "failure_table.csv").exists() and not (out / "failure.png").exists()
