// The spatial planner's tests: a planar planning problem and its guess lifted into the x-z
// plane, where the spatial problem is the planar one (planner/spatial_plan.h).
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/planner/spatial_plan.h"
#include "unthrottled/sim/attitude.h"
#include "spatial_test_support.h"

namespace unthrottled::testing {

/// The same problem for the axisymmetric vehicle in the x-z plane (spatial_plan.h).
inline spatial::PlanProblem lifted(const unthrottled::PlanProblem& planar) {
  return spatial::in_plane_problem(planar, kRollInertia);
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

/// A spatial plan of an in-plane problem against the planar plan: the objective's relative
/// difference, the node states' largest difference, the ignition times' difference and the
/// largest out-of-plane component of the spatial plan (the nodes both have).
struct EmbeddingDifferences {
  double objective = 0.0, states = 0.0, ignition = 0.0, out_of_plane = 0.0;
};
inline EmbeddingDifferences embedding_differences(const spatial::PlanResult& r, const unthrottled::PlanResult& expected) {
  namespace ps = spatial::plan_state;
  EmbeddingDifferences e;
  e.objective = std::abs(r.objective - expected.objective) / std::abs(expected.objective);
  e.ignition = std::abs(r.trajectory.ignition_time - expected.ignition_time());
  for (std::size_t j = 0; j < std::min(r.trajectory.x.size(), expected.trajectory.x.size()); ++j) {
    const spatial::PlanState& x = r.trajectory.plan_x[j];
    e.states = std::max(e.states, (spatial::to_planar(r.trajectory.x[j]) - expected.trajectory.x[j]).cwiseAbs().maxCoeff());
    e.out_of_plane = std::max({e.out_of_plane, std::abs(x[ps::kPy]), std::abs(x[ps::kVy]), std::abs(x[ps::kSx]),
                               std::abs(x[ps::kRoll]), std::abs(x[ps::kWx]), std::abs(x[ps::kWz])});
  }
  return e;
}

/// The problem turned by `alpha` (rad) about the vertical: its initial state, wind and target.
inline spatial::PlanProblem rotated_problem(const spatial::PlanProblem& p, double alpha) {
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(alpha).toRotationMatrix();
  spatial::PlanProblem q = p;
  q.initial_state = rotated_about_vertical(p.initial_state, alpha);
  q.vehicle.force.head<2>() = turn * p.vehicle.force.head<2>();
  const Eigen::Vector2d target = turn * Eigen::Vector2d(p.settings.target_px, p.settings.target_py);
  q.settings.target_px = target[0];
  q.settings.target_py = target[1];
  return q;
}

/// Plan b against plan a turned by `alpha` about the vertical: p, v and the tilt vector
/// turned, the roll grown by alpha, the body rates and the inputs (body axes) kept; the
/// largest state and input differences over the points both have.
struct RotationDifferences {
  double states = 0.0, inputs = 0.0;
};
inline RotationDifferences rotation_differences(const spatial::PlannedTrajectory& a, const spatial::PlannedTrajectory& b,
                                                double alpha) {
  namespace ps = spatial::plan_state;
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(alpha).toRotationMatrix();
  RotationDifferences d;
  for (std::size_t j = 0; j < std::min(a.plan_x.size(), b.plan_x.size()); ++j) {
    spatial::PlanState expected = a.plan_x[j];
    for (int first : {ps::kPx, ps::kVx, ps::kSx}) expected.segment<2>(first) = turn * expected.segment<2>(first);
    expected[ps::kRoll] += alpha;
    d.states = std::max(d.states, (b.plan_x[j] - expected).cwiseAbs().maxCoeff());
    d.inputs = std::max(d.inputs, (b.u[j] - a.u[j]).cwiseAbs().maxCoeff());
  }
  return d;
}

}  // namespace unthrottled::testing
