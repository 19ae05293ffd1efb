#!/usr/bin/python3
"""`pip install .` the way a Python user installs (docs/python.md), offline, into a fresh venv:

    python3 -m venv --system-site-packages VENV && VENV/bin/pip install --no-build-isolation .

then, with no PYTHONPATH and from outside the source tree, imports unthrottled from the venv
and plans scenarios/paper_landing.yaml: the plan must be the CLI's (plan.json's fields but the
timings, reference.csv's columns, bit for bit) and end on the ground at the target. Loading
scenarios/solid_landing.yaml checks that its motor file is found beside the scenario.

    tests/python_install_test.py --binary build/unthrottled

PIP_NO_INDEX makes any download attempt fail the install. UNTHROTTLED_CMAKE_BUILD_DIR, when
set (ctest sets it), makes the build step reuse that configured tree.
"""
import argparse
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]

CHECK = r"""
import json, sys
import numpy as np
import unthrottled as u
venv, root, plan_dir = sys.argv[1:4]
assert u.__file__.startswith(venv), u.__file__
assert u._core.__file__.startswith(venv), u._core.__file__
plan = u.plan(u.load_scenario(root + "/scenarios/paper_landing.yaml"))
assert plan.solved, plan.status
with open(plan_dir + "/plan.json") as f:
    cli = json.load(f)
timings = {"solve_time_ms", "function_time_ms", "linear_solver_time_ms"}
def untimed(d):
    out = {k: v for k, v in d.items() if k not in timings}
    out["attempts"] = [{k: v for k, v in a.items() if k not in timings} for a in out.get("attempts", [])]
    return out
assert untimed(plan.to_dict()) == untimed(cli), (plan.to_dict(), cli)
table = np.genfromtxt(plan_dir + "/reference.csv", delimiter=",", names=True)
np.testing.assert_array_equal(plan.t, table["t"])
np.testing.assert_array_equal(plan.x, np.column_stack([table[c] for c in ("px", "pz", "vx", "vz", "theta", "q")]))
# On the ground, descending within the scenario's touchdown_vz_m_s [-0.5, -0.1] (to 1e-6,
# well above the planner's 1e-8 constraint tolerance).
assert abs(plan.x[-1, 1]) < 1e-6 and -0.5 - 1e-6 <= plan.x[-1, 3] <= -0.1 + 1e-6, plan.x[-1]
solid = u.load_scenario(root + "/scenarios/solid_landing.yaml")
print("installed module planned tf =", plan.tf, "s; solid_landing loads:", solid is not None)
"""


def run(args, **kwargs):
    shown = ["CHECK" if a is CHECK else str(a) for a in args]
    print("+", " ".join(shown), flush=True)
    subprocess.run(list(map(str, args)), check=True, **kwargs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", required=True, help="the unthrottled program (the CLI's plan)")
    args = parser.parse_args()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_CACHE_DIR="1")
    with tempfile.TemporaryDirectory(prefix="unthrottled_pip_") as tmp:
        venv = pathlib.Path(tmp) / "venv"
        run([sys.executable, "-m", "venv", "--system-site-packages", venv], env=env)
        run([venv / "bin" / "pip", "install", "--no-build-isolation", "."], cwd=ROOT, env=env)
        plan_dir = pathlib.Path(tmp) / "plan"
        run([args.binary, "plan", ROOT / "scenarios" / "paper_landing.yaml", "--out", plan_dir],
            env=env, stdout=subprocess.DEVNULL)
        run([venv / "bin" / "python", "-c", CHECK, venv, ROOT, plan_dir], cwd=tmp, env=env)


if __name__ == "__main__":
    main()
