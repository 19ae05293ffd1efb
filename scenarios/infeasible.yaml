# A landing the planner must refuse: the paper's start 2 m up, but at most 1 s to land.
# From rest the vehicle can fall at most (g - (T + dT_min)/m) t^2 / 2 = 0.34 m in 1 s, so
# `unthrottled plan` must end with exit code 3 and write nothing.
name: infeasible
description: paper landing with tf <= 1 s (cannot reach the ground in time)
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
initial_state: {px: -2, pz: 2, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
setpoint:      {px: 0, pz: 0, vx: 0, vz: -0.3, theta_deg: 0, q_deg_s: 0}
simulation:
  steps_per_period: 200
  t_max_s: 30
  models: [averaged]
planner:
  objective: min_time
  tf_min_s: 0.2
  tf_max_s: 1.0
  segments: 20           # proving infeasibility takes Ipopt ~190 iterations here, ~380 at 60
  initial_guess: straight_line
