#include "unthrottled/guidance/planned_reference.h"

#include <algorithm>
#include <cmath>

namespace unthrottled {

std::vector<ReferenceSample> reference_samples(const PlannedTrajectory& p,
                                               int samples_per_segment, const Vehicle& vehicle,
                                               const Motor* motor, double start_time) {
  const int rows = p.segments * samples_per_segment;
  auto sample = [&](double t) {
    const double thrust = motor ? motor->vehicle_at(vehicle, start_time + t).thrust : vehicle.thrust;
    return ReferenceSample{t, p.state_at(t), p.input_at(t, thrust)};
  };
  std::vector<ReferenceSample> out;
  if (p.ignition_time > 0.0) {
    const int coast_rows =
        static_cast<int>(std::ceil(p.ignition_time / (p.powered_duration() / rows)));
    for (int i = 0; i < coast_rows; ++i) out.push_back(sample(p.ignition_time * i / coast_rows));
  }
  for (int i = 0; i <= rows; ++i) {
    out.push_back(sample(p.ignition_time == 0.0 ? p.tf * i / rows
                                                : p.ignition_time + p.powered_duration() * i / rows));
  }
  return out;
}

ReferenceTrajectory planned_reference(const PlannedTrajectory& plan, int samples_per_segment,
                                      const Vehicle& vehicle, std::shared_ptr<const Motor> motor,
                                      double start_time) {
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;
  for (const ReferenceSample& s :
       reference_samples(plan, samples_per_segment, vehicle, motor.get(), start_time)) {
    t.push_back(start_time + s.t);
    x.push_back(s.x);
    u.push_back(s.u);
  }
  return make_reference_trajectory(std::move(t), std::move(x), std::move(u), vehicle,
                                   std::move(motor));
}

}  // namespace unthrottled
