# The paper's landing made spatial: the Table 1 vehicle axisymmetric (roll inertia of a
# uniform cylinder of 0.1 m diameter), starting 2 m up, 2 m behind and 1 m to the side of
# the pad with a lateral velocity and a slow roll, regulated by the spatial law to the pad
# descending at 0.3 m/s. Roll is free. Angles in degrees; everything else SI.
name: spatial_landing
description: spatial Table 1 vehicle, x0 = [-2, 1, 2] m, v0 = [0, -0.3, 0] m/s, roll rate 10 deg/s; land at the origin at 0.3 m/s
vehicle:
  mass: 3.0
  inertia: 0.12          # kg m^2, Jx = Jy
  lever_arm: 0.52
  thrust_to_weight: 1.03
  gravity: 9.81
  delta_max_deg: 30
controller:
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
actuator:
  natural_frequency_rad_s: 50
  damping: 0.7
simulation:
  steps_per_period: 200
  t_max_s: 30
  models: [full, averaged, actuator]
