#!/usr/bin/env python3
"""Writes an FMU's documentation/index.html from its modelDescription.xml.

usage: generate_documentation.py MODEL_DESCRIPTION.xml OUTPUT.html [NOTES.html]

NOTES.html: an HTML fragment about this FMU (its resources, its parameters), placed before the
generic part.
"""

import html
import sys
import xml.etree.ElementTree as ET

TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration")


def main(xml_path, out_path, notes_path=None):
    root = ET.parse(xml_path).getroot()
    name = root.get("modelName")
    e = html.escape
    items = {
        t.get("name"): [(i.get("value"), i.get("name")) for i in t.iter("Item")]
        for t in root.iter("SimpleType")
    }
    rows = []
    for sv in root.find("ModelVariables").findall("ScalarVariable"):
        kind = next(child for child in sv if child.tag in TYPES)
        type_text, start, description = kind.tag, kind.get("start"), sv.get("description")
        if kind.tag == "Enumeration":
            listed = items[kind.get("declaredType")]
            type_text = f"Enumeration {kind.get('declaredType')}"
            start = f"{start} ({dict(listed)[start]})"
            description += "; items: " + ", ".join(f"{v} {n}" for v, n in listed)
        rows.append(
            "<tr>"
            + "".join(
                f"<td>{e(x or '')}</td>"
                for x in (
                    sv.get("name"),
                    sv.get("valueReference"),
                    sv.get("causality", "local"),
                    sv.get("variability", "continuous"),
                    type_text,
                    kind.get("unit"),
                    start,
                    kind.get("min"),
                    kind.get("max"),
                    description,
                )
            )
            + "</tr>"
        )
    notes = ""
    if notes_path:
        with open(notes_path) as f:
            notes = f.read()
    experiment = root.find("DefaultExperiment")
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{e(name)}</title></head>
<body>
<h1>{e(name)}</h1>
<p>{e(root.get("description", ""))}</p>
{notes}<p>FMI 2.0 co-simulation, binaries/linux64. A value outside its [min, max] is refused
with fmi2Error: an input by fmi2SetXXX, a parameter when the FMU initialises.</p>
<p>Default experiment: {e(experiment.get("startTime"))} s to {e(experiment.get("stopTime"))} s,
step {e(experiment.get("stepSize"))} s.</p>
<table border="1">
<tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>
{chr(10).join(rows)}
</table>
</body></html>
"""
    with open(out_path, "w") as f:
        f.write(page)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
