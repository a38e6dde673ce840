#!/usr/bin/env python3
"""Writes a zip archive (an FMU or an SSP) from files under a directory, reproducibly: entries in
sorted order with a fixed timestamp. Entries under a --store prefix are stored uncompressed, so
that a master unzipping them at every start copies instead of inflating (the shared libraries
of an FMU, the FMUs inside an SSP); everything else is deflated.

usage: write_zip.py OUT.zip DIR [--store PREFIX]... ENTRY...
An ENTRY is a file or a directory (taken with everything below it), relative to DIR.
"""

import argparse
import os
import sys
import zipfile

TIMESTAMP = (1980, 1, 1, 0, 0, 0)


def files_of(root, entry):
    path = os.path.join(root, entry)
    if os.path.isfile(path):
        return [entry]
    if not os.path.isdir(path):
        sys.exit("write_zip.py: %s does not exist" % path)
    found = []
    for directory, subdirs, names in os.walk(path):
        subdirs.sort()
        found += [os.path.relpath(os.path.join(directory, n), root) for n in sorted(names)]
    return found


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("root")
    p.add_argument("--store", action="append", default=[], metavar="PREFIX")
    p.add_argument("entries", nargs="+")
    a = p.parse_args()
    names = [n.replace(os.sep, "/") for e in a.entries for n in files_of(a.root, e)]
    partial = a.out + ".partial"
    try:
        write_entries(partial, a.root, names, a.store)
    except BaseException:
        if os.path.exists(partial):
            os.remove(partial)
        raise
    os.replace(partial, a.out)


def write_entries(partial, root, names, store):
    with zipfile.ZipFile(partial, "w") as z:
        for name in names:
            info = zipfile.ZipInfo(name, TIMESTAMP)
            path = os.path.join(root, name)
            info.external_attr = (0o755 if os.access(path, os.X_OK) else 0o644) << 16
            stored = any(name.startswith(prefix) for prefix in store)
            info.compress_type = zipfile.ZIP_STORED if stored else zipfile.ZIP_DEFLATED
            with open(path, "rb") as f:
                z.writestr(info, f.read())


if __name__ == "__main__":
    main()
