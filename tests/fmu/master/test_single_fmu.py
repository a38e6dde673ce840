"""aerowrench-cosim on a single .fmu (as fmusim runs one): the component is named after the
modelIdentifier, the times come from the FMU's DefaultExperiment and --input-file drives its
inputs. Paths from the environment (CTest): AW_COSIM, AW_LCM2CSV, AW_TEST_FMU (AwTestLag.fmu),
AW_PLANT_FMU (DronePlant.fmu)."""

import json
import math
import os
import pathlib
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from test_cosim import load
from test_cosim import run as cosim_run

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "support"))
from reference_designs import default_design  # noqa: E402

COSIM = os.environ["AW_COSIM"]
LCM2CSV = os.environ["AW_LCM2CSV"]
LAG_FMU = os.environ["AW_TEST_FMU"]
PLANT_FMU = os.environ["AW_PLANT_FMU"]


def run(tmp_path, fmu, *args, **kwargs):
    """test_cosim.run on `fmu` instead of a system."""
    return cosim_run(tmp_path, *args, system=fmu, **kwargs)


def test_an_fmu_runs_alone_with_its_default_experiment(tmp_path):
    csv, proc = run(tmp_path, LAG_FMU)
    r, header = load(csv)
    assert header == ["time", "AwTestLag.y", "AwTestLag.steps", "AwTestLag.above_half"]
    assert "100 steps of 0.01 s" in proc.stderr  # DefaultExperiment 0..1 s, stepSize 0.01
    np.testing.assert_allclose(r["time"], 0.01 * np.arange(101), rtol=0, atol=1e-15)
    np.testing.assert_array_equal(r["AwTestLag.y"], 0.0)  # u keeps its start value 0
    np.testing.assert_array_equal(r["AwTestLag.steps"], np.arange(101))


def test_input_file_drives_the_lag_with_a_ramp(tmp_path):
    """u = 2 t (linear between the rows 0 and 1), w[1] steps from 0 to 1 at t = 0.5 (a time
    given twice), AwTestLag. prefix or not; the lag sees u(t_k) + w1(t_k) over [t_k, t_k+1]."""
    table = tmp_path / "in.csv"
    table.write_text("time,u,AwTestLag.w[1]\n0,0,0\n0.5,1,0\n0.5,1,1\n1,2,1\n")
    csv, _ = run(
        tmp_path,
        LAG_FMU,
        "--input-file",
        str(table),
        "--set",
        "AwTestLag.tau=0.2",
        "--set",
        "AwTestLag.k=1.5",
        "--output",
        "AwTestLag.u,AwTestLag.w[1],AwTestLag.y",
    )
    r, _ = load(csv)
    h, k, a = 0.01, 1.5, math.exp(-0.01 / 0.2)
    t = h * np.arange(101)
    u = 2.0 * t
    w = (t >= 0.5 - 1e-12).astype(float)
    y = [0.0]
    for n in range(100):
        y.append(a * y[-1] + (1.0 - a) * k * (u[n] + w[n]))
    # Row n shows the inputs held over the step ending at t_n (row 0: the values at t_0).
    np.testing.assert_allclose(r["AwTestLag.u"], np.r_[u[0], u[:-1]], rtol=1e-13, atol=1e-15)
    np.testing.assert_array_equal(r["AwTestLag.w[1]"], np.r_[w[0], w[:-1]])
    np.testing.assert_allclose(r["AwTestLag.y"], y, rtol=1e-12, atol=1e-15)
    # By hand: the continuous lag of the held ramp (half a step late), k 2 (t - h/2 - tau (1 - e^(-t/tau))).
    assert r["AwTestLag.y"][50] == pytest.approx(
        3 * (0.5 - 0.005 - 0.2 * (1 - math.exp(-2.5))), abs=2e-3
    )


@pytest.mark.parametrize(
    "text, message",
    [
        ("time,v\n0,1\n", "column 'v' names no input"),
        ("time,AwTestLag.tau\n0,1\n", "column 'AwTestLag.tau' names a parameter, not an input"),
        ("time,B.u\n0,1\n", "column 'B.u' names no input"),
        ("time,u\n0,1\n0.5,2\n0.2,3\n", "in.csv line 4: time 0.2 is before the previous row's"),
        ("time,u\n0,1,2\n", "in.csv line 2: 3 fields, the header has 2"),
    ],
)
def test_bad_input_files_are_refused_naming_the_cause(tmp_path, text, message):
    table = tmp_path / "in.csv"
    table.write_text(text)
    _, proc = run(tmp_path, LAG_FMU, "--input-file", str(table), expect=2)
    assert message in proc.stderr


def without_default_experiment(tmp_path):
    fmu = tmp_path / "NoExperiment.fmu"
    with zipfile.ZipFile(LAG_FMU) as src, zipfile.ZipFile(fmu, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                start = text.index("<DefaultExperiment")
                data = (text[:start] + text[text.index("/>", start) + 2 :]).encode()
            dst.writestr(item, data)
    return fmu


def test_without_a_default_experiment_the_options_are_needed(tmp_path):
    fmu = without_default_experiment(tmp_path)
    _, proc = run(tmp_path, fmu, expect=2)
    assert "no stop time: give --stop (the FMU's DefaultExperiment has no stopTime)" in proc.stderr
    _, proc = run(tmp_path, fmu, "--stop", "1", expect=2)
    assert (
        "no communication step: give --step (the FMU's DefaultExperiment has no stepSize)"
        in proc.stderr
    )
    csv, _ = run(tmp_path, fmu, "--stop", "0.5", "--step", "0.1")
    assert len(load(csv)[0]["time"]) == 6


def test_list_and_lcm_work_on_an_fmu(tmp_path):
    listing = subprocess.run(
        [COSIM, LAG_FMU, "--list"], capture_output=True, text=True, timeout=60, check=True
    ).stdout.splitlines()
    assert listing[0].split() == ["variable", "causality", "type", "unit", "start", "description"]
    assert listing[1].split()[:5] == ["AwTestLag.u", "input", "Real", "-", "0"]
    log = tmp_path / "run.lcmlog"
    csv, _ = run(
        tmp_path,
        LAG_FMU,
        "--set",
        "AwTestLag.u=1",
        "--lcm",
        f"file://{log}?mode=w",
        "--lcm-rate",
        "100",
    )
    back = tmp_path / "back.csv"
    subprocess.run(
        [LCM2CSV, str(log), "-o", str(back)], capture_output=True, timeout=60, check=True
    )
    assert back.read_text() == csv.read_text()


def test_drone_plant_alone_free_falls_with_zero_thrust(tmp_path):
    """thrust_cmd starts at 0: over 0.1 s (stepSize 0.001 of its DefaultExperiment) the plant
    falls z(t) = z0 - g t^2 / 2 (within its step error), v = -g t, and stays level."""
    csv, proc = run(tmp_path, PLANT_FMU, "--stop", "0.1")
    assert "100 steps of 0.001 s" in proc.stderr
    r, header = load(csv)
    assert "DronePlant.true_p_W[3]" in header and "DronePlant.rotor_speed[1]" in header
    t, g = r["time"], json.loads(default_design().read_text())["gravity"]
    z0 = r["DronePlant.true_p_W[3]"][0]
    z = r["DronePlant.true_p_W[3]"]
    # Within the ODE's first-order step error g t dt / 2 (dt = 1 ms, the physics step) of the
    # exact fall; it is semi-implicit Euler's z0 - g t (t + dt) / 2 to rounding.
    dt = 1e-3
    assert np.all(np.abs(z - (z0 - g * t**2 / 2)) <= g * t * dt / 2 + 1e-12)
    np.testing.assert_allclose(z, z0 - g * t * (t + dt) / 2, rtol=0, atol=1e-12)
    np.testing.assert_allclose(r["DronePlant.true_v_W[3]"], -g * t, rtol=0, atol=1e-9)
    for axis in (1, 2):
        np.testing.assert_allclose(
            r[f"DronePlant.true_p_W[{axis}]"], r[f"DronePlant.true_p_W[{axis}]"][0], atol=1e-12
        )
    np.testing.assert_allclose(
        r["DronePlant.true_q_WB[1]"], r["DronePlant.true_q_WB[1]"][0], atol=1e-12
    )


def test_drone_plant_alone_hovers_on_the_design_hover_thrusts_from_a_table(tmp_path):
    """The design's hover thrusts (design file `hover_thrust`) from --input-file, bare names:
    over 0.1 s the plant stays put (free fall would be g t^2 / 2 = 49 mm) and level."""
    hover = json.loads(default_design().read_text())["hover_thrust"]
    table = tmp_path / "hover.csv"
    names = [f"thrust_cmd[{i + 1}]" for i in range(len(hover))]
    values = ",".join(repr(u) for u in hover)
    table.write_text("time," + ",".join(names) + f"\n0,{values}\n1,{values}\n")
    csv, _ = run(tmp_path, PLANT_FMU, "--stop", "0.1", "--input-file", str(table))
    r, _ = load(csv)
    for axis in (1, 2, 3):
        np.testing.assert_allclose(r[f"DronePlant.true_p_W[{axis}]"], 0.0, atol=1e-12)
        np.testing.assert_allclose(r[f"DronePlant.true_omega_B[{axis}]"], 0.0, atol=1e-12)
    np.testing.assert_allclose(r["DronePlant.thrust[1]"], hover[0], rtol=1e-12)


def test_input_file_run_equals_fmpy_simulate_fmu_with_the_same_table(tmp_path):
    """FMPy's simulate_fmu reads the same CSV (fmpy.util.read_csv, bare names) and applies it
    the same way: linear Real inputs at the step's start, a repeated time as a step."""
    fmpy = pytest.importorskip("fmpy")
    from fmpy.util import read_csv

    table = tmp_path / "in.csv"
    table.write_text("time,u,w[1]\n0,0,0\n0.5,1,0\n0.5,1,1\n1,2,1\n")
    csv, _ = run(
        tmp_path,
        LAG_FMU,
        "--input-file",
        str(table),
        *("--set", "AwTestLag.tau=0.2", "--set", "AwTestLag.k=1.5", "--output", "AwTestLag.y"),
    )
    r, _ = load(csv)
    theirs = fmpy.simulate_fmu(
        LAG_FMU,
        stop_time=1.0,
        step_size=0.01,
        output_interval=0.01,
        input=read_csv(str(table)),
        start_values={"tau": 0.2, "k": 1.5},
        output=["y"],
    )
    np.testing.assert_allclose(r["time"], theirs["time"], rtol=0, atol=1e-15)
    np.testing.assert_allclose(r["AwTestLag.y"], theirs["y"], rtol=1e-14, atol=1e-15)


def test_input_file_drives_a_system_s_unconnected_inputs(tmp_path):
    """two_lags.ssp: A.u has no connection (the table replaces its binding u = 1), B.u is fed
    by A.y and cannot be given."""
    ssp = os.environ["AW_TEST_SSP"]
    table = tmp_path / "in.csv"
    table.write_text("time,A.u\n0,0\n1,0\n")
    csv, _ = cosim_run(tmp_path, "--input-file", str(table), "--output", "A.u,A.y", system=ssp)
    r, _ = load(csv)
    np.testing.assert_array_equal(r["A.u"], 0.0)
    np.testing.assert_array_equal(r["A.y"], 0.0)
    table.write_text("time,B.u\n0,0\n")
    _, proc = cosim_run(tmp_path, "--input-file", str(table), system=ssp, expect=2)
    assert "column 'B.u': the input is fed by a connection" in proc.stderr
