# The spatial landing (spatial_landing.yaml) under dispersions: `unthrottled montecarlo
# scenarios/spatial_landing_dispersed.yaml --runs 1000`. The dispersions section's spreads
# are the planar paper_landing_dispersed.yaml's, each applied to both horizontal axes (and
# the pitch inertia's to Jz); spatial.dispersions adds the roll: initial roll and roll rate,
# and a constant roll-torque disturbance from misalignment.
name: spatial_landing_dispersed
description: spatial landing, setpoint regulation, truth vehicle and disturbances dispersed on every axis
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
actuator:
  natural_frequency_rad_s: 50
  damping: 0.7
simulation:
  steps_per_period: 200
  t_max_s: 30
  models: [full, averaged, actuator]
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
