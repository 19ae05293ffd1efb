// Gain schedules of the tracking laws, for any lander model: gains at knot times (one knot:
// constant gains), linear between knots and held outside them, with the Riccati solution
// they came from.
#pragma once

#include <vector>

#include "unthrottled/controller/interpolation.h"

namespace unthrottled {

template <class GainT, class RiccatiT>
struct GainScheduleOf {
  using Gain = GainT;
  using Riccati = RiccatiT;
  std::vector<double> t;     ///< knot times, s (one knot: constant gains)
  std::vector<Gain> K;       ///< gains at the knots
  std::vector<Riccati> P;    ///< Riccati solution at the knots (empty for constant gains)
};

/// A schedule that is K at all times.
template <class Schedule>
Schedule constant_schedule(const typename Schedule::Gain& K) {
  Schedule s;
  s.t = {0.0};
  s.K = {K};
  return s;
}

/// Gains at `time`: linear between knots, held outside them.
template <class Gain, class Riccati>
Gain gains_at(const GainScheduleOf<Gain, Riccati>& schedule, double time) {
  if (schedule.t.size() == 1 || time <= schedule.t.front()) return schedule.K.front();
  if (time >= schedule.t.back()) return schedule.K.back();
  const std::size_t k = segment_index(schedule.t, time);
  const double s = (time - schedule.t[k]) / (schedule.t[k + 1] - schedule.t[k]);
  return (1 - s) * schedule.K[k] + s * schedule.K[k + 1];
}

}  // namespace unthrottled
