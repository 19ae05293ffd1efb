#include "unthrottled/mission/spatial_guided_fly.h"

#include <cmath>

#include "unthrottled/campaign/random.h"
#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {

std::shared_ptr<const spatial::GuidancePlan> spatial_guidance_plan(const Scenario& s, const SpatialPlanRun& run) {
  if (!run.solved()) throw InputError(s.file + ": guidance: the pre-flight spatial plan did not solve");
  auto plan = std::make_shared<spatial::GuidancePlan>();
  plan->settings = s.guidance.value_or(GuidanceSettings{});
  plan->problem = run.problem;
  plan->initial = run.result;
  // The hover LQR and the scenario are copied into the closure: one CARE solve per flight.
  plan->make_tracking = [s](spatial::ReferenceTrajectory reference) {
    return spatial_tracking(s, std::move(reference));
  };
  return plan;
}

spatial::DispersedClosedLoop spatial_guided_loop(const Scenario& s, const spatial::GuidancePlan& plan,
                                                 const spatial::Vehicle& truth) {
  const spatial::FlightSetup setup = scenario_spatial_flight(s, PlantModel::kFull);
  spatial::DispersedClosedLoop loop;
  loop.plant = truth;
  loop.law = setup.law;
  loop.reference = setup.reference;
  loop.tracking = spatial::initial_tracking(plan);
  loop.control_period = setup.options.step;
  return loop;
}

SpatialGuidedFlight fly_spatial_guided(const Scenario& s, std::shared_ptr<const spatial::GuidancePlan> plan,
                                       const spatial::Vehicle& truth, bool guided,
                                       std::optional<double> touchdown_speed_max) {
  const spatial::FlightSetup setup = scenario_spatial_flight(s, PlantModel::kFull);
  const spatial::DispersedClosedLoop loop = spatial_guided_loop(s, *plan, truth);
  RunRandom random(0, 0);  // no sensor noise: nothing is drawn
  SpatialGuidedFlight out;
  std::optional<spatial::InFlightGuidance> guidance;
  if (guided) guidance.emplace(plan, setup.law, setup.options.step, touchdown_speed_max);
  out.flight = spatial::fly_dispersed(loop, setup.initial_state, setup.options, spatial::SensorNoise{}, 0, &random,
                                      guidance ? &*guidance : nullptr);
  if (guidance) {
    out.replans = guidance->replans();
    out.estimate = guidance->estimate();
  }
  namespace st = spatial::state;
  const PlannerSettings& ps = plan->problem.settings;
  out.position_error = std::hypot(out.flight.final_state[st::kPx] - ps.target_px,
                                  out.flight.final_state[st::kPy] - ps.target_py);
  out.speed = out.flight.final_state.segment<3>(st::kVx).norm();
  return out;
}

nlohmann::ordered_json spatial_guided_json(const Scenario& s, const SpatialPlanRun& run) {
  std::optional<double> speed_max;
  if (s.dispersions) speed_max = s.dispersions->touchdown.speed_max;
  const SpatialGuidedFlight g = fly_spatial_guided(s, spatial_guidance_plan(s, run), s.spatial->vehicle, true, speed_max);
  nlohmann::ordered_json j;
  j["truth"] = "nominal";
  j["stop_reason"] = to_string(g.flight.stop_reason);
  j["stop_time_s"] = g.flight.stop_time;
  j["touchdown_position_error_m"] = g.position_error;
  j["touchdown_speed_mps"] = g.speed;
  nlohmann::ordered_json replans = nlohmann::ordered_json::array();
  for (const spatial::ReplanRecord& r : g.replans)
    replans.push_back({{"t", r.t}, {"status", to_string(r.status)}, {"applied", r.applied},
                       {"warm_iterate", r.warm_iterate}, {"widened", r.widened},
                       {"iterations", r.iterations}, {"horizon_s", r.horizon}});
  j["replans"] = replans;
  j["estimate"] = {{"thrust_scale", g.estimate.thrust_scale},
                   {"force_n", {g.estimate.force[0], g.estimate.force[1], g.estimate.force[2]}}};
  return j;
}

}  // namespace unthrottled
