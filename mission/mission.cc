#include "unthrottled/mission/mission.h"

#include <utility>

#include "unthrottled/scenario/setup.h"

namespace unthrottled {

std::vector<ModelFlight> simulate_scenario(const Scenario& s, std::vector<PlantModel> models) {
  if (models.empty()) models = s.models;
  const OscillatoryLaw law = scenario_law(s, gain_matrix(scenario_lqr(s)));
  std::vector<ModelFlight> flights;
  for (PlantModel m : models) {
    ModelFlight f{scenario_flight(s, m, law), {}};
    f.record = fly(f.setup);
    flights.push_back(std::move(f));
  }
  return flights;
}

std::vector<SpatialModelFlight> simulate_spatial_scenario(const Scenario& s,
                                                          std::vector<PlantModel> models) {
  if (models.empty()) models = s.models;
  std::vector<SpatialModelFlight> flights;
  for (PlantModel m : models) {
    SpatialModelFlight f{scenario_spatial_flight(s, m), {}};
    f.record = spatial::fly(f.setup);
    flights.push_back(std::move(f));
  }
  return flights;
}

std::vector<FlightSetup> tracking_setups(const Scenario& s, ReferenceTrajectory reference,
                                         const std::vector<PlantModel>& models) {
  const LqrResult hover = scenario_lqr(s);
  OscillatoryLaw law = scenario_law(s, gain_matrix(hover));
  if (s.motor) law.motor = reference.motor;  // lit at the planned ignition time
  const auto tracking = scenario_tracking(s, hover, std::move(reference));
  std::vector<FlightSetup> setups;
  for (PlantModel model : models) {
    FlightSetup setup = scenario_flight(s, model, law);
    setup.tracking = tracking;
    setups.push_back(std::move(setup));
  }
  return setups;
}

ModelFlight track_reference(const Scenario& s, ReferenceTrajectory reference, PlantModel model) {
  ModelFlight f{std::move(tracking_setups(s, std::move(reference), {model}).front()), {}};
  f.record = fly(f.setup);
  return f;
}

std::vector<TrackedFlight> fly_plan(const Scenario& s, const PlanRun& run) {
  const TrajectorySamples planned = trajectory_samples(planned_samples(run));
  std::vector<TrackedFlight> out;
  for (FlightSetup& setup : tracking_setups(s, planned_reference(s, run), s.tracking.models)) {
    TrackedFlight t{{std::move(setup), {}}, {}};
    t.flight.record = fly(t.flight.setup);
    t.comparison = compare_trajectories(planned, trajectory_samples(t.flight.record));
    out.push_back(std::move(t));
  }
  return out;
}

nlohmann::ordered_json fly_json(const Scenario& s, const PlanRun& run,
                                const std::vector<TrackedFlight>& flights) {
  nlohmann::ordered_json comparisons;
  for (const TrackedFlight& f : flights)
    comparisons[to_string(f.flight.record.model)] = comparison_json(f.comparison);
  nlohmann::ordered_json summary;
  summary["scenario"] = s.name;
  summary["plan"] = plan_json(s, run);
  summary["gains"] = s.tracking.gains == TrackingSettings::Gains::kTvlqr ? "tvlqr" : "constant";
  summary["compare"] = comparisons;
  return summary;
}

}  // namespace unthrottled
