// From a planned trajectory (planner) to the reference the tracking law follows
// (controller): samples of the transcription's own interpolant, shifted to flight time.
#pragma once

#include <memory>
#include <vector>

#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/planner/plan_problem.h"

namespace unthrottled {

struct ReferenceSample {
  double t = 0.0;  ///< s, the plan's own time (0 at its initial state)
  State x = State::Zero();
  Input u = Input::Zero();
};

/// samples_per_segment rows per segment on the powered phase; with a motor preceded by the
/// coast from t = 0 at about the same spacing (ballistic states, zero inputs). The inputs are
/// held to the plan's bounds at each sample for the nominal thrust there: `vehicle`'s, or
/// `motor`'s T(start_time + t) (the motor lit in flight time, where the plan says).
std::vector<ReferenceSample> reference_samples(const PlannedTrajectory& plan,
                                               int samples_per_segment, const Vehicle& vehicle,
                                               const Motor* motor, double start_time = 0.0);

/// The samples as a tracking reference for `vehicle` (and `motor`, lit where the plan says),
/// with every time shifted by `start_time` (the flight time of the plan's initial state); every
/// sample's inputs satisfy dT in [dT_min, 0] and A(dT) + |delta_bar| <= delta_max.
ReferenceTrajectory planned_reference(const PlannedTrajectory& plan, int samples_per_segment,
                                      const Vehicle& vehicle, std::shared_ptr<const Motor> motor,
                                      double start_time = 0.0);

}  // namespace unthrottled
