// LQR: the CARE solver against closed forms and against a second method (the Riccati
// differential equation integrated to its steady state), the CARE residual evaluated here,
// and the paper's gains (eq. 53) and eigenvalues (Table 2), including the documented
// vertical-pair difference.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "unthrottled/controller/lqr.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/vehicle.h"
#include "test_support.h"

namespace unthrottled {
namespace {

const State kPaperQ = (State() << 1, 1, 1, 100, 1, 0.1).finished();
const Input kPaperR(10, 1);

// Fixed-size matrices of the paper model for the checks evaluated here (no dynamic-size
// matrix products to instantiate in this file).
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix62 = Eigen::Matrix<double, 6, 2>;

TEST(Lqr, DoubleIntegratorClosedForm) {
  // x'' = u, Q = I, R = 1: K = [1, sqrt(3)] (as in Drake's TestLqr.DoubleIntegrator).
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const LqrResult r = linear_quadratic_regulator(A, B, Eigen::MatrixXd::Identity(2, 2),
                                                 Eigen::MatrixXd::Identity(1, 1));
  EXPECT_NEAR(r.K(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(r.K(0, 1), std::sqrt(3.0), 1e-12);
  EXPECT_LT(r.care_residual, 1e-12);
}

TEST(Lqr, RejectsAnUnstabilizablePair) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, 0;  // the unstable mode at +1 is not reached by B
  B << 0, 1;
  EXPECT_THROW(linear_quadratic_regulator(A, B, Eigen::MatrixXd::Identity(2, 2),
                                          Eigen::MatrixXd::Identity(1, 1)),
               std::runtime_error);
}

TEST(Lqr, PaperGainsMatchEquation53) {
  const LqrResult r = hover_lqr(paper_vehicle(), kPaperQ, kPaperR);
  EXPECT_LT(r.care_residual, 1e-9);
  // Printed to two decimals (or two significant digits for 1.3): within half a unit.
  const double k_delta[] = {-0.32, 0, -0.43, 0, 1.3, 0.21};
  const double tol_delta[] = {0.005, 0.005, 0.005, 0.005, 0.05, 0.005};
  for (int i = 0; i < kStateDim; ++i)
    EXPECT_NEAR(r.K(input::kDeltaBar, i), k_delta[i], tol_delta[i]) << "K_delta[" << i << "]";
  // The vertical block is a double integrator pz'' = dT/m decoupled from the rest, whose
  // closed form is K = [sqrt(q_pz/r), sqrt(q_vz/r + 2 m sqrt(q_pz/r))] = [1, sqrt(106)].
  EXPECT_NEAR(r.K(input::kThrustIncrement, state::kPz), 1.0, 1e-10);
  EXPECT_NEAR(r.K(input::kThrustIncrement, state::kVz), std::sqrt(106.0), 1e-10);
  for (int i : {state::kPx, state::kVx, state::kTheta, state::kQ}) {
    EXPECT_NEAR(r.K(input::kThrustIncrement, i), 0.0, 1e-10);
  }
  EXPECT_NEAR(r.K(input::kDeltaBar, state::kPz), 0.0, 1e-10);
  EXPECT_NEAR(r.K(input::kDeltaBar, state::kVz), 0.0, 1e-10);
}

bool has_eigenvalue(const Eigen::VectorXcd& ev, std::complex<double> target, double tol) {
  for (const auto& e : ev)
    if (std::abs(e - target) <= tol) return true;
  return false;
}

TEST(Lqr, EigenvaluesMatchTable2ForTheLateralModes) {
  const LqrResult r = hover_lqr(paper_vehicle(), kPaperQ, kPaperR);
  const auto& ev = r.closed_loop_eigenvalues;
  ASSERT_EQ(ev.size(), 6);
  for (const auto& e : ev) EXPECT_LT(e.real(), 0.0);
  // Table 2, printed to three significant digits: tolerance half a unit of the last digit.
  EXPECT_TRUE(has_eigenvalue(ev, {-1.00, 0.0}, 0.005 + 0.005));
  EXPECT_TRUE(has_eigenvalue(ev, {-4.55, 3.35}, 0.005 * std::sqrt(2.0) + 1e-9));
  EXPECT_TRUE(has_eigenvalue(ev, {-4.55, -3.35}, 0.005 * std::sqrt(2.0) + 1e-9));
  EXPECT_TRUE(has_eigenvalue(ev, {-12.3, 0.0}, 0.05));
  for (const auto& e : ev)
    if (std::abs(e.imag()) > 0) {
      EXPECT_NEAR(damping_ratio(e), 0.81, 0.005);
    }
}

// The hover linearization by central differences of the averaged dynamics (independent of
// the analytic Jacobian hover_lqr uses).
void hover_linearization_by_differences(const Vehicle& v, Matrix6* a, Matrix62* b) {
  const Input u0 = hover_input(v);
  *a = testing::numerical_jacobian(
      [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return averaged_dynamics<double>(State(x), u0, v); },
      State::Zero());
  *b = testing::numerical_jacobian(
      [&](const Eigen::VectorXd& u) -> Eigen::VectorXd {
        return averaged_dynamics<double>(State::Zero(), Input(u), v);
      },
      u0);
}

// The CARE residual A^T P + P A - P B R^-1 B^T P + Q relative to ||Q||, evaluated here.
double care_residual(const Matrix6& A, const Matrix62& B, const Matrix6& Q,
                     const Eigen::Matrix2d& R, const Matrix6& P) {
  const Matrix6 res =
      A.transpose() * P + P * A - P * B * R.inverse() * B.transpose() * P + Q;
  return res.norm() / Q.norm();
}

// Second method: P(t) of the Riccati differential equation -P' = A^T P + P A - P G P + Q,
// integrated backward from P = 0 by RK4 until it stops changing. Its approach to the
// stabilizing solution goes as exp(2 lambda_slow t) with lambda_slow = -0.1 1/s here, so 400
// s leaves e^-80; the step 5 ms keeps h |lambda_fast| (2 x 12.3) = 0.12, well inside RK4's
// stability region.
Matrix6 riccati_steady_state(const Matrix6& A, const Matrix62& B, const Matrix6& Q,
                             const Eigen::Matrix2d& R) {
  const Matrix6 G = B * R.inverse() * B.transpose();
  const auto rate = [&](const Matrix6& P) -> Matrix6 {
    return A.transpose() * P + P * A - P * G * P + Q;
  };
  Matrix6 P = Matrix6::Zero();
  const double h = 5e-3;
  for (int i = 0; i < 80000; ++i) {
    const Matrix6 k1 = rate(P), k2 = rate(P + 0.5 * h * k1), k3 = rate(P + 0.5 * h * k2),
                          k4 = rate(P + h * k3);
    P += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return 0.5 * (P + P.transpose());
}

TEST(Lqr, PaperSolutionSolvesTheCareAndMatchesTheRiccatiFlow) {
  const Vehicle v = paper_vehicle();
  Matrix6 A;
  Matrix62 B;
  hover_linearization_by_differences(v, &A, &B);
  const Matrix6 Q = kPaperQ.asDiagonal();
  const Eigen::Matrix2d R = kPaperR.asDiagonal();
  const LqrResult r = hover_lqr(v, kPaperQ, kPaperR);
  // A and B by central differences carry ~1e-10 relative error (truncation h^2 f''' and
  // rounding 1e-16 |f| / h), which is what the residual of the library's P shows here:
  // measured 3.0e-10 (the library's own figure, on its analytic Jacobian, is 2e-16).
  EXPECT_LT(care_residual(A, B, Q, R, r.P), 1e-9);
  // (A, Q) observable: P > 0, i.e. its Cholesky factorization exists.
  EXPECT_EQ(Eigen::LLT<Matrix6>(r.P).info(), Eigen::Success);
  const Matrix6 P_flow = riccati_steady_state(A, B, Q, R);
  // The flow's steady state differs from the CARE solution by rounding over 80000 steps and
  // by the difference-quotient error of A and B: measured 1.4e-10 in P, 4.0e-12 in K.
  EXPECT_LT(testing::relative_error(r.P, P_flow), 5e-10);
  const Eigen::Matrix<double, 2, 6> K_flow = R.inverse() * B.transpose() * P_flow;
  EXPECT_LT(testing::relative_error(r.K, K_flow), 2e-11);
}

TEST(Lqr, VerticalPairDiffersFromTable2AsDocumented) {
  // model.md: Table 2's -0.0981 and -10.2 are the roots of s^2 + 10.3 s + 1, i.e. the
  // vertical block without the 1/m of B0[vz, dT]. With B0 as written in eq. (50) the pair is
  // the roots of s^2 + (K_vz/m) s + K_pz/m = s^2 + (sqrt(106)/3) s + 1/3: -0.100 and -3.33.
  const Vehicle v = paper_vehicle();
  const LqrResult r = hover_lqr(v, kPaperQ, kPaperR);
  const double b = std::sqrt(106.0) / 3.0, c = 1.0 / 3.0;
  const double slow = (-b + std::sqrt(b * b - 4 * c)) / 2, fast = (-b - std::sqrt(b * b - 4 * c)) / 2;
  EXPECT_TRUE(has_eigenvalue(r.closed_loop_eigenvalues, slow, 1e-9));
  EXPECT_TRUE(has_eigenvalue(r.closed_loop_eigenvalues, fast, 1e-9));
  // model.md prints them to three significant digits: half a unit of the last one.
  EXPECT_TRUE(has_eigenvalue(r.closed_loop_eigenvalues, -0.100, 0.0005));
  EXPECT_TRUE(has_eigenvalue(r.closed_loop_eigenvalues, -3.33, 0.005));
  EXPECT_FALSE(has_eigenvalue(r.closed_loop_eigenvalues, -10.2, 0.5));
  // Table 2's pair is what the library's gains give with B0[vz, dT] = 1 instead of 1/m:
  // eig(A - B' K) computed here, against the published numbers. The (pz, vz) rows of A - B' K
  // vanish outside their own 2 x 2 block (measured |entries| <= 4.4e-29), so the
  // block's eigenvalues, the roots of s^2 - tr s + det, are eigenvalues of A - B' K.
  Matrix6 A;
  Matrix62 B;
  hover_linearization_by_differences(v, &A, &B);
  B(state::kVz, input::kThrustIncrement) = 1.0;
  const Matrix6 closed_loop = A - B * Eigen::Matrix<double, 2, 6>(r.K);
  for (int row : {state::kPz, state::kVz})
    for (int col = 0; col < 6; ++col) {
      if (col != state::kPz && col != state::kVz) {
        EXPECT_NEAR(closed_loop(row, col), 0.0, 1e-12) << "row " << row << ", column " << col;
      }
    }
  const double tr = closed_loop(state::kPz, state::kPz) + closed_loop(state::kVz, state::kVz);
  const double det = closed_loop(state::kPz, state::kPz) * closed_loop(state::kVz, state::kVz) -
                     closed_loop(state::kPz, state::kVz) * closed_loop(state::kVz, state::kPz);
  ASSERT_GT(tr * tr - 4 * det, 0.0);  // two real roots
  const Eigen::Vector2cd paper((tr + std::sqrt(tr * tr - 4 * det)) / 2,
                               (tr - std::sqrt(tr * tr - 4 * det)) / 2);
  EXPECT_TRUE(has_eigenvalue(paper, -0.0981, 0.00005));
  EXPECT_TRUE(has_eigenvalue(paper, -10.2, 0.05));
}

}  // namespace
}  // namespace unthrottled
