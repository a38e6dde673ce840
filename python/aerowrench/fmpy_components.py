"""The components of an SSP system as FMPy FMI 2.0 co-simulation instances (fmpy.fmi2.FMU2Slave):
their variables, values set with FMPy's conversions, and the FMUs' log messages kept for the
errors."""

from ctypes import byref
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi1 import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

STATUS = ["ok", "warning", "discard", "error", "fatal", "pending"]


def model_variables(fmu_path):
    """{variable name: fmpy ScalarVariable} of the FMU at `fmu_path`."""
    described = read_model_description(str(fmu_path), validate=False).modelVariables
    return {v.name: v for v in described}


def converted(variable, value, key):
    """`value` as FMPy sets `variable` (simulate_ssp's conversions): Real a float, Integer and
    Enumeration an int (an Enumeration item name is looked up in the FMU's declared type),
    Boolean value != 0 ("true"/"false" read as such), String its text."""
    if variable.type == "Real":
        return float(value)
    if variable.type == "Integer":
        return int(value)
    if variable.type == "Boolean":
        if isinstance(value, str):
            return value.strip().lower() in ("true", "1")
        return value != 0
    if variable.type == "Enumeration":
        if isinstance(value, str) and not value.lstrip("-").isdigit():
            items = {item.name: int(item.value) for item in variable.declaredType.items}
            if value not in items:
                raise ValueError(f"{key}: no item '{value}' (items: {', '.join(items)})")
            return items[value]
        return int(value)
    if variable.type == "String":
        return str(value)
    raise ValueError(f"{key}: FMPy cannot set a {variable.type} variable")


class FmuLog:
    """The FMUs' warnings and errors by instance name, from one set of FMI callbacks for every
    instance (FMPy's logger proxy, which formats the messages, holds one logger at a time)."""

    def __init__(self):
        self.messages = {}
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self.log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))

    def log(self, environment, instance, status, category, message):
        if status >= 1:
            text = f"{STATUS[status]}: {message.decode('utf-8', 'replace')}"
            self.messages.setdefault(instance.decode("utf-8", "replace"), []).append(text)


class Instance:
    """One component: its FMU extracted beside `fmu_path` into its own folder (two components
    of one FMU load two copies of its library), logging into `log` (an FmuLog). `failed` once an
    FMI call of it failed: then it is only freed (FMI 2.0 allows no fmi2Terminate in error)."""

    def __init__(self, name, fmu_path, log):
        self.name = name
        self.log = log
        self.variables = model_variables(fmu_path)
        description = read_model_description(str(fmu_path), validate=False)
        self.fmu = FMU2Slave(
            guid=description.guid,
            unzipDirectory=extract(str(fmu_path), str(Path(fmu_path).parent / f"{name}.unzipped")),
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.instantiated = False
        self.failed = False

    @property
    def messages(self):
        """This instance's warnings and errors so far."""
        return self.log.messages.get(self.name, [])

    def instantiate(self):
        self.fmu.instantiate(callbacks=self.log.callbacks)
        self.instantiated = True

    def set(self, name, value):
        """Sets the variable `name` to an already converted() value."""
        vr = [self.variables[name].valueReference]
        kind = self.variables[name].type
        if kind == "Real":
            self.fmu.setReal(vr, [value])
        elif kind in ("Integer", "Enumeration"):
            self.fmu.setInteger(vr, [value])
        elif kind == "Boolean":
            self.fmu.setBoolean(vr, [value])
        else:
            self.fmu.setString(vr, [value])

    def get(self, name):
        """The value of the Real, Integer, Enumeration or Boolean variable `name` as a float."""
        vr = [self.variables[name].valueReference]
        kind = self.variables[name].type
        if kind == "Real":
            return self.fmu.getReal(vr)[0]
        if kind in ("Integer", "Enumeration"):
            return float(self.fmu.getInteger(vr)[0])
        return 1.0 if self.fmu.getBoolean(vr)[0] else 0.0

    def free(self):
        """Terminates (unless it failed) and frees the instance, if it was instantiated."""
        if not self.instantiated:
            return
        self.instantiated = False
        if not self.failed:
            self.fmu.terminate()
        self.fmu.freeInstance()
