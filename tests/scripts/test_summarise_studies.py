"""summarise_studies.py: simulated thresholds next to aerowrench-margins' predictions."""

import csv
import json
import os
import subprocess
import sys

import pytest
from conftest import BUILD, REPO

SUMMARISE = REPO / "scripts" / "summarise_studies.py"
TOOL = BUILD / "controller" / "margins" / "aerowrench-margins"


def study_folder(root, name, xs, classes, predicted, fixed=None):
    folder = root / name
    folder.mkdir()
    study = {
        "name": name,
        "title": "t",
        "system": "tf_tracking",
        "design": str(REPO / "design" / "designs" / "tognon_n7_optimised.json"),
        "axes": [{"label": "motor time constant [s]", "values": xs}],
        "set": {"plant.motor_time_constant": "x"},
        "predicted": predicted,
    }
    if fixed:
        study["fixed"] = fixed
    (folder / "study.json").write_text(json.dumps(study))
    with open(folder / "metrics.csv", "w", newline="") as f:
        w = csv.DictWriter(f, ["case", "x", "class", "e_p_mean_m2", "max_attitude_angle_deg"])
        w.writeheader()
        for i, (x, c) in enumerate(zip(xs, classes)):
            w.writerow(
                {
                    "case": f"x{i:03d}_s1",
                    "x": x,
                    "class": c,
                    "e_p_mean_m2": 1e-6,
                    "max_attitude_angle_deg": 0.1,
                }
            )
    return folder


def summarise(root):
    if not TOOL.exists():
        pytest.fail(f"{TOOL} is not built (run scripts/build)")
    p = subprocess.run(
        [sys.executable, str(SUMMARISE), str(root)],
        capture_output=True,
        text=True,
        env={**os.environ, "AEROWRENCH_BUILD_DIR": str(BUILD)},
    )
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_prediction_inside_the_simulated_bracket_agrees(tmp_path):
    study_folder(
        tmp_path,
        "lag",
        [0.2, 0.24, 0.26, 0.3],
        ["stable", "stable", "growing", "diverged"],
        {"margin": "lag"},
    )
    out = summarise(tmp_path)
    assert "stable at 0.24, growing at 0.26" in out
    assert "Predicted lag margin (aerowrench-margins, linearised at hover): 0.2481 s." in out
    assert "agree within 10 %" in out and "NOT" not in out


def test_disagreement_is_said_with_the_reason(tmp_path):
    study_folder(
        tmp_path,
        "lag",
        [0.1, 0.15],
        ["stable", "growing"],
        {"margin": "lag", "why": "Because of the test."},
    )
    out = summarise(tmp_path)
    assert "do NOT agree within 10 % (midpoint 0.125, 49.6 % off). Because of the test." in out


def test_preset_gains_reach_the_margin_tool(tmp_path):
    fixed = {
        f"controller.pose_{k}_attitude[{i}]": v
        for k, v in (("kp", 3.223), ("kd", 0.349), ("ki", 2.864))
        for i in (1, 2, 3)
    }
    study_folder(
        tmp_path, "delay", [0.06, 0.075], ["stable", "oscillating"], {"margin": "delay"}, fixed
    )
    out = summarise(tmp_path)
    assert "Predicted delay margin (aerowrench-margins, linearised at hover): 0.07 s." in out


def test_studies_without_a_prediction_say_why(tmp_path):
    study_folder(
        tmp_path,
        "noise",
        [0.0, 1.0],
        ["stable", "stable"],
        {"margin": "none", "why": "noise does not enter the loop."},
    )
    out = summarise(tmp_path)
    assert "Stable over the whole range of motor time constant [s] (up to 1)." in out
    assert "Predicted: none, noise does not enter the loop." in out
