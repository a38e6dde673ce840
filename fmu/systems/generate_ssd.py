#!/usr/bin/env python3
"""Writes an SSP 1.0 system structure (SSD) for DronePlant + DroneController from a system spec.

The spec (fmu/systems/<name>.system.json) holds the experiment and the parameter values of each
component; the connections are derived: every controller input is fed by the plant output of the
same name and every plant input by the controller output of the same name, as declared in
modelDescription/*.xml. The spec's optional "unconnected" lists inputs to leave out, as
"component.name" ("controller.rotor_health" is every rotor_health[i]): such an input keeps its
start value. The checked-in <name>.ssd files are this script's output (a test checks).
An Enumeration (named by its item in the spec) is bound as the ssv:Integer of the item's value,
and a Boolean only where it differs from the FMU's start value, which must then be true: FMPy's
simulate_ssp sets an Enumeration with int() and takes every Boolean binding, "false" too, as
true. The system carries OMSimulator's fixed-step master annotation (org.openmodelica, the spec's step)
beside the aerowrench one, so that OMSimulator runs the system with the same step.

  generate_ssd.py SPEC.json MODEL_DIR OUT.ssd
"""

import json
import sys
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

COMPONENTS = [("controller", "DroneController"), ("plant", "DronePlant")]  # Gauss-Seidel order
OMS_NAMESPACE = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"


TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration")


class Variable:
    """A variable of a modelDescription.xml: causality, type, start text and, for an
    Enumeration, {item name: value}."""

    def __init__(self, element, enumerations):
        typed = next(c for c in element if c.tag in TYPES)
        self.name = element.get("name")
        self.causality = element.get("causality")
        self.kind = typed.tag
        self.start = typed.get("start")
        self.items = enumerations.get(typed.get("declaredType"), {})

    def value_text(self, value):
        """The spec's value as the FMU's start attribute would write it."""
        if self.kind == "Boolean":
            return "true" if value else "false"
        if self.kind == "Enumeration":
            if value not in self.items:
                raise SystemExit(
                    f"generate_ssd: '{value}' is not an item of {self.name} ({', '.join(self.items)})"
                )
            return str(self.items[value])
        if self.kind == "String":
            return value
        return repr(value)

    def is_bound(self, value):
        """A Boolean is bound only where it differs from its start value."""
        return self.kind != "Boolean" or self.value_text(value) != self.start

    def value_element(self, value):
        text = self.value_text(value)
        if self.kind == "Boolean" and not value:
            raise SystemExit(
                f"generate_ssd: {self.name} = false differs from its start; FMPy's simulate_ssp "
                "would set it true"
            )
        if self.kind == "Enumeration":
            return f"<ssv:Integer value={quoteattr(text)}/></ssv:Parameter><!-- {value} -->"
        return f"<ssv:{self.kind} value={quoteattr(text)}/></ssv:Parameter>"


def variables(model_xml):
    root = ET.parse(model_xml).getroot()
    enumerations = {
        t.get("name"): {i.get("name"): int(i.get("value")) for i in t.iter("Item")}
        for t in root.iter("SimpleType")
    }
    return {v.get("name"): Variable(v, enumerations) for v in root.iter("ScalarVariable")}


def expand(params, names):
    """{'tool_offset_B': [0.6, 0, 0]} -> {'tool_offset_B[1]': 0.6, ...}."""
    flat = {}
    for key, value in params.items():
        if isinstance(value, list):
            for i, v in enumerate(value, 1):
                flat[f"{key}[{i}]"] = v
        else:
            flat[key] = value
    for key in flat:
        if key not in names:
            raise SystemExit(f"generate_ssd: '{key}' is not a variable of the component")
    return flat


def unconnected_inputs(spec, models):
    """{(component, input name)} the spec's "unconnected" leaves out; each entry must name a
    connectable input (its base name covers every index)."""
    out = set()
    for entry in spec.get("unconnected", []):
        comp, _, name = entry.partition(".")
        matches = {
            (comp, v)
            for v, variable in models.get(comp, {}).items()
            if variable.causality == "input" and (v == name or v.partition("[")[0] == name)
        }
        if not matches:
            raise SystemExit(f"generate_ssd: unconnected '{entry}' names no input of a component")
        out |= matches
    return out


def generate(spec, model_dir):
    models = {comp: variables(Path(model_dir) / f"{ident}.xml") for comp, ident in COMPONENTS}
    other = {"controller": "plant", "plant": "controller"}
    cut = unconnected_inputs(spec, models)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f"<!-- {spec['description']} Generated by fmu/systems/generate_ssd.py from {spec['name']}.system.json. -->",
        f'<ssd:SystemStructureDescription version="1.0" name="{spec["name"]}"',
        '    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"',
        '    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"',
        '    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"',
        f'    xmlns:oms="{OMS_NAMESPACE}">',
        f'  <ssd:System name="{spec["name"]}">',
        "    <ssd:Elements>",
    ]
    connections = []
    for comp, ident in COMPONENTS:
        names = models[comp]
        lines.append(f'      <ssd:Component name="{comp}" source="resources/{ident}.fmu">')
        lines.append("        <ssd:Connectors>")
        for name, variable in names.items():
            causality, kind = variable.causality, variable.kind
            peer = models[other[comp]].get(name)
            if (comp, name) in cut:
                continue
            if causality == "input" and peer is not None and peer.causality == "output":
                lines.append(
                    f'          <ssd:Connector name="{name}" kind="input"><ssc:{kind}/></ssd:Connector>'
                )
                connections.append((other[comp], name, comp, name))
            elif (
                causality == "output"
                and peer is not None
                and peer.causality == "input"
                and (other[comp], name) not in cut
            ):
                lines.append(
                    f'          <ssd:Connector name="{name}" kind="output"><ssc:{kind}/></ssd:Connector>'
                )
        lines.append("        </ssd:Connectors>")
        params = {
            k: v for k, v in expand(spec.get(comp, {}), names).items() if names[k].is_bound(v)
        }
        if params:
            lines += [
                "        <ssd:ParameterBindings>",
                "          <ssd:ParameterBinding>",
                "            <ssd:ParameterValues>",
                f'              <ssv:ParameterSet version="1.0" name="{comp}">',
                "                <ssv:Parameters>",
            ]
            for key, value in params.items():
                lines.append(
                    f'                  <ssv:Parameter name="{key}">{names[key].value_element(value)}'
                )
            lines += [
                "                </ssv:Parameters>",
                "              </ssv:ParameterSet>",
                "            </ssd:ParameterValues>",
                "          </ssd:ParameterBinding>",
                "        </ssd:ParameterBindings>",
            ]
        lines.append("      </ssd:Component>")
    lines += ["    </ssd:Elements>", "    <ssd:Connections>"]
    for a, ac, b, bc in sorted(connections):
        lines.append(
            f'      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" endConnector="{bc}"/>'
        )
    lines += [
        "    </ssd:Connections>",
        "    <ssd:Annotations>",
        '      <ssc:Annotation type="org.openmodelica">',
        "        <oms:Annotations>",
        "          <oms:SimulationInformation>",
        f'            <oms:FixedStepMaster description="oms-ma" stepSize="{spec["step"]!r}"/>',
        "          </oms:SimulationInformation>",
        "        </oms:Annotations>",
        "      </ssc:Annotation>",
        "    </ssd:Annotations>",
        "  </ssd:System>",
        f'  <ssd:DefaultExperiment startTime="0" stopTime="{spec["stop"]!r}">',
        "    <ssd:Annotations>",
        '      <ssc:Annotation type="org.aerowrench.cosim">',
        f'        <aw:Master xmlns:aw="https://github.com/aerowrench/cosim" stepSize="{spec["step"]!r}" algorithm="{spec["algorithm"]}"/>',
        "      </ssc:Annotation>",
        "    </ssd:Annotations>",
        "  </ssd:DefaultExperiment>",
        "</ssd:SystemStructureDescription>",
    ]
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    spec = json.loads(Path(sys.argv[1]).read_text())
    Path(sys.argv[3]).write_text(generate(spec, sys.argv[2]))


if __name__ == "__main__":
    main()
