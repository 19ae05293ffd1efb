// Hermite-Simpson collocation in its compressed form: the midpoint states are not decision
// variables but the Hermite interpolant's midpoint of the neighbouring nodes,
//     x_m = (x_k + x_{k+1})/2 + h/8 (f_k - f_{k+1}),   h = tf / N,  f_k = f(x_k, u_k),
// and each segment keeps only the Simpson defect
//     x_{k+1} - x_k - h/6 (f_k + 4 f(x_m, u_m) + f_{k+1}) = 0          (6 rows).
// The midpoint inputs u_m stay variables. The bounds the separated form puts on the
// midpoint states (pz >= 0, |theta| <= theta_max where finite) become rows on x_m, so the
// discrete problem, and its optimum, are those of the separated form (transcription.h):
// every other row (amplitude coupling and glide slope at every point, input rates between
// neighbouring points) and the objective are the separated form's at the separated iterate.
//
// The form is one template over the separated transcription it compresses: the planar one
// (Transcription, x 6 states, u 2 inputs) and the spatial one (spatial::Transcription, x 12
// states, u 3 inputs; spatial_transcription.h); CompressionModel<Separated> holds what
// differs (the dynamics at a node and their Jacobian, the problem check, the state names).
//
// Decision vector y (planar n = 10 N + 9): per segment k = 0..N-1 [x_k, u_k, u_m],
// then [x_N, u_N], then tf. Rows: the separated form's rows but the Hermite ones, in their
// order (Simpson defects, coupling, rates, glide slope), then per segment the midpoint
// rows pz_m >= 0 and (theta_max finite) -theta_max <= theta_m <= theta_max.
//
// Derivatives by the chain rule through z(y), the separated iterate, with D = dz/dy:
// J_c = J_s D and, with mu_k = dL_s/dx_m (the separated Lagrangian's gradient on the
// midpoint states, Hermite multipliers zero, plus the midpoint rows' multipliers),
// H_c = D^T H_s D + sum_k mu_k . d2 x_m / dy2. The last term, tf/(8N) (Hf_k[mu_k] -
// Hf_{k+1}[mu_k]) on the nodes and its tf cross terms, is the Hessian of the separated
// form's Hermite rows with multipliers -mu_k, so it comes with H_s (those multipliers also
// make the separated form's Lagrangian stationary in x_m: the plan layout's Hermite ones).
// No motor phase: a problem with a motor is rejected (std::invalid_argument).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "unthrottled/planner/collocation_nlp.h"
#include "unthrottled/planner/transcription.h"

namespace unthrottled {

/// What the compressed form needs of a separated transcription's model (specialized next
/// to each: compressed_transcription.cc, spatial_compressed.cc):
///   using Problem;  static constexpr int kState, kInputs;
///   static Problem separated_problem(const Problem&);  (throws std::invalid_argument)
///   static std::vector<int> dynamics_columns(const Separated&, int row);  (nonzero columns of
///       row `row` of df/d[x, u] at a generic point, ascending)
///   static void begin_points(const Separated&, const double* y, int node_stride, bool jacobian,
///                            PointValues*, std::vector<double>* f_nodes);  (f at the nodes)
///   static void finish_points(const Separated&, const std::vector<double>& z, bool jacobian,
///                             PointValues*);  (what the separated form's calls read at z)
///   static double node_jacobian(const Separated&, const PointValues&, int point, int row, int col);
///   static const char* state_name(int component);
template <class Separated>
struct CompressionModel;

/// D = dz/dy, and the schedules of J_c = J_s D and D^T H_s D: built from the patterns
/// alone, so solves of one pattern (re-plans) share them (CompressedScheduleCache).
struct CompressedSchedules {
  // A term of a sparse product kept as a schedule: out[target] += factor * a[left] * b[right].
  struct JacobianTerm {
    int target, separated, chain;  // J_c[target] += J_s[separated] * D[chain]
  };
  struct HessianTerm {
    int target, separated, chain_a, chain_b;
    double factor;  // H_c[target] += factor * H_s[separated] * D[chain_a] * D[chain_b]
  };
  // Separated variable s has the entries [chain_begin[s], chain_begin[s + 1]) of D, in y
  // columns chain_columns; pass-through entries are 1 (chain_constant).
  std::vector<int> chain_begin, chain_columns;
  std::vector<double> chain_constant;
  /// Per state row i: the [x, u] columns of x_m,i's dependence on a node: those of row i of
  /// df/d[x, u], and i.
  std::vector<std::vector<int>> dynamics_columns;
  int separated_jacobian_nonzeros = 0;
  std::vector<int> jacobian_rows, jacobian_cols;
  std::vector<JacobianTerm> jacobian_terms;
  // mu from J_s^T lambda: the separated Jacobian's entries on midpoint states.
  struct MidpointTerm {
    int separated, row, slot;  // mu[slot] += J_s[separated] * lambda[row]; slot = kState k + i
  };
  std::vector<MidpointTerm> midpoint_terms;
  std::vector<int> hessian_rows, hessian_cols;
  std::vector<HessianTerm> hessian_terms;
};

/// The derivative schedules of the last few compressed patterns built (schedule_key()),
/// owned by whoever builds transcriptions in turn (a Planner, over its re-plans): each
/// pattern's are built once.
class CompressedScheduleCache {
 public:
  /// The schedules of this key kept here, or built (and kept).
  std::shared_ptr<const CompressedSchedules> find_or_build(
      const std::vector<int>& key, const std::function<std::shared_ptr<const CompressedSchedules>()>& build);

 private:
  struct Entry {
    std::vector<int> key;
    std::shared_ptr<const CompressedSchedules> schedules;
  };
  std::vector<Entry> kept_;  ///< most recently used last
};

namespace planner_detail {
/// Numbers the distinct (row, col) keys in (row, col) order, writes that pattern and returns
/// each key's number.
std::vector<int> number_keys(const std::vector<std::pair<int, int>>& keys, std::vector<int>* rows,
                             std::vector<int>* cols);
}  // namespace planner_detail

template <class Separated>
class CompressedForm final : public CollocationNlp {
 public:
  using Model = CompressionModel<Separated>;
  using Problem = typename Model::Problem;
  static constexpr int kState = Model::kState;
  static constexpr int kInputs = Model::kInputs;
  static constexpr int kPointStride = kState + kInputs;            ///< of the separated form
  static constexpr int kSegmentStride = kPointStride + kInputs;   ///< x_k, u_k, u_m

  /// Throws std::invalid_argument for a motor problem or settings Separated rejects.
  /// The derivative schedules come from `schedules` (null: built for this transcription).
  template <class P = Problem>  // a template: the spatial form has no one-argument constructor
  explicit CompressedForm(const P& problem) : CompressedForm(problem, static_cast<CompressedScheduleCache*>(nullptr)) {}
  template <class... Args>
  CompressedForm(const Problem& problem, CompressedScheduleCache* schedules, Args&&... separated_args)
      : separated_(Model::separated_problem(problem), std::forward<Args>(separated_args)...),
        segments_(separated_.segments()) {
    construct(schedules);
  }

  /// The separated form of the same problem (the one this form's values come from).
  const Separated& separated() const { return separated_; }
  int segments() const { return segments_; }
  int node_index(int k) const { return kSegmentStride * k; }  ///< x_k, then u_k
  int midpoint_input_index(int k) const { return kSegmentStride * k + kPointStride; }
  int tf_index() const { return kSegmentStride * segments_ + kPointStride; }
  int midpoint_rows() const { return static_cast<int>(midpoint_bounds_.size()); }

  int variables() const override { return tf_index() + 1; }
  int constraints() const override { return static_cast<int>(kept_rows_.size()) + midpoint_rows(); }
  void variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;
  void constraint_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;

  double objective(const double* y) const override;
  void objective_gradient(const double* y, double* gradient,
                          const PointValues* points = nullptr) const override;

  void evaluate_points(const double* y, bool jacobian, PointValues* points) const override;
  void constraint_values(const double* y, double* g,
                         const PointValues* points = nullptr) const override;

  int jacobian_nonzeros() const override { return static_cast<int>(schedules_->jacobian_rows.size()); }
  void jacobian_structure(int* rows, int* cols) const override;
  void jacobian_values(const double* y, double* values,
                       const PointValues* points = nullptr) const override;

  int hessian_nonzeros() const override { return static_cast<int>(schedules_->hessian_rows.size()); }
  void hessian_structure(int* rows, int* cols) const override;
  void hessian_values(const double* y, double sigma, const double* lambda, double* values,
                      const PointValues* points = nullptr) const override;

  Eigen::VectorXd initial_point(const GuessTrajectory& guess) const override;
  PlannedTrajectory trajectory(const double* y) const override;
  double max_defect(const double* y) const override;
  std::string variable_name(int index, const double* y) const override;
  std::string constraint_name(int row, const double* y) const override;

  const GuessTrajectory& nlp_guess(const GuessTrajectory& guess,
                                   GuessTrajectory* storage) const override;
  void to_plan_layout(PlanResult* result) const override;

  /// The separated iterate z(y): y's values, with the midpoint states interpolated.
  std::vector<double> separated_point(const double* y) const;
  /// y from a separated iterate (its midpoint states dropped).
  Eigen::VectorXd compressed_point(const Eigen::VectorXd& z) const;

 private:
  using Schedules = CompressedSchedules;
  struct MidpointBound {
    int segment, component;  // the bounded state of x_m
    double lower, upper;
  };
  void construct(CompressedScheduleCache* schedules);
  /// What the schedules depend on: sizes, the separated patterns, the midpoint rows and the
  /// dynamics' Jacobian pattern.
  std::vector<int> schedule_key() const;
  void build_chain_structure(Schedules& sch) const;
  void build_jacobian_schedule(Schedules& sch) const;
  void build_hessian_schedule(Schedules& sch) const;
  /// `points` if it holds the Jacobian at y, else *own evaluated at y.
  const PointValues& with_jacobian(const double* y, const PointValues* points,
                                   PointValues* own) const;
  /// z(y) and, if `chain`, the entries of D in chain_columns order; with `points` also the
  /// dynamics at every point (and their Jacobians with `chain`), as the separated form's.
  void expand(const double* y, std::vector<double>* z, std::vector<double>* chain,
              PointValues* points = nullptr) const;
  /// The separated form's multipliers for the same Lagrangian: the kept rows' lambda, and on
  /// the Hermite rows of segment k -mu_k, mu_k = dL/dx_m (see the file comment).
  std::vector<double> separated_multipliers(const double* lambda, double sigma,
                                            const PointValues& points) const;
  int midpoint_state_index(int k, int component) const {  ///< in the separated iterate
    return kPointStride * (2 * k + 1) + component;
  }

  Separated separated_;
  int segments_ = 0;
  std::vector<int> separated_of_;   ///< per y index: the separated variable it is
  std::vector<int> kept_rows_;      ///< per row < kept: the separated row
  std::vector<int> compressed_row_of_;  ///< per separated row: its row here, -1 (Hermite)
  std::vector<MidpointBound> midpoint_bounds_;
  /// Per state row: the nonzero columns of df/d[x, u] at a generic point (Model's, once).
  std::vector<std::vector<int>> dynamics_pattern_;
  std::shared_ptr<const Schedules> schedules_;
};

template <>
struct CompressionModel<Transcription> {
  using Problem = PlanProblem;
  static constexpr int kState = kStateDim;
  static constexpr int kInputs = kInputDim;
  static PlanProblem separated_problem(const PlanProblem& problem);
  static std::vector<int> dynamics_columns(const Transcription& separated, int row);
  static void begin_points(const Transcription& separated, const double* y, int node_stride, bool jacobian,
                           PointValues* points, std::vector<double>* f_nodes);
  static void finish_points(const Transcription& separated, const std::vector<double>& z, bool jacobian,
                            PointValues* points);
  static double node_jacobian(const Transcription&, const PointValues& points, int point, int row, int col) {
    return points.jacobian[point](row, col);
  }
  static const char* state_name(int component) { return kStateNames[component]; }
};

/// The planar compressed form.
using CompressedTranscription = CompressedForm<Transcription>;
extern template class CompressedForm<Transcription>;

}  // namespace unthrottled
