#include "unthrottled/guidance/ignition_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace unthrottled {

namespace {
const Motor& law_motor(const OscillatoryLaw& law) {
  if (!law.motor) throw std::invalid_argument("ignition estimator: the law has no motor");
  return *law.motor;
}
}  // namespace

IgnitionEstimator::IgnitionEstimator(const OscillatoryLaw& law, const IgnitionSettings& settings)
    : IgnitionEstimator(law_motor(law), law.vehicle, settings) {
  law_ = law;
}

IgnitionEstimator::IgnitionEstimator(const Motor& motor, const Vehicle& loaded,
                                     const IgnitionSettings& settings)
    : motor_(motor), vehicle_(loaded), settings_(settings) {
  if (!(settings_.search_span > 0.0) || !(settings_.baseline >= 0.0) ||
      !(settings_.detection_speed > 0.0) || !(settings_.fit_delay >= 0.0))
    throw std::invalid_argument("ignition estimator: search_span, detection_speed > 0 required");
  commanded_ = motor_.ignition_time();
}

void IgnitionEstimator::measure(double t, const State& y) {
  if (fitted_) return;
  last_ = y;
  measure(t, y[state::kVz]);
}

void IgnitionEstimator::measure(double t, double vz) {
  if (fitted_) return;
  if (!have_last_) t0_ = t;
  last_vz_ = vz;
  last_t_ = t;
  have_last_ = true;
  const double search_start = commanded_ - settings_.search_span;
  const double coast = vz + vehicle_.gravity * (t - t0_);
  if (t < search_start || baseline_count_ == 0) {
    baseline_sum_ += coast;
    ++baseline_count_;
  } else if (detected_ < 0.0 &&
             std::abs(coast - baseline_sum_ / baseline_count_) > settings_.detection_speed) {
    detected_ = t;
  }
  const double due = detected_ >= 0.0 ? detected_ + settings_.fit_delay
                                      : commanded_ + settings_.search_span + settings_.fit_delay;
  if (t >= due && !steps_.empty()) fit(t);
}

void IgnitionEstimator::command(double h, double amplitude, double delta_bar) {
  if (fitted_ || !have_last_) return;
  if (last_t_ < commanded_ - settings_.search_span - settings_.baseline) return;
  if (!law_) throw std::logic_error("ignition estimator: command needs the planar law");
  const double mid = last_t_ + 0.5 * h;
  const double delta = gimbal_angle(*law_, amplitude, oscillation_phase_sin(*law_, mid), delta_bar);
  const double angle = delta - (last_[state::kTheta] + last_[state::kQ] * 0.5 * h);
  record_step(h, std::cos(angle));
}

void IgnitionEstimator::record_step(double h, double vertical) {
  if (fitted_ || !have_last_) return;
  if (last_t_ < commanded_ - settings_.search_span - settings_.baseline) return;
  steps_.push_back({last_t_, h, last_vz_, vertical});
}

double IgnitionEstimator::residual(double t_ign, double* kappa) const {
  // y_i = vz_i + g (t_i - t0) = v0 + kappa Phi_i: sums of the 2 x 2 normal equations.
  const double t0 = t0_;
  double n = 0.0, sp = 0.0, spp = 0.0, sy = 0.0, syp = 0.0, syy = 0.0, phi = 0.0;
  for (const Step& s : steps_) {
    const double y = s.vz + vehicle_.gravity * (s.t - t0);
    n += 1.0;
    sp += phi;
    spp += phi * phi;
    sy += y;
    syp += y * phi;
    syy += y * y;
    if (s.h > 0.0) {
      // The nominal motor lit at t_ign: its state at flight time t is the law's motor's at
      // t - t_ign + t_commanded.
      const Vehicle v = motor_.vehicle_at(vehicle_, s.t + 0.5 * s.h - t_ign + commanded_);
      phi += s.h * v.thrust / v.mass * s.cosine;
    }
  }
  const double det = n * spp - sp * sp;
  if (!(det > 1e-12 * n * spp) || spp == 0.0) {  // no thrust inside the data: a constant fit
    *kappa = 0.0;
    return syy - sy * sy / n;
  }
  const double k = (n * syp - sp * sy) / det;
  const double v0 = (sy - k * sp) / n;
  *kappa = k;
  return syy - 2.0 * v0 * sy - 2.0 * k * syp + n * v0 * v0 + 2.0 * v0 * k * sp + k * k * spp;
}

void IgnitionEstimator::fit(double t) {
  steps_.push_back({last_t_, 0.0, last_vz_, 1.0});  // the measurement at t itself
  const double grid = 2.0 * steps_.front().h;
  const double lower = commanded_ - settings_.search_span;
  const double upper = std::min(t, commanded_ + settings_.search_span);
  std::vector<double> times, ssr;
  double kappa = 0.0;
  for (int i = 0; lower + i * grid <= upper; ++i) {
    times.push_back(lower + i * grid);
    ssr.push_back(residual(times.back(), &kappa));
  }
  const std::size_t best = std::min_element(ssr.begin(), ssr.end()) - ssr.begin();
  double t_ign = times[best];
  if (best > 0 && best + 1 < times.size()) {
    const double curvature = ssr[best - 1] - 2.0 * ssr[best] + ssr[best + 1];
    if (curvature > 0.0)
      t_ign += std::clamp(0.5 * grid * (ssr[best - 1] - ssr[best + 1]) / curvature, -grid, grid);
  }
  residual(t_ign, &kappa);
  ignition_time_ = t_ign;
  thrust_scale_ = kappa;
  fitted_ = true;
  steps_.clear();
  steps_.shrink_to_fit();
}

}  // namespace unthrottled
