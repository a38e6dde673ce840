"""The .fmu archives: FMPy validation, contents, the modelDescription copy, exported symbols
and the NEEDED entries of every shared object (only base-system libraries or bundled ones)."""

import datetime
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import pytest
from conftest import DESIGNS, SOURCE_DIR, default_design, fmu_path
from fmpy.validation import validate_fmu

sys.path.insert(0, str(SOURCE_DIR / "fmu" / "glue"))
from generate_model_description import complete  # noqa: E402

NAMES = ["DronePlant", "DroneController"]
# The FMUs whose first outputs are computed from their inputs (aerowrench_add_fmu's
# INITIAL_OUTPUTS_READ_INPUTS).
INITIAL_OUTPUTS_READ_INPUTS = {"DronePlant": False, "DroneController": True}
BASE_LIBRARIES = {
    "libc.so.6",
    "libm.so.6",
    "libstdc++.so.6",
    "libgcc_s.so.1",
    "libdl.so.2",
    "libpthread.so.0",
    "librt.so.1",
    "ld-linux-x86-64.so.2",
}


def generation_epoch(stamp):
    """The epoch of a packed generationDateAndTime: one of the sources' commit times (or
    SOURCE_DATE_EPOCH), None for sources outside git."""
    commits = subprocess.run(
        ["git", "-C", str(SOURCE_DIR), "log", "--format=%ct"], capture_output=True, text=True
    )
    if stamp is None:
        assert commits.returncode != 0 and "SOURCE_DATE_EPOCH" not in os.environ
        return None
    moment = datetime.datetime.strptime(stamp, "%Y-%m-%dT%H:%M:%SZ")
    epoch = str(int(moment.replace(tzinfo=datetime.timezone.utc).timestamp()))
    assert epoch == os.environ.get("SOURCE_DATE_EPOCH", epoch)
    assert "SOURCE_DATE_EPOCH" in os.environ or epoch in commits.stdout.split()
    return epoch


def dynamic_section(path):
    out = subprocess.run(
        ["readelf", "-d", str(path)], check=True, capture_output=True, text=True
    ).stdout
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[(.+?)\]", out)
    rpath = re.findall(r"\(RPATH\)\s+Library rpath: \[(.+?)\]", out)
    runpath = re.findall(r"\(RUNPATH\)", out)
    return needed, rpath, runpath


@pytest.mark.parametrize("name", NAMES)
def test_fmpy_validate_reports_no_problem(name):
    assert validate_fmu(str(fmu_path(name))) == []


@pytest.mark.parametrize("name", NAMES)
def test_archive_layout_and_resources(name):
    with zipfile.ZipFile(fmu_path(name)) as z:
        names = set(z.namelist())
        assert {
            "modelDescription.xml",
            f"binaries/linux64/{name}.so",
            "resources/design.json",
            "documentation/index.html",
        } <= names
        packaged = z.read("modelDescription.xml").decode()
        # The source plus what follows from it (index comments, <ModelStructure>, the time).
        epoch = generation_epoch(ET.fromstring(packaged).get("generationDateAndTime"))
        source = SOURCE_DIR / "modelDescription" / f"{name}.xml"
        assert packaged == complete(source, epoch, INITIAL_OUTPUTS_READ_INPUTS[name])
        assert json.loads(z.read("resources/design.json")) == json.loads(
            default_design().read_text()
        )
        for design in DESIGNS.glob("*.json"):
            assert f"resources/designs/{design.name}" in names


@pytest.mark.parametrize("name", NAMES)
def test_model_description_declares_the_contract(name):
    root = ET.parse(SOURCE_DIR / "modelDescription" / f"{name}.xml").getroot()
    assert root.get("variableNamingConvention") == "structured"
    cs = root.find("CoSimulation")
    assert cs.get("modelIdentifier") == name
    assert cs.get("canHandleVariableCommunicationStepSize") == "true"
    assert cs.get("canGetAndSetFMUstate") == "true"
    assert cs.get("canSerializeFMUstate") == "true"
    assert cs.get("canBeInstantiatedOnlyOncePerProcess") == "false"
    assert root.get("license").startswith("Apache-2.0")
    assert "Apache License" in (SOURCE_DIR / "LICENSE").read_text()
    assert root.get("copyright").startswith("Copyright ")
    experiment = root.find("DefaultExperiment")
    assert (
        float(experiment.get("startTime")),
        float(experiment.get("stopTime")),
        float(experiment.get("stepSize")),
    ) == (0.0, 25.0, 0.001)
    for sv in root.find("ModelVariables"):
        assert sv.get("description"), sv.get("name")
        real = sv.find("Real")
        if real is not None:
            assert real.get("unit"), sv.get("name")
        if sv.get("causality") in ("parameter", "input"):
            assert next(iter(sv)).get("start") is not None, sv.get("name")


def test_shared_names_match_for_connection_by_name():
    plant = ET.parse(SOURCE_DIR / "modelDescription" / "DronePlant.xml").getroot()
    ctrl = ET.parse(SOURCE_DIR / "modelDescription" / "DroneController.xml").getroot()
    causality = lambda root: {
        sv.get("name"): sv.get("causality") for sv in root.find("ModelVariables")
    }
    p, c = causality(plant), causality(ctrl)
    for base, n in [
        ("p_W", 3),
        ("v_W", 3),
        ("q_WB", 4),
        ("omega_B", 3),
        ("ft_force_B", 3),
        ("ft_torque_B", 3),
    ]:
        for k in range(1, n + 1):
            assert (p[f"{base}[{k}]"], c[f"{base}[{k}]"]) == ("output", "input")
    for k in range(1, 13):
        assert (c[f"thrust_cmd[{k}]"], p[f"thrust_cmd[{k}]"]) == ("output", "input")


@pytest.mark.parametrize("name", NAMES)
def test_only_fmi2_symbols_are_exported(name, tmp_path):
    with zipfile.ZipFile(fmu_path(name)) as z:
        z.extract(f"binaries/linux64/{name}.so", tmp_path)
    out = subprocess.run(
        ["nm", "-D", "--defined-only", str(tmp_path / "binaries/linux64" / f"{name}.so")],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    symbols = [line.split()[-1] for line in out.splitlines() if line.strip()]
    assert symbols and all(s.startswith("fmi2") for s in symbols), symbols
    for required in [
        "fmi2Instantiate",
        "fmi2DoStep",
        "fmi2GetFMUstate",
        "fmi2SerializeFMUstate",
        "fmi2CancelStep",
        "fmi2GetStatus",
    ]:
        assert required in symbols


@pytest.mark.parametrize("name", NAMES)
def test_needed_libraries_are_base_system_or_bundled(name, tmp_path):
    with zipfile.ZipFile(fmu_path(name)) as z:
        z.extractall(tmp_path)
    bin_dir = tmp_path / "binaries" / "linux64"
    bundled = {p.name for p in bin_dir.iterdir()}
    report = {}
    for so in sorted(bin_dir.iterdir()):
        needed, rpath, runpath = dynamic_section(so)
        report[so.name] = needed
        for lib in needed:
            assert lib in BASE_LIBRARIES or lib in bundled, f"{so.name} needs {lib}"
        if any(lib in bundled for lib in needed):
            assert rpath == ["$ORIGIN"] and not runpath, f"{so.name}: DT_RPATH must be $ORIGIN"
    # The loader resolves the bundled copies (also libccd.so.2, needed only by libode.so.8).
    ldd = subprocess.run(
        ["ldd", str(bin_dir / f"{name}.so")],
        check=True,
        capture_output=True,
        text=True,
        env={"PATH": "/usr/bin:/bin"},
    ).stdout
    for lib in bundled - {f"{name}.so"}:
        assert re.search(rf"{re.escape(lib)} => {re.escape(str(bin_dir))}/{re.escape(lib)}", ldd), (
            ldd
        )
    print(name, report)


@pytest.mark.parametrize("name", NAMES)
def test_log_categories_match_the_glue(name):
    header = (
        SOURCE_DIR / "fmu" / "glue" / "include" / "aerowrench" / "fmu" / "logger.hpp"
    ).read_text()
    glue = re.findall(r'"(log\w+)"', header[header.index("kLogCategoryNames") :])
    root = ET.parse(SOURCE_DIR / "modelDescription" / f"{name}.xml").getroot()
    assert [c.get("name") for c in root.find("LogCategories")] == glue
