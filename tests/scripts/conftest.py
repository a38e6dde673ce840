"""Fixtures of the sweep tests: the built master and systems, scripts/sweep as a process, and a
master wrapper that logs every run (and can make one run end as a killed or interrupted master
would)."""

import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", REPO / "build"))
COSIM = BUILD / "fmu" / "master" / "aerowrench-cosim"
SYSTEMS = BUILD / "systems"
SWEEP = REPO / "scripts" / "sweep"
DESIGN = REPO / "design" / "designs" / "tognon_n7_optimised.json"


@pytest.fixture
def built():
    if not (COSIM.exists() and (SYSTEMS / "tf_tracking.ssp").exists()):
        pytest.fail(f"the master or the systems are not built under {BUILD} (run scripts/build)")


def motor_lag_sweep(out, stop, cases, *extra):
    """The arguments (text) of a tf_tracking sweep over `cases` motor time constants in
    0.02..0.04 s."""
    arguments = [
        "--system",
        "tf_tracking",
        "--design",
        DESIGN,
        "--param",
        f"plant.motor_time_constant=0.02:0.04:{cases}",
        "--stop",
        stop,
        "--out",
        out,
        *extra,
    ]
    return [str(a) for a in arguments]


def run_sweep(args, cwd, timeout=240, env=None, **kwargs):
    """scripts/sweep ARGS in `cwd`; CompletedProcess with text stdout/stderr."""
    full_env = dict(os.environ, AEROWRENCH_BUILD_DIR=str(BUILD), **(env or {}))
    return subprocess.run(
        [sys.executable, str(SWEEP)] + [str(a) for a in args],
        cwd=cwd,
        env=full_env,
        capture_output=True,
        text=True,
        timeout=timeout,
        **kwargs,
    )


class LoggingMaster:
    """An executable that appends its arguments to a log and runs the real master. With
        FAIL_AT=N and FAIL_MODE, run N ends instead as: exit130 (interrupted), kill (SIGKILL, as the
        OOM killer does), hup (SIGHUP), usage (a misspelt parameter: the real master's exit 2),
        initfail (a design the plant cannot open: exit 1 before the first step). SLOW_S=T makes
    every run wait T seconds first."""

    def __init__(self, folder, real=COSIM):
        self.path = Path(folder) / "logging-master"
        self.log = Path(folder) / "master-runs.log"
        self.path.write_text(f"""#!/bin/bash
echo "$$ $*" >> '{self.log}'
n=$(wc -l < '{self.log}')
[ -z "$SLOW_S" ] || sleep "$SLOW_S"
if [ "$n" = "${{FAIL_AT:-0}}" ]; then
  case "$FAIL_MODE" in
    exit130) exit 130 ;;
    kill) kill -KILL $$ ;;
    hup) kill -HUP $$ ;;
    usage) exec '{real}' "$@" --set plant.motor_time_constnt=0.1 ;;
    initfail) exec '{real}' "$@" --set plant.design=/nonexistent/design.json ;;
  esac
fi
exec '{real}' "$@"
""")
        self.path.chmod(self.path.stat().st_mode | stat.S_IXUSR)

    def runs(self):
        """One line per run: 'PID ARGUMENTS'."""
        return self.log.read_text().splitlines() if self.log.exists() else []


@pytest.fixture
def master(tmp_path):
    return LoggingMaster(tmp_path)
