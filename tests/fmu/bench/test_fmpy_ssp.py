"""build/systems/pk_contact.ssp in FMPy's simulate_ssp (Jacobi) with the SSD's bindings as its
parameter_set (fmu/bench/fmpy_ssp.py): the contact force still reaches 45 N in the hold phase,
and the outputs equal the bundled master's Jacobi run shifted by one row (bit for bit
until the ramp starts, see below)."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

SOURCE = Path(os.environ.get("AEROWRENCH_SOURCE_DIR", Path(__file__).resolve().parents[3]))
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", SOURCE / "build"))
COSIM = os.environ.get("AW_COSIM", str(BUILD / "fmu/master/aerowrench-cosim"))
SSP = BUILD / "systems/pk_contact.ssp"
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(SOURCE / "fmu/bench"))
import fmpy_ssp  # noqa: E402


def test_pk_contact_in_fmpy_simulate_ssp(tmp_path):
    result = fmpy_ssp.simulate(SSP, stop_time=25.0, step_size=0.001)
    time = result["time"]
    assert len(time) == 25000 and abs(time[-1] - 24.999) < 1e-6
    # FMPy labels the outputs after [t_i, t_i+1] with t_i: the value at t_i+1.
    hold = (time + 0.001 >= 15.0) & (time + 0.001 <= 25.0)
    contact = result["plant.ft_force_B[1]"][hold]
    assert abs(contact.mean() - 45.0) <= 0.01 * 45.0, contact.mean()

    out = tmp_path / "jacobi.csv"
    proc = subprocess.run(
        [COSIM, str(SSP), "--algorithm", "jacobi", "-o", str(out), "--no-progress"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    header = out.read_text().splitlines()[0].split(",")
    master = np.loadtxt(out, delimiter=",", skiprows=1)
    # FMPy records every connector; the master's default columns are the outputs.
    outputs = [name for name in result.dtype.names[1:] if name in header]
    # the plant's sensors, rotor healths and design fingerprint, the controller's thrust commands
    assert len(outputs) == 20 + 12 + 12
    # Bit for bit while the reference does not depend on time (hover, before 5 s); after that
    # FMPy's time (repeated additions of h) and the master's k h differ in the last bits, and so
    # do the controller's reference and everything downstream, by ~1e-12 relative.
    hover = time + 0.001 < 5.0
    for name in outputs:
        ours, theirs = result[name].astype(float), master[1:, header.index(name)]
        np.testing.assert_array_equal(ours[hover], theirs[hover], err_msg=name)
        np.testing.assert_allclose(ours, theirs, rtol=1e-9, atol=1e-9, err_msg=name)
    print(f"FMPy simulate_ssp pk_contact: mean contact force 15-25 s {contact.mean():.5f} N")
