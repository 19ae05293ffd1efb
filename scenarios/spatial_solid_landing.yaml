# The solid-motor landing in 3-D: solid_landing.yaml's 2.4 kg lander on an AeroTech G25
# made axisymmetric (roll inertia of a uniform cylinder of 0.1 m diameter), falling at
# 10 m/s from 20 m, 2 m behind and 1.5 m to the side of the pad and drifting sideways, with
# a slow roll. It coasts, lights the motor at the planned time and touches down before the
# thrust tails off; the oscillation's 6.7 % of mean thrust (paper model) is all the thrust
# authority the law has (`unthrottled window` maps it). Roll is free. Angles in degrees;
# everything else SI.
name: spatial_solid_landing
description: spatial G25 lander falling at 10 m/s from 20 m, x0 = [-2, 1.5, 20] m, drifting sideways; planned ignition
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
actuator:
  natural_frequency_rad_s: 50
  damping: 0.7
simulation:
  steps_per_period: 200  # h = 0.625 ms
  t_max_s: 10
  models: [full, averaged, actuator]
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
  models: [full, averaged, actuator]
window:                  # `unthrottled window`: fly the plan over motor errors (as solid_landing.yaml)
  ignition_error_s: [-0.1, 0.1]   # truth ignition minus planned
  ignition_points: 41
  thrust_scale: [0.96, 1.04]      # truth thrust / nominal (impulse scales with it)
  thrust_points: 41
  touchdown: {position_error_max_m: 0.5, speed_max_m_s: 1.0, tilt_max_deg: 10}  # horizontal distance, |v|, tilt
