// The program's main jobs as library calls: fly a scenario's regulation law (`simulate`),
// fly a planned reference (`track`), and plan + fly + compare (`fly`). Each returns what
// the command writes to its files (the CLI only formats and writes them).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/mission/compare.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// One flight and how it was set up (its law's gains go into summary.json).
struct ModelFlight {
  FlightSetup setup;
  FlightRecord record;
};

/// Setpoint regulation with the hover LQR law, one flight per model (empty: the
/// scenario's simulation.models).
std::vector<ModelFlight> simulate_scenario(const Scenario& s, std::vector<PlantModel> models = {});

/// One flight of a spatial scenario and how it was set up.
struct SpatialModelFlight {
  spatial::FlightSetup setup;
  spatial::FlightRecord record;
};

/// simulate_scenario for a spatial scenario (its spatial section): the spatial law.
std::vector<SpatialModelFlight> simulate_spatial_scenario(const Scenario& s,
                                                          std::vector<PlantModel> models = {});

/// The flights that follow `reference` with the scenario's tracking law (constant hover
/// gains or TVLQR, computed once and shared), one per model; with a motor the law's motor
/// is the reference's (lit when the plan lights it).
std::vector<FlightSetup> tracking_setups(const Scenario& s, ReferenceTrajectory reference,
                                         const std::vector<PlantModel>& models);

/// Flies `reference` with one model.
ModelFlight track_reference(const Scenario& s, ReferenceTrajectory reference, PlantModel model);

struct TrackedFlight {
  ModelFlight flight;
  Comparison comparison;  ///< against the plan's reference samples
};

/// Flies the plan's reference with every model of tracking.models and compares each
/// flight with it. The plan should be solved (the CLI refuses to fly a failed plan).
std::vector<TrackedFlight> fly_plan(const Scenario& s, const PlanRun& run);

/// compare.json: scenario, plan (plan.json), gains, compare {model: comparison}.
nlohmann::ordered_json fly_json(const Scenario& s, const PlanRun& run,
                                const std::vector<TrackedFlight>& flights);

}  // namespace unthrottled
