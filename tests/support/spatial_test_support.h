// Shared helpers of the spatial lander's tests.
#pragma once

#include <algorithm>
#include <string>

#include <Eigen/Geometry>

#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/controller/spatial_reference.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/spatial_dynamics.h"
#include "unthrottled/sim/spatial_state.h"

namespace unthrottled::testing {

/// x rotated by `angle` (rad) about the inertial vertical: position, velocity and attitude
/// turn; the body rates (body axes) do not.
inline spatial::State rotated_about_vertical(const spatial::State& x, double angle) {
  const Eigen::AngleAxisd turn(angle, Eigen::Vector3d::UnitZ());
  spatial::State y = x;
  y.segment<3>(spatial::state::kPx) = turn * Eigen::Vector3d(x.segment<3>(spatial::state::kPx));
  y.segment<3>(spatial::state::kVx) = turn * Eigen::Vector3d(x.segment<3>(spatial::state::kVx));
  const Eigen::Quaterniond q = Eigen::Quaterniond(turn) *
                               Eigen::Quaterniond(x[spatial::state::kQw], x[spatial::state::kQx], x[spatial::state::kQy], x[spatial::state::kQz]);
  y[spatial::state::kQw] = q.w();
  y[spatial::state::kQx] = q.x();
  y[spatial::state::kQy] = q.y();
  y[spatial::state::kQz] = q.z();
  return y;
}

/// The largest difference between flight b and flight a rotated by `angle` about the
/// vertical, over every state of both (their lengths must agree: checked by the caller).
inline double rotated_flight_difference(const spatial::FlightRecord& a, const spatial::FlightRecord& b,
                                        double angle) {
  double worst = 0.0;
  for (size_t k = 0; k < a.x.size() && k < b.x.size(); ++k)
    worst = std::max(worst, (rotated_about_vertical(a.x[k], angle) - b.x[k]).cwiseAbs().maxCoeff());
  return worst;
}

// A planar reference in the x-z plane: x from_planar, u = [0, delta_bar, dT, 0], for the
// spatial `vehicle`, with the planar reference's motor (if any).
inline spatial::ReferenceTrajectory lifted_reference(const unthrottled::ReferenceTrajectory& planar,
                                                     const spatial::Vehicle& vehicle) {
  std::vector<spatial::State> x;
  std::vector<spatial::Input> u;
  for (std::size_t k = 0; k < planar.t.size(); ++k) {
    x.push_back(spatial::from_planar(planar.x[k]));
    u.push_back(spatial::Input(0.0, planar.u[k][unthrottled::input::kDeltaBar],
                               planar.u[k][unthrottled::input::kThrustIncrement], 0.0));
  }
  return spatial::make_reference_trajectory(planar.t, x, u, vehicle, planar.motor);
}

// The paper landing's weights (scenarios/paper_landing.yaml) in both layouts.
inline unthrottled::State planar_q() { return (unthrottled::State() << 1, 1, 1, 100, 1, 0.1).finished(); }
inline unthrottled::Input planar_r() { return unthrottled::Input(10, 1); }
inline spatial::Error spatial_q() {
  spatial::Error q;
  q << 1, 1, 1, 1, 1, 100, 1, 1, 1, 0.1, 0.1, 0.1;  // p, v, tilt (2), roll, rates (2), roll rate
  return q;
}
inline spatial::Input spatial_r() { return spatial::Input(10, 10, 1, 1); }

inline constexpr double kRollInertia = 0.00375;  // kg m^2

/// The paper vehicle regulated to hover at 0.5 m from (-2, 3) m moving (0.3, -0.5) m/s,
/// pitched 0.1 rad, with the paper landing's weights, for 6 s at the shipped step.
inline unthrottled::FlightSetup planar_setup(unthrottled::PlantModel model) {
  const unthrottled::Vehicle v = unthrottled::paper_vehicle();
  unthrottled::FlightSetup s;
  s.model = model;
  s.plant = v;
  s.law = make_oscillatory_law(v, unthrottled::gain_matrix(unthrottled::hover_lqr(v, planar_q(), planar_r())), 3.0,
                               ThrustFactorModel::kPaper);
  unthrottled::State setpoint = unthrottled::State::Zero();
  setpoint[unthrottled::state::kPz] = 0.5;
  s.reference = unthrottled::hover_reference(v, setpoint);
  s.actuator = Actuator{};
  s.initial_state << -2.0, 3.0, 0.3, -0.5, 0.1, 0.0;
  s.options.step = 1.0 / 600.0;
  s.options.t_max = 6.0;
  return s;
}

/// The same vehicle made axisymmetric (Jz = kRollInertia) with the spatial weights,
/// regulated to hover at (0, 0, 0.5) m; the caller sets the initial state.
inline spatial::FlightSetup spatial_setup(PlantModel model) {
  const spatial::Vehicle v = spatial::axisymmetric(unthrottled::paper_vehicle(), kRollInertia);
  spatial::FlightSetup s;
  s.model = model;
  s.plant = v;
  s.law = spatial::make_law(v, spatial::gain_matrix(v, spatial::hover_lqr(v, spatial_q(), spatial_r())),
                            3.0, ThrustFactorModel::kPaper, spatial::Oscillation::kInnerAxis);
  s.reference = spatial::hover_reference(v, Eigen::Vector3d(0.0, 0.0, 0.5));
  s.actuator = Actuator{};
  s.options.step = 1.0 / 600.0;
  s.options.t_max = 6.0;
  return s;
}

/// A spatial scenario with solid_landing.yaml's lander and motor (the G25 lit at 0.3 s,
/// falling at 2 m/s from 20 m, 2 m and 1 m off in x and y), regulated to a 0.3 m/s descent
/// onto the origin, with the planar campaign's spreads; `extra` is appended (a section).
/// Without a plan it does not land: T/W stays above 1/a(delta_max) for most of the burn, so
/// it climbs, then falls after burnout. Line 7 is `motor:`, line 11 `controller:`.
inline std::string spatial_motor_scenario_yaml(const std::string& extra = "") {
  return "name: spatial_solid\n"                                                   // 1
         "vehicle:\n"                                                              // 2
         "  mass: 2.4\n"                                                           // 3
         "  inertia: 0.096\n"                                                      // 4
         "  lever_arm: 0.45\n"                                                     // 5
         "  delta_max_deg: 30\n"                                                   // 6
         "motor:\n"                                                                // 7
         "  file: " UNTHROTTLED_SOURCE_DIR "/data/motors/AeroTech_G25.eng\n"       // 8
         "  name: G25\n"                                                           // 9
         "  ignition_time_s: 0.3\n"                                                // 10
         "controller:\n"                                                           // 11
         "  nu_hz: 8\n"                                                            // 12
         "  thrust_factor: paper\n"                                                // 13
         "spatial:\n"                                                              // 14
         "  roll_inertia: 0.003\n"                                                 // 15
         "  gimbal_limit: cone\n"                                                  // 16
         "  initial_state: {px: -2, py: 1, pz: 20, vx: 1, vy: -0.5, vz: -2}\n"    // 17
         "  setpoint: {px: 0, py: 0, pz: 0, vz: -0.3}\n"                           // 18
         "actuator: {natural_frequency_rad_s: 50, damping: 0.7}\n"                 // 19
         "simulation: {steps_per_period: 200, t_max_s: 8, models: [full, averaged, actuator]}\n"  // 20
         "dispersions: {model: full}\n" +                                          // 21
         extra;
}

}  // namespace unthrottled::testing
