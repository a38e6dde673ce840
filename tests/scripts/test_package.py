"""The Python package as a user runs it from the virtual environment of scripts/install-deps:
aerowrench.run against the CSV the master writes itself, run_fmpy against the master's Jacobi
run, the units, read_design against its JSON, errors that name the cause, the entry points."""

import json
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest
from conftest import COSIM, REPO, SYSTEMS

import aerowrench

DESIGN = REPO / "design" / "designs" / "tognon_n7_optimised.json"


def master_csv(tmp_path, *arguments):
    """The master's own CSV of a run as {column: array} (metrics.load_csv)."""
    out = tmp_path / "master.csv"
    command = [str(COSIM), *map(str, arguments), "-o", str(out), "--no-progress"]
    proc = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return aerowrench.metrics.load_csv(out)


def test_the_version_is_the_cmake_project_version():
    cmake = re.search(r"project\(aerowrench VERSION (\S+)", (REPO / "CMakeLists.txt").read_text())
    pyproject = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["version"]
    assert aerowrench.__version__ == pyproject == cmake.group(1)


def test_run_is_the_masters_csv_indexed_by_time_with_units(built, tmp_path):
    df = aerowrench.run("tf_tracking", stop=1.0)
    master = master_csv(tmp_path, SYSTEMS / "tf_tracking.ssp", "--stop", 1.0)
    assert df.index.name == "time"
    assert df.index[-1] == pytest.approx(1.0)
    assert list(df.columns) == [c for c in master if c != "time"]
    np.testing.assert_array_equal(df.index, master["time"])
    for column in df.columns:
        np.testing.assert_array_equal(df[column], master[column], err_msg=column)
    print(
        f"tf_tracking p_W at 1 s: {df.loc[df.index[-1], ['plant.p_W[1]', 'plant.p_W[2]', 'plant.p_W[3]']].tolist()}"
    )
    assert df.attrs["units"]["plant.p_W[1]"] == "m"
    assert df.attrs["units"]["plant.rotor_speed[1]"] == "rad/s"


def test_run_passes_design_set_delays_algorithm_and_outputs_to_the_master(built, tmp_path):
    options = dict(
        design=DESIGN,
        set={"plant.motor_time_constant": 0.03, "controller.allocator": "pseudo_inverse"},
        delays={"plant.thrust_cmd[1]": 0.02},
        stop=0.5,
        step=0.002,
        algorithm="jacobi",
        outputs=["plant.p_W[1..3]", "plant.rotor_speed[1]"],
    )
    df = aerowrench.run("tf_tracking", **options)
    master = master_csv(
        tmp_path,
        SYSTEMS / "tf_tracking.ssp",
        *("--design", DESIGN, "--set", "plant.motor_time_constant=0.03"),
        *("--set", "controller.allocator=pseudo_inverse", "--delay", "plant.thrust_cmd[1]=0.02"),
        *("--stop", 0.5, "--step", 0.002, "--algorithm", "jacobi"),
        *("--output", "plant.p_W[1..3],plant.rotor_speed[1]"),
    )
    assert list(df.columns) == [f"plant.p_W[{i}]" for i in (1, 2, 3)] + ["plant.rotor_speed[1]"]
    assert len(df) == 251
    for column in df.columns:
        np.testing.assert_array_equal(df[column], master[column], err_msg=column)
    plain = aerowrench.run("tf_tracking", stop=0.5, step=0.002, outputs=options["outputs"])
    assert not np.array_equal(plain.to_numpy(), df.to_numpy())


# pk_contact's six rotors have one allocation; tf_tracking's seven have one per allocator.
@pytest.mark.parametrize(
    "system, overrides",
    [("pk_contact", None), ("tf_tracking", {"controller.allocator": "pseudo_inverse"})],
)
def test_run_fmpy_equals_the_masters_jacobi_run_from_zero_inputs(built, system, overrides):
    fmpy = aerowrench.run_fmpy(system, set=overrides, stop=1.0)
    master = aerowrench.run(
        system, set=overrides, stop=1.0, algorithm="jacobi", initial_inputs="zero"
    )
    assert len(fmpy) == len(master) == 1001
    np.testing.assert_allclose(fmpy.index, master.index, rtol=0, atol=1e-12)
    # FMPy records the SSD's output connectors (the master every output).
    assert set(fmpy.columns) <= set(master.columns) and "plant.p_W[3]" in fmpy.columns
    for column in fmpy.columns:
        np.testing.assert_allclose(
            fmpy[column].to_numpy(), master[column].to_numpy(), rtol=1e-9, atol=1e-9
        )
    assert fmpy.attrs["units"]["plant.p_W[3]"] == "m"


def test_run_fmpy_is_fmpys_own_simulate_ssp_one_row_later(built):
    """simulate_ssp, unmodified, with the system's bindings as its parameter_set."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    ssp = SYSTEMS / "pk_contact.ssp"
    values = aerowrench.fmpy_run.bindings(read_ssd(str(ssp)))
    parameters = ParameterSet(parameters=[Parameter(name=n, value=v) for n, v in values.items()])
    theirs = simulate_ssp(str(ssp), stop_time=0.3, step_size=0.001, parameter_set=parameters)
    ours = aerowrench.run_fmpy(ssp, stop=0.3)
    assert len(ours) == len(theirs) + 1 == 301
    for column in ours.columns:
        # simulate_ssp advances its time by adding the step: t_k differs by rounding only.
        np.testing.assert_allclose(
            ours[column].to_numpy()[1:], theirs[column], rtol=1e-12, atol=1e-12, err_msg=column
        )


def test_run_fmpy_takes_a_design_delays_and_an_ssd_as_the_master_does(built):
    options = dict(
        design=REPO / "design" / "designs" / "tognon_n7_nonoptimised.json",
        set={"plant.motor_time_constant": 0.03},
        delays={"plant.thrust_cmd[1]": 0.02, "plant.thrust_cmd[2]": 0.005},
        stop=0.5,
    )
    ssd = SYSTEMS / "tf_tracking.ssd"
    fmpy = aerowrench.run_fmpy(ssd, **options)
    master = aerowrench.run(ssd, algorithm="jacobi", initial_inputs="zero", **options)
    assert len(fmpy) == len(master) == 501
    for column in fmpy.columns:
        np.testing.assert_allclose(
            fmpy[column].to_numpy(), master[column].to_numpy(), rtol=1e-9, atol=1e-9
        )
    # The design and the delays change the run; the first step is the same (every input 0).
    plain = aerowrench.run_fmpy("tf_tracking", stop=0.5)
    assert fmpy["plant.design_fingerprint"].iloc[0] != plain["plant.design_fingerprint"].iloc[0]
    undelayed = aerowrench.run_fmpy(ssd, **{**options, "delays": None})
    np.testing.assert_array_equal(fmpy.iloc[:2].to_numpy(), undelayed.iloc[:2].to_numpy())
    assert not np.allclose(fmpy["plant.omega_B[1]"], undelayed["plant.omega_B[1]"], atol=1e-6)


def test_run_fmpy_names_what_is_wrong(built, tmp_path):
    with pytest.raises(ValueError, match="delay plant.design: no connection"):
        aerowrench.run_fmpy("tf_tracking", delays={"plant.design": 0.1}, stop=0.01)
    with pytest.raises(ValueError, match=r"delay plant.thrust_cmd\[1\]: -1.0 s must be"):
        aerowrench.run_fmpy("tf_tracking", delays={"plant.thrust_cmd[1]": -1}, stop=0.01)
    with pytest.raises(ValueError, match="is longer than the run"):
        aerowrench.run_fmpy("tf_tracking", delays={"plant.thrust_cmd[1]": 1.0}, stop=0.01)
    with pytest.raises(FileNotFoundError, match="design 'nowhere.json': no such file"):
        aerowrench.run_fmpy("tf_tracking", design="nowhere.json", stop=0.01)
    # The FMU's own message: plant and controller loading different designs.
    other = str(REPO / "design" / "designs" / "tognon_n7_paper.json")
    with pytest.raises(
        aerowrench.SimulationError,
        match="tf_tracking: controller: fmi2DoStep at t = 0.001 s: .*must load the same design",
    ):
        aerowrench.run_fmpy("tf_tracking", set={"plant.design": other}, stop=0.01)
    with pytest.raises(aerowrench.SimulationError, match="outside its declared range"):
        aerowrench.run_fmpy("tf_tracking", set={"plant.motor_time_constant": -1}, stop=0.01)
    for options in ({"step": 0}, {"stop": -1.0}, {"stop": float("nan")}):
        with pytest.raises(ValueError, match="must be finite and > 0"):
            aerowrench.run_fmpy("tf_tracking", **options)
    for name in ("table.ssp", "table.ssd"):
        other_kind = tmp_path / name
        other_kind.write_text("time,plant.p_W[1]\n0,0\n")
        with pytest.raises(ValueError, match=f"{name}: not an SSP system FMPy can read"):
            aerowrench.run_fmpy(other_kind)
    broken = tmp_path / "broken.ssd"
    broken.write_text((SYSTEMS / "tf_tracking.ssd").read_text())
    with pytest.raises(FileNotFoundError, match="the source 'resources/DroneController.fmu'"):
        aerowrench.run_fmpy(broken, stop=0.01)


def test_an_enumeration_override_changes_the_fmpy_run(built):
    default = aerowrench.run_fmpy("tf_tracking", stop=0.2)
    pseudo = aerowrench.run_fmpy(
        "tf_tracking", set={"controller.allocator": "pseudo_inverse"}, stop=0.2
    )
    assert not np.allclose(default.to_numpy(), pseudo.to_numpy())


def test_list_variables_has_the_modeldescription_units_and_causalities(built):
    variables = aerowrench.list_variables("tf_tracking")
    assert variables.loc["plant.motor_time_constant", "causality"] == "parameter"
    assert variables.loc["plant.motor_time_constant", "unit"] == "s"
    assert variables.loc["plant.p_W[1]", "causality"] == "output"
    assert variables.loc["controller.allocator", "type"] == "Enumeration"


def test_read_design_is_the_json(tmp_path):
    design = aerowrench.read_design(DESIGN)
    data = json.loads(DESIGN.read_text())
    assert design.mass_kg == data["mass"] and design.gravity_m_s2 == data["gravity"]
    np.testing.assert_array_equal(design.inertia_kg_m2, data["inertia"])
    assert len(design.rotors) == len(data["rotors"]) == 7
    for rotor, raw in zip(design.rotors, data["rotors"]):
        np.testing.assert_array_equal(rotor.position_m, raw["position"])
        np.testing.assert_allclose(
            rotor.direction, np.array(raw["direction"]) / np.linalg.norm(raw["direction"])
        )
        assert (rotor.spin, rotor.thrust_min_N, rotor.thrust_max_N) == (
            raw["spin"],
            raw["thrust_min"],
            raw["thrust_max"],
        )
    del data["rotors"][2]["spin"]
    broken = tmp_path / "broken.json"
    broken.write_text(json.dumps(data))
    with pytest.raises(ValueError, match=r"broken.json: rotors\[2\].spin: missing"):
        aerowrench.read_design(broken)


def test_an_unknown_system_is_an_error_naming_it(built):
    with pytest.raises(FileNotFoundError, match="system 'tf_trackin'.*shipped: .*tf_tracking"):
        aerowrench.run("tf_trackin")
    with pytest.raises(FileNotFoundError, match="system 'nowhere.ssp'"):
        aerowrench.run_fmpy("nowhere.ssp")


def test_an_unknown_set_key_is_an_error_naming_it(built):
    with pytest.raises(aerowrench.SimulationError, match="motor_time_constnt"):
        aerowrench.run("tf_tracking", set={"plant.motor_time_constnt": 0.1}, stop=0.01)
    with pytest.raises(
        ValueError, match="plant.motor_time_constnt: component 'plant' has no variable"
    ):
        aerowrench.run_fmpy("pk_contact", set={"plant.motor_time_constnt": 0.1}, stop=0.01)
    with pytest.raises(ValueError, match="no item 'pseudo_invers'"):
        aerowrench.run_fmpy("pk_contact", set={"controller.allocator": "pseudo_invers"}, stop=0.01)


@pytest.mark.parametrize("tool", ["aerowrench-sweep", "aerowrench-plot-cosim"])
def test_an_entry_point_runs(tool):
    executable = Path(sys.executable).parent / tool
    proc = subprocess.run([str(executable), "--help"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "usage:" in proc.stdout


def test_summarise_studies_entry_point_prints_its_usage():
    executable = Path(sys.executable).parent / "aerowrench-summarise-studies"
    proc = subprocess.run([str(executable)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1 and "summarise_studies.py RESULTS/studies" in proc.stderr


def test_the_readme_session_runs(built, tmp_path, monkeypatch):
    """README.md's "From Python" session, its design path made absolute, in an empty folder."""
    readme = (REPO / "README.md").read_text()
    section = readme[readme.index("## From Python") :]
    start = section.index("```python\n") + len("```python\n")
    session = section[start : section.index("```\n", start)]
    monkeypatch.chdir(tmp_path)
    exec(session.replace('"design/', f'"{REPO}/design/'), {})
    assert (tmp_path / "position.png").stat().st_size > 0
    assert (tmp_path / "tf_tracking.png").stat().st_size > 0
    assert (tmp_path / "run.lcmlog").stat().st_size > 0
