// The objectives the frequency tuner (campaign/tuner.h) minimizes over the oscillation
// frequency nu for a scenario: the hover orbit's Floquet stability, and the p95 touchdown
// error of a Monte Carlo campaign with common random numbers.
#pragma once

#include <cstdint>

#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// The scenario's RK4 steps per period, kept at every nu (as `floquet --nu` does).
int tuner_steps_per_period(const Scenario& s);

/// At nu (Hz): max |mu| of the hover periodic orbit (rate = false), or the largest real part
/// of the Floquet exponents ln(mu)/Pi in 1/s (rate = true: decay per second, where max |mu|
/// alone favours long periods). The actuator model when the scenario has an actuator, else
/// the full model. +inf where no orbit exists.
double floquet_objective(const Scenario& base, double nu_hz, bool rate);

/// At nu (Hz): the p95 touchdown position error (m) of runs 0..runs-1 of the scenario's
/// dispersions with `seed` (the same draws at every nu); +inf when a run does not touch
/// down. The runs are parallel::run_items items on `threads` threads and, in a program that
/// started MPI, on every rank; every rank gets the value.
double landing_objective(const Scenario& base, double nu_hz, int runs, std::uint64_t seed,
                         int threads);

}  // namespace unthrottled
