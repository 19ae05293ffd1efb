#include "unthrottled/scenario/scenario_key_rows_detail.h"

#include "unthrottled/controller/integral_action.h"
#include "unthrottled/scenario/scenario.h"

// Each row names only the fields it sets (designated initializers); the others keep the
// defaults of ScenarioKey, which is what -Wmissing-field-initializers would flag.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace unthrottled::key_rows {
namespace {

using K = KeyType;

std::vector<std::string> model_words(const std::vector<PlantModel>& models) {
  std::vector<std::string> words;
  for (PlantModel m : models) words.push_back(to_string(m));
  return words;
}

const WordMap<PlantModel> kModels = {
    {"full", PlantModel::kFull}, {"averaged", PlantModel::kAveraged}, {"actuator", PlantModel::kActuator}};
const WordMap<ThrustFactorModel> kThrustFactors = {{"paper", ThrustFactorModel::kPaper},
                                                   {"bessel", ThrustFactorModel::kBessel}};
const WordMap<TrackingSettings::Gains> kGains = {{"constant", TrackingSettings::Gains::kConstant},
                                                 {"tvlqr", TrackingSettings::Gains::kTvlqr}};

// px .. q_deg_s of a state (`initial_state`, `setpoint`): all required.
void add_state(std::vector<ScenarioKey>& t, const std::string& section, const std::string& what) {
  const char* meanings[] = {"horizontal position", "altitude", "horizontal velocity",
                            "vertical velocity (up is positive)", "pitch angle", "pitch rate"};
  for (int i = 0; i < kStateDim; ++i)
    t.push_back({.section = section, .name = kStateKeys[i], .type = K::kNumber, .unit = kStateUnits[i],
                 .required = true, .meaning = what + ": " + meanings[i],
                 .field = state_entry(i)});
}

void add_top_and_vehicle(std::vector<ScenarioKey>& t) {
  const Vehicle v;
  t.push_back({.name = "name", .type = K::kWord, .required = true,
               .constraint = "a non-empty word without slashes, backslashes or spaces",
               .meaning = "the scenario's name; output goes to out/NAME/",
               .field = field(&Scenario::name)});
  t.push_back({.name = "description", .type = K::kWord, .value = std::string(),
               .meaning = "one line for people; not used",
               .field = field(&Scenario::description)});
  t.push_back({.name = "vehicle", .type = K::kSection, .required = true,
               .meaning = "the rigid body and its thrust (paper Table 1)",
               .field = section(&Scenario::vehicle)});
  t.push_back({.section = "vehicle", .name = "mass", .type = K::kNumber, .unit = "kg",
               .required = true, .bound = above(0.0),
               .meaning = "m; with a motor the loaded mass at ignition, motor included",
               .field = field(&Vehicle::mass)});
  t.push_back({.section = "vehicle", .name = "inertia", .type = K::kNumber, .unit = "kg m^2",
               .required = true, .bound = above(0.0),
               .meaning = "J, pitch inertia about the CG (loaded, with a motor)",
               .field = field(&Vehicle::inertia)});
  t.push_back({.section = "vehicle", .name = "lever_arm", .type = K::kNumber, .unit = "m",
               .required = true, .bound = above(0.0), .meaning = "l, gimbal to CG",
               .field = field(&Vehicle::lever_arm)});
  // thrust_to_weight, thrust: no field, read in context (read_thrust, scenario.cc).
  t.push_back({.section = "vehicle", .name = "thrust_to_weight", .type = K::kNumber,
               .default_note = "give exactly one of thrust, thrust_to_weight (neither with a motor)",
               .constraint = "in (1, 1/a(delta_max)) where oscillation can hold hover (eq. 29)",
               .meaning = "T / (m g)"});
  t.push_back({.section = "vehicle", .name = "thrust", .type = K::kNumber, .unit = "N",
               .default_note = "give exactly one of thrust, thrust_to_weight (neither with a motor)",
               .constraint = "T/W in (1, 1/a(delta_max)) (eq. 29)",
               .meaning = "T, the constant thrust"});
  t.push_back({.section = "vehicle", .name = "gravity", .type = K::kNumber, .unit = "m/s^2",
               .value = v.gravity, .bound = above(0.0), .meaning = "g (the paper's gamma)",
               .field = field(&Vehicle::gravity)});
  t.push_back({.section = "vehicle", .name = "delta_max_deg", .type = K::kNumber, .unit = "deg",
               .required = true, .bound = open(0.0, 90.0),
               .meaning = "gimbal limit: A + |delta_bar| <= delta_max",
               .field = field(&Vehicle::delta_max, kDeg)});
}

// The discrete-time law (controller/discrete_law.h): control rate, sensor, servo.
void add_discrete_law(std::vector<ScenarioKey>& t) {
  const char* const whole = "a whole number of RK4 steps per period";
  t.push_back({.section = "controller", .name = "rate_hz", .type = K::kNumber, .unit = "Hz",
               .value = 0.0, .bound = at_least(0.0), .constraint = std::string(whole) + "; not with a guidance section",
               .meaning = "control rate of the discrete law (command held between samples); 0: the continuous law",
               .field = field(at(&ControllerSettings::sampling, &DiscreteLawSettings::rate_hz))});
  t.push_back({.section = "controller", .name = "servo_rate_hz", .type = K::kNumber, .unit = "Hz",
               .value = 0.0, .bound = at_least(0.0), .constraint = std::string(whole) + "; needs rate_hz",
               .meaning = "servo update rate (takes the latest command); 0: the control rate",
               .field = field(at(&ControllerSettings::sampling, &DiscreteLawSettings::servo_rate_hz))});
  t.push_back({.section = "controller", .name = "servo_step_deg", .type = K::kNumber, .unit = "deg",
               .value = 0.0, .bound = at_least(0.0), .constraint = "needs rate_hz",
               .meaning = "servo angle quantum (commands rounded to whole steps); 0: none",
               .field = field(at(&ControllerSettings::sampling, &DiscreteLawSettings::servo_step), kDeg)});
  t.push_back({.section = "controller", .name = "sensor_step", .type = K::kSection,
               .constraint = "needs rate_hz",
               .meaning = "quantum of each measured state channel the discrete law reads (0: none)",
               .field = section(at(&ControllerSettings::sampling, &DiscreteLawSettings::sensor_step))});
  for (int i = 0; i < kStateDim; ++i)
    t.push_back({.section = "controller.sensor_step", .name = kStateKeys[i], .type = K::kNumber,
                 .unit = kStateUnits[i], .value = 0.0, .bound = at_least(0.0),
                 .meaning = std::string("quantum of measured ") + kStateNames[i],
                 .field = state_entry(i)});
}

void add_motor_and_controller(std::vector<ScenarioKey>& t) {
  // No field: read by read_motor (scenario.cc) into a MotorSection, then its file loaded.
  t.push_back({.name = "motor", .type = K::kSection,
               .meaning = "a solid motor: its thrust curve sets T(t), m(t), J(t) (a spatial lander's Jx, Jy, Jz "
                          "alike; in 3-D flown by simulate, lqr and montecarlo, planned and tracked by plan, fly and track, "
                          "flown over its errors by window)"});
  t.push_back({.section = "motor", .name = "file", .type = K::kWord, .required = true,
               .constraint = "a readable RASP .eng file whose motor gives T/W > 1 and burns less than vehicle.mass",
               .meaning = "the .eng file, relative to the scenario's folder",
               .field = scenario_file(&MotorSection::file)});
  t.push_back({.section = "motor", .name = "name", .type = K::kWord, .value = std::string(),
               .meaning = "the motor's name in the file (empty: the first; any case)",
               .field = field(&MotorSection::name)});
  t.push_back({.section = "motor", .name = "ignition_time_s", .type = K::kNumber, .unit = "s",
               .value = 0.0, .bound = closed(0.0, 1e5),
               .meaning = "ignition time of flights without a plan (a plan chooses its own)",
               .field = field(&MotorSection::ignition_time)});
  t.push_back({.section = "motor", .name = "scale_inertia", .type = K::kBoolean, .value = true,
               .meaning = "J scales with m(t) as the propellant burns (spatial: Jx, Jy and Jz)",
               .field = field(&MotorSection::scale_inertia)});
  const ControllerSettings c;
  t.push_back({.name = "controller", .type = K::kSection, .required = true,
               .meaning = "the oscillatory-TVC law (eqs. 41-46) and its LQR design (eqs. 51-53)",
               .field = section(&Scenario::controller)});
  t.push_back({.section = "controller", .name = "nu_hz", .type = K::kNumber, .unit = "Hz",
               .required = true, .bound = above(0.0),
               .meaning = "nu, the oscillation frequency (period 1/nu)",
               .field = field(&ControllerSettings::nu_hz)});
  t.push_back({.section = "controller", .name = "thrust_factor", .type = K::kWord,
               .value = std::string("paper"),
               .meaning = "a(A): paper (1 + cos A)/2 (eq. 25) or bessel, the exact J0(A)",
               .field = choice(&ControllerSettings::thrust_factor_model, kThrustFactors)});
  t.push_back({.section = "controller", .name = "pitch_swing", .type = K::kBoolean,
               .value = c.pitch_swing,
               .meaning = "a(g A): the thrust direction swings by g A, the body's pitch swing "
                          "under the hover-LQR loop and the actuator included (docs/model.md)",
               .field = field(&ControllerSettings::pitch_swing)});
  t.push_back({.section = "controller", .name = "Q", .type = K::kNumbers,
               .value = std::vector<double>(c.q_diag.begin(), c.q_diag.end()), .bound = at_least(0.0),
               .count = kStateDim, .meaning = "LQR state weights on px, pz, vx, vz, theta, q (eq. 51; SI, rad)",
               .field = field(&ControllerSettings::q_diag)});
  t.push_back({.section = "controller", .name = "R", .type = K::kNumbers,
               .value = std::vector<double>(c.r_diag.begin(), c.r_diag.end()), .bound = above(0.0),
               .count = kInputDim, .meaning = "LQR input weights on delta_bar (rad), dT (N) (eq. 52)",
               .field = field(&ControllerSettings::r_diag)});
  t.push_back({.section = "controller", .name = "integral", .type = K::kSection,
               .constraint = "not with a motor section",
               .meaning = "integral action on px, pz (spatial: px, py, pz) against static offsets: "
                          "the full model's hover offset, wind, misalignment",
               .field = same_section<ControllerSettings>()});
  // No field: check_controller (scenario.cc) drops the weights when false.
  t.push_back({.section = "controller.integral", .name = "enabled", .type = K::kBoolean,
               .value = true, .meaning = "false keeps the section but flies without it"});
  t.push_back({.section = "controller.integral", .name = "weights", .type = K::kNumbers,
               .required = true, .bound = above(0.0), .count = kIntegralDim,
               .meaning = "LQR weights on the integrals of the px and pz errors (spatial: the px "
                          "weight on py's too)",
               .field = field(&ControllerSettings::integral_weights)});
  add_discrete_law(t);
}

void add_states_actuator_simulation(std::vector<ScenarioKey>& t) {
  t.push_back({.name = "initial_state", .type = K::kSection,
               .default_note = "required without a spatial section (which has its own)",
               .meaning = "the state at t = 0",
               .field = section(&Scenario::initial_state)});
  add_state(t, "initial_state", "start");
  t.push_back({.name = "setpoint", .type = K::kSection,
               .default_note = "required without a spatial section (which has its own)",
               .meaning = "the setpoint x_sp of regulation (simulate, montecarlo); its vz is the landing speed",
               .field = section(&Scenario::setpoint)});
  add_state(t, "setpoint", "setpoint");
  t.push_back({.name = "actuator", .type = K::kSection,
               .meaning = "second-order gimbal actuator of the actuator model (Sec. 3.2)",
               .field = section(&Scenario::actuator)});
  t.push_back({.section = "actuator", .name = "natural_frequency_rad_s", .type = K::kNumber,
               .unit = "rad/s", .required = true, .bound = above(0.0), .meaning = "wn",
               .field = field(&Actuator::natural_frequency)});
  t.push_back({.section = "actuator", .name = "damping", .type = K::kNumber, .required = true,
               .bound = above(0.0), .meaning = "zeta",
               .field = field(&Actuator::damping)});
  const Scenario s;
  t.push_back({.name = "simulation", .type = K::kSection, .required = true,
               .meaning = "RK4 integration of the closed loops",
               .field = same_section<Scenario>()});
  // No field: with the controller's nu it sets step (read_step, scenario.cc).
  t.push_back({.section = "simulation", .name = "steps_per_period", .type = K::kInteger,
               .value = 200.0, .bound = closed(8, 1e6),
               .meaning = "RK4 steps per oscillation period: h = 1/(nu steps_per_period)"});
  t.push_back({.section = "simulation", .name = "step_s", .type = K::kNumber, .unit = "s",
               .default_note = "from steps_per_period",
               .constraint = "in (0, period/8]; not with steps_per_period",
               .meaning = "the RK4 step h itself",
               .field = field(&Scenario::step)});
  t.push_back({.section = "simulation", .name = "t_max_s", .type = K::kNumber, .unit = "s",
               .required = true, .bound = open(0.0, 1e5), .meaning = "end of a flight without touchdown",
               .field = field(&Scenario::t_max)});
  t.push_back({.section = "simulation", .name = "stop_at_touchdown", .type = K::kBoolean,
               .value = s.stop_at_touchdown, .meaning = "end the flight when pz reaches 0 descending",
               .field = field(&Scenario::stop_at_touchdown)});
  t.push_back({.section = "simulation", .name = "models", .type = K::kWords,
               .value = model_words(s.models),
               .constraint = "actuator needs an actuator section",
               .meaning = "what `simulate` flies by default",
               .field = choices(&Scenario::models, kModels)});
  const TrackingSettings tr;
  t.push_back({.name = "tracking", .type = K::kSection,
               .meaning = "how `track` and `fly` follow a planned reference",
               .field = section(&Scenario::tracking)});
  t.push_back({.section = "tracking", .name = "gains", .type = K::kWord,
               .value = std::string("constant"),
               .meaning = "constant: the hover LQR; tvlqr: finite-horizon LQR along the reference",
               .field = choice(&TrackingSettings::gains, kGains)});
  t.push_back({.section = "tracking", .name = "terminal_weight", .type = K::kNumbers,
               .default_note = "the hover CARE solution P", .bound = at_least(0.0),
               .count = kStateDim, .meaning = "diagonal of the TVLQR terminal weight",
               .field = field(&TrackingSettings::terminal_weight)});
  t.push_back({.section = "tracking", .name = "riccati_substeps", .type = K::kInteger,
               .value = static_cast<double>(tr.riccati_substeps), .bound = closed(1, 1000),
               .meaning = "RK4 steps of the Riccati equation per reference segment",
               .field = field(&TrackingSettings::riccati_substeps)});
  t.push_back({.section = "tracking", .name = "models", .type = K::kWords,
               .value = model_words(tr.models),
               .constraint = "actuator needs an actuator section", .meaning = "what `fly` flies",
               .field = choices(&TrackingSettings::models, kModels)});
}

}  // namespace

void add_vehicle_and_flight(std::vector<ScenarioKey>& t) {
  add_top_and_vehicle(t);
  add_motor_and_controller(t);
  add_states_actuator_simulation(t);
}

}  // namespace unthrottled::key_rows
