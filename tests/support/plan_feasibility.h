// An independent check of a plan's feasibility, for the tests of the shipped plans and the
// robustness program: every condition of the landing problem (plan_problem.h,
// transcription.h) re-evaluated from the planned points with sim's averaged dynamics and
// thrust factor, not with the planner's transcription code. With a solid motor the vehicle
// at point j is the loaded one with the plan's thrust T_j and mass m_j (the inertia scaled
// with the mass when the motor says so); the caller checks T_j and m_j against the curve.
//  - x(0) equals the initial state (without a motor: with one the points start at ignition,
//    after the coast);
//  - the Hermite-Simpson defects of every segment k (nodes k, k+1, midpoint m, h = tf/N):
//      x_{k+1} - x_k - h/6 (f_k + 4 f_m + f_{k+1}) = 0,  x_m - (x_k + x_{k+1})/2 - h/8 (f_k - f_{k+1}) = 0
//    (trapezoidal: x_{k+1} - x_k - h/2 (f_k + f_{k+1}) = 0);
//  - the path bounds pz >= 0, |theta| <= theta_max, |delta_bar| <= delta_max,
//    dT in [dT_min, 0], the amplitude coupling T a(delta_max - |delta_bar|) - T - dT <= 0
//    (the oscillation's amplitude A(dT) fits beside |delta_bar| under delta_max);
//  - the input rates between neighbouring points, where finite, as the change of the input
//    over the points' spacing beyond what the rate allows (rad, N);
//  - the touchdown conditions at the last point and tf in [tf_min, tf_max] (with a motor the
//    powered duration, the ignition time in its bounds and touchdown before burnout).
// The result is the largest violation (in the unit of its condition: m, m/s, rad, N, s) and
// the condition's name.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled::bench {

struct FeasibilityCheck {
  double worst = 0.0;
  std::string where = "none";

  void add(double violation, const char* condition, int point) {
    if (!(violation <= worst)) {  // NaN counts as the worst violation
      worst = std::isnan(violation) ? INFINITY : violation;
      where = std::string(condition) + " at point " + std::to_string(point);
    }
  }
};

/// The vehicle the plan flies at point j.
inline Vehicle vehicle_at_point(const PlanProblem& problem, const PlannedTrajectory& p, int j) {
  Vehicle v = problem.vehicle;
  if (!problem.motor) return v;
  v.thrust = p.thrust[j];
  if (problem.motor->scale_inertia()) v.inertia = problem.vehicle.inertia * p.mass[j] / problem.vehicle.mass;
  v.mass = p.mass[j];
  return v;
}

inline double above(double value, double bound) { return std::max(0.0, value - bound); }
inline double outside(double value, double lo, double hi) {
  return std::max({0.0, lo - value, value - hi});
}

inline void check_defects(const PlanProblem& problem, const PlannedTrajectory& p,
                          FeasibilityCheck* check) {
  auto f = [&](int j) {
    return averaged_dynamics<double>(p.x[j], p.u[j], vehicle_at_point(problem, p, j));
  };
  const double h = (problem.motor ? p.powered_duration() : p.tf) / p.segments;
  const bool hermite_simpson = p.transcription == TranscriptionMethod::kHermiteSimpson;
  const int stride = hermite_simpson ? 2 : 1;
  for (int k = 0; k < p.segments; ++k) {
    const int a = stride * k, b = a + stride;
    const State fa = f(a), fb = f(b);
    State defect;
    if (hermite_simpson) {
      const State fm = f(a + 1);
      defect = p.x[b] - p.x[a] - h / 6.0 * (fa + 4.0 * fm + fb);
      const State hermite = p.x[a + 1] - 0.5 * (p.x[a] + p.x[b]) - h / 8.0 * (fa - fb);
      check->add(hermite.cwiseAbs().maxCoeff(), "Hermite defect", a + 1);
    } else {
      defect = p.x[b] - p.x[a] - h / 2.0 * (fa + fb);
    }
    check->add(defect.cwiseAbs().maxCoeff(), "Simpson/trapezoid defect", b);
  }
}

inline void check_path(const PlanProblem& problem, const PlannedTrajectory& p,
                       FeasibilityCheck* check) {
  const PlannerSettings& s = problem.settings;
  const ThrustFactorModel model = problem.thrust_factor_model;
  const int points = static_cast<int>(p.x.size());
  for (int j = 0; j < points; ++j) {
    const Vehicle v = vehicle_at_point(problem, p, j);
    const double dT_min = s.thrust_modulation ? thrust_increment_min(v.thrust, v.delta_max, model) : 0.0;
    const State& x = p.x[j];
    const double delta_bar = p.u[j][input::kDeltaBar], dT = p.u[j][input::kThrustIncrement];
    check->add(-x[state::kPz], "pz >= 0", j);
    check->add(above(std::abs(x[state::kTheta]), s.theta_max), "|theta| <= theta_max", j);
    check->add(above(std::abs(delta_bar), v.delta_max), "|delta_bar| <= delta_max", j);
    check->add(outside(dT, dT_min, 0.0), "dT in [dT_min, 0]", j);
    const double room = std::max(0.0, v.delta_max - std::abs(delta_bar));
    check->add(v.thrust * thrust_factor(room, model) - v.thrust - dT, "amplitude coupling", j);
    if (s.glide_slope) {
      const double tan_gamma = std::tan(*s.glide_slope);
      check->add(tan_gamma * std::abs(x[state::kPx] - s.target_px) - x[state::kPz], "glide slope", j);
    }
  }
  const double rate_max[2] = {problem.delta_bar_rate_max(), problem.thrust_increment_rate_max()};
  const char* rate_name[2] = {"delta_bar rate", "dT rate"};
  for (int j = 0; j + 1 < points; ++j) {
    const double dt = p.t[j + 1] - p.t[j];
    for (int i = 0; i < 2; ++i)
      if (std::isfinite(rate_max[i]))
        check->add(above(std::abs(p.u[j + 1][i] - p.u[j][i]), rate_max[i] * dt), rate_name[i], j);
  }
}

inline void check_ends(const PlanProblem& problem, const PlannedTrajectory& p,
                       FeasibilityCheck* check) {
  const PlannerSettings& s = problem.settings;
  if (!problem.motor) check->add((p.x.front() - problem.initial_state).cwiseAbs().maxCoeff(), "x(0)", 0);
  const int last = static_cast<int>(p.x.size()) - 1;
  const State& x = p.x.back();
  check->add(above(std::abs(x[state::kPx] - s.target_px), s.px_tolerance), "touchdown px", last);
  check->add(std::abs(x[state::kPz]), "touchdown pz", last);
  check->add(above(std::abs(x[state::kVx]), s.vx_tolerance), "touchdown vx", last);
  check->add(outside(x[state::kVz], s.touchdown_vz_min, s.touchdown_vz_max), "touchdown vz", last);
  check->add(above(std::abs(x[state::kTheta]), s.theta_tolerance), "touchdown theta", last);
  check->add(above(std::abs(x[state::kQ]), s.q_tolerance), "touchdown q", last);
  if (!problem.motor) {
    check->add(outside(p.tf, s.tf_min, s.tf_max), "tf in [tf_min, tf_max]", last);
    return;
  }
  // With a motor the bounds hold the powered duration, the ignition time and the touchdown
  // burnout_margin before burnout.
  check->add(outside(p.powered_duration(), s.tf_min, s.tf_max), "t_p in [tf_min, tf_max]", last);
  check->add(outside(p.ignition_time, s.ignition_time_min, s.ignition_time_max),
             "ignition in [ignition_time_min, ignition_time_max]", 0);
  check->add(above(p.powered_duration(), problem.motor->burn_time() - s.burnout_margin),
             "touchdown burnout_margin before burnout", last);
}

/// The largest violation of any condition of the (constant-thrust) problem by the plan.
inline FeasibilityCheck check_feasibility(const PlanProblem& problem, const PlannedTrajectory& p) {
  FeasibilityCheck check;
  if (p.x.size() < 2 || p.u.size() != p.x.size() || p.t.size() != p.x.size() ||
      (problem.motor && (p.thrust.size() != p.x.size() || p.mass.size() != p.x.size()))) {
    check.add(INFINITY, "point count", 0);
    return check;
  }
  check_defects(problem, p, &check);
  check_path(problem, p, &check);
  check_ends(problem, p, &check);
  return check;
}

}  // namespace unthrottled::bench
