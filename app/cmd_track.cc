// Following a plan: `track` (fly a planned reference with a plant model; with guidance also
// the guided flight that starts on it and re-plans in flight) and `compare` (planned versus
// flown).
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "app/errors.h"
#include "app/flight_report.h"
#include "app/guided_report.h"
#include "app/output.h"
#include "app/plan_files.h"
#include "unthrottled/mission/compare_log.h"
#include "unthrottled/mission/flight_summary.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/mission/spatial_compare_log.h"
#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/mission/spatial_guided_fly.h"
#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/scenario/reference_file.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {
namespace {

struct TrackOptions {
  std::string scenario, reference, model = "full", out, gains;
  bool guidance = false, no_guidance = false;
  GuidedTruth truth;
};

struct CompareOptions {
  std::string planned, flown, columns, align = "touchdown", out;
  bool json = false;
};

// A spatial scenario's reference (a spatial plan's reference.csv) flown with one model, and
// with a guidance section the guided flight that starts on it (re-planned from the
// scenario's own plan, as `fly` re-plans).
void run_spatial_track(const Scenario& s, const TrackOptions& o, PlantModel model) {
  spatial::ReferenceTrajectory reference = load_spatial_reference(o.reference, s);
  SpatialModelFlight f{std::move(spatial_tracking_setups(s, std::move(reference), {model}).front()), {}};
  f.record = spatial::fly(f.setup);
  const std::string dir = o.out.empty() ? "out/" + s.name + "/track/" + to_string(model) : o.out;
  std::optional<nlohmann::ordered_json> guidance;
  if (o.guidance || (s.guidance && !o.no_guidance)) {
    const SpatialPlanRun run = plan_spatial_scenario(s);
    require_solved(s, run, dir);
    guidance = spatial_guided_json(s, run, f.setup.tracking);
  }
  write_spatial_flight(dir, s, f.setup, f.record, guidance ? &*guidance : nullptr);
  const spatial::State& x = f.record.x.back();
  namespace st = spatial::state;
  std::printf("%-8s %-9s t = %7.3f s  p = (%+.4f, %+.4f) m  vz = %+.4f m/s  -> %s\n", to_string(model),
              to_string(f.record.stop_reason), f.record.t.back(), x[st::kPx], x[st::kPy], x[st::kVz], dir.c_str());
  if (guidance)
    std::printf("guided: %s at t = %.3f s, %.4f m from the target, %.4f m/s, %zu re-plans\n",
                (*guidance)["stop_reason"].get<std::string>().c_str(), (*guidance)["stop_time_s"].get<double>(),
                (*guidance)["touchdown_position_error_m"].get<double>(), (*guidance)["touchdown_speed_mps"].get<double>(),
                (*guidance)["replans"].size());
}

void run_track(const TrackOptions& o) {
  Scenario s = load_scenario(o.scenario);
  if (o.guidance && !s.guidance)
    throw InputError(s.file + ": guidance: --guidance needs the scenario's guidance section");
  PlantModel model;
  if (!parse_plant_model(o.model, &model))
    throw CliError("--model: '" + o.model + "' is not one of full, averaged, actuator");
  if (o.gains == "constant") s.tracking.gains = TrackingSettings::Gains::kConstant;
  else if (o.gains == "tvlqr") s.tracking.gains = TrackingSettings::Gains::kTvlqr;
  else if (!o.gains.empty()) throw CliError("--gains: '" + o.gains + "' is not one of constant, tvlqr");
  if (s.spatial) return run_spatial_track(s, o, model);
  ReferenceTrajectory reference = load_reference(o.reference, s);
  if ((reference.x.front() - s.initial_state).norm() > 1e-6)
    std::fprintf(stderr, "unthrottled: note: %s starts away from the scenario's initial_state; "
                 "the flight starts at initial_state\n", o.reference.c_str());
  const double reference_end = reference.final_time();
  const ModelFlight f = track_reference(s, std::move(reference), model);
  const FlightRecord& flight = f.record;
  const std::string dir = o.out.empty() ? "out/" + s.name + "/track/" + to_string(model) : o.out;
  nlohmann::ordered_json summary = flight_summary(s, f.setup, flight);
  if (o.guidance || (s.guidance && !o.no_guidance)) {
    // The re-plans start from the scenario's plan warm-started from the reference (the
    // same landing when the reference is this scenario's plan); the flight starts on the
    // reference itself.
    const PlanRun run = plan_scenario(s, o.reference);
    require_solved(s, run, dir + "/guided");
    summary["guidance"] = fly_guided(s, run, f.setup.tracking, o.truth, o.reference, dir + "/guided");
    summary["guidance"]["replan_basis"] = {{"plan_touchdown_time_s", run.result.trajectory.tf},
                                           {"reference_end_time_s", reference_end}};
  }
  make_directories(dir);
  write_file_atomic(dir + "/trajectory.csv", trajectory_csv(flight));
  write_file_atomic(dir + "/summary.json", json_text(summary));
  const State& x = flight.x.back();
  std::printf("%-8s %-9s t = %7.3f s  px = %+.4f m  vx = %+.4f m/s  vz = %+.4f m/s  -> %s\n",
              to_string(model), to_string(flight.stop_reason), flight.t.back(), x[state::kPx],
              x[state::kVx], x[state::kVz], dir.c_str());
  if (summary.contains("guidance")) {
    print_guided_summary(summary["guidance"]);
    std::printf("-> %s/guided\n", dir.c_str());
  }
}

const CommandRegistration kTrack(60, [](CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* cmd = app.add_subcommand(
      "track", "Fly a planned reference (reference.csv) with the tracking law; write trajectory.csv and summary.json");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file")->required();
  cmd->add_option("--reference", o->reference, "Planned reference.csv")->required();
  cmd->add_option("--model", o->model, "full | averaged | actuator (default full)");
  cmd->add_option("--gains", o->gains, "constant | tvlqr (default: the scenario's tracking.gains)");
  cmd->add_option("--out", o->out, "Output directory (default out/<scenario>/track/<model>)");
  cmd->add_flag("--guidance", o->guidance,
                "Also fly the guided flight (needs the scenario's guidance: and planner: sections; "
                "default when it has them)");
  cmd->add_flag("--no-guidance", o->no_guidance, "Skip the guided flight of a guidance: section")
      ->excludes("--guidance");
  cmd->add_option("--dispersed-run", o->truth.dispersed_run,
                  "Guided flight: fly this run of the dispersions instead of the nominal truth");
  cmd->add_option("--seed", o->truth.seed, "Seed of --dispersed-run (as montecarlo --seed)");
  cmd->callback([o] { run_track(*o); });
});

// A flight log's report: compare.json and log_on_plan.csv under --out, the JSON or the text
// on stdout; called once every result is computed, so a refused log writes nothing.
void report_compare_log(const CompareOptions& o, const std::string& json, const std::string& csv,
                        const std::string& text) {
  if (!o.out.empty()) {
    make_directories(o.out);
    write_file_atomic(o.out + "/compare.json", json);
    write_file_atomic(o.out + "/log_on_plan.csv", csv);
  }
  std::cout << (o.json ? json : text);
}

void run_compare_log(const CompareOptions& o, const CsvTable& reference) {
  const LogAlignOption align = parse_log_align(o.align);
  const TrajectorySamples planned = trajectory_samples(reference);
  const LogComparison c = compare_log(planned, planned_ignition_time(reference),
                                      flight_log(read_csv(o.flown), o.columns), align);
  report_compare_log(o, json_text(comparison_json(c.comparison)), log_on_plan_csv(planned, c),
                     comparison_text(c.comparison));
}

void run_spatial_compare_log(const CompareOptions& o, const CsvTable& reference) {
  const LogAlignOption align = parse_log_align(o.align);
  const SpatialTrajectory planned = spatial_trajectory(reference);
  const SpatialLogComparison c = compare_spatial_log(planned, planned_ignition_time(reference),
                                                     spatial_flight_log(read_csv(o.flown), o.columns), align);
  report_compare_log(o, json_text(spatial_comparison_json(c.comparison)), spatial_log_on_plan_csv(planned, c),
                     spatial_comparison_text(c.comparison));
}

const CommandRegistration kCompare(70, [](CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Planned versus flown (a trajectory.csv, or a flight log with --columns): per-state RMS "
      "and max deviation, touchdown errors");
  cmd->add_option("planned", o->planned, "Planned reference.csv")->required();
  cmd->add_option("flown", o->flown, "Flown trajectory.csv, or a flight log (CSV) with --columns")
      ->required();
  CLI::Option* columns = cmd->add_option("--columns", o->columns,
                  "Flight log mode: the log's columns as states, NAME=COLUMN[*SCALE][+OFFSET|-OFFSET] "
                  "comma-separated, NAME one of t, px, pz, vx, vz, theta, q in SI units (a spatial "
                  "plan: t, px, py, pz, vx, vy, vz, qw, qx, qy, qz, wx, wy, wz, the quaternion "
                  "scalar first, body to inertial, all four or none) (value = column * SCALE + "
                  "OFFSET), t required, e.g. t=time_ms*0.001,pz=alt_m-1.5; unmapped states are "
                  "not compared");
  cmd->add_option("--align", o->align,
                  "Flight log mode: put the log on the plan's clock at touchdown (pz reaching 0; "
                  "default), at ignition (the vertical acceleration's rise; a motor plan) or by "
                  "SECONDS (log time - plan time); the log is then linearly interpolated at the "
                  "plan's samples")
      ->needs("--columns");
  cmd->add_option("--out", o->out,
                  "Flight log mode: write compare.json and log_on_plan.csv to this directory")
      ->needs("--columns");
  cmd->add_flag("--json", o->json, "Print JSON");
  cmd->callback([o, columns] {
    const CsvTable planned = read_csv(o->planned);
    if (planned.has("py")) {  // a spatial plan
      if (columns->count() > 0) return run_spatial_compare_log(*o, planned);
      const SpatialComparison c = compare_spatial(spatial_trajectory(planned), spatial_trajectory(read_csv(o->flown)));
      if (o->json) std::cout << json_text(spatial_comparison_json(c));
      else std::cout << spatial_comparison_text(c);
      return;
    }
    if (columns->count() > 0) return run_compare_log(*o, planned);
    const Comparison c = compare_trajectories(trajectory_samples(read_csv(o->planned)),
                                              trajectory_samples(read_csv(o->flown)));
    if (o->json) std::cout << json_text(comparison_json(c));
    else std::cout << comparison_text(c);
  });
});

}  // namespace
}  // namespace unthrottled
