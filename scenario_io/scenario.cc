#include "unthrottled/scenario/scenario.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/motor_file.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/scenario_guidance.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/controller/integral_action.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/pitch_swing.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

// The discrete-law keys; whole RK4 steps per period are checked once h is known
// (check_discrete_law).
void read_discrete_law(YamlReader& reader, DiscreteLawSettings* d) {
  d->rate_hz = reader.number("rate_hz");
  d->servo_rate_hz = reader.number("servo_rate_hz");
  d->servo_step = reader.number("servo_step_deg") * kDeg;
  if (auto q = reader.optional_section("sensor_step")) {
    d->sensor_step = read_state_keys(*q);
    if (!d->discrete()) reader.fail("sensor_step", "needs rate_hz > 0 (the continuous law reads the exact state)");
  }
  for (const char* key : {"servo_rate_hz", "servo_step_deg"})
    if (reader.has(key) && reader.number(key) > 0.0 && !d->discrete())
      reader.fail(key, "needs rate_hz > 0 (the continuous law drives the gimbal continuously)");
}

ControllerSettings read_controller(YamlReader reader) {
  ControllerSettings c;
  c.nu_hz = reader.number("nu_hz");
  const std::string factor = reader.text("thrust_factor");
  if (factor == "paper") c.thrust_factor_model = ThrustFactorModel::kPaper;
  else if (factor == "bessel") c.thrust_factor_model = ThrustFactorModel::kBessel;
  else throw std::logic_error("controller.thrust_factor: unhandled word " + factor);
  c.pitch_swing = reader.boolean("pitch_swing");
  const auto q = reader.numbers("Q");
  for (int i = 0; i < kStateDim; ++i) c.q_diag[i] = q[i];
  const auto r = reader.numbers("R");
  for (int i = 0; i < kInputDim; ++i) c.r_diag[i] = r[i];
  if (auto integral = reader.optional_section("integral")) {
    const bool enabled = integral->boolean("enabled");
    const auto w = integral->numbers("weights");
    integral->finish();
    if (enabled) c.integral_weights = Eigen::Vector2d(w[0], w[1]);
  }
  read_discrete_law(reader, &c.sampling);
  reader.finish();
  return c;
}

// The vehicle's thrust bound depends on the controller's thrust-factor model (eq. 29).
// With a motor the thrust comes from the motor section (read_motor), not from here.
Vehicle read_vehicle(YamlReader reader, ThrustFactorModel factor, bool has_motor) {
  Vehicle v;
  v.mass = reader.number("mass");
  v.inertia = reader.number("inertia");
  v.lever_arm = reader.number("lever_arm");
  v.gravity = reader.number("gravity");
  v.delta_max = reader.number("delta_max_deg") * kDeg;
  const double tw_max = max_thrust_to_weight(v.delta_max, factor);
  if (has_motor) {
    for (const char* key : {"thrust", "thrust_to_weight"})
      if (reader.has(key))
        reader.fail(key, "is not used with a motor section: the motor's curve sets the thrust");
    reader.finish();
    return v;
  }
  if (reader.has("thrust") == reader.has("thrust_to_weight"))
    reader.fail("thrust_to_weight", "give exactly one of thrust (N) and thrust_to_weight");
  if (reader.has("thrust")) {
    v.thrust = reader.number("thrust");
    const double tw = v.thrust / v.weight();
    if (!(tw > 1.0 && tw < tw_max))
      reader.fail("thrust", "= " + format_number(v.thrust) + " N gives T/W = " +
                                format_number(tw) + ", outside (1, " + format_number(tw_max) +
                                ") where oscillation can hold hover (eq. 29)");
  } else {
    const double tw = reader.number("thrust_to_weight");
    if (!(tw > 1.0 && tw < tw_max))
      reader.fail("thrust_to_weight", "= " + format_number(tw) + " is outside (1, " +
                                          format_number(tw_max) +
                                          ") where oscillation can hold hover (eq. 29)");
    v.thrust = tw * v.weight();
  }
  reader.finish();
  return v;
}

// The `motor:` section: a `.eng` file (relative to the scenario's folder), the motor's
// name in it, the ignition time of flights without a plan, and whether J scales with m.
// The vehicle's mass and inertia are the loaded values, motor included; its `thrust`
// becomes the motor's average thrust, the design point of the constant (hover) LQR gains.
Motor read_motor(YamlReader reader, Vehicle* v, std::string* motor_file) {
  const std::string file = reader.text("file");
  std::filesystem::path path(file);
  if (path.is_relative()) path = std::filesystem::path(reader.file()).parent_path() / path;
  if (!std::ifstream(path)) reader.fail("file", "cannot open '" + path.string() + "'");
  *motor_file = path.string();
  const std::string name = reader.text("name");
  // A malformed .eng is reported at its own file and line; an unknown name here.
  const std::vector<ThrustCurve> motors = read_motor_file(path.string());
  auto lower = [](std::string w) {
    for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return w;
  };
  const ThrustCurve* found = name.empty() ? &motors.front() : nullptr;
  std::string names;
  for (const ThrustCurve& m : motors) {
    if (!found && lower(m.name) == lower(name)) found = &m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  if (!found)
    reader.fail("name", "no motor named '" + name + "' in " + path.string() + " (it has: " + names + ")");
  const ThrustCurve curve = *found;
  const double ignition_time = reader.number("ignition_time_s");
  const bool scale_inertia = reader.boolean("scale_inertia");
  if (!(v->mass > curve.propellant_mass))
    reader.fail("file", "motor " + curve.name + " burns " + format_number(curve.propellant_mass) +
                            " kg of propellant, more than vehicle.mass = " + format_number(v->mass) + " kg");
  const RatioRange tw =
      thrust_to_weight_range(curve, v->mass, v->gravity, TimeInterval{0.0, burn_time(curve)});
  if (!(tw.max > 1.0))
    reader.fail("file", "motor " + curve.name + " gives T/W at most " + format_number(tw.max) +
                            " for vehicle.mass = " + format_number(v->mass) +
                            " kg: it can never lift or brake the vehicle (needs T/W > 1)");
  reader.finish();
  v->thrust = average_thrust(curve);
  return Motor(curve, ignition_time, scale_inertia);
}

// `controller.pitch_swing`: the thrust factor's amplitude gain g of the hover-LQR loop, behind
// the scenario's actuator where it has one (controller/pitch_swing.h; for a motor at its
// average thrust, the design point of the hover gains). The thrust bound of eq. 29 then
// follows the model with g.
void set_pitch_swing(const YamlReader& top, Scenario* s) {
  ControllerSettings& c = s->controller;
  const GainMatrix K = gain_matrix(hover_lqr(s->vehicle, c.q_diag, c.r_diag));
  const Actuator* actuator = s->actuator ? &*s->actuator : nullptr;
  c.thrust_factor_model.amplitude_gain = thrust_direction_gain(s->vehicle, c.nu_hz, K, actuator);
  if (s->motor) return;
  const double tw_max = max_thrust_to_weight(s->vehicle.delta_max, c.thrust_factor_model);
  if (!(s->vehicle.thrust_to_weight() < tw_max))
    top.fail("controller", "pitch_swing: T/W = " + format_number(s->vehicle.thrust_to_weight()) +
                               " is outside (1, " + format_number(tw_max) +
                               ") where the oscillation with the body's pitch swing (gain " +
                               format_number(c.thrust_factor_model.amplitude_gain) +
                               ") can hold hover (eq. 29)");
}

Actuator read_actuator(YamlReader reader) {
  Actuator a;
  a.natural_frequency = reader.number("natural_frequency_rad_s");
  a.damping = reader.number("damping");
  reader.finish();
  return a;
}

std::vector<PlantModel> read_models(YamlReader& reader, const std::string& key) {
  std::vector<PlantModel> models;
  for (const std::string& word : reader.words(key)) {
    PlantModel m;
    if (!parse_plant_model(word, &m)) throw std::logic_error(reader.path(key) + ": unhandled word " + word);
    models.push_back(m);
  }
  return models;
}

TrackingSettings read_tracking(YamlReader reader) {
  TrackingSettings t;
  const std::string gains = reader.text("gains");
  if (gains == "constant") t.gains = TrackingSettings::Gains::kConstant;
  else if (gains == "tvlqr") t.gains = TrackingSettings::Gains::kTvlqr;
  else throw std::logic_error("tracking.gains: unhandled word " + gains);
  if (reader.has("terminal_weight")) t.terminal_weight = reader.numbers("terminal_weight");
  t.riccati_substeps = reader.integer("riccati_substeps");
  t.models = read_models(reader, "models");
  reader.finish();
  return t;
}

// The control and servo periods must be whole numbers of RK4 steps (samples at step starts).
void check_discrete_law(const YamlReader& top, const Scenario& s) {
  const DiscreteLawSettings& d = s.controller.sampling;
  if (!d.discrete()) return;
  const std::pair<const char*, double> rates[] = {{"rate_hz", d.rate_hz}, {"servo_rate_hz", d.servo_rate_hz}};
  for (const auto& [key, rate] : rates) {
    if (rate == 0.0 || whole_steps_per_period(rate, s.step) > 0) continue;
    top.fail("controller", std::string(key) + " = " + format_number(rate) + ": the period 1/" + key + " = " +
                               format_number(1.0 / rate) + " s is not a whole number of RK4 steps h = " +
                               format_number(s.step) + " s (" + format_number(1.0 / (rate * s.step)) +
                               " steps); choose rate_hz = 1/(n h)");
  }
}

void read_simulation(YamlReader reader, Scenario* s) {
  const double period = s->period();
  if (reader.has("step_s") && reader.has("steps_per_period"))
    reader.fail("step_s", "give at most one of step_s and steps_per_period");
  if (reader.has("step_s")) {
    s->step = reader.number("step_s");
    if (!(s->step > 0.0 && s->step <= period / 8.0))
      reader.fail("step_s", "= " + format_number(s->step) + " is outside (0, " +
                                format_number(period / 8.0) + "], period/8 at nu = " +
                                format_number(s->controller.nu_hz) + " Hz");
  } else {
    s->step = period / reader.integer("steps_per_period");
  }
  s->t_max = reader.number("t_max_s");
  s->stop_at_touchdown = reader.boolean("stop_at_touchdown");
  s->models = read_models(reader, "models");
  reader.finish();
}

}  // namespace

State read_state_keys(YamlReader reader) {
  State x;
  x[state::kPx] = reader.number("px");
  x[state::kPz] = reader.number("pz");
  x[state::kVx] = reader.number("vx");
  x[state::kVz] = reader.number("vz");
  x[state::kTheta] = reader.number("theta_deg") * kDeg;
  x[state::kQ] = reader.number("q_deg_s") * kDeg;
  reader.finish();
  return x;
}

namespace {

Scenario read_scenario(const YAML::Node& root, const std::string& file) {
  YamlReader top(file, root, "");
  Scenario s;
  s.file = file;
  s.name = top.text("name");
  if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos)
    top.fail("name", "must be a non-empty word without '/', '\\' or spaces (it names out/ folders)");
  s.description = top.text("description");
  s.controller = read_controller(top.section("controller"));
  s.vehicle = read_vehicle(top.section("vehicle"), s.controller.thrust_factor_model,
                           top.has("motor"));
  if (auto motor = top.optional_section("motor")) s.motor = read_motor(*motor, &s.vehicle, &s.motor_file);
  if (auto spatial = top.optional_section("spatial")) {
    for (const char* key : {"initial_state", "setpoint"})
      if (top.has(key))
        top.fail(key, "is not used with a spatial section: give spatial." + std::string(key));
    if (s.motor) top.fail("spatial", "a solid motor is not available for the spatial lander yet");
    s.spatial = read_spatial_settings(*spatial, s.vehicle);
  } else {
    for (const char* key : {"initial_state", "setpoint"})
      if (!top.has(key)) top.fail(key, "missing key (required without a spatial section)");
    s.initial_state = read_state_keys(*top.optional_section("initial_state"));
    s.setpoint = read_state_keys(*top.optional_section("setpoint"));
  }
  if (auto act = top.optional_section("actuator")) s.actuator = read_actuator(*act);
  if (s.controller.pitch_swing) set_pitch_swing(top, &s);
  read_simulation(top.section("simulation"), &s);
  check_discrete_law(top, s);
  if (auto tracking = top.optional_section("tracking")) s.tracking = read_tracking(*tracking);
  if (auto p = top.optional_section("planner")) s.planner = read_planner_settings(*p, s);
  if (auto d = top.optional_section("dispersions")) s.dispersions = read_dispersions(*d, s);
  if (auto w = top.optional_section("window")) s.window = read_window_settings(*w);
  if (auto g = top.optional_section("guidance")) {
    if (!s.planner) top.fail("guidance", "needs a planner section (guidance re-plans the landing)");
    s.guidance = read_guidance_settings(*g);
  }
  if (s.guidance && s.controller.sampling.discrete())  // its estimator models the continuous command
    top.fail("controller", "rate_hz: the discrete law is not available with a guidance section "
                           "(the in-flight thrust estimator models the continuous law's command)");
  if (s.motor && s.controller.integral_weights)
    top.fail("controller", "integral action is not available with a motor section");
  if (s.spatial) {  // the spatial law is the continuous one, without integral action or pitch swing
    if (s.controller.sampling.discrete())
      top.fail("controller", "rate_hz: the discrete law is not available for the spatial lander yet");
    if (s.controller.integral_weights)
      top.fail("controller", "integral action is not available for the spatial lander yet");
    if (s.controller.pitch_swing)
      top.fail("controller", "pitch_swing is not available for the spatial lander yet");
  }
  for (PlantModel m : s.models)
    if (m == PlantModel::kActuator && !s.actuator)
      top.fail("simulation", "models lists 'actuator' but the scenario has no actuator section");
  for (PlantModel m : s.tracking.models)
    if (m == PlantModel::kActuator && !s.actuator)
      top.fail("tracking", "models lists 'actuator' but the scenario has no actuator section");
  top.finish();
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& file) { return read_scenario(load_yaml_file(file), file); }

void require_planar(const Scenario& s, const std::string& command) {
  if (s.spatial)
    throw InputError(s.file + ": " + command +
                     " flies the planar lander only; this scenario has a spatial section "
                     "(spatial scenarios run with simulate, lqr, floquet and controllability)");
}

Scenario load_planar_scenario(const std::string& file, const std::string& command) {
  Scenario s = load_scenario(file);
  require_planar(s, command);
  return s;
}

Scenario parse_scenario(const std::string& text, const std::string& source) {
  return read_scenario(load_yaml_text(text, source), source);
}

}  // namespace unthrottled
