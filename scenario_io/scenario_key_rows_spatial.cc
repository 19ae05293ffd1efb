#include "unthrottled/scenario/scenario_key_rows_detail.h"

#include <functional>
#include <limits>

#include "unthrottled/scenario/scenario_spatial.h"

// Each row names only the fields it sets (designated initializers); the others keep the
// defaults of ScenarioKey, which is what -Wmissing-field-initializers would flag.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace unthrottled::key_rows {
namespace {

using K = KeyType;
using S = SpatialSettings;
namespace st = spatial::state;

const WordMap<spatial::GimbalLimit> kGimbalLimits = {{"cone", spatial::GimbalLimit::kCone},
                                                     {"per_axis", spatial::GimbalLimit::kPerAxis}};
const WordMap<spatial::Oscillation> kOscillations = {{"inner_axis", spatial::Oscillation::kInnerAxis},
                                                     {"outer_axis", spatial::Oscillation::kOuterAxis},
                                                     {"conical", spatial::Oscillation::kConical}};

void set_lateral_inertia(S& s, const std::vector<double>& j) { s.vehicle.inertia.head<2>() << j[0], j[1]; }
// A roll torque limit (none: +infinity) makes the roll actuator; none leaves the roll free.
void set_roll_torque_max(S& s, const double& limit) {
  if (limit == std::numeric_limits<double>::infinity()) return;
  s.vehicle.roll_actuator = true;
  s.vehicle.roll_torque_max = limit;
}

// px .. vz of a spatial state mapping, stored by `position(i)` and `velocity(i)`.
void add_spatial_state(std::vector<ScenarioKey>& t, const std::string& section,
                       const std::function<KeyField(int)>& position, const std::function<KeyField(int)>& velocity) {
  const char* positions[] = {"px", "py", "pz"};
  const char* position_meanings[] = {"position, x (z up)", "position, y (z up)", "position, z (z up)"};
  const char* velocities[] = {"vx", "vy", "vz"};
  const char* velocity_meanings[] = {"velocity, x", "velocity, y", "velocity, z"};
  for (int i = 0; i < 3; ++i)
    t.push_back({.section = section, .name = positions[i], .type = K::kNumber, .unit = "m",
                 .required = true, .meaning = position_meanings[i], .field = position(i)});
  for (int i = 0; i < 3; ++i)
    t.push_back({.section = section, .name = velocities[i], .type = K::kNumber, .unit = "m/s",
                 .value = 0.0, .meaning = velocity_meanings[i], .field = velocity(i)});
}

}  // namespace

void add_spatial(std::vector<ScenarioKey>& t) {
  const S s;
  const std::string sec = "spatial";
  // No field: read by read_spatial_settings (scenario_spatial.cc), from the planar vehicle.
  t.push_back({.name = sec, .type = K::kSection,
               .meaning = "a spatial (6-DoF) lander: the vehicle section's body made 3-D, flown "
                          "with the two-axis gimbal (docs/model.md); replaces initial_state and setpoint"});
  t.push_back({.section = sec, .name = "roll_inertia", .type = K::kNumber, .unit = "kg m^2",
               .required = true, .bound = above(0.0), .meaning = "Jz, about the roll (long) axis (loaded, with a motor)",
               .field = element(at(&S::vehicle, &spatial::Vehicle::inertia), 2)});
  t.push_back({.section = sec, .name = "lateral_inertia", .type = K::kNumbers, .unit = "kg m^2",
               .default_note = "vehicle.inertia for both", .bound = above(0.0), .count = 2,
               .meaning = "Jx, Jy about the body's lateral axes (loaded, with a motor)",
               .field = setter(&set_lateral_inertia)});
  t.push_back({.section = sec, .name = "gimbal_limit", .type = K::kWord, .value = std::string("cone"),
               .meaning = "cone: |delta|_2 <= delta_max; per_axis: each angle within +/- delta_max",
               .field = choice(at(&S::vehicle, &spatial::Vehicle::gimbal_limit), kGimbalLimits)});
  t.push_back({.section = sec, .name = "oscillation", .type = K::kWord, .value = std::string("inner_axis"),
               .meaning = "inner_axis (the planar law's), outer_axis, or conical (factor cos A)",
               .field = choice(&S::oscillation, kOscillations)});
  t.push_back({.section = sec, .name = "roll_torque_max_n_m", .type = K::kNumber, .unit = "N m",
               .default_note = "none", .bound = above(0.0), .none_means = "roll free: no roll actuator",
               .meaning = "a roll actuator (reaction wheel, vanes) and its torque limit",
               .field = setter(&set_roll_torque_max)});
  t.push_back({.section = sec, .name = "wind_force_n", .type = K::kNumbers, .unit = "N",
               .value = std::vector<double>{0.0, 0.0, 0.0}, .count = 3,
               .meaning = "a steady external force, inertial x, y, z",
               .field = field(at(&S::vehicle, &spatial::Vehicle::force))});
  t.push_back({.section = sec, .name = "misalignment_deg", .type = K::kNumbers, .unit = "deg",
               .value = std::vector<double>{0.0, 0.0}, .bound = closed(-10.0, 10.0), .count = 2,
               .meaning = "thrust misalignment added to the outer and inner gimbal angles",
               .field = field(at(&S::vehicle, &spatial::Vehicle::misalignment), kDeg)});
  t.push_back({.section = sec, .name = "roll_torque_n_m", .type = K::kNumber, .unit = "N m",
               .value = 0.0, .meaning = "a roll-torque disturbance about the body's z axis",
               .field = field(at(&S::vehicle, &spatial::Vehicle::roll_torque))});
  t.push_back({.section = sec, .name = "Q", .type = K::kNumbers,
               .value = std::vector<double>(s.q_diag.begin(), s.q_diag.end()), .bound = at_least(0.0),
               .count = spatial::kErrorDim,
               .meaning = "LQR weights on px, py, pz, vx, vy, vz, tilt_x, tilt_y, roll, tilt rates x, y, roll rate (SI, rad)",
               .field = field(&S::q_diag)});
  t.push_back({.section = sec, .name = "R", .type = K::kNumbers,
               .value = std::vector<double>(s.r_diag.begin(), s.r_diag.end()), .bound = above(0.0),
               .count = spatial::kInputDim,
               .meaning = "LQR weights on delta_bar_1, delta_bar_2 (rad), dT (N), roll torque (N m)",
               .field = field(&S::r_diag)});
  t.push_back({.section = sec, .name = "initial_state", .type = K::kSection, .required = true,
               .meaning = "the state at t = 0",
               .field = section(&S::initial_state)});
  const std::string init = sec + ".initial_state";
  add_spatial_state(t, init, [](int i) { return element<spatial::State>(st::kPx + i); },
                    [](int i) { return element<spatial::State>(st::kVx + i); });
  const char* angles[] = {"tilt_x_deg", "tilt_y_deg", "roll_deg"};
  const char* angle_meanings[] = {"tilt vector, x (the body leans toward -y)",
                                  "tilt vector, y (the body leans toward +x; the planar theta is -tilt_y)",
                                  "roll about the body's long axis"};
  // Together the attitude quaternion: read in context (read_spatial_settings).
  for (int i = 0; i < 3; ++i)
    t.push_back({.section = init, .name = angles[i], .type = K::kNumber, .unit = "deg", .value = 0.0,
                 .constraint = i < 2 ? "tilt below 90 deg" : "", .meaning = angle_meanings[i]});
  const char* rates[] = {"wx_deg_s", "wy_deg_s", "wz_deg_s"};
  for (int i = 0; i < 3; ++i)
    t.push_back({.section = init, .name = rates[i], .type = K::kNumber, .unit = "deg/s", .value = 0.0,
                 .meaning = std::string("body rate about ") + "xyz"[i],
                 .field = element<spatial::State>(st::kWx + i, kDeg)});
  t.push_back({.section = sec, .name = "setpoint", .type = K::kSection, .required = true,
               .meaning = "the regulation setpoint (upright); its vz is the landing speed",
               .field = same_section<S>()});
  add_spatial_state(t, sec + ".setpoint", [](int i) { return element(at(&S::setpoint_position), i); },
                    [](int i) { return element(at(&S::setpoint_velocity), i); });
  t.push_back({.section = sec + ".setpoint", .name = "roll_deg", .type = K::kNumber, .unit = "deg",
               .value = 0.0, .meaning = "roll to hold (with a roll actuator)",
               .field = field(&S::setpoint_roll, kDeg)});
  t.push_back({.section = sec, .name = "dispersions", .type = K::kSection,
               .meaning = "`montecarlo`'s roll spreads; the dispersions section's apply to every axis alike",
               .field = section(&S::spreads)});
  const std::string disp = sec + ".dispersions";
  t.push_back({.section = disp, .name = "roll_deg", .type = K::kNumber, .unit = "deg", .value = 0.0,
               .bound = at_least(0.0), .meaning = "1-sigma of the initial roll",
               .field = field(&SpatialSpreads::roll, kDeg)});
  t.push_back({.section = disp, .name = "roll_rate_deg_s", .type = K::kNumber, .unit = "deg/s",
               .value = 0.0, .bound = at_least(0.0), .meaning = "1-sigma of the initial roll rate",
               .field = field(&SpatialSpreads::roll_rate, kDeg)});
  t.push_back({.section = disp, .name = "roll_torque_n_m", .type = K::kNumber, .unit = "N m",
               .value = 0.0, .bound = at_least(0.0),
               .meaning = "1-sigma of a constant roll-torque disturbance",
               .field = field(&SpatialSpreads::roll_torque)});
}

}  // namespace unthrottled::key_rows
