"""threshold_plot through a real sweep of a small motor-lag study (the bundled master and the built
tf_tracking): the figure of the two cases bracketing the simulated threshold, rerun exactly."""

import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from conftest import BUILD, COSIM, DESIGN, REPO, SYSTEMS, run_sweep

from aerowrench import metrics, threshold_plot

SUMMARISE = REPO / "scripts" / "summarise_studies.py"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def motor_lag_study(root, name, values, stop, seeds=1):
    """scripts/studies/motor_lag.json over `values`, run by scripts/sweep into root/name."""
    if not (COSIM.exists() and (SYSTEMS / "tf_tracking.ssp").exists()):
        pytest.fail(f"the master or the systems are not built under {BUILD} (run scripts/build)")
    study = json.loads((REPO / "scripts" / "studies" / "motor_lag.json").read_text())
    study.update(name=name, design=str(DESIGN), stop=stop, seeds=seeds)
    study["axes"][0]["values"] = values
    path = root / f"{name}.json"
    path.write_text(json.dumps(study))
    p = run_sweep(["--study", path, "--out", root / "studies" / name, "--jobs", "2"], root)
    assert p.returncode == 0, p.stderr
    return root / "studies" / name


def read_rows(folder):
    with open(folder / "metrics.csv") as f:
        return list(csv.DictReader(f))


def summarise(studies):
    p = subprocess.run(
        [sys.executable, str(SUMMARISE), str(studies)],
        capture_output=True,
        text=True,
        env={**os.environ, "AEROWRENCH_BUILD_DIR": str(BUILD)},
        timeout=240,
    )
    assert p.returncode == 0, p.stderr
    return p.stdout


def threshold_of(rows):
    """(last stable x, first x not stable) over the worst class of the seeds, or None."""
    xs = sorted({float(r["x"]) for r in rows})
    worst = [metrics.worst(r["class"] for r in rows if float(r["x"]) == x) for x in xs]
    first = next((i for i, c in enumerate(worst) if c != "stable"), None)
    if first is None or first == 0:
        return None
    return xs[first - 1], xs[first]


@pytest.fixture(scope="module")
def lag(tmp_path_factory):
    """A study stable at 0.1 and 0.2 s and diverged at 0.4 and 0.6 s within 15 s, two seeds."""
    return motor_lag_study(tmp_path_factory.mktemp("lag"), "lag", [0.1, 0.2, 0.4, 0.6], 15.0, 2)


def test_the_figure_shows_the_reran_cases_that_bracket_the_threshold(lag, tmp_path):
    out = summarise(lag.parent)
    assert "Time series on both sides: lag_threshold.png\n" in out
    assert (lag / "lag_threshold.png").read_bytes()[:8] == PNG_SIGNATURE
    rows = read_rows(lag)
    bracket = threshold_of(rows)
    assert bracket == (0.2, 0.4), [(r["x"], r["seed"], r["class"]) for r in rows]
    expected = [r for x in bracket for r in rows if float(r["x"]) == x and r["seed"] == "1"]
    study = json.loads((lag / "study.json").read_text())
    sides = threshold_plot.write_figure(
        study, rows, *bracket, tmp_path / "figure.png", str(COSIM), tmp_path
    )
    assert [row["case"] for row, _, _ in sides] == [r["case"] for r in expected]
    assert (tmp_path / "figure.png").read_bytes()[:8] == PNG_SIGNATURE
    for row, record, path in sides:
        cols = metrics.load_csv(path)
        assert "plant.rotor_speed[7]" in cols
        measured = metrics.tracking_metrics(cols)["e_p_mean_m2"]
        assert math.isclose(measured, float(row["e_p_mean_m2"]), rel_tol=1e-9, abs_tol=0.0)
        assert record["class"] == row["class"]


def test_diverged_traces_are_not_clipped_and_an_early_end_is_marked(lag, tmp_path):
    rows = read_rows(lag)
    study = json.loads((lag / "study.json").read_text())
    chosen = threshold_plot.bracketing_rows(rows, 0.2, 0.4)
    design, runs = threshold_plot.rerun(study, chosen, str(COSIM), tmp_path)
    sides = [(row, record, metrics.load_csv(path)) for row, (record, path) in zip(chosen, runs)]
    peak = max(metrics.tracking_metrics(cols)["_e_p_norm"].max() for _, _, cols in sides)
    fig = threshold_plot.figure(study, design, sides)
    axes = np.array(fig.axes[:6]).reshape(3, 2)
    assert axes[0, 0].get_yscale() == "log"  # metres against millimetres
    assert axes[0, 1].get_ylim()[1] >= peak
    assert axes[0, 1].get_title().startswith("x = 0.4 (diverged)")
    assert axes[0, 0].get_title().startswith("x = 0.2 (stable)")
    threshold_plot.save(fig, tmp_path / "full.png")
    row, record, cols = sides[1]
    early = {k: v[cols["time"] <= 5.0] for k, v in cols.items()}
    record = dict(record, message="plant: fmi2DoStep(t = 5) ended the run")
    fig = threshold_plot.figure(study, design, [sides[0], (row, record, early)])
    axes = np.array(fig.axes[:6]).reshape(3, 2)
    assert axes[0, 1].get_xlim()[1] == 15.0
    texts = [t.get_text() for t in axes[0, 1].texts]
    assert any(t.startswith("run ended at t = 5 s") and "fmi2DoStep" in t for t in texts), texts
    for ax in axes[:, 1]:
        assert any(list(line.get_xdata()) == [5.0, 5.0] for line in ax.get_lines())
    threshold_plot.save(fig, tmp_path / "early.png")


def test_a_study_without_a_threshold_draws_no_figure(tmp_path):
    folder = motor_lag_study(tmp_path, "lag_stable", [0.05, 0.1], 15.0)
    assert {r["class"] for r in read_rows(folder)} == {"stable"}
    out = summarise(folder.parent)
    assert "Stable over the whole range" in out
    assert "Time series on both sides" not in out
    assert not list(folder.glob("*_threshold.png"))
