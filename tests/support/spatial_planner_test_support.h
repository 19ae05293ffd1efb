// The spatial planner's tests: a planar planning problem and its guess lifted into the x-z
// plane, where the spatial problem is the planar one (planner/spatial_plan.h).
#pragma once

#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/planner/spatial_plan.h"
#include "unthrottled/sim/attitude.h"
#include "spatial_test_support.h"

namespace unthrottled::testing {

/// The same problem for the axisymmetric vehicle in the x-z plane (the inner gimbal axis is
/// the planar one), its motor and settings kept.
inline spatial::PlanProblem lifted(const unthrottled::PlanProblem& planar) {
  spatial::PlanProblem p;
  p.vehicle = spatial::axisymmetric(planar.vehicle, kRollInertia);
  p.motor = planar.motor;
  p.thrust_factor_model = planar.thrust_factor_model;
  p.nu_hz = planar.nu_hz;
  p.initial_state = spatial::from_planar(planar.initial_state);
  p.settings = planar.settings;
  return p;
}

/// A planar guess in the x-z plane: delta_bar on the inner axis, the ignition time kept.
inline spatial::GuessTrajectory lifted(const unthrottled::GuessTrajectory& planar) {
  spatial::GuessTrajectory g;
  g.t = planar.t;
  g.ignition_time = planar.ignition_time;
  for (std::size_t i = 0; i < planar.t.size(); ++i) {
    g.x.push_back(spatial::from_planar(planar.x[i]));
    g.u.push_back(spatial::Input(0.0, planar.u[i][unthrottled::input::kDeltaBar],
                                 planar.u[i][unthrottled::input::kThrustIncrement], 0.0));
  }
  return g;
}

}  // namespace unthrottled::testing
