# The paper's landing case study (Sec. 3.2, Table 1) with the fastest possible plan: start
# 2 m up and 2 m to the left, land at the origin. The min-time plan rides the input bounds
# (bang-bang mean thrust), so the law has no thrust left to correct with: the full and
# averaged models follow it, but the second-order gimbal actuator's lag makes the actuator
# model touch down at 1.04 m/s, 0.09 m off (scenarios/paper_landing.yaml keeps a margin and
# lands all three). Angles in degrees; everything else SI.
name: paper_landing_min_time
description: Table 1 vehicle, x0 = [-2, 2, 0, 0, 0, 0], min-time plan, nu = 3 Hz
vehicle:
  mass: 3.0              # kg
  inertia: 0.12          # kg m^2, pitch inertia about the CG
  lever_arm: 0.52        # m, gimbal to CG
  thrust_to_weight: 1.03 # T / (m g); must lie in (1, 2/(1 + cos delta_max))
  gravity: 9.81          # m/s^2
  delta_max_deg: 30      # gimbal limit
controller:
  nu_hz: 3               # oscillation frequency
  thrust_factor: paper   # paper: (1 + cos A)/2, bessel: exact J0(A)
  Q: [1, 1, 1, 100, 1, 0.1]   # LQR weights on px, pz, vx, vz, theta, q (eq. 51)
  R: [10, 1]                  # LQR weights on delta_bar (rad), dT (N)
initial_state: {px: -2, pz: 2, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
setpoint:      {px: 0, pz: 0, vx: 0, vz: -0.3, theta_deg: 0, q_deg_s: 0}
actuator:
  natural_frequency_rad_s: 50
  damping: 0.7
simulation:
  steps_per_period: 200  # RK4 step h = period / 200 (1.67 ms at 3 Hz)
  t_max_s: 30
  models: [full, averaged]
planner:                 # `unthrottled plan` (direct collocation on the averaged dynamics)
  transcription: hermite_simpson
  segments: 60
  objective: min_time
  tf_min_s: 1
  tf_max_s: 30
  touchdown_vz_m_s: [-0.5, -0.1]
  theta_max_deg: 30
  initial_guess: lqr     # the averaged closed-loop LQR flight
  linear_solver: ldl     # KKT solves in Ipopt: ldl (sparse LDL^T, fast) or mumps
tracking:                # `unthrottled track` / `fly`: follow the plan
  gains: constant        # constant: the hover LQR; tvlqr: time-varying LQR along the plan
  models: [full, averaged]   # not actuator: see the top of this file
