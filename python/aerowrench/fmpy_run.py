"""A system run through FMPy's FMI 2.0 layer (fmpy.fmi2.FMU2Slave) as FMPy's simulate_ssp steps
it: every input starts at 0, every component steps from t_k, then every connection carries the
new outputs (Jacobi). Besides simulate_ssp it applies the system's parameter bindings (which
simulate_ssp leaves to its caller), String parameters (a design file), connection delays and
.ssd files."""

import math
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from fmpy import extract
from fmpy.ssp.ssd import find_components, get_connections, read_ssd

from . import locations
from .fmpy_components import FmuLog, Instance, converted
from .simulate import SimulationError, frame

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


def experiment(ssd_text):
    """(stop time, communication step) [s] of the system: its DefaultExperiment's stopTime and
    the step of its aerowrench master annotation."""
    default = ET.fromstring(ssd_text).find(f"{SSD}DefaultExperiment")
    master = default.find(f".//{MASTER_ANNOTATION}")
    return float(default.get("stopTime")), float(master.get("stepSize"))


def packed(path, folder):
    """`path` as an .ssp archive FMPy can read: an .ssp itself; an .ssd packed into
    <folder>/system.ssp with every file a `source` attribute names (relative to the .ssd)."""
    if path.suffix == ".ssp":
        return path
    archive = Path(folder) / "system.ssp"
    with zipfile.ZipFile(archive, "w") as ssp:
        ssp.write(path, "SystemStructure.ssd")
        for element in ET.parse(path).iter():
            source = element.get("source")
            if source is None:
                continue
            if not (path.parent / source).is_file():
                raise FileNotFoundError(f"{path}: the source '{source}' is not a file beside it")
            ssp.write(path.parent / source, source)
    return archive


def unit(variable):
    """The variable's unit, else its declared type's (None: none)."""
    declared = variable.declaredType
    return variable.unit or (declared.unit if declared is not None else None)


def settings(instances, ssd, design, overrides):
    """{component: {variable: converted value}}: the system's bindings, then `design` (absolute)
    on every component with a String parameter `design`, then `overrides`. ValueError names a key
    whose component, variable or value does not exist."""
    values = {name: {} for name in instances}
    for key, value in bindings(ssd).items():
        component, _, name = key.partition(".")
        values[component][name] = converted(instances[component].variables[name], value, key)
    if design is not None:
        path = Path(design).resolve()
        if not path.is_file():
            raise FileNotFoundError(f"design '{design}': no such file ({path})")
        for name, instance in instances.items():
            v = instance.variables.get("design")
            if v is not None and v.type == "String" and v.causality == "parameter":
                values[name]["design"] = str(path)
    for key, value in (overrides or {}).items():
        component, _, name = key.partition(".")
        if component not in instances:
            raise ValueError(f"{key}: the system has no component '{component}'")
        if name not in instances[component].variables:
            raise ValueError(f"{key}: component '{component}' has no variable '{name}'")
        values[component][name] = converted(instances[component].variables[name], value, key)
    return values


def delay_steps(delays, links, step, steps):
    """{(component, input): steps} of `delays` {"component.input": seconds}, each rounded to the
    nearest multiple of the step as aerowrench-cosim does. ValueError names an input that no
    connection feeds, a negative or non-finite delay, or one longer than the run."""
    out = {}
    for key, seconds in (delays or {}).items():
        component, _, name = key.partition(".")
        if (component, name) not in links:
            raise ValueError(f"delay {key}: no connection of the system ends at that input")
        seconds = float(seconds)
        if not math.isfinite(seconds) or seconds < 0.0:
            raise ValueError(f"delay {key}: {seconds} s must be finite and >= 0")
        if seconds / step > steps + 0.5:
            raise ValueError(f"delay {key}: {seconds} s is longer than the run")
        out[(component, name)] = round(seconds / step)
    return out


def call(instance, system, what, function, *arguments):
    """function(*arguments), an FMPy error as SimulationError naming the system, the component,
    the call and the FMU's messages."""
    try:
        return function(*arguments)
    except Exception as e:
        instance.failed = True
        messages = "; ".join(instance.messages[-3:])
        raise SimulationError(
            f"{system}: {instance.name}: {what}: {e}" + (f" ({messages})" if messages else "")
        ) from None


def run_fmpy(system, design=None, set=None, delays=None, stop=None, step=None):
    """Runs `system` through FMPy (a shipped name, or an .ssp or .ssd path) and returns a
    DataFrame as aerowrench.run does: indexed by time [s] from t_0 (the outputs after
    initialisation) to the stop time, one column per output connector of the SSD's components
    (the outputs simulate_ssp records), df.attrs["units"] from the FMUs' modelDescription.

    design: a design JSON file for every component with a String parameter `design`.
    set: {"component.variable": value} over the system's bindings (Enumeration values by item
        name or value, Booleans, Strings).
    delays: {"component.input": seconds} delays of the connections into those inputs, rounded
        to the step; before t_0 + delay such an input is 0, as every input is over the first step.
    stop, step: [s], default the system's.

    It equals aerowrench.run(system, ..., algorithm="jacobi", initial_inputs="zero") within
    1e-9, row by row, and FMPy's own simulate_ssp on the same .ssp one row later (simulate_ssp
    labels the outputs after [t_k, t_k+1] with t_k). Raises FileNotFoundError for an unknown
    system or design, ValueError naming a bad `set` or `delays` key, SimulationError naming the
    component, the FMI call and the FMU's messages when an FMU fails.
    """
    path = locations.system_file(system)
    with tempfile.TemporaryDirectory(prefix="aerowrench-fmpy-") as folder:
        try:
            ssp = packed(path, folder)
            ssd = read_ssd(str(ssp))
            with zipfile.ZipFile(ssp) as archive:
                default_stop, default_step = experiment(archive.read("SystemStructure.ssd"))
        except (zipfile.BadZipFile, KeyError, ET.ParseError, SyntaxError, AttributeError) as e:
            raise ValueError(f"{path}: not an SSP system FMPy can read ({e})") from None
        stop = default_stop if stop is None else float(stop)
        step = default_step if step is None else float(step)
        if not (math.isfinite(step) and step > 0.0 and math.isfinite(stop) and stop > 0.0):
            raise ValueError(f"{system}: stop {stop} s and step {step} s must be finite and > 0")
        unzipped = Path(extract(str(ssp), str(Path(folder) / "system")))
        log = FmuLog()
        components = find_components(ssd.system)
        instances = {c.name: Instance(c.name, unzipped / c.source, log) for c in components}
        try:
            return simulate(system, instances, ssd, design, set, delays, stop, step)
        finally:
            for instance in instances.values():
                instance.free()


def simulate(system, instances, ssd, design, overrides, delays, stop, step):
    """The stepping of run_fmpy on `instances` (not yet instantiated)."""
    links = {
        (end.parent.name, end.name): (start.parent.name, start.name)
        for start, end in get_connections(ssd.system)
    }
    steps = round(stop / step)
    lag = delay_steps(delays, links, step, steps)
    values = settings(instances, ssd, design, overrides)
    for name, instance in instances.items():
        call(instance, system, "fmi2Instantiate", instance.instantiate)
        call(instance, system, "fmi2SetupExperiment", instance.fmu.setupExperiment, None, 0.0)
        for variable, value in values[name].items():
            call(instance, system, f"setting {variable}", instance.set, variable, value)
        call(instance, system, "fmi2EnterInitializationMode", instance.fmu.enterInitializationMode)
        call(instance, system, "fmi2ExitInitializationMode", instance.fmu.exitInitializationMode)
    outputs = [
        (c.name, connector.name)
        for c in find_components(ssd.system)
        for connector in c.connectors
        if connector.kind == "output"
    ]
    history = {o: [0.0] for o in outputs}  # y(t_0) as the inputs see it: 0
    rows = [[0.0] + [instances[c].get(n) for c, n in outputs]]
    for k in range(steps):
        t = k * step
        for name, instance in instances.items():
            for (component, variable), source in links.items():
                if component != name:
                    continue
                value = history[source][max(k - lag.get((component, variable), 0), 0)]
                v = converted(instance.variables[variable], value, f"{name}.{variable}")
                call(instance, system, f"setting {variable}", instance.set, variable, v)
            call(instance, system, f"fmi2DoStep at t = {t} s", instance.fmu.doStep, t, step)
        row = [(k + 1) * step]
        for c, n in outputs:
            history[(c, n)].append(instances[c].get(n))
            row.append(history[(c, n)][-1])
        rows.append(row)
    names = ["time"] + [f"{c}.{n}" for c, n in outputs]
    columns = {name: [row[i] for row in rows] for i, name in enumerate(names)}
    units = {f"{c}.{n}": unit(instances[c].variables[n]) for c, n in outputs}
    return frame(columns, units)
