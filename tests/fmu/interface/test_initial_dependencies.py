"""The packed <ModelStructure> dependencies against what the FMUs do: every Output and
InitialUnknown carries the attribute (a master that finds none must assume an algebraic loop
through the coupled FMUs), and an initial output lists the inputs exactly when setting the
inputs before initialisation changes it."""

import xml.etree.ElementTree as ET
import zipfile

import pytest
from conftest import fmu_path
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

NAMES = ["DronePlant", "DroneController"]
# Input values away from the start values, for the inputs that drive each FMU's first outputs.
CHANGED_INPUTS = {
    "DronePlant": {"thrust_cmd[1]": 20.0, "disturbance_force_W[1]": 5.0},
    "DroneController": {"p_W[1]": 0.1, "omega_B[3]": 0.2},
}


def structure(name):
    with zipfile.ZipFile(fmu_path(name)) as z:
        return ET.fromstring(z.read("modelDescription.xml")).find("ModelStructure")


def initial_outputs(name, inputs):
    """{output name: value} after initialisation with `inputs` set before it."""
    model = read_model_description(str(fmu_path(name)))
    variables = {v.name: v for v in model.modelVariables}
    fmu = FMU2Slave(
        guid=model.guid,
        unzipDirectory=extract(str(fmu_path(name))),
        modelIdentifier=model.coSimulation.modelIdentifier,
        instanceName=name,
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    for input_name, value in inputs.items():
        fmu.setReal([variables[input_name].valueReference], [value])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    getters = {"Real": fmu.getReal, "Integer": fmu.getInteger, "Boolean": fmu.getBoolean}
    values = {
        v.name: getters[v.type]([v.valueReference])[0]
        for v in model.modelVariables
        if v.causality == "output"
    }
    fmu.terminate()
    fmu.freeInstance()
    return values


@pytest.mark.parametrize("name", NAMES)
def test_every_unknown_states_its_dependencies(name):
    model = structure(name)
    for section in ("Outputs", "InitialUnknowns"):
        for unknown in model.find(section):
            assert unknown.get("dependencies") is not None, (section, unknown.get("index"))


@pytest.mark.parametrize("name", NAMES)
def test_initial_outputs_list_the_inputs_exactly_when_the_inputs_change_them(name):
    model = read_model_description(str(fmu_path(name)))
    inputs = {v for v in model.modelVariables if v.causality == "input"}
    initial = [u for u in model.initialUnknowns if u.variable.causality == "output"]
    listed = {bool(inputs & set(u.dependencies)) for u in initial}
    assert len(listed) == 1, "the initial outputs disagree about the inputs"
    before = initial_outputs(name, {})
    after = initial_outputs(name, CHANGED_INPUTS[name])
    changed = [n for n in before if before[n] != after[n]]
    assert bool(changed) == listed.pop(), changed
