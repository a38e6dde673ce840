#!/usr/bin/env python3
"""Markdown table of every study in a results folder: per parameter value the worst class over
the seeds, the mean tracking errors, peak rotor input, saturation, and the first value that is
not stable (the threshold the technical report quotes).

  summarise_studies.py RESULTS/studies
"""

import csv
import json
import sys
from pathlib import Path

ORDER = ["diverged", "oscillating", "stable"]


def fmt(v, spec=".3g"):
    try:
        return format(float(v), spec)
    except (TypeError, ValueError):
        return "-"


def mean(rows, key):
    vals = [float(r[key]) for r in rows if r.get(key) not in (None, "")]
    return sum(vals) / len(vals) if vals else None


def summarise(folder):
    study = json.loads((folder / "study.json").read_text())
    rows = list(csv.DictReader(open(folder / "metrics.csv")))
    xs = sorted({float(r["x"]) for r in rows})
    contact = any(r.get("contact_force_error_rms_N") for r in rows)
    print(f"### {study['name']}: {study.get('title', '')}\n")
    head = ["x", "class", "ē_p [m²]", "ē_R", "peak speed [Hz]", "peak thrust [N]", "saturated"]
    if contact:
        head += ["contact error RMS [N]"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    threshold = None
    for x in xs:
        rs = [r for r in rows if float(r["x"]) == x]
        cls = min((r["class"] for r in rs), key=ORDER.index)
        if cls != "stable" and threshold is None:
            threshold = (x, cls)
        line = [
            fmt(x),
            cls,
            fmt(mean(rs, "e_p_mean_m2")),
            fmt(mean(rs, "e_R_mean")),
            fmt(mean(rs, "peak_rotor_speed_Hz"), ".1f"),
            fmt(mean(rs, "peak_thrust_N"), ".2f"),
            fmt(mean(rs, "saturated_time_fraction"), ".3f"),
        ]
        if contact:
            line.append(fmt(mean(rs, "contact_force_error_rms_N")))
        print("| " + " | ".join(line) + " |")
    label = study["axes"][0].get("label", "x")
    if threshold:
        print(f"\nFirst value not stable: {label} = {threshold[0]:g} ({threshold[1]}).\n")
    else:
        print(f"\nStable over the whole range of {label}.\n")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    for folder in sorted(p for p in Path(sys.argv[1]).iterdir() if (p / "metrics.csv").exists()):
        summarise(folder)


if __name__ == "__main__":
    main()
