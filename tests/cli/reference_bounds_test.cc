// Every planned reference keeps, at every sample, the input bounds the plan holds at its
// collocation points: dT in [dT_min(T), 0] and A(dT) + |delta_bar| <= delta_max, for the
// nominal thrust T at the sample (a motor's T(t), written in the T column). Checked on the
// reference.csv that `plan` writes for every shipped scenario with a planner section, planar
// or spatial (|delta_bar| the 2-norm of the two mean angles; the one meant to be infeasible
// must fail instead). A(dT) is the amplitude the oscillatory law
// commands for dT (sim/thrust_factor.h), the definition of the coupling itself.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;
using testing::kSource;

// reference.csv as columns by name.
std::map<std::string, std::vector<double>> read_columns(const std::string& text) {
  std::istringstream in(text);
  std::string line, name;
  std::getline(in, line);
  std::vector<std::string> names;
  std::istringstream header(line);
  while (std::getline(header, name, ',')) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t c = 0; c < names.size() && std::getline(row, cell, ','); ++c)
      columns[names[c]].push_back(std::stod(cell));
  }
  return columns;
}

std::vector<std::string> scenarios_with_planner() {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(kSource + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string text = testing::read_file(entry.path().string());
    if (text.find("\nplanner:") != std::string::npos) out.push_back(entry.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Round-trip printing of the CSV leaves the values exact; the bounds hold to rounding of
// |delta_bar| + A (1e-16 rad); 1e-9 is the requirement.
constexpr double kTolerance = 1e-9;

TEST(PlannerReferenceBounds, EverySampleOfEveryShippedPlanKeepsTheInputBounds) {
  const std::vector<std::string> names = scenarios_with_planner();
  ASSERT_GE(names.size(), 6u);
  for (const std::string& name : names) {
    const fs::path dir = fs::temp_directory_path() /
                         ("reference_bounds_" + std::to_string(getpid()) + "_" + name);
    fs::remove_all(dir);
    const auto r = testing::run_unthrottled("plan scenarios/" + name + ".yaml --out " + dir.string());
    if (name == "infeasible") {
      EXPECT_EQ(r.exit_code, 3) << r.output;
      continue;
    }
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.output;
    const Scenario s = load_scenario(kSource + "/scenarios/" + name + ".yaml");
    const Vehicle& v = s.vehicle;
    const ThrustFactorModel model = s.controller.thrust_factor_model;
    auto columns = read_columns(testing::read_file((dir / "reference.csv").string()));
    const std::vector<double>& t = columns["t"];
    // A spatial plan's mean deflection is |(delta_bar_1, delta_bar_2)| (the cone's coupling).
    if (columns.count("delta_bar_1"))
      for (std::size_t i = 0; i < columns["t"].size(); ++i)
        columns["delta_bar"].push_back(std::hypot(columns["delta_bar_1"][i], columns["delta_bar_2"][i]));
    const std::vector<double>& delta_bar = columns["delta_bar"];
    const std::vector<double>& dT = columns["dT"];
    const std::vector<double>& amplitude = columns["A"];
    const bool motor = columns.count("T") > 0;
    ASSERT_GT(t.size(), 100u) << name;
    double worst_coupling = -1.0, worst_dT = -1.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double thrust = motor ? columns["T"][i] : v.thrust;
      if (!(thrust > 0.0)) {  // a motor not lit: dT_min = 0, A = 0
        EXPECT_EQ(dT[i], 0.0) << name << " t = " << t[i];
        EXPECT_LE(std::abs(delta_bar[i]), v.delta_max) << name << " t = " << t[i];
        continue;
      }
      const double dT_min = thrust_increment_min(thrust, v.delta_max, model);
      worst_dT = std::max({worst_dT, dT[i], dT_min - dT[i]});
      EXPECT_LE(dT[i], kTolerance) << name << " t = " << t[i];
      EXPECT_GE(dT[i], dT_min - kTolerance) << name << " t = " << t[i];
      const double a = oscillation_amplitude(dT[i], thrust, model);
      EXPECT_NEAR(amplitude[i], a, 1e-12) << name << " t = " << t[i];
      worst_coupling = std::max(worst_coupling, a + std::abs(delta_bar[i]) - v.delta_max);
      EXPECT_LE(a + std::abs(delta_bar[i]), v.delta_max + kTolerance) << name << " t = " << t[i];
    }
    std::printf("%s: %zu samples, max(A + |delta_bar| - delta_max) = %.3e rad, max dT bound excess %.3e N\n",
                name.c_str(), t.size(), worst_coupling, worst_dT);
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace unthrottled
