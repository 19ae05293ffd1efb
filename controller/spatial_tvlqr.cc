#include "unthrottled/controller/spatial_tvlqr.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <unsupported/Eigen/AutoDiff>

#include "unthrottled/controller/riccati_sweep.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {

template <typename Scalar>
using ErrorT = Eigen::Matrix<Scalar, kErrorDim, 1>;
constexpr int kSeeds = kErrorDim + kInputDim;
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, kSeeds, 1>>;

double value_of(double x) { return x; }
double value_of(const AD& x) { return x.value(); }

// The swing by tilt vector s (angle th = |s|) through functions of th^2 alone, smooth at
// th = 0 (where th itself is not differentiable): cos(th/2), sin(th/2)/th and the left
// Jacobian's (1 - cos th)/th^2 = 2 (sin(th/2)/th)^2 and (th - sin th)/th^3.
template <typename S>
struct SwingTerms {
  S cos_half, sin_half_over_angle, a1, a2;
};

template <typename S>
SwingTerms<S> swing_terms(const S& th2) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  SwingTerms<S> f;
  if (value_of(th2) < 1e-2) {
    // Taylor series in y = th^2 / 4; the first omitted terms are below 3e-20 for th^2 < 1e-2.
    const S y = 0.25 * th2;
    f.cos_half = 1.0 - y * (1.0 / 2 - y * (1.0 / 24 - y * (1.0 / 720 - y / 40320)));
    f.sin_half_over_angle = 0.5 * (1.0 - y * (1.0 / 6 - y * (1.0 / 120 - y * (1.0 / 5040 - y / 362880))));
    f.a2 = 1.0 / 6 - th2 * (1.0 / 120 - th2 * (1.0 / 5040 - th2 * (1.0 / 362880 - th2 / 39916800)));
  } else {
    const S th = sqrt(th2);
    f.cos_half = cos(0.5 * th);
    f.sin_half_over_angle = sin(0.5 * th) / th;
    f.a2 = (th - sin(th)) / (th2 * th);
  }
  f.a1 = 2.0 * f.sin_half_over_angle * f.sin_half_over_angle;
  return f;
}

// The body state of reduced coordinates r is q = q_swing(s) (x) q_twist(psi), w = R^T Omega
// with Omega_z from w_z = b . Omega (b = R e_z); then p' = v, v' and w' from the averaged
// model, (R w)' = R w' (R' w = R (w x w) = 0), and s', psi' from Omega = J_l(s) (s', 0) +
// psi' b (J_l the left Jacobian of the swing's rotation vector).
template <typename S>
ErrorT<S> reduced_dynamics_t(const Vehicle& v, const ErrorT<S>& r, const InputT<S>& u) {
  using std::cos;
  using std::sin;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  const S sx = r[error::kTiltX], sy = r[error::kTiltY], psi = r[error::kRoll];
  const S th2 = sx * sx + sy * sy;
  const SwingTerms<S> f = swing_terms(th2);
  const S c_half = cos(0.5 * psi), s_half = sin(0.5 * psi);
  const S hx = f.sin_half_over_angle * sx, hy = f.sin_half_over_angle * sy;
  StateT<S> x;
  x.template segment<3>(state::kPx) = r.template segment<3>(error::kPx);
  x.template segment<3>(state::kVx) = r.template segment<3>(error::kVx);
  x[state::kQw] = f.cos_half * c_half;
  x[state::kQx] = hx * c_half + hy * s_half;
  x[state::kQy] = hy * c_half - hx * s_half;
  x[state::kQz] = f.cos_half * s_half;
  const S sinc = 2.0 * f.sin_half_over_angle * f.cos_half;  // sin(th) / th
  const Vec3 b(sinc * sy, -sinc * sx, f.cos_half * f.cos_half - f.sin_half_over_angle * f.sin_half_over_angle * th2);
  const Eigen::Matrix<S, 3, 3> rot = body_to_inertial(x);
  const S ox = r[error::kTiltRateX], oy = r[error::kTiltRateY];
  const Vec3 omega(ox, oy, (r[error::kRollRate] - b[0] * ox - b[1] * oy) / b[2]);
  x.template segment<3>(state::kWx) = rot.transpose() * omega;
  // The law's swing-frame deflection in body axes, d_b = R(-psi) d_s (controller/spatial_law.cc).
  const S c = cos(psi), s = sin(psi);
  InputT<S> ub = u;
  ub[input::kDeltaBar1] = c * u[input::kDeltaBar1] + s * u[input::kDeltaBar2];
  ub[input::kDeltaBar2] = -s * u[input::kDeltaBar1] + c * u[input::kDeltaBar2];
  const StateT<S> dx = averaged_dynamics<S>(x, ub, v);
  ErrorT<S> dr;
  dr.template segment<3>(error::kPx) = dx.template segment<3>(state::kPx);
  dr.template segment<3>(error::kVx) = dx.template segment<3>(state::kVx);
  const Vec3 domega = rot * Vec3(dx.template segment<3>(state::kWx));
  dr[error::kTiltRateX] = domega[0];
  dr[error::kTiltRateY] = domega[1];
  dr[error::kRollRate] = dx[state::kWz];
  const Vec3 c1(1.0 + f.a2 * (sx * sx - th2), f.a2 * sx * sy, -f.a1 * sy);  // J_l e_x
  const Vec3 c2(f.a2 * sx * sy, 1.0 + f.a2 * (sy * sy - th2), f.a1 * sx);   // J_l e_y
  const S det = c1.dot(c2.cross(b));
  dr[error::kTiltX] = omega.dot(c2.cross(b)) / det;
  dr[error::kTiltY] = c1.dot(omega.cross(b)) / det;
  dr[error::kRoll] = c1.dot(c2.cross(omega)) / det;
  return dr;
}

// The sweep on the N controlled coordinates and M controlled inputs.
template <int N, int M>
GainSchedule controlled_sweep(const ReferenceTrajectory& ref, const Error& q_diag,
                              const Input& r_diag, const ErrorMatrix& terminal_weight,
                              int substeps) {
  using Square = Eigen::Matrix<double, N, N>;
  using Inputs = Eigen::Matrix<double, N, M>;
  const std::vector<int> rows = controlled_coordinates(ref.vehicle), cols = controlled_inputs(ref.vehicle);
  auto restricted = [&](const Reference& at, double t, Square* A, Inputs* B) {
    ErrorMatrix a;
    ErrorInputMatrix b;
    reduced_linearization(ref.vehicle_at(t), at.r, at.u, &a, &b);
    *A = a(rows, rows);
    *B = b(rows, cols);
  };
  auto along = [&](double t, Square* A, Inputs* B) { restricted(reference_at(ref, t), t, A, B); };
  auto at_knot = [&](std::size_t k, Square* A, Inputs* B) {
    restricted(sample_reference(ref, k), ref.t[k], A, B);
  };
  const Eigen::Matrix<double, N, 1> q = q_diag(rows);
  const Eigen::Matrix<double, M, 1> r_inv = r_diag(cols).cwiseInverse();
  const Square Q = q.asDiagonal();
  const Eigen::Matrix<double, M, M> R_inv = r_inv.asDiagonal();
  const Square terminal = terminal_weight(rows, rows);
  const std::vector<Square> P = riccati_sweep<N, M>(ref.t, along, at_knot, Q, R_inv, terminal, substeps);
  GainSchedule s;
  s.t = ref.t;
  s.K.assign(ref.t.size(), GainMatrix::Zero());
  s.P.assign(ref.t.size(), ErrorMatrix::Zero());
  for (std::size_t k = 0; k < ref.t.size(); ++k) {
    Square A;
    Inputs B;
    at_knot(k, &A, &B);
    const Eigen::Matrix<double, M, N> K = R_inv * B.transpose() * P[k];
    s.K[k](cols, rows) = K;
    s.P[k](rows, rows) = P[k];
  }
  return s;
}

}  // namespace

GainSchedule constant_gain_schedule(const GainMatrix& K) { return constant_schedule<GainSchedule>(K); }

Error reduced_dynamics(const Vehicle& v, const Error& r, const Input& u) {
  return reduced_dynamics_t<double>(v, r, u);
}

void reduced_linearization(const Vehicle& v, const Error& r, const Input& u, ErrorMatrix* a,
                           ErrorInputMatrix* b) {
  ErrorT<AD> rs;
  InputT<AD> us;
  for (int i = 0; i < kErrorDim; ++i) rs[i] = AD(r[i], kSeeds, i);
  for (int i = 0; i < kInputDim; ++i) us[i] = AD(u[i], kSeeds, kErrorDim + i);
  const ErrorT<AD> f = reduced_dynamics_t<AD>(v, rs, us);
  for (int i = 0; i < kErrorDim; ++i) {
    a->row(i) = f[i].derivatives().head<kErrorDim>().transpose();
    b->row(i) = f[i].derivatives().tail<kInputDim>().transpose();
  }
}

GainSchedule time_varying_lqr(const ReferenceTrajectory& ref, const Error& q_diag,
                              const Input& r_diag, const ErrorMatrix& terminal_weight,
                              int substeps) {
  if (substeps < 1) throw std::invalid_argument("time_varying_lqr: substeps must be >= 1");
  if (ref.vehicle.roll_actuator)
    return controlled_sweep<kErrorDim, kInputDim>(ref, q_diag, r_diag, terminal_weight, substeps);
  return controlled_sweep<kErrorDim - 2, kInputDim - 1>(ref, q_diag, r_diag, terminal_weight, substeps);
}

ErrorMatrix riccati_matrix(const Vehicle& v, const LqrResult& lqr) {
  const std::vector<int> rows = controlled_coordinates(v);
  if (lqr.P.rows() != static_cast<Eigen::Index>(rows.size()))
    throw std::invalid_argument("spatial riccati_matrix: P does not match the controlled coordinates");
  ErrorMatrix p = ErrorMatrix::Zero();
  p(rows, rows) = lqr.P;
  return p;
}

}  // namespace unthrottled::spatial
