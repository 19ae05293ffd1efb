#include "unthrottled/sim/vehicle.h"
#include "unthrottled/sim/units.h"


namespace unthrottled {

Vehicle paper_vehicle() {
  Vehicle v;
  v.mass = 3.0;
  v.inertia = 0.12;
  v.lever_arm = 0.52;
  v.gravity = 9.81;
  v.thrust = 1.03 * v.mass * v.gravity;
  v.delta_max = 30.0 * kDeg;
  return v;
}

}  // namespace unthrottled
