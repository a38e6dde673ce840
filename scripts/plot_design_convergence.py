#!/usr/bin/env python3
"""Omniplus multi-start convergence: cond(F) of each restart and the best so far against time (Tognon & Franchi Fig. 3).

usage: plot_design_convergence.py CSV [--out results/design/convergence.png]
CSV is the restart log of `aerowrench-design tognon CONFIG --restart-log CSV`
(columns restart, finished_s, status, objective, accepted).
"""

import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from plot_design_common import ensure_dir, parser

PAPER_COND = 3.59  # Tognon & Franchi Sec. VII, MATLAB, 40 restarts in 15 s


def read_log(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["accepted"] == "1"]
    if not rows:
        raise SystemExit("plot_design_convergence: %s has no accepted restart" % path)
    return sorted((float(r["finished_s"]), float(r["objective"])) for r in rows)


def main():
    p = parser(__doc__.splitlines()[0], "convergence.png")
    p.add_argument("csv", help="restart log written by aerowrench-design --restart-log")
    args = p.parse_args()
    runs = read_log(args.csv)
    times = [t for t, _ in runs]
    best, best_so_far = float("inf"), []
    for _, cond in runs:
        best = min(best, cond)
        best_so_far.append(best)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.scatter(times, [c for _, c in runs], s=14, color="tab:blue", label="cond(F) of each restart")
    ax.step(times, best_so_far, where="post", color="tab:red", label="best so far (%.5f)" % best)
    ax.axhline(PAPER_COND, color="gray", ls="--", lw=1, label="paper: %.2f" % PAPER_COND)
    ax.set_xlabel("wall time [s]")
    ax.set_yscale("log")
    ax.set_ylabel("cond(F) (log scale)")
    ax.set_title("omniplus design: %d restarts" % len(runs))
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    ensure_dir(args.out)
    fig.savefig(args.out, dpi=120)
    print(args.out)


if __name__ == "__main__":
    main()
