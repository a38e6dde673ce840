"""Sweep cases on an existing Dask distributed cluster (`--scheduler tcp://HOST:PORT`).

The system archive and the design travel to the workers as data (scattered once to every
worker, content-addressed), each task carries the specifications of a few cases, and each result comes
back to the submitting machine, which alone writes the sweep's folder: nothing needs a shared
file system. A worker runs the master of the aerowrench install it imports this module from
(locations.default_master); the SHA-256 of that master is part of every case's identity, so every
worker must run the same build: a worker with another one is refused.
"""

import atexit
import os
import shutil
import tempfile
import threading

from . import case_identity, case_runner, locations
from .errors import SweepError

_folder_lock = threading.Lock()
_folder = []
_master = {}
MAX_CASES_PER_TASK = 8


def worker_master():
    """(path, SHA-256) of this machine's master; runs on a worker."""
    if not _master:
        path = locations.default_master()
        if not os.access(path, os.X_OK):
            raise FileNotFoundError(
                f"no aerowrench master at {path} (build aerowrench on this worker, "
                "or set AEROWRENCH_COSIM)"
            )
        _master["path"], _master["sha256"] = path, case_identity.sha256_file(path)
    return _master["path"], _master["sha256"]


def _worker_folder():
    with _folder_lock:
        if not _folder:
            _folder.append(tempfile.mkdtemp(prefix="aerowrench-worker-"))
            atexit.register(shutil.rmtree, _folder[0], True)
        return _folder[0]


def run_on_worker(cases, system_name, design_name, blobs, token):
    """A task of a few cases: stages the system and design (once per worker), runs the cases,
    returns ([(finished, record)], the worker's master SHA-256)."""
    cosim, sha = worker_master()
    folder = _worker_folder()
    paths = case_runner.stage(blobs, folder)
    return [
        case_runner.run_case(case, cosim, paths[system_name], paths[design_name], folder, token)
        for case in cases
    ], sha


def chunks(items, threads):
    """Cases grouped so that each thread gets about four tasks: Dask's cost per task is then
    shared by several short cases, and a lost worker costs at most one group per thread."""
    size = max(1, min(MAX_CASES_PER_TASK, len(items) // (4 * max(threads, 1))))
    return [items[i : i + size] for i in range(0, len(items), size)]


class DaskCluster:
    def __init__(self, address, blobs, system_name, design_name, token, timeout_s=60):
        from distributed import Client

        try:
            self.client = Client(address, timeout=f"{timeout_s}s")
            self.client.wait_for_workers(1, timeout=timeout_s)
        except (OSError, TimeoutError) as e:
            raise SweepError(
                f"--scheduler {address}: no Dask scheduler with workers there ({e})"
            ) from None
        self.token, self.system_name, self.design_name = token, system_name, design_name
        found = self.client.run(worker_master, on_error="return")
        problems = {w: r for w, r in found.items() if isinstance(r, BaseException)}
        if problems:
            self.client.close()
            raise SweepError(
                "Dask workers that cannot run cases: "
                + "; ".join(f"{w}: {type(e).__name__}: {e}" for w, e in sorted(problems.items()))
                + " (start them with <aerowrench>/.venv/bin/dask worker, see the README)"
            )
        shas = {sha for _, sha in found.values()}
        if len(shas) != 1:
            self.client.close()
            raise SweepError(
                "the Dask workers run different aerowrench masters: "
                + "; ".join(f"{w}: {path} ({sha[:12]})" for w, (path, sha) in sorted(found.items()))
            )
        self.master_sha256 = shas.pop()
        self.blobs = self.client.scatter(blobs, broadcast=True, hash=True)
        self.pending = {}

    def submit(self, cases):
        threads = sum(self.client.nthreads().values())
        for group in chunks(list(cases), threads):
            key = "aerowrench-cases-" + case_identity.sha256_bytes(
                "".join(i for _, i in group).encode()
            )
            future = self.client.submit(
                run_on_worker,
                [c for c, _ in group],
                self.system_name,
                self.design_name,
                self.blobs,
                self.token,
                key=key,
                pure=False,
            )
            self.pending[future] = [c for c, _ in group]

    def results(self):
        from distributed import as_completed

        # Results are gathered in the background as tasks end; a lost or failed task yields its error.
        for future, result in as_completed(
            list(self.pending), with_results=True, raise_errors=False
        ):
            group = self.pending.pop(future)
            try:
                if future.status != "finished":
                    raise future.exception()
                outcomes, sha = result
                if sha != self.master_sha256:
                    message = f"a worker ran master {sha[:12]}, the sweep's cases are of {self.master_sha256[:12]}"
                    outcomes = [
                        (
                            False,
                            {
                                "case": c["case"],
                                "failure": "run by another master build",
                                "message": message,
                            },
                        )
                        for c in group
                    ]
            except Exception as e:
                outcomes = [(False, case_runner.runner_failure(c, e)) for c in group]
            for case, (finished, record) in zip(group, outcomes):
                yield case, finished, record

    def stop(self):
        self.client.run(case_runner.stop_masters, self.token, on_error="ignore")
        self.client.cancel(list(self.pending))
        self.pending.clear()

    def close(self):
        self.client.close()
