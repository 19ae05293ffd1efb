// A scenario: everything a user edits to describe one flight (vehicle, controller,
// initial state, setpoint, simulation settings, optional actuator), read from YAML and
// validated once against the scenario key table (scenario_keys.h), whose rows bind each
// key to its field here. Angles are degrees in the file and radians here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "unthrottled/scenario/scenario_spatial.h"
#include "unthrottled/scenario/scenario_window.h"
#include "unthrottled/guidance/guidance_settings.h"
#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/discrete_law.h"
#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/sim/actuator.h"
#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/thrust_factor.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

struct ControllerSettings {
  double nu_hz = 3.0;  ///< oscillation frequency, Hz
  /// The law's and the planner's mean-thrust factor; with `pitch_swing` its ratio
  /// s = T l / (J (2 pi nu)^2) is the scenario vehicle's (sim/thrust_factor.h).
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;
  bool pitch_swing = false;  ///< the factor includes the body's pitch swing
  State q_diag = (State() << 1, 1, 1, 100, 1, 0.1).finished();  ///< LQR state weights
  Input r_diag = Input(10, 1);                                   ///< LQR input weights
  /// `integral: {enabled, weights: [q_xi_px, q_xi_pz]}`: set when enabled (controller/integral_action.h)
  std::optional<Eigen::Vector2d> integral_weights;
  /// rate_hz, servo_rate_hz, servo_step_deg, sensor_step: the discrete law (continuous by default)
  DiscreteLawSettings sampling;
};

/// The `tracking:` section: how `track` and `fly` follow a planned reference.
struct TrackingSettings {
  enum class Gains { kConstant, kTvlqr };
  Gains gains = Gains::kConstant;
  /// Diagonal of the TVLQR terminal weight; empty: the hover CARE solution P.
  std::vector<double> terminal_weight;
  int riccati_substeps = 4;  ///< RK4 steps per reference segment for the Riccati equation
  std::vector<PlantModel> models{PlantModel::kFull, PlantModel::kAveraged};  ///< `fly` flies these
};

/// The `motor:` section's keys as read, before the motor file is loaded (scenario.cc).
struct MotorSection {
  std::string file;  ///< the .eng file as opened (resolved against the scenario's folder)
  std::string name;  ///< the motor's name in it ("": the first)
  double ignition_time = 0.0;  ///< s
  bool scale_inertia = true;
};

struct Scenario {
  std::string file;  ///< path it was read from
  std::string name;
  std::string description;
  Vehicle vehicle;  ///< with a motor: loaded mass/inertia, thrust = the motor's average thrust
  std::optional<Motor> motor;  ///< the `motor:` section: a solid motor sets T(t), m(t), J(t)
  std::string motor_file;      ///< the motor's .eng file as opened (resolved against `file`)
  ControllerSettings controller;
  State initial_state = State::Zero();
  State setpoint = State::Zero();
  double step = 1.0 / 600.0;  ///< RK4 step h, s
  double t_max = 20.0;        ///< s
  bool stop_at_touchdown = true;
  std::vector<PlantModel> models{PlantModel::kFull};  ///< what `simulate` runs by default
  std::optional<Actuator> actuator;
  TrackingSettings tracking;
  std::optional<PlannerSettings> planner;  ///< the `planner:` section (scenario_planner.h)
  std::optional<Dispersions> dispersions;  ///< the `dispersions:` section (scenario_dispersions.h)
  std::optional<WindowSettings> window;    ///< the `window:` section (scenario_window.h)
  std::optional<GuidanceSettings> guidance;  ///< the `guidance:` section (guidance/guidance_settings.h)
  /// The `spatial:` section (scenario_spatial.h): set, the scenario is a spatial lander's.
  std::optional<SpatialSettings> spatial;

  double period() const { return 1.0 / controller.nu_hz; }
};

/// Reads and validates a scenario; throws InputError `FILE:LINE: key: what is wrong`.
Scenario load_scenario(const std::string& file);

/// Throws InputError `FILE: COMMAND: ...` for a spatial scenario: `command` flies the
/// planar model only (the spatial lander is flown by simulate, lqr, floquet and
/// controllability).
void require_planar(const Scenario& s, const std::string& command);

/// load_scenario, then require_planar.
Scenario load_planar_scenario(const std::string& file, const std::string& command);

/// The same from YAML (or JSON) text; `source` stands for the file in errors and in
/// Scenario::file (a motor file named relative to it is looked up in its folder).
Scenario parse_scenario(const std::string& text, const std::string& source);

}  // namespace unthrottled
