// The oracle of a solid-motor landing (each run planned before the flight for its truth
// motor) on solid_landing_guided.yaml with the motor's truth set by hand (no other
// spreads), against open-loop tracking of the pre-flight plan (the landing window's
// guided and oracle cells: tests/cli/motor_oracle_test.cc).
#include <algorithm>
#include <cstdio>

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/guidance/guided_window.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/mission/window_run.h"
#include "unthrottled/scenario/scenario.h"
#include "test_support.h"

namespace unthrottled {
namespace {
const std::string kScenario =
    std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/solid_landing_guided.yaml";

MonteCarloJob oracle_job() {
  MonteCarloJob job = montecarlo_job(load_scenario(kScenario), OracleKnowledge::kBeforeFlight, false);
  EXPECT_TRUE(job.ready());
  job.setup.dispersions = without_spreads(job.setup.dispersions);
  return job;
}

const MonteCarloJob& solid_oracle_job() {
  static const MonteCarloJob j = oracle_job();
  return j;
}

RunDraw motor_draw(double thrust_scale, double ignition_delay, RunRandom* random) {
  RunDraw draw = draw_run(solid_oracle_job().setup, random);
  draw.motor.thrust_scale = thrust_scale;
  draw.motor.ignition_delay = ignition_delay;
  return draw;
}

RunOutcome fly_open(double thrust_scale, double ignition_delay) {
  RunRandom random(1, 0);
  const RunDraw draw = motor_draw(thrust_scale, ignition_delay, &random);
  return fly_drawn(solid_oracle_job().setup, 0, draw, &random);
}

OracleRun fly_oracle(double thrust_scale, double ignition_delay) {
  RunRandom random(1, 0);
  const RunDraw draw = motor_draw(thrust_scale, ignition_delay, &random);
  return fly_oracle_drawn(solid_oracle_job().setup, *solid_oracle_job().guidance, 0, draw, &random);
}

// The truth motor is the nominal one lit 50 ms late: the truth problem is the pre-flight
// one, so the oracle plans the nominal landing and commands the ignition 50 ms early.
// Measured: open loop (lit late) touches down at 2.83 m/s; the oracle at 0.5010 m/s, its
// touchdown px, speed and time within 1.2e-7 m, 1.2e-9 m/s and 1.6e-10 s of the nominal
// flight's (on-time motor, open loop): the warm-started solve (Ipopt's) returns the
// pre-flight plan (the interior point's) to the planner's tolerance (on the barrier path at
// 10 x the start's complementarity; 1.7e-8 m in px with both plans Ipopt's).
TEST(SolidOracle, LateMotorIsCommandedEarlyAndFliesTheNominalLanding) {
  const RunOutcome nominal = fly_open(1.0, 0.0);
  const RunOutcome late = fly_open(1.0, 0.05);
  const OracleRun oracle = fly_oracle(1.0, 0.05);
  ASSERT_TRUE(nominal.success);
  EXPECT_FALSE(late.success) << late.speed;
  ASSERT_TRUE(oracle.plan_solved);
  ASSERT_EQ(oracle.outcome.flight.stop_reason, StopReason::kTouchdown);
  std::printf("late: open %.4f m/s; oracle - nominal: px %.3e m, speed %.3e m/s, t %.3e s\n",
              late.speed,
              oracle.outcome.flight.final_state[state::kPx] - nominal.flight.final_state[state::kPx],
              oracle.outcome.speed - nominal.speed,
              oracle.outcome.flight.stop_time - nominal.flight.stop_time);
  EXPECT_NEAR(oracle.outcome.flight.final_state[state::kPx], nominal.flight.final_state[state::kPx], 5e-7);
  EXPECT_NEAR(oracle.outcome.speed, nominal.speed, 1e-8);
  EXPECT_NEAR(oracle.outcome.flight.stop_time, nominal.flight.stop_time, 1e-9);
  EXPECT_EQ(oracle.outcome.draw.motor.ignition_delay, 0.05);  // runs.csv keeps the drawn delay
}

// A motor 2 % weak cannot be throttled up: the nominal plan touches down at 1.34 m/s
// (criterion 1 m/s). Its truth problem has no landing in the plan's vz window [-0.5, -0.1]
// m/s; with vz >= -0.9 m/s the oracle lands it. Measured: 0.9007 m/s, 0.009 m.
TEST(SolidOracle, WeakMotorFailsTheNominalPlanAndLandsItsOwn) {
  const RunOutcome open = fly_open(0.98, 0.0);
  const OracleRun oracle = fly_oracle(0.98, 0.0);
  EXPECT_EQ(open.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_FALSE(open.success) << open.speed;
  ASSERT_TRUE(oracle.plan_solved);
  EXPECT_TRUE(oracle.outcome.success) << oracle.outcome.speed << " m/s, "
                                      << oracle.outcome.position_error << " m";
  EXPECT_LT(oracle.outcome.speed, 1.0);
}

// The window cell lit 40 ms late with 1 % less thrust: the open-loop law misses it (its
// cell in the grid above), the oracle plans the cell's truth motor and lands. Measured on
// that grid: open loop 2.95 m/s (in the campaign loop here), the oracle 0.901 m/s.
TEST(GuidedWindow, OracleCellLandsWhereOpenLoopFails) {
  const Scenario s = load_scenario(kScenario);
  WindowSettings settings = window_settings(s);
  WindowGrid& grid = settings.grid;
  grid.ignition_error_min = grid.ignition_error_max = 0.04;
  grid.ignition_points = 1;
  grid.thrust_scale_min = grid.thrust_scale_max = 0.99;
  grid.thrust_points = 1;
  const GuidedWindowSetup g = guided_window_setup(s, settings, true);
  const RunDraw draw = window_cell_draw(g.setup, grid, 0);
  EXPECT_EQ(draw.motor.ignition_delay, 0.04);
  EXPECT_EQ(draw.motor.thrust_scale, 0.99);
  EXPECT_EQ(draw.mass_scale, 1.0);
  EXPECT_EQ(draw.delay_steps, 0);
  RunRandom random(0, 0);
  const RunOutcome open = fly_drawn(g.setup, 0, draw, &random);
  const WindowCell oracle = fly_guided_window_cell(g.setup, g.plan, RunLaw::kOracle, grid, 0);
  std::printf("cell +0.04 s, 0.99: open loop %.4f m/s, oracle %.4f m/s %.4f m\n", open.speed,
              oracle.speed, oracle.position_error);
  EXPECT_FALSE(open.success);
  EXPECT_TRUE(oracle.landed);
  EXPECT_EQ(oracle.ignition_error, 0.04);
}

// The window cell lit 40 ms early with 0.8 % less thrust, guided: its landing ends on the
// curve's falling tail, and the re-plans from the ignition fit on (80 ms into the burn) have
// no solution even in the widened window (vz >= -0.9 m/s; the after-ignition oracle,
// planning from the ignition itself, lands at 0.901 m/s on its edge). Flying the pre-flight
// reference on, the flight touched down at 1.19 m/s (this cell of the 11 x 11 grid); the
// first re-plan solves as the last resort (vz >= -0.98 x the 1 m/s bound), is flown, and the
// 9 later ones (no landing in the widened window) keep it: touchdown at 0.978 m/s, inside
// the criteria (no noise, nominal vehicle).
TEST(GuidedWindow, EarlyIgnitionCellLandsOnTheLastResortReplan) {
  const Scenario s = load_scenario(kScenario);
  WindowSettings settings = window_settings(s);
  WindowGrid& grid = settings.grid;
  grid.ignition_error_min = grid.ignition_error_max = -0.04;
  grid.ignition_points = 1;
  grid.thrust_scale_min = grid.thrust_scale_max = 0.992;
  grid.thrust_points = 1;
  const GuidedWindowSetup g = guided_window_setup(s, settings, true);
  const CampaignSetup& c = g.commanded_setup;
  InFlightGuidance guidance(g.commanded_plan, c.law, c.options.step, c.dispersions.touchdown.speed_max);
  const RunDraw draw = window_cell_draw(c, grid, 0);
  RunRandom random(0, 0);
  const RunOutcome guided = fly_drawn(c, 0, draw, &random, &guidance);
  const auto applied = std::count_if(guidance.replans().begin(), guidance.replans().end(),
                                     [](const ReplanRecord& r) { return r.applied; });
  std::printf("cell -0.04 s, 0.992 guided: %.4f m/s %.4f m, %td of %zu re-plans applied, %d failed\n",
              guided.speed, guided.position_error, applied, guidance.replans().size(),
              guidance.failures());
  EXPECT_TRUE(guided.success);
  ASSERT_FALSE(guidance.replans().empty());
  EXPECT_TRUE(guidance.replans().front().applied);
  EXPECT_TRUE(guidance.replans().front().widened);
  EXPECT_GT(applied, 0);
  // The last resort's touchdown bound, 0.98 m/s, within about 2x the largest tracking error
  // measured in the window cells that fly that plan to the ground (0.978-0.985 m/s; 0.9777
  // here).
  EXPECT_NEAR(guided.speed, 0.98, 0.01);
}

// A motor 2.6 % weak has no landing even with vz >= -0.9 m/s; the oracle falls back as the
// guided re-plans do, to any touchdown the criteria accept with 2 % of the 1 m/s bound left
// (vz >= -0.98 m/s), and lands on that edge. Measured (lit on time): 0.9805 m/s; a widened
// plan would touch down at ~0.90 m/s (0.9005 at k 0.976), a failed one flies the nominal
// plan to 2.2 m/s (k 0.970, whose truth problem has no landing at -0.98 either).
TEST(SolidOracle, MotorTooWeakForTheWidenedWindowLandsOnTheLastResortWindow) {
  const OracleRun oracle = fly_oracle(0.974, 0.0);
  ASSERT_TRUE(oracle.plan_solved);
  EXPECT_TRUE(oracle.outcome.success) << oracle.outcome.speed << " m/s";
  EXPECT_NEAR(oracle.outcome.speed, 0.98, 0.01);
}

}  // namespace
}  // namespace unthrottled
