// Floquet analysis of the spatial lander's hover orbit: the orbit by the paper's way
// (periodic_orbit.h, transient_orbit), the monodromy matrix by central differences in a
// chart of the state (p, v, the body's rotation vector, w, actuator states: one coordinate
// fewer than the quaternion state, whose norm is not a direction of motion), and its
// multipliers. With roll free the roll angle (symmetry about the vertical) and the roll
// rate (conserved: no roll moment) have multiplier 1; they are reported as neutral, and
// stability is judged on the monodromy of the other coordinates, whose multipliers for an
// axisymmetric vehicle are the remaining ones of the whole monodromy: the pair left over is
// 1 to 3e-14 (test SpatialFloquetCommand.ControlledMultipliers...), though the roll row and
// column alone are not the roll direction at a tilted orbit point.
#pragma once

#include <Eigen/Core>

#include <string>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/analysis/periodic_orbit.h"
#include "unthrottled/controller/spatial_flight.h"

namespace unthrottled::spatial {

struct FloquetOptions {
  int steps_per_period = 200;  ///< RK4 steps per period
  OrbitOptions orbit;
  double difference_step = 1e-6;  ///< central-difference step in the chart
};

/// The planar result's fields (analysis/floquet.h; method kCentral, orbit_search
/// kTransient, newton_iterations 0), with orbit_point, peak_to_peak and orbit_mean over the
/// spatial state (13 or 17 components), the monodromy in the chart (12 or 16), and
/// multipliers, exponents, max_abs_multiplier and stable of the controlled coordinates.
struct FloquetResult : unthrottled::FloquetResult {
  int neutral_multipliers = 0;  ///< the roll pair's (2 with roll free, else 0)
  Eigen::VectorXcd neutral;     ///< eig of the monodromy's roll block (roll angle, roll rate)
};

/// Floquet analysis of `setup` (regulation to a hover setpoint; kFull, kAveraged or
/// kActuator), starting at the setpoint upright at rest at phase 0.
FloquetResult floquet_analysis(const FlightSetup& setup, const FloquetOptions& options);

/// floquet_analysis with setup.law.omega = 2 pi nu and the result's nu_hz = nu: one item
/// of a sweep.
FloquetResult floquet_at_frequency(const FlightSetup& setup, double nu_hz, const FloquetOptions& options);

/// Name of chart coordinate i of the monodromy (px .. vz, rx ry rz the body rotation
/// vector, wx wy wz, then the actuator's angles and rates) and of state component i.
std::string chart_coordinate_name(Eigen::Index i);
std::string state_coordinate_name(Eigen::Index i);

}  // namespace unthrottled::spatial
