# Hover with integral action on px and pz: the paper vehicle at 3 Hz holds
# px = 0, pz = 1 without the static pz offset of the plain law.
# `unthrottled floquet scenarios/hover_integral.yaml --json` analyses the augmented orbit
# [px, pz, vx, vz, theta, q, xi_px, xi_pz].
name: hover_integral
description: paper vehicle, 3 Hz, integral action on px and pz, hold px = 0, pz = 1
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
  integral:              # LQR on the averaged model augmented with the two integrators
    enabled: true
    weights: [0.1, 1]    # on xi_px = int(px_sp - px) dt (1/(m s)^2), xi_pz likewise
initial_state: {px: 0.2, pz: 0.8, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
setpoint:      {px: 0, pz: 1, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}
simulation:
  steps_per_period: 200
  t_max_s: 40
  stop_at_touchdown: true
  models: [full]
