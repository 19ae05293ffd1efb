"""Scenarios from files and dicts (one validation, errors naming the key and the bound), and
the analyses equal to the CLI's --json output."""
import json

import numpy as np
import pytest

import unthrottled as u
from conftest import SCENARIOS, run_cli


def test_a_dict_of_the_file_is_the_same_scenario(paper_landing):
    from_dict = u.scenario(u.scenario_dict(paper_landing))
    from_file = u.load_scenario(paper_landing)
    assert from_dict.name == from_file.name == "paper_landing"
    np.testing.assert_array_equal(from_dict.initial_state, from_file.initial_state)
    assert from_dict.thrust_n == from_file.thrust_n
    assert u.lqr(from_dict).to_dict() == u.lqr(from_file).to_dict()


@pytest.mark.parametrize("edit, key, bound", [
    (lambda d: d["vehicle"].update(mass=-1), "vehicle.mass", "greater than 0"),
    (lambda d: d["planner"].update(segments=0), "planner.segments", None),
    (lambda d: d["vehicle"].update(thrust_to_weight=0.9), "vehicle.thrust_to_weight", None),
    (lambda d: d["controller"].update(colour="red"), "controller.colour", "unknown key"),
])
def test_an_invalid_dict_raises_input_error_naming_the_key(paper_landing, edit, key, bound):
    d = u.scenario_dict(paper_landing)
    edit(d)
    with pytest.raises(u.InputError) as error:
        u.scenario(d)
    e = error.value
    assert isinstance(e, ValueError)
    assert e.source == "<dict>" and e.key == key and e.line > 0
    assert str(e).startswith(f"<dict>:{e.line}: {key}: ")
    if bound:
        assert bound in e.problem
    # The line is the key's in the dict written as indented JSON.
    text = json.dumps(d, indent=1).splitlines()
    assert f'"{key.split(".")[-1]}"' in text[e.line - 1]


def test_a_bad_file_raises_input_error_with_its_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text((SCENARIOS / "hover.yaml").read_text().replace("mass: 3.0", "mass: -3.0"))
    with pytest.raises(u.InputError) as error:
        u.load_scenario(bad)
    assert error.value.source == str(bad) and error.value.key == "vehicle.mass"
    with pytest.raises(u.InputError, match="cannot open"):
        u.load_scenario(tmp_path / "missing.yaml")


def test_lqr_and_controllability_equal_the_cli(paper_landing):
    s = u.load_scenario(paper_landing)
    assert u.lqr(s).to_dict() == json.loads(run_cli("lqr", paper_landing, "--json"))
    assert u.controllability(s).to_dict() == json.loads(run_cli("controllability", paper_landing, "--json"))


def test_floquet_equals_the_cli():
    hover = SCENARIOS / "hover.yaml"
    s = u.load_scenario(hover)
    r = u.floquet(s)
    assert r.to_dict() == json.loads(run_cli("floquet", hover, "--json"))
    assert r.orbit_exists and r.stable and len(r.multipliers) == 6


def test_floquet_sweep_equals_the_cli_for_any_thread_count():
    hover = SCENARIOS / "hover.yaml"
    s = u.load_scenario(hover)
    cli = json.loads(run_cli("floquet", hover, "--sweep", "2:3:0.5", "--json", "--threads", "1"))
    for threads in (1, 2):
        assert u.floquet_sweep(s, [2, 2.5, 3], threads=threads).to_dict() == cli
