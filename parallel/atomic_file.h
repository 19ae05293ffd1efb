// Output files that appear whole or not at all: the bytes go to `path.tmp.<pid>` first and
// are renamed over `path`, so an interrupted or failed run leaves no partial file.
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace unthrottled::parallel {

/// A file that could not be written; what() names the path and the reason.
class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `bytes` to `path` through a temporary file and a rename; throws FileWriteError
/// (after removing the temporary file) when either fails.
void write_file_atomic(const std::string& path, std::string_view bytes);

/// The same for a file too large to hold: `write` streams its bytes into the temporary file.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace unthrottled::parallel
