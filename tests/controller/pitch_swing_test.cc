// The thrust direction's amplitude gain of the closed loop (controller/pitch_swing.h) against
// flights of the full model: at hover the law settles on the amplitude whose true mean
// thrust equals the weight, and the gain model predicts that amplitude.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/pitch_swing.h"
#include "unthrottled/sim/thrust_factor.h"
#include "controller_test_support.h"
#include "test_support.h"

namespace unthrottled {
namespace {

using testing::kDeg;
using testing::kQ;
using testing::kR;

// Mean commanded amplitude over the last 3 s (9 whole periods at 3 Hz) of a 15 s hover at
// pz = 1 m, started there: the transient of the static pz offset has decayed by then (the
// slowest averaged closed-loop pole is -0.1 1/s, but it is the px mode, not excited here).
double hover_amplitude(PlantModel model, const std::optional<Actuator>& actuator) {
  const Vehicle v = paper_vehicle();
  FlightSetup f;
  f.model = model;
  f.plant = v;
  f.actuator = actuator;
  f.law = make_oscillatory_law(v, gain_matrix(hover_lqr(v, kQ, kR)), 3.0, ThrustFactorModel::kBessel);
  f.reference = hover_reference(v, (State() << 0, 1, 0, 0, 0, 0).finished());
  f.initial_state << 0, 1, 0, 0, 0, 0;
  f.options.step = 1.0 / 600.0;
  f.options.t_max = 15.0;
  f.options.stop_at_touchdown = false;
  const FlightRecord r = fly(f);
  const std::size_t window = 1800;
  double sum = 0.0;
  for (std::size_t i = r.control.size() - window; i < r.control.size(); ++i) sum += r.control[i].amplitude;
  return sum / window;
}

// The amplitude a model predicts for hover: a(A) = W / T.
double predicted_hover_amplitude(double gain) {
  const Vehicle v = paper_vehicle();
  return oscillation_amplitude(v.weight() - v.thrust, v.thrust,
                               ThrustFactorModel(ThrustFactorModel::kBessel, gain));
}

TEST(PitchSwing, GainPredictsTheHoverAmplitudeOfTheIdealGimbalLoop) {
  const Vehicle v = paper_vehicle();
  const double g = thrust_direction_gain(v, 3.0, gain_matrix(hover_lqr(v, kQ, kR)), nullptr);
  const double flown = hover_amplitude(PlantModel::kFull, std::nullopt);
  // Measured: g 1.0912, flown 18.326 deg, predicted 17.988 deg, the paper's model (g = 1)
  // 19.629 deg; bound 0.5 deg (first-harmonic linearization), and 3x better than g = 1.
  const double predicted = predicted_hover_amplitude(g);
  EXPECT_NEAR(predicted / kDeg, flown / kDeg, 0.5);
  EXPECT_GT(std::abs(predicted_hover_amplitude(1.0) - flown), 3.0 * std::abs(predicted - flown));
}

TEST(PitchSwing, GainPredictsTheHoverAmplitudeBehindTheActuator) {
  const Vehicle v = paper_vehicle();
  const Actuator act{50.0, 0.7};
  const double g = thrust_direction_gain(v, 3.0, gain_matrix(hover_lqr(v, kQ, kR)), &act);
  const double flown = hover_amplitude(PlantModel::kActuator, act);
  // Measured: g 1.8974, flown 11.051 deg, predicted 10.345 deg, the paper's model 19.629
  // deg; bound 1 deg (near the loop's resonance |1 - G L| = 0.72 the neglected terms weigh
  // more), and 10x better than g = 1.
  const double predicted = predicted_hover_amplitude(g);
  EXPECT_NEAR(predicted / kDeg, flown / kDeg, 1.0);
  EXPECT_GT(std::abs(predicted_hover_amplitude(1.0) - flown), 10.0 * std::abs(predicted - flown));
}

}  // namespace
}  // namespace unthrottled
