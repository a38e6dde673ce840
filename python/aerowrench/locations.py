"""Where this tree's build puts the bundled master and the shipped systems, and which system a
name or path means."""

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def build_dir():
    """$AEROWRENCH_BUILD_DIR, else build/ of this tree."""
    return Path(os.environ.get("AEROWRENCH_BUILD_DIR", ROOT / "build"))


def default_master():
    """$AEROWRENCH_COSIM, else the master of this tree's build."""
    if os.environ.get("AEROWRENCH_COSIM"):
        return os.environ["AEROWRENCH_COSIM"]
    return str(build_dir() / "fmu" / "master" / "aerowrench-cosim")


def systems_dir():
    """The built .ssp systems: <build>/systems."""
    return build_dir() / "systems"


def system_file(system):
    """The path of `system`: an existing .ssp or .ssd file, else the name of a shipped system
    (<build>/systems/<name>.ssp). FileNotFoundError names the system and what was looked for."""
    path = Path(system)
    if path.suffix in (".ssp", ".ssd"):
        if path.is_file():
            return path.resolve()
        raise FileNotFoundError(f"system '{system}': no such file ({path.resolve()})")
    built = systems_dir() / f"{system}.ssp"
    if "/" not in str(system) and built.is_file():
        return built
    shipped = sorted(p.stem for p in systems_dir().glob("*.ssp"))
    raise FileNotFoundError(
        f"system '{system}': neither an .ssp/.ssd file nor a shipped system in {systems_dir()}"
        + (f" (shipped: {', '.join(shipped)})" if shipped else " (none built: run scripts/build)")
    )
