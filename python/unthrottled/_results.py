"""Result objects: the fields of the JSON files the CLI writes, as attributes, and the
columns of its CSV files as numpy arrays."""


class Record:
    """A JSON object with attribute access (nested objects are Records too); ``to_dict()``
    gives back the plain dict, ``keys()`` the field names in file order."""

    def __init__(self, fields):
        self._fields = dict(fields)

    def __getattr__(self, name):
        try:
            value = self.__dict__["_fields"][name]
        except KeyError:
            raise AttributeError(name) from None
        return Record(value) if isinstance(value, dict) else value

    def __getitem__(self, name):
        return getattr(self, name)

    def __contains__(self, name):
        return name in self._fields

    def __dir__(self):
        return list(self._fields) + list(super().__dir__())

    def keys(self):
        return self._fields.keys()

    def to_dict(self):
        return self._fields

    def __repr__(self):
        shown = ", ".join(f"{k}={v!r}" for k, v in list(self._fields.items())[:6])
        return f"{type(self).__name__}({shown}{', ...' if len(self._fields) > 6 else ''})"


class Plan(Record):
    """plan.json's fields (status, attempts, iterations, objective, tf, solve_time_ms, ...;
    attempts: the solver runs in order, each a dict of solver, linear_solver, status,
    message, iterations and solve_time_ms) and
    reference.csv's columns: t (n,), x (n, 6) = px, pz, vx, vz, theta, q, u (n, 2) =
    delta_bar, dT, A (n,), and with a motor tau, T, m (n,); for a spatial scenario x (n, 13) =
    px py pz vx vy vz qw qx qy qz wx wy wz, sx, sy, roll (n,) (tilt vector and unwrapped
    roll), u (n, 3) = delta_bar_1, delta_bar_2, dT, A (n,), and with a motor tau, T, m (n,)."""

    def __init__(self, scenario, run, fields, samples):
        super().__init__(fields)
        self.__dict__.update(samples)
        self.scenario = scenario
        self._run = run

    @property
    def solved(self):
        return self._run.solved


class Flight(Record):
    """summary.json's fields (model, stop_reason, touchdown, final_state, ...) and
    trajectory.csv's columns: t (n,), x (n, 6), control (n, 4) = delta, delta_bar, dT, A;
    for a spatial scenario x (n, 13) = px py pz vx vy vz qw qx qy qz wx wy wz and control
    (n, 7) = delta_1, delta_2, delta_bar_1, delta_bar_2, dT, A, roll_torque.
    After fly(), ``comparison`` holds the flight's entry of compare.json."""

    def __init__(self, columns):
        super().__init__(columns.pop("summary"))
        comparison = columns.pop("comparison", None)
        self.__dict__.update(columns)
        self.comparison = Record(comparison) if comparison is not None else None


class Fly(Record):
    """compare.json's fields (scenario, plan, gains, compare), the Plan flown and the
    flights by model name."""

    def __init__(self, plan, flights, fields):
        super().__init__(fields)
        self.plan = plan
        self.flights = flights


def _columns(rows):
    """A list of JSON objects with the same keys as {key: float64 array}."""
    import numpy as np
    return {k: np.array([r[k] for r in rows], dtype=np.float64) for k in (rows[0] if rows else {})}


class Motor(Record):
    """`motor --json`'s fields (name, total_impulse_ns, burn_time_s, peak_thrust_n, ...;
    with a scenario thrust_to_weight_min/max, hover_intervals, hover_time_s). ``curve``
    (the file's knots: time_s, thrust_n) and ``samples`` (time_s, thrust_n, and with a
    scenario mass_kg, thrust_to_weight) are dicts of float64 arrays; ``to_dict()`` gives
    the JSON as the CLI prints it."""

    def __init__(self, fields):
        super().__init__(fields)
        self.curve = _columns(fields["curve"])
        self.samples = _columns(fields["samples"])


class Window(Record):
    """window.json's fields (grid, touchdown, laws: oscillatory / plain with their plan's
    ignition and touchdown, landed_cells, area_s; area_ratio). ``cells`` holds window.csv's
    columns, the oscillatory law's cells then the plain law's: law and stop as lists of
    words, the rest (ignition_error_s, thrust_scale, landed 1/0, t_stop, px, vx, vz, theta,
    position_error, speed, tilt; a spatial window's px, py, vx, vy, vz, sx, sy in place of
    px, vx, vz, theta, and "model": "spatial" among the fields) as float64 arrays."""

    def __init__(self, fields, cells):
        super().__init__(fields)
        self.cells = cells


class MonteCarlo(Record):
    """summary.json's fields (runs, seed, model, reference, criteria, success_rate,
    touchdown percentiles, ...; guided: guidance). ``runs`` holds runs.csv's columns in run
    order: stop_reason as a list of words, the others as float64 arrays (run, the draws,
    the final state, errors, success 1/0; guided: replans, replan_failures; oracle:
    oracle_plan_solved)."""

    def __init__(self, fields, runs):
        super().__init__(fields)
        self.runs = runs
