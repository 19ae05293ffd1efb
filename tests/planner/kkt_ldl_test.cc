// planner/kkt's sparse LDL^T and its MA27 calling convention against dense Eigen: solutions
// against a dense LU solve, inertia (INFO(15)) against dense eigenvalues, on random
// KKT-like matrices given as MA27 triplets (either triangle, duplicates); zero pivots.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/kkt/sparse_ldl.h"
#include "planner_kkt_triplets.h"

namespace unthrottled::kkt {
namespace {

// [H + sigma I, J^T; J, -delta I] with a sparse random H (indefinite unless sigma is large)
// and a sparse J whose every row has a coupling to a distinct variable (full row rank).
Triplets random_kkt(int nx, int m, double sigma, double delta, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> var(0, nx - 1);
  Triplets t;
  t.n = nx + m;
  t.dense = Eigen::MatrixXd::Zero(t.n, t.n);
  for (int i = 0; i < nx; ++i) {
    t.add(i, i, sigma + u(rng), rng);
    for (int k = 0; k < 2; ++k) {
      const int j = var(rng);
      if (j != i) t.add(i, j, u(rng), rng);
    }
  }
  for (int r = 0; r < m; ++r) {
    t.add(nx + r, r, 1.0 + std::abs(u(rng)), rng);
    for (int k = 0; k < 3; ++k) t.add(nx + r, var(rng), u(rng), rng);
    t.add(nx + r, nx + r, -delta, rng);  // the (2,2) block, present even if zero, as in Ipopt
  }
  return t;
}

int dense_negative_eigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return static_cast<int>((ev.array() < 0.0).count());
}

TEST(KktLdl, TripletsAssembleBothTrianglesAndDuplicates) {
  std::mt19937 rng(1);
  const Triplets t = random_kkt(30, 12, 2.0, 1e-3, rng);
  const SymmetricCsc csc(t.n, t.nz(), t.irn.data(), t.jcn.data());
  std::vector<double> ax;
  csc.values(t.a.data(), &ax);
  Eigen::MatrixXd assembled = Eigen::MatrixXd::Zero(t.n, t.n);
  for (int c = 0; c < t.n; ++c)
    for (int p = csc.ap()[c]; p < csc.ap()[c + 1]; ++p) assembled(csc.ai()[p], c) += ax[p];
  EXPECT_LE((assembled - t.dense).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(csc.ignored(), 0);
}

TEST(KktLdl, OutOfRangeTripletsAreIgnoredAndCounted) {
  const std::vector<int> irn = {1, 2, 3, 0}, jcn = {1, 2, 1, 1};
  const SymmetricCsc csc(2, 4, irn.data(), jcn.data());
  EXPECT_EQ(csc.ignored(), 2);
  EXPECT_EQ(csc.nonzeros(), 2);
}

TEST(KktLdl, SolvesAndCountsInertiaOfRandomKktMatrices) {
  std::mt19937 rng(7);
  int factored = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int nx = 20 + trial, m = 5 + trial / 2;
    // Quasi-definite (sigma large, delta > 0) every other trial, else indefinite H.
    const bool quasi_definite = trial % 2 == 0;
    const Triplets t = random_kkt(nx, m, quasi_definite ? 4.0 : 0.3, quasi_definite ? 1e-2 : 1e-3, rng);
    SparseLdl ldl(t.n, t.nz(), t.irn.data(), t.jcn.data());
    const FactorStatus status = ldl.factorize(t.a.data());
    if (quasi_definite) {
      ASSERT_TRUE(status.ok) << "trial " << trial;  // never a zero pivot
    }
    if (!status.ok) continue;
    ++factored;
    EXPECT_EQ(status.negative_pivots, dense_negative_eigenvalues(t.dense)) << "trial " << trial;
    if (quasi_definite) {
      EXPECT_EQ(status.negative_pivots, m);
    }
    Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(t.n, [&] { return std::normal_distribution<double>()(rng); });
    const Eigen::VectorXd expected = t.dense.fullPivLu().solve(b);
    ldl.solve(b.data());
    EXPECT_LE((b - expected).norm(), 1e-9 * (1.0 + expected.norm())) << "trial " << trial;
  }
  EXPECT_GE(factored, 30);
}

TEST(KktLdl, StructuralZeroPivotIsReported) {
  // [0 1; 1 0]: whichever row comes first meets a zero pivot (no pivoting here).
  const std::vector<int> irn = {1, 2, 2}, jcn = {1, 1, 2};
  const std::vector<double> a = {0.0, 1.0, 0.0};
  SparseLdl ldl(2, 3, irn.data(), jcn.data());
  const FactorStatus status = ldl.factorize(a.data());
  EXPECT_FALSE(status.ok);
  EXPECT_EQ(status.zero_pivot, 0);
}

// [0 1; 1 0] with a pivot floor of 1e-8: the first pivot becomes +1e-8 (max |A(:,k)| = 1), the
// second -1 / 1e-8 exactly (the Schur complement 0 - 1 * 1 / 1e-8): one negative pivot, as
// the matrix's eigenvalues +-1 have, and the factor is that of [1e-8 1; 1 0].
TEST(KktLdl, ZeroPivotIsPerturbedToTheFloor) {
  const std::vector<int> irn = {1, 2, 2}, jcn = {1, 1, 2};
  const std::vector<double> a = {0.0, 1.0, 0.0};
  SparseLdl ldl(2, 3, irn.data(), jcn.data());
  const FactorStatus status = ldl.factorize(a.data(), 1e-8);
  ASSERT_TRUE(status.ok);
  EXPECT_EQ(status.perturbed_pivots, 1);
  EXPECT_EQ(status.negative_pivots, 1);
  double x[2] = {1.0, 2.0};  // [1e-8 1; 1 0] x = b: x = (b2, b1 - 1e-8 b2)
  ldl.solve(x);
  EXPECT_DOUBLE_EQ(x[0], 2.0);
  EXPECT_DOUBLE_EQ(x[1], 1.0 - 2e-8);
}

// A zero column has nothing to scale a floor by: still a zero pivot (a singular matrix).
TEST(KktLdl, ZeroColumnStaysSingularWithAFloor) {
  const std::vector<int> irn = {1, 2}, jcn = {1, 2};
  const std::vector<double> a = {1.0, 0.0};
  SparseLdl ldl(2, 2, irn.data(), jcn.data());
  const FactorStatus status = ldl.factorize(a.data(), 1e-8);
  EXPECT_FALSE(status.ok);
  EXPECT_EQ(status.perturbed_pivots, 0);
}

// Ipopt's unregularized KKT matrix [H J^T; J 0] where m of the variables (one per constraint
// row, which couples to it with a weight >= 1) have no Hessian entry (a zero diagonal, as the
// landing's unbounded states px, vx, vz, q): AMD's order meets exact zero pivots. Factored with static pivot perturbation, the inertia is the
// dense eigenvalues' (the perturbation, <= 1e-8 max |A(:,k)|, is far below the smallest
// |eigenvalue|, checked), and two steps of iterative refinement against the unperturbed
// matrix reach the dense LU solution.
TEST(KktLdl, PerturbedZeroPivotsKeepInertiaAndRefineToTheSolution) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr double kFloor = 1e-8;
  int perturbed_matrices = 0;
  double worst_single = 0.0, worst_refined = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const int nx = 15 + trial, m = 5 + trial / 3;
    Triplets t;
    t.n = nx + m;
    t.dense = Eigen::MatrixXd::Zero(t.n, t.n);
    for (int i = 0; i < nx; ++i) {
      const bool zero_diagonal = i % 3 == 0 && i / 3 < m;  // each in constraint row i / 3
      t.add(i, i, zero_diagonal ? 0.0 : 0.5 + std::abs(u(rng)), rng);
      if (i % 3 != 0 && i + 1 < nx && (i + 1) % 3 != 0) t.add(i, i + 1, 0.3 * u(rng), rng);
    }
    for (int r = 0; r < m; ++r) {
      t.add(nx + r, (3 * r) % nx, 1.0 + std::abs(u(rng)), rng);  // a zero-diagonal variable
      t.add(nx + r, (3 * r + 1) % nx, u(rng), rng);
      t.add(nx + r, (5 * r + 2) % nx, u(rng), rng);
      t.add(nx + r, nx + r, 0.0, rng);  // the (2,2) block, present and zero, as in Ipopt
    }
    SparseLdl ldl(t.n, t.nz(), t.irn.data(), t.jcn.data());
    if (ldl.factorize(t.a.data()).ok) continue;  // AMD's order met no zero pivot
    const FactorStatus status = ldl.factorize(t.a.data(), kFloor);
    ASSERT_TRUE(status.ok) << "trial " << trial;
    ASSERT_GT(status.perturbed_pivots, 0);
    ++perturbed_matrices;
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(t.dense).eigenvalues();
    ASSERT_GT(ev.cwiseAbs().minCoeff(), 1e3 * kFloor * t.dense.cwiseAbs().maxCoeff());
    EXPECT_EQ(status.negative_pivots, dense_negative_eigenvalues(t.dense)) << "trial " << trial;
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(t.n, [&] { return u(rng); });
    const Eigen::VectorXd expected = t.dense.fullPivLu().solve(b);
    Eigen::VectorXd x = b;
    ldl.solve(x.data());
    worst_single = std::max(worst_single, (x - expected).norm() / expected.norm());
    for (int step = 0; step < 2; ++step) {
      Eigen::VectorXd correction = b - t.dense * x;
      ldl.solve(correction.data());
      x += correction;
    }
    worst_refined = std::max(worst_refined, (x - expected).norm() / expected.norm());
  }
  EXPECT_GE(perturbed_matrices, 20);  // measured: all 30
  // Measured: 2.1e-8 relative error of one solve (the perturbation's, ~ the floor), 2.4e-16
  // after two refinement steps (round-off).
  EXPECT_LE(worst_single, 1e-7);
  EXPECT_LE(worst_refined, 1e-15);
}

// Calls the MA27 entry points the way Ipopt's Ma27TSolverInterface does: MA27AD with IKEEP
// of 3N, then arrays sized from INFO(5)/INFO(6), MA27BD, and MA27CD per right-hand side;
// each call in a Ma27Scope of the run's analyses (its own unless given), floor and counters.
struct Ma27Run {
  explicit Ma27Run(const Triplets& t, double size_factor = 1.0, Ma27Analyses* shared = nullptr)
      : t_(t), analyses(shared != nullptr ? shared : &own_analyses) {
    const Ma27Scope scope(context());
    unthrottled_ma27id(icntl, cntl);
    int n = t.n, nz = t.nz(), liw0 = 2 * (2 * nz + 3 * n + 1), iflag = 0;
    std::vector<int> iw0(liw0), iw1(2 * n);
    ikeep.resize(3 * n);
    double ops = 0.0;
    unthrottled_ma27ad(&n, &nz, t.irn.data(), t.jcn.data(), iw0.data(), &liw0, ikeep.data(),
                       iw1.data(), &nsteps, &iflag, icntl, cntl, info, &ops);
    liw = static_cast<int>(size_factor * info[5]);
    la = std::max(nz, static_cast<int>(size_factor * info[4]));
  }
  Ma27Context context() { return {analyses, pivot_floor, nullptr, &counters}; }
  int factorize() {
    const Ma27Scope scope(context());
    int n = t_.n, nz = t_.nz();
    iw.assign(liw, 0);
    a.assign(la, 0.0);
    std::copy(t_.a.begin(), t_.a.end(), a.begin());
    std::vector<int> iw1(2 * n);
    unthrottled_ma27bd(&n, &nz, t_.irn.data(), t_.jcn.data(), a.data(), &la, iw.data(), &liw,
                       ikeep.data(), &nsteps, &maxfrt, iw1.data(), icntl, cntl, info);
    return info[0];
  }
  void solve(double* rhs) {
    const Ma27Scope scope(context());
    int n = t_.n;
    std::vector<double> w(maxfrt);
    std::vector<int> iw1(nsteps);
    unthrottled_ma27cd(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, rhs, iw1.data(),
                       &nsteps, icntl, cntl);
  }
  const Triplets& t_;
  Ma27Analyses own_analyses;
  Ma27Analyses* analyses;
  double pivot_floor = 0.0;
  KktCounters counters;
  int icntl[30], info[20], nsteps = 0, maxfrt = 0, liw = 0, la = 0;
  double cntl[5];
  std::vector<int> ikeep, iw;
  std::vector<double> a;
};

TEST(KktMa27Abi, FactorsSolvesAndReportsInertiaLikeMa27) {
  std::mt19937 rng(3);
  const Triplets t = random_kkt(60, 25, 3.0, 1e-4, rng);
  Ma27Run run(t);
  ASSERT_EQ(run.factorize(), 0);
  EXPECT_EQ(run.info[14], dense_negative_eigenvalues(t.dense));
  EXPECT_EQ(run.maxfrt, t.n);
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd b = Eigen::VectorXd::Random(t.n);
    const Eigen::VectorXd expected = t.dense.fullPivLu().solve(b);
    run.solve(b.data());
    EXPECT_LE((b - expected).norm(), 1e-10 * (1.0 + expected.norm()));
  }
}

TEST(KktMa27Abi, AsksForLongerArraysAndZeroPivotsAsMa27Does) {
  std::mt19937 rng(4);
  const Triplets t = random_kkt(40, 15, 3.0, 1e-4, rng);
  Ma27Run run(t);
  const int la = run.la, liw = run.liw;
  run.la = la - 1;
  EXPECT_EQ(run.factorize(), -4);
  EXPECT_EQ(run.info[1], la);
  run.la = la;
  run.liw = liw - 1;
  EXPECT_EQ(run.factorize(), -3);
  EXPECT_EQ(run.info[1], liw);
  run.liw = liw;
  EXPECT_EQ(run.factorize(), 0);

  const std::vector<int> irn = {1, 2, 2}, jcn = {1, 1, 2};
  Triplets swap;
  swap.n = 2;
  swap.irn = irn;
  swap.jcn = jcn;
  swap.a = {0.0, 1.0, 0.0};
  Ma27Run singular(swap);
  EXPECT_EQ(singular.factorize(), -5);  // Ipopt's Ma27TSolverInterface: SYMSOLVER_SINGULAR
  singular.pivot_floor = kStaticPivotFloor;
  EXPECT_EQ(singular.factorize(), 0);  // perturbed: [1e-8 1; 1 0], eigenvalues ~ +-1
  EXPECT_EQ(singular.info[14], 1);
  double x[2] = {1.0, 2.0};
  singular.solve(x);
  EXPECT_DOUBLE_EQ(x[0], 2.0);  // x = (b2, b1 - 1e-8 b2), see ZeroPivotIsPerturbedToTheFloor
  EXPECT_DOUBLE_EQ(x[1], 1.0 - 2e-8);
}

// Ipopt's least-squares multiplier system [I J^T; J 0] (nx variables, m rows) with J of
// full row rank. With `coupling`, the triplets (their index range is returned there) of a
// coupling 0.5 of the last two variables follow the identity: then it is not of that form.
Triplets least_squares_system(int nx, int m, std::mt19937& rng,
                              std::pair<int, int>* coupling = nullptr) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Triplets t;
  t.n = nx + m;
  t.dense = Eigen::MatrixXd::Zero(t.n, t.n);
  for (int i = 0; i < nx; ++i) t.add(i, i, 1.0, rng);
  if (coupling != nullptr) {
    coupling->first = t.nz();
    t.add(nx - 1, nx - 2, 0.5, rng);  // one or two triplets
    coupling->second = t.nz();
  }
  for (int r = 0; r < m; ++r) {
    t.add(nx + r, r, 1.0 + std::abs(u(rng)), rng);  // full row rank
    if (r % 3 != 0) {
      for (int k = 0; k < 3; ++k) t.add(nx + r, m + (3 * r + k) % (nx - m), u(rng), rng);
      if (r % 3 == 1) t.add(nx + r, r - 1, u(rng), rng);
    }  // else the row touches its variable only, which the next row touches too: the
       // row has the smallest degree and AMD eliminates it first
    t.add(nx + r, nx + r, 0.0, rng);  // the (2,2) block, present and zero, as in Ipopt
  }
  return t;
}

// The least-squares system: AMD orders a constraint row that touches a single variable
// first, a zero pivot for a 1x1 LDL^T. The MA27 entry points then eliminate the identity
// first (Schur complement -J J^T, negative definite for a J of full row rank): factored, m
// negative eigenvalues, and the solve agrees with a dense LU.
TEST(KktMa27Abi, LeastSquaresMultiplierSystemIsFactoredIdentityFirst) {
  std::mt19937 rng(5);
  const int nx = 40, m = 15;
  const Triplets t = least_squares_system(nx, m, rng);
  SparseLdl amd_only(t.n, t.nz(), t.irn.data(), t.jcn.data());
  ASSERT_FALSE(amd_only.factorize(t.a.data()).ok);  // the case the reordering is for

  Ma27Run run(t, 5.0);  // Ipopt's arrays: 5x MA27AD's estimates (ma27_l{a,iw}_init_factor)
  ASSERT_EQ(run.factorize(), 0);
  EXPECT_EQ(run.info[14], m);
  EXPECT_EQ(dense_negative_eigenvalues(t.dense), m);
  Eigen::VectorXd b = Eigen::VectorXd::Random(t.n);
  const Eigen::VectorXd expected = t.dense.fullPivLu().solve(b);
  run.solve(b.data());
  // Measured error 1.4e-16 relative (J of full rank, entries O(1): -J J^T well conditioned).
  EXPECT_LE((b - expected).norm(), 1e-15 * (1.0 + expected.norm()));
}

// A second analysis of the same pattern (the next solve of the same problem) reuses the
// first: the same order in IKEEP, the same array lengths, and its factorization of other
// values still solves (against a dense LU); another pattern gets its own analysis, and
// MA27BD finds each pattern's by its triplets when the two alternate.
TEST(KktMa27Abi, SamePatternIsAnalysedOnce) {
  std::mt19937 rng(8);
  const Triplets t = random_kkt(50, 20, 3.0, 1e-4, rng);
  Ma27Analyses analyses;  // one solver's, as a Planner's workspace keeps them
  Ma27Run first(t, 1.0, &analyses);
  Triplets scaled = t;  // same triplets, other values
  for (double& v : scaled.a) v *= 2.0;
  scaled.dense *= 2.0;
  Ma27Run second(scaled, 1.0, &analyses);
  EXPECT_EQ(second.ikeep, first.ikeep);
  EXPECT_EQ(second.la, first.la);
  EXPECT_EQ(second.liw, first.liw);
  auto solves = [](Ma27Run& run, const Triplets& triplets) {
    ASSERT_EQ(run.factorize(), 0);
    Eigen::VectorXd b = Eigen::VectorXd::Random(triplets.n);
    const Eigen::VectorXd expected = triplets.dense.fullPivLu().solve(b);
    run.solve(b.data());
    EXPECT_LE((b - expected).norm(), 1e-10 * (1.0 + expected.norm()));  // as the test above
  };
  solves(second, scaled);

  const Triplets other = random_kkt(50, 20, 3.0, 1e-4, rng);
  ASSERT_NE(other.irn, t.irn);  // another pattern
  Ma27Run third(other, 1.0, &analyses);
  solves(third, other);
  solves(first, t);
  solves(third, other);
}

// A zero pivot in a matrix of another form (here an indefinite H block) is never factored in
// the zero-diagonal-last order: without a pivot floor it is reported as singular for Ipopt to
// regularize; with kStaticPivotFloor it is factored with the pivot perturbed, the inertia the
// dense eigenvalues' and, after one refinement step against A, the dense LU solution.
TEST(KktMa27Abi, ZeroPivotOutsideTheSaddlePointFormIsReportedOrPerturbed) {
  std::mt19937 rng(6);
  Triplets t;
  t.n = 3;
  t.dense = Eigen::MatrixXd::Zero(3, 3);
  t.add(0, 0, 1.0, rng);
  t.add(0, 1, 1.0, rng);  // couples two rows of the nonzero-diagonal block
  t.add(1, 1, 1.0, rng);
  t.add(2, 0, 1.0, rng);
  t.add(2, 2, 0.0, rng);
  Ma27Run run(t);
  SparseLdl amd_only(t.n, t.nz(), t.irn.data(), t.jcn.data());
  if (amd_only.factorize(t.a.data()).ok) GTEST_SKIP() << "AMD's order has no zero pivot here";
  EXPECT_EQ(run.factorize(), -5);  // no pivot floor by default
  run.pivot_floor = kStaticPivotFloor;
  const long perturbed = run.counters.perturbed_factorizations;
  ASSERT_EQ(run.factorize(), 0);
  EXPECT_EQ(run.counters.perturbed_factorizations, perturbed + 1);
  EXPECT_EQ(run.info[14], dense_negative_eigenvalues(t.dense));
  const Eigen::Vector3d b(1.0, -2.0, 0.5);
  const Eigen::Vector3d expected = t.dense.fullPivLu().solve(b);
  Eigen::Vector3d x = b;
  run.solve(x.data());
  Eigen::Vector3d correction = b - t.dense * x;
  run.solve(correction.data());
  x += correction;
  // Measured: exact after one step (error 0); the bound allows a few ulps of round-off.
  EXPECT_LE((x - expected).norm(), 1e-15 * expected.norm());
}

// One pattern, values of both forms in turn: with a nonzero coupling of two variables the
// least-squares system is not [D J^T; J 0], and its zero pivot is reported (twice: the
// second time the entry that showed it is tested first); with that coupling exactly zero it
// is again the saddle point, reordered and factored (m negative eigenvalues, dense LU).
TEST(KktMa27Abi, SaddlePointFormIsDecidedByTheValuesEveryTime) {
  std::mt19937 rng(9);
  const int nx = 30, m = 10;
  std::pair<int, int> coupling;
  const Triplets t = least_squares_system(nx, m, rng, &coupling);
  SparseLdl amd_only(t.n, t.nz(), t.irn.data(), t.jcn.data());
  ASSERT_FALSE(amd_only.factorize(t.a.data()).ok);

  Ma27Run coupled(t, 5.0);
  EXPECT_EQ(coupled.factorize(), -5);
  EXPECT_EQ(coupled.factorize(), -5);

  Triplets saddle = t;
  std::fill(saddle.a.begin() + coupling.first, saddle.a.begin() + coupling.second, 0.0);
  saddle.dense(nx - 1, nx - 2) = saddle.dense(nx - 2, nx - 1) = 0.0;
  Ma27Run run(saddle, 5.0);
  ASSERT_EQ(run.factorize(), 0);
  EXPECT_EQ(run.info[14], m);
  Eigen::VectorXd b = Eigen::VectorXd::Random(saddle.n);
  const Eigen::VectorXd expected = saddle.dense.fullPivLu().solve(b);
  run.solve(b.data());
  EXPECT_LE((b - expected).norm(), 1e-15 * (1.0 + expected.norm()));  // as the test above
  EXPECT_EQ(coupled.factorize(), -5);  // and the coupled values once more
}

}  // namespace
}  // namespace unthrottled::kkt
