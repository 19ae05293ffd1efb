// The one worker pool: items 0..count-1 handed out in increasing order to a fixed number of
// threads (the caller's thread is one of them). Callers write each item's result to its own
// slot, so results never depend on the thread count.
#pragma once

#include <cstdint>
#include <functional>

namespace unthrottled::parallel {

/// The CPUs this process may run on (its affinity mask: a rank bound to one core sees 1).
int usable_cpus();

/// The threads to use for `requested` (<= 0: usable_cpus()) and `count` items: at least 1,
/// at most count.
int worker_count(int requested, std::int64_t count);

/// Runs body(i) for every i in [0, count) on worker_count(threads, count) threads. When a
/// body throws, no further items are started, the threads are joined, and the exception of
/// the lowest-numbered failed item is rethrown to the caller (its index in *failed_item when
/// given). `on_done(finished)`, when set, is called on the caller's thread after each item
/// that thread finished, with the number finished so far by all threads (for progress).
void for_each_item(std::int64_t count, int threads,
                   const std::function<void(std::int64_t item)>& body,
                   std::int64_t* failed_item = nullptr,
                   const std::function<void(std::int64_t finished)>& on_done = {});

}  // namespace unthrottled::parallel
