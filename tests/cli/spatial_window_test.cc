// `window` on a spatial solid-motor scenario end to end: spatial_solid_landing.yaml on a
// 5 x 5 grid writes the spatial window.csv and window.json (the same bytes on 1 and 2
// threads) and both spatial plans; the guided and oracle laws and a bad window key are
// refused in one line with exit 2 and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace unthrottled {
namespace {

using testing::run_unthrottled;

// spatial_solid_landing.yaml with its motor file named absolutely, `from` replaced by `to`
// (the window's point counts by default), written into `dir`.
std::string spatial_window_scenario(const testing::TempDir& dir, const std::string& from = "_points: 41",
                                    const std::string& to = "_points: 5") {
  std::string yaml = testing::read_file(UNTHROTTLED_SOURCE_DIR "/scenarios/spatial_solid_landing.yaml");
  auto replace_all = [&yaml](const std::string& a, const std::string& b) {
    for (std::size_t at = yaml.find(a); at != std::string::npos; at = yaml.find(a, at + b.size()))
      yaml.replace(at, a.size(), b);
  };
  replace_all("file: ../data/motors/", "file: " UNTHROTTLED_SOURCE_DIR "/data/motors/");
  replace_all(from, to);
  const std::string path = (dir / "spatial_window.yaml").string();
  std::ofstream(path) << yaml;
  return path;
}

TEST(SpatialWindowCli, WritesTheSpatialWindowTheSameOnOneAndTwoThreads) {
  const testing::TempDir dir;
  const std::string scenario = spatial_window_scenario(dir);
  const auto a = run_unthrottled("window " + scenario + " --threads 1 --out " + (dir / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b = run_unthrottled("window " + scenario + " --threads 2 --out " + (dir / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string csv = testing::read_file(dir / "a/window.csv");
  EXPECT_EQ(csv, testing::read_file(dir / "b/window.csv"));
  EXPECT_EQ(testing::read_file(dir / "a/window.json"), testing::read_file(dir / "b/window.json"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "law,ignition_error_s,thrust_scale,landed,stop,t_stop,px,py,vx,vy,vz,sx,sy,position_error,speed,tilt");
  std::istringstream lines(csv);
  std::string line;
  int rows = 0, landed = 0;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    ++rows;
    landed += line.find(",1,touchdown,") != std::string::npos;
  }
  EXPECT_EQ(rows, 50);
  const auto j = nlohmann::json::parse(testing::read_file(dir / "a/window.json"));
  EXPECT_EQ(j["model"], "spatial");
  EXPECT_EQ(j["laws"]["oscillatory"]["cells"], 25);
  EXPECT_EQ(j["laws"]["oscillatory"]["landed_cells"].get<int>() + j["laws"]["plain"]["landed_cells"].get<int>(),
            landed);
  EXPECT_GT(j["laws"]["oscillatory"]["landed_cells"].get<int>(), 0);
  for (const char* plan : {"plan_oscillatory", "plan_plain"}) {
    const std::string reference = testing::read_file(dir / "a" / plan / "reference.csv");
    EXPECT_EQ(reference.rfind("t,px,py,pz,", 0), 0u) << plan;
    EXPECT_TRUE(std::filesystem::exists(dir / "a" / plan / "plan.json")) << plan;
  }
  EXPECT_NE(a.output.find("oscillatory  plan ignition t = "), std::string::npos) << a.output;
}

TEST(SpatialWindowCli, GuidedAndOracleLawsAreRefusedInOneLineAndNothingIsWritten) {
  const testing::TempDir dir;
  const std::string scenario = spatial_window_scenario(dir);
  for (const std::string flag : {"--guided", "--oracle", "--oracle-after-ignition"}) {
    const auto out = dir / "out";
    const auto r = run_unthrottled("window " + scenario + " " + flag + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.output;
    EXPECT_NE(r.output.find(scenario + ": window " + flag +
                            ": the guided and oracle laws are not available yet for a spatial scenario"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << flag;
  }
}

TEST(SpatialWindowCli, BadWindowKeyIsRefusedAtItsLineAndNothingIsWritten) {
  const testing::TempDir dir;
  const std::string scenario = spatial_window_scenario(dir, "ignition_points: 41", "ignition_points: 1");
  const auto out = dir / "out";
  const auto r = run_unthrottled("window " + scenario + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(scenario + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("window.ignition_points"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace unthrottled
