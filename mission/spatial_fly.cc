#include "unthrottled/mission/spatial_fly.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/controller/spatial_tvlqr.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {

std::array<double, SpatialComparison::kCompared> compared_components(const spatial::State& x) {
  namespace st = spatial::state;
  const spatial::Error r = spatial::reduced_coordinates(x);
  return {x[st::kPx], x[st::kPy], x[st::kPz], x[st::kVx], x[st::kVy], x[st::kVz],
          r[spatial::error::kTiltX], r[spatial::error::kTiltY]};
}

void add_spatial_deviations(const SpatialTrajectory& planned, const SpatialTrajectory& flown, SpatialComparison* c) {
  const std::vector<double>& t = planned.t;
  const bool position = c->compared[0] && c->compared[1] && c->compared[2];
  int count = 0;
  for (std::size_t i = 0; i < flown.t.size(); ++i) {
    const double time = flown.t[i];
    if (time > t.back()) break;
    const std::size_t b = std::min<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin(), t.size() - 1);
    const std::size_t a = b == 0 ? 0 : b - 1;
    const double w = t[b] > t[a] ? std::clamp((time - t[a]) / (t[b] - t[a]), 0.0, 1.0) : 0.0;
    const auto pa = compared_components(planned.x[a]), pb = compared_components(planned.x[b]),
               f = compared_components(flown.x[i]);
    double distance2 = 0.0;
    for (int k = 0; k < SpatialComparison::kCompared; ++k) {
      if (!c->compared[k]) continue;
      const double d = f[k] - ((1.0 - w) * pa[k] + w * pb[k]);
      c->rms[k] += d * d;
      c->max_abs[k] = std::max(c->max_abs[k], std::abs(d));
      if (k < 3) distance2 += d * d;
    }
    if (position) c->max_position_deviation_m = std::max(c->max_position_deviation_m, std::sqrt(distance2));
    ++count;
  }
  for (double& v : c->rms) v = count > 0 ? std::sqrt(v / count) : 0.0;
}

void add_spatial_touchdown(const SpatialTrajectory& planned, double end_t, const spatial::State& end,
                           bool touched_down, const SpatialTrajectory& flown, SpatialComparison* c) {
  const spatial::State& target = planned.x.back();
  namespace st = spatial::state;
  c->flown_touched_down = touched_down;
  c->touchdown_time_error_s = end_t - planned.t.back();
  c->touchdown_position_error_m = std::hypot(end[st::kPx] - target[st::kPx], end[st::kPy] - target[st::kPy]);
  c->touchdown_vz_mps = end[st::kVz];
  c->touchdown_horizontal_speed_mps = std::hypot(end[st::kVx], end[st::kVy]);
  c->touchdown_speed_mps = end.segment<3>(st::kVx).norm();
  for (const spatial::State& x : flown.x) c->max_tilt_deg = std::max(c->max_tilt_deg, spatial::tilt_angle(x) / kDeg);
  for (double g : flown.gimbal) c->max_gimbal_deg = std::max(c->max_gimbal_deg, g / kDeg);
}

SpatialComparison compare_spatial(const SpatialTrajectory& planned, const SpatialTrajectory& flown) {
  SpatialComparison c;
  add_spatial_deviations(planned, flown, &c);
  add_spatial_touchdown(planned, flown.t.back(), flown.x.back(), flown.touched_down, flown, &c);
  return c;
}

SpatialComparison compare_spatial(const SpatialPlannedSamples& planned, const spatial::FlightRecord& flown) {
  SpatialTrajectory flight{flown.t, flown.x, {}, flown.stop_reason == StopReason::kTouchdown};
  for (const spatial::ControlSample& c : flown.control) flight.gimbal.push_back(std::hypot(c.delta[0], c.delta[1]));
  return compare_spatial(SpatialTrajectory{planned.t, planned.x, {}, true}, flight);
}

SpatialTrajectory spatial_trajectory(const CsvTable& table) {
  SpatialTrajectory out;
  out.source = table.file;
  std::vector<const std::vector<double>*> columns;
  for (const char* name : spatial::kStateNames) columns.push_back(&table.column(name));
  if (table.rows() < 2) throw InputError(table.file + ": needs at least 2 rows of samples");
  out.t = table.column("t");
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (r > 0 && !(out.t[r] > out.t[r - 1]))
      throw InputError(table.file + ":" + std::to_string(table.lines[r]) + ": t is not after the previous row's");
    spatial::State x;
    for (int k = 0; k < spatial::kStateDim; ++k) x[k] = (*columns[k])[r];
    out.x.push_back(x);
  }
  if (table.has("delta_1"))
    for (std::size_t r = 0; r < table.rows(); ++r)
      out.gimbal.push_back(std::hypot(table.column("delta_1")[r], table.column("delta_2")[r]));
  out.touched_down = std::abs(out.x.back()[spatial::state::kPz]) < 1e-9;
  return out;
}

namespace {

// Components of the comparison by index: px py pz (0-2), vx vy vz (3-5), sx sy (6-7).
bool covers(const SpatialComparison& c, std::initializer_list<int> components) {
  return std::all_of(components.begin(), components.end(), [&](int k) { return c.compared[k]; });
}

nlohmann::ordered_json figure(const SpatialComparison& c, double value, std::initializer_list<int> components) {
  return covers(c, components) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json spatial_comparison_json(const SpatialComparison& c) {
  nlohmann::ordered_json j;
  nlohmann::ordered_json rms, max_abs, not_compared = nlohmann::ordered_json::array();
  for (int k = 0; k < SpatialComparison::kCompared; ++k) {
    if (!c.compared[k]) {
      not_compared.push_back(kSpatialComparedNames[k]);
      continue;
    }
    rms[kSpatialComparedNames[k]] = c.rms[k];
    max_abs[kSpatialComparedNames[k]] = c.max_abs[k];
  }
  if (c.log) j["log"] = log_alignment_json(*c.log);
  j["rms"] = rms;
  j["max_abs"] = max_abs;
  if (!not_compared.empty()) j["not_compared"] = not_compared;
  j["max_position_deviation_m"] = figure(c, c.max_position_deviation_m, {0, 1, 2});
  j["flown_touched_down"] = c.flown_touched_down;
  j["touchdown_time_error_s"] = c.touchdown_time_error_s;
  j["touchdown_position_error_m"] = figure(c, c.touchdown_position_error_m, {0, 1});
  j["touchdown_vz_mps"] = figure(c, c.touchdown_vz_mps, {5});
  j["touchdown_horizontal_speed_mps"] = figure(c, c.touchdown_horizontal_speed_mps, {3, 4});
  j["touchdown_speed_mps"] = figure(c, c.touchdown_speed_mps, {3, 4, 5});
  j["max_tilt_deg"] = figure(c, c.max_tilt_deg, {6, 7});
  // A flight log has no gimbal angle column.
  j["max_gimbal_deg"] = c.log ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(c.max_gimbal_deg);
  return j;
}

std::string spatial_comparison_text(const SpatialComparison& c) {
  auto value = [&](double v, std::initializer_list<int> components, const char* form) {
    if (!covers(c, components)) return std::string("n/a");
    char text[64];
    std::snprintf(text, sizeof text, form, v);
    return std::string(text);
  };
  std::string out;
  if (c.log) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "log %s aligned at %s: time offset %+.4f s (plan time = log time - offset); "
                  "%zu of the plan's samples inside the log, the log linearly interpolated there\n",
                  c.log->file.c_str(), c.log->align.c_str(), c.log->time_offset_s, c.log->compared_samples);
    out += line;
  }
  out += "largest 3-D position deviation " + value(c.max_position_deviation_m, {0, 1, 2}, "%.4f") +
         " m; touchdown " + (c.flown_touched_down ? "on the ground" : "not on the ground") + ", " +
         value(c.touchdown_position_error_m, {0, 1}, "%.4f") + " m from the planned point, vz " +
         value(c.touchdown_vz_mps, {5}, "%+.4f") + " m/s, speed " +
         value(c.touchdown_speed_mps, {3, 4, 5}, "%.4f") + " m/s, " +
         value(c.touchdown_time_error_s, {}, "%+.4f") + " s after the plan; max tilt " +
         value(c.max_tilt_deg, {6, 7}, "%.2f") + " deg\n";
  return out;
}

std::shared_ptr<const spatial::Tracking> spatial_tracking(const Scenario& s, spatial::ReferenceTrajectory reference) {
  const SpatialSettings& sp = *s.spatial;
  const LqrResult hover = scenario_spatial_lqr(s);
  auto tracking = std::make_shared<spatial::Tracking>();
  if (s.tracking.gains == TrackingSettings::Gains::kConstant)
    tracking->gains = spatial::constant_gain_schedule(spatial::gain_matrix(sp.vehicle, hover));
  else
    tracking->gains = spatial::time_varying_lqr(reference, sp.q_diag, sp.r_diag,
                                                spatial::riccati_matrix(sp.vehicle, hover), s.tracking.riccati_substeps);
  tracking->reference = std::move(reference);
  return tracking;
}

std::vector<spatial::FlightSetup> spatial_tracking_setups(const Scenario& s, spatial::ReferenceTrajectory reference,
                                                          const std::vector<PlantModel>& models) {
  const std::shared_ptr<const spatial::Tracking> tracking = spatial_tracking(s, std::move(reference));
  std::vector<spatial::FlightSetup> setups;
  for (PlantModel model : models) {
    spatial::FlightSetup setup = scenario_spatial_flight(s, model);
    setup.integral = nullptr;  // the tracking law follows the plan; integral action regulates
    setup.tracking = tracking;
    setup.law.motor = tracking->reference.motor;  // lit at the planned ignition time
    setup.plant_motor = setup.law.motor;
    setups.push_back(std::move(setup));
  }
  return setups;
}

std::vector<SpatialTrackedFlight> fly_spatial_plan(const Scenario& s, const SpatialPlanRun& run) {
  const SpatialPlannedSamples planned = spatial_planned_samples(run);
  std::vector<SpatialTrackedFlight> out;
  for (spatial::FlightSetup& setup :
       spatial_tracking_setups(s, spatial_planned_reference(s, run), s.tracking.models)) {
    SpatialTrackedFlight f{{std::move(setup), {}}, {}};
    f.flight.record = spatial::fly(f.flight.setup);
    f.comparison = compare_spatial(planned, f.flight.record);
    out.push_back(std::move(f));
  }
  return out;
}

nlohmann::ordered_json spatial_fly_json(const Scenario& s, const SpatialPlanRun& run,
                                        const std::vector<SpatialTrackedFlight>& flights) {
  nlohmann::ordered_json comparisons;
  for (const SpatialTrackedFlight& f : flights)
    comparisons[to_string(f.flight.record.model)] = spatial_comparison_json(f.comparison);
  nlohmann::ordered_json summary;
  summary["scenario"] = s.name;
  summary["plan"] = spatial_plan_json(s, run);
  summary["gains"] = s.tracking.gains == TrackingSettings::Gains::kTvlqr ? "tvlqr" : "constant";
  summary["compare"] = comparisons;
  return summary;
}

}  // namespace unthrottled
