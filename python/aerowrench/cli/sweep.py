"""Runs a parameter sweep with the bundled master and plots it in the technical report's style.

  scripts/sweep --study scripts/studies/motor_lag.json [--out DIR] [--jobs N] [--seeds N] [--stop T]
  scripts/sweep --system tf_tracking --design design/designs/X.json \\
                --param plant.motor_time_constant=0.01:0.15:15 [--param NAME=SPEC] [--seeds 3]
  ... --scheduler tcp://HOST:8786      run the cases on a Dask cluster instead of this machine

--design sets the design of every component of the system that has a `design` parameter (and
is the design of the rotor metrics). Paths on the command line resolve against the working
folder, paths in a study file against the study file's folder; a system is an .ssp or the name
of a built one. Each finished case is stored in DIR/cases/ under the hash of everything that
decides it (system and design bytes, every master option, seed, stop, the master build); a
rerun reuses exactly those and runs the rest. DIR is bound to one sweep specification.
DIR/metrics.csv has one row per case once all have finished, DIR/<name>.png the mean +- std
of the tracking-error norms against the parameter (a failure study, one with "failure_start":
the errors after the failure and the actuation state per failure time and rotor). Metrics and
the stable/oscillating/diverged criteria: python/aerowrench/metrics.py.

Exit status: 0 every case finished; 1 some case failed to run (its master's message is
printed; rerun to retry it); 2 bad input; 128+N stopped by signal N (SIGINT, SIGTERM, SIGHUP).
"""

import argparse
import os
import signal
import sys
from pathlib import Path

from .. import case_identity, case_store, locations, sweep
from .. import study as studies
from ..errors import SweepError
from ..plot_sweep import plot_failure_study, plot_study, plot_time_series


def parse_arguments():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--study", help="a study JSON file (scripts/studies/)")
    parser.add_argument("--system", help="an .ssp file or the name of a built system")
    parser.add_argument("--design", help="design file of every component that loads one")
    parser.add_argument(
        "--param", action="append", default=[], help="NAME=start:stop:count or NAME=v1,v2"
    )
    parser.add_argument("--seeds", type=int)
    parser.add_argument("--stop", type=float)
    parser.add_argument(
        "--out",
        help="the sweep's folder (default results/sweeps/<name>[-<hash>] in the working folder)",
    )
    parser.add_argument(
        "--jobs", type=int, default=os.cpu_count() or 1, help="local masters at once"
    )
    parser.add_argument(
        "--scheduler", help="a Dask scheduler, tcp://HOST:PORT (default: this machine)"
    )
    parser.add_argument(
        "--scheduler-timeout",
        type=float,
        default=60.0,
        help="seconds to wait for the scheduler and a first worker (default 60)",
    )
    parser.add_argument(
        "--cosim", default=locations.default_master(), help="the master (local pool)"
    )
    parser.add_argument(
        "--systems", default=str(locations.systems_dir()), help="where the built .ssp systems are"
    )
    args = parser.parse_args()
    if args.study and (args.system or args.design or args.param):
        parser.error("either --study, or --system, --design and --param")
    if not args.study and not (args.system and args.design and args.param):
        parser.error("either --study, or --system, --design and --param")
    if len(args.param) > 2:
        parser.error("at most two --param")
    if args.jobs < 1:
        parser.error("--jobs must be at least 1")
    return args


def build_study(args):
    cwd = Path.cwd()
    if args.study:
        study = studies.load_study_file(args.study, cwd, args.systems)
    else:
        study = studies.adhoc_study(args.system, args.design, args.param, cwd, args.systems)
    if args.seeds is not None:
        study["seeds"] = args.seeds
    if args.stop is not None:
        study["stop"] = args.stop
    studies.check(study, "the sweep")
    if args.out:
        return study, (cwd / args.out).resolve()
    name = study["name"]
    if not args.study:  # each ad-hoc specification gets its own folder
        spec = case_store.specification(study)
        name += "-" + case_identity.sha256_bytes(case_identity.canonical_json(spec).encode())[:10]
    return study, cwd / "results" / "sweeps" / name


def main():
    args = parse_arguments()
    try:
        study, out = build_study(args)
        plot = plot_failure_study if study.get("failure_start") else plot_study
        outputs = [(f"{study['name']}.png", lambda records, path: plot(study, records, path))]
        if study.get("keep_csv"):
            outputs.append(
                (
                    f"{study['name']}_timeseries.png",
                    lambda records, path: plot_time_series(study, records, out / "cases", path),
                )
            )
        result = sweep.run_study(
            study,
            out,
            str((Path.cwd() / args.cosim).resolve()),
            args.jobs,
            args.scheduler,
            outputs,
            args.scheduler_timeout,
        )
    except SweepError as e:
        print(f"sweep: {e}", file=sys.stderr)
        sys.exit(2)
    except OSError as e:  # e.g. a full disk: the files already there are whole (atomic writes)
        print(f"sweep: {e.filename or ''}: {e.strerror or e}", file=sys.stderr)
        sys.exit(1)
    print(f"sweep: {result.summary}")
    if result.interrupted:
        print(
            f"sweep: stopped by {signal.Signals(result.interrupted).name}; the finished cases are kept "
            f"in {out}/cases, a rerun runs the others",
            file=sys.stderr,
        )
        sys.exit(128 + result.interrupted)
    if result.failures:
        print(
            f"sweep: {len(result.failures)} cases failed to run (messages above); nothing of theirs is stored, "
            f"a rerun runs them again. No metrics.csv in {out}.",
            file=sys.stderr,
        )
        sys.exit(1)
    print(f"{out / 'metrics.csv'}\n{out / outputs[0][0]}")


if __name__ == "__main__":
    main()
