"""Parameter sweeps over the bundled master: one or two swept parameters, several
seeds, cases run in parallel, each finished case saved so that a rerun skips it."""
import concurrent.futures
import itertools
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

import numpy as np

from . import metrics

METRIC_COLUMNS = [
    "plant.true_p_W[1..3]", "plant.true_q_WB[1..4]", "plant.thrust[1..12]", "plant.ft_force_B[1..3]",
    "controller.ref_p_W[1..3]", "controller.ref_q_WB[1..4]", "controller.saturated",
    "controller.ref_contact_force_W[1..3]",
]


class SweepError(Exception):
    pass


def expand_range(name):
    """'plant.thrust_cmd[1..12]' -> ['plant.thrust_cmd[1]', ..., 'plant.thrust_cmd[12]']."""
    m = re.fullmatch(r"(.*)\[(\d+)\.\.(\d+)\]", name)
    if not m:
        return [name]
    return [f"{m.group(1)}[{i}]" for i in range(int(m.group(2)), int(m.group(3)) + 1)]


def parse_values(spec):
    """'a:b:n' (n values from a to b) or 'v1,v2,...'."""
    try:
        if ":" in spec:
            a, b, n = spec.split(":")
            return [float(v) for v in np.linspace(float(a), float(b), int(n))]
        return [float(v) for v in spec.split(",") if v]
    except ValueError:
        raise SweepError(f"'{spec}' is neither start:stop:count nor a comma list of numbers")


def evaluate(expression, x, y):
    if not re.fullmatch(r"[0-9eE+\-*/(). xy]*", expression):
        raise SweepError(f"expression '{expression}' may use only numbers, x, y and + - * / ( )")
    try:
        return float(eval(expression, {"__builtins__": {}}, {"x": x, "y": y}))
    except Exception as e:  # noqa: BLE001 - reported with the expression
        raise SweepError(f"expression '{expression}': {e}")


def master_arguments(assignments):
    """{'plant.k': v, '@step': v, '@delay:plant.thrust_cmd[1..12]': v} -> master options."""
    args = []
    for key, value in assignments.items():
        text = repr(float(value)) if isinstance(value, float) else str(value)
        if key == "@step":
            args += ["--step", text]
        elif key == "@stop":
            args += ["--stop", text]
        elif key.startswith("@delay:"):
            for target in key[len("@delay:"):].split(","):
                for name in expand_range(target):
                    args += ["--delay", f"{name}={text}"]
        elif key.startswith("@"):
            raise SweepError(f"unknown master option '{key}' (use @step, @stop, @delay:comp.input)")
        else:
            args += ["--set", f"{key}={text}"]
    return args


def load_study(path):
    try:
        study = json.loads(Path(path).read_text())
    except (OSError, ValueError) as e:
        raise SweepError(f"{path}: {e}")
    for key in ("name", "system", "axes", "set"):
        if key not in study:
            raise SweepError(f"{path}: missing key '{key}'")
    return study


def cases(study):
    axes = study["axes"]
    if not 1 <= len(axes) <= 2:
        raise SweepError("a study sweeps one or two parameters ('axes')")
    xs = axes[0]["values"]
    ys = axes[1]["values"] if len(axes) == 2 else [None]
    for (ix, x), (iy, y), seed in itertools.product(enumerate(xs), enumerate(ys),
                                                    range(1, int(study.get("seeds", 1)) + 1)):
        case_id = f"x{ix:03d}" + (f"_y{iy:03d}" if y is not None else "") + f"_s{seed}"
        yield case_id, x, y, seed


def system_path(study, root, systems_dir):
    """A system is a file path (relative to the repository) or the name of a built system."""
    given = root / study["system"]
    if given.exists():
        return given
    built = Path(systems_dir) / f"{study['system']}.ssp"
    if built.exists():
        return built
    raise SweepError(f"system '{study['system']}' is neither a file nor built as {built}")


def run_case(study, root, system, out_dir, cosim, case_id, x, y, seed):
    assignments = {k: evaluate(v, x, y) if isinstance(v, str) else v for k, v in study["set"].items()}
    assignments.update(study.get("fixed", {}))
    assignments[study.get("seed_variable", "plant.seed")] = seed
    stop = float(study.get("stop", 25.0))
    assignments["@stop"] = stop
    design = json.loads((root / study["design"]).read_text())
    csv_path = out_dir / "cases" / f"{case_id}.csv"
    columns = []
    for c in study.get("columns", METRIC_COLUMNS):
        columns += expand_range(c)
    command = [cosim, str(system), "-o", str(csv_path), "--no-progress",
               "--output", ",".join(columns)] + master_arguments(assignments)
    proc = subprocess.run(command, capture_output=True, text=True)
    record = {"case": case_id, "x": x, "y": y, "seed": seed, "exit_code": proc.returncode,
              "metrics_version": metrics.VERSION,
              "message": proc.stderr.strip().splitlines()[-1] if proc.returncode and proc.stderr.strip() else ""}
    cols = metrics.load_csv(csv_path) if csv_path.exists() else {"time": np.zeros(0)}
    if len(cols["time"]) > 1:
        tracking = metrics.tracking_metrics(cols)
        record.update(metrics.public(tracking))
        record.update(metrics.rotor_metrics(cols, design))
        if "contact_window" in study:
            record.update(metrics.contact_metrics(cols, study["contact_window"], study.get("contact_target_N")))
        record["class"], record["last_good_time_s"] = metrics.classify(proc.returncode == 0, stop, cols, tracking)
    else:
        record["class"], record["last_good_time_s"] = "diverged", None
    if not study.get("keep_csv", False) and csv_path.exists():
        csv_path.unlink()
    result = out_dir / "cases" / f"{case_id}.json"
    with tempfile.NamedTemporaryFile("w", dir=result.parent, delete=False, suffix=".tmp") as f:
        json.dump(record, f, sort_keys=True, indent=1)
    os.replace(f.name, result)
    return record


class Progress:
    def __init__(self, total):
        self.total, self.done, self.lock = total, 0, threading.Lock()
        self.tty = sys.stderr.isatty()

    def step(self, label):
        with self.lock:
            self.done += 1
            if self.tty:
                filled = int(30 * self.done / max(self.total, 1))
                sys.stderr.write(f"\r[{'#' * filled}{' ' * (30 - filled)}] {self.done}/{self.total} {label:24s}")
                if self.done == self.total:
                    sys.stderr.write("\n")
                sys.stderr.flush()


def finished(case_json):
    """A saved case counts when it was measured with the current metric definitions."""
    try:
        return json.loads(case_json.read_text()).get("metrics_version") == metrics.VERSION
    except (OSError, ValueError):
        return False


def run_study(study, root, out_dir, cosim, jobs, systems_dir):
    system = system_path(study, root, systems_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "cases").mkdir(exist_ok=True)
    (out_dir / "study.json").write_text(json.dumps(study, indent=1, sort_keys=True) + "\n")
    all_cases = list(cases(study))
    todo = [c for c in all_cases if not finished(out_dir / "cases" / f"{c[0]}.json")]
    progress = Progress(len(todo))
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(run_case, study, root, system, out_dir, cosim, *c): c[0] for c in todo}
        for future in concurrent.futures.as_completed(futures):
            future.result()
            progress.step(futures[future])
    records = [json.loads((out_dir / "cases" / f"{c[0]}.json").read_text()) for c in all_cases]
    write_summary(records, out_dir / "metrics.csv")
    return records


def write_summary(records, path):
    keys = ["case", "x", "y", "seed", "class", "last_good_time_s", "exit_code"]
    extra = sorted({k for r in records for k in r} - set(keys) - {"message"})
    with open(path, "w") as f:
        f.write(",".join(keys + extra + ["message"]) + "\n")
        for r in records:
            values = [r.get(k) for k in keys + extra]
            text = ["" if v is None else (repr(v) if isinstance(v, float) else str(v)) for v in values]
            f.write(",".join(text + ['"' + r.get("message", "").replace('"', "'") + '"']) + "\n")


def aggregate(records, key):
    """Per x: mean over seeds of the metric, and the mean of its companion std if present."""
    xs = sorted({r["x"] for r in records})
    mean, std, classes = [], [], []
    for x in xs:
        rs = [r for r in records if r["x"] == x]
        vals = [r[key] for r in rs if key in r and r["class"] != "diverged"]
        stds = [r[key.replace("_mean", "_std")] for r in rs
                if key.replace("_mean", "_std") in r and r["class"] != "diverged"]
        mean.append(float(np.mean(vals)) if vals else math.nan)
        std.append(float(np.mean(stds)) if stds else math.nan)
        order = ["diverged", "oscillating", "stable"]
        classes.append(min((r["class"] for r in rs), key=order.index))
    return np.array(xs), np.array(mean), np.array(std), classes
