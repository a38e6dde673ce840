"""The repository's reference designs (design/designs/*.json), for every Python test; the C++
tests use reference_designs.hpp beside this file."""

import json
from pathlib import Path

SOURCE_DIR = Path(__file__).resolve().parents[2]
DESIGNS = SOURCE_DIR / "design" / "designs"


def default_design():
    """The design both FMUs pack as resources/design.json (fmu/drone/CMakeLists.txt)."""
    return DESIGNS / "park_kim_optimised.json"


def design(name):
    """The parsed design file `name` (e.g. "tognon_n7_paper.json")."""
    return json.loads((DESIGNS / name).read_text())
