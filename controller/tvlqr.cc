#include "unthrottled/controller/tvlqr.h"

#include <Eigen/Dense>
#include <stdexcept>

#include "unthrottled/controller/riccati_sweep.h"
#include "unthrottled/sim/dynamics.h"

namespace unthrottled {

GainSchedule constant_gain_schedule(const GainMatrix& K) { return constant_schedule<GainSchedule>(K); }

GainSchedule time_varying_lqr(const ReferenceTrajectory& ref, const State& q_diag,
                              const Input& r_diag, const StateMatrix& terminal_weight,
                              int substeps) {
  if (substeps < 1) throw std::invalid_argument("time_varying_lqr: substeps must be >= 1");
  const StateMatrix Q = q_diag.asDiagonal();
  const Eigen::Matrix2d R_inv = r_diag.cwiseInverse().asDiagonal();
  auto along = [&](double t, StateMatrix* A, InputMatrix* B) {
    const Reference r = reference_at(ref, t);
    averaged_dynamics_jacobian(r.x, r.u, ref.vehicle_at(t), A, B);
  };
  auto at_knot = [&](std::size_t k, StateMatrix* A, InputMatrix* B) {
    averaged_dynamics_jacobian(ref.x[k], ref.u[k], ref.vehicle_at(ref.t[k]), A, B);
  };
  GainSchedule s;
  s.t = ref.t;
  s.P = riccati_sweep<kStateDim, kInputDim>(ref.t, along, at_knot, Q, R_inv, terminal_weight, substeps);
  s.K.resize(ref.t.size());
  for (std::size_t k = 0; k < ref.t.size(); ++k) {
    StateMatrix A;
    InputMatrix B;
    at_knot(k, &A, &B);
    s.K[k] = GainMatrix(R_inv * B.transpose() * s.P[k]);
  }
  return s;
}

}  // namespace unthrottled
