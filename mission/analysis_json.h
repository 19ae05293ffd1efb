// What the analysis commands print with --json: the hover LQR design, Floquet multipliers
// of the hover orbit (one frequency or a sweep) and the controllability ranks.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/analysis/controllability.h"
#include "unthrottled/analysis/floquet.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// `lqr --json`: K_delta, K_dT, eigenvalues {re, im, damping, frequency}, care_residual.
nlohmann::ordered_json lqr_json(const LqrResult& lqr);

/// The spatial hover LQR: its 4x12 gains by row (K_delta_bar_1, K_delta_bar_2, K_dT,
/// K_roll_torque over px py pz vx vy vz tilt_x tilt_y roll rate_x rate_y roll_rate), whether
/// roll is controlled, the eigenvalues and the CARE residual.
nlohmann::ordered_json spatial_lqr_json(const spatial::Vehicle& v, const LqrResult& lqr);

/// Name of coordinate i of an orbit of `model`: the body states, then the actuator's two
/// states or the two integrators of the integral-action loop (full model with 8 states).
std::string coordinate_name(Eigen::Index i, PlantModel model);

/// `floquet --json` at one frequency.
nlohmann::ordered_json floquet_json(const FloquetResult& r);

struct FloquetSweepSummary {
  double lowest_nu_with_orbit_hz = std::numeric_limits<double>::quiet_NaN();
  /// The lowest swept nu from which every higher swept nu has an orbit (NaN: none).
  double orbit_for_all_nu_from_hz = std::numeric_limits<double>::quiet_NaN();
  int with_orbit = 0, stable = 0;
};
FloquetSweepSummary summarize_sweep(const std::vector<FloquetResult>& results);

/// `floquet --sweep --json`: the summary and one floquet_json per frequency.
nlohmann::ordered_json floquet_sweep_json(const Scenario& s, PlantModel model,
                                          const FloquetOptions& options,
                                          const std::vector<FloquetResult>& results);

/// `controllability --json`.
nlohmann::ordered_json controllability_json(const Scenario& s, const ControllabilityReport& r);

}  // namespace unthrottled
