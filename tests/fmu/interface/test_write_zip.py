"""fmu/glue/write_zip.py, which packs the FMUs and the SSPs: reproducible bytes, the --store
prefixes stored uncompressed, the rest deflated, and no half-written archive on an error."""

import subprocess
import sys
import zipfile

from conftest import SOURCE_DIR

WRITE_ZIP = SOURCE_DIR / "fmu" / "glue" / "write_zip.py"


def write_zip(out, root, *args):
    return subprocess.run(
        [sys.executable, str(WRITE_ZIP), str(out), str(root), *args], capture_output=True, text=True
    )


def test_archives_are_reproducible_and_store_only_the_given_prefixes(tmp_path):
    root = tmp_path / "stage"
    (root / "binaries" / "linux64").mkdir(parents=True)
    (root / "binaries" / "linux64" / "x.so").write_bytes(b"\x7fELF" + b"a" * 4000)
    (root / "doc.txt").write_text("b" * 4000)
    for name in ("one.zip", "two.zip"):
        assert (
            write_zip(
                tmp_path / name, root, "--store", "binaries/", "binaries", "doc.txt"
            ).returncode
            == 0
        )
    assert (tmp_path / "one.zip").read_bytes() == (tmp_path / "two.zip").read_bytes()
    with zipfile.ZipFile(tmp_path / "one.zip") as z:
        info = {i.filename: i for i in z.infolist()}
        assert sorted(info) == ["binaries/linux64/x.so", "doc.txt"]
        assert info["binaries/linux64/x.so"].compress_type == zipfile.ZIP_STORED
        assert info["binaries/linux64/x.so"].compress_size == 4004
        assert info["doc.txt"].compress_type == zipfile.ZIP_DEFLATED
        assert info["doc.txt"].compress_size < 100
        assert all(i.date_time == (1980, 1, 1, 0, 0, 0) for i in info.values())
        assert z.read("doc.txt") == b"b" * 4000


def test_a_missing_entry_is_an_error_naming_it_and_leaves_no_file(tmp_path):
    (tmp_path / "stage").mkdir()
    proc = write_zip(tmp_path / "out.zip", tmp_path / "stage", "absent.txt")
    assert proc.returncode != 0
    assert "absent.txt does not exist" in proc.stderr
    assert not (tmp_path / "out.zip").exists() and not (tmp_path / "out.zip.partial").exists()
