// Dispersed spatial landings with a plan (guidance/spatial_guided_run.h through
// mission/spatial_montecarlo_run.h): the oracle's truth plan against open-loop tracking on a
// truth that cannot hover, and the guided runs against the oracle's on a handful of runs of
// scenarios/spatial_landing_guided.yaml. Success is recomputed here from the final state
// against the scenario's criteria (0.5 m, 1 m/s, 10 deg).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"
#include "unthrottled/campaign/random.h"
#include "unthrottled/guidance/spatial_guided_run.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/mission/spatial_montecarlo_run.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled {
namespace {

namespace st = spatial::state;

constexpr double kPositionMax = 0.5;  // m, the scenario's touchdown criteria
constexpr double kSpeedMax = 1.0;     // m/s
constexpr double kTiltMax = 10.0 * 3.141592653589793 / 180.0;

const Scenario& guided_scenario() {
  static const Scenario s = load_scenario(testing::kSource + "/scenarios/spatial_landing_guided.yaml");
  return s;
}

// The job of `law` (its plan solved once per law for the whole file).
const MonteCarloJob& job(RunLaw law) {
  static const MonteCarloJob guided = montecarlo_job(guided_scenario(), std::nullopt, false);
  static const MonteCarloJob oracle = montecarlo_job(guided_scenario(), OracleKnowledge::kBeforeFlight, false);
  static const MonteCarloJob open = montecarlo_job(guided_scenario(), std::nullopt, true);
  return law == RunLaw::kGuided ? guided : law == RunLaw::kOracle ? oracle : open;
}

// Touched down within the criteria, judged from the final state alone.
bool lands(const spatial::DispersedFlight& f) {
  const spatial::State& x = f.final_state;
  return f.stop_reason == StopReason::kTouchdown && std::hypot(x[st::kPx], x[st::kPy]) <= kPositionMax &&
         x.segment<3>(st::kVx).norm() <= kSpeedMax && spatial::tilt_angle(x) <= kTiltMax;
}

TEST(SpatialGuidedRun, JobsTrackThePlanAndFlyTheirLaw) {
  for (RunLaw law : {RunLaw::kOpenLoop, RunLaw::kGuided, RunLaw::kOracle}) {
    const MonteCarloJob& j = job(law);
    ASSERT_TRUE(j.ready()) << to_string(law);
    ASSERT_TRUE(j.spatial && j.spatial->tracking) << to_string(law);
    EXPECT_EQ(j.law, law);
    EXPECT_EQ(static_cast<bool>(j.spatial_guidance), law != RunLaw::kOpenLoop) << to_string(law);
  }
}

// A truth with 4 % less thrust than the plan's: T / W = 0.989, so it cannot hover and no
// landing within the plan's touchdown vz window [-0.5, -0.1] m/s is left. Tracking the plan
// open loop it sinks below the planned path and touches down 0.79 m short of the pad
// (measured; 0.52 m at 3.5 %, within the criteria at 3 %); the oracle plans it in the window
// widened for the criteria's speed bound and lands 0.12 m from the pad at 0.73 m/s.
TEST(SpatialGuidedRun, OracleLandsATruthThatCannotHoverWhereOpenLoopTrackingDoesNot) {
  const spatial::CampaignSetup& setup = *job(RunLaw::kOracle).spatial;
  RunRandom random(1, 0), same(1, 0);
  spatial::RunDraw draw = spatial::draw_run(setup, &random);
  spatial::draw_run(setup, &same);  // the noise that follows the draws, for both flights
  draw.thrust_scale = 0.96;
  draw.mass_scale = 1.0;
  const spatial::OracleRun oracle =
      spatial::fly_oracle_drawn(setup, *job(RunLaw::kOracle).spatial_guidance, 0, draw, &random);
  const spatial::RunOutcome open = spatial::fly_drawn(setup, 0, draw, &same);
  EXPECT_TRUE(oracle.plan_solved);
  EXPECT_TRUE(lands(oracle.outcome.flight));
  EXPECT_TRUE(oracle.outcome.success);
  EXPECT_FALSE(lands(open.flight));
  EXPECT_FALSE(open.success);
  EXPECT_EQ(open.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_GT(std::hypot(open.flight.final_state[st::kPx], open.flight.final_state[st::kPy]), kPositionMax);
}

// The same (seed, run) draws the same vehicle for the three laws; on runs 0..7 at seed 1
// the oracle lands every run, and the guided landings touch down no more than
// kGuidedDistance farther from the pad than the oracle's (release build, measured: at most
// 0.034 m, run 7: 0.044 against 0.010 m) and land but for at most one: in the release build
// run 3 touches down 0.04 m from the pad tilted 11.8 deg (a guided failure of the 1000-run
// campaign that open loop and the oracle land: docs/results.md); the sanitizer build's
// rounding, which iteration-limited re-plans amplify, lands all 8 (run 1 guided 0.027 m,
// its oracle 0.083 m).
TEST(SpatialGuidedRun, GuidedLandsWithinABoundOfTheOracleOnTheSameDraws) {
  constexpr double kGuidedDistance = 0.05;  // m
  int guided_landings = 0;
  for (int run = 0; run < 8; ++run) {
    const RunRow guided = fly_spatial_montecarlo_row(job(RunLaw::kGuided), 1, run);
    const RunRow oracle = fly_spatial_montecarlo_row(job(RunLaw::kOracle), 1, run);
    const RunRow open = fly_spatial_montecarlo_row(job(RunLaw::kOpenLoop), 1, run);
    EXPECT_EQ(guided.draws, oracle.draws) << run;
    EXPECT_EQ(guided.draws, open.draws) << run;
    EXPECT_GT(guided.extra.replans, 0) << run;
    EXPECT_EQ(oracle.extra.failures, 0) << run << ": the truth plan solves";
    EXPECT_TRUE(oracle.success) << run;
    EXPECT_LE(guided.position_error, oracle.position_error + kGuidedDistance) << run;
    guided_landings += guided.success;
  }
  EXPECT_GE(guided_landings, 7);
}

}  // namespace
}  // namespace unthrottled
