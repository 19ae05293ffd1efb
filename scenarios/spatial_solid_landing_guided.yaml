# spatial_solid_landing.yaml re-planned in flight, as solid_landing_guided.yaml re-plans the
# planar landing: the ignition of the plan for the design motor is commanded, an ignition
# estimator finds when the motor actually lit and how strong it is from the first instants
# of the burn, and the rest of the burn is re-planned with the motor's curve scaled by the
# estimated thrust scale and stretched by the estimated burn-time stretch (the default
# dispersions, as solid_landing_guided.yaml: thrust 2 %, burn time 2 %, ignition 20 ms
# 1-sigma, and the spatial ones matched from the planar defaults) and, as there, an ideal
# gimbal (no actuator section: the spatial estimator does not model one).
# `unthrottled montecarlo scenarios/spatial_solid_landing_guided.yaml --runs 1000 --seed 1`
# (--no-guidance for open-loop tracking, --oracle / --oracle-after-ignition for the bounds),
# `unthrottled fly scenarios/spatial_solid_landing_guided.yaml --dispersed-run 3` for one
# landing. Measured (1000 runs, seed 1; docs/results.md): open loop 55.7 %, guided 74.4 %;
# the oracles on their first runs only (after ignition 47 of runs 0-55, guided 45 of them).
name: spatial_solid_landing_guided
description: spatial G25 lander falling at 10 m/s from 20 m, planned ignition, re-planned in flight after ignition
vehicle:
  mass: 2.4              # kg, loaded (motor included), at ignition
  inertia: 0.096         # kg m^2, Jx = Jy at ignition; all of J scale with the mass as propellant burns
  lever_arm: 0.45        # m, gimbal to CG
  gravity: 9.81
  delta_max_deg: 30
motor:
  file: ../data/motors/AeroTech_G25.eng   # relative to this file
  name: G25
  ignition_time_s: 0.9   # for `simulate` without a plan; the planner chooses its own
  scale_inertia: true
controller:
  nu_hz: 8               # as solid_landing.yaml: T l / J is ~1.5x the paper vehicle's
  thrust_factor: paper
spatial:
  roll_inertia: 0.003    # kg m^2: m r^2 / 2 for r = 0.05 m
  gimbal_limit: cone
  oscillation: inner_axis
  Q: [1, 1, 1, 1, 1, 100, 1, 1, 1, 0.1, 0.1, 0.1]  # px py pz vx vy vz tilt_x tilt_y roll rates
  R: [10, 10, 1, 1]                                # delta_bar_1, delta_bar_2, dT, roll torque
  initial_state: {px: -2, py: 1.5, pz: 20, vx: 1, vy: -0.5, vz: -10, wz_deg_s: 10}
  setpoint: {px: 0, py: 0, pz: 0, vz: -0.3}
simulation:
  steps_per_period: 200  # h = 0.625 ms
  t_max_s: 10
  models: [full]
planner:
  transcription: hermite_simpson
  segments: 60
  objective: centered    # keep dT mid-range: thrust authority both ways against motor errors
  tf_min_s: 0.5
  tf_max_s: 5
  touchdown_vz_m_s: [-0.5, -0.1]
  theta_max_deg: 30
tracking:
  gains: tvlqr           # the motor's T(t), m(t) make the linearization time-varying
  models: [full]
guidance:                # solid_landing_guided.yaml's section, not re-tuned in 3-D (every key optional)
  rate_hz: 4             # re-plans per second
  latency_s: 0.05        # a re-plan takes over this long after its measurement
  segments: 20
  max_iterations: 80     # a re-plan not solved within this fails
  min_altitude_m: 0.3
  min_time_to_go_s: 0.3
  touchdown_slack_s: 0.5
  design_thrust_scale: 0.99  # commanded ignition planned for a 1 % weak motor
