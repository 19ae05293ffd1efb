# Pure vertical descent for the planner: from rest 5 m above the target. With delta_bar = 0
# this is a double integrator with acceleration in [(T + dT_min)/m - g, T/m - g], whose
# minimum-time descent is bang-bang with one switch (tests/planner_solve_test.cc): 6.38 s.
# It is the fastest *vertical* descent, a stationary point the planner keeps from this
# symmetric start (every iterate has px = vx = theta = q = 0), not the fastest descent: a
# tilted thrust loses more of its vertical part than the oscillation can (cos(delta_bar -
# theta) falls below (1 + cos A)/2), and a plan that swings 1 m sideways and back lands in
# 5.03 s (the same planner from a guess swung 0.5 m sideways).
name: vertical
description: vertical min-time descent from rest at 5 m, Table 1 vehicle
vehicle:
  mass: 3.0
  inertia: 0.12
  lever_arm: 0.52
  thrust_to_weight: 1.03
  gravity: 9.81
  delta_max_deg: 30
controller:
  nu_hz: 3
  thrust_factor: paper
initial_state: {px: 0, pz: 5, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
setpoint:      {px: 0, pz: 0, vx: 0, vz: -0.3, theta_deg: 0, q_deg_s: 0}
simulation:
  steps_per_period: 200
  t_max_s: 60
  models: [averaged]
planner:
  segments: 60
  objective: min_time
  tf_min_s: 0.5
  tf_max_s: 30
  touchdown_vz_m_s: [-0.5, -0.1]
