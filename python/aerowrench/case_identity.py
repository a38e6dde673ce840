"""A case's identity: the SHA-256 of everything that decides its result.

That is the bytes of the system archive (with its FMUs) and of the design file, the master's
executable, the master's full argument list (every --set, --delay, seed, start/stop/step), the
metric settings and the metric definitions' version. Two cases with the same identity give the
same record; a change to any of these gives another identity, so the case is run again.
"""

import hashlib
import json

from . import metrics


def sha256_bytes(data):
    return hashlib.sha256(data).hexdigest()


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def canonical_json(value):
    """One text per value: sorted keys, no spaces, floats in their shortest round-trip form."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)


def case_identity(case, inputs, master_sha256):
    """`case`: the case specification a worker runs (see case_runner); `inputs`: {role: sha256}
    of the system and design bytes."""
    return sha256_bytes(
        canonical_json(
            {
                "case": case,
                "inputs": inputs,
                "master": master_sha256,
                "metrics_version": metrics.VERSION,
            }
        ).encode()
    )
