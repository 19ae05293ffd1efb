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
using planner_detail::MotorJet;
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

constexpr int kTau = planner_detail::kJetDim;  // jet seed of the time since ignition

// f(x, u, P(tau)) as jets over [x, u, tau]: each component's value, gradient and Hessian.
StateT<MotorJet> motor_dynamics(const State& x, const Input& u, const Vehicle& v,
                                const PropulsionDerivatives& p) {
  StateT<MotorJet> xj;
  InputT<MotorJet> uj;
  for (int i = 0; i < kStateDim; ++i) xj[i] = MotorJet::variable(x[i], i);
  for (int i = 0; i < kInputDim; ++i) uj[i] = MotorJet::variable(u[i], kStateDim + i);
  const InstantPropulsion<MotorJet> pj{
      MotorJet::of_seed(kTau, p.thrust, p.thrust_rate, p.thrust_curvature),
      MotorJet::of_seed(kTau, p.mass, p.mass_rate, p.mass_curvature),
      MotorJet::of_seed(kTau, p.inertia, p.inertia_rate, p.inertia_curvature)};
  return averaged_dynamics<MotorJet, MotorJet>(xj, uj, v, pj);
}

MotorJet weighted_motor_dynamics(const State& x, const Input& u, const State& w,
                                 const Vehicle& v, const PropulsionDerivatives& p) {
  const StateT<MotorJet> f = motor_dynamics(x, u, v, p);
  MotorJet sum;
  for (int i = 0; i < kStateDim; ++i)
    if (w[i] != 0.0) sum = sum + f[i] * w[i];
  return sum;
}

// Generic propulsion values (no special zeros) for the sparsity patterns.
PropulsionDerivatives generic_propulsion() {
  PropulsionDerivatives p;
  p.thrust = 30.7, p.thrust_rate = -1.3, p.thrust_curvature = 0.7;
  p.mass = 2.9, p.mass_rate = -0.011, p.mass_curvature = 0.003;
  p.inertia = 0.11, p.inertia_rate = -0.0004, p.inertia_curvature = 0.0002;
  return p;
}

// Ballistic coast rows x_0 - coast(x(0), t_ign): the components that depend on t_ign.
constexpr int kCoastTimeRows[] = {state::kPx, state::kPz, state::kVz, state::kTheta};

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
  const Vehicle& vehicle = problem_.vehicle;
  range_fraction_ = -unthrottled::thrust_increment_min(1.0, vehicle.delta_max,
                                                       problem_.thrust_factor_model);
  duration_min_ = s.tf_min;
  duration_max_ = s.tf_max;
  double reference_thrust = vehicle.thrust;
  if (problem_.motor) {
    if (!(s.burnout_margin >= 0.0)) throw std::invalid_argument("planner: burnout_margin must be >= 0");
    if (!(s.thrust_smoothing >= 0.0)) throw std::invalid_argument("planner: thrust_smoothing must be >= 0");
    motor_.emplace(*problem_.motor, vehicle, s.thrust_smoothing);
    duration_max_ = powered_duration_max(problem_);
    if (!(duration_min_ <= duration_max_))
      throw std::invalid_argument(format(
          "planner: the motor burns %.3f s: no powered duration >= tf_min ends burnout_margin "
          "before burnout (latest %.3f s)", motor_->burn_time(), duration_max_));
    ignition_window_ = ignition_window(problem_);
    if (!(problem_.initial_state[state::kPz] >= 0.0))
      throw std::invalid_argument("planner: the initial altitude must be >= 0");
    if (!(ignition_window_.lower >= 0.0 && ignition_window_.lower <= ignition_window_.upper))
      throw std::invalid_argument(format(
          "planner: no ignition time in [%.3f, %.3f] s (the coast reaches the ground at the "
          "upper end)", ignition_window_.lower, ignition_window_.upper));
    reference_thrust = motor_->average_thrust();
    thrust_increment_min_ = -range_fraction_ * motor_->peak_thrust();
  } else {
    thrust_increment_min_ = unthrottled::thrust_increment_min(
        vehicle.thrust, vehicle.delta_max, problem_.thrust_factor_model);
  }
  centering_scale_ = 0.5 * range_fraction_ * reference_thrust;
  if (s.objective == PlanObjective::kCentered && !(centering_scale_ > 0.0))
    throw std::invalid_argument("planner: the centered objective needs a positive thrust");
  rate_max_ = Eigen::Vector2d(problem_.delta_bar_rate_max(), problem_.thrust_increment_rate_max());
  if (s.glide_slope) glide_tan_ = std::tan(*s.glide_slope);

  coupling_row0_ = segments_ * (hermite_simpson_ ? 2 * kStateDim : kStateDim);
  rate_row0_ = coupling_row0_ + 2 * points_;
  glide_row0_ = rate_row0_ + kInputDim * (points_ - 1);
  coast_row0_ = glide_row0_ + (s.glide_slope ? 2 * points_ : 0);
  constraints_ = coast_row0_ + (motor_ ? kStateDim : 0);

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
  if (motor_) {  // d2 f / dtau d[x, u]: through T, m, J
    for (int i = 0; i < kStateDim; ++i) {
      State w = State::Zero();
      w[i] = 1.0;
      const MotorJet j = weighted_motor_dynamics(generic_state(), generic_input(), w,
                                                 problem_.vehicle, generic_propulsion());
      for (int c = 0; c < kStride; ++c) tf_row_mask_[c] = tf_row_mask_[c] || j.h(kTau, c) != 0.0;
    }
  }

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
  const double thrust = motor ? motor->total_impulse() / motor->burn_time() : vehicle.thrust;
  return -unthrottled::thrust_increment_min(thrust, vehicle.delta_max, thrust_factor_model) * nu_hz;
}

double Transcription::time_weight() const {
  const PlannerSettings& s = problem_.settings;
  switch (s.objective) {
    case PlanObjective::kMinTime: return 1.0;
    case PlanObjective::kMinEffort: return 0.0;
    case PlanObjective::kWeightedSum: return s.time_weight;
    case PlanObjective::kCentered: return 0.0;
  }
  return 1.0;
}

double Transcription::effort_weight() const {
  const PlannerSettings& s = problem_.settings;
  switch (s.objective) {
    case PlanObjective::kMinTime: return s.regularization;
    case PlanObjective::kMinEffort: return 1.0;
    case PlanObjective::kWeightedSum: return s.effort_weight;
    case PlanObjective::kCentered: return 1.0;
  }
  return 0.0;
}

Transcription::ThrustTarget Transcription::thrust_target(const PropulsionDerivatives& p) const {
  if (problem_.settings.objective == PlanObjective::kCentered) {
    const double k = -0.5 * range_fraction_;  // dT_min / 2 = -k T / 2
    return {k * p.thrust, k * p.thrust_rate, k * p.thrust_curvature};
  }
  const double g = problem_.vehicle.gravity;  // hover: m g - T
  return {p.mass * g - p.thrust, p.mass_rate * g - p.thrust_rate,
          p.mass_curvature * g - p.thrust_curvature};
}

double Transcription::thrust_weight() const {
  const PlannerSettings& s = problem_.settings;
  if (s.objective == PlanObjective::kCentered)
    return s.centering_weight / (centering_scale_ * centering_scale_);
  return s.effort_weights[1];
}

std::vector<PropulsionDerivatives> Transcription::point_propulsion(double tf) const {
  if (!motor_) return std::vector<PropulsionDerivatives>(points_, constant_propulsion(problem_.vehicle));
  std::vector<PropulsionDerivatives> p(points_);
  for (int j = 0; j < points_; ++j)
    p[j] = motor_->at(tf * point_fraction(j));
  return p;
}

double Transcription::point_time(const double* z, int j) const {
  if (!z) return 0.0;
  const double t0 = motor_ ? z[ignition_index()] : 0.0;
  return t0 + z[tf_index()] * j / (points_ - 1.0);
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
    (*lower)[o + kDt] = s.thrust_modulation ? thrust_increment_min_ : 0.0;
    (*upper)[o + kDt] = 0.0;
  }
  // Without a motor x(0) is the initial state; with one it is the end of the coast (rows).
  if (!motor_)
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
  (*lower)[tf_index()] = duration_min_;
  (*upper)[tf_index()] = duration_max_;
  if (motor_) {
    (*lower)[ignition_index()] = ignition_window_.lower;
    (*upper)[ignition_index()] = ignition_window_.upper;
  }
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
  for (int r = glide_row0_; r < coast_row0_; ++r) (*upper)[r] = kInfinity;
}

double Transcription::objective(const double* z) const {
  const double tf = z[tf_index()];
  const double we = effort_weight();
  double effort = 0.0;
  if (we != 0.0) {
    const std::vector<PropulsionDerivatives> propulsion = point_propulsion(tf);
    const double w0 = problem_.settings.effort_weights[0], w1 = thrust_weight();
    const double wa = problem_.settings.attitude_weight;
    for (int j = 0; j < points_; ++j) {
      const Input u(z[kStride * j + kDb], z[kStride * j + kDt] - thrust_target(propulsion[j]).value);
      const double theta = z[kStride * j + state::kTheta];
      effort += quadrature_weight(j) *
                (w0 * u[0] * u[0] + w1 * u[1] * u[1] + wa * theta * theta);
    }
    effort *= tf / segments_;
  }
  const double touchdown_time = motor_ ? z[ignition_index()] + tf : tf;
  return time_weight() * touchdown_time + we * effort;
}

void Transcription::objective_gradient(const double* z, double* gradient) const {
  std::fill(gradient, gradient + variables(), 0.0);
  const double tf = z[tf_index()];
  const double we = effort_weight();
  double d_tf = time_weight();
  if (we != 0.0) {
    const std::vector<PropulsionDerivatives> propulsion = point_propulsion(tf);
    const double w0 = problem_.settings.effort_weights[0], w1 = thrust_weight();
    const double wa = problem_.settings.attitude_weight;
    for (int j = 0; j < points_; ++j) {
      const ThrustTarget target = thrust_target(propulsion[j]);
      const Input u(z[kStride * j + kDb], z[kStride * j + kDt] - target.value);
      const double theta = z[kStride * j + state::kTheta];
      const double c = quadrature_weight(j) / segments_;
      d_tf += we * c * (w0 * u[0] * u[0] + w1 * u[1] * u[1] + wa * theta * theta);
      // The target moves with tau_j = tf s_j: d(dT - r)/dtf = -r' s_j.
      if (motor_) d_tf += we * c * tf * 2.0 * w1 * u[1] * (-target.rate * point_fraction(j));
      gradient[kStride * j + kDb] = we * c * tf * 2.0 * w0 * u[0];
      gradient[kStride * j + kDt] = we * c * tf * 2.0 * w1 * u[1];
      gradient[kStride * j + state::kTheta] = we * c * tf * 2.0 * wa * theta;
    }
  }
  gradient[tf_index()] = d_tf;
  if (motor_) gradient[ignition_index()] = time_weight();
}

void Transcription::point_dynamics(const double* z,
                                   const std::vector<PropulsionDerivatives>& propulsion,
                                   std::vector<State>* f, std::vector<JacobianBlock>* jac,
                                   std::vector<State>* f_tau) const {
  f->resize(points_);
  if (jac) jac->resize(points_);
  if (f_tau) f_tau->resize(points_);
  for (int j = 0; j < points_; ++j) {
    const State x = state_of(z, j);
    const Input u = input_of(z, j);
    if (motor_) {
      const StateT<MotorJet> fj = motor_dynamics(x, u, problem_.vehicle, propulsion[j]);
      for (int i = 0; i < kStateDim; ++i) {
        (*f)[j][i] = fj[i].v;
        if (jac) (*jac)[j].row(i) = fj[i].g.head<kStride>().transpose();
        if (f_tau) (*f_tau)[j][i] = fj[i].g[kTau];
      }
      continue;
    }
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
  const double tf = z[tf_index()];
  const std::vector<PropulsionDerivatives> propulsion = point_propulsion(tf);
  point_dynamics(z, propulsion, &f, nullptr);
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
    const double thrust = propulsion[j].thrust;
    g[coupling_row0_ + 2 * j] =
        thrust * thrust_factor(v.delta_max - u[0], model) - thrust - u[1];
    g[coupling_row0_ + 2 * j + 1] =
        thrust * thrust_factor(v.delta_max + u[0], model) - thrust - u[1];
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
  if (motor_) {
    const State coast = ballistic_state(problem_.initial_state, z[ignition_index()], v.gravity);
    Eigen::Map<State>(g + coast_row0_) = state_of(z, 0) - coast;
  }
}

// Visits every Jacobian entry in a fixed order, emit(row, col, value). With z == nullptr
// only the structure is wanted and values are 0.
template <class Emit>
void Transcription::walk_jacobian(const double* z, Emit&& emit) const {
  std::vector<State> f, f_tau;
  std::vector<JacobianBlock> jac;
  std::vector<PropulsionDerivatives> propulsion;
  const bool values = z != nullptr;
  double tf = 1.0;
  if (values) {
    tf = z[tf_index()];
    propulsion = point_propulsion(tf);
    point_dynamics(z, propulsion, &f, &jac, motor_ ? &f_tau : nullptr);
  } else {
    f.assign(points_, State::Zero());
    f_tau.assign(points_, State::Zero());
    jac.assign(points_, JacobianBlock::Zero());
    propulsion.assign(points_, PropulsionDerivatives{});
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
    if (motor_) {  // f_p depends on tf through tau_p = tf s_p
      for (int t = 0; t < count; ++t)
        tf_derivative += terms[t].f_coefficient * h * point_fraction(terms[t].point) *
                         f_tau[terms[t].point][i];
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
    const double thrust = propulsion[j].thrust;
    const int r = coupling_row0_ + 2 * j;
    emit(r, kStride * j + kDb, -thrust * thrust_factor_derivative(v.delta_max - db, model));
    emit(r, kStride * j + kDt, -1.0);
    emit(r + 1, kStride * j + kDb, thrust * thrust_factor_derivative(v.delta_max + db, model));
    emit(r + 1, kStride * j + kDt, -1.0);
    if (motor_) {  // T(tau_j) (a - 1) with tau_j = tf s_j
      const double dthrust = propulsion[j].thrust_rate * point_fraction(j);
      emit(r, n_tf, dthrust * (thrust_factor(v.delta_max - db, model) - 1.0));
      emit(r + 1, n_tf, dthrust * (thrust_factor(v.delta_max + db, model) - 1.0));
    }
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
  if (motor_) {
    for (int i = 0; i < kStateDim; ++i) emit(coast_row0_ + i, i, 1.0);
    const State rate = values ? ballistic_rate(problem_.initial_state, z[ignition_index()], v.gravity)
                              : State::Zero();
    for (int i : kCoastTimeRows) emit(coast_row0_ + i, ignition_index(), -rate[i]);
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
  const double w0 = problem_.settings.effort_weights[0], w1 = thrust_weight();
  const double wa = problem_.settings.attitude_weight;
  const std::vector<PropulsionDerivatives> propulsion =
      values ? point_propulsion(tf) : std::vector<PropulsionDerivatives>();
  for (int j = 0; j < points_; ++j) {
    Jet2::Hessian block = Jet2::Hessian::Zero();
    Jet2::Gradient tf_row = Jet2::Gradient::Zero();
    if (values) {
      const State x = state_of(z, j);
      const Input u = input_of(z, j);
      const PropulsionDerivatives& p = propulsion[j];
      const ThrustTarget target = thrust_target(p);
      const Input du(u[0], u[1] - target.value);
      const double s = point_fraction(j);  // tau_j = tf s
      if (motor_) {
        // tf W.f(z, P(tf s)): d2/dz2 = tf H_zz, d2/dz dtf = g_z + tf s H_z,tau,
        // d2/dtf2 = 2 s g_tau + tf s^2 H_tau,tau.
        const MotorJet wf = weighted_motor_dynamics(x, u, weights[j], v, p);
        block = tf * wf.h.topLeftCorner<kStride, kStride>();
        tf_row = wf.g.head<kStride>() + tf * s * wf.h.row(kTau).head<kStride>().transpose();
        tf_tf += 2.0 * s * wf.g[kTau] + tf * s * s * wf.h(kTau, kTau);
      } else {
        const Jet2 wf = weighted_dynamics(x, u, weights[j], v);
        block = tf * wf.h;
        tf_row = wf.g;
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
    for (int r = 0; r < kStride; ++r)
      for (int c = 0; c <= r; ++c)
        if (hessian_mask_(r, c) || hessian_mask_(c, r)) emit(kStride * j + r, kStride * j + c, block(r, c));
    for (int c = 0; c < kStride; ++c)
      if (tf_row_mask_[c]) emit(tf_index(), kStride * j + c, tf_row[c]);
  }
  emit(tf_index(), tf_index(), tf_tf);
  if (motor_) {  // coast row on pz: -(pz + vz t - g t^2 / 2), second derivative +g
    emit(ignition_index(), ignition_index(),
         values ? lambda[coast_row0_ + state::kPz] * v.gravity : 0.0);
  }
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
  if (guess.t.size() < 2 || guess.x.size() != guess.t.size() || guess.u.size() != guess.t.size())
    throw std::invalid_argument("initial guess needs at least 2 samples of t, x and u");
  // With a motor the guess's powered phase starts at its ignition time.
  const double start = motor_ ? std::clamp(guess.ignition_time, guess.t.front(), guess.t.back())
                              : guess.t.front();
  const double duration = guess.t.back() - start;
  const double tf = std::clamp(duration, duration_min_, duration_max_);
  Eigen::VectorXd z(variables());
  std::size_t i = 0;
  for (int j = 0; j < points_; ++j) {
    const double t = start + duration * j / (points_ - 1.0);
    while (i + 2 < guess.t.size() && guess.t[i + 1] < t) ++i;
    const double span = guess.t[i + 1] - guess.t[i];
    const double frac = span > 0.0 ? std::clamp((t - guess.t[i]) / span, 0.0, 1.0) : 0.0;
    z.segment<kStateDim>(kStride * j) = lerp(guess.x[i], guess.x[i + 1], frac);
    z.segment<kInputDim>(kStride * j + kStateDim) = lerp(guess.u[i], guess.u[i + 1], frac);
  }
  z[tf_index()] = tf;
  if (motor_) {
    const double t_ign = std::clamp(guess.ignition_time, ignition_window_.lower, ignition_window_.upper);
    z[ignition_index()] = t_ign;
    z.head<kStateDim>() = ballistic_state(problem_.initial_state, t_ign, problem_.vehicle.gravity);
  } else {
    z.head<kStateDim>() = problem_.initial_state;
  }
  return z;
}

PlannedTrajectory Transcription::trajectory(const double* z) const {
  PlannedTrajectory p;
  p.transcription = problem_.settings.transcription;
  p.segments = segments_;
  p.gravity = problem_.vehicle.gravity;
  const double duration = z[tf_index()];
  const std::vector<PropulsionDerivatives> propulsion = point_propulsion(duration);
  std::vector<State> f;
  point_dynamics(z, propulsion, &f, nullptr);
  if (motor_) {
    p.ignition_time = z[ignition_index()];
    p.tf = p.ignition_time + duration;
  } else {
    p.tf = duration;
  }
  for (int j = 0; j < points_; ++j) {
    p.t.push_back(motor_ ? p.ignition_time + duration * j / (points_ - 1.0)
                         : duration * j / (points_ - 1.0));
    p.x.push_back(state_of(z, j));
    p.u.push_back(input_of(z, j));
    p.xdot.push_back(f[j]);
    p.thrust.push_back(propulsion[j].thrust);
    p.mass.push_back(propulsion[j].mass);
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
  if (index == tf_index())
    return motor_ ? "powered duration in [tf_min, min(tf_max, burn time - burnout_margin)]"
                  : "final time tf in [tf_min, tf_max]";
  if (motor_ && index == ignition_index())
    return "ignition time in [ignition_time_min, ignition_time_max] before the coast lands";
  static const char* kInputNames[kInputDim] = {"delta_bar", "dT"};
  const int j = index / kStride, c = index % kStride;
  const std::string what = c < kStateDim ? kStateNames[c] : kInputNames[c - kStateDim];
  const double t = point_time(z, j);
  if (j == points_ - 1 && c < kStateDim) return "touchdown condition on " + what;
  if (j == 0 && c < kStateDim) return (motor_ ? "bound on ignition " : "initial ") + what;
  return "bound on " + what + format(" at t = %.3f s", t);
}

std::string Transcription::constraint_name(int row, const double* z) const {
  if (row < coupling_row0_) {
    const int per_segment = hermite_simpson_ ? 12 : 6;
    const int k = row / per_segment, i = row % per_segment;
    const char* kind = !hermite_simpson_ ? "trapezoidal" : (i < 6 ? "Simpson" : "Hermite");
    const int node = hermite_simpson_ ? 2 * k : k;
    return std::string(kind) + " dynamics defect on " + kStateNames[i % 6] +
           format(" in segment %.0f (t = %.3f s)", k, point_time(z, node));
  }
  if (row < rate_row0_) {
    const int j = (row - coupling_row0_) / 2;
    return (motor_ ? "amplitude coupling A(dT) + |delta_bar| <= delta_max (and dT >= dT_min(t))"
                   : "amplitude coupling A(dT) + |delta_bar| <= delta_max") +
           format(" at t = %.3f s", point_time(z, j));
  }
  if (row < glide_row0_) {
    const int j = (row - rate_row0_) / kInputDim, i = (row - rate_row0_) % kInputDim;
    return std::string(i == 0 ? "delta_bar" : "dT") + " rate bound" +
           format(" at t = %.3f s", point_time(z, j));
  }
  if (row < coast_row0_) {
    const int j = (row - glide_row0_) / 2;
    return "glide-slope cone" + format(" at t = %.3f s", point_time(z, j));
  }
  return std::string("ignition state on ") + kStateNames[row - coast_row0_] +
         " = the coast from the initial state";
}

}  // namespace unthrottled
