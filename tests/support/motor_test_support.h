// Motor files for the motor tests: the shipped ones and ones written for a test.
#pragma once

#include <fstream>
#include <string>

#include "test_support.h"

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

}  // namespace unthrottled::testing
