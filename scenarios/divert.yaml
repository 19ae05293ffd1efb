# A longer lateral divert for the planner: start 8 m up and 10 m to the left, at rest, and
# land at the origin. Table 1 vehicle; angles in degrees, everything else SI.
name: divert
description: 10 m lateral divert from 8 m, Table 1 vehicle, min-time plan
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
  Q: [1, 1, 1, 100, 1, 0.1]
  R: [10, 1]
initial_state: {px: -10, pz: 8, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
setpoint:      {px: 0, pz: 0, vx: 0, vz: -0.3, theta_deg: 0, q_deg_s: 0}
simulation:
  steps_per_period: 200
  t_max_s: 60
  models: [averaged]
planner:
  transcription: hermite_simpson
  segments: 60
  objective: min_time
  tf_min_s: 1
  tf_max_s: 60
  touchdown_vz_m_s: [-0.5, -0.1]
  theta_max_deg: 30
  glide_slope_deg: 20    # stay above a 20 deg cone around the target
  initial_guess: lqr
tracking:
  gains: tvlqr           # the hover LQR leaves the full model 0.28 m short on this long divert
