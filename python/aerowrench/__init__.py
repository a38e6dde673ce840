"""aerowrench from Python: run the shipped co-simulation systems with the bundled master
(run) or FMPy (run_fmpy) into pandas DataFrames, list their variables with units, read design
files; per-run metrics (metrics), the cosim plots (plot), parameter sweeps and studies (sweep,
study), LCM telemetry logs (telemetry; the lcm-gen types aerowrench.signals_t and
aerowrench.drone_state_t). SI units throughout."""

from importlib.metadata import version

from . import metrics, plot, study, sweep, telemetry
from .design import Design, Rotor, read_design
from .fmpy_run import run_fmpy
from .simulate import SimulationError, run
from .variables import list_variables

__version__ = version("aerowrench")  # pyproject.toml's
__all__ = [
    "Design",
    "Rotor",
    "SimulationError",
    "list_variables",
    "metrics",
    "plot",
    "read_design",
    "run",
    "run_fmpy",
    "study",
    "sweep",
    "telemetry",
]
