"""One design for plant and controller, checked in any master: aerowrench-cosim --design, user
paths resolved against the working folder, and the plant's design_fingerprint output that the
controller refuses when it differs from its own design's; in the bundled master, in FMPy's
simulate_ssp (fmu/bench/fmpy_ssp.py) and in a plain FMPy FMU2Slave loop that starts the input
at 0 as simulate_ssp does. The fingerprint is computed here again from the design files, by the
rule of design/include/aerowrench/design/design_fingerprint.hpp."""

import csv
import json
import math
import os
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

SOURCE = Path(__file__).resolve().parents[3]
BUILD = Path(os.environ.get("AEROWRENCH_BUILD_DIR", SOURCE / "build"))
COSIM = os.environ.get("AW_COSIM", str(BUILD / "fmu/master/aerowrench-cosim"))
SYSTEMS = Path(os.environ.get("AW_SYSTEMS", BUILD / "systems"))
DESIGNS = SOURCE / "design" / "designs"
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(SOURCE / "fmu/bench"))
import fmpy_ssp  # noqa: E402

N7 = DESIGNS / "tognon_n7_optimised.json"
N7_OTHER = DESIGNS / "tognon_n7_nonoptimised.json"  # same n, other directions
N8 = DESIGNS / "tognon_n8_optimised.json"


def fingerprint(path):
    """FNV-1a 64 over the little-endian binary64 of the design's physical content, mapped to
    1 + h mod (2^31 - 1)."""
    d = json.loads(Path(path).read_text())
    numbers = [len(d["rotors"]), d["mass"], d["gravity"], *(x for row in d["inertia"] for x in row)]
    for r in d["rotors"]:
        direction = r["direction"]
        length = math.sqrt(sum(x * x for x in direction))
        if abs(length - 1.0) > 1e-14:
            direction = [x / length for x in direction]
        numbers += [*r["position"], *direction, r["spin"], r["drag_ratio"]]
        numbers += [r["thrust_min"], r["thrust_max"], r["thrust_coefficient"]]
    h = 14695981039346656037
    for x in numbers:
        for byte in struct.pack("<d", float(x) + 0.0):
            h = ((h ^ byte) * 1099511628211) % 2**64
    return 1 + h % (2**31 - 1)


def cosim(cwd, system, *args):
    return subprocess.run(
        [COSIM, str(SYSTEMS / f"{system}.ssp"), "--no-progress", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


def columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def assert_names_both_designs(text, plant_design, controller_design, controller_path):
    assert "design_fingerprint" in text, text
    assert f"the plant's design has fingerprint {fingerprint(plant_design)}" in text, text
    assert f"has fingerprint {fingerprint(controller_design)}" in text, text
    assert controller_path in text, text
    assert json.loads(Path(controller_design).read_text())["name"] in text, text


def test_the_fingerprint_follows_the_physical_content_not_the_file(tmp_path):
    d = json.loads(N7.read_text())
    renamed = dict(reversed(list(d.items())))  # other key order
    renamed["name"], renamed["provenance"], renamed["analysis"] = "copy", {"by": "hand"}, {}
    (tmp_path / "copy.json").write_text(json.dumps(renamed))
    heavier = json.loads(N7.read_text())
    heavier["mass"] = math.nextafter(heavier["mass"], math.inf)
    (tmp_path / "heavier.json").write_text(json.dumps(heavier))
    assert fingerprint(tmp_path / "copy.json") == fingerprint(N7)
    assert fingerprint(tmp_path / "heavier.json") != fingerprint(N7)
    every = [fingerprint(p) for p in sorted(DESIGNS.glob("*.json"))]
    assert len(set(every)) == len(every) and all(1 <= f < 2**31 for f in every)

    # The plant reports the same numbers (t = 0 row of a run of each design).
    for design in (N7, tmp_path / "copy.json", tmp_path / "heavier.json", N8):
        out = tmp_path / "fp.csv"
        proc = cosim(tmp_path, "tf_tracking", "--design", design, "--stop", 0.001, "-o", out)
        assert proc.returncode == 0, proc.stderr
        assert columns(out)["plant.design_fingerprint"][0] == fingerprint(design)


def test_design_sets_every_component_and_the_run_tracks(tmp_path):
    shutil.copy(N8, tmp_path / "mine.json")
    out = tmp_path / "run.csv"
    outputs = "plant.rotor_count,controller.rotor_count,plant.design_fingerprint,"
    outputs += "controller.design_fingerprint,plant.true_p_W[1],controller.ref_p_W[1]"
    proc = cosim(tmp_path, "tf_tracking", "--design", "mine.json", "--stop", 4, "-o", out,
                 "--output", outputs)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    c = columns(out)
    assert set(c["plant.rotor_count"]) == set(c["controller.rotor_count"]) == {8}
    assert set(c["plant.design_fingerprint"]) == {fingerprint(N8)}
    assert set(c["controller.design_fingerprint"]) == {fingerprint(N8)}
    error = max(abs(p - r) for p, r in zip(c["plant.true_p_W[1]"], c["controller.ref_p_W[1]"]))
    assert error < 0.01, error
    print(f"--design n8 on tf_tracking, 4 s: max |x - x_ref| = {error:.2e} m")


@pytest.mark.parametrize("plant, controller", [(N8, N7), (N7_OTHER, N7)])
def test_a_mismatch_fails_in_the_bundled_master_naming_both_designs(plant, controller, tmp_path):
    for algorithm in ("gauss-seidel", "jacobi"):
        proc = cosim(tmp_path, "tf_tracking", "--set", f"plant.design={plant}", "--set",
                     f"controller.design={controller}", "--algorithm", algorithm,
                     "-o", tmp_path / "x.csv")  # fmt: skip
        assert proc.returncode == 1, proc.stderr
        assert_names_both_designs(proc.stderr, plant, controller, str(controller))


def test_the_packaged_design_of_one_component_against_another_fails(tmp_path):
    """The outside run: a design on the plant only (the system's controller keeps its own)."""
    proc = cosim(tmp_path, "tf_tracking", "--set", f"plant.design={N8}", "-o", tmp_path / "x.csv")
    assert proc.returncode == 1, proc.stderr
    assert_names_both_designs(proc.stderr, N8, N7, "resources/designs/tognon_n7_optimised.json")


def test_relative_user_paths_are_resolved_against_the_working_folder(tmp_path):
    (tmp_path / "designs").mkdir()  # the same relative name as the packaged design
    shutil.copy(N8, tmp_path / "designs" / "tognon_n7_optimised.json")
    out = tmp_path / "rel.csv"
    proc = cosim(tmp_path, "tf_tracking", "--set", "plant.design=designs/tognon_n7_optimised.json",
                 "--set", "controller.design=designs/../designs/tognon_n7_optimised.json",
                 "--stop", 0.01, "-o", out)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert columns(out)["plant.design_fingerprint"][-1] == fingerprint(N8)

    for option in (["--design", "nowhere/d.json"], ["--set", "controller.design=nowhere/d.json"]):
        proc = cosim(tmp_path, "tf_tracking", *option, "-o", tmp_path / "x.csv")
        assert proc.returncode == 1, proc.stderr
        assert f"{tmp_path / 'nowhere' / 'd.json'}: cannot open the design file" in proc.stderr


def test_the_system_files_packaged_designs_still_load(tmp_path):
    for system, n in (("tf_tracking", 7), ("tf_tracking_n8", 8), ("pk_contact", 6)):
        out = tmp_path / f"{system}.csv"
        proc = cosim(tmp_path, system, "--stop", 0.01, "-o", out, "--output",
                     "plant.rotor_count,controller.rotor_count")  # fmt: skip
        assert proc.returncode == 0, proc.stderr
        assert columns(out)["plant.rotor_count"][-1] == columns(out)["controller.rotor_count"][-1]
        assert columns(out)["plant.rotor_count"][-1] == n


def test_design_without_a_component_that_loads_one_is_refused(tmp_path):
    two_lags = BUILD / "tests/fmu/master/two_lags.ssp"
    shutil.copy(N7, tmp_path / "d.json")
    proc = subprocess.run([COSIM, str(two_lags), "--design", "d.json", "--no-progress"],
                          capture_output=True, text=True, cwd=tmp_path)  # fmt: skip
    assert proc.returncode == 2, proc.stderr
    assert "--design: no component of" in proc.stderr and "'design'" in proc.stderr


@pytest.mark.parametrize("plant, controller", [(N8, N7), (N7_OTHER, N7)])
def test_a_mismatch_fails_in_fmpy_simulate_ssp(plant, controller, capsys):
    designs = {"plant.design": str(plant), "controller.design": str(controller)}
    with pytest.raises(FMICallException):
        fmpy_ssp.simulate(SYSTEMS / "tf_tracking.ssp", 0.01, 0.001, overrides=designs)
    assert_names_both_designs(capsys.readouterr().out, plant, controller, str(controller))
    same = {"plant.design": str(N7), "controller.design": str(N7)}
    result = fmpy_ssp.simulate(SYSTEMS / "tf_tracking.ssp", 0.01, 0.001, overrides=same)
    assert set(result["controller.design_fingerprint"][1:]) == {fingerprint(N7)}


class Slave:
    """One FMU in FMPy's FMU2Slave, initialised with `design`; FMPy's default logger prints."""

    def __init__(self, name, design, tmp_path):
        fmu = BUILD / "fmu" / f"{name}.fmu"
        self.md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=extract(str(fmu), unzipdir=str(tmp_path / name)),
            modelIdentifier=name,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=None)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.setString([self.vr["design"]], [str(design)])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def refs(self, *names):
        return [self.vr[n] for n in names]


@pytest.mark.parametrize("plant_design", [N7, N8, N7_OTHER])
def test_a_master_that_starts_the_input_at_0_fails_at_the_second_step(
    plant_design, tmp_path, capsys
):
    """The check of every step: the first sees the start value 0 (unchecked), the second the
    plant's fingerprint; a matching design never fails."""
    plant = Slave("DronePlant", plant_design, tmp_path)
    controller = Slave("DroneController", N7, tmp_path)
    sensors = ["p_W[1]", "p_W[2]", "p_W[3]", "q_WB[1]", "q_WB[2]", "q_WB[3]", "q_WB[4]"]
    fp_out, fp_in = plant.refs("design_fingerprint"), controller.refs("design_fingerprint")
    real_out, real_in = plant.refs(*sensors), controller.refs(*sensors)
    fingerprint_input, h = [0], 0.001
    failed_at = None
    for k in range(5):
        controller.fmu.setInteger(fp_in, fingerprint_input)
        controller.fmu.setReal(real_in, plant.fmu.getReal(real_out))
        try:
            controller.fmu.doStep(k * h, h)
        except FMICallException:
            failed_at = k
            break
        plant.fmu.doStep(k * h, h)
        fingerprint_input = plant.fmu.getInteger(fp_out)
    if plant_design == N7:
        assert failed_at is None, capsys.readouterr().out
    else:
        assert failed_at == 1
        assert_names_both_designs(capsys.readouterr().out, plant_design, N7, str(N7))
