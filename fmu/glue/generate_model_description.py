#!/usr/bin/env python3
"""Writes the modelDescription.xml packed into an FMU from its source in modelDescription/.

usage: generate_model_description.py SOURCE.xml OUTPUT.xml

The source holds what a person decides (the variables and their attributes); this script adds
what follows from them: a comment with the 1-based index before every ScalarVariable (the
numbers <Unknown index> refers to) and <ModelStructure>. The source is checked by
generate_variables.py's rules first.

<ModelStructure> (FMI 2.0 Sec. 2.2.8): <Outputs> lists every output; <InitialUnknowns> the
outputs with initial approx or calculated and the calculated parameters. The glue computes
outputs only in fmi2DoStep and while initialising, so no output depends directly on an input
within a step (dependencies=""); an initial unknown may depend on every known (no attribute).
"""

import re
import sys

from generate_variables import read_model, write_if_changed

SCALAR = re.compile(r"^([ \t]*)<ScalarVariable\b", re.MULTILINE)


def model_structure(variables, indent):
    outputs = [v["index"] for v in variables if v["causality"] == "output"]
    initial = [
        v["index"]
        for v in variables
        if (v["causality"] == "output" and v["initial"] in ("approx", "calculated"))
        or v["causality"] == "calculatedParameter"
    ]
    lines = [f"{indent}<ModelStructure>"]
    if outputs:
        lines.append(f"{indent}  <Outputs>")
        lines += [f'{indent}    <Unknown index="{i}" dependencies=""/>' for i in outputs]
        lines.append(f"{indent}  </Outputs>")
    if initial:
        lines.append(f"{indent}  <InitialUnknowns>")
        lines += [f'{indent}    <Unknown index="{i}"/>' for i in initial]
        lines.append(f"{indent}  </InitialUnknowns>")
    lines.append(f"{indent}</ModelStructure>")
    return "\n".join(lines) + "\n"


def complete(source_path):
    """The packed text: the source with index comments and <ModelStructure>."""
    _, _, variables, _ = read_model(source_path)
    with open(source_path) as f:
        text = f.read()
    if "<!--" in text[text.find("<ModelVariables") :]:
        sys.exit(
            f"generate_model_description.py: {source_path}: comments inside "
            "<ModelVariables> are generated; remove them"
        )
    counter = iter(range(1, len(variables) + 1))
    text, count = SCALAR.subn(lambda m: f"{m.group(1)}<!-- {next(counter)} -->\n{m.group(0)}", text)
    if count != len(variables):
        sys.exit(
            f"generate_model_description.py: {source_path}: {count} '<ScalarVariable' "
            f"openings at line starts, {len(variables)} variables"
        )
    end = text.rindex("</fmiModelDescription>")
    indent = re.search(r"^([ \t]*)</ModelVariables>", text, re.MULTILINE).group(1)
    return text[:end] + model_structure(variables, indent) + text[end:]


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    write_if_changed(sys.argv[2], complete(sys.argv[1]))
