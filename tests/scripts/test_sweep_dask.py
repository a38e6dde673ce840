"""scripts/sweep --scheduler: a real `dask scheduler` and two `dask worker` processes on
127.0.0.1 give the local run's metrics.csv byte for byte, also when a worker is killed in the
middle of the sweep. Every process the test starts is stopped."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import COSIM, SWEEP, motor_lag_sweep, run_sweep

from aerowrench.loopback_cluster import LoopbackCluster


def args(out, cases, stop, *extra):
    return motor_lag_sweep(out, stop, cases, "--seeds", 2, *extra)


@pytest.fixture
def cluster(tmp_path):
    with LoopbackCluster(2, log_dir=str(tmp_path)) as c:
        yield c


def local_metrics(tmp_path, cases, stop):
    proc = run_sweep(args("local", cases, stop, "--cosim", COSIM, "--jobs", 2), tmp_path)
    assert proc.returncode == 0, proc.stderr
    return (tmp_path / "local" / "metrics.csv").read_bytes()


def test_cluster_gives_the_local_metrics(built, tmp_path, cluster):
    proc = run_sweep(args("dask", 3, 0.3, "--scheduler", cluster.address), tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "6 cases (0 from earlier runs): 6 stable" in proc.stdout
    assert (tmp_path / "dask" / "metrics.csv").read_bytes() == local_metrics(tmp_path, 3, 0.3)


def test_sweep_completes_when_a_worker_is_killed(built, tmp_path, cluster):
    runner = subprocess.Popen(
        [sys.executable, str(SWEEP)] + args("dask", 8, 0.5, "--scheduler", cluster.address),
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 120
        while len(list((tmp_path / "dask" / "cases").glob("x*.json"))) < 2:
            assert runner.poll() is None and time.monotonic() < deadline, runner.stderr.read()
            time.sleep(0.02)
        cluster.kill_worker(0)
        out, err = runner.communicate(timeout=240)
    finally:
        if runner.poll() is None:
            runner.kill()
            runner.wait()
    assert runner.returncode == 0, out + err
    assert len(list((tmp_path / "dask" / "cases").glob("x*.json"))) == 16
    assert (tmp_path / "dask" / "metrics.csv").read_bytes() == local_metrics(tmp_path, 8, 0.5)


def test_workers_with_another_master_build_are_refused(built, tmp_path, master):
    with LoopbackCluster(
        2, log_dir=str(tmp_path), worker_env={1: {"AEROWRENCH_COSIM": str(master.path)}}
    ) as c:
        proc = run_sweep(args("dask", 2, 0.2, "--scheduler", c.address), tmp_path)
    assert proc.returncode == 2
    assert "the Dask workers run different aerowrench masters" in proc.stderr
    assert str(master.path) in proc.stderr and str(COSIM) in proc.stderr
    assert master.runs() == []


def test_no_scheduler_is_a_message(built, tmp_path):
    from aerowrench.loopback_cluster import free_port

    proc = run_sweep(
        args(
            "dask",
            2,
            0.2,
            "--scheduler",
            f"tcp://127.0.0.1:{free_port()}",
            "--scheduler-timeout",
            2,
        ),
        tmp_path,
    )
    assert proc.returncode == 2 and "no Dask scheduler with workers there" in proc.stderr
    assert "Traceback" not in proc.stderr


def children(pid):
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid and fields[0] != "Z":
            found.append(int(stat.parent.name))
    return found


def test_sigterm_stops_the_masters_on_the_workers(built, tmp_path, cluster):
    runner = subprocess.Popen(
        [sys.executable, str(SWEEP)] + args("dask", 2, 300.0, "--scheduler", cluster.address),
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    workers = [w.pid for w in cluster.workers]
    try:
        deadline = time.monotonic() + 120
        while len([c for w in workers for c in children(w)]) < 2:  # 300 s cases: one on each worker
            assert runner.poll() is None and time.monotonic() < deadline, runner.stderr.read()
            time.sleep(0.05)
        runner.send_signal(signal.SIGTERM)
        out, err = runner.communicate(timeout=60)
    finally:
        if runner.poll() is None:
            runner.kill()
            runner.wait()
    assert runner.returncode == 128 + signal.SIGTERM, err
    deadline = time.monotonic() + 10
    while any(children(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert [c for w in workers for c in children(w)] == []
    assert list((tmp_path / "dask" / "cases").glob("x*.json")) == []
