"""motor() gives the fields of `motor --json` for the same file (and scenario), with the
curve and its samples as float64 columns."""
import json

import numpy as np
import pytest

import unthrottled as u
from conftest import ROOT, SCENARIOS, run_cli

ENG = ROOT / "data" / "motors" / "AeroTech_G25.eng"


def test_motor_equals_motor_json():
    cli = json.loads(run_cli("motor", ENG, "--json"))
    m = u.motor(ENG)
    assert m.to_dict() == cli
    assert m.name == cli["name"] and m.total_impulse_ns == cli["total_impulse_ns"]
    assert sorted(m.samples) == ["thrust_n", "time_s"]
    np.testing.assert_array_equal(m.curve["thrust_n"], [k["thrust_n"] for k in cli["curve"]])


def test_motor_on_a_scenario_equals_motor_json_with_the_vehicle():
    solid = SCENARIOS / "solid_landing.yaml"
    cli = json.loads(run_cli("motor", ENG, "--scenario", solid, "--json"))
    m = u.motor(ENG, scenario=u.load_scenario(solid))
    assert m.to_dict() == cli
    assert m.hover_time_s > 0.0 and m.hover_intervals == cli["hover_intervals"]
    n = len(cli["samples"])
    for column in ["time_s", "thrust_n", "mass_kg", "thrust_to_weight"]:
        a = m.samples[column]
        assert a.dtype == np.float64 and a.shape == (n,)
        np.testing.assert_array_equal(a, [s[column] for s in cli["samples"]])


def test_unknown_motor_name_raises_input_error_naming_it():
    with pytest.raises(u.InputError, match="no motor named 'Z99'"):
        u.motor(ENG, name="Z99")
