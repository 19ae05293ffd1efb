# The paper's landing case study (Sec. 3.2, Table 1): start 2 m up and 2 m to the left,
# land at the origin descending at 0.3 m/s. The plan trades time for control margin (a
# weighted sum of time and input effort), so the law keeps thrust and gimbal authority to
# correct with and all three models touch down within a few cm of the planned point.
# Angles in degrees; everything else SI.
name: paper_landing
description: Table 1 vehicle, x0 = [-2, 2, 0, 0, 0, 0], setpoint vz = -0.3 m/s, nu = 3 Hz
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
  objective: weighted_sum   # J = time_weight tf + effort_weight (effort of the inputs):
  time_weight: 0.2          # 4.69 s instead of the 2.87 s of min_time (paper_landing_min_time.yaml),
  effort_weight: 1          # with the inputs off their bounds so that every model lands
  tf_min_s: 1
  tf_max_s: 30
  touchdown_vz_m_s: [-0.5, -0.1]
  theta_max_deg: 30
  initial_guess: lqr     # the averaged closed-loop LQR flight
  linear_solver: ldl     # KKT solves in Ipopt: ldl (sparse LDL^T, fast) or mumps
tracking:                # `unthrottled track` / `fly`: follow the plan
  gains: constant        # constant: the hover LQR; tvlqr: time-varying LQR along the plan
  models: [full, averaged, actuator]
