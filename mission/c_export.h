// `unthrottled export`: the law of one flight setup as freestanding C99 (a header and a
// source, no heap, no global mutable state beyond the caller's ut_law_state, only
// sin/cos/acos of libm, or their float versions), with an example main and a README. The C
// repeats the C++ law operation for operation: the reference and gain-schedule
// interpolation of controller/reference_trajectory.h and controller/tvlqr.h, A(dT) of
// sim/thrust_factor.h, the saturations of eqs. 43-46, the oscillation phase of
// oscillation_phase_sin, the motor's T(t) and m(t) of sim/propulsion.h, and the discrete
// integral action of controller/discrete_law.h. The SIL test (tests/mission/export_sil_test.cc)
// flies it against the C++ law.
#pragma once

#include <optional>
#include <string>

#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

enum class CPrecision { kDouble, kFloat };

/// The four files of an export, by name.
struct CExport {
  std::string header;   ///< unthrottled_law.h
  std::string source;   ///< unthrottled_law.c
  std::string example;  ///< main.c
  std::string readme;   ///< README.md
};

inline constexpr const char* kCExportHeader = "unthrottled_law.h";
inline constexpr const char* kCExportSource = "unthrottled_law.c";

/// The law of `setup` (its law, regulation reference or tracking, integral action when it
/// regulates without a motor) sampled at `rate_hz`, for `name` (a scenario name, in
/// comments). Throws std::invalid_argument (one line) for what the C does not hold: the
/// Bessel thrust factor, a law without thrust modulation, a non-positive rate.
CExport export_c_law(const FlightSetup& setup, double rate_hz, const std::string& name,
                     CPrecision precision);

/// The control rate an export of `s` runs at: controller.rate_hz, or the RK4 step rate 1/h
/// when the scenario flies the continuous law (the rate closest to it).
double export_rate_hz(const Scenario& s);

/// The flight an export of `s` holds the law of, with the discrete law at export_rate_hz:
/// regulation to the setpoint (`simulate`'s law, integral action included), or, with a
/// `reference`, tracking it (`track`'s law) with the full model.
FlightSetup export_flight_setup(const Scenario& s, std::optional<ReferenceTrajectory> reference);

}  // namespace unthrottled
