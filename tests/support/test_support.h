// Shared test helpers: a central-difference derivative checker, reading a file whole, a
// private temporary folder per test, and a way to run the program and capture its exit code
// and output.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <Eigen/Core>

#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace unthrottled::testing {

/// The source tree (scenarios/, data/), for the files the tests read.
inline const std::string kSource = UNTHROTTLED_SOURCE_DIR;

/// Radians per degree.
inline constexpr double kDeg = std::numbers::pi / 180.0;

/// Central-difference Jacobian of f: R^n -> R^m at x, with step h * max(1, |x_i|).
inline Eigen::MatrixXd numerical_jacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    double h = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd j(f0.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double step = h * std::max(1.0, std::abs(x[i]));
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += step;
    xm[i] -= step;
    j.col(i) = (f(xp) - f(xm)) / (2.0 * step);
  }
  return j;
}

/// max |a - b| / max(1, max |b|): the relative error used by derivative checks.
inline double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

/// A measured figure for a test's XML report (RecordProperty; --gtest_output=xml), e.g. 2.1e-13.
inline std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", value);
  return text;
}

/// The whole content of a file (bytes as stored; empty if it cannot be read).
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A CSV file's rows as text cells, the header first (no quoting: the program's files).
inline std::vector<std::vector<std::string>> csv_cells(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string>& row = rows.emplace_back();
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(cell);
  }
  return rows;
}

/// The index of `name` in a CSV header row (header.size() when absent).
inline std::size_t csv_column(const std::vector<std::string>& header, const std::string& name) {
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

/// A new, empty folder under the system temporary directory, made by mkdtemp (so unique
/// among every process on the machine: concurrent test runs of several build trees never
/// share one), named after the running test; removed with its content when destroyed.
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "") {
    std::string name = "unthrottled_";
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
      name += std::string(info->test_suite_name()) + "_" + info->name() + "_";
    if (!tag.empty()) name += tag + "_";
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
    std::string pattern = (std::filesystem::temp_directory_path() / (name + "XXXXXX")).string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

/// scenarios/paper_landing_min_time.yaml with `line` (e.g. "linear_solver: mumps") added to
/// its planner section, written into `dir` as `name`; the file's path.
inline std::string min_time_scenario_with(const TempDir& dir, const std::string& name,
                                          const std::string& line) {
  std::ifstream in(kSource + "/scenarios/paper_landing_min_time.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string anchor = "  initial_guess: lqr";
  if (s.find(anchor) == std::string::npos) throw std::runtime_error("no '" + anchor + "' in the min-time scenario");
  s.insert(s.find(anchor), "  " + line + "\n");
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << s;
  return path.string();
}

/// scenarios/`base` with "  `line`" added as the first key of its top-level `section` and
/// its motor file (if any) made absolute, written into `dir` as `name`; the file's path.
inline std::string scenario_with(const TempDir& dir, const std::string& base, const std::string& section,
                                 const std::string& line, const std::string& name) {
  std::string s = read_file(kSource + "/scenarios/" + base);
  const std::string relative = "file: ../data/motors/";
  if (const auto at = s.find(relative); at != std::string::npos)
    s.replace(at, relative.size(), "file: " + kSource + "/data/motors/");
  const std::size_t at = s.find("\n" + section + ":");
  if (at == std::string::npos) throw std::runtime_error("no section '" + section + "' in " + base);
  s.insert(s.find('\n', at + 1) + 1, "  " + line + "\n");
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << s;
  return path.string();
}

/// scenarios/`base` with each `edits` pair's first text replaced by its second (each must
/// occur) and its motor file (if any) made absolute, written into `dir` as `name`; the path.
inline std::string scenario_edited(const TempDir& dir, const std::string& base,
                                   const std::vector<std::pair<std::string, std::string>>& edits,
                                   const std::string& name) {
  std::string s = read_file(kSource + "/scenarios/" + base);
  const std::string relative = "file: ../data/motors/";
  if (const auto at = s.find(relative); at != std::string::npos)
    s.replace(at, relative.size(), "file: " + kSource + "/data/motors/");
  for (const auto& [from, to] : edits) {
    const std::size_t at = s.find(from);
    if (at == std::string::npos) throw std::runtime_error("no '" + from + "' in " + base);
    s.replace(at, from.size(), to);
  }
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << s;
  return path.string();
}

/// load_scenario-style `load(path)` throws, its message naming `key` and containing `says`.
template <class Load>
inline void expect_load_error(Load&& load, const std::string& path, const std::string& key,
                              const std::string& says) {
  try {
    load(path);
    ADD_FAILURE() << "no error for " << key << " in " << path;
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `unthrottled ARGS` from the source directory, capturing stdout+stderr.
inline CommandResult run_unthrottled(const std::string& args) {
  const std::string command = std::string("cd '") + UNTHROTTLED_SOURCE_DIR + "' && '" +
                              UNTHROTTLED_BINARY + "' " + args + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace unthrottled::testing
