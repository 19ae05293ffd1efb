// The progress line of a campaign on rank 0's stderr: items done, rate, time left. Redrawn
// in place on a terminal (at most 4 times a second); otherwise, when asked for, one line
// every 10 s (a batch job's log).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace unthrottled::parallel {

class Progress {
 public:
  /// `resumed` items were done before this run (not counted in the rate).
  Progress(const std::string& name, std::int64_t total, std::int64_t resumed, bool forced);
  bool shown() const { return shown_; }
  /// `done` items are committed; `last` draws the final state.
  void update(std::int64_t done, bool last);

 private:
  using Clock = std::chrono::steady_clock;
  std::string name_;
  std::int64_t total_, resumed_;
  bool tty_, shown_;
  Clock::time_point start_, last_;
};

}  // namespace unthrottled::parallel
