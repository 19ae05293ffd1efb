# The spatial landing of spatial_landing_dispersed.yaml (start 2 m up, 2 m short and 1 m to
# the side of the pad, drifting at 0.3 m/s across the line to it, rolling at 10 deg/s: a
# landing out of any vertical plane) under the same dispersions, flown on a plan that is
# re-planned in flight with the estimated thrust and wind 3-vector:
# `unthrottled montecarlo scenarios/spatial_landing_guided.yaml --runs 1000` (add --oracle
# for the physical limit, --no-guidance for open-loop tracking of the pre-flight plan),
# `unthrottled fly scenarios/spatial_landing_guided.yaml --dispersed-run 7` for one landing
# (figures: docs/results.md, the spatial lander). The plan is weighted_sum as
# spatial_divert.yaml's (min_time is not reliable in 3-D); the tracking gains are the hover
# LQR's and the guidance section is tuned as its comments say.
name: spatial_landing_guided
description: spatial landing from [-2, 1, 2] m drifting in y, plan re-planned in flight, truth and disturbances dispersed on every axis
vehicle:
  mass: 3.0
  inertia: 0.12          # kg m^2, Jx = Jy
  lever_arm: 0.52
  thrust_to_weight: 1.03
  gravity: 9.81
  delta_max_deg: 30
controller:
  pitch_swing: true      # a(g A): the body's swing behind the actuator in the oscillation's plane
  nu_hz: 3
  thrust_factor: paper
spatial:
  roll_inertia: 0.00375  # kg m^2: m r^2 / 2 for r = 0.05 m
  gimbal_limit: cone
  oscillation: inner_axis
  Q: [1, 1, 1, 1, 1, 100, 1, 1, 1, 0.1, 0.1, 0.1]  # px py pz vx vy vz tilt_x tilt_y roll rates
  R: [10, 10, 1, 1]                                # delta_bar_1, delta_bar_2, dT, roll torque
  initial_state: {px: -2, py: 1, pz: 2, vx: 0, vy: -0.3, vz: 0, wz_deg_s: 10}
  setpoint: {px: 0, py: 0, pz: 0, vz: -0.3}
  dispersions:           # what a spatial campaign draws besides the dispersions section
    roll_deg: 10
    roll_rate_deg_s: 5
    roll_torque_n_m: 0.0001
planner:
  segments: 20           # as the re-plans': the first re-plan warm-starts from this plan's iterate
  objective: weighted_sum   # as spatial_divert.yaml (min_time is not reliable in 3-D)
  time_weight: 0.05      # tf 8.2 s; at 0.2 the plan is a 4.6 s divert whose tilt swings to 17 deg
  effort_weight: 1
  tf_min_s: 1
  tf_max_s: 30
  target_px_m: 0
  target_py_m: 0
  touchdown_vz_m_s: [-0.5, -0.1]
  theta_max_deg: 30
  initial_guess: lqr
tracking:
  gains: constant        # hover LQR gains: with TVLQR along this plan 31 of 40 dispersed runs land, 40 of 40 with these
  models: [actuator, averaged]  # the gimbal the thrust factor models (pitch_swing)
guidance:                # re-plan in flight (every key optional); figures: montecarlo --runs 200 --seed 42,
                         # at max_iterations 25 where a comment does not say otherwise
  rate_hz: 1             # re-plans per second (2 Hz: 12 re-plans a run instead of 6)
  start_s: 1.0           # first re-plan: at 0.5 s the estimate is the first transient's (run 3: F_x -1.1 N
                         # against 0.01 N drawn) and runs sank short of the pad: 97.5 % with either slack
  latency_s: 0.05        # a re-plan takes over this long after its measurement
  segments: 20
  max_iterations: 60     # more: the re-plan fails and the previous plan is kept (25: 98.9 % of 1000
                         # at seed 1, 158 of 4590 re-plans failed; 60: 99.4 %, 15 failed)
  tolerance: 1.0e-6
  min_altitude_m: 0.5    # no re-plan below this altitude
  min_time_to_go_s: 1.5  # ... or this close to touchdown (0.5 s and 0.3 m: 94.5 %)
  touchdown_slack_s: 2.0 # touchdown within this of the pre-flight plan's (with start_s 1: 100 %; seed 7: 99.5 %)
  estimator:             # priors of the dispersions' spreads (k = (T/m)/(T_nom/m_nom): 1.4 %; wind 0.1 N):
    thrust_scale_sigma: 0.02   # with the defaults (0.05, 0.5 N) k and F_z trade along the thrust axis
    force_sigma_n: 0.15        # and 170 of 221 re-plans failed (20 runs at 2 Hz), with these 12 of 234
actuator:
  natural_frequency_rad_s: 50
  damping: 0.7
simulation:
  steps_per_period: 200  # h = 1.67 ms; also the law's sample time in a campaign
  t_max_s: 30
  models: [actuator, averaged]
dispersions:             # 1-sigma, each planar spread on both horizontal axes alike
  model: actuator        # truth gimbal behind the dispersed 2nd-order actuator, each axis
  truncation_sigma: 3
  thrust_scale: 0.01
  mass_scale: 0.01
  inertia_scale: 0.05    # Jx, Jy and Jz
  lever_arm_scale: 0.02
  actuator_natural_frequency_scale: 0.1
  actuator_damping_scale: 0.1
  initial_state: {px: 0.1, pz: 0.1, vx: 0.05, vz: 0.05, theta_deg: 1, q_deg_s: 1}  # px: px, py; theta: both tilts
  misalignment_deg: 0.2  # each gimbal axis
  wind_force_n: [0.1, 0.05]  # x and y; z
  sensor_noise: {px: 0.005, pz: 0.005, vx: 0.005, vz: 0.005, theta_deg: 0.1, q_deg_s: 0.5}
  delay_max_s: 0.01
  touchdown: {position_error_max_m: 0.5, speed_max_m_s: 1.0, tilt_max_deg: 10}
