"""Every shipped .ssp in FMPy's own simulate_ssp (FMPy 0.3.32, unpatched), with the parameter
bindings its read_ssd finds as its parameter_set (simulate_ssp does not apply them itself):
the run needs nothing else, and its outputs equal the bundled master's Jacobi run with
`--initial-inputs zero` (FMPy starts every input at 0) within 1e-9, shifted by one row (FMPy
labels the outputs after the step [t_i, t_i+1] with t_i)."""

import json
import subprocess
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
from test_systems import COSIM, NAMES, SOURCE, SYSTEMS

from aerowrench.fmpy_run import bindings as ssd_bindings

STOP_S, STEP_S = 1.0, 0.001


def bindings(ssp):
    """The SSD's parameter bindings as FMPy reads them (aerowrench.fmpy_run.bindings), as the
    ParameterSet simulate_ssp takes."""
    values = ssd_bindings(read_ssd(str(ssp)))
    return ParameterSet(parameters=[Parameter(name=n, value=v) for n, v in values.items()])


def master_jacobi(ssp, tmp_path, *options):
    """(header, rows) of aerowrench-cosim's Jacobi run of `ssp` to STOP_S."""
    out = tmp_path / "jacobi.csv"
    command = [str(COSIM), str(ssp), "--algorithm", "jacobi", "--stop", str(STOP_S), "-o", str(out)]
    proc = subprocess.run([*command, "--no-progress", *options], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return out.read_text().splitlines()[0].split(","), np.loadtxt(out, delimiter=",", skiprows=1)


@pytest.mark.parametrize("name", NAMES)
def test_simulate_ssp_runs_the_system_as_the_master_does(name, tmp_path):
    ssp = SYSTEMS / f"{name}.ssp"
    parameters = bindings(ssp)
    types = {p.type for p in parameters.parameters}
    assert "String" not in types and "Enumeration" not in types, types
    fmpy = simulate_ssp(str(ssp), stop_time=STOP_S, step_size=STEP_S, parameter_set=parameters)
    assert len(fmpy) == round(STOP_S / STEP_S)

    header, master = master_jacobi(ssp, tmp_path, "--initial-inputs", "zero")
    outputs = [n for n in fmpy.dtype.names[1:] if n in header]
    connected = read_ssd(str(ssp)).system.connections
    assert set(outputs) == {f"{c.startElement}.{c.startConnector}" for c in connected}
    for column in outputs:
        ours = master[1:, header.index(column)]
        np.testing.assert_allclose(
            fmpy[column].astype(float), ours, rtol=1e-9, atol=1e-9, err_msg=column
        )
    thrust = [fmpy[f"controller.thrust_cmd[{i}]"] for i in range(1, 7)]
    assert min(t.max() for t in thrust) > 0.1, "the controller commands thrust"


def start_value(ssp, component, name):
    """The start value of `name` in the FMU of `component` packed in `ssp`."""
    source = next(e.source for e in read_ssd(str(ssp)).system.elements if e.name == component)
    with zipfile.ZipFile(ssp) as archive, tempfile.TemporaryDirectory() as folder:
        fmu = archive.extract(source, folder)
        variables = read_model_description(fmu, validate=False).modelVariables
    return float(next(v.start for v in variables if v.name == name))


def test_the_first_step_without_inputs_costs_one_step_of_thrust(tmp_path):
    """FMPy's zero first inputs: the plant gets no thrust over the first step, and the controller
    sees the quaternion 0, which it takes as inputs not yet set (it commands the reference's
    wrench with every rotor healthy, not an error). So FMPy's run differs from the master's
    (initial outputs propagated) by the hover controller's response to the lost velocity
    g h: z'' = -(kd z' + kp z)/m with z'(0) = -g h, whose roots s1, s2 give
    z(t) = -g h (exp(s1 t) - exp(s2 t))/(s1 - s2)."""
    ssp = SYSTEMS / "pk_contact.ssp"
    fmpy = simulate_ssp(str(ssp), stop_time=STOP_S, step_size=STEP_S, parameter_set=bindings(ssp))
    header, master = master_jacobi(ssp, tmp_path)
    gap = fmpy["plant.p_W[3]"] - master[1:, header.index("plant.p_W[3]")]
    mass = json.loads((SOURCE / "design/designs/park_kim_optimised.json").read_text())["mass"]
    kp = start_value(ssp, "controller", "hybrid_kp_position[3]")
    kd = start_value(ssp, "controller", "hybrid_kd_position[3]")
    s1, s2 = np.roots([mass, kd, kp])
    t = fmpy["time"] + STEP_S
    expected = -9.81 * STEP_S * (np.exp(s1 * t) - np.exp(s2 * t)) / (s1 - s2)
    peak = np.argmin(expected)
    print(
        f"FMPy - master z: peak {gap[peak] * 1e3:.4f} mm at {t[peak]:.3f} s (model "
        f"{expected[peak] * 1e3:.4f} mm), at 1 s {gap[-1] * 1e3:.4f} mm"
    )
    assert abs(gap[peak] - expected[peak]) < 0.05 * abs(expected[peak])
    assert abs(gap[-1] - expected[-1]) < 0.05 * abs(expected[-1])
