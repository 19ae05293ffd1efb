// Tables for the compare tests, made in memory as read_csv would read them from a file.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/sim/state.h"

namespace unthrottled::testing {

/// `rows` (each as long as `names`) of a file called `file`, its data from line 2.
inline CsvTable csv_table(const std::string& file, const std::vector<std::string>& names,
                          const std::vector<std::vector<double>>& rows) {
  CsvTable t;
  t.file = file;
  t.names = names;
  t.columns.assign(names.size(), {});
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < names.size(); ++c) t.columns[c].push_back(rows[r][c]);
    t.lines.push_back(static_cast<int>(r) + 2);
  }
  return t;
}

/// A plan and a flight whose comparison is known in closed form: a linear plan (which linear
/// interpolation reproduces exactly at any time) flown with a constant offset in px, a
/// sinusoidal deviation in pz (its RMS over whole periods of uniform samples is a /
/// sqrt(2), its largest value a), samples outside the planned span, and a touchdown at a
/// known place, speed and time.
namespace known {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kToDeg = 180.0 / kPi;

inline const std::vector<std::string> kPlannedNames = {"t", "px", "pz", "vx", "vz", "theta", "q"};
inline const std::vector<std::string> kFlownNames = {"t", "px", "pz", "vx", "vz", "theta", "q", "delta"};

// The plan: t in [0, 1] every 0.01 s, each state linear in t.
inline State planned_state(double t) {
  return (State() << -2.0 + 2.0 * t, 1.0 - t, 2.0, -1.0, 0.02 * t, -0.01).finished();
}

inline CsvTable linear_plan() {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k;
    const State x = planned_state(t);
    rows.push_back({t, x[0], x[1], x[2], x[3], x[4], x[5]});
  }
  return csv_table("planned.csv", kPlannedNames, rows);
}

// Known deviations of the flight from the plan.
inline constexpr double kPxOffset = 0.3;   // m, constant
inline constexpr double kPzAmplitude = 0.4;  // m, of a sine over one period
inline constexpr int kSamples = 40;        // flown samples inside the plan, a multiple of 4
inline constexpr double kTouchdownT = 1.05, kTouchdownPx = 0.25, kTouchdownVz = -0.4;

// The flight: kSamples samples at t_k = (k + 0.5) / kSamples (between the plan's samples, so
// the plan is interpolated), px off by kPxOffset, pz off by a sin(2 pi k / kSamples), the
// other states as planned; then a touchdown after the plan's end, far from it (ignored by the
// RMS and maxima, used by the touchdown figures). theta and delta peak at known values.
inline CsvTable known_flight() {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < kSamples; ++k) {
    const double t = (k + 0.5) / kSamples;
    State x = planned_state(t);
    x[state::kPx] += kPxOffset;
    x[state::kPz] += kPzAmplitude * std::sin(2.0 * kPi * k / kSamples);
    const double delta = k == 7 ? -0.2 : 0.01;
    rows.push_back({t, x[0], x[1], x[2], x[3], x[4], x[5], delta});
  }
  rows.push_back({kTouchdownT, kTouchdownPx, 0.0, 5.0, kTouchdownVz, -0.1, 3.0, 0.0});
  return csv_table("flown.csv", kFlownNames, rows);
}

}  // namespace known
}  // namespace unthrottled::testing
