"""Shared helpers of the FMU interface tests: locate the built .fmu files, load instances
through FMPy's FMU2Slave with a logger that records every message, and couple two FMUs."""

import os
import pathlib
import sys

import pytest
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

BUILD_DIR = pathlib.Path(os.environ.get("AEROWRENCH_BUILD_DIR", "/work/main/build"))
SOURCE_DIR = pathlib.Path(__file__).resolve().parents[3]
sys.path.insert(0, str(SOURCE_DIR / "tests" / "support"))
from reference_designs import DESIGNS, default_design, design  # noqa: E402, F401


def fmu_path(name):
    path = BUILD_DIR / "fmu" / f"{name}.fmu"
    if not path.exists():
        pytest.fail(
            f"{path} is missing: build the {name}_fmu target (AEROWRENCH_BUILD_DIR={BUILD_DIR})"
        )
    return path


class Messages:
    """The log messages of the instances created with make_callbacks()."""

    def __init__(self):
        self.records = []

    def text(self):
        return "\n".join(f"[{s}] {c}: {m}" for s, c, m in self.records)


def make_callbacks(messages):
    def log(env, instance, status, category, message):
        # The message is a printf format without arguments: the FMUs write '%' as "%%".
        text = message.decode().replace("%%", "%")
        messages.records.append((status, category.decode(), text))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    return callbacks


class Unit:
    """One extracted FMU with its model description and name -> value reference map."""

    def __init__(self, name, tmp_path, unzip_dir=None):
        path = fmu_path(name)
        self.md = read_model_description(str(path))
        self.dir = unzip_dir or extract(str(path), unzipdir=str(tmp_path / f"{name}_unzipped"))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.variables = {v.name: v for v in self.md.modelVariables}

    def slave(self, instance_name, messages=None, parameters=None, initialize=True):
        fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        messages = messages if messages is not None else Messages()
        fmu._test_callbacks = make_callbacks(messages)  # keep the ctypes objects alive
        fmu.instantiate(callbacks=fmu._test_callbacks)
        fmu.setupExperiment(startTime=0.0)
        for name, value in (parameters or {}).items():
            self.set(fmu, name, value)
        if initialize:
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
        return fmu

    def set(self, fmu, name, value):
        """Sets a variable; an Enumeration by its item's name or its value."""
        variable = self.variables[name]
        if variable.type == "Enumeration" and isinstance(value, str):
            value = self.item_value(name, value)
        setter = {
            "Real": fmu.setReal,
            "Integer": fmu.setInteger,
            "Enumeration": fmu.setInteger,
            "Boolean": fmu.setBoolean,
            "String": fmu.setString,
        }[variable.type]
        setter([self.vr[name]], [value])

    def item_value(self, name, item):
        """The value of the item `item` of the Enumeration `name` (its declared type's)."""
        items = {i.name: int(i.value) for i in self.variables[name].declaredType.items}
        return items[item]

    def refs(self, *names):
        return [self.vr[n] for n in names]

    def array(self, base, n):
        return [self.vr[f"{base}[{k}]"] for k in range(1, n + 1)]


class CoSimulation:
    """A fixed-step master: plant outputs -> controller inputs (matched by name: the sensors
    and the design fingerprint), controller thrust_cmd -> plant; both step from the same
    communication point (Jacobi)."""

    def __init__(self, plant_unit, plant, controller_unit, controller):
        self.plant, self.controller = plant, controller

        def connected(kind):
            return [
                v.name
                for v in controller_unit.md.modelVariables
                if v.causality == "input"
                and v.type == kind
                and v.name in plant_unit.vr
                and plant_unit.variables[v.name].causality == "output"
            ]

        names, integers = connected("Real"), connected("Integer")
        self.connected = names + integers
        self.sensor_out = plant_unit.refs(*names)
        self.sensor_in = controller_unit.refs(*names)
        self.integer_out = plant_unit.refs(*integers)
        self.integer_in = controller_unit.refs(*integers)
        self.cmd_out = controller_unit.array("thrust_cmd", 12)
        self.cmd_in = plant_unit.array("thrust_cmd", 12)
        self.t = 0.0

    def step(self, h):
        self.controller.setReal(self.sensor_in, self.plant.getReal(self.sensor_out))
        self.controller.setInteger(self.integer_in, self.plant.getInteger(self.integer_out))
        self.plant.setReal(self.cmd_in, self.controller.getReal(self.cmd_out))
        self.plant.doStep(self.t, h)
        self.controller.doStep(self.t, h)
        self.t += h


@pytest.fixture
def plant_unit(tmp_path):
    return Unit("DronePlant", tmp_path)


@pytest.fixture
def controller_unit(tmp_path):
    return Unit("DroneController", tmp_path)
