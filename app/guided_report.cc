#include "app/guided_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/errors.h"
#include "app/output.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/mission/compare.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {

std::string replans_csv(const std::vector<ReplanRecord>& replans) {
  std::string out =
      "t,t_active,status,applied,iterations,solve_ms,horizon_s,touchdown_time_s,thrust_scale,"
      "thrust_scale_sigma,force_x_n,force_z_n,widened,burn_time_stretch,burn_time_stretch_sigma\n";
  for (const ReplanRecord& r : replans) {
    out += number_text(r.t) + "," + number_text(r.t_active) + "," + to_string(r.status) + "," +
           (r.applied ? "1" : "0") + "," + std::to_string(r.iterations) + "," +
           number_text(r.solve_ms) + "," + number_text(r.horizon) + "," +
           number_text(r.touchdown_time) + "," + number_text(r.estimate.thrust_scale) + "," +
           number_text(r.estimate.thrust_scale_sigma) + "," + number_text(r.estimate.force[0]) +
           "," + number_text(r.estimate.force[1]) + "," + (r.widened ? "1" : "0") + "," +
           number_text(r.estimate.burn_time_stretch) + "," +
           number_text(r.estimate.burn_time_stretch_sigma) + "\n";
  }
  return out;
}

std::string guided_trajectory_csv(const std::vector<DispersedSample>& trace, const OscillatoryLaw& law) {
  std::string out = "t,px,pz,vx,vz,theta,q,delta_bar,A,delta\n";
  for (const DispersedSample& s : trace) {
    out += number_text(s.t);
    for (int k = 0; k < kStateDim; ++k) out += "," + number_text(s.x[k]);
    const double delta =
        gimbal_angle(law, s.command.amplitude, oscillation_phase_sin(law, s.t), s.command.delta_bar);
    out += "," + number_text(s.command.delta_bar) + "," + number_text(s.command.amplitude) + "," +
           number_text(delta) + "\n";
  }
  return out;
}

nlohmann::ordered_json replans_json(const std::vector<ReplanRecord>& replans) {
  int failures = 0, applied = 0;
  for (const ReplanRecord& r : replans) {
    failures += r.status != PlanStatus::kSolved;
    applied += r.applied;
  }
  return replans_summary_json(replan_extra(replans, failures), applied);
}

namespace {

nlohmann::ordered_json outcome_json(const RunOutcome& o) {
  return {{"stop_reason", to_string(o.flight.stop_reason)}, {"stop_time_s", o.flight.stop_time},
          {"position_error_m", o.position_error}, {"speed_m_s", o.speed},
          {"tilt_deg", o.tilt * 180.0 / 3.141592653589793}, {"success", o.success}};
}

}  // namespace

nlohmann::ordered_json fly_guided(const Scenario& s, const PlanRun& run,
                                  const std::shared_ptr<const Tracking>& tracking,
                                  const GuidedTruth& truth, const std::string& planned_csv,
                                  const std::string& guided_dir) {
  const LqrResult hover = scenario_lqr(s);
  CampaignSetup setup = scenario_campaign(s, gain_matrix(hover));
  if (truth.dispersed_run < 0) {
    // The nominal truth: no spreads, and the gimbal the dispersed truth flies behind (the
    // nominal actuator where it has one), which the plan's thrust factor may model.
    const DispersedModel model = setup.dispersions.model;
    setup.dispersions = without_spreads(setup.dispersions);
    setup.dispersions.model = model;
  }
  setup.tracking = tracking;
  if (s.motor) setup.law.motor = tracking->reference.motor;  // lit at the plan's ignition
  setup.target_px = s.planner->target_px;
  auto plan = scenario_guidance_plan(s, hover, run.problem, run.result);
  CampaignSetup guided_setup = setup;
  if (s.motor && s.guidance->design_thrust_scale != 1.0) {
    // The guided flight commands the ignition of the plan for the design motor (the
    // campaign's job plans it so); the open-loop one flies `tracking`.
    const MonteCarloJob job = montecarlo_job(s, std::nullopt, false);
    if (!job.ready()) throw CliError(s.file + ": guidance: the design motor's plan did not solve");
    guided_setup.tracking = job.setup.tracking;
    guided_setup.law.motor = job.setup.law.motor;
    plan = job.guidance;
  }
  const int index = std::max(0, truth.dispersed_run);
  std::vector<DispersedSample> guided_trace, open_trace;
  const GuidedRun guided = fly_guided_run(guided_setup, plan, truth.seed, index, &guided_trace);
  RunRandom random(truth.seed, static_cast<std::uint64_t>(index));
  const RunDraw draw = draw_run(setup, &random);
  const RunOutcome open = fly_drawn(setup, index, draw, &random, nullptr, &open_trace);
  make_directories(guided_dir);
  const std::string guided_csv = guided_trajectory_csv(guided_trace, guided_setup.law);
  write_file_atomic(guided_dir + "/trajectory.csv", guided_csv);
  write_file_atomic(guided_dir + "/open_loop_trajectory.csv", guided_trajectory_csv(open_trace, setup.law));
  write_file_atomic(guided_dir + "/replans.csv", replans_csv(guided.replans));
  nlohmann::ordered_json j;
  j["truth"] = truth.dispersed_run < 0 ? "nominal" : "dispersed";
  if (truth.dispersed_run >= 0) {
    j["run"] = index;
    j["seed"] = truth.seed;
  }
  j["guided"] = outcome_json(guided.outcome);
  j["open_loop"] = outcome_json(open);
  j["replans"] = replans_json(guided.replans);
  if (guided.ignition_time)
    j["ignition"] = {{"planned_s", guided_setup.law.motor->ignition_time()},
                     {"estimated_s", *guided.ignition_time},
                     {"thrust_scale", *guided.ignition_thrust_scale}};
  j["compare"] = comparison_json(compare_trajectories(trajectory_samples(read_csv(planned_csv)),
                                                      trajectory_samples(read_csv(guided_dir + "/trajectory.csv"))));
  return j;
}

void print_guided_summary(const nlohmann::ordered_json& guidance) {
  for (const char* law : {"open_loop", "guided"}) {
    const auto& g = guidance[law];
    std::printf("%-9s %-10s %9.3f  position error %.4f m, speed %.4f m/s, %s\n", law,
                g["stop_reason"].get<std::string>().c_str(), g["stop_time_s"].get<double>(),
                g["position_error_m"].get<double>(), g["speed_m_s"].get<double>(),
                g["success"].get<bool>() ? "success" : "FAILS the touchdown criteria");
  }
  std::printf("re-plans: %d (%d failed)\n", guidance["replans"]["replans"].get<int>(),
              guidance["replans"]["replan_failures"].get<int>());
}

}  // namespace unthrottled
