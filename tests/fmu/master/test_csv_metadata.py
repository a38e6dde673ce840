"""The CSVW metadata (<file>.csv-metadata.json) aerowrench-cosim and aerowrench-lcm2csv write
beside each CSV: every column in header order with the modelDescription's unit, causality and
description; written before the first row, so a run that fails or is stopped keeps it; a
metadata file that cannot be written is an error naming it. Environment as test_single_fmu.py,
plus AW_TEST_SSP (two_lags.ssp)."""

import json
import os
import signal
import subprocess
import time

import pytest
from test_cosim import load
from test_single_fmu import COSIM, LCM2CSV, PLANT_FMU, run

SSP = os.environ["AW_TEST_SSP"]


def metadata(csv):
    return json.loads(csv.with_name(csv.name + "-metadata.json").read_text())


def header_of(csv):
    return csv.read_text().splitlines()[0].split(",")


def test_metadata_names_every_column_with_its_unit(tmp_path):
    csv, _ = run(tmp_path, PLANT_FMU, "--stop", "0.01")
    m = metadata(csv)
    assert m["@context"] == "http://www.w3.org/ns/csvw" and m["url"] == "out.csv"
    columns = m["tableSchema"]["columns"]
    assert [c["titles"] for c in columns] == header_of(csv)
    unit = {c["titles"]: c.get("schema:unitText") for c in columns}
    assert unit["time"] == "s"
    assert unit["DronePlant.p_W[1]"] == "m"
    assert unit["DronePlant.rotor_speed[1]"] == "rad/s"
    by_title = {c["titles"]: c for c in columns}
    assert by_title["DronePlant.p_W[1]"]["name"] == "DronePlant.p_W%5B1%5D"
    assert (
        by_title["DronePlant.p_W[1]"]["https://github.com/aerowrench/cosim#causality"] == "output"
    )
    assert by_title["DronePlant.p_W[1]"]["dc:description"].startswith("measured position")
    assert by_title["DronePlant.design_fingerprint"]["datatype"] == "integer"


def test_metadata_of_a_system_takes_declared_type_units(tmp_path):
    csv, _ = run(tmp_path, SSP, "--output", "A.tau,A.gain[1],A.above_half,B.y", "--stop", "0.1")
    columns = metadata(csv)["tableSchema"]["columns"]
    assert [c["titles"] for c in columns] == ["time", "A.tau", "A.gain[1]", "A.above_half", "B.y"]
    assert [c.get("schema:unitText") for c in columns] == ["s", "s", "1", None, None]
    assert columns[3]["datatype"] == {"base": "boolean", "format": "1|0"}


def test_metadata_survives_a_run_that_fails_midway(tmp_path):
    csv, proc = run(tmp_path, SSP, "--set", "A.fail_time=0.5", "--output", "A.y", expect=1)
    assert "fail_time reached" in proc.stderr
    assert len(load(csv)[0]["time"]) == 51
    assert [c["titles"] for c in metadata(csv)["tableSchema"]["columns"]] == ["time", "A.y"]


def test_metadata_survives_an_interrupted_run(tmp_path):
    csv = tmp_path / "out.csv"
    proc = subprocess.Popen(
        [
            COSIM,
            SSP,
            "-o",
            str(csv),
            "--stop",
            "1000",
            "--step",
            "1e-3",
            "--realtime",
            "10",
            "--no-progress",
        ],
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=30) == 130, proc.stderr.read()
    assert [c["titles"] for c in metadata(csv)["tableSchema"]["columns"]] == header_of(csv)


def test_an_unwritable_metadata_file_is_an_error_naming_it(tmp_path):
    (tmp_path / "out.csv-metadata.json").mkdir()
    _, proc = run(tmp_path, SSP, expect=2)
    assert f"CSV metadata file {tmp_path}/out.csv-metadata.json is a directory" in proc.stderr


def test_a_full_disk_under_the_metadata_is_an_error_naming_it(tmp_path):
    """A tmpfs of one page: the CSV header fills it, the metadata finds no room."""
    from test_cosim import in_small_tmpfs

    proc = in_small_tmpfs(tmp_path, f"{COSIM} {SSP} -o $FS/r.csv --no-progress", size="4k")
    assert proc.returncode == 2, proc.stderr
    assert "cannot write CSV metadata file " in proc.stderr
    assert "r.csv-metadata.json: No space left on device" in proc.stderr


def test_lcm2csv_writes_the_metadata_of_its_csv(tmp_path):
    log = tmp_path / "run.lcmlog"
    run(tmp_path, SSP, "--output", "A.y,B.y", "--stop", "0.1", "--lcm", f"file://{log}?mode=w")
    back = tmp_path / "back.csv"
    subprocess.run(
        [LCM2CSV, str(log), "-o", str(back)], capture_output=True, timeout=60, check=True
    )
    columns = metadata(back)["tableSchema"]["columns"]
    assert [c["titles"] for c in columns] == header_of(back) == ["time", "A.y", "B.y"]
    assert columns[0]["schema:unitText"] == "s"
    assert metadata(back)["url"] == "back.csv"


@pytest.mark.parametrize("reader", ["numpy", "fmpy"])
def test_the_csv_header_stays_plain_names(tmp_path, reader):
    csv, _ = run(tmp_path, SSP, "--output", "A.y", "--stop", "0.1")
    if reader == "numpy":
        assert load(csv)[1] == ["time", "A.y"]
    else:
        from fmpy.util import read_csv

        assert read_csv(str(csv)).dtype.names == ("time", "A.y")
