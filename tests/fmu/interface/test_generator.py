"""fmu/glue/generate_variables.py: the value-reference table generated from the XML, and the
rules it enforces on the modelDescription sources."""

import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest
from conftest import SOURCE_DIR

SCRIPT = SOURCE_DIR / "fmu" / "glue" / "generate_variables.py"
PACKED = SOURCE_DIR / "fmu" / "glue" / "generate_model_description.py"


def generate(xml_path, out_path):
    return subprocess.run(
        [sys.executable, str(SCRIPT), str(xml_path), str(out_path)], capture_output=True, text=True
    )


@pytest.mark.parametrize("name", ["DronePlant", "DroneController"])
def test_generated_table_matches_every_variable(name, tmp_path):
    xml = SOURCE_DIR / "modelDescription" / f"{name}.xml"
    header = tmp_path / "vars.hpp"
    assert generate(xml, header).returncode == 0
    text = header.read_text()
    rows = re.findall(r'\{"([^"]+)", (\d+), VarType::(\w+), Causality::(\w+)', text)
    # An Enumeration is an Integer to the FMU's calls (FMI 2.0 Sec. 2.2.3).
    expected = [
        (
            sv.get("name"),
            sv.get("valueReference"),
            next(iter(sv)).tag.replace("Enumeration", "Integer"),
        )
        for sv in ET.parse(xml).getroot().find("ModelVariables")
    ]
    assert sorted((n, vr, t) for n, vr, t, _ in rows) == sorted(expected)
    arrays = dict(re.findall(r"inline constexpr fmi2ValueReference (\w+)\[(\d+)\]", text))
    assert arrays["thrust_cmd"] == "12"
    if name == "DronePlant":
        assert (
            arrays["q_WB"] == "4" and arrays["true_q_WB"] == "4" and arrays["rotor_speed"] == "12"
        )
    else:
        assert arrays["wrench_cmd"] == "6" and arrays["wrench_alloc"] == "6"


BROKEN = {
    "no unit": ('<Real unit="m" start="0"/>', '<Real start="0"/>', "has no unit"),
    "no description": (' description="input"', "", "has no description"),
    "no start": ('<Real unit="m" start="0"/>', '<Real unit="m"/>', "has no start value"),
    "gap": ('name="a[2]"', 'name="a[3]"', "without gaps"),
    "duplicate vr": ('valueReference="1"', 'valueReference="0"', "duplicate valueReference"),
    "written structure": (
        "</ModelVariables>",
        "</ModelVariables><ModelStructure/>",
        "<ModelStructure> is generated",
    ),
    "naming": ('variableNamingConvention="structured"', "", "structured"),
    "start outside range": (
        'unit="s" start="0"',
        'unit="s" start="0" min="1" max="2"',
        "outside [1.0, 2.0]",
    ),
    "min above max": (
        'unit="s" start="0"',
        'unit="s" start="0" min="1" max="-1"',
        "min 1.0 > max -1.0",
    ),
}

MINIMAL = """<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <ScalarVariable name="a[1]" valueReference="0" causality="input" description="input"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="a[2]" valueReference="1" causality="input" description="input 2"><Real unit="s" start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" description="output"><Real unit="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
"""


ENUMERATED = MINIMAL.replace(
    "  <ModelVariables>",
    """  <TypeDefinitions><SimpleType name="Mode"><Enumeration>
    <Item name="slow" value="1"/><Item name="fast" value="4"/>
  </Enumeration></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="mode" valueReference="7" causality="parameter" variability="fixed" description="mode"><Enumeration declaredType="Mode" start="4"/></ScalarVariable>""",
)

BROKEN_ENUMERATIONS = {
    "unknown type": ('declaredType="Mode"', 'declaredType="Speed"', "unknown type 'Speed'"),
    "start not an item": ('start="4"/></Scalar', 'start="2"/></Scalar', "not an item"),
    "repeated value": ('value="4"', 'value="1"', "repeats an item"),
    "repeated name": ('name="fast"', 'name="slow"', "repeats an item"),
    "item not an identifier": ('name="fast"', 'name="very fast"', "not an identifier"),
    "item value not an integer": (
        'value="4"',
        'value="4.5"',
        "item 'fast' of Enumeration type 'Mode' is '4.5'",
    ),
    "item without a value": (' value="4"', "", "item 'fast' of Enumeration type 'Mode' is 'None'"),
    "start not an integer": (
        'start="4"/></Scalar',
        'start="fast"/></Scalar',
        "start of 'mode' is 'fast'",
    ),
}


def test_an_enumeration_is_an_integer_with_its_items(tmp_path):
    (tmp_path / "m.xml").write_text(ENUMERATED)
    result = generate(tmp_path / "m.xml", tmp_path / "m.hpp")
    assert result.returncode == 0, result.stderr
    text = (tmp_path / "m.hpp").read_text()
    assert '{"mode", 7, VarType::Integer, Causality::Parameter' in text
    assert 'inline constexpr EnumerationItem mode[] = {{1, "slow"}, {4, "fast"}};' in text
    assert re.search(r'\{"mode", 7, [^}]*, 4\.0, ""', text), text


@pytest.mark.parametrize("case", sorted(BROKEN_ENUMERATIONS))
def test_broken_enumerations_are_refused_with_the_reason(case, tmp_path):
    old, new, reason = BROKEN_ENUMERATIONS[case]
    assert old in ENUMERATED
    (tmp_path / "m.xml").write_text(ENUMERATED.replace(old, new, 1))
    result = generate(tmp_path / "m.xml", tmp_path / "m.hpp")
    assert result.returncode != 0 and reason in result.stderr, result.stderr


def test_declared_ranges_reach_the_table(tmp_path):
    header = tmp_path / "vars.hpp"
    assert generate(SOURCE_DIR / "modelDescription" / "DronePlant.xml", header).returncode == 0
    rows = dict(re.findall(r'\{"([^"]+)", .*, ([^,]+, [^,]+)\},', header.read_text()))
    assert rows["physics_step"] == "1e-06, 1.0"
    assert rows["seed"] == "0.0, 2147483647.0"
    assert rows["p_W[1]"] == "-kUnbounded, kUnbounded"  # an output: no declared range


def test_minimal_description_generates(tmp_path):
    (tmp_path / "m.xml").write_text(MINIMAL)
    result = generate(tmp_path / "m.xml", tmp_path / "m.hpp")
    assert result.returncode == 0, result.stderr
    assert "fmi2ValueReference a[2] = {0, 1};" in (tmp_path / "m.hpp").read_text()


@pytest.mark.parametrize("case", sorted(BROKEN))
def test_broken_descriptions_are_refused_with_the_reason(case, tmp_path):
    old, new, reason = BROKEN[case]
    assert old in MINIMAL
    (tmp_path / "m.xml").write_text(MINIMAL.replace(old, new, 1))
    result = generate(tmp_path / "m.xml", tmp_path / "m.hpp")
    assert result.returncode != 0 and reason in result.stderr, result.stderr


def test_packed_description_adds_index_comments_and_the_model_structure(tmp_path):
    source = MINIMAL.replace(
        "</ModelVariables>",
        '  <ScalarVariable name="n" valueReference="3" causality="calculatedParameter"'
        ' variability="fixed" description="count"><Integer/></ScalarVariable>\n'
        '    <ScalarVariable name="z" valueReference="4" causality="output" initial="exact"'
        ' description="z"><Real unit="1" start="1"/></ScalarVariable>\n'
        '    <ScalarVariable name="k" valueReference="5" causality="parameter"'
        ' variability="fixed" description="gain"><Real unit="1" start="2"/></ScalarVariable>\n'
        "  </ModelVariables>",
    )
    result, out = pack(tmp_path, source)
    assert result.returncode == 0, result.stderr
    text = out.read_text()
    assert re.findall(r"<!-- (\d+) -->\s*<ScalarVariable name=\"([^\"]+)\"", text) == [
        ("1", "a[1]"),
        ("2", "a[2]"),
        ("3", "y"),
        ("4", "n"),
        ("5", "z"),
        ("6", "k"),
    ]
    structure = ET.fromstring(text).find("ModelStructure")
    # Outputs: y and z (indices 3, 5) without direct feedthrough. Initial unknowns: the
    # calculated output y and the calculated parameter n, not the exact output z.
    assert [(u.get("index"), u.get("dependencies")) for u in structure.find("Outputs")] == [
        ("3", ""),
        ("5", ""),
    ]
    # They depend on the parameter k (index 6), not on the inputs a[1], a[2] (indices 1, 2),
    # unless the adapter computes its first outputs from its inputs; n never does.
    assert initial_dependencies(text) == [("3", "6"), ("4", "6")]
    result, out = pack(tmp_path, source, "--initial-outputs-read-inputs")
    assert result.returncode == 0, result.stderr
    assert initial_dependencies(out.read_text()) == [("3", "1 2 6"), ("4", "6")]


def initial_dependencies(text):
    unknowns = ET.fromstring(text).find("ModelStructure").find("InitialUnknowns")
    return [(u.get("index"), u.get("dependencies")) for u in unknowns]


def test_packed_description_refuses_hand_written_index_comments(tmp_path):
    (tmp_path / "m.xml").write_text(
        MINIMAL.replace('<ScalarVariable name="y"', '<!-- 3 -->\n    <ScalarVariable name="y"')
    )
    result = subprocess.run(
        [sys.executable, str(PACKED), str(tmp_path / "m.xml"), str(tmp_path / "packed.xml")],
        capture_output=True,
        text=True,
    )
    assert result.returncode != 0 and "are generated; remove them" in result.stderr


def pack(tmp_path, source, *arguments):
    (tmp_path / "m.xml").write_text(source)
    out = tmp_path / "packed.xml"
    result = subprocess.run(
        [sys.executable, str(PACKED), str(tmp_path / "m.xml"), str(out), *arguments],
        capture_output=True,
        text=True,
    )
    return result, out


def test_generation_time_is_the_given_epoch_in_utc(tmp_path):
    # 1 700 000 000 s after 1970-01-01T00:00:00Z is 2023-11-14T22:13:20Z (19675 days + 80000 s).
    result, out = pack(tmp_path, MINIMAL, "1700000000")
    assert result.returncode == 0, result.stderr
    root = ET.parse(out).getroot()
    assert root.get("generationDateAndTime") == "2023-11-14T22:13:20Z"
    assert root.get("guid") == "{g}" and root.get("variableNamingConvention") == "structured"
    result, out = pack(tmp_path, MINIMAL)
    assert result.returncode == 0 and ET.parse(out).getroot().get("generationDateAndTime") is None


@pytest.mark.parametrize("epoch", ["", "-1", "1.5", "12x", "999999999999"])
def test_generation_times_that_are_not_whole_seconds_are_refused(epoch, tmp_path):
    result, _ = pack(tmp_path, MINIMAL, epoch)
    assert result.returncode != 0 and "is not a whole number of seconds" in result.stderr


def test_a_hand_written_generation_time_is_refused(tmp_path):
    source = MINIMAL.replace(
        'guid="{g}"', 'guid="{g}" generationDateAndTime="2020-01-01T00:00:00Z"'
    )
    result, _ = pack(tmp_path, source, "1700000000")
    assert result.returncode != 0 and "generationDateAndTime is generated" in result.stderr
