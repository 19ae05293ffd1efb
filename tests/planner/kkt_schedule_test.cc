// LdlSchedule (planner/kkt/sparse_ldl.h) against SuiteSparse LDL's own ldl_numeric, the
// routine whose arithmetic it repeats: on the KKT matrices Ipopt factorizes while planning
// the paper landing, and on random sparse quasi-definite and singular matrices given as
// MA27 triplets (either triangle, split duplicates, shuffled, some out of range), L and D
// must be the same bit for bit, and a zero pivot must be met at the same step; kkt::solve
// with those factors must give SuiteSparse's solution bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

extern "C" {
#include <suitesparse/ldl.h>
}

#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/kkt/sparse_ldl.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "planner_kkt_triplets.h"
#include "test_support.h"

namespace unthrottled::kkt {
namespace {

// SuiteSparse's factorization of the assembled matrix in the order perm: ldl_numeric's
// result (n, or the step of its zero pivot) and its L and D.
struct ReferenceFactor {
  int steps = 0;
  std::vector<int> li;
  std::vector<double> lx, d;
};

ReferenceFactor reference_factor(const SymmetricCsc& a, const std::vector<double>& ax,
                                 const int* perm, const SymbolicLdl& symbolic) {
  const int n = a.n();
  ReferenceFactor ref;
  ref.li.assign(symbolic.factor_nonzeros(), -1);
  ref.lx.assign(symbolic.factor_nonzeros(), 0.0);
  ref.d.assign(n, 0.0);
  std::vector<int> lp = symbolic.lp, parent = symbolic.parent, pinv = symbolic.pinv;
  std::vector<int> ap(a.ap(), a.ap() + n + 1), ai(a.ai(), a.ai() + a.nonzeros());
  std::vector<int> order(perm, perm + n), lnz(n), pattern(n), flag(n);
  std::vector<double> values = ax, y(n);
  ref.steps = ldl_numeric(n, ap.data(), ai.data(), values.data(), lp.data(), parent.data(),
                          lnz.data(), ref.li.data(), ref.lx.data(), ref.d.data(), y.data(),
                          pattern.data(), flag.data(), order.data(), pinv.data());
  return ref;
}

bool same_bits(const double* x, const double* y, int count) {
  return std::memcmp(x, y, sizeof(double) * static_cast<std::size_t>(count)) == 0;
}

// kkt::solve against SuiteSparse's ldl_perm, ldl_lsolve, ldl_dsolve, ldl_ltsolve and
// ldl_permt on the same factors: the same x bit for bit, for a right-hand side with entries
// of mixed sign and magnitude.
void expect_solve_matches_ldl(const SymbolicLdl& symbolic, const ReferenceFactor& ref,
                              const std::vector<int>& perm) {
  const int n = static_cast<int>(ref.d.size());
  std::mt19937 rng(n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> b(n);
  for (double& v : b) v = u(rng) * std::pow(10.0, 3.0 * u(rng));
  std::vector<int> lp = symbolic.lp, li = ref.li, order = perm;
  std::vector<double> lx = ref.lx, d = ref.d, expected(n), y(n);
  ldl_perm(n, y.data(), b.data(), order.data());
  ldl_lsolve(n, y.data(), lp.data(), li.data(), lx.data());
  ldl_dsolve(n, y.data(), d.data());
  ldl_ltsolve(n, y.data(), lp.data(), li.data(), lx.data());
  ldl_permt(n, expected.data(), y.data(), order.data());
  std::vector<double> x = b, work(n);
  solve(n, perm.data(), symbolic.lp.data(), ref.li.data(), ref.lx.data(), ref.d.data(), x.data(), work.data());
  EXPECT_TRUE(same_bits(x.data(), expected.data(), n));
}

// What the comparisons exercised: zero pivots leading_zero_pivot() found without the
// factorization, and columns factored in pairs.
struct Exercised {
  int leading_answers = 0, paired_columns = 0;
};

// Factors the triplets in `perm` both ways and compares; returns ldl_numeric's step count.
int expect_schedule_matches_ldl(const Triplets& t, const SymmetricCsc& a,
                                const std::vector<int>& perm, Exercised* exercised = nullptr) {
  const SymbolicLdl symbolic(a, perm.data());
  std::vector<double> ax;
  a.values(t.a.data(), &ax);
  const ReferenceFactor ref = reference_factor(a, ax, perm.data(), symbolic);

  const LdlSchedule schedule(a, perm.data(), symbolic);
  EXPECT_EQ(schedule.factor_nonzeros(), symbolic.factor_nonzeros());
  std::vector<double> lx(symbolic.factor_nonzeros()), d(t.n), y, upper;
  const FactorStatus status = schedule.factorize(t.a.data(), lx.data(), d.data(), &y, &upper);
  const std::vector<int>& li = schedule.row_indices();
  EXPECT_TRUE(std::all_of(y.begin(), y.end(), [](double v) { return v == 0.0; }));
  if (ref.steps < t.n) {  // a zero pivot: the same step, the same D up to it
    EXPECT_FALSE(status.ok);
    EXPECT_EQ(status.zero_pivot, ref.steps);
    EXPECT_TRUE(same_bits(d.data(), ref.d.data(), ref.steps + 1));
  } else {
    EXPECT_EQ(li, ref.li);
    EXPECT_TRUE(same_bits(lx.data(), ref.lx.data(), symbolic.factor_nonzeros()));
    EXPECT_TRUE(same_bits(d.data(), ref.d.data(), t.n));
    const bool finite = std::all_of(ref.d.begin(), ref.d.end(), [](double v) { return std::isfinite(v); });
    EXPECT_EQ(status.ok, finite);
    if (finite) {
      EXPECT_EQ(status.negative_pivots, std::count_if(ref.d.begin(), ref.d.end(), [](double v) { return v < 0.0; }));
      expect_solve_matches_ldl(symbolic, ref, perm);
    }
  }
  // The shortcut on the leading rows, where it answers, answers as the factorization does.
  if (const std::optional<FactorStatus> leading = schedule.leading_zero_pivot(t.a.data())) {
    EXPECT_FALSE(leading->ok);
    EXPECT_EQ(leading->zero_pivot, ref.steps);
    if (exercised != nullptr) ++exercised->leading_answers;
  }
  if (exercised != nullptr) exercised->paired_columns += schedule.paired_columns();
  return ref.steps;
}

// [H B^T; B -C] with H and C symmetric and strictly diagonally dominant (positive
// diagonals): quasi-definite, so every symmetric order factors with nx positive and m
// negative pivots. Entries listed in a random triangle, some split into two duplicate
// triplets (Triplets::add), one in ten an explicit zero, all shuffled, plus a triplet out of
// range.
Triplets random_quasi_definite(int nx, int m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, nx + m - 1);
  const int n = nx + m;
  Eigen::MatrixXd off = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXi present = Eigen::MatrixXi::Zero(n, n);
  for (int e = 0; e < 3 * n; ++e) {
    const int i = pick(rng), j = pick(rng);
    if (i == j) continue;
    off(i, j) = off(j, i) = std::bernoulli_distribution(0.1)(rng) ? 0.0 : u(rng);
    present(i, j) = present(j, i) = 1;
  }
  Triplets listed;
  listed.n = n;
  listed.dense = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    const bool h_block = j < nx;  // else C's block
    const double own = (h_block ? off.col(j).head(nx) : off.col(j).tail(m)).cwiseAbs().sum();
    listed.add(j, j, (h_block ? 1.0 : -1.0) * (own + 0.1 + std::abs(u(rng))), rng);
    for (int i = j + 1; i < n; ++i) {
      if (present(i, j)) listed.add(i, j, off(i, j), rng);
    }
  }
  std::vector<int> order(listed.nz());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  Triplets t = listed;
  for (int k = 0; k < listed.nz(); ++k) {
    t.irn[k] = listed.irn[order[k]];
    t.jcn[k] = listed.jcn[order[k]];
    t.a[k] = listed.a[order[k]];
  }
  t.irn.push_back(n + 1);  // out of range: MA27 ignores it, and so must both sides
  t.jcn.push_back(1);
  t.a.push_back(5.0);
  return t;
}

std::vector<int> amd_permutation(const SymmetricCsc& a) {
  std::vector<int> perm(a.n());
  EXPECT_TRUE(amd_order(a, perm.data()));
  return perm;
}

TEST(KktLdlSchedule, RandomQuasiDefiniteMatricesFactorAsLdlInAnyOrder) {
  std::mt19937 rng(11);
  Exercised exercised;
  for (int trial = 0; trial < 30; ++trial) {
    const Triplets t = random_quasi_definite(15 + 3 * trial, 5 + trial, rng);
    const SymmetricCsc a(t.n, t.nz(), t.irn.data(), t.jcn.data());
    std::vector<int> shuffled(t.n);
    std::iota(shuffled.begin(), shuffled.end(), 0);
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    for (const std::vector<int>& perm : {amd_permutation(a), shuffled}) {
      EXPECT_EQ(expect_schedule_matches_ldl(t, a, perm, &exercised), t.n) << "trial " << trial;
    }
  }
  EXPECT_GT(exercised.paired_columns, 0);
}

// An isolated block [1 1; 1 1] (entries exactly representable) makes the later of its two
// rows in the order an exact zero pivot (1 - 1 * 1 = 0), at a step the order decides.
TEST(KktLdlSchedule, ZeroPivotIsMetAtLdlsStep) {
  std::mt19937 rng(12);
  int zero_pivots = 0;
  for (int trial = 0; trial < 10; ++trial) {
    Triplets t = random_quasi_definite(20 + trial, 8, rng);
    const int a_row = t.n + 1, b_row = t.n + 2;  // 1-based rows of the block
    t.n += 2;
    // The block's triplets, then again one out of range (the last one now names row a_row).
    const std::pair<int, int> block[] = {{a_row, a_row}, {b_row, a_row}, {b_row, b_row}, {t.n + 1, 1}};
    t.irn.pop_back();
    t.jcn.pop_back();
    t.a.pop_back();
    for (const auto& [i, j] : block) {
      t.irn.push_back(i);
      t.jcn.push_back(j);
      t.a.push_back(1.0);
    }
    const SymmetricCsc a(t.n, t.nz(), t.irn.data(), t.jcn.data());
    std::vector<int> shuffled(t.n);
    std::iota(shuffled.begin(), shuffled.end(), 0);
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    for (const std::vector<int>& perm : {amd_permutation(a), shuffled}) {
      const int steps = expect_schedule_matches_ldl(t, a, perm);
      EXPECT_LT(steps, t.n) << "trial " << trial;
      zero_pivots += steps < t.n;
    }
  }
  EXPECT_EQ(zero_pivots, 20);
}

// Every matrix Ipopt hands MA27BD while planning the paper landing (the KKT systems of the
// iterations with their regularization attempts, the least-squares multiplier system), in
// AMD's order as MA27AD gives it: the same factor or the same zero-pivot step as LDL's.
TEST(KktLdlSchedule, PlanKktMatricesFactorAsLdl) {
  const Scenario s = load_scenario(testing::kSource + "/scenarios/paper_landing.yaml");
  PlanProblem problem = scenario_plan_problem(s);
  problem.settings.segments = 30;  // the same structure as N = 60, half the size
  problem.settings.nlp_solver = NlpSolver::kIpopt;
  std::vector<Triplets> matrices;
  SolverOptions options;
  options.kkt_observer = [&](const KktMatrixView& m) {
    matrices.push_back({m.n, std::vector<int>(m.irn, m.irn + m.nz),
                        std::vector<int>(m.icn, m.icn + m.nz),
                        std::vector<double>(m.values, m.values + m.nz), Eigen::MatrixXd()});
  };
  const PlanResult plan = solve_plan(problem, scenario_lqr_guess(s), options);
  ASSERT_EQ(plan.status, PlanStatus::kSolved);
  int factored = 0, zero_pivots = 0;
  Exercised exercised;
  for (const Triplets& t : matrices) {
    const SymmetricCsc a(t.n, t.nz(), t.irn.data(), t.jcn.data());
    const int steps = expect_schedule_matches_ldl(t, a, amd_permutation(a), &exercised);
    ++(steps == t.n ? factored : zero_pivots);
  }
  // Both outcomes occur, the leading-row shortcut answers for some zero pivots and columns
  // are paired (measured: 38 matrices, 34 factored, 4 zero pivots, all 4 found by the
  // shortcut; 4570 pairs of 13773 entries of L in the N = 60 min-effort problem's system).
  EXPECT_GT(factored, 10) << zero_pivots << " zero pivots";
  EXPECT_GT(zero_pivots, 0) << factored << " factored";
  EXPECT_GT(exercised.leading_answers, 0);
  EXPECT_GT(exercised.paired_columns, 0);
}

}  // namespace
}  // namespace unthrottled::kkt
