"""Several instances in one process, and FMU states (get/set and serialised) reproducing the
trajectory bit for bit."""

import numpy as np
from conftest import CoSimulation


def run(sim, steps, observe):
    rows = []
    for _ in range(steps):
        sim.step(0.001)
        rows.append(observe())
    return np.array(rows)


def coupled(plant_unit, controller_unit, tag, plant_parameters=None, controller_parameters=None):
    plant = plant_unit.slave(f"plant{tag}", parameters=plant_parameters)
    controller = controller_unit.slave(f"controller{tag}", parameters=controller_parameters)
    return CoSimulation(plant_unit, plant, controller_unit, controller)


def test_two_instances_of_each_stay_independent(plant_unit, controller_unit):
    noisy = {
        "noise_position_sigma": 0.01,
        "noise_velocity_sigma": 0.02,
        "seed": 7,
        "motor_time_constant": 0.03,
    }
    offset = {"hover_p_W[1]": 0.2, "hover_p_W[3]": -0.1}
    alone = coupled(plant_unit, controller_unit, "A", noisy, offset)
    p_true = plant_unit.array("true_p_W", 3)
    reference = run(alone, 400, lambda: alone.plant.getReal(p_true))
    alone.plant.terminate(), alone.controller.terminate()

    a = coupled(plant_unit, controller_unit, "B", noisy, offset)
    b = coupled(plant_unit, controller_unit, "C")  # default parameters: plain hover at 0
    rows_a, rows_b = [], []
    for _ in range(400):  # interleaved in one process
        a.step(0.001)
        b.step(0.001)
        rows_a.append(a.plant.getReal(p_true))
        rows_b.append(b.plant.getReal(p_true))
    np.testing.assert_array_equal(np.array(rows_a), reference)
    assert np.abs(np.array(rows_b)).max() < 1e-9
    assert reference[-1][0] > 0.04 and reference[-1][2] < -0.02  # A moves toward its offset


def serialised_size(fmu):
    state = fmu.getFMUstate()
    size = len(fmu.serializeFMUstate(state))
    fmu.freeFMUstate(state)
    return size


def check_state_round_trip(sim, units, serialise, warmup_steps=300):
    plant_unit, controller_unit = units
    observe_refs = plant_unit.array("true_p_W", 3) + plant_unit.array("true_q_WB", 4)
    cmd_refs = controller_unit.array("thrust_cmd", 12)
    observe = lambda: sim.plant.getReal(observe_refs) + sim.controller.getReal(cmd_refs)
    run(sim, warmup_steps, observe)
    states = [f.getFMUstate() for f in (sim.plant, sim.controller)]
    if serialise:
        blobs = [f.serializeFMUstate(s) for f, s in zip((sim.plant, sim.controller), states)]
        for f, s in zip((sim.plant, sim.controller), states):
            f.freeFMUstate(s)
        states = [
            f.deSerializeFMUstate(blob) for f, blob in zip((sim.plant, sim.controller), blobs)
        ]
    t_saved = sim.t
    first = run(sim, 300, observe)
    for f, s in zip((sim.plant, sim.controller), states):
        f.setFMUstate(s)
    sim.t = t_saved
    second = run(sim, 300, observe)
    for f, s in zip((sim.plant, sim.controller), states):
        f.freeFMUstate(s)
    np.testing.assert_array_equal(first, second)
    assert np.abs(first[-1][:3] - first[0][:3]).max() > 1e-4  # something happened


def test_get_set_fmu_state_reproduces_the_trajectory(plant_unit, controller_unit):
    sim = coupled(
        plant_unit,
        controller_unit,
        "S",
        {
            "noise_position_sigma": 0.005,
            "seed": 3,
            "motor_delay": 0.005,
            "motor_time_constant": 0.02,
        },
        {"hover_p_W[2]": 0.3},
    )
    check_state_round_trip(sim, (plant_unit, controller_unit), serialise=False)


def test_serialised_fmu_state_reproduces_the_trajectory(plant_unit, controller_unit):
    sim = coupled(
        plant_unit,
        controller_unit,
        "Z",
        {"noise_attitude_sigma": 0.01, "seed": 5, "motor_time_constant": 0.03},
        {"hover_p_W[1]": -0.2},
    )
    check_state_round_trip(sim, (plant_unit, controller_unit), serialise=True)


def test_fmu_state_after_five_seconds_reproduces_the_trajectory(plant_unit, controller_unit):
    """Past 5 s at 1 kHz (where a recorded step history would outgrow any reserve) the state is
    still exact, and the controller's serialised state has the size it had after one step."""
    sim = coupled(
        plant_unit,
        controller_unit,
        "L",
        {"noise_position_sigma": 0.005, "seed": 11, "motor_time_constant": 0.02},
        {"hover_p_W[1]": 0.15, "hover_p_W[3]": -0.1},
    )
    sim.step(0.001)
    size_at_start = serialised_size(sim.controller)
    check_state_round_trip(sim, (plant_unit, controller_unit), serialise=False, warmup_steps=5200)
    assert sim.t > 5.5  # saved at 5.2 s
    assert serialised_size(sim.controller) == size_at_start


def test_serialised_state_moves_to_a_fresh_instance(plant_unit, controller_unit):
    sim = coupled(plant_unit, controller_unit, "M", None, {"hover_p_W[3]": 0.25})
    refs = plant_unit.array("true_p_W", 3)
    run(sim, 200, lambda: None)
    blobs = [f.serializeFMUstate(f.getFMUstate()) for f in (sim.plant, sim.controller)]
    expected = run(sim, 200, lambda: sim.plant.getReal(refs))
    fresh = coupled(plant_unit, controller_unit, "N", None, {"hover_p_W[3]": 0.25})
    for f, blob in zip((fresh.plant, fresh.controller), blobs):
        f.setFMUstate(f.deSerializeFMUstate(blob))
    fresh.t = 0.2
    np.testing.assert_array_equal(run(fresh, 200, lambda: fresh.plant.getReal(refs)), expected)
