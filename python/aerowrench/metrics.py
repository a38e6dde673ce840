"""Per-run metrics of a co-simulation CSV (README, "Sweep metrics").

Tracking (Tognon & Franchi technical report, eq. 1):
  e_p(t) = ||p_d - p||^2,  e_R(t) = ||e_R||^2,  e_R = 1/2 (R_d^T R - R^T R_d)^vee,
  mean = (1/T) int e dt, std = sqrt((1/T) int (e - mean)^2 dt)  (trapezoidal rule on the CSV grid;
  the report prints the std without the square inside the integral, a typo).
  e_p counts only the position-controlled world axes (`position_axes`, all three by default; a
  contact task leaves out the force-controlled one). ||e_R|| = sin(angle) folds back past 90
  degrees, so classes and plots use the rotation angle of R_d^T R instead,
  angle = atan2(||e_R||, (tr(R_d^T R) - 1) / 2) in [0, pi]; eq. 1's value stays the report's metric.
Rotor inputs: peak thrust [N] and speed [Hz], the fraction of time the allocator reported
saturation. Contact: mean and RMS of (f_c - f_c,d) along x_W over a window.
Rotor failure (a study with a fault start time t_f): over t >= t_f the largest and the RMS
(trapezoidal, time-weighted) ||p_d - p|| and attitude error angle, how long tracking was kept
(until ||p_d - p|| first exceeds 0.05 m or the angle 0.1 rad, the oscillating limits; the rest of
the run if never), and the worst actuation_state
the controller reported (0 full, 1 not fully actuated, 2 no healthy rotor; a controller that is
not given the rotor health keeps reporting 0). The class stays the whole run's.
Growth: the envelope of ||p_d - p|| and of the angle is the peak over each of 20 windows of the
last half of the run; its growth rate [1/s] is the least-squares slope of log(envelope). The
reference's demand grows at the larger rate of its speed's and its angular speed's envelopes: a
tracking error growing no faster than that is the loop following a faster reference.
Classification, first match:
  diverged     the plant or controller ended the run (case_runner keeps only such failed runs),
               it stopped early, a value is not finite, or ||p_d - p|| > 1 m;
  lost_control the attitude error angle exceeded 90 degrees (the vehicle turned over);
  growing      an envelope grows by more than GROWTH_FACTOR over the last half of the run beyond
               the growth of the reference's demand, and is largest at the end (a growing
               oscillation, however small: the loop is unstable; a transient that rose early in
               the last half and decays since is not);
  saturated    the allocator reported saturation over more than half of the last quarter: what
               holds the errors is the thrust bounds, not the loop (a limit cycle on the bounds);
  oscillating  over the last quarter ||p_d - p|| exceeds 0.05 m or the angle 0.1 rad (5.7
               degrees) at some sample without decaying: the peak over the last eighth is at least
               0.7 of the peak over the eighth before it (a sustained oscillation, e.g. a limit
               cycle on the thrust bounds);
  stable       otherwise.
"""

import math

import numpy as np

from .attitude import rotation_angle_rad

# Bumped whenever a definition below changes: saved sweep cases of another version are rerun.
VERSION = 4
CLASSES = [
    "diverged",
    "lost_control",
    "growing",
    "saturated",
    "oscillating",
    "stable",
]  # worst first
DIVERGED_POSITION_ERROR_M = 1.0
LOST_CONTROL_ANGLE_RAD = math.pi / 2
OSCILLATING_POSITION_ERROR_M = 0.05
OSCILLATING_ATTITUDE_ANGLE_RAD = 0.1
DECAY_RATIO = 0.7
SATURATED_FRACTION = 0.5
GROWTH_WINDOWS = 20
GROWTH_FACTOR = 1.5
ENVELOPE_FLOOR = 1e-9  # m or rad: below this an envelope is round-off, not a mode


def load_csv(path):
    """Reads a CSV with a header row (the master's, aerowrench-lcm2csv's) into {column: float
    array}. An empty cell is NaN (a telemetry row without that component's message). A last line
    without its newline was cut short by a killed run and is left out; any other line that does not
    parse is a ValueError naming the file and the line."""
    with open(path, newline="") as f:
        lines = f.read().split("\n")
    header = lines[0].rstrip("\r").split(",")
    body = lines[1:-1]  # the last piece is "" after a final newline, else a line cut short
    rows = []
    for number, line in enumerate(body, start=2):
        cells = line.rstrip("\r").split(",")
        if len(cells) != len(header):
            raise ValueError(
                f"{path}: line {number} has {len(cells)} cells, the header {len(header)}"
            )
        try:
            rows.append([float(c) if c.strip() else math.nan for c in cells])
        except ValueError as e:
            raise ValueError(f"{path}: line {number}: {e}") from None
    data = np.array(rows, dtype=float).reshape(-1, len(header))
    return {name: data[:, i] for i, name in enumerate(header)}


def vector(cols, name, count):
    return np.stack([cols[f"{name}[{i}]"] for i in range(1, count + 1)], axis=1)


def rotation_matrices(q):
    """q: (N, 4) quaternions w, x, y, z (normalised here) -> (N, 3, 3) R_WB."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=1),
        ],
        axis=1,
    )


def attitude_error(R_d, R):
    """e_R = 1/2 (R_d^T R - R^T R_d)^vee for stacks of rotations."""
    E = 0.5 * (np.einsum("nji,njk->nik", R_d, R) - np.einsum("nji,njk->nik", R, R_d))
    return np.stack([E[:, 2, 1], E[:, 0, 2], E[:, 1, 0]], axis=1)


def envelope(t, e, windows=GROWTH_WINDOWS):
    """(window centres, peak |e| per window) over `windows` equal windows of the last half."""
    t = np.asarray(t, dtype=float)
    half = t >= t[0] + 0.5 * (t[-1] - t[0])
    edges = np.linspace(t[half][0], t[-1], windows + 1)
    centres, peaks = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        inside = half & (t >= a) & (t <= b)
        if inside.any():
            centres.append(0.5 * (a + b))
            peaks.append(max(float(np.max(np.abs(e[inside]))), ENVELOPE_FLOOR))
    return np.array(centres), np.array(peaks)


def growth_rate(t, e, windows=GROWTH_WINDOWS):
    """Least-squares slope [1/s] of log(peak |e|) over `windows` equal windows of the last half."""
    centres, peaks = envelope(t, e, windows)
    if len(np.unique(centres)) < 2:
        return 0.0
    return float(np.polyfit(centres, np.log(peaks), 1)[0])


def still_growing(t, e, windows=GROWTH_WINDOWS):
    """True when the last window's peak is the envelope's largest (within 10 %): a growing mode
    is largest at the end, a transient that rose and is decaying is not."""
    _, peaks = envelope(t, e, windows)
    return bool(len(peaks) > 0 and peaks[-1] >= 0.9 * peaks.max())


def integrate(y, t):
    """Trapezoidal rule (numpy's name for it changed between versions)."""
    y = np.asarray(y, dtype=float)
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)))


def time_mean_std(t, e):
    T = t[-1] - t[0]
    if T <= 0:
        return float(e[0]), 0.0
    mean = integrate(e, t) / T
    var = integrate((e - mean) ** 2, t) / T
    return float(mean), float(math.sqrt(max(var, 0.0)))


def tracking_metrics(cols, plant="plant", controller="controller", position_axes=(1, 2, 3)):
    """`position_axes`: the 1-based world axes under position control, counted in e_p."""
    axes = [int(a) - 1 for a in position_axes]
    t = cols["time"]
    p = vector(cols, f"{plant}.true_p_W", 3)[:, axes]
    p_d = vector(cols, f"{controller}.ref_p_W", 3)[:, axes]
    q = vector(cols, f"{plant}.true_q_WB", 4)
    q_d = vector(cols, f"{controller}.ref_q_WB", 4)
    R, R_d = rotation_matrices(q), rotation_matrices(q_d)
    e_p_norm = np.linalg.norm(p_d - p, axis=1)
    e_R_norm = np.linalg.norm(attitude_error(R_d, R), axis=1)
    angle = rotation_angle_rad(q, q_d)
    ep_mean, ep_std = time_mean_std(t, e_p_norm**2)
    eR_mean, eR_std = time_mean_std(t, e_R_norm**2)
    finite = np.isfinite(e_p_norm) & np.isfinite(angle)
    grow_p = growth_rate(t[finite], e_p_norm[finite]) if finite.sum() > 1 else 0.0
    grow_R = growth_rate(t[finite], angle[finite]) if finite.sum() > 1 else 0.0
    enough = finite.sum() > 1
    at_end = (
        enough and still_growing(t[finite], e_p_norm[finite]),
        enough and still_growing(t[finite], angle[finite]),
    )
    demand = 0.0
    if len(t) > 2 and np.all(np.diff(t) > 0):
        speed = np.linalg.norm(np.diff(p_d, axis=0), axis=1) / np.diff(t)
        rate = rotation_angle_rad(q_d[:-1], q_d[1:]) / np.diff(t)
        demand = max(growth_rate(t[1:], speed), growth_rate(t[1:], rate))
    return {
        "e_p_mean_m2": ep_mean,
        "e_p_std_m2": ep_std,
        "e_R_mean": eR_mean,
        "e_R_std": eR_std,
        "max_position_error_m": float(e_p_norm.max()),
        "max_attitude_error": float(e_R_norm.max()),
        "max_attitude_angle_deg": float(np.degrees(angle.max())),
        "position_error_growth_per_s": grow_p,
        "attitude_angle_growth_per_s": grow_R,
        "reference_demand_growth_per_s": demand,
        "_largest_at_end": at_end,  # (position, angle)
        "_e_p_norm": e_p_norm,
        "_e_R_norm": e_R_norm,
        "_angle": angle,
    }


def rotor_metrics(cols, design, plant="plant", controller="controller"):
    n = len(design["rotors"])
    thrust = vector(cols, f"{plant}.thrust", n)
    c_f = np.array([r["thrust_coefficient"] for r in design["rotors"]])
    speed_hz = np.sqrt(np.maximum(thrust, 0.0) / c_f) / (2 * math.pi)
    out = {
        "peak_thrust_N": float(thrust.max()),
        "min_thrust_N": float(thrust.min()),
        "peak_rotor_speed_Hz": float(speed_hz.max()),
        "min_rotor_speed_Hz": float(speed_hz.min()),
    }
    sat = cols.get(f"{controller}.saturated")
    t = cols["time"]
    if sat is not None and len(t) > 1:
        out["saturated_time_fraction"] = float(integrate(sat > 0.5, t) / (t[-1] - t[0]))
    return out


def contact_metrics(cols, window, target_N=None, plant="plant", controller="controller"):
    t = cols["time"]
    mask = (t >= window[0]) & (t <= window[1])
    if not mask.any():
        return {}
    f = cols[f"{plant}.ft_force_B[1]"][mask]
    if target_N is None:
        target = cols[f"{controller}.ref_contact_force_W[1]"][mask]
    else:
        target = np.full_like(f, target_N)
    err = f - target
    return {
        "contact_force_mean_N": float(f.mean()),
        "contact_force_error_mean_N": float(err.mean()),
        "contact_force_error_rms_N": float(math.sqrt(np.mean(err**2))),
    }


def _rms(t, e):
    if len(t) < 2 or t[-1] <= t[0]:
        return float(abs(e[0]))
    return float(math.sqrt(integrate(e**2, t) / (t[-1] - t[0])))


def failure_metrics(cols, failure_start_s, tracking, controller="controller"):
    """Tracking after the failure (t >= failure_start_s) and the controller's actuation_state."""
    t = cols["time"]
    after = t >= failure_start_s - 1e-9
    out = {"failure_start_s": float(failure_start_s)}
    if not after.any():
        return out
    e_p = tracking["_e_p_norm"][after]
    angle = np.degrees(tracking["_angle"][after])
    out.update(
        {
            "post_failure_max_position_error_m": float(e_p.max()),
            "post_failure_rms_position_error_m": _rms(t[after], e_p),
            "post_failure_max_attitude_angle_deg": float(angle.max()),
            "post_failure_rms_attitude_angle_deg": _rms(t[after], angle),
        }
    )
    lost = (e_p > OSCILLATING_POSITION_ERROR_M) | (
        tracking["_angle"][after] > OSCILLATING_ATTITUDE_ANGLE_RAD
    )
    end = t[after][np.argmax(lost)] if lost.any() else t[-1]
    out["post_failure_tracking_kept_s"] = float(end - failure_start_s)
    state = cols.get(f"{controller}.actuation_state")
    if state is not None:
        worst_state = int(state[after].max())
        out["post_failure_actuation_state"] = worst_state
        out["full_actuation_kept"] = worst_state == 0
    return out


def classify(run_ok, stop_time, cols, tracking):
    """Returns (class, last_good_time)."""
    t = cols["time"]
    if len(t) == 0:
        return "diverged", None
    finite = np.all(np.isfinite(np.column_stack(list(cols.values()))), axis=1)
    e_p = tracking["_e_p_norm"]
    good = finite & (e_p <= DIVERGED_POSITION_ERROR_M)
    last_good = float(t[good][-1]) if good.any() else None
    if not run_ok or not good.all() or t[-1] < stop_time - 1e-9:
        return "diverged", last_good
    angle = tracking["_angle"]
    if angle.max() > LOST_CONTROL_ANGLE_RAD:
        return "lost_control", last_good
    span = t[-1] - t[0]
    demand = max(tracking["reference_demand_growth_per_s"], 0.0)
    rates = (tracking["position_error_growth_per_s"], tracking["attitude_angle_growth_per_s"])
    for rate, at_end in zip(rates, tracking["_largest_at_end"]):
        if (rate - demand) * 0.5 * span > math.log(GROWTH_FACTOR) and at_end:
            return "growing", last_good
    tail = t >= t[0] + 0.75 * span
    sat = cols.get("controller.saturated")
    if sat is not None and np.mean(sat[tail] > 0.5) > SATURATED_FRACTION:
        return "saturated", last_good
    last = t >= t[0] + 0.875 * span
    before = tail & ~last
    for e, limit in (
        (e_p, OSCILLATING_POSITION_ERROR_M),
        (angle, OSCILLATING_ATTITUDE_ANGLE_RAD),
    ):
        if not (before.any() and last.any()):
            break
        if e[tail].max() > limit and e[last].max() >= DECAY_RATIO * e[before].max():
            return "oscillating", last_good
    return "stable", last_good


def worst(classes):
    """The worst of some classes (CLASSES order)."""
    return min(classes, key=CLASSES.index)


def public(metrics):
    return {k: v for k, v in metrics.items() if not k.startswith("_")}
