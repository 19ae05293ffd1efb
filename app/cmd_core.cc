// The core commands: `lqr` (hover gains and averaged closed-loop eigenvalues, Table 2)
// and `simulate` (closed-loop flights with the full, averaged or actuator model).
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/errors.h"
#include "app/flight_report.h"
#include "app/output.h"
#include "unthrottled/mission/analysis_json.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

void print_lqr(const Scenario& s, const LqrResult& lqr) {
  std::printf("Hover LQR for %s (Q = diag(%g, %g, %g, %g, %g, %g), R = diag(%g, %g))\n",
              s.name.c_str(), s.controller.q_diag[0], s.controller.q_diag[1],
              s.controller.q_diag[2], s.controller.q_diag[3], s.controller.q_diag[4],
              s.controller.q_diag[5], s.controller.r_diag[0], s.controller.r_diag[1]);
  std::printf("%-9s", "");
  for (const char* name : kStateNames) std::printf("%10s", name);
  std::printf("\n");
  const char* rows[] = {"K_delta", "K_dT"};
  for (int r = 0; r < kInputDim; ++r) {
    std::printf("%-9s", rows[r]);
    for (int i = 0; i < kStateDim; ++i) std::printf("%10.4f", lqr.K(r, i));
    std::printf("\n");
  }
  std::printf("\nAveraged closed-loop eigenvalues (eig(A0 - B0 K), Table 2):\n");
  std::printf("%-24s %14s %18s\n", "eigenvalue", "damping [-]", "frequency [rad/s]");
  const auto& ev = lqr.closed_loop_eigenvalues;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    char text[64];
    if (ev[i].imag() > 0.0 && i + 1 < ev.size() && std::abs(ev[i + 1] - std::conj(ev[i])) < 1e-9) {
      std::snprintf(text, sizeof text, "%.4g +/- %.4gi", ev[i].real(), ev[i].imag());
      ++i;
    } else {
      std::snprintf(text, sizeof text, "%.4g", ev[i].real());
    }
    std::printf("%-24s %14.3f %18.4g\n", text, damping_ratio(ev[i]), natural_frequency(ev[i]));
  }
  std::printf("\nCARE relative residual: %.2e\n", lqr.care_residual);
}

struct LqrOptions {
  std::string scenario;
  bool json = false;
};

struct SimulateOptions {
  std::string scenario;
  std::string model;
  std::string out;
};

std::string flight_dir(const Scenario& s, PlantModel model, size_t model_count, const std::string& out) {
  if (out.empty()) return "out/" + s.name + "/" + to_string(model);
  return model_count == 1 ? out : out + "/" + to_string(model);
}

void simulate_spatial(const Scenario& s, const std::vector<PlantModel>& models, const std::string& out) {
  const std::vector<SpatialModelFlight> flights = simulate_spatial_scenario(s, models);
  for (const SpatialModelFlight& f : flights) {
    const spatial::FlightRecord& flight = f.record;
    const std::string dir = flight_dir(s, flight.model, models.size(), out);
    write_spatial_flight(dir, s, f.setup, flight);
    const spatial::State& x = flight.x.back();
    namespace st = spatial::state;
    std::printf("%-8s %-9s t = %7.3f s  p = (%+.4f, %+.4f, %+.4f) m  v = (%+.4f, %+.4f, %+.4f) m/s  tilt = %.2f deg  -> %s\n",
                to_string(flight.model), to_string(flight.stop_reason), flight.t.back(), x[st::kPx],
                x[st::kPy], x[st::kPz], x[st::kVx], x[st::kVy], x[st::kVz],
                spatial::tilt_angle(x) * kRadToDeg, dir.c_str());
  }
}

void print_spatial_lqr(const Scenario& s, const LqrResult& lqr) {
  const spatial::GainMatrix k = spatial::gain_matrix(s.spatial->vehicle, lqr);
  std::printf("Spatial hover LQR for %s (roll %s)\n", s.name.c_str(),
              s.spatial->vehicle.roll_actuator ? "controlled by the roll actuator" : "free: its gains are 0");
  const char* columns[] = {"px", "py", "pz", "vx", "vy", "vz", "tilt_x", "tilt_y", "roll", "rate_x", "rate_y", "roll_rate"};
  std::printf("%-14s", "");
  for (const char* name : columns) std::printf("%10s", name);
  std::printf("\n");
  const char* rows[] = {"K_delta_bar_1", "K_delta_bar_2", "K_dT", "K_roll_torque"};
  for (int r = 0; r < spatial::kInputDim; ++r) {
    std::printf("%-14s", rows[r]);
    for (int i = 0; i < spatial::kErrorDim; ++i) std::printf("%10.4f", k(r, i));
    std::printf("\n");
  }
  std::printf("\nAveraged closed-loop eigenvalues (eig(A - B K)) of the controlled coordinates:\n");
  for (Eigen::Index i = 0; i < lqr.closed_loop_eigenvalues.size(); ++i) {
    const auto ev = lqr.closed_loop_eigenvalues[i];
    std::printf("  %+.4g %+.4gi  damping %.3f  frequency %.4g rad/s\n", ev.real(), ev.imag(),
                damping_ratio(ev), natural_frequency(ev));
  }
  std::printf("\nCARE relative residual: %.2e\n", lqr.care_residual);
}

void run_simulate(const SimulateOptions& o) {
  const Scenario s = load_scenario(o.scenario);
  std::vector<PlantModel> models = s.models;
  if (!o.model.empty()) {
    PlantModel m;
    if (!parse_plant_model(o.model, &m))
      throw CliError("--model: '" + o.model + "' is not one of full, averaged, actuator");
    models = {m};
  }
  if (s.spatial) return simulate_spatial(s, models, o.out);
  // Fly everything before writing anything, so a failure leaves no files.
  const std::vector<ModelFlight> flights = simulate_scenario(s, models);
  for (const ModelFlight& f : flights) {
    const FlightRecord& flight = f.record;
    const std::string dir = flight_dir(s, flight.model, models.size(), o.out);
    write_flight(dir, s, f.setup, flight);
    const State& x = flight.x.back();
    std::printf("%-8s %-9s t = %7.3f s  px = %+.4f m  pz = %+.4f m  vx = %+.4f m/s  vz = %+.4f m/s  -> %s\n",
                to_string(flight.model), to_string(flight.stop_reason), flight.t.back(),
                x[state::kPx], x[state::kPz], x[state::kVx], x[state::kVz], dir.c_str());
  }
}

const CommandRegistration kLqr(10, [](CLI::App& app) {
  auto o = std::make_shared<LqrOptions>();
  CLI::App* cmd = app.add_subcommand("lqr", "Hover LQR gains and averaged closed-loop eigenvalues");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file")->required();
  cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  cmd->callback([o] {
    const Scenario s = load_scenario(o->scenario);
    if (s.spatial) {
      const LqrResult lqr = scenario_spatial_lqr(s);
      if (o->json) std::cout << json_text(spatial_lqr_json(s.spatial->vehicle, lqr));
      else print_spatial_lqr(s, lqr);
      return;
    }
    const LqrResult lqr = scenario_lqr(s);
    if (o->json) std::cout << json_text(lqr_json(lqr));
    else print_lqr(s, lqr);
  });
});

const CommandRegistration kSimulate(20, [](CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Fly the closed loop until touchdown or t_max; write trajectory.csv and summary.json");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file")->required();
  cmd->add_option("--model", o->model,
                  "full | averaged | actuator (default: the scenario's simulation.models)");
  cmd->add_option("--out", o->out,
                  "Output directory (default out/<scenario>/<model>; with several models, DIR/<model>)");
  cmd->callback([o] { run_simulate(*o); });
});

}  // namespace
}  // namespace unthrottled
