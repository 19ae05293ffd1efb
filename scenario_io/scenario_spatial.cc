#include "unthrottled/scenario/scenario_spatial.h"

#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/spatial_dynamics.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

// Three keys of `reader` as a vector (read one by one: a failing key must not leave an Eigen
// comma initializer half filled, which asserts).
Eigen::Vector3d read_keys(YamlReader& reader, const char* a, const char* b, const char* c, double scale = 1.0) {
  Eigen::Vector3d v;
  v[0] = reader.number(a) * scale;
  v[1] = reader.number(b) * scale;
  v[2] = reader.number(c) * scale;
  return v;
}

spatial::State read_spatial_state(YamlReader reader) {
  spatial::State x = spatial::upright_at_rest(read_keys(reader, "px", "py", "pz"));
  namespace st = spatial::state;
  x.segment<3>(st::kVx) = read_keys(reader, "vx", "vy", "vz");
  const Eigen::Vector2d tilt(reader.number("tilt_x_deg") * kDeg, reader.number("tilt_y_deg") * kDeg);
  if (!(tilt.norm() < 0.5 * 3.141592653589793))
    reader.fail("tilt_x_deg", "the tilt |(tilt_x, tilt_y)| must be below 90 deg");
  x.segment<4>(st::kQw) = spatial::attitude_quaternion(tilt, reader.number("roll_deg") * kDeg);
  x.segment<3>(st::kWx) = read_keys(reader, "wx_deg_s", "wy_deg_s", "wz_deg_s", kDeg);
  reader.finish();
  return x;
}

Eigen::Vector3d read_vector3(YamlReader& reader, const std::string& key, double scale = 1.0) {
  const auto v = reader.numbers(key);
  return Eigen::Vector3d(v[0], v[1], v[2]) * scale;
}

}  // namespace

SpatialSettings read_spatial_settings(YamlReader reader, const Vehicle& planar) {
  SpatialSettings s;
  s.vehicle = spatial::axisymmetric(planar, reader.number("roll_inertia"));
  if (reader.has("lateral_inertia")) {
    const auto j = reader.numbers("lateral_inertia");
    s.vehicle.inertia.head<2>() << j[0], j[1];
  }
  s.vehicle.gimbal_limit = reader.text("gimbal_limit") == "per_axis" ? spatial::GimbalLimit::kPerAxis
                                                                      : spatial::GimbalLimit::kCone;
  if (!spatial::parse_oscillation(reader.text("oscillation"), &s.oscillation))
    throw std::logic_error(reader.path("oscillation") + ": unhandled word");
  if (reader.has("roll_torque_max_n_m") && !reader.is_none("roll_torque_max_n_m")) {
    s.vehicle.roll_actuator = true;
    s.vehicle.roll_torque_max = reader.number("roll_torque_max_n_m");
  }
  s.vehicle.force = read_vector3(reader, "wind_force_n");
  const auto m = reader.numbers("misalignment_deg");
  s.vehicle.misalignment = Eigen::Vector2d(m[0], m[1]) * kDeg;
  s.vehicle.roll_torque = reader.number("roll_torque_n_m");
  const auto q = reader.numbers("Q");
  for (int i = 0; i < spatial::kErrorDim; ++i) s.q_diag[i] = q[i];
  const auto r = reader.numbers("R");
  for (int i = 0; i < spatial::kInputDim; ++i) s.r_diag[i] = r[i];
  s.initial_state = read_spatial_state(reader.section("initial_state"));
  YamlReader sp = reader.section("setpoint");
  s.setpoint_position = read_keys(sp, "px", "py", "pz");
  s.setpoint_velocity = read_keys(sp, "vx", "vy", "vz");
  s.setpoint_roll = sp.number("roll_deg") * kDeg;
  sp.finish();
  reader.finish();
  return s;
}

}  // namespace unthrottled
