// The spatial planner's benchmark problem (bench_spatial_planner, spatial_plan_driver): a
// genuine 3-D divert, paper_landing's planar problem (scenarios/paper_landing.yaml,
// Hermite-Simpson, N = 60) lifted into 3-D for the axisymmetric vehicle as
// tests/planner/spatial_planner_test.cc lifts it, started 3 m to the side of the plane of its
// initial velocity, drifting at 0.5 m/s sideways, in a steady 0.3 N crosswind along y.
#pragma once

#include <string>

#include "unthrottled/planner/spatial_plan.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled::spatial::bench {

inline constexpr double kRollInertia = 0.00375;  // kg m^2, as the spatial tests' axisymmetric vehicle
inline constexpr double kSideOffset = 3.0;       // m, initial py
inline constexpr double kSideSpeed = -0.5;       // m/s, initial vy
inline constexpr double kCrosswind = 0.3;        // N along y

struct DivertCase {
  PlanProblem problem;
  GuessTrajectory lqr_guess;  ///< the planar LQR flight lifted, offset removed linearly
};

inline const DivertCase& divert_case() {
  static const DivertCase c = [] {
    const Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing.yaml");
    const unthrottled::PlanProblem planar = scenario_plan_problem(s);
    DivertCase d;
    PlanProblem& p = d.problem;
    p.vehicle = axisymmetric(planar.vehicle, kRollInertia);
    p.vehicle.force = Eigen::Vector3d(0.0, kCrosswind, 0.0);
    p.thrust_factor_model = planar.thrust_factor_model;
    p.nu_hz = planar.nu_hz;
    p.initial_state = from_planar(planar.initial_state);
    p.initial_state[state::kPy] = kSideOffset;
    p.initial_state[state::kVy] = kSideSpeed;
    p.settings = planar.settings;
    p.settings.transcription = TranscriptionMethod::kHermiteSimpson;
    p.settings.segments = 60;
    const unthrottled::GuessTrajectory g = scenario_lqr_guess(s);
    const double duration = g.t.back();
    d.lqr_guess.t = g.t;
    for (std::size_t i = 0; i < g.t.size(); ++i) {
      State x = from_planar(g.x[i]);
      x[state::kPy] = kSideOffset * (1.0 - g.t[i] / duration);
      x[state::kVy] = -kSideOffset / duration;
      d.lqr_guess.x.push_back(x);
      d.lqr_guess.u.push_back(Input(0.0, g.u[i][unthrottled::input::kDeltaBar],
                                    g.u[i][unthrottled::input::kThrustIncrement], 0.0));
    }
    return d;
  }();
  return c;
}

// The re-plan's problem: the initial state where guidance would find the vehicle a little
// off the plan's start.
inline PlanProblem replan_problem() {
  PlanProblem p = divert_case().problem;
  p.initial_state[state::kPx] += 0.02;
  p.initial_state[state::kPy] -= 0.02;
  p.initial_state[state::kVy] += 0.02;
  p.initial_state[state::kWx] += 0.01;
  return p;
}

}  // namespace unthrottled::spatial::bench
