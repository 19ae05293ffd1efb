// Campaigns under mpirun: Monte Carlo (open-loop, guided and spatial), a Floquet sweep and a
// landing-window grid (planar and spatial) give the same bytes for 1, 2, 3 ranks (any
// --threads) as the plain single-thread run; a campaign stopped by SIGTERM part-way (plain,
// and every rank of an MPI job) resumes to the same files with no chunk lost or counted
// twice; a failing rank ends the job non-zero with its message, no hang.
// Every mpirun is bounded by `timeout`, so a hang fails the test instead of blocking CI.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_support.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;

const std::string kBinary = UNTHROTTLED_BINARY;
const std::string kDispersed = "scenarios/paper_landing_dispersed.yaml";


// mpirun bounded in time; in a sanitizer build, Open MPI's own leaks are suppressed.
std::string mpirun(int ranks) {
  return "env LSAN_OPTIONS=suppressions='" UNTHROTTLED_SOURCE_DIR "/tests/lsan_openmpi.supp':"
         "fast_unwind_on_malloc=0:print_suppressions=0 timeout -k 5 120 mpirun --allow-run-as-root --oversubscribe -n " +
         std::to_string(ranks) + " ";
}

// Runs a shell command from the source directory, capturing stdout and stderr.
CommandResult run(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen(("cd '" UNTHROTTLED_SOURCE_DIR "' && " + command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

int chunk_files(const std::string& dir) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir + "/chunks", ec))
    n += e.path().filename().string().rfind("chunk_", 0) == 0 &&
         e.path().filename().string().find(".tmp.") == std::string::npos;
  return n;
}

// Every process below `pid` (children of any of its threads, recursively).
std::vector<pid_t> descendants(pid_t pid) {
  std::vector<pid_t> all;
  std::error_code ec;
  for (const auto& task : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    std::ifstream list(task.path() / "children");
    for (pid_t child; list >> child;) {
      all.push_back(child);
      for (pid_t below : descendants(child)) all.push_back(below);
    }
  }
  return all;
}

// Starts `command` (exec'd by sh, so the pid is the command's), waits until DIR holds
// `chunks` chunk files, sends SIGTERM to it (or to the ranks below timeout and mpirun) and
// returns its exit status (-2: it ended first, -3: nothing to signal); output goes to `log`.
int stop_after_chunks(const std::string& command, const std::string& dir, int chunks, bool children,
                      const std::string& log) {
  const std::string shell = "cd '" UNTHROTTLED_SOURCE_DIR "' && exec " + command + " > '" + log + "' 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", shell.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int status = 0;
  while (chunk_files(dir) < chunks && std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return -2;  // ended before it could be stopped
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  int signalled = 0;
  if (children) {  // the ranks: every unthrottled process below timeout and mpirun
    for (pid_t rank : descendants(pid)) {
      std::ifstream comm("/proc/" + std::to_string(rank) + "/comm");
      std::string name;
      if (comm >> name && name == "unthrottled") signalled += kill(rank, SIGTERM) == 0;
    }
  } else {
    signalled += kill(pid, SIGTERM) == 0;
  }
  waitpid(pid, &status, 0);
  if (signalled == 0) return -3;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs the Monte Carlo campaign `args` (ending in --out) on one thread into dir/plain and
// under mpirun on each of `ranks` (with threads_of(ranks) threads each) into dir/nR: the same
// runs.csv and summary.json, and rank 0 alone reports.
void expect_same_montecarlo_files(const std::string& dir, const std::string& args,
                                  std::initializer_list<int> ranks, int (*threads_of)(int)) {
  const CommandResult plain = run("'" + kBinary + "'" + args + dir + "/plain --threads 1");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const std::string csv = testing::read_file(dir + "/plain/runs.csv");
  const std::string summary = testing::read_file(dir + "/plain/summary.json");
  for (int n : ranks) {
    const std::string out = dir + "/n" + std::to_string(n);
    const CommandResult r = run(mpirun(n) + "'" + kBinary + "'" + args + out + " --threads " +
                                std::to_string(threads_of(n)));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(testing::read_file(out + "/runs.csv"), csv) << n << " ranks";
    EXPECT_EQ(testing::read_file(out + "/summary.json"), summary) << n << " ranks";
    std::string expected = plain.output;  // rank 0 alone reports, as the plain run
    const std::string plain_dir = "-> " + dir + "/plain";
    const std::size_t at = expected.find(plain_dir);
    ASSERT_NE(at, std::string::npos) << plain.output;
    expected.replace(at, plain_dir.size(), "-> " + out);
    EXPECT_EQ(r.output, expected) << "rank 0 alone reports";
  }
}

TEST(CampaignMpi, MonteCarloSameBytesForAnyRankAndThreadCount) {
  const testing::TempDir temp("montecarlo");
  const std::string dir = temp.str();
  const std::string args = " montecarlo " + kDispersed + " --runs 240 --seed 3 --chunk 16 --out ";
  expect_same_montecarlo_files(dir, args, {1, 2, 3}, [](int ranks) { return ranks == 3 ? 2 : 1; });
  EXPECT_NE(testing::read_file(dir + "/plain/runs.csv").find("\n239,"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/plain/chunks"));  // removed once the files are in place
}

// The spatial campaign (its draws and flights the spatial model's) on any rank count.
TEST(CampaignMpi, SpatialMonteCarloSameBytesForAnyRankCount) {
  const testing::TempDir temp("spatial");
  const std::string dir = temp.str();
  const std::string args =
      " montecarlo scenarios/spatial_landing_dispersed.yaml --runs 24 --seed 4 --chunk 4 --out ";
  expect_same_montecarlo_files(dir, args, {2, 3}, [](int) { return 1; });
  EXPECT_NE(testing::read_file(dir + "/plain/runs.csv").find(",py,"), std::string::npos);
}

// The spatial guided campaign: each run's re-plans on whichever rank flies it.
TEST(CampaignMpi, SpatialGuidedMonteCarloSameBytesForAnyRankCount) {
  const testing::TempDir temp("spatial_guided");
  const std::string dir = temp.str();
  const std::string args =
      " montecarlo scenarios/spatial_landing_guided.yaml --runs 4 --seed 4 --chunk 1 --out ";
  expect_same_montecarlo_files(dir, args, {2}, [](int) { return 1; });
  EXPECT_NE(testing::read_file(dir + "/plain/runs.csv").find(",py,"), std::string::npos);
  EXPECT_NE(testing::read_file(dir + "/plain/summary.json").find("\"law\": \"guided\""), std::string::npos);
}

// The spatial solid-motor guided campaign: each run's ignition fit and re-plans of the burn
// on whichever rank flies it.
TEST(CampaignMpi, SpatialSolidGuidedMonteCarloSameBytesForAnyRankCount) {
  const testing::TempDir temp("spatial_solid_guided");
  const std::string dir = temp.str();
  // The shipped scenario made cheap to fly (its runs cost ~12 s each): 20 planner segments,
  // re-plans at 2 Hz on 10 segments within 30 iterations; seed 7's runs re-plan 4 and 5 times.
  const std::string scenario = testing::scenario_edited(
      temp, "spatial_solid_landing_guided.yaml",
      {{"  segments: 60", "  segments: 20"},
       {"  rate_hz: 4 ", "  rate_hz: 2 "},
       {"  segments: 20\n  max_iterations: 80", "  segments: 10\n  max_iterations: 30"}},
      "solid_guided.yaml");
  const std::string args = " montecarlo '" + scenario + "' --runs 2 --seed 7 --chunk 1 --out ";
  expect_same_montecarlo_files(dir, args, {2}, [](int) { return 1; });
  EXPECT_NE(testing::read_file(dir + "/plain/runs.csv").find(",ignition_delay_s,"), std::string::npos);
  EXPECT_NE(testing::read_file(dir + "/plain/summary.json").find("\"law\": \"guided\""), std::string::npos);
}

TEST(CampaignMpi, FloquetSweepSameBytesForAnyRankCount) {
  const testing::TempDir temp("sweep");
  const std::string dir = temp.str();
  const std::string args = " floquet scenarios/paper_landing.yaml --sweep 0.5:3:0.25 --json --out ";
  const CommandResult plain = run("'" + kBinary + "'" + args + dir + "/plain.csv --threads 1");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const std::string csv = testing::read_file(dir + "/plain.csv");
  ASSERT_NE(csv.find("\n3,1,"), std::string::npos) << csv;
  for (int ranks : {1, 2, 3}) {
    const std::string out = dir + "/n" + std::to_string(ranks) + ".csv";
    const CommandResult r = run(mpirun(ranks) + "'" + kBinary + "'" + args + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(testing::read_file(out), csv) << ranks << " ranks";
    EXPECT_EQ(r.output, plain.output) << ranks << " ranks";
  }
}

// Guided flights re-plan in flight; what they do depends on the configured latency only, so
// the campaign's files are the same whichever rank flies a run.
TEST(CampaignMpi, GuidedMonteCarloSameBytesForAnyRankCount) {
  const testing::TempDir temp("guided");
  const std::string dir = temp.str();
  const std::string args =
      " montecarlo scenarios/paper_landing_guided.yaml --runs 6 --seed 42 --chunk 1 --out ";
  expect_same_montecarlo_files(dir, args, {2, 3}, [](int) { return 1; });
  const std::string csv = testing::read_file(dir + "/plain/runs.csv");
  EXPECT_NE(csv.find("replans,replan_failures"), std::string::npos) << csv;
  const std::string summary = testing::read_file(dir + "/plain/summary.json");
  EXPECT_NE(summary.find("\"law\": \"guided\""), std::string::npos) << summary;
}

// The window of `scenario` (a solid-motor scenario file in scenarios/) on a 5 x 5 grid: the
// same window.csv and window.json for 2 and 3 ranks as for a plain run.
void expect_window_same_bytes_for_any_rank_count(const std::string& scenario) {
  const testing::TempDir temp("window");
  const std::string dir = temp.str();
  // The scenario on a 5 x 5 grid, its motor file named absolutely.
  std::string yaml = testing::read_file(UNTHROTTLED_SOURCE_DIR "/scenarios/" + scenario);
  auto set = [&yaml](const std::string& from, const std::string& to) {
    const std::size_t at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  set("file: ../data/motors/", "file: " UNTHROTTLED_SOURCE_DIR "/data/motors/");
  set("ignition_points: 41", "ignition_points: 5");
  set("thrust_points: 41", "thrust_points: 5");
  std::ofstream(dir + "/window.yaml") << yaml;
  const std::string args = " window " + dir + "/window.yaml --out ";
  const CommandResult plain = run("'" + kBinary + "'" + args + dir + "/plain --threads 1");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const std::string csv = testing::read_file(dir + "/plain/window.csv");
  const std::string json = testing::read_file(dir + "/plain/window.json");
  ASSERT_NE(csv.find("\nplain,"), std::string::npos) << csv;
  // 25 cells in chunks of 4: 7 chunks, shared unevenly by 2 and by 3 ranks.
  for (int ranks : {2, 3}) {
    const std::string out = dir + "/n" + std::to_string(ranks);
    const CommandResult r = run(mpirun(ranks) + "'" + kBinary + "'" + args + out + " --chunk 4");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(testing::read_file(out + "/window.csv"), csv) << ranks << " ranks";
    EXPECT_EQ(testing::read_file(out + "/window.json"), json) << ranks << " ranks";
  }
}

TEST(CampaignMpi, WindowGridSameBytesForAnyRankCount) {
  expect_window_same_bytes_for_any_rank_count("solid_landing.yaml");
}

TEST(CampaignMpi, SpatialWindowGridSameBytesForAnyRankCount) {
  expect_window_same_bytes_for_any_rank_count("spatial_solid_landing.yaml");
}

// Kills a campaign after a few chunks, resumes it, compares with the uninterrupted files.
void stop_and_resume(const std::string& name, const std::string& launcher, bool children,
                     const std::string& resume_launcher) {
  const testing::TempDir temp(name);
  const std::string dir = temp.str();
  // 50 chunks of 10 runs: stopped after 3, far from the end.
  const std::string args = " montecarlo " + kDispersed + " --runs 500 --seed 5 --chunk 10 ";
  const CommandResult whole = run("'" + kBinary + "'" + args + "--out " + dir + "/whole --threads 2");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const std::string out = dir + "/stopped";
  const int code = stop_after_chunks(launcher + "'" + kBinary + "'" + args + "--threads 1 --out " + out,
                                     out, 3, children, dir + "/stopped.log");
  const std::string log = testing::read_file(dir + "/stopped.log");
  ASSERT_NE(code, 0) << log;
  ASSERT_NE(code, -2) << "finished before SIGTERM: " << log;
  ASSERT_NE(code, -3) << "no process to send SIGTERM to: " << log;
  if (!children) {
    EXPECT_EQ(code, 128 + SIGTERM) << log;
  }
  const int committed = chunk_files(out);
  EXPECT_GE(committed, 3);
  EXPECT_LT(committed, 50) << "stopped part-way";
  EXPECT_NE(log.find("stopped by SIGTERM after committing " + std::to_string(10 * committed) +
                     " of 500 items; continue with --resume " + out),
            std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(out + "/runs.csv"));
  const CommandResult resumed = run(resume_launcher + "'" + kBinary + "'" + args + "--resume " + out);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(testing::read_file(out + "/runs.csv"), testing::read_file(dir + "/whole/runs.csv"));
  EXPECT_EQ(testing::read_file(out + "/summary.json"), testing::read_file(dir + "/whole/summary.json"));
  EXPECT_FALSE(fs::exists(out + "/chunks"));
}

TEST(CampaignMpi, PlainRunStoppedBySigtermResumesToTheSameFiles) {
  stop_and_resume("stop_plain", "", false, mpirun(2));
}

TEST(CampaignMpi, RanksStoppedBySigtermResumeToTheSameFiles) {
  stop_and_resume("stop_ranks", mpirun(2), true, mpirun(3));
}

TEST(CampaignMpi, ResumeRefusesAnotherCampaign) {
  const testing::TempDir temp("refuse");
  const std::string dir = temp.str();
  fs::create_directories(dir + "/chunks");
  std::ofstream(dir + "/chunks/manifest.json")
      << R"({"format": 1, "job": "montecarlo", "fields": {"scenario": "0123456789abcdef", "seed": "1"},)"
      << R"( "items": 100, "chunk_items": 10})" << "\n";
  const CommandResult r =
      run(mpirun(2) + "'" + kBinary + "' montecarlo " + kDispersed + " --runs 100 --resume " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unthrottled: --resume " + dir + ": the campaign there has scenario "
                          "0123456789abcdef"),
            std::string::npos)
      << r.output;
}

TEST(CampaignMpi, FailingRankEndsTheJobWithItsMessage) {
  const testing::TempDir temp("failing");
  const std::string dir = temp.str();
  const CommandResult r = run(mpirun(1) + "'" + kBinary + "' montecarlo " + kDispersed +
                              " --runs 200 --out " + dir + " : -n 1 '" + kBinary +
                              "' montecarlo " + dir + "/missing.yaml --runs 200 --out " + dir);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.exit_code, 124) << "hung (killed by timeout): " << r.output;
  EXPECT_NE(r.output.find("unthrottled: rank 1 of 2: " + dir + "/missing.yaml"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/runs.csv"));
  // Ranks given different campaigns (another seed) are refused by every rank alike.
  const CommandResult mixed = run(mpirun(1) + "'" + kBinary + "' montecarlo " + kDispersed +
                                  " --runs 200 --out " + dir + " : -n 1 '" + kBinary + "' montecarlo " +
                                  kDispersed + " --runs 200 --seed 9 --out " + dir);
  EXPECT_NE(mixed.exit_code, 0) << mixed.output;
  EXPECT_NE(mixed.output.find("rank 1 runs another campaign than rank 0"), std::string::npos)
      << mixed.output;
}

}  // namespace
}  // namespace unthrottled
