// Floquet analysis of the hover periodic orbit of the oscillatory-TVC closed loop (paper
// Sec. 1.4.2, 3.3): find the orbit x_Pi(t) by Newton shooting on the RK4 one-period map,
// its monodromy matrix M, the multipliers mu = eig(M) (stable when all |mu| < 1), the
// exponents ln(mu) / Pi, and the static pz offset of the orbit; plus a parallel sweep
// over the oscillation frequency nu (Fig. 10, 11).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "unthrottled/analysis/monodromy.h"
#include "unthrottled/analysis/periodic_orbit.h"
#include "unthrottled/controller/flight.h"

namespace unthrottled {

/// How the periodic orbit is found (periodic_orbit.h).
enum class OrbitSearch {
  kNewton,     ///< newton_orbit: Newton shooting after a short warm-up (default)
  kTransient,  ///< transient_orbit: the paper's way, integrate until the transient has gone
};

const char* to_string(OrbitSearch search);
/// Parses "newton" | "transient"; returns false on anything else.
bool parse_orbit_search(const std::string& word, OrbitSearch* search);

struct FloquetOptions {
  int steps_per_period = 200;  ///< RK4 steps per period Pi = 1/nu
  OrbitSearch orbit_search = OrbitSearch::kNewton;
  MonodromyMethod method = MonodromyMethod::kVariational;
  OrbitOptions orbit;
};

/// Result of one analysis. When orbit_exists is false only nu_hz, period, model, status,
/// iterations and residual are meaningful; every other field is empty.
struct FloquetResult {
  double nu_hz = 0.0;
  double period = 0.0;  ///< Pi, s
  PlantModel model = PlantModel::kFull;
  MonodromyMethod method = MonodromyMethod::kVariational;
  OrbitStatus status = OrbitStatus::kNoConvergence;
  bool orbit_exists = false;
  OrbitSearch orbit_search = OrbitSearch::kNewton;
  int newton_iterations = 0;            ///< of the last attempt (kNewton)
  int periods_integrated = 0;           ///< plain integration before/instead of Newton
  double residual = 0.0;                ///< max |P(x) - x| at the last iterate
  Eigen::VectorXd orbit_point;          ///< x_Pi(0) (6 or 8 components)
  Eigen::VectorXd peak_to_peak;         ///< per coordinate over one period
  Eigen::VectorXd orbit_mean;           ///< mean state over one period
  Eigen::MatrixXd monodromy;            ///< M
  Eigen::VectorXcd multipliers;         ///< eig(M), |mu| descending
  Eigen::VectorXcd exponents;           ///< ln(mu) / Pi, 1/s, same order
  double max_abs_multiplier = 0.0;
  bool stable = false;                  ///< every |mu| < 1
  double hover_pz_offset = 0.0;         ///< mean pz over the orbit minus setpoint pz, m
};

/// Floquet analysis of `setup` regulated to setup.reference (a constant-altitude
/// setpoint), at the frequency of setup.law.omega. The orbit search (options.orbit_search)
/// starts at the
/// setpoint itself (actuator at rest at the law's first command) at phase t = 0; the
/// setup's initial_state, simulation options and tracking are not used (no touchdown here).
/// Never throws for numerical outcomes: no orbit is status kDiverged / kNoConvergence.
/// Throws std::invalid_argument for kActuator without an actuator, steps_per_period < 1
/// or a non-positive omega. A discrete law (setup.sampling.discrete()) is analysed by
/// discrete_floquet_analysis (analysis/discrete_floquet.h), which states its period condition.
FloquetResult floquet_analysis(const FlightSetup& setup, const FloquetOptions& options);

/// floquet_analysis at the oscillation frequency `nu_hz` (setup.law.omega replaced by
/// 2 pi nu), with the result's nu_hz set: one item of a sweep.
FloquetResult floquet_at_frequency(const FlightSetup& setup, double nu_hz,
                                   const FloquetOptions& options);

/// floquet_at_frequency at each nu of `frequencies_hz`, on `threads` threads (<= 0: the
/// cores this process may use). Results in input order.
std::vector<FloquetResult> floquet_sweep(const FlightSetup& setup,
                                         const std::vector<double>& frequencies_hz,
                                         const FloquetOptions& options, int threads = 0);

/// The full-dynamics closed loop of `setup` (plant, law, reference; tracking not used).
FullClosedLoop full_closed_loop(const FlightSetup& setup);

/// The hover version of a setpoint: same px, pz, theta; zero velocities and pitch rate.
State hover_setpoint(const State& setpoint);

}  // namespace unthrottled
