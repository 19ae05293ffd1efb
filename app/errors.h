// Error channel for bad user input and failed jobs: the CLI prints what() as one line on
// stderr and exits with exit_code (2: bad input, 3: a solve or analysis that failed).
#pragma once

#include <stdexcept>
#include <string>

namespace unthrottled {

class CliError : public std::runtime_error {
 public:
  explicit CliError(const std::string& message, int exit_code = 2)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

}  // namespace unthrottled
