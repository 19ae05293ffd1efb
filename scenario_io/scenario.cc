#include "unthrottled/scenario/scenario.h"

#include <cctype>
#include <string>
#include <utility>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/motor_file.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/scenario/scenario_window.h"
#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/controller/integral_action.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/pitch_swing.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

// The discrete law's keys need rate_hz; whole RK4 steps per period are checked once h is
// known (check_discrete_law).
void check_sampling(YamlReader& controller, const DiscreteLawSettings& d) {
  if (controller.has("sensor_step") && !d.discrete())
    controller.fail("sensor_step", "needs rate_hz > 0 (the continuous law reads the exact state)");
  const std::pair<const char*, double> servo[] = {{"servo_rate_hz", d.servo_rate_hz}, {"servo_step_deg", d.servo_step}};
  for (const auto& [key, value] : servo)
    if (controller.has(key) && value > 0.0 && !d.discrete())
      controller.fail(key, "needs rate_hz > 0 (the continuous law drives the gimbal continuously)");
}

// `integral: {enabled: false}` keeps the section's weights but flies without them.
void check_controller(YamlReader& controller, ControllerSettings* c) {
  if (YamlReader* integral = controller.optional_section("integral"))
    if (!integral->boolean("enabled")) c->integral_weights.reset();
  check_sampling(controller, c->sampling);
}

// The constant thrust: exactly one of thrust and thrust_to_weight, T/W within the bound of
// eq. 29 for the controller's thrust-factor model. With a motor neither: the motor section
// sets the thrust (read_motor).
void read_thrust(YamlReader& reader, ThrustFactorModel factor, bool has_motor, Vehicle* v) {
  if (has_motor) {
    for (const char* key : {"thrust", "thrust_to_weight"})
      if (reader.has(key))
        reader.fail(key, "is not used with a motor section: the motor's curve sets the thrust");
    return;
  }
  const double tw_max = max_thrust_to_weight(v->delta_max, factor);
  if (reader.has("thrust") == reader.has("thrust_to_weight"))
    reader.fail("thrust_to_weight", "give exactly one of thrust (N) and thrust_to_weight");
  if (reader.has("thrust")) {
    v->thrust = reader.number("thrust");
    const double tw = v->thrust / v->weight();
    if (!(tw > 1.0 && tw < tw_max))
      reader.fail("thrust", "= " + format_number(v->thrust) + " N gives T/W = " +
                                format_number(tw) + ", outside (1, " + format_number(tw_max) +
                                ") where oscillation can hold hover (eq. 29)");
  } else {
    const double tw = reader.number("thrust_to_weight");
    if (!(tw > 1.0 && tw < tw_max))
      reader.fail("thrust_to_weight", "= " + format_number(tw) + " is outside (1, " +
                                          format_number(tw_max) +
                                          ") where oscillation can hold hover (eq. 29)");
    v->thrust = tw * v->weight();
  }
}

// The `motor:` section: a `.eng` file (relative to the scenario's folder), the motor's
// name in it, the ignition time of flights without a plan, and whether J scales with m.
// The vehicle's mass and inertia are the loaded values, motor included; its `thrust`
// becomes the motor's average thrust, the design point of the constant (hover) LQR gains.
Motor read_motor(YamlReader& reader, Vehicle* v, std::string* motor_file) {
  MotorSection m;
  read_keys(reader, m);
  *motor_file = m.file;
  // A malformed .eng is reported at its own file and line; an unknown name here.
  const std::vector<ThrustCurve> motors = read_motor_file(m.file);
  auto lower = [](std::string w) {
    for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return w;
  };
  const ThrustCurve* found = m.name.empty() ? &motors.front() : nullptr;
  std::string names;
  for (const ThrustCurve& curve : motors) {
    if (!found && lower(curve.name) == lower(m.name)) found = &curve;
    names += (names.empty() ? "" : ", ") + curve.name;
  }
  if (!found)
    reader.fail("name", "no motor named '" + m.name + "' in " + m.file + " (it has: " + names + ")");
  const ThrustCurve curve = *found;
  if (!(v->mass > curve.propellant_mass))
    reader.fail("file", "motor " + curve.name + " burns " + format_number(curve.propellant_mass) +
                            " kg of propellant, more than vehicle.mass = " + format_number(v->mass) + " kg");
  const RatioRange tw =
      thrust_to_weight_range(curve, v->mass, v->gravity, TimeInterval{0.0, burn_time(curve)});
  if (!(tw.max > 1.0))
    reader.fail("file", "motor " + curve.name + " gives T/W at most " + format_number(tw.max) +
                            " for vehicle.mass = " + format_number(v->mass) +
                            " kg: it can never lift or brake the vehicle (needs T/W > 1)");
  v->thrust = average_thrust(curve);
  return Motor(curve, m.ignition_time, m.scale_inertia);
}

// `controller.pitch_swing`: the thrust factor's amplitude gain g of the hover-LQR loop, behind
// the scenario's actuator where it has one (controller/pitch_swing.h; for a motor at its
// average thrust, the design point of the hover gains). The thrust bound of eq. 29 then
// follows the model with g.
// A spatial single-axis oscillation swings the body in one plane: g of the planar loop of
// that plane (its gains of the spatial hover LQR, the inertia about the oscillation's axis).
void set_pitch_swing(const YamlReader& top, Scenario* s) {
  ControllerSettings& c = s->controller;
  const Actuator* actuator = s->actuator ? &*s->actuator : nullptr;
  if (s->spatial) {
    const SpatialSettings& sp = *s->spatial;
    if (sp.oscillation == spatial::Oscillation::kConical)
      top.fail("controller", "pitch_swing: not available with the conical oscillation (the body "
                             "swings in both planes at once)");
    const spatial::GainMatrix k =
        spatial::gain_matrix(sp.vehicle, spatial::hover_lqr(sp.vehicle, sp.q_diag, sp.r_diag));
    Vehicle plane = s->vehicle;
    plane.inertia = sp.vehicle.inertia[sp.oscillation == spatial::Oscillation::kInnerAxis ? 1 : 0];
    c.thrust_factor_model.amplitude_gain =
        thrust_direction_gain(plane, c.nu_hz, spatial::planar_gains(k, sp.oscillation), actuator);
  } else {
    const GainMatrix K = gain_matrix(hover_lqr(s->vehicle, c.q_diag, c.r_diag));
    c.thrust_factor_model.amplitude_gain = thrust_direction_gain(s->vehicle, c.nu_hz, K, actuator);
  }
  if (s->motor) return;
  const double tw_max = max_thrust_to_weight(s->vehicle.delta_max, c.thrust_factor_model);
  if (!(s->vehicle.thrust_to_weight() < tw_max))
    top.fail("controller", "pitch_swing: T/W = " + format_number(s->vehicle.thrust_to_weight()) +
                               " is outside (1, " + format_number(tw_max) +
                               ") where the oscillation with the body's pitch swing (gain " +
                               format_number(c.thrust_factor_model.amplitude_gain) +
                               ") can hold hover (eq. 29)");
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

// h: step_s itself, or the period over steps_per_period (the period is the controller's).
void read_step(YamlReader& reader, Scenario* s) {
  const double period = s->period();
  if (reader.has("step_s") && reader.has("steps_per_period"))
    reader.fail("step_s", "give at most one of step_s and steps_per_period");
  if (reader.has("step_s")) {
    if (!(s->step > 0.0 && s->step <= period / 8.0))
      reader.fail("step_s", "= " + format_number(s->step) + " is outside (0, " +
                                format_number(period / 8.0) + "], period/8 at nu = " +
                                format_number(s->controller.nu_hz) + " Hz");
  } else {
    s->step = period / reader.integer("steps_per_period");
  }
}

// The name names out/ folders.
void check_name(YamlReader& top, const std::string& name) {
  if (name.empty() || name.find_first_of("/\\ ") != std::string::npos)
    top.fail("name", "must be a non-empty word without '/', '\\' or spaces (it names out/ folders)");
}

// initial_state and setpoint: required without a spatial section, refused with one (it has
// its own). Checked before the keys are read: a refused section is not reported by its keys.
void check_states_or_spatial(const YamlReader& top) {
  const bool spatial = top.has("spatial");
  for (const char* key : {"initial_state", "setpoint"}) {
    if (spatial && top.has(key))
      top.fail(key, "is not used with a spatial section: give spatial." + std::string(key));
    if (!spatial && !top.has(key)) top.fail(key, "missing key (required without a spatial section)");
  }
}

// The spatial vehicle is built from the planar one, so with a motor it is the loaded one at
// the motor's average thrust (read_motor). Its motor is flown (simulate, lqr, montecarlo),
// planned, its plan tracked (plan, fly, track), re-planned in flight (guidance) and flown
// over a window of motor errors (window).
void read_spatial(YamlReader& top, Scenario* s) {
  YamlReader* spatial = top.optional_section("spatial");
  if (!spatial) return;
  s->spatial = read_spatial_settings(*spatial, s->vehicle);
}

// Keys refused in combination with other sections.
void check_combinations(const YamlReader& top, const Scenario& s) {
  if (s.guidance && s.controller.sampling.discrete())  // its estimator models the continuous command
    top.fail("controller", "rate_hz: the discrete law is not available with a guidance section "
                           "(the in-flight thrust estimator models the continuous law's command)");
  if (s.motor && s.controller.integral_weights)
    top.fail("controller", "integral action is not available with a motor section");
  if (s.spatial && s.controller.sampling.discrete())  // the spatial law is the continuous one
    top.fail("controller", "rate_hz: the discrete law is not available for the spatial lander yet");
  for (PlantModel m : s.models)
    if (m == PlantModel::kActuator && !s.actuator)
      top.fail("simulation", "models lists 'actuator' but the scenario has no actuator section");
  for (PlantModel m : s.tracking.models)
    if (m == PlantModel::kActuator && !s.actuator)
      top.fail("tracking", "models lists 'actuator' but the scenario has no actuator section");
}

// Every key bound to a field is read by read_keys; then the sections' checks and derived
// values, each where the keys it depends on are known.
Scenario read_scenario(const YAML::Node& root, const std::string& file) {
  YamlReader top(file, root, "");
  Scenario s;
  s.file = file;
  check_states_or_spatial(top);
  read_keys(top, s);
  check_name(top, s.name);
  check_controller(top.section("controller"), &s.controller);
  read_thrust(top.section("vehicle"), s.controller.thrust_factor_model, top.has("motor"), &s.vehicle);
  if (YamlReader* motor = top.optional_section("motor")) s.motor = read_motor(*motor, &s.vehicle, &s.motor_file);
  read_spatial(top, &s);
  if (s.controller.pitch_swing) set_pitch_swing(top, &s);
  read_step(top.section("simulation"), &s);
  check_discrete_law(top, s);
  if (s.planner) check_planner_settings(top.section("planner"), s, &*s.planner);
  if (s.dispersions) check_dispersions(top.section("dispersions"), s, &*s.dispersions);
  if (s.window) check_window_settings(top.section("window"), s.window->grid);
  if (s.guidance && !s.planner) top.fail("guidance", "needs a planner section (guidance re-plans the landing)");
  check_combinations(top, s);
  top.finish();
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& file) { return read_scenario(load_yaml_file(file), file); }

void require_planar(const Scenario& s, const std::string& command) {
  if (s.spatial)
    throw InputError(s.file + ": " + command +
                     " flies the planar lander only; this scenario has a spatial section "
                     "(spatial scenarios run with simulate, lqr, plan, track, fly, floquet, controllability, montecarlo and window)");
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
