"""The technical report's Figs. 3-5 style: mean +- std of e_p and e_R against the parameter."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .sweep import aggregate  # noqa: E402

MARKERS = {"stable": ("o", "C2"), "oscillating": ("s", "C1"), "diverged": ("x", "C3")}


def plot_study(study, records, path):
    label = study["axes"][0].get("label", "x")
    panels = [("e_p_mean_m2", "ē_p [m²]"), ("e_R_mean", "ē_R")]
    if any("contact_force_error_rms_N" in r for r in records):
        panels.append(("contact_force_error_rms_N", "contact force error RMS [N]"))
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 3 * len(panels)), sharex=True)
    for ax, (key, ylabel) in zip(np.atleast_1d(axes), panels):
        x, mean, std, classes = aggregate(records, key)
        ax.plot(x, mean, "-", color="C0")
        if not np.all(np.isnan(std)):
            ax.fill_between(x, np.maximum(mean - std, 0), mean + std, color="C0", alpha=0.25, lw=0)
        for cls, (marker, colour) in MARKERS.items():
            sel = [i for i, c in enumerate(classes) if c == cls]
            if sel:
                y = np.where(np.isnan(mean[sel]), 0.0, mean[sel])
                ax.plot(x[sel], y, marker, color=colour, ls="none", label=cls)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    np.atleast_1d(axes)[-1].set_xlabel(label)
    fig.suptitle(study.get("title", study["name"]))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
