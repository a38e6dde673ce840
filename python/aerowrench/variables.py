"""Every variable of a system's components as the bundled master lists them
(`aerowrench-cosim SYSTEM --list`: name, causality, type, unit, start, description, read from the
FMUs' modelDescription.xml without running anything)."""

import re
import subprocess

import pandas as pd

from . import locations

COLUMNS = ["variable", "causality", "type", "unit", "start", "description"]


def parse_listing(text):
    """The master's --list text (a header line, then columns aligned with spaces) as a DataFrame
    indexed by variable ("<component>.<name>"); "-" (no unit, no start) becomes None."""
    lines = text.splitlines()
    if not lines or lines[0].split() != COLUMNS:
        raise ValueError(f"not the master's --list output: {lines[:1]}")
    starts = [m.start() for m in re.finditer(r"\S+", lines[0])]
    bounds = list(zip(starts, starts[1:] + [None]))
    rows = [[line[a:b].strip() for a, b in bounds] for line in lines[1:] if line.strip()]
    table = pd.DataFrame(rows, columns=COLUMNS).set_index("variable")
    return table.replace({"unit": {"-": None}, "start": {"-": None}})


def list_variables(system, cosim=None):
    """Every variable of `system` (a shipped name or an .ssp/.ssd path): a DataFrame indexed by
    "<component>.<name>" with columns causality, type, unit, start, description (the
    modelDescription's start, not the system's bindings). `cosim`: the master (default
    locations.default_master())."""
    command = [cosim or locations.default_master(), str(locations.system_file(system)), "--list"]
    proc = subprocess.run(command, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(command)}: exit {proc.returncode}: {proc.stderr.strip()}")
    return parse_listing(proc.stdout)
