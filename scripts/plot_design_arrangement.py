#!/usr/bin/env python3
"""3D rotor arrangement with thrust directions and spin (Park & Kim Fig. 6c/d, Tognon Fig. 4).

usage: plot_design_arrangement.py [DESIGN.json ...] [--out results/design/arrangement.png]
Default designs: the optimised and isotropic Park & Kim hexarotors and the optimised and
non-optimised n = 7 omniplus designs from design/designs/.
"""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from plot_design_common import DESIGNS, directions, ensure_dir, load, parser, positions

DEFAULT = [
    "park_kim_isotropic.json",
    "park_kim_optimised.json",
    "tognon_n7_nonoptimised.json",
    "tognon_n7_optimised.json",
]


def draw(ax, design):
    r, v = positions(design), directions(design)
    arm = 0.5 * max(float(max(abs(r).max(), 0.1)), 0.1)
    for i, (p, d, rotor) in enumerate(zip(r, v, design["rotors"])):
        ax.plot([0, p[0]], [0, p[1]], [0, p[2]], color="firebrick", lw=2.5)
        ccw = rotor["spin"] == -1  # angular velocity along v_i: counter-clockwise seen from the top
        ax.scatter(
            *p,
            s=60,
            color="purple" if ccw else "green",
            marker="o" if ccw else "s",
            depthshade=False,
        )
        tip = p + arm * d
        ax.plot([p[0], tip[0]], [p[1], tip[1]], [p[2], tip[2]], color="hotpink", lw=2)
        ax.scatter(*tip, s=8, color="hotpink")
        ax.text(*(p * 1.18), str(i + 1), fontsize=8)
    lim = 1.3 * float(abs(r).max()) + 0.05
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    cond = design.get("analysis", {}).get("cond_F")
    title = design.get("name", "")
    if isinstance(cond, (int, float)):
        title += "\ncond(F) = %.2f" % cond
    hover = design.get("analysis", {}).get("hover", {})
    if hover.get("feasible"):
        title += ", hover eff. %.3f" % hover["efficiency"]
    ax.set_title(title, fontsize=9)


def main():
    p = parser(__doc__.splitlines()[0], "arrangement.png")
    p.add_argument("designs", nargs="*")
    args = p.parse_args()
    paths = args.designs or [os.path.join(DESIGNS, name) for name in DEFAULT]
    fig = plt.figure(figsize=(5 * len(paths), 5.2))
    for k, path in enumerate(paths):
        ax = fig.add_subplot(1, len(paths), k + 1, projection="3d")
        draw(ax, load(path))
    fig.legend(
        handles=[
            Line2D([], [], color="purple", marker="o", ls="", label="CCW (spin -1)"),
            Line2D([], [], color="green", marker="s", ls="", label="CW (spin +1)"),
            Line2D([], [], color="hotpink", label="thrust direction v_i"),
            Line2D([], [], color="firebrick", lw=2.5, label="arm r_i"),
        ],
        loc="lower center",
        ncol=4,
    )
    ensure_dir(args.out)
    fig.savefig(args.out, dpi=110, bbox_inches="tight")
    print(args.out)


if __name__ == "__main__":
    main()
