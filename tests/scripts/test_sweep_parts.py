"""The sweep runner's parts against hand-written values: identities, the design components of
an .ssp, the store, the master's messages, the metrics.csv text, the case specifications."""

import hashlib
import io
import json
import zipfile

import pytest
from conftest import SYSTEMS

from aerowrench import case_identity, case_runner, metrics, study, sweep
from aerowrench.case_store import CaseStore, specification, write_atomically
from aerowrench.errors import SweepError
from aerowrench.ssp_components import SystemFileError, design_components


def test_identity_is_the_sha256_of_the_canonical_text():
    case = {"b": 0.1, "a": [1, "x"]}
    text = (
        '{"case":{"a":[1,"x"],"b":0.1},"inputs":{"design":"d","system":"s"},"master":"m",'
        f'"metrics_version":{metrics.VERSION}}}'
    )
    assert (
        case_identity.case_identity(case, {"system": "s", "design": "d"}, "m")
        == hashlib.sha256(text.encode()).hexdigest()
    )
    assert case_identity.case_identity(
        dict(case, b=0.1000000000000001), {"system": "s", "design": "d"}, "m"
    ) != case_identity.case_identity(case, {"system": "s", "design": "d"}, "m")


def test_sha256_of_a_file(tmp_path):
    (tmp_path / "f").write_bytes(b"abc")
    assert (
        case_identity.sha256_file(tmp_path / "f")
        == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
    )  # FIPS 180-2 example


def _ssp(components):
    """An .ssp with one FMU per (name, has a design parameter)."""
    ssd = (
        '<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">'
        '<ssd:System name="s"><ssd:Elements>'
        + "".join(f'<ssd:Component name="{n}" source="resources/{n}.fmu"/>' for n, _ in components)
        + "</ssd:Elements></ssd:System></ssd:SystemStructureDescription>"
    )
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as ssp:
        ssp.writestr("SystemStructure.ssd", ssd)
        for name, has_design in components:
            fmu = io.BytesIO()
            variable = (
                '<ScalarVariable name="design" causality="parameter"><String start=""/></ScalarVariable>'
                if has_design
                else '<ScalarVariable name="k" causality="parameter"><Real start="1"/></ScalarVariable>'
            )
            with zipfile.ZipFile(fmu, "w") as z:
                z.writestr(
                    "modelDescription.xml",
                    f"<fmiModelDescription><ModelVariables>{variable}"
                    "</ModelVariables></fmiModelDescription>",
                )
            ssp.writestr(f"resources/{name}.fmu", fmu.getvalue())
    return out.getvalue()


def test_design_components():
    assert design_components(_ssp([("a", True), ("b", False), ("c", True)]), "x.ssp") == ["a", "c"]
    assert design_components((SYSTEMS / "tf_tracking.ssp").read_bytes(), "tf") == [
        "controller",
        "plant",
    ]
    with pytest.raises(SystemFileError, match="x.ssp: not an SSP archive"):
        design_components(b"not a zip", "x.ssp")


def test_specification_ignores_the_labels_only():
    a = {"name": "n", "title": "T", "axes": [{"label": "L", "values": [1]}], "set": {"k": "x"}}
    b = dict(a, title="other", axes=[{"label": "M", "values": [1]}])
    assert specification(a) == specification(b)
    assert specification(a) != specification(dict(a, stop=1.0))


def test_store_returns_a_record_only_for_its_identity(tmp_path):
    store = CaseStore(tmp_path / "out")
    store.open({"name": "n", "axes": [{"values": [1]}], "set": {}})
    try:
        store.save({"case": "x000_s1", "e": 1.5, "_csv": "time\n0\n"}, "id1")
        assert store.load("x000_s1", "id1") == {"case": "x000_s1", "e": 1.5, "identity": "id1"}
        assert store.load("x000_s1", "id2") is None
        assert (tmp_path / "out" / "cases" / "x000_s1.csv").read_text() == "time\n0\n"
        assert not list((tmp_path / "out").rglob("*.tmp*"))
    finally:
        store.close()


def test_write_atomically_keeps_the_old_file_when_writing_fails(tmp_path):
    path = tmp_path / "f.txt"
    path.write_text("old")

    class Broken(str):
        def encode(self):
            raise OSError(28, "No space left on device")

    with pytest.raises(OSError):
        write_atomically(path, Broken("new"))
    assert path.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["f.txt"]


def test_master_messages_and_failure_reasons():
    err = (
        "[plant] fmi2Error logStatusError: boom\n"
        "aerowrench-cosim: error: plant: fmi2EnterInitializationMode returned fmi2Error: boom\n"
        "aerowrench-cosim: stopped; rows up to t = 0 s are in /tmp/x.csv\n"
    )
    assert (
        case_runner.master_message(err)
        == "plant: fmi2EnterInitializationMode returned fmi2Error: boom"
    )
    assert case_runner.master_message("just this\n") == "just this"
    assert case_runner.failure_reason(2) == "usage error (exit 2)"
    assert case_runner.failure_reason(130) == "interrupted (exit 130)"
    assert case_runner.failure_reason(-9) == "killed by SIGKILL"
    assert case_runner.failure_reason(3) == "failed (exit 3)"


def test_summary_text():
    records = [
        {
            "case": "x000_s1",
            "x": 0.5,
            "y": None,
            "seed": 1,
            "class": "stable",
            "last_good_time_s": 1.0,
            "exit_code": 0,
            "message": "",
            "e": 0.1,
            "identity": "i",
        },
        {
            "case": "x001_s1",
            "x": 1.0,
            "y": None,
            "seed": 1,
            "class": "diverged",
            "last_good_time_s": None,
            "exit_code": 1,
            "message": 'plant "ended"',
            "e": 2.5,
            "identity": "j",
        },
    ]
    assert sweep.summary_text(records) == (
        "case,x,y,seed,class,last_good_time_s,exit_code,e,message\n"
        'x000_s1,0.5,,1,stable,1.0,0,0.1,""\n'
        "x001_s1,1.0,,1,diverged,,1,2.5,\"plant 'ended'\"\n"
    )


def test_case_specifications():
    s = {
        "name": "n",
        "system": "s",
        "design": "d",
        "stop": 0.5,
        "seeds": 2,
        "axes": [{"values": [0.1]}, {"values": [1.0, 2.0]}],
        "set": {"plant.a": "2*x + y", "@delay:plant.u[1..2]": "x"},
        "fixed": {"plant.b": 3},
    }
    specs = study.case_specifications(s, ["plant"])
    assert [c["case"] for c in specs] == [
        "x000_y000_s1",
        "x000_y000_s2",
        "x000_y001_s1",
        "x000_y001_s2",
    ]
    assert specs[3]["master_arguments"] == [
        "--set",
        "plant.a=2.2",
        "--delay",
        "plant.u[1]=0.1",
        "--delay",
        "plant.u[2]=0.1",
        "--set",
        "plant.b=3",
        "--set",
        "plant.seed=2",
        "--stop",
        "0.5",
    ]
    with pytest.raises(SweepError, match="case x000_y000_s1 .*division by zero"):
        study.case_specifications(dict(s, set={"plant.a": "1/(x-0.1)"}), ["plant"])


@pytest.mark.parametrize(
    "change, message",
    [
        ({"seeds": 0}, "seeds must be an integer from 1 to"),
        ({"name": 3}, "name must be a plain file name"),
        ({"name": "../../x"}, "name must be a plain file name"),
        ({"name": "a/b"}, "name must be a plain file name"),
        ({"name": ".."}, "name must be a plain file name"),
        ({"seed_variable": 5}, "seed_variable must be the name of an FMU variable"),
        ({"contact_window": 5}, "contact_window must be"),
        ({"contact_window": [25.0, 15.0]}, "contact_window must start before it ends"),
        ({"contact_window": [15.0, float("inf")]}, "is not a finite number"),
        ({"contact_target_N": "45"}, "is not a finite number"),
        ({"seed_variable": "@step"}, "seed_variable must be the name of an FMU variable"),
        ({"stop": -1.0}, "stop must be positive"),
        ({"axes": []}, "one or two parameters"),
        ({"axes": [{"values": [float("nan")]}]}, "is not a finite number"),
        ({"set": {"plant.a": [1]}}, "is not a finite number"),
        ({"seeds": 1000, "axes": [{"values": list(range(101))}]}, "more than 100000"),
    ],
)
def test_check_names_the_problem(change, message):
    s = dict(
        {"name": "n", "system": "s", "design": "d", "axes": [{"values": [1.0]}], "set": {}},
        **change,
    )
    with pytest.raises(SweepError, match=message):
        study.check(s, "s.json")


def test_study_paths_resolve_against_the_study_folder(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "d.json").write_text(json.dumps({}))
    (tmp_path / "sub" / "s.json").write_text(
        json.dumps(
            {
                "name": "n",
                "system": "tf_tracking",
                "design": "d.json",
                "axes": [{"values": [1.0]}],
                "set": {},
            }
        )
    )
    s = study.load_study_file("sub/s.json", tmp_path, SYSTEMS)
    assert s["design"] == str(tmp_path / "sub" / "d.json")
    assert s["system"] == str((SYSTEMS / "tf_tracking.ssp").resolve())


def test_dask_tasks_group_a_few_cases():
    from aerowrench.dask_backend import chunks

    assert [len(g) for g in chunks(list(range(40)), 2)] == [5] * 8  # 40 // (4 tasks x 2 threads)
    assert [len(g) for g in chunks(list(range(3)), 2)] == [1, 1, 1]
    assert [len(g) for g in chunks(list(range(100)), 2)] == [8] * 12 + [4]  # at most 8 a task
    assert sum(chunks(list(range(17)), 1), []) == list(range(17))  # every case once, in order
