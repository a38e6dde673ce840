#!/usr/bin/env python3
"""Writes the modelDescription.xml packed into an FMU from its source in modelDescription/.

usage: generate_model_description.py SOURCE.xml OUTPUT.xml [GENERATED_AT]
           [--initial-outputs-read-inputs]

The source holds what a person decides (the variables and their attributes); this script adds
what follows from them: a comment with the 1-based index before every ScalarVariable (the
numbers <Unknown index> refers to), <ModelStructure>, and generationDateAndTime when
GENERATED_AT (seconds since 1970, UTC: the build passes SOURCE_DATE_EPOCH or the time of the
sources' last commit, so that builds are reproducible) is given. The source is checked by
generate_variables.py's rules first.

<ModelStructure> (FMI 2.0 Sec. 2.2.8): <Outputs> lists every output; <InitialUnknowns> the
outputs with initial approx or calculated and the calculated parameters. The glue computes
outputs only in fmi2DoStep and while initialising, so no output depends directly on an input
within a step (dependencies=""). While initialising, the adapter computes its initial unknowns
from the parameters and, with --initial-outputs-read-inputs (an adapter whose first outputs
are computed from its inputs), its outputs also from every input; a calculated parameter
depends on the parameters only. Every Unknown carries its dependencies: without the attribute
a master must assume that an output depends on every input, and the coupled FMUs form an
algebraic loop at initialisation.
"""

import argparse
import datetime
import re
import sys

from generate_variables import read_model, write_if_changed

SCALAR = re.compile(r"^([ \t]*)<ScalarVariable\b", re.MULTILINE)


def indices(variables, *causalities):
    """The indices of the variables of the given causalities, in ascending order."""
    return " ".join(str(v["index"]) for v in variables if v["causality"] in causalities)


def initial_unknowns(variables, outputs_read_inputs):
    """[(index, dependencies)] of the initial unknowns (module docstring)."""
    parameters = indices(variables, "parameter")
    outputs_from = indices(variables, "parameter", "input") if outputs_read_inputs else parameters
    unknowns = []
    for v in variables:
        if v["causality"] == "output" and v["initial"] in ("approx", "calculated"):
            unknowns.append((v["index"], outputs_from))
        elif v["causality"] == "calculatedParameter":
            unknowns.append((v["index"], parameters))
    return unknowns


def model_structure(variables, indent, outputs_read_inputs):
    outputs = [v["index"] for v in variables if v["causality"] == "output"]
    initial = initial_unknowns(variables, outputs_read_inputs)
    lines = [f"{indent}<ModelStructure>"]
    if outputs:
        lines.append(f"{indent}  <Outputs>")
        lines += [f'{indent}    <Unknown index="{i}" dependencies=""/>' for i in outputs]
        lines.append(f"{indent}  </Outputs>")
    if initial:
        lines.append(f"{indent}  <InitialUnknowns>")
        lines += [f'{indent}    <Unknown index="{i}" dependencies="{d}"/>' for i, d in initial]
        lines.append(f"{indent}  </InitialUnknowns>")
    lines.append(f"{indent}</ModelStructure>")
    return "\n".join(lines) + "\n"


def generation_time(epoch_text, source_path):
    """The xs:dateTime (UTC) of an epoch given in whole seconds."""
    if not re.fullmatch(r"[0-9]{1,11}", epoch_text):
        sys.exit(
            f"generate_model_description.py: {source_path}: the generation time "
            f"'{epoch_text}' is not a whole number of seconds since 1970"
        )
    moment = datetime.datetime.fromtimestamp(int(epoch_text), tz=datetime.timezone.utc)
    return moment.strftime("%Y-%m-%dT%H:%M:%SZ")


def with_generation_time(text, stamp, source_path):
    """The root element's attributes followed by generationDateAndTime."""
    root = re.search(r"<fmiModelDescription\b[^>]*?(\s*/?>)", text)
    if root is None:
        sys.exit(f"generate_model_description.py: {source_path}: no <fmiModelDescription> element")
    if "generationDateAndTime" in root.group(0):
        sys.exit(
            f"generate_model_description.py: {source_path}: generationDateAndTime is "
            "generated; remove it"
        )
    at = root.start(1)
    return text[:at] + f'\n  generationDateAndTime="{stamp}"' + text[at:]


def complete(source_path, generated_at=None, outputs_read_inputs=False):
    """The packed text: the source with index comments, <ModelStructure> and, given an epoch,
    generationDateAndTime."""
    _, _, variables, _ = read_model(source_path)
    with open(source_path) as f:
        text = f.read()
    if generated_at is not None:
        text = with_generation_time(text, generation_time(generated_at, source_path), source_path)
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
    return text[:end] + model_structure(variables, indent, outputs_read_inputs) + text[end:]


def main():
    parser = argparse.ArgumentParser(usage=__doc__)
    parser.add_argument("source")
    parser.add_argument("output")
    parser.add_argument("generated_at", nargs="?")
    parser.add_argument("--initial-outputs-read-inputs", action="store_true")
    args = parser.parse_args()
    text = complete(args.source, args.generated_at, args.initial_outputs_read_inputs)
    write_if_changed(args.output, text)


if __name__ == "__main__":
    main()
