// Gain schedules of the spatial tracking law: constant (the hover LQR, controller/
// spatial_lqr.h) or time-varying LQR along a spatial reference. The averaged model is
// linearized in the law's reduced coordinates r (sim/attitude.h) with the law's input (the
// mean deflection in the swing frame) along the reference, r' = A(t) r + B(t) u, and the
// finite-horizon Riccati equation swept backward from a terminal weight
// (controller/riccati_sweep.h), K(t) = R^-1 B(t)^T P(t). As at hover, with roll free the
// sweep leaves out roll, roll rate and the roll torque (their gains 0).
#pragma once

#include "unthrottled/controller/gain_schedule.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/spatial_reference.h"
#include "unthrottled/sim/spatial_state.h"

namespace unthrottled::spatial {

/// K (4x12) at the knots and P (12x12, zero rows and columns where not controlled).
using GainSchedule = GainScheduleOf<GainMatrix, ErrorMatrix>;

/// A schedule that is K at all times.
GainSchedule constant_gain_schedule(const GainMatrix& K);

/// r' = F(r, u) of the averaged model in reduced coordinates, with u = [d_s (swing frame),
/// dT, tau_roll] (the body's gimbal angles d_s turned by -roll): exact, for tilts below
/// 180 deg. Templated for automatic differentiation.
Error reduced_dynamics(const Vehicle& v, const Error& r, const Input& u);

/// A = dF/dr, B = dF/du at (r, u), by forward-mode automatic differentiation of F.
void reduced_linearization(const Vehicle& v, const Error& r, const Input& u, ErrorMatrix* a,
                           ErrorInputMatrix* b);

/// TVLQR along `ref`: Q = diag(q_diag), R = diag(r_diag) and P(tf) = terminal_weight
/// restricted to controlled_coordinates / controlled_inputs of ref.vehicle; at least
/// `substeps` RK4 steps per segment. Knots at the reference's sample times. Throws
/// std::invalid_argument when substeps < 1.
GainSchedule time_varying_lqr(const ReferenceTrajectory& ref, const Error& q_diag,
                              const Input& r_diag, const ErrorMatrix& terminal_weight,
                              int substeps = 4);

/// The hover CARE solution of a hover_lqr result as a 12x12 terminal weight (zero rows and
/// columns where not controlled).
ErrorMatrix riccati_matrix(const Vehicle& v, const LqrResult& lqr);

}  // namespace unthrottled::spatial
