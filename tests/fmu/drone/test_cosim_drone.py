"""The --lcm-drone plug-in of aerowrench-cosim (fmu/drone/src/drone_state_plugin.cpp): offered
on the command line, its errors, and aerowrench.drone_state_t messages on pk_contact decoded
here from the LCM log and compared with the CSV columns of the same run."""

import csv
import os
import struct
import subprocess
from pathlib import Path

import lcm
import pytest

COSIM = os.environ["AW_COSIM"]
LCM2CSV = os.environ["AW_LCM2CSV"]
SSP = Path(os.environ["AW_SYSTEMS"]) / "pk_contact.ssp"


def cosim(*args):
    return subprocess.run([COSIM, *map(str, args)], capture_output=True, text=True)


def decode_drone_state(data):
    """lcm-gen's encoding of fmu/drone/lcm/drone_state_t.lcm: hash, then big-endian fields."""
    at = 8

    def doubles(n):
        nonlocal at
        values = struct.unpack_from(f">{n}d", data, at)
        at += 8 * n
        return list(values)

    msg = {
        "sim_time_s": doubles(1)[0],
        "p_W": doubles(3),
        "q_WB": doubles(4),
        "v_W": doubles(3),
        "omega_B": doubles(3),
    }
    (n,) = struct.unpack_from(">i", data, at)
    at += 4
    msg["num_rotors"] = n
    msg["thrust_cmd_N"], msg["thrust_N"] = doubles(n), doubles(n)
    for name, size in [
        ("wrench_cmd_B", 6),
        ("wrench_body_B", 6),
        ("wrench_sensor_B", 6),
        ("p_ref_W", 3),
        ("q_ref_WB", 4),
    ]:
        msg[name] = doubles(size)
    assert at == len(data)
    return msg


def test_the_option_is_offered_and_needs_lcm():
    assert "--lcm-drone PLANT[,CTRL]" in cosim("--help").stdout
    result = cosim(SSP, "--lcm-drone", "plant")
    assert result.returncode == 2 and "--lcm-drone needs --lcm" in result.stderr
    result = cosim(SSP, "--lcm-drone", "a,b,c", "--lcm", "memq://")
    assert result.returncode == 2 and "--lcm-drone takes PLANT or PLANT,CONTROLLER" in result.stderr


def run_with_drone_roles(tmp_path, *drone_args):
    log = tmp_path / "run.lcmlog"
    result = cosim(
        SSP,
        "-o",
        tmp_path / "r.csv",
        "--no-progress",
        "--stop",
        "0.01",
        "--lcm",
        f"file://{log}?mode=w",
        *drone_args,
    )
    return result, log


def test_an_unknown_component_is_refused_naming_the_option(tmp_path):
    result, _ = run_with_drone_roles(tmp_path, "--lcm-drone", "plant,pilot")
    assert result.returncode == 2
    assert "--lcm-drone: no component named 'pilot'" in result.stderr


@pytest.mark.parametrize(
    "roles, message",
    [
        ("controller,plant", "component 'controller' (the plant) has no output 'true_p_W[1]'"),
        ("controller", "component 'controller' (the plant) has no output 'true_p_W[1]'"),
        (
            "plant,plant",
            "component 'plant' (the controller) has no output 'thrust_cmd[1]' "
            "('thrust_cmd[1]' is its input)",
        ),
    ],
)
def test_a_component_without_the_outputs_of_its_role_is_refused(tmp_path, roles, message):
    result, log = run_with_drone_roles(tmp_path, "--lcm-drone", roles)
    assert result.returncode == 2, result.stderr
    assert f"--lcm-drone: {message}" in result.stderr
    assert not log.exists() or log.stat().st_size == 0  # nothing published


def test_the_option_given_twice_is_refused(tmp_path):
    result, _ = run_with_drone_roles(
        tmp_path, "--lcm-drone", "plant,controller", "--lcm-drone", "plant"
    )
    assert result.returncode == 2
    assert "--lcm-drone is given twice" in result.stderr


def test_drone_state_messages_carry_the_plant_and_controller_values(tmp_path):
    log, out = tmp_path / "run.lcmlog", tmp_path / "run.csv"
    result = cosim(
        SSP,
        "-o",
        out,
        "--no-progress",
        "--stop",
        "0.1",
        "--lcm",
        f"file://{log}?mode=w",
        "--lcm-rate",
        "50",
        "--lcm-drone",
        "plant,controller",
    )
    assert result.returncode == 0, result.stderr
    states = [
        decode_drone_state(e.data)
        for e in lcm.EventLog(str(log), "r")
        if e.channel == "AEROWRENCH_DRONE_STATE"
    ]
    with open(out) as f:
        rows = {float(r["time"]): r for r in csv.DictReader(f)}
    # 50 Hz over 0.1 s at a 1 ms step: t = 0, 0.02, ..., 0.1.
    assert [round(s["sim_time_s"], 9) for s in states] == pytest.approx(
        [0.0, 0.02, 0.04, 0.06, 0.08, 0.1]
    )
    for s in states:
        row = rows[min(rows, key=lambda t: abs(t - s["sim_time_s"]))]
        assert s["num_rotors"] == 6  # the packed Park & Kim design
        assert s["p_W"] == [float(row[f"plant.true_p_W[{i}]"]) for i in (1, 2, 3)]
        assert s["thrust_N"] == [float(row[f"plant.thrust[{i}]"]) for i in range(1, 7)]
        assert s["thrust_cmd_N"] == [float(row[f"controller.thrust_cmd[{i}]"]) for i in range(1, 7)]
        assert s["p_ref_W"] == [float(row[f"controller.ref_p_W[{i}]"]) for i in (1, 2, 3)]
    # aerowrench-lcm2csv (generic) skips the plug-in's messages and counts them.
    converted = subprocess.run(
        [LCM2CSV, str(log), "-o", str(tmp_path / "back.csv")], capture_output=True, text=True
    )
    assert converted.returncode == 0, converted.stderr
    assert (
        f"skipped {len(states)} events on AEROWRENCH_DRONE_STATE (not aerowrench.signals_t)"
        in converted.stderr
    )


def test_list_shows_every_variable_of_both_fmus():
    """--list against the modelDescription.xml packed in each FMU of the system."""
    import xml.etree.ElementTree as ET
    import zipfile

    result = cosim(SSP, "--list")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()[1:]
    with zipfile.ZipFile(SSP) as ssp:
        ssd = ET.fromstring(ssp.read("SystemStructure.ssd"))
        components = {
            c.get("name"): c.get("source") for c in ssd.iter() if c.tag.endswith("}Component")
        }
        assert set(components) == {"plant", "controller"}
        total = 0
        for name, source in components.items():
            with zipfile.ZipFile(ssp.open(source)) as fmu:
                model = ET.fromstring(fmu.read("modelDescription.xml"))
            expected = [f"{name}.{v.get('name')}" for v in model.iter("ScalarVariable")]
            listed = [line.split()[0] for line in lines if line.startswith(f"{name}.")]
            assert listed == expected
            total += len(expected)
    assert len(lines) == total
    row = {line.split()[0]: line.split(maxsplit=5) for line in lines}
    assert row["plant.motor_time_constant"][1:4] == ["parameter", "Real", "s"]
    assert row["plant.thrust[1]"][1:5] == ["output", "Real", "N", "-"]
