"""aerowrench-design's progress line: drawn on a terminal (a pty as stderr), with the restart
count and the kept design's cond(F); nothing at all when stderr is not a terminal."""

import json
import os
import pty
import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]
TOOL = os.environ.get(
    "AEROWRENCH_DESIGN_TOOL", str(REPO / "build/design/optimise/aerowrench-design")
)
CONFIG = REPO / "design" / "configs" / "tognon_n7.json"
RESTARTS = 3


def tognon(tmp_path, *extra):
    """The arguments of a short tognon run on the shipped n = 7 config, its design in tmp_path."""
    return [TOOL, "tognon", str(CONFIG), "--restarts", str(RESTARTS), "--workers", "2"] + [
        "--out",
        str(tmp_path / "design.json"),
        *extra,
    ]


def run_on_terminal(args):
    """Runs `args` with a pty as stderr; (exit code, what it wrote to the terminal)."""
    master, slave = pty.openpty()
    with open(os.devnull, "wb") as devnull:
        process = subprocess.Popen(args, stdout=devnull, stderr=slave, stdin=subprocess.DEVNULL)
    os.close(slave)
    written = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # EIO: the tool closed the terminal's last slave
            break
        if not chunk:
            break
        written += chunk
    os.close(master)
    return process.wait(timeout=300), written.decode()


@pytest.fixture(scope="module")
def tool():
    if not Path(TOOL).exists():
        pytest.fail(f"{TOOL} is not built")
    return TOOL


def test_terminal_line_names_the_restarts_and_the_kept_cond(tool, tmp_path):
    code, text = run_on_terminal(tognon(tmp_path))
    assert code == 0, text
    lines = text.replace("\r\n", "\n").split("\n")
    progress = [line for line in lines if "\r" in line or line.startswith("restart ")]
    assert len(progress) == 1, text  # one line, redrawn, then a newline
    final = progress[0].split("\r")[-1].rstrip()
    match = re.fullmatch(
        r"restart (\d+)/(\d+)  best cond\(F\) (\S+) \(restart (\d+)\)  elapsed \d+\.\d s", final
    )
    assert match, final
    design = json.loads((tmp_path / "design.json").read_text())
    assert int(match[1]) == int(match[2]) == RESTARTS
    assert match[3] == f"{design['analysis']['cond_F']:.5g}"
    assert int(match[4]) == design["provenance"]["best_restart"]


def test_no_progress_draws_nothing_on_a_terminal(tool, tmp_path):
    code, text = run_on_terminal(tognon(tmp_path, "--no-progress"))
    assert code == 0, text
    assert "\r" not in text.replace("\r\n", "\n")
    assert "restart " not in text


def test_not_a_terminal_stderr_is_the_same_with_and_without_no_progress(tool, tmp_path):
    runs = [
        subprocess.run(tognon(tmp_path, *extra), capture_output=True, timeout=300)
        for extra in ([], ["--no-progress"])
    ]
    assert [r.returncode for r in runs] == [0, 0], runs[0].stderr.decode()
    assert runs[0].stderr == runs[1].stderr
    assert b"\r" not in runs[0].stderr
