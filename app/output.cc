#include "app/output.h"

#include <filesystem>

#include "app/errors.h"
#include "unthrottled/parallel/atomic_file.h"

namespace unthrottled {

void make_directories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw CliError(dir + ": cannot create output directory: " + ec.message());
}

void write_file_atomic(const std::string& path, const std::string& contents) {
  try {
    parallel::write_file_atomic(path, contents);
  } catch (const parallel::FileWriteError& e) {
    throw CliError(e.what());
  }
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  try {
    parallel::write_file_atomic(path, write);
  } catch (const parallel::FileWriteError& e) {
    throw CliError(e.what());
  }
}

std::string json_text(const nlohmann::ordered_json& j) { return j.dump(2) + "\n"; }

}  // namespace unthrottled
