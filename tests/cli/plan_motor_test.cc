// `unthrottled plan` on a solid-motor scenario end to end: reference.csv starts at
// t = 0 with the coast and carries tau, T, m; plan.json reports the ignition; a warm start
// from the file finds the same ignition; the motor keys of the planner section are
// validated with FILE:LINE messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "unthrottled/scenario/csv_table.h"
#include "test_support.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;
using testing::run_unthrottled;

using testing::kSource;


// `base` (a scenario under scenarios/) with its planner section replaced by `planner` (one
// key per line, from the line after "planner:") and the motor file made absolute; returns
// the path and the line of the first planner key.
fs::path scenario_with_planner(const fs::path& dir, const std::string& base, const std::string& name,
                               const std::string& planner, int* first_line) {
  std::string text = testing::read_file(kSource + "/scenarios/" + base);
  const std::string relative = "file: ../data/motors/";
  if (const auto at = text.find(relative); at != std::string::npos)
    text.replace(at, relative.size(), "file: " + kSource + "/data/motors/");
  const std::size_t start = text.find("\nplanner:") + 1;
  std::size_t end = start;
  do {
    end = text.find('\n', end) + 1;
  } while (end < text.size() && (text[end] == ' ' || text[end] == '#'));
  const std::string head = text.substr(0, start);
  *first_line = static_cast<int>(std::count(head.begin(), head.end(), '\n')) + 2;
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << head << "planner:\n" << planner << text.substr(end);
  return path;
}

TEST(PlannerMotorCli, ReferenceStartsWithTheCoastAndJsonReportsTheIgnition) {
  const testing::TempDir temp;
  const fs::path dir = temp / "solid";
  const auto r = run_unthrottled("plan scenarios/solid_landing.yaml --json --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(testing::read_file(dir / "plan.json"));
  for (const char* key : {"ignition_time", "powered_duration", "touchdown_time", "burnout_time",
                          "ignition_altitude", "ignition_speed", "ignition_state"})
    ASSERT_TRUE(j.contains(key)) << key;
  const double t_ign = j["ignition_time"].get<double>();
  EXPECT_GT(t_ign, 0.0);
  EXPECT_NEAR(j["touchdown_time"].get<double>(), t_ign + j["powered_duration"].get<double>(), 1e-12);
  EXPECT_LT(j["touchdown_time"].get<double>(), j["burnout_time"].get<double>());

  const std::string csv = testing::read_file(dir / "reference.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,px,pz,vx,vz,theta,q,delta_bar,dT,A,tau,T,m");
  const CsvTable table = read_csv((dir / "reference.csv").string());
  const auto& t = table.column("t");
  const auto& tau = table.column("tau");
  const auto& thrust = table.column("T");
  const auto& dT = table.column("dT");
  const auto& pz = table.column("pz");
  // Starts at t = 0 in the scenario's initial state (coast rows hold it to the NLP's 1e-10).
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_NEAR(table.column("px").front(), -2.0, 1e-9);
  EXPECT_NEAR(pz.front(), 20.0, 1e-9);
  EXPECT_NEAR(table.column("vz").front(), -10.0, 1e-9);
  EXPECT_NEAR(pz.back(), 0.0, 1e-9);
  std::size_t ignition_row = t.size();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0) {
      EXPECT_GT(t[i], t[i - 1]) << "row " << i;
    }
    EXPECT_NEAR(tau[i], t[i] - t_ign, 1e-12) << "row " << i;
    if (tau[i] < 0.0) {  // the coast: no thrust, no inputs
      EXPECT_EQ(thrust[i], 0.0) << "row " << i;
      EXPECT_EQ(dT[i], 0.0) << "row " << i;
    } else if (ignition_row == t.size()) {
      ignition_row = i;
    }
  }
  ASSERT_LT(ignition_row, t.size());
  EXPECT_GT(ignition_row, 0u);
  EXPECT_NEAR(t[ignition_row], t_ign, 1e-12);
  EXPECT_NEAR(pz[ignition_row], j["ignition_altitude"].get<double>(), 1e-12);
  // Thrust during the powered phase (the G25 ramps up from 0 in its first 35 ms).
  EXPECT_GT(thrust[ignition_row + 20], 30.0);

  // Warm start from the file: the same ignition, in no more iterations.
  const fs::path warm = temp / "solid_warm";
  const auto w = run_unthrottled("plan scenarios/solid_landing.yaml --out " + warm.string() +
                                 " --warm-start " + (dir / "reference.csv").string());
  ASSERT_EQ(w.exit_code, 0) << w.output;
  const auto jw = nlohmann::json::parse(testing::read_file(warm / "plan.json"));
  EXPECT_EQ(jw["initial_guess"], "file");
  EXPECT_NEAR(jw["ignition_time"].get<double>(), t_ign, 1e-6);
  EXPECT_LE(jw["iterations"].get<int>(), j["iterations"].get<int>());
}

TEST(PlannerMotorCli, CenteredObjectiveAndMotorKeysAreAccepted) {
  const testing::TempDir temp;
  int first_line = 0;
  const fs::path path = scenario_with_planner(
      temp.path(), "solid_landing.yaml", "centered",
      "  objective: centered\n  centering_weight: 2\n  tf_max_s: 5\n  ignition_time_min_s: 0.1\n"
      "  ignition_time_max_s: 1.5\n  burnout_margin_s: 0.5\n  thrust_smoothing_s: 0.01\n",
      &first_line);
  const fs::path dir = temp / "centered";
  const auto r = run_unthrottled("plan " + path.string() + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(testing::read_file(dir / "plan.json"));
  EXPECT_EQ(j["objective_kind"], "centered");
  EXPECT_GE(j["ignition_time"].get<double>(), 0.1 - 1e-8);
  EXPECT_LE(j["ignition_time"].get<double>(), 1.5 + 1e-8);
  EXPECT_LE(j["touchdown_time"].get<double>(), j["burnout_time"].get<double>() - 0.5 + 1e-8);
}

TEST(PlannerMotorCli, BadMotorPlannerKeysGiveFileLineErrors) {
  const testing::TempDir temp;
  struct Case {
    std::string base, name, planner;
    int line_offset;  // line of the offending key after "planner:", 0-based
    std::string message;
  };
  const std::vector<Case> cases = {
      {"paper_landing.yaml", "no_motor", "  segments: 20\n  ignition_time_min_s: 0.5\n", 1,
       "planner.ignition_time_min_s: is only used with a motor: section"},
      {"solid_landing.yaml", "ignition_order", "  ignition_time_min_s: 1\n  ignition_time_max_s: 0.5\n",
       1, "planner.ignition_time_max_s: = 0.5 is below ignition_time_min_s = 1"},
      {"solid_landing.yaml", "negative", "  ignition_time_min_s: -1\n", 0,
       "planner.ignition_time_min_s: = -1 must be >= 0"},
      {"solid_landing.yaml", "margin", "  tf_min_s: 0.5\n  burnout_margin_s: 5\n", 1,
       "planner.burnout_margin_s: the motor burns 5.3 s: a powered phase of at least 0.5 s"},
      {"solid_landing.yaml", "smoothing", "  thrust_smoothing_s: 0.5\n", 0,
       "planner.thrust_smoothing_s: = 0.5 is outside [0, 0.1]"},
      {"solid_landing.yaml", "centering", "  objective: min_time\n  centering_weight: 2\n", 1,
       "planner.centering_weight: is only used with objective: centered"},
      {"solid_landing.yaml", "objective", "  objective: middle\n", 0,
       "planner.objective: 'middle' is not one of min_time, min_effort, weighted_sum, centered"},
  };
  for (const Case& c : cases) {
    int first_line = 0;
    const fs::path path = scenario_with_planner(temp.path(), c.base, c.name, c.planner, &first_line);
    const auto r = run_unthrottled("plan " + path.string() + " --out " + (temp / c.name).string());
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    const std::string where = path.string() + ":" + std::to_string(first_line + c.line_offset) + ": ";
    EXPECT_NE(r.output.find(where + c.message), std::string::npos)
        << c.name << ": expected '" << where << c.message << "' in\n" << r.output;
  }
}

}  // namespace
}  // namespace unthrottled
