#include "unthrottled/planner/spatial_transcription.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/planner/spatial_transcription_detail.h"
#include "unthrottled/planner/transcription_detail.h"

namespace unthrottled::spatial {

using namespace planner_detail;  // NOLINT: the per-point functions of the detail header
using unthrottled::planner_detail::format;

namespace {

// A generic point (no special values) at which the sparsity of df/dz is read off.
template <class J>
PointVariables<J> generic_point_jets() {
  double b[Transcription::kStride] = {0.31, -0.27, 0.72, 0.23, 0.19, -0.41, 0.11, -0.21,
                                      0.17, 0.27, -0.13, 0.08, 0.07, -0.05, 0.09};
  return point_jets<J>(b, 0);
}

// Generic propulsion values (no special zeros) for the sparsity with a motor.
PropulsionDerivatives generic_motor_propulsion() {
  PropulsionDerivatives p;
  p.thrust = 30.7, p.thrust_rate = -1.3, p.thrust_curvature = 0.7;
  p.mass = 2.9, p.mass_rate = -0.011, p.mass_curvature = 0.003;
  p.inertia = 0.97, p.inertia_rate = -0.004, p.inertia_curvature = 0.001;
  return p;
}

}  // namespace

Transcription::Transcription(const PlanProblem& problem, GuessTrajectory guess)
    : problem_(problem), guess_(std::move(guess)), factor_(problem.factor_model()) {
  const PlannerSettings& s = problem_.settings;
  if (s.segments < 1) throw std::invalid_argument("planner: segments must be >= 1");
  if (!(s.tf_min > 0.0 && s.tf_min <= s.tf_max))
    throw std::invalid_argument("planner: need 0 < tf_min <= tf_max");
  if (s.glide_slope) throw std::invalid_argument("planner: the spatial planner has no glide slope");
  hermite_simpson_ = s.transcription == TranscriptionMethod::kHermiteSimpson;
  segments_ = s.segments;
  points_ = hermite_simpson_ ? 2 * segments_ + 1 : segments_ + 1;
  tilt_bound_ = s.theta_max * s.theta_max;
  thrust_term_ = thrust_term(problem_, factor_);
  if (!(thrust_term_.weight >= 0.0 && std::isfinite(thrust_term_.weight)))
    throw std::invalid_argument("planner: the centered objective needs a positive thrust");
  duration_min_ = s.tf_min;
  duration_max_ = s.tf_max;
  if (problem_.motor) check_motor_problem();
  initial_state_ = plan_state_of(problem_.initial_state);
  double roll = initial_state_[plan_state::kRoll];
  for (const State& x : guess_.x) {
    guess_states_.push_back(plan_state_of(x, roll));
    roll = guess_states_.back()[plan_state::kRoll];
  }
  rate_max_ = Eigen::Vector3d(problem_.delta_bar_rate_max(), problem_.delta_bar_rate_max(),
                              problem_.thrust_increment_rate_max());
  for (int i = 0; i < 3; ++i)
    if (std::isfinite(rate_max_[i])) rated_inputs_.push_back(i);
  path_row0_ = segments_ * (hermite_simpson_ ? 2 : 1) * kPlanStateDim;
  rate_row0_ = path_row0_ + kPathRows * points_;
  touchdown_row0_ = rate_row0_ + static_cast<int>(rated_inputs_.size()) * (points_ - 1);
  touchdown_ = {{plan_state::kPx, plan_state::kPy, s.target_px, problem_.settings.target_py, s.px_tolerance},
                {plan_state::kVx, plan_state::kVy, 0.0, 0.0, s.vx_tolerance},
                {plan_state::kSx, plan_state::kSy, 0.0, 0.0, s.theta_tolerance},
                {plan_state::kWx, plan_state::kWy, 0.0, 0.0, s.q_tolerance}};
  for (int k = 0; k < static_cast<int>(touchdown_.size()); ++k)
    if (touchdown_[k].tolerance > 0.0) touchdown_rows_.push_back(k);
  coast_row0_ = touchdown_row0_ + static_cast<int>(touchdown_rows_.size());
  constraints_ = coast_row0_ + (motor_ ? kPlanStateDim : 0);

  // df/dz's columns per row at a generic point, and the check that the jets' seeds hold
  // every curved variable: no row may depend on p or v except p' = v.
  const auto columns = [this](const auto& f) {
    for (int i = 0; i < kPlanStateDim; ++i) {
      row_columns_[i].clear();
      if (i < plan_state::kVx) row_columns_[i].push_back(plan_state::kVx + i);
      for (int c = 0; c < kCurvedCount; ++c)
        if (f[i].g[c] != 0.0) row_columns_[i].push_back(kCurvedFirst + c);
      if (i < plan_state::kVx && !row_columns_[i].empty() && row_columns_[i].size() != 1)
        throw std::logic_error("planner: p' depends on more than v");
    }
  };
  if (motor_) {
    columns(point_dynamics(generic_point_jets<MotorCurvedJet>(),
                           propulsion_jets<MotorCurvedJet>(generic_motor_propulsion(), problem_.vehicle.inertia, kTauSlot),
                           problem_, factor_));
  } else {
    columns(point_dynamics(generic_point_jets<CurvedJet>(), problem_, factor_));
  }
  jacobian_nonzeros_ = 0;
  walk_jacobian(nullptr, nullptr, [this](int, int, double) { ++jacobian_nonzeros_; });
  hessian_nonzeros_ = 0;
  walk_hessian(nullptr, 0.0, nullptr, nullptr, [this](int, int, double) { ++hessian_nonzeros_; });
}

double PlanProblem::delta_bar_rate_max() const {
  if (settings.delta_bar_rate_max) return *settings.delta_bar_rate_max;
  return 2.0 * vehicle.delta_max * nu_hz;
}

double PlanProblem::thrust_increment_rate_max() const {
  if (settings.thrust_increment_rate_max) return *settings.thrust_increment_rate_max;
  const double thrust = motor ? motor->total_impulse() / motor->burn_time() : vehicle.thrust;
  return -unthrottled::thrust_increment_min(thrust, vehicle.delta_max, factor_model()) * nu_hz;
}

void Transcription::check_motor_problem() {
  const PlannerSettings& s = problem_.settings;
  if (!(s.burnout_margin >= 0.0)) throw std::invalid_argument("planner: burnout_margin must be >= 0");
  if (!(s.thrust_smoothing >= 0.0)) throw std::invalid_argument("planner: thrust_smoothing must be >= 0");
  const std::string coast = coast_problem(problem_);
  if (!coast.empty()) throw std::invalid_argument("planner: " + coast);
  motor_.emplace(planning_motor(problem_));
  duration_max_ = powered_duration_max(problem_);
  if (!(duration_min_ <= duration_max_))
    throw std::invalid_argument(format("planner: the motor burns %.3f s: no powered duration >= tf_min ends "
                                       "burnout_margin before burnout (latest %.3f s)",
                                       motor_->burn_time(), duration_max_));
  if (!(problem_.initial_state[state::kPz] >= 0.0))
    throw std::invalid_argument("planner: the initial altitude must be >= 0");
  ignition_window_ = ignition_window(problem_);
  if (!(ignition_window_.lower >= 0.0 && ignition_window_.lower <= ignition_window_.upper))
    throw std::invalid_argument(format("planner: no ignition time in [%.3f, %.3f] s (the coast reaches the ground "
                                       "at the upper end)",
                                       ignition_window_.lower, ignition_window_.upper));
}

int Transcription::jet_dim() const { return motor_ ? kCurvedCount + 1 : kCurvedCount; }

std::vector<PropulsionDerivatives> Transcription::point_propulsion(double tf) const {
  std::vector<PropulsionDerivatives> p(points_);
  for (int j = 0; j < points_; ++j) {
    if (motor_) {
      p[j] = motor_->at(tf * point_fraction(j));
    } else {
      p[j].thrust = problem_.vehicle.thrust;
      p[j].mass = problem_.vehicle.mass;
      p[j].inertia = 1.0;
    }
  }
  return p;
}

Propulsion<double> Transcription::values_of(const PropulsionDerivatives& p) const {
  return propulsion_values(p, problem_.vehicle.inertia);
}

MotorInputJet Transcription::effort_jet(const double* z, int j, const PropulsionDerivatives& p) const {
  if (motor_)
    return effort_integrand(point_input_jets<MotorInputJet>(z, j),
                            propulsion_jets<MotorInputJet>(p, problem_.vehicle.inertia, kInputTauSlot), problem_, factor_,
                            thrust_term_);
  // Without a motor on the smaller jet, its tau slot left 0.
  const InputJet l = effort_integrand(point_input_jets(z, j), constant_propulsion(problem_.vehicle), problem_, factor_,
                                      thrust_term_);
  MotorInputJet lifted(l.v);
  lifted.g.head<kInputJetCount>() = l.g;
  lifted.h.topLeftCorner<kInputJetCount, kInputJetCount>() = l.h;
  return lifted;
}

Jet<3> Transcription::thrust_rate_jet(const double* z, int pair, const std::vector<PropulsionDerivatives>& propulsion) const {
  using J3 = Jet<3>;
  J3 increment[2];
  for (int e = 0; e < 2; ++e) {  // tau_j = t_p s_j: T' s_j, T'' s_j^2 in t_p
    const int j = pair + e;
    const double s = point_fraction(j);
    const PropulsionDerivatives& p = propulsion[j];
    const J3 thrust = J3::of_seed(2, p.thrust, p.thrust_rate * s, p.thrust_curvature * s * s);
    increment[e] = thrust_increment(J3::variable(z[kStride * j + kAmplitudeSquared], e), thrust, factor_);
  }
  return (increment[1] - increment[0]) / J3::variable(z[tf_index()], 2);
}

double Transcription::time_weight() const { return objective_time_weight(problem_.settings); }

double Transcription::effort_weight() const { return objective_effort_weight(problem_.settings); }

double Transcription::quadrature_weight(int j) const {
  if (hermite_simpson_) {
    if (j % 2 == 1) return 4.0 / 6.0;
    return (j == 0 || j == points_ - 1) ? 1.0 / 6.0 : 2.0 / 6.0;
  }
  return (j == 0 || j == points_ - 1) ? 0.5 : 1.0;
}

double Transcription::point_time(const double* z, int j) const {
  if (!z) return 0.0;
  return (motor_ ? z[ignition_index()] : 0.0) + z[tf_index()] * j / (points_ - 1.0);
}

void Transcription::variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  const PlannerSettings& s = problem_.settings;
  const double dmax = problem_.vehicle.delta_max;
  lower->setConstant(variables(), -kInfinity);
  upper->setConstant(variables(), kInfinity);
  for (int j = 0; j < points_; ++j) {
    const int o = kStride * j;
    (*lower)[o + plan_state::kPz] = 0.0;
    for (int c : {kDeltaBar1, kDeltaBar2}) (*lower)[o + c] = -dmax, (*upper)[o + c] = dmax;
    (*lower)[o + kAmplitudeSquared] = 0.0;
    (*upper)[o + kAmplitudeSquared] = s.thrust_modulation ? dmax * dmax : 0.0;
  }
  // Without a motor x(0) is the initial state; with one it is the end of the coast (rows).
  if (!motor_)
    for (int i = 0; i < kPlanStateDim; ++i) (*lower)[i] = (*upper)[i] = initial_state_[i];
  const int f = kStride * (points_ - 1);
  (*lower)[f + plan_state::kPz] = (*upper)[f + plan_state::kPz] = 0.0;
  (*lower)[f + plan_state::kVz] = s.touchdown_vz_min;
  (*upper)[f + plan_state::kVz] = s.touchdown_vz_max;
  for (const Touchdown& t : touchdown_) {
    if (t.tolerance > 0.0) continue;
    (*lower)[f + t.a] = (*upper)[f + t.a] = t.center_a;
    (*lower)[f + t.b] = (*upper)[f + t.b] = t.center_b;
  }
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
  for (int r = path_row0_; r < rate_row0_; ++r) (*lower)[r] = -kInfinity;
  set_rate_bounds(points_, rated_inputs_, rate_max_, [this](int pair, int k) { return rate_row(pair, k); },
                  lower, upper);
  for (std::size_t k = 0; k < touchdown_rows_.size(); ++k) {
    const double tolerance = touchdown_[touchdown_rows_[k]].tolerance;
    (*lower)[touchdown_row0_ + k] = -kInfinity;
    (*upper)[touchdown_row0_ + k] = tolerance * tolerance;
  }
}

double Transcription::objective(const double* z) const {
  const double tf = z[tf_index()];
  const double we = effort_weight();
  double effort = 0.0;
  if (we != 0.0) {
    const std::vector<PropulsionDerivatives> propulsion = point_propulsion(tf);
    for (int j = 0; j < points_; ++j)
      effort += quadrature_weight(j) * effort_integrand(point_values(z, j), values_of(propulsion[j]), problem_, factor_, thrust_term_);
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
    for (int j = 0; j < points_; ++j) {
      const MotorInputJet l = effort_jet(z, j, propulsion[j]);
      const double c = quadrature_weight(j) / segments_;
      d_tf += we * c * l.v;
      // The integrand moves with tau_j = tf s_j.
      if (motor_) d_tf += we * c * tf * point_fraction(j) * l.g[kInputTauSlot];
      for (int k = 0; k < kInputJetCount; ++k) gradient[kStride * j + kInputJetColumns[k]] = we * c * tf * l.g[k];
    }
  }
  gradient[tf_index()] = d_tf;
  if (motor_) gradient[ignition_index()] = time_weight();
}

void Transcription::constraint_values(const double* z, double* g, const PointValues* points) const {
  PointValues local;
  const double* cached_f = cached_points(z, points, false, &local).f;
  auto f = [&](int j) { return Eigen::Map<const PlanState>(cached_f + kPlanStateDim * j); };
  auto x = [&](int j) { return Eigen::Map<const PlanState>(z + kStride * j); };
  const double tf = z[tf_index()];
  const double h = tf / segments_;
  for (int k = 0; k < segments_; ++k) {
    if (hermite_simpson_) {
      const int a = 2 * k, m = a + 1, b = a + 2;
      Eigen::Map<PlanState>(g + 2 * kPlanStateDim * k) = x(b) - x(a) - h / 6.0 * (f(a) + 4.0 * f(m) + f(b));
      Eigen::Map<PlanState>(g + 2 * kPlanStateDim * k + kPlanStateDim) =
          x(m) - 0.5 * (x(a) + x(b)) - h / 8.0 * (f(a) - f(b));
    } else {
      Eigen::Map<PlanState>(g + kPlanStateDim * k) = x(k + 1) - x(k) - h / 2.0 * (f(k) + f(k + 1));
    }
  }
  const double dmax = problem_.vehicle.delta_max;
  for (int j = 0; j < points_; ++j) {
    const PointVariables<double> p = point_values(z, j);
    g[path_row0_ + kPathRows * j] = mean_row(p, dmax);
    g[path_row0_ + kPathRows * j + 1] = coupling_row(p, dmax);
    g[path_row0_ + kPathRows * j + 2] = tilt_row(p.x, tilt_bound_);
  }
  const std::vector<PropulsionDerivatives> propulsion = point_propulsion(tf);
  for (int j = 0; j + 1 < points_; ++j) {
    const double* a = z + kStride * j;
    const double* b = a + kStride;
    const double du[3] = {b[kDeltaBar1] - a[kDeltaBar1], b[kDeltaBar2] - a[kDeltaBar2],
                          thrust_increment(b[kAmplitudeSquared], propulsion[j + 1].thrust, factor_) -
                              thrust_increment(a[kAmplitudeSquared], propulsion[j].thrust, factor_)};
    for (std::size_t k = 0; k < rated_inputs_.size(); ++k)
      g[rate_row(j, static_cast<int>(k))] = du[rated_inputs_[k]] / tf;
  }
  const PlanState xf = x(points_ - 1);
  for (std::size_t k = 0; k < touchdown_rows_.size(); ++k) {
    const Touchdown& t = touchdown_[touchdown_rows_[k]];
    const double ea = xf[t.a] - t.center_a, eb = xf[t.b] - t.center_b;
    g[touchdown_row0_ + k] = ea * ea + eb * eb;
  }
  if (motor_) Eigen::Map<PlanState>(g + coast_row0_) = x(0) - coast_point(problem_, z[ignition_index()]).x;
}

}  // namespace unthrottled::spatial
