// Integral action for the spatial law against the static offsets a constant bias leaves
// (wind, misalignment, the full model's hover offset): integrator states
// xi = integral of (p_sp - p) on px, py, pz (inertial frame), gains from LQR on the hover
// linearization in the law's reduced error coordinates (controller/spatial_lqr.h, roll
// left out without a roll actuator) augmented with them (augmented_lqr, controller/lqr.h),
//   u - u_ref = K_x e - K_xi xi,   Q = diag(Q_e, q_xi_px, q_xi_py, q_xi_pz),
// the planar integral action's design (controller/integral_action.h) in 3-D. The law is the
// spatial law with the state gains K_x and the feed-forward shifted by -K_xi xi.
// Anti-windup by conditional integration: xi_px, xi_py stop while the oscillation about the
// mean angles leaves the gimbal limit (oscillation_fits), xi_pz while dT_cmd saturates.
// Started in the x-z plane this is the planar integral action (test
// SpatialIntegralAction.PlanarEmbedding*).
#pragma once

#include <Eigen/Core>

#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/spatial_closed_loop.h"
#include "unthrottled/controller/spatial_law.h"

namespace unthrottled::spatial {

inline constexpr int kIntegralDim = 3;  ///< integrated position errors: px, py, pz

using IntegralGainMatrix = Eigen::Matrix<double, kInputDim, kIntegralDim>;
using Integrals = Eigen::Matrix<double, kIntegralDim, 1>;  ///< [xi_px, xi_py, xi_pz], m s

/// The augmented design: state gains (replacing the hover LQR's) and integral gains.
struct IntegralAction {
  GainMatrix state_gains = GainMatrix::Zero();                     ///< K_x, 4x12
  IntegralGainMatrix integral_gains = IntegralGainMatrix::Zero();  ///< K_xi, 4x3
  LqrResult lqr;  ///< the CARE of the controlled coordinates and the three integrators
};

/// LQR on the augmented hover linearization with Q = diag(q_diag, integral_weights) (the
/// controlled coordinates of q_diag, then xi_px, xi_py, xi_pz), R = diag(r_diag). Throws
/// std::invalid_argument for negative weights, std::runtime_error if not stabilizable.
IntegralAction integral_action_lqr(const Vehicle& v, const Error& q_diag, const Input& r_diag,
                                   const Integrals& integral_weights);

/// Conditional integration: which integrators run under a command.
struct IntegratorGate {
  bool horizontal = true;  ///< xi_px, xi_py: the oscillation fits the gimbal limit
  bool vertical = true;    ///< xi_pz: dT_cmd not saturated
};
IntegratorGate integrator_gate(const Law& law, const Command& c);
IntegratorGate integrator_gate(const Law& law, const AveragedCommand& a);

/// xi' = p_sp - p where the gate lets it run, else 0.
Integrals integrator_rate(const IntegratorGate& gate, const Reference& ref, const State& body);

/// The reference with its feed-forward shifted by -K_xi xi.
Reference shifted_reference(const Reference& ref, const IntegralAction& integral, const Integrals& xi);

/// A closed loop of spatial_closed_loop.h (FullClosedLoop or ActuatorClosedLoop) with the
/// three integrators appended to its state, [x (Base::kDim), xi]; `law.gains` is not used
/// (the design's state gains are).
template <class Base>
struct IntegralClosedLoop : Base, SharedPhaseSteps<IntegralClosedLoop<Base>> {
  static constexpr int kBodyDim = Base::kDim;
  static constexpr int kDim = kBodyDim + kIntegralDim;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;
  using SharedPhaseSteps<IntegralClosedLoop>::rk4_step;

  IntegralAction integral;

  /// The law's command at phase `phase` (state gains, feed-forward shifted by -K_xi xi).
  Command command_at_phase(double t, const Phase& phase, const Vector& x) const {
    return oscillatory_tvc_at_phase(this->law, integral.state_gains, phase, x.template head<kStateDim>(),
                                    shifted_reference(this->reference, integral, x.template tail<kIntegralDim>()),
                                    law_thrust_at(this->law, t));
  }
  Vector derivative_at_phase(double t, const Phase& phase, const Vector& x) const {
    const Command c = command_at_phase(t, phase, x);
    Vector dx;
    dx.template head<kBodyDim>() = Base::derivative_under(t, c, x.template head<kBodyDim>());
    dx.template tail<kIntegralDim>() =
        integrator_rate(integrator_gate(this->law, c), this->reference, x.template head<kStateDim>());
    return dx;
  }
  Vector derivative(double t, const Vector& x) const {
    return derivative_at_phase(t, oscillation_phase(this->law, t), x);
  }
  ControlSample sample(double t, const Vector& x) const {
    return Base::sample_under(command_at_phase(t, oscillation_phase(this->law, t), x),
                              x.template head<kBodyDim>());
  }
};

/// The averaged model under the averaged law with integral action; state [x (13), xi].
struct AveragedIntegralClosedLoop : AveragedClosedLoop {
  static constexpr int kBodyDim = kStateDim;
  static constexpr int kDim = kStateDim + kIntegralDim;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;

  IntegralAction integral;

  AveragedCommand command(double t, const Vector& x) const;
  Vector derivative(double t, const Vector& x) const;
  ControlSample sample(double t, const Vector& x) const;
};

}  // namespace unthrottled::spatial
