"""DronePlant's motor_model through FMPy's simulate_fmu on the built .fmu: a thrust step on
rotor 1 answered as the closed forms of the two models say, and both models equal without
lag. (A value outside [0, 1] is refused naming it: test_bad_values.py covers every Integer.)"""

import json
import math

import numpy as np
from conftest import default_design, fmu_path
from fmpy import simulate_fmu

TAU = 0.03
STEP = 0.001
COMMAND_N = 12.0


def step_response(start_values):
    """Rotor 1 commanded COMMAND_N from the design's hover thrust at t = 0 (the others hold
    hover), 0.2 s in free flight."""
    d = default_design_json()
    hover = d["hover_thrust"]
    commands = {f"thrust_cmd[{i + 1}]": u for i, u in enumerate(hover)}
    commands["thrust_cmd[1]"] = COMMAND_N
    result = simulate_fmu(
        str(fmu_path("DronePlant")),
        stop_time=0.2,
        step_size=STEP,
        start_values={"wall_enabled": False, "tool_enabled": False, **commands, **start_values},
        output=["thrust[1]", "rotor_speed[1]", "thrust[2]"],
    )
    return result["time"], result["thrust[1]"], result["rotor_speed[1]"], hover


def default_design_json():
    return json.loads(default_design().read_text())


def test_rotor_speed_model_is_the_default_and_lags_omega():
    d = default_design_json()
    c_f = d["rotors"][0]["thrust_coefficient"]
    t, thrust, speed, hover = step_response({"motor_time_constant": TAU})
    omega0, omega_cmd = math.sqrt(hover[0] / c_f), math.sqrt(COMMAND_N / c_f)
    omega = omega_cmd + (omega0 - omega_cmd) * np.exp(-t / TAU)
    np.testing.assert_allclose(speed, omega, rtol=1e-9)
    np.testing.assert_allclose(thrust, c_f * omega**2, rtol=1e-9)
    # Explicitly chosen, the same run bit for bit.
    _, thrust_0, speed_0, _ = step_response({"motor_time_constant": TAU, "motor_model": 0})
    assert np.array_equal(thrust_0, thrust) and np.array_equal(speed_0, speed)


def test_thrust_model_lags_the_thrust():
    d = default_design_json()
    c_f = d["rotors"][0]["thrust_coefficient"]
    t, thrust, speed, hover = step_response({"motor_time_constant": TAU, "motor_model": 1})
    expected = COMMAND_N + (hover[0] - COMMAND_N) * np.exp(-t / TAU)
    np.testing.assert_allclose(thrust, expected, rtol=1e-9)
    np.testing.assert_allclose(speed, np.sqrt(expected / c_f), rtol=1e-9)
    # At t = tau the two models differ by more than 0.1 N on this step.
    _, speed_model, _, _ = step_response({"motor_time_constant": TAU, "motor_model": 0})
    k = int(round(TAU / STEP))
    assert abs(speed_model[k] - thrust[k]) > 0.1, (speed_model[k], thrust[k])


def test_both_models_agree_bit_for_bit_without_lag():
    runs = [step_response({"motor_delay": 0.005, "motor_model": model}) for model in (0, 1)]
    (t, thrust_0, speed_0, hover), (_, thrust_1, speed_1, _) = runs
    assert np.array_equal(thrust_0, thrust_1) and np.array_equal(speed_0, speed_1)
    # The delay in whole steps: hover thrust until 5 ms, then the command.
    assert np.all(thrust_0[t < 0.005 - 1e-9] == hover[0])
    assert np.all(thrust_0[t > 0.005 + 1e-9] == COMMAND_N)
