"""montecarlo() gives summary.json's fields and runs.csv's columns of the CLI's
`montecarlo` for the same scenario, runs and seed, for 1 and 2 threads alike."""
import csv

import numpy as np
import pytest

import unthrottled as u
from conftest import SCENARIOS, read_json, run_cli

SCENARIO = SCENARIOS / "paper_landing_dispersed.yaml"


@pytest.fixture(scope="module")
def cli_runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("montecarlo")
    run_cli("montecarlo", SCENARIO, "--runs", 12, "--seed", 42, "--out", out)
    with open(out / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    return read_json(out / "summary.json"), rows


def test_montecarlo_equals_summary_json_and_runs_csv(cli_runs):
    summary, rows = cli_runs
    mc = u.montecarlo(u.load_scenario(SCENARIO), runs=12, seed=42, threads=1)
    assert mc.to_dict() == summary
    assert mc.runs["stop_reason"] == [r["stop_reason"] for r in rows]
    for column, values in mc.runs.items():
        if column == "stop_reason":
            continue
        assert values.dtype == np.float64 and values.shape == (12,)
        np.testing.assert_array_equal(values, [float(r[column]) for r in rows], err_msg=column)
    assert set(mc.runs) == set(rows[0])


def test_montecarlo_does_not_depend_on_the_thread_count():
    s = u.load_scenario(SCENARIO)
    one, two = u.montecarlo(s, 6, seed=7, threads=1), u.montecarlo(s, 6, seed=7, threads=2)
    assert one.to_dict() == two.to_dict()
    for column in one.runs:
        np.testing.assert_array_equal(np.asarray(one.runs[column]), np.asarray(two.runs[column]))


def test_the_after_ignition_oracle_equals_the_cli_and_excludes_the_other_oracle(tmp_path):
    scenario = SCENARIOS / "solid_landing_guided.yaml"
    run_cli("montecarlo", scenario, "--runs", 3, "--seed", 42, "--oracle-after-ignition",
            "--out", tmp_path)
    with open(tmp_path / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    s = u.load_scenario(scenario)
    mc = u.montecarlo(s, runs=3, seed=42, threads=1, oracle_after_ignition=True)
    assert mc.to_dict() == read_json(tmp_path / "summary.json")
    assert mc.to_dict()["law"] == "oracle_after_ignition"
    assert set(mc.runs) == set(rows[0])  # oracle_plan_solved included
    np.testing.assert_array_equal(mc.runs["oracle_plan_solved"],
                                  [float(r["oracle_plan_solved"]) for r in rows])
    with pytest.raises(ValueError, match="choose one oracle"):
        u.montecarlo(s, runs=1, oracle=True, oracle_after_ignition=True)
