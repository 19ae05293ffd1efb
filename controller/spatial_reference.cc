#include "unthrottled/controller/spatial_reference.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {

ReferenceTrajectory make_reference_trajectory(std::vector<double> t, std::vector<State> x,
                                              std::vector<Input> u, const Vehicle& vehicle,
                                              std::shared_ptr<const Motor> motor) {
  check_reference_samples(t, x.size(), u.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::abs(x[k].segment<4>(state::kQw).norm() - 1.0) > 1e-6)
      throw std::invalid_argument("reference: the quaternion of sample " + std::to_string(k) +
                                  " is not of unit norm (within 1e-6)");
  ReferenceTrajectory r;
  r.t = std::move(t);
  r.x = std::move(x);
  r.u = std::move(u);
  r.vehicle = vehicle;
  r.motor = std::move(motor);
  r.xdot.reserve(r.t.size());
  for (std::size_t k = 0; k < r.t.size(); ++k)
    r.xdot.push_back(averaged_dynamics<double>(r.x[k], r.u[k], r.vehicle_at(r.t[k])));
  return r;
}

ReferencePoint reference_point_at(const ReferenceTrajectory& ref, double time) {
  if (time <= ref.t.front()) return {ref.x.front(), ref.u.front()};
  if (time >= ref.t.back()) return {ref.x.back(), ref.u.back()};
  const SegmentPosition p = segment_position(ref.t, time);
  ReferencePoint out{cubic_hermite(ref.x, ref.xdot, p), linear_between(ref.u, p)};
  out.x.segment<4>(state::kQw).normalize();
  return out;
}

Reference law_reference(const State& x, const Input& u) {
  Eigen::Vector2d roll_cos_sin;
  Reference r;
  r.r = reduced_coordinates(x, &roll_cos_sin);
  r.u = u;
  // The inverse of the law's turn into body axes, d_b = R(-psi) d_s: d_s = R(psi) d_b.
  const double c = roll_cos_sin[0], s = roll_cos_sin[1];
  r.u[input::kDeltaBar1] = c * u[input::kDeltaBar1] - s * u[input::kDeltaBar2];
  r.u[input::kDeltaBar2] = s * u[input::kDeltaBar1] + c * u[input::kDeltaBar2];
  return r;
}

Reference reference_at(const ReferenceTrajectory& ref, double time) {
  if (time >= ref.t.back()) return Reference{reduced_coordinates(ref.x.back()), hover_input(ref.vehicle_at(time))};
  const ReferencePoint p = reference_point_at(ref, time);
  return law_reference(p.x, p.u);
}

Reference sample_reference(const ReferenceTrajectory& ref, std::size_t k) {
  return law_reference(ref.x[k], ref.u[k]);
}

}  // namespace unthrottled::spatial
