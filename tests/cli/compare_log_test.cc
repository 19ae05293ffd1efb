// Flight logs made from flown trajectories (renamed columns, milliseconds, an altitude
// offset, a time shift) put back on the plan's clock and checked against the direct
// comparison of the same trajectory.csv, through `compare REFERENCE LOG --columns ...`; the
// errors, each one line naming the file and the mapping or line (the mappings:
// tests/mission/compare_log_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/mission/compare_log.h"
#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/scenario/input_error.h"
#include "compare_test_support.h"
#include "test_support.h"

namespace unthrottled::compare_log_test {
namespace {
namespace fs = std::filesystem;

using testing::run_unthrottled;

constexpr double kShift = 0.37;

// s, log clock minus plan clock
constexpr double kAltOffset = 1.5;

// m, log altitude minus pz
constexpr const char* kColumns =
    "t=time_ms*0.001,px=x_m,pz=alt_m-1.5,vx=vel_x,vz=vel_z,theta=pitch_deg*0.017453292519943295,"
    "q=rate_deg_s*0.017453292519943295";

// A flight computer's log of trajectory.csv: other names, ms, degrees, altitude above a pad
// 1.5 m below the landing site, a clock 0.37 s ahead of the plan's, a battery column.
void write_log(const std::string& trajectory, const std::string& path) {
  const CsvTable f = read_csv(trajectory);
  std::ofstream out(path);
  out.precision(17);
  out << "time_ms,x_m,alt_m,vel_x,vel_z,pitch_deg,rate_deg_s,battery_v\n";
  constexpr double kToDeg = 180.0 / std::numbers::pi;
  for (std::size_t r = 0; r < f.rows(); ++r)
    out << (f.column("t")[r] + kShift) * 1000.0 << ',' << f.column("px")[r] << ','
        << f.column("pz")[r] + kAltOffset << ',' << f.column("vx")[r] << ',' << f.column("vz")[r]
        << ',' << f.column("theta")[r] * kToDeg << ',' << f.column("q")[r] * kToDeg << ",7.4\n";
}

// One scenario flown once for the whole suite: fly's plan/ and full/, and the log.
struct Flown {
  std::unique_ptr<testing::TempDir> dir;
  std::string reference, trajectory, log;
};

Flown fly(const std::string& scenario) {
  Flown f;
  f.dir = std::make_unique<testing::TempDir>("log");
  const std::string out = (*f.dir / "fly").string();
  const auto r = run_unthrottled("fly " + scenario + " --out '" + out + "'");
  if (r.exit_code != 0) throw std::runtime_error("fly " + scenario + ": " + r.output);
  f.reference = out + "/plan/reference.csv";
  f.trajectory = out + "/full/trajectory.csv";
  f.log = (*f.dir / "log.csv").string();
  write_log(f.trajectory, f.log);
  return f;
}

const Flown& paper() {
  static const Flown f = fly("scenarios/paper_landing.yaml");
  return f;
}

LogComparison log_comparison(const Flown& f, const std::string& align) {
  const CsvTable reference = read_csv(f.reference);
  return compare_log(trajectory_samples(reference), planned_ignition_time(reference),
                     flight_log(read_csv(f.log), kColumns), parse_log_align(align));
}

Comparison direct_comparison(const Flown& f, double retime_s = 0.0) {
  TrajectorySamples flown = trajectory_samples(read_csv(f.trajectory));
  for (double& t : flown.t) t += retime_s;
  return compare_trajectories(trajectory_samples(read_csv(f.reference)), flown);
}

// The direct comparison samples the deviation at the flight's 2792 samples (1.67 ms apart),
// the log comparison at the plan's 595 inside the flight (7.8 ms apart on average): two
// quadratures of one RMS, two samplings of one maximum. Measured relative differences on the
// paper landing: RMS at most 5.3e-4 (pz), maxima at most 1.4e-3 (q, whose deviation
// oscillates at the gimbal frequency); bounds 1e-3 and 5e-3.
constexpr double kRmsRelative = 1e-3;

constexpr double kMaxRelative = 5e-3;

void expect_same_rms(const Comparison& log, const Comparison& direct) {
  for (int k = 0; k < kStateDim; ++k) {
    EXPECT_TRUE(log.compared[k]);
    EXPECT_NEAR(log.rms[k], direct.rms[k], kRmsRelative * direct.rms[k]) << kStateNames[k];
    EXPECT_NEAR(log.max_abs[k], direct.max_abs[k], kMaxRelative * direct.max_abs[k]) << kStateNames[k];
  }
}

// The given offset puts every log sample back at its trajectory.csv time (to the rounding of
// ms * 0.001 - 0.37, ~1e-15 s); the touchdown, at pz = 0 exactly, is trajectory.csv's end.
TEST(PaperLandingLog, GivenOffsetGivesTheDirectComparison) {
  const Comparison direct = direct_comparison(paper());
  const Comparison c = log_comparison(paper(), "0.37").comparison;
  ASSERT_TRUE(c.log);
  EXPECT_EQ(c.log->time_offset_s, kShift);
  expect_same_rms(c, direct);
  EXPECT_TRUE(c.flown_touched_down);
  EXPECT_NEAR(c.touchdown_time_error_s, direct.touchdown_time_error_s, 1e-12);
  EXPECT_NEAR(c.touchdown_position_error_m, direct.touchdown_position_error_m, 1e-12);
  EXPECT_NEAR(c.touchdown_vz_mps, direct.touchdown_vz_mps, 1e-12);
  EXPECT_NEAR(c.touchdown_speed_mps, direct.touchdown_speed_mps, 1e-12);
  EXPECT_NEAR(c.max_abs_theta_deg, direct.max_abs_theta_deg, 1e-10);
}

// Touchdown alignment sets the log's touchdown on the plan's: the offset found is the shift
// plus the flight's own touchdown time error against the plan (-44.4 ms here), which the
// direct comparison measures independently; then the deviations are those of the flight
// re-timed by that error (measured: RMS within 2.6e-4, maxima within 1.1e-3, relative).
TEST(PaperLandingLog, TouchdownAlignmentFindsTheShiftPlusTheFlightsTouchdownTimeError) {
  const Comparison direct = direct_comparison(paper());
  const Comparison c = log_comparison(paper(), "touchdown").comparison;
  ASSERT_TRUE(c.log);
  EXPECT_EQ(c.log->align, "touchdown");
  EXPECT_NEAR(c.log->time_offset_s, kShift + direct.touchdown_time_error_s, 1e-12);
  EXPECT_EQ(c.touchdown_time_error_s, 0.0);
  expect_same_rms(c, direct_comparison(paper(), -direct.touchdown_time_error_s));
}

Flown& solid() {
  static Flown f = fly("scenarios/solid_landing.yaml");
  return f;
}

// Ignition: the same acceleration detector on the plan and on the log; its lag cancels up
// to the tracking law's own thrust-axis ripple. Measured: 0.37 - 0.4 ms, within the log's
// sample (0.625 ms, the flight's RK4 step). The planned ignition is plan.json's.
TEST(SolidLandingLog, IgnitionAlignmentFindsTheShiftWithinOneSample) {
  const Comparison c = log_comparison(solid(), "ignition").comparison;
  ASSERT_TRUE(c.log);
  const CsvTable log = read_csv(solid().log);
  const double sample_s = (log.column("time_ms")[1] - log.column("time_ms")[0]) * 1e-3;
  EXPECT_NEAR(c.log->time_offset_s, kShift, sample_s);
  std::ifstream in(fs::path(solid().reference).parent_path() / "plan.json");
  const double planned_ignition = nlohmann::json::parse(in)["ignition_time"].get<double>();
  EXPECT_NEAR(c.log->planned_event_t, planned_ignition, 1e-12);
  EXPECT_NEAR(c.log->log_event_t, planned_ignition + c.log->time_offset_s, 1e-12);
}

TEST(SolidLandingLog, IgnitionAlignmentNeedsAMotorPlanAndVz) {
  const CsvTable reference = read_csv(paper().reference);  // no tau column
  const FlightLog log = flight_log(read_csv(paper().log), kColumns);
  EXPECT_THROW(compare_log(trajectory_samples(reference), planned_ignition_time(reference), log,
                           {LogAlign::kIgnition, 0.0}),
               InputError);
  const CsvTable solid_reference = read_csv(solid().reference);
  const FlightLog no_vz = flight_log(read_csv(solid().log), "t=time_ms*0.001,pz=alt_m");
  EXPECT_THROW(compare_log(trajectory_samples(solid_reference), planned_ignition_time(solid_reference),
                           no_vz, {LogAlign::kIgnition, 0.0}),
               InputError);
}

// The command: compare.json and log_on_plan.csv; the states not mapped are listed and left
// out; plot_compare.py draws the log over the plan, and still draws a `fly` folder.
TEST(CompareLogCommand, WritesTheReportAndThePlotDrawsIt) {
  const testing::TempDir dir;
  const std::string out = (dir / "cmp").string();
  const auto r = run_unthrottled("compare '" + paper().reference + "' '" + paper().log +
                                 "' --columns 't=time_ms*0.001,px=x_m,pz=alt_m-1.5' --align 0.37 "
                                 "--json --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j, nlohmann::json::parse(testing::read_file(out + "/compare.json")));
  const Comparison direct = direct_comparison(paper());
  EXPECT_EQ(j["log"]["time_offset_s"].get<double>(), kShift);
  EXPECT_NEAR(j["rms"]["pz"].get<double>(), direct.rms[state::kPz], kRmsRelative * direct.rms[state::kPz]);
  EXPECT_FALSE(j["rms"].contains("vz"));
  EXPECT_EQ(j["not_compared"], nlohmann::json({"vx", "vz", "theta", "q"}));
  EXPECT_TRUE(j["touchdown_speed_mps"].is_null());
  EXPECT_NEAR(j["touchdown_position_error_m"].get<double>(), direct.touchdown_position_error_m, 1e-12);
  const CsvTable on_plan = read_csv(out + "/log_on_plan.csv");
  EXPECT_EQ(on_plan.names, (std::vector<std::string>{"t", "px_plan", "px_log", "pz_plan", "pz_log"}));
  EXPECT_EQ(on_plan.rows(), j["log"]["compared_samples"].get<std::size_t>());
  const auto text = run_unthrottled("compare '" + paper().reference + "' '" + paper().log +
                                    "' --columns 't=time_ms*0.001,pz=alt_m-1.5'");
  EXPECT_NE(text.output.find("aligned at touchdown"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("vz       not compared (not mapped)"), std::string::npos) << text.output;

  const std::string plot = "/usr/bin/python3 scripts/plot_compare.py";
  ASSERT_EQ(std::system(("cd '" + testing::kSource + "' && " + plot + " --log '" + out + "'").c_str()), 0);
  EXPECT_TRUE(fs::exists(out + "/log_states.png"));
  EXPECT_TRUE(fs::exists(out + "/log_path.png"));
  const std::string fly_dir = fs::path(paper().reference).parent_path().parent_path().string();
  ASSERT_EQ(std::system(("cd '" + testing::kSource + "' && " + plot + " '" + fly_dir + "' --out '" +
                         (dir / "fly_plots").string() + "'").c_str()),
            0);
  EXPECT_TRUE(fs::exists(dir / "fly_plots/states.png"));
}

// Each bad log or option: exit 2, one line naming the file and the column or line, and
// no output folder.
TEST(CompareLogCommand, BadLogsAreOneLineErrorsAndWriteNothing) {
  const testing::TempDir dir;
  auto file = [&](const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  };
  const std::string header = "time_ms,alt_m\n";
  const std::string good = file("good.csv", header + "0,2\n10,1\n20,0\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{good, "t=time_ms*0.001,pz=altitude"}, good + ":1: missing column 'altitude'"},
      {{good, "t=time_ms*0.001,z=alt_m"}, good + ": --columns 'z=alt_m': 'z' is not a state name"},
      {{good, "t=time_ms*0.001,pz=alt_m*"}, good + ": --columns 'pz=alt_m*': expected"},
      {{file("back.csv", header + "0,2\n10,1\n5,0\n"), "t=time_ms*0.001,pz=alt_m"},
       "back.csv:4: column 'time_ms': t = 0.005 s is not after the previous line's t = 0.01 s"},
      {{file("empty.csv", header), "t=time_ms*0.001,pz=alt_m"}, "empty.csv:2: empty log"},
      {{file("text.csv", header + "0,2\n10,high\n"), "t=time_ms*0.001,pz=alt_m"},
       "text.csv:3: column 'alt_m': 'high' is not a finite number"},
  };
  const std::string out = (dir / "cmp").string();
  for (const auto& [args, message] : cases) {
    const auto r = run_unthrottled("compare '" + paper().reference + "' '" + args[0] + "' --columns '" +
                                   args[1] + "' --out '" + out + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
    EXPECT_FALSE(fs::exists(out)) << args[0];
  }
}

}  // namespace
}  // namespace unthrottled::compare_log_test
