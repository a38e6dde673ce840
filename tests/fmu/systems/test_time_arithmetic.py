"""Time arithmetic of the plant FMU, loaded in FMPy: physics steps are counted with integers
from the start (a Unix-time start loses none), a communication step that is not a multiple of
the physics step ends exactly at the communication point, and a step whose physics-step count
does not fit is refused. Free fall with ideal motors at zero thrust and no wall or tool:
v_z(t) = -g (t - start) exactly at every communication point (ODE integrates a constant
acceleration exactly)."""

import json
import os
from pathlib import Path

import numpy as np
import pytest
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

SOURCE = Path(os.environ.get("AEROWRENCH_SOURCE_DIR", Path(__file__).resolve().parents[3]))
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", SOURCE / "build"))
FMU = BUILD / "fmu" / "DronePlant.fmu"


def gravity():
    """g of the design the build packs into the plant FMU (fmu/glue/CMakeLists.txt)."""
    designs = SOURCE / "design" / "designs"
    packed = designs / "park_kim_optimised.json"
    return json.loads(
        (packed if packed.exists() else designs / "park_kim_table1.json").read_text()
    )["gravity"]


def falling_plant(tmp_path, start, physics_step=1e-3, messages=None):
    md = read_model_description(str(FMU))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    plant = FMU2Slave(
        guid=md.guid,
        unzipDirectory=extract(str(FMU), unzipdir=str(tmp_path / "plant")),
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="plant",
    )
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(
        lambda env, name, status, category, message: (
            messages if messages is not None else []
        ).append(message.decode().replace("%%", "%"))
    )
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    plant._test_callbacks = callbacks  # keep the ctypes objects alive
    plant.instantiate(callbacks=callbacks)
    plant.setupExperiment(startTime=start)
    plant.setBoolean([vr["wall_enabled"], vr["tool_enabled"]], [False, False])
    plant.setReal([vr["physics_step"], vr["motor_time_constant"]], [physics_step, 0.0])
    plant.enterInitializationMode()
    plant.exitInitializationMode()
    return plant, vr


def fall(plant, vr, start, h, steps):
    """v_z after each of `steps` communication steps of h from start (t_k = start + k h)."""
    v_z = []
    for k in range(steps):
        plant.doStep(currentCommunicationPoint=start + k * h, communicationStepSize=h)
        v_z.append(plant.getReal([vr["true_v_W[3]"]])[0])
    return np.array(v_z)


def test_a_unix_time_start_takes_one_physics_step_per_millisecond(tmp_path):
    start = 1.7e9
    plant, vr = falling_plant(tmp_path, start)
    v_z = fall(plant, vr, start, 1e-3, 1000)
    np.testing.assert_allclose(v_z, -gravity() * 1e-3 * np.arange(1, 1001), rtol=1e-12)
    plant.terminate()
    plant.freeInstance()


def test_a_step_that_is_not_a_multiple_of_the_physics_step_ends_at_the_communication_point(
    tmp_path,
):
    plant, vr = falling_plant(tmp_path, 0.0)
    v_z = fall(plant, vr, 0.0, 1.5e-3, 2000)
    # Never frozen, and at t = 0.0015 s the state of t = 0.0015 s (not of 0.001 s).
    assert np.all(np.diff(v_z) < 0)
    np.testing.assert_allclose(v_z, -gravity() * 1.5e-3 * np.arange(1, 2001), rtol=1e-11)
    plant.terminate()
    plant.freeInstance()


@pytest.mark.parametrize("h", [1e16, 1e300])
def test_a_step_of_more_physics_steps_than_the_plant_counts_is_refused(tmp_path, h):
    messages = []
    plant, vr = falling_plant(tmp_path, 0.0, messages=messages)
    with pytest.raises(FMICallException):
        plant.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
    assert any(
        "physics steps of 0.001 s, more than the 9007199254740992 the plant counts" in m
        for m in messages
    ), messages
    plant.freeInstance()
