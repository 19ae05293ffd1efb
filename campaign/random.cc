#include "unthrottled/campaign/random.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace unthrottled {

double RunRandom::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

double RunRandom::truncated_normal(double limit) {
  const double n = normal();
  return limit > 0.0 ? std::clamp(n, -limit, limit) : n;
}

}  // namespace unthrottled
