#include "unthrottled/parallel/progress.h"

#include <unistd.h>

#include <cstdio>

namespace unthrottled::parallel {
namespace {

std::string clock_text(double s) {
  const long long t = static_cast<long long>(s + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", t / 3600, t / 60 % 60, t % 60);
  return text;
}

}  // namespace

Progress::Progress(const std::string& name, std::int64_t total, std::int64_t resumed, bool forced)
    : name_(name), total_(total), resumed_(resumed), tty_(isatty(STDERR_FILENO) != 0),
      shown_(tty_ || forced), start_(Clock::now()), last_(start_) {}

void Progress::update(std::int64_t done, bool last) {
  if (!shown_) return;
  const auto now = Clock::now();
  if (!last && std::chrono::duration<double>(now - last_).count() < (tty_ ? 0.25 : 10.0)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done - resumed_) / elapsed : 0.0;
  const double left = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
  std::fprintf(stderr, "%s%s: %lld/%lld items (%.1f%%), %.0f items/s, %s left%s", tty_ ? "\r" : "",
               name_.c_str(), static_cast<long long>(done), static_cast<long long>(total_),
               total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0,
               rate, clock_text(left).c_str(), tty_ ? "   " : "\n");
  if (tty_ && last) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace unthrottled::parallel
