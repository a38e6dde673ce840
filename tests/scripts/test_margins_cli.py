"""aerowrench-margins and scripts/find_report_gains against closed forms of the single-axis loops
(the vehicle's attitude and translation decouple at hover) and the shipped report_gains preset."""

import csv
import io
import json
import math
import os
import subprocess
import sys

import pytest
from conftest import BUILD, DESIGN, REPO

from aerowrench.study import read_parameter_set

TOOL = BUILD / "controller" / "margins" / "aerowrench-margins"
PRESET = REPO / "fmu" / "systems" / "report_gains.ssv"
J, M = 0.03, 1.3  # the design's inertia and mass


def run(*args, check=True):
    if not TOOL.exists():
        pytest.fail(f"{TOOL} is not built (run scripts/build)")
    p = subprocess.run([str(TOOL), *map(str, args)], capture_output=True, text=True)
    if check:
        assert p.returncode == 0, p.stderr
    return p


def pid_delay_margin(inertia, kp, kd, ki):
    """Crossover |kp + j (kd w - ki / w)| = I w^2 by bisection; phase margin over crossover."""
    lo, hi = 1e-3, 1e4
    for _ in range(200):
        w = 0.5 * (lo + hi)
        if math.hypot(kp, kd * w - ki / w) > inertia * w * w:
            lo = w
        else:
            hi = w
    return math.atan2(kd * w - ki / w, kp) / w


def routh_lag_limit(inertia, kp, kd, ki):
    """I tau s^4 + I s^3 + kd s^2 + kp s + ki: tau < (kd - I ki / kp) / kp."""
    return (kd - inertia * ki / kp) / kp


def preset_gains():
    return read_parameter_set(PRESET)


def test_default_gains_margins_are_the_attitude_loops():
    out = json.loads(run("--design", DESIGN).stdout)
    assert out["stable"]
    delay = min(pid_delay_margin(J, 4.0, 1.0, 1.0), pid_delay_margin(M, 40.0, 20.0, 10.0))
    assert out["delay_margin_s"] == pytest.approx(delay, rel=1e-5)
    assert out["delay_margin_s"] == pytest.approx(0.043, abs=5e-4)  # the outside check
    assert out["lag_margin_s"] == pytest.approx(routh_lag_limit(J, 4.0, 1.0, 1.0), rel=1e-6)
    assert out["lag_margin_s"] == pytest.approx(0.248, abs=5e-4)
    assert out["delay_limiting_channel"].startswith("tau_B")
    assert [loop["loop"] for loop in out["loops"]] == ["position"] * 3 + ["attitude"] * 3
    assert out["loops"][0]["delay_margin_s"] == pytest.approx(
        pid_delay_margin(M, 40.0, 20.0, 10.0), rel=1e-5
    )


def test_csv_has_the_json_numbers():
    j = json.loads(run("--design", DESIGN, "--motor-time-constant", "0.03").stdout)
    rows = list(
        csv.DictReader(
            io.StringIO(
                run("--design", DESIGN, "--motor-time-constant", "0.03", "--format", "csv").stdout
            )
        )
    )
    assert rows[0]["scope"] == "interface" and rows[0]["stable"] == "true"
    assert float(rows[0]["delay_margin_s"]) == pytest.approx(j["delay_margin_s"], rel=1e-9)
    assert float(rows[0]["lag_margin_s"]) == pytest.approx(j["lag_margin_s"], rel=1e-9)
    assert [r["channel"] for r in rows[1:]] == [loop["channel"] for loop in j["loops"]]
    # A lag already in the loop leaves less delay.
    assert j["delay_margin_s"] < json.loads(run("--design", DESIGN).stdout)["delay_margin_s"]


def test_report_gains_preset_lands_on_the_report_findings():
    g = preset_gains()
    kp, kd, ki = (g[f"pose_{k}_attitude[1]"] for k in ("kp", "kd", "ki"))
    out = json.loads(run("--design", DESIGN, "--gains", PRESET).stdout)
    assert out["pose_gains"]["kp_attitude"] == [kp] * 3
    assert out["lag_margin_s"] == pytest.approx(routh_lag_limit(J, kp, kd, ki), rel=1e-6)
    assert out["delay_margin_s"] == pytest.approx(pid_delay_margin(J, kp, kd, ki), rel=1e-5)
    assert out["lag_margin_s"] == pytest.approx(0.100, rel=5e-3)  # tech. report Sec. D
    assert out["delay_margin_s"] == pytest.approx(0.070, rel=5e-3)  # tech. report Sec. E
    # --set after --gains wins.
    out = json.loads(
        run("--design", DESIGN, "--gains", PRESET, "--set", "pose_kd_attitude[1]=1.0").stdout
    )
    assert out["pose_gains"]["kd_attitude"] == [1.0, kd, kd]


def test_find_report_gains_reproduces_the_preset():
    p = subprocess.run(
        [sys.executable, str(REPO / "scripts" / "find_report_gains")],
        capture_output=True,
        text=True,
        env={**os.environ, "AEROWRENCH_BUILD_DIR": str(BUILD)},
    )
    assert p.returncode == 0, p.stderr
    found = json.loads(p.stdout)
    assert found["lag_margin_s"] == pytest.approx(0.1, rel=1e-6)
    assert found["delay_margin_s"] == pytest.approx(0.07, rel=1e-6)
    g = preset_gains()
    for k in ("kp", "kd", "ki"):
        assert g[f"pose_{k}_attitude[1]"] == pytest.approx(found[f"{k}_attitude"], rel=5e-4)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--set", "pose_kq_attitude[1]=2"], "pose_kq_attitude[1]"),
        (["--set", "pose_kp_attitude[4]=2"], "pose_kp_attitude[4]"),
        (["--set", "pose_kp_attitude[1]=fast"], "not a finite number"),
        (["--set", "controller=hybrid"], "hybrid"),
        (["--set", "allocator=magic"], "allocator"),
        (["--delay", "-1"], "--delay"),
        (["--format", "xml"], "--format"),
        (["--gains", "/nonexistent.ssv"], "/nonexistent.ssv"),
        (["--bogus", "1"], "--bogus"),
    ],
)
def test_bad_input_is_refused_naming_the_cause(args, message):
    p = run("--design", DESIGN, *args, check=False)
    assert p.returncode == 2
    assert message in p.stderr
    assert p.stdout == ""


def test_missing_design_and_unreadable_design(tmp_path):
    p = run(check=False)
    assert p.returncode == 2 and "--design" in p.stderr
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    p = run("--design", bad, check=False)
    assert p.returncode == 2 and str(bad) in p.stderr


def test_no_attitude_damping_gives_an_unstable_loop():
    out = json.loads(run("--design", DESIGN, "--set", "pose_kd_attitude[1]=0").stdout)
    assert out["stable"] is False  # J s^3 + kp s + ki lacks s^2: not Hurwitz
    assert out["delay_margin_s"] == 0.0
