// Every shipped scenario's plan, checked without the planner's code (plan_feasibility.h):
// the transcription's defects re-evaluated with sim's averaged dynamics, the path bounds,
// the rate limits and the touchdown conditions. With a solid motor the plan also carries the
// thrust and mass it planned with at each point; those are checked against sim's motor
// model of the raw curve, within what the planner's knot rounding may change them by
// (PlanningMotor: at most |jump of T'| e_k / 4 in T and m_prop / I_total x sum |jump| e_k^2
// / 6 in m), and the coast before ignition against the ballistic flight from the initial
// state. Spatial scenarios have no planner; infeasible.yaml is made not to solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "plan_feasibility.h"
#include "test_support.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/motor.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;

// The solvers hold their rows to 1e-10 (kConstraintViolationTolerance) in the rows' own
// scaling; the checker's conditions are in physical units (m, m/s, rad, N, s), where the
// shipped plans' worst stays within a few times that (worst_violation in the XML report,
// docs/results.md). 1e-8 leaves room for the other scaling and is far below any effect.
constexpr double kFeasibilityTolerance = 1e-8;

std::vector<std::string> shipped_plans() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(fs::path(UNTHROTTLED_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml" || entry.path().stem() == "infeasible") continue;
    const Scenario s = load_scenario(entry.path().string());
    if (s.planner && !s.spatial) names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The largest change the planner's rounding of the curve's knots makes to T and to m.
struct RoundingBound {
  double thrust = 0.0;  // N
  double mass = 0.0;    // kg
};

RoundingBound rounding_bound(const ThrustCurve& curve, double smoothing) {
  const std::vector<ThrustPoint> k = curve_knots(curve);
  RoundingBound b;
  double impulse_change = 0.0;
  for (std::size_t i = 1; i + 1 < k.size(); ++i) {
    const double left = k[i].time - k[i - 1].time, right = k[i + 1].time - k[i].time;
    const double jump = std::abs((k[i + 1].thrust - k[i].thrust) / right -
                                 (k[i].thrust - k[i - 1].thrust) / left);
    const double e = std::min({smoothing, 0.45 * left, 0.45 * right});
    b.thrust = std::max(b.thrust, jump * e / 4.0);
    impulse_change += jump * e * e / 6.0;
  }
  b.mass = curve.propellant_mass * impulse_change / total_impulse(curve);
  return b;
}

class ShippedPlan : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedPlan, SatisfiesEveryConditionOfItsProblemCheckedWithoutThePlanner) {
  const Scenario s =
      load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml");
  const PlanRun run = plan_scenario(s);
  ASSERT_TRUE(run.solved()) << plan_failure(s, run);
  const PlannedTrajectory& p = run.result.trajectory;
  const bench::FeasibilityCheck check = bench::check_feasibility(run.problem, p);
  EXPECT_LE(check.worst, kFeasibilityTolerance) << check.where;
  RecordProperty("worst_violation", testing::scientific(check.worst) + " (" + check.where + ")");
  if (!run.problem.motor) return;

  const Motor& motor = *run.problem.motor;
  const RoundingBound bound = rounding_bound(motor.curve(), run.problem.settings.thrust_smoothing);
  const Vehicle& loaded = run.problem.vehicle;
  double thrust_change = 0.0, mass_change = 0.0;
  for (std::size_t j = 0; j < p.t.size(); ++j) {
    const double tau = p.t[j] - p.ignition_time;
    thrust_change = std::max(thrust_change, std::abs(p.thrust[j] - thrust_at(motor.curve(), tau)));
    mass_change = std::max(mass_change, std::abs(p.mass[j] - mass_at(motor.curve(), loaded.mass, tau)));
  }
  EXPECT_LE(thrust_change, bound.thrust + 1e-12);
  EXPECT_LE(mass_change, bound.mass + 1e-12);
  RecordProperty("thrust_change_n", testing::scientific(thrust_change) + " of " + testing::scientific(bound.thrust));
  RecordProperty("mass_change_kg", testing::scientific(mass_change) + " of " + testing::scientific(bound.mass));
  // The coast: pz = pz0 + vz0 t - g t^2 / 2, px and theta linear, q and vx constant.
  const State& x0 = s.initial_state;
  const double t = p.ignition_time, g = loaded.gravity;
  State coast = x0;
  coast[state::kPx] += x0[state::kVx] * t;
  coast[state::kPz] += x0[state::kVz] * t - 0.5 * g * t * t;
  coast[state::kVz] -= g * t;
  coast[state::kTheta] += x0[state::kQ] * t;
  EXPECT_LE((p.x.front() - coast).cwiseAbs().maxCoeff(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedPlan, ::testing::ValuesIn(shipped_plans()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace unthrottled
