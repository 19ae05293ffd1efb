// Sparse symmetric indefinite LDL^T of Ipopt's KKT matrices with static 1x1 and 2x2 pivots.
//
// A KKT matrix [H + Sigma, J^T; J, 0] has zero diagonal entries: every constraint row, and
// every variable with neither a bound nor a Hessian diagonal (positions and velocities that
// the dynamics carry linearly). An LDL^T with 1x1 pivots meets such a zero as a pivot
// wherever the fill-reducing order eliminates the row before an eliminated neighbour has
// filled its diagonal in; the tiny regularization that then gets past it makes the
// factorization unstable, and Ipopt's first system (for the least-squares multipliers)
// cannot be factorized at all. Here each zero-diagonal row is paired with a neighbour (a
// constraint with one of its variables, zero-diagonal partners first) as a 2x2 pivot
// [d1 b; b d2], nonsingular whatever the diagonals when they are zero since b != 0, and AMD
// orders the blocks. The pairing and the order are chosen from a first matrix and kept
// (static pivoting: no row exchanges in the factorization, which then only runs
// precomputed loops). A pivot block
// that is still singular (exactly, or not finite) is reported as a singular matrix, never
// worked around (Ipopt regularizes and factorizes again). The inertia follows from the
// blocks of D (Sylvester's law).
//
// Storage: L is unit lower triangular by blocks; block column j of size s_j (1 or 2) holds,
// for each scalar row below it, s_j values; D^-1 is kept per block as 2 x 2 (a 1x1 block
// uses its [0] entry). All factor storage can be the caller's, so the MA27 entry points
// (ma27_abi.h) keep it in Ipopt's arrays.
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
  std::vector<int> slot_, mirror_;  ///< per triplet: its entry, and the transposed one (-1: none)
  int ignored_ = 0;
};

/// Per row: 1 if its diagonal value in ax is exactly zero (or absent).
std::vector<char> zero_diagonals(const SymmetricCsc& a, const std::vector<double>& ax);

/// The pivot blocks in elimination order: rows first[k] and second[k] (-1 for a 1x1 block).
struct PivotOrder {
  std::vector<int> first, second;
  int blocks() const { return static_cast<int>(first.size()); }
  int pairs() const;
};

/// The pivots for a matrix with values ax: each row marked in `zero` is paired as a 2x2
/// pivot with a neighbour through a nonzero entry (marked partners first: rows with the
/// fewest such partners matched first, each with its largest |entry|; then any free
/// neighbour); the other rows are 1x1 pivots; AMD orders the blocks. Throws
/// std::runtime_error if AMD fails.
PivotOrder choose_pivots(const SymmetricCsc& a, const std::vector<double>& ax,
                         const std::vector<char>& zero);

/// The elimination tree's column structures of a graph given in elimination order
/// (adjacency ap/ai of n nodes, both triangles): col_row[col_ptr[j] .. col_ptr[j + 1]) are
/// the nodes below node j in column j of L, ascending (the first is j's parent).
struct EliminationPatterns {
  std::vector<int> col_ptr, col_row;
  std::vector<int> row_ptr, row_col, row_entry;  ///< per node: L's row, its entry index
};
EliminationPatterns elimination_patterns(int n, const std::vector<int>& ap,
                                         const std::vector<int>& ai);

struct FactorStatus {
  bool ok = false;          ///< false: a singular (or not finite) pivot block at step zero_pivot
  int zero_pivot = -1;      ///< elimination step (block) of the first such pivot
  int negative_pivots = 0;  ///< negative eigenvalues of D = negative eigenvalues of A
};

/// The factor as raw arrays (what MA27CD finds in IW and A). Scalar positions 0..n-1 number
/// the rows in elimination order (the members of a block consecutive).
struct FactorView {
  int n = 0, blocks = 0;
  const int* order = nullptr;        ///< n: position -> row
  const int* block_start = nullptr;  ///< blocks + 1: first position of each block
  const int* col_ptr = nullptr;      ///< blocks + 1: entries (scalar rows) of each column
  const int* col_row = nullptr;      ///< positions of the rows below each block
  const int* col_value = nullptr;    ///< blocks + 1: offset of each column's values in lx
  const double* dinv = nullptr;      ///< 4 per block
  const double* lx = nullptr;        ///< col_value[blocks]
};

/// The symbolic factorization for a pattern and a pivot order: L's block columns over
/// scalar rows, and where each triplet's value is added in the factorization's work space.
class BlockSymbolic {
 public:
  BlockSymbolic(int n, int nz, const int* irn, const int* jcn, const PivotOrder& pivots);

  int n() const { return n_; }
  int blocks() const { return static_cast<int>(block_start_.size()) - 1; }
  int pairs() const { return pairs_; }
  int entries() const { return col_ptr_.back(); }    ///< scalar rows in L's block columns
  int values() const { return col_value_.back(); }   ///< doubles of L
  /// The index arrays of the factor (the values come from factorize()).
  const std::vector<int>& order() const { return order_; }
  const std::vector<int>& block_start() const { return block_start_; }
  const std::vector<int>& col_ptr() const { return col_ptr_; }
  const std::vector<int>& col_row() const { return col_row_; }
  const std::vector<int>& col_value() const { return col_value_; }

  /// Factorizes the matrix with these triplet values (nz of them, ignored ones included):
  /// D^-1 to dinv (4 per block), L to lx (values()); work holds 2 n doubles, zero on entry
  /// and left zero.
  FactorStatus factorize(const double* triplet_values, double* dinv, double* lx,
                         double* work) const;
  FactorView view(const double* dinv, const double* lx) const;

 private:
  int n_ = 0, pairs_ = 0;
  std::vector<int> order_, position_, block_start_, block_of_;  ///< block_of_: per position
  std::vector<int> col_ptr_, col_row_, col_value_;
  std::vector<int> row_ptr_, row_col_, row_entry_;  ///< per block: L's block row
  std::vector<int> scatter_ptr_, scatter_triplet_, scatter_offset_, scatter_mirror_;
};

/// Solves A x = b in place (rhs: b in, x out); work holds n doubles.
void solve(const FactorView& f, double* rhs, double* work);

/// An owning factorization for direct use (tests, tools): the pivot order and the symbolic
/// factorization are made from the first matrix factorized and kept for the next ones.
class SparseLdl {
 public:
  SparseLdl(int n, int nz, const int* irn, const int* jcn);
  FactorStatus factorize(const double* triplet_values);
  void solve(double* rhs);  ///< after a successful factorize()
  int factor_entries() const;  ///< scalar rows in L's block columns
  int pairs() const;           ///< 2x2 pivots

 private:
  int n_, nz_;
  std::vector<int> irn_, jcn_;
  SymmetricCsc pattern_;
  std::vector<BlockSymbolic> symbolic_;  ///< empty until the first factorize()
  std::vector<double> dinv_, lx_, work_, solve_work_;  ///< work_: the factorization's, kept zero
};

}  // namespace unthrottled::kkt
