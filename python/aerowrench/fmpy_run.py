"""A shipped system through FMPy's own simulate_ssp (unmodified), with the system's parameter
bindings as FMPy's read_ssd finds them (simulate_ssp does not apply them itself) and the
caller's overrides as its parameter_set."""

import tempfile
import xml.etree.ElementTree as ET
import zipfile

from fmpy import read_model_description
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

from . import locations
from .simulate import frame

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
MASTER_ANNOTATION = "{https://github.com/aerowrench/cosim}Master"


def bindings(ssd):
    """The SSD's parameter bindings as FMPy's read_ssd finds them, {"<component>.<name>": value}:
    the components' ("<component>." + prefix + name), then the system's (prefix + name), which
    take precedence."""
    values = {}
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    values[f"{component.name}.{binding.prefix or ''}{p.name}"] = p.value
    for binding in ssd.system.parameterBindings:
        for parameter_set in binding.parameterValues:
            for p in parameter_set.parameters:
                values[f"{binding.prefix or ''}{p.name}"] = p.value
    return values


def model_variables(ssp, ssd):
    """{component: {variable name: fmpy ScalarVariable}} from each FMU inside the archive."""
    variables = {}
    with zipfile.ZipFile(ssp) as archive, tempfile.TemporaryDirectory() as folder:
        for component in ssd.system.elements:
            fmu = archive.extract(component.source, folder)
            described = read_model_description(fmu, validate=False).modelVariables
            variables[component.name] = {v.name: v for v in described}
    return variables


def experiment(ssp):
    """(stop time, communication step) [s] of the system: its DefaultExperiment's stopTime and
    the step of its aerowrench master annotation."""
    with zipfile.ZipFile(ssp) as archive:
        root = ET.fromstring(archive.read("SystemStructure.ssd"))
    default = root.find(f"{SSD}DefaultExperiment")
    master = default.find(f".//{MASTER_ANNOTATION}")
    return float(default.get("stopTime")), float(master.get("stepSize"))


def unit(variable):
    """The variable's unit, else its declared type's (None: none)."""
    declared = variable.declaredType
    return variable.unit or (declared.unit if declared is not None else None)


def parameter_value(variable, value, key):
    """`value` as FMPy's simulate_ssp sets `variable`: Real a float, Integer an int, Boolean
    1.0/0.0 (it sets value != 0), Enumeration the item's value (an item name is looked up in
    the FMU's declared type)."""
    if variable.type == "Real":
        return float(value)
    if variable.type == "Integer":
        return int(value)
    if variable.type == "Boolean":
        return 1.0 if value in (True, 1, "true", "1") else 0.0
    if variable.type == "Enumeration":
        if isinstance(value, str) and not value.lstrip("-").isdigit():
            items = {item.name: int(item.value) for item in variable.declaredType.items}
            if value not in items:
                raise ValueError(f"{key}: no item '{value}' (items: {', '.join(items)})")
            return items[value]
        return int(value)
    raise ValueError(f"{key}: FMPy's simulate_ssp cannot set a {variable.type} variable")


def run_fmpy(system, set=None, stop=None, step=None):
    """Runs `system` (a shipped name or an .ssp path) in FMPy's simulate_ssp and returns a
    DataFrame as aerowrench.run does: indexed by time [s] (FMPy labels the outputs after the
    step [t_i, t_i+1] with t_i, so its row i is the master's row i+1), one column per connected
    output (FMPy records the inputs too; they are left out), df.attrs["units"] from the FMUs'
    modelDescription.

    set: {"component.variable": value} applied over the system's bindings (Enumeration values
        by item name or value). stop, step: [s], default the system's.
    FMPy starts every input at 0: the run equals aerowrench.run(system, algorithm="jacobi",
    initial_inputs="zero") within 1e-9. Raises FileNotFoundError for an unknown system and
    ValueError naming a `set` key whose component, variable or item does not exist.
    """
    ssp = locations.system_file(system)
    if ssp.suffix != ".ssp":
        raise ValueError(f"system '{system}': FMPy's simulate_ssp runs .ssp archives")
    ssd = read_ssd(str(ssp))
    variables = model_variables(ssp, ssd)
    values = bindings(ssd)
    for key, value in (set or {}).items():
        component, _, name = key.partition(".")
        if component not in variables:
            raise ValueError(f"{key}: {ssp.name} has no component '{component}'")
        if name not in variables[component]:
            raise ValueError(f"{key}: component '{component}' has no variable '{name}'")
        values[key] = parameter_value(variables[component][name], value, key)
    default_stop, default_step = experiment(ssp)
    parameters = ParameterSet(parameters=[Parameter(name=n, value=v) for n, v in values.items()])
    result = simulate_ssp(
        str(ssp),
        stop_time=default_stop if stop is None else stop,
        step_size=default_step if step is None else step,
        parameter_set=parameters,
    )
    described = {f"{c}.{n}": v for c, vs in variables.items() for n, v in vs.items()}
    outputs = [n for n in result.dtype.names[1:] if described[n].causality == "output"]
    columns = {name: result[name].astype(float) for name in ["time", *outputs]}
    return frame(columns, {name: unit(v) for name, v in described.items()})
