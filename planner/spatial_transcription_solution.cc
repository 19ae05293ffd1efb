// From and to the decision vector of the spatial transcription (spatial_transcription.h):
// the initial point from a guess, the planned trajectory, defects and the names of
// variables and rows.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/planner/spatial_transcription.h"
#include "unthrottled/planner/spatial_transcription_detail.h"
#include "unthrottled/planner/transcription_detail.h"

namespace unthrottled::spatial {

using namespace planner_detail;  // NOLINT: the per-point functions of the detail header
using unthrottled::planner_detail::format;

double Transcription::max_defect(const double* z) const {
  std::vector<double> g(constraints_);
  constraint_values(z, g.data());
  double worst = 0.0;
  for (int r = 0; r < path_row0_; ++r) worst = std::max(worst, std::abs(g[r]));
  return worst;
}

Eigen::VectorXd Transcription::initial_point(const unthrottled::GuessTrajectory& raw) const {
  if (raw.z.size() == variables()) return raw.z;
  if (guess_.z.size() == variables()) return guess_.z;
  const PlannerSettings& s = problem_.settings;
  if (guess_.t.size() < 2 || guess_.x.size() != guess_.t.size() || guess_.u.size() != guess_.t.size())
    throw std::invalid_argument("planner: the initial guess needs at least 2 samples of x and u");
  // With a motor the guess's powered phase starts at its ignition time.
  const double start = motor_ ? std::clamp(guess_.ignition_time, guess_.t.front(), guess_.t.back()) : 0.0;
  const double duration = guess_.t.back() - start;
  const double tf = std::clamp(duration, duration_min_, duration_max_);
  const double dmax = problem_.vehicle.delta_max;
  const std::vector<PropulsionDerivatives> propulsion = point_propulsion(tf);
  Eigen::VectorXd z(variables());
  for (int j = 0; j < points_; ++j) {
    const double t = start + duration * j / (points_ - 1.0);
    const std::size_t k = std::min<std::size_t>(
        std::upper_bound(guess_.t.begin(), guess_.t.end(), t) - guess_.t.begin(), guess_.t.size() - 1);
    const std::size_t a = k == 0 ? 0 : k - 1;
    const double span = guess_.t[k] - guess_.t[a];
    const double w = span > 0.0 ? std::clamp((t - guess_.t[a]) / span, 0.0, 1.0) : 0.0;
    const PlanState x = (1.0 - w) * guess_states_[a] + w * guess_states_[k];
    const Input u = (1.0 - w) * guess_.u[a] + w * guess_.u[k];
    double* b = z.data() + kStride * j;
    Eigen::Map<PlanState>{b} = x;
    b[kDeltaBar1] = std::clamp(u[input::kDeltaBar1], -dmax, dmax);
    b[kDeltaBar2] = std::clamp(u[input::kDeltaBar2], -dmax, dmax);
    const double amplitude =
        std::min(oscillation_amplitude(u[input::kThrustIncrement], propulsion[j].thrust, factor_), dmax);
    b[kAmplitudeSquared] = s.thrust_modulation ? amplitude * amplitude : 0.0;
  }
  z[tf_index()] = tf;
  if (motor_) {
    const double t_ign = std::clamp(guess_.ignition_time, ignition_window_.lower, ignition_window_.upper);
    z[ignition_index()] = t_ign;
    z.head<kPlanStateDim>() = coast_point(problem_, t_ign).x;
  }
  return z;
}

PlannedTrajectory Transcription::spatial_trajectory(const double* z) const {
  PlannedTrajectory p;
  p.transcription = problem_.settings.transcription;
  p.segments = segments_;
  p.motor = motor_.has_value();
  p.ignition_time = motor_ ? z[ignition_index()] : 0.0;
  p.tf = p.ignition_time + z[tf_index()];
  p.coast_acceleration = coast_acceleration(problem_.vehicle);
  p.thrust = problem_.vehicle.thrust;
  p.delta_max = problem_.vehicle.delta_max;
  p.thrust_factor_model = factor_;
  const std::vector<PropulsionDerivatives> propulsion = point_propulsion(z[tf_index()]);
  for (int j = 0; j < points_; ++j) {
    const PointVariables<double> v = point_values(z, j);
    const Propulsion<double> at = motor_ ? values_of(propulsion[j]) : constant_propulsion(problem_.vehicle);
    const Input u(v.delta_bar_1, v.delta_bar_2, thrust_increment(v.amplitude_squared, at.thrust, factor_), 0.0);
    p.t.push_back(point_time(z, j));
    p.plan_x.push_back(v.x);
    p.plan_xdot.push_back(point_dynamics(v, at, problem_, factor_));
    p.x.push_back(spatial_state_of(v.x));
    p.u.push_back(u);
    p.amplitude.push_back(std::sqrt(std::max(v.amplitude_squared, 0.0)));
    p.xdot.push_back(averaged_dynamics<double, double>(p.x.back(), u, problem_.vehicle, at));
    p.point_thrust.push_back(at.thrust);
    p.point_mass.push_back(at.mass);
  }
  return p;
}

std::string Transcription::variable_name(int index, const double* z) const {
  if (index == tf_index()) return motor_ ? kPoweredDurationName : "tf";
  if (motor_ && index == ignition_index()) return kIgnitionTimeName;
  static const char* const kInputs[] = {"delta_bar_1", "delta_bar_2", "A^2"};
  const int j = index / kStride, c = index % kStride;
  const char* name = c < kPlanStateDim ? plan_state::kNames[c] : kInputs[c - kPlanStateDim];
  return std::string(name) + " at point " + std::to_string(j) +
         (z ? format(" (t = %.3f s)", point_time(z, j)) : "");
}

std::string Transcription::constraint_name(int row, const double* z) const {
  if (row < path_row0_) {
    const int per_segment = (hermite_simpson_ ? 2 : 1) * kPlanStateDim;
    const int k = row / per_segment, i = row % per_segment;
    const char* kind = !hermite_simpson_ ? "trapezoid" : (i < kPlanStateDim ? "simpson" : "hermite");
    return std::string(kind) + " defect of " + plan_state::kNames[i % kPlanStateDim] + " in segment " + std::to_string(k);
  }
  if (row < rate_row0_) {
    static const char* const kPath[kPathRows] = {"mean gimbal angle within the cone |delta_bar| <= delta_max",
                                                 "gimbal coupling |delta_bar| + A <= delta_max", "tilt cone"};
    const int j = (row - path_row0_) / kPathRows;
    const std::string what = kPath[(row - path_row0_) % kPathRows];
    return what + " at point " + std::to_string(j) + (z ? format(" (t = %.3f s)", point_time(z, j)) : "");
  }
  if (row < touchdown_row0_) {
    static const char* const kRated[] = {"delta_bar_1", "delta_bar_2", "dT"};
    const int pair = (row - rate_row0_) / static_cast<int>(rated_inputs_.size());
    const int k = (row - rate_row0_) % static_cast<int>(rated_inputs_.size());
    return std::string("rate of ") + kRated[rated_inputs_[k]] + " between points " + std::to_string(pair) +
           " and " + std::to_string(pair + 1);
  }
  if (row >= coast_row0_)
    return std::string("ignition state on ") + plan_state::kNames[row - coast_row0_] +
           " = the coast from the initial state";
  static const char* const kTouchdown[] = {"touchdown distance from the target", "touchdown horizontal speed",
                                           "touchdown tilt", "touchdown tilt rate"};
  return kTouchdown[touchdown_rows_[row - touchdown_row0_]];
}

}  // namespace unthrottled::spatial
