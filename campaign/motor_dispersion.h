// A solid motor's run-to-run dispersion, the one draw of the planar and the spatial
// campaigns: the truth curve's thrust scale and burn-time stretch (sim/motor.h `disperse`)
// and its ignition delay, the nominal motor otherwise kept (inertia scaling included).
#pragma once

#include <memory>

#include "unthrottled/campaign/random.h"
#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/propulsion.h"

namespace unthrottled {

/// 1-sigma spreads of a motor (the `dispersions:` section's motor keys).
struct MotorSpreads {
  double thrust_scale = 0.0;       ///< relative 1-sigma of T(t)
  double burn_time_stretch = 0.0;  ///< relative 1-sigma of the burn time, same impulse
  double ignition_delay = 0.0;     ///< s, 1-sigma of (actual - commanded) ignition time
};

/// The three draws in their fixed order (thrust scale, stretch, delay), normals truncated
/// at `truncation_sigma`.
MotorDispersion draw_motor_dispersion(const MotorSpreads& spreads, double truncation_sigma,
                                      RunRandom* random);

/// The truth motor of a run: the nominal curve dispersed, lit ignition_delay late.
std::shared_ptr<const Motor> dispersed_motor(const Motor& nominal, const MotorDispersion& d);

}  // namespace unthrottled
