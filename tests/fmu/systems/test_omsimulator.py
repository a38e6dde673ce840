"""Every shipped .ssp in OMSimulator 3.0, unmodified, when $AEROWRENCH_OMSIMULATOR names its
executable (it is not in Debian: fmu/master/README.md says how it was built; without it these
tests are skipped). OMSimulator validates the SSD and both modelDescriptions against their
schemas, runs the system with the step of its FixedStepMaster annotation, initialises it with
the InitialUnknowns' dependencies (no algebraic loop), and its outputs equal the bundled
master's Jacobi run (sources' initial outputs first, as OMSimulator does) to the 12 significant
digits of its CSV."""

import os
import subprocess

import numpy as np
import pandas as pd
import pytest
from test_systems import COSIM, NAMES, SYSTEMS

OMSIMULATOR = os.environ.get("AEROWRENCH_OMSIMULATOR")
STOP_S = 1.0

pytestmark = pytest.mark.skipif(
    not OMSIMULATOR, reason="$AEROWRENCH_OMSIMULATOR (an OMSimulator 3.0 executable) is not set"
)


def omsimulator(ssp, tmp_path):
    """OMSimulator's results of `ssp` to STOP_S: {master column name: values at t_0 ... t_N}
    (OMSimulator writes each communication point twice, before and after the step's outputs
    are passed on: the later row is kept) and its console output."""
    out = tmp_path / "oms.csv"
    command = [OMSIMULATOR, str(ssp), f"--stopTime={STOP_S}", f"--resultFile={out}"]
    proc = subprocess.run(
        [*command, f"--tempDir={tmp_path / 'oms'}"], capture_output=True, text=True, timeout=600
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    table = pd.read_csv(out, skipinitialspace=True)
    table = table.groupby("time", sort=False).tail(1)
    # Columns are <system>.<system>.<component>.<variable>.
    table.columns = [c if c == "time" else c.split(".", 2)[2] for c in table.columns]
    return table.reset_index(drop=True), proc.stdout + proc.stderr


def master_jacobi(ssp, tmp_path):
    out = tmp_path / "jacobi.csv"
    command = [str(COSIM), str(ssp), "--algorithm", "jacobi", "--stop", str(STOP_S), "-o", str(out)]
    proc = subprocess.run([*command, "--no-progress"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return pd.read_csv(out)


@pytest.mark.parametrize("name", NAMES)
def test_omsimulator_runs_the_system_as_the_master_does(name, tmp_path):
    ssp = SYSTEMS / f"{name}.ssp"
    oms, console = omsimulator(ssp, tmp_path)
    for line in console.splitlines():
        assert not line.startswith(("warning:", "error:")), line
    master = master_jacobi(ssp, tmp_path)
    assert len(oms) == len(master) == round(STOP_S / 0.001) + 1
    np.testing.assert_allclose(oms["time"], master["time"], rtol=0, atol=1e-12)
    outputs = [c for c in master.columns[1:] if c in oms.columns]
    assert "plant.p_W[3]" in outputs and "controller.thrust_cmd[1]" in outputs
    for column in outputs:
        np.testing.assert_allclose(
            oms[column], master[column], rtol=1e-11, atol=1e-12, err_msg=column
        )
