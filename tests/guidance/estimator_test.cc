// The thrust and force estimator in the guided scenario's closed loop (actuator, gimbal
// misalignment, sensor noise, delay), on draws whose truth is set by hand.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/guidance/in_flight_guidance.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

struct GuidedScenario {
  CampaignSetup setup;
  std::shared_ptr<const GuidancePlan> plan;
};

GuidedScenario load_guided() {
  const Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) +
                                   "/scenarios/paper_landing_guided.yaml");
  const LqrResult hover = scenario_lqr(s);
  GuidedScenario g;
  g.setup = scenario_campaign(s, gain_matrix(hover));
  const PlanRun plan = plan_scenario(s);
  EXPECT_EQ(plan.result.status, PlanStatus::kSolved);
  g.setup.tracking = scenario_tracking(s, hover, planned_reference(s, plan));
  g.setup.target_px = s.planner->target_px;
  g.plan = scenario_guidance_plan(s, hover, plan.problem, plan.result);
  return g;
}

// A draw of the guided scenario with every effect the estimator must see through: thrust
// -1 %, mass +0.5 %, the nominal actuator (a 31 deg lag of the swing at 3 Hz), sensor noise,
// a 10 ms delay, a 0.2 deg gimbal misalignment and a (0.1, 0.05) N wind.
struct KnownDraw {
  GuidedScenario scenario = load_guided();
  RunDraw draw;
  RunRandom random{42, 7};
  KnownDraw() {
    draw = draw_run(scenario.setup, &random);
    draw.thrust_scale = 0.99;
    draw.mass_scale = 1.005;
    draw.inertia_scale = draw.lever_arm_scale = 1.0;
    draw.initial_state = scenario.setup.initial_state;
    draw.actuator_natural_frequency = scenario.setup.actuator->natural_frequency;
    draw.actuator_damping = scenario.setup.actuator->damping;
    draw.misalignment = 0.2 * M_PI / 180.0;
    draw.wind_force << 0.1, 0.05;
    draw.delay_steps = 6;
    draw.delay = 6 * scenario.setup.options.step;
  }
};

TEST(GuidedEstimator, ConvergesToTheTruthThrustPerMassAndForce) {
  KnownDraw k;
  const Vehicle& nominal = k.scenario.setup.vehicle;
  InFlightGuidance guidance(k.scenario.plan, k.scenario.setup.law, k.scenario.setup.options.step);
  const RunOutcome o = fly_drawn(k.scenario.setup, 7, k.draw, &k.random, &guidance);
  ASSERT_EQ(o.flight.stop_reason, StopReason::kTouchdown);
  // The truth in the estimator's terms: k = (T / m) / (T_nom / m_nom); the force per nominal
  // mass, along x the wind plus the misaligned thrust's side force T sin(mu) (the swing is
  // about delta_cmd + mu), along z the wind.
  const double truth_thrust = nominal.thrust * k.draw.thrust_scale;
  const double truth_mass = nominal.mass * k.draw.mass_scale;
  const double scale = k.draw.thrust_scale / k.draw.mass_scale;
  const double force_x = (k.draw.wind_force[0] + truth_thrust * std::sin(k.draw.misalignment)) *
                         nominal.mass / truth_mass;
  const double force_z = k.draw.wind_force[1] * nominal.mass / truth_mass;
  ASSERT_GE(guidance.replans().size(), 7u);
  for (const ReplanRecord& r : guidance.replans()) {
    if (r.t < 1.4) continue;  // from the re-plan at 1.5 s on: four updates (one per period)
    const ModelEstimate& e = r.estimate;
    // k and a vertical force are nearly collinear (both enter v_z almost constantly), so
    // the split drifts while their sum at the hover amplitude, k g + F_z / m_nom (the
    // vertical acceleration the planner's model gives at a(A) = m_nom g / T_nom), is pinned.
    // Measured from 1.5 s to the last re-plan at 4 s: |k - truth| <= 1.11e-2, the vertical
    // acceleration within 1.14e-2 m/s^2, |F_x - truth| <= 2.4e-2 N.
    EXPECT_NEAR(e.thrust_scale, scale, 0.025) << "t " << r.t;
    const double vertical = e.thrust_scale * nominal.gravity + e.force[1] / nominal.mass;
    EXPECT_NEAR(vertical, scale * nominal.gravity + force_z / nominal.mass, 0.03) << "t " << r.t;
    EXPECT_NEAR(e.force[0], force_x, 0.06) << "t " << r.t;
  }
}

}  // namespace
}  // namespace unthrottled
