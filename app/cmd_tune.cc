// `tune`: choose the oscillation frequency nu by a coarse sweep and NLopt BOBYQA
// (campaign/tuner.h; the objectives are mission/tune_objectives.h), within [nu_min, nu_max] where nu_max is set by the actuator bandwidth
// (half its natural frequency, in Hz) when the scenario has one.
//   --objective floquet: the largest Floquet multiplier |mu| of the hover orbit (actuator
//                        model when the scenario has an actuator, else full), as `floquet`.
//   --objective floquet_rate: the largest real part of the Floquet exponents ln(mu)/Pi (1/s):
//                        decay per second rather than per period (max |mu| alone favours
//                        long periods, mu ~ exp(lambda / nu)).
//   --objective landing: p95 of the touchdown position error over a Monte Carlo campaign
//                        with common random numbers (same seed and runs at every nu);
//                        its runs are parallel::run_items items shared by every MPI rank,
//                        which all follow the same optimizer path (rank 0 prints).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>

#include "app/commands.h"
#include "app/distributed_command.h"
#include "app/errors.h"
#include "app/output.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/campaign/tuner.h"
#include "unthrottled/mission/tune_objectives.h"
#include "unthrottled/parallel/item_runner.h"
#include "unthrottled/parallel/record.h"
#include "unthrottled/parallel/world.h"

namespace unthrottled {
namespace {

struct TuneOptions {
  std::string scenario;
  std::string objective = "floquet";
  double nu_min = 0.5;
  double nu_max = 0.0;  ///< 0: from the actuator bandwidth (or 10 Hz without actuator)
  int sweep_points = 19;
  int runs = 100;
  std::uint64_t seed = 1;
  int threads = 2;
  bool json = false;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

void run_tune(const TuneOptions& o) {
  const Scenario s = load_planar_scenario(o.scenario, "tune");
  if (o.objective != "floquet" && o.objective != "floquet_rate" && o.objective != "landing")
    throw CliError("--objective: '" + o.objective + "' is not one of floquet, floquet_rate, landing");
  if (o.threads < 1) throw CliError("--threads: must be >= 1");
  if (o.runs < 1) throw CliError("--runs: must be >= 1");
  if (o.sweep_points < 2 || o.sweep_points > 1000) throw CliError("--sweep-points: must be in [2, 1000]");
  const double bandwidth_hz =
      s.actuator ? s.actuator->natural_frequency / (2.0 * std::numbers::pi) : kInf;
  TunerOptions t;
  t.nu_min = o.nu_min;
  t.nu_max = o.nu_max > 0.0 ? o.nu_max : (s.actuator ? 0.5 * bandwidth_hz : 10.0);
  if (!(t.nu_min > 0.0)) throw CliError("--nu-min: must be > 0 Hz");
  if (!(t.nu_max > t.nu_min)) throw CliError("--nu-max: must be above --nu-min = " + number_text(t.nu_min));
  if (t.nu_max > bandwidth_hz)
    throw CliError("--nu-max: " + number_text(t.nu_max) + " Hz is above the actuator's natural frequency " +
                   number_text(bandwidth_hz) + " Hz");
  t.sweep_points = o.sweep_points;
  const bool rate = o.objective == "floquet_rate";
  const bool floquet = o.objective == "floquet" || rate;
  t.threads = floquet ? o.threads : 1;  // a campaign uses the threads itself
  auto objective = [&](double nu) {
    return floquet ? floquet_objective(s, nu, rate) : landing_objective(s, nu, o.runs, o.seed, o.threads);
  };
  const TunerResult r = tune_frequency(objective, t);
  const double own = objective(s.controller.nu_hz);
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); };
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["objective"] = rate ? "max_floquet_exponent_real_1_s"
                        : (floquet ? "max_abs_multiplier" : "touchdown_position_error_p95_m");
  j["model"] = floquet ? (s.actuator ? "actuator" : "full")
                       : (scenario_dispersions(s).model == DispersedModel::kActuator ? "actuator" : "full");
  j["nu_min_hz"] = t.nu_min;
  j["nu_max_hz"] = t.nu_max;
  j["found"] = r.found;
  j["best_nu_hz"] = r.nu_hz;
  j["best_value"] = num(r.value);
  j["scenario_nu_hz"] = s.controller.nu_hz;
  j["scenario_value"] = num(own);
  j["improvement"] = num(own - r.value);
  j["evaluations"] = r.evaluations + 1;
  j["nlopt_status"] = r.nlopt_status;
  if (!floquet) {
    j["runs"] = o.runs;
    j["seed"] = o.seed;
  }
  nlohmann::ordered_json sweep = nlohmann::ordered_json::array();
  for (const auto& p : r.sweep) sweep.push_back({{"nu_hz", p.nu_hz}, {"value", num(p.value)}});
  j["sweep"] = sweep;
  if (!parallel::is_root()) {  // every rank took the same path; rank 0 reports
    if (!r.found) throw parallel::JobError("", 3);  // rank 0 says why
    return;
  }
  if (o.json) {
    std::cout << json_text(j);
  } else {
    std::printf("tune %s (%s) over nu in [%g, %g] Hz: %d sweep points, then BOBYQA\n", s.name.c_str(),
                j["objective"].get<std::string>().c_str(), t.nu_min, t.nu_max, t.sweep_points);
    std::printf("%10s %16s\n", "nu [Hz]", "value");
    for (const auto& p : r.sweep) std::printf("%10.4f %16.8g\n", p.nu_hz, p.value);
    std::printf("best nu = %.5f Hz: %.8g (%s, %d evaluations)\n", r.nu_hz, r.value,
                r.nlopt_status.c_str(), r.evaluations);
    std::printf("scenario nu = %g Hz: %.8g\n", s.controller.nu_hz, own);
  }
  if (!r.found) throw parallel::JobError("tune: no nu in the bounds gave a finite objective", 3);
}

const CommandRegistration kTune(90, [](CLI::App& app) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand("tune", "Choose the oscillation frequency nu (sweep + NLopt BOBYQA)");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file")->required();
  cmd->add_option("--objective", o->objective, "floquet (largest multiplier) | floquet_rate (largest exponent) | landing (Monte Carlo p95)");
  cmd->add_option("--nu-min", o->nu_min, "Lower bound on nu, Hz");
  cmd->add_option("--nu-max", o->nu_max, "Upper bound on nu, Hz (default half the actuator bandwidth, or 10)");
  cmd->add_option("--sweep-points", o->sweep_points, "Points of the coarse sweep");
  cmd->add_option("--runs", o->runs, "Monte Carlo runs per evaluation (landing)");
  cmd->add_option("--seed", o->seed, "Seed of the common random numbers (landing)");
  cmd->add_option("--threads", o->threads, "Threads");
  cmd->add_flag("--json", o->json, "Print the result as JSON");
  cmd->callback([o] { run_distributed([&] { run_tune(*o); }); });
});

}  // namespace
}  // namespace unthrottled
