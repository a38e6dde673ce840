"""A system run by the bundled master (aerowrench-cosim, fmu/master/README.md) into a pandas
DataFrame: indexed by time [s], the master's CSV columns, each column's unit in
df.attrs["units"]."""

import subprocess
import tempfile
from pathlib import Path

import pandas as pd

from . import locations
from .metrics import load_csv
from .variables import list_variables


class SimulationError(RuntimeError):
    """The master refused the run or ended it; the message is the master's."""


def option_value(value):
    """The master's text for a --set or --delay value: booleans as true/false, numbers in full
    precision, anything else (Enumeration item names, paths) as its text."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def master_command(
    system_path,
    csv_path,
    design,
    set,
    delays,
    stop,
    step,
    algorithm,
    outputs,
    initial_inputs,
    lcm_log,
    lcm_rate_hz,
):
    """The master's argument list (without the master) for run()."""
    command = [str(system_path), "-o", str(csv_path), "--no-progress"]
    if lcm_log is not None:
        command += ["--lcm", f"file://{Path(lcm_log).resolve()}?mode=w"]
    if lcm_rate_hz is not None:
        command += ["--lcm-rate", option_value(float(lcm_rate_hz))]
    if design is not None:
        command += ["--design", str(Path(design).resolve())]
    for name, value in (set or {}).items():
        command += ["--set", f"{name}={option_value(value)}"]
    for name, delay_s in (delays or {}).items():
        command += ["--delay", f"{name}={option_value(float(delay_s))}"]
    for option, value in (("--stop", stop), ("--step", step)):
        if value is not None:
            command += [option, option_value(float(value))]
    if algorithm is not None:
        command += ["--algorithm", algorithm]
    if outputs:
        command += ["--output", ",".join(outputs)]
    if initial_inputs is not None:
        command += ["--initial-inputs", initial_inputs]
    return command


def frame(columns, units):
    """{column: array} with a "time" column as a DataFrame indexed by time [s], attrs["units"]
    the unit of each column (None: none declared)."""
    index = pd.Index(columns["time"], name="time")
    df = pd.DataFrame({n: v for n, v in columns.items() if n != "time"}, index=index)
    df.attrs["units"] = {name: units.get(name) for name in df.columns}
    return df


def run(
    system,
    design=None,
    set=None,
    delays=None,
    stop=None,
    step=None,
    algorithm=None,
    outputs=None,
    cosim=None,
    initial_inputs=None,
    lcm_log=None,
    lcm_rate_hz=None,
):
    """Runs `system` with the bundled master and returns its results as a DataFrame.

    system: a shipped system's name ("tf_tracking": <build>/systems/tf_tracking.ssp) or the path
        of an .ssp or .ssd file.
    design: a design JSON file, the design of every component with a `design` parameter
        (--design).
    set: {"component.variable": value} parameters and start values set before initialisation
        (--set; Enumeration parameters take item names, e.g. {"controller.allocator":
        "pseudo_inverse"}; array ranges such as "plant.x[1..3]" as the master takes them).
    delays: {"component.input": seconds} delays of the connections into those inputs (--delay).
    stop, step: stop time and communication step [s] (default: the system's).
    algorithm: "jacobi" or "gauss-seidel" (default: the system's).
    outputs: the columns (--output names, "comp.*" for all of a component; default every output).
    cosim: the master executable (default $AEROWRENCH_COSIM, else the build's).
    initial_inputs: "zero" starts every input at 0 instead of propagating the initial outputs
        (--initial-inputs; how FMPy's simulate_ssp starts).
    lcm_log: a path: the run's LCM telemetry is written there (--lcm file://PATH?mode=w;
        aerowrench.telemetry reads it), at lcm_rate_hz (--lcm-rate, default the master's 50 Hz).

    Returns a DataFrame indexed by time [s] with one column per written variable, named as the
    master writes them ("plant.p_W[1]"); df.attrs["units"] maps each column to its unit from the
    FMUs' modelDescription ("m", "rad/s"; None when it has none). Raises FileNotFoundError for an
    unknown system and SimulationError with the master's message when it refuses the options
    (an unknown variable, a bad value) or a component ends the run.
    """
    cosim = cosim or locations.default_master()
    system_path = locations.system_file(system)
    with tempfile.TemporaryDirectory(prefix="aerowrench-run-") as folder:
        csv_path = Path(folder) / "run.csv"
        options = (design, set, delays, stop, step, algorithm, outputs, initial_inputs)
        options += (lcm_log, lcm_rate_hz)
        command = [cosim] + master_command(system_path, csv_path, *options)
        proc = subprocess.run(command, capture_output=True, text=True)
        if proc.returncode != 0:
            message = proc.stderr.strip() or f"exit {proc.returncode}"
            raise SimulationError(f"{system}: {message}")
        columns = load_csv(csv_path)
    units = list_variables(system_path, cosim)["unit"].to_dict()
    return frame(columns, units)
