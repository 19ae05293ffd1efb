#include "unthrottled/controller/pitch_swing.h"

#include <complex>
#include <numbers>

#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {

double thrust_direction_gain(const Vehicle& v, double nu_hz, const GainMatrix& K,
                             const Actuator* actuator) {
  using Complex = std::complex<double>;
  const double w = 2.0 * std::numbers::pi * nu_hz;
  const double s = pitch_swing_ratio(v.thrust, v.lever_arm, v.inertia, nu_hz);
  Complex gimbal = 1.0;
  if (actuator) {
    // G(i w) = wn^2 / (wn^2 - w^2 + 2 i zeta wn w), the response of actuator_acceleration.
    const double wn = actuator->natural_frequency;
    gimbal = wn * wn / Complex(wn * wn - w * w, 2.0 * actuator->damping * wn * w);
  }
  const Complex iw(0.0, w);
  const GainMatrix::ConstRowXpr k = K.row(input::kDeltaBar);
  // Loop gain per gimbal amplitude D: the pitch swing Theta = -s D read through K_theta,
  // K_q, the horizontal swing V = (T/m)(1 + s) D / (i w), P = V / (i w) through K_vx, K_px.
  const Complex pitch = s * (k[state::kTheta] + iw * k[state::kQ]);
  const Complex horizontal = (v.thrust / v.mass) * (1.0 + s) *
                             (k[state::kVx] + k[state::kPx] / iw) / iw;
  return (1.0 + s) * std::abs(gimbal) / std::abs(1.0 - gimbal * (pitch - horizontal));
}

}  // namespace unthrottled
