# The paper vehicle made axisymmetric (docs/model.md, "The spatial lander"), holding hover
# 1 m up after a start off to the side in both horizontal axes and rolled; roll is free.
# Angles in degrees; everything else SI.
name: spatial_hover
description: spatial paper vehicle, start 0.2 m / -0.15 m off, 0.8 m up, rolled 20 deg; hold (0, 0, 1) for 20 s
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
  roll_inertia: 0.00375  # kg m^2: a uniform cylinder of 0.1 m diameter, m r^2 / 2
  gimbal_limit: cone
  oscillation: inner_axis
  initial_state: {px: 0.2, py: -0.15, pz: 0.8, roll_deg: 20}
  setpoint: {px: 0, py: 0, pz: 1}
actuator:
  natural_frequency_rad_s: 50
  damping: 0.7
simulation:
  steps_per_period: 200
  t_max_s: 20
  models: [full, averaged, actuator]
