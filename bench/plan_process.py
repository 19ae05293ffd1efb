#!/usr/bin/python3
"""The whole `unthrottled plan` process, start-up included: what a user waits for from the
shell (the PSOPT comparison times PSOPT's whole process the same way).

    bench/plan_process.py [build] [--scenario FILE] [--runs N] [--nlp-solver ipopt|interior_point]

Runs `unthrottled plan SCENARIO` N times (default scenarios/paper_landing_min_effort.yaml,
the PSOPT problem; N = 30), interleaved with `unthrottled --help` (loading the program and
its shared libraries, parsing nothing) and /bin/true (starting any process). Reports per
command the wall time's minimum and median (time.perf_counter around the child), its page
faults (the child's ru_minflt + ru_majflt from wait4) and, for `plan`, the solve time the
planner reports (solve_time_ms of --json): the rest of the process is start-up, reading the
scenario and writing the plan. --nlp-solver: a copy of the scenario with that planner.nlp_solver
(next to the scenario, so its relative paths hold; removed afterwards). Target: the whole plan
process <= 45 ms on a 2-core machine.
Wall times on a shared machine vary with its load; the minimum is the figure to compare.
"""
import json
import os
import pathlib
import statistics
import sys
import tempfile
import time


def run(argv):
    """Wall ms, page faults and stdout of one child process."""
    read_end, write_end = os.pipe()
    t0 = time.perf_counter()
    pid = os.posix_spawn(argv[0], argv, os.environ,
                         file_actions=[(os.POSIX_SPAWN_DUP2, write_end, 1),
                                       (os.POSIX_SPAWN_CLOSE, read_end)])
    os.close(write_end)
    chunks = []
    while chunk := os.read(read_end, 65536):
        chunks.append(chunk)
    os.close(read_end)
    _, status, usage = os.wait4(pid, 0)
    wall_ms = (time.perf_counter() - t0) * 1e3
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"plan_process: {' '.join(argv)} exited with {os.waitstatus_to_exitcode(status)}")
    return wall_ms, usage.ru_minflt + usage.ru_majflt, b"".join(chunks).decode()


def main():
    args = sys.argv[1:]
    root = pathlib.Path(__file__).resolve().parents[1]
    scenario = root / "scenarios" / "paper_landing_min_effort.yaml"
    runs = 30
    build = None
    nlp_solver = None
    while args:
        a = args.pop(0)
        if a == "--scenario" and args:
            scenario = pathlib.Path(args.pop(0))
        elif a == "--runs" and args:
            runs = int(args.pop(0))
        elif a == "--nlp-solver" and args:
            nlp_solver = args.pop(0)
        elif not a.startswith("--") and build is None:
            build = pathlib.Path(a)
        else:
            sys.exit(__doc__)
    program = str((build or root / "build") / "unthrottled")
    if not os.access(program, os.X_OK):
        sys.exit(f"plan_process: {program}: not an executable (build it, or pass the build folder)")
    copy, label = None, scenario.name
    if nlp_solver is not None:
        label = f"{scenario.name} with nlp_solver {nlp_solver}"
        text = scenario.read_text()
        if "\nplanner:" not in text:
            sys.exit(f"plan_process: {scenario}: no planner section")
        head, _, rest = text.partition("\nplanner:")
        rest = rest.split("\n", 1)
        fd, name = tempfile.mkstemp(suffix=".yaml", prefix=".plan_process_", dir=scenario.parent)
        with os.fdopen(fd, "w") as f:
            f.write(f"{head}\nplanner:{rest[0]}\n  nlp_solver: {nlp_solver}\n{rest[1] if len(rest) > 1 else ''}")
        copy = scenario = pathlib.Path(name)
    try:
        measure(program, scenario, runs, label)
    finally:
        if copy is not None:
            copy.unlink()


def measure(program, scenario, runs, label):
    """Times the three commands, interleaved, and prints the table."""
    with tempfile.TemporaryDirectory() as out:
        commands = {
            "/bin/true": ["/bin/true"],
            "unthrottled --help": [program, "--help"],
            "unthrottled plan": [program, "plan", str(scenario), "--out", out, "--json"],
        }
        wall = {name: [] for name in commands}
        faults = {name: [] for name in commands}
        solve_ms = []
        for _ in range(runs):
            for name, argv in commands.items():
                ms, f, stdout = run(argv)
                wall[name].append(ms)
                faults[name].append(f)
                if name == "unthrottled plan":
                    solve_ms.append(json.loads(stdout)["solve_time_ms"])
    print(f"{label}, {runs} runs each, interleaved")
    print(f"{'command':<20} {'wall min':>9} {'p50':>7} {'faults p50':>11}")
    for name in commands:
        print(f"{name:<20} {min(wall[name]):8.1f}  {statistics.median(wall[name]):6.1f} "
              f"{statistics.median(faults[name]):11.0f}")
    print(f"plan solve_time_ms   {min(solve_ms):8.1f}  {statistics.median(solve_ms):6.1f}")


if __name__ == "__main__":
    main()
