// Linear-quadratic regulator synthesis: the continuous algebraic Riccati equation (CARE)
//   A^T P + P A - P B R^-1 B^T P + Q = 0,   K = R^-1 B^T P   (paper eqs. 51-52)
// and the hover linearization of the averaged model it is applied to (eqs. 49-50).
#pragma once

#include <Eigen/Core>

#include <vector>

#include "unthrottled/sim/state.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

struct LqrResult {
  Eigen::MatrixXd K;  ///< m x n gain, u = -K x
  Eigen::MatrixXd P;  ///< n x n stabilizing CARE solution (symmetric, >= 0)
  Eigen::VectorXcd closed_loop_eigenvalues;  ///< eig(A - B K), sorted by real part, descending
  double care_residual = 0.0;  ///< ||CARE(P)||_F / max(||Q||_F, ||A^T P + P A||_F)
};

/// Solves the CARE for (A, B, Q, R) with A n x n, B n x m, Q n x n symmetric >= 0,
/// R m x m symmetric > 0. The stable invariant subspace of the Hamiltonian gives P,
/// refined by Newton-Kleinman iterations until the relative residual stops improving.
/// Throws std::invalid_argument on mismatched sizes and std::runtime_error when (A, B) is
/// not stabilizable (the Hamiltonian has eigenvalues on the imaginary axis).
LqrResult linear_quadratic_regulator(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// LQR with integral action: (A, B) augmented with integrators xi' = -x[i] of the state
/// components `integrated` (the error e = x_sp - x integrated, x = x - x_sp), i.e.
///   s = [x, xi],  s' = [A 0; -C 0] s + [B; 0] u,  C the rows `integrated` of I,
/// with Q = diag(q_diag, integral_weights) and R = diag(r_diag); K = [K_x, K_xi]. Shared by
/// the planar and the spatial integral action. Throws std::invalid_argument for negative
/// integral weights or mismatched sizes; std::runtime_error if not stabilizable.
LqrResult augmented_lqr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const std::vector<int>& integrated, const Eigen::VectorXd& q_diag,
                        const Eigen::VectorXd& integral_weights, const Eigen::VectorXd& r_diag);

/// Linearization of the averaged dynamics at hover x = 0, u = [0, m g - T] (eq. 50).
void hover_linearization(const Vehicle& v, StateMatrix* a, InputMatrix* b);

/// The paper's hover LQR (eqs. 51-53): CARE on hover_linearization with Q = diag(q_diag),
/// R = diag(r_diag); u = [delta_bar, dT] rows of K.
LqrResult hover_lqr(const Vehicle& v, const State& q_diag, const Input& r_diag);

/// K of an LqrResult as the fixed-size 2x6 gain of the oscillatory law.
GainMatrix gain_matrix(const LqrResult& lqr);

/// Damping ratio and natural frequency (rad/s) of a continuous-time eigenvalue.
double damping_ratio(std::complex<double> eigenvalue);
double natural_frequency(std::complex<double> eigenvalue);

}  // namespace unthrottled
