"""Bad input never crashes the host: non-finite inputs, bad designs, illegal call order and
resource URIs (FMU contract, ARCHITECTURE.md)."""

import ctypes
import json
import math
import shutil
import urllib.parse

import pytest
from conftest import Messages, Unit, default_design, make_callbacks
from conftest import design as reference_design
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CoSimulation

FMI2_ERROR = 3


def expect_error(call, messages, *fragments):
    messages.records.clear()
    with pytest.raises(FMICallException) as info:
        call()
    assert info.value.status == FMI2_ERROR
    text = messages.text()
    for fragment in fragments:
        assert fragment in text, text
    return text


@pytest.mark.parametrize("name", ["DronePlant", "DroneController"])
def test_non_finite_input_is_refused_naming_the_variable(name, tmp_path):
    unit = Unit(name, tmp_path)
    messages = Messages()
    fmu = unit.slave("bad_input", messages)
    inputs = [v for v in unit.md.modelVariables if v.causality == "input" and v.type == "Real"]
    assert len(inputs) >= 18
    for v in inputs:
        for value in (math.nan, math.inf, -math.inf):
            expect_error(
                lambda: fmu.setReal([v.valueReference], [value]),
                messages,
                f"'{v.name}'",
                "not finite",
            )
            fmu.reset()  # the instance went to the error state; reset brings it back
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.001)  # still usable


def write_design_copy(directory, mutate):
    design = reference_design("tognon_n7_paper.json")
    mutate(design)
    path = directory / "design.json"
    path.write_text(json.dumps(design))
    return path


def thirteen_rotors(design):
    design["rotors"] = (design["rotors"] * 2)[:13]
    design["hover_thrust"] = (design["hover_thrust"] * 2)[:13]


@pytest.mark.parametrize("name", ["DronePlant", "DroneController"])
@pytest.mark.parametrize(
    "case, expected",
    [
        ("unreadable", "not valid JSON"),
        ("negative_mass", "mass"),
        ("thirteen_rotors", "13"),
    ],
)
def test_invalid_packaged_design_fails_instantiation_with_reason(name, case, expected, tmp_path):
    unit = Unit(name, tmp_path)
    broken = tmp_path / "broken"
    shutil.copytree(unit.dir, broken)
    target = broken / "resources" / "design.json"
    if case == "unreadable":
        target.write_text("{ this is not json")
    elif case == "negative_mass":
        shutil.copy(write_design_copy(tmp_path, lambda d: d.update(mass=-1.0)), target)
    else:
        shutil.copy(write_design_copy(tmp_path, thirteen_rotors), target)
    messages = Messages()
    fmu = FMU2Slave(
        guid=unit.md.guid, unzipDirectory=str(broken), modelIdentifier=name, instanceName="broken"
    )
    callbacks = make_callbacks(messages)
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate(callbacks=callbacks)
    assert str(target) in messages.text() and expected in messages.text(), messages.text()
    fmu.freeLibrary()


@pytest.mark.parametrize("name", ["DronePlant", "DroneController"])
def test_invalid_design_parameter_fails_initialisation_with_reason(name, tmp_path):
    unit = Unit(name, tmp_path)
    messages = Messages()
    missing = str(tmp_path / "no such design.json")
    fmu = unit.slave("missing", messages, parameters={"design": missing}, initialize=False)
    fmu.enterInitializationMode()  # the model is built when its outputs are first needed
    expect_error(fmu.exitInitializationMode, messages, missing, "cannot open")
    fmu.reset()
    too_many = str(write_design_copy(tmp_path, thirteen_rotors))
    unit.set(fmu, "design", too_many)
    fmu.enterInitializationMode()
    output = next(v for v in unit.md.modelVariables if v.causality == "output" and v.type == "Real")
    expect_error(lambda: fmu.getReal([output.valueReference]), messages, too_many, "13 rotors")


@pytest.mark.parametrize(
    "name, parameters, expected",
    [
        (
            "DronePlant",
            {"disturbance_start": 10.0, "disturbance_end": 2.0},
            "disturbance_end must not be before",
        ),
        ("DronePlant", {"motor_time_constant": -0.01}, "motor_time_constant"),
        ("DronePlant", {"physics_step": 0.0}, "physics_step"),
        ("DronePlant", {"seed": -1}, "seed"),
        (
            "DronePlant",
            {"wall_enabled": True, "tool_enabled": True, "wall_distance": 0.5},
            "tool_offset_B: the tool tip starts inside the wall",
        ),
        (
            "DronePlant",
            {"divergence_max_speed": 0.0},
            "divergence_max_speed = 0 must be finite and positive",
        ),
        (
            "DroneController",
            {"reference": "park_kim_contact", "contact_ramp_end": 4.0},
            "contact_ramp_end = 4.000000 s must be after the ramp start 5.000000 s",
        ),
        (
            "DroneController",
            {"reference": "tognon_trajectory", "tognon_duration": 0.0},
            "tognon_duration must be > 0",
        ),
    ],
)
def test_invalid_parameter_fails_initialisation_naming_it(name, parameters, expected, tmp_path):
    """The FMU's names, never the library's (wall.distance_m, reference.tognon.duration_s)."""
    unit = Unit(name, tmp_path)
    messages = Messages()
    fmu = unit.slave("bad", messages, parameters=parameters, initialize=False)
    fmu.enterInitializationMode()
    text = expect_error(fmu.exitInitializationMode, messages, expected)
    assert "limits." not in text and "reference." not in text and "_gains." not in text, text


@pytest.mark.parametrize("name", ["DronePlant", "DroneController"])
def test_illegal_call_order_returns_error(name, tmp_path):
    unit = Unit(name, tmp_path)
    messages = Messages()
    fmu = unit.slave("order", messages, initialize=False)
    output = next(v for v in unit.md.modelVariables if v.causality == "output" and v.type == "Real")
    parameter = next(
        v for v in unit.md.modelVariables if v.causality == "parameter" and v.type == "Real"
    )
    expect_error(lambda: fmu.doStep(0.0, 0.001), messages, "fmi2DoStep", "instantiated")
    fmu.reset()
    expect_error(fmu.exitInitializationMode, messages, "fmi2ExitInitializationMode")
    fmu.reset()
    expect_error(lambda: fmu.getReal([output.valueReference]), messages, "instantiated")
    fmu.reset()
    expect_error(
        lambda: fmu.setReal([output.valueReference], [1.0]), messages, f"'{output.name}'", "output"
    )
    fmu.reset()
    expect_error(lambda: fmu.setReal([99999], [1.0]), messages, "99999")
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    expect_error(
        lambda: fmu.setReal([parameter.valueReference], [1.0]),
        messages,
        f"'{parameter.name}'",
        "stepComplete",
    )
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    expect_error(lambda: fmu.doStep(0.5, 0.001), messages, "currentCommunicationPoint")
    # After an error only reset/free (and getters) are allowed.
    expect_error(lambda: fmu.doStep(0.0, 0.001), messages, "state error")
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.001)
    fmu.terminate()
    expect_error(lambda: fmu.doStep(0.001, 0.001), messages, "terminated")


def resource_uris(resources):
    path = str(resources)
    quoted = urllib.parse.quote(path)
    return {
        "fmpy": resources.as_uri(),
        "trailing slash": resources.as_uri() + "/",
        "file:/": "file:" + quoted,
        "file:/ with slash": "file:" + quoted + "/",
        "localhost": "file://localhost" + quoted,
        "unencoded space": "file://" + path + "/",
    }


@pytest.mark.parametrize("name", ["DronePlant", "DroneController"])
def test_resource_uri_variants(name, tmp_path):
    unit = Unit(name, tmp_path)
    spaced = tmp_path / "dir with space"
    shutil.copytree(unit.dir, spaced)
    resources = spaced / "resources"
    fmu = FMU2Slave(
        guid=unit.md.guid, unzipDirectory=str(spaced), modelIdentifier=name, instanceName="uri"
    )
    messages = Messages()
    callbacks = make_callbacks(messages)

    def instantiate(uri):
        return fmu.fmi2Instantiate(
            b"uri",
            fmi2CoSimulation,
            unit.md.guid.encode(),
            uri.encode(),
            ctypes.byref(callbacks),
            0,
            0,
        )

    for label, uri in resource_uris(resources).items():
        component = instantiate(uri)
        assert component, f"{label}: {uri}: {messages.text()}"
        fmu.component = component
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.doStep(0.0, 0.001)
        fmu.fmi2FreeInstance(component)
    for uri, reason in [
        ("http://example.org/resources", "file: scheme"),
        ("file://otherhost" + urllib.parse.quote(str(resources)), "not local"),
        ("relative/resources", "file: scheme"),
        ("file:relative/resources", "absolute"),
        (resources.as_uri() + "%2", "percent-encoding"),
        ((tmp_path / "nowhere").as_uri(), "does not exist"),
    ]:
        messages.records.clear()
        assert not instantiate(uri), uri
        assert reason in messages.text(), (uri, messages.text())
    fmu.freeLibrary()


@pytest.mark.parametrize("name", ["DronePlant", "DroneController"])
def test_events_are_logged_only_when_logging_is_on(name, tmp_path):
    unit = Unit(name, tmp_path)
    for logging_on in (False, True):
        messages = Messages()
        fmu = FMU2Slave(
            guid=unit.md.guid,
            unzipDirectory=unit.dir,
            modelIdentifier=name,
            instanceName=f"log{logging_on}",
        )
        callbacks = make_callbacks(messages)
        fmu.instantiate(callbacks=callbacks, loggingOn=logging_on)
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        events = [m for s, c, m in messages.records if c == "logEvents"]
        if logging_on:
            assert any("instantiated" in m for m in events), messages.text()
            design = json.loads(default_design().read_text())
            summary = (
                f"design '{unit.dir}/resources/design.json' ({design['name']}, "
                f"{len(design['rotors'])} rotors)"
            )
            assert any(m.startswith(summary) for m in events), messages.text()
        else:
            assert events == []
        fmu.terminate()
        fmu.freeInstance()
