"""scripts/sweep stopped by signals: SIGINT from a non-interactive shell, SIGTERM, SIGKILL at
various moments; the masters it started stop with it, and a resume runs exactly the unfinished
cases to the same metrics.csv as an uninterrupted sweep."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from conftest import SWEEP, motor_lag_sweep, run_sweep


def args(master, out, stop, jobs=1, cases=4):
    return motor_lag_sweep(out, stop, cases, "--cosim", master.path, "--jobs", jobs)


def wait_for_runs(master, count, timeout=120):
    deadline = time.monotonic() + timeout
    while len(master.runs()) < count:
        assert time.monotonic() < deadline, "the sweep started no master"
        time.sleep(0.02)


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def master_pids(master):
    return [int(line.split()[0]) for line in master.runs()]


def wait_dead(pids, timeout):
    deadline = time.monotonic() + timeout
    while any(alive(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.02)
    return [p for p in pids if alive(p)]


def stored(folder):
    return sorted(p.stem for p in (folder / "cases").glob("x*.json"))


def finish_cleanly(survivors):
    for pid in survivors:  # masters a runner left behind (a failure of the test): end them
        os.kill(pid, signal.SIGKILL)


def test_sigint_stops_a_sweep_started_by_a_non_interactive_shell(built, master, tmp_path):
    # A non-interactive shell starts a background job with SIGINT ignored.
    command = " ".join(f"'{a}'" for a in [sys.executable, str(SWEEP)] + args(master, "out", 5.0))
    shell = subprocess.Popen(
        ["bash", "-c", f"{command} & echo $!; wait $!; echo rc=$?"],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    runner = int(shell.stdout.readline())
    wait_for_runs(master, 1)
    os.kill(runner, signal.SIGINT)
    try:
        out, err = shell.communicate(timeout=60)
    finally:
        survivors = wait_dead(master_pids(master), 10)
        finish_cleanly(survivors)
    assert "rc=130" in out, out + err
    assert "stopped by SIGINT" in err
    assert survivors == []
    left = 4 - len(stored(tmp_path / "out"))
    assert left > 0
    runs = len(master.runs())
    proc = run_sweep(args(master, "out", 5.0), tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert len(master.runs()) - runs == left


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP])
def test_sigterm_and_sighup_stop_the_child_masters(built, master, tmp_path, signum):
    runner = subprocess.Popen(
        [sys.executable, str(SWEEP)] + args(master, "out", 300.0, jobs=2),
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    wait_for_runs(master, 2)
    time.sleep(0.3)
    pids = master_pids(master)
    assert all(alive(p) for p in pids)  # 300 s cases: they are still running
    runner.send_signal(signum)
    try:
        out, err = runner.communicate(timeout=60)
    finally:
        survivors = wait_dead(pids, 5)
        finish_cleanly(survivors)
    assert runner.returncode == 128 + signum, err
    assert f"stopped by {signum.name}" in err
    assert survivors == []
    assert stored(tmp_path / "out") == []  # nothing of the interrupted runs is stored


def test_resume_after_kills_at_any_moment_reruns_exactly_the_unfinished_cases(
    built, master, tmp_path
):
    clean = run_sweep(args(master, "clean", 0.3, jobs=2), tmp_path)
    assert clean.returncode == 0, clean.stderr
    expected = (tmp_path / "clean" / "metrics.csv").read_bytes()
    out = tmp_path / "out"
    for k, delay in ((1, 0.0), (3, 0.2), (2, 0.05)):  # kill during the k-th master of each run
        before = stored(out) if out.exists() else []
        if 4 - len(before) < k:
            break
        runs = len(master.runs())
        # Each run takes a second more (SLOW_S): a master its killed runner left behind would live on.
        runner = subprocess.Popen(
            [sys.executable, str(SWEEP)] + args(master, "out", 0.3, jobs=2),
            cwd=tmp_path,
            env=dict(os.environ, SLOW_S="1"),
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        try:
            wait_for_runs(master, runs + k)
            time.sleep(delay)
        finally:
            runner.kill()
            runner.wait()
        survivors = wait_dead(master_pids(master)[runs:], 0.5)
        finish_cleanly(survivors)
        assert survivors == [], "masters outlived their killed runner"
        for case in (out / "cases").glob("*.json"):
            json.loads(case.read_text())  # every stored file is whole
        assert set(before) <= set(stored(out))
        assert not (out / "metrics.csv").exists()
    left = 4 - len(stored(out))
    runs = len(master.runs())
    proc = run_sweep(args(master, "out", 0.3, jobs=2), tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert len(master.runs()) - runs == left
    assert f"4 cases ({4 - left} from earlier runs)" in proc.stdout
    assert (out / "metrics.csv").read_bytes() == expected
