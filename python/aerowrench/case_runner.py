"""Runs one sweep case with the bundled master and measures it. The same function runs on the
local pool and on a Dask worker: it gets the case specification and the staged system and
design files, and returns a record.

A record is finished (it may be stored and reused) when the master completed the run (exit 0),
or when the plant or a controller ended it during a step (exit 1 with the FMU's message: the
case diverged). Everything else failed to run and is never stored: an interrupted master (exit
130 after SIGINT/SIGTERM), a killed one (SIGKILL, the OOM killer, SIGHUP), a usage error (exit
2, e.g. a misspelt parameter name), a failure before the first step (exit 1 from
instantiation or initialisation).
"""

import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
from pathlib import Path

from . import metrics

_STEP_ERROR = re.compile(r"^aerowrench-cosim: error: (\S+: fmi2DoStep\(.*)$", re.M)
_MASTER_ERROR = re.compile(r"^aerowrench-cosim: error: (.*)$", re.M)

_lock = threading.Lock()
_running = {}  # sweep token -> set of Popen
_stopped = set()


def stop_masters(token):
    """Terminates (SIGTERM) every master of the sweep `token` running in this process, and
    keeps new cases of that sweep from starting."""
    with _lock:
        _stopped.add(token)
        procs = list(_running.get(token, ()))
    for p in procs:
        try:
            p.terminate()
        except OSError:
            pass


def _launch(command, token):
    with _lock:
        if token in _stopped:
            return None
        # The master dies with this process (also after SIGKILL) instead of running on.
        prefix = ["setpriv", "--pdeathsig", "TERM", "--"] if shutil.which("setpriv") else []
        p = subprocess.Popen(
            prefix + command,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            stdin=subprocess.DEVNULL,
            text=True,
            errors="replace",
        )
        _running.setdefault(token, set()).add(p)
    return p


def _finish(p, token):
    try:
        _, err = p.communicate()
    finally:
        with _lock:
            _running[token].discard(p)
    return p.returncode, err


def failure_reason(code):
    if code == 2:
        return "usage error (exit 2)"
    if code == 130:
        return "interrupted (exit 130)"
    if code < 0:
        return f"killed by {signal.Signals(-code).name}"
    return f"failed (exit {code})"


def master_message(stderr):
    """The master's first error line (without its name), else the last line it printed."""
    errors = _MASTER_ERROR.findall(stderr)
    if errors:
        return errors[0]
    lines = stderr.strip().splitlines()
    return lines[-1] if lines else ""


def stage(blobs, folder):
    """Writes each {name: bytes} once into `folder` (atomically) and returns {name: path}."""
    paths = {}
    for name, data in blobs.items():
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.replace(tmp, path)
        paths[name] = path
    return paths


def runner_failure(case, error):
    """The unfinished record of a case whose runner itself failed (not the master)."""
    return {
        "case": case["case"],
        "failure": "the runner failed",
        "message": f"{type(error).__name__}: {error}",
    }


def master_command(cosim, system_path, design_path, case, csv_path):
    command = [
        cosim,
        system_path,
        "-o",
        csv_path,
        "--no-progress",
        "--output",
        ",".join(case["columns"]),
    ]
    for component in case["design_components"]:
        command += ["--set", f"{component}.design={design_path}"]
    return command + case["master_arguments"]


def measure(case, cols, design, returncode, message):
    """The record of a finished run from its CSV columns."""
    record = {
        "case": case["case"],
        "x": case["x"],
        "y": case["y"],
        "seed": case["seed"],
        "exit_code": returncode,
        "message": message,
    }
    if len(cols["time"]) > 1:
        tracking = metrics.tracking_metrics(
            cols, position_axes=case.get("position_axes") or (1, 2, 3)
        )
        record.update(metrics.public(tracking))
        record.update(metrics.rotor_metrics(cols, design))
        if case.get("contact_window"):
            record.update(
                metrics.contact_metrics(cols, case["contact_window"], case.get("contact_target_N"))
            )
        if case.get("failure_start_s") is not None:
            record.update(metrics.failure_metrics(cols, case["failure_start_s"], tracking))
        record["class"], record["last_good_time_s"] = metrics.classify(
            returncode == 0, case["stop"], cols, tracking
        )
    else:
        record["class"], record["last_good_time_s"] = "diverged", None
    return record


def run_case(case, cosim, system_path, design_path, work_dir, token):
    """Returns (finished, record). A finished record has the metrics; an unfinished one has
    'failure' (why) and 'message' (the master's). With case['keep_csv'] a finished record
    carries the master's CSV text under '_csv'."""
    fd, csv_path = tempfile.mkstemp(dir=work_dir, prefix=case["case"] + "-", suffix=".csv")
    os.close(fd)
    try:
        p = _launch(master_command(cosim, system_path, design_path, case, csv_path), token)
        if p is None:
            return False, {
                "case": case["case"],
                "failure": "not started (the sweep was stopped)",
                "message": "",
            }
        code, err = _finish(p, token)
        step_error = _STEP_ERROR.search(err) if code == 1 else None
        if code != 0 and not step_error:
            return False, {
                "case": case["case"],
                "failure": failure_reason(code),
                "message": master_message(err),
            }
        cols = metrics.load_csv(csv_path)
        with open(design_path) as f:
            design = json.load(f)
        record = measure(case, cols, design, code, step_error.group(1) if step_error else "")
        if case.get("keep_csv"):
            with open(csv_path) as f:
                record["_csv"] = f.read()
        return True, record
    finally:
        os.unlink(csv_path)
        # The master writes the CSV's CSVW metadata beside it (fmu/master/README.md).
        Path(csv_path + "-metadata.json").unlink(missing_ok=True)
