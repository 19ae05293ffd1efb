// The compressed Hermite-Simpson form (planner/compressed_transcription.h): layout, values,
// bounds, and the conversions from and to the plan layout.
#include "unthrottled/planner/compressed_transcription.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/planner/transcription_detail.h"

namespace unthrottled {

using namespace planner_detail;  // NOLINT: the layout helpers of transcription_detail.h

namespace {

constexpr int kStride = Transcription::kStride;

PlanProblem separated_problem(const PlanProblem& problem) {
  if (problem.settings.transcription != TranscriptionMethod::kHermiteSimpson)
    throw std::invalid_argument("planner: the compressed form is a Hermite-Simpson form");
  if (problem.motor)
    throw std::invalid_argument(
        "planner: the compressed Hermite-Simpson form has no motor phase (use "
        "hermite_simpson_separated or hermite_simpson with a motor)");
  PlanProblem p = problem;
  p.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
  return p;
}

}  // namespace

CompressedTranscription::CompressedTranscription(const PlanProblem& problem,
                                                 CompressedScheduleCache* schedules)
    : separated_(separated_problem(problem)), segments_(separated_.segments()) {
  separated_of_.resize(variables());
  for (int k = 0; k <= segments_; ++k) {
    for (int i = 0; i < kStride; ++i) separated_of_[node_index(k) + i] = kStride * 2 * k + i;
    if (k < segments_)
      for (int i = 0; i < kInputDim; ++i)
        separated_of_[midpoint_input_index(k) + i] = kStride * (2 * k + 1) + kStateDim + i;
  }
  separated_of_[tf_index()] = separated_.tf_index();

  compressed_row_of_.assign(separated_.constraints(), -1);
  for (int r = 0; r < separated_.constraints(); ++r) {
    const bool hermite = r < separated_.defect_rows() && r % (2 * kStateDim) >= kStateDim;
    if (hermite) continue;
    compressed_row_of_[r] = static_cast<int>(kept_rows_.size());
    kept_rows_.push_back(r);
  }
  // The separated form's finite bounds on midpoint states become rows.
  Eigen::VectorXd lower, upper;
  separated_.variable_bounds(&lower, &upper);
  for (int k = 0; k < segments_; ++k)
    for (int c = 0; c < kStateDim; ++c) {
      const int s = midpoint_state_index(k, c);
      if (lower[s] > -Transcription::kInfinity || upper[s] < Transcription::kInfinity)
        midpoint_bounds_.push_back({k, c, lower[s], upper[s]});
    }
  schedules_ = shared_schedules(schedules, schedule_key(), [this] {
    auto built = std::make_shared<Schedules>();
    build_chain_structure(*built);
    build_jacobian_schedule(*built);
    build_hessian_schedule(*built);
    return built;
  });
}

void CompressedTranscription::expand(const double* y, std::vector<double>* z,
                                     std::vector<double>* chain, PointValues* points) const {
  const Schedules& sch = *schedules_;
  const Vehicle& v = separated_.problem().vehicle;
  const PropulsionDerivatives p = constant_propulsion(v);
  const double tf = y[tf_index()];
  const double h = tf / segments_;
  const int point_count = 2 * segments_ + 1;
  PointValues own;
  if (!points) points = &own;
  points->propulsion.assign(point_count, p);
  points->f.resize(point_count);
  points->jacobian.resize(chain ? point_count : 0);
  points->f_tau.clear();
  // The dynamics at a point, as the separated form evaluates them (transcription.cc).
  auto evaluate = [&](int j, const State& x, const Input& u) {
    points->f[j] = averaged_dynamics<double, double>(x, u, v, {p.thrust, p.mass, p.inertia});
    if (chain) points->jacobian[j] = point_jacobian(x, u, v, p);
  };
  for (int k = 0; k <= segments_; ++k)
    evaluate(2 * k, Eigen::Map<const State>(y + node_index(k)),
             Eigen::Map<const Input>(y + node_index(k) + kStateDim));
  const std::vector<State>& f = points->f;
  z->resize(separated_.variables());
  for (int i = 0; i < variables(); ++i) (*z)[separated_of_[i]] = y[i];
  for (int k = 0; k < segments_; ++k) {
    const State xa = Eigen::Map<const State>(y + node_index(k));
    const State xb = Eigen::Map<const State>(y + node_index(k + 1));
    const State xm = 0.5 * (xa + xb) + h / 8.0 * (f[2 * k] - f[2 * k + 2]);
    Eigen::Map<State>(z->data() + midpoint_state_index(k, 0)) = xm;
    if (points != &own)
      evaluate(2 * k + 1, xm, Eigen::Map<const Input>(y + midpoint_input_index(k)));
  }
  if (!chain) return;
  *chain = sch.chain_constant;
  // d x_m / d[x_a, u_a] = I/2 + h/8 df_a, d/d[x_b, u_b] = I/2 - h/8 df_b, d/dtf = (f_a - f_b)/(8N).
  for (int k = 0; k < segments_; ++k)
    for (int c = 0; c < kStateDim; ++c) {
      int e = sch.chain_begin[midpoint_state_index(k, c)];
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        const JacobianBlock& jac = points->jacobian[2 * (k + side)];
        for (int j : sch.dynamics_columns[c])
          (*chain)[e++] = (j == c ? 0.5 : 0.0) + sign * (h / 8.0) * jac(c, j);
      }
      (*chain)[e] = (f[2 * k][c] - f[2 * k + 2][c]) / (8.0 * segments_);
    }
}

std::vector<double> CompressedTranscription::separated_point(const double* y) const {
  std::vector<double> z;
  expand(y, &z, nullptr);
  return z;
}

Eigen::VectorXd CompressedTranscription::compressed_point(const Eigen::VectorXd& z) const {
  Eigen::VectorXd y(variables());
  for (int i = 0; i < variables(); ++i) y[i] = z[separated_of_[i]];
  return y;
}

void CompressedTranscription::variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  Eigen::VectorXd zl, zu;
  separated_.variable_bounds(&zl, &zu);
  *lower = compressed_point(zl);
  *upper = compressed_point(zu);
}

void CompressedTranscription::constraint_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  Eigen::VectorXd gl, gu;
  separated_.constraint_bounds(&gl, &gu);
  lower->resize(constraints());
  upper->resize(constraints());
  const int kept = static_cast<int>(kept_rows_.size());
  for (int r = 0; r < kept; ++r) (*lower)[r] = gl[kept_rows_[r]], (*upper)[r] = gu[kept_rows_[r]];
  for (int b = 0; b < midpoint_rows(); ++b)
    (*lower)[kept + b] = midpoint_bounds_[b].lower, (*upper)[kept + b] = midpoint_bounds_[b].upper;
}

double CompressedTranscription::objective(const double* y) const {
  return separated_.objective(separated_point(y).data());
}

void CompressedTranscription::objective_gradient(const double* y, double* gradient,
                                                 const PointValues* points) const {
  const Schedules& sch = *schedules_;
  PointValues own;
  points = &with_jacobian(y, points, &own);
  const std::vector<double>& z = points->separated_z;
  std::vector<double> gs(z.size());
  separated_.objective_gradient(z.data(), gs.data());
  std::fill(gradient, gradient + variables(), 0.0);
  for (std::size_t s = 0; s < gs.size(); ++s)
    for (int e = sch.chain_begin[s]; e < sch.chain_begin[s + 1]; ++e)
      gradient[sch.chain_columns[e]] += gs[s] * points->chain[e];
}

const PointValues& CompressedTranscription::with_jacobian(const double* y, const PointValues* points,
                                                          PointValues* own) const {
  if (points && !points->separated_jacobian.empty()) return *points;
  evaluate_points(y, true, own);
  return *own;
}

void CompressedTranscription::evaluate_points(const double* y, bool jacobian,
                                              PointValues* points) const {
  const Schedules& sch = *schedules_;
  expand(y, &points->separated_z, jacobian ? &points->chain : nullptr, points);
  if (!jacobian) {
    points->chain.clear();
    points->separated_jacobian.clear();
    return;
  }
  // One extra entry, 1: the factor of the midpoint rows' terms in the Jacobian schedule.
  points->separated_jacobian.resize(sch.separated_jacobian_nonzeros + 1);
  separated_.jacobian_values(points->separated_z.data(), points->separated_jacobian.data(), points);
  points->separated_jacobian.back() = 1.0;
}

void CompressedTranscription::constraint_values(const double* y, double* g,
                                                const PointValues* points) const {
  PointValues own;
  if (!points) {
    evaluate_points(y, false, &own);
    points = &own;
  }
  const std::vector<double>& z = points->separated_z;
  std::vector<double> gs(separated_.constraints());
  separated_.constraint_values(z.data(), gs.data(), points);
  const int kept = static_cast<int>(kept_rows_.size());
  for (int r = 0; r < kept; ++r) g[r] = gs[kept_rows_[r]];
  for (int b = 0; b < midpoint_rows(); ++b)
    g[kept + b] = z[midpoint_state_index(midpoint_bounds_[b].segment, midpoint_bounds_[b].component)];
}

Eigen::VectorXd CompressedTranscription::initial_point(const GuessTrajectory& guess) const {
  return compressed_point(separated_.initial_point(guess));
}

PlannedTrajectory CompressedTranscription::trajectory(const double* y) const {
  return separated_.trajectory(separated_point(y).data());
}

double CompressedTranscription::max_defect(const double* y) const {
  std::vector<double> g(constraints());
  constraint_values(y, g.data());
  double worst = 0.0;
  for (int r = 0; r < kStateDim * segments_; ++r) worst = std::max(worst, std::abs(g[r]));
  return worst;
}

std::string CompressedTranscription::variable_name(int index, const double* y) const {
  return separated_.variable_name(separated_of_[index], y ? separated_point(y).data() : nullptr);
}

std::string CompressedTranscription::constraint_name(int row, const double* y) const {
  const int kept = static_cast<int>(kept_rows_.size());
  if (row < kept)
    return separated_.constraint_name(kept_rows_[row], y ? separated_point(y).data() : nullptr);
  const MidpointBound& b = midpoint_bounds_[row - kept];
  const double t = y ? y[tf_index()] * (b.segment + 0.5) / segments_ : 0.0;
  return std::string("bound on the midpoint state ") + kStateNames[b.component] +
         format(" at t = %.3f s", t);
}

const GuessTrajectory& CompressedTranscription::nlp_guess(const GuessTrajectory& guess,
                                                          GuessTrajectory* storage) const {
  *storage = guess;
  storage->z.resize(0);
  storage->z_lower.resize(0);
  storage->z_upper.resize(0);
  storage->lambda.resize(0);
  const int n = separated_.variables();
  if (guess.z.size() != n) return *storage;
  storage->z = compressed_point(guess.z);
  if (guess.z_lower.size() != n || guess.z_upper.size() != n ||
      guess.lambda.size() != separated_.constraints())
    return *storage;
  storage->z_lower = compressed_point(guess.z_lower);
  storage->z_upper = compressed_point(guess.z_upper);
  storage->lambda.resize(constraints());
  const int kept = static_cast<int>(kept_rows_.size());
  for (int r = 0; r < kept; ++r) storage->lambda[r] = guess.lambda[kept_rows_[r]];
  // A bound's multipliers as a row's: lambda = z_U - z_L (Ipopt's sign convention).
  for (int b = 0; b < midpoint_rows(); ++b) {
    const int s = midpoint_state_index(midpoint_bounds_[b].segment, midpoint_bounds_[b].component);
    storage->lambda[kept + b] = guess.z_upper[s] - guess.z_lower[s];
  }
  return *storage;
}

void CompressedTranscription::to_plan_layout(PlanResult* result) const {
  if (result->z.size() != variables()) return;
  PointValues points;
  evaluate_points(result->z.data(), true, &points);
  const bool duals = result->z_lower.size() == variables() &&
                     result->z_upper.size() == variables() &&
                     result->lambda.size() == constraints();
  if (duals) {
    // The separated form's multipliers at the same point: the same on the kept rows; on a
    // Hermite row -mu (its stationarity in x_m); on a midpoint bound z_L, z_U from the
    // row's multiplier.
    const std::vector<double> lambda = separated_multipliers(result->lambda.data(), 1.0, points);
    Eigen::VectorXd zl = Eigen::VectorXd::Zero(separated_.variables());
    Eigen::VectorXd zu = Eigen::VectorXd::Zero(separated_.variables());
    for (int i = 0; i < variables(); ++i) {
      zl[separated_of_[i]] = result->z_lower[i];
      zu[separated_of_[i]] = result->z_upper[i];
    }
    const int kept = static_cast<int>(kept_rows_.size());
    for (int b = 0; b < midpoint_rows(); ++b) {
      const int s = midpoint_state_index(midpoint_bounds_[b].segment, midpoint_bounds_[b].component);
      const double l = result->lambda[kept + b];
      zl[s] = std::max(-l, 0.0);
      zu[s] = std::max(l, 0.0);
    }
    result->lambda = Eigen::Map<const Eigen::VectorXd>(lambda.data(), lambda.size());
    result->z_lower = zl;
    result->z_upper = zu;
  } else {
    result->z_lower.resize(0);
    result->z_upper.resize(0);
    result->lambda.resize(0);
  }
  result->z = Eigen::Map<const Eigen::VectorXd>(points.separated_z.data(), points.separated_z.size());
}

}  // namespace unthrottled
