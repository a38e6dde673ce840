#!/usr/bin/env python3
"""Hover and contact force efficiency, optimised vs isotropic (Park & Kim Fig. 5, eq. 24).

usage: plot_design_efficiency.py [--optimised D.json] [--isotropic D.json] [--out results/design/efficiency.png]
"""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from plot_design_common import DESIGNS, ensure_dir, load, parser

PAPER_OPTIMISED = {"hover": 0.7610, "contact": 0.8245}


def efficiencies(design):
    a = design["analysis"]
    return a["hover"]["efficiency"], a["contact"][0]["efficiency"]


def main():
    p = parser(__doc__.splitlines()[0], "efficiency.png")
    p.add_argument("--optimised", default=os.path.join(DESIGNS, "park_kim_optimised.json"))
    p.add_argument("--isotropic", default=os.path.join(DESIGNS, "park_kim_isotropic.json"))
    args = p.parse_args()
    ours, typical = efficiencies(load(args.optimised)), efficiencies(load(args.isotropic))
    x = np.arange(2)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    b1 = ax.bar(x - 0.2, typical, 0.4, color="tab:purple", label="isotropic (typical)")
    b2 = ax.bar(x + 0.2, ours, 0.4, color="tab:brown", label="non-isotropic (ours)")
    ax.scatter(
        x + 0.2,
        [PAPER_OPTIMISED["hover"], PAPER_OPTIMISED["contact"]],
        marker="_",
        s=600,
        color="k",
        zorder=3,
        label="paper (optimised)",
    )
    for bars in (b1, b2):
        for bar in bars:
            ax.text(
                bar.get_x() + bar.get_width() / 2,
                bar.get_height() + 0.01,
                "%.4f" % bar.get_height(),
                ha="center",
                fontsize=9,
            )
    for k in range(2):
        ax.text(x[k], 0.93, "ratio %.2f" % (ours[k] / typical[k]), ha="center", fontsize=9)
    ax.set_xticks(x)
    ax.set_xticklabels(["hover [0, 0, mg]", "contact [45, 0, mg]"])
    ax.set_ylim(0, 1)
    ax.set_ylabel("force efficiency (eq. 24)")
    ax.set_title("Force efficiency (Park & Kim Fig. 5)")
    ax.legend(loc="lower right", fontsize=8)
    ensure_dir(args.out)
    fig.savefig(args.out, dpi=110, bbox_inches="tight")
    print(args.out)


if __name__ == "__main__":
    main()
