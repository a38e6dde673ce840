"""The aerowrench .ssp systems in FMPy (0.3.32), two ways, for scripts/bench and the tests.

simulate(): fmpy.ssp.simulation.simulate_ssp (always Jacobi) with the SSD's parameter bindings
passed as its parameter_set, which it needs because it ignores the bindings. The shipped
systems run in the unpatched simulate_ssp (tests/fmu/systems/test_fmpy_simulate_ssp.py); two
things it cannot do are bridged here by wrapping its module functions for the duration of the
call, so that overrides may name a design file and the run equals the master's default one:
- it cannot set String parameters (the `design` path): set_value gains String (fmi2SetString)
  and reads Boolean literals ("true"/"false"; it took any string as true);
- it starts every input at 0.0 (the master's --initial-inputs zero): each connected input
  starts at its source's initial output instead, as the master does by default.
With these, its outputs equal `aerowrench-cosim --algorithm jacobi` shifted by one row (it
labels the outputs after the step [t_i, t_i+1] with t_i).

gauss_seidel_loop(): a plain Python loop over fmpy's FMU2Slave in the master's Gauss-Seidel
order (SSD component order), exchanging only the connected (Real and Integer) values and
recording nothing.
"""

import contextlib
import os
import tempfile

import fmpy.ssp.simulation as fmpy_ssp
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

from aerowrench import fmpy_run


def bindings(ssp):
    """{"<component>.<variable>": text} from the SSD's parameter bindings (system level wins)."""
    return fmpy_run.bindings(read_ssd(ssp))


def _boolean(value):
    if isinstance(value, str):
        if value not in ("true", "false", "1", "0"):
            raise ValueError(f"'{value}' is not a Boolean")
        return value in ("true", "1")
    return bool(value)


def _set(fmu, variable, value):
    """Sets one start value or parameter of an FMU2Slave from its SSD text or a number."""
    vr = [variable.valueReference]
    if variable.type == "Real":
        fmu.setReal(vr, [float(value)])
    elif variable.type in ("Integer", "Enumeration"):
        fmu.setInteger(vr, [int(value)])
    elif variable.type == "Boolean":
        fmu.setBoolean(vr, [_boolean(value)])
    elif variable.type == "String":
        fmu.setString(vr, [str(value)])
    else:
        raise ValueError(f"{variable.name}: unsupported type {variable.type}")


@contextlib.contextmanager
def _bridged_simulate_ssp():
    original = fmpy_ssp.set_value, fmpy_ssp.get_connections, fmpy_ssp.instantiate_fmu
    state = {"connections": [], "ready": []}

    def set_value(component, name, value):
        _set(component.fmu, component.variables[name], value)

    def get_connections(system, connectors=None):
        state["connections"] = original[1](system, connectors)
        state["ready"] = []
        return state["connections"]

    def instantiate_fmu(component, *args, **kwargs):
        original[2](component, *args, **kwargs)
        state["ready"].append(component)
        for source, target in state["connections"]:
            if source.parent in state["ready"]:
                target.value = fmpy_ssp.get_value(source.parent, source.name)

    fmpy_ssp.set_value, fmpy_ssp.get_connections, fmpy_ssp.instantiate_fmu = (
        set_value,
        get_connections,
        instantiate_fmu,
    )
    try:
        yield
    finally:
        fmpy_ssp.set_value, fmpy_ssp.get_connections, fmpy_ssp.instantiate_fmu = original


def simulate(ssp, stop_time, step_size, overrides=None):
    """simulate_ssp on `ssp` with its bindings, then `overrides` ({"<component>.<variable>":
    value}, which win); a numpy record array (see the module docstring)."""
    values = {**bindings(ssp), **(overrides or {})}
    parameters = ParameterSet(parameters=[Parameter(name=n, value=v) for n, v in values.items()])
    with _bridged_simulate_ssp():
        return fmpy_ssp.simulate_ssp(
            str(ssp), stop_time=stop_time, step_size=step_size, parameter_set=parameters
        )


ACCESSORS = {"Real": ("getReal", "setReal"), "Integer": ("getInteger", "setInteger")}


class _Component:
    def __init__(self, name, fmu_file, folder):
        self.name = name
        self.model = read_model_description(fmu_file, validate=False)
        self.variables = {v.name: v for v in self.model.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.model.guid,
            unzipDirectory=extract(fmu_file, unzipdir=folder),
            modelIdentifier=self.model.coSimulation.modelIdentifier,
            instanceName=name,
        )

    def vr(self, name):
        return self.variables[name].valueReference


def gauss_seidel_loop(ssp, stop_time, step_size):
    """Runs `ssp` from 0 to stop_time in a Python loop (module docstring); returns
    {"<component>.<output>": final value} of the connected outputs."""
    ssd = read_ssd(str(ssp))
    values = bindings(ssp)
    with tempfile.TemporaryDirectory(prefix="aerowrench-fmpy-") as tmp:
        extract(str(ssp), unzipdir=os.path.join(tmp, "ssp"))
        components = [
            _Component(e.name, os.path.join(tmp, "ssp", e.source), os.path.join(tmp, e.name))
            for e in ssd.system.elements
        ]
        index = {c.name: i for i, c in enumerate(components)}
        # Per target component: the connected {(source component, type): (source vrs, target
        # vrs)}, Real and Integer.
        links = {c.name: {} for c in components}
        for k in ssd.system.connections:
            source, target = components[index[k.startElement]], components[index[k.endElement]]
            kind = source.variables[k.startConnector].type
            if kind not in ACCESSORS:
                raise ValueError(f"{k.startElement}.{k.startConnector}: a {kind} connection")
            group = links[target.name].setdefault((source.name, kind), ([], []))
            group[0].append(source.vr(k.startConnector))
            group[1].append(target.vr(k.endConnector))

        def send(target):
            for (source_name, kind), (source_vrs, target_vrs) in links[target.name].items():
                get, set_ = ACCESSORS[kind]
                source = components[index[source_name]]
                getattr(target.fmu, set_)(target_vrs, getattr(source.fmu, get)(source_vrs))

        for c in components:
            c.fmu.instantiate()
            c.fmu.setupExperiment(startTime=0.0)
            for name, value in values.items():
                prefix, _, variable = name.partition(".")
                if prefix == c.name:
                    _set(c.fmu, c.variables[variable], value)
        for c in components:
            c.fmu.enterInitializationMode()
        for c in components:
            send(c)
        for c in components:
            c.fmu.exitInitializationMode()
        steps = round(stop_time / step_size)
        for k in range(steps):
            t = k * step_size
            for c in components:
                send(c)
                c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step_size)
        final = {}
        for target in components:
            for (source_name, kind), (source_vrs, _) in links[target.name].items():
                source = components[index[source_name]]
                names = {v.valueReference: v.name for v in source.model.modelVariables}
                values = getattr(source.fmu, ACCESSORS[kind][0])(source_vrs)
                for vr, value in zip(source_vrs, values):
                    final[f"{source.name}.{names[vr]}"] = value
        for c in components:
            c.fmu.terminate()
            c.fmu.freeInstance()
        return final
