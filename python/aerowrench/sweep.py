"""Parameter sweeps over the bundled master: one or two swept parameters, several seeds, cases
run on a local pool or a Dask cluster, each finished case stored under its identity so that a
rerun with the same inputs reuses it and any change runs it again.

The sweep's folder holds study.json (its specification: a folder of another one is refused),
cases/<case>.json (finished cases), and, once every case has finished, metrics.csv (one row per
case, in case order) and the figures. SIGINT, SIGTERM and SIGHUP stop the running masters;
the cases that finished are kept and a rerun runs exactly the others.
"""

import contextlib
import json
import os
import signal
import uuid
from pathlib import Path

from . import case_identity, case_runner
from . import study as studies
from .case_store import CaseStore, replace_atomically, write_atomically
from .errors import SweepError
from .local_pool import LocalPool
from .progress import Progress
from .ssp_components import SystemFileError, design_components

INTERRUPTS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
SUMMARY_KEYS = ["case", "x", "y", "seed", "class", "last_good_time_s", "exit_code"]


class Interrupted(Exception):
    def __init__(self, signum):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


@contextlib.contextmanager
def interrupts_raise():
    """The first SIGINT, SIGTERM or SIGHUP raises Interrupted in the main thread, later ones are
    ignored while the runner stops. Installed explicitly: a non-interactive shell starts a
    background job with SIGINT ignored, and Python then installs no handler of its own."""
    raised = []

    def handler(signum, _frame):
        if not raised:
            raised.append(signum)
            raise Interrupted(signum)

    old = {s: signal.signal(s, handler) for s in INTERRUPTS}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


class Result:
    def __init__(self, records, summary, failures, interrupted):
        self.records, self.summary, self.failures, self.interrupted = (
            records,
            summary,
            failures,
            interrupted,
        )


def _read(path, what):
    try:
        return Path(path).read_bytes()
    except OSError as e:
        raise SweepError(f"{what} {path}: {e.strerror}") from None


def _inputs(study):
    system = _read(study["system"], "system")
    design = _read(study["design"], "design")
    try:
        json.loads(design)
    except ValueError as e:
        raise SweepError(f"design {study['design']}: not JSON ({e})") from None
    try:
        components = design_components(system, study["system"])
    except SystemFileError as e:
        raise SweepError(str(e)) from None
    if not components:
        raise SweepError(
            f"{study['system']}: no component has a 'design' parameter to take {study['design']}"
        )
    return system, design, components


def _backend(scheduler, scheduler_timeout_s, jobs, cosim, blobs, names, store, token):
    if scheduler:
        from .dask_backend import DaskCluster

        backend = DaskCluster(scheduler, blobs, names[0], names[1], token, scheduler_timeout_s)
        return backend, backend.master_sha256
    if not (Path(cosim).is_file() and os.access(cosim, os.X_OK)):
        raise SweepError(f"{cosim}: the master is not built (run scripts/build) or not executable")
    paths = case_runner.stage(blobs, store.work)
    backend = LocalPool(jobs, cosim, paths[names[0]], paths[names[1]], store.work, token)
    return backend, case_identity.sha256_file(cosim)


def run_study(study, out_dir, cosim, jobs=1, scheduler=None, outputs=(), scheduler_timeout_s=60.0):
    """Runs the cases of `study` not yet finished in `out_dir`, on `jobs` local masters or on the
    Dask scheduler at `scheduler`. `outputs`: (file name, function (records, path)) pairs written
    once every case has finished, besides metrics.csv."""
    system, design, components = _inputs(study)
    specs = studies.case_specifications(study, components)
    hashes = {
        "system": case_identity.sha256_bytes(system),
        "design": case_identity.sha256_bytes(design),
    }
    names = (f"{hashes['system']}.ssp", f"{hashes['design']}.json")
    blobs = {names[0]: system, names[1]: design}
    store = CaseStore(out_dir)
    store.open(study)
    token = uuid.uuid4().hex
    backend, interrupted, failures, identities, progress = None, None, [], {}, None
    try:
        with interrupts_raise():
            try:
                backend, master_sha = _backend(
                    scheduler, scheduler_timeout_s, jobs, cosim, blobs, names, store, token
                )
                identities = {
                    s["case"]: case_identity.case_identity(s, hashes, master_sha) for s in specs
                }
                todo = [s for s in specs if store.load(s["case"], identities[s["case"]]) is None]
                if todo:
                    store.remove_outputs(["metrics.csv"] + [name for name, _ in outputs])
                progress = Progress(len(specs), len(specs) - len(todo))
                backend.submit((s, identities[s["case"]]) for s in todo)
                _collect(backend, store, identities, progress, failures)
            except Interrupted as e:
                interrupted = e.signum
                if backend:
                    backend.stop()
                    _collect(backend, store, identities, progress, failures)
            finally:
                if backend:
                    backend.close()
                if progress:
                    progress.close()
        records = [store.load(s["case"], identities.get(s["case"])) for s in specs]
        complete = all(records) and interrupted is None
        if complete:
            write_summary(records, store.folder / "metrics.csv")
            for name, write in outputs:
                replace_atomically(store.folder / name, lambda tmp: write(records, tmp))
        done = [r for r in records if r]
        summary = progress.summary(done) if progress else ""
        return Result(records if complete else None, summary, failures, interrupted)
    finally:
        store.close()


def _collect(backend, store, identities, progress, failures):
    for case, finished, record in backend.results():
        if finished:
            store.save(record, identities[case["case"]])
            progress.finished(record)
        else:
            failures.append(record)
            progress.failed_to_run(record)


def summary_text(records):
    """metrics.csv: the fixed columns, every metric (sorted), the master's message (quoted)."""
    extra = sorted({k for r in records for k in r} - set(SUMMARY_KEYS) - {"message", "identity"})
    lines = [",".join(SUMMARY_KEYS + extra + ["message"])]
    for r in records:
        values = [r.get(k) for k in SUMMARY_KEYS + extra]
        text = ["" if v is None else (repr(v) if isinstance(v, float) else str(v)) for v in values]
        lines.append(",".join(text + ['"' + r.get("message", "").replace('"', "'") + '"']))
    return "\n".join(lines) + "\n"


def write_summary(records, path):
    write_atomically(path, summary_text(records))
