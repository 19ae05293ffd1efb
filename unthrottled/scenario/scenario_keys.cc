#include "unthrottled/scenario/scenario_keys.h"

#include <cmath>
#include <numbers>

#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/campaign/landing_window.h"
#include "unthrottled/controller/integral_action.h"
#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/yaml_reader.h"

// Each row names only the fields it sets (designated initializers); the others keep the
// defaults of ScenarioKey, which is what -Wmissing-field-initializers would flag.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace unthrottled {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using K = KeyType;

KeyBound above(double lo) { return {KeyBound::Kind::kAbove, lo, 0.0}; }
KeyBound at_least(double lo) { return {KeyBound::Kind::kAtLeast, lo, 0.0}; }
KeyBound open(double lo, double hi) { return {KeyBound::Kind::kOpen, lo, hi}; }
KeyBound closed(double lo, double hi) { return {KeyBound::Kind::kClosed, lo, hi}; }

std::vector<std::string> model_words(const std::vector<PlantModel>& models) {
  std::vector<std::string> words;
  for (PlantModel m : models) words.push_back(to_string(m));
  return words;
}

const std::vector<std::string> kModels = {"full", "averaged", "actuator"};

// The keys of a state mapping (read_state_keys) and their units.
const char* const kStateKeys[kStateDim] = {"px", "pz", "vx", "vz", "theta_deg", "q_deg_s"};
const char* const kStateUnits[kStateDim] = {"m", "m", "m/s", "m/s", "deg", "deg/s"};

// px .. q_deg_s of a state (`initial_state`, `setpoint`): all required.
void add_state(std::vector<ScenarioKey>& t, const std::string& section, const std::string& what) {
  const char* meanings[] = {"horizontal position", "altitude", "horizontal velocity",
                            "vertical velocity (up is positive)", "pitch angle", "pitch rate"};
  for (int i = 0; i < kStateDim; ++i)
    t.push_back({.section = section, .name = kStateKeys[i], .type = K::kNumber, .unit = kStateUnits[i],
                 .required = true, .meaning = what + ": " + meanings[i]});
}

// 1-sigma spreads of the six state components (dispersions.initial_state, .sensor_noise).
void add_spreads(std::vector<ScenarioKey>& t, const std::string& section, const State& fallback,
                 const std::string& what) {
  for (int i = 0; i < kStateDim; ++i) {
    const double value = i >= state::kTheta ? fallback[i] / kDeg : fallback[i];  // deg in files
    t.push_back({.section = section, .name = kStateKeys[i], .type = K::kNumber, .unit = kStateUnits[i],
                 .value = value, .bound = at_least(0.0),
                 .meaning = what + " of " + kStateNames[i]});
  }
}

void add_touchdown(std::vector<ScenarioKey>& t, const std::string& section, const std::string& what) {
  const TouchdownCriteria c;
  t.push_back({.section = section, .name = "touchdown", .type = K::kSection,
               .meaning = "what makes a touchdown " + what + ": every bound holds at touchdown"});
  const std::string s = section + ".touchdown";
  t.push_back({.section = s, .name = "position_error_max_m", .type = K::kNumber, .unit = "m",
               .value = c.position_error_max, .bound = above(0.0),
               .meaning = "largest |px - target px|"});
  t.push_back({.section = s, .name = "speed_max_m_s", .type = K::kNumber, .unit = "m/s",
               .value = c.speed_max, .bound = above(0.0), .meaning = "largest speed |(vx, vz)|"});
  t.push_back({.section = s, .name = "tilt_max_deg", .type = K::kNumber, .unit = "deg",
               .value = c.tilt_max / kDeg, .bound = above(0.0), .meaning = "largest |theta|"});
}

void add_top_and_vehicle(std::vector<ScenarioKey>& t) {
  const Vehicle v;
  t.push_back({.name = "name", .type = K::kWord, .required = true,
               .constraint = "a non-empty word without slashes, backslashes or spaces",
               .meaning = "the scenario's name; output goes to out/NAME/"});
  t.push_back({.name = "description", .type = K::kWord, .value = std::string(),
               .meaning = "one line for people; not used"});
  t.push_back({.name = "vehicle", .type = K::kSection, .required = true,
               .meaning = "the rigid body and its thrust (paper Table 1)"});
  t.push_back({.section = "vehicle", .name = "mass", .type = K::kNumber, .unit = "kg",
               .required = true, .bound = above(0.0),
               .meaning = "m; with a motor the loaded mass at ignition, motor included"});
  t.push_back({.section = "vehicle", .name = "inertia", .type = K::kNumber, .unit = "kg m^2",
               .required = true, .bound = above(0.0),
               .meaning = "J, pitch inertia about the CG (loaded, with a motor)"});
  t.push_back({.section = "vehicle", .name = "lever_arm", .type = K::kNumber, .unit = "m",
               .required = true, .bound = above(0.0), .meaning = "l, gimbal to CG"});
  t.push_back({.section = "vehicle", .name = "thrust_to_weight", .type = K::kNumber,
               .default_note = "give exactly one of thrust, thrust_to_weight (neither with a motor)",
               .constraint = "in (1, 1/a(delta_max)) where oscillation can hold hover (eq. 29)",
               .meaning = "T / (m g)"});
  t.push_back({.section = "vehicle", .name = "thrust", .type = K::kNumber, .unit = "N",
               .default_note = "give exactly one of thrust, thrust_to_weight (neither with a motor)",
               .constraint = "T/W in (1, 1/a(delta_max)) (eq. 29)",
               .meaning = "T, the constant thrust"});
  t.push_back({.section = "vehicle", .name = "gravity", .type = K::kNumber, .unit = "m/s^2",
               .value = v.gravity, .bound = above(0.0), .meaning = "g (the paper's gamma)"});
  t.push_back({.section = "vehicle", .name = "delta_max_deg", .type = K::kNumber, .unit = "deg",
               .required = true, .bound = open(0.0, 90.0),
               .meaning = "gimbal limit: A + |delta_bar| <= delta_max"});
}

void add_motor_and_controller(std::vector<ScenarioKey>& t) {
  t.push_back({.name = "motor", .type = K::kSection,
               .meaning = "a solid motor: its thrust curve sets T(t), m(t), J(t)"});
  t.push_back({.section = "motor", .name = "file", .type = K::kWord, .required = true,
               .constraint = "a readable RASP .eng file whose motor gives T/W > 1 and burns less than vehicle.mass",
               .meaning = "the .eng file, relative to the scenario's folder"});
  t.push_back({.section = "motor", .name = "name", .type = K::kWord, .value = std::string(),
               .meaning = "the motor's name in the file (empty: the first; any case)"});
  t.push_back({.section = "motor", .name = "ignition_time_s", .type = K::kNumber, .unit = "s",
               .value = 0.0, .bound = closed(0.0, 1e5),
               .meaning = "ignition time of flights without a plan (a plan chooses its own)"});
  t.push_back({.section = "motor", .name = "scale_inertia", .type = K::kBoolean, .value = true,
               .meaning = "J scales with m(t) as the propellant burns"});
  const ControllerSettings c;
  t.push_back({.name = "controller", .type = K::kSection, .required = true,
               .meaning = "the oscillatory-TVC law (eqs. 41-46) and its LQR design (eqs. 51-53)"});
  t.push_back({.section = "controller", .name = "nu_hz", .type = K::kNumber, .unit = "Hz",
               .required = true, .bound = above(0.0),
               .meaning = "nu, the oscillation frequency (period 1/nu)"});
  t.push_back({.section = "controller", .name = "thrust_factor", .type = K::kWord,
               .value = std::string("paper"), .choices = {"paper", "bessel"},
               .meaning = "a(A): paper (1 + cos A)/2 (eq. 25) or bessel, the exact J0(A)"});
  t.push_back({.section = "controller", .name = "Q", .type = K::kNumbers,
               .value = std::vector<double>(c.q_diag.begin(), c.q_diag.end()), .bound = at_least(0.0),
               .count = kStateDim, .meaning = "LQR state weights on px, pz, vx, vz, theta, q (eq. 51; SI, rad)"});
  t.push_back({.section = "controller", .name = "R", .type = K::kNumbers,
               .value = std::vector<double>(c.r_diag.begin(), c.r_diag.end()), .bound = above(0.0),
               .count = kInputDim, .meaning = "LQR input weights on delta_bar (rad), dT (N) (eq. 52)"});
  t.push_back({.section = "controller", .name = "integral", .type = K::kSection,
               .constraint = "not with a motor section",
               .meaning = "integral action on px, pz against the full model's static hover offset"});
  t.push_back({.section = "controller.integral", .name = "enabled", .type = K::kBoolean,
               .value = true, .meaning = "false keeps the section but flies without it"});
  t.push_back({.section = "controller.integral", .name = "weights", .type = K::kNumbers,
               .required = true, .bound = above(0.0), .count = kIntegralDim,
               .meaning = "LQR weights on the integrals of the px and pz errors"});
}

void add_states_actuator_simulation(std::vector<ScenarioKey>& t) {
  t.push_back({.name = "initial_state", .type = K::kSection, .required = true,
               .meaning = "the state at t = 0"});
  add_state(t, "initial_state", "start");
  t.push_back({.name = "setpoint", .type = K::kSection, .required = true,
               .meaning = "the setpoint x_sp of regulation (simulate, montecarlo); its vz is the landing speed"});
  add_state(t, "setpoint", "setpoint");
  t.push_back({.name = "actuator", .type = K::kSection,
               .meaning = "second-order gimbal actuator of the actuator model (Sec. 3.2)"});
  t.push_back({.section = "actuator", .name = "natural_frequency_rad_s", .type = K::kNumber,
               .unit = "rad/s", .required = true, .bound = above(0.0), .meaning = "wn"});
  t.push_back({.section = "actuator", .name = "damping", .type = K::kNumber, .required = true,
               .bound = above(0.0), .meaning = "zeta"});
  const Scenario s;
  t.push_back({.name = "simulation", .type = K::kSection, .required = true,
               .meaning = "RK4 integration of the closed loops"});
  t.push_back({.section = "simulation", .name = "steps_per_period", .type = K::kInteger,
               .value = 200.0, .bound = closed(8, 1e6),
               .meaning = "RK4 steps per oscillation period: h = 1/(nu steps_per_period)"});
  t.push_back({.section = "simulation", .name = "step_s", .type = K::kNumber, .unit = "s",
               .default_note = "from steps_per_period",
               .constraint = "in (0, period/8]; not with steps_per_period",
               .meaning = "the RK4 step h itself"});
  t.push_back({.section = "simulation", .name = "t_max_s", .type = K::kNumber, .unit = "s",
               .required = true, .bound = open(0.0, 1e5), .meaning = "end of a flight without touchdown"});
  t.push_back({.section = "simulation", .name = "stop_at_touchdown", .type = K::kBoolean,
               .value = s.stop_at_touchdown, .meaning = "end the flight when pz reaches 0 descending"});
  t.push_back({.section = "simulation", .name = "models", .type = K::kWords,
               .value = model_words(s.models), .choices = kModels,
               .constraint = "actuator needs an actuator section",
               .meaning = "what `simulate` flies by default"});
  const TrackingSettings tr;
  t.push_back({.name = "tracking", .type = K::kSection,
               .meaning = "how `track` and `fly` follow a planned reference"});
  t.push_back({.section = "tracking", .name = "gains", .type = K::kWord,
               .value = std::string("constant"), .choices = {"constant", "tvlqr"},
               .meaning = "constant: the hover LQR; tvlqr: finite-horizon LQR along the reference"});
  t.push_back({.section = "tracking", .name = "terminal_weight", .type = K::kNumbers,
               .default_note = "the hover CARE solution P", .bound = at_least(0.0),
               .count = kStateDim, .meaning = "diagonal of the TVLQR terminal weight"});
  t.push_back({.section = "tracking", .name = "riccati_substeps", .type = K::kInteger,
               .value = static_cast<double>(tr.riccati_substeps), .bound = closed(1, 1000),
               .meaning = "RK4 steps of the Riccati equation per reference segment"});
  t.push_back({.section = "tracking", .name = "models", .type = K::kWords,
               .value = model_words(tr.models), .choices = kModels,
               .constraint = "actuator needs an actuator section", .meaning = "what `fly` flies"});
}

void add_planner_objective(std::vector<ScenarioKey>& t) {
  const PlannerSettings p;
  const std::string s = "planner";
  t.push_back({.name = "planner", .type = K::kSection,
               .meaning = "the landing plan: direct collocation on the averaged dynamics (eq. 35), Ipopt"});
  t.push_back({.section = s, .name = "transcription", .type = K::kWord,
               .value = std::string(to_string(p.transcription)),
               .choices = {"hermite_simpson", "trapezoidal"}, .meaning = "the collocation scheme"});
  t.push_back({.section = s, .name = "segments", .type = K::kInteger,
               .value = static_cast<double>(p.segments), .bound = closed(2, 2000),
               .meaning = "N, collocation segments"});
  t.push_back({.section = s, .name = "objective", .type = K::kWord,
               .value = std::string(to_string(p.objective)),
               .choices = {"min_time", "min_effort", "weighted_sum", "centered"},
               .meaning = "what the plan minimizes (planner/plan_problem.h)"});
  t.push_back({.section = s, .name = "time_weight", .type = K::kNumber, .unit = "1/s",
               .value = p.time_weight, .bound = at_least(0.0),
               .constraint = "objective weighted_sum only; not 0 together with effort_weight",
               .meaning = "weight of tf"});
  t.push_back({.section = s, .name = "effort_weight", .type = K::kNumber, .value = p.effort_weight,
               .bound = at_least(0.0), .constraint = "objective weighted_sum only",
               .meaning = "weight of the effort integral"});
  t.push_back({.section = s, .name = "regularization", .type = K::kNumber,
               .value = p.regularization, .bound = at_least(0.0),
               .constraint = "objective min_time only", .meaning = "effort weight added to min_time"});
  t.push_back({.section = s, .name = "centering_weight", .type = K::kNumber,
               .value = p.centering_weight, .bound = above(0.0),
               .constraint = "objective centered only",
               .meaning = "weight of dT's distance from mid-range, in half-ranges"});
  t.push_back({.section = s, .name = "effort_weights", .type = K::kNumbers, .unit = "1/rad^2, 1/N^2",
               .value = std::vector<double>{p.effort_weights[0], p.effort_weights[1]},
               .bound = at_least(0.0), .count = kInputDim, .constraint = "not both 0",
               .meaning = "effort weights on delta_bar^2 and on (dT - (m g - T))^2"});
  t.push_back({.section = s, .name = "attitude_weight", .type = K::kNumber, .unit = "1/rad^2",
               .value = p.attitude_weight, .bound = at_least(0.0),
               .meaning = "effort weight on theta^2"});
}

void add_planner_times_and_touchdown(std::vector<ScenarioKey>& t) {
  const PlannerSettings p;
  const std::string s = "planner";
  t.push_back({.section = s, .name = "final_time_s", .type = K::kNumber, .unit = "s",
               .default_note = "free in [tf_min_s, tf_max_s]", .bound = open(0.0, 1e4),
               .constraint = "not with tf_min_s, tf_max_s", .meaning = "fixes the final time"});
  t.push_back({.section = s, .name = "tf_min_s", .type = K::kNumber, .unit = "s", .value = p.tf_min,
               .bound = open(0.0, 1e4), .constraint = "<= tf_max_s",
               .meaning = "least final time (with a motor: of the powered phase)"});
  t.push_back({.section = s, .name = "tf_max_s", .type = K::kNumber, .unit = "s", .value = p.tf_max,
               .bound = open(0.0, 1e4), .meaning = "largest final time (with a motor: of the powered phase)"});
  t.push_back({.section = s, .name = "ignition_time_min_s", .type = K::kNumber, .unit = "s",
               .value = p.ignition_time_min, .bound = at_least(0.0), .constraint = "motor only",
               .meaning = "earliest ignition (flight time)"});
  t.push_back({.section = s, .name = "ignition_time_max_s", .type = K::kNumber, .unit = "s",
               .default_note = "the coast's ground contact",
               .constraint = "motor only; >= ignition_time_min_s", .meaning = "latest ignition"});
  t.push_back({.section = s, .name = "burnout_margin_s", .type = K::kNumber, .unit = "s",
               .value = p.burnout_margin, .bound = at_least(0.0),
               .constraint = "motor only; tf_min_s must fit before burnout minus the margin",
               .meaning = "touch down at least this long before burnout"});
  t.push_back({.section = s, .name = "thrust_smoothing_s", .type = K::kNumber, .unit = "s",
               .value = p.thrust_smoothing, .bound = closed(0.0, 0.1), .constraint = "motor only",
               .meaning = "knots of T(t) rounded over +/- this for the NLP (0: exact)"});
  t.push_back({.section = s, .name = "tf_guess_s", .type = K::kNumber, .unit = "s",
               .value = p.tf_guess, .bound = closed(0.0, 1e4),
               .meaning = "duration of the straight-line guess (0: mid of the time bounds)"});
  t.push_back({.section = s, .name = "target_px_m", .type = K::kNumber, .unit = "m",
               .value = p.target_px, .meaning = "where to touch down"});
  t.push_back({.section = s, .name = "touchdown_vz_m_s", .type = K::kNumbers, .unit = "m/s",
               .value = std::vector<double>{p.touchdown_vz_min, p.touchdown_vz_max}, .count = 2,
               .constraint = "[min, max] with min <= max <= 0", .meaning = "window of vz at touchdown"});
  t.push_back({.section = s, .name = "px_tolerance_m", .type = K::kNumber, .unit = "m",
               .value = p.px_tolerance, .bound = at_least(0.0),
               .meaning = "|px(tf) - target_px_m| allowed"});
  t.push_back({.section = s, .name = "vx_tolerance_m_s", .type = K::kNumber, .unit = "m/s",
               .value = p.vx_tolerance, .bound = at_least(0.0), .meaning = "|vx(tf)| allowed"});
  t.push_back({.section = s, .name = "theta_tolerance_deg", .type = K::kNumber, .unit = "deg",
               .value = p.theta_tolerance / kDeg, .bound = at_least(0.0),
               .meaning = "|theta(tf)| allowed"});
  t.push_back({.section = s, .name = "q_tolerance_deg_s", .type = K::kNumber, .unit = "deg/s",
               .value = p.q_tolerance / kDeg, .bound = at_least(0.0), .meaning = "|q(tf)| allowed"});
}

void add_planner_path_and_solver(std::vector<ScenarioKey>& t) {
  const PlannerSettings p;
  const std::string s = "planner";
  t.push_back({.section = s, .name = "theta_max_deg", .type = K::kNumber, .unit = "deg",
               .value = p.theta_max / kDeg, .bound = open(0.0, 90.0),
               .constraint = "the initial pitch must lie within +/- theta_max_deg",
               .meaning = "|theta| on the whole path"});
  t.push_back({.section = s, .name = "glide_slope_deg", .type = K::kNumber, .unit = "deg",
               .default_note = "no cone", .bound = open(0.0, 90.0),
               .constraint = "the initial state must lie inside the cone",
               .meaning = "pz >= tan(angle) |px - target_px_m| on the whole path"});
  t.push_back({.section = s, .name = "delta_bar_rate_max_deg_s", .type = K::kNumber,
               .unit = "deg/s", .default_note = "the whole range per period, delta_max nu",
               .bound = above(0.0), .meaning = "|d delta_bar / dt|"});
  t.push_back({.section = s, .name = "thrust_increment_rate_max_n_s", .type = K::kNumber,
               .unit = "N/s", .default_note = "the whole range per period, |dT_min| nu",
               .bound = above(0.0), .meaning = "|d dT / dt|"});
  t.push_back({.section = s, .name = "initial_guess", .type = K::kWord,
               .value = std::string(to_string(p.initial_guess)),
               .choices = {"lqr", "straight_line", "file"},
               .constraint = "file needs initial_guess_file",
               .meaning = "lqr: the averaged closed-loop LQR flight; file: a previous plan"});
  t.push_back({.section = s, .name = "initial_guess_file", .type = K::kWord,
               .value = p.initial_guess_file, .constraint = "initial_guess file only",
               .meaning = "a reference.csv of a plan"});
  t.push_back({.section = s, .name = "max_iterations", .type = K::kInteger,
               .value = static_cast<double>(p.max_iterations), .bound = closed(1, 100000),
               .meaning = "Ipopt iteration limit"});
  t.push_back({.section = s, .name = "tolerance", .type = K::kNumber, .value = p.tolerance,
               .bound = open(0.0, 1e-2), .meaning = "Ipopt tol"});
  t.push_back({.section = s, .name = "hessian", .type = K::kWord,
               .value = std::string(p.limited_memory_hessian ? "limited_memory" : "exact"),
               .choices = {"exact", "limited_memory"}, .meaning = "exact Hessian or L-BFGS"});
  t.push_back({.section = s, .name = "samples_per_segment", .type = K::kInteger,
               .value = static_cast<double>(p.samples_per_segment), .bound = closed(1, 1000),
               .meaning = "reference.csv rows per segment"});
  t.push_back({.section = s, .name = "linear_solver", .type = K::kWord, .value = p.linear_solver,
               .choices = {"ldl", "mumps"},
               .meaning = "KKT solves in Ipopt: ldl (sparse LDL^T) or mumps"});
}

void add_dispersions(std::vector<ScenarioKey>& t) {
  const Dispersions d;
  const std::string s = "dispersions";
  const std::string below = "below 1/truncation_sigma";
  t.push_back({.name = "dispersions", .type = K::kSection,
               .meaning = "1-sigma spreads of `montecarlo` (normal draws truncated at truncation_sigma)"});
  t.push_back({.section = s, .name = "model", .type = K::kWord,
               .default_note = "actuator with an actuator section, else full",
               .choices = {"full", "actuator"}, .constraint = "actuator needs an actuator section",
               .meaning = "the model of the truth vehicle"});
  t.push_back({.section = s, .name = "truncation_sigma", .type = K::kNumber,
               .value = d.truncation_sigma, .bound = above(0.0),
               .meaning = "normal draws are clipped to +/- this many sigma"});
  struct Relative { const char* name; double value; const char* meaning; };
  const Relative relative[] = {
      {"thrust_scale", d.thrust_scale, "relative 1-sigma of T"},
      {"mass_scale", d.mass_scale, "relative 1-sigma of m"},
      {"inertia_scale", d.inertia_scale, "relative 1-sigma of J"},
      {"lever_arm_scale", d.lever_arm_scale, "relative 1-sigma of l"},
      {"actuator_natural_frequency_scale", d.actuator_natural_frequency_scale, "relative 1-sigma of wn"},
      {"actuator_damping_scale", d.actuator_damping_scale, "relative 1-sigma of zeta"},
      {"motor_thrust_scale", d.motor_thrust_scale, "relative 1-sigma of a motor's T(t) (its impulse scales with it)"},
      {"burn_time_stretch", d.burn_time_stretch, "relative 1-sigma of a motor's burn time, same impulse"},
  };
  for (const Relative& r : relative)
    t.push_back({.section = s, .name = r.name, .type = K::kNumber, .value = r.value,
                 .bound = at_least(0.0), .constraint = below, .meaning = r.meaning});
  t.push_back({.section = s, .name = "ignition_delay_s", .type = K::kNumber, .unit = "s",
               .value = d.ignition_delay, .bound = at_least(0.0),
               .meaning = "1-sigma of a motor's actual minus commanded ignition time"});
  t.push_back({.section = s, .name = "initial_state", .type = K::kSection,
               .meaning = "absolute 1-sigma of the initial state"});
  add_spreads(t, s + ".initial_state", d.initial_state, "1-sigma");
  t.push_back({.section = s, .name = "sensor_noise", .type = K::kSection,
               .meaning = "white noise on the state the law sees, drawn at every RK4 step"});
  add_spreads(t, s + ".sensor_noise", d.sensor_noise, "noise 1-sigma");
  t.push_back({.section = s, .name = "misalignment_deg", .type = K::kNumber, .unit = "deg",
               .value = d.misalignment / kDeg, .bound = at_least(0.0),
               .meaning = "1-sigma constant gimbal bias"});
  t.push_back({.section = s, .name = "wind_force_n", .type = K::kNumbers, .unit = "N",
               .value = std::vector<double>{d.wind_force[0], d.wind_force[1]},
               .bound = at_least(0.0), .count = 2,
               .meaning = "1-sigma constant force along x and z"});
  t.push_back({.section = s, .name = "delay_max_s", .type = K::kNumber, .unit = "s",
               .value = d.delay_max, .bound = closed(0.0, 1.0),
               .meaning = "control delay, drawn uniformly in [0, delay_max_s]"});
  add_touchdown(t, s, "a success");
}

void add_window(std::vector<ScenarioKey>& t) {
  const WindowGrid g;
  const std::string s = "window";
  t.push_back({.name = "window", .type = K::kSection,
               .meaning = "the `window` command's grid of ignition-time and thrust errors"});
  t.push_back({.section = s, .name = "ignition_error_s", .type = K::kNumbers, .unit = "s",
               .value = std::vector<double>{g.ignition_error_min, g.ignition_error_max}, .count = 2,
               .constraint = "[min, max] with -1000 < min < max",
               .meaning = "truth ignition minus planned"});
  t.push_back({.section = s, .name = "ignition_points", .type = K::kInteger,
               .value = static_cast<double>(g.ignition_points), .bound = closed(2, 1000),
               .meaning = "grid points along the ignition error"});
  t.push_back({.section = s, .name = "thrust_scale", .type = K::kNumbers,
               .value = std::vector<double>{g.thrust_scale_min, g.thrust_scale_max}, .count = 2,
               .constraint = "[min, max] with 0 < min < max", .meaning = "truth / nominal thrust"});
  t.push_back({.section = s, .name = "thrust_points", .type = K::kInteger,
               .value = static_cast<double>(g.thrust_points), .bound = closed(2, 1000),
               .meaning = "grid points along the thrust scale"});
  add_touchdown(t, s, "a landing");
}

std::vector<ScenarioKey> build_table() {
  std::vector<ScenarioKey> t;
  add_top_and_vehicle(t);
  add_motor_and_controller(t);
  add_states_actuator_simulation(t);
  add_planner_objective(t);
  add_planner_times_and_touchdown(t);
  add_planner_path_and_solver(t);
  add_dispersions(t);
  add_window(t);
  return t;
}

std::string list_text(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v[i]);
  return s + "]";
}

}  // namespace

const char* to_string(KeyType type) {
  switch (type) {
    case KeyType::kSection: return "section";
    case KeyType::kNumber: return "number";
    case KeyType::kInteger: return "integer";
    case KeyType::kBoolean: return "boolean";
    case KeyType::kWord: return "word";
    case KeyType::kNumbers: return "numbers";
    case KeyType::kWords: return "words";
  }
  return "?";
}

std::string ScenarioKey::path() const { return section.empty() ? name : section + "." + name; }

const std::vector<ScenarioKey>& scenario_keys() {
  static const std::vector<ScenarioKey> table = build_table();
  return table;
}

const ScenarioKey* find_scenario_key(const std::string& section, const std::string& name) {
  for (const ScenarioKey& k : scenario_keys())
    if (k.section == section && k.name == name) return &k;
  return nullptr;
}

std::string bound_violation(const KeyBound& b, double v) {
  const std::string value = "= " + format_number(v);
  switch (b.kind) {
    case KeyBound::Kind::kNone: return "";
    case KeyBound::Kind::kAbove:
      return v > b.lo ? "" : value + " must be greater than " + format_number(b.lo);
    case KeyBound::Kind::kAtLeast:
      return v >= b.lo ? "" : value + " must be >= " + format_number(b.lo);
    case KeyBound::Kind::kOpen:
      return v > b.lo && v < b.hi ? ""
                                  : value + " is outside (" + format_number(b.lo) + ", " +
                                        format_number(b.hi) + ")";
    case KeyBound::Kind::kClosed:
      return v >= b.lo && v <= b.hi ? ""
                                    : value + " is outside [" + format_number(b.lo) + ", " +
                                          format_number(b.hi) + "]";
  }
  return "";
}

std::string bound_text(const ScenarioKey& k) {
  std::string text;
  const KeyBound& b = k.bound;
  const std::string lo = format_number(b.lo), hi = format_number(b.hi);
  if (k.type == KeyType::kInteger) {
    text = "whole, in [" + std::to_string(std::llround(b.lo)) + ", " +
           std::to_string(std::llround(b.hi)) + "]";
  } else {
    switch (b.kind) {
      case KeyBound::Kind::kNone: break;
      case KeyBound::Kind::kAbove: text = "> " + lo; break;
      case KeyBound::Kind::kAtLeast: text = ">= " + lo; break;
      case KeyBound::Kind::kOpen: text = "in (" + lo + ", " + hi + ")"; break;
      case KeyBound::Kind::kClosed: text = "in [" + lo + ", " + hi + "]"; break;
    }
    if (!text.empty() && k.type == KeyType::kNumbers) text = "each " + text;
  }
  if (!k.choices.empty()) {
    text = k.type == KeyType::kWords ? "each one of: " : "one of: ";
    for (std::size_t i = 0; i < k.choices.size(); ++i) text += (i ? ", " : "") + k.choices[i];
  }
  if (!k.constraint.empty()) text += (text.empty() ? "" : "; ") + k.constraint;
  return text;
}

std::string default_text(const ScenarioKey& k) {
  if (k.required) return "required";
  if (const auto* d = std::get_if<double>(&k.value)) return format_number(*d);
  if (const auto* b = std::get_if<bool>(&k.value)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&k.value)) return s->empty() ? "\"\"" : *s;
  if (const auto* v = std::get_if<std::vector<double>>(&k.value)) return list_text(*v);
  if (const auto* w = std::get_if<std::vector<std::string>>(&k.value)) {
    std::string s = "[";
    for (std::size_t i = 0; i < w->size(); ++i) s += (i ? ", " : "") + (*w)[i];
    return s + "]";
  }
  return k.default_note.empty() ? (k.type == KeyType::kSection ? "absent" : "unset") : k.default_note;
}

}  // namespace unthrottled
