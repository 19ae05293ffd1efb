// Guided landings against open-loop tracking of the same pre-flight plan, on truth vehicles
// with known deviations (no random spreads), in the dispersed closed loop.
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/tvlqr.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/guidance/in_flight_guidance.h"
#include "unthrottled/planner/planner.h"

namespace unthrottled {
namespace {

struct Case {
  CampaignSetup setup;
  std::shared_ptr<GuidancePlan> plan;
};

// The paper landing, min-time plan, with no spreads: every run flies the nominal draw.
Case paper_case(double thrust_to_weight, PlanObjective objective, NlpSolver nlp_solver = NlpSolver::kInteriorPoint) {
  Case c;
  Vehicle v = paper_vehicle();
  v.thrust = thrust_to_weight * v.weight();
  const LqrResult hover = hover_lqr(v, (State() << 1, 1, 1, 100, 1, 0.1).finished(), Input(10, 1));
  auto plan = std::make_shared<GuidancePlan>();
  plan->problem.vehicle = v;
  plan->problem.initial_state << -2, 2, 0, 0, 0, 0;
  plan->problem.settings.objective = objective;
  // The centered objective has no time cost: its duration is fixed (as in the guided scenario).
  plan->problem.settings.tf_min = objective == PlanObjective::kCentered ? 6.0 : 1.0;
  plan->problem.settings.tf_max = objective == PlanObjective::kCentered ? 6.0 : 30.0;
  plan->problem.settings.initial_guess = InitialGuessKind::kStraightLine;
  plan->problem.settings.tf_guess = 6.0;
  plan->problem.settings.nlp_solver = nlp_solver;
  plan->initial = solve_plan(plan->problem, straight_line_guess(plan->problem));
  EXPECT_EQ(plan->initial.status, PlanStatus::kSolved);
  const GainMatrix k = gain_matrix(hover);
  plan->make_tracking = [k](ReferenceTrajectory ref) {
    auto t = std::make_shared<Tracking>();
    t->reference = std::move(ref);
    t->gains = constant_gain_schedule(k);
    return std::shared_ptr<const Tracking>(t);
  };
  CampaignSetup& s = c.setup;
  s.vehicle = v;
  s.law = make_oscillatory_law(v, k, 3.0, ThrustFactorModel::kPaper);
  s.tracking = initial_tracking(*plan);
  s.initial_state = plan->problem.initial_state;
  s.options.step = 1.0 / 600.0;
  s.options.t_max = 30.0;
  s.dispersions = without_spreads(Dispersions{});
  c.plan = plan;
  return c;
}

RunOutcome fly_case(const Case& c, double thrust_scale, InFlightGuidance* guidance) {
  RunRandom random(1, 0);
  RunDraw draw = draw_run(c.setup, &random);
  draw.thrust_scale = thrust_scale;
  return fly_drawn(c.setup, 0, draw, &random, guidance);
}

// A vehicle with T/W 1.10 on its min-time plan: no thrust margin left to the feedback.
Case margin_free_case(NlpSolver nlp_solver = NlpSolver::kInteriorPoint) {
  return paper_case(1.10, PlanObjective::kMinTime, nlp_solver);
}

TEST(GuidedFlight, ThreePercentThrustDeficitFailsOpenLoopAndLandsGuided) {
  const Case c = margin_free_case();
  const RunOutcome open = fly_case(c, 0.97, nullptr);
  InFlightGuidance g(c.plan, c.setup.law, c.setup.options.step);
  const RunOutcome guided = fly_case(c, 0.97, &g);
  // Measured: open-loop touches down at 1.29 m/s, guided at 0.88 m/s (criterion 1 m/s).
  EXPECT_EQ(open.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_GT(open.speed, c.setup.dispersions.touchdown.speed_max);
  EXPECT_FALSE(open.success);
  EXPECT_TRUE(guided.success) << "speed " << guided.speed << " error " << guided.position_error;
  EXPECT_GT(g.replans().size(), 0u);
}

TEST(GuidedFlight, NominalGuidedTouchesDownAsCloseToTheTargetAsOpenLoop) {
  // Ipopt's plan and re-plans. The min-time problem has several local minima, and where the
  // flights end depends on which: the interior point's plan (2.632 s instead of Ipopt's
  // 2.614 s) is flown open loop to px -0.038 m at 1.03 m/s, guided (its first, cold re-plan
  // the interior point's too) to +0.017 m at 1.17 m/s.
  const Case c = margin_free_case(NlpSolver::kIpopt);
  const RunOutcome open = fly_case(c, 1.0, nullptr);
  InFlightGuidance g(c.plan, c.setup.law, c.setup.options.step);
  const RunOutcome guided = fly_case(c, 1.0, &g);
  ASSERT_EQ(guided.flight.stop_reason, StopReason::kTouchdown);
  // Measured: open-loop px -0.0189 m at 1.06 m/s (this margin-free plan is flown 0.34 s
  // early by the sampled law), guided +0.0162 m at 0.48 m/s: the re-plans move the
  // touchdown, so the two flights are 3.5 cm apart, not millimetres.
  EXPECT_LT(std::abs(guided.flight.final_state[state::kPx]), 0.02);
  EXPECT_LT(std::abs(open.flight.final_state[state::kPx]), 0.02);
  EXPECT_LT(guided.speed, open.speed);
}

TEST(GuidedFlight, EstimatorConvergesToTheTruthThrustScale) {
  const Case c = margin_free_case();
  InFlightGuidance g(c.plan, c.setup.law, c.setup.options.step);
  fly_case(c, 0.97, &g);
  ASSERT_GT(g.replans().size(), 0u);
  // The truth: T / m is 0.97 of the nominal (mass undispersed), no wind. The filter updates
  // once per oscillation period (1/3 s). Measured error at the first re-plan (t = 0.5 s, one
  // update) 3.1e-3, at touchdown 1.9e-4; the force estimate 5.5e-3 N.
  const ReplanRecord& first = g.replans().front();
  EXPECT_DOUBLE_EQ(first.t, c.plan->settings.start_time);
  EXPECT_NEAR(first.estimate.thrust_scale, 0.97, 6e-3);
  EXPECT_NEAR(g.estimate().thrust_scale, 0.97, 5e-4);
  EXPECT_LT(g.estimate().force.norm(), 0.02);
}

TEST(GuidedFlight, FailedReplansKeepThePreviousReferenceAndAreCounted) {
  Case c = margin_free_case();
  c.plan->settings.max_iterations = 1;  // no re-plan can converge in one iteration
  const RunOutcome open = fly_case(c, 0.97, nullptr);
  InFlightGuidance g(c.plan, c.setup.law, c.setup.options.step);
  const RunOutcome guided = fly_case(c, 0.97, &g);
  ASSERT_GT(g.replans().size(), 0u);
  EXPECT_EQ(g.failures(), static_cast<int>(g.replans().size()));
  for (const ReplanRecord& r : g.replans()) EXPECT_FALSE(r.applied);
  // Every reference kept: the flight is the open-loop one, bit for bit.
  EXPECT_EQ(guided.flight.stop_time, open.flight.stop_time);
  EXPECT_TRUE(guided.flight.final_state == open.flight.final_state);
}

TEST(GuidedFlight, LatencyChangesTheFlightDeterministically) {
  Case c = margin_free_case();
  auto fly_with_latency = [&](double latency, std::vector<ReplanRecord>* replans) {
    c.plan->settings.latency = latency;
    InFlightGuidance g(c.plan, c.setup.law, c.setup.options.step);
    const RunOutcome o = fly_case(c, 0.97, &g);
    *replans = g.replans();
    return o;
  };
  std::vector<ReplanRecord> a, b, late;
  const RunOutcome first = fly_with_latency(0.05, &a);
  const RunOutcome again = fly_with_latency(0.05, &b);
  const RunOutcome slower = fly_with_latency(0.2, &late);
  EXPECT_EQ(first.flight.stop_time, again.flight.stop_time);
  EXPECT_TRUE(first.flight.final_state == again.flight.final_state);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].iterations, b[i].iterations);
    EXPECT_EQ(a[i].touchdown_time, b[i].touchdown_time);
    EXPECT_DOUBLE_EQ(a[i].t_active, a[i].t + 0.05);
  }
  ASSERT_FALSE(late.empty());
  EXPECT_DOUBLE_EQ(late.front().t_active, late.front().t + 0.2);
  EXPECT_NE(first.flight.final_state[state::kPx], slower.flight.final_state[state::kPx]);
}

OracleRun fly_oracle_case(const Case& c, double thrust_scale) {
  RunRandom random(1, 0);
  RunDraw draw = draw_run(c.setup, &random);
  draw.thrust_scale = thrust_scale;
  return fly_oracle_drawn(c.setup, *c.plan, 0, draw, &random);
}

// The paper vehicle with some margin on a centered plan (dT mid-range): the min-time plan
// leaves the law none, so its oracle lands as fast as its open-loop flight.
Case centered_case() { return paper_case(1.10, PlanObjective::kCentered); }

TEST(OracleFlight, NominalDrawFliesTheOpenLoopFlight) {
  const Case c = centered_case();
  const RunOutcome open = fly_case(c, 1.0, nullptr);
  const OracleRun oracle = fly_oracle_case(c, 1.0);
  ASSERT_TRUE(oracle.plan_solved);
  ASSERT_EQ(oracle.outcome.flight.stop_reason, StopReason::kTouchdown);
  // The truth problem is the pre-flight one: its solve warm-started from the pre-flight
  // solution returns that plan to the planner's tolerance (a warm start ends on the barrier
  // path at 10 x the start's complementarity, ipopt_solver.cc). Measured: touchdown px,
  // speed and time differ by 1.7e-8 m, 7.1e-8 m/s and 4.3e-8 s.
  EXPECT_NEAR(oracle.outcome.flight.final_state[state::kPx], open.flight.final_state[state::kPx], 2e-7);
  EXPECT_NEAR(oracle.outcome.speed, open.speed, 2e-7);
  EXPECT_NEAR(oracle.outcome.flight.stop_time, open.flight.stop_time, 2e-7);
}

TEST(OracleFlight, FourPercentThrustDeficitLands) {
  const Case c = centered_case();
  const RunOutcome open = fly_case(c, 0.96, nullptr);
  const OracleRun oracle = fly_oracle_case(c, 0.96);
  ASSERT_TRUE(oracle.plan_solved);
  // Measured: open loop 1.215 m/s, 0.578 m from the target (criteria 1 m/s, 0.5 m); the
  // oracle, planned for the weaker truth, 0.239 m/s and 0.075 m. (Scanned 0.95..0.985: the
  // oracle lands every deficit; open loop fails from 4 % on, and at some smaller deficits.)
  EXPECT_FALSE(open.success) << "speed " << open.speed << " error " << open.position_error;
  EXPECT_TRUE(oracle.outcome.success) << "speed " << oracle.outcome.speed << " error "
                                      << oracle.outcome.position_error;
}

}  // namespace
}  // namespace unthrottled
