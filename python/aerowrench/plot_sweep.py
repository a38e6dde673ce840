"""The technical report's Figs. 3-5 style: mean +- std of e_p and e_R against the parameter."""

import matplotlib

matplotlib.use("Agg")
import math

import matplotlib.pyplot as plt
import numpy as np

from . import metrics

MARKERS = {
    "stable": ("o", "C2"),
    "oscillating": ("s", "C1"),
    "saturated": ("D", "C6"),
    "growing": ("^", "C4"),
    "lost_control": ("v", "C5"),
    "diverged": ("x", "C3"),
}


def aggregate(records, key):
    """Per x: mean over seeds of the metric, and the mean of its companion std if present."""
    xs = sorted({r["x"] for r in records})
    mean, std, classes = [], [], []
    for x in xs:
        rs = [r for r in records if r["x"] == x]
        vals = [r[key] for r in rs if key in r and r["class"] != "diverged"]
        stds = [
            r[key.replace("_mean", "_std")]
            for r in rs
            if key.replace("_mean", "_std") in r and r["class"] != "diverged"
        ]
        mean.append(float(np.mean(vals)) if vals else math.nan)
        std.append(float(np.mean(stds)) if stds else math.nan)
        classes.append(metrics.worst(r["class"] for r in rs))
    return np.array(xs), np.array(mean), np.array(std), classes


def plot_time_series(study, records, cases_dir, path):
    """For studies that keep their CSVs: ||p_d - p|| (position-controlled axes) and the attitude
    error angle (attitude.rotation_angle_rad) against time, one line per case."""
    name = study["axes"][0].get("label", "x")
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for record in records:
        cols = metrics.load_csv(cases_dir / f"{record['case']}.csv")
        if len(cols["time"]) < 2:
            continue
        m = metrics.tracking_metrics(cols, position_axes=study.get("position_axes") or (1, 2, 3))
        label = f"{name} = {record['x']:g}" + (
            f", seed {record['seed']}" if study.get("seeds", 1) > 1 else ""
        )
        axes[0].plot(cols["time"], m["_e_p_norm"], label=label)
        axes[1].plot(cols["time"], np.degrees(m["_angle"]), label=label)
    axes[0].set_ylabel("‖p_d − p‖ [m]")
    axes[1].set_ylabel("attitude error angle [°]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(study.get("title", study["name"]))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_study(study, records, path):
    label = study["axes"][0].get("label", "x")
    panels = [("e_p_mean_m2", "ē_p [m²]"), ("e_R_mean", "ē_R")]
    if any("contact_force_error_rms_N" in r for r in records):
        panels.append(("contact_force_error_rms_N", "contact force error RMS [N]"))
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 3 * len(panels)), sharex=True)
    for ax, (key, ylabel) in zip(np.atleast_1d(axes), panels):
        x, mean, std, classes = aggregate(records, key)
        positive = mean[np.isfinite(mean) & (mean > 0)]
        log = positive.size > 1 and positive.max() / positive.min() > 100.0
        lower = (mean - std) if not log else np.maximum(mean - std, positive.min() / 10)
        ax.plot(x, mean, "-", color="C0")
        if not np.all(np.isnan(std)):
            ax.fill_between(x, np.maximum(lower, 0), mean + std, color="C0", alpha=0.25, lw=0)
        if log:
            ax.set_yscale("log")
        for cls, (marker, colour) in MARKERS.items():
            sel = [i for i, c in enumerate(classes) if c == cls and np.isfinite(mean[i])]
            if sel:
                ax.plot(x[sel], mean[sel], marker, color=colour, ls="none", label=cls)
        diverged = [i for i, c in enumerate(classes) if c == "diverged"]
        if diverged:  # drawn on the top edge: their errors are not meaningful
            top = ax.get_ylim()[1]
            ax.plot(
                x[diverged],
                [top] * len(diverged),
                "x",
                color="C3",
                ls="none",
                label="diverged",
                clip_on=False,
            )
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    np.atleast_1d(axes)[-1].set_xlabel(label)
    fig.suptitle(study.get("title", study["name"]))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_failure_study(study, records, path):
    """A failure study (x: failure time, y: failed rotor): per rotor the largest position error
    and the RMS attitude error angle after the failure (marker: the class) and the worst
    actuation_state the controller reported, one series per failure time."""
    fig, axes = plt.subplots(
        3, 1, figsize=(8, 8), sharex=True, gridspec_kw={"height_ratios": [3, 3, 1.4]}
    )
    times = sorted({r["x"] for r in records})
    panels = [
        ("post_failure_max_position_error_m", "max ‖p_d − p‖ after [m]"),
        ("post_failure_rms_attitude_angle_deg", "RMS attitude error\nangle after [°]"),
        ("post_failure_actuation_state", "actuation_state"),
    ]
    for ax, (key, ylabel) in zip(axes, panels):
        for k, t_f in enumerate(times):
            rs = sorted((r for r in records if r["x"] == t_f and key in r), key=lambda r: r["y"])
            if not rs:
                continue
            offset = 0.08 * (k - (len(times) - 1) / 2)
            ys = [r["y"] + offset for r in rs]
            ax.plot(ys, [r[key] for r in rs], "-", color=f"C{k}", alpha=0.4)
            for y, r in zip(ys, rs):
                marker = MARKERS.get(r["class"], ("o", "k"))[0] if key != panels[2][0] else "s"
                ax.plot(y, r[key], marker, color=f"C{k}", ls="none")
            ax.plot([], [], "-", color=f"C{k}", label=f"t_f = {t_f:g} s")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    positive = [
        r["post_failure_max_position_error_m"]
        for r in records
        if r.get("post_failure_max_position_error_m", 0) > 0
    ]
    if positive and max(positive) / min(positive) > 100:
        axes[0].set_yscale("log")
    axes[2].set_ylim(-0.3, 2.3)
    axes[2].set_yticks([0, 1, 2], ["0 full", "1 degraded", "2 none"])
    for cls, (marker, _) in MARKERS.items():
        if any(r["class"] == cls for r in records):
            axes[0].plot([], [], marker, color="k", ls="none", label=cls)
    axes[0].legend(fontsize=7, ncol=2)
    axes[-1].set_xlabel(study["axes"][1].get("label", "y") if len(study["axes"]) > 1 else "y")
    fig.suptitle(study.get("title", study["name"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
