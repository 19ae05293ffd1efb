#include "unthrottled/controller/spatial_integral_action.h"

#include <algorithm>
#include <vector>

#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {

IntegralAction integral_action_lqr(const Vehicle& v, const Error& q_diag, const Input& r_diag,
                                   const Integrals& integral_weights) {
  ErrorMatrix a;
  ErrorInputMatrix b;
  hover_linearization(v, &a, &b);
  const std::vector<int> rows = controlled_coordinates(v), cols = controlled_inputs(v);
  std::vector<int> integrated;  // px, py, pz among the controlled coordinates
  for (int i = 0; i < kIntegralDim; ++i)
    integrated.push_back(static_cast<int>(std::find(rows.begin(), rows.end(), error::kPx + i) - rows.begin()));
  IntegralAction out;
  out.lqr = augmented_lqr(a(rows, rows), b(rows, cols), integrated, q_diag(rows), integral_weights,
                          r_diag(cols));
  const int n = static_cast<int>(rows.size());
  for (size_t i = 0; i < cols.size(); ++i) {
    for (int j = 0; j < n; ++j) out.state_gains(cols[i], rows[j]) = out.lqr.K(i, j);
    for (int k = 0; k < kIntegralDim; ++k) out.integral_gains(cols[i], k) = out.lqr.K(i, n + k);
  }
  return out;
}

IntegratorGate integrator_gate(const Law& law, const Command& c) {
  return {!c.mean_clipped && oscillation_fits(law, c.delta_bar, c.amplitude),
          !c.thrust_increment_saturated};
}

IntegratorGate integrator_gate(const Law& law, const AveragedCommand& a) {
  return {!a.mean_clipped && oscillation_fits(law, a.mean, a.amplitude),
          !a.thrust_increment_saturated};
}

Integrals integrator_rate(const IntegratorGate& gate, const Reference& ref, const State& body) {
  const Eigen::Vector3d e = ref.r.segment<3>(error::kPx) - body.segment<3>(state::kPx);
  return Integrals(gate.horizontal ? e[0] : 0.0, gate.horizontal ? e[1] : 0.0, gate.vertical ? e[2] : 0.0);
}

Reference shifted_reference(const Reference& ref, const IntegralAction& integral, const Integrals& xi) {
  Reference shifted = ref;
  shifted.u -= integral.integral_gains * xi;
  return shifted;
}

AveragedCommand AveragedIntegralClosedLoop::command(double t, const Vector& x) const {
  return averaged_law(law, integral.state_gains, t, x.head<kStateDim>(),
                      shifted_reference(reference, integral, x.tail<kIntegralDim>()));
}

AveragedIntegralClosedLoop::Vector AveragedIntegralClosedLoop::derivative(double t,
                                                                          const Vector& x) const {
  const AveragedCommand a = command(t, x);
  Vector dx;
  dx.head<kStateDim>() = derivative_under(t, a.u, x.head<kStateDim>());
  dx.tail<kIntegralDim>() = integrator_rate(integrator_gate(law, a), reference, x.head<kStateDim>());
  return dx;
}

ControlSample AveragedIntegralClosedLoop::sample(double t, const Vector& x) const {
  return sample_under(t, command(t, x).u);
}

}  // namespace unthrottled::spatial
