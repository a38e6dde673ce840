"""Rotor-failure studies: the post-failure metrics by hand, the shipped study files through
scripts/sweep, their summary table, and plot_failure.py on a small CSV."""

import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from conftest import BUILD, REPO, SWEEP

from aerowrench import metrics, study
from aerowrench.errors import SweepError

STUDIES = sorted((REPO / "scripts" / "studies").glob("rotor_failure*.json"))
PLOT = REPO / "scripts" / "plot_failure.py"


def failed_run(t_end=4.0, t_f=1.0, rotors=8, failed=3, aware=True):
    """Hover at the origin; from t_f rotor `failed` stops and the position error rises as
    0.1 (t - t_f) along x, the attitude error angle as 0.2 (t - t_f) rad about x."""
    t = np.round(np.arange(0.0, t_end + 1e-9, 0.01), 10)
    s = np.maximum(t - t_f, 0.0)
    cols = {"time": t}
    for i in range(3):
        cols[f"plant.true_p_W[{i + 1}]"] = 0.1 * s if i == 0 else 0 * t
        cols[f"controller.ref_p_W[{i + 1}]"] = 0 * t
    a = 0.2 * s
    for i, v in enumerate([np.cos(a / 2), np.sin(a / 2), 0 * t, 0 * t]):
        cols[f"plant.true_q_WB[{i + 1}]"] = v
        cols[f"controller.ref_q_WB[{i + 1}]"] = (1.0 if i == 0 else 0.0) + 0 * t
    for i in range(1, 13):
        live = i <= rotors
        down = (i == failed) & (t >= t_f)
        cols[f"plant.rotor_health[{i}]"] = np.where(down, 0.0, 1.0 if live else 0.0)
        cols[f"controller.rotor_health[{i}]"] = (
            cols[f"plant.rotor_health[{i}]"] if aware else np.full_like(t, 1.0 if live else 0.0)
        )
        cols[f"plant.rotor_speed[{i}]"] = np.where(down | (not live), 0.0, 2 * math.pi * 60.0)
    cols["plant.rotor_count"] = np.full_like(t, rotors)
    cols["controller.actuation_state"] = np.where((t > t_f) & aware, 1.0, 0.0)
    return cols


def test_post_failure_metrics_of_a_ramp():
    cols = failed_run()
    f = metrics.failure_metrics(cols, 1.0, metrics.tracking_metrics(cols))
    # Over 1..4 s: |e_p| = 0.1 s, max 0.3 m, RMS sqrt(mean s^2) = 0.1 * 3 / sqrt(3).
    assert f["post_failure_max_position_error_m"] == pytest.approx(0.3, abs=1e-12)
    assert f["post_failure_rms_position_error_m"] == pytest.approx(0.1 * math.sqrt(3), rel=1e-4)
    assert f["post_failure_max_attitude_angle_deg"] == pytest.approx(math.degrees(0.6), rel=1e-9)
    assert f["post_failure_rms_attitude_angle_deg"] == pytest.approx(
        math.degrees(0.2 * math.sqrt(3)), rel=1e-4
    )
    assert f["post_failure_actuation_state"] == 1 and f["full_actuation_kept"] is False
    # 0.1 s > 0.05 m (and 0.2 s > 0.1 rad) from the sample after s = 0.5 s.
    assert f["post_failure_tracking_kept_s"] == pytest.approx(0.5, abs=0.0101)
    unaware = failed_run(aware=False)
    g = metrics.failure_metrics(unaware, 1.0, metrics.tracking_metrics(unaware))
    assert g["post_failure_actuation_state"] == 0 and g["full_actuation_kept"] is True
    hover = failed_run(t_f=9.0)  # no failure within the run: tracking kept to its end
    h = metrics.failure_metrics(hover, 3.0, metrics.tracking_metrics(hover))
    assert h["post_failure_tracking_kept_s"] == pytest.approx(1.0)
    assert metrics.failure_metrics(cols, 9.0, metrics.tracking_metrics(cols)) == {
        "failure_start_s": 9.0
    }


@pytest.mark.parametrize("path", STUDIES, ids=lambda p: p.stem)
def test_the_shipped_failure_studies_sweep_failure_time_by_rotor(path, tmp_path):
    systems = tmp_path / "systems"
    systems.mkdir()
    raw = json.loads(path.read_text())
    (systems / f"{raw['system']}.ssp").write_bytes(b"")
    design = (path.parent / raw["design"]).resolve()
    if not design.is_file():
        pytest.skip(f"{design.name} not there yet")
    s = study.load_study_file(path, REPO, systems)
    n = len(json.loads(design.read_text())["rotors"])
    assert s["axes"][1]["values"] == list(range(1, n + 1))
    specs = study.case_specifications(s, ["plant", "controller"])
    assert len(specs) == len(s["axes"][0]["values"]) * n
    for spec in specs:
        args = spec["master_arguments"]
        assert f"plant.fault_start[1]={study.format_value(spec['x'])}" in args
        assert f"plant.fault_rotor[1]={int(spec['y'])}" in args
        assert "plant.fault_kind[1]=1" in args
        assert spec["failure_start_s"] == spec["x"]
        assert "controller.actuation_state" in spec["columns"]
        assert "plant.rotor_health[12]" in spec["columns"]


def test_a_failure_start_must_name_an_assignment():
    s = json.loads(STUDIES[0].read_text())
    s["failure_start"] = "plant.fault_start[2]"
    with pytest.raises(SweepError, match="failure_start must name"):
        study.check(s, "s")
    # A study without it keeps its cases (and their identities) as they were.
    s.pop("failure_start")
    spec = study.case_specifications(s, ["plant"])[0]
    assert "failure_start_s" not in spec and "controller.actuation_state" not in spec["columns"]


def test_scripts_sweep_runs_the_n7_failure_study(built, tmp_path):
    out = tmp_path / "rotor_failure_n7"
    p = subprocess.run(
        [sys.executable, str(SWEEP), "--study", str(REPO / "scripts/studies/rotor_failure_n7.json")]
        + ["--stop", "10.5", "--out", str(out), "--jobs", "2"],
        capture_output=True,
        text=True,
        timeout=240,
        env={**os.environ, "AEROWRENCH_BUILD_DIR": str(BUILD)},
    )
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader(open(out / "metrics.csv")))
    assert len(rows) == 3 * 7
    for r in rows:
        assert r["exit_code"] in ("0", "1") and r["class"] in metrics.CLASSES
        if float(r["x"]) <= 10.0:  # failed within the run: no 6 of the 7 are omniplus
            assert r["post_failure_actuation_state"] == "1" and r["full_actuation_kept"] == "False"
            assert float(r["post_failure_max_position_error_m"]) > 0.0
        else:  # t_f = 20 s is past the 10.5 s stop
            assert r["post_failure_actuation_state"] == ""
    assert (out / "rotor_failure_n7.png").read_bytes()[:4] == b"\x89PNG"
    table = subprocess.run(
        [sys.executable, str(REPO / "scripts/summarise_studies.py"), str(tmp_path)],
        capture_output=True,
        text=True,
        env={**os.environ, "AEROWRENCH_BUILD_DIR": str(BUILD)},
    )
    assert table.returncode == 0, table.stderr
    lines = [line for line in table.stdout.splitlines() if line.startswith("| 5 | 3 | diverged |")]
    assert len(lines) == 1 and lines[0].endswith("| 1 |"), table.stdout
    assert (
        "21 cases:" in table.stdout
        and "full actuation (actuation_state 0) after the failure in 0." in table.stdout
    )


def test_plot_failure_draws_the_runs_side_by_side(tmp_path):
    paths = []
    for name, cols in (("aware", failed_run()), ("unaware", failed_run(aware=False, rotors=7))):
        path = tmp_path / f"{name}.csv"
        names = list(cols)
        np.savetxt(path, np.column_stack([cols[k] for k in names]), delimiter=",", fmt="%.17g")
        path.write_text(",".join(names) + "\n" + path.read_text())
        paths.append(f"{name}={path}")
    out = tmp_path / "f.png"
    p = subprocess.run(
        [sys.executable, str(PLOT), str(out), *paths, "--failure-time", "1"],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    import matplotlib.image

    image = matplotlib.image.imread(out)
    assert image.shape[1] > image.shape[0] * 0.8  # two columns of panels
    sys.path.insert(0, str(REPO / "scripts"))
    import plot_failure

    assert plot_failure.rotor_count(failed_run(rotors=7)) == 7
    cols = failed_run(rotors=6)
    del cols["plant.rotor_count"]
    assert plot_failure.rotor_count(cols) == 6
    bad = subprocess.run([sys.executable, str(PLOT), str(out), "nolabel", "--failure-time", "1"])
    assert bad.returncode != 0
