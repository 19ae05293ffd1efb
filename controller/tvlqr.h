// Gain schedules for the tracking law: constant (the hover LQR) or time-varying LQR from
// the finite-horizon Riccati equation of the averaged model linearized along a reference,
//   -P' = A(t)^T P + P A(t) - P B(t) R^-1 B(t)^T P + Q,  P(tf) = Qf,  K(t) = R^-1 B(t)^T P(t)
// (controller/riccati_sweep.h).
#pragma once

#include <vector>

#include "unthrottled/controller/gain_schedule.h"
#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {

using GainSchedule = GainScheduleOf<GainMatrix, StateMatrix>;

/// A schedule that is K at all times.
GainSchedule constant_gain_schedule(const GainMatrix& K);

/// TVLQR along `ref`: the Riccati equation above integrated backward from P(tf) =
/// terminal_weight with classical RK4, at least `substeps` steps per reference segment (more
/// where the flow is stiff, so a heavy terminal weight stays stable); A(t), B(t)
/// are the averaged-dynamics Jacobians at the interpolated reference. Knots at the
/// reference's sample times.
GainSchedule time_varying_lqr(const ReferenceTrajectory& ref, const State& q_diag,
                              const Input& r_diag, const StateMatrix& terminal_weight,
                              int substeps = 4);

}  // namespace unthrottled
