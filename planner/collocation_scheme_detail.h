// Internal to the planner: the pieces of the collocation scheme that do not depend on the
// model, shared by the planar (transcription*.cc) and the spatial (spatial_transcription*.cc)
// transcriptions: the defect rows' terms, their Jacobian columns in a fixed order, and the
// weights the defect multipliers put on each point's dynamics in the Hessian.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "unthrottled/planner/plan_problem.h"

namespace unthrottled::planner_detail {

/// One point's part of a defect row: h f_coefficient df/dz_p, plus identity on x_p itself.
struct DefectTerm {
  int point;
  double f_coefficient;
  double identity;
};

/// The Jacobian entries of defect row `row` for state component i over `terms`, emitted in
/// column order: for each term, h f_coefficient df_i/dz_c (entry(point, c), in the columns
/// `columns` of df_i/dz, sorted, local to a point of `stride` values) with the identity
/// merged in at column i.
template <class Entry, class Emit>
void emit_defect_columns(int row, int i, const DefectTerm* terms, int count, double h, int stride,
                         const std::vector<int>& columns, Entry&& entry, Emit&& emit) {
  for (int t = 0; t < count; ++t) {
    const DefectTerm& term = terms[t];
    const int col0 = stride * term.point;
    if (term.f_coefficient == 0.0) {
      if (term.identity != 0.0) emit(row, col0 + i, term.identity);
      continue;
    }
    const double scale = term.f_coefficient * h;
    bool identity_done = term.identity == 0.0;
    for (int c : columns) {
      if (!identity_done && i < c) emit(row, col0 + i, term.identity), identity_done = true;
      emit(row, col0 + c, scale * entry(term.point, c) + (c == i ? term.identity : 0.0));
      if (c == i) identity_done = true;
    }
    if (!identity_done) emit(row, col0 + i, term.identity);
  }
}

/// The multipliers of the defect rows as weights W_p on each point's dynamics (the
/// Lagrangian's dynamics part is tf sum_p W_p . f_p): Hermite-Simpson's Simpson rows
/// -(f_a + 4 f_m + f_b) / (6 N) and Hermite rows -(f_a - f_b) / (8 N), or the trapezoid's
/// -(f_a + f_b) / (2 N); `Vector` a model's state.
template <class Vector>
std::vector<Vector> defect_weights(const double* lambda, int segments, bool hermite_simpson, int points) {
  constexpr int kDim = Vector::RowsAtCompileTime;
  const double n = segments;
  std::vector<Vector> weights(points, Vector::Zero());
  for (int k = 0; k < segments; ++k) {
    if (hermite_simpson) {
      const int a = 2 * k, m = a + 1, b = a + 2;
      const Eigen::Map<const Vector> ls(lambda + 2 * kDim * k), lh(lambda + 2 * kDim * k + kDim);
      weights[a] += -ls / (6.0 * n) - lh / (8.0 * n);
      weights[m] += -4.0 * ls / (6.0 * n);
      weights[b] += -ls / (6.0 * n) + lh / (8.0 * n);
    } else {
      const Eigen::Map<const Vector> l(lambda + kDim * k);
      weights[k] += -l / (2.0 * n);
      weights[k + 1] += -l / (2.0 * n);
    }
  }
  return weights;
}

/// The input-rate rows' ranged bounds: (u_{j+1} - u_j) / tf within +/- rate_max[i] / (M - 1)
/// for each pair j of neighbouring points and each rated input i (`rated`, the row of the
/// pair's k-th rated input is row(j, k)).
template <class RateMax, class Row>
void set_rate_bounds(int points, const std::vector<int>& rated, const RateMax& rate_max, Row&& row,
                     Eigen::VectorXd* lower, Eigen::VectorXd* upper) {
  for (int j = 0; j + 1 < points; ++j)
    for (std::size_t k = 0; k < rated.size(); ++k) {
      const double bound = rate_max[rated[k]] / (points - 1);
      (*lower)[row(j, static_cast<int>(k))] = -bound;
      (*upper)[row(j, static_cast<int>(k))] = bound;
    }
}

}  // namespace unthrottled::planner_detail
