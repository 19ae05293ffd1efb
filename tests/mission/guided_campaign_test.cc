// A guided Monte Carlo campaign writes the same bytes for any thread count.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "test_support.h"

namespace {

std::string run_campaign(const std::string& dir, int threads) {
  const std::string command = std::string(UNTHROTTLED_BINARY) + " montecarlo " +
                              UNTHROTTLED_SOURCE_DIR + "/scenarios/paper_landing_guided.yaml" +
                              " --runs 4 --seed 42 --threads " + std::to_string(threads) +
                              " --out " + dir + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return dir;
}

TEST(GuidedCampaign, SameBytesForOneAndTwoThreads) {
  const std::string base = (std::filesystem::temp_directory_path() /
                            ("guided_campaign_" + std::to_string(::getpid()))).string();
  const std::string one = run_campaign(base + "_1", 1);
  const std::string two = run_campaign(base + "_2", 2);
  const std::string runs = unthrottled::testing::read_file(one + "/runs.csv");
  EXPECT_NE(runs.find("replans,replan_failures"), std::string::npos);
  EXPECT_EQ(runs, unthrottled::testing::read_file(two + "/runs.csv"));
  const std::string summary = unthrottled::testing::read_file(one + "/summary.json");
  EXPECT_NE(summary.find("\"law\": \"guided\""), std::string::npos);
  EXPECT_EQ(summary, unthrottled::testing::read_file(two + "/summary.json"));
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(two);
}

}  // namespace
