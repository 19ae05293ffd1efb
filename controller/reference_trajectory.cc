#include "unthrottled/controller/reference_trajectory.h"

#include <algorithm>
#include <stdexcept>

#include "unthrottled/sim/dynamics.h"

namespace unthrottled {

ReferenceTrajectory make_reference_trajectory(std::vector<double> t, std::vector<State> x,
                                              std::vector<Input> u, const Vehicle& vehicle,
                                              std::shared_ptr<const Motor> motor) {
  check_reference_samples(t, x.size(), u.size());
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

std::size_t segment_index(const std::vector<double>& t, double time) {
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t k = it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
  return std::min(k, t.size() - 2);
}

SegmentPosition segment_position(const std::vector<double>& t, double time) {
  SegmentPosition p;
  p.k = segment_index(t, time);
  p.h = t[p.k + 1] - t[p.k];
  p.s = (time - t[p.k]) / p.h;
  return p;
}

void check_reference_samples(const std::vector<double>& t, std::size_t states, std::size_t inputs) {
  if (t.size() != states || t.size() != inputs)
    throw std::invalid_argument("reference: t, x and u have different lengths");
  if (t.size() < 2) throw std::invalid_argument("reference: needs at least 2 samples");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw std::invalid_argument("reference: time is not strictly increasing at sample " +
                                  std::to_string(k));
}

Reference reference_at(const ReferenceTrajectory& ref, double time) {
  if (time <= ref.t.front()) return Reference{ref.x.front(), ref.u.front()};
  if (time >= ref.t.back()) return hover_reference(ref.vehicle_at(time), ref.x.back());
  const SegmentPosition p = segment_position(ref.t, time);
  return Reference{cubic_hermite(ref.x, ref.xdot, p), linear_between(ref.u, p)};
}

}  // namespace unthrottled
