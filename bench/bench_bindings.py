#!/usr/bin/python3
"""Cost of the Python bindings: the same calls timed from Python (medians of repeated
runs, time.perf_counter) and in C++ (build/bench/bench_library, Google Benchmark medians).

    PYTHONPATH=build/python bench/bench_bindings.py [build]

Reports, per call: Python median, C++ median, and their difference (what the binding adds:
argument conversion, GIL release, building the result's dicts, numpy arrays and objects).
Targets: < 50 us added per call; plan() within 10 % of the C++ plan.
"""
import json
import pathlib
import statistics
import subprocess
import sys
import time

import unthrottled as u

build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build")
root = pathlib.Path(__file__).resolve().parents[1]


def median_seconds(call, repeats, inner=1):
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(inner):
            call()
        samples.append((time.perf_counter() - t0) / inner)
    return statistics.median(samples)


cpp = json.loads(subprocess.run(
    [str(build / "bench" / "bench_library"), "--benchmark_format=json",
     "--benchmark_repetitions=9", "--benchmark_report_aggregates_only=true"],
    check=True, capture_output=True, text=True).stdout)
cpp_median = {b["run_name"]: b["real_time"] * {"ms": 1e-3, "us": 1e-6, "ns": 1e-9}[b["time_unit"]]
              for b in cpp["benchmarks"] if b.get("aggregate_name") == "median"}

s = u.load_scenario(root / "scenarios" / "paper_landing.yaml")
u.plan(s)  # first call loads Ipopt's libraries
rows = [
    ("lqr(s)", median_seconds(lambda: u.lqr(s), 15, 200), cpp_median["BM_LqrJson"]),
    ("plan(s)", median_seconds(lambda: u.plan(s), 15), cpp_median["BM_PlanScenario"]),
]
attribute = median_seconds(lambda: s.nu_hz, 15, 10000)
print(f"{'call':10s} {'python':>12s} {'C++':>12s} {'added':>12s} {'ratio':>7s}")
for name, py, c in rows:
    print(f"{name:10s} {py * 1e6:10.1f}us {c * 1e6:10.1f}us {(py - c) * 1e6:10.1f}us {py / c:7.3f}")
print(f"a property read (s.nu_hz): {attribute * 1e9:.0f} ns")
