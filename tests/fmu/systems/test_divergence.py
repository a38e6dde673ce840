"""A run that blows up, or cannot start, ends with fmi2Error and the FMU's message, the master
exits non-zero, and its CSV holds every row up to the last good step."""

import os
import re
import subprocess
from pathlib import Path

SOURCE = Path(os.environ.get("AEROWRENCH_SOURCE_DIR", Path(__file__).resolve().parents[3]))
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", SOURCE / "build"))
COSIM = BUILD / "fmu/master/aerowrench-cosim"

# Attitude damping 1e4 N m s/rad: with J = 0.03 kg m^2 and h = 1 ms the discrete loop gain
# kd h / J = 333 is far above 2, so the attitude loop is unstable; the rotor limits bound the
# torque, so the body tumbles away (without a NaN) until it trips the 2 m distance limit.
UNSTABLE = [f"controller.pose_kd_attitude[{i}]=1e4" for i in (1, 2, 3)]


def cosim(tmp_path, name, *sets):
    out = tmp_path / name
    args = [
        str(COSIM),
        str(BUILD / "systems/tf_tracking.ssp"),
        "-o",
        str(out),
        "--no-progress",
        "--stop",
        "3",
    ]
    for s in (*UNSTABLE, *sets):
        args += ["--set", s]
    proc = subprocess.run(args, capture_output=True, text=True, timeout=300)
    return proc, out.read_text() if out.exists() else ""


def test_unstable_gain_ends_with_fmi2_error_and_keeps_every_good_row(tmp_path):
    unlimited, reference = cosim(tmp_path, "unlimited.csv")
    assert unlimited.returncode == 0, unlimited.stderr  # nothing trips the default limits
    proc, text = cosim(tmp_path, "diverged.csv", "plant.divergence_max_distance=2")
    assert proc.returncode == 1, proc.stderr
    assert "plant: fmi2DoStep(" in proc.stderr and "returned fmi2Error" in proc.stderr
    assert "plant diverged at t = " in proc.stderr and "the body is far away" in proc.stderr
    stopped = re.search(r"rows up to t = ([0-9.]+) s are in", proc.stderr)
    assert stopped, proc.stderr
    last_good = float(stopped.group(1))
    assert 0.1 < last_good < 3.0
    lines = text.splitlines(keepends=True)
    assert text.endswith("\n")
    assert float(lines[-1].split(",")[0]) == last_good
    # Every row up to the last good step, byte for byte those of the run that was not stopped.
    assert lines == reference.splitlines(keepends=True)[: len(lines)]
    assert len(lines) == 1 + round(last_good / 0.001) + 1


def test_non_positive_divergence_limit_is_refused_with_its_name(tmp_path):
    proc, _ = cosim(tmp_path, "refused.csv", "plant.divergence_max_penetration=0")
    assert proc.returncode == 1, proc.stderr
    assert "divergence_max_penetration = 0 must be finite and positive" in proc.stderr


def test_a_design_path_that_is_not_a_file_fails_at_initialisation_naming_it(tmp_path):
    """design=/dev/zero used to be read until memory ran out; a folder is refused the same way.
    The other component, left in initialisation mode, is freed without an fmi2Terminate."""
    for path in ("/dev/zero", "/tmp"):
        args = [
            str(COSIM),
            str(BUILD / "systems/pk_contact.ssp"),
            "-o",
            str(tmp_path / "z.csv"),
            "--no-progress",
            "--set",
            f"plant.design={path}",
        ]
        proc = subprocess.run(args, capture_output=True, text=True, timeout=60)
        assert proc.returncode == 1, proc.stderr
        # The plant is built when the master first reads its outputs in initialisation mode.
        assert f"plant: fmi2GetReal returned fmi2Error: {path}: not a regular file" in proc.stderr
        assert "not allowed" not in proc.stderr, proc.stderr
