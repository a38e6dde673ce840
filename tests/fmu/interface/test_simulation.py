"""Each FMU alone under FMPy's simulate_fmu, and both coupled by a Python master loop over
FMU2Slave: the Park & Kim design hovers, the Tognon n = 7 design follows its trajectory."""

import json

import numpy as np
import pytest
from conftest import DESIGNS, CoSimulation, default_design, design, fmu_path
from fmpy import simulate_fmu


def allocation_matrix(d):
    """Column i = [v_i; r_i x v_i + sigma_i k_i v_i] (ARCHITECTURE.md), computed here independently."""
    cols = []
    for r in d["rotors"]:
        v = np.array(r["direction"], float)
        v /= np.linalg.norm(v)
        p = np.array(r["position"], float)
        cols.append(np.concatenate([v, np.cross(p, v) + r["spin"] * r["drag_ratio"] * v]))
    return np.array(cols).T


def test_plant_alone_hovers_on_constant_hover_thrust():
    d = json.loads(default_design().read_text())
    hover = d["hover_thrust"]
    start = {f"thrust_cmd[{i + 1}]": u for i, u in enumerate(hover)}
    out = (
        [f"true_p_W[{k}]" for k in (1, 2, 3)]
        + [f"thrust[{k}]" for k in range(1, 13)]
        + [f"body_force_B[{k}]" for k in (1, 2, 3)]
        + ["rotor_count"]
    )
    result = simulate_fmu(
        str(fmu_path("DronePlant")), stop_time=1.0, step_size=0.001, start_values=start, output=out
    )
    assert abs(result["time"][-1] - 1.0) < 1e-9
    last = result[-1]
    assert last["rotor_count"] == 6
    thrust = [last[f"thrust[{k}]"] for k in range(1, 13)]
    np.testing.assert_allclose(thrust[:6], hover, rtol=0, atol=1e-12)
    assert thrust[6:] == [0.0] * 6
    # Body force = F_1 u with the independent F; the hover thrust holds the weight m g
    # to the 4 decimals of the file, so the body drifts by less than 1 mm in 1 s.
    f_B = allocation_matrix(d)[:3] @ np.array(hover)
    np.testing.assert_allclose([last[f"body_force_B[{k}]"] for k in (1, 2, 3)], f_B, atol=1e-9)
    assert abs(f_B[2] - d["mass"] * d["gravity"]) < 1e-3
    drift = max(np.linalg.norm([row[f"true_p_W[{k}]"] for k in (1, 2, 3)]) for row in result)
    assert drift < 1e-3


def test_controller_alone_on_constant_sensors_commands_hover():
    d = json.loads(default_design().read_text())
    out = (
        [f"thrust_cmd[{k}]" for k in range(1, 13)]
        + [f"wrench_alloc[{k}]" for k in range(1, 7)]
        + ["saturated"]
    )
    result = simulate_fmu(
        str(fmu_path("DroneController")), stop_time=0.5, step_size=0.001, output=out
    )
    assert abs(result["time"][-1] - 0.5) < 1e-9
    last = result[-1]
    u = np.array([last[f"thrust_cmd[{k}]"] for k in range(1, 13)])
    assert np.all(u[6:] == 0.0)
    lo = [r["thrust_min"] for r in d["rotors"]]
    hi = [r["thrust_max"] for r in d["rotors"]]
    assert np.all(u[:6] >= np.array(lo) - 1e-9) and np.all(u[:6] <= np.array(hi) + 1e-9)
    # At the reference pose with zero velocity the controller asks for exactly the weight.
    w = allocation_matrix(d) @ u[:6]
    np.testing.assert_allclose(w, [0, 0, d["mass"] * d["gravity"], 0, 0, 0], atol=1e-6)
    np.testing.assert_allclose([last[f"wrench_alloc[{k}]"] for k in range(1, 7)], w, atol=1e-9)
    assert not last["saturated"]


PARK_KIM_DESIGNS = sorted(p.name for p in DESIGNS.glob("park_kim_*.json"))


@pytest.mark.parametrize(
    "motor",
    [{}, {"motor_time_constant": 0.03, "motor_delay": 0.005}],
    ids=["ideal_motor", "lag_30ms_delay_5ms"],
)
@pytest.mark.parametrize("design_name", PARK_KIM_DESIGNS)
def test_park_kim_design_hovers_5_s_within_1_mm(design_name, motor, plant_unit, controller_unit):
    name = f"designs/{design_name}"
    plant = plant_unit.slave("plant", parameters={"design": name, **motor})
    controller = controller_unit.slave("controller", parameters={"design": name})
    sim = CoSimulation(plant_unit, plant, controller_unit, controller)
    assert len(sim.connected) == 32  # 19 sensors, 12 rotor healths and the design fingerprint
    p_true = plant_unit.array("true_p_W", 3)
    worst = 0.0
    for _ in range(5000):
        sim.step(0.001)
        worst = max(worst, float(np.linalg.norm(plant.getReal(p_true))))
    print(f"{design_name} {motor}: hover 5 s, max |p - p_d| = {worst:.3e} m")
    assert abs(sim.t - 5.0) < 1e-9
    assert worst < 1e-3


TOGNON_DESIGNS = [
    n for n in ("tognon_n7_paper.json", "tognon_n7_optimised.json") if (DESIGNS / n).exists()
]


@pytest.mark.parametrize("design_name", TOGNON_DESIGNS)
def test_tognon_n7_design_follows_its_trajectory(design_name, plant_unit, controller_unit):
    name = f"designs/{design_name}"
    plant = plant_unit.slave(
        "plant", parameters={"design": name, "wall_enabled": False, "tool_enabled": False}
    )
    controller = controller_unit.slave(
        "controller",
        parameters={
            "design": name,
            "reference": "tognon_trajectory",
            "allocator": "null_space_shift",
        },
    )
    assert plant.getInteger(plant_unit.refs("rotor_count")) == [7]
    sim = CoSimulation(plant_unit, plant, controller_unit, controller)
    p_true, q_true = plant_unit.array("true_p_W", 3), plant_unit.array("true_q_WB", 4)
    p_ref, q_ref = controller_unit.array("ref_p_W", 3), controller_unit.array("ref_q_WB", 4)
    cmd = controller_unit.array("thrust_cmd", 12)
    d = design(design_name)
    u_max = max(r["thrust_max"] for r in d["rotors"])
    e_p = e_R = 0.0
    travelled_angle = 0.0
    q_prev = np.array([1.0, 0, 0, 0])
    duration = 40.0
    for k in range(int(round(duration / 0.001)) + 1000):
        # doStep(t, h) of the controller evaluates the reference at t: compare it with the
        # state at t, read before the step.
        p, q = np.array(plant.getReal(p_true)), np.array(plant.getReal(q_true))
        assert max(controller.getReal(cmd)) <= u_max + 1e-9
        sim.step(0.001)
        if k % 10 == 0:
            assert controller.getBoolean(controller_unit.refs("saturated")) == [False]
            r, qr = np.array(controller.getReal(p_ref)), np.array(controller.getReal(q_ref))
            e_p = max(e_p, float(np.linalg.norm(p - r)))
            e_R = max(e_R, 2 * np.arccos(min(1.0, abs(float(q @ qr)))))
            travelled_angle += 2 * np.arccos(min(1.0, abs(float(q @ q_prev))))
            q_prev = q
    p_final = np.array(plant.getReal(p_true))
    print(
        f"{design_name}: max position error {e_p:.3e} m, max attitude error "
        f"{np.degrees(e_R):.3f} deg, attitude travelled {np.degrees(travelled_angle):.0f} deg"
    )
    np.testing.assert_allclose(p_final, [2.0, 1.0, 1.0], atol=1e-3)
    assert e_p < 1e-3 and np.degrees(e_R) < 0.1
    assert np.degrees(travelled_angle) > 360.0  # the body really turned around


def test_plant_disturbance_input_and_unused_rotor_channels(plant_unit):
    """A world force at the centre of mass adds a h^2 N (N + 1) / 2, a = F/m, after N steps of
    ODE's semi-implicit Euler (v += a h, then p += v h) to the hover trajectory, exactly while
    the attitude stays at R = I; commands on channels beyond n are ignored."""
    d = json.loads(default_design().read_text())
    n = len(d["rotors"])
    hover = d["hover_thrust"] + [7.0] * (12 - n)
    positions = []
    for force in ([0.0, 0.0, 0.0], [2.0, 2.0, 2.0]):
        plant = plant_unit.slave(f"plant{force[0]}")
        plant.setReal(plant_unit.array("thrust_cmd", 12), hover)
        plant.setReal(plant_unit.array("disturbance_force_W", 3), force)
        for k in range(200):
            plant.doStep(k * 0.001, 0.001)
        positions.append(np.array(plant.getReal(plant_unit.array("true_p_W", 3))))
        assert plant.getReal(plant_unit.array("thrust", 12))[n:] == [0.0] * (12 - n)
        assert plant.getReal(plant_unit.array("rotor_speed", 12))[n:] == [0.0] * (12 - n)
        q = plant.getReal(plant_unit.array("true_q_WB", 4))
        np.testing.assert_allclose(q, [1, 0, 0, 0], atol=1e-9)
    steps, h = 200, 0.001
    expected = np.array([2.0, 2.0, 2.0]) / d["mass"] * h * h * steps * (steps + 1) / 2
    np.testing.assert_allclose(positions[1] - positions[0], expected, rtol=1e-9)


def test_plant_disturbance_acts_only_inside_its_time_window(plant_unit):
    """disturbance_start/end = 0.05/0.15 s: the force acts on physics steps 50..149 only, so after
    N = 200 steps of semi-implicit Euler the offset is a h^2 sum_k min(max(k - 50, 0), 100)."""
    d = json.loads(default_design().read_text())
    hover = d["hover_thrust"] + [0.0] * (12 - len(d["rotors"]))
    positions = []
    for force in ([0.0, 0.0, 0.0], [2.0, -1.0, 3.0]):
        plant = plant_unit.slave(
            f"window{force[0]}", parameters={"disturbance_start": 0.05, "disturbance_end": 0.15}
        )
        plant.setReal(plant_unit.array("thrust_cmd", 12), hover)
        plant.setReal(plant_unit.array("disturbance_force_W", 3), force)
        for k in range(200):
            plant.doStep(k * 0.001, 0.001)
        positions.append(np.array(plant.getReal(plant_unit.array("true_p_W", 3))))
    h = 0.001
    active = sum(min(max(k - 50, 0), 100) for k in range(1, 201))
    expected = np.array([2.0, -1.0, 3.0]) / d["mass"] * h * h * active
    np.testing.assert_allclose(positions[1] - positions[0], expected, rtol=1e-9)


def test_park_kim_contact_scenario_pushes_45_N(plant_unit, controller_unit):
    """Park & Kim Sec. IV-B with only the two FMUs: hover 0-5 s, quintic ramp of the contact
    force 5-15 s, hold 45 N against the wall (the plant's wall at x = 1 m) 15-25 s."""
    d = json.loads(default_design().read_text())
    plant = plant_unit.slave("plant", parameters={"wall_enabled": True, "tool_enabled": True})
    controller = controller_unit.slave(
        "controller", parameters={"controller": "hybrid", "reference": "park_kim_contact"}
    )
    sim = CoSimulation(plant_unit, plant, controller_unit, controller)
    ft, p_true = plant_unit.array("ft_force_B", 3), plant_unit.array("true_p_W", 3)
    q_true, thrust = plant_unit.array("true_q_WB", 4), plant_unit.array("thrust", 12)
    n = len(d["rotors"])
    lo = np.array([r["thrust_min"] for r in d["rotors"]])
    hi = np.array([r["thrust_max"] for r in d["rotors"]])
    hold_force, lateral, tilt = [], 0.0, 0.0
    for k in range(25000):
        sim.step(0.001)
        u = np.array(plant.getReal(thrust)[:n])
        assert np.all(u >= lo - 1e-9) and np.all(u <= hi + 1e-9)
        if sim.t > 15.0 + 1e-9:
            hold_force.append(plant.getReal(ft)[0])
            p = plant.getReal(p_true)
            lateral = max(lateral, abs(p[1]), abs(p[2]))
            q = np.array(plant.getReal(q_true))
            tilt = max(tilt, 2 * np.arccos(min(1.0, abs(q[0]))))
    hold_force = np.array(hold_force)
    print(
        f"contact hold 15-25 s: f_x mean {hold_force.mean():.3f} N, min {hold_force.min():.3f}, "
        f"max {hold_force.max():.3f}; max |y|,|z| {lateral:.2e} m; max tilt {np.degrees(tilt):.3f} deg"
    )
    assert plant.getBoolean(plant_unit.refs("in_contact")) == [True]
    assert abs(hold_force[-1000:].mean() - 45.0) < 0.5
    assert lateral < 5e-3 and np.degrees(tilt) < 1.0


def test_tognon_non_optimised_design_saturates_on_the_same_trajectory(plant_unit, controller_unit):
    """Tognon & Franchi: the non-optimised omniplus design needs more than the 130 Hz limit."""
    if not (DESIGNS / "tognon_n7_nonoptimised.json").exists():
        pytest.fail("design/designs/tognon_n7_nonoptimised.json is missing")
    name = "designs/tognon_n7_nonoptimised.json"
    plant = plant_unit.slave(
        "plant", parameters={"design": name, "wall_enabled": False, "tool_enabled": False}
    )
    controller = controller_unit.slave(
        "controller",
        parameters={
            "design": name,
            "reference": "tognon_trajectory",
            "allocator": "null_space_shift",
        },
    )
    sim = CoSimulation(plant_unit, plant, controller_unit, controller)
    u_max = max(r["thrust_max"] for r in design("tognon_n7_nonoptimised.json")["rotors"])
    saturated, at_limit = 0, 0
    for _ in range(1000):
        sim.step(0.001)
        saturated += controller.getBoolean(controller_unit.refs("saturated"))[0]
        at_limit += max(controller.getReal(controller_unit.array("thrust_cmd", 12))) >= u_max - 1e-9
    print(f"non-optimised: saturated {saturated}/1000 steps, a rotor at its limit {at_limit}/1000")
    assert saturated > 900 and at_limit > 900


def test_external_reference_switch(plant_unit, controller_unit):
    plant = plant_unit.slave("plant")
    controller = controller_unit.slave("controller")
    sim = CoSimulation(plant_unit, plant, controller_unit, controller)
    controller.setReal(controller_unit.array("ext_p_W", 3), [0.1, -0.05, 0.2])
    controller.setBoolean(controller_unit.refs("use_external_reference"), [True])
    for _ in range(8000):  # the PID step response settles within 8 s
        sim.step(0.001)
    assert controller.getReal(controller_unit.array("ref_p_W", 3)) == [0.1, -0.05, 0.2]
    error = np.array(plant.getReal(plant_unit.array("true_p_W", 3))) - [0.1, -0.05, 0.2]
    assert np.linalg.norm(error) < 0.05 * np.linalg.norm([0.1, -0.05, 0.2])
    controller.setBoolean(controller_unit.refs("use_external_reference"), [False])
    sim.step(0.001)
    assert controller.getReal(controller_unit.array("ref_p_W", 3)) == [0.0, 0.0, 0.0]


@pytest.mark.parametrize("name", ["DronePlant", "DroneController"])
def test_variable_communication_step_reaches_the_stop_time(name):
    """simulate_fmu shortens the last step (canHandleVariableCommunicationStepSize)."""
    result = simulate_fmu(
        str(fmu_path(name)), stop_time=0.0105, step_size=0.002, output_interval=0.002
    )
    assert abs(result["time"][-1] - 0.0105) < 1e-12
