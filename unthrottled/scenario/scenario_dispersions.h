// The `dispersions:` section of a scenario: the spreads of `unthrottled
// montecarlo` and its touchdown criteria, read into Dispersions (campaign/dispersions.h).
// Angles are degrees in the file. Every key is optional (defaults in Dispersions):
//   model: full | actuator (default: actuator when the scenario has one, else full)
//   truncation_sigma (> 0)
//   thrust_scale, mass_scale, inertia_scale, lever_arm_scale,
//   actuator_natural_frequency_scale, actuator_damping_scale   relative 1-sigma, in [0, 1/truncation)
//   initial_state: {px, pz, vx, vz, theta_deg, q_deg_s}           absolute 1-sigma (>= 0)
//   sensor_noise:  {px, pz, vx, vz, theta_deg, q_deg_s}           1-sigma per control step
//   misalignment_deg, wind_force_n: [x, z], delay_max_s            (>= 0)
//   motor_thrust_scale, burn_time_stretch  relative 1-sigma; ignition_delay_s  1-sigma, s
//                                          (a solid motor's, used with a motor section)
//   touchdown: {position_error_max_m, speed_max_m_s, tilt_max_deg}  (> 0)
#pragma once

#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/campaign/monte_carlo.h"

namespace unthrottled {

struct Scenario;

/// Reads the section; `s` must already hold the actuator section if any. Throws InputError
/// `FILE:LINE: dispersions.key: what` (exit 2).
Dispersions read_dispersions(YamlReader reader, const Scenario& s);

/// A `touchdown: {position_error_max_m, speed_max_m_s, tilt_max_deg}` mapping (each > 0,
/// defaults in TouchdownCriteria).
TouchdownCriteria read_touchdown_criteria(YamlReader reader);

/// The scenario's dispersions, or the defaults (model as above) when it has no section.
Dispersions scenario_dispersions(const Scenario& s);

/// The scenario's campaign: setpoint regulation by the oscillatory law with `gains` (the
/// hover LQR), the scenario's actuator, initial state, RK4 settings and dispersions, the
/// setpoint's px as the touchdown target.
CampaignSetup scenario_campaign(const Scenario& s, const GainMatrix& gains);

}  // namespace unthrottled
