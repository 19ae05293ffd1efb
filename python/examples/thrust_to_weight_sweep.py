#!/usr/bin/python3
"""Sweeps the thrust-to-weight ratio of the paper's vehicle: for each T/W, plans the
min-time landing and flies it with the full model, printing the planned landing time and
how the flight touched down. Every scenario goes through the same validation as a file
(a T/W outside (1, 2/(1 + cos delta_max)) raises InputError naming the key and bound).

    PYTHONPATH=build/python python/examples/thrust_to_weight_sweep.py [scenarios/paper_landing.yaml [POINTS]]

POINTS (default 6) ratios are flown: 1.02, 1.03, ... in steps of 0.01.
"""
import sys

import numpy as np

import unthrottled as u

path = sys.argv[1] if len(sys.argv) > 1 else "scenarios/paper_landing.yaml"
points = int(sys.argv[2]) if len(sys.argv) > 2 else 6
fields = u.scenario_dict(path)
fields["tracking"]["models"] = ["full"]
print(f"{'T/W':>6} {'status':>10} {'tf [s]':>8} {'touchdown vz [m/s]':>19} {'error [m]':>10}")
for tw in 1.02 + 0.01 * np.arange(points):
    fields["vehicle"]["thrust_to_weight"] = round(float(tw), 3)
    s = u.scenario(fields, source=f"{path} (T/W {tw:.2f})")
    plan = u.plan(s)
    if not plan.solved:
        print(f"{tw:6.2f} {plan.status:>10}")
        continue
    full = u.fly(s, plan).flights["full"]
    print(f"{tw:6.2f} {plan.status:>10} {plan.tf:8.3f} {full.comparison.touchdown_vz_mps:19.4f} "
          f"{full.comparison.touchdown_position_error_m:10.4f}")
