// Floquet analysis of the spatial lander's hover orbit: the orbit by the paper's way
// (periodic_orbit.h, transient_orbit), the monodromy matrix by central differences in a
// chart of the state (p, v, the body's rotation vector, w, actuator states: one coordinate
// fewer than the quaternion state, whose norm is not a direction of motion), and its
// multipliers. With roll free the roll angle (symmetry about the vertical) and the roll
// rate (conserved: no roll moment) have multiplier 1; they are reported as neutral, and
// stability is judged on the monodromy of the other coordinates, which for an axisymmetric
// vehicle holds exactly the remaining multipliers (the roll row and column decouple).
#pragma once

#include <Eigen/Core>

#include "unthrottled/analysis/periodic_orbit.h"
#include "unthrottled/controller/spatial_flight.h"

namespace unthrottled::spatial {

struct FloquetOptions {
  int steps_per_period = 200;  ///< RK4 steps per period
  OrbitOptions orbit;
  double difference_step = 1e-6;  ///< central-difference step in the chart
};

struct FloquetResult {
  double nu_hz = 0.0;
  double period = 0.0;  ///< s
  PlantModel model = PlantModel::kFull;
  OrbitStatus status = OrbitStatus::kNoConvergence;
  bool orbit_exists = false;
  int periods_integrated = 0;
  double residual = 0.0;             ///< max |P(x) - x| at the orbit point
  Eigen::VectorXd orbit_point;       ///< x_Pi(0)
  Eigen::MatrixXd monodromy;         ///< in the chart (12 or 16 coordinates)
  Eigen::VectorXcd multipliers;      ///< of the controlled coordinates, |mu| descending
  int neutral_multipliers = 0;       ///< the roll pair's (2 with roll free, else 0)
  double max_abs_multiplier = 0.0;   ///< of `multipliers`
  bool stable = false;               ///< every |mu| of `multipliers` < 1
  double hover_pz_offset = 0.0;      ///< mean pz over the orbit minus the setpoint's, m
};

/// Floquet analysis of `setup` (regulation to a hover setpoint; kFull, kAveraged or
/// kActuator), starting at the setpoint upright at rest at phase 0.
FloquetResult floquet_analysis(const FlightSetup& setup, const FloquetOptions& options);

}  // namespace unthrottled::spatial
