"""The controller FMU's rotor_health inputs and actuation_state output (FMPy on the built
DroneController.fmu), against F computed here from the design file: column i of F is
[v_i; r_i x v_i + sigma_i k_i v_i] and the rotors produce F diag(h) thrust_cmd. At rest on the
hover reference the controller asks for gravity compensation only."""

import numpy as np
import pytest
from conftest import Messages, design
from fmpy.fmi1 import FMICallException

H = 0.001


def allocation_matrix(d):
    columns = []
    for r in d["rotors"]:
        v, p = np.array(r["direction"]), np.array(r["position"])
        columns.append(np.concatenate([v, np.cross(p, v) + r["spin"] * r["drag_ratio"] * v]))
    return np.array(columns).T


def reachable_without_yaw(F, w, lo, hi):
    """Whether F[:5] t = w[:5] has a solution in [lo, hi] when null(F[:5]) is one-dimensional:
    t = pinv(F5) w5 + lambda n, lambda in the interval every bound allows."""
    t0 = np.linalg.pinv(F[:5]) @ w[:5]
    n = np.linalg.svd(F[:5])[2][-1]
    a, b = (lo - t0) / n, (hi - t0) / n
    return np.max(np.minimum(a, b)) <= np.min(np.maximum(a, b))


def controller(unit, name, messages=None):
    return unit.slave("controller", messages, {"design": f"designs/{name}"})


def read(unit, fmu, n):
    return (
        np.array(fmu.getReal(unit.array("thrust_cmd", n))),
        np.array(fmu.getReal(unit.array("wrench_cmd", 6))),
        np.array(fmu.getReal(unit.array("wrench_alloc", 6))),
        fmu.getInteger([unit.vr["actuation_state"]])[0],
    )


def test_half_health_on_n8_stays_fully_actuated_and_doubles_the_command(controller_unit):
    d = design("tognon_n8_optimised.json")
    F = allocation_matrix(d)
    fmu = controller(controller_unit, "tognon_n8_optimised.json")
    fmu.doStep(0.0, H)
    u_healthy, w_cmd, _, state = read(controller_unit, fmu, 8)
    assert state == 0
    controller_unit.set(fmu, "rotor_health[3]", 0.5)
    fmu.doStep(H, H)
    u, w_cmd, w_alloc, state = read(controller_unit, fmu, 8)
    h = np.ones(8)
    h[2] = 0.5
    assert state == 0
    assert u[2] == pytest.approx(2 * u_healthy[2], abs=1e-9)
    np.testing.assert_allclose(F @ (h * u), w_alloc, atol=1e-9)
    np.testing.assert_allclose(w_alloc, w_cmd, atol=1e-9)
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("failed", [1, 4, 7])
def test_a_failed_rotor_on_n7_gives_up_yaw_and_keeps_force_and_roll_pitch(controller_unit, failed):
    d = design("tognon_n7_optimised.json")
    F = allocation_matrix(d)
    fmu = controller(controller_unit, "tognon_n7_optimised.json")
    controller_unit.set(fmu, f"rotor_health[{failed}]", 0.0)
    fmu.doStep(0.0, H)
    u, w_cmd, w_alloc, state = read(controller_unit, fmu, 7)
    h = np.ones(7)
    h[failed - 1] = 0.0
    print(f"n = 7, rotor {failed} failed: yaw asked {w_cmd[5]:.3e} N m, got {w_alloc[5]:.3e} N m")
    assert state == 1
    assert np.all(np.isfinite(u)) and np.all(np.isfinite(w_alloc))
    assert u[failed - 1] == d["rotors"][failed - 1]["thrust_min"]
    np.testing.assert_allclose(F @ (h * u), w_alloc, atol=1e-9)
    healthy = h > 0
    lo = np.array([r["thrust_min"] for r in d["rotors"]])[healthy]
    hi = np.array([r["thrust_max"] for r in d["rotors"]])[healthy]
    # Hover without yaw is reachable by the six others (independent interval check), so force
    # and roll/pitch must be exact.
    assert reachable_without_yaw(F[:, healthy], w_cmd, lo, hi)
    np.testing.assert_allclose(w_alloc[:5], w_cmd[:5], atol=1e-6)
    controller_unit.set(fmu, f"rotor_health[{failed}]", 1.0)
    fmu.doStep(H, H)
    assert read(controller_unit, fmu, 7)[3] == 0
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("bad", [1.5, -0.01, float("nan")])
def test_health_outside_the_unit_interval_is_refused_naming_the_variable(controller_unit, bad):
    messages = Messages()
    fmu = controller(controller_unit, "tognon_n8_optimised.json", messages)
    with pytest.raises(FMICallException):
        controller_unit.set(fmu, "rotor_health[2]", bad)
    assert "rotor_health[2]" in messages.text()
    fmu.freeInstance()
