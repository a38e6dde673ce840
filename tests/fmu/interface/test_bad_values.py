"""Bad values at every input and parameter of both FMUs, taken from the model descriptions so
that a new variable is covered: NaN, +-Inf, +-1e300, values just outside the declared
[min, max], negative values of quantities that cannot be negative, malformed strings and
design paths. Each gives fmi2Error with a logged message naming the variable (a huge value
may instead end the run with a divergence message); nothing crashes, hangs or lets a
non-finite value reach an output. Parameters are set in initialization mode and inputs after
it, as a master does; each case runs on a fresh instance."""

import json
import math
import pathlib
import re
import shutil
from dataclasses import dataclass, field

import pytest
from conftest import DESIGNS, Messages, Unit, default_design
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2String, fmi2ValueReference

FMI2_ERROR = 3
STEPS = 10
H = 0.001
NAMES = ["DronePlant", "DroneController"]
# Quantities that cannot be negative, known here from their names, not from the ranges the
# model descriptions declare.
NON_NEGATIVE = re.compile(
    r"sigma|time_constant|delay|step|seed|stiffness|damping|friction|"
    r"radius|duration|divergence_max|selection|scale|(^|_)k[pdi]_"
)


@dataclass
class Outcome:
    failure: FMICallException = None  # the first call that failed
    non_finite: list = field(default_factory=list)  # outputs that were NaN or Inf


def settable(unit, types=("Real", "Integer")):
    return [
        v
        for v in unit.md.modelVariables
        if v.causality in ("input", "parameter") and v.type in types
    ]


def put(unit, fmu, variable, value):
    if isinstance(value, bytes):  # bytes as they are, not UTF-8 encoded by FMPy
        fmu.fmi2SetString(
            fmu.component,
            (fmi2ValueReference * 1)(variable.valueReference),
            1,
            (fmi2String * 1)(value),
        )
    else:
        integer = variable.type in ("Integer", "Enumeration")
        unit.set(fmu, variable.name, int(value) if integer else value)


def run_with(unit, variable, value, messages):
    """Sets `variable` to `value`, exits initialisation and runs STEPS steps."""
    fmu = unit.slave("bad_value", messages, initialize=False)
    outputs = [v for v in unit.md.modelVariables if v.causality == "output" and v.type == "Real"]
    outcome = Outcome()

    def check_outputs():
        values = fmu.getReal([v.valueReference for v in outputs])
        outcome.non_finite += [v.name for v, y in zip(outputs, values) if not math.isfinite(y)]

    try:
        fmu.enterInitializationMode()
        if variable.causality == "parameter":
            put(unit, fmu, variable, value)
        fmu.exitInitializationMode()
        check_outputs()
        if variable.causality == "input":
            put(unit, fmu, variable, value)
        for k in range(STEPS):
            fmu.doStep(k * H, H)
            check_outputs()
    except FMICallException as e:
        outcome.failure = e
    finally:
        fmu.fmi2FreeInstance(fmu.component)
    return outcome


def problem(unit, variable, value, named, refused=True):
    """What is wrong with the outcome of `variable` = `value`, or "". `named(message)` tells
    whether an error message names the cause; unless `refused`, a clean run passes too."""
    messages = Messages()
    outcome = run_with(unit, variable, value, messages)
    case = f"{unit.md.modelName} {variable.name} = {value!r}"
    if outcome.non_finite:
        return f"{case}: non-finite outputs {outcome.non_finite[:3]}"
    if outcome.failure is None:
        return f"{case}: accepted" if refused else ""
    errors = [m for status, _, m in messages.records if status == FMI2_ERROR]
    if outcome.failure.status != FMI2_ERROR or not any(named(m) for m in errors):
        return f"{case}: {outcome.failure} without a message naming it:\n{messages.text()}"
    return ""


def naming(variable):
    return lambda message: variable.name in message


def assert_no_problems(problems):
    problems = [p for p in problems if p]
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("name", NAMES)
def test_non_finite_and_huge_numbers_are_refused(name, tmp_path):
    unit = Unit(name, tmp_path)
    reals = settable(unit, ("Real",))
    assert len(reals) >= 50
    problems = []
    for v in reals:
        for value in (math.nan, math.inf, -math.inf):
            problems.append(problem(unit, v, value, naming(v)))
        for value in (1e300, -1e300):
            problems.append(problem(unit, v, value, lambda m, v=v: v.name in m or "diverged" in m))
    assert_no_problems(problems)


@pytest.mark.parametrize("name", NAMES)
def test_values_just_outside_the_declared_range_are_refused(name, tmp_path):
    unit = Unit(name, tmp_path)
    problems = []
    for v in settable(unit):
        if v.min is None or v.max is None:
            problems.append(f"{v.name} declares no range [min, max]")
            continue
        low, high = float(v.min), float(v.max)
        outside = (
            [low - 1, high + 1]
            if v.type == "Integer"
            else [math.nextafter(low, -math.inf), math.nextafter(high, math.inf)]
        )
        for value in outside:
            if v.type == "Integer" and not -(2**31) <= value < 2**31:
                continue
            problems.append(problem(unit, v, value, lambda m, v=v: v.name in m and "range" in m))
    assert_no_problems(problems)


@pytest.mark.parametrize(
    "name, expected",
    [
        (
            "DronePlant",
            {
                "physics_step",
                "motor_time_constant",
                "motor_delay",
                "seed",
                "ft_filter_time_constant",
                "noise_attitude_sigma",
                "wall_stiffness",
                "mass_scale",
                "inertia_scale",
            },
        ),
        ("DroneController", {"pose_kp_position[1]", "hybrid_ki_force[3]", "tognon_duration"}),
    ],
)
def test_negative_values_of_non_negative_quantities_are_refused(name, expected, tmp_path):
    unit = Unit(name, tmp_path)
    quantities = [v for v in settable(unit) if NON_NEGATIVE.search(v.name)]
    assert expected <= {v.name for v in quantities}
    assert_no_problems(problem(unit, v, -1, naming(v)) for v in quantities)


@pytest.mark.parametrize("name", NAMES)
def test_extreme_values_inside_the_declared_range_run_or_fail_naming_the_cause(name, tmp_path):
    unit = Unit(name, tmp_path)
    problems = []
    for v in settable(unit):
        # A refusal may name the whole vector (a tool tip inside the wall: tool_offset_B).
        vector = re.sub(r"\[\d+\]$", "", v.name)
        for value in (float(v.min), float(v.max)):
            problems.append(
                problem(
                    unit,
                    v,
                    value,
                    lambda m, vector=vector: vector in m or "diverged" in m,
                    refused=False,
                )
            )
    assert_no_problems(problems)


@pytest.mark.parametrize("name", NAMES)
def test_malformed_design_strings_are_refused(name, tmp_path):
    unit = Unit(name, tmp_path)
    assert [v.name for v in settable(unit, ("String",))] == ["design"]
    design = unit.variables["design"]
    assert_no_problems(
        [
            problem(unit, design, value, naming(design))
            for value in (b"\xff\xfe.json", b"designs/caf\xc3.json")
        ]
    )


@pytest.mark.parametrize(
    "name, enumerations",
    [
        ("DronePlant", {"packaged_design"}),
        ("DroneController", {"packaged_design", "controller", "allocator", "reference"}),
    ],
)
def test_enumeration_values_outside_the_items_are_refused(name, enumerations, tmp_path):
    """Each value beside the items and at the ends of fmi2Integer fails initialisation with a
    message naming the variable and listing its items."""
    unit = Unit(name, tmp_path)
    variables = settable(unit, ("Enumeration",))
    assert {v.name for v in variables} == enumerations
    problems = []
    for v in variables:
        values = sorted(int(i.value) for i in v.declaredType.items)
        listed = ", ".join(f"{i.value} {i.name}" for i in v.declaredType.items)
        for value in (values[0] - 1, values[-1] + 1, -(2**31), 2**31 - 1):
            problems.append(
                problem(
                    unit,
                    v,
                    value,
                    lambda m, v=v, value=value, listed=listed: (
                        f"{v.name}: {value} is not one of its items ({listed})" in m
                    ),
                )
            )
    assert_no_problems(problems)


def rotor_count(unit, design_value, messages):
    fmu = unit.slave("design", messages, parameters={"design": design_value})
    count = fmu.getInteger([unit.vr["rotor_count"]])[0]
    fmu.doStep(0.0, H)
    fmu.fmi2FreeInstance(fmu.component)
    return count


@pytest.mark.parametrize("name", NAMES)
def test_design_paths_with_spaces_and_percent_signs(name, tmp_path):
    unit = Unit(name, tmp_path)
    source = DESIGNS / "tognon_n7_paper.json"  # 7 rotors, the packaged design has 6
    absolute = tmp_path / "my designs %20 100%" / "tognon %41%2F.json"
    relative = "designs with %25 and spaces/n7 %20.json"
    for path in (absolute, pathlib.Path(unit.dir) / "resources" / relative):
        path.parent.mkdir(parents=True)
        shutil.copy(source, path)
    messages = Messages()
    assert rotor_count(unit, str(absolute), messages) == 7, messages.text()
    assert rotor_count(unit, relative, messages) == 7, messages.text()
    packaged = len(json.loads(default_design().read_text())["rotors"])
    assert rotor_count(unit, "", messages) == packaged, messages.text()

    design = unit.variables["design"]
    missing = str(tmp_path / "no such %20 dir" / "design 100%.json")
    assert_no_problems(
        [
            problem(unit, design, missing, lambda m: missing in m and "cannot open" in m),
            problem(unit, design, str(absolute.parent), lambda m: str(absolute.parent) in m),
        ]
    )
