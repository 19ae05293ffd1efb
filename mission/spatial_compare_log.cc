#include "unthrottled/mission/spatial_compare_log.h"

#include <algorithm>
#include <cmath>

#include "unthrottled/mission/compare_log_detail.h"
#include "unthrottled/mission/number_text.h"
#include "unthrottled/scenario/input_error.h"

namespace unthrottled {
namespace {

using namespace compare_log_detail;  // NOLINT: the parsing and alignment shared with the planar log
namespace st = spatial::state;

constexpr LogStateNames kSpatialNames{spatial::kStateNames,
                                      "t, px, py, pz, vx, vy, vz, qw, qx, qy, qz, wx, wy, wz"};

LogSeries series(const std::string& source, const std::vector<double>& t, const std::vector<spatial::State>& x,
                 bool has_pz, bool has_vz) {
  LogSeries out{source, &t, {}, {}, has_pz, has_vz};
  for (const spatial::State& s : x) {
    out.pz.push_back(s[st::kPz]);
    out.vz.push_back(s[st::kVz]);
  }
  return out;
}

// The log's state at `time`, linear between samples (held beyond its ends), the quaternion
// normalized.
spatial::State log_state_at(const SpatialFlightLog& log, double time) {
  const std::vector<double>& t = log.t;
  const std::size_t b = std::min<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin(), t.size() - 1);
  const std::size_t a = b == 0 ? 0 : b - 1;
  const double w = t[b] > t[a] ? std::clamp((time - t[a]) / (t[b] - t[a]), 0.0, 1.0) : 0.0;
  spatial::State x = (1.0 - w) * log.x[a] + w * log.x[b];
  if (log.mapped[st::kQw]) x.segment<4>(st::kQw).normalize();
  return x;
}

// The compared components the mapping covers: each of p and v by itself, the tilt vector
// with the quaternion.
std::array<bool, SpatialComparison::kCompared> covered(const SpatialFlightLog& log) {
  std::array<bool, SpatialComparison::kCompared> c{};
  for (int k = 0; k < 6; ++k) c[k] = log.mapped[st::kPx + k];
  c[6] = c[7] = log.mapped[st::kQw];
  return c;
}

}  // namespace

SpatialFlightLog spatial_flight_log(const CsvTable& log, const std::string& columns) {
  const std::vector<LogColumn> mapping = parse_columns(columns, log, kSpatialNames);
  SpatialFlightLog out;
  out.source = log.file;
  out.lines = log.lines;
  out.t.resize(log.rows());
  out.x.assign(log.rows(), spatial::State::Zero());
  for (const LogColumn& m : mapping) {
    const std::vector<double>& column = log.column(m.column);
    for (std::size_t r = 0; r < log.rows(); ++r) {
      const double value = column[r] * m.scale + m.offset;
      if (m.state < 0) out.t[r] = value;
      else out.x[r][m.state] = value;
    }
    if (m.state >= 0) out.mapped[m.state] = true;
  }
  const int quaternion = static_cast<int>(std::count(out.mapped.begin() + st::kQw, out.mapped.begin() + st::kQw + 4, true));
  if (quaternion != 0 && quaternion != 4)
    throw InputError(log.file + ": --columns '" + columns +
                     "': the attitude needs all of qw, qx, qy, qz (scalar first, body to inertial) or none");
  check_log_times(log, out.t, mapping);
  if (quaternion == 4)
    for (std::size_t r = 0; r < log.rows(); ++r) {
      auto q = out.x[r].segment<4>(st::kQw);
      if (!(q.norm() > 0.0) || !std::isfinite(q.norm()))
        throw InputError(log.file + ":" + std::to_string(log.lines[r]) + ": the quaternion (qw, qx, qy, qz) has norm " +
                         number_text(q.norm()) + "; a unit quaternion expected");
      q.normalize();
    }
  return out;
}

SpatialLogComparison compare_spatial_log(const SpatialTrajectory& planned, std::optional<double> planned_ignition_t,
                                         const SpatialFlightLog& log, const LogAlignOption& align) {
  const std::string plan_source = planned.source.empty() ? "the plan" : planned.source;
  if (planned.t.size() < 2) throw InputError(plan_source + ": needs at least 2 rows");
  const LogSeries log_series = series(log.source, log.t, log.x, log.mapped[st::kPz], log.mapped[st::kVz]);
  const LogAlignment a =
      alignment(series(plan_source, planned.t, planned.x, true, true), planned_ignition_t, log_series, align);
  const double offset = a.time_offset_s;
  const std::vector<double>& tl = log.t;
  // The log up to its touchdown (or its end), on the plan's clock.
  const std::optional<double> touchdown = log.mapped[st::kPz] ? touchdown_time(log_series) : std::nullopt;
  const double end = touchdown.value_or(tl.back());
  SpatialTrajectory flown;
  for (std::size_t r = 0; r < tl.size() && tl[r] <= end; ++r) {  // its quaternions normalized when read
    flown.t.push_back(tl[r] - offset);
    flown.x.push_back(log.x[r]);
  }
  SpatialLogComparison out;
  for (std::size_t i = 0; i < planned.t.size(); ++i) {
    const double t_log = planned.t[i] + offset;
    if (t_log < tl.front() || t_log > end) continue;
    spatial::State x = log_state_at(log, t_log);
    for (int k = 0; k < spatial::kStateDim; ++k)
      if (!log.mapped[k]) x[k] = planned.x[i][k];
    out.on_plan.t.push_back(planned.t[i]);
    out.on_plan.x.push_back(x);
  }
  if (out.on_plan.t.size() < 2)
    throw InputError(log.source + ": with the time offset " + number_text(offset) + " s (--align " + a.align +
                     ") " + std::to_string(out.on_plan.t.size()) +
                     " of the plan's samples fall inside the log; at least 2 needed");
  SpatialComparison& c = out.comparison;
  c.compared = covered(log);
  add_spatial_deviations(planned, out.on_plan, &c);
  spatial::State end_state = log_state_at(log, end);
  if (touchdown) end_state[st::kPz] = 0.0;  // the event's definition; interpolation rounds
  add_spatial_touchdown(planned, end - offset, end_state, touchdown.has_value(), flown, &c);
  c.log = a;
  c.log->compared_samples = out.on_plan.t.size();
  return out;
}

std::string spatial_log_on_plan_csv(const SpatialTrajectory& planned, const SpatialLogComparison& c) {
  const SpatialComparison& cmp = c.comparison;
  std::string out = "t";
  for (int k = 0; k < SpatialComparison::kCompared; ++k)
    if (cmp.compared[k])
      out += std::string(",") + kSpatialComparedNames[k] + "_plan," + kSpatialComparedNames[k] + "_log";
  out += '\n';
  const std::vector<double>& t = planned.t;
  for (std::size_t i = 0; i < c.on_plan.t.size(); ++i) {
    // The compared samples are the plan's own: its row at that time.
    const std::size_t row = std::lower_bound(t.begin(), t.end(), c.on_plan.t[i]) - t.begin();
    const auto plan = compared_components(planned.x[row]), log = compared_components(c.on_plan.x[i]);
    out += number_text(c.on_plan.t[i]);
    for (int k = 0; k < SpatialComparison::kCompared; ++k)
      if (cmp.compared[k]) out += ',' + number_text(plan[k]) + ',' + number_text(log[k]);
    out += '\n';
  }
  return out;
}

}  // namespace unthrottled
