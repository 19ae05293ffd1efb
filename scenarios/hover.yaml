# Hold hover 1 m up after a small offset: the periodic orbit the Floquet analysis uses.
name: hover
description: paper vehicle, start 0.2 m off and 0.8 m up, hold px = 0, pz = 1 for 20 s
vehicle:
  mass: 3.0
  inertia: 0.12
  lever_arm: 0.52
  thrust_to_weight: 1.03
  gravity: 9.81
  delta_max_deg: 30
controller:
  nu_hz: 3
  thrust_factor: paper
  Q: [1, 1, 1, 100, 1, 0.1]
  R: [10, 1]
initial_state: {px: 0.2, pz: 0.8, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
setpoint:      {px: 0, pz: 1, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
simulation:
  steps_per_period: 200
  t_max_s: 20
  stop_at_touchdown: true
  models: [full, averaged]
