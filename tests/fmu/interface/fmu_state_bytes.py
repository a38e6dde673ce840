"""The serialised FMU state of the built FMUs, read and patched as bytes: the glue's header
(magic, model identifier, GUID, call state, start time, time, built flag, last step status,
every variable value by value reference, the strings), the model's own part, and a checksum
(FNV-1a 64 of every byte before it, native byte order). The checksum is recomputed here."""

import struct

FNV_OFFSET = 14695981039346656037
FNV_PRIME = 1099511628211
CHECKSUM_SIZE = 8


def fnv1a64(data):
    h = FNV_OFFSET
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


def reseal(data):
    """The bytes with a checksum that matches them."""
    body = bytes(data[:-CHECKSUM_SIZE])
    return body + struct.pack("<Q", fnv1a64(body))


class StateLayout:
    """Offsets in one serialised state: `values` (the doubles by value reference), `model` (the
    first byte of the model's part)."""

    def __init__(self, data):
        at = 0
        for _ in range(3):  # magic, model identifier, GUID
            (n,) = struct.unpack_from("<Q", data, at)
            at += 8 + n
        at += 4 + 8 + 8 + 1 + 4  # call state, start time, time, built flag, step status
        (count,) = struct.unpack_from("<Q", data, at)
        self.values = at + 8
        at = self.values + 8 * count
        (strings,) = struct.unpack_from("<Q", data, at)
        at += 8
        for _ in range(strings):
            (n,) = struct.unpack_from("<Q", data, at)
            at += 8 + n
        self.model = at

    def value_at(self, vr):
        return self.values + 8 * vr


def patched(data, offset, fmt, *values):
    """A resealed copy of `data` with struct `fmt` packed at `offset`."""
    out = bytearray(data)
    struct.pack_into(fmt, out, offset, *values)
    return reseal(out)
