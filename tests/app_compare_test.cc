// compare_trajectories on trajectories whose answers are known in closed form: a linear plan
// (which linear interpolation reproduces exactly at any time) flown with a constant offset
// in px, a sinusoidal deviation in pz (its RMS over whole periods of uniform samples is
// a / sqrt(2), its largest value a), samples outside the planned span, and a touchdown at
// a known place, speed and time; then the same files through `unthrottled compare --json`.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/mission/compare.h"
#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/scenario/input_error.h"
#include "compare_test_support.h"
#include "test_support.h"

namespace unthrottled {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kToDeg = 180.0 / kPi;

using testing::csv_table;

const std::vector<std::string> kPlannedNames = {"t", "px", "pz", "vx", "vz", "theta", "q"};
const std::vector<std::string> kFlownNames = {"t", "px", "pz", "vx", "vz", "theta", "q", "delta"};

// The plan: t in [0, 1] every 0.01 s, each state linear in t.
State planned_state(double t) {
  return (State() << -2.0 + 2.0 * t, 1.0 - t, 2.0, -1.0, 0.02 * t, -0.01).finished();
}

// The comparison of two tables as compare reads them from files.
Comparison compare_tables(const CsvTable& planned, const CsvTable& flown) {
  return compare_trajectories(trajectory_samples(planned), trajectory_samples(flown));
}

CsvTable linear_plan() {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k;
    const State x = planned_state(t);
    rows.push_back({t, x[0], x[1], x[2], x[3], x[4], x[5]});
  }
  return csv_table("planned.csv", kPlannedNames, rows);
}

// Known deviations of the flight from the plan.
constexpr double kPxOffset = 0.3;   // m, constant
constexpr double kPzAmplitude = 0.4;  // m, of a sine over one period
constexpr int kSamples = 40;        // flown samples inside the plan, a multiple of 4
constexpr double kTouchdownT = 1.05, kTouchdownPx = 0.25, kTouchdownVz = -0.4;

// The flight: kSamples samples at t_k = (k + 0.5) / kSamples (between the plan's samples, so
// the plan is interpolated), px off by kPxOffset, pz off by a sin(2 pi k / kSamples), the
// other states as planned; then a touchdown after the plan's end, far from it (ignored by the
// RMS and maxima, used by the touchdown figures). theta and delta peak at known values.
CsvTable known_flight() {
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

TEST(CompareTrajectories, IdenticalTrajectoriesGiveZeros) {
  const CsvTable plan = linear_plan();
  const Comparison c = compare_tables(plan, plan);
  for (int k = 0; k < kStateDim; ++k) {
    EXPECT_EQ(c.rms[k], 0.0) << kStateNames[k];
    EXPECT_EQ(c.max_abs[k], 0.0) << kStateNames[k];
  }
  EXPECT_EQ(c.max_position_deviation_m, 0.0);
  EXPECT_EQ(c.touchdown_position_error_m, 0.0);
  EXPECT_EQ(c.touchdown_time_error_s, 0.0);
  EXPECT_DOUBLE_EQ(c.common_span_s, 1.0);
  EXPECT_TRUE(c.flown_touched_down);  // the plan ends at pz = 1 - 1 = 0
  EXPECT_EQ(c.max_abs_delta_deg, 0.0);  // no delta column
}

// Interpolation of a linear plan is exact up to rounding (~1e-16 on O(1) values), and the
// discrete sums are exact identities: sum_k sin^2(2 pi k / N) = N / 2 for N > 2. What is
// left is rounding of 41 squares and a square root: 1e-14 absolute.
TEST(CompareTrajectories, KnownOffsetsGiveTheirRmsAndMaxima) {
  const Comparison c = compare_tables(linear_plan(), known_flight());
  constexpr double kTol = 1e-14;
  EXPECT_NEAR(c.rms[state::kPx], kPxOffset, kTol);
  EXPECT_NEAR(c.max_abs[state::kPx], kPxOffset, kTol);
  EXPECT_NEAR(c.rms[state::kPz], kPzAmplitude / std::sqrt(2.0), kTol);
  EXPECT_NEAR(c.max_abs[state::kPz], kPzAmplitude, kTol);  // at k = N/4
  for (int k : {state::kVx, state::kVz, state::kTheta, state::kQ}) {
    EXPECT_NEAR(c.rms[k], 0.0, kTol) << kStateNames[k];
    EXPECT_NEAR(c.max_abs[k], 0.0, kTol) << kStateNames[k];
  }
  // The x-z distance peaks where the pz deviation does.
  EXPECT_NEAR(c.max_position_deviation_m, std::hypot(kPxOffset, kPzAmplitude), kTol);
  // The touchdown sample (after the plan's end) is the flown end.
  EXPECT_TRUE(c.flown_touched_down);
  EXPECT_DOUBLE_EQ(c.planned_touchdown_t, 1.0);
  EXPECT_DOUBLE_EQ(c.flown_end_t, kTouchdownT);
  EXPECT_NEAR(c.touchdown_time_error_s, kTouchdownT - 1.0, kTol);
  EXPECT_NEAR(c.touchdown_position_error_m, kTouchdownPx, kTol);  // the plan ends at px = 0
  EXPECT_EQ(c.touchdown_vz_mps, kTouchdownVz);
  EXPECT_NEAR(c.touchdown_speed_mps, std::sqrt(5.0 * 5.0 + 0.4 * 0.4), kTol);  // vx 5, vz -0.4
  EXPECT_EQ(c.planned_touchdown_vz_mps, planned_state(1.0)[state::kVz]);
  // Over every flown sample, the touchdown one included: |theta| 0.1 rad, |delta| 0.2 rad.
  EXPECT_NEAR(c.max_abs_theta_deg, 0.1 * kToDeg, kTol);
  EXPECT_NEAR(c.max_abs_delta_deg, 0.2 * kToDeg, kTol);
  // The compared span is [0, 1] ∩ [0.5/N, 1.05].
  EXPECT_NEAR(c.common_span_s, 1.0 - 0.5 / kSamples, kTol);
}

TEST(CompareTrajectories, AFlightStoppedAboveTheGroundIsNotATouchdown) {
  CsvTable flown = known_flight();
  flown.columns[2].back() = 0.05;  // pz at the end
  EXPECT_FALSE(compare_tables(linear_plan(), flown).flown_touched_down);
}

TEST(CompareTrajectories, BadFlightsAreErrorsNamingTheFile) {
  CsvTable flown = known_flight();
  std::swap(flown.columns[0][3], flown.columns[0][4]);  // time goes back at row 4 (line 6)
  try {
    compare_tables(linear_plan(), flown);
    ADD_FAILURE() << "a decreasing time was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flown.csv:6: time is not increasing"), std::string::npos)
        << e.what();
  }
  const CsvTable late = csv_table("late.csv", kFlownNames,
                              {{2.0, 0, 0, 0, 0, 0, 0, 0}, {3.0, 0, 0, 0, 0, 0, 0, 0}});
  EXPECT_THROW(compare_tables(linear_plan(), late), InputError);
  CsvTable no_theta = known_flight();
  no_theta.names[5] = "pitch";
  EXPECT_THROW(compare_tables(linear_plan(), no_theta), InputError);
}

void write_csv(const std::string& path, const CsvTable& t) {
  std::ofstream out(path);
  out.precision(17);
  for (std::size_t c = 0; c < t.names.size(); ++c) out << (c ? "," : "") << t.names[c];
  out << "\n";
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.names.size(); ++c) out << (c ? "," : "") << t.columns[c][r];
    out << "\n";
  }
}

// The program reads the files and prints the same known figures (17 digits written, so the
// values round-trip; the JSON keeps them to 1e-14).
TEST(CompareCommand, JsonGivesTheKnownFigures) {
  const testing::TempDir dir;
  const std::string planned = (dir / "planned.csv").string(), flown = (dir / "flown.csv").string();
  write_csv(planned, linear_plan());
  write_csv(flown, known_flight());
  const auto r = testing::run_unthrottled("compare '" + planned + "' '" + flown + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["rms"]["px"].get<double>(), kPxOffset, 1e-14);
  EXPECT_NEAR(j["rms"]["pz"].get<double>(), kPzAmplitude / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(j["max_abs"]["pz"].get<double>(), kPzAmplitude, 1e-14);
  EXPECT_NEAR(j["rms"]["vx"].get<double>(), 0.0, 1e-14);
  EXPECT_NEAR(j["max_position_deviation_m"].get<double>(), std::hypot(kPxOffset, kPzAmplitude), 1e-14);
  EXPECT_NEAR(j["touchdown_position_error_m"].get<double>(), kTouchdownPx, 1e-14);  // plan ends at px 0
  EXPECT_NEAR(j["touchdown_time_error_s"].get<double>(), 0.05, 1e-14);
  EXPECT_EQ(j["touchdown_vz_mps"].get<double>(), kTouchdownVz);
  EXPECT_TRUE(j["flown_touched_down"].get<bool>());
  EXPECT_NEAR(j["max_abs_delta_deg"].get<double>(), 0.2 * kToDeg, 1e-12);
}

}  // namespace
}  // namespace unthrottled
