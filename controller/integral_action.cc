#include "unthrottled/controller/integral_action.h"

#include <cmath>
#include <stdexcept>

#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {

IntegralAction integral_action_lqr(const Vehicle& v, const State& q_diag, const Input& r_diag,
                                   const Eigen::Vector2d& integral_weights) {
  if (!(integral_weights.array() >= 0.0).all())
    throw std::invalid_argument("integral_action_lqr: integral weights must be >= 0");
  StateMatrix a0;
  InputMatrix b0;
  hover_linearization(v, &a0, &b0);
  IntegralAction out;
  out.lqr = augmented_lqr(a0, b0, {state::kPx, state::kPz}, q_diag, integral_weights, r_diag);
  out.state_gains = out.lqr.K.leftCols<kStateDim>();
  out.integral_gains = out.lqr.K.rightCols<kIntegralDim>();
  return out;
}

GimbalCommand IntegralClosedLoop::command(double sin_phase, const Vector& x) const {
  Reference shifted = reference;
  shifted.u -= integral.integral_gains * x.tail<kIntegralDim>();
  return oscillatory_tvc_at_phase(law, integral.state_gains, sin_phase, x.head<kStateDim>(),
                                  shifted);
}

ControlSample IntegralClosedLoop::sample(double t, const Vector& x) const {
  const GimbalCommand c = command(oscillation_phase_sin(law, t), x);
  return {c.delta, c.delta_bar, c.thrust_increment, c.amplitude};
}

IntegratorGate integrator_gate(const OscillatoryLaw& law, const GimbalCommand& c) {
  return {std::abs(c.delta_bar) + c.amplitude <= law.vehicle.delta_max,
          !c.thrust_increment_saturated};
}

IntegralClosedLoop::Vector IntegralClosedLoop::derivative_at_phase(double sin_phase,
                                                                   const Vector& x) const {
  const GimbalCommand c = command(sin_phase, x);
  Vector dx;
  dx.head<kStateDim>() = full_dynamics<double>(State(x.head<kStateDim>()), c.delta, plant);
  const IntegratorGate gate = integrator_gate(law, c);
  dx[state::kIntegralPx] = gate.px ? reference.x[state::kPx] - x[state::kPx] : 0.0;
  dx[state::kIntegralPz] = gate.pz ? reference.x[state::kPz] - x[state::kPz] : 0.0;
  return dx;
}

IntegralClosedLoop::Vector IntegralClosedLoop::derivative(double t, const Vector& x) const {
  return derivative_at_phase(oscillation_phase_sin(law, t), x);
}

IntegralClosedLoop::Vector IntegralClosedLoop::rk4_step(double t, const Vector& x, double h,
                                                        const Vector& k1) const {
  const double s_mid = oscillation_phase_sin(law, t + 0.5 * h);
  const double s_end = oscillation_phase_sin(law, t + h);
  return rk4_combine(
      x, h, k1, [&](const Vector& y) { return derivative_at_phase(s_mid, y); },
      [&](const Vector& y) { return derivative_at_phase(s_end, y); });
}

IntegralClosedLoop::Matrix IntegralClosedLoop::jacobian(double t, const Vector& x) const {
  const double sin_phase = oscillation_phase_sin(law, t);
  const GimbalCommand c = command(sin_phase, x);
  StateMatrix a;
  State b;
  full_dynamics_jacobian(State(x.head<kStateDim>()), c.delta, plant, &a, &b);
  // d delta / d x from the law; d delta / d xi: the same with K_xi for K_x (e -> -xi).
  const State grad_x = oscillatory_tvc_gradient(law, integral.state_gains, t, c);
  Eigen::Matrix<double, kIntegralDim, 1> grad_xi = Eigen::Matrix<double, kIntegralDim, 1>::Zero();
  if (!c.delta_limited) {
    grad_xi = -integral.integral_gains.row(input::kDeltaBar).transpose();
    if (!c.thrust_increment_saturated) {
      const double dA = oscillation_amplitude_derivative(c.thrust_increment, law.vehicle.thrust,
                                                         law.thrust_factor_model);
      grad_xi -= (dA * sin_phase) * integral.integral_gains.row(input::kThrustIncrement).transpose();
    }
  }
  Matrix j = Matrix::Zero();
  j.topLeftCorner<kStateDim, kStateDim>() = a + b * grad_x.transpose();
  j.topRightCorner<kStateDim, kIntegralDim>() = b * grad_xi.transpose();
  const IntegratorGate gate = integrator_gate(law, c);
  if (gate.px) j(state::kIntegralPx, state::kPx) = -1.0;
  if (gate.pz) j(state::kIntegralPz, state::kPz) = -1.0;
  return j;
}

}  // namespace unthrottled
