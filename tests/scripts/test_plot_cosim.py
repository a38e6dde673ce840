"""The cosim plots: coinciding traces stay visible, round-off is not magnified into a panel,
and both plot kinds draw the panels they promise from a synthetic run."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pytest

from aerowrench import plot as plot_cosim

DESIGN = {
    "name": "synthetic",
    "rotors": [
        {"thrust_coefficient": 2.0e-5, "thrust_min": 0.0, "thrust_max": 25.0} for _ in range(6)
    ],
}


def test_equal_traces_differ_in_style_and_later_ones_are_thinner():
    styles = [plot_cosim.line_style(i) for i in range(7)]
    for a, b in zip(styles, styles[1:]):
        assert (a["color"], a["ls"]) != (b["color"], b["ls"])
        assert b["lw"] < a["lw"] or b["lw"] == 0.7


def test_round_off_panel_gets_a_readable_span_and_says_so():
    fig, ax = plt.subplots()
    traces = [np.full(10, 1e-14), np.full(10, -2e-14)]
    for y in traces:
        ax.plot(y)
    plot_cosim.readable_span(ax, traces, 1e-3)
    low, high = ax.get_ylim()
    assert (low, high) == pytest.approx((-5e-15 - 1e-3, -5e-15 + 1e-3))
    assert "3.0e-14" in ax.texts[0].get_text()
    plt.close(fig)


def test_panel_with_real_variation_keeps_its_scale():
    fig, ax = plt.subplots()
    y = np.linspace(0.0, 5.0, 10)
    ax.plot(y)
    before = ax.get_ylim()
    plot_cosim.readable_span(ax, [y], 1e-3)
    assert ax.get_ylim() == before and not ax.texts
    plt.close(fig)


def synthetic_run():
    t = np.linspace(0.0, 25.0, 251)
    cols = {"time": t}
    for k in (1, 2, 3):
        cols[f"plant.true_p_W[{k}]"] = 0.01 * t
        cols[f"controller.ref_p_W[{k}]"] = 0.01 * t + 0.001
        cols[f"plant.body_force_B[{k}]"] = np.full_like(t, 45.0 if k == 1 else 0.0)
        cols[f"plant.body_torque_B[{k}]"] = np.full_like(t, 1e-14)
    for k in (1, 2, 3, 4):
        cols[f"plant.true_q_WB[{k}]"] = np.full_like(t, 1.0 if k == 1 else 0.0)
        cols[f"controller.ref_q_WB[{k}]"] = np.full_like(t, 1.0 if k == 1 else 0.0)
    for i in range(1, 7):
        cols[f"plant.thrust[{i}]"] = np.full_like(t, 5.0 + (i - 1) // 2)  # equal pairs
    cols["controller.ref_contact_force_W[1]"] = np.clip((t - 5.0) * 4.5, 0.0, 45.0)
    cols["plant.ft_force_B[1]"] = cols["controller.ref_contact_force_W[1]"] + 0.1
    return cols


@pytest.mark.parametrize(
    "plot, panels",
    [
        (plot_cosim.plot_contact, ["contact force", "body force", "body torque", "rotor input"]),
        (
            plot_cosim.plot_tracking,
            ["position", "position error", "attitude error", "body z-axis", "rotor speed ω/2π"],
        ),
    ],
)
def test_plots_draw_their_panels(plot, panels, tmp_path, monkeypatch):
    figures = []
    monkeypatch.setattr(plt.Figure, "savefig", lambda self, *a, **k: figures.append(self))
    plot(synthetic_run(), DESIGN, tmp_path / "out.png")
    (fig,) = figures
    labels = [ax.get_ylabel().split(" [")[0] for ax in fig.axes]
    assert labels == panels
    if plot is plot_cosim.plot_contact:
        legend_texts = [t.get_text() for t in fig.legends[0].get_texts()]
        assert legend_texts == ["hover 0-5 s", "ramp 5-15 s", "hold 15-25 s"]
        torque = fig.axes[2]
        assert torque.get_ylim()[1] - torque.get_ylim()[0] == pytest.approx(2e-3)
    plt.close(fig)


def test_rotor_speeds_and_limits_invert_thrust_equals_c_f_times_omega_squared():
    c_f = 2.0e-5
    design = {"rotors": [{"thrust_coefficient": c_f, "thrust_min": 0.2, "thrust_max": 13.0}]}
    f_hz = np.array([10.0, 80.0, 130.0])
    cols = {"plant.thrust[1]": c_f * (2 * np.pi * f_hz) ** 2}
    (speed,) = plot_cosim.rotor_speeds_hz(cols, design)
    assert speed == pytest.approx(f_hz, rel=1e-12)
    w_min, w_max = plot_cosim.speed_limits_hz(design)
    assert c_f * (2 * np.pi * w_min) ** 2 == pytest.approx(0.2, rel=1e-12)
    assert c_f * (2 * np.pi * w_max) ** 2 == pytest.approx(13.0, rel=1e-12)
