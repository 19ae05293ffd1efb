// The `guidance:` section is validated like the others: FILE:LINE: guidance.key: bound.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "test_support.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {
namespace {

// paper_landing_guided.yaml with `from` replaced by `to`, written to a private file.
std::string variant(const std::string& from, const std::string& to) {
  std::string text = testing::read_file(UNTHROTTLED_SOURCE_DIR "/scenarios/paper_landing_guided.yaml");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("guidance_" + std::to_string(::getpid()) + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    load_scenario(path);
  } catch (const InputError& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "";
}

TEST(ScenarioGuidance, ShippedScenarioReadsItsSection) {
  const Scenario s = load_scenario(UNTHROTTLED_SOURCE_DIR "/scenarios/paper_landing_guided.yaml");
  ASSERT_TRUE(s.guidance.has_value());
  EXPECT_DOUBLE_EQ(s.guidance->rate_hz, 2.0);
  EXPECT_DOUBLE_EQ(s.guidance->latency, 0.05);
  EXPECT_EQ(s.guidance->segments, 20);
}

TEST(ScenarioGuidance, OutOfRangeKeysNameFileLineKeyAndBound) {
  const std::string rate = error_of(variant("rate_hz: 2 ", "rate_hz: -1 "));
  EXPECT_NE(rate.find("guidance.rate_hz"), std::string::npos) << rate;
  EXPECT_NE(rate.find("(0, 100]"), std::string::npos) << rate;
  EXPECT_NE(rate.find(".yaml:"), std::string::npos) << rate;
  const std::string segments = error_of(variant("segments: 20", "segments: 2.5"));
  EXPECT_NE(segments.find("guidance.segments"), std::string::npos) << segments;
  const std::string unknown = error_of(variant("latency_s: 0.05", "latency_s: 0.05\n  lag: 1"));
  EXPECT_NE(unknown.find("guidance.lag"), std::string::npos) << unknown;
}

}  // namespace
}  // namespace unthrottled
