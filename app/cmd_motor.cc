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
#include <numbers>
#include <optional>

#include "app/commands.h"
#include "app/errors.h"
#include "unthrottled/scenario/motor_file.h"
#include "app/output.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {
namespace {

// The certification burn time: thrust at or above 5 % of the peak (NFPA 1125).
constexpr double kBurnThresholdFraction = 0.05;
constexpr int kSampleCount = 400;  // uniform samples of the curve in the JSON, plus the knots

struct MotorOptions {
  std::string file;
  std::string name;
  std::string scenario;
  bool json = false;
};

struct VehicleAnalysis {
  std::string scenario;
  double loaded_mass = 0.0;
  double burnout_mass = 0.0;
  double gravity = 0.0;
  double delta_max = 0.0;
  ThrustFactorModel factor = ThrustFactorModel::kPaper;
  double hover_tw_max = 0.0;
  RatioRange tw_range;
  std::vector<TimeInterval> hover;
  double hover_time = 0.0;
};

VehicleAnalysis analyse_vehicle(const ThrustCurve& curve, const Scenario& s,
                                const TimeInterval& burn_window) {
  VehicleAnalysis a;
  a.scenario = s.name;
  a.loaded_mass = s.vehicle.mass;
  if (!(a.loaded_mass > curve.propellant_mass))
    throw CliError(s.file + ": vehicle.mass = " + number_text(a.loaded_mass) +
                   " kg (the loaded mass, motor included) must exceed the propellant mass " +
                   number_text(curve.propellant_mass) + " kg of motor " + curve.name);
  a.burnout_mass = mass_at(curve, a.loaded_mass, burn_time(curve));
  a.gravity = s.vehicle.gravity;
  a.delta_max = s.vehicle.delta_max;
  a.factor = s.controller.thrust_factor_model;
  a.hover_tw_max = max_thrust_to_weight(a.delta_max, a.factor);
  a.tw_range = thrust_to_weight_range(curve, a.loaded_mass, a.gravity, burn_window);
  a.hover = thrust_to_weight_intervals(curve, a.loaded_mass, a.gravity, 1.0, a.hover_tw_max);
  for (const TimeInterval& i : a.hover) a.hover_time += i.duration();
  return a;
}

std::vector<double> sample_times(const ThrustCurve& curve, const VehicleAnalysis* a) {
  std::vector<double> t;
  for (const ThrustPoint& p : curve_knots(curve)) t.push_back(p.time);
  const double tb = burn_time(curve);
  for (int i = 0; i <= kSampleCount; ++i) t.push_back(tb * i / kSampleCount);
  if (a)
    for (const TimeInterval& i : a->hover) {
      t.push_back(i.start);
      t.push_back(i.end);
    }
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

const char* factor_name(ThrustFactorModel m) {
  return m == ThrustFactorModel::kPaper ? "paper" : "bessel";
}

nlohmann::ordered_json motor_json(const std::string& file, const ThrustCurve& c,
                                  const TimeInterval& window, const VehicleAnalysis* a) {
  nlohmann::ordered_json j;
  j["file"] = file;
  j["name"] = c.name;
  j["manufacturer"] = c.manufacturer;
  j["diameter_m"] = c.diameter;
  j["length_m"] = c.length;
  j["delays_s"] = c.delays;
  j["plugged"] = c.plugged;
  j["propellant_mass_kg"] = c.propellant_mass;
  j["motor_mass_kg"] = c.loaded_mass;
  const double impulse = total_impulse(c);
  j["impulse_class"] = std::string(1, impulse_class(impulse));
  j["total_impulse_ns"] = impulse;
  j["burn_time_s"] = burn_time(c);
  j["average_thrust_n"] = average_thrust(c);
  const PeakThrust peak = peak_thrust(c);
  j["peak_thrust_n"] = peak.thrust;
  j["peak_thrust_time_s"] = peak.time;
  j["burn_start_5pct_s"] = window.start;
  j["burn_end_5pct_s"] = window.end;
  j["burn_time_5pct_s"] = window.duration();
  j["average_thrust_5pct_n"] =
      (impulse_at(c, window.end) - impulse_at(c, window.start)) / window.duration();
  nlohmann::ordered_json knots = nlohmann::ordered_json::array();
  for (const ThrustPoint& p : curve_knots(c)) knots.push_back({{"time_s", p.time}, {"thrust_n", p.thrust}});
  j["curve"] = knots;
  if (a) {
    j["scenario"] = a->scenario;
    j["loaded_mass_kg"] = a->loaded_mass;
    j["burnout_mass_kg"] = a->burnout_mass;
    j["gravity_m_s2"] = a->gravity;
    j["delta_max_deg"] = a->delta_max * 180.0 / std::numbers::pi;
    j["thrust_factor"] = factor_name(a->factor);
    j["hover_thrust_to_weight_max"] = a->hover_tw_max;
    j["thrust_to_weight_min"] = a->tw_range.min;
    j["thrust_to_weight_max"] = a->tw_range.max;
    nlohmann::ordered_json hover = nlohmann::ordered_json::array();
    for (const TimeInterval& i : a->hover) hover.push_back({{"start_s", i.start}, {"end_s", i.end}});
    j["hover_intervals"] = hover;
    j["hover_time_s"] = a->hover_time;
  }
  nlohmann::ordered_json samples = nlohmann::ordered_json::array();
  for (double t : sample_times(c, a)) {
    nlohmann::ordered_json s{{"time_s", t}, {"thrust_n", thrust_at(c, t)}};
    if (a) {
      s["mass_kg"] = mass_at(c, a->loaded_mass, t);
      s["thrust_to_weight"] = thrust_to_weight_at(c, a->loaded_mass, a->gravity, t);
    }
    samples.push_back(s);
  }
  j["samples"] = samples;
  return j;
}

void print_motor(const std::string& file, const ThrustCurve& c, const TimeInterval& window,
                 const VehicleAnalysis* a) {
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
              a->delta_max * 180.0 / std::numbers::pi);
  std::printf("  thrust-to-weight %.4f .. %.4f over the 5%% burn time\n", a->tw_range.min,
              a->tw_range.max);
  std::printf("  hover possible where 1 < T/W < %.5f (a(A) %s):", a->hover_tw_max,
              factor_name(a->factor));
  if (a->hover.empty()) std::printf(" never\n");
  else std::printf("\n");
  for (const TimeInterval& i : a->hover)
    std::printf("    [%8.4f, %8.4f] s  (%.4f s)\n", i.start, i.end, i.duration());
  std::printf("  total %.4f s\n", a->hover_time);
}

void run_motor(const MotorOptions& o) {
  const ThrustCurve curve = load_motor(o.file, o.name);
  const TimeInterval window = thrust_above_fraction_of_peak(curve, kBurnThresholdFraction);
  std::optional<VehicleAnalysis> analysis;
  if (!o.scenario.empty()) analysis = analyse_vehicle(curve, load_scenario(o.scenario), window);
  const VehicleAnalysis* a = analysis ? &*analysis : nullptr;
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
