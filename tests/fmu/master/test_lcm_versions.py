"""The LCM headers, library and lcm-gen of the build are one release, found here without CMake:
the header file read, pkg-config and the build's lcm-gen (AW_LCM_GEN) run."""

import os
import re
import subprocess
from pathlib import Path


def header_version():
    """X.Y.Z of lcm/lcm_version.h (LCM >= 1.4) or else lcm/lcm.h under pkg-config's includedir."""
    include = Path(pkg_config("--variable=includedir")) / "lcm"
    for name, fields in [
        ("lcm_version.h", ["VERSION_MAJOR", "VERSION_MINOR", "VERSION_PATCH"]),
        ("lcm.h", ["MAJOR_VERSION", "MINOR_VERSION", "MICRO_VERSION"]),
    ]:
        if (include / name).exists():
            text = (include / name).read_text()
            found = [re.search(rf"#define\s+LCM_{f}\s+(\d+)", text) for f in fields]
            if all(found):
                return ".".join(m[1] for m in found), include / name
    raise AssertionError(f"no LCM version in the headers under {include}")


def pkg_config(*args):
    return subprocess.run(
        ["pkg-config", "lcm", *args], capture_output=True, text=True, check=True
    ).stdout.strip()


def lcm_gen_version(lcm_gen):
    out = subprocess.run([lcm_gen, "--version"], capture_output=True, text=True, check=True)
    return re.search(r"\d+\.\d+\.\d+", out.stdout + out.stderr)[0]


def test_headers_library_and_lcm_gen_are_one_release():
    lcm_gen = os.environ.get("AW_LCM_GEN", "lcm-gen")
    header, header_file = header_version()
    library = pkg_config("--modversion")
    generator = lcm_gen_version(lcm_gen)
    assert header == library == generator, (
        f"headers {header} ({header_file}), library {library} (pkg-config), "
        f"lcm-gen {generator} ({lcm_gen})"
    )
