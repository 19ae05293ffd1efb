#include "app/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "app/errors.h"

namespace unthrottled {
namespace {
constexpr double kToDeg = 180.0 / std::numbers::pi;

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double time) {
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  if (it == t.begin()) return y.front();
  if (it == t.end()) return y.back();
  const std::size_t k = static_cast<std::size_t>(it - t.begin()) - 1;
  const double s = (time - t[k]) / (t[k + 1] - t[k]);
  return (1 - s) * y[k] + s * y[k + 1];
}
}  // namespace

Comparison compare_trajectories(const CsvTable& planned, const CsvTable& flown) {
  if (planned.rows() < 2) throw CliError(planned.file + ": needs at least 2 rows");
  if (flown.rows() < 2) throw CliError(flown.file + ": needs at least 2 rows");
  const auto& tp = planned.column("t");
  const auto& tf = flown.column("t");
  Comparison c;
  std::array<double, kStateDim> sum{};
  double t_prev = 0.0;
  std::size_t n = 0;
  for (std::size_t r = 0; r < flown.rows(); ++r) {
    if (r > 0 && !(tf[r] > t_prev))
      throw CliError(flown.file + ":" + std::to_string(flown.lines[r]) + ": time is not increasing");
    t_prev = tf[r];
    if (tf[r] < tp.front() || tf[r] > tp.back()) continue;
    double dist2 = 0.0;
    for (int k = 0; k < kStateDim; ++k) {
      const double d = flown.column(kStateNames[k])[r] -
                       interpolate(tp, planned.column(kStateNames[k]), tf[r]);
      sum[k] += d * d;
      c.max_abs[k] = std::max(c.max_abs[k], std::abs(d));
      if (k == state::kPx || k == state::kPz) dist2 += d * d;
    }
    c.max_position_deviation_m = std::max(c.max_position_deviation_m, std::sqrt(dist2));
    ++n;
  }
  if (n == 0) throw CliError(flown.file + ": no sample inside the planned time span");
  for (int k = 0; k < kStateDim; ++k) c.rms[k] = std::sqrt(sum[k] / n);
  c.common_span_s = std::min(tp.back(), tf.back()) - std::max(tp.front(), tf.front());
  const std::size_t last_p = planned.rows() - 1, last_f = flown.rows() - 1;
  c.flown_touched_down = std::abs(flown.column("pz")[last_f]) < 1e-9;
  c.planned_touchdown_t = tp.back();
  c.flown_end_t = tf.back();
  c.touchdown_time_error_s = tf.back() - tp.back();
  c.touchdown_position_error_m =
      std::abs(flown.column("px")[last_f] - planned.column("px")[last_p]);
  c.touchdown_vz_mps = flown.column("vz")[last_f];
  c.planned_touchdown_vz_mps = planned.column("vz")[last_p];
  for (double th : flown.column("theta")) c.max_abs_theta_deg = std::max(c.max_abs_theta_deg, std::abs(th) * kToDeg);
  if (flown.has("delta"))
    for (double d : flown.column("delta")) c.max_abs_delta_deg = std::max(c.max_abs_delta_deg, std::abs(d) * kToDeg);
  return c;
}

nlohmann::ordered_json comparison_json(const Comparison& c) {
  nlohmann::ordered_json j, rms, max_abs;
  for (int k = 0; k < kStateDim; ++k) {
    rms[kStateNames[k]] = c.rms[k];
    max_abs[kStateNames[k]] = c.max_abs[k];
  }
  j["rms"] = rms;
  j["max_abs"] = max_abs;
  j["max_position_deviation_m"] = c.max_position_deviation_m;
  j["common_span_s"] = c.common_span_s;
  j["flown_touched_down"] = c.flown_touched_down;
  j["touchdown_time_error_s"] = c.touchdown_time_error_s;
  j["touchdown_position_error_m"] = c.touchdown_position_error_m;
  j["touchdown_vz_mps"] = c.touchdown_vz_mps;
  j["planned_touchdown_vz_mps"] = c.planned_touchdown_vz_mps;
  j["max_abs_theta_deg"] = c.max_abs_theta_deg;
  j["max_abs_delta_deg"] = c.max_abs_delta_deg;
  return j;
}

std::string comparison_text(const Comparison& c) {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "%-8s %12s %12s\n", "state", "rms", "max |diff|");
  out += line;
  for (int k = 0; k < kStateDim; ++k) {
    std::snprintf(line, sizeof line, "%-8s %12.5f %12.5f\n", kStateNames[k], c.rms[k], c.max_abs[k]);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "max position deviation %.4f m; touchdown %s at t = %.3f s (planned %.3f s, "
                "error %+.4f s)\n",
                c.max_position_deviation_m, c.flown_touched_down ? "reached" : "NOT reached",
                c.flown_end_t, c.planned_touchdown_t, c.touchdown_time_error_s);
  out += line;
  std::snprintf(line, sizeof line,
                "touchdown position error %.4f m, vz %.4f m/s (planned %.4f); max tilt %.2f deg, "
                "max gimbal %.2f deg\n",
                c.touchdown_position_error_m, c.touchdown_vz_mps, c.planned_touchdown_vz_mps,
                c.max_abs_theta_deg, c.max_abs_delta_deg);
  out += line;
  return out;
}

}  // namespace unthrottled
