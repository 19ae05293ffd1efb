#include "unthrottled/controller/lqr.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "unthrottled/sim/dynamics.h"

namespace unthrottled {
namespace {

double care_residual_norm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                          const Eigen::MatrixXd& Q, const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd lyap = A.transpose() * P + P * A;
  const Eigen::MatrixXd res = lyap - P * G * P + Q;
  const double scale = std::max({Q.norm(), lyap.norm(), 1e-300});
  return res.norm() / scale;
}

// Solves the Lyapunov equation Ac^T X + X Ac + W = 0 through its Kronecker form.
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& W) {
  const Eigen::Index n = Ac.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd kron(n * n, n * n);
  // vec(Ac^T X + X Ac) = (I (x) Ac^T + Ac^T (x) I) vec(X)
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      kron.block(i * n, j * n, n, n) = I(i, j) * Ac.transpose() + Ac(j, i) * I;
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(W.data(), n * n);
  const Eigen::VectorXd x = kron.fullPivLu().solve(-w);
  Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
  return 0.5 * (X + X.transpose());
}

}  // namespace

LqrResult linear_quadratic_regulator(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m ||
      R.cols() != m)
    throw std::invalid_argument("linear_quadratic_regulator: matrix sizes do not match");
  const Eigen::LLT<Eigen::MatrixXd> r_llt(R);
  if (r_llt.info() != Eigen::Success)
    throw std::invalid_argument("linear_quadratic_regulator: R is not positive definite");
  const Eigen::MatrixXd G = B * r_llt.solve(B.transpose());

  // Hamiltonian H = [A, -G; -Q, -A^T]; its stable eigenvectors [X1; X2] give P = X2 X1^-1.
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << A, -G, -Q, -A.transpose();
  Eigen::ComplexEigenSolver<Eigen::MatrixXd> eig(H);
  std::vector<Eigen::Index> stable;
  for (Eigen::Index i = 0; i < 2 * n; ++i)
    if (eig.eigenvalues()[i].real() < 0.0) stable.push_back(i);
  if (static_cast<Eigen::Index>(stable.size()) != n)
    throw std::runtime_error(
        "linear_quadratic_regulator: Hamiltonian has eigenvalues on the imaginary axis "
        "((A, B) not stabilizable or (A, Q) not detectable)");
  Eigen::MatrixXcd X(2 * n, n);
  for (Eigen::Index k = 0; k < n; ++k) X.col(k) = eig.eigenvectors().col(stable[k]);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> x1(X.topRows(n));
  // X1 singular (in relative terms: its reciprocal condition number, independent of the
  // dimension, unlike the determinant) means no stabilizing P.
  if (!(x1.rcond() > 1e-12))
    throw std::runtime_error(
        "linear_quadratic_regulator: no stabilizing solution ((A, B) not stabilizable)");
  const Eigen::MatrixXcd Pc = X.bottomRows(n) * x1.inverse();
  Eigen::MatrixXd P = 0.5 * (Pc.real() + Pc.real().transpose());

  // Newton-Kleinman refinement: (A - G P)^T P+ + P+ (A - G P) + Q + P G P = 0.
  double residual = care_residual_norm(A, G, Q, P);
  for (int it = 0; it < 20 && residual > 1e-15; ++it) {
    const Eigen::MatrixXd Ac = A - G * P;
    const Eigen::MatrixXd next = solve_lyapunov(Ac, Q + P * G * P);
    const double next_residual = care_residual_norm(A, G, Q, next);
    if (!(next_residual < residual)) break;
    P = next;
    residual = next_residual;
  }

  LqrResult result;
  result.P = P;
  result.K = r_llt.solve(B.transpose() * P);
  result.care_residual = residual;
  Eigen::EigenSolver<Eigen::MatrixXd> cl(A - B * result.K);
  std::vector<std::complex<double>> ev(cl.eigenvalues().data(),
                                       cl.eigenvalues().data() + n);
  std::sort(ev.begin(), ev.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  result.closed_loop_eigenvalues = Eigen::Map<Eigen::VectorXcd>(ev.data(), n);
  if (!(ev.front().real() < 0.0))
    throw std::runtime_error(
        "linear_quadratic_regulator: closed loop not stable ((A, B) not stabilizable)");
  return result;
}

void hover_linearization(const Vehicle& v, StateMatrix* a, InputMatrix* b) {
  averaged_dynamics_jacobian(State::Zero(), hover_input(v), v, a, b);
}

LqrResult hover_lqr(const Vehicle& v, const State& q_diag, const Input& r_diag) {
  StateMatrix a;
  InputMatrix b;
  hover_linearization(v, &a, &b);
  return linear_quadratic_regulator(a, b, q_diag.asDiagonal().toDenseMatrix(),
                                    r_diag.asDiagonal().toDenseMatrix());
}

LqrResult augmented_lqr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const std::vector<int>& integrated, const Eigen::VectorXd& q_diag,
                        const Eigen::VectorXd& integral_weights, const Eigen::VectorXd& r_diag) {
  const Eigen::Index n = a.rows(), m = b.cols(), ni = static_cast<Eigen::Index>(integrated.size());
  if (a.cols() != n || b.rows() != n || q_diag.size() != n || r_diag.size() != m ||
      integral_weights.size() != ni)
    throw std::invalid_argument("augmented_lqr: mismatched sizes");
  if (!(integral_weights.array() >= 0.0).all())
    throw std::invalid_argument("augmented_lqr: integral weights must be >= 0");
  Eigen::MatrixXd aa = Eigen::MatrixXd::Zero(n + ni, n + ni);
  Eigen::MatrixXd bb = Eigen::MatrixXd::Zero(n + ni, m);
  aa.topLeftCorner(n, n) = a;
  for (Eigen::Index i = 0; i < ni; ++i) {
    if (integrated[i] < 0 || integrated[i] >= n)
      throw std::invalid_argument("augmented_lqr: an integrated component is out of range");
    aa(n + i, integrated[i]) = -1.0;
  }
  bb.topRows(n) = b;
  Eigen::VectorXd q(n + ni);
  q << q_diag, integral_weights;
  return linear_quadratic_regulator(aa, bb, q.asDiagonal().toDenseMatrix(),
                                    r_diag.asDiagonal().toDenseMatrix());
}

GainMatrix gain_matrix(const LqrResult& lqr) {
  if (lqr.K.rows() != kInputDim || lqr.K.cols() != kStateDim)
    throw std::invalid_argument("gain_matrix: K is not 2x6");
  return lqr.K;
}

double damping_ratio(std::complex<double> eigenvalue) {
  const double wn = std::abs(eigenvalue);
  return wn > 0.0 ? -eigenvalue.real() / wn : 1.0;
}

double natural_frequency(std::complex<double> eigenvalue) { return std::abs(eigenvalue); }

}  // namespace unthrottled
