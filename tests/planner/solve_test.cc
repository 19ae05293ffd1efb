// The planner's solutions against independent checks: defects and bounds at the solution,
// re-integration of the averaged dynamics under the planned inputs, the transcriptions'
// convergence orders, and the analytic bang-bang minimum-time vertical descent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/transcription.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/rk4.h"
#include "test_support.h"

namespace unthrottled {
namespace {

using testing::kSource;

PlanProblem paper_problem() {
  return scenario_plan_problem(load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml"));
}

// The averaged dynamics driven by the transcription's own input polynomials (quadratic per
// Hermite-Simpson segment, linear per trapezoidal one), not by the reference input_at()
// clamps into the bounds between the points: so the re-integration measures the
// transcription's error alone.
struct PlannedInputSystem {
  using Vector = State;
  const PlannedTrajectory* plan;
  Vehicle vehicle;
  Vector derivative(double t, const Vector& x) const {
    return averaged_dynamics<double>(x, plan->input_polynomial_at(t), vehicle);
  }
};

// RK4 from x(0) over [0, tf] with `steps` steps: 200 steps per segment makes RK4's own
// error (O(h^4), h ~ 0.25 ms) far below the transcription's, so the difference to the
// plan's final state measures the transcription alone.
State reintegrate(const PlanResult& r, const Vehicle& vehicle, int steps_per_segment = 200) {
  const PlannedTrajectory& p = r.trajectory;
  PlannedInputSystem system{&p, vehicle};
  const int steps = p.segments * steps_per_segment;
  const double h = p.tf / steps;
  State x = p.x.front();
  for (int i = 0; i < steps; ++i) x = rk4_step(system, i * h, x, h);
  return x;
}

// Position and velocity error of the re-integration at tf: max over px, pz (m) and vx,
// vz (m/s).
double final_error(const PlanResult& r, const Vehicle& vehicle) {
  const State e = reintegrate(r, vehicle) - r.trajectory.x.back();
  return std::max({std::abs(e[state::kPx]), std::abs(e[state::kPz]), std::abs(e[state::kVx]),
                   std::abs(e[state::kVz])});
}

TEST(PlannerSolve, PaperLandingMeetsDefectsAndBounds) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  const PlanProblem problem = scenario_plan_problem(s);
  const PlanResult r = solve_plan(problem, scenario_lqr_guess(s));
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.final_attempt().message;
  std::printf("paper landing HS N=60: tf = %.6f s, %d iterations, max defect %.3e, max "
              "violation %.3e (%s)\n",
              r.trajectory.tf, r.iterations, r.max_defect, r.max_violation,
              r.most_violated.c_str());
  EXPECT_LT(r.max_defect, 1e-8);
  EXPECT_LT(r.max_violation, 1e-8) << r.most_violated;
  // Sanity of the profile: it lands at the target inside the touchdown window.
  const State& xf = r.trajectory.x.back();
  EXPECT_NEAR(xf[state::kPx], 0.0, problem.settings.px_tolerance + 1e-8);
  EXPECT_GE(xf[state::kVz], -0.5 - 1e-8);
  EXPECT_LE(xf[state::kVz], -0.1 + 1e-8);
  EXPECT_GT(r.trajectory.tf, 1.0);
  EXPECT_LT(r.trajectory.tf, 10.0);
}

// Re-integration of the N = 60 plans: Hermite-Simpson (the default) lands within a few
// millimetres of its planned final state (measured px -2.25e-3, pz 2.0e-4 m, vx -3.27e-3,
// vz -1.45e-5 m/s; bounds ~5x: 1e-2, 1e-3, 1.5e-2, 1e-4). Trapezoidal is only second order
// and misses by decimetres here (the fast attitude mode, q' = T l / J sin(delta_bar) ~ 130
// rad/s^2 per rad, makes its h^2 error ~0.5 m; measured px 0.537 m, vx 0.480 m/s): bounded
// above at 2x that, and asserted to be over 50x the Hermite-Simpson error (measured 240x in
// px); its order itself is checked in ConvergenceOrders.
TEST(PlannerSolve, ReintegrationOfTheHermiteSimpsonPlanLandsWithinMillimetres) {
  const PlanProblem problem = paper_problem();
  State error[2];
  int i = 0;
  for (TranscriptionMethod method : {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
    PlanProblem p = problem;
    p.settings.transcription = method;
    const PlanResult r = solve_plan(p, straight_line_guess(p));
    ASSERT_EQ(r.status, PlanStatus::kSolved) << to_string(method) << " " << r.final_attempt().message;
    error[i++] = reintegrate(r, p.vehicle) - r.trajectory.x.back();
  }
  const State& hs = error[0];
  const State& trapezoidal = error[1];
  EXPECT_LT(std::abs(hs[state::kPx]), 1e-2);
  EXPECT_LT(std::abs(hs[state::kPz]), 1e-3);
  EXPECT_LT(std::abs(hs[state::kVx]), 1.5e-2);
  EXPECT_LT(std::abs(hs[state::kVz]), 1e-4);
  EXPECT_LT(std::abs(trapezoidal[state::kPx]), 1.1);
  EXPECT_LT(std::abs(trapezoidal[state::kVx]), 1.0);
  EXPECT_GT(std::abs(trapezoidal[state::kPx]), 50.0 * std::abs(hs[state::kPx]));
}

// All three objectives on the paper landing: solved, feasible, and a profile a pilot
// would call sane: no lateral excursion beyond 0.5 m outside [start, target], no climb
// above 0.5 m over the start, and the final times ordered min_time < weighted < effort.
TEST(PlannerSolve, EveryObjectiveGivesASaneProfile) {
  const PlanProblem base = paper_problem();
  double previous_tf = 0.0;
  for (PlanObjective objective :
       {PlanObjective::kMinTime, PlanObjective::kWeightedSum, PlanObjective::kMinEffort}) {
    PlanProblem p = base;
    p.settings.objective = objective;
    p.settings.time_weight = 0.1;
    p.settings.effort_weight = 1.0;
    const PlanResult r = solve_plan(p, straight_line_guess(p));
    ASSERT_EQ(r.status, PlanStatus::kSolved) << to_string(objective) << " " << r.final_attempt().message;
    EXPECT_LT(r.max_violation, 1e-8) << to_string(objective) << ": " << r.most_violated;
    double px_min = 1e9, px_max = -1e9, pz_max = -1e9;
    for (const State& x : r.trajectory.x) {
      px_min = std::min(px_min, x[state::kPx]);
      px_max = std::max(px_max, x[state::kPx]);
      pz_max = std::max(pz_max, x[state::kPz]);
    }
    std::printf("%s: tf = %.3f s, objective %.5g, px in [%.3f, %.3f], max pz %.3f, %d iterations\n",
                to_string(objective), r.trajectory.tf, r.objective, px_min, px_max, pz_max,
                r.iterations);
    EXPECT_GE(px_min, p.initial_state[state::kPx] - 0.5) << to_string(objective);
    EXPECT_LE(px_max, p.settings.target_px + 0.5) << to_string(objective);
    EXPECT_LE(pz_max, p.initial_state[state::kPz] + 0.5) << to_string(objective);
    EXPECT_GT(r.trajectory.tf, previous_tf) << to_string(objective);
    previous_tf = r.trajectory.tf;
  }
}

// A smooth problem for the order test: fixed tf, minimum effort, input rates unbounded
// and no inequality active on an arc, so the optimal inputs are smooth and the
// transcription error is the method's own: O(h^4) for Hermite-Simpson (Lobatto IIIA),
// O(h^2) for trapezoidal.
PlanProblem smooth_problem(TranscriptionMethod method, int segments) {
  PlanProblem p = paper_problem();
  p.settings.transcription = method;
  p.settings.segments = segments;
  p.settings.objective = PlanObjective::kMinEffort;
  p.settings.tf_min = p.settings.tf_max = 6.0;
  p.settings.delta_bar_rate_max = 1e3;
  p.settings.thrust_increment_rate_max = 1e3;
  p.settings.theta_max = 1.5;
  // Without the attitude term: with it the optimum has thin boundary layers in q at both
  // ends (a stiff regulator), and N = 10..40 would not be in the asymptotic regime.
  p.settings.attitude_weight = 0.0;
  return p;
}

TEST(PlannerSolve, ConvergenceOrders) {
  struct Case {
    TranscriptionMethod method;
    double min_ratio;  // error(N) / error(2N)
  };
  // Hermite-Simpson: >= 8 (16 ideal); trapezoidal: "~4x", taken as >= 3.5.
  for (const Case& c : {Case{TranscriptionMethod::kHermiteSimpson, 8.0},
                        Case{TranscriptionMethod::kTrapezoidal, 3.5}}) {
    double previous = 0.0;
    for (int n : {10, 20, 40}) {
      const PlanProblem p = smooth_problem(c.method, n);
      const PlanResult r = solve_plan(p, straight_line_guess(p));
      ASSERT_EQ(r.status, PlanStatus::kSolved) << to_string(c.method) << " N=" << n;
      const double e = final_error(r, p.vehicle);
      std::printf("%s N=%d: re-integration error %.3e", to_string(c.method), n, e);
      if (previous > 0.0) std::printf(", ratio %.2f", previous / e);
      std::printf("\n");
      if (previous > 0.0) {
        EXPECT_GE(previous / e, c.min_ratio) << to_string(c.method) << " N=" << n;
      }
      previous = e;
    }
  }
}

// Pure vertical descent: delta_bar = 0 keeps theta = q = 0 and vz' = (T + dT)/m - g with
// dT in [dT_min, 0] is a double integrator with acceleration in [-a_down, a_up]. From rest
// at height H to pz = 0 with vz = -v_f (the fastest end of the touchdown window), the
// minimum time is bang-bang with one switch: fall at -a_down to peak speed v, brake at
// a_up to v_f, with H = v^2 / (2 a_down) + (v^2 - v_f^2) / (2 a_up), tf = v / a_down + (v -
// v_f) / a_up. Input rates are unbounded here, as in the analytic problem. (This is the
// fastest vertical descent, the stationary point a symmetric start stays on; the 2-D problem
// has a faster, tilted one: scenarios/vertical.yaml.)
TEST(PlannerSolve, VerticalMinimumTimeMatchesBangBang) {
  const Scenario s = load_scenario(kSource + "/scenarios/vertical.yaml");
  PlanProblem p = scenario_plan_problem(s);
  p.settings.thrust_increment_rate_max = 1e4;
  p.settings.delta_bar_rate_max = 1e4;
  const PlanResult r = solve_plan(p, scenario_lqr_guess(s));
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.final_attempt().message;
  const Vehicle& v = p.vehicle;
  const double dT_min = thrust_increment_min(v.thrust, v.delta_max, p.thrust_factor_model);
  const double a_down = v.gravity - (v.thrust + dT_min) / v.mass;
  const double a_up = v.thrust / v.mass - v.gravity;
  const double height = p.initial_state[state::kPz];
  const double v_f = -p.settings.touchdown_vz_min;
  const double peak = std::sqrt((height + v_f * v_f / (2 * a_up)) / (1 / (2 * a_down) + 1 / (2 * a_up)));
  const double tf = peak / a_down + (peak - v_f) / a_up;
  // Measured relative error -6.5e-7 (the switch falls inside a segment); bound 3e-6.
  EXPECT_NEAR(r.trajectory.tf / tf, 1.0, 3e-6);
}

// The fastest descent of the same problem is not vertical: a tilted mean thrust keeps less
// of its vertical part, cos(delta_bar - theta), than the oscillation alone, (1 + cos A)/2,
// so swinging sideways falls faster. From the symmetric LQR guess Ipopt stays on the vertical
// stationary point; a guess swung 0.5 m sideways, px += 0.5 sin(pi t / t_end), leads it to a
// tilted plan whatever the round-off (the same 5.0297 s, 43 iterations, with the reference
// BLAS and with OpenBLAS; 6.3794 s vertical).
TEST(PlannerSolve, TiltedDescentBeatsTheVerticalOne) {
  const Scenario s = load_scenario(kSource + "/scenarios/vertical.yaml");
  const PlanProblem p = scenario_plan_problem(s);
  const PlanResult vertical = solve_plan(p, scenario_lqr_guess(s));
  GuessTrajectory swing = scenario_lqr_guess(s);
  const double t_end = swing.t.back();
  for (std::size_t i = 0; i < swing.t.size(); ++i)
    swing.x[i][state::kPx] += 0.5 * std::sin(std::numbers::pi * swing.t[i] / t_end);
  const PlanResult tilted = solve_plan(p, swing);
  ASSERT_EQ(vertical.status, PlanStatus::kSolved) << vertical.final_attempt().message;
  ASSERT_EQ(tilted.status, PlanStatus::kSolved) << tilted.final_attempt().message;
  EXPECT_LE(tilted.max_defect, 1e-8);
  EXPECT_LE(tilted.max_violation, 1e-8);
  double widest = 0.0;
  for (const State& x : tilted.trajectory.x) widest = std::max(widest, std::abs(x[state::kPx]));
  // Which tilted minimum the solve ends in depends on its path: measured, the interior
  // point's swings 0.419 m out (tf 4.998 s), Ipopt's 0.955 m (5.030 s); the vertical plan
  // stays within 0.010 m.
  EXPECT_GT(widest, 0.25);
  EXPECT_LT(tilted.trajectory.tf, vertical.trajectory.tf - 1.0);
}

}  // namespace
}  // namespace unthrottled
