# The min-time landing (paper_landing_min_time.yaml's objective) under the dispersions of
# paper_landing_guided.yaml, re-planned in flight: every re-plan minimizes the remaining time
# again (free final time within touchdown_slack_s of the pre-flight plan's touchdown).
# A min-time plan rides the bounds: it tilts to theta_max within 0.4 s with delta_bar and A
# on their shared limit, then holds full thrust (dT = 0) to touchdown, so the law has no
# thrust to add and a vehicle behind the plan cannot be saved; re-planning early and often
# (start_s 0.2, 4 Hz) catches the draws that are still landable.
# `unthrottled montecarlo scenarios/paper_landing_min_time_guided.yaml --runs 200` (--oracle,
# --no-guidance as for paper_landing_guided.yaml). Measured figures: README.
name: paper_landing_min_time_guided
description: paper landing, min-time plan re-planned in flight (min time each re-plan), truth vehicle and disturbances dispersed
vehicle:
  mass: 3.0              # kg
  inertia: 0.12          # kg m^2
  lever_arm: 0.52        # m
  thrust_to_weight: 1.03
  gravity: 9.81
  delta_max_deg: 30
controller:
  nu_hz: 3
  thrust_factor: paper
  pitch_swing: true      # a(g A): the body's pitch swing behind the actuator (docs/model.md)
  Q: [1, 1, 1, 100, 1, 0.1]
  R: [10, 1]
initial_state: {px: -2, pz: 2, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
setpoint:      {px: 0, pz: 0, vx: 0, vz: -0.3, theta_deg: 0, q_deg_s: 0}
planner:                 # the pre-flight plan: min time, no thrust margin (see the top)
  transcription: hermite_simpson
  segments: 40
  objective: min_time
  tf_min_s: 1
  tf_max_s: 30
  touchdown_vz_m_s: [-0.5, -0.1]
  theta_max_deg: 30
  initial_guess: straight_line
tracking:
  gains: constant
  models: [averaged]     # fly's per-model flights; behind the actuator the nominal flight of the
                         # min-time plan touches down at 1.02 m/s, 0.13 m off (the campaign and the
                         # guided flight fly behind the dispersed actuator: `dispersions.model`)
guidance:                # re-plan in flight (every key optional)
  rate_hz: 4             # (2 Hz from 0.5 s: 10 % of 100 runs instead of 21 %)
  start_s: 0.2           # first re-plan, before the tilt-over ends (the estimator has 0.2 s of flight)
  latency_s: 0.05        # a re-plan takes over this long after its measurement
  segments: 20
  max_iterations: 150    # more: the re-plan fails and the previous plan is kept (the figures were measured at 150)
  tolerance: 1.0e-6
  min_altitude_m: 0.3    # no re-plan below this altitude
  min_time_to_go_s: 0.5  # ... or this close to touchdown
  touchdown_slack_s: 0.5 # touchdown within this of the pre-flight plan's
actuator:
  natural_frequency_rad_s: 50
  damping: 0.7
simulation:
  steps_per_period: 200  # h = 1.67 ms; also the law's sample time in a campaign
  t_max_s: 30
  models: [actuator, averaged]
dispersions:             # 1-sigma spreads, normal draws truncated at truncation_sigma
  model: actuator        # truth gimbal behind the dispersed 2nd-order actuator
  truncation_sigma: 3
  thrust_scale: 0.01     # relative: T = T_nom (1 + 0.01 n)
  mass_scale: 0.01
  inertia_scale: 0.05
  lever_arm_scale: 0.02
  actuator_natural_frequency_scale: 0.1
  actuator_damping_scale: 0.1
  initial_state: {px: 0.1, pz: 0.1, vx: 0.05, vz: 0.05, theta_deg: 1, q_deg_s: 1}
  misalignment_deg: 0.2  # constant gimbal bias
  wind_force_n: [0.1, 0.05]  # constant force along x, z
  sensor_noise: {px: 0.005, pz: 0.005, vx: 0.005, vz: 0.005, theta_deg: 0.1, q_deg_s: 0.5}
  delay_max_s: 0.01      # uniform in [0, 0.01] s, whole RK4 steps
  touchdown:             # success criteria at touchdown
    position_error_max_m: 0.5
    speed_max_m_s: 1.0
    tilt_max_deg: 10
