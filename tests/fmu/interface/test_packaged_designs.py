"""The packaged_design Enumeration of both FMUs: one item per design file packed in
resources/designs/ (and `default`, resources/design.json), each loading its design, and the
`design` path winning over it. The plant shows its design by its first thrusts (the design's
hover thrusts); the controller by the plant fingerprint it accepts."""

import json

from conftest import DESIGNS, Messages, default_design
from fmpy.fmi1 import FMICallException

ITEMS = sorted(p.stem for p in DESIGNS.glob("*.json"))


def plant_start(unit, parameters):
    """The plant's (rotor count, first thrusts [N], design fingerprint) after initialisation."""
    fmu = unit.slave("plant", Messages(), parameters=parameters)
    n = fmu.getInteger([unit.vr["rotor_count"]])[0]
    thrust = fmu.getReal(unit.array("thrust", 12))[:n]
    fingerprint = fmu.getInteger([unit.vr["design_fingerprint"]])[0]
    fmu.fmi2FreeInstance(fmu.component)
    return n, thrust, fingerprint


def controller_accepts(unit, parameters, fingerprint):
    fmu = unit.slave("controller", Messages(), parameters=parameters, initialize=False)
    fmu.setInteger([unit.vr["design_fingerprint"]], [fingerprint])
    try:
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        return True
    except FMICallException:
        return False
    finally:
        fmu.fmi2FreeInstance(fmu.component)


def test_every_packaged_design_has_an_item_of_both_fmus(plant_unit, controller_unit):
    for unit in (plant_unit, controller_unit):
        variable = unit.variables["packaged_design"]
        items = {i.name: i.value for i in variable.declaredType.items}
        assert set(items) == set(ITEMS) | {"default"}
        assert variable.start == items["default"]


def test_each_item_loads_its_design_in_the_plant(plant_unit):
    plant = plant_unit
    for item in ITEMS:
        design = json.loads((DESIGNS / f"{item}.json").read_text())
        n, thrust, _ = plant_start(plant, {"packaged_design": item})
        assert n == len(design["rotors"]), item
        if "hover_thrust" in design:  # tognon_n7_nonoptimised cannot hover within its limits
            assert max(abs(a - b) for a, b in zip(thrust, design["hover_thrust"])) < 1e-12, item
    expected = json.loads(default_design().read_text())["hover_thrust"]
    n, thrust, _ = plant_start(plant, {})
    assert n == len(expected) and max(abs(a - b) for a, b in zip(thrust, expected)) < 1e-12


def test_each_item_loads_its_design_in_the_controller(plant_unit, controller_unit):
    plant, controller = plant_unit, controller_unit
    fingerprints = {item: plant_start(plant, {"packaged_design": item})[2] for item in ITEMS}
    assert len(set(fingerprints.values())) == len(ITEMS)
    for item in ITEMS:
        other = ITEMS[(ITEMS.index(item) + 1) % len(ITEMS)]
        assert controller_accepts(controller, {"packaged_design": item}, fingerprints[item])
        assert not controller_accepts(controller, {"packaged_design": item}, fingerprints[other])


def test_a_design_path_wins_over_the_packaged_design(plant_unit, controller_unit):
    plant, controller = plant_unit, controller_unit
    path = str(DESIGNS / "tognon_n7_paper.json")
    chosen = {"packaged_design": "park_kim_table1", "design": path}
    n, _, fingerprint = plant_start(plant, chosen)
    assert n == 7 and fingerprint == plant_start(plant, {"design": path})[2]
    assert controller_accepts(controller, chosen, fingerprint)
