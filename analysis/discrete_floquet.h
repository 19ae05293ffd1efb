// Floquet analysis of the discrete law (controller/discrete_law.h) at hover. The sampled
// loop is periodic only when its samples fall at the same phases in every oscillation
// period: the period Pi = 1/nu must be a whole number of control periods, and (samples at
// RK4 step starts) the control period a whole number of RK4 steps h = Pi / steps_per_period.
// Then the one-period map from a sample instant is a function of the plant state alone (the
// held command is recomputed from it at t = 0). The map runs through sim/simulate.h; the
// orbit is found the paper's way (whole periods until the change is below tolerance) and the
// monodromy by central differences of the map (no variational form for the held command).
#pragma once

#include <string>

#include "unthrottled/analysis/floquet.h"

namespace unthrottled {

/// Why the discrete law of `setup` has no Floquet analysis on `steps_per_period` RK4 steps
/// per period (one line naming the periods), or empty when it has: the period condition
/// above, and no sensor or servo quantization (it makes the map piecewise constant).
std::string discrete_floquet_problem(const FlightSetup& setup, int steps_per_period);

/// The analysis of floquet.h for setup.sampling.discrete(): orbit_search kTransient, method
/// kCentral. Throws std::invalid_argument with discrete_floquet_problem's line, and for
/// integral action (not held by the sampled map here).
FloquetResult discrete_floquet_analysis(const FlightSetup& setup, const FloquetOptions& options);

}  // namespace unthrottled
