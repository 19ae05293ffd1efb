# The paper's landing (Sec. 3.2, Table 1) under the dispersions of
# paper_landing_dispersed.yaml, flown on a plan that is re-planned in flight with the
# estimated thrust and wind force: `unthrottled montecarlo scenarios/paper_landing_guided.yaml
# --runs 1000` (add --oracle for the physical limit, --no-guidance for open-loop tracking),
# `unthrottled fly scenarios/paper_landing_guided.yaml --dispersed-run 7` for one landing.
name: paper_landing_guided
description: paper landing, centered plan re-planned in flight, truth vehicle and disturbances dispersed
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
planner:                 # the pre-flight plan: dT kept mid-range, so the law has margin both ways
  transcription: hermite_simpson
  segments: 40
  objective: centered
  final_time_s: 6
  touchdown_vz_m_s: [-0.5, -0.1]
  theta_max_deg: 30
  initial_guess: straight_line
tracking:
  gains: constant
  models: [actuator]     # the gimbal the thrust factor models (pitch_swing)
guidance:                # re-plan in flight (every key optional)
  rate_hz: 2             # re-plans per second
  start_s: 0.5           # first re-plan (the estimator needs some flight first)
  latency_s: 0.05        # a re-plan takes over this long after its measurement
  segments: 20
  max_iterations: 25     # more: the re-plan fails and the previous plan is kept (1000 runs: 99.6 % at
                         # 25 and at 150, 11 runs move by <= 0.05 m; re-plan CPU p99 14 ms vs 159 ms)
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
