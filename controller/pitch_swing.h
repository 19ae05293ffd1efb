// The thrust direction's swing under the oscillatory law in closed loop.
//
// The law commands delta = A sin(w t) + delta_bar. The oscillating torque swings the body,
// theta'' = (T l / J) delta (linearized at hover), in antiphase with delta; the thrust
// direction delta - theta swings the horizontal velocity, vx' = (T/m)(delta - theta); and the
// law's mean-angle feedback -K_theta theta - K_q q - K_vx vx - K_px px on those swings adds to
// the gimbal command, which reaches the body through the gimbal's response G(i w) (1 for an
// ideal gimbal). With complex amplitudes at e^{i w t} (gimbal D, command C):
//   Theta = -s D,  s = T l / (J w^2) (sim/thrust_factor.h),
//   V = (T/m)(1 + s) D / (i w),  P = V / (i w),
//   D = G (C - (K_theta + i w K_q) Theta - K_vx V - K_px P),
// so D = G C / (1 - G L) with L = s (K_theta + i w K_q) - (T/m)(1 + s)(K_vx + K_px/(i w))/(i w),
// and the thrust direction swings by (1 + s) |D|: its amplitude gain per commanded |C| is
//   g = (1 + s) |G| / |1 - G L|.
// The mean thrust is then T a(g A) (first harmonic; the dT row's feedback on the vertical
// swing at 2 w, the sensor delay and the sin nonlinearity are neglected). For the paper
// vehicle at 3 Hz g is near 1.1 with an ideal gimbal and near 1.9 behind its actuator, and
// flown hovers agree (tests/controller/pitch_swing_test.cc; docs/results.md); the paper's
// model is g = 1.
#pragma once

#include "unthrottled/sim/actuator.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

/// g of the closed loop: vehicle v (T, l, J), oscillation frequency nu_hz, the law's gains K
/// (columns theta and q of the delta_bar row used), and the gimbal's actuator (null: ideal).
double thrust_direction_gain(const Vehicle& v, double nu_hz, const GainMatrix& K,
                             const Actuator* actuator);

}  // namespace unthrottled
