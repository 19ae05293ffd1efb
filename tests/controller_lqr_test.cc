// LQR: the CARE solver against closed forms, and the paper's gains (eq. 53) and
// eigenvalues (Table 2), including the documented vertical-pair difference.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "unthrottled/controller/lqr.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {
namespace {

const State kPaperQ = (State() << 1, 1, 1, 100, 1, 0.1).finished();
const Input kPaperR(10, 1);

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

TEST(Lqr, VerticalPairDiffersFromTable2AsDocumented) {
  // model.md: Table 2's -0.0981 and -10.2 are the roots of s^2 + 10.3 s + 1, i.e. the
  // vertical block without the 1/m of B0[vz, dT]. With B0 as written in eq. (50) the pair is
  // the roots of s^2 + (K_vz/m) s + K_pz/m = s^2 + (sqrt(106)/3) s + 1/3: -0.100 and -3.33.
  const LqrResult r = hover_lqr(paper_vehicle(), kPaperQ, kPaperR);
  const double b = std::sqrt(106.0) / 3.0, c = 1.0 / 3.0;
  const double slow = (-b + std::sqrt(b * b - 4 * c)) / 2, fast = (-b - std::sqrt(b * b - 4 * c)) / 2;
  EXPECT_TRUE(has_eigenvalue(r.closed_loop_eigenvalues, slow, 1e-9));
  EXPECT_TRUE(has_eigenvalue(r.closed_loop_eigenvalues, fast, 1e-9));
  EXPECT_NEAR(slow, -0.100, 0.0005);
  EXPECT_NEAR(fast, -3.33, 0.005);
  // The paper's pair is what the same gains give with B0[vz, dT] = 1 instead of 1/m.
  const double bp = std::sqrt(106.0), disc = std::sqrt(bp * bp - 4.0);
  EXPECT_NEAR((-bp + disc) / 2, -0.0981, 0.00005);
  EXPECT_NEAR((-bp - disc) / 2, -10.2, 0.05);
  EXPECT_FALSE(has_eigenvalue(r.closed_loop_eigenvalues, -10.2, 0.5));
}

}  // namespace
}  // namespace unthrottled
