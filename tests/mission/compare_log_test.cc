// Flight-log column mappings (compare_log.h): --columns on small tables (value = column *
// scale + offset, exactly), the alignment options, and bad mappings, empty logs and time
// going back named with the log and the line.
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

CsvTable log_table(const std::vector<std::string>& names, const std::vector<std::vector<double>>& rows) {
  return testing::csv_table("log.csv", names, rows);
}

std::string error_of(const CsvTable& log, const std::string& columns) {
  try {
    flight_log(log, columns);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Powers of two as scales and offsets with few bits, so every product and sum is exact.
TEST(LogColumns, EachStateIsItsColumnTimesTheScalePlusTheOffset) {
  const CsvTable log = log_table({"time_ms", "alt", "alt-m", "pitch*2"},
                                 {{1000, 3, 10, 0.5}, {1250, 4, 12, 0.75}});
  const FlightLog f = flight_log(log, "t=time_ms*0.001, pz=alt-m*0.5-1.25 ,theta=pitch*2*-4+0.5,vz=alt");
  ASSERT_EQ(f.samples.t.size(), 2u);
  EXPECT_EQ(f.samples.t[1], 1.25);
  EXPECT_EQ(f.samples.x[0][state::kPz], 10 * 0.5 - 1.25);   // the longest header name: alt-m
  EXPECT_EQ(f.samples.x[1][state::kTheta], 0.75 * -4 + 0.5);  // a column name holding '*'
  EXPECT_EQ(f.samples.x[1][state::kVz], 4.0);
  const std::array<bool, kStateDim> mapped{false, true, false, true, true, false};
  EXPECT_EQ(f.mapped, mapped);
  // A header name that is a prefix of another: the remainder decides ("alt" then "-2").
  EXPECT_EQ(flight_log(log, "t=time_ms,pz=alt-2").samples.x[0][state::kPz], 1.0);
}

TEST(LogColumns, BadMappingsAreOneLineErrorsNamingTheLogAndTheMapping) {
  const CsvTable log = log_table({"time_ms", "alt"}, {{0, 1}, {10, 2}});
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"t=time_ms,pzz=alt", "log.csv: --columns 'pzz=alt': 'pzz' is not a state name (one of t, px"},
      {"t=time_ms,pz=altitude", "log.csv:1: missing column 'altitude' (--columns 'pz=altitude')"},
      {"t=time_ms,pz=alt*", "log.csv: --columns 'pz=alt*': expected NAME=COLUMN[*SCALE]"},
      {"t=time_ms,pz=alt*0", "log.csv: --columns 'pz=alt*0': expected"},
      {"t=time_ms,pz=alt+x", "log.csv: --columns 'pz=alt+x': expected"},
      {"t=time_ms,pz=alt++1", "log.csv: --columns 'pz=alt++1': expected"},
      {"t=time_ms,pz", "log.csv: --columns 'pz': expected"},
      {"t=time_ms,,pz=alt", "log.csv: --columns '': expected"},
      {"t=time_ms,pz=alt,pz=alt*2", "log.csv: --columns 'pz=alt*2': 'pz' is mapped twice"},
      {"pz=alt", "log.csv: --columns 'pz=alt': needs the time, t=COLUMN"},
      {"t=time_ms", "log.csv: --columns 't=time_ms': maps no state"},
  };
  for (const auto& [columns, message] : cases) {
    const std::string e = error_of(log, columns);
    EXPECT_EQ(e.rfind(message, 0), 0u) << columns << " gave: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(LogColumns, EmptyLogsAndTimeGoingBackNameTheLine) {
  EXPECT_EQ(error_of(log_table({"time_ms", "alt"}, {}), "t=time_ms,pz=alt"),
            "log.csv:2: empty log: a header and no samples");
  const CsvTable back = log_table({"time_ms", "alt"}, {{0, 1}, {10, 2}, {10, 3}});
  EXPECT_EQ(error_of(back, "t=time_ms*0.5,pz=alt"),
            "log.csv:4: column 'time_ms': t = 5 s is not after the previous line's t = 5 s");
}

TEST(LogAlignOptions, IgnitionTouchdownOrSeconds) {
  EXPECT_EQ(parse_log_align("ignition").mode, LogAlign::kIgnition);
  EXPECT_EQ(parse_log_align("touchdown").mode, LogAlign::kTouchdown);
  EXPECT_EQ(parse_log_align("-0.37").offset_s, -0.37);
  EXPECT_EQ(parse_log_align("-0.37").mode, LogAlign::kGiven);
  for (const char* bad : {"", "0.3s", "ignite", "nan"})
    EXPECT_THROW(parse_log_align(bad), InputError) << bad;
}

}  // namespace
}  // namespace unthrottled::compare_log_test
