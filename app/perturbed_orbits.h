// The perturbed orbits of the paper's Floquet analysis (Sec. 3.3, Fig. 8): from the hover
// periodic orbit's point x_Pi(0), one flight per coordinate i from
// x^(i)(0) = x_Pi(0) + eps |x_i| e_i (|x_i| the orbit's peak-to-peak of coordinate i),
// integrated with the orbit's RK4 grid over whole periods. Near a stable orbit
// x^(i)(k Pi) - x_Pi(0) shrinks by the largest |multiplier| per period once the faster
// modes have died out.
#pragma once

#include <string>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/controller/flight.h"

namespace unthrottled {

/// CSV `orbit,t,<coordinates>`: orbit 0 is the periodic orbit itself, orbit i (1-based)
/// the one started with coordinate i perturbed; one row per RK4 step from t = 0 to
/// periods * Pi inclusive. `r` must be the (found) orbit of `setup` on a grid of
/// `steps_per_period` steps; full model only (with or without integral action).
/// Throws std::invalid_argument otherwise.
std::string perturbed_orbits_csv(const FlightSetup& setup, const FloquetResult& r,
                                 int steps_per_period, int periods, double eps);

}  // namespace unthrottled
