// The exact sparse Jacobian of the constraints and Hessian of the Lagrangian of the spatial
// transcription (planner/spatial_transcription.h), walked in a fixed order for structure
// and values.
#include <algorithm>
#include <vector>

#include "unthrottled/planner/spatial_transcription.h"
#include "unthrottled/planner/spatial_transcription_detail.h"

namespace unthrottled::spatial {

using namespace planner_detail;  // NOLINT: the per-point functions of the detail header

namespace {

using JacobianBlock = Eigen::Matrix<double, kPlanStateDim, Transcription::kStride>;
using CurvedMatrix = Eigen::Matrix<double, kCurvedCount, kCurvedCount>;
using MotorMatrix = Eigen::Matrix<double, kCurvedCount + 1, kCurvedCount + 1>;  // and tau

// PointValues::model of this transcription: z (n), 1 if the jets follow, f per point (12),
// then per point and row of f its jet over d seeds (the 9 curved variables, and tau with a
// motor): value, gradient (d) and Hessian's lower triangle (d (d + 1) / 2, column by column).
constexpr int jet_record(int d) { return 1 + d + d * (d + 1) / 2; }
constexpr int point_record(int d) { return kPlanStateDim * jet_record(d); }

// df/dz_j (p' = v, and the jets' gradients on the curved columns) of a point's record.
JacobianBlock dynamics_jacobian(const double* record, int d) {
  JacobianBlock j = JacobianBlock::Zero();
  for (int i = 0; i < plan_state::kVx; ++i) j(i, plan_state::kVx + i) = 1.0;
  for (int i = plan_state::kVx; i < kPlanStateDim; ++i)
    for (int c = 0; c < kCurvedCount; ++c) j(i, kCurvedFirst + c) = record[jet_record(d) * i + 1 + c];
  return j;
}

// df/dtau of a motor point's record.
PlanState dynamics_tau_rate(const double* record, int d) {
  PlanState f;
  for (int i = 0; i < kPlanStateDim; ++i) f[i] = record[jet_record(d) * i + 1 + kTauSlot];
  return f;
}

// sum_i w_i d2 f_i of a point's record, on the lower triangle (the upper is 0); the last
// row and column (tau) are 0 without a motor.
MotorMatrix weighted_hessian(const double* record, const PlanState& w, int d) {
  MotorMatrix h = MotorMatrix::Zero();
  for (int i = 0; i < kPlanStateDim; ++i) {
    if (w[i] == 0.0) continue;
    const double* t = record + jet_record(d) * i + 1 + d;
    for (int b = 0; b < d; ++b)
      for (int a = b; a < d; ++a) h(a, b) = h(a, b) + *t++ * w[i];
  }
  return h;
}

// Appends a point's jets (value, gradient, Hessian's lower triangle per row) to *record.
template <class J>
void append_record(const PlanStateT<J>& f, double** record) {
  constexpr int d = static_cast<int>(J::Gradient::RowsAtCompileTime);
  for (int i = 0; i < kPlanStateDim; ++i) {
    *(*record)++ = f[i].v;
    for (int a = 0; a < d; ++a) *(*record)++ = f[i].g[a];
    for (int b = 0; b < d; ++b)
      for (int a = b; a < d; ++a) *(*record)++ = f[i].h(a, b);
  }
}

// curved += m on the InputJet's seeds (an InputJet's Hessian is 0 elsewhere; a
// MotorInputJet's tau row and column are left to the caller).
template <class Hessian>
void add_on_inputs(const Hessian& m, CurvedMatrix* curved) {
  for (int b = 0; b < kInputJetCount; ++b)
    for (int a = 0; a < kInputJetCount; ++a)
      (*curved)(kInputJetColumns[a] - kCurvedFirst, kInputJetColumns[b] - kCurvedFirst) += m(a, b);
}

}  // namespace

void Transcription::evaluate_points(const double* z, bool jacobian, PointValues* points) const {
  // The solvers ask again at the same z (Ipopt's adapter for each of the gradient, the
  // Jacobian and the Hessian): what is there already is kept.
  const bool here = holds(*points, z, false);
  if (here && (!jacobian || holds(*points, z, true))) return;
  const int n = variables();
  std::vector<double>& c = points->model;
  c.resize(n + 1 + kPlanStateDim * points_ + (jacobian ? point_record(jet_dim()) * points_ : 0));
  c[n] = jacobian ? 1.0 : 0.0;
  double* f = c.data() + n + 1;
  const std::vector<PropulsionDerivatives> propulsion = point_propulsion(z[tf_index()]);
  if (!here) {
    std::copy(z, z + n, c.begin());
    for (int j = 0; j < points_; ++j)
      Eigen::Map<PlanState>(f + kPlanStateDim * j) =
          motor_ ? point_dynamics(point_values(z, j), values_of(propulsion[j]), problem_, factor_)
                 : point_dynamics(point_values(z, j), problem_, factor_);
  }
  if (!jacobian) return;
  double* record = f + kPlanStateDim * points_;
  for (int j = 0; j < points_; ++j) {
    if (motor_) {
      append_record(point_dynamics(point_jets<MotorCurvedJet>(z, j),
                                   propulsion_jets<MotorCurvedJet>(propulsion[j], problem_.vehicle.inertia, kTauSlot),
                                   problem_, factor_),
                    &record);
    } else {
      append_record(point_dynamics(point_jets<CurvedJet>(z, j), problem_, factor_), &record);
    }
  }
}

PlanState Transcription::point_rate(const double* block) const {
  return point_dynamics(point_values(block, 0), problem_, factor_);
}

double Transcription::dynamics_derivative(const PointValues& points, int point, int row, int col) const {
  if (row < plan_state::kVx) return col == plan_state::kVx + row ? 1.0 : 0.0;
  if (col < kCurvedFirst || col >= kCurvedFirst + kCurvedCount) return 0.0;
  const int d = jet_dim();
  const double* record = points.model.data() + variables() + 1 + kPlanStateDim * points_ + point_record(d) * point;
  return record[jet_record(d) * row + 1 + (col - kCurvedFirst)];
}

bool Transcription::holds(const PointValues& points, const double* z, bool jets) const {
  const std::size_t n = variables(), values = n + 1 + kPlanStateDim * points_;
  const std::vector<double>& c = points.model;
  if (c.size() < values) return false;
  const bool has_jets = c[n] != 0.0;
  return (has_jets || !jets) && c.size() == values + (has_jets ? point_record(jet_dim()) * points_ : 0) &&
         std::equal(z, z + n, c.begin());
}

Transcription::CachedPoints Transcription::cached_points(const double* z, const PointValues* points, bool jets,
                                                         PointValues* local) const {
  const int n = variables();
  const PointValues* source = points;
  if (source == nullptr || !holds(*source, z, jets)) {
    evaluate_points(z, jets, local);
    source = local;
  }
  const double* f = source->model.data() + n + 1;
  return {f, source->model[n] != 0.0 ? f + kPlanStateDim * points_ : nullptr};
}

// Visits every Jacobian entry in a fixed order, emit(row, col, value); with z == nullptr
// only the structure is wanted and the values are 0.
template <class Emit>
void Transcription::walk_jacobian(const double* z, const PointValues* points, Emit&& emit) const {
  const bool values = z != nullptr;
  PointValues local;
  const CachedPoints cache = values ? cached_points(z, points, true, &local) : CachedPoints{};
  const int d = jet_dim();
  std::vector<JacobianBlock> jac(values ? points_ : 0);
  std::vector<PlanState> f(values ? points_ : 0), f_tau(values && motor_ ? points_ : 0);
  for (int j = 0; values && j < points_; ++j) {
    const double* record = cache.jets + point_record(d) * j;
    jac[j] = dynamics_jacobian(record, d);
    for (int i = 0; i < kPlanStateDim; ++i) f[j][i] = record[jet_record(d) * i];
    if (motor_) f_tau[j] = dynamics_tau_rate(record, d);
  }
  const double tf = values ? z[tf_index()] : 1.0;
  const double h = tf / segments_, n = segments_;
  const std::vector<PropulsionDerivatives> propulsion = values ? point_propulsion(tf) : std::vector<PropulsionDerivatives>();
  using Term = DefectTerm;
  auto defect_row = [&](int row, int i, const Term* terms, int count, double tf_derivative) {
    emit_defect_columns(
        row, i, terms, count, h, kStride, row_columns_[i],
        [&](int point, int c) { return values ? jac[point](i, c) : 0.0; }, emit);
    if (motor_ && values)  // f_p depends on tf through tau_p = tf s_p
      for (int t = 0; t < count; ++t)
        tf_derivative += terms[t].f_coefficient * h * point_fraction(terms[t].point) * f_tau[terms[t].point][i];
    emit(row, tf_index(), tf_derivative);
  };
  for (int k = 0; k < segments_; ++k) {
    if (hermite_simpson_) {
      const int a = 2 * k, m = a + 1, b = a + 2;
      const Term simpson[3] = {{a, -1.0 / 6.0, -1.0}, {m, -4.0 / 6.0, 0.0}, {b, -1.0 / 6.0, 1.0}};
      const Term hermite[3] = {{a, -1.0 / 8.0, -0.5}, {m, 0.0, 1.0}, {b, 1.0 / 8.0, -0.5}};
      for (int i = 0; i < kPlanStateDim; ++i)
        defect_row(2 * kPlanStateDim * k + i, i, simpson, 3,
                   values ? -(f[a][i] + 4.0 * f[m][i] + f[b][i]) / (6.0 * n) : 0.0);
      for (int i = 0; i < kPlanStateDim; ++i)
        defect_row(2 * kPlanStateDim * k + kPlanStateDim + i, i, hermite, 3,
                   values ? -(f[a][i] - f[b][i]) / (8.0 * n) : 0.0);
    } else {
      const Term trapezoid[2] = {{k, -0.5, -1.0}, {k + 1, -0.5, 1.0}};
      for (int i = 0; i < kPlanStateDim; ++i)
        defect_row(kPlanStateDim * k + i, i, trapezoid, 2, values ? -(f[k][i] + f[k + 1][i]) / (2.0 * n) : 0.0);
    }
  }
  const double dmax = problem_.vehicle.delta_max;
  for (int j = 0; j < points_; ++j) {
    const int o = kStride * j;
    InputJet mean, coupling, tilt;
    if (values) {
      const PointVariables<InputJet> p = point_input_jets(z, j);
      mean = mean_row(p, dmax);
      coupling = coupling_row(p, dmax);
      tilt = tilt_row(p.x, tilt_bound_);
    }
    const int r = path_row0_ + kPathRows * j;
    for (int c : {kDeltaBar1, kDeltaBar2}) emit(r, o + c, mean.g[input_seed(c)]);
    for (int c : {kDeltaBar1, kDeltaBar2, kAmplitudeSquared}) emit(r + 1, o + c, coupling.g[input_seed(c)]);
    for (int c : {plan_state::kSx, plan_state::kSy}) emit(r + 2, o + c, tilt.g[input_seed(c)]);
  }
  const double thrust = problem_.vehicle.thrust;
  for (int j = 0; j + 1 < points_; ++j) {
    const double* a = values ? z + kStride * j : nullptr;
    const double* b = values ? a + kStride : nullptr;
    for (std::size_t k = 0; k < rated_inputs_.size(); ++k) {
      const int r = rate_row(j, static_cast<int>(k));
      const int input = rated_inputs_[k];
      const int col = kPlanStateDim + input;
      double slope_a = 1.0, slope_b = 1.0, du = 0.0;
      if (values && input == 2 && motor_) {  // dT = T(t_p s) (a(A) - 1)
        const Jet<3> rate = thrust_rate_jet(z, j, propulsion);
        emit(r, kStride * j + col, rate.g[0]);
        emit(r, kStride * (j + 1) + col, rate.g[1]);
        emit(r, tf_index(), rate.g[2]);
        continue;
      }
      if (values && input < 2) {
        du = b[col] - a[col];
      } else if (values) {  // dT = T (a(A) - 1)
        slope_a = thrust * factor_of_square(a[kAmplitudeSquared], factor_).slope;
        slope_b = thrust * factor_of_square(b[kAmplitudeSquared], factor_).slope;
        du = thrust_increment(b[kAmplitudeSquared], problem_, factor_) - thrust_increment(a[kAmplitudeSquared], problem_, factor_);
      }
      emit(r, kStride * j + col, -slope_a / tf);
      emit(r, kStride * (j + 1) + col, slope_b / tf);
      emit(r, tf_index(), -du / (tf * tf));
    }
  }
  const int last = kStride * (points_ - 1);
  for (std::size_t k = 0; k < touchdown_rows_.size(); ++k) {
    const Touchdown& t = touchdown_[touchdown_rows_[k]];
    emit(touchdown_row0_ + k, last + t.a, values ? 2.0 * (z[last + t.a] - t.center_a) : 0.0);
    emit(touchdown_row0_ + k, last + t.b, values ? 2.0 * (z[last + t.b] - t.center_b) : 0.0);
  }
  if (motor_) {  // x_0 - coast(t_ign); w is constant on the coast
    const PlanState rate = values ? coast_point(problem_, z[ignition_index()]).rate : PlanState::Zero();
    for (int i = 0; i < kPlanStateDim; ++i) {
      emit(coast_row0_ + i, i, 1.0);
      if (i < plan_state::kWx) emit(coast_row0_ + i, ignition_index(), -rate[i]);
    }
  }
}

void Transcription::jacobian_structure(int* rows, int* cols) const {
  int k = 0;
  walk_jacobian(nullptr, nullptr, [&](int r, int c, double) {
    rows[k] = r;
    cols[k] = c;
    ++k;
  });
}

void Transcription::jacobian_values(const double* z, double* values, const PointValues* points) const {
  int k = 0;
  walk_jacobian(z, points, [&](int, int, double value) { values[k++] = value; });
}

// Per point: the Lagrangian's dynamics part is tf W_j . f(z_j) with W_j gathered from the
// defect multipliers, so its block is tf d2(W_j . f) on the curved variables and its tf row
// is W_j^T df/dz_j; the path rows, the effort, the dT rates and the touchdown rows add theirs.
// With a motor f_j is f(z_j, P(tf s_j)): d2/dz dtf gains tf s H_z,tau and d2/dtf2 is
// 2 s g_tau + tf s^2 H_tau,tau, for the dynamics and the effort alike; the coast rows add
// -lambda . coast'' on t_ign.
template <class Emit>
void Transcription::walk_hessian(const double* z, double sigma, const double* lambda, const PointValues* points,
                                 Emit&& emit) const {
  const bool values = z != nullptr;
  PointValues local;
  const CachedPoints cache = values ? cached_points(z, points, true, &local) : CachedPoints{};
  const double n = segments_;
  const std::vector<PlanState> weights =
      values ? defect_weights<PlanState>(lambda, segments_, hermite_simpson_, points_) : std::vector<PlanState>();
  const double tf = values ? z[tf_index()] : 1.0;
  const double we = effort_weight() * sigma;
  const double thrust = problem_.vehicle.thrust;
  const double dmax = problem_.vehicle.delta_max;
  const int d = jet_dim();
  const std::vector<PropulsionDerivatives> propulsion = values ? point_propulsion(tf) : std::vector<PropulsionDerivatives>();
  using Block = Eigen::Matrix<double, kStride, kStride>;
  using Row = Eigen::Matrix<double, kStride, 1>;
  double tf_tf = 0.0;
  for (int j = 0; j < points_; ++j) {
    Block block = Block::Zero();
    Row tf_row = Row::Zero();
    const bool last = j == points_ - 1;
    if (values) {
      const PointVariables<InputJet> p = point_input_jets(z, j);
      const double* record = cache.jets + point_record(d) * j;
      const double s = point_fraction(j);  // tau_j = tf s
      const MotorMatrix wh = weighted_hessian(record, weights[j], d);
      CurvedMatrix curved = tf * wh.topLeftCorner<kCurvedCount, kCurvedCount>();
      tf_row = dynamics_jacobian(record, d).transpose() * weights[j];
      if (motor_) {
        for (int c = 0; c < kCurvedCount; ++c) tf_row[kCurvedFirst + c] += tf * s * wh(kTauSlot, c);
        tf_tf += 2.0 * s * weights[j].dot(dynamics_tau_rate(record, d)) + tf * s * s * wh(kTauSlot, kTauSlot);
      }
      const double* mu_path = lambda + path_row0_ + kPathRows * j;
      add_on_inputs(mu_path[0] * mean_row(p, dmax).h + mu_path[1] * coupling_row(p, dmax).h +
                        mu_path[2] * tilt_row(p.x, tilt_bound_).h,
                    &curved);
      if (we != 0.0) {
        const double c = quadrature_weight(j) / n;
        const MotorInputJet l = effort_jet(z, j, propulsion[j]);
        add_on_inputs(we * c * tf * l.h, &curved);
        for (int k = 0; k < kInputJetCount; ++k) tf_row[kInputJetColumns[k]] += we * c * l.g[k];
        if (motor_) {
          for (int k = 0; k < kInputJetCount; ++k)
            tf_row[kInputJetColumns[k]] += we * c * tf * s * l.h(kInputTauSlot, k);
          tf_tf += we * c * (2.0 * s * l.g[kInputTauSlot] + tf * s * s * l.h(kInputTauSlot, kInputTauSlot));
        }
      }
      // Rate rows mu (u_{j+1} - u_j) / tf, with this point as the pair's second (j - 1) or first (j).
      for (int pair : {j - 1, j}) {
        if (pair < 0 || pair + 1 >= points_) continue;
        const double sign = pair == j ? -1.0 : 1.0;
        const double* a = z + kStride * pair;
        const double* b = a + kStride;
        for (std::size_t k = 0; k < rated_inputs_.size(); ++k) {
          const double mu = lambda[rate_row(pair, static_cast<int>(k))];
          const int input = rated_inputs_[k];
          if (input == 2 && motor_) {  // this point is the pair's first (slot 0) or second (1)
            const Jet<3> rate = thrust_rate_jet(z, pair, propulsion);
            const int e = pair == j ? 0 : 1;
            curved(kAmplitudeSquared - kCurvedFirst, kAmplitudeSquared - kCurvedFirst) += mu * rate.h(e, e);
            tf_row[kAmplitudeSquared] += mu * rate.h(2, e);
            if (pair == j) tf_tf += mu * rate.h(2, 2);
          } else if (input < 2) {
            tf_row[kPlanStateDim + input] += -sign * mu / (tf * tf);
            if (pair == j) tf_tf += 2.0 * mu * (b[kPlanStateDim + input] - a[kPlanStateDim + input]) / (tf * tf * tf);
          } else {
            const double sigma = z[kStride * j + kAmplitudeSquared];
            curved(kAmplitudeSquared - kCurvedFirst, kAmplitudeSquared - kCurvedFirst) +=
                sign * mu * thrust * factor_of_square(sigma, factor_).curvature / tf;
            tf_row[kAmplitudeSquared] += -sign * mu * thrust * factor_of_square(sigma, factor_).slope / (tf * tf);
            if (pair == j) {
              const double du = thrust_increment(b[kAmplitudeSquared], problem_, factor_) -
                                thrust_increment(a[kAmplitudeSquared], problem_, factor_);
              tf_tf += 2.0 * mu * du / (tf * tf * tf);
            }
          }
        }
      }
      block.bottomRightCorner<kCurvedCount, kCurvedCount>() = curved;
      for (std::size_t k = 0; last && k < touchdown_rows_.size(); ++k) {  // 2 mu on both diagonals
        const Touchdown& t = touchdown_[touchdown_rows_[k]];
        block(t.a, t.a) += 2.0 * lambda[touchdown_row0_ + k];
        block(t.b, t.b) += 2.0 * lambda[touchdown_row0_ + k];
      }
    }
    const int o = kStride * j;
    for (int a = kCurvedFirst; a < kStride; ++a)
      for (int b = kCurvedFirst; b <= a; ++b) emit(o + a, o + b, block(a, b));
    if (last)
      for (int c : {plan_state::kPx, plan_state::kPy, plan_state::kVx, plan_state::kVy}) emit(o + c, o + c, block(c, c));
    for (int c = 0; c < kStride; ++c) emit(tf_index(), o + c, tf_row[c]);
  }
  emit(tf_index(), tf_index(), tf_tf);
  if (motor_) {
    const PlanState curvature = values ? coast_point(problem_, z[ignition_index()]).curvature : PlanState::Zero();
    emit(ignition_index(), ignition_index(),
         values ? -Eigen::Map<const PlanState>(lambda + coast_row0_).dot(curvature) : 0.0);
  }
}

void Transcription::hessian_structure(int* rows, int* cols) const {
  int k = 0;
  walk_hessian(nullptr, 0.0, nullptr, nullptr, [&](int r, int c, double) {
    rows[k] = r;
    cols[k] = c;
    ++k;
  });
}

void Transcription::hessian_values(const double* z, double sigma, const double* lambda, double* values,
                                   const PointValues* points) const {
  int k = 0;
  walk_hessian(z, sigma, lambda, points, [&](int, int, double value) { values[k++] = value; });
}

}  // namespace unthrottled::spatial
