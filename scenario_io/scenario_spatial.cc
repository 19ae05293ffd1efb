#include "unthrottled/scenario/scenario_spatial.h"

#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/spatial_dynamics.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

// The tilt vector and the roll together give the attitude quaternion of the initial state.
void read_attitude(YamlReader& reader, spatial::State* x) {
  const Eigen::Vector2d tilt(reader.number("tilt_x_deg") * kDeg, reader.number("tilt_y_deg") * kDeg);
  if (!(tilt.norm() < 0.5 * 3.141592653589793))
    reader.fail("tilt_x_deg", "the tilt |(tilt_x, tilt_y)| must be below 90 deg");
  x->segment<4>(spatial::state::kQw) = spatial::attitude_quaternion(tilt, reader.number("roll_deg") * kDeg);
}

}  // namespace

SpatialSettings read_spatial_settings(YamlReader& reader, const Vehicle& planar) {
  SpatialSettings s;
  s.vehicle = spatial::axisymmetric(planar, 0.0);  // Jz from roll_inertia, a required key
  read_keys(reader, s);
  read_attitude(reader.section("initial_state"), &s.initial_state);
  return s;
}

}  // namespace unthrottled
