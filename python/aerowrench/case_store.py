"""A sweep's folder: one runner at a time (a lock), one sweep specification (study.json), and
one file per finished case (cases/<case>.json, with its identity), every file written
atomically so that a runner killed at any moment leaves only whole files behind."""

import errno
import fcntl
import json
import os
import shutil
import tempfile
from pathlib import Path

from .errors import SweepError

# Keys of a study that only label the figures: changing them does not make another sweep.
COSMETIC_KEYS = ("title", "predicted", "parameter_sets")  # parameter sets are in "fixed"
# Marks a study.json written with case identities; a folder of the runner before them has no
# case with an identity, so it is taken over without reusing any of its cases.
FORMAT_KEY, FORMAT = "sweep_format", "aerowrench-sweep/2"
_UMASK = os.umask(0o022)
os.umask(_UMASK)


def write_atomically(path, data):
    """Writes bytes or text to `path` through a temporary file in the same folder and a rename:
    readers see the old file or the new one, never a part."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix="." + path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            os.fchmod(f.fileno(), 0o666 & ~_UMASK)
            f.write(data.encode() if isinstance(data, str) else data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
    dir_fd = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)


def replace_atomically(path, write):
    """Calls write(temporary path) (same folder and suffix as `path`), then renames it to `path`."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(
        dir=path.parent, prefix="." + path.stem + ".", suffix=".tmp" + path.suffix
    )
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def specification(study):
    """What makes two sweeps the same sweep: the study without its labels."""
    spec = {k: v for k, v in study.items() if k not in COSMETIC_KEYS + (FORMAT_KEY,)}
    spec["axes"] = [{k: v for k, v in a.items() if k != "label"} for a in study["axes"]]
    return spec


def _differences(a, b):
    return sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))


class CaseStore:
    def __init__(self, folder):
        self.folder = Path(folder)
        self.cases = self.folder / "cases"
        self.work = self.folder / ".work"
        self._lock_file = None

    def open(self, study):
        """Locks the folder and binds it to the study's specification (SweepError when another
        runner holds it or it holds another sweep), then removes what a killed runner left."""
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            self._lock()
            saved = self.folder / "study.json"
            if saved.exists():
                try:
                    old = json.loads(saved.read_text())
                except ValueError as e:
                    raise SweepError(
                        f"{saved}: unreadable ({e}); remove the folder or choose another --out"
                    )
                differ = _differences(specification(old), specification(study))
                if old.get(FORMAT_KEY) == FORMAT and differ:
                    raise SweepError(
                        f"{self.folder} holds the cases of another sweep specification (it differs in: "
                        f"{', '.join(differ)}); give this sweep its own folder with --out"
                    )
            elif any(p.name != ".lock" for p in self.folder.iterdir()):
                raise SweepError(
                    f"{self.folder} is not empty and holds no sweep (no study.json); "
                    "give the sweep an empty or new folder with --out"
                )
            self.cases.mkdir(exist_ok=True)
            for tmp in list(self.folder.glob(".*.tmp*")) + list(self.cases.glob(".*.tmp*")):
                tmp.unlink()
            shutil.rmtree(self.work, ignore_errors=True)
            self.work.mkdir()
            write_atomically(
                saved,
                json.dumps(dict(study, **{FORMAT_KEY: FORMAT}), indent=1, sort_keys=True) + "\n",
            )
        except OSError as e:
            raise SweepError(f"{self.folder}: {e.strerror or e}") from None

    def _lock(self):
        self._lock_file = open(self.folder / ".lock", "a+")
        try:
            fcntl.flock(self._lock_file, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as e:
            if e.errno not in (errno.EAGAIN, errno.EACCES):
                raise
            self._lock_file.seek(0)
            holder = self._lock_file.read().strip() or "?"
            self._lock_file.close()
            self._lock_file = None
            raise SweepError(
                f"{self.folder}: another sweep runs on this folder (pid {holder}); "
                "wait for it or choose another --out"
            ) from None
        self._lock_file.truncate(0)
        self._lock_file.write(f"{os.getpid()}\n")
        self._lock_file.flush()

    def close(self):
        shutil.rmtree(self.work, ignore_errors=True)
        if self._lock_file:
            self._lock_file.close()
            self._lock_file = None

    def load(self, case, identity):
        """The stored record of `case` when it was run with this identity, else None."""
        try:
            record = json.loads((self.cases / f"{case}.json").read_text())
        except (OSError, ValueError):
            return None
        return record if record.get("identity") == identity else None

    def save(self, record, identity):
        """Stores a finished record; its CSV (record['_csv']) first, the record last."""
        csv_text = record.pop("_csv", None)
        if csv_text is not None:
            write_atomically(self.cases / f"{record['case']}.csv", csv_text)
        write_atomically(
            self.cases / f"{record['case']}.json",
            json.dumps(dict(record, identity=identity), sort_keys=True, indent=1),
        )

    def remove_outputs(self, names):
        """Removes derived files (metrics.csv, figures) that describe other inputs."""
        for name in names:
            (self.folder / name).unlink(missing_ok=True)
