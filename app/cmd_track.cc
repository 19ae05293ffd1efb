// Following a plan: `track` (fly a planned reference with a plant model) and `compare`
// (planned versus flown).
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/errors.h"
#include "app/flight_report.h"
#include "app/output.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/scenario/reference_file.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {
namespace {

struct TrackOptions {
  std::string scenario, reference, model = "full", out, gains;
};

struct CompareOptions {
  std::string planned, flown;
  bool json = false;
};

void run_track(const TrackOptions& o) {
  Scenario s = load_scenario(o.scenario);
  PlantModel model;
  if (!parse_plant_model(o.model, &model))
    throw CliError("--model: '" + o.model + "' is not one of full, averaged, actuator");
  if (o.gains == "constant") s.tracking.gains = TrackingSettings::Gains::kConstant;
  else if (o.gains == "tvlqr") s.tracking.gains = TrackingSettings::Gains::kTvlqr;
  else if (!o.gains.empty()) throw CliError("--gains: '" + o.gains + "' is not one of constant, tvlqr");
  ReferenceTrajectory reference = load_reference(o.reference, s);
  if ((reference.x.front() - s.initial_state).norm() > 1e-6)
    std::fprintf(stderr, "unthrottled: note: %s starts away from the scenario's initial_state; "
                 "the flight starts at initial_state\n", o.reference.c_str());
  const ModelFlight f = track_reference(s, std::move(reference), model);
  const FlightRecord& flight = f.record;
  const std::string dir = o.out.empty() ? "out/" + s.name + "/track/" + to_string(model) : o.out;
  write_flight(dir, s, f.setup, flight);
  const State& x = flight.x.back();
  std::printf("%-8s %-9s t = %7.3f s  px = %+.4f m  vx = %+.4f m/s  vz = %+.4f m/s  -> %s\n",
              to_string(model), to_string(flight.stop_reason), flight.t.back(), x[state::kPx],
              x[state::kVx], x[state::kVz], dir.c_str());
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
  cmd->callback([o] { run_track(*o); });
});

const CommandRegistration kCompare(70, [](CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "Planned versus flown: per-state RMS and max deviation, touchdown errors");
  cmd->add_option("planned", o->planned, "Planned reference.csv")->required();
  cmd->add_option("flown", o->flown, "Flown trajectory.csv")->required();
  cmd->add_flag("--json", o->json, "Print JSON");
  cmd->callback([o] {
    const Comparison c = compare_trajectories(trajectory_samples(read_csv(o->planned)),
                                              trajectory_samples(read_csv(o->flown)));
    if (o->json) std::cout << json_text(comparison_json(c));
    else std::cout << comparison_text(c);
  });
});

}  // namespace
}  // namespace unthrottled
