#include "unthrottled/scenario/scenario_key_rows_detail.h"

#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/campaign/landing_window.h"
#include "unthrottled/guidance/guidance_settings.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_dispersions.h"

// Each row names only the fields it sets (designated initializers); the others keep the
// defaults of ScenarioKey, which is what -Wmissing-field-initializers would flag.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace unthrottled::key_rows {
namespace {

using K = KeyType;

const WordMap<DispersedModel> kDispersedModels = {{"full", DispersedModel::kFull},
                                                  {"actuator", DispersedModel::kActuator}};

// 1-sigma spreads of the six state components (dispersions.initial_state, .sensor_noise).
void add_spreads(std::vector<ScenarioKey>& t, const std::string& section, const State& fallback,
                 const std::string& what) {
  for (int i = 0; i < kStateDim; ++i) {
    const double value = i >= state::kTheta ? fallback[i] / kDeg : fallback[i];  // deg in files
    t.push_back({.section = section, .name = kStateKeys[i], .type = K::kNumber, .unit = kStateUnits[i],
                 .value = value, .bound = at_least(0.0),
                 .meaning = what + " of " + kStateNames[i],
                 .field = state_entry(i)});
  }
}

// `criteria`: where the parent section keeps its TouchdownCriteria.
void add_touchdown(std::vector<ScenarioKey>& t, const std::string& section, const std::string& what,
                   KeyField criteria) {
  const TouchdownCriteria c;
  t.push_back({.section = section, .name = "touchdown", .type = K::kSection,
               .meaning = "what makes a touchdown " + what + ": every bound holds at touchdown",
               .field = std::move(criteria)});
  const std::string s = section + ".touchdown";
  t.push_back({.section = s, .name = "position_error_max_m", .type = K::kNumber, .unit = "m",
               .value = c.position_error_max, .bound = above(0.0),
               .meaning = "largest |px - target px| (spatial: the horizontal distance to the target)",
               .field = field(&TouchdownCriteria::position_error_max)});
  t.push_back({.section = s, .name = "speed_max_m_s", .type = K::kNumber, .unit = "m/s",
               .value = c.speed_max, .bound = above(0.0),
               .meaning = "largest speed |(vx, vz)| (spatial: |v|)",
               .field = field(&TouchdownCriteria::speed_max)});
  t.push_back({.section = s, .name = "tilt_max_deg", .type = K::kNumber, .unit = "deg",
               .value = c.tilt_max / kDeg, .bound = above(0.0),
               .meaning = "largest |theta| (spatial: the tilt of z_b from vertical)",
               .field = field(&TouchdownCriteria::tilt_max, kDeg)});
}

void add_dispersions(std::vector<ScenarioKey>& t) {
  const Dispersions d;
  const std::string s = "dispersions";
  t.push_back({.name = "dispersions", .type = K::kSection,
               .meaning = "1-sigma spreads of `montecarlo` (normal draws truncated at truncation_sigma)",
               .field = section(&Scenario::dispersions)});
  t.push_back({.section = s, .name = "model", .type = K::kWord,
               .default_note = "actuator with an actuator section, else full",
               .constraint = "actuator needs an actuator section",
               .meaning = "the model of the truth vehicle",
               .field = choice(&Dispersions::model, kDispersedModels)});
  t.push_back({.section = s, .name = "truncation_sigma", .type = K::kNumber,
               .value = d.truncation_sigma, .bound = above(0.0),
               .meaning = "normal draws are clipped to +/- this many sigma",
               .field = field(&Dispersions::truncation_sigma)});
  struct Relative { const char* name; double Dispersions::*member; const char* meaning; };
  const Relative relative[] = {
      {"thrust_scale", &Dispersions::thrust_scale, "relative 1-sigma of T"},
      {"mass_scale", &Dispersions::mass_scale, "relative 1-sigma of m"},
      {"inertia_scale", &Dispersions::inertia_scale, "relative 1-sigma of J"},
      {"lever_arm_scale", &Dispersions::lever_arm_scale, "relative 1-sigma of l"},
      {"actuator_natural_frequency_scale", &Dispersions::actuator_natural_frequency_scale, "relative 1-sigma of wn"},
      {"actuator_damping_scale", &Dispersions::actuator_damping_scale, "relative 1-sigma of zeta"},
      {"motor_thrust_scale", &Dispersions::motor_thrust_scale, "relative 1-sigma of a motor's T(t) (its impulse scales with it)"},
      {"burn_time_stretch", &Dispersions::burn_time_stretch, "relative 1-sigma of a motor's burn time, same impulse"},
  };
  for (const Relative& r : relative)
    t.push_back({.section = s, .name = r.name, .type = K::kNumber, .value = d.*r.member,
                 .bound = at_least(0.0), .constraint = kBelowTruncation, .meaning = r.meaning,
                 .field = field(r.member)});
  t.push_back({.section = s, .name = "ignition_delay_s", .type = K::kNumber, .unit = "s",
               .value = d.ignition_delay, .bound = at_least(0.0),
               .meaning = "1-sigma of a motor's actual minus commanded ignition time",
               .field = field(&Dispersions::ignition_delay)});
  t.push_back({.section = s, .name = "initial_state", .type = K::kSection,
               .meaning = "absolute 1-sigma of the initial state",
               .field = section(&Dispersions::initial_state)});
  add_spreads(t, s + ".initial_state", d.initial_state, "1-sigma");
  t.push_back({.section = s, .name = "sensor_noise", .type = K::kSection,
               .meaning = "white noise on the state the law sees, drawn at every RK4 step",
               .field = section(&Dispersions::sensor_noise)});
  add_spreads(t, s + ".sensor_noise", d.sensor_noise, "noise 1-sigma");
  t.push_back({.section = s, .name = "misalignment_deg", .type = K::kNumber, .unit = "deg",
               .value = d.misalignment / kDeg, .bound = at_least(0.0),
               .meaning = "1-sigma constant gimbal bias",
               .field = field(&Dispersions::misalignment, kDeg)});
  t.push_back({.section = s, .name = "wind_force_n", .type = K::kNumbers, .unit = "N",
               .value = std::vector<double>{d.wind_force[0], d.wind_force[1]},
               .bound = at_least(0.0), .count = 2,
               .meaning = "1-sigma constant force along x and z",
               .field = field(&Dispersions::wind_force)});
  t.push_back({.section = s, .name = "delay_max_s", .type = K::kNumber, .unit = "s",
               .value = d.delay_max, .bound = closed(0.0, 1.0),
               .meaning = "control delay, drawn uniformly in [0, delay_max_s]",
               .field = field(&Dispersions::delay_max)});
  add_touchdown(t, s, "a success", section(&Dispersions::touchdown));
}

void add_window(std::vector<ScenarioKey>& t) {
  const WindowGrid g;
  const std::string s = "window";
  t.push_back({.name = "window", .type = K::kSection,
               .meaning = "the `window` command's grid of ignition-time and thrust errors",
               .field = section(&Scenario::window)});
  t.push_back({.section = s, .name = "ignition_error_s", .type = K::kNumbers, .unit = "s",
               .value = std::vector<double>{g.ignition_error_min, g.ignition_error_max}, .count = 2,
               .constraint = "[min, max] with -1000 < min < max",
               .meaning = "truth ignition minus planned",
               .field = range(at(&WindowSettings::grid, &WindowGrid::ignition_error_min), at(&WindowSettings::grid, &WindowGrid::ignition_error_max))});
  t.push_back({.section = s, .name = "ignition_points", .type = K::kInteger,
               .value = static_cast<double>(g.ignition_points), .bound = closed(2, 1000),
               .meaning = "grid points along the ignition error",
               .field = field(at(&WindowSettings::grid, &WindowGrid::ignition_points))});
  t.push_back({.section = s, .name = "thrust_scale", .type = K::kNumbers,
               .value = std::vector<double>{g.thrust_scale_min, g.thrust_scale_max}, .count = 2,
               .constraint = "[min, max] with 0 < min < max", .meaning = "truth / nominal thrust",
               .field = range(at(&WindowSettings::grid, &WindowGrid::thrust_scale_min), at(&WindowSettings::grid, &WindowGrid::thrust_scale_max))});
  t.push_back({.section = s, .name = "thrust_points", .type = K::kInteger,
               .value = static_cast<double>(g.thrust_points), .bound = closed(2, 1000),
               .meaning = "grid points along the thrust scale",
               .field = field(at(&WindowSettings::grid, &WindowGrid::thrust_points))});
  add_touchdown(t, s, "a landing", section(&WindowSettings::criteria));
}

// The guidance section's estimators: the thrust and force filter, a solid motor's ignition fit.
void add_guidance_estimators(std::vector<ScenarioKey>& t, const GuidanceSettings& g, const std::string& s) {
  const EstimatorSettings& e = g.estimator;
  const std::string es = s + ".estimator";
  t.push_back({.section = s, .name = "estimator", .type = K::kSection,
               .meaning = "the Kalman filter of the thrust scale k, the force F and a motor's burn-time "
                          "stretch s from the measured velocity",
                          .field = section(&GuidanceSettings::estimator)});
  t.push_back({.section = es, .name = "thrust_scale_sigma", .type = K::kNumber,
               .value = e.thrust_scale_sigma, .bound = open_closed(0.0, 1.0),
               .meaning = "prior 1-sigma of k = (T/m) / (T_nom/m_nom)",
               .field = field(&EstimatorSettings::thrust_scale_sigma)});
  t.push_back({.section = es, .name = "force_sigma_n", .type = K::kNumber, .unit = "N",
               .value = e.force_sigma, .bound = open_closed(0.0, 1e4),
               .meaning = "prior 1-sigma of each force component",
               .field = field(&EstimatorSettings::force_sigma)});
  t.push_back({.section = es, .name = "thrust_scale_walk", .type = K::kNumber, .unit = "1/sqrt(s)",
               .value = e.thrust_scale_walk, .bound = open_closed(0.0, 1.0),
               .meaning = "random walk of k",
               .field = field(&EstimatorSettings::thrust_scale_walk)});
  t.push_back({.section = es, .name = "force_walk_n", .type = K::kNumber, .unit = "N/sqrt(s)",
               .value = e.force_walk, .bound = open_closed(0.0, 1e4),
               .meaning = "random walk of the force",
               .field = field(&EstimatorSettings::force_walk)});
  t.push_back({.section = es, .name = "velocity_noise_m_s", .type = K::kNumber, .unit = "m/s",
               .value = e.velocity_noise, .bound = open_closed(0.0, 10.0),
               .meaning = "1-sigma of a velocity measurement",
               .field = field(&EstimatorSettings::velocity_noise)});
  t.push_back({.section = es, .name = "velocity_walk_m_s", .type = K::kNumber, .unit = "m/s/sqrt(s)",
               .value = e.velocity_walk, .bound = open_closed(0.0, 10.0),
               .meaning = "unmodelled velocity change",
               .field = field(&EstimatorSettings::velocity_walk)});
  t.push_back({.section = es, .name = "burn_time_stretch_sigma", .type = K::kNumber,
               .value = e.burn_time_stretch_sigma, .bound = open_closed(0.0, 0.1),
               .meaning = "solid motor: prior 1-sigma of the burn-time stretch s (as the dispersion's)",
               .field = field(&EstimatorSettings::burn_time_stretch_sigma)});
  const IgnitionSettings& i = g.ignition;
  const std::string is = s + ".ignition";
  t.push_back({.section = s, .name = "ignition", .type = K::kSection,
               .meaning = "solid motor: the fit of when the motor lit and its thrust scale, from the "
                          "measured vz departing from the coast (the re-plans start at the fit)",
                          .field = section(&GuidanceSettings::ignition)});
  t.push_back({.section = is, .name = "search_span_s", .type = K::kNumber, .unit = "s",
               .value = i.search_span, .bound = open_closed(0.0, 10.0),
               .meaning = "the ignition is searched within this of the commanded one",
               .field = field(&IgnitionSettings::search_span)});
  t.push_back({.section = is, .name = "baseline_s", .type = K::kNumber, .unit = "s",
               .value = i.baseline, .bound = closed(0.0, 10.0),
               .meaning = "coast before the search window in the fit",
               .field = field(&IgnitionSettings::baseline)});
  t.push_back({.section = is, .name = "detection_speed_m_s", .type = K::kNumber, .unit = "m/s",
               .value = i.detection_speed, .bound = open_closed(0.0, 100.0),
               .meaning = "a measured vz this far from the coast means lit (above the sensor noise)",
               .field = field(&IgnitionSettings::detection_speed)});
  t.push_back({.section = is, .name = "fit_delay_s", .type = K::kNumber, .unit = "s",
               .value = i.fit_delay, .bound = closed(0.0, 10.0),
               .meaning = "burn measured after the detection before the fit (and the first re-plan)",
               .field = field(&IgnitionSettings::fit_delay)});
}

void add_guidance(std::vector<ScenarioKey>& t) {
  const GuidanceSettings g;
  const std::string s = "guidance";
  t.push_back({.name = "guidance", .type = K::kSection,
               .constraint = "needs a planner section; with a motor section the re-plans start after ignition",
               .meaning = "in-flight re-planning on a shrinking horizon, with an estimate of thrust and force",
               .field = section(&Scenario::guidance)});
  t.push_back({.section = s, .name = "rate_hz", .type = K::kNumber, .unit = "Hz", .value = g.rate_hz,
               .bound = open_closed(0.0, 100.0), .meaning = "re-plans per second",
               .field = field(&GuidanceSettings::rate_hz)});
  t.push_back({.section = s, .name = "start_s", .type = K::kNumber, .unit = "s", .value = g.start_time,
               .bound = closed(0.0, 1e3),
               .meaning = "flight time of the first re-plan (with a motor: the ignition fit's instead)",
               .field = field(&GuidanceSettings::start_time)});
  t.push_back({.section = s, .name = "latency_s", .type = K::kNumber, .unit = "s", .value = g.latency,
               .bound = closed(0.0, 10.0),
               .meaning = "a re-plan measured at t becomes the reference at t + latency (fixed, not the solve time)",
               .field = field(&GuidanceSettings::latency)});
  t.push_back({.section = s, .name = "segments", .type = K::kInteger,
               .value = static_cast<double>(g.segments), .bound = closed(2, 1000),
               .meaning = "N, collocation segments of each re-plan",
               .field = field(&GuidanceSettings::segments)});
  t.push_back({.section = s, .name = "max_iterations", .type = K::kInteger,
               .value = static_cast<double>(g.max_iterations), .bound = closed(1, 10000),
               .meaning = "Ipopt iteration limit of a re-plan (a re-plan not solved keeps the previous reference)",
               .field = field(&GuidanceSettings::max_iterations)});
  t.push_back({.section = s, .name = "tolerance", .type = K::kNumber, .value = g.tolerance,
               .bound = open_closed(0.0, 1e-2), .meaning = "Ipopt tol of a re-plan",
               .field = field(&GuidanceSettings::tolerance)});
  t.push_back({.section = s, .name = "min_altitude_m", .type = K::kNumber, .unit = "m",
               .value = g.min_altitude, .bound = closed(0.0, 1e4),
               .meaning = "no re-plan below this measured altitude",
               .field = field(&GuidanceSettings::min_altitude)});
  t.push_back({.section = s, .name = "min_time_to_go_s", .type = K::kNumber, .unit = "s",
               .value = g.min_time_to_go, .bound = closed(0.0, 1e3),
               .meaning = "no re-plan closer than this to the planned touchdown",
               .field = field(&GuidanceSettings::min_time_to_go)});
  t.push_back({.section = s, .name = "touchdown_slack_s", .type = K::kNumber, .unit = "s",
               .value = g.touchdown_slack, .bound = closed(0.0, 1e3),
               .meaning = "a re-plan's touchdown lies within this of the pre-flight plan's",
               .field = field(&GuidanceSettings::touchdown_slack)});
  t.push_back({.section = s, .name = "estimate", .type = K::kBoolean, .value = g.estimate,
               .meaning = "re-plan with the estimated thrust scale and force (false: the nominal model)",
               .field = field(&GuidanceSettings::estimate)});
  t.push_back({.section = s, .name = "design_thrust_scale", .type = K::kNumber,
               .value = g.design_thrust_scale, .bound = closed(0.8, 1.2),
               .meaning = "motor: the pre-flight plan (the commanded ignition) is solved for T(t) "
                          "scaled by this; the law and the re-plans keep the nominal motor",
                          .field = field(&GuidanceSettings::design_thrust_scale)});
  add_guidance_estimators(t, g, s);
}

}  // namespace

void add_campaigns(std::vector<ScenarioKey>& t) {
  add_dispersions(t);
  add_window(t);
  add_guidance(t);
}

}  // namespace unthrottled::key_rows
