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

}  // namespace

double sample_at(const TrajectorySamples& s, int k, double time) {
  const auto it = std::upper_bound(s.t.begin(), s.t.end(), time);
  if (it == s.t.begin()) return s.x.front()[k];
  if (it == s.t.end()) return s.x.back()[k];
  const std::size_t i = static_cast<std::size_t>(it - s.t.begin()) - 1;
  const double w = (time - s.t[i]) / (s.t[i + 1] - s.t[i]);
  return (1 - w) * s.x[i][k] + w * s.x[i + 1][k];
}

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

void add_deviations(const TrajectorySamples& planned, const TrajectorySamples& flown, Comparison* c) {
  if (planned.t.size() < 2) throw InputError(planned.source + ": needs at least 2 rows");
  if (flown.t.size() < 2) throw InputError(flown.source + ": needs at least 2 rows");
  const auto& tp = planned.t;
  const auto& tf = flown.t;
  const bool position = c->compared[state::kPx] && c->compared[state::kPz];
  std::array<double, kStateDim> sum{};
  std::size_t n = 0;
  for (std::size_t r = 0; r < tf.size(); ++r) {
    if (r > 0 && !(tf[r] > tf[r - 1])) throw InputError(where(flown, r) + ": time is not increasing");
    if (tf[r] < tp.front() || tf[r] > tp.back()) continue;
    double dist2 = 0.0;
    for (int k = 0; k < kStateDim; ++k) {
      if (!c->compared[k]) continue;
      const double d = flown.x[r][k] - sample_at(planned, k, tf[r]);
      sum[k] += d * d;
      c->max_abs[k] = std::max(c->max_abs[k], std::abs(d));
      if (k == state::kPx || k == state::kPz) dist2 += d * d;
    }
    if (position) c->max_position_deviation_m = std::max(c->max_position_deviation_m, std::sqrt(dist2));
    ++n;
  }
  if (n == 0) throw InputError(flown.source + ": no sample inside the planned time span");
  for (int k = 0; k < kStateDim; ++k) c->rms[k] = std::sqrt(sum[k] / n);
  c->common_span_s = std::min(tp.back(), tf.back()) - std::max(tp.front(), tf.front());
}

void add_touchdown(const TrajectorySamples& planned, double end_t, const State& end,
                   const TrajectorySamples& flown, Comparison* c) {
  const State& planned_end = planned.x.back();
  c->flown_touched_down = std::abs(end[state::kPz]) < 1e-9;
  c->planned_touchdown_t = planned.t.back();
  c->flown_end_t = end_t;
  c->touchdown_time_error_s = end_t - planned.t.back();
  c->touchdown_position_error_m = std::abs(end[state::kPx] - planned_end[state::kPx]);
  c->touchdown_vz_mps = end[state::kVz];
  c->touchdown_speed_mps = std::hypot(end[state::kVx], end[state::kVz]);
  c->planned_touchdown_vz_mps = planned_end[state::kVz];
  for (const State& x : flown.x)
    c->max_abs_theta_deg = std::max(c->max_abs_theta_deg, std::abs(x[state::kTheta]) * kRadToDeg);
  for (double d : flown.delta) c->max_abs_delta_deg = std::max(c->max_abs_delta_deg, std::abs(d) * kRadToDeg);
}

Comparison compare_trajectories(const TrajectorySamples& planned, const TrajectorySamples& flown) {
  Comparison c;
  add_deviations(planned, flown, &c);
  add_touchdown(planned, flown.t.back(), flown.x.back(), flown, &c);
  return c;
}

namespace {

bool covers(const Comparison& c, std::initializer_list<int> states) {
  return std::all_of(states.begin(), states.end(), [&](int k) { return c.compared[k]; });
}

// A figure, or null when a state it is made of was not compared.
nlohmann::ordered_json figure(const Comparison& c, double value, std::initializer_list<int> states) {
  return covers(c, states) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json log_alignment_json(const LogAlignment& a) {
  nlohmann::ordered_json j;
  j["file"] = a.file;
  j["align"] = a.align;
  j["time_offset_s"] = a.time_offset_s;
  j["planned_event_t"] = a.planned_event_t;
  j["log_event_t"] = a.log_event_t;
  j["log_samples"] = a.log_samples;
  j["compared_samples"] = a.compared_samples;
  j["resampling"] = "linear interpolation of the log at the plan's samples";
  return j;
}

namespace {

// The figure printed with `format`, or "n/a" when a state it is made of was not compared.
std::string value_text(const Comparison& c, double value, std::initializer_list<int> states,
                       const char* format) {
  if (!covers(c, states)) return "n/a";
  char text[40];
  std::snprintf(text, sizeof text, format, value);
  return text;
}
}  // namespace

nlohmann::ordered_json comparison_json(const Comparison& c) {
  using namespace state;
  nlohmann::ordered_json j, rms, max_abs, not_compared = nlohmann::ordered_json::array();
  for (int k = 0; k < kStateDim; ++k) {
    if (!c.compared[k]) {
      not_compared.push_back(kStateNames[k]);
      continue;
    }
    rms[kStateNames[k]] = c.rms[k];
    max_abs[kStateNames[k]] = c.max_abs[k];
  }
  if (c.log) j["log"] = log_alignment_json(*c.log);
  j["rms"] = rms;
  j["max_abs"] = max_abs;
  if (!not_compared.empty()) j["not_compared"] = not_compared;
  j["max_position_deviation_m"] = figure(c, c.max_position_deviation_m, {kPx, kPz});
  j["common_span_s"] = c.common_span_s;
  j["flown_touched_down"] = covers(c, {kPz}) ? nlohmann::ordered_json(c.flown_touched_down) : nullptr;
  j["touchdown_time_error_s"] = c.touchdown_time_error_s;
  j["touchdown_position_error_m"] = figure(c, c.touchdown_position_error_m, {kPx});
  j["touchdown_vz_mps"] = figure(c, c.touchdown_vz_mps, {kVz});
  j["touchdown_speed_mps"] = figure(c, c.touchdown_speed_mps, {kVx, kVz});
  j["planned_touchdown_vz_mps"] = c.planned_touchdown_vz_mps;
  j["max_abs_theta_deg"] = figure(c, c.max_abs_theta_deg, {kTheta});
  // A flight log has no gimbal angle column.
  j["max_abs_delta_deg"] =
      c.log ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(c.max_abs_delta_deg);
  return j;
}

std::string comparison_text(const Comparison& c) {
  using namespace state;
  std::string out;
  char line[256];
  if (c.log) {
    const LogAlignment& a = *c.log;
    std::snprintf(line, sizeof line,
                  "log %s aligned at %s: time offset %+.4f s (plan time = log time - offset); "
                  "%zu of the plan's samples inside the log, the log linearly interpolated there\n",
                  a.file.c_str(), a.align.c_str(), a.time_offset_s, a.compared_samples);
    out += line;
  }
  std::snprintf(line, sizeof line, "%-8s %12s %12s\n", "state", "rms", "max |diff|");
  out += line;
  for (int k = 0; k < kStateDim; ++k) {
    if (c.compared[k])
      std::snprintf(line, sizeof line, "%-8s %12.5f %12.5f\n", kStateNames[k], c.rms[k], c.max_abs[k]);
    else std::snprintf(line, sizeof line, "%-8s %25s\n", kStateNames[k], "not compared (not mapped)");
    out += line;
  }
  const std::string touchdown = !covers(c, {kPz}) ? "unknown (pz not mapped)"
                                : c.flown_touched_down ? "reached" : "NOT reached";
  std::snprintf(line, sizeof line,
                "max position deviation %s m; touchdown %s at t = %.3f s (planned %.3f s, "
                "error %+.4f s)\n",
                value_text(c, c.max_position_deviation_m, {kPx, kPz}, "%.4f").c_str(),
                touchdown.c_str(), c.flown_end_t, c.planned_touchdown_t, c.touchdown_time_error_s);
  out += line;
  std::snprintf(line, sizeof line,
                "touchdown position error %s m, vz %s m/s (planned %.4f); max tilt %s deg, "
                "max gimbal %s deg\n",
                value_text(c, c.touchdown_position_error_m, {kPx}, "%.4f").c_str(),
                value_text(c, c.touchdown_vz_mps, {kVz}, "%.4f").c_str(), c.planned_touchdown_vz_mps,
                value_text(c, c.max_abs_theta_deg, {kTheta}, "%.2f").c_str(),
                c.log ? "n/a" : value_text(c, c.max_abs_delta_deg, {}, "%.2f").c_str());
  out += line;
  return out;
}

}  // namespace unthrottled
