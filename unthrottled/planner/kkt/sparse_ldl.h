// Sparse symmetric LDL^T of Ipopt's KKT matrices, built on SuiteSparse: AMD orders (once per
// pattern; CAMD where an order must keep a set of rows last), LDL factors and solves. There
// is no pivoting: a zero pivot is reported as a singular matrix (ma27_abi.cc then tries
// CAMD's order on a least-squares multiplier system; Ipopt regularizes any other). All factor
// storage can be the caller's, so the MA27 entry points (ma27_abi.h) keep it in Ipopt's arrays.
#pragma once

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
};

/// The scratch arrays of a numeric factorization (n each), kept between factorizations.
struct LdlWorkspace {
  explicit LdlWorkspace(int n) : y(n), pattern(n), flag(n), lnz(n) {}
  std::vector<double> y;
  std::vector<int> pattern, flag, lnz;
};

/// P A P^T = L D L^T with L unit lower triangular (pattern lp from the symbolic step; li, lx
/// of factor_nonzeros() entries) and D diagonal (d, n entries).
FactorStatus factorize(const SymmetricCsc& a, const std::vector<double>& ax, const int* perm,
                       const SymbolicLdl& symbolic, int* li, double* lx, double* d,
                       LdlWorkspace* work);

/// Solves A x = b in place (rhs: b in, x out) with a factorization; work holds n doubles.
void solve(int n, const int* perm, const int* lp, const int* li, const double* lx,
           const double* d, double* rhs, double* work);

/// An owning factorization for direct use (tests, tools): analyze once, factorize, solve.
class SparseLdl {
 public:
  SparseLdl(int n, int nz, const int* irn, const int* jcn);
  FactorStatus factorize(const double* triplet_values);
  void solve(double* rhs);  ///< after a successful factorize()
  int factor_nonzeros() const { return symbolic_.factor_nonzeros(); }

 private:
  SymmetricCsc pattern_;
  std::vector<int> perm_;
  SymbolicLdl symbolic_;
  LdlWorkspace workspace_;
  std::vector<int> li_;
  std::vector<double> ax_, lx_, d_, work_;
};

}  // namespace unthrottled::kkt
