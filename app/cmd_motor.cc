// `motor`: what a solid motor's thrust curve offers a lander. Total impulse, burn time,
// average and peak thrust of a RASP `.eng` motor; with a scenario (its vehicle mass taken as
// the loaded mass at ignition, its gravity and delta_max) also the thrust-to-weight range
// over the burn with the mass depletion, and the time intervals in which the oscillation can
// hold hover, 1 < T(t) / (m(t) g) < 1 / a(delta_max) (eq. 29), found exactly on the curve.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "app/output.h"
#include "unthrottled/mission/motor_report.h"
#include "unthrottled/scenario/motor_file.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/thrust_factor.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

struct MotorOptions {
  std::string file;
  std::string name;
  std::string scenario;
  bool json = false;
};

void print_motor(const std::string& file, const ThrustCurve& c, const TimeInterval& window,
                 const MotorVehicleAnalysis* a) {
  std::string delays;
  for (double d : c.delays) delays += (delays.empty() ? "" : "-") + number_text(d);
  if (c.plugged) delays += delays.empty() ? "P" : "-P";
  if (delays.empty()) delays = "none";
  std::printf("Motor %s (%s) from %s\n", c.name.c_str(), c.manufacturer.c_str(), file.c_str());
  std::printf("  %.0f x %.0f mm, delays %s s, propellant %.4g kg, loaded %.4g kg\n",
              c.diameter * 1e3, c.length * 1e3, delays.c_str(), c.propellant_mass,
              c.loaded_mass);
  const double impulse = total_impulse(c);
  const PeakThrust peak = peak_thrust(c);
  std::printf("  total impulse    %9.3f N s (class %c)\n", impulse, impulse_class(impulse));
  std::printf("  burn time        %9.3f s (last point); %.3f s with thrust >= 5%% of peak "
              "[%.4f, %.4f] s\n",
              burn_time(c), window.duration(), window.start, window.end);
  std::printf("  average thrust   %9.3f N over the burn time; %.3f N over the 5%% burn time\n",
              average_thrust(c),
              (impulse_at(c, window.end) - impulse_at(c, window.start)) / window.duration());
  std::printf("  peak thrust      %9.3f N at %.4g s\n", peak.thrust, peak.time);
  if (!a) return;
  std::printf("\nVehicle of %s: %.4g kg at ignition -> %.4g kg at burnout, g = %.4g m/s^2, "
              "delta_max = %.4g deg\n",
              a->scenario.c_str(), a->loaded_mass, a->burnout_mass, a->gravity,
              a->delta_max * kRadToDeg);
  std::printf("  thrust-to-weight %.4f .. %.4f over the 5%% burn time\n", a->tw_range.min,
              a->tw_range.max);
  std::printf("  hover possible where 1 < T/W < %.5f (a(A) %s):", a->hover_tw_max,
              thrust_factor_name(a->factor));
  if (a->hover.empty()) std::printf(" never\n");
  else std::printf("\n");
  for (const TimeInterval& i : a->hover)
    std::printf("    [%8.4f, %8.4f] s  (%.4f s)\n", i.start, i.end, i.duration());
  std::printf("  total %.4f s\n", a->hover_time);
}

void run_motor(const MotorOptions& o) {
  const ThrustCurve curve = load_motor(o.file, o.name);
  const TimeInterval window = thrust_above_fraction_of_peak(curve, kBurnThresholdFraction);
  std::optional<MotorVehicleAnalysis> analysis;
  if (!o.scenario.empty()) analysis = analyse_motor_vehicle(curve, load_planar_scenario(o.scenario, "motor"), window);
  const MotorVehicleAnalysis* a = analysis ? &*analysis : nullptr;
  if (o.json) std::cout << json_text(motor_json(o.file, curve, window, a));
  else print_motor(o.file, curve, window, a);
}

const CommandRegistration kMotor(80, [](CLI::App& app) {
  auto o = std::make_shared<MotorOptions>();
  CLI::App* cmd = app.add_subcommand(
      "motor", "Solid motor (.eng): impulse, burn time, thrust; with a scenario, T/W and hover intervals");
  cmd->add_option("file", o->file, "RASP .eng motor file")->required();
  cmd->add_option("--name", o->name, "Motor to take from a file with several (default: the first)");
  cmd->add_option("--scenario", o->scenario,
                  "Scenario YAML: its vehicle mass (loaded, at ignition), gravity, delta_max");
  cmd->add_flag("--json", o->json, "Print JSON (with sampled curve points) instead of a table");
  cmd->callback([o] { run_motor(*o); });
});

}  // namespace
}  // namespace unthrottled
