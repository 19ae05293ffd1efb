// The exact sparse Jacobian of the constraints and Hessian of the Lagrangian of the
// transcription (planner/transcription.h), walked in a fixed order for structure and values.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/planner/transcription.h"
#include "unthrottled/planner/collocation_scheme_detail.h"
#include "unthrottled/planner/transcription_detail.h"

namespace unthrottled {

using namespace planner_detail;  // NOLINT: the layout helpers of transcription_detail.h

void Transcription::find_structure() {
  // The full jet at a generic point (no special zeros): every entry that can be nonzero is.
  const PropulsionDerivatives p = motor_ ? generic_propulsion() : constant_propulsion(problem_.vehicle);
  const StateT<MotorJet> fj =
      full_jet_dynamics(generic_state(), generic_input(), problem_.vehicle, p);
  auto curved = [this](int c) {
    return c == kTau ? motor_.has_value() : std::find(std::begin(kCurved), std::end(kCurved), c) != std::end(kCurved);
  };
  Eigen::Matrix<bool, kStride, kStride> hessian_mask = Eigen::Matrix<bool, kStride, kStride>::Constant(false);
  Eigen::Matrix<bool, kStride, 1> tf_row_mask = Eigen::Matrix<bool, kStride, 1>::Constant(false);
  for (int i = 0; i < kStateDim; ++i) {
    jacobian_columns_[i].clear();
    for (int c = 0; c < kStride; ++c) {
      if (fj[i].g[c] != 0.0) jacobian_columns_[i].push_back(c), tf_row_mask[c] = true;
    }
    for (int r = 0; r < kMotorJetDim; ++r)
      for (int c = 0; c < kMotorJetDim; ++c) {
        if (fj[i].h(r, c) == 0.0 || (!motor_ && (r == kTau || c == kTau))) continue;
        if (!curved(r) || !curved(c))
          throw std::logic_error("planner: the averaged dynamics are curved in a variable the "
                                 "Hessian's jets do not seed");
        if (r < kStride && c < kStride) hessian_mask(r, c) = true;
        if (r == kTau && c < kStride) tf_row_mask[c] = true;  // d2 f / dtau d[x, u]
      }
  }
  hessian_mask(kDb, kDb) = true;                    // effort objective and coupling
  hessian_mask(kDt, kDt) = true;                    // effort objective
  hessian_mask(state::kTheta, state::kTheta) = true;  // attitude term of the effort
  hessian_entries_.clear();
  for (int r = 0; r < kStride; ++r)
    for (int c = 0; c <= r; ++c)
      if (hessian_mask(r, c) || hessian_mask(c, r)) hessian_entries_.push_back({r, c});
  tf_row_columns_.clear();
  for (int c = 0; c < kStride; ++c)  // the inputs: rate rows and effort terms
    if (tf_row_mask[c] || c >= kStateDim) tf_row_columns_.push_back(c);

  jacobian_nonzeros_ = 0;
  walk_jacobian(nullptr, nullptr, [this](int, int, double) { ++jacobian_nonzeros_; });
  hessian_nonzeros_ = 0;
  walk_hessian(nullptr, nullptr, 0.0, nullptr, [this](int, int, double) { ++hessian_nonzeros_; });
}

// Visits every Jacobian entry in a fixed order, emit(row, col, value). With z == nullptr
// only the structure is wanted and values are 0.
template <class Emit>
void Transcription::walk_jacobian(const double* z, const PointValues* points, Emit&& emit) const {
  const bool values = z != nullptr;
  PointValues own;
  if (values && !points) {
    evaluate_points(z, true, &own);
    points = &own;
  }
  const JacobianBlock zero_block = JacobianBlock::Zero();
  const State zero_state = State::Zero();
  auto jac = [&](int point) -> const JacobianBlock& {
    return values ? points->jacobian[point] : zero_block;
  };
  auto f = [&](int point) -> const State& { return values ? points->f[point] : zero_state; };
  const double tf = values ? z[tf_index()] : 1.0;
  const double h = tf / segments_;
  const int n_tf = tf_index();
  using Term = DefectTerm;
  auto defect_row = [&](int row, int i, const Term* terms, int count, double tf_derivative) {
    emit_defect_columns(
        row, i, terms, count, h, kStride, jacobian_columns_[i],
        [&](int point, int c) { return jac(point)(i, c); }, emit);
    if (motor_ && values) {  // f_p depends on tf through tau_p = tf s_p
      for (int t = 0; t < count; ++t)
        tf_derivative += terms[t].f_coefficient * h * point_fraction(terms[t].point) *
                         points->f_tau[terms[t].point][i];
    }
    emit(row, n_tf, tf_derivative);
  };
  const double n = segments_;
  for (int k = 0; k < segments_; ++k) {
    if (hermite_simpson_) {
      const int a = 2 * k, m = a + 1, b = a + 2;
      const Term simpson[3] = {{a, -1.0 / 6.0, -1.0}, {m, -4.0 / 6.0, 0.0}, {b, -1.0 / 6.0, 1.0}};
      const Term hermite[3] = {{a, -1.0 / 8.0, -0.5}, {m, 0.0, 1.0}, {b, 1.0 / 8.0, -0.5}};
      for (int i = 0; i < kStateDim; ++i)
        defect_row(12 * k + i, i, simpson, 3, -(f(a)[i] + 4.0 * f(m)[i] + f(b)[i]) / (6.0 * n));
      for (int i = 0; i < kStateDim; ++i)
        defect_row(12 * k + 6 + i, i, hermite, 3, -(f(a)[i] - f(b)[i]) / (8.0 * n));
    } else {
      const int a = k, b = k + 1;
      const Term trapezoid[2] = {{a, -0.5, -1.0}, {b, -0.5, 1.0}};
      for (int i = 0; i < kStateDim; ++i)
        defect_row(6 * k + i, i, trapezoid, 2, -(f(a)[i] + f(b)[i]) / (2.0 * n));
    }
  }
  const Vehicle& v = problem_.vehicle;
  const ThrustFactorModel model = problem_.thrust_factor_model;
  for (int j = 0; j < points_; ++j) {
    const double db = values ? z[kStride * j + kDb] : 0.0;
    const double thrust = values ? points->propulsion[j].thrust : 0.0;
    const int r = coupling_row0_ + 2 * j;
    emit(r, kStride * j + kDb, -thrust * thrust_factor_derivative(v.delta_max - db, model));
    emit(r, kStride * j + kDt, -1.0);
    emit(r + 1, kStride * j + kDb, thrust * thrust_factor_derivative(v.delta_max + db, model));
    emit(r + 1, kStride * j + kDt, -1.0);
    if (motor_) {  // T(tau_j) (a - 1) with tau_j = tf s_j
      const double dthrust = values ? points->propulsion[j].thrust_rate * point_fraction(j) : 0.0;
      emit(r, n_tf, dthrust * (thrust_factor(v.delta_max - db, model) - 1.0));
      emit(r + 1, n_tf, dthrust * (thrust_factor(v.delta_max + db, model) - 1.0));
    }
  }
  for (int j = 0; j + 1 < points_; ++j) {
    for (std::size_t k = 0; k < rated_inputs_.size(); ++k) {
      const int r = rate_row(j, static_cast<int>(k));
      const int col = kStateDim + rated_inputs_[k];
      const double du = values ? z[kStride * (j + 1) + col] - z[kStride * j + col] : 0.0;
      emit(r, kStride * j + col, -1.0 / tf);
      emit(r, kStride * (j + 1) + col, 1.0 / tf);
      emit(r, n_tf, -du / (tf * tf));
    }
  }
  if (problem_.settings.glide_slope) {
    for (int j = 0; j < points_; ++j) {
      const int r = glide_row0_ + 2 * j;
      emit(r, kStride * j + state::kPx, -glide_tan_);
      emit(r, kStride * j + state::kPz, 1.0);
      emit(r + 1, kStride * j + state::kPx, glide_tan_);
      emit(r + 1, kStride * j + state::kPz, 1.0);
    }
  }
  if (motor_) {
    for (int i = 0; i < kStateDim; ++i) emit(coast_row0_ + i, i, 1.0);
    const State rate = values ? ballistic_rate(problem_.initial_state, z[ignition_index()], v.gravity)
                              : State::Zero();
    for (int i : kCoastTimeRows) emit(coast_row0_ + i, ignition_index(), -rate[i]);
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

void Transcription::jacobian_values(const double* z, double* values,
                                    const PointValues* points) const {
  int k = 0;
  walk_jacobian(z, points, [&](int, int, double value) { values[k++] = value; });
}

// Per point: the Lagrangian's dynamics part is tf * W_p . f(z_p) with W_p gathered from
// the defect multipliers, so its Hessian block is tf * d2(W_p . f) (on the curved variables
// alone) and its tf row is d(W_p . f)/dz_p = W_p^T df/dz_p. Coupling and effort add to the
// input and pitch diagonal.
template <class Emit>
void Transcription::walk_hessian(const double* z, const PointValues* points, double sigma,
                                 const double* lambda, Emit&& emit) const {
  const bool values = z != nullptr;
  PointValues own;
  if (values && (!points || points->jacobian.empty())) {
    evaluate_points(z, true, &own);
    points = &own;
  }
  const double n = segments_;
  const std::vector<State> weights =
      values ? defect_weights<State>(lambda, segments_, hermite_simpson_, points_) : std::vector<State>();
  const Vehicle& v = problem_.vehicle;
  const ThrustFactorModel model = problem_.thrust_factor_model;
  const double tf = values ? z[tf_index()] : 1.0;
  const double we = effort_weight() * sigma;
  // Rate rows mu (u_{j+1} - u_j) / tf: d2/du_{j+1} dtf = -mu / tf^2, d2/du_j dtf = +mu / tf^2,
  // d2/dtf^2 = 2 mu (u_{j+1} - u_j) / tf^3.
  std::vector<Input> rate_tf_row(values ? points_ : 0, Input::Zero());
  double tf_tf = 0.0;
  if (values) {
    for (int j = 0; j + 1 < points_; ++j) {
      for (std::size_t k = 0; k < rated_inputs_.size(); ++k) {
        const int i = rated_inputs_[k];
        const double mu = lambda[rate_row(j, static_cast<int>(k))];
        const double du = z[kStride * (j + 1) + kStateDim + i] - z[kStride * j + kStateDim + i];
        rate_tf_row[j + 1][i] -= mu / (tf * tf);
        rate_tf_row[j][i] += mu / (tf * tf);
        tf_tf += 2.0 * mu * du / (tf * tf * tf);
      }
    }
  }
  const double w0 = problem_.settings.effort_weights[0], w1 = thrust_weight();
  const double wa = problem_.settings.attitude_weight;
  using Block = Eigen::Matrix<double, kStride, kStride>;
  using Row = Eigen::Matrix<double, kStride, 1>;
  for (int j = 0; j < points_; ++j) {
    Block block = Block::Zero();
    Row tf_row = Row::Zero();
    if (values) {
      const State x = state_of(z, j);
      const Input u = input_of(z, j);
      const PropulsionDerivatives& p = points->propulsion[j];
      const ThrustTarget target = thrust_target(p);
      const Input du(u[0], u[1] - target.value);
      const double s = point_fraction(j);  // tau_j = tf s
      // tf W.f(z, P(tf s)): d2/dz2 = tf H_zz, d2/dz dtf = g_z + tf s H_z,tau,
      // d2/dtf2 = 2 s g_tau + tf s^2 H_tau,tau (tau terms with a motor only).
      // The jets seed tau only with a motor (one slot fewer, 9 Hessian entries instead of 16).
      const auto curved_block = [&](const auto& wf) {
        for (int a = 0; a < kCurvedCount; ++a)
          for (int b = 0; b < kCurvedCount; ++b) block(kCurved[a], kCurved[b]) = tf * wf.h(a, b);
      };
      tf_row = points->jacobian[j].transpose() * weights[j];
      if (motor_) {
        const MotorCurvedJet wf = weighted_curved_dynamics<MotorCurvedJet>(x, u, weights[j], v, p);
        curved_block(wf);
        for (int a = 0; a < kCurvedCount; ++a) tf_row[kCurved[a]] += tf * s * wf.h(kTauSlot, a);
        tf_tf += 2.0 * s * wf.g[kTauSlot] + tf * s * s * wf.h(kTauSlot, kTauSlot);
      } else {
        curved_block(weighted_curved_dynamics<CurvedJet>(x, u, weights[j], v, p));
      }
      tf_row.tail<kInputDim>() += rate_tf_row[j];
      const double mu0 = lambda[coupling_row0_ + 2 * j], mu1 = lambda[coupling_row0_ + 2 * j + 1];
      block(kDb, kDb) += p.thrust * (mu0 * thrust_factor_second_derivative(v.delta_max - u[0], model) +
                                     mu1 * thrust_factor_second_derivative(v.delta_max + u[0], model));
      if (motor_) {  // coupling T(tf s) (a(delta_max -/+ delta_bar) - 1) - dT
        tf_row[kDb] += p.thrust_rate * s *
                       (-mu0 * thrust_factor_derivative(v.delta_max - u[0], model) +
                        mu1 * thrust_factor_derivative(v.delta_max + u[0], model));
        tf_tf += p.thrust_curvature * s * s *
                 (mu0 * (thrust_factor(v.delta_max - u[0], model) - 1.0) +
                  mu1 * (thrust_factor(v.delta_max + u[0], model) - 1.0));
      }
      if (we != 0.0) {
        const double c = quadrature_weight(j) / n;
        block(kDb, kDb) += we * c * tf * 2.0 * w0;
        block(kDt, kDt) += we * c * tf * 2.0 * w1;
        block(state::kTheta, state::kTheta) += we * c * tf * 2.0 * wa;
        tf_row[state::kTheta] += we * c * 2.0 * wa * x[state::kTheta];
        tf_row[kDb] += we * c * 2.0 * w0 * du[0];
        tf_row[kDt] += we * c * 2.0 * w1 * du[1];
        if (motor_) {
          // tf c w1 e^2 with e = dT - r(tf s): e' = -r' s, e'' = -r'' s^2.
          const double e1 = -target.rate * s, e2 = -target.curvature * s * s;
          tf_row[kDt] += we * c * tf * 2.0 * w1 * e1;
          tf_tf += we * c * 2.0 * w1 * (2.0 * du[1] * e1 + tf * (e1 * e1 + du[1] * e2));
        }
      }
    }
    for (const auto& [r, c] : hessian_entries_) emit(kStride * j + r, kStride * j + c, block(r, c));
    for (int c : tf_row_columns_) emit(tf_index(), kStride * j + c, tf_row[c]);
  }
  emit(tf_index(), tf_index(), tf_tf);
  if (motor_) {  // coast row on pz: -(pz + vz t - g t^2 / 2), second derivative +g
    emit(ignition_index(), ignition_index(),
         values ? lambda[coast_row0_ + state::kPz] * v.gravity : 0.0);
  }
}

void Transcription::hessian_structure(int* rows, int* cols) const {
  int k = 0;
  walk_hessian(nullptr, nullptr, 0.0, nullptr, [&](int r, int c, double) {
    rows[k] = r;
    cols[k] = c;
    ++k;
  });
}

void Transcription::hessian_values(const double* z, double sigma, const double* lambda,
                                   double* values, const PointValues* points) const {
  int k = 0;
  walk_hessian(z, points, sigma, lambda, [&](int, int, double value) { values[k++] = value; });
}

}  // namespace unthrottled
