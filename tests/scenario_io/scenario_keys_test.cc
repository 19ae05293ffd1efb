// The scenario key table against the loader: every bound the table states is enforced (a
// value just outside it is refused, naming the key and the value); every allowed word is
// understood; absent keys take the defaults of the library structs; a key the table does
// not describe cannot be read; every key is bound to a field or read in context (the docs
// against `scenario-keys`: tests/cli/scenario_keys_test.cc).
#include <gtest/gtest.h>

#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "test_support.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_keys.h"
#include "unthrottled/scenario/yaml_reader.h"

namespace unthrottled {
namespace {
namespace fs = std::filesystem;

using testing::kSource;

// A scenario file built from a shipped one with some keys set (dotted paths) or removed.
class KeyInjection : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("unthrottled_keys_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(kSource + "/data/motors/AeroTech_G25.eng", dir_ / "AeroTech_G25.eng");
  }
  void TearDown() override { fs::remove_all(dir_); }

  static YAML::Node base_for(const ScenarioKey& k) {
    if (k.section.rfind("guidance", 0) == 0 || k.path() == "guidance")
      return YAML::LoadFile(kSource + "/scenarios/paper_landing_guided.yaml");
    if (k.section.rfind("spatial", 0) == 0 || k.path() == "spatial")
      return YAML::LoadFile(kSource + "/scenarios/spatial_landing.yaml");
    const bool motor = k.section == "motor" || k.section == "window" || k.section == "window.touchdown" ||
                       k.name.rfind("ignition_time_", 0) == 0 || k.name == "burnout_margin_s" ||
                       k.name == "thrust_smoothing_s";
    YAML::Node root = YAML::LoadFile(kSource + (motor ? "/scenarios/solid_landing.yaml"
                                                       : "/scenarios/paper_landing_dispersed.yaml"));
    if (motor) {
      root["motor"]["file"] = "AeroTech_G25.eng";
      root["window"]["ignition_points"] = 3;
    } else {
      const YAML::Node planner = YAML::LoadFile(kSource + "/scenarios/paper_landing_min_time.yaml")["planner"];
      root["planner"] = planner;
      root["tracking"]["gains"] = "constant";
      root["controller"]["integral"]["weights"] = std::vector<double>{1, 1};
    }
    if (k.name == "time_weight" || k.name == "effort_weight") root["planner"]["objective"] = "weighted_sum";
    if (k.name == "centering_weight") root["planner"]["objective"] = "centered";
    if (k.name == "final_time_s") {
      root["planner"].remove("tf_min_s");
      root["planner"].remove("tf_max_s");
    }
    return root;
  }

  static void set(YAML::Node root, const ScenarioKey& k, const YAML::Node& value) {
    std::vector<std::string> parts;
    std::stringstream in(k.section);
    for (std::string p; std::getline(in, p, '.');) parts.push_back(p);
    std::vector<YAML::Node> chain{root};
    for (const std::string& p : parts) chain.push_back(chain.back()[p]);
    chain.back()[k.name] = value;
  }

  std::string write(const YAML::Node& root) {
    const std::string path = (dir_ / "s.yaml").string();
    std::ofstream(path) << YAML::Dump(root) << "\n";
    return path;
  }

  fs::path dir_;
};

// A value just outside the bound: the bound itself where it is excluded, else one beyond.
double outside(const KeyBound& b) {
  switch (b.kind) {
    case KeyBound::Kind::kAbove: return b.lo;
    case KeyBound::Kind::kAtLeast: return b.lo - 1.0;
    case KeyBound::Kind::kOpen: return b.hi;
    case KeyBound::Kind::kClosed: return b.hi + 1.0;
    case KeyBound::Kind::kOpenClosed: return b.hi + 1.0;
    case KeyBound::Kind::kNone: break;
  }
  return 0.0;
}

TEST_F(KeyInjection, EveryStatedBoundIsEnforced) {
  int checked = 0;
  for (const ScenarioKey& k : scenario_keys()) {
    const bool bounded = k.bound.kind != KeyBound::Kind::kNone &&
                         (k.type == KeyType::kNumber || k.type == KeyType::kInteger ||
                          k.type == KeyType::kNumbers);
    const bool chosen = !k.choices.empty();
    if (!bounded && !chosen) continue;
    YAML::Node root = base_for(k);
    std::string expected;
    if (k.type == KeyType::kInteger) {  // a fraction inside the range, and a whole number beyond it
      for (double bad : {k.bound.lo + 0.5, k.bound.hi + 1.0}) {
        set(root, k, YAML::Node(bad));
        try {
          load_scenario(write(root));
          ADD_FAILURE() << k.path() << " = " << bad << " was accepted";
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find(k.path() + ": = " + format_number(bad) + " must be a whole number"),
                    std::string::npos) << e.what();
        }
      }
      ++checked;
      continue;
    }
    if (chosen) {
      set(root, k, YAML::Node("bogus"));
      expected = k.path() + ": 'bogus' is not one of ";
    } else if (k.type == KeyType::kNumbers) {
      std::vector<double> v(k.count, outside(k.bound) + 2.0);  // inside: beyond a lower bound
      if (k.bound.kind == KeyBound::Kind::kClosed) v.assign(k.count, k.bound.lo);
      v.back() = outside(k.bound);
      set(root, k, YAML::Node(v));
      expected = k.path() + ": entry " + std::to_string(k.count) + " = " + format_number(v.back());
    } else {
      set(root, k, YAML::Node(outside(k.bound)));
      expected = k.path() + ": = " + format_number(outside(k.bound));
    }
    try {
      load_scenario(write(root));
      ADD_FAILURE() << k.path() << ": the value outside its bound was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << expected << "\n" << e.what();
    }
    ++checked;
  }
  EXPECT_GT(checked, 95);  // every bounded or worded key of the table (more than 95)
}

TEST_F(KeyInjection, EveryAllowedWordIsUnderstood) {
  for (const ScenarioKey& k : scenario_keys()) {
    for (const std::string& word : k.choices) {
      YAML::Node root = base_for(k);
      set(root, k, YAML::Node(word));
      // Some words need other keys (initial_guess: file needs a file): an InputError is a
      // fair answer, a word the loader does not handle (std::logic_error) is not.
      try {
        load_scenario(write(root));
      } catch (const InputError&) {
      } catch (const std::logic_error& e) {
        ADD_FAILURE() << k.path() << ": " << word << ": " << e.what();
      }
    }
  }
}

TEST_F(KeyInjection, AbsentKeysTakeTheLibraryDefaults) {
  YAML::Node root = YAML::LoadFile(kSource + "/scenarios/paper_landing.yaml");
  for (const char* section : {"planner", "tracking", "dispersions", "window", "guidance"})
    root[section] = YAML::Node(YAML::NodeType::Map);
  root["vehicle"].remove("gravity");
  root["controller"].remove("Q");
  root["controller"].remove("R");
  root["controller"].remove("thrust_factor");
  root["simulation"].remove("steps_per_period");
  root["simulation"].remove("models");
  const Scenario s = load_scenario(write(root));
  const PlannerSettings p;
  const PlannerSettings& q = *s.planner;
  EXPECT_EQ(q.segments, p.segments);
  EXPECT_EQ(q.transcription, p.transcription);
  EXPECT_EQ(q.objective, p.objective);
  EXPECT_EQ(q.tf_min, p.tf_min);
  EXPECT_EQ(q.tf_max, p.tf_max);
  EXPECT_EQ(q.tolerance, p.tolerance);
  EXPECT_EQ(q.max_iterations, p.max_iterations);
  EXPECT_EQ(q.effort_weights, p.effort_weights);
  EXPECT_EQ(q.attitude_weight, p.attitude_weight);
  EXPECT_EQ(q.touchdown_vz_min, p.touchdown_vz_min);
  EXPECT_EQ(q.touchdown_vz_max, p.touchdown_vz_max);
  EXPECT_EQ(q.linear_solver, p.linear_solver);
  EXPECT_EQ(q.nlp_solver, p.nlp_solver);
  EXPECT_EQ(q.initial_guess, p.initial_guess);
  EXPECT_EQ(q.samples_per_segment, p.samples_per_segment);
  // Degrees in the file: default / deg * deg, within one rounding of the struct's radians.
  EXPECT_DOUBLE_EQ(q.theta_tolerance, p.theta_tolerance);
  EXPECT_DOUBLE_EQ(q.q_tolerance, p.q_tolerance);
  EXPECT_DOUBLE_EQ(q.theta_max, p.theta_max);
  const Dispersions d;
  const Dispersions& e = *s.dispersions;
  EXPECT_EQ(e.model, DispersedModel::kActuator);  // the scenario has an actuator
  EXPECT_EQ(e.thrust_scale, d.thrust_scale);
  EXPECT_EQ(e.truncation_sigma, d.truncation_sigma);
  EXPECT_EQ(e.wind_force, d.wind_force);
  EXPECT_EQ(e.delay_max, d.delay_max);
  EXPECT_EQ(e.initial_state.head<4>(), d.initial_state.head<4>());
  for (int i = state::kTheta; i <= state::kQ; ++i) {
    EXPECT_DOUBLE_EQ(e.initial_state[i], d.initial_state[i]);
    EXPECT_DOUBLE_EQ(e.sensor_noise[i], d.sensor_noise[i]);
  }
  EXPECT_DOUBLE_EQ(e.misalignment, d.misalignment);
  EXPECT_EQ(e.touchdown.speed_max, TouchdownCriteria{}.speed_max);
  EXPECT_EQ(s.window->grid.ignition_points, WindowGrid{}.ignition_points);
  EXPECT_EQ(s.window->grid.thrust_scale_max, WindowGrid{}.thrust_scale_max);
  const GuidanceSettings g;
  EXPECT_EQ(s.guidance->rate_hz, g.rate_hz);
  EXPECT_EQ(s.guidance->segments, g.segments);
  EXPECT_EQ(s.guidance->tolerance, g.tolerance);
  EXPECT_EQ(s.guidance->touchdown_slack, g.touchdown_slack);
  EXPECT_EQ(s.guidance->estimate, g.estimate);
  EXPECT_EQ(s.guidance->estimator.force_sigma, g.estimator.force_sigma);
  EXPECT_EQ(s.guidance->estimator.velocity_walk, g.estimator.velocity_walk);
  EXPECT_EQ(s.tracking.riccati_substeps, TrackingSettings{}.riccati_substeps);
  EXPECT_EQ(s.tracking.models, TrackingSettings{}.models);
  EXPECT_EQ(s.vehicle.gravity, Vehicle{}.gravity);
  EXPECT_EQ(s.controller.q_diag, ControllerSettings{}.q_diag);
  EXPECT_EQ(s.controller.r_diag, ControllerSettings{}.r_diag);
  EXPECT_EQ(s.controller.thrust_factor_model.shape, ThrustFactorShape::kPaper);
  EXPECT_EQ(s.models, Scenario{}.models);
  EXPECT_DOUBLE_EQ(s.step, 1.0 / (3.0 * 200.0));  // nu = 3 Hz, 200 steps per period
}

TEST(ScenarioKeys, EveryShippedScenarioLoads) {
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(kSource + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_scenario(entry.path().string())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 11);
}

TEST_F(KeyInjection, RateBoundsAcceptNoneAsNoBound) {
  const ScenarioKey* delta_bar = find_scenario_key("planner", "delta_bar_rate_max_deg_s");
  const ScenarioKey* thrust = find_scenario_key("planner", "thrust_increment_rate_max_n_s");
  ASSERT_TRUE(delta_bar && thrust);
  YAML::Node root = base_for(*delta_bar);
  set(root, *delta_bar, YAML::Node("none"));
  set(root, *thrust, YAML::Node(2.5));
  const Scenario s = load_scenario(write(root));
  EXPECT_EQ(s.planner->delta_bar_rate_max, std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.planner->thrust_increment_rate_max, 2.5);  // N/s, no unit change
  set(root, *thrust, YAML::Node("unlimited"));
  try {
    load_scenario(write(root));
    ADD_FAILURE() << "a word other than none was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner.thrust_increment_rate_max_n_s: expected a number or none, got 'unlimited'"),
              std::string::npos) << e.what();
  }
}

TEST_F(KeyInjection, UndescribedKeyInAFileNamesFileLineAndKey) {
  YAML::Node root = base_for(*find_scenario_key("guidance", "rate_hz"));
  root["guidance"]["estimator"]["drift"] = 1.0;
  const std::string path = write(root);
  try {
    load_scenario(path);
    ADD_FAILURE() << "the undescribed key guidance.estimator.drift was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find(path + ":"), 0u) << what;
    EXPECT_NE(what.find(": guidance.estimator.drift: unknown key"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;  // one line
  }
}

TEST(ScenarioKeys, AKeyTheTableDoesNotDescribeCannotBeRead) {
  YamlReader vehicle("v.yaml", YAML::Load("{mass: 3, wingspan: 2}"), "vehicle");
  EXPECT_THROW(vehicle.number("wingspan"), std::logic_error);
  EXPECT_THROW(vehicle.has("wingspan"), std::logic_error);
  EXPECT_THROW(vehicle.text("mass"), std::logic_error);           // described as a number
  EXPECT_EQ(vehicle.number("mass"), 3.0);
  EXPECT_EQ(vehicle.number("gravity"), 9.81);  // the table's default
  try {
    vehicle.finish();
    ADD_FAILURE() << "the undescribed key in the file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("v.yaml:1: vehicle.wingspan: unknown key"), std::string::npos) << e.what();
  }
}

// Every row stores its key in a struct field, but for the few a section's check function
// reads in context (their rows state the constraint); a new row without a field shows here.
TEST(ScenarioKeys, EveryKeyIsBoundToAFieldOrReadInContext) {
  const std::set<std::string> in_context = {
      "vehicle.thrust_to_weight", "vehicle.thrust", "motor", "controller.integral.enabled",
      "simulation.steps_per_period", "planner.final_time_s", "spatial",
      "spatial.initial_state.tilt_x_deg", "spatial.initial_state.tilt_y_deg", "spatial.initial_state.roll_deg"};
  std::set<std::string> unbound;
  for (const ScenarioKey& k : scenario_keys())
    if (!k.field) unbound.insert(k.path());
  EXPECT_EQ(unbound, in_context);
}

TEST(ScenarioKeys, ASectionReadsIntoItsRowsStructOnly) {
  YamlReader vehicle("v.yaml", YAML::Load("{mass: 3, inertia: 0.2, lever_arm: 0.5, delta_max_deg: 30}"),
                     "vehicle");
  ControllerSettings wrong;
  EXPECT_THROW(read_keys(vehicle, wrong), std::logic_error);
  Vehicle v;
  v.thrust = 40.0;  // thrust is read in context: the generic read leaves it
  read_keys(vehicle, v);
  EXPECT_EQ(v.mass, 3.0);
  EXPECT_EQ(v.inertia, 0.2);
  EXPECT_DOUBLE_EQ(v.delta_max, std::numbers::pi / 6.0);  // 30 deg in the file, rad in the struct
  EXPECT_EQ(v.gravity, 9.81);                             // the table's default
  EXPECT_EQ(v.thrust, 40.0);
  EXPECT_NO_THROW(vehicle.finish());
}

}  // namespace
}  // namespace unthrottled
