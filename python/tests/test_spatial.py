"""Spatial scenarios in Python: simulate gives the CLI's trajectory.csv values (x with the
13 state columns, control with the 7 law columns) and lands; the planar-only calls raise
InputError."""
import numpy as np
import pytest

import unthrottled as u
from conftest import SCENARIOS, read_csv, read_json, run_cli

SPATIAL_STATE = ["px", "py", "pz", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "wx", "wy", "wz"]
SPATIAL_CONTROL = ["delta_1", "delta_2", "delta_bar_1", "delta_bar_2", "dT", "A", "roll_torque"]


def test_spatial_simulate_equals_the_cli_files_and_lands(tmp_path):
    scenario = SCENARIOS / "spatial_landing.yaml"
    flight = u.simulate(u.load_scenario(scenario), ["full"])["full"]
    run_cli("simulate", scenario, "--model", "full", "--out", tmp_path)
    csv = read_csv(tmp_path / "trajectory.csv")
    assert flight.x.shape == (len(csv["t"]), 13)
    np.testing.assert_array_equal(flight.x, np.column_stack([csv[c] for c in SPATIAL_STATE]))
    np.testing.assert_array_equal(flight.control, np.column_stack([csv[c] for c in SPATIAL_CONTROL]))
    assert flight.to_dict() == read_json(tmp_path / "summary.json")
    assert flight.touchdown["miss_m"] < 0.1 and flight.touchdown["speed_m_s"] < 1.0


def test_planar_only_calls_refuse_a_spatial_scenario():
    s = u.load_scenario(SCENARIOS / "spatial_landing.yaml")
    with pytest.raises(u.InputError, match="plan flies the planar lander only"):
        u.plan(s)
    gains = u.lqr(s)
    assert gains.roll == "free" and len(gains.K_delta_bar_1) == 12
