"""Exit 0 when Python's lcm module is the release of the C library (pkg-config lcm), else 77
(CTest: skipped) naming both: PyPI may not offer that release (scripts/install-deps says so)."""

import subprocess
import sys
from importlib.metadata import PackageNotFoundError, version

library = subprocess.run(
    ["pkg-config", "lcm", "--modversion"], capture_output=True, text=True, check=True
).stdout.strip()
try:
    module = version("lcm")
except PackageNotFoundError:
    module = "not installed"
if module != library:
    print(f"Python lcm {module} differs from the library's {library} (pkg-config lcm)")
    sys.exit(77)
print(f"Python lcm {module} is the library's release")
