"""scripts/sweep's bookkeeping with the real master and tf_tracking: which cases it reuses, which
it reruns, what it refuses, what it reports. Cases of 0.2 s."""

import fcntl
import json
import os
import pty
import resource
import shutil
import struct
import subprocess
import sys
import termios
import time
import zipfile

import pytest
from conftest import DESIGN, SWEEP, SYSTEMS, LoggingMaster, run_sweep

PARAM = "plant.motor_time_constant=0.02,0.04"


def adhoc(master, *extra, param=PARAM, stop=0.2, system="tf_tracking", design=DESIGN):
    return [
        "--system",
        system,
        "--design",
        design,
        "--param",
        param,
        "--stop",
        stop,
        "--cosim",
        master.path,
        "--jobs",
        "1",
        *extra,
    ]


def ok(proc):
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc


def test_unchanged_rerun_reuses_every_case(built, master, tmp_path):
    ok(run_sweep(adhoc(master, "--out", "out"), tmp_path))
    assert len(master.runs()) == 2
    first = (tmp_path / "out" / "metrics.csv").read_bytes()
    proc = ok(run_sweep(adhoc(master, "--out", "out"), tmp_path))
    assert len(master.runs()) == 2
    assert "2 cases (2 from earlier runs)" in proc.stdout
    assert (tmp_path / "out" / "metrics.csv").read_bytes() == first


def test_adhoc_sweep_of_another_parameter_gets_its_own_cases(built, master, tmp_path):
    ok(run_sweep(adhoc(master), tmp_path))
    ok(run_sweep(adhoc(master, param="plant.motor_delay=0.02,0.04"), tmp_path))
    assert len(master.runs()) == 4  # the second sweep ran its own cases
    folders = sorted(p.name for p in (tmp_path / "results" / "sweeps").iterdir())
    assert len(folders) == 2 and folders[0].startswith("sweep_plant.motor_delay-"), folders
    assert any("--set plant.motor_delay=0.04" in run for run in master.runs()[2:])


def test_folder_of_another_specification_is_refused(built, master, tmp_path):
    ok(run_sweep(adhoc(master, "--out", "out"), tmp_path))
    before = (tmp_path / "out" / "metrics.csv").read_bytes()
    proc = run_sweep(
        adhoc(master, "--out", "out", param="plant.motor_time_constant=0.02:0.06:3", stop=0.3),
        tmp_path,
    )
    assert proc.returncode == 2
    assert "holds the cases of another sweep specification" in proc.stderr
    assert "axes" in proc.stderr and "stop" in proc.stderr
    assert len(master.runs()) == 2
    assert (tmp_path / "out" / "metrics.csv").read_bytes() == before


def test_non_empty_folder_without_a_sweep_is_refused(built, master, tmp_path):
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "notes.txt").write_text("mine\n")
    proc = run_sweep(adhoc(master, "--out", "out"), tmp_path)
    assert proc.returncode == 2 and "holds no sweep" in proc.stderr
    assert master.runs() == []


def _change_system(path):
    with zipfile.ZipFile(path, "a") as z:  # same FMUs, other archive bytes
        z.comment = b"rebuilt"


def _change_design(path):
    path.write_text(path.read_text() + "\n")


@pytest.mark.parametrize("what", ["system", "design", "master"])
def test_changed_input_bytes_rerun_every_case(built, tmp_path, what):
    system, design = tmp_path / "tf.ssp", tmp_path / "design.json"
    shutil.copy(SYSTEMS / "tf_tracking.ssp", system)
    shutil.copy(DESIGN, design)
    master = LoggingMaster(tmp_path)
    args = lambda: adhoc(master, "--out", "out", system=system, design=design)
    ok(run_sweep(args(), tmp_path))
    if what == "system":
        _change_system(system)
    elif what == "design":
        _change_design(design)
    else:
        master.path.write_text(master.path.read_text() + "# another build\n")
    ok(run_sweep(args(), tmp_path))
    assert len(master.runs()) == 4


@pytest.mark.parametrize("option, value", [("--seeds", "2"), ("--stop", "0.3")])
def test_changed_option_in_a_study_is_a_new_specification(built, master, tmp_path, option, value):
    study = tmp_path / "s.json"
    study.write_text(
        json.dumps(
            {
                "name": "s",
                "system": "tf_tracking",
                "design": str(DESIGN),
                "stop": 0.2,
                "axes": [{"values": [0.02]}],
                "set": {"plant.motor_time_constant": "x"},
            }
        )
    )
    ok(run_sweep(["--study", study, "--out", "out", "--cosim", master.path], tmp_path))
    proc = run_sweep(
        ["--study", study, "--out", "out", "--cosim", master.path, option, value], tmp_path
    )
    assert proc.returncode == 2 and "another sweep specification" in proc.stderr
    ok(
        run_sweep(
            ["--study", study, "--out", "out2", "--cosim", master.path, option, value], tmp_path
        )
    )
    assert len(master.runs()) == 1 + (2 if option == "--seeds" else 1)


def _metric(folder, case, key):
    return json.loads((folder / "cases" / f"{case}.json").read_text())[key]


def test_design_is_set_on_every_component_that_loads_one(built, master, tmp_path):
    heavy = json.loads(DESIGN.read_text())
    heavy["mass"] *= 1.25
    (tmp_path / "heavy.json").write_text(json.dumps(heavy))
    ok(run_sweep(adhoc(master, "--out", "base", param="plant.motor_time_constant=0.02"), tmp_path))
    ok(
        run_sweep(
            adhoc(
                master,
                "--out",
                "heavy",
                param="plant.motor_time_constant=0.02",
                design="heavy.json",
            ),
            tmp_path,
        )
    )
    run = master.runs()[1].split()
    sets = [run[i + 1] for i, a in enumerate(run) if a == "--set" and ".design=" in run[i + 1]]
    assert sorted(s.split("=")[0] for s in sets) == ["controller.design", "plant.design"]
    # The rotors carry the extra 25 % of weight: the plant flew the heavy design.
    ratio = _metric(tmp_path / "heavy", "x000_s1", "peak_thrust_N") / _metric(
        tmp_path / "base", "x000_s1", "peak_thrust_N"
    )
    assert 1.15 < ratio < 1.4


def test_paths_resolve_against_the_working_folder(built, master, tmp_path):
    (tmp_path / "in").mkdir()
    shutil.copy(SYSTEMS / "tf_tracking.ssp", tmp_path / "in" / "tf.ssp")
    shutil.copy(DESIGN, tmp_path / "in" / "d.json")
    ok(run_sweep(adhoc(master, "--out", "out", system="in/tf.ssp", design="in/d.json"), tmp_path))
    assert (tmp_path / "out" / "metrics.csv").exists()
    study = {
        "name": "rel",
        "system": "tf.ssp",
        "design": "d.json",
        "stop": 0.2,
        "axes": [{"values": [0.02]}],
        "set": {"plant.motor_time_constant": "x"},
    }
    (tmp_path / "in" / "rel.json").write_text(json.dumps(study))
    ok(run_sweep(["--study", "in/rel.json", "--cosim", master.path], tmp_path))
    assert (tmp_path / "results" / "sweeps" / "rel" / "metrics.csv").exists()


@pytest.mark.parametrize(
    "args, message",
    [
        (
            ["--system", "tf_tracking", "--design", "nothere.json", "--param", PARAM],
            "design 'nothere.json': no such file",
        ),
        (
            ["--system", "nothere.ssp", "--design", str(DESIGN), "--param", PARAM],
            "system 'nothere.ssp': no such file",
        ),
        (["--study", "nothere.json"], "nothere.json: No such file"),
    ],
)
def test_missing_file_is_a_message(built, tmp_path, args, message):
    proc = run_sweep(args, tmp_path)
    assert proc.returncode == 2
    assert message in proc.stderr and "Traceback" not in proc.stderr


def test_exploding_expression_is_refused_quickly(built, master, tmp_path):
    study = {
        "name": "boom",
        "system": "tf_tracking",
        "design": str(DESIGN),
        "stop": 0.2,
        "axes": [{"values": [1.0]}],
        "set": {"plant.motor_time_constant": "9**9**9**9"},
    }
    (tmp_path / "boom.json").write_text(json.dumps(study))
    start = time.monotonic()
    proc = run_sweep(["--study", "boom.json", "--cosim", master.path], tmp_path, timeout=60)
    assert time.monotonic() - start < 30
    assert proc.returncode == 2 and "is not a finite real number" in proc.stderr
    assert master.runs() == []


@pytest.mark.parametrize(
    "mode, reason, message",
    [
        ("exit130", "interrupted (exit 130)", ""),
        ("kill", "killed by SIGKILL", ""),
        ("hup", "killed by SIGHUP", ""),
        (
            "usage",
            "usage error (exit 2)",
            "--set: component 'plant' has no variable 'motor_time_constnt'",
        ),
        (
            "initfail",
            "failed (exit 1)",
            "plant: fmi2GetReal returned fmi2Error: /nonexistent/design.json: cannot open the design file",
        ),
    ],
)
def test_failed_run_is_reported_never_stored_and_rerun(built, tmp_path, mode, reason, message):
    master = LoggingMaster(tmp_path)
    proc = run_sweep(
        adhoc(master, "--out", "out", param="plant.motor_time_constant=0.02,0.03,0.04"),
        tmp_path,
        env={"FAIL_AT": "2", "FAIL_MODE": mode},
    )
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert f"case x001_s1 {reason}: {message}" in proc.stderr
    assert "1 failed to run" in proc.stdout
    assert not (tmp_path / "out" / "cases" / "x001_s1.json").exists()
    assert not (tmp_path / "out" / "metrics.csv").exists()
    ok(
        run_sweep(
            adhoc(master, "--out", "out", param="plant.motor_time_constant=0.02,0.03,0.04"),
            tmp_path,
        )
    )
    assert len(master.runs()) == 4 and "plant.motor_time_constant=0.03" in master.runs()[3]
    ok(
        run_sweep(
            adhoc(master, "--out", "clean", param="plant.motor_time_constant=0.02,0.03,0.04"),
            tmp_path,
        )
    )
    assert (tmp_path / "out" / "metrics.csv").read_bytes() == (
        tmp_path / "clean" / "metrics.csv"
    ).read_bytes()


def test_run_the_plant_ended_is_diverged_and_stored(built, master, tmp_path):
    study = {
        "name": "div",
        "system": "tf_tracking",
        "design": str(DESIGN),
        "stop": 0.2,
        "axes": [{"values": [0.02]}],
        "set": {"plant.motor_time_constant": "x"},
        "fixed": {"plant.divergence_max_distance": 1e-9},
    }
    (tmp_path / "div.json").write_text(json.dumps(study))
    proc = ok(run_sweep(["--study", "div.json", "--out", "out", "--cosim", master.path], tmp_path))
    assert (
        "0 stable, 0 oscillating, 0 saturated, 0 growing, 0 lost_control, 1 diverged, 0 failed to run"
        in proc.stdout
    )
    record = json.loads((tmp_path / "out" / "cases" / "x000_s1.json").read_text())
    assert record["class"] == "diverged" and record["exit_code"] == 1
    assert (
        record["message"].startswith("plant: fmi2DoStep(")
        and "plant diverged at t = " in record["message"]
    )
    ok(run_sweep(["--study", "div.json", "--out", "out", "--cosim", master.path], tmp_path))
    assert len(master.runs()) == 1


def test_second_runner_on_a_folder_is_refused(built, master, tmp_path):
    args = adhoc(master, "--out", "out", param="plant.motor_time_constant=0.02:0.04:4")
    first = subprocess.Popen(
        [sys.executable, str(SWEEP)] + [str(a) for a in args],
        cwd=tmp_path,
        env=dict(os.environ, SLOW_S="2"),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 120
        while not master.runs() and time.monotonic() < deadline:
            time.sleep(0.05)
        second = run_sweep(args, tmp_path)
        assert second.returncode == 2 and "another sweep runs on this folder" in second.stderr
        out, err = first.communicate(timeout=240)
    finally:
        if first.poll() is None:
            first.kill()
            first.wait()
    assert first.returncode == 0, out + err
    assert len(master.runs()) == 4
    with open(tmp_path / "out" / ".lock") as f:  # released at exit
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)


def test_metrics_csv_is_replaced_atomically(built, master, tmp_path):
    args = adhoc(master, "--out", "out", param="plant.motor_time_constant=0.02:0.04:5")
    ok(run_sweep(args, tmp_path))
    before = (tmp_path / "out" / "metrics.csv").read_bytes()
    assert len(before) > 1024
    (tmp_path / "out" / "metrics.csv").write_bytes(before.replace(b"stable", b"STABLE"))
    marked = (tmp_path / "out" / "metrics.csv").read_bytes()

    def small_files():  # the disk fills up after 1 KiB
        resource.setrlimit(resource.RLIMIT_FSIZE, (1024, 1024))

    proc = run_sweep(args, tmp_path, preexec_fn=small_files)
    assert (
        proc.returncode == 1 and "File too large" in proc.stderr and "Traceback" not in proc.stderr
    )
    assert (
        tmp_path / "out" / "metrics.csv"
    ).read_bytes() == marked  # whole, not a part of the new one
    assert not list((tmp_path / "out").glob(".*tmp*"))
    ok(run_sweep(args, tmp_path))
    assert (tmp_path / "out" / "metrics.csv").read_bytes() == before


def test_progress_bar_with_eta_on_a_terminal(built, master, tmp_path):
    args = [sys.executable, str(SWEEP)] + [
        str(a) for a in adhoc(master, "--out", "out", param="plant.motor_time_constant=0.02:0.04:3")
    ]
    parent, child = pty.openpty()
    fcntl.ioctl(child, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))
    proc = subprocess.Popen(
        args, cwd=tmp_path, stdin=child, stdout=child, stderr=child, close_fds=True
    )
    os.close(child)
    text = b""
    while True:
        try:
            chunk = os.read(parent, 4096)
        except OSError:
            break
        if not chunk:
            break
        text += chunk
    proc.wait(timeout=120)
    os.close(parent)
    screen = text.decode(errors="replace")
    assert proc.returncode == 0, screen
    assert "3/3 [" in screen and "<00:00" in screen  # tqdm: done/total [elapsed<remaining
    assert (
        "3 cases (0 from earlier runs): 3 stable, 0 oscillating, 0 saturated, 0 growing, 0 lost_control, 0 diverged, "
        "0 failed to run" in screen
    )


def test_folder_of_the_runner_before_identities_is_taken_over_without_reusing_its_cases(
    built, master, tmp_path
):
    out = tmp_path / "out"
    (out / "cases").mkdir(parents=True)
    (out / "study.json").write_text(
        json.dumps({"name": "sweep", "system": "tf_tracking", "axes": [], "set": {}})
    )
    stale = {
        "case": "x000_s1",
        "x": 0.02,
        "y": None,
        "seed": 1,
        "class": "stable",
        "metrics_version": 2,
        "e_p_mean_m2": 123.0,
    }
    (out / "cases" / "x000_s1.json").write_text(json.dumps(stale))
    ok(run_sweep(adhoc(master, "--out", "out"), tmp_path))
    assert len(master.runs()) == 2
    assert "123.0" not in (out / "metrics.csv").read_text()
    assert json.loads((out / "study.json").read_text())["sweep_format"] == "aerowrench-sweep/2"
