"""scripts/fuzz-target on a toy libFuzzer binary: a crash and an input that is slow every time
fail the target, with the input in base64; an input that was slow only once (a stalled
machine) is reported and does not."""

import base64
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "fuzz-target"
TIMEOUT_S = 2


def plain_env(**extra):
    """The environment without the sanitizer stage's preloaded libasan: the toy and the script
    are uninstrumented programs."""
    env = {
        k: v
        for k, v in os.environ.items()
        if k not in ("LD_PRELOAD", "ASAN_OPTIONS", "AEROWRENCH_FUZZ_FLAGS")
    }
    env.update(extra)
    return env


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    clang = shutil.which("clang")
    assert clang, "clang is missing: scripts/install-deps installs it"
    out = tmp_path_factory.mktemp("toy") / "toy_fuzz_target"
    subprocess.run(
        [
            clang,
            "-g",
            "-fsanitize=fuzzer",
            "-o",
            str(out),
            str(Path(__file__).parent / "fuzz_target" / "toy_fuzz_target.c"),
        ],
        env=plain_env(),
        check=True,
    )
    return out


def run_target(toy, tmp_path, mode, sleep_ms):
    work = tmp_path / "work"
    (work / "corpus").mkdir(parents=True)
    (work / "corpus" / "slow").write_bytes(b"SLOW input")
    env = plain_env(
        TOY_MODE=mode,
        TOY_SLEEP_MS=str(sleep_ms),
        TOY_MARKER=str(tmp_path / "stalled"),
        AEROWRENCH_FUZZ_SECONDS="2",
        AEROWRENCH_FUZZ_TIMEOUT=str(TIMEOUT_S),
    )
    result = subprocess.run(
        [str(SCRIPT), str(toy), str(work)], env=env, capture_output=True, text=True, timeout=120
    )
    return result, work


def artifacts(work):
    return sorted(p.name.split("-")[0] for p in (work / "artifacts").iterdir())


def test_a_crashing_input_fails_and_is_printed_in_base64(toy, tmp_path):
    result, work = run_target(toy, tmp_path, "crash", 0)
    assert result.returncode == 1, result.stdout + result.stderr
    line = result.stdout
    assert line.startswith("toy_fuzz_target") and "FAILED" in line
    assert "    input: " + str(work / "artifacts" / "crash-") in line
    assert "    base64: " + base64.b64encode(b"SLOW input").decode() in line
    assert artifacts(work) == ["crash"]


def test_an_input_slow_every_time_fails_even_alone(toy, tmp_path):
    # 5 s against a 2 s timeout: libFuzzer stops at a timeout, and so does the run alone.
    result, work = run_target(toy, tmp_path, "slow", 5000)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "FAILED (exit " in result.stdout and "ALARM" in result.stdout
    assert "    fails alone too (see " + str(work / "recheck.log") + "): " in result.stdout
    assert "base64: " + base64.b64encode(b"SLOW input").decode() in result.stdout
    assert artifacts(work) == ["timeout"]
    assert "machine stall" not in result.stdout


def test_an_input_slow_only_once_is_a_stall_and_passes(toy, tmp_path):
    result, work = run_target(toy, tmp_path, "stall", 5000)
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.startswith("toy_fuzz_target")
    assert " ok\n    not the input's (machine stall): " in result.stdout
    assert f"took >= {TIMEOUT_S} s in the run, at most 0." in result.stdout
    assert (tmp_path / "stalled").exists()
    assert artifacts(work) == ["timeout"]


def test_a_quiet_target_is_ok_with_its_executions(toy, tmp_path):
    result, work = run_target(toy, tmp_path, "none", 0)
    assert result.returncode == 0, result.stdout + result.stderr
    name, executions, rate, verdict = result.stdout.split()
    assert name == "toy_fuzz_target" and verdict == "ok"
    assert int(executions) > 1000 and int(rate) > 0
    assert artifacts(work) == []


def test_a_missing_binary_is_a_usage_error(tmp_path):
    result = subprocess.run(
        [str(SCRIPT), str(tmp_path / "no_such_fuzzer"), str(tmp_path / "w")],
        env=plain_env(),
        capture_output=True,
        text=True,
        timeout=30,
    )
    assert result.returncode == 2
    assert result.stderr.startswith("usage: scripts/fuzz-target BINARY WORK [DICT]")
    assert not (tmp_path / "w").exists()
