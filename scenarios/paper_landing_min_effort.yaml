# The paper vehicle's landing as a fixed-time minimum-effort problem, posed identically in
# PSOPT (Hermite-Simpson, 61 nodes, exact Hessian, MUMPS) for a side-by-side timing of the
# two planners: from the paper's start 2 m up and 2 m to the left, at rest, land at the
# origin in exactly 6 s descending at exactly 0.3 m/s (zero touchdown tolerances). The
# effort weights normalize each input by its range: 1/delta_max^2 on delta_bar, 1/dT_min^2
# on the thrust increment from hover (dT_min = -2.03058 N for T/W 1.03 and the paper thrust
# factor), 1/(20 deg)^2 on the pitch, which is also bounded to +/- 20 deg. No input-rate
# limits, straight-line guess, Ipopt tolerance 1e-6. Angles in degrees, everything else SI.
name: paper_landing_min_effort
description: Table 1 vehicle, x0 = [-2, 2, 0, 0, 0, 0], fixed tf = 6 s, min effort (PSOPT comparison)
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
initial_state: {px: -2, pz: 2, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
setpoint:      {px: 0, pz: 0, vx: 0, vz: -0.3, theta_deg: 0, q_deg_s: 0}
simulation:
  steps_per_period: 200
  t_max_s: 30
  models: [averaged]
planner:
  transcription: hermite_simpson
  segments: 60
  objective: min_effort
  # 1/(30 deg)^2 = 3.64756 1/rad^2, 1/(2.03058 N)^2 = 0.242527 1/N^2
  effort_weights: [3.6475626111241604, 0.2425270052657071]
  attitude_weight: 8.207015875029361   # 1/(20 deg)^2 in 1/rad^2
  final_time_s: 6
  touchdown_vz_m_s: [-0.3, -0.3]
  px_tolerance_m: 0
  vx_tolerance_m_s: 0
  theta_tolerance_deg: 0
  q_tolerance_deg_s: 0
  theta_max_deg: 20
  delta_bar_rate_max_deg_s: none       # no input-rate rows
  thrust_increment_rate_max_n_s: none
  initial_guess: straight_line
  tolerance: 1e-6
