// One-dimensional derivative-free tuning of the oscillation frequency nu: a coarse
// sweep over [nu_min, nu_max] (the landscape is not convex: actuator resonances, orbits
// that vanish at low nu), then NLopt BOBYQA started from the best few sweep points, each
// bounded to the sweep cells around it. The objective is a black box (a Floquet multiplier,
// a Monte Carlo percentile); a non-finite value marks an infeasible nu.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace unthrottled {

struct TunerOptions {
  double nu_min = 0.5;       ///< Hz
  double nu_max = 5.0;       ///< Hz
  int sweep_points = 19;     ///< coarse sweep, including both bounds (>= 2)
  int starts = 3;            ///< local searches from the best sweep points
  double x_tolerance = 1e-4; ///< Hz, BOBYQA's xtol_abs
  int max_evaluations = 40;  ///< per local search
  int threads = 1;           ///< sweep evaluations in parallel (the objective must allow it)
};

struct TunerSample {
  double nu_hz = 0.0;
  double value = 0.0;  ///< +inf where the objective failed
};

struct TunerResult {
  double nu_hz = 0.0;            ///< best nu found
  double value = 0.0;            ///< objective there
  std::vector<TunerSample> sweep;  ///< the coarse sweep, in nu order
  int evaluations = 0;           ///< total objective evaluations
  std::string nlopt_status;      ///< of the local search that gave the optimum ("sweep" if none improved)
  bool found = false;            ///< some finite value was seen
};

/// Minimizes objective(nu) over [nu_min, nu_max]. Throws std::invalid_argument on bad bounds
/// or sweep size; never throws for objective failures (non-finite values are +inf).
TunerResult tune_frequency(const std::function<double(double nu_hz)>& objective,
                           const TunerOptions& options);

}  // namespace unthrottled
