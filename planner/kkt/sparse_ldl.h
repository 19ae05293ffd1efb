// Sparse symmetric LDL^T of Ipopt's KKT matrices, built on SuiteSparse: AMD orders (once per
// pattern; CAMD where an order must keep a set of rows last), LDL factors and solves. There
// is no pivoting: a zero pivot is reported as a singular matrix (ma27_abi.cc then tries
// CAMD's order on a least-squares multiplier system; Ipopt regularizes any other). All factor
// storage can be the caller's, so the MA27 entry points (ma27_abi.h) keep it in Ipopt's arrays.
#pragma once

#include <memory>
#include <optional>
#include <vector>

namespace unthrottled::kkt {

/// The pattern of a symmetric n x n matrix in compressed columns with both triangles, from
/// 1-based triplets (either triangle, duplicates summed, out-of-range entries ignored as
/// MA27 does), and where each triplet's value goes.
class SymmetricCsc {
 public:
  SymmetricCsc(int n, int nz, const int* irn, const int* jcn);

  int n() const { return n_; }
  int nonzeros() const { return static_cast<int>(ai_.size()); }
  int ignored() const { return ignored_; }  ///< triplets with an index outside 1..n
  const int* ap() const { return ap_.data(); }
  const int* ai() const { return ai_.data(); }
  /// The matrix values Ax (nonzeros()) from the triplets' values (nz).
  void values(const double* triplet_values, std::vector<double>* ax) const;
  /// Per triplet: its entry (row irn in column jcn) and the transposed one; nonzeros() for
  /// none (a diagonal triplet's transpose, an ignored triplet).
  const std::vector<int>& triplet_entry() const { return slot_; }
  const std::vector<int>& triplet_mirror() const { return mirror_; }

 private:
  int n_;
  std::vector<int> ap_, ai_;
  std::vector<int> slot_, mirror_;  ///< per triplet: its entry, and the transposed one (none: nonzeros())
  int ignored_ = 0;
};

/// AMD's fill-reducing order: perm[k] is the row/column eliminated k-th. False if AMD fails.
bool amd_order(const SymmetricCsc& a, int* perm);

/// CAMD's fill-reducing order with every row of set 0 eliminated before any of set 1
/// (set: n entries, 0 or 1). False if CAMD fails.
bool constrained_order(const SymmetricCsc& a, const int* set, int* perm);

/// The elimination tree and column counts of L under an order.
struct SymbolicLdl {
  SymbolicLdl(const SymmetricCsc& a, const int* perm);
  int factor_nonzeros() const { return lp.back(); }  ///< strictly lower entries of L
  std::vector<int> lp, parent, lnz, pinv;
};

struct FactorStatus {
  bool ok = false;          ///< false: a zero (or not finite) pivot at step zero_pivot
  int zero_pivot = -1;      ///< elimination step of the first such pivot
  int negative_pivots = 0;  ///< negative entries of D = negative eigenvalues (Sylvester)
  int perturbed_pivots = 0; ///< pivots raised to the static pivot floor (factorize())
};

/// The numeric LDL^T of one pattern in one order (P A P^T = L D L^T, L unit lower triangular
/// with the symbolic step's column pointers lp, D diagonal), scheduled once per pattern: what
/// SuiteSparse LDL's up-looking ldl_numeric derives from the pattern on every call (the
/// pattern of each row of L in the order of its elimination-tree reach, the position each
/// entry of L takes, the upper triangle of P A P^T) is computed here once, so factorize()
/// does only the flops, in ldl_numeric's order: the same L and D bit for bit, the same first
/// zero pivot. The values come straight from the triplets, each pair's triplets summed in
/// triplet order from 0.0 as SymmetricCsc::values() does.
class LdlSchedule {
 public:
  LdlSchedule(const SymmetricCsc& a, const int* perm, const SymbolicLdl& symbolic);

  int n() const { return static_cast<int>(column_.size()) - 1; }
  int factor_nonzeros() const { return static_cast<int>(li_.size()); }
  /// Row indices of L (factor_nonzeros()), the same for every factorization of the pattern.
  const std::vector<int>& row_indices() const { return li_; }
  /// Factorizes the values of the pattern's triplets (nz) into lx (factor_nonzeros(), in the
  /// rows of row_indices()) and d (n); `y` and `upper` are scratch arrays kept between calls
  /// (y stays zero).
  /// With a pivot_floor > 0 (static pivot perturbation, as PARDISO's), a pivot with
  /// |d_k| <= floor * max_i |A(i,k)| becomes +-floor * max_i |A(i,k)| (+ for a zero one):
  /// the factors are exactly those of A + E, E diagonal with |E_kk| <= floor max_i |A(i,k)|,
  /// so their inertia is A's wherever A's smallest |eigenvalue| exceeds ||E|| (Weyl); only
  /// a zero column still stops it. Without a floor the factors are ldl_numeric's.
  FactorStatus factorize(const double* triplet_values, double* lx, double* d,
                         std::vector<double>* y, std::vector<double>* upper,
                         double pivot_floor = 0.0) const;
  /// What factorize() returns when a few triplets tell it: the first zero pivot among the
  /// leading rows of P A P^T whose row of L is empty (each pivot is its diagonal entry), or
  /// nullopt when the factorization must run to know.
  std::optional<FactorStatus> leading_zero_pivot(const double* triplet_values) const;
  /// Pairs of reach columns updated in one pass (pair_columns()), over all rows.
  int paired_columns() const { return pairs_; }

 private:
  void pair_columns(int first, int end);

  std::vector<int> lp_;          ///< column pointers of L (n + 1)
  std::vector<int> li_;          ///< row indices of L, as ldl_numeric stores them
  // The triplets of entry e of `upper` (layout below), in triplet order:
  // entry_triplets_[entry_triplets_begin_[e] .. entry_triplets_begin_[e + 1] - 1].
  std::vector<int> entry_triplets_begin_, entry_triplets_;
  // Upper triangle of P A P^T: upper[k] is the diagonal entry (k, k) (0.0 if absent); the
  // strictly upper entries of column k are upper[n + q] for q in column_[k] .. column_[k+1]
  // - 1, in row upper_row_[q].
  std::vector<int> column_, upper_row_;
  // Row k of L: the columns reach_column_[e] for e in reach_[k] .. reach_[k+1] - 1, in the
  // order ldl_numeric's elimination-tree walk yields them, at entry reach_entry_[e] of L.
  std::vector<int> reach_, reach_column_, reach_entry_;
  std::vector<char> paired_;  ///< per reach entry: 1 if it and the next one form a pair
  int pairs_ = 0;
  // The leading rows whose row of L is empty, k < leading_diagonal_.size() - 1: the triplets
  // of their diagonal entries, leading_triplet_[leading_diagonal_[k] .. [k+1] - 1], in order.
  std::vector<int> leading_diagonal_, leading_triplet_;
};

/// Solves A x = b in place (rhs: b in, x out) with a factorization; work holds n doubles.
void solve(int n, const int* perm, const int* lp, const int* li, const double* lx,
           const double* d, double* rhs, double* work);

/// A triplet pattern's analysis: the pattern, AMD's order, the symbolic factorization and
/// the numeric schedule. The constructor throws std::runtime_error if AMD fails.
struct LdlAnalysis {
  LdlAnalysis(int n, int nz, const int* irn, const int* jcn);
  std::vector<int> irn, jcn;  ///< the triplets analysed (1-based)
  SymmetricCsc pattern;
  std::vector<int> perm;
  SymbolicLdl symbolic;
  LdlSchedule schedule;
};

/// The last few triplet patterns analysed, owned by whoever solves them in turn (the
/// Planner, over its interior point solves): the next solve of the same pattern skips AMD
/// and the schedule.
class LdlAnalyses {
 public:
  /// The analysis of these triplets, kept or made (then kept); throws as LdlAnalysis does.
  std::shared_ptr<const LdlAnalysis> analysis(int n, int nz, const int* irn, const int* jcn);

 private:
  std::vector<std::shared_ptr<const LdlAnalysis>> kept_;  ///< most recently made last
};

/// An owning factorization for direct use (tests, tools): analyze once, factorize, solve.
class SparseLdl {
 public:
  SparseLdl(int n, int nz, const int* irn, const int* jcn);
  /// LdlSchedule::factorize (pivot_floor > 0: static pivot perturbation).
  FactorStatus factorize(const double* triplet_values, double pivot_floor = 0.0);
  void solve(double* rhs);  ///< after a successful factorize()
  int factor_nonzeros() const { return analysis_.symbolic.factor_nonzeros(); }

 private:
  LdlAnalysis analysis_;
  std::vector<double> y_, upper_, lx_, d_, work_;
};

}  // namespace unthrottled::kkt
