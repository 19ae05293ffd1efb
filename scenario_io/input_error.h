// Bad user input found while reading a scenario or data file: what() is one line naming
// the file, the line where known, the key and the bound, e.g.
// `scenarios/x.yaml:12: vehicle.mass: must be > 0 (got -1)`.
#pragma once

#include <stdexcept>
#include <string>

namespace unthrottled {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace unthrottled
