#include "unthrottled/campaign/motor_dispersion.h"

namespace unthrottled {

MotorDispersion draw_motor_dispersion(const MotorSpreads& spreads, double truncation_sigma,
                                      RunRandom* r) {
  MotorDispersion d;
  d.thrust_scale = 1.0 + spreads.thrust_scale * r->truncated_normal(truncation_sigma);
  d.burn_time_stretch = 1.0 + spreads.burn_time_stretch * r->truncated_normal(truncation_sigma);
  d.ignition_delay = spreads.ignition_delay * r->truncated_normal(truncation_sigma);
  return d;
}

std::shared_ptr<const Motor> dispersed_motor(const Motor& nominal, const MotorDispersion& d) {
  return std::make_shared<const Motor>(disperse(nominal.curve(), d),
                                       nominal.ignition_time() + d.ignition_delay,
                                       nominal.scale_inertia());
}

}  // namespace unthrottled
