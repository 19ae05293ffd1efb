#include "unthrottled/planner/transcription.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/planner/collocation_scheme_detail.h"
#include "unthrottled/planner/transcription_detail.h"

namespace unthrottled {

using namespace planner_detail;  // NOLINT: the layout helpers of transcription_detail.h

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

  for (int i = 0; i < kInputDim; ++i)
    if (std::isfinite(rate_max_[i])) rated_inputs_.push_back(i);

  coupling_row0_ = segments_ * (hermite_simpson_ ? 2 * kStateDim : kStateDim);
  rate_row0_ = coupling_row0_ + 2 * points_;
  glide_row0_ = rate_row0_ + static_cast<int>(rated_inputs_.size()) * (points_ - 1);
  coast_row0_ = glide_row0_ + (s.glide_slope ? 2 * points_ : 0);
  constraints_ = coast_row0_ + (motor_ ? kStateDim : 0);
  find_structure();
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

double Transcription::time_weight() const { return objective_time_weight(problem_.settings); }

double Transcription::effort_weight() const { return objective_effort_weight(problem_.settings); }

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
  set_rate_bounds(points_, rated_inputs_, rate_max_, [this](int pair, int k) { return rate_row(pair, k); },
                  lower, upper);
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

void Transcription::objective_gradient(const double* z, double* gradient, const PointValues*) const {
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

void Transcription::evaluate_points(const double* z, bool jacobian, PointValues* points) const {
  points->propulsion = point_propulsion(z[tf_index()]);
  points->f.resize(points_);
  points->jacobian.resize(jacobian ? points_ : 0);
  points->f_tau.resize(jacobian && motor_ ? points_ : 0);
  const Vehicle& v = problem_.vehicle;
  for (int j = 0; j < points_; ++j) {
    const State x = state_of(z, j);
    const Input u = input_of(z, j);
    const PropulsionDerivatives& p = points->propulsion[j];
    if (jacobian && motor_) {  // df/dtau through T(tau), m(tau), J(tau)
      const StateT<MotorCurvedJet> fj = curved_dynamics<MotorCurvedJet>(x, u, v, p);
      for (int i = 0; i < kStateDim; ++i) points->f_tau[j][i] = fj[i].g[kTauSlot];
    }
    points->f[j] = averaged_dynamics<double, double>(x, u, v, {p.thrust, p.mass, p.inertia});
    if (jacobian) points->jacobian[j] = point_jacobian(x, u, v, p);
  }
}

void Transcription::constraint_values(const double* z, double* g, const PointValues* points) const {
  PointValues own;
  if (!points) {
    evaluate_points(z, false, &own);
    points = &own;
  }
  const std::vector<State>& f = points->f;
  const std::vector<PropulsionDerivatives>& propulsion = points->propulsion;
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
    const double thrust = propulsion[j].thrust;
    g[coupling_row0_ + 2 * j] =
        thrust * thrust_factor(v.delta_max - u[0], model) - thrust - u[1];
    g[coupling_row0_ + 2 * j + 1] =
        thrust * thrust_factor(v.delta_max + u[0], model) - thrust - u[1];
  }
  for (int j = 0; j + 1 < points_; ++j) {
    const Input du = input_of(z, j + 1) - input_of(z, j);
    for (std::size_t k = 0; k < rated_inputs_.size(); ++k)
      g[rate_row(j, static_cast<int>(k))] = du[rated_inputs_[k]] / tf;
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


}  // namespace unthrottled
