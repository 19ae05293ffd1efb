// Spatial flight-log mappings (spatial_compare_log.h) on small tables: value = column *
// scale + offset exactly, each row's quaternion normalized, the quaternion mapped whole or
// not at all, and the comparison of a log that is the plan itself (every deviation 0).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "unthrottled/mission/spatial_compare_log.h"
#include "unthrottled/scenario/input_error.h"
#include "compare_test_support.h"

namespace unthrottled::spatial_compare_log_test {
namespace {
namespace st = spatial::state;

std::string error_of(const CsvTable& log, const std::string& columns) {
  try {
    spatial_flight_log(log, columns);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SpatialLogColumns, EachStateIsItsColumnTimesTheScalePlusTheOffsetAndTheQuaternionIsNormalized) {
  // Scales and offsets with few bits, so every product and sum is exact; the quaternion
  // (2, 0, 0, 0) and (0, 0, 0, 4) become unit ones.
  const CsvTable log = testing::csv_table("log.csv", {"ms", "east", "w", "a", "b", "c"},
                                          {{1000, 3, 2, 0, 0, 0}, {1250, 4, 0, 0, 0, 4}});
  const SpatialFlightLog f = spatial_flight_log(log, "t=ms*0.001,py=east*0.5-1.25,qw=w,qx=a,qy=b,qz=c");
  ASSERT_EQ(f.t.size(), 2u);
  EXPECT_EQ(f.t[1], 1.25);
  EXPECT_EQ(f.x[0][st::kPy], 3 * 0.5 - 1.25);
  EXPECT_EQ(f.x[0][st::kQw], 1.0);
  EXPECT_EQ(f.x[1][st::kQz], 1.0);
  EXPECT_TRUE(f.mapped[st::kPy] && f.mapped[st::kQw] && f.mapped[st::kQz]);
  EXPECT_FALSE(f.mapped[st::kPx] || f.mapped[st::kPz] || f.mapped[st::kWx]);
}

TEST(SpatialLogColumns, BadMappingsAreOneLineErrorsNamingTheLogAndWhat) {
  const CsvTable log = testing::csv_table("log.csv", {"ms", "w", "a"}, {{0, 1, 0}, {10, 0, 0}});
  EXPECT_NE(error_of(log, "t=ms,qw=w,qx=a").find("log.csv: --columns 't=ms,qw=w,qx=a': the attitude needs all "
                                                 "of qw, qx, qy, qz"),
            std::string::npos);
  EXPECT_NE(error_of(log, "t=ms,theta=a").find("'theta' is not a state name (one of t, px, py, pz"),
            std::string::npos);
  EXPECT_NE(error_of(log, "t=ms,qw=a,qx=a,qy=a,qz=a").find("log.csv:2: the quaternion (qw, qx, qy, qz) has norm 0"),
            std::string::npos);
}

// A log that is the plan, at the plan's own samples: every compared deviation is 0 and the
// touchdown is the plan's end.
TEST(SpatialLogComparison, ThePlanAsItsOwnLogDeviatesByNothing) {
  SpatialTrajectory plan;
  std::vector<std::vector<double>> rows;
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.1 * i, pz = 1.0 - t, half = 0.05 * t;  // a slow turn about x
    spatial::State x = spatial::State::Zero();
    x[st::kPx] = 0.3 * t;
    x[st::kPy] = -0.2 * t;
    x[st::kPz] = pz;
    x[st::kVx] = 0.3;
    x[st::kVy] = -0.2;
    x[st::kVz] = -1.0;
    x[st::kQw] = std::cos(half);
    x[st::kQx] = std::sin(half);
    plan.t.push_back(t);
    plan.x.push_back(x);
    rows.push_back({t, x[st::kPx], x[st::kPy], pz, x[st::kQw], x[st::kQx], 0.0, 0.0});
  }
  plan.touched_down = true;
  const CsvTable log = testing::csv_table("log.csv", {"t", "x", "y", "z", "qw", "qx", "qy", "qz"}, rows);
  const SpatialLogComparison c = compare_spatial_log(
      plan, std::nullopt, spatial_flight_log(log, "t=t,px=x,py=y,pz=z,qw=qw,qx=qx,qy=qy,qz=qz"),
      {LogAlign::kTouchdown, 0.0});
  const SpatialComparison& r = c.comparison;
  ASSERT_TRUE(r.log);
  EXPECT_NEAR(r.log->time_offset_s, 0.0, 1e-15);
  const std::array<bool, SpatialComparison::kCompared> compared{true, true, true, false, false, false, true, true};
  EXPECT_EQ(r.compared, compared);
  for (int k : {0, 1, 2, 6, 7}) EXPECT_NEAR(r.max_abs[k], 0.0, 1e-15) << kSpatialComparedNames[k];
  EXPECT_TRUE(r.flown_touched_down);
  EXPECT_NEAR(r.touchdown_position_error_m, 0.0, 1e-15);
  EXPECT_NEAR(r.max_tilt_deg, 2 * 0.05 * 1.0 * 180 / M_PI, 1e-12);  // the tilt at t = 1 s: 0.1 rad
  EXPECT_EQ(c.on_plan.t.size(), plan.t.size());
}

}  // namespace
}  // namespace unthrottled::spatial_compare_log_test
