"""Markdown table of every study in a results folder: per parameter value the worst class over
the seeds (metrics.CLASSES), the report's mean tracking errors (eq. 1), the largest attitude
error angle, the error envelopes' growth rates, peak rotor input and saturation; then the
simulated threshold (between the last stable value and the first that is not) next to the one
the margin tool predicts (aerowrench-margins, for studies with a "predicted" entry), whether
they agree within 10 %, and the time series of the two cases on both sides of the threshold
(<name>_threshold.png in the study's folder: aerowrench/threshold_plot.py reruns them). A
failure study (one with "failure_start") instead lists per failure time and failed rotor the
class, how long tracking was kept, the largest and RMS position error and attitude error angle
after the failure and the worst actuation_state the controller reported then.

  summarise_studies.py RESULTS/studies

The margin tool is $AEROWRENCH_BUILD_DIR/controller/margins/aerowrench-margins (default build/),
the master that reruns the cases locations.default_master() ($AEROWRENCH_COSIM, else
$AEROWRENCH_BUILD_DIR/fmu/master/aerowrench-cosim), a system recorded in another checkout this
build's $AEROWRENCH_BUILD_DIR/systems/<name>.ssp.
"""

import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

from .. import locations, threshold_plot
from ..errors import SweepError
from ..metrics import CLASSES, worst

ROOT = locations.ROOT

AGREEMENT = 0.10
MARGIN_KEYS = {"delay": "delay_margin_s", "lag": "lag_margin_s"}


def fmt(v, spec=".3g"):
    try:
        return format(float(v), spec)
    except (TypeError, ValueError):
        return "-"


def mean(rows, key):
    vals = [float(r[key]) for r in rows if r.get(key) not in (None, "")]
    return sum(vals) / len(vals) if vals else None


def margin_tool():
    return locations.build_dir() / "controller" / "margins" / "aerowrench-margins"


def system_path(study):
    """The study's system; one recorded in another checkout (or by name) is this build's."""
    p = Path(study["system"])
    return p if p.is_file() else locations.build_dir() / "systems" / f"{p.stem}.ssp"


def design_path(study, folder):
    """The study's design; one recorded in another checkout is taken from this one's designs."""
    p = Path(study["design"])
    for base in (Path.cwd(), ROOT, folder):
        if (base / p).is_file():
            return base / p
    if (ROOT / "design" / "designs" / p.name).is_file():
        return ROOT / "design" / "designs" / p.name
    return p


def predicted_margin(study, folder):
    """(value in s, None) from aerowrench-margins, or (None, why not)."""
    spec = study.get("predicted")
    if not spec:
        return None, None
    if spec["margin"] == "none":
        return None, spec["why"]
    command = [str(margin_tool()), "--design", str(design_path(study, folder)), "--format", "json"]
    for key, value in study.get("fixed", {}).items():
        component, _, name = key.partition(".")
        if component == "controller" and name.startswith("pose_k"):
            command += ["--set", f"{name}={value}"]
    command += ["--motor-time-constant", str(spec.get("motor_time_constant_s", 0.0))]
    command += ["--delay", str(spec.get("delay_s", 0.0))]
    try:
        out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        return None, f"the margin tool failed ({getattr(e, 'stderr', '') or e})".strip()
    value = json.loads(out)[MARGIN_KEYS[spec["margin"]]]
    return (float("inf") if value is None else float(value)), None


def simulated_threshold(xs, classes):
    """(last stable x before the first non-stable one, first non-stable x, its class)."""
    for i, (x, cls) in enumerate(zip(xs, classes)):
        if cls != "stable":
            return (xs[i - 1] if i > 0 else None), x, cls
    return xs[-1], None, None


def comparison(study, folder, xs, classes):
    label = study["axes"][0].get("label", "x")
    below, above, cls = simulated_threshold(xs, classes)
    if above is None:
        sim = f"Stable over the whole range of {label} (up to {below:g})."
    elif below is None:
        sim = f"Not stable from the first value, {label} = {above:g} ({cls})."
    else:
        sim = f"Simulated threshold: stable at {below:g}, {cls} at {above:g} ({label})."
    lines = [sim]
    predicted, why_not = predicted_margin(study, folder)
    spec = study.get("predicted") or {}
    if predicted is None:
        lines.append(
            f"Predicted: none, {why_not}"
            if why_not
            else "Predicted: none (the study names no margin to predict)."
        )
        return lines
    lines.append(
        f"Predicted {spec['margin']} margin (aerowrench-margins, linearised at hover): "
        f"{predicted:.4g} s."
    )
    if above is None or below is None:
        lines.append(
            f"Agreement: not measurable, the sweep does not bracket the threshold. {spec.get('why', '')}".strip()
        )
        return lines
    mid = 0.5 * (below + above)
    inside = below <= predicted <= above
    error = abs(mid - predicted) / predicted
    if inside and (above - below) <= 2 * AGREEMENT * predicted:
        verdict = f"agree within 10 % (the prediction lies in [{below:g}, {above:g}])"
    elif error <= AGREEMENT:
        verdict = f"agree within 10 % (midpoint {mid:g}, {100 * error:.1f} % off)"
    else:
        verdict = (
            f"do NOT agree within 10 % (midpoint {mid:g}, {100 * error:.1f} % off). "
            + spec.get("why", "No reason recorded in the study's predicted.why.")
        )
    lines.append(f"Predicted and simulated {verdict}.")
    return lines


def threshold_figure(study, folder, rows, xs, classes):
    """Draws the time series on both sides of the simulated threshold; the summary's line on it,
    None without a threshold."""
    below, above, _ = simulated_threshold(xs, classes)
    name = f"{study['name']}_threshold.png"
    (folder / name).unlink(missing_ok=True)  # one of an earlier summary
    if below is None or above is None:
        return None
    study = dict(study, system=str(system_path(study)), design=str(design_path(study, folder)))
    try:
        with tempfile.TemporaryDirectory() as work:
            sides = threshold_plot.write_figure(
                study, rows, below, above, folder / name, locations.default_master(), work
            )
    except (SweepError, OSError) as e:
        return f"Time series on both sides: not drawn ({e})."
    line = f"Time series on both sides: {name}"
    differ = [row["case"] for row, record, _ in sides if not threshold_plot.reproduces(row, record)]
    if differ:
        line += (
            f" (the rerun of {', '.join(differ)} with this build does not reproduce metrics.csv)"
        )
    return line


def summarise_failure(study, rows):
    labels = [a.get("label", v) for a, v in zip(study["axes"], "xy")]
    head = labels + [
        "class",
        "tracking kept [s]",
        "max ‖e_p‖ after [m]",
        "RMS ‖e_p‖ after [m]",
        "max angle after [°]",
        "RMS angle after [°]",
        "actuation_state",
    ]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    order = sorted(rows, key=lambda r: (float(r["x"]), float(r["y"] or 0), int(r["seed"])))
    for r in order:
        line = [fmt(r["x"], "g")] + ([fmt(r["y"], "g")] if len(labels) > 1 else [])
        line += [
            r["class"],
            fmt(r.get("post_failure_tracking_kept_s")),
            fmt(r.get("post_failure_max_position_error_m")),
            fmt(r.get("post_failure_rms_position_error_m")),
            fmt(r.get("post_failure_max_attitude_angle_deg"), ".1f"),
            fmt(r.get("post_failure_rms_attitude_angle_deg"), ".1f"),
            r.get("post_failure_actuation_state") or "-",
        ]
        print("| " + " | ".join(line) + " |")
    print()
    counts = {c: sum(r["class"] == c for r in rows) for c in CLASSES}
    kept = sum(r.get("full_actuation_kept") == "True" for r in rows)
    print(
        f"{len(rows)} cases: "
        + ", ".join(f"{n} {c}" for c, n in counts.items() if n)
        + f"; the controller reported full actuation (actuation_state 0) after the failure in {kept}."
    )
    spec = study.get("predicted") or {}
    if spec.get("why"):
        print(f"Predicted: none, {spec['why']}")
    print()


def summarise(folder):
    study = json.loads((folder / "study.json").read_text())
    rows = list(csv.DictReader(open(folder / "metrics.csv")))
    if study.get("failure_start"):
        print(f"### {study['name']}: {study.get('title', '')}\n")
        summarise_failure(study, rows)
        return
    xs = sorted({float(r["x"]) for r in rows})
    contact = any(r.get("contact_force_error_rms_N") for r in rows)
    print(f"### {study['name']}: {study.get('title', '')}\n")
    head = [
        "x",
        "class",
        "ē_p [m²]",
        "ē_R",
        "max angle [°]",
        "growth e_p, angle [1/s]",
        "peak speed ω/2π [Hz]",
        "saturated",
    ]
    if contact:
        head += ["contact error RMS [N]"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    classes = []
    for x in xs:
        rs = [r for r in rows if float(r["x"]) == x]
        cls = worst(r["class"] for r in rs if r["class"] in CLASSES)
        classes.append(cls)
        line = [
            fmt(x),
            cls,
            fmt(mean(rs, "e_p_mean_m2")),
            fmt(mean(rs, "e_R_mean")),
            fmt(mean(rs, "max_attitude_angle_deg"), ".1f"),
            f"{fmt(mean(rs, 'position_error_growth_per_s'), '.2f')}, "
            f"{fmt(mean(rs, 'attitude_angle_growth_per_s'), '.2f')}",
            fmt(mean(rs, "peak_rotor_speed_Hz"), ".1f"),
            fmt(mean(rs, "saturated_time_fraction"), ".3f"),
        ]
        if contact:
            line.append(fmt(mean(rs, "contact_force_error_rms_N")))
        print("| " + " | ".join(line) + " |")
    print()
    for line in comparison(study, folder, xs, classes):
        print(line)
    figure = threshold_figure(study, folder, rows, xs, classes)
    if figure:
        print(figure)
    print()


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    for folder in sorted(p for p in Path(sys.argv[1]).iterdir() if (p / "metrics.csv").exists()):
        summarise(folder)


if __name__ == "__main__":
    main()
