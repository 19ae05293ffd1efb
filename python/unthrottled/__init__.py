"""unthrottled from Python: plan and fly propulsive landings of constant-thrust rockets with
oscillatory thrust-vector control.

    import unthrottled as u
    s = u.load_scenario("scenarios/paper_landing.yaml")
    plan = u.plan(s)                       # plan.json fields + reference.csv columns
    result = u.fly(s, plan)                # compare.json fields, result.flights["full"]
    print(result.flights["full"].touchdown.vz, plan.x.shape)

Every result has the fields of the JSON file the CLI writes for the same job and numpy
arrays for the CSV columns. Bad input raises InputError (``source:line: key: problem``).
Long calls release the GIL.
"""
import json as _json
import os as _os

from . import _core
from ._errors import InputError, PlanError
from ._results import Flight, Fly, MonteCarlo, Motor, Plan, Record, Window

__all__ = ["InputError", "PlanError", "Record", "Plan", "Flight", "Fly", "Scenario",
           "load_scenario", "scenario", "scenario_dict", "plan", "simulate", "track", "fly",
           "compare", "lqr", "floquet", "floquet_sweep", "controllability", "Motor", "motor",
           "Window", "window", "MonteCarlo", "montecarlo"]

Scenario = _core.Scenario


def load_scenario(path):
    """Reads and validates a scenario file (YAML), as every command does."""
    return _core.load_scenario(_os.fspath(path))


def scenario_dict(path):
    """A scenario file as nested dicts (to edit and pass to scenario())."""
    return _core.scenario_dict(_os.fspath(path))


def scenario(fields, source="<dict>"):
    """A scenario from a dict with the keys of a scenario file, validated like a file.
    Errors name ``source``, the line of the key in the dict written as indented JSON, the
    key and the bound. Relative paths in it (motor.file) are taken from the folder of
    ``source``."""
    return _core.parse_scenario(_json.dumps(fields, indent=1), source)


def plan(scenario, warm_start=None, verbose=False):
    """Plans the landing (the `plan` command). A failed solve is a Plan with solved False
    and its status; fly() refuses it."""
    if scenario.is_spatial:
        if warm_start:
            raise ValueError(f"{scenario.file}: warm_start: not available for a spatial scenario")
        run = _core.plan_spatial(scenario, verbose)
        return Plan(scenario, run, _core.spatial_plan_json(scenario, run), _core.spatial_plan_samples(run))
    run = _core.plan(scenario, _os.fspath(warm_start) if warm_start else "", verbose)
    return Plan(scenario, run, _core.plan_json(scenario, run), _core.plan_samples(run))


def _require_solved(p):
    if not p.solved:
        failure = _core.spatial_plan_failure if p.scenario.is_spatial else _core.plan_failure
        raise PlanError(failure(p.scenario, p._run), p)


def simulate(scenario, models=None):
    """Flies the regulation law (the `simulate` command): {model: Flight}, for `models`
    (names, default the scenario's simulation.models)."""
    flights = _core.simulate(scenario, list(models or []))
    return {f["summary"]["model"]: Flight(f) for f in flights}


def track(scenario, reference, model="full"):
    """Flies a planned reference (the `track` command): a Plan, or the path of a
    reference.csv (checked against the scenario's vehicle)."""
    if isinstance(reference, Plan):
        _require_solved(reference)
        return Flight(_core.track_plan(scenario, reference._run, model))
    return Flight(_core.track_file(scenario, _os.fspath(reference), model))


def fly(scenario, plan_result=None):
    """Plans (unless given a Plan), flies the plan with every model of tracking.models and
    compares (the `fly` command). Raises PlanError when the plan did not solve."""
    p = plan_result if plan_result is not None else plan(scenario)
    _require_solved(p)
    flights, fields = (_core.fly_spatial if scenario.is_spatial else _core.fly)(scenario, p._run)
    return Fly(p, {name: Flight(f) for name, f in flights.items()}, fields)


def _trajectory(item):
    if isinstance(item, (Plan, Flight)):
        delta = item.control[:, 0] if isinstance(item, Flight) else []
        return item.t, item.x, delta
    columns = _core.read_trajectory_csv(_os.fspath(item))
    return columns["t"], columns["x"], columns["delta"]


def compare(planned, flown):
    """Planned versus flown (the `compare` command): each a Plan / Flight or the path of a
    reference.csv / trajectory.csv. A Record with the fields of `compare --json`."""
    tp, xp, _ = _trajectory(planned)
    tf, xf, delta = _trajectory(flown)
    return Record(_core.compare(tp, xp, tf, xf, delta))


def lqr(scenario):
    """Hover LQR gains and closed-loop eigenvalues (`lqr --json`)."""
    return Record(_core.lqr(scenario))


def controllability(scenario):
    """Kalman and Lie-bracket ranks (`controllability --json`)."""
    return Record(_core.controllability(scenario))


def floquet(scenario, nu_hz=0.0, method=None, model="full", orbit=None):
    """Floquet multipliers of the hover orbit at nu_hz (0: the scenario's frequency),
    `floquet --json`. method and orbit default to variational and newton (a spatial
    scenario: central and transient, its only ones)."""
    return Record(_core.floquet(scenario, float(nu_hz), method or "", model, orbit or ""))


def floquet_sweep(scenario, nu_hz, method=None, model="full", orbit=None, threads=0):
    """Floquet multipliers at every frequency of nu_hz on `threads` threads (0: every
    core), `floquet --sweep --json`; method and orbit as for floquet."""
    return Record(_core.floquet_sweep(scenario, [float(f) for f in nu_hz], method or "", model,
                                      orbit or "", int(threads)))


def motor(file, name="", scenario=None):
    """A solid motor's report (`motor FILE [--name NAME] [--scenario S] --json`): the motor
    `name` of the RASP .eng file (default the first); with a Scenario also its vehicle's
    thrust-to-weight over the burn and the intervals in which it can hover (eq. 29)."""
    return Motor(_core.motor(_os.fspath(file), name, scenario))


def window(scenario, threads=0, verbose=False, guided=False, oracle=False,
           oracle_after_ignition=False):
    """The landing window of a solid-motor scenario (the `window` command): the oscillatory
    and the plain TVC law's plans flown over the grid of ignition-time and thrust-scale
    errors on `threads` threads (0: every core; the cells do not depend on it); `guided`
    adds the oscillatory law re-planning in flight (the scenario's guidance section),
    `oracle` each cell planned for its truth motor, `oracle_after_ignition` the same known
    only from the ignition on (`--guided`, `--oracle`, `--oracle-after-ignition`). A spatial
    scenario flies its two plans with the full spatial model (its guided and oracle laws
    raise InputError for now). Raises PlanError when a plan does not solve."""
    out = _core.window(scenario, verbose, int(threads), bool(guided), bool(oracle),
                       bool(oracle_after_ignition))
    if "failure" in out:
        raise PlanError(out["failure"], None)
    return Window(out["fields"], out["cells"])


def montecarlo(scenario, runs, seed=1, threads=0, oracle=False, no_guidance=False,
               oracle_after_ignition=False):
    """`runs` dispersed landings (the `montecarlo` command) drawn from the scenario's
    dispersions with `seed`, on `threads` threads (0: every core; the result does not
    depend on it); a spatial scenario's runs have the 3-D columns of its runs.csv. Guided when the scenario has a guidance section (unless no_guidance);
    oracle plans each run for its truth vehicle; oracle_after_ignition (solid motors) knows
    that truth only from the motor's ignition on, commanded at the pre-flight plan's ignition
    (the limit of a causal guidance). Raises PlanError when the plan does not solve, and
    ValueError for both oracles at once."""
    out = _core.montecarlo(scenario, int(runs), int(seed), bool(oracle), bool(no_guidance),
                           int(threads), bool(oracle_after_ignition))
    if "failure" in out:
        raise PlanError(out["failure"], None)
    return MonteCarlo(out["fields"], out["runs"])
