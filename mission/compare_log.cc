#include "unthrottled/mission/compare_log.h"
#include "unthrottled/mission/compare_log_detail.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "unthrottled/mission/number_text.h"
#include "unthrottled/scenario/input_error.h"

namespace unthrottled {
namespace {

constexpr const char* kMappingForm =
    "expected NAME=COLUMN[*SCALE][+OFFSET|-OFFSET] (SCALE and OFFSET numbers, SCALE not 0)";
constexpr const char* kStateList = "t, px, pz, vx, vz, theta, q";

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// A finite number at text[*pos] (no sign of its own: the caller reads it); advances *pos.
bool read_number(const std::string& text, std::size_t* pos, double* value) {
  if (*pos >= text.size() || !(std::isdigit(static_cast<unsigned char>(text[*pos])) || text[*pos] == '.'))
    return false;
  const char* begin = text.data() + *pos;
  const auto r = std::from_chars(begin, text.data() + text.size(), *value);
  if (r.ec != std::errc() || !std::isfinite(*value)) return false;
  *pos += static_cast<std::size_t>(r.ptr - begin);
  return true;
}

// "[*SCALE][+OFFSET|-OFFSET]" (SCALE may carry a sign); false if `tail` is not of that form.
bool parse_scale_offset(const std::string& tail, LogColumn* m) {
  std::size_t pos = 0;
  m->scale = 1.0;
  m->offset = 0.0;
  if (pos < tail.size() && tail[pos] == '*') {
    ++pos;
    const double sign = pos < tail.size() && tail[pos] == '-' ? -1.0 : 1.0;
    if (sign < 0) ++pos;
    if (!read_number(tail, &pos, &m->scale) || m->scale == 0.0) return false;
    m->scale *= sign;
  }
  if (pos < tail.size() && (tail[pos] == '+' || tail[pos] == '-')) {
    const double sign = tail[pos] == '-' ? -1.0 : 1.0;
    ++pos;
    if (!read_number(tail, &pos, &m->offset)) return false;
    m->offset *= sign;
  }
  return pos == tail.size();
}

int state_index(const std::string& name, const LogStateNames& states) {
  if (name == "t") return -1;
  for (std::size_t k = 0; k < states.names.size(); ++k)
    if (name == states.names[k]) return static_cast<int>(k);
  return -2;
}

LogColumn parse_mapping(const std::string& item, const CsvTable& log, const LogStateNames& states) {
  const std::string where = log.file + ": --columns '" + item + "': ";
  const std::size_t eq = item.find('=');
  if (eq == std::string::npos) throw InputError(where + kMappingForm);
  LogColumn m;
  const std::string name = trimmed(item.substr(0, eq)), value = trimmed(item.substr(eq + 1));
  m.state = state_index(name, states);
  if (m.state == -2)
    throw InputError(where + "'" + name + "' is not a state name (one of " + states.list + ")");
  if (value.empty()) throw InputError(where + kMappingForm);
  // The longest header name the value starts with whose remainder is a scale and offset.
  std::size_t best = 0;
  bool found = false;
  for (const std::string& column : log.names) {
    LogColumn candidate = m;
    if (value.compare(0, column.size(), column) == 0 && (!found || column.size() > best) &&
        parse_scale_offset(value.substr(column.size()), &candidate)) {
      best = column.size();
      found = true;
      m = candidate;
      m.column = column;
    }
  }
  if (found) return m;
  const std::string guess = value.substr(0, value.find_first_of("*+-"));
  // A header name followed by something other than a scale or offset: malformed, not missing.
  const bool header_prefix = std::any_of(log.names.begin(), log.names.end(), [&](const std::string& c) {
    return value.size() > c.size() && value.compare(0, c.size(), c) == 0 &&
           std::string("*+-").find(value[c.size()]) != std::string::npos;
  });
  if (guess.empty() || header_prefix) throw InputError(where + kMappingForm);
  throw InputError(log.file + ":1: missing column '" + guess + "' (--columns '" + item + "')");
}

// dvz/dt between samples r and r + 1.
double vertical_acceleration(const LogSeries& s, std::size_t r) {
  return (s.vz[r + 1] - s.vz[r]) / ((*s.t)[r + 1] - (*s.t)[r]);
}

// The time `s` crosses `level` upward, linear between the midpoints of its dvz/dt
// differences; none if it never does. *start_above: it is above `level` from the start.
std::optional<double> acceleration_crossing(const LogSeries& s, double level, bool* start_above) {
  const std::vector<double>& t = *s.t;
  double previous_a = 0.0, previous_m = 0.0;
  for (std::size_t r = 0; r + 1 < t.size(); ++r) {
    const double a = vertical_acceleration(s, r);
    const double m = 0.5 * (t[r] + t[r + 1]);
    if (a >= level) {
      *start_above = r == 0;
      if (r == 0) return std::nullopt;
      return previous_m + (level - previous_a) / (a - previous_a) * (m - previous_m);
    }
    previous_a = a;
    previous_m = m;
  }
  *start_above = false;
  return std::nullopt;
}

// The plan's ignition detector level: midway between its coast dvz/dt (-g) and its peak.
double ignition_level(const LogSeries& planned, double planned_ignition_t) {
  if (!(planned.t->front() < planned_ignition_t))
    throw InputError(planned.source + ": --align ignition: the plan has no coast before its "
                     "ignition at t = " + number_text(planned_ignition_t) + " s");
  const double coast = vertical_acceleration(planned, 0);
  double peak = coast;
  for (std::size_t r = 0; r + 1 < planned.t->size(); ++r)
    peak = std::max(peak, vertical_acceleration(planned, r));
  return 0.5 * (coast + peak);
}

State log_state_at(const FlightLog& log, double time) {
  State x;
  for (int k = 0; k < kStateDim; ++k) x[k] = sample_at(log.samples, k, time);
  return x;
}

LogSeries planar_series(const TrajectorySamples& s, const std::array<bool, kStateDim>& mapped) {
  LogSeries out{s.source, &s.t, {}, {}, mapped[state::kPz], mapped[state::kVz]};
  for (const State& x : s.x) {
    out.pz.push_back(x[state::kPz]);
    out.vz.push_back(x[state::kVz]);
  }
  return out;
}

}  // namespace

namespace compare_log_detail {

std::vector<LogColumn> parse_columns(const std::string& spec, const CsvTable& log, const LogStateNames& states) {
  std::vector<LogColumn> out;
  bool time = false;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', start), spec.size());
    const std::string item = trimmed(spec.substr(start, comma - start));
    start = comma + 1;
    LogColumn m = parse_mapping(item, log, states);
    for (const LogColumn& other : out)
      if (other.state == m.state)
        throw InputError(log.file + ": --columns '" + item + "': '" + item.substr(0, item.find('=')) +
                         "' is mapped twice");
    time = time || m.state == -1;
    out.push_back(m);
  }
  if (!time) throw InputError(log.file + ": --columns '" + spec + "': needs the time, t=COLUMN");
  if (out.size() < 2) throw InputError(log.file + ": --columns '" + spec + "': maps no state");
  return out;
}

void check_log_times(const CsvTable& log, const std::vector<double>& t, const std::vector<LogColumn>& mapping) {
  if (log.rows() == 0) throw InputError(log.file + ":2: empty log: a header and no samples");
  if (log.rows() < 2) throw InputError(log.file + ": needs at least 2 samples, has 1");
  std::string time_column;
  for (const LogColumn& m : mapping)
    if (m.state < 0) time_column = m.column;
  for (std::size_t r = 1; r < t.size(); ++r)
    if (!(t[r] > t[r - 1]))
      throw InputError(log.file + ":" + std::to_string(log.lines[r]) + ": column '" + time_column +
                       "': t = " + number_text(t[r]) + " s is not after the previous line's t = " +
                       number_text(t[r - 1]) + " s");
}

std::optional<double> touchdown_time(const LogSeries& s) {
  const std::vector<double>& t = *s.t;
  for (std::size_t r = 1; r < t.size(); ++r) {
    const double above = s.pz[r - 1], below = s.pz[r];
    if (above > 0.0 && below <= 0.0) {
      if (below == 0.0) return t[r];
      return t[r - 1] + above / (above - below) * (t[r] - t[r - 1]);
    }
  }
  return std::nullopt;
}

LogAlignment alignment(const LogSeries& planned, std::optional<double> planned_ignition_t,
                       const LogSeries& log, const LogAlignOption& option) {
  const std::string& file = log.source;
  LogAlignment a;
  a.file = file;
  a.log_samples = log.t->size();
  switch (option.mode) {
    case LogAlign::kGiven:
      a.align = "given";
      a.time_offset_s = option.offset_s;
      a.log_event_t = option.offset_s;
      return a;
    case LogAlign::kTouchdown: {
      a.align = "touchdown";
      if (!log.has_pz) throw InputError(file + ": --align touchdown needs pz in --columns");
      const std::optional<double> t = touchdown_time(log);
      if (!t) throw InputError(file + ": --align touchdown: pz never comes down to 0");
      a.planned_event_t = planned.t->back();
      a.log_event_t = *t;
      break;
    }
    case LogAlign::kIgnition: {
      a.align = "ignition";
      if (!planned_ignition_t)
        throw InputError(planned.source +
                         ": --align ignition needs a motor plan's reference (column 'tau')");
      if (!log.has_vz) throw InputError(file + ": --align ignition needs vz in --columns");
      const double level = ignition_level(planned, *planned_ignition_t);
      bool plan_above = false, log_above = false;
      const std::optional<double> plan_cross = acceleration_crossing(planned, level, &plan_above);
      const std::optional<double> log_cross = acceleration_crossing(log, level, &log_above);
      const std::string what = file + ": --align ignition: dvz/dt ";
      if (log_above)
        throw InputError(what + "is above " + number_text(level) +
                         " m/s^2 from the log's start (it starts after ignition)");
      if (!plan_cross || !log_cross)
        throw InputError(what + "never rises to " + number_text(level) +
                         " m/s^2 (midway between the plan's coast and peak)");
      a.planned_event_t = *planned_ignition_t;
      a.log_event_t = *planned_ignition_t + (*log_cross - *plan_cross);
      break;
    }
  }
  a.time_offset_s = a.log_event_t - a.planned_event_t;
  return a;
}

}  // namespace compare_log_detail

using namespace compare_log_detail;  // NOLINT: this file's own shared pieces

std::vector<LogColumn> parse_log_columns(const std::string& spec, const CsvTable& log) {
  static constexpr LogStateNames kPlanar{kStateNames, kStateList};
  return parse_columns(spec, log, kPlanar);
}

FlightLog flight_log(const CsvTable& log, const std::string& columns) {
  const std::vector<LogColumn> mapping = parse_log_columns(columns, log);
  FlightLog out;
  TrajectorySamples& s = out.samples;
  s.source = log.file;
  s.lines = log.lines;
  s.t.resize(log.rows());
  s.x.assign(log.rows(), State::Zero());
  for (const LogColumn& m : mapping) {
    const std::vector<double>& column = log.column(m.column);
    for (std::size_t r = 0; r < log.rows(); ++r) {
      const double value = column[r] * m.scale + m.offset;
      if (m.state < 0) s.t[r] = value;
      else s.x[r][m.state] = value;
    }
    if (m.state >= 0) out.mapped[m.state] = true;
  }
  check_log_times(log, s.t, mapping);
  return out;
}

LogAlignOption parse_log_align(const std::string& text) {
  if (text == "ignition") return {LogAlign::kIgnition, 0.0};
  if (text == "touchdown") return {LogAlign::kTouchdown, 0.0};
  LogAlignOption o{LogAlign::kGiven, 0.0};
  const auto r = std::from_chars(text.data(), text.data() + text.size(), o.offset_s);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(o.offset_s))
    throw InputError("--align: '" + text + "' is not ignition, touchdown or a number of seconds");
  return o;
}

std::optional<double> planned_ignition_time(const CsvTable& reference) {
  if (!reference.has("tau") || reference.rows() == 0) return std::nullopt;
  return reference.column("t").front() - reference.column("tau").front();
}

LogComparison compare_log(const TrajectorySamples& planned, std::optional<double> planned_ignition_t,
                          const FlightLog& log, const LogAlignOption& align) {
  if (planned.t.size() < 2) throw InputError(planned.source + ": needs at least 2 rows");
  const LogSeries log_series = planar_series(log.samples, log.mapped);
  const LogAlignment a = alignment(planar_series(planned, {true, true, true, true, true, true}),
                                   planned_ignition_t, log_series, align);
  const double offset = a.time_offset_s;
  const std::vector<double>& tl = log.samples.t;
  // The log up to its touchdown (or its end), on the plan's clock.
  const std::optional<double> touchdown = log.mapped[state::kPz] ? touchdown_time(log_series) : std::nullopt;
  const double end = touchdown.value_or(tl.back());
  TrajectorySamples flown{log.samples.source, {}, {}, {}, {}};
  for (std::size_t r = 0; r < tl.size() && tl[r] <= end; ++r) {
    flown.t.push_back(tl[r] - offset);
    flown.x.push_back(log.samples.x[r]);
  }
  LogComparison out;
  out.on_plan.source = log.samples.source + " (at the plan's samples)";
  for (std::size_t i = 0; i < planned.t.size(); ++i) {
    const double t_log = planned.t[i] + offset;
    if (t_log < tl.front() || t_log > end) continue;
    State x = log_state_at(log, t_log);
    for (int k = 0; k < kStateDim; ++k)
      if (!log.mapped[k]) x[k] = planned.x[i][k];
    out.on_plan.t.push_back(planned.t[i]);
    out.on_plan.x.push_back(x);
  }
  if (out.on_plan.t.size() < 2)
    throw InputError(log.samples.source + ": with the time offset " + number_text(offset) +
                     " s (--align " + a.align + ") " + std::to_string(out.on_plan.t.size()) +
                     " of the plan's samples fall inside the log; at least 2 needed");
  Comparison& c = out.comparison;
  c.compared = log.mapped;
  add_deviations(planned, out.on_plan, &c);
  State end_state = log_state_at(log, end);
  if (touchdown) end_state[state::kPz] = 0.0;  // the event's definition; interpolation rounds
  add_touchdown(planned, end - offset, end_state, flown, &c);
  c.log = a;
  c.log->compared_samples = out.on_plan.t.size();
  return out;
}

std::string log_on_plan_csv(const TrajectorySamples& planned, const LogComparison& c) {
  std::string out = "t";
  for (int k = 0; k < kStateDim; ++k)
    if (c.comparison.compared[k])
      out += std::string(",") + kStateNames[k] + "_plan," + kStateNames[k] + "_log";
  out += '\n';
  for (std::size_t i = 0; i < c.on_plan.t.size(); ++i) {
    const double t = c.on_plan.t[i];
    out += number_text(t);
    for (int k = 0; k < kStateDim; ++k) {
      if (!c.comparison.compared[k]) continue;
      out += ',' + number_text(sample_at(planned, k, t)) + ',' + number_text(c.on_plan.x[i][k]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace unthrottled
