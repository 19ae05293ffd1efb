// The nu tuner: sweep + BOBYQA on a non-convex function with a known minimum, and
// non-finite values as infeasible (on the Floquet and landing objectives:
// tests/cli/tuner_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/campaign/tuner.h"
#include "test_support.h"

namespace unthrottled {
namespace {
TEST(Tuner, FindsTheGlobalMinimumOfAWigglyFunction) {
  // Several local minima; the global one near 2.26 by a dense grid.
  auto f = [](double nu) { return (nu - 2.3) * (nu - 2.3) + 0.3 * std::sin(8.0 * nu); };
  double grid_best = std::numeric_limits<double>::infinity();
  for (double nu = 0.5; nu <= 5.0 + 1e-12; nu += 1e-4) grid_best = std::min(grid_best, f(nu));
  TunerOptions o;
  const TunerResult r = tune_frequency(f, o);
  ASSERT_TRUE(r.found);
  EXPECT_LE(r.value, grid_best + 1e-7);
  EXPECT_NEAR(f(r.nu_hz), r.value, 1e-15);
  EXPECT_EQ(r.sweep.size(), 19u);
}

TEST(Tuner, NonFiniteValuesAreInfeasibleNotErrors) {
  auto f = [](double nu) {
    if (nu < 2.0) throw std::runtime_error("no orbit");
    return nu < 3.0 ? std::numeric_limits<double>::quiet_NaN() : nu;
  };
  TunerOptions o;
  o.nu_min = 1.0;
  o.nu_max = 4.0;
  const TunerResult r = tune_frequency(f, o);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.nu_hz, 3.0, 1e-3);
  EXPECT_FALSE(tune_frequency([](double) { return std::nan(""); }, o).found);
  o.nu_max = 0.5;
  EXPECT_THROW(tune_frequency(f, o), std::invalid_argument);
}

}  // namespace
}  // namespace unthrottled
