// The discrete-time law (controller/discrete_law.h, controller/sampled_loop.h): sampled at
// controller.rate_hz, command held between samples, sensor and servo quantization.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/controller/sampled_loop.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

Scenario paper_landing() { return load_scenario(testing::kSource + "/scenarios/paper_landing.yaml"); }

FlightSetup regulation(const Scenario& s) {
  return scenario_flight(s, PlantModel::kFull, scenario_law(s, gain_matrix(scenario_lqr(s))));
}

// max over common sample times of the position difference |(px, pz)_a - (px, pz)_b|.
double max_position_gap(const FlightRecord& a, const FlightRecord& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.t.size(), b.t.size()) - 1; ++i)
    worst = std::max(worst, std::hypot(a.x[i][state::kPx] - b.x[i][state::kPx],
                                       a.x[i][state::kPz] - b.x[i][state::kPz]));
  return worst;
}

// At the RK4 step rate the discrete law is the continuous law sampled at each step start:
// its held command there is the continuous law's at the same (t_k, x_k), exactly. The
// continuous law instead re-evaluates inside the step; the held angle lags it by
// delta' (t - t_k), h/2 on average, so the two flights differ by O(h): first order.
TEST(DiscreteLaw, AtTheStepRateHoldsTheContinuousCommandAndConvergesAtFirstOrder) {
  Scenario s = paper_landing();
  double gap[2];
  for (int level = 0; level < 2; ++level) {
    FlightSetup setup = regulation(s);
    setup.options.step = s.step / (1 << level);
    const FlightRecord continuous = fly(setup);
    setup.sampling.rate_hz = 1.0 / setup.options.step;
    const FlightRecord discrete = fly(setup);
    ASSERT_EQ(discrete.stop_reason, StopReason::kTouchdown);
    for (std::size_t i = 0; i + 1 < discrete.t.size(); ++i)
      ASSERT_EQ(discrete.control[i].delta,
                oscillatory_tvc(setup.law, discrete.t[i], discrete.x[i], setup.reference).delta)
          << "step " << i;
    gap[level] = max_position_gap(discrete, continuous);
  }
  std::printf("[ discrete at step rate ] max position gap: %.3g m (h = %.3g s), %.3g m (h/2)\n",
              gap[0], s.step, gap[1]);
  EXPECT_LT(gap[0], 0.01);  // measured 6.6e-3 m at h = 1/600 s, 3.3e-3 m at h/2
  EXPECT_NEAR(gap[0] / gap[1], 2.0, 0.2);
}

// The paper landing tracking its plan with the law at 100 Hz (controller.rate_hz in the
// file): still within the landing criteria of the export (0.1 m, 1 m/s).
TEST(DiscreteLaw, PaperLandingAt100HzLandsWithin10CmBelow1MetrePerSecond) {
  testing::TempDir dir;
  const Scenario s = load_scenario(
      testing::scenario_with(dir, "paper_landing.yaml", "controller", "rate_hz: 100", "s.yaml"));
  ASSERT_EQ(s.controller.sampling.rate_hz, 100.0);
  const PlanRun run = plan_scenario(s);
  ASSERT_TRUE(run.solved());
  const ModelFlight f = track_reference(s, planned_reference(s, run), PlantModel::kFull);
  ASSERT_TRUE(f.setup.sampling.discrete());
  ASSERT_EQ(f.record.stop_reason, StopReason::kTouchdown);
  const State& xf = f.record.x.back();
  const double speed = std::hypot(xf[state::kVx], xf[state::kVz]);
  std::printf("[ 100 Hz ] touchdown px = %+.4f m, speed %.4f m/s at t = %.3f s\n", xf[state::kPx],
              speed, f.record.t.back());
  EXPECT_LT(std::abs(xf[state::kPx]), 0.1);
  EXPECT_LT(speed, 1.0);
}

// Records what the law is given, to check the sensor's quantization.
class RecordingComputer final : public FlightComputer {
 public:
  explicit RecordingComputer(FlightComputer* inner) : inner_(inner) {}
  GimbalCommand step(double t, const State& y) override {
    seen.push_back(y);
    return inner_->step(t, y);
  }
  std::vector<State> seen;

 private:
  FlightComputer* inner_;
};

bool whole_multiple(double value, double quantum) {
  return std::abs(value / quantum - std::round(value / quantum)) < 1e-9;
}

TEST(DiscreteLaw, SensorAndServoSeeAndHoldWholeQuantizationSteps) {
  FlightSetup setup = regulation(paper_landing());
  setup.sampling.rate_hz = 100.0;
  setup.sampling.servo_rate_hz = 50.0;
  setup.sampling.servo_step = 0.25 * testing::kDeg;
  setup.sampling.sensor_step << 0.01, 0.01, 0.02, 0.02, 0.1 * testing::kDeg, 0.5 * testing::kDeg;
  LawComputer law(setup.law, setup.reference, nullptr, nullptr, setup.sampling.control_period());
  RecordingComputer recorder(&law);
  const FlightRecord f = fly_with_computer(setup, &recorder);
  ASSERT_EQ(f.stop_reason, StopReason::kTouchdown);
  // 100 Hz on h = 1/600 s: one sample every 6 steps.
  EXPECT_EQ(recorder.seen.size(), static_cast<std::size_t>((f.steps + 5) / 6));
  for (const State& y : recorder.seen)
    for (int i = 0; i < kStateDim; ++i) ASSERT_TRUE(whole_multiple(y[i], setup.sampling.sensor_step[i])) << y.transpose();
  // The servo moves only every 12 steps (50 Hz), in whole 0.25 deg steps.
  for (std::size_t i = 0; i + 1 < f.control.size(); ++i) {
    ASSERT_TRUE(whole_multiple(f.control[i].delta, setup.sampling.servo_step)) << i;
    if (i % 12 != 0) {
      ASSERT_EQ(f.control[i].delta, f.control[i - 1].delta) << i;
    }
  }
  EXPECT_LT(std::abs(f.x.back()[state::kPx]), 0.1);
}

// The campaign's sampled loop (campaign/dispersed_closed_loop.h) and the flight's
// (controller/sampled_loop.h) are two implementations of the same discrete law: with every
// spread zero they fly the same landing.
TEST(DiscreteLaw, CampaignLoopWithoutSpreadsFliesTheSampledFlight) {
  Scenario s = paper_landing();
  s.controller.sampling.rate_hz = 100.0;
  s.controller.sampling.servo_step = 0.1 * testing::kDeg;
  CampaignSetup campaign = scenario_campaign(s, gain_matrix(scenario_lqr(s)));
  campaign.dispersions = without_spreads(campaign.dispersions);
  const RunOutcome run = fly_run(campaign, 1, 0);
  const FlightRecord flight = fly(regulation(s));
  ASSERT_EQ(run.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_NEAR(run.flight.stop_time, flight.t.back(), 1e-12);
  EXPECT_LE((run.flight.final_state - flight.x.back()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DiscreteLawScenario, RatesThatAreNotWholeRk4StepsAreRefusedNamingTheKey) {
  testing::TempDir dir;
  testing::expect_load_error(load_scenario,
                             testing::scenario_with(dir, "paper_landing.yaml", "controller",
                                                    "rate_hz: 70", "a.yaml"),
                             "rate_hz", "not a whole number of RK4 steps");
  testing::expect_load_error(load_scenario,
                             testing::scenario_with(dir, "paper_landing.yaml", "controller",
                                                    "servo_step_deg: 0.5", "b.yaml"),
                             "servo_step_deg", "needs rate_hz");
  const Scenario ok = load_scenario(testing::scenario_with(
      dir, "paper_landing.yaml", "controller", "sensor_step: {theta_deg: 0.1}\n  rate_hz: 200", "c.yaml"));
  EXPECT_DOUBLE_EQ(ok.controller.sampling.sensor_step[state::kTheta], 0.1 * testing::kDeg);
  EXPECT_EQ(ok.controller.sampling.sensor_step[state::kPx], 0.0);
}

}  // namespace
}  // namespace unthrottled
