"""Study specifications: loading and checking a study file or an ad-hoc sweep, and expanding it
into the cases a worker runs.

Paths given on the command line resolve against the working folder, paths inside a study file
against the study file's folder. A system is a path to an .ssp archive or the name of a built
system (build/systems/<name>.ssp).
"""

import itertools
import json
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from . import expressions
from .errors import SweepError

MAX_VALUES = 10000
MAX_SEEDS = 1000
MAX_CASES = 100000
DEFAULT_STOP_S = 25.0
METRIC_COLUMNS = [
    "plant.true_p_W[1..3]",
    "plant.true_q_WB[1..4]",
    "plant.thrust[1..12]",
    "plant.ft_force_B[1..3]",
    "controller.ref_p_W[1..3]",
    "controller.ref_q_WB[1..4]",
    "controller.saturated",
    "controller.ref_contact_force_W[1..3]",
]
# Recorded besides METRIC_COLUMNS by a failure study (one with "failure_start").
FAILURE_COLUMNS = ["controller.actuation_state", "plant.rotor_health[1..12]"]


def expand_range(name):
    """'plant.thrust_cmd[1..12]' -> ['plant.thrust_cmd[1]', ..., 'plant.thrust_cmd[12]']."""
    m = re.fullmatch(r"(.*)\[(\d+)\.\.(\d+)\]", name)
    if not m:
        return [name]
    return [f"{m.group(1)}[{i}]" for i in range(int(m.group(2)), int(m.group(3)) + 1)]


def _finite_number(value, what):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise SweepError(f"{what}: {value!r} is not a finite number")
    return value


def parse_values(spec):
    """'a:b:n' (n values from a to b) or 'v1,v2,...'."""
    try:
        if ":" in spec:
            a, b, n = spec.split(":")
            count = int(n)
            if not 1 <= count <= MAX_VALUES:
                raise SweepError(f"'{spec}': the count must be 1 to {MAX_VALUES}")
            values = [float(v) for v in np.linspace(float(a), float(b), count)]
        else:
            values = [float(v) for v in spec.split(",") if v]
    except ValueError:
        raise SweepError(
            f"'{spec}' is neither start:stop:count nor a comma list of numbers"
        ) from None
    for v in values:
        _finite_number(v, f"'{spec}'")
    if not values:
        raise SweepError(f"'{spec}' gives no value")
    return values


def format_value(value):
    """The master's text for a value: a whole number without a fraction (an Integer or
    Enumeration parameter refuses '1.0'; a Real takes '1'), any other float exactly."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and value.is_integer() and abs(value) < 2**53:
        return str(int(value))
    return repr(float(value)) if isinstance(value, float) else str(value)


def master_arguments(assignments):
    """{'plant.k': v, '@step': v, '@delay:plant.thrust_cmd[1..12]': v} -> master options."""
    args = []
    for key, value in assignments.items():
        text = format_value(value)
        if key in ("@step", "@stop", "@start"):
            args += [f"--{key[1:]}", text]
        elif key.startswith("@delay:"):
            for target in key[len("@delay:") :].split(","):
                for name in expand_range(target):
                    args += ["--delay", f"{name}={text}"]
        elif key.startswith("@"):
            raise SweepError(
                f"unknown master option '{key}' (use @start, @step, @stop, @delay:comp.input)"
            )
        else:
            args += ["--set", f"{key}={text}"]
    return args


def resolve_system(value, base, systems_dir):
    """An existing path (against `base`), else a built system's name."""
    path = (Path(base) / value).resolve()
    if path.is_file():
        if path.suffix != ".ssp":
            raise SweepError(
                f"{value}: a sweep runs an .ssp archive (its bytes, FMUs included, identify the cases)"
            )
        return str(path)
    built = Path(systems_dir) / f"{value}.ssp"
    if "/" not in value and built.is_file():
        return str(built.resolve())
    raise SweepError(f"system '{value}': no such file ({path}) nor a built system ({built})")


def resolve_file(value, base, what):
    path = (Path(base) / value).resolve()
    if not path.is_file():
        raise SweepError(f"{what} '{value}': no such file ({path})")
    return str(path)


PREDICTED_MARGINS = ("delay", "lag", "none")  # "none": no prediction, say why


def read_parameter_set(path):
    """{name: value} of an SSP parameter set (.ssv): Real, Integer, Boolean and String values."""
    try:
        root = ET.parse(path).getroot()
    except OSError as e:
        raise SweepError(f"parameter set {path}: {e.strerror}") from None
    except ET.ParseError as e:
        raise SweepError(f"parameter set {path}: not XML ({e})") from None
    if root.tag.rpartition("}")[2] != "ParameterSet":
        raise SweepError(f"parameter set {path}: the root element is not an ssv:ParameterSet")
    values = {}
    for p in root.iter():
        if p.tag.rpartition("}")[2] != "Parameter":
            continue
        name = p.get("name")
        value = next(iter(p), None)
        kind = value.tag.rpartition("}")[2] if value is not None else None
        text = value.get("value") if value is not None else None
        if not name or text is None or kind not in ("Real", "Integer", "Boolean", "String"):
            raise SweepError(
                f"parameter set {path}: parameter '{name}' has no Real, Integer, "
                "Boolean or String value"
            )
        try:
            if kind == "Real":
                values[name] = _finite_number(float(text), f"parameter set {path}: '{name}'")
            elif kind == "Integer":
                values[name] = int(text)
            elif kind == "Boolean":
                if text not in ("true", "false"):
                    raise ValueError(text)
                values[name] = text == "true"
            else:
                values[name] = text
        except ValueError:
            raise SweepError(f"parameter set {path}: '{name}' = '{text}' is not a {kind}") from None
    return values


def _check_predicted(predicted, label):
    if not isinstance(predicted, dict) or predicted.get("margin") not in PREDICTED_MARGINS:
        raise SweepError(f'{label}: predicted must be {{"margin": "delay", "lag" or "none", ...}}')
    for key, value in predicted.items():
        if key == "margin":
            continue
        if key not in ("motor_time_constant_s", "delay_s", "why"):
            raise SweepError(f"{label}: predicted has an unknown key '{key}'")
        if key == "why":
            if not isinstance(value, str):
                raise SweepError(f"{label}: predicted.why must be a text")
        elif _finite_number(value, f"{label}: predicted.{key}") < 0:
            raise SweepError(f"{label}: predicted.{key} must be >= 0")
    if predicted["margin"] == "none" and not predicted.get("why"):
        raise SweepError(f"{label}: predicted.margin 'none' needs a 'why'")


def check(study, label):
    """Checks a study's keys and values (its expressions are checked per case by
    case_specifications); SweepError names the first problem."""
    for key in ("name", "system", "design", "axes", "set"):
        if key not in study:
            raise SweepError(f"{label}: missing key '{key}'")
    name = study["name"]
    if not isinstance(name, str) or not re.fullmatch(r"[\w.-]+", name) or name in (".", ".."):
        raise SweepError(
            f"{label}: name must be a plain file name (letters, digits, '_', '.', '-')"
        )
    seed_variable = study.get("seed_variable", "plant.seed")
    if not isinstance(seed_variable, str) or not seed_variable or seed_variable.startswith("@"):
        raise SweepError(f"{label}: seed_variable must be the name of an FMU variable")
    window = study.get("contact_window")
    if window is not None:
        if not isinstance(window, list) or len(window) != 2:
            raise SweepError(f"{label}: contact_window must be [start_s, end_s]")
        start, end = (_finite_number(t, f"{label}: contact_window") for t in window)
        if not start < end:
            raise SweepError(f"{label}: contact_window must start before it ends")
    axes_p = study.get("position_axes")
    if axes_p is not None and (
        not isinstance(axes_p, list)
        or not axes_p
        or any(isinstance(a, bool) or a not in (1, 2, 3) for a in axes_p)
        or len(set(axes_p)) != len(axes_p)
    ):
        raise SweepError(
            f"{label}: position_axes must list distinct world axes 1, 2, 3 (those under position control)"
        )
    if study.get("predicted") is not None:
        _check_predicted(study["predicted"], label)
    sets = study.get("parameter_sets", {})
    if not isinstance(sets, dict) or not all(
        isinstance(c, str)
        and c
        and isinstance(files, list)
        and all(isinstance(f, str) for f in files)
        for c, files in sets.items()
    ):
        raise SweepError(f"{label}: parameter_sets must map a component to a list of .ssv files")
    if study.get("contact_target_N") is not None:
        _finite_number(study["contact_target_N"], f"{label}: contact_target_N")
    axes = study["axes"]
    if not isinstance(axes, list) or not 1 <= len(axes) <= 2:
        raise SweepError(f"{label}: a study sweeps one or two parameters ('axes')")
    for i, axis in enumerate(axes):
        values = axis.get("values") if isinstance(axis, dict) else None
        if not isinstance(values, list) or not 1 <= len(values) <= MAX_VALUES:
            raise SweepError(
                f"{label}: axes[{i}].values must be a list of 1 to {MAX_VALUES} numbers"
            )
        for v in values:
            _finite_number(v, f"{label}: axes[{i}].values")
    seeds = study.get("seeds", 1)
    if isinstance(seeds, bool) or not isinstance(seeds, int) or not 1 <= seeds <= MAX_SEEDS:
        raise SweepError(f"{label}: seeds must be an integer from 1 to {MAX_SEEDS}")
    stop = _finite_number(study.get("stop", DEFAULT_STOP_S), f"{label}: stop")
    if stop <= 0:
        raise SweepError(f"{label}: stop must be positive")
    count = math.prod(len(a["values"]) for a in axes) * seeds
    if count > MAX_CASES:
        raise SweepError(f"{label}: {count} cases, more than {MAX_CASES}")
    for group in ("set", "fixed"):
        if not isinstance(study.get(group, {}), dict):
            raise SweepError(f"{label}: '{group}' must map names to values")
    for key, value in study["set"].items():
        if not isinstance(value, str):
            _finite_number(value, f"{label}: set '{key}'")
    for key, value in study.get("fixed", {}).items():
        if not isinstance(value, (bool, str)):
            _finite_number(value, f"{label}: fixed '{key}'")
    failure = study.get("failure_start")
    if failure is not None and (
        not isinstance(failure, str)
        or failure not in {**study.get("set", {}), **study.get("fixed", {})}
    ):
        raise SweepError(
            f"{label}: failure_start must name a 'set' or 'fixed' assignment (the fault's start time)"
        )
    master_arguments({**study["set"], **study.get("fixed", {})})


def load_study_file(path, cwd, systems_dir):
    """The study of a JSON file, its paths resolved (against the file's folder)."""
    file = (Path(cwd) / path).resolve()
    try:
        study = json.loads(file.read_text())
    except OSError as e:
        raise SweepError(f"{path}: {e.strerror}") from None
    except ValueError as e:
        raise SweepError(f"{path}: not JSON ({e})") from None
    if not isinstance(study, dict):
        raise SweepError(f"{path}: a study is a JSON object")
    check(study, path)
    study["system"] = resolve_system(study["system"], file.parent, systems_dir)
    study["design"] = resolve_file(study["design"], file.parent, "design")
    apply_parameter_sets(study, file.parent)
    return study


def apply_parameter_sets(study, base):
    """Puts the values of the study's parameter sets into its 'fixed' assignments (as
    'component.name'); the study's own 'fixed' values win."""
    from_sets = {}
    for component, files in study.get("parameter_sets", {}).items():
        for f in files:
            path = resolve_file(f, base, "parameter set")
            for name, value in read_parameter_set(path).items():
                from_sets[f"{component}.{name}"] = value
    if from_sets:
        study["fixed"] = {**from_sets, **study.get("fixed", {})}


def adhoc_study(system, design, params, cwd, systems_dir):
    """The study of `--system S --design D --param NAME=SPEC [--param NAME=SPEC]`."""
    study = {
        "name": "sweep_" + "_".join(re.sub(r"[^\w.-]+", "-", p.partition("=")[0]) for p in params),
        "system": resolve_system(system, cwd, systems_dir),
        "design": resolve_file(design, cwd, "design"),
        "axes": [],
        "set": {},
    }
    for p, var in zip(params, "xy"):
        name, sep, spec = p.partition("=")
        if not sep or not name:
            raise SweepError(f"--param '{p}': expected NAME=start:stop:count or NAME=v1,v2")
        study["axes"].append({"label": name, "values": parse_values(spec)})
        study["set"][name] = var
    check(study, "the sweep")
    return study


def cases(study):
    """(case name, x, y, seed) of every case, in the order of metrics.csv."""
    axes = study["axes"]
    xs = axes[0]["values"]
    ys = axes[1]["values"] if len(axes) == 2 else [None]
    for (ix, x), (iy, y), seed in itertools.product(
        enumerate(xs), enumerate(ys), range(1, int(study.get("seeds", 1)) + 1)
    ):
        name = f"x{ix:03d}" + (f"_y{iy:03d}" if y is not None else "") + f"_s{seed}"
        yield name, x, y, seed


def case_specifications(study, design_components):
    """What a worker needs to run each case, besides the system and design files."""
    stop = float(study.get("stop", DEFAULT_STOP_S))
    patterns = study.get("columns", METRIC_COLUMNS)
    if study.get("failure_start"):
        patterns = patterns + [c for c in FAILURE_COLUMNS if c not in patterns]
    columns = [c for pattern in patterns for c in expand_range(pattern)]
    specs = []
    for name, x, y, seed in cases(study):
        variables = {"x": x, "y": y}
        assignments = {}
        for key, value in study["set"].items():
            try:
                assignments[key] = (
                    expressions.evaluate(value, variables) if isinstance(value, str) else value
                )
            except expressions.ExpressionError as e:
                raise SweepError(f"case {name} (x = {x!r}, y = {y!r}): set '{key}': {e}") from None
        assignments.update(study.get("fixed", {}))
        assignments[study.get("seed_variable", "plant.seed")] = seed
        assignments["@stop"] = stop
        spec = {}
        if study.get("failure_start"):  # only failure studies carry the key (case identities)
            spec["failure_start_s"] = float(assignments[study["failure_start"]])
        specs.append(
            {
                **spec,
                "case": name,
                "x": x,
                "y": y,
                "seed": seed,
                "stop": stop,
                "columns": columns,
                "design_components": design_components,
                "master_arguments": master_arguments(assignments),
                "contact_window": study.get("contact_window"),
                "contact_target_N": study.get("contact_target_N"),
                "position_axes": study.get("position_axes"),
                "keep_csv": bool(study.get("keep_csv", False)),
            }
        )
    return specs
