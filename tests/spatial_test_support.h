// Shared helpers of the spatial lander's tests.
#pragma once

#include <Eigen/Geometry>

#include "unthrottled/sim/spatial_state.h"

namespace unthrottled::testing {

/// x rotated by `angle` (rad) about the inertial vertical: position, velocity and attitude
/// turn; the body rates (body axes) do not.
inline spatial::State rotated_about_vertical(const spatial::State& x, double angle) {
  const Eigen::AngleAxisd turn(angle, Eigen::Vector3d::UnitZ());
  spatial::State y = x;
  y.segment<3>(spatial::state::kPx) = turn * Eigen::Vector3d(x.segment<3>(spatial::state::kPx));
  y.segment<3>(spatial::state::kVx) = turn * Eigen::Vector3d(x.segment<3>(spatial::state::kVx));
  const Eigen::Quaterniond q = Eigen::Quaterniond(turn) *
                               Eigen::Quaterniond(x[spatial::state::kQw], x[spatial::state::kQx], x[spatial::state::kQy], x[spatial::state::kQz]);
  y[spatial::state::kQw] = q.w();
  y[spatial::state::kQx] = q.x();
  y[spatial::state::kQy] = q.y();
  y[spatial::state::kQz] = q.z();
  return y;
}

}  // namespace unthrottled::testing
