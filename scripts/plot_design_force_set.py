#!/usr/bin/env python3
"""Top view of AW_f = F_1 [u_min, u_max] against RW_total (Park & Kim Fig. 7).

usage: plot_design_force_set.py [--optimised D.json] [--isotropic D.json] [--out results/design/force_set_top.png]
AW_f (the force projection of AW) is the zonotope sum_i [u_min,i, u_max,i] v_i; its top view is the
2D zonotope of the (v_x, v_y) parts. RW_total's top view is the hull of the F_h disc and the contact point.
"""

import itertools
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from plot_design_common import DESIGNS, directions, ensure_dir, limits, load, parser
from scipy.spatial import ConvexHull

PAPER = {"optimised": (-27.60, 46.87), "isotropic": (-47.05, 47.05)}


def top_view(design):
    v = directions(design)[:, :2]
    lo, hi = limits(design)
    corners = np.array(
        [
            sum((hi[i] if b else lo[i]) * v[i] for i, b in enumerate(bits))
            for bits in itertools.product([0, 1], repeat=len(v))
        ]
    )
    hull = ConvexHull(corners)
    return corners[hull.vertices]


def required_top(design):
    task = design["provenance"]["task"]
    centre = np.array(task["hover_wrench"][:2])
    radius = task["hover_force_radius_N"]
    t = np.linspace(0, 2 * np.pi, 200)
    pts = [centre + radius * np.c_[np.cos(t), np.sin(t)]]
    pts += [np.array([w[:2]]) for w in task["contact_wrenches"]]
    pts = np.vstack(pts)
    return pts[ConvexHull(pts).vertices]


def main():
    p = parser(__doc__.splitlines()[0], "force_set_top.png")
    p.add_argument("--optimised", default=os.path.join(DESIGNS, "park_kim_optimised.json"))
    p.add_argument("--isotropic", default=os.path.join(DESIGNS, "park_kim_isotropic.json"))
    args = p.parse_args()
    fig, ax = plt.subplots(figsize=(7, 7))
    styles = {
        "optimised": ("tab:brown", "AW_f (ours, non-isotropic)"),
        "isotropic": ("tab:purple", "AW_f (typical, isotropic)"),
    }
    for key, path in (("isotropic", args.isotropic), ("optimised", args.optimised)):
        design = load(path)
        poly = top_view(design)
        color, label = styles[key]
        ax.fill(poly[:, 0], poly[:, 1], alpha=0.18, color=color)
        ax.plot(*np.vstack([poly, poly[:1]]).T, color=color, lw=2, label=label)
        ext = design["analysis"]["force_extent_AW_f_N"]
        lo_x, hi_x = -ext["-x"], ext["+x"]
        y0 = -8 if key == "optimised" else 8
        for x, paper in zip((lo_x, hi_x), PAPER[key]):
            ax.annotate(
                "",
                xy=(x, y0),
                xytext=(0, y0),
                arrowprops=dict(arrowstyle="->", color=color, lw=1.8),
            )
            ax.text(
                x + (1.5 if x > 0 else -1.5),
                y0,
                "%.2f N\n(paper %.2f)" % (x, paper),
                color=color,
                ha="left" if x > 0 else "right",
                va="center",
                fontsize=8,
            )
    rw = required_top(load(args.optimised))
    ax.fill(rw[:, 0], rw[:, 1], color="tab:blue", alpha=0.35, label="RW_total (top view)")
    ax.annotate("", xy=(45, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="red", lw=2))
    ax.text(22, 1.5, "f_x = 45 N", color="red")
    ax.set_aspect("equal")
    ax.set_xlim(-75, 75)
    ax.grid(alpha=0.3)
    ax.set_xlabel("f_x [N]")
    ax.set_ylabel("f_y [N]")
    ax.set_title("Top view of AW_f and RW_total (Park & Kim Fig. 7)")
    ax.legend(loc="upper left", fontsize=8)
    ensure_dir(args.out)
    fig.savefig(args.out, dpi=110, bbox_inches="tight")
    print(args.out)


if __name__ == "__main__":
    main()
