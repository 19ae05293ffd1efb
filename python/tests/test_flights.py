"""plan, fly, track, simulate and compare give the values of the CLI's files for the same
scenario, as numpy arrays of the stated shapes."""
import threading

import numpy as np
import pytest

import unthrottled as u
from conftest import STATE_COLUMNS, read_csv, read_json, run_cli

# Timings differ from run to run; every other field must be equal.
TIMINGS = {"solve_time_ms", "function_time_ms", "linear_solver_time_ms"}


def without_timings(plan_fields):
    fields = {k: v for k, v in plan_fields.items() if k not in TIMINGS}
    if "attempts" in fields:
        fields["attempts"] = [without_timings(a) for a in fields["attempts"]]
    return fields


@pytest.fixture(scope="module")
def flown(paper_landing):
    return u.fly(u.load_scenario(paper_landing))


def test_plan_equals_plan_json_and_reference_csv(flown, cli_fly):
    plan = flown.plan
    assert plan.solved and plan.status == "solved"
    assert without_timings(plan.to_dict()) == without_timings(read_json(cli_fly / "plan" / "plan.json"))
    csv = read_csv(cli_fly / "plan" / "reference.csv")
    np.testing.assert_array_equal(plan.t, csv["t"])
    np.testing.assert_array_equal(plan.x, np.column_stack([csv[c] for c in STATE_COLUMNS]))
    np.testing.assert_array_equal(plan.u, np.column_stack([csv["delta_bar"], csv["dT"]]))
    np.testing.assert_array_equal(plan.A, csv["A"])


def test_fly_equals_compare_json_and_each_flight(flown, cli_fly):
    cli = read_json(cli_fly / "compare.json")
    assert flown.compare.to_dict() == cli["compare"]
    assert flown.gains == cli["gains"]
    assert sorted(flown.flights) == sorted(cli["compare"])
    for model, flight in flown.flights.items():
        assert flight.comparison.to_dict() == cli["compare"][model]
        assert flight.to_dict() == read_json(cli_fly / model / "summary.json")
        csv = read_csv(cli_fly / model / "trajectory.csv")
        np.testing.assert_array_equal(flight.t, csv["t"])
        np.testing.assert_array_equal(flight.x, np.column_stack([csv[c] for c in STATE_COLUMNS]))
        np.testing.assert_array_equal(
            flight.control, np.column_stack([csv[c] for c in ["delta", "delta_bar", "dT", "A"]]))


def test_arrays_are_float64_with_one_row_per_sample(flown):
    plan = flown.plan
    n = plan.t.shape[0]
    assert n > plan.segments  # samples_per_segment (>= 1) rows per segment
    for array, shape in [(plan.t, (n,)), (plan.x, (n, 6)), (plan.u, (n, 2)), (plan.A, (n,))]:
        assert array.dtype == np.float64 and array.shape == shape and array.flags.c_contiguous
    flight = flown.flights["full"]
    m = flight.t.shape[0]
    assert m == flight.steps + 1
    assert flight.x.shape == (m, 6) and flight.control.shape == (m, 4)
    assert flight.x.dtype == np.float64 and flight.control.dtype == np.float64


def test_track_of_the_plan_equals_track_of_its_file(paper_landing, flown, cli_fly, tmp_path):
    s = u.load_scenario(paper_landing)
    reference = cli_fly / "plan" / "reference.csv"
    from_file = u.track(s, reference, "averaged")
    run_cli("track", paper_landing, "--reference", reference, "--model", "averaged", "--out", tmp_path)
    csv = read_csv(tmp_path / "trajectory.csv")
    np.testing.assert_array_equal(from_file.x, np.column_stack([csv[c] for c in STATE_COLUMNS]))
    assert from_file.to_dict() == read_json(tmp_path / "summary.json")
    # The in-memory reference is the file's, value for value: the same flight.
    np.testing.assert_array_equal(u.track(s, flown.plan, "averaged").x, from_file.x)


def test_simulate_equals_the_cli(paper_landing, tmp_path):
    flights = u.simulate(u.load_scenario(paper_landing))
    run_cli("simulate", paper_landing, "--out", tmp_path)
    assert sorted(flights) == ["averaged", "full"]  # the scenario's simulation.models
    for model, flight in flights.items():
        assert flight.to_dict() == read_json(tmp_path / model / "summary.json")
        csv = read_csv(tmp_path / model / "trajectory.csv")
        np.testing.assert_array_equal(flight.t, csv["t"])
        np.testing.assert_array_equal(flight.x, np.column_stack([csv[c] for c in STATE_COLUMNS]))


def test_compare_of_objects_equals_compare_of_files(flown, cli_fly):
    cli = read_json(cli_fly / "compare.json")["compare"]["full"]
    assert u.compare(flown.plan, flown.flights["full"]).to_dict() == cli
    files = u.compare(cli_fly / "plan" / "reference.csv", cli_fly / "full" / "trajectory.csv")
    assert files.to_dict() == cli


def test_a_failed_plan_is_reported_and_not_flown():
    s = u.load_scenario(u_scenarios() / "infeasible.yaml")
    plan = u.plan(s)
    assert not plan.solved and plan.status != "solved"
    # The summary's attempts: the interior point first, Ipopt's verdict last.
    assert plan.attempts[0]["solver"] == "interior_point"
    assert plan.attempts[0]["status"] == "failed"
    assert plan.attempts[-1]["solver"] == "ipopt"
    assert plan.attempts[-1]["message"] == "LOCAL_INFEASIBILITY"
    assert plan.iterations == sum(a["iterations"] for a in plan.attempts)
    with pytest.raises(u.PlanError, match="Ipopt status LOCAL_INFEASIBILITY"):
        u.fly(s, plan)


def u_scenarios():
    from conftest import SCENARIOS
    return SCENARIOS


def test_long_calls_release_the_gil(paper_landing):
    # While another thread plans, this one keeps running Python. Were the GIL held for the
    # whole solve (tens of ms), the loop below would get no turn until it ended.
    s = u.load_scenario(paper_landing)
    started, done = threading.Event(), threading.Event()

    def work():
        started.set()
        u.fly(s)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    turns = 0
    while not done.is_set():
        turns += 1
    worker.join()
    assert turns > 1000
