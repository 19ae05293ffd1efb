// A spatial flight's trajectory.csv written as a flight computer's log (other names, ms, an
// altitude offset, a clock ahead of the plan's, the attitude quaternion under other names)
// and put back on the plan's clock by `compare REFERENCE LOG --columns ...`, checked against
// the direct comparison of the same trajectory.csv (fly's); the errors, one line each (the
// mappings on small tables: tests/mission/spatial_compare_log_test.cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/mission/spatial_compare_log.h"
#include "unthrottled/scenario/csv_table.h"
#include "test_support.h"

namespace unthrottled::spatial_compare_log_cli_test {
namespace {
namespace fs = std::filesystem;

using testing::run_unthrottled;

constexpr double kShift = 0.37;  // s, log clock minus plan clock
constexpr const char* kColumns =
    "t=time_ms*0.001,px=x,py=y,pz=alt-1.5,vx=vel_x,vy=vel_y,vz=vel_z,qw=q0,qx=q1,qy=q2,qz=q3";

struct Flown {
  std::unique_ptr<testing::TempDir> dir;
  std::string reference, trajectory, log;
};

// spatial_divert flown once (TVLQR tracking, no guidance) and its full flight as a log.
const Flown& divert() {
  static const Flown f = [] {
    Flown f;
    f.dir = std::make_unique<testing::TempDir>("spatial_log");
    const std::string out = (*f.dir / "fly").string();
    const auto r = run_unthrottled("fly scenarios/spatial_divert.yaml --no-guidance --out '" + out + "'");
    if (r.exit_code != 0) throw std::runtime_error("fly spatial_divert: " + r.output);
    f.reference = out + "/plan/reference.csv";
    f.trajectory = out + "/full/trajectory.csv";
    f.log = (*f.dir / "log.csv").string();
    const CsvTable t = read_csv(f.trajectory);
    std::ofstream log(f.log);
    log.precision(17);
    log << "time_ms,x,y,alt,vel_x,vel_y,vel_z,q0,q1,q2,q3,battery_v\n";
    for (std::size_t r = 0; r < t.rows(); ++r) {
      log << (t.column("t")[r] + kShift) * 1000.0 << ',' << t.column("px")[r] << ',' << t.column("py")[r] << ','
          << t.column("pz")[r] + 1.5;
      for (const char* c : {"vx", "vy", "vz", "qw", "qx", "qy", "qz"}) log << ',' << t.column(c)[r];
      log << ",7.4\n";
    }
    return f;
  }();
  return f;
}

SpatialLogComparison log_comparison(const std::string& align) {
  const CsvTable reference = read_csv(divert().reference);
  return compare_spatial_log(spatial_trajectory(reference), planned_ignition_time(reference),
                             spatial_flight_log(read_csv(divert().log), kColumns), parse_log_align(align));
}

SpatialComparison direct_comparison(double retime_s = 0.0) {
  SpatialTrajectory flown = spatial_trajectory(read_csv(divert().trajectory));
  for (double& t : flown.t) t += retime_s;
  return compare_spatial(spatial_trajectory(read_csv(divert().reference)), flown);
}

// The direct comparison samples the deviation at the flight's 5872 samples (1.67 ms apart),
// the log comparison at the plan's 594 inside the flight (16.6 ms apart): two quadratures of
// one RMS, two samplings of one maximum. Measured relative differences on spatial_divert:
// RMS at most 1.5e-3 (pz), maxima at most 8.5e-3 (vz, whose deviation oscillates at the
// gimbal frequency); bounds 3e-3 and 1.5e-2.
constexpr double kRmsRelative = 3e-3;
constexpr double kMaxRelative = 1.5e-2;

void expect_same_deviations(const SpatialComparison& log, const SpatialComparison& direct) {
  for (int k = 0; k < SpatialComparison::kCompared; ++k) {
    EXPECT_TRUE(log.compared[k]);
    EXPECT_NEAR(log.rms[k], direct.rms[k], kRmsRelative * direct.rms[k]) << kSpatialComparedNames[k];
    EXPECT_NEAR(log.max_abs[k], direct.max_abs[k], kMaxRelative * direct.max_abs[k]) << kSpatialComparedNames[k];
  }
}

// The given offset puts every log sample back at its trajectory.csv time (to the rounding of
// ms * 0.001 - 0.37); the touchdown, at pz = 0 exactly, is trajectory.csv's end.
TEST(SpatialDivertLog, GivenOffsetGivesTheDirectComparison) {
  const SpatialComparison direct = direct_comparison();
  const SpatialComparison c = log_comparison("0.37").comparison;
  ASSERT_TRUE(c.log);
  EXPECT_EQ(c.log->time_offset_s, kShift);
  expect_same_deviations(c, direct);
  EXPECT_TRUE(c.flown_touched_down);
  EXPECT_NEAR(c.touchdown_time_error_s, direct.touchdown_time_error_s, 1e-12);
  EXPECT_NEAR(c.touchdown_position_error_m, direct.touchdown_position_error_m, 1e-12);
  EXPECT_NEAR(c.touchdown_vz_mps, direct.touchdown_vz_mps, 1e-12);
  EXPECT_NEAR(c.touchdown_speed_mps, direct.touchdown_speed_mps, 1e-12);
  EXPECT_NEAR(c.max_tilt_deg, direct.max_tilt_deg, 1e-9);
}

// Touchdown alignment: the offset found is the shift plus the flight's own touchdown time
// error against the plan, which the direct comparison measures independently.
TEST(SpatialDivertLog, TouchdownAlignmentFindsTheShiftPlusTheFlightsTouchdownTimeError) {
  const SpatialComparison direct = direct_comparison();
  const SpatialComparison c = log_comparison("touchdown").comparison;
  ASSERT_TRUE(c.log);
  EXPECT_NEAR(c.log->time_offset_s, kShift + direct.touchdown_time_error_s, 1e-12);
  EXPECT_EQ(c.touchdown_time_error_s, 0.0);
  expect_same_deviations(c, direct_comparison(-direct.touchdown_time_error_s));
}

// The command with a partial mapping: compare.json lists what was not compared and nulls
// the figures made of it, log_on_plan.csv holds the compared pairs, the plot script draws
// the ground track; a quaternion mapped in part is one line, exit 2, and no folder.
TEST(SpatialCompareLogCommand, WritesTheReportAndRefusesAPartialQuaternion) {
  const testing::TempDir dir;
  const std::string out = (dir / "cmp").string();
  const auto r = run_unthrottled("compare '" + divert().reference + "' '" + divert().log +
                                 "' --columns 't=time_ms*0.001,px=x,py=y,pz=alt-1.5' --json --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j, nlohmann::json::parse(testing::read_file(out + "/compare.json")));
  EXPECT_EQ(j["log"]["align"], "touchdown");
  EXPECT_EQ(j["not_compared"], nlohmann::json({"vx", "vy", "vz", "sx", "sy"}));
  EXPECT_TRUE(j["touchdown_speed_mps"].is_null());
  EXPECT_TRUE(j["max_tilt_deg"].is_null());
  EXPECT_FALSE(j["max_position_deviation_m"].is_null());
  const CsvTable on_plan = read_csv(out + "/log_on_plan.csv");
  EXPECT_EQ(on_plan.names,
            (std::vector<std::string>{"t", "px_plan", "px_log", "py_plan", "py_log", "pz_plan", "pz_log"}));
  EXPECT_EQ(on_plan.rows(), j["log"]["compared_samples"].get<std::size_t>());
  ASSERT_EQ(std::system(("cd '" + testing::kSource + "' && /usr/bin/python3 scripts/plot_compare.py --log '" +
                         out + "'").c_str()),
            0);
  EXPECT_TRUE(fs::exists(out + "/log_ground_track.png"));
  EXPECT_TRUE(fs::exists(out + "/log_states.png"));

  const std::string refused = (dir / "refused").string();
  const auto bad = run_unthrottled("compare '" + divert().reference + "' '" + divert().log +
                                   "' --columns 't=time_ms*0.001,pz=alt,qw=q0' --out '" + refused + "'");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("the attitude needs all of qw, qx, qy, qz"), std::string::npos) << bad.output;
  EXPECT_EQ(bad.output.find('\n'), bad.output.size() - 1) << bad.output;
  EXPECT_FALSE(fs::exists(refused));
}

}  // namespace
}  // namespace unthrottled::spatial_compare_log_cli_test
