// compare_trajectories on the plan and flight whose answers are known in closed form
// (compare_test_support.h): constant and sinusoidal deviations, samples outside the
// planned span, a touchdown at a known place, speed and time, and bad flights.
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
using testing::csv_table;

using namespace testing::known;

// The comparison of two tables as compare reads them from files.
Comparison compare_tables(const CsvTable& planned, const CsvTable& flown) {
  return compare_trajectories(trajectory_samples(planned), trajectory_samples(flown));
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

}  // namespace
}  // namespace unthrottled
