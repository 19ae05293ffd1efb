// `unthrottled compare --json` on the plan and flight whose comparison is known in closed
// form (compare_test_support.h): the program prints the known figures.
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
