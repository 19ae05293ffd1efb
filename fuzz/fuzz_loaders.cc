// libFuzzer target for the user-file loaders: the scenario loader
// (unthrottled/scenario/scenario.h) and the planar and spatial reference.csv loaders
// (unthrottled/scenario/reference_file.h). The first input byte picks the loader (its value
// mod 3: scenario, planar reference, spatial reference); the rest is the file. Bad input must end as an InputError (the loaders' documented channel) or
// another std::exception from a library -- never a crash, a hang or a sanitizer report.
// Built by scripts/fuzz.sh.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/reference_file.h"
#include "unthrottled/scenario/scenario.h"

namespace {

std::string scratch_file(const char* ext) {
  return "/tmp/unthrottled_fuzz_" + std::to_string(getpid()) + ext;
}

bool write(const std::string& path, const uint8_t* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  std::fclose(f);
  return ok;
}

// The paper scenario the reference loader checks against (loaded once).
const unthrottled::Scenario& reference_scenario() {
  static const unthrottled::Scenario s = unthrottled::load_scenario(FUZZ_SOURCE_DIR "/scenarios/paper_landing.yaml");
  return s;
}

// The spatial solid-motor scenario the spatial reference loader checks against: its motor
// makes the loader read the tau column and check dT against T(t).
const unthrottled::Scenario& spatial_reference_scenario() {
  static const unthrottled::Scenario s =
      unthrottled::load_scenario(FUZZ_SOURCE_DIR "/scenarios/spatial_solid_landing.yaml");
  return s;
}

enum class Loader { kScenario, kReference, kSpatialReference };

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 65536) return 0;
  const Loader loader = static_cast<Loader>(data[0] % 3);
  const std::string path = scratch_file(loader == Loader::kScenario ? ".yaml" : ".csv");
  if (!write(path, data + 1, size - 1)) return 0;
  try {
    switch (loader) {
      case Loader::kScenario: unthrottled::load_scenario(path); break;
      case Loader::kReference: unthrottled::load_reference(path, reference_scenario()); break;
      case Loader::kSpatialReference: unthrottled::load_spatial_reference(path, spatial_reference_scenario()); break;
    }
  } catch (const unthrottled::InputError&) {
  } catch (const std::exception&) {
  }
  std::remove(path.c_str());
  return 0;
}
