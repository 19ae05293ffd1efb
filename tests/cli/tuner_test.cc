// The `tune` command: the Floquet optimum no worse than a 0.05 Hz sweep, the bounds from
// the actuator bandwidth, and the landing objective on common random numbers (the
// optimizer on a known function: tests/campaign/tuner_test.cc).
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
