// Motor files for the motor tests: the shipped ones and ones written for a test.
#pragma once

#include <fstream>
#include <string>

#include "test_support.h"
#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled::testing {

/// data/motors/FILE of the source tree.
inline std::string data_motor(const std::string& file) {
  return std::string(UNTHROTTLED_SOURCE_DIR) + "/data/motors/" + file;
}

/// This process's folder for written motor files (removed at exit).
inline std::string motor_temp_dir() {
  static const TempDir dir("motor_files");
  return dir.str();
}

/// `text` written to NAME in motor_temp_dir(); its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = motor_temp_dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// A G-class curve of 4.8 s (scenarios/solid_landing.yaml's G25 in six knots).
inline ThrustCurve g_like() {
  ThrustCurve c;
  c.name = "G-LIKE";
  c.propellant_mass = 0.0625;
  c.loaded_mass = 0.1197;
  c.points = {{0.035, 30.5}, {0.13, 40.7}, {1.8, 35.3}, {2.6, 24.3}, {3.8, 7.6}, {4.8, 0.0}};
  return c;
}

/// solid_landing.yaml's lander, loaded, at g_like's average thrust (the hover gains' design point).
inline Vehicle g_like_lander() {
  Vehicle v = paper_vehicle();
  v.mass = 2.4;
  v.inertia = 0.096;
  v.lever_arm = 0.45;
  v.thrust = average_thrust(g_like());
  return v;
}

}  // namespace unthrottled::testing
