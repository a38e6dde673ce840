"""plot_rotor_speed_comparison.py: the peak speed and the time above the first design's w_max
of each run, against a hand-made run whose speeds are known."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "plot_rotor_speed_comparison.py"
C_F = 2.0e-5


def write_run(tmp_path, name, speeds_hz, f_max_hz):
    """A CSV with `plant.thrust[i]` for the given speed traces and a design with w_max f_max."""
    t = np.linspace(0.0, 1.0, len(speeds_hz[0]))
    header = ["time"] + [f"plant.thrust[{i + 1}]" for i in range(len(speeds_hz))]
    data = np.column_stack([t] + [C_F * (2 * np.pi * np.asarray(s)) ** 2 for s in speeds_hz])
    csv = tmp_path / f"{name}.csv"
    np.savetxt(csv, data, delimiter=",", header=",".join(header), comments="", fmt="%.17g")
    rotor = {
        "thrust_coefficient": C_F,
        "thrust_min": C_F * (2 * np.pi * 16.0) ** 2,
        "thrust_max": C_F * (2 * np.pi * f_max_hz) ** 2,
    }
    design = tmp_path / f"{name}.json"
    design.write_text(
        json.dumps({"name": name, "rotors": [rotor] * len(speeds_hz), "analysis": {"cond_F": 3.5}})
    )
    return [str(csv), str(design)]


def test_peaks_and_time_above_the_first_designs_limit(tmp_path):
    optimised = write_run(tmp_path, "opt", [[20, 90, 100, 60], [30, 30, 30, 30]], 130.0)
    # the second run is above 130 Hz in 2 of its 4 samples (one rotor or the other)
    other = write_run(tmp_path, "nonopt", [[150, 90, 100, 60], [30, 30, 400, 30]], 1000.0)
    out = tmp_path / "speeds.png"
    p = subprocess.run(
        [sys.executable, str(SCRIPT), str(out)] + optimised + other,
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0] == "opt: cond(F) 3.5, peak rotor speed 100.0 Hz, above 130 Hz 0.000 of the time"
    assert lines[1] == (
        "nonopt: cond(F) 3.5, peak rotor speed 400.0 Hz, above 130 Hz 0.500 of the time"
    )
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_an_odd_argument_list_is_a_usage_error(tmp_path):
    p = subprocess.run(
        [sys.executable, str(SCRIPT), str(tmp_path / "x.png"), "only.csv"],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 1 and p.stderr.startswith("usage: plot_rotor_speed_comparison.py")


def test_a_run_without_thrusts_or_a_design_without_analysis_is_refused_by_name(tmp_path):
    good = write_run(tmp_path, "opt", [[20, 90], [30, 30]], 130.0)
    no_thrust = tmp_path / "short.csv"
    no_thrust.write_text("time,plant.thrust[1]\n0,1\n")
    bare = tmp_path / "bare.json"
    bare.write_text(json.dumps({"name": "bare", "rotors": []}))
    for args, message in (
        ([str(no_thrust), good[1]], "short.csv: no column plant.thrust[2]"),
        ([good[0], str(bare)], "bare.json: not a design file with rotors and an analysis"),
    ):
        p = subprocess.run(
            [sys.executable, str(SCRIPT), str(tmp_path / "x.png")] + good + args,
            capture_output=True,
            text=True,
        )
        assert p.returncode == 1 and message in p.stderr, p.stderr
        assert not (tmp_path / "x.png").exists()
