// The worker pool: every item runs exactly once for any thread count, the thread count is
// bounded by the items and the CPUs, and a failing item's exception reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "unthrottled/parallel/worker_pool.h"

namespace unthrottled::parallel {
namespace {

TEST(WorkerPool, EveryItemRunsOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> runs(1000);
    for_each_item(1000, threads, [&](std::int64_t i) { ++runs[static_cast<std::size_t>(i)]; });
    for (std::size_t i = 0; i < runs.size(); ++i)
      ASSERT_EQ(runs[i].load(), 1) << "item " << i << " with " << threads << " threads";
  }
}

TEST(WorkerPool, ThreadCountIsBoundedByItemsAndDefaultsToTheUsableCpus) {
  EXPECT_EQ(worker_count(8, 3), 3);
  EXPECT_EQ(worker_count(2, 100), 2);
  EXPECT_EQ(worker_count(0, 1000), std::min(1000, usable_cpus()));
  EXPECT_EQ(worker_count(-1, 0), 1);
  EXPECT_GE(usable_cpus(), 1);
}

TEST(WorkerPool, TheLowestFailingItemsExceptionReachesTheCaller) {
  for (int threads : {1, 2, 4}) {
    std::int64_t failed = -1;
    try {
      for_each_item(
          200, threads,
          [](std::int64_t i) {
            if (i == 37 || i == 150) throw std::domain_error("bad item " + std::to_string(i));
          },
          &failed);
      FAIL() << "no exception with " << threads << " threads";
    } catch (const std::domain_error& e) {  // the body's own type, not a wrapper
      // Items are handed out in increasing order and a failure stops new ones, so 150 can
      // only have started if 37 had: 37 is the lowest that failed.
      EXPECT_EQ(std::string(e.what()), "bad item 37");
      EXPECT_EQ(failed, 37);
    }
  }
}

TEST(WorkerPool, ProgressCountsReachTheTotalOnTheCallersThread) {
  std::int64_t last = 0;
  int calls = 0;
  for_each_item(
      50, 1, [](std::int64_t) {}, nullptr,
      [&](std::int64_t finished) {
        EXPECT_EQ(finished, last + 1);  // one thread: every item, in order
        last = finished;
        ++calls;
      });
  EXPECT_EQ(last, 50);
  EXPECT_EQ(calls, 50);
}

}  // namespace
}  // namespace unthrottled::parallel
