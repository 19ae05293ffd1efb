// The analysis commands: `floquet` (multipliers of the hover periodic orbit, one frequency
// or a parallel sweep, paper Sec. 3.3, Fig. 9-11) and `controllability` (Kalman and
// Lie-bracket ranks of the extended system, Sec. 2.2). The sweep's frequencies are
// parallel::run_items items: threads, and MPI ranks under mpirun or srun.
#include <cmath>
#include <numbers>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "unthrottled/analysis/controllability.h"
#include "unthrottled/analysis/floquet.h"
#include "app/commands.h"
#include "unthrottled/analysis/discrete_floquet.h"
#include "app/distributed_command.h"
#include "app/floquet_record.h"
#include "app/perturbed_orbits.h"
#include "app/spatial_analysis.h"
#include "unthrottled/mission/analysis_json.h"
#include "unthrottled/controller/integral_action.h"
#include "app/errors.h"
#include "app/output.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/parallel/item_runner.h"

namespace unthrottled {
namespace {

struct FloquetCliOptions {
  std::string scenario;
  double nu_hz = 0.0;
  bool nu_given = false;
  std::string method = "variational";
  bool method_given = false;
  std::string model = "full";
  std::string orbit = "newton";
  bool orbit_given = false;
  bool json = false;
  std::string sweep;
  std::string out;
  int threads = 0;
  std::string perturbed;  // CSV of the perturbed orbits (Fig. 8)
  int periods = 1;
  double eps = 0.1;
};

void print_floquet(const Scenario& s, const FloquetResult& r, int steps) {
  std::printf("Floquet analysis of %s (%s model) at nu = %g Hz: period %.6g s, %d RK4 steps per period\n",
              s.name.c_str(), to_string(r.model), r.nu_hz, r.period, steps);
  std::printf("hover setpoint: px = %g m, pz = %g m, theta = %g deg (velocities and q zero)\n",
              s.setpoint[state::kPx], s.setpoint[state::kPz], s.setpoint[state::kTheta] * kRadToDeg);
  if (!r.orbit_exists) {
    std::printf("no periodic orbit: %s (%s search, %d periods integrated, last residual %.3g)\n",
                to_string(r.status), to_string(r.orbit_search), r.periods_integrated, r.residual);
    return;
  }
  if (r.orbit_search == OrbitSearch::kNewton)
    std::printf("periodic orbit found by Newton shooting after %d periods of integration: "
                "%d iterations, fixed-point residual %.2e\n\n",
                r.periods_integrated, r.newton_iterations, r.residual);
  else
    std::printf("periodic orbit found by integrating %d periods (the paper's way): "
                "change over the last period %.2e\n\n",
                r.periods_integrated, r.residual);
  std::printf("%-15s %16s %16s %16s\n", "coordinate", "x_Pi(0)", "peak-to-peak", "mean");
  for (Eigen::Index i = 0; i < r.orbit_point.size(); ++i)
    std::printf("%-15s %16.8g %16.8g %16.8g\n", coordinate_name(i, r.model).c_str(), r.orbit_point[i],
                r.peak_to_peak[i], r.orbit_mean[i]);
  std::printf("\nhover pz offset (mean pz over the orbit - setpoint): %+.6g m\n", r.hover_pz_offset);
  std::printf("\nFloquet multipliers (monodromy by %s) and exponents ln(mu)/Pi:\n", to_string(r.method));
  std::printf("%14s %14s %12s %14s %14s\n", "re(mu)", "im(mu)", "|mu|", "re [1/s]", "im [1/s]");
  for (Eigen::Index i = 0; i < r.multipliers.size(); ++i)
    std::printf("%14.8f %14.8f %12.8f %14.6f %14.6f\n", r.multipliers[i].real(),
                r.multipliers[i].imag(), std::abs(r.multipliers[i]), r.exponents[i].real(),
                r.exponents[i].imag());
  std::printf("\nmax |mu| = %.8f: %s\n", r.max_abs_multiplier,
              r.stable ? "stable (all multipliers inside the unit circle)" : "NOT stable");
}

// --nu, --sweep, --out and --threads, for the planar and the spatial analysis.
void check_sweep_options(const FloquetCliOptions& o) {
  if (o.nu_given && !(o.nu_hz > 0.0 && std::isfinite(o.nu_hz)))
    throw CliError("--nu: must be a frequency > 0 Hz, got " + number_text(o.nu_hz));
  if (o.nu_given && !o.sweep.empty()) throw CliError("--nu: give either --nu or --sweep, not both");
  if (!o.out.empty() && o.sweep.empty()) throw CliError("--out: only with --sweep");
  if (o.threads < 0) throw CliError("--threads: must be >= 0 (0: all cores)");
}

// The spatial analysis has one orbit search (transient) and one monodromy (central
// differences in the chart); the options it has no counterpart for are refused.
void run_spatial_floquet_command(const Scenario& s, const FloquetCliOptions& o) {
  const std::string spatial = " (" + s.file + " is a spatial scenario)";
  if (o.method_given && o.method != "central")
    throw CliError("--method: the spatial floquet has central differences only, not '" + o.method + "'" + spatial);
  if (o.orbit_given && o.orbit != "transient")
    throw CliError("--orbit: the spatial floquet finds the orbit by transient integration only, not '" + o.orbit +
                   "'" + spatial);
  if (!o.perturbed.empty()) throw CliError("--perturbed: not for a spatial scenario" + spatial);
  check_sweep_options(o);
  SpatialFloquetRequest request;
  request.scenario_file = o.scenario;
  request.nu_hz = o.nu_given ? o.nu_hz : 0.0;
  request.model = o.model;
  request.json = o.json;
  request.sweep = o.sweep;
  request.out = o.out;
  request.threads = o.threads;
  run_spatial_floquet(s, request);
}

void run_floquet(const FloquetCliOptions& o) {
  Scenario s = load_scenario(o.scenario);
  if (s.spatial) return run_spatial_floquet_command(s, o);
  FloquetOptions options;
  if (!parse_monodromy_method(o.method, &options.method))
    throw CliError("--method: '" + o.method + "' is not one of paper, central, variational");
  if (!parse_orbit_search(o.orbit, &options.orbit_search))
    throw CliError("--orbit: '" + o.orbit + "' is not one of newton, transient");
  PlantModel model;
  if (!parse_plant_model(o.model, &model))
    throw CliError("--model: '" + o.model + "' is not one of full, averaged, actuator");
  check_sweep_options(o);
  if (!o.perturbed.empty() && !o.sweep.empty()) throw CliError("--perturbed: not with --sweep");
  if (!o.perturbed.empty() && model != PlantModel::kFull)
    throw CliError("--perturbed: only with --model full");
  if (!(o.periods >= 1 && o.periods <= 10000))
    throw CliError("--periods: = " + std::to_string(o.periods) + " must be in [1, 10000]");
  if (!(o.eps > 0.0 && o.eps <= 1.0))
    throw CliError("--eps: = " + number_text(o.eps) + " is outside (0, 1]");
  // The scenario fixes the RK4 steps per period; --nu and --sweep keep that count.
  options.steps_per_period = std::max(8, static_cast<int>(std::lround(s.period() / s.step)));
  s.setpoint = hover_setpoint(s.setpoint);
  if (o.nu_given) s.controller.nu_hz = o.nu_hz;
  const OscillatoryLaw law = scenario_law(s, gain_matrix(scenario_lqr(s)));
  const FlightSetup setup = scenario_flight(s, model, law);
  if (setup.sampling.discrete()) {  // the period condition, checked once for every frequency
    for (double nu : o.sweep.empty() ? std::vector<double>{s.controller.nu_hz} : parse_sweep(o.sweep)) {
      FlightSetup at = setup;
      at.law.omega = 2.0 * std::numbers::pi * nu;
      if (const std::string problem = discrete_floquet_problem(at, options.steps_per_period); !problem.empty())
        throw CliError(s.file + ": controller.rate_hz: " + problem);
    }
    if (setup.integral) throw CliError(s.file + ": controller.rate_hz: floquet of the discrete law has no integral action");
    if (!o.perturbed.empty()) throw CliError("--perturbed: only for the continuous law (controller.rate_hz 0)");
  }

  if (o.sweep.empty()) {
    const FloquetResult r = floquet_analysis(setup, options);
    if (o.json) std::cout << json_text(floquet_json(r));
    else print_floquet(s, r, options.steps_per_period);
    std::cout.flush();
    if (!r.orbit_exists)
      throw CliError("no periodic orbit at nu = " + number_text(r.nu_hz) + " Hz (" +
                         to_string(r.status) + ")",
                     3);
    if (!o.perturbed.empty()) {
      write_file_atomic(o.perturbed, perturbed_orbits_csv(setup, r, options.steps_per_period,
                                                          o.periods, o.eps));
      if (!o.json)
        std::printf("perturbed orbits x_Pi(0) + %g |x_i| e_i over %d period(s) -> %s\n", o.eps,
                    o.periods, o.perturbed.c_str());
    }
    return;
  }

  const std::vector<double> nu = parse_sweep(o.sweep);
  const SweepJob job{o.scenario, o.sweep, o.model, o.method, o.orbit, o.threads};
  const std::optional<std::vector<FloquetResult>> swept = run_sweep<FloquetResult>(
      job, nu, [&](double f) { return floquet_record(floquet_at_frequency(setup, f, options)); },
      floquet_from_record);
  if (!swept) return;  // rank 0 reports
  const std::vector<FloquetResult>& results = *swept;
  if (!o.out.empty()) write_file_atomic(o.out, sweep_csv(results));
  if (o.json) {
    std::cout << json_text(floquet_sweep_json(s, model, options, results));
    return;
  }
  print_sweep(s.name, model, options.method, options.steps_per_period, results, o.out);
}

void print_point(const ControllabilityPoint& p) {
  std::printf("%-30s T = %7.3f N  vx = %+.2f  vz = %+.2f  theta = %+6.1f deg  q = %+.2f  delta = %+6.1f deg"
              "   Kalman rank %d, Lie rank %d\n",
              p.label.c_str(), p.thrust, p.s[extended::kVx], p.s[extended::kVz],
              p.s[extended::kTheta] * kRadToDeg, p.s[extended::kQ],
              p.s[extended::kDelta] * kRadToDeg, p.kalman_rank, p.lie_rank);
}

struct ControllabilityCliOptions {
  std::string scenario;
  bool json = false;
};

void run_controllability(const ControllabilityCliOptions& o) {
  const Scenario s = load_scenario(o.scenario);
  if (s.spatial) return run_spatial_controllability(s, o.json);
  const ControllabilityReport r = controllability_report(s.vehicle, s.controller.thrust_factor_model);
  const ControllabilityPoint& hover = r.points.front();
  const bool drops = r.zero_thrust.lie_rank < hover.lie_rank;
  if (o.json) {
    std::cout << json_text(controllability_json(s, r));
    return;
  }
  std::printf("Controllability of %s: extended state s = [vx, vz, theta, q, delta], input delta'\n",
              s.name.c_str());
  std::printf("Kalman matrix [B, AB, ..., A^4 B] of the linearization; Lie-bracket matrix\n"
              "[g, [f,g], [f,[f,g]], [f,[f,[f,g]]], [[f,g],g]] (full rank %d = locally accessible)\n\n",
              r.state_dim);
  for (const auto& p : r.points) print_point(p);
  print_point(r.zero_thrust);
  std::printf("\nat hover: Kalman rank %d (the linearization cannot move vz), Lie rank %d%s\n",
              hover.kalman_rank, hover.lie_rank,
              hover.lie_rank == r.state_dim ? " ([[f,g],g] moves vz)" : "");
  std::printf("at T = 0: Lie rank %d: %s\n", r.zero_thrust.lie_rank,
              drops ? "the rank drops, as the theory says (no thrust, no authority)"
                    : "no drop (unexpected)");
  std::printf("T/W = %.6g; admissible interval for hover by oscillation (eq. 29): (%g, %.6g): %s\n",
              r.thrust_to_weight, r.min_thrust_to_weight, r.max_thrust_to_weight,
              r.hover_capable ? "inside" : "OUTSIDE");
}

const CommandRegistration kFloquet(30, [](CLI::App& app) {
  auto o = std::make_shared<FloquetCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "floquet", "Floquet multipliers of the hover periodic orbit (one nu, or a sweep; planar or spatial)");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file (its setpoint, held at constant altitude)")
      ->required();
  CLI::Option* nu = cmd->add_option("--nu", o->nu_hz, "Oscillation frequency, Hz (default: the scenario's)");
  CLI::Option* method = cmd->add_option("--method", o->method,
                                        "Monodromy: paper | central | variational (default variational; "
                                        "a spatial scenario: central only)");
  cmd->add_option("--model", o->model, "full | averaged | actuator (default full)");
  CLI::Option* orbit = cmd->add_option(
      "--orbit", o->orbit,
      "Orbit search: newton (shooting, default) | transient (the paper's: integrate until the transient has "
      "gone; a spatial scenario: transient only)");
  cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  cmd->add_option("--sweep", o->sweep, "LO:HI:STEP in Hz: sweep nu on all cores");
  cmd->add_option("--out", o->out, "With --sweep: write one CSV row per nu to FILE");
  cmd->add_option("--threads", o->threads, "With --sweep: worker threads (default 0: all cores)");
  cmd->add_option("--perturbed", o->perturbed,
                  "Write the orbit and its perturbed orbits x_Pi(0) + eps |x_i| e_i to CSV (Fig. 8)");
  cmd->add_option("--periods", o->periods, "With --perturbed: periods to integrate (default 1)");
  cmd->add_option("--eps", o->eps, "With --perturbed: eps (default 0.1, the paper's)");
  cmd->callback([o, nu, method, orbit] {
    o->nu_given = nu->count() > 0;
    o->method_given = method->count() > 0;
    o->orbit_given = orbit->count() > 0;
    run_distributed([&] { run_floquet(*o); });
  });
});

const CommandRegistration kControllability(40, [](CLI::App& app) {
  auto o = std::make_shared<ControllabilityCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "controllability", "Kalman and Lie-bracket ranks of the extended system (gimbal angles as states)");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file (its vehicle)")->required();
  cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  cmd->callback([o] { run_controllability(*o); });
});

}  // namespace
}  // namespace unthrottled
