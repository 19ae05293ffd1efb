// The oracle that knows a solid motor's truth only from its ignition on (the bound of a
// causal guidance) on solid_landing_guided.yaml with the motor's truth set by hand (no
// other spreads), against the oracle knowing it before the flight and open-loop tracking;
// and the earlier ignition commanded from the plan for a weak design motor.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/guidance/in_flight_guidance.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {
namespace {

const std::string kGuidedSolid =
    std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/solid_landing_guided.yaml";

// The after-ignition oracle's job, commanded at the ignition of the plan for the design
// motor guidance.design_thrust_scale (the scenario's 0.99; 1: the nominal plan's).
MonteCarloJob after_ignition_job_for(double design_thrust_scale) {
  Scenario s = load_scenario(kGuidedSolid);
  s.guidance->design_thrust_scale = design_thrust_scale;
  MonteCarloJob job = montecarlo_job(s, OracleKnowledge::kAfterIgnition, false);
  EXPECT_TRUE(job.ready());
  EXPECT_EQ(job.law, RunLaw::kOracleAfterIgnition);
  job.setup.dispersions = without_spreads(job.setup.dispersions);
  return job;
}

const MonteCarloJob& after_ignition_job() {
  static const MonteCarloJob j = after_ignition_job_for(1.0);
  return j;
}

RunDraw drawn_motor(const MonteCarloJob& job, double thrust_scale, double ignition_delay,
                    RunRandom* random) {
  RunDraw draw = draw_run(job.setup, random);
  draw.motor.thrust_scale = thrust_scale;
  draw.motor.ignition_delay = ignition_delay;
  return draw;
}

OracleRun fly_knowing(OracleKnowledge knows, double thrust_scale, double ignition_delay,
                      const MonteCarloJob& job = after_ignition_job()) {
  RunRandom random(1, 0);
  const RunDraw draw = drawn_motor(job, thrust_scale, ignition_delay, &random);
  return fly_oracle_drawn(job.setup, *job.guidance, 0, draw, &random, knows);
}

RunOutcome fly_untouched(double thrust_scale, double ignition_delay,
                         const MonteCarloJob& job = after_ignition_job()) {
  RunRandom random(1, 0);
  const RunDraw draw = drawn_motor(job, thrust_scale, ignition_delay, &random);
  return fly_drawn(job.setup, 0, draw, &random);
}

// The coast before ignition is exact in the simulator (RK4 of a constant acceleration):
// the truth state along a flight whose motor has not lit is coast_state's, wind included.
// Measured: 2.4e-13 at most (any component, SI) over the 628 steps of the 0.39 s coast.
TEST(CoastState, IsTheSimulatedCoastWithTheWindForce) {
  const CampaignSetup& setup = after_ignition_job().setup;
  RunRandom random(1, 0);
  RunDraw draw = drawn_motor(after_ignition_job(), 1.0, 0.05, &random);
  draw.wind_force = {0.4, -0.3};  // N: 0.17 and -0.13 m/s^2 on 2.4 kg
  const Vehicle truth = truth_vehicle(setup, draw);
  std::vector<DispersedSample> trace;
  fly_drawn(setup, 0, draw, &random, nullptr, &trace);
  const double ignition = setup.law.motor->ignition_time() + draw.motor.ignition_delay;
  double worst = 0.0;
  int checked = 0;
  for (const DispersedSample& sample : trace) {
    if (sample.t > ignition - setup.options.step) break;  // the last step ends before it
    const State expected = coast_state(draw.initial_state, sample.t, truth);
    worst = std::max(worst, (sample.x - expected).cwiseAbs().maxCoeff());
    ++checked;
  }
  std::printf("coast: %d samples, largest difference %.3e\n", checked, worst);
  EXPECT_GT(checked, 100);
  EXPECT_LT(worst, 1e-12);
  // Against the ballistic coast alone the wind's 0.5 a t^2 shows (0.17 m/s^2, 0.3 s: 8 mm).
  EXPECT_GT(std::abs(coast_state(draw.initial_state, 0.3, truth)[state::kPx] -
                     coast_state(draw.initial_state, 0.3, setup.vehicle)[state::kPx]),
            5e-3);
}

// A motor 2 % strong lit 30 ms early: open-loop tracking of the pre-flight plan touches
// down too fast (the law lowers the mean thrust, but the burn tails off first); the oracle
// knowing the motor from its ignition on plans from the true ignition state with the
// ignition where the motor lit (the commanded one plus the delay: fixed there) and lands.
// Measured: open 1.052 m/s, after ignition 0.503 m/s.
TEST(AfterIgnitionOracle, PlansFromTheActualIgnitionOfAnEarlyMotorAndLands) {
  const double commanded = after_ignition_job().setup.law.motor->ignition_time();
  const RunOutcome open = fly_untouched(1.02, -0.03);
  const OracleRun after = fly_knowing(OracleKnowledge::kAfterIgnition, 1.02, -0.03);
  std::printf("strong, 30 ms early: open %.4f m/s, after ignition %.4f m/s (ignition %.6f s)\n",
              open.speed, after.outcome.speed, after.ignition_time);
  EXPECT_FALSE(open.success);
  ASSERT_TRUE(after.plan_solved);
  EXPECT_NEAR(after.ignition_time, commanded - 0.03, 1e-12);
  EXPECT_TRUE(after.outcome.success) << after.outcome.speed << " m/s";
  EXPECT_EQ(after.outcome.draw.motor.ignition_delay, -0.03);  // runs.csv keeps the drawn delay
}

// A motor 1 % weak lit 20 ms late: the oracle knowing it before the flight commands the
// ignition earlier and lands; known only once lit, the remaining burn has no landing (a
// solid motor cannot be throttled up) even in the widened vz window, and the pre-flight
// plan it then flies touches down too fast. Measured: before flight 0.901 m/s (lit at
// 0.3217 s instead of 0.3426 s); after ignition plan failed, 1.412 m/s.
TEST(AfterIgnitionOracle, CannotSaveAWeakLateMotor) {
  const OracleRun before = fly_knowing(OracleKnowledge::kBeforeFlight, 0.99, 0.02);
  const OracleRun after = fly_knowing(OracleKnowledge::kAfterIgnition, 0.99, 0.02);
  std::printf("weak 1 %%, 20 ms late: before flight %.4f m/s (ignition %.4f s), after ignition "
              "%.4f m/s\n", before.outcome.speed, before.ignition_time, after.outcome.speed);
  ASSERT_TRUE(before.plan_solved);
  EXPECT_TRUE(before.outcome.success) << before.outcome.speed;
  EXPECT_FALSE(after.plan_solved);
  EXPECT_FALSE(after.outcome.success) << after.outcome.speed;
}

const MonteCarloJob& design_job() {
  static const MonteCarloJob j = after_ignition_job_for(0.99);
  return j;
}

// The shipped design_thrust_scale 0.99: the pre-flight plan for a motor 1 % weak (solved in
// the widened vz window: the plan's has none for it) commands the ignition earlier than the
// nominal plan, while the law, the estimator and the re-plans keep the nominal motor and
// the plan's vz window; the nominal motor lit on time still lands, guided as the scenario
// flies it. Its re-plans need the widened vz window (>= -0.9 m/s, which its plans touch
// down at, the centered objective keeping thrust to shed); the soft window's plans (vz >=
// -0.7 m/s) solve and are flown. Measured: commanded 0.3217 s (nominal plan 0.3426 s),
// guided 0.832 m/s (0.903 m/s with the widened plans alone).
TEST(DesignThrustScale, CommandsAnEarlierIgnitionAndTheNominalMotorLandsGuided) {
  const MonteCarloJob& design = design_job();
  const double commanded = design.setup.law.motor->ignition_time();
  const double nominal_plan = after_ignition_job().setup.law.motor->ignition_time();
  EXPECT_LT(commanded, nominal_plan - 0.01);
  EXPECT_EQ(design.setup.law.motor->thrust(commanded + 0.1),
            after_ignition_job().setup.law.motor->thrust(nominal_plan + 0.1));
  EXPECT_EQ(design.guidance->problem.motor->thrust(0.1),
            after_ignition_job().guidance->problem.motor->thrust(0.1));
  EXPECT_EQ(design.guidance->problem.settings.touchdown_vz_min,
            after_ignition_job().guidance->problem.settings.touchdown_vz_min);
  RunRandom random(1, 0);
  const RunDraw draw = drawn_motor(design, 1.0, 0.0, &random);
  InFlightGuidance guidance(design.guidance, design.setup.law, design.setup.options.step,
                            design.setup.dispersions.touchdown.speed_max);
  const RunOutcome guided = fly_drawn(design.setup, 0, draw, &random, &guidance);
  std::printf("design 0.99: commanded %.4f s (nominal plan %.4f s); nominal motor guided %.4f m/s\n",
              commanded, nominal_plan, guided.speed);
  EXPECT_TRUE(guided.success) << guided.speed;
  EXPECT_LT(guided.speed, 0.87);  // between the soft and the widened figures above
}

// Commanded at the design plan's earlier ignition, the motor 1 % weak and 20 ms late that
// the after-ignition oracle cannot save at the nominal plan's ignition (above) lights early
// enough to land. Measured: 0.9006 m/s.
TEST(DesignThrustScale, SavesTheWeakLateMotorAfterIgnition) {
  const OracleRun weak_late = fly_knowing(OracleKnowledge::kAfterIgnition, 0.99, 0.02, design_job());
  std::printf("design 0.99: weak late motor, after ignition %.4f m/s\n", weak_late.outcome.speed);
  ASSERT_TRUE(weak_late.plan_solved);
  EXPECT_TRUE(weak_late.outcome.success) << weak_late.outcome.speed;
}

TEST(AfterIgnitionOracle, IsRefusedWithoutAMotor) {
  const Scenario s =
      load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_guided.yaml");
  EXPECT_THROW(montecarlo_job(s, OracleKnowledge::kAfterIgnition, false), InputError);
}

}  // namespace
}  // namespace unthrottled
