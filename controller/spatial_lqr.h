// The spatial lander's hover LQR: the averaged model at hover linearized in the law's error
// coordinates (sim/attitude.h), r' = A r + B u, and the CARE (controller/lqr.h) on it. At
// hover the linearization splits into the planar model's x-z block, its mirror in y-z, and
// the roll pair, which only a roll actuator controls: with roll free the CARE is solved
// without roll, roll rate and the roll torque (their gains 0; roll is neutral).
#pragma once

#include "unthrottled/controller/lqr.h"
#include "unthrottled/sim/gimbal_oscillation.h"
#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/spatial_vehicle.h"

namespace unthrottled::spatial {

/// A = d r'/d r, B = d r'/d u at hover (r = 0, u = hover_input).
void hover_linearization(const Vehicle& v, ErrorMatrix* a, ErrorInputMatrix* b);

/// The coordinates and inputs the LQR acts on: all 12 / 4 with a roll actuator, else the
/// 10 / 3 without roll.
std::vector<int> controlled_coordinates(const Vehicle& v);
std::vector<int> controlled_inputs(const Vehicle& v);

/// CARE on hover_linearization restricted to the controlled coordinates, Q = diag(q_diag),
/// R = diag(r_diag); K and P are of the restriction.
LqrResult hover_lqr(const Vehicle& v, const Error& q_diag, const Input& r_diag);

/// The law's 4x12 gains of a hover_lqr result (zero rows and columns where not controlled).
GainMatrix gain_matrix(const Vehicle& v, const LqrResult& lqr);

/// Planar gains (2x6) in the spatial layout: the x-z block as the planar law's
/// (theta = -s_y, q = -Omega_y), the y-z block its mirror (delta_bar_1 pushes -y), no roll.
GainMatrix gains_from_planar(const unthrottled::GainMatrix& planar);

/// The planar law's gains (2x6) of the plane a single-axis oscillation swings the body in:
/// the x-z block (delta_bar_2, the inner axis; the inverse of gains_from_planar) or the
/// y-z block read as a planar one (delta_bar_1, the outer axis: py as -px, tilt_x as
/// -theta). The conical oscillation swings both: logic_error.
unthrottled::GainMatrix planar_gains(const GainMatrix& k, Oscillation oscillation);

/// The state of reduced coordinates r (the inverse of reduced_coordinates for tilts below
/// 90 deg).
State state_of(const Error& r);

}  // namespace unthrottled::spatial
