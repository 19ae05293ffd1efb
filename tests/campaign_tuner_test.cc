// The nu tuner: sweep + BOBYQA on a non-convex function with a known minimum, and
// on the Floquet objective against a 0.05 Hz sweep.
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

// The acceptance check: the tuned nu is no worse than the best of a 0.05 Hz sweep.
TEST(Tuner, FloquetOptimumNoWorseThanA005HzSweep) {
  const double lo = 1.0, hi = 3.9;
  const auto r = testing::run_unthrottled("tune scenarios/paper_landing_actuator.yaml --json --nu-min 1 --nu-max 3.9");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const double tuned = j["best_value"].get<double>();

  Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_actuator.yaml");
  FloquetOptions options;
  options.steps_per_period = std::max(8, static_cast<int>(std::lround(s.period() / s.step)));
  s.setpoint = hover_setpoint(s.setpoint);
  const FlightSetup setup =
      scenario_flight(s, PlantModel::kActuator, scenario_law(s, gain_matrix(scenario_lqr(s))));
  std::vector<double> nu;
  for (int k = 0; lo + 0.05 * k <= hi + 1e-9; ++k) nu.push_back(lo + 0.05 * k);
  double sweep_best = std::numeric_limits<double>::infinity();
  for (const FloquetResult& f : floquet_sweep(setup, nu, options, 2))
    if (f.orbit_exists) sweep_best = std::min(sweep_best, f.max_abs_multiplier);
  EXPECT_LE(tuned, sweep_best + 1e-9) << "tuned nu = " << j["best_nu_hz"];
  EXPECT_GE(j["best_nu_hz"].get<double>(), lo);
  EXPECT_LE(j["best_nu_hz"].get<double>(), hi);
}

TEST(Tuner, BoundsFollowTheActuatorBandwidth) {
  const auto j = nlohmann::json::parse(
      testing::run_unthrottled("tune scenarios/paper_landing_actuator.yaml --json --sweep-points 3").output);
  EXPECT_NEAR(j["nu_max_hz"].get<double>(), 0.5 * 50.0 / (2.0 * 3.141592653589793), 1e-9);
  const auto bad = testing::run_unthrottled("tune scenarios/paper_landing_actuator.yaml --nu-max 9");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("natural frequency"), std::string::npos) << bad.output;
}

TEST(Tuner, LandingObjectiveUsesCommonRandomNumbers) {
  const std::string cmd =
      "tune scenarios/paper_landing_dispersed.yaml --objective landing --runs 40 --sweep-points 4 "
      "--nu-min 1 --nu-max 4 --json";
  const auto a = testing::run_unthrottled(cmd), b = testing::run_unthrottled(cmd);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(a.output, b.output);
  const auto j = nlohmann::json::parse(a.output);
  EXPECT_LE(j["best_value"].get<double>(), j["scenario_value"].get<double>() + 1e-12);
}

}  // namespace
}  // namespace unthrottled
