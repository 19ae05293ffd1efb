#include "unthrottled/mission/motor_report.h"

#include <algorithm>

#include "unthrottled/mission/number_text.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/sim/thrust_factor.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

constexpr int kSampleCount = 400;  // uniform samples of the curve in the JSON, plus the knots

std::vector<double> sample_times(const ThrustCurve& curve, const MotorVehicleAnalysis* a) {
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

}  // namespace

const char* thrust_factor_name(ThrustFactorModel m) {
  return m.shape == ThrustFactorShape::kPaper ? "paper" : "bessel";
}

MotorVehicleAnalysis analyse_motor_vehicle(const ThrustCurve& curve, const Scenario& s,
                                           const TimeInterval& burn_window) {
  MotorVehicleAnalysis a;
  a.scenario = s.name;
  a.loaded_mass = s.vehicle.mass;
  if (!(a.loaded_mass > curve.propellant_mass))
    throw InputError(s.file + ": vehicle.mass = " + number_text(a.loaded_mass) +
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

nlohmann::ordered_json motor_json(const std::string& file, const ThrustCurve& c,
                                  const TimeInterval& window, const MotorVehicleAnalysis* a) {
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
    j["delta_max_deg"] = a->delta_max * kRadToDeg;
    j["thrust_factor"] = thrust_factor_name(a->factor);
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

}  // namespace unthrottled
