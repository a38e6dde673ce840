"""Serialised FMU states of the built FMUs that no instance saved: every single changed byte is
refused as corrupted by the checksum, and crafted states with a valid checksum are refused at
fmi2SetFMUstate naming the field. The crafted plant states run in a child process: a zero or
NaN quaternion made ODE abort the whole host, which must show as a failure here."""

import json
import math
import struct
import subprocess
import sys

import pytest
from conftest import CoSimulation, Messages, Unit
from fmpy.fmi1 import FMICallException
from fmu_state_bytes import StateLayout, fnv1a64, patched

NAN = float("nan")


def coupled(plant_unit, controller_unit, plant_messages, controller_messages):
    plant = plant_unit.slave(
        "plant", plant_messages, {"motor_delay": 0.003, "motor_time_constant": 0.02}
    )
    controller = controller_unit.slave("controller", controller_messages, {"hover_p_W[3]": 0.2})
    sim = CoSimulation(plant_unit, plant, controller_unit, controller)
    for _ in range(100):
        sim.step(0.001)
    return sim


def serialised(fmu):
    state = fmu.getFMUstate()
    data = bytes(fmu.serializeFMUstate(state))
    fmu.freeFMUstate(state)
    return data


def test_the_checksum_is_fnv1a_over_every_byte_before_it(plant_unit, controller_unit):
    sim = coupled(plant_unit, controller_unit, Messages(), Messages())
    for fmu in (sim.plant, sim.controller):
        data = serialised(fmu)
        assert int.from_bytes(data[-8:], "little") == fnv1a64(data[:-8])


@pytest.mark.parametrize("which", ["plant", "controller"])
def test_every_single_changed_byte_is_refused_as_corrupted(plant_unit, controller_unit, which):
    messages = Messages()
    sim = coupled(plant_unit, controller_unit, messages, Messages())
    if which == "controller":
        sim = coupled(plant_unit, controller_unit, Messages(), messages)
    fmu = sim.plant if which == "plant" else sim.controller
    good = serialised(fmu)
    accepted = []
    for at in range(len(good)):
        data = bytearray(good)
        data[at] ^= 0xFF
        messages.records.clear()
        try:
            fmu.deSerializeFMUstate(bytes(data))
            accepted.append(at)
        except FMICallException:
            assert "FMU state is corrupted: its checksum does not match" in messages.text(), at
    assert accepted == [], f"{which}: {len(accepted)} of {len(good)} changed bytes accepted"
    fmu.setFMUstate(fmu.deSerializeFMUstate(good))  # the intact bytes still restore and step
    sim.step(0.001)
    assert len(good) > 500


def refusal(fmu, messages, data):
    """The error message of fmi2SetFMUstate on crafted bytes, None when accepted."""
    state = fmu.deSerializeFMUstate(data)
    messages.records.clear()
    try:
        fmu.setFMUstate(state)
        return None
    except FMICallException:
        return messages.text()
    finally:
        fmu.freeFMUstate(state)


def plant_cases(unit, good):
    """Crafted plant states, each with a valid checksum: name -> bytes."""
    layout = StateLayout(good)
    body = layout.model + 8 + 8 + 8  # the plant's start time, step index, open step
    p_at, q_at, v_at, omega_at = body, body + 24, body + 56, body + 80
    delay_at = omega_at + 24
    (delay_length,) = struct.unpack_from("<Q", good, delay_at)
    head_at = delay_at + 8 + 8 * delay_length
    thrust_at = head_at + 4 + 8  # after the head (int) and the vector's size (int64)
    (rotors,) = struct.unpack_from("<q", good, thrust_at - 8)
    speed_at = thrust_at + 8 * rotors + 8  # the rotor-speed model's lag state
    health_at = len(good) - 8 - 8 * rotors  # outputs.rotor_health, last before the checksum
    in_contact_at = health_at - 8 - 8 - 1  # before penetration_m and the health's size
    return {
        "zero quaternion": patched(good, q_at, "<4d", 0.0, 0.0, 0.0, 0.0),
        "NaN quaternion": patched(good, q_at, "<4d", NAN, 0.0, 0.0, 0.0),
        "non-unit quaternion": patched(good, q_at, "<4d", 1.01, 0.0, 0.0, 0.0),
        "NaN position": patched(good, p_at + 8, "<d", NAN),
        "infinite velocity": patched(good, v_at, "<d", math.inf),
        "NaN rate": patched(good, omega_at + 16, "<d", NAN),
        "thrust above the limit": patched(good, thrust_at + 8 * 2, "<d", 1e3),
        "negative thrust": patched(good, thrust_at, "<d", -1.0),
        "rotor speed above the limit": patched(good, speed_at + 8 * 3, "<d", 1e4),
        "delay head past the line": patched(good, head_at, "<i", 3),
        "in_contact byte 2": patched(good, in_contact_at, "<B", 2),
        "rotor health 2": patched(good, health_at + 8, "<d", 2.0),
        "wall_enabled 2": patched(good, layout.value_at(unit.vr["wall_enabled"]), "<d", 2.0),
        "seed 1.5": patched(good, layout.value_at(unit.vr["seed"]), "<d", 1.5),
        "motor_delay 11 s": patched(good, layout.value_at(unit.vr["motor_delay"]), "<d", 11.0),
        "NaN true_p_W[1]": patched(good, layout.value_at(unit.vr["true_p_W[1]"]), "<d", NAN),
    }


EXPECTED_PLANT = {
    "zero quaternion": "restore_state: body_q_WB has norm 0, not 1",
    "NaN quaternion": "restore_state: body_q_WB[0] = nan is not finite",
    "non-unit quaternion": "restore_state: body_q_WB has norm 1.01, not 1 (tolerance 1e-09)",
    "NaN position": "restore_state: body_p_W[1] = nan is not finite",
    "infinite velocity": "restore_state: body_v_W[0] = inf is not finite",
    "NaN rate": "restore_state: body_omega_W[2] = nan is not finite",
    "thrust above the limit": "rotor state: thrust_N[2] = 1000 N is outside the rotor's limits",
    "negative thrust": "rotor state: thrust_N[0] = -1 N is outside the rotor's limits",
    "rotor speed above the limit": "rotor state: speed_radps[3] = 10000 rad/s is outside",
    "delay head past the line": "rotor state does not fit this plant",
    "in_contact byte 2": "FMU state: outputs.in_contact = 2 is not a boolean (0 or 1)",
    "rotor health 2": "restore_state: outputs.rotor_health[1] = 2 is not in [0, 1]",
    "wall_enabled 2": "FMU state: 'wall_enabled' (vr 22) = 2 is not a Boolean (0 or 1)",
    "seed 1.5": "FMU state: 'seed' (vr 42) = 1.5 is not an Integer",
    "motor_delay 11 s": "'motor_delay' (vr 21) = 11 is outside its declared range [0, 10]",
    "NaN true_p_W[1]": "FMU state: 'true_p_W[1]'",
}


def crafted_plant_refusals(tmp_path):
    """In this process: the message each crafted plant state is refused with (None: accepted),
    then whether the intact state still restores."""
    plant_unit, controller_unit = Unit("DronePlant", tmp_path), Unit("DroneController", tmp_path)
    messages = Messages()
    sim = coupled(plant_unit, controller_unit, messages, Messages())
    good = serialised(sim.plant)
    result = {n: refusal(sim.plant, messages, d) for n, d in plant_cases(plant_unit, good).items()}
    result["intact"] = refusal(sim.plant, messages, good)
    sim.step(0.001)
    return result


def test_crafted_plant_states_are_refused_naming_the_field_and_the_host_lives(tmp_path):
    child = subprocess.run(
        [sys.executable, __file__, str(tmp_path)], capture_output=True, text=True, timeout=120
    )
    assert child.returncode == 0, f"the host died ({child.returncode}): {child.stderr[-2000:]}"
    result = json.loads(child.stdout.strip().splitlines()[-1])
    assert result.pop("intact") is None
    for name, expected in EXPECTED_PLANT.items():
        assert result[name] is not None, f"{name}: accepted"
        assert expected in result[name], f"{name}: {result[name]}"


def test_crafted_controller_states_are_refused_naming_the_field(plant_unit, controller_unit):
    messages = Messages()
    sim = coupled(plant_unit, controller_unit, Messages(), messages)
    good = serialised(sim.controller)
    layout = StateLayout(good)
    integrators = len(good) - 8 - 6 * 8  # six doubles before the checksum
    assert integrators == layout.model
    vr = controller_unit.vr
    cases = {
        "integral_position[2] = 1.500000 is outside its anti-windup limit": patched(
            good, integrators + 16, "<d", 1.5
        ),
        "integral_attitude[0] = -3.000000 is outside": patched(good, integrators + 24, "<d", -3.0),
        "integrators are not finite": patched(good, integrators + 40, "<d", NAN),
        "'use_external_reference' (vr 19) = 7 is not a Boolean": patched(
            good, layout.value_at(vr["use_external_reference"]), "<d", 7.0
        ),
        "'hover_p_W[3]' (vr": patched(good, layout.value_at(vr["hover_p_W[3]"]), "<d", NAN),
    }
    for expected, data in cases.items():
        message = refusal(sim.controller, messages, data)
        assert message is not None, f"{expected}: accepted"
        assert expected in message, message
    assert refusal(sim.controller, messages, good) is None
    sim.step(0.001)


if __name__ == "__main__":
    import pathlib

    print(json.dumps(crafted_plant_refusals(pathlib.Path(sys.argv[1]))))
