// The `motor` command: its JSON keys and values, the thrust-to-weight and hover intervals
// with a scenario, the text output, and exit 2 for an unknown name or a missing file (the
// loader: tests/scenario_io/motor_file_test.cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/motor_file.h"
#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/thrust_factor.h"
#include "motor_test_support.h"
#include "test_support.h"

namespace unthrottled {
namespace {
using unthrottled::testing::data_motor;
using unthrottled::testing::run_unthrottled;
using unthrottled::testing::write_temp;

struct Malformed {
  const char* name;
  const char* text;
  int line;
  const char* what;
};

TEST(MotorCommand, JsonKeysAndValues) {
  const std::string file = data_motor("AeroTech_G25.eng");
  const auto r = run_unthrottled("motor '" + file + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const ThrustCurve c = load_motor(file);
  for (const char* key : {"name", "total_impulse_ns", "burn_time_s", "average_thrust_n",
                          "peak_thrust_n", "burn_time_5pct_s", "curve", "samples"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("hover_intervals"));  // only with a scenario
  // Doubles are printed to round-trip, so the values are the in-process ones exactly.
  EXPECT_EQ(j["total_impulse_ns"].get<double>(), total_impulse(c));
  EXPECT_EQ(j["burn_time_s"].get<double>(), 5.3);
  EXPECT_EQ(j["peak_thrust_n"].get<double>(), 41.18);
  EXPECT_EQ(j["average_thrust_n"].get<double>(), average_thrust(c));
  EXPECT_EQ(j["curve"].size(), 33u);  // implicit (0, 0) + 32 points
}

TEST(MotorCommand, ScenarioGivesThrustToWeightAndHoverIntervals) {
  const std::string file = data_motor("AeroTech_G25.eng");
  const auto r = run_unthrottled("motor '" + file + "' --scenario scenarios/paper_landing.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  for (const char* key : {"thrust_to_weight_min", "thrust_to_weight_max", "hover_intervals",
                          "loaded_mass_kg", "burnout_mass_kg", "hover_thrust_to_weight_max"})
    EXPECT_TRUE(j.contains(key)) << key;
  // The paper vehicle: 3 kg loaded, g = 9.81, delta_max = 30 deg, a(A) = (1 + cos A)/2.
  const ThrustCurve c = load_motor(file);
  const double r_max = max_thrust_to_weight(30.0 * std::numbers::pi / 180.0, ThrustFactorModel::kPaper);
  const auto hover = thrust_to_weight_intervals(c, 3.0, 9.81, 1.0, r_max);
  ASSERT_FALSE(hover.empty());
  ASSERT_EQ(j["hover_intervals"].size(), hover.size());
  for (std::size_t i = 0; i < hover.size(); ++i) {
    EXPECT_EQ(j["hover_intervals"][i]["start_s"].get<double>(), hover[i].start);
    EXPECT_EQ(j["hover_intervals"][i]["end_s"].get<double>(), hover[i].end);
    // At each end the ratio is one of the bounds (1e-12: rounding of the root formula).
    for (double t : {hover[i].start, hover[i].end}) {
      const double tw = thrust_to_weight_at(c, 3.0, 9.81, t);
      EXPECT_TRUE(std::abs(tw - 1.0) < 1e-12 || std::abs(tw - r_max) < 1e-12) << t << " " << tw;
    }
  }
  EXPECT_NEAR(j["burnout_mass_kg"].get<double>(), 3.0 - 0.0625, 1e-9);
  EXPECT_GT(j["thrust_to_weight_max"].get<double>(), 1.3);  // 41.18 N / (3 kg g) = 1.40
  EXPECT_LT(j["thrust_to_weight_min"].get<double>(), 0.1);  // at 5 % of the peak
}

TEST(MotorCommand, TextOutput) {
  const auto r = run_unthrottled("motor data/motors/AeroTech_G25.eng --scenario scenarios/paper_landing.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* text : {"total impulse", "117.499 N s (class G)", "5.300 s", "41.180 N",
                           "hover possible where 1 < T/W < 1.07180"})
    EXPECT_NE(r.output.find(text), std::string::npos) << text << "\n" << r.output;
}

TEST(MotorCommand, UnknownNameAndMissingFileExit2) {
  auto r = run_unthrottled("motor '" + data_motor("AeroTech_G25.eng") + "' --name G80");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no motor named 'G80'"), std::string::npos) << r.output;
  r = run_unthrottled("motor /nonexistent/x.eng");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace unthrottled
