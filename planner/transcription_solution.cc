// From and to the decision vector of the transcription (planner/transcription.h): the
// initial point from a guess, the planned trajectory, defects, violations and their names.
#include "unthrottled/planner/transcription.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/planner/transcription_detail.h"

namespace unthrottled {

using namespace planner_detail;  // NOLINT: the layout helpers of transcription_detail.h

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
  p.delta_max = problem_.vehicle.delta_max;
  p.thrust_factor_model = problem_.thrust_factor_model;
  const double duration = z[tf_index()];
  PointValues points;
  evaluate_points(z, false, &points);
  const std::vector<PropulsionDerivatives>& propulsion = points.propulsion;
  const std::vector<State>& f = points.f;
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

std::string Transcription::variable_name(int index, const double* z) const {
  if (index == tf_index())
    return motor_ ? kPoweredDurationName : "final time tf in [tf_min, tf_max]";
  if (motor_ && index == ignition_index()) return kIgnitionTimeName;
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
    const int rated = static_cast<int>(rated_inputs_.size());
    const int j = (row - rate_row0_) / rated, i = rated_inputs_[(row - rate_row0_) % rated];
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
