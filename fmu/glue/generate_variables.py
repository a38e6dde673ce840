#!/usr/bin/env python3
"""Generates the C++ value-reference table of one FMU from its modelDescription.xml.

usage: generate_variables.py MODEL_DESCRIPTION.xml OUTPUT.hpp

The XML is the single source of truth. Besides generating, this script fails (exit 1, a
message naming the variable) when the XML breaks a rule of the FMU contract: every variable
has a description, every Real a unit, parameters and inputs a start value, names are unique
structured names (identifier or identifier[k], k = 1..N without gaps), value references are
unique, a declared range [min, max] (Real, Integer) holds the start value, an Enumeration names
a <TypeDefinitions> SimpleType whose items have unique names and values and its start is one
of them, and there is no <ModelStructure> (generate_model_description.py writes it into the
packed FMU's copy).

An Enumeration is an Integer to the FMU (fmi2Get/SetInteger, FMI 2.0 Sec. 2.2.3); its items
are written as vr::items::<variable>, the table an adapter maps names and values with.

The enumerators it writes (VarType::Real, Causality::Output, Initial::Exact, ...) are the
FMI vocabulary of fmu/fmi2/include/aerowrench/fmi2/variable.hpp: the XML word with its first
letter capitalised, so that a word the standard does not define fails to compile.
"""

import re
import sys
import xml.etree.ElementTree as ET

TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration")
NAME = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)(?:\[([1-9][0-9]*)\])?$")


def enumerator(word):
    """The C++ enumerator of an XML attribute value: Initial::None when absent."""
    return "None" if word is None else word[0].upper() + word[1:]


def default_initial(causality, variability, has_start):
    """FMI 2.0 Sec. 2.2.7, as fmi2::default_initial in fmu/fmi2 (the master reads it so)."""
    if causality == "parameter":
        return "exact"
    if causality == "calculatedParameter":
        return "calculated"
    if causality in ("output", "local"):
        return "exact" if variability == "constant" or has_start else "calculated"
    return None


def fail(message):
    sys.exit(f"generate_variables.py: {message}")


def c_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def c_number(type_name, text):
    if text is None:
        return "0.0"
    if type_name == "Boolean":
        return "1.0" if text in ("true", "1") else "0.0"
    return repr(float(text))


def fmu_type(type_name):
    """The glue's type of a variable: an Enumeration is accessed as an Integer."""
    return "Integer" if type_name == "Enumeration" else type_name


def c_bound(text, sign):
    return f"{sign}kUnbounded" if text is None else repr(float(text))


def check_range(v, source):
    """The declared [min, max] (Real and Integer only) must hold the start value."""
    low, high = v["min"], v["max"]
    if low is None and high is None:
        return
    if v["type"] not in ("Real", "Integer"):
        fail(f"{source}: {v['type']} variable '{v['name']}' cannot declare min/max")
    low = float("-inf") if low is None else float(low)
    high = float("inf") if high is None else float(high)
    if not low <= high:
        fail(f"{source}: variable '{v['name']}' has min {low} > max {high}")
    if v["start"] is not None and not low <= float(v["start"]) <= high:
        fail(f"{source}: start {v['start']} of '{v['name']}' is outside [{low}, {high}]")


def integer(text, what, source):
    """An Enumeration's integer attribute; a missing or non-integer one fails naming `what`."""
    try:
        return int(text)
    except (TypeError, ValueError):
        fail(f"{source}: the {what} is '{text}', not an integer")


def read_enumerations(root, source):
    """{declared type name: [(item value, item name)]} of the TypeDefinitions' Enumerations."""
    types = {}
    definitions = root.find("TypeDefinitions")
    for simple in [] if definitions is None else definitions.findall("SimpleType"):
        enumeration = simple.find("Enumeration")
        if enumeration is None:
            continue
        name = simple.get("name")
        items = [
            (
                integer(
                    i.get("value"), f"item '{i.get('name')}' of Enumeration type '{name}'", source
                ),
                i.get("name") or "",
            )
            for i in enumeration.findall("Item")
        ]
        if not items:
            fail(f"{source}: Enumeration type '{name}' has no items")
        if len({v for v, _ in items}) != len(items) or len({n for _, n in items}) != len(items):
            fail(f"{source}: Enumeration type '{name}' repeats an item name or value")
        if any(NAME.match(n) is None or "[" in n for _, n in items):
            fail(f"{source}: Enumeration type '{name}' has an item that is not an identifier")
        types[name] = items
    return types


def check_enumeration(v, types, source):
    """An Enumeration's declared type exists and its start is one of the type's items."""
    items = types.get(v["declared_type"])
    if items is None:
        fail(
            f"{source}: Enumeration '{v['name']}' declares the unknown type '{v['declared_type']}'"
        )
    start = None if v["start"] is None else integer(v["start"], f"start of '{v['name']}'", source)
    if start is not None and start not in [value for value, _ in items]:
        fail(f"{source}: start {v['start']} of '{v['name']}' is not an item of its type")
    v["items"] = items


def read_variables(root, source):
    types = read_enumerations(root, source)
    variables = []
    for index, sv in enumerate(root.find("ModelVariables").findall("ScalarVariable"), 1):
        name = sv.get("name")
        kinds = [child for child in sv if child.tag in TYPES]
        if len(kinds) != 1:
            fail(f"{source}: variable '{name}' needs exactly one type element")
        kind = kinds[0]
        causality = sv.get("causality", "local")
        variability = sv.get("variability", "continuous")
        v = dict(
            index=index,
            name=name,
            vr=int(sv.get("valueReference")),
            type=kind.tag,
            causality=causality,
            variability=variability,
            initial=sv.get("initial"),
            start=kind.get("start"),
            unit=kind.get("unit"),
            declared_type=kind.get("declaredType"),
            min=kind.get("min"),
            max=kind.get("max"),
            description=sv.get("description"),
        )
        if not v["description"]:
            fail(f"{source}: variable '{name}' has no description")
        if v["type"] == "Real" and not v["unit"]:
            fail(f"{source}: Real variable '{name}' has no unit")
        if causality in ("parameter", "input") and v["start"] is None:
            fail(f"{source}: {causality} '{name}' has no start value")
        check_range(v, source)
        if v["type"] == "Enumeration":
            check_enumeration(v, types, source)
        if causality == "parameter" and v["initial"] not in (None, "exact"):
            fail(f"{source}: parameter '{name}' must have initial='exact'")
        if v["initial"] is None:
            v["initial"] = default_initial(causality, variability, v["start"] is not None)
        variables.append(v)
    return variables


def check_names(variables, source):
    seen_names, seen_vrs, arrays = set(), set(), {}
    for v in variables:
        m = NAME.match(v["name"] or "")
        if not m:
            fail(f"{source}: '{v['name']}' is not a structured name (identifier or identifier[k])")
        if v["name"] in seen_names:
            fail(f"{source}: duplicate variable name '{v['name']}'")
        if v["vr"] in seen_vrs:
            fail(f"{source}: duplicate valueReference {v['vr']} ('{v['name']}')")
        seen_names.add(v["name"])
        seen_vrs.add(v["vr"])
        base, k = m.group(1), m.group(2)
        v["base"], v["k"] = base, None if k is None else int(k)
        arrays.setdefault(base, []).append(v)
    for base, members in arrays.items():
        ks = [v["k"] for v in members]
        if None in ks and len(ks) > 1:
            fail(f"{source}: '{base}' is used both as a scalar and as an array")
        if None not in ks and sorted(ks) != list(range(1, len(ks) + 1)):
            fail(f"{source}: array '{base}' must have elements [1..{len(ks)}] without gaps")
        if len({v["type"] for v in members}) != 1:
            fail(f"{source}: array '{base}' mixes types")
    return arrays


def read_model(xml_path):
    """The checked description: (root, model identifier, variables in XML order, arrays)."""
    root = ET.parse(xml_path).getroot()
    source = xml_path
    if root.get("variableNamingConvention") != "structured":
        fail(f"{source}: variableNamingConvention must be 'structured'")
    cs = root.find("CoSimulation")
    if cs is None:
        fail(f"{source}: no <CoSimulation> element")
    if root.find("ModelStructure") is not None:
        fail(f"{source}: <ModelStructure> is generated from the variables; remove it")
    variables = read_variables(root, source)
    arrays = check_names(variables, source)
    return root, cs.get("modelIdentifier"), variables, arrays


def generate(xml_path, out_path):
    root, model_id, variables, arrays = read_model(xml_path)
    guid = root.get("guid")

    by_vr = sorted(variables, key=lambda v: v["vr"])
    vr_count = by_vr[-1]["vr"] + 1
    index_of_vr = [-1] * vr_count
    for i, v in enumerate(by_vr):
        index_of_vr[v["vr"]] = i

    lines = [
        f"// Generated from {xml_path.split('/')[-1]} by fmu/glue/generate_variables.py. Do not edit.",
        "#pragma once",
        "",
        '#include "aerowrench/fmu/variable_table.hpp"',
        "",
        f"namespace aerowrench::fmu::{model_id} {{",
        "",
        "// Value references by variable name; arrays are 0-based views of name[1..N].",
        "namespace vr {",
    ]
    for base, members in arrays.items():
        if members[0]["k"] is None:
            lines.append(f"inline constexpr fmi2ValueReference {base} = {members[0]['vr']};")
        else:
            refs = ", ".join(str(v["vr"]) for v in sorted(members, key=lambda v: v["k"]))
            lines.append(
                f"inline constexpr fmi2ValueReference {base}[{len(members)}] = {{{refs}}};"
            )
    enumerations = [v for v in variables if v["type"] == "Enumeration"]
    if enumerations:
        lines.append("// The items of the Enumerations: {value, name}.")
        lines.append("namespace items {")
        for v in enumerations:
            entries = ", ".join(f"{{{value}, {c_string(n)}}}" for value, n in v["items"])
            lines.append(f"inline constexpr EnumerationItem {v['base']}[] = {{{entries}}};")
        lines.append("}  // namespace items")
    lines += ["}  // namespace vr", "", "inline constexpr VariableInfo kVariables[] = {"]
    for v in by_vr:
        start_string = c_string(v["start"] or "") if v["type"] == "String" else '""'
        number = "0.0" if v["type"] == "String" else c_number(v["type"], v["start"])
        lines.append(
            f"    {{{c_string(v['name'])}, {v['vr']}, VarType::{fmu_type(v['type'])}, "
            f"Causality::{enumerator(v['causality'])}, "
            f"Variability::{enumerator(v['variability'])}, "
            f"Initial::{enumerator(v['initial'])}, {number}, {start_string}, "
            f"{c_bound(v['min'], '-')}, {c_bound(v['max'], '')}}},"
        )
    lines += ["};", "", "inline constexpr int kIndexOfVr[] = {"]
    for i in range(0, vr_count, 16):
        lines.append("    " + ", ".join(str(x) for x in index_of_vr[i : i + 16]) + ",")
    lines += [
        "};",
        "",
        "inline constexpr ModelInfo kModelInfo = {",
        f"    {c_string(model_id)}, {c_string(guid)}, kVariables, {len(by_vr)}, kIndexOfVr, {vr_count}}};",
        "",
        f"}}  // namespace aerowrench::fmu::{model_id}",
        "",
    ]
    write_if_changed(out_path, "\n".join(lines))


def write_if_changed(path, text):
    """Writes `text` unless the file holds it already (the build then rebuilds nothing)."""
    try:
        with open(path) as f:
            if f.read() == text:
                return
    except OSError:
        pass
    with open(path, "w") as f:
        f.write(text)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    generate(sys.argv[1], sys.argv[2])
