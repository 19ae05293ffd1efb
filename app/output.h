// Writing result files safely: whole contents go to a temporary file beside the target,
// then a rename, so an interrupted or failed run leaves no partial file.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "unthrottled/mission/number_text.h"
#include "unthrottled/sim/units.h"  // kRadToDeg, for the angles the commands print and write

namespace unthrottled {

/// Creates `dir` and its parents; throws CliError naming it on failure.
void make_directories(const std::string& dir);

/// Writes `contents` to `path` through `path.tmp.<pid>` and a rename.
void write_file_atomic(const std::string& path, const std::string& contents);
/// The same, the bytes streamed by `write` (a file too large to hold in memory).
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);

/// JSON text with 2-space indent and a final newline.
std::string json_text(const nlohmann::ordered_json& j);


}  // namespace unthrottled
