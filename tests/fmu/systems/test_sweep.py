"""scripts/sweep on a built system: deterministic, resumable, and a diverging case is recorded
without losing the others."""

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

SOURCE = Path(os.environ.get("AEROWRENCH_SOURCE_DIR", Path(__file__).resolve().parents[3]))
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", SOURCE / "build"))

STUDY = {
    "name": "delay_check",
    "system": "tf_tracking",
    "design": str(SOURCE / "design/designs/tognon_n7_optimised.json"),
    "stop": 4.0,
    "seeds": 2,
    "axes": [{"label": "plant motor command delay [s]", "values": [0.0, 0.1]}],
    "set": {"plant.motor_delay": "x"},
    "fixed": {"plant.noise_position_sigma": 0.01},
}


def sweep(study_file, out):
    proc = subprocess.run(
        [
            sys.executable,
            str(SOURCE / "scripts/sweep"),
            "--study",
            str(study_file),
            "--out",
            str(out),
            "--jobs",
            "2",
        ],
        capture_output=True,
        text=True,
        timeout=600,
        env=dict(os.environ, AEROWRENCH_BUILD_DIR=str(BUILD)),
    )
    assert proc.returncode == 0, proc.stderr
    return {r["case"]: r for r in csv.DictReader(open(out / "metrics.csv"))}


def test_sweep_is_deterministic_resumable_and_keeps_diverged_cases(tmp_path):
    study_file = tmp_path / "study.json"
    study_file.write_text(json.dumps(STUDY))
    first = sweep(study_file, tmp_path / "a")
    assert sorted(first) == ["x000_s1", "x000_s2", "x001_s1", "x001_s2"]
    for seed in ("s1", "s2"):
        assert first[f"x000_{seed}"]["class"] == "stable"
        diverged = first[f"x001_{seed}"]
        assert diverged["class"] == "diverged"
        assert 1.0 < float(diverged["last_good_time_s"]) < 4.0
    # The noise seed matters, and the same seed gives the same bytes.
    assert first["x000_s1"]["e_p_mean_m2"] != first["x000_s2"]["e_p_mean_m2"]
    sweep(study_file, tmp_path / "b")
    assert (tmp_path / "a/metrics.csv").read_bytes() == (tmp_path / "b/metrics.csv").read_bytes()
    # A rerun skips finished cases and redoes only a missing one.
    cases = tmp_path / "a/cases"
    kept = {p.name: p.stat().st_mtime_ns for p in cases.glob("*.json") if p.name != "x001_s2.json"}
    (cases / "x001_s2.json").unlink()
    before = (tmp_path / "a/metrics.csv").read_bytes()
    sweep(study_file, tmp_path / "a")
    assert {
        p.name: p.stat().st_mtime_ns for p in cases.glob("*.json") if p.name != "x001_s2.json"
    } == kept
    assert (cases / "x001_s2.json").exists()
    assert (tmp_path / "a/metrics.csv").read_bytes() == before
    assert (tmp_path / "a/delay_check.png").stat().st_size > 0
