"""Values set in initialisation mode: the model is built when its outputs are first read (or at
fmi2ExitInitializationMode), and built again when a value was set after that. Either way the
outputs, and the run after them, equal those of an instance that had the same values before
fmi2EnterInitializationMode."""

import numpy as np


def read(unit, fmu, names):
    return np.array(fmu.getReal(unit.refs(*names)))


def in_initialisation_mode(unit, name, outputs, values, parameters=None):
    """An instance in initialisation mode, and its outputs there before `values` are set."""
    fmu = unit.slave(name, parameters=parameters, initialize=False)
    fmu.enterInitializationMode()
    first = read(unit, fmu, outputs)
    for variable, value in values.items():
        unit.set(fmu, variable, value)
    return fmu, first


def step_both(a, b, steps, h=0.001):
    for k in range(steps):
        a.doStep(k * h, h)
        b.doStep(k * h, h)


def controller_outputs(unit):
    return [f"thrust_cmd[{k}]" for k in range(1, 13)] + [f"wrench_cmd[{k}]" for k in range(1, 7)]


# Sensors away from the hover point: the first command depends on every one of them.
SENSORS = {
    "p_W[1]": 0.02,
    "p_W[2]": -0.01,
    "p_W[3]": 0.03,
    "v_W[1]": 0.1,
    "v_W[3]": -0.05,
    "q_WB[1]": 0.9998,
    "q_WB[2]": 0.0175,
    "omega_B[2]": 0.2,
    "ft_force_B[1]": 1.5,
}


def test_controller_sensors_set_in_initialisation_mode(controller_unit):
    outputs = controller_outputs(controller_unit)
    before = controller_unit.slave("before", parameters=SENSORS)
    expected = read(controller_unit, before, outputs)

    during, hover = in_initialisation_mode(controller_unit, "during", outputs, SENSORS)
    np.testing.assert_array_equal(read(controller_unit, during, outputs), expected)
    assert not np.array_equal(hover, expected)  # the sensors changed the first command
    during.exitInitializationMode()
    np.testing.assert_array_equal(read(controller_unit, during, outputs), expected)
    step_both(before, during, 20)
    np.testing.assert_array_equal(
        read(controller_unit, during, outputs), read(controller_unit, before, outputs)
    )
    for fmu in (before, during):
        fmu.terminate()
        fmu.freeInstance()


def test_controller_parameter_set_in_initialisation_mode_initialises_again(controller_unit):
    outputs = controller_outputs(controller_unit)
    changed = {"pose_kp_position[1]": 7.5}
    before = controller_unit.slave("before", parameters={**SENSORS, **changed})
    during, unchanged = in_initialisation_mode(controller_unit, "during", outputs, changed, SENSORS)
    result = read(controller_unit, during, outputs)
    np.testing.assert_array_equal(result, read(controller_unit, before, outputs))
    assert not np.array_equal(result, unchanged)
    for fmu in (before, during):
        fmu.freeInstance()


def test_plant_thrust_commands_set_in_initialisation_mode(plant_unit):
    commands = {f"thrust_cmd[{k}]": 2.0 + k for k in range(1, 7)}
    outputs = (
        [f"true_p_W[{k}]" for k in (1, 2, 3)]
        + [f"thrust[{k}]" for k in range(1, 7)]
        + [f"body_force_B[{k}]" for k in (1, 2, 3)]
    )
    before = plant_unit.slave("before", parameters=commands)
    during, start = in_initialisation_mode(plant_unit, "during", outputs, commands)
    # The outputs at the start do not depend on the commands; the steps after do.
    np.testing.assert_array_equal(read(plant_unit, during, outputs), start)
    np.testing.assert_array_equal(read(plant_unit, before, outputs), start)
    during.exitInitializationMode()
    step_both(before, during, 50)
    after = read(plant_unit, during, outputs)
    np.testing.assert_array_equal(after, read(plant_unit, before, outputs))
    assert not np.array_equal(after, start)
    for fmu in (before, during):
        fmu.terminate()
        fmu.freeInstance()
