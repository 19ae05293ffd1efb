#!/usr/bin/python3
"""Plans the paper's landing, flies the plan with every model of the scenario, and plots
the planned and flown paths and the gimbal angle (matplotlib) into plan_fly.png.

    PYTHONPATH=build/python python/examples/plan_fly_plot.py [scenarios/paper_landing.yaml] [out.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import unthrottled as u

PX, PZ = 0, 1

scenario = u.load_scenario(sys.argv[1] if len(sys.argv) > 1 else "scenarios/paper_landing.yaml")
result = u.fly(scenario)  # plans first; raises PlanError if the plan does not solve
plan = result.plan
print(f"plan: {plan.status} in {plan.iterations} iterations ({plan.solve_time_ms:.0f} ms), tf = {plan.tf:.3f} s")

fig, (path, gimbal) = plt.subplots(1, 2, figsize=(11, 4))
path.plot(plan.x[:, PX], plan.x[:, PZ], "k--", label="planned")
for model, flight in result.flights.items():
    c = flight.comparison
    print(f"{model:9s} {flight.stop_reason:10s} touchdown error {c.touchdown_position_error_m:.4f} m, "
          f"vz {c.touchdown_vz_mps:+.3f} m/s")
    path.plot(flight.x[:, PX], flight.x[:, PZ], label=model)
    gimbal.plot(flight.t, np.degrees(flight.control[:, 0]), lw=0.5, label=f"{model}: delta")
gimbal.plot(plan.t, np.degrees(plan.u[:, 0]), "k--", label="planned delta_bar")
path.set(xlabel="px [m]", ylabel="pz [m]", title=scenario.name, aspect="equal")
gimbal.set(xlabel="t [s]", ylabel="gimbal angle [deg]")
path.legend()
gimbal.legend(fontsize="small")
out = sys.argv[2] if len(sys.argv) > 2 else "plan_fly.png"
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"-> {out}")
