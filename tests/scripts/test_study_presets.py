"""Study files: parameter sets (.ssv) become fixed assignments, predicted margins are checked."""

import json

import pytest
from conftest import REPO

from aerowrench import case_store, study
from aerowrench.errors import SweepError

STUDIES = REPO / "scripts" / "studies"
PRESET = REPO / "fmu" / "systems" / "report_gains.ssv"


def ssv(path, body):
    path.write_text(
        '<?xml version="1.0"?><ssv:ParameterSet version="1.0" name="p" '
        'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">'
        f"<ssv:Parameters>{body}</ssv:Parameters></ssv:ParameterSet>"
    )
    return path


def test_parameter_set_values_by_type(tmp_path):
    p = ssv(
        tmp_path / "s.ssv",
        '<ssv:Parameter name="a[1]"><ssv:Real value="3.5"/></ssv:Parameter>'
        '<ssv:Parameter name="n"><ssv:Integer value="4"/></ssv:Parameter>'
        '<ssv:Parameter name="on"><ssv:Boolean value="true"/></ssv:Parameter>'
        '<ssv:Parameter name="s"><ssv:String value="pose"/></ssv:Parameter>',
    )
    assert study.read_parameter_set(p) == {"a[1]": 3.5, "n": 4, "on": True, "s": "pose"}


@pytest.mark.parametrize(
    "body, message",
    [
        (
            '<ssv:Parameter name="a"><ssv:Real value="x"/></ssv:Parameter>',
            "'a' = 'x' is not a Real",
        ),
        ('<ssv:Parameter name="a"><ssv:Real value="inf"/></ssv:Parameter>', "not a finite number"),
        ('<ssv:Parameter name="a"></ssv:Parameter>', "parameter 'a' has no"),
        ('<ssv:Parameter name="b"><ssv:Boolean value="yes"/></ssv:Parameter>', "not a Boolean"),
    ],
)
def test_bad_parameter_sets_are_refused(tmp_path, body, message):
    with pytest.raises(SweepError, match=message):
        study.read_parameter_set(ssv(tmp_path / "s.ssv", body))
    (tmp_path / "t.ssv").write_text("<a/>")
    with pytest.raises(SweepError, match="not an ssv:ParameterSet"):
        study.read_parameter_set(tmp_path / "t.ssv")
    (tmp_path / "u.ssv").write_text("<")
    with pytest.raises(SweepError, match="not XML"):
        study.read_parameter_set(tmp_path / "u.ssv")


def test_preset_study_flies_the_preset_gains(tmp_path):
    systems = tmp_path / "systems"
    systems.mkdir()
    (systems / "tf_tracking.ssp").write_bytes(b"")
    s = study.load_study_file(STUDIES / "motor_lag_report_gains.json", REPO, systems)
    preset = study.read_parameter_set(PRESET)
    assert s["fixed"] == {f"controller.{k}": v for k, v in preset.items()}
    spec = study.case_specifications(s, ["plant", "controller"])[0]
    assert "controller.pose_kp_attitude[1]=3.223" in spec["master_arguments"]
    # The preset's values are in "fixed", so the set's file name is not part of the sweep's identity.
    assert "parameter_sets" not in case_store.specification(s)
    # The study's own fixed values win over the parameter set's.
    raw = json.loads((STUDIES / "motor_lag_report_gains.json").read_text())
    raw["fixed"] = {"controller.pose_kp_attitude[1]": 9.0}
    study.apply_parameter_sets(raw, STUDIES)
    assert raw["fixed"]["controller.pose_kp_attitude[1]"] == 9.0
    assert raw["fixed"]["controller.pose_kd_attitude[1]"] == preset["pose_kd_attitude[1]"]


def test_every_shipped_study_says_what_it_predicts():
    for path in STUDIES.glob("*.json"):
        s = json.loads(path.read_text())
        study.check(s, path.name)
        assert s.get("predicted", {}).get("margin") in ("delay", "lag", "none"), path.name


@pytest.mark.parametrize(
    "predicted, message",
    [
        ({"margin": "gain"}, "predicted must be"),
        ({"margin": "none"}, "needs a 'why'"),
        ({"margin": "lag", "delay_s": -1.0}, "predicted.delay_s must be >= 0"),
        ({"margin": "lag", "colour": 1}, "unknown key 'colour'"),
    ],
)
def test_bad_predicted_entries_are_refused(predicted, message):
    s = json.loads((STUDIES / "motor_lag.json").read_text())
    s["predicted"] = predicted
    with pytest.raises(SweepError, match=message):
        study.check(s, "motor_lag.json")


@pytest.mark.parametrize("axes", [[], [0], [1, 1], [True], "2,3"])
def test_bad_position_axes_are_refused(axes):
    s = json.loads((STUDIES / "comm_step.json").read_text())
    s["position_axes"] = axes
    with pytest.raises(SweepError, match="position_axes"):
        study.check(s, "comm_step.json")
