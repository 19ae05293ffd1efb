# solid_landing.yaml re-planned in flight: the planned ignition is commanded, an ignition
# estimator finds when the motor actually lit and how strong it is from the first instants
# of the burn, and the rest of the burn is re-planned with the motor's curve scaled by the
# estimated thrust scale (the default dispersions: thrust 2 %, burn time 2 %, ignition
# 20 ms 1-sigma). `unthrottled montecarlo scenarios/solid_landing_guided.yaml --runs 400
# --seed 42` (--no-guidance for open-loop tracking), `unthrottled fly
# scenarios/solid_landing_guided.yaml --dispersed-run 3` for one landing.
# A solid-motor landing: a 2.4 kg lander on an AeroTech G25 (the motor file ships in
# data/motors/, transcribed from NAR's certification data) falls at 10 m/s from 20 m, 2 m
# to the side, coasts, lights the motor at the planned time and touches down before the
# thrust tails off. The motor cannot be throttled: the gimbal oscillation lowers the mean
# thrust by up to 1 - a(delta_max) = 6.7 % (paper model), which is all the thrust authority
# the law has against ignition-time and thrust errors. `unthrottled window` maps that.
name: solid_landing_guided
description: 2.4 kg lander on an AeroTech G25, planned ignition, re-planned in flight after ignition
vehicle:
  mass: 2.4              # kg, loaded (motor included), at ignition
  inertia: 0.096         # kg m^2 at ignition; scales with the mass as propellant burns
  lever_arm: 0.45        # m, gimbal to CG
  gravity: 9.81
  delta_max_deg: 30
motor:
  file: ../data/motors/AeroTech_G25.eng   # relative to this file
  name: G25
  ignition_time_s: 0.9   # for `simulate` without a plan; the planner chooses its own
  scale_inertia: true
controller:
  nu_hz: 8               # faster than the paper's 3 Hz: T l / J is ~1.5x larger here
  thrust_factor: paper
  Q: [1, 1, 1, 100, 1, 0.1]
  R: [10, 1]
initial_state: {px: -2, pz: 20, vx: 1, vz: -10, theta_deg: 0, q_deg_s: 0}
setpoint:      {px: 0, pz: 0, vx: 0, vz: -0.3, theta_deg: 0, q_deg_s: 0}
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
guidance:                # re-plan in flight after ignition (every key optional)
  rate_hz: 4             # re-plans per second
  latency_s: 0.05        # a re-plan takes over this long after its measurement
  segments: 20
  max_iterations: 80     # a re-plan not solved within this fails (40 fails re-plans a strong motor needs)
  min_altitude_m: 0.3
  min_time_to_go_s: 0.3
  touchdown_slack_s: 0.5
  design_thrust_scale: 0.99  # commanded ignition planned for a 1 % weak motor: 21 ms earlier (README)
window:                  # `unthrottled window`: fly the plan over motor errors
  ignition_error_s: [-0.1, 0.1]   # truth ignition minus planned
  ignition_points: 41
  thrust_scale: [0.96, 1.04]      # truth thrust / nominal (impulse scales with it)
  thrust_points: 41
  touchdown: {position_error_max_m: 0.5, speed_max_m_s: 1.0, tilt_max_deg: 10}
