# A divert out of the plane of the initial velocity: the spatial Table 1 vehicle starts 6 m
# up and 4 m short of the pad moving along x at 1 m/s, while the pad lies 3 m to the side
# (y) and a steady crosswind pushes back towards -y. The planner plans the 3-D landing on
# the spatial averaged model (wind included); the spatial law tracks it. Roll is free.
# Angles in degrees; everything else SI.
name: spatial_divert
description: spatial Table 1 vehicle, x0 = [-4, 0, 6] m, v0 = [1, 0, 0] m/s, pad at (0, 3) m, crosswind -0.3 N in y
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
  wind_force_n: [0, -0.3, 0]
  Q: [1, 1, 1, 1, 1, 100, 1, 1, 1, 0.1, 0.1, 0.1]  # px py pz vx vy vz tilt_x tilt_y roll rates
  R: [10, 10, 1, 1]                                # delta_bar_1, delta_bar_2, dT, roll torque
  initial_state: {px: -4, py: 0, pz: 6, vx: 1, vy: 0, vz: 0}
  setpoint: {px: 0, py: 3, pz: 0, vz: -0.3}
actuator:
  natural_frequency_rad_s: 50
  damping: 0.7
simulation:
  steps_per_period: 200
  t_max_s: 30
  models: [full, averaged, actuator]
planner:
  segments: 60
  objective: weighted_sum   # as paper_landing.yaml: the inputs off their bounds, so every model lands
  time_weight: 0.2
  effort_weight: 1
  tf_min_s: 1
  tf_max_s: 30
  target_px_m: 0
  target_py_m: 3
  touchdown_vz_m_s: [-0.5, -0.1]
  theta_max_deg: 30
  initial_guess: lqr
tracking:
  gains: tvlqr
  models: [full, averaged, actuator]
