"""The time series on both sides of a 1-D study's simulated threshold. A sweep keeps only the
metrics of its cases, so the two cases of metrics.csv that bracket the threshold (seed 1 at the
last stable value and at the first that is not) are rerun with the bundled master through the
sweep's own case machinery (study.case_specifications, case_runner.run_case), their rotor
speeds recorded as well, and drawn on one figure: per case the position error of the
position-controlled axes, the attitude error angle and the rotor speeds."""

import json
import math
import textwrap
import uuid
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from . import case_runner, metrics
from . import study as studies
from .case_store import replace_atomically
from .errors import SweepError
from .plot_sweep import MARKERS
from .ssp_components import SystemFileError, design_components

SIDES = ("last stable value", "first value not stable")
LOG_RANGE = 100.0  # a log axis when one run's peak position error is this many times the other's
LOG_DECADES = 3  # a log axis reaches this many decades below the smaller peak
SAME_METRIC_REL = 1e-9  # a rerun reproduces its sweep case: e_p_mean_m2 this close


def bracketing_rows(rows, below, above):
    """The metrics.csv rows of seed 1 at x = below and x = above."""

    def pick(x):
        for r in rows:
            if float(r["x"]) == x and int(r.get("seed") or 1) == 1:
                return r
        raise SweepError(f"metrics.csv has no case of seed 1 at x = {x:g}")

    return [pick(below), pick(above)]


def _specifications(study):
    """The study's case specifications that keep their CSVs and record the rotor speeds."""
    system = Path(study["system"])
    try:
        components = design_components(system.read_bytes(), str(system))
        design = json.loads(Path(study["design"]).read_text())
    except OSError as e:
        raise SweepError(f"{e.filename}: {e.strerror}") from None
    except (SystemFileError, ValueError) as e:
        raise SweepError(str(e)) from None
    columns = list(study.get("columns", studies.METRIC_COLUMNS))
    speeds = f"plant.rotor_speed[1..{len(design['rotors'])}]"
    if speeds not in columns:
        columns.append(speeds)
    rerun = dict(study, columns=columns, keep_csv=True)
    return {s["case"]: s for s in studies.case_specifications(rerun, components)}, design


def rerun(study, rows, cosim, work_dir):
    """Reruns the cases of `rows` into work_dir/<case>.csv; returns the design and per case
    (record as the sweep measures it, CSV path)."""
    specs, design = _specifications(study)
    token = uuid.uuid4().hex
    runs = []
    for row in rows:
        spec = specs.get(row["case"])
        if spec is None or spec["x"] != float(row["x"]):
            raise SweepError(f"case {row['case']} of metrics.csv is not a case of study.json")
        finished, record = case_runner.run_case(
            spec, cosim, study["system"], study["design"], str(work_dir), token
        )
        if not finished:
            raise SweepError(f"case {row['case']}: {record['failure']} {record['message']}".strip())
        path = Path(work_dir) / f"{row['case']}.csv"
        path.write_text(record.pop("_csv"))
        runs.append((record, path))
    return design, runs


def reproduces(row, record):
    """True when a rerun record has the class and e_p_mean_m2 of its metrics.csv row."""
    if record["class"] != row["class"] or not row.get("e_p_mean_m2"):
        return False
    old, new = float(row["e_p_mean_m2"]), record.get("e_p_mean_m2", math.nan)
    return math.isclose(new, old, rel_tol=SAME_METRIC_REL, abs_tol=0.0)


def log_bottom(traces):
    """The lower limit of a log axis for the position errors, None when a linear one shows both:
    log when one run's peak error is more than LOG_RANGE times the other's."""
    peaks = [float(e[np.isfinite(e)].max(initial=0.0)) for e in traces]
    if min(peaks) <= 0 or max(peaks) <= LOG_RANGE * min(peaks):
        return None
    return min(peaks) * 10.0**-LOG_DECADES


def speed_limits_hz(design):
    """The lowest and highest rotor speed [Hz] the design's thrust bounds allow (T = c_f w^2)."""
    rotors = design["rotors"]
    low = min(math.sqrt(r["thrust_min"] / r["thrust_coefficient"]) for r in rotors)
    high = max(math.sqrt(r["thrust_max"] / r["thrust_coefficient"]) for r in rotors)
    return low / (2 * math.pi), high / (2 * math.pi)


def stop_time(study):
    return float(study.get("stop", studies.DEFAULT_STOP_S))


def _heading(study, side, row, record):
    heading = f"x = {float(row['x']):g} ({record['class']})"
    if record["class"] != row["class"]:
        heading += f", the sweep's: {row['class']}"
    seeds = int(study.get("seeds", 1))
    return heading + f"\n{side}" + (f", seed 1 of {seeds}" if seeds > 1 else "")


def _mark_early_end(column, t_end, message):
    for ax in column:
        ax.axvline(t_end, color="C3", ls="--", lw=1.0)
    text = f"run ended at t = {t_end:.4g} s"
    if message:
        text += ":\n" + textwrap.shorten(message, 90)
    column[0].text(0.02, 0.96, text, transform=column[0].transAxes, fontsize=8, va="top")


def _draw_case(study, design, column, record, cols):
    t = cols["time"]
    tracking = metrics.tracking_metrics(cols, position_axes=study.get("position_axes") or (1, 2, 3))
    colour = MARKERS.get(record["class"], ("o", "k"))[1]
    column[0].plot(t, tracking["_e_p_norm"], color=colour, lw=1.0)
    column[1].plot(t, np.degrees(tracking["_angle"]), color=colour, lw=1.0)
    for i in range(1, len(design["rotors"]) + 1):
        speed = cols[f"plant.rotor_speed[{i}]"] / (2 * math.pi)  # the CSV's rad/s
        column[2].plot(t, speed, color=f"C{(i - 1) % 10}", lw=0.7, label=f"{i}")
    for limit in speed_limits_hz(design):
        column[2].axhline(limit, color="k", ls=":", lw=0.8)
    if t[-1] < stop_time(study) - 1e-9:
        _mark_early_end(column, float(t[-1]), record.get("message", ""))
    return tracking["_e_p_norm"]


def _label_axes(study, axes):
    names = ", ".join("xyz"[a - 1] for a in study.get("position_axes") or (1, 2, 3))
    axes[0, 0].set_ylabel(f"‖p_d − p‖ [m]\n(world {names})")
    axes[1, 0].set_ylabel("attitude error angle [°]")
    axes[2, 0].set_ylabel("rotor speed [Hz]\n(dotted: design limits)")
    for ax in axes[2]:
        ax.set_xlabel("time [s]")
    title = textwrap.fill(study.get("title") or study["name"], 110)
    label = study["axes"][0].get("label", "x")
    axes[0, 0].figure.suptitle(f"{title}\nx: {label}", fontsize=10)


def figure(study, design, sides):
    """sides: [(metrics.csv row, rerun record, CSV columns)] of the two bracketing cases."""
    fig, axes = plt.subplots(3, 2, figsize=(12, 9), sharex=True, sharey="row", squeeze=False)
    errors = []
    for j, (side, (row, record, cols)) in enumerate(zip(SIDES, sides)):
        errors.append(_draw_case(study, design, axes[:, j], record, cols))
        axes[0, j].set_title(_heading(study, side, row, record), fontsize=10)
    bottom = log_bottom(errors)
    if bottom is not None:  # set after every trace is drawn: the top stays the autoscaled one
        axes[0, 0].set_yscale("log")
        axes[0, 0].set_ylim(bottom=bottom)
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    axes[2, 1].legend(fontsize=7, title="rotor", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    start = min(float(cols["time"][0]) for _, _, cols in sides)
    axes[0, 0].set_xlim(start, stop_time(study))
    _label_axes(study, axes)
    fig.tight_layout()
    return fig


def save(fig, path):
    try:
        fig.savefig(path, dpi=100)
    finally:
        plt.close(fig)


def write_figure(study, rows, below, above, out, cosim, work_dir):
    """Reruns the seed-1 cases at x = below and x = above into work_dir (<case>.csv) and draws
    them into `out`. Returns [(metrics.csv row, rerun record, CSV path)] of the two."""
    chosen = bracketing_rows(rows, below, above)
    design, runs = rerun(study, chosen, cosim, work_dir)
    sides = [(row, record, metrics.load_csv(path)) for row, (record, path) in zip(chosen, runs)]
    fig = figure(study, design, sides)
    replace_atomically(out, lambda tmp: save(fig, tmp))
    return [(row, record, path) for row, (record, path) in zip(chosen, runs)]
