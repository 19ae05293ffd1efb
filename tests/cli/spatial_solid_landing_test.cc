// scenarios/spatial_solid_landing.yaml through the program: `fly` plans the coast and the
// burn and writes them in reference.csv (a row at ignition, tau = t - t_ign, the motor's T
// and m), `track` reading that file flies the same flight byte for byte, a reference without
// tau is refused in one line, a flight log aligns at ignition, and `montecarlo` flies the
// plan open loop with the motor's draws, the same bytes on 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace unthrottled {
namespace {

const std::string kScenario = "scenarios/spatial_solid_landing.yaml";

TEST(SpatialSolidLanding, FlyWritesCoastAndBurnAndTrackFliesTheSameFlightFromTheFile) {
  const testing::TempDir dir;
  const auto fly = testing::run_unthrottled("fly " + kScenario + " --out '" + dir.str() + "/f'");
  ASSERT_EQ(fly.exit_code, 0) << fly.output;
  const nlohmann::json plan = nlohmann::json::parse(testing::read_file(dir.str() + "/f/plan/plan.json"));
  const double ignition = plan["ignition_time"].get<double>();
  ASSERT_GT(ignition, 0.0);
  const auto rows = testing::csv_cells(testing::read_file(dir.str() + "/f/plan/reference.csv"));
  ASSERT_GT(rows.size(), 3u);
  const auto column = [&](const char* name) { return testing::csv_column(rows[0], name); };
  const std::size_t t = column("t"), tau = column("tau"), thrust = column("T"), dT = column("dT"), A = column("A"),
                    m = column("m");
  ASSERT_LT(m, rows[0].size());
  int coast = 0, at_ignition = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_NEAR(std::stod(rows[r][t]) - std::stod(rows[r][tau]), ignition, 1e-12) << "row " << r;
    const double since = std::stod(rows[r][tau]);
    if (since < 0.0) {  // the coast: no thrust, nothing to modulate, the loaded mass
      EXPECT_EQ(std::stod(rows[r][thrust]), 0.0) << "row " << r;
      EXPECT_EQ(std::stod(rows[r][dT]), 0.0) << "row " << r;
      EXPECT_EQ(std::stod(rows[r][A]), 0.0) << "row " << r;
      EXPECT_EQ(std::stod(rows[r][m]), 2.4) << "row " << r;
      ++coast;
    } else if (since == 0.0) {
      ++at_ignition;
    } else {
      EXPECT_GT(std::stod(rows[r][thrust]), 0.0) << "row " << r;
      EXPECT_LT(std::stod(rows[r][m]), 2.4) << "row " << r;
    }
  }
  EXPECT_GT(coast, 0);
  EXPECT_EQ(at_ignition, 1);  // ignition is a sample: T and the inputs jump there

  const auto track = testing::run_unthrottled("track " + kScenario + " --reference '" + dir.str() +
                                              "/f/plan/reference.csv' --out '" + dir.str() + "/t'");
  ASSERT_EQ(track.exit_code, 0) << track.output;
  EXPECT_EQ(testing::read_file(dir.str() + "/t/trajectory.csv"), testing::read_file(dir.str() + "/f/full/trajectory.csv"));

  // The same file without its tau column: the scenario's motor has no ignition to light at.
  std::ofstream(dir / "no_tau.csv") << [&] {
    std::string out;
    for (const auto& row : rows) {
      std::string line;
      for (std::size_t c = 0; c < row.size(); ++c)
        if (c != tau) line += (line.empty() ? "" : ",") + row[c];
      out += line + "\n";
    }
    return out;
  }();
  const auto refused = testing::run_unthrottled("track " + kScenario + " --reference '" + dir.str() +
                                                "/no_tau.csv' --out '" + dir.str() + "/n'");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("no_tau.csv:1: missing column 'tau' (time since ignition)"), std::string::npos)
      << refused.output;
  EXPECT_EQ(refused.output.find('\n'), refused.output.size() - 1) << refused.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "n"));
}

// A flight log of the full-model flight (milliseconds, every RK4 step, 0.37 s later on the
// log's clock, the altitude 1.5 m up) aligned at ignition: the same acceleration detector on
// the plan and on the log finds the shift within one sample (0.625 ms; measured -0.41 ms,
// the law's thrust-axis ripple), the planned ignition plan.json's.
TEST(SpatialSolidLanding, LogAlignedAtIgnitionFindsTheShiftWithinOneSample) {
  const testing::TempDir dir;
  const auto fly = testing::run_unthrottled("fly " + kScenario + " --out '" + dir.str() + "/f'");
  ASSERT_EQ(fly.exit_code, 0) << fly.output;
  const auto rows = testing::csv_cells(testing::read_file(dir.str() + "/f/full/trajectory.csv"));
  ASSERT_GT(rows.size(), 100u);
  const double shift = 0.37, step = 0.000625;
  {
    std::ofstream log(dir / "log.csv");
    log.precision(17);
    log << "time_ms,x,y,alt,vx,vy,vz\n";
    const auto c = [&](const char* name) { return testing::csv_column(rows[0], name); };
    for (std::size_t r = 1; r < rows.size(); ++r)
      log << (std::stod(rows[r][c("t")]) + shift) * 1000.0 << "," << rows[r][c("px")] << "," << rows[r][c("py")] << ","
          << std::stod(rows[r][c("pz")]) + 1.5 << "," << rows[r][c("vx")] << "," << rows[r][c("vy")] << ","
          << rows[r][c("vz")] << "\n";
  }
  const auto r = testing::run_unthrottled("compare '" + dir.str() + "/f/plan/reference.csv' '" + dir.str() +
                                          "/log.csv' --columns 't=time_ms*0.001,px=x,py=y,pz=alt-1.5,vx=vx,vy=vy,"
                                          "vz=vz' --align ignition --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json c = nlohmann::json::parse(r.output);
  const nlohmann::json plan = nlohmann::json::parse(testing::read_file(dir.str() + "/f/plan/plan.json"));
  EXPECT_EQ(c["log"]["align"], "ignition");
  EXPECT_NEAR(c["log"]["time_offset_s"].get<double>(), shift, step);
  EXPECT_NEAR(c["log"]["planned_event_t"].get<double>(), plan["ignition_time"].get<double>(), 1e-12);
}

TEST(SpatialSolidLanding, MontecarloFliesThePlanOpenLoopWithTheSameBytesOnAnyThreadCount) {
  const testing::TempDir dir;
  std::vector<std::string> runs;
  for (int threads : {1, 2}) {
    const std::string out = dir.str() + "/m" + std::to_string(threads);
    const auto r = testing::run_unthrottled("montecarlo " + kScenario + " --runs 3 --seed 5 --threads " +
                                            std::to_string(threads) + " --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    runs.push_back(testing::read_file(out + "/runs.csv"));
  }
  EXPECT_EQ(runs[0], runs[1]);
  const auto rows = testing::csv_cells(runs[0]);
  ASSERT_EQ(rows.size(), 4u);
  const std::size_t delay = testing::csv_column(rows[0], "ignition_delay_s");
  const std::size_t stop = testing::csv_column(rows[0], "stop_reason");
  ASSERT_LT(delay, rows[0].size());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_NE(std::stod(rows[r][delay]), 0.0) << "run " << r - 1 << ": the motor's ignition is dispersed";
    EXPECT_EQ(rows[r][stop], "touchdown") << "run " << r - 1;
  }
}

}  // namespace
}  // namespace unthrottled
