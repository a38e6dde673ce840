"""The shipped systems carry OMSimulator's fixed-step master annotation on the system, and the
SSP schema (FMPy's read_ssd validates against it) and the bundled master still accept them."""

import json
import os
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from fmpy.ssp.ssd import read_ssd

SOURCE = Path(os.environ.get("AEROWRENCH_SOURCE_DIR", Path(__file__).resolve().parents[3]))
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", SOURCE / "build"))
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSC = "{http://ssp-standard.org/SSP1/SystemStructureCommon}"
OMS = "{https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd}"
NAMES = sorted(
    p.name[: -len(".system.json")] for p in (SOURCE / "fmu/systems").glob("*.system.json")
)


@pytest.mark.parametrize("name", NAMES)
def test_the_system_names_the_fixed_step_master_and_its_step(name):
    spec = json.loads((SOURCE / f"fmu/systems/{name}.system.json").read_text())
    system = ET.parse(SOURCE / f"fmu/systems/{name}.ssd").getroot().find(f"{SSD}System")
    annotations = [
        a
        for a in system.find(f"{SSD}Annotations").findall(f"{SSC}Annotation")
        if a.get("type") == "org.openmodelica"
    ]
    assert len(annotations) == 1
    master = annotations[0].find(
        f"{OMS}Annotations/{OMS}SimulationInformation/{OMS}FixedStepMaster"
    )
    assert master is not None
    assert float(master.get("stepSize")) == spec["step"]


@pytest.mark.parametrize("name", NAMES)
def test_the_ssp_schema_accepts_the_system(name):
    read_ssd(str(BUILD / "systems" / f"{name}.ssp"))


@pytest.mark.parametrize("name", NAMES)
def test_the_bundled_master_reads_the_system(name, tmp_path):
    spec = json.loads((SOURCE / f"fmu/systems/{name}.system.json").read_text())
    design = spec["plant"].get("design", "")
    if design.startswith("designs/") and not (SOURCE / "design" / design).is_file():
        pytest.skip(f"{design} is not in design/designs yet, so no FMU packs it")
    proc = subprocess.run(
        [
            str(BUILD / "fmu/master/aerowrench-cosim"),
            str(BUILD / "systems" / f"{name}.ssp"),
            "--stop",
            "0.002",
            "--no-progress",
            "-o",
            str(tmp_path / "run.csv"),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    assert "org.openmodelica" not in proc.stderr
