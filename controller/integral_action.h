// Integral action for the oscillatory-TVC law against the static hover offset:
// integrator states xi = integral of (p_sp - p) for px and pz, gains from LQR on the
// hover linearization of the averaged model augmented with them (8 states),
//   s = [x - x_sp, xi],  s' = [A0 0; -C 0] s + [B0; 0] (u - u_eq),  C = rows px, pz,
//   u - u_eq = -K s = K_x e - K_xi xi,   e = x_sp - x,
// with Q = diag(Q_x, q_xi_px, q_xi_pz) and R. The law is eqs. 43-46 with the feed-forward
// shifted by -K_xi xi. Anti-windup by conditional integration: xi_pz stops while dT_cmd is
// saturated and xi_px while |delta_sf| + A exceeds delta_max.
#pragma once

#include <Eigen/Core>

#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

inline constexpr int kIntegralDim = 2;        ///< integrated errors: px, pz
inline constexpr int kAugmentedDim = kStateDim + kIntegralDim;
namespace state {
inline constexpr int kIntegralPx = 6;  ///< index of xi_px in the augmented state
inline constexpr int kIntegralPz = 7;
}  // namespace state

using IntegralGainMatrix = Eigen::Matrix<double, kInputDim, kIntegralDim>;

/// The augmented design: state gains (replacing the hover LQR's) and integral gains.
struct IntegralAction {
  GainMatrix state_gains = GainMatrix::Zero();          ///< K_x, 2x6
  IntegralGainMatrix integral_gains = IntegralGainMatrix::Zero();  ///< K_xi, 2x2
  LqrResult lqr;  ///< the 8-state CARE solution (closed-loop eigenvalues of the augmented model)
};

/// LQR on the augmented hover linearization (eqs. 49-50 plus the two integrators) with
/// Q = diag(q_diag, integral_weights), R = diag(r_diag). Throws std::invalid_argument for
/// negative weights; std::runtime_error if not stabilizable (all integral weights 0 is fine).
IntegralAction integral_action_lqr(const Vehicle& v, const State& q_diag, const Input& r_diag,
                                   const Eigen::Vector2d& integral_weights);

/// Conditional integration under command c: xi_px runs while |delta_sf| + A <= delta_max,
/// xi_pz while dT_cmd is not saturated.
struct IntegratorGate {
  bool px = true;
  bool pz = true;
};
IntegratorGate integrator_gate(const OscillatoryLaw& law, const GimbalCommand& c);

/// Full dynamics (eq. 12) under the law with integral action; state [x (6), xi_px, xi_pz].
/// `law.gains` is not used (the design's state gains are).
struct IntegralClosedLoop {
  static constexpr int kDim = kAugmentedDim;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;

  Vehicle plant;
  OscillatoryLaw law;
  Reference reference;
  IntegralAction integral;

  Vector derivative(double t, const Vector& x) const;
  Matrix jacobian(double t, const Vector& x) const;
  Vector derivative_at_phase(double sin_phase, const Vector& x) const;
  Vector rk4_step(double t, const Vector& x, double h, const Vector& k1) const;
  /// The law's command at (sin(w t), x) (feed-forward shifted by the integral term).
  GimbalCommand command(double sin_phase, const Vector& x) const;
  ControlSample sample(double t, const Vector& x) const;
};

}  // namespace unthrottled
