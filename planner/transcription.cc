#include "planner/transcription.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "planner/second_order.h"
#include "sim/dynamics.h"

namespace unthrottled {
namespace {

using planner_detail::Jet2;
using JacobianBlock = Eigen::Matrix<double, kStateDim, Transcription::kStride>;

constexpr int kDb = kStateDim + input::kDeltaBar;        // local index of delta_bar
constexpr int kDt = kStateDim + input::kThrustIncrement;  // local index of dT

State state_of(const double* z, int point) {
  return Eigen::Map<const State>(z + Transcription::kStride * point);
}
Input input_of(const double* z, int point) {
  return Eigen::Map<const Input>(z + Transcription::kStride * point + kStateDim);
}

std::string format(const char* pattern, double a, double b = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

// A generic point (no special values) at which the sparsity patterns are read off.
State generic_state() { return (State() << 0.31, 0.72, 0.23, -0.41, 0.13, 0.27).finished(); }
Input generic_input() { return Input(0.07, -0.53); }

// w . f(x, u) with its gradient and Hessian over [x, u].
Jet2 weighted_dynamics(const State& x, const Input& u, const State& w, const Vehicle& v) {
  StateT<Jet2> xj;
  InputT<Jet2> uj;
  for (int i = 0; i < kStateDim; ++i) xj[i] = Jet2::variable(x[i], i);
  for (int i = 0; i < kInputDim; ++i) uj[i] = Jet2::variable(u[i], kStateDim + i);
  const StateT<Jet2> f = averaged_dynamics<Jet2>(xj, uj, v);
  Jet2 sum;
  for (int i = 0; i < kStateDim; ++i)
    if (w[i] != 0.0) sum = sum + f[i] * w[i];
  return sum;
}

}  // namespace

double thrust_factor_second_derivative(double amplitude, ThrustFactorModel model) {
  if (model == ThrustFactorModel::kBessel) {
    // J0'' = -J0 + J1(A)/A, with J1(A)/A -> 1/2 - A^2/16 near 0.
    const double a = amplitude;
    const double j1_over_a =
        std::abs(a) < 1e-4 ? 0.5 - a * a / 16.0 : std::cyl_bessel_j(1.0, std::abs(a)) / std::abs(a);
    return -std::cyl_bessel_j(0.0, std::abs(a)) + j1_over_a;
  }
  return -0.5 * std::cos(amplitude);
}

Transcription::Transcription(const PlanProblem& problem) : problem_(problem) {
  const PlannerSettings& s = problem_.settings;
  if (s.segments < 1) throw std::invalid_argument("planner: segments must be >= 1");
  if (!(s.tf_min > 0.0 && s.tf_min <= s.tf_max))
    throw std::invalid_argument("planner: need 0 < tf_min <= tf_max");
  hermite_simpson_ = s.transcription == TranscriptionMethod::kHermiteSimpson;
  segments_ = s.segments;
  points_ = hermite_simpson_ ? 2 * segments_ + 1 : segments_ + 1;
  thrust_increment_min_ = unthrottled::thrust_increment_min(
      problem_.vehicle.thrust, problem_.vehicle.delta_max, problem_.thrust_factor_model);
  rate_max_ = Eigen::Vector2d(problem_.delta_bar_rate_max(), problem_.thrust_increment_rate_max());
  if (s.glide_slope) glide_tan_ = std::tan(*s.glide_slope);
  hover_ = hover_input(problem_.vehicle);

  coupling_row0_ = segments_ * (hermite_simpson_ ? 2 * kStateDim : kStateDim);
  rate_row0_ = coupling_row0_ + 2 * points_;
  glide_row0_ = rate_row0_ + kInputDim * (points_ - 1);
  constraints_ = glide_row0_ + (s.glide_slope ? 2 * points_ : 0);

  StateMatrix a;
  InputMatrix b;
  averaged_dynamics_jacobian(generic_state(), generic_input(), problem_.vehicle, &a, &b);
  jacobian_mask_.leftCols<kStateDim>() = a.array() != 0.0;
  jacobian_mask_.rightCols<kInputDim>() = b.array() != 0.0;
  hessian_mask_.setConstant(false);
  for (int i = 0; i < kStateDim; ++i) {
    State w = State::Zero();
    w[i] = 1.0;
    const Jet2 j = weighted_dynamics(generic_state(), generic_input(), w, problem_.vehicle);
    hessian_mask_ = hessian_mask_.array() || (j.h.array() != 0.0);
  }
  hessian_mask_(kDb, kDb) = true;  // effort objective and coupling
  hessian_mask_(kDt, kDt) = true;  // effort objective
  hessian_mask_(state::kTheta, state::kTheta) = true;  // attitude term of the effort
  for (int j = 0; j < kStride; ++j)
    tf_row_mask_[j] = jacobian_mask_.col(j).any() || j >= kStateDim;

  jacobian_nonzeros_ = 0;
  walk_jacobian(nullptr, [this](int, int, double) { ++jacobian_nonzeros_; });
  hessian_nonzeros_ = 0;
  walk_hessian(nullptr, 0.0, nullptr, [this](int, int, double) { ++hessian_nonzeros_; });
}

double PlanProblem::delta_bar_rate_max() const {
  if (settings.delta_bar_rate_max) return *settings.delta_bar_rate_max;
  return 2.0 * vehicle.delta_max * nu_hz;  // range [-delta_max, delta_max] once per period
}

double PlanProblem::thrust_increment_rate_max() const {
  if (settings.thrust_increment_rate_max) return *settings.thrust_increment_rate_max;
  return -unthrottled::thrust_increment_min(vehicle.thrust, vehicle.delta_max,
                                            thrust_factor_model) * nu_hz;
}

double Transcription::time_weight() const {
  const PlannerSettings& s = problem_.settings;
  switch (s.objective) {
    case PlanObjective::kMinTime: return 1.0;
    case PlanObjective::kMinEffort: return 0.0;
    case PlanObjective::kWeightedSum: return s.time_weight;
  }
  return 1.0;
}

double Transcription::effort_weight() const {
  const PlannerSettings& s = problem_.settings;
  switch (s.objective) {
    case PlanObjective::kMinTime: return s.regularization;
    case PlanObjective::kMinEffort: return 1.0;
    case PlanObjective::kWeightedSum: return s.effort_weight;
  }
  return 0.0;
}

double Transcription::quadrature_weight(int j) const {
  if (hermite_simpson_) {
    if (j % 2 == 1) return 4.0 / 6.0;
    return (j == 0 || j == points_ - 1) ? 1.0 / 6.0 : 2.0 / 6.0;
  }
  return (j == 0 || j == points_ - 1) ? 0.5 : 1.0;
}

void Transcription::variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  const PlannerSettings& s = problem_.settings;
  const Vehicle& v = problem_.vehicle;
  lower->setConstant(variables(), -kInfinity);
  upper->setConstant(variables(), kInfinity);
  for (int j = 0; j < points_; ++j) {
    const int o = kStride * j;
    (*lower)[o + state::kPz] = 0.0;
    (*lower)[o + state::kTheta] = -s.theta_max;
    (*upper)[o + state::kTheta] = s.theta_max;
    (*lower)[o + kDb] = -v.delta_max;
    (*upper)[o + kDb] = v.delta_max;
    (*lower)[o + kDt] = thrust_increment_min_;
    (*upper)[o + kDt] = 0.0;
  }
  for (int i = 0; i < kStateDim; ++i) (*lower)[i] = (*upper)[i] = problem_.initial_state[i];
  const int f = kStride * (points_ - 1);
  (*lower)[f + state::kPx] = s.target_px - s.px_tolerance;
  (*upper)[f + state::kPx] = s.target_px + s.px_tolerance;
  (*lower)[f + state::kPz] = (*upper)[f + state::kPz] = 0.0;
  (*lower)[f + state::kVx] = -s.vx_tolerance;
  (*upper)[f + state::kVx] = s.vx_tolerance;
  (*lower)[f + state::kVz] = s.touchdown_vz_min;
  (*upper)[f + state::kVz] = s.touchdown_vz_max;
  (*lower)[f + state::kTheta] = -s.theta_tolerance;
  (*upper)[f + state::kTheta] = s.theta_tolerance;
  (*lower)[f + state::kQ] = -s.q_tolerance;
  (*upper)[f + state::kQ] = s.q_tolerance;
  (*lower)[tf_index()] = s.tf_min;
  (*upper)[tf_index()] = s.tf_max;
}

void Transcription::constraint_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  lower->setZero(constraints_);
  upper->setZero(constraints_);
  for (int r = coupling_row0_; r < rate_row0_; ++r) (*lower)[r] = -kInfinity;
  for (int r = rate_row0_; r < glide_row0_; ++r) {
    const double bound = rate_max_[(r - rate_row0_) % kInputDim] / (points_ - 1);
    (*lower)[r] = -bound;
    (*upper)[r] = bound;
  }
  for (int r = glide_row0_; r < constraints_; ++r) (*upper)[r] = kInfinity;
}

double Transcription::objective(const double* z) const {
  const double tf = z[tf_index()];
  const double we = effort_weight();
  double effort = 0.0;
  if (we != 0.0) {
    const Input& w = problem_.settings.effort_weights;
    const double wa = problem_.settings.attitude_weight;
    for (int j = 0; j < points_; ++j) {
      const Input u = input_of(z, j) - hover_;
      const double theta = z[kStride * j + state::kTheta];
      effort += quadrature_weight(j) *
                (w[0] * u[0] * u[0] + w[1] * u[1] * u[1] + wa * theta * theta);
    }
    effort *= tf / segments_;
  }
  return time_weight() * tf + we * effort;
}

void Transcription::objective_gradient(const double* z, double* gradient) const {
  std::fill(gradient, gradient + variables(), 0.0);
  const double tf = z[tf_index()];
  const double we = effort_weight();
  double d_tf = time_weight();
  if (we != 0.0) {
    const Input& w = problem_.settings.effort_weights;
    const double wa = problem_.settings.attitude_weight;
    for (int j = 0; j < points_; ++j) {
      const Input u = input_of(z, j) - hover_;
      const double theta = z[kStride * j + state::kTheta];
      const double c = quadrature_weight(j) / segments_;
      d_tf += we * c * (w[0] * u[0] * u[0] + w[1] * u[1] * u[1] + wa * theta * theta);
      gradient[kStride * j + kDb] = we * c * tf * 2.0 * w[0] * u[0];
      gradient[kStride * j + kDt] = we * c * tf * 2.0 * w[1] * u[1];
      gradient[kStride * j + state::kTheta] = we * c * tf * 2.0 * wa * theta;
    }
  }
  gradient[tf_index()] = d_tf;
}

void Transcription::point_dynamics(const double* z, std::vector<State>* f,
                                   std::vector<JacobianBlock>* jac) const {
  f->resize(points_);
  if (jac) jac->resize(points_);
  for (int j = 0; j < points_; ++j) {
    const State x = state_of(z, j);
    const Input u = input_of(z, j);
    (*f)[j] = averaged_dynamics<double>(x, u, problem_.vehicle);
    if (jac) {
      StateMatrix a;
      InputMatrix b;
      averaged_dynamics_jacobian(x, u, problem_.vehicle, &a, &b);
      (*jac)[j].leftCols<kStateDim>() = a;
      (*jac)[j].rightCols<kInputDim>() = b;
    }
  }
}

void Transcription::constraint_values(const double* z, double* g) const {
  std::vector<State> f;
  point_dynamics(z, &f, nullptr);
  const double tf = z[tf_index()];
  const double h = tf / segments_;
  for (int k = 0; k < segments_; ++k) {
    if (hermite_simpson_) {
      const int a = 2 * k, m = a + 1, b = a + 2;
      const State simpson = state_of(z, b) - state_of(z, a) - h / 6.0 * (f[a] + 4.0 * f[m] + f[b]);
      const State hermite = state_of(z, m) - 0.5 * (state_of(z, a) + state_of(z, b)) -
                            h / 8.0 * (f[a] - f[b]);
      Eigen::Map<State>(g + 12 * k) = simpson;
      Eigen::Map<State>(g + 12 * k + 6) = hermite;
    } else {
      const int a = k, b = k + 1;
      Eigen::Map<State>(g + 6 * k) = state_of(z, b) - state_of(z, a) - h / 2.0 * (f[a] + f[b]);
    }
  }
  const Vehicle& v = problem_.vehicle;
  const ThrustFactorModel model = problem_.thrust_factor_model;
  for (int j = 0; j < points_; ++j) {
    const Input u = input_of(z, j);
    g[coupling_row0_ + 2 * j] =
        v.thrust * thrust_factor(v.delta_max - u[0], model) - v.thrust - u[1];
    g[coupling_row0_ + 2 * j + 1] =
        v.thrust * thrust_factor(v.delta_max + u[0], model) - v.thrust - u[1];
  }
  for (int j = 0; j + 1 < points_; ++j) {
    const Input du = input_of(z, j + 1) - input_of(z, j);
    for (int i = 0; i < kInputDim; ++i) g[rate_row0_ + kInputDim * j + i] = du[i] / tf;
  }
  if (problem_.settings.glide_slope) {
    for (int j = 0; j < points_; ++j) {
      const State x = state_of(z, j);
      const double dx = x[state::kPx] - problem_.settings.target_px;
      g[glide_row0_ + 2 * j] = x[state::kPz] - glide_tan_ * dx;
      g[glide_row0_ + 2 * j + 1] = x[state::kPz] + glide_tan_ * dx;
    }
  }
}

// Visits every Jacobian entry in a fixed order, emit(row, col, value). With z == nullptr
// only the structure is wanted and values are 0.
template <class Emit>
void Transcription::walk_jacobian(const double* z, Emit&& emit) const {
  std::vector<State> f;
  std::vector<JacobianBlock> jac;
  const bool values = z != nullptr;
  double tf = 1.0;
  if (values) {
    point_dynamics(z, &f, &jac);
    tf = z[tf_index()];
  } else {
    f.assign(points_, State::Zero());
    jac.assign(points_, JacobianBlock::Zero());
  }
  const double h = tf / segments_;
  const int n_tf = tf_index();
  struct Term {
    int point;
    double f_coefficient;   // times h J_p
    double identity;        // coefficient of x_p itself
  };
  auto defect_row = [&](int row, int i, const Term* terms, int count, double tf_derivative) {
    for (int t = 0; t < count; ++t) {
      const Term& term = terms[t];
      for (int j = 0; j < kStride; ++j) {
        const bool on_identity = j == i && term.identity != 0.0;
        const bool on_dynamics = term.f_coefficient != 0.0 && jacobian_mask_(i, j);
        if (!on_identity && !on_dynamics) continue;
        double value = 0.0;
        if (on_dynamics) value += term.f_coefficient * h * jac[term.point](i, j);
        if (on_identity) value += term.identity;
        emit(row, kStride * term.point + j, value);
      }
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
        defect_row(12 * k + i, i, simpson, 3, -(f[a][i] + 4.0 * f[m][i] + f[b][i]) / (6.0 * n));
      for (int i = 0; i < kStateDim; ++i)
        defect_row(12 * k + 6 + i, i, hermite, 3, -(f[a][i] - f[b][i]) / (8.0 * n));
    } else {
      const int a = k, b = k + 1;
      const Term trapezoid[2] = {{a, -0.5, -1.0}, {b, -0.5, 1.0}};
      for (int i = 0; i < kStateDim; ++i)
        defect_row(6 * k + i, i, trapezoid, 2, -(f[a][i] + f[b][i]) / (2.0 * n));
    }
  }
  const Vehicle& v = problem_.vehicle;
  const ThrustFactorModel model = problem_.thrust_factor_model;
  for (int j = 0; j < points_; ++j) {
    const double db = values ? z[kStride * j + kDb] : 0.0;
    const int r = coupling_row0_ + 2 * j;
    emit(r, kStride * j + kDb, -v.thrust * thrust_factor_derivative(v.delta_max - db, model));
    emit(r, kStride * j + kDt, -1.0);
    emit(r + 1, kStride * j + kDb, v.thrust * thrust_factor_derivative(v.delta_max + db, model));
    emit(r + 1, kStride * j + kDt, -1.0);
  }
  for (int j = 0; j + 1 < points_; ++j) {
    for (int i = 0; i < kInputDim; ++i) {
      const int r = rate_row0_ + kInputDim * j + i;
      const int col = kStateDim + i;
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
}

void Transcription::jacobian_structure(int* rows, int* cols) const {
  int k = 0;
  walk_jacobian(nullptr, [&](int r, int c, double) {
    rows[k] = r;
    cols[k] = c;
    ++k;
  });
}

void Transcription::jacobian_values(const double* z, double* values) const {
  int k = 0;
  walk_jacobian(z, [&](int, int, double value) { values[k++] = value; });
}

// Per point: the Lagrangian's dynamics part is tf * W_p . f(z_p) with W_p gathered from
// the defect multipliers, so its Hessian block is tf * d2(W_p . f) and its tf row is
// d(W_p . f)/dz_p. Coupling and effort add to the input diagonal.
template <class Emit>
void Transcription::walk_hessian(const double* z, double sigma, const double* lambda,
                                 Emit&& emit) const {
  const bool values = z != nullptr;
  const double n = segments_;
  std::vector<State> weights(points_, State::Zero());
  if (values) {
    for (int k = 0; k < segments_; ++k) {
      if (hermite_simpson_) {
        const int a = 2 * k, m = a + 1, b = a + 2;
        const Eigen::Map<const State> ls(lambda + 12 * k), lh(lambda + 12 * k + 6);
        weights[a] += -ls / (6.0 * n) - lh / (8.0 * n);
        weights[m] += -4.0 * ls / (6.0 * n);
        weights[b] += -ls / (6.0 * n) + lh / (8.0 * n);
      } else {
        const Eigen::Map<const State> l(lambda + 6 * k);
        weights[k] += -l / (2.0 * n);
        weights[k + 1] += -l / (2.0 * n);
      }
    }
  }
  const Vehicle& v = problem_.vehicle;
  const ThrustFactorModel model = problem_.thrust_factor_model;
  const double tf = values ? z[tf_index()] : 1.0;
  const double we = effort_weight() * sigma;
  // Rate rows mu (u_{j+1} - u_j) / tf: d2/du_{j+1} dtf = -mu / tf^2, d2/du_j dtf = +mu / tf^2,
  // d2/dtf^2 = 2 mu (u_{j+1} - u_j) / tf^3.
  std::vector<Input> rate_tf_row(points_, Input::Zero());
  double tf_tf = 0.0;
  if (values) {
    for (int j = 0; j + 1 < points_; ++j) {
      for (int i = 0; i < kInputDim; ++i) {
        const double mu = lambda[rate_row0_ + kInputDim * j + i];
        const double du = z[kStride * (j + 1) + kStateDim + i] - z[kStride * j + kStateDim + i];
        rate_tf_row[j + 1][i] -= mu / (tf * tf);
        rate_tf_row[j][i] += mu / (tf * tf);
        tf_tf += 2.0 * mu * du / (tf * tf * tf);
      }
    }
  }
  const Input& w = problem_.settings.effort_weights;
  const double wa = problem_.settings.attitude_weight;
  for (int j = 0; j < points_; ++j) {
    Jet2::Hessian block = Jet2::Hessian::Zero();
    Jet2::Gradient tf_row = Jet2::Gradient::Zero();
    if (values) {
      const State x = state_of(z, j);
      const Input u = input_of(z, j);
      const Input du = u - hover_;
      const Jet2 wf = weighted_dynamics(x, u, weights[j], v);
      block = tf * wf.h;
      tf_row = wf.g;
      tf_row.tail<kInputDim>() += rate_tf_row[j];
      const double mu0 = lambda[coupling_row0_ + 2 * j], mu1 = lambda[coupling_row0_ + 2 * j + 1];
      block(kDb, kDb) += v.thrust * (mu0 * thrust_factor_second_derivative(v.delta_max - u[0], model) +
                                     mu1 * thrust_factor_second_derivative(v.delta_max + u[0], model));
      if (we != 0.0) {
        const double c = quadrature_weight(j) / n;
        block(kDb, kDb) += we * c * tf * 2.0 * w[0];
        block(kDt, kDt) += we * c * tf * 2.0 * w[1];
        block(state::kTheta, state::kTheta) += we * c * tf * 2.0 * wa;
        tf_row[state::kTheta] += we * c * 2.0 * wa * x[state::kTheta];
        tf_row[kDb] += we * c * 2.0 * w[0] * du[0];
        tf_row[kDt] += we * c * 2.0 * w[1] * du[1];
      }
    }
    for (int r = 0; r < kStride; ++r)
      for (int c = 0; c <= r; ++c)
        if (hessian_mask_(r, c) || hessian_mask_(c, r)) emit(kStride * j + r, kStride * j + c, block(r, c));
    for (int c = 0; c < kStride; ++c)
      if (tf_row_mask_[c]) emit(tf_index(), kStride * j + c, tf_row[c]);
  }
  emit(tf_index(), tf_index(), tf_tf);
}

void Transcription::hessian_structure(int* rows, int* cols) const {
  int k = 0;
  walk_hessian(nullptr, 0.0, nullptr, [&](int r, int c, double) {
    rows[k] = r;
    cols[k] = c;
    ++k;
  });
}

void Transcription::hessian_values(const double* z, double sigma, const double* lambda,
                                   double* values) const {
  int k = 0;
  walk_hessian(z, sigma, lambda, [&](int, int, double value) { values[k++] = value; });
}

namespace {
State lerp(const State& a, const State& b, double s) { return a + s * (b - a); }
Input lerp(const Input& a, const Input& b, double s) { return a + s * (b - a); }
}  // namespace

Eigen::VectorXd Transcription::initial_point(const GuessTrajectory& guess) const {
  if (guess.z.size() == variables()) return guess.z;
  const PlannerSettings& s = problem_.settings;
  if (guess.t.size() < 2 || guess.x.size() != guess.t.size() || guess.u.size() != guess.t.size())
    throw std::invalid_argument("initial guess needs at least 2 samples of t, x and u");
  const double duration = guess.t.back() - guess.t.front();
  const double tf = std::clamp(duration, s.tf_min, s.tf_max);
  Eigen::VectorXd z(variables());
  std::size_t i = 0;
  for (int j = 0; j < points_; ++j) {
    const double t = guess.t.front() + duration * j / (points_ - 1.0);
    while (i + 2 < guess.t.size() && guess.t[i + 1] < t) ++i;
    const double span = guess.t[i + 1] - guess.t[i];
    const double frac = span > 0.0 ? std::clamp((t - guess.t[i]) / span, 0.0, 1.0) : 0.0;
    z.segment<kStateDim>(kStride * j) = lerp(guess.x[i], guess.x[i + 1], frac);
    z.segment<kInputDim>(kStride * j + kStateDim) = lerp(guess.u[i], guess.u[i + 1], frac);
  }
  z.head<kStateDim>() = problem_.initial_state;
  z[tf_index()] = tf;
  return z;
}

PlannedTrajectory Transcription::trajectory(const double* z) const {
  PlannedTrajectory p;
  p.transcription = problem_.settings.transcription;
  p.segments = segments_;
  p.tf = z[tf_index()];
  for (int j = 0; j < points_; ++j) {
    p.t.push_back(p.tf * j / (points_ - 1.0));
    p.x.push_back(state_of(z, j));
    p.u.push_back(input_of(z, j));
    p.xdot.push_back(averaged_dynamics<double>(p.x.back(), p.u.back(), problem_.vehicle));
  }
  return p;
}

double Transcription::max_defect(const double* z) const {
  std::vector<double> g(constraints_);
  constraint_values(z, g.data());
  double worst = 0.0;
  for (int r = 0; r < coupling_row0_; ++r) worst = std::max(worst, std::abs(g[r]));
  return worst;
}

double Transcription::max_violation(const double* z, std::string* name) const {
  Eigen::VectorXd zl, zu, gl, gu;
  variable_bounds(&zl, &zu);
  constraint_bounds(&gl, &gu);
  std::vector<double> g(constraints_);
  constraint_values(z, g.data());
  double worst = 0.0;
  int worst_index = -1;
  bool worst_is_row = false;
  for (int i = 0; i < variables(); ++i) {
    const double e = std::max(zl[i] - z[i], z[i] - zu[i]);
    if (e > worst) worst = e, worst_index = i, worst_is_row = false;
  }
  for (int r = 0; r < constraints_; ++r) {
    const double e = std::max(gl[r] - g[r], g[r] - gu[r]);
    if (e > worst) worst = e, worst_index = r, worst_is_row = true;
  }
  if (name) {
    if (worst_index < 0) *name = "none";
    else *name = worst_is_row ? constraint_name(worst_index, z) : variable_name(worst_index, z);
  }
  return worst;
}

std::string Transcription::variable_name(int index, const double* z) const {
  if (index == tf_index()) return "final time tf in [tf_min, tf_max]";
  static const char* kInputNames[kInputDim] = {"delta_bar", "dT"};
  const int j = index / kStride, c = index % kStride;
  const std::string what = c < kStateDim ? kStateNames[c] : kInputNames[c - kStateDim];
  const double t = z ? z[tf_index()] * j / (points_ - 1.0) : 0.0;
  if (j == points_ - 1 && c < kStateDim) return "touchdown condition on " + what;
  if (j == 0 && c < kStateDim) return "initial " + what;
  return "bound on " + what + format(" at t = %.3f s", t);
}

std::string Transcription::constraint_name(int row, const double* z) const {
  const double tf = z ? z[tf_index()] : 0.0;
  if (row < coupling_row0_) {
    const int per_segment = hermite_simpson_ ? 12 : 6;
    const int k = row / per_segment, i = row % per_segment;
    const char* kind = !hermite_simpson_ ? "trapezoidal" : (i < 6 ? "Simpson" : "Hermite");
    return std::string(kind) + " dynamics defect on " + kStateNames[i % 6] +
           format(" in segment %.0f (t = %.3f s)", k, tf * k / segments_);
  }
  if (row < rate_row0_) {
    const int j = (row - coupling_row0_) / 2;
    return "amplitude coupling A(dT) + |delta_bar| <= delta_max" +
           format(" at t = %.3f s", tf * j / (points_ - 1.0));
  }
  if (row < glide_row0_) {
    const int j = (row - rate_row0_) / kInputDim, i = (row - rate_row0_) % kInputDim;
    return std::string(i == 0 ? "delta_bar" : "dT") + " rate bound" +
           format(" at t = %.3f s", tf * j / (points_ - 1.0));
  }
  const int j = (row - glide_row0_) / 2;
  return "glide-slope cone" + format(" at t = %.3f s", tf * j / (points_ - 1.0));
}

// -- PlannedTrajectory -------------------------------------------------------------------

namespace {
// Segment index k and fraction s in [0, 1] of time t.
void locate(const PlannedTrajectory& p, double t, int* k, double* s) {
  const double h = p.tf / p.segments;
  *k = std::clamp(static_cast<int>(std::floor(t / h)), 0, p.segments - 1);
  *s = std::clamp((t - *k * h) / h, 0.0, 1.0);
}
}  // namespace

State PlannedTrajectory::state_at(double time) const {
  int k;
  double s;
  locate(*this, time, &k, &s);
  const double h = tf / segments;
  const int a = transcription == TranscriptionMethod::kHermiteSimpson ? 2 * k : k;
  const int b = transcription == TranscriptionMethod::kHermiteSimpson ? a + 2 : a + 1;
  if (transcription == TranscriptionMethod::kHermiteSimpson) {
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * x[a] + (s3 - 2 * s2 + s) * h * xdot[a] +
           (-2 * s3 + 3 * s2) * x[b] + (s3 - s2) * h * xdot[b];
  }
  const double tau = s * h;
  return x[a] + tau * xdot[a] + tau * tau / (2.0 * h) * (xdot[b] - xdot[a]);
}

Input PlannedTrajectory::input_at(double time) const {
  int k;
  double s;
  locate(*this, time, &k, &s);
  if (transcription == TranscriptionMethod::kHermiteSimpson) {
    const int a = 2 * k;
    return 2.0 * (s - 0.5) * (s - 1.0) * u[a] - 4.0 * s * (s - 1.0) * u[a + 1] +
           2.0 * s * (s - 0.5) * u[a + 2];
  }
  return (1.0 - s) * u[k] + s * u[k + 1];
}

}  // namespace unthrottled
