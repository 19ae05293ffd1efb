// The paper's landing (Sec. 3.2) end to end through the library: full, averaged and
// actuator runs, their agreement, and the touchdown event.
#include <gtest/gtest.h>

#include <cmath>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/controller/flight.h"

namespace unthrottled {
namespace {

FlightRecord fly_scenario(const std::string& file, PlantModel model) {
  const Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/" + file);
  return fly(scenario_flight(s, model, scenario_law(s, gain_matrix(scenario_lqr(s)))));
}

// Regulation to the setpoint descending at 0.3 m/s. Measured at touchdown: px -0.020 m,
// vz -0.321 m/s; bounds 0.1 m and 0.05 m/s.
TEST(PaperLanding, FullModelTouchesDownOnTargetAtTheSetpointSpeed) {
  const FlightRecord f = fly_scenario("scenarios/paper_landing.yaml", PlantModel::kFull);
  ASSERT_EQ(f.stop_reason, StopReason::kTouchdown);
  const State& x = f.x.back();
  EXPECT_LT(std::abs(x[state::kPx]), 0.1);
  EXPECT_LT(std::abs(x[state::kVz] + 0.3), 0.05);
  EXPECT_NEAR(x[state::kPz], 0.0, 1e-12);
}

TEST(PaperLanding, AveragedRunTracksTheFullRunWithin10cmRms) {
  const FlightRecord full = fly_scenario("scenarios/paper_landing.yaml", PlantModel::kFull);
  const FlightRecord avg = fly_scenario("scenarios/paper_landing.yaml", PlantModel::kAveraged);
  // Both runs use the same step grid, so samples align in time up to the first touchdown
  // (the interpolated touchdown sample itself is left out).
  const std::size_t n = std::min(full.t.size(), avg.t.size()) - 1;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_DOUBLE_EQ(full.t[i], avg.t[i]);
    const double dx = full.x[i][state::kPx] - avg.x[i][state::kPx];
    const double dz = full.x[i][state::kPz] - avg.x[i][state::kPz];
    sum += dx * dx + dz * dz;
  }
  const double rms = std::sqrt(sum / n);
  // Measured 0.063 m: the averaged model leaves out the oscillation's effect on the path.
  EXPECT_LT(rms, 0.10);
  // They are not identical: the 3 Hz oscillation makes them differ by more than a millimetre.
  EXPECT_GT(rms, 1e-3);
}

// The actuator's lag (wn = 50 rad/s) costs some accuracy. Measured at touchdown: px -0.054
// m, vz -0.359 m/s (setpoint -0.3), theta -0.013 rad; bounds 0.2 m, 0.15 m/s from the
// setpoint, 0.05 rad.
TEST(PaperLanding, ActuatorRunAlsoLands) {
  const FlightRecord f =
      fly_scenario("scenarios/paper_landing_actuator.yaml", PlantModel::kActuator);
  ASSERT_EQ(f.stop_reason, StopReason::kTouchdown);
  const State& x = f.x.back();
  EXPECT_LT(std::abs(x[state::kPx]), 0.2);
  EXPECT_LT(std::abs(x[state::kVz] + 0.3), 0.15);
  EXPECT_LT(std::abs(x[state::kTheta]), 0.05);
}

TEST(PaperLanding, TouchdownTimeConvergesWithTheStep) {
  // The touchdown time comes from the step's cubic Hermite interpolant; halving h must
  // change it by far less than a step (it would move by ~h/2 with a step-end detection).
  // Measured: 1.75e-6 s = 1.05e-3 h; the gimbal clip at the start of the flight makes the
  // vector field only piecewise smooth, so RK4 is not fully 4th order here. 1e-2 h keeps a
  // factor 50 below the h/2 of a detection that ignored the interpolant.
  Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing.yaml");
  const OscillatoryLaw law = scenario_law(s, gain_matrix(scenario_lqr(s)));
  FlightSetup setup = scenario_flight(s, PlantModel::kAveraged, law);
  const double t1 = fly(setup).t.back();
  setup.options.step /= 2;
  const double t2 = fly(setup).t.back();
  EXPECT_LT(std::abs(t1 - t2), 1e-2 * s.step);
}

}  // namespace
}  // namespace unthrottled
