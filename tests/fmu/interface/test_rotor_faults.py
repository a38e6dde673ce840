"""DronePlant's rotor faults through FMPy's simulate_fmu on the built .fmu: a stopped, a stuck
and a less effective rotor in one run; rotor_health says which, and the body wrench is F times
the hover thrusts with the failed rotors' entries replaced (F from the design file)."""

import json

import numpy as np
from conftest import default_design, fmu_path
from fmpy import simulate_fmu

STEP = 0.001
FAULTS = [  # (rotor, start s, kind, stuck thrust N, effectiveness)
    (2, 0.05, 1, 0.0, 1.0),
    (4, 0.10, 3, 0.0, 0.4),
    (5, 0.15, 2, 3.0, 1.0),
]


def allocation_matrix(design):
    columns = []
    for r in design["rotors"]:
        v = np.array(r["direction"], dtype=float)
        v /= np.linalg.norm(v)
        p = np.array(r["position"], dtype=float)
        columns.append(np.concatenate([v, np.cross(p, v) + r["spin"] * r["drag_ratio"] * v]))
    return np.array(columns).T


def test_faults_set_the_health_and_the_body_wrench():
    design = json.loads(default_design().read_text())
    n = len(design["rotors"])
    hover = np.array(design["hover_thrust"])
    start_values = {"wall_enabled": False, "tool_enabled": False}
    start_values.update({f"thrust_cmd[{i + 1}]": u for i, u in enumerate(hover)})
    for k, (rotor, start, kind, stuck, effectiveness) in enumerate(FAULTS, 1):
        start_values.update(
            {
                f"fault_rotor[{k}]": rotor,
                f"fault_start[{k}]": start,
                f"fault_kind[{k}]": kind,
                f"fault_stuck_thrust[{k}]": stuck,
                f"fault_effectiveness[{k}]": effectiveness,
            }
        )
    health_names = [f"rotor_health[{i + 1}]" for i in range(12)]
    wrench_names = [f"body_force_B[{j}]" for j in (1, 2, 3)] + [
        f"body_torque_B[{j}]" for j in (1, 2, 3)
    ]
    result = simulate_fmu(
        str(fmu_path("DronePlant")),
        stop_time=0.2,
        step_size=STEP,
        start_values=start_values,
        output=health_names + wrench_names,
    )
    F = allocation_matrix(design)
    t = result["time"]
    health = np.column_stack([result[name] for name in health_names])
    wrench = np.column_stack([result[name] for name in wrench_names])
    assert np.all(health[:, n:] == 0.0)  # channels beyond the rotor count
    for row in range(len(t)):
        expected_health = np.ones(n)
        thrust = hover.copy()
        for rotor, start, kind, stuck, effectiveness in FAULTS:
            if t[row] >= start - 1e-9:
                expected_health[rotor - 1] = effectiveness if kind == 3 else 0.0
            if t[row] - STEP >= start - 1e-9:  # the last physics step started after it
                thrust[rotor - 1] = {1: 0.0, 2: stuck, 3: effectiveness * hover[rotor - 1]}[kind]
        np.testing.assert_array_equal(health[row, :n], expected_health, err_msg=f"t = {t[row]}")
        np.testing.assert_allclose(wrench[row], F @ thrust, atol=1e-9, err_msg=f"t = {t[row]}")
    assert np.all(health[-1, :n] == [1, 0, 1, 0.4, 0, 1])
