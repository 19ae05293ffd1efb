"""The two scripts of python/examples run headless (matplotlib's Agg backend) in a private
folder and print what the CLI computes for the same scenario, so they cannot rot."""
import os
import pathlib
import subprocess
import sys

import unthrottled
from conftest import ROOT, read_json

EXAMPLES = ROOT / "python" / "examples"


def run_example(name, *args, cwd):
    # The package this suite imports, also when PYTHONPATH was given relative to another folder.
    package_root = str(pathlib.Path(unthrottled.__file__).resolve().parents[1])
    env = dict(os.environ, MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join(filter(None, [package_root, os.environ.get("PYTHONPATH")])))
    r = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], cwd=cwd, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_plan_fly_plot_draws_the_figure_and_prints_the_cli_touchdowns(tmp_path, paper_landing, cli_fly):
    png = tmp_path / "plan_fly.png"
    out = run_example("plan_fly_plot.py", paper_landing, png, cwd=tmp_path)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    plan = read_json(cli_fly / "plan" / "plan.json")
    assert f"tf = {plan['tf']:.3f} s" in out
    compare = read_json(cli_fly / "compare.json")["compare"]
    for model, c in compare.items():
        line = next(l for l in out.splitlines() if l.startswith(model))
        assert f"touchdown error {c['touchdown_position_error_m']:.4f} m" in line
        assert f"vz {c['touchdown_vz_mps']:+.3f} m/s" in line


def test_sweep_row_of_the_scenarios_own_ratio_is_the_cli_plan_and_flight(tmp_path, paper_landing, cli_fly):
    # Two ratios: 1.02 and 1.03, the paper vehicle's own (scenarios/paper_landing.yaml).
    out = run_example("thrust_to_weight_sweep.py", paper_landing, 2, cwd=tmp_path)
    rows = [l.split() for l in out.splitlines()[1:]]
    assert [r[0] for r in rows] == ["1.02", "1.03"]
    assert all(r[1] == "solved" for r in rows), out
    plan = read_json(cli_fly / "plan" / "plan.json")
    full = read_json(cli_fly / "compare.json")["compare"]["full"]
    tw, _, tf, vz, error = rows[1]
    assert tf == f"{plan['tf']:.3f}"
    assert vz == f"{full['touchdown_vz_mps']:.4f}"
    assert error == f"{full['touchdown_position_error_m']:.4f}"
