#include "unthrottled/parallel/worker_pool.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace unthrottled::parallel {

int usable_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return n;
  }
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int worker_count(int requested, std::int64_t count) {
  const std::int64_t n = requested > 0 ? requested : usable_cpus();
  return static_cast<int>(std::max<std::int64_t>(1, std::min(n, count)));
}

void for_each_item(std::int64_t count, int threads,
                   const std::function<void(std::int64_t item)>& body,
                   std::int64_t* failed_item,
                   const std::function<void(std::int64_t finished)>& on_done) {
  if (count <= 0) return;
  std::atomic<std::int64_t> next{0};
  std::atomic<std::int64_t> finished{0};
  std::atomic<bool> failed{false};
  std::mutex error_lock;
  std::exception_ptr error;
  std::int64_t error_item = -1;
  auto work = [&](bool caller) {
    for (std::int64_t i = next++; i < count && !failed; i = next++) {
      try {
        body(i);
      } catch (...) {
        std::lock_guard lock(error_lock);
        if (error_item < 0 || i < error_item) {
          error = std::current_exception();
          error_item = i;
        }
        failed = true;
        return;
      }
      const std::int64_t done = ++finished;
      if (caller && on_done) on_done(done);
    }
  };
  const int n = worker_count(threads, count);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(n - 1));
  for (int k = 1; k < n; ++k) pool.emplace_back(work, false);
  work(true);
  for (auto& t : pool) t.join();
  if (error) {
    if (failed_item) *failed_item = error_item;
    std::rethrow_exception(error);
  }
}

}  // namespace unthrottled::parallel
