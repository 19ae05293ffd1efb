#include "unthrottled/mission/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

std::string where(const TrajectorySamples& s, std::size_t row) {
  return s.source + ":" + std::to_string(row < s.lines.size() ? s.lines[row] : static_cast<int>(row) + 1);
}

double state_at(const TrajectorySamples& s, int k, double time) {
  const auto it = std::upper_bound(s.t.begin(), s.t.end(), time);
  if (it == s.t.begin()) return s.x.front()[k];
  if (it == s.t.end()) return s.x.back()[k];
  const std::size_t i = static_cast<std::size_t>(it - s.t.begin()) - 1;
  const double w = (time - s.t[i]) / (s.t[i + 1] - s.t[i]);
  return (1 - w) * s.x[i][k] + w * s.x[i + 1][k];
}
}  // namespace

TrajectorySamples trajectory_samples(const CsvTable& table) {
  TrajectorySamples s;
  s.source = table.file;
  s.t = table.column("t");
  s.x.resize(table.rows());
  for (int k = 0; k < kStateDim; ++k) {
    const std::vector<double>& column = table.column(kStateNames[k]);
    for (std::size_t r = 0; r < table.rows(); ++r) s.x[r][k] = column[r];
  }
  if (table.has("delta")) s.delta = table.column("delta");
  s.lines = table.lines;
  return s;
}

TrajectorySamples trajectory_samples(const PlannedSamples& planned) {
  return {"planned reference", planned.t, planned.x, {}, {}};
}

TrajectorySamples trajectory_samples(const FlightRecord& flight) {
  TrajectorySamples s{std::string("flight (") + to_string(flight.model) + ")", flight.t, flight.x, {}, {}};
  for (const ControlSample& c : flight.control) s.delta.push_back(c.delta);
  return s;
}

Comparison compare_trajectories(const TrajectorySamples& planned, const TrajectorySamples& flown) {
  if (planned.t.size() < 2) throw InputError(planned.source + ": needs at least 2 rows");
  if (flown.t.size() < 2) throw InputError(flown.source + ": needs at least 2 rows");
  const auto& tp = planned.t;
  const auto& tf = flown.t;
  Comparison c;
  std::array<double, kStateDim> sum{};
  std::size_t n = 0;
  for (std::size_t r = 0; r < tf.size(); ++r) {
    if (r > 0 && !(tf[r] > tf[r - 1])) throw InputError(where(flown, r) + ": time is not increasing");
    if (tf[r] < tp.front() || tf[r] > tp.back()) continue;
    double dist2 = 0.0;
    for (int k = 0; k < kStateDim; ++k) {
      const double d = flown.x[r][k] - state_at(planned, k, tf[r]);
      sum[k] += d * d;
      c.max_abs[k] = std::max(c.max_abs[k], std::abs(d));
      if (k == state::kPx || k == state::kPz) dist2 += d * d;
    }
    c.max_position_deviation_m = std::max(c.max_position_deviation_m, std::sqrt(dist2));
    ++n;
  }
  if (n == 0) throw InputError(flown.source + ": no sample inside the planned time span");
  for (int k = 0; k < kStateDim; ++k) c.rms[k] = std::sqrt(sum[k] / n);
  c.common_span_s = std::min(tp.back(), tf.back()) - std::max(tp.front(), tf.front());
  const State& planned_end = planned.x.back();
  const State& flown_end = flown.x.back();
  c.flown_touched_down = std::abs(flown_end[state::kPz]) < 1e-9;
  c.planned_touchdown_t = tp.back();
  c.flown_end_t = tf.back();
  c.touchdown_time_error_s = tf.back() - tp.back();
  c.touchdown_position_error_m = std::abs(flown_end[state::kPx] - planned_end[state::kPx]);
  c.touchdown_vz_mps = flown_end[state::kVz];
  c.touchdown_speed_mps = std::hypot(flown_end[state::kVx], flown_end[state::kVz]);
  c.planned_touchdown_vz_mps = planned_end[state::kVz];
  for (const State& x : flown.x)
    c.max_abs_theta_deg = std::max(c.max_abs_theta_deg, std::abs(x[state::kTheta]) * kRadToDeg);
  for (double d : flown.delta) c.max_abs_delta_deg = std::max(c.max_abs_delta_deg, std::abs(d) * kRadToDeg);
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
  j["touchdown_speed_mps"] = c.touchdown_speed_mps;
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
