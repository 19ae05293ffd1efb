"""Spatial scenarios in Python: simulate gives the CLI's trajectory.csv values (x with the
13 state columns, control with the 7 law columns) and lands; floquet, floquet_sweep and
controllability give the CLI's JSON; the planar-only calls raise InputError."""
import json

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


TIMINGS = {"solve_time_ms", "function_time_ms", "linear_solver_time_ms"}


def without_timings(fields):
    out = {k: v for k, v in fields.items() if k not in TIMINGS}
    if "attempts" in out:
        out["attempts"] = [without_timings(a) for a in out["attempts"]]
    if "plan" in out:
        out["plan"] = without_timings(out["plan"])
    return out


@pytest.mark.parametrize("name", ["spatial_divert", "spatial_solid_landing"])
def test_spatial_plan_and_fly_equal_the_cli_files(tmp_path, name):
    scenario = SCENARIOS / f"{name}.yaml"
    flown = u.fly(u.load_scenario(scenario))
    run_cli("fly", scenario, "--out", tmp_path)
    plan = flown.plan
    assert plan.solved and plan.x.shape[1] == 13 and plan.u.shape[1] == 3
    assert without_timings(plan.to_dict()) == without_timings(read_json(tmp_path / "plan" / "plan.json"))
    csv = read_csv(tmp_path / "plan" / "reference.csv")
    np.testing.assert_array_equal(plan.x, np.column_stack([csv[c] for c in SPATIAL_STATE]))
    np.testing.assert_array_equal(plan.u, np.column_stack([csv[c] for c in ["delta_bar_1", "delta_bar_2", "dT"]]))
    motor = ["tau", "T", "m"] if name == "spatial_solid_landing" else []
    for column in ["t", "sx", "sy", "roll", "A"] + motor:
        np.testing.assert_array_equal(getattr(plan, column), csv[column])
    cli = read_json(tmp_path / "compare.json")
    assert sorted(flown.flights) == sorted(cli["compare"]) == ["actuator", "averaged", "full"]
    for model, flight in flown.flights.items():
        assert flight.comparison.to_dict() == cli["compare"][model]
        trajectory = read_csv(tmp_path / model / "trajectory.csv")
        np.testing.assert_array_equal(flight.x, np.column_stack([trajectory[c] for c in SPATIAL_STATE]))
        assert flight.comparison.touchdown_position_error_m < 0.1


def test_planar_only_calls_refuse_a_spatial_scenario():
    s = u.load_scenario(SCENARIOS / "spatial_landing.yaml")
    with pytest.raises(u.InputError, match="has no 'planner' section"):
        u.plan(s)
    gains = u.lqr(s)
    assert gains.roll == "free" and len(gains.K_delta_bar_1) == 12


def test_spatial_floquet_and_controllability_equal_the_cli_json():
    path = SCENARIOS / "spatial_hover.yaml"
    s = u.load_scenario(path)
    f = u.floquet(s)
    assert f.to_dict() == json.loads(run_cli("floquet", path, "--json"))
    assert f.stable and len(f.multipliers) == 10
    assert all(abs(m["abs"] - 1.0) < 1e-6 for m in f.neutral_multipliers) and len(f.neutral_multipliers) == 2
    c = u.controllability(s)
    assert c.to_dict() == json.loads(run_cli("controllability", path, "--json"))
    # Roll free, axisymmetric: the linearization misses vz, roll and roll rate; the brackets
    # reach vz and roll (tilt-x/tilt-y bracket), the roll rate is conserved.
    assert (c.kalman_rank, c.lie_rank) == (8, 10) and c.lie_unreached == ["wz"]


def test_spatial_floquet_sweep_lowest_frequency_is_the_planar_one():
    nu = [0.35, 0.36, 0.37, 0.38]
    spatial = u.floquet_sweep(u.load_scenario(SCENARIOS / "spatial_hover.yaml"), nu, threads=2)
    planar = u.floquet_sweep(u.load_scenario(SCENARIOS / "hover.yaml"), nu, orbit="transient", threads=2)
    assert spatial.lowest_nu_with_orbit_hz == planar.lowest_nu_with_orbit_hz == 0.37
    cli = json.loads(run_cli("floquet", SCENARIOS / "spatial_hover.yaml", "--sweep", "0.35:0.38:0.01", "--json"))
    assert spatial.to_dict() == cli


def test_spatial_floquet_refuses_the_planar_only_methods():
    s = u.load_scenario(SCENARIOS / "spatial_hover.yaml")
    with pytest.raises(ValueError, match="central differences only"):
        u.floquet(s, method="variational")
    with pytest.raises(ValueError, match="transient integration only"):
        u.floquet_sweep(s, [3.0], orbit="newton")


def test_spatial_montecarlo_equals_the_cli_files(tmp_path):
    path = SCENARIOS / "spatial_landing_dispersed.yaml"
    run_cli("montecarlo", path, "--runs", "6", "--seed", "3", "--out", tmp_path / "mc")
    mc = u.montecarlo(u.load_scenario(path), runs=6, seed=3, threads=2)
    assert mc.to_dict() == read_json(tmp_path / "mc" / "summary.json")
    with open(tmp_path / "mc" / "runs.csv") as f:
        import csv
        rows = list(csv.DictReader(f))
    for column in ("py0", "tilt_x0_deg", "wind_y_n", "py", "vy", "roll_deg", "success"):
        np.testing.assert_array_equal(mc.runs[column], [float(r[column]) for r in rows])
    with pytest.raises(u.InputError, match="has no planner section"):
        u.montecarlo(u.load_scenario(path), runs=2, oracle=True)


def test_spatial_integral_action_simulates_as_the_cli_and_floquet_refuses_it(tmp_path):
    text = (SCENARIOS / "spatial_hover.yaml").read_text()
    key = "  thrust_factor: paper\n"
    path = tmp_path / "spatial_hover_integral.yaml"
    path.write_text(text.replace(key, key + "  integral:\n    enabled: true\n    weights: [0.1, 1]\n"))
    s = u.load_scenario(path)
    flight = u.simulate(s, ["actuator"])["actuator"]
    run_cli("simulate", path, "--model", "actuator", "--out", tmp_path / "o")
    csv = read_csv(tmp_path / "o" / "trajectory.csv")
    np.testing.assert_array_equal(flight.x, np.column_stack([csv[c] for c in SPATIAL_STATE]))
    plain = u.simulate(u.load_scenario(SCENARIOS / "spatial_hover.yaml"), ["actuator"])["actuator"]
    assert not np.array_equal(flight.x, plain.x)  # the integrators act
    with pytest.raises(ValueError, match="no integral action"):
        u.floquet(s)


@pytest.mark.parametrize("law", ["guided", "oracle", "no_guidance"])
def test_spatial_planned_montecarlo_equals_the_cli_runs_csv(tmp_path, law):
    path = SCENARIOS / "spatial_landing_guided.yaml"
    flags = {"guided": [], "oracle": ["--oracle"], "no_guidance": ["--no-guidance"]}[law]
    run_cli("montecarlo", path, "--runs", "2", "--seed", "3", *flags, "--out", tmp_path / "mc")
    mc = u.montecarlo(u.load_scenario(path), runs=2, seed=3, threads=2,
                      oracle=law == "oracle", no_guidance=law == "no_guidance")
    assert mc.to_dict() == read_json(tmp_path / "mc" / "summary.json")
    with open(tmp_path / "mc" / "runs.csv") as f:
        import csv
        rows = list(csv.DictReader(f))
    assert set(mc.runs) == set(rows[0])
    assert mc.runs["stop_reason"] == [r["stop_reason"] for r in rows]
    for column, values in mc.runs.items():
        if column != "stop_reason":
            np.testing.assert_array_equal(values, [float(r[column]) for r in rows], err_msg=column)


def cheap_solid_guided(tmp_path):
    """spatial_solid_landing_guided.yaml made cheap to fly (its runs cost ~30 s each): 20
    planner segments, re-plans at 2 Hz on 10 segments within 30 iterations."""
    text = (SCENARIOS / "spatial_solid_landing_guided.yaml").read_text()
    for old, new in [("file: ../data/motors/", f"file: {SCENARIOS.parent}/data/motors/"),
                     ("  segments: 60", "  segments: 20"), ("  rate_hz: 4 ", "  rate_hz: 2 "),
                     ("  segments: 20\n  max_iterations: 80", "  segments: 10\n  max_iterations: 30")]:
        assert old in text, old
        text = text.replace(old, new, 1)
    path = tmp_path / "solid_guided.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("law", ["guided", "oracle_after_ignition"])
def test_spatial_solid_montecarlo_equals_the_cli_runs_csv(tmp_path, law):
    path = cheap_solid_guided(tmp_path)
    flags = {"guided": [], "oracle_after_ignition": ["--oracle-after-ignition"]}[law]
    run_cli("montecarlo", path, "--runs", "1", "--seed", "7", *flags, "--out", tmp_path / "mc")
    mc = u.montecarlo(u.load_scenario(path), runs=1, seed=7, threads=2,
                      oracle_after_ignition=law == "oracle_after_ignition")
    assert mc.to_dict() == read_json(tmp_path / "mc" / "summary.json")
    with open(tmp_path / "mc" / "runs.csv") as f:
        import csv
        rows = list(csv.DictReader(f))
    assert set(mc.runs) == set(rows[0])
    for column, values in mc.runs.items():
        if column != "stop_reason":
            np.testing.assert_array_equal(values, [float(r[column]) for r in rows], err_msg=column)
    assert mc.runs["motor_thrust_scale"][0] != 1.0  # the motor's draws
