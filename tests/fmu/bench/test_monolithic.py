"""aerowrench-monolithic (fmu/bench) against the bundled master: the FMUs' own models run
in-process give the same CSV text as the FMUs in the master, so the same doubles (both print the
shortest round-trip text), column for column."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

SOURCE = Path(os.environ.get("AEROWRENCH_SOURCE_DIR", Path(__file__).resolve().parents[3]))
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", SOURCE / "build"))
COSIM = os.environ.get("AW_COSIM", str(BUILD / "fmu/master/aerowrench-cosim"))
MONOLITHIC = os.environ.get("AW_MONOLITHIC", str(BUILD / "fmu/bench/aerowrench-monolithic"))
SYSTEMS = BUILD / "systems"
N_ROTORS = 6  # park_kim_optimised.json
REDUCED = (
    ["plant.ft_force_B[%d]" % i for i in (1, 2, 3)]
    + ["plant.body_force_B[%d]" % i for i in (1, 2, 3)]
    + ["plant.thrust[%d]" % i for i in range(1, N_ROTORS + 1)]
)


def master(system, out, *args):
    proc = subprocess.run(
        [COSIM, str(system), "-o", str(out), "--no-progress", *args],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    return out.read_text()


def monolithic(system, out, *args, expect=0):
    proc = subprocess.run(
        [MONOLITHIC, str(system), "-o", str(out), *args],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == expect, proc.stderr
    return out.read_text() if expect == 0 else proc.stderr


def columns(text):
    lines = text.splitlines()
    header = lines[0].split(",")
    data = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    return {name: data[:, i] for i, name in enumerate(header)}


def test_pk_contact_every_output_equals_the_master_bit_for_bit(tmp_path):
    ours = monolithic(SYSTEMS / "pk_contact.ssp", tmp_path / "mono.csv")
    theirs = master(SYSTEMS / "pk_contact.ssp", tmp_path / "master.csv")
    assert ours.splitlines()[0] == theirs.splitlines()[0]
    assert len(ours.splitlines()) == 25001 + 1
    assert ours == theirs
    # Not two equally broken runs: the scenario's contact force is reached (Park & Kim Sec. IV-B).
    cols = columns(ours)
    hold = (cols["time"] >= 15.0) & (cols["time"] <= 25.0)
    assert abs(cols["plant.ft_force_B[1]"][hold].mean() - 45.0) <= 0.01 * 45.0


def test_pk_contact_reduced_columns_equal_the_master(tmp_path):
    ours = monolithic(
        SYSTEMS / "pk_contact.ssp", tmp_path / "mono.csv", "--output", ",".join(REDUCED)
    )
    theirs = master(
        SYSTEMS / "pk_contact.ssp", tmp_path / "master.csv", "--output", ",".join(REDUCED)
    )
    assert ours.splitlines()[0] == "time," + ",".join(REDUCED)
    assert ours == theirs


@pytest.mark.parametrize(
    "name", ["pk_contact_isotropic", "tf_tracking", "tf_tracking_nonoptimised"]
)
def test_other_systems_equal_the_master_over_5_s(name, tmp_path):
    """Other designs, the pose controller, the null-space allocator, Tognon's reference (bare .ssd)."""
    ours = monolithic(SYSTEMS / f"{name}.ssd", tmp_path / "mono.csv", "--stop", "5")
    theirs = master(SYSTEMS / f"{name}.ssd", tmp_path / "master.csv", "--stop", "5")
    assert ours == theirs


def variant(tmp_path, replacements):
    """build/systems/pk_contact.ssd with absolute FMU paths and text replacements."""
    text = (SYSTEMS / "pk_contact.ssd").read_text()
    text = text.replace('source="resources/', f'source="{SYSTEMS}/resources/')
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new, 1)
    path = tmp_path / "variant.ssd"
    path.write_text(text)
    return path


def real(name, value):
    return f'<ssv:Parameter name="{name}"><ssv:Real value="{value}"/></ssv:Parameter>'


def test_parameter_bindings_reach_the_models_as_in_the_fmus(tmp_path):
    """Bindings for parameters whose FMU start values differ from the library structs' (the
    controller's tool_offset_B: 0 in the XML, 0.5 m in HybridGains), rotor lag and delay, sensor
    noise with a seed and filter, gains, and a start value for the disturbance input: the
    monolithic loop equals the master and differs from the unmodified run, so each binding was
    applied."""
    plant_anchor = '<ssv:Parameter name="tool_tip_radius"><ssv:Real value="0.02"/></ssv:Parameter>'
    controller_anchor = (
        '<ssv:Parameter name="allocator"><ssv:Integer value="3"/></ssv:Parameter>'
        "<!-- bounded_min_norm -->"
    )
    plant = [
        real("motor_time_constant", 0.02),
        real("motor_delay", 0.002),
        real("ft_force_sigma", 0.05),
        real("ft_filter_time_constant", 0.01),
        real("noise_position_sigma", 0.001),
        real("disturbance_force_W[3]", -2.0),
        real("disturbance_start", 6.0),
        '<ssv:Parameter name="seed"><ssv:Integer value="7"/></ssv:Parameter>',
    ]
    controller = [
        real("tool_offset_B[1]", 0.6),
        real("hybrid_kp_force[1]", 0.8),
        real("contact_ramp_end", 8.0),
    ]
    system = variant(
        tmp_path,
        [
            (plant_anchor, plant_anchor + "".join(plant)),
            (controller_anchor, controller_anchor + "".join(controller)),
        ],
    )
    ours = monolithic(system, tmp_path / "mono.csv", "--stop", "9")
    assert ours == master(system, tmp_path / "master.csv", "--stop", "9")
    plain = monolithic(SYSTEMS / "pk_contact.ssp", tmp_path / "plain.csv", "--stop", "9")
    changed, unchanged = columns(ours), columns(plain)
    for name in [
        "plant.ft_force_B[1]",
        "plant.p_W[1]",
        "controller.ref_contact_force_W[1]",
        "plant.thrust[1]",
    ]:
        assert not np.array_equal(changed[name], unchanged[name]), name


def test_no_csv_runs_without_writing(tmp_path):
    out = tmp_path / "none.csv"
    proc = subprocess.run(
        [
            MONOLITHIC,
            str(SYSTEMS / "pk_contact.ssp"),
            "--no-csv",
            "-o",
            str(out),
            "--stop",
            "1",
            "--time",
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    assert not out.exists()
    assert "1000 steps in" in proc.stderr


CONNECTION = 'endElement="controller" endConnector="p_W[1]"/>'
DELAYED = (
    'endElement="controller" endConnector="p_W[1]"><ssd:Annotations><ssc:Annotation type="org.aerowrench.cosim">'
    '<aw:Connection xmlns:aw="https://github.com/aerowrench/cosim" delay="0.002"/></ssc:Annotation>'
    "</ssd:Annotations></ssd:Connection>"
)


@pytest.mark.parametrize(
    "replacement, message",
    [
        (
            ('algorithm="gauss-seidel"', 'algorithm="jacobi"'),
            "runs Gauss-Seidel; the system asks for jacobi",
        ),
        ((CONNECTION, DELAYED), "no connection delays: plant.p_W[1] -> controller.p_W[1]"),
        (
            (CONNECTION, 'endElement="controller" endConnector="pose_kp_position[1]"/>'),
            "the connection plant.p_W[1] -> controller.pose_kp_position[1] is not from an output to an input",
        ),
        (
            (CONNECTION, 'endElement="controller" endConnector="no_such_input"/>'),
            "controller (DroneController) has no variable 'no_such_input'",
        ),
        (
            (
                '<ssv:Parameter name="wall_distance"><ssv:Real value="0.62"/>',
                '<ssv:Parameter name="wall_distance"><ssv:Real value="near"/>',
            ),
            "'near' is not a valid Real for plant.wall_distance",
        ),
        (
            (
                '<ssv:Parameter name="wall_distance"><ssv:Real value="0.62"/>',
                '<ssv:Parameter name="wall_distance"><ssv:Real value="0.5"/>',
            ),
            "tool_offset_B: the tool tip starts inside the wall",
        ),
    ],
)
def test_systems_the_loop_cannot_reproduce_are_refused(tmp_path, replacement, message):
    stderr = monolithic(
        variant(tmp_path, [replacement]), tmp_path / "x.csv", "--stop", "0.01", expect=1
    )
    assert message in stderr


def test_unknown_output_is_named(tmp_path):
    stderr = monolithic(
        SYSTEMS / "pk_contact.ssp", tmp_path / "x.csv", "--output", "plant.nothing[1]", expect=1
    )
    assert "has no DronePlant output 'nothing[1]'" in stderr
