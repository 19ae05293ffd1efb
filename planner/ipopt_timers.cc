// Ipopt 3.11's timers, replaced. It times each of its tasks (dozens per iteration) with
// CpuTime() and SysTime(), two getrusage system calls per start and per stop: 10.5k calls in
// one cold solve of the paper landing (strace). It has no option to switch this off (3.14's
// timing_statistics; TimedTask::Start/End are inline in 3.11's IpTimedTask.hpp and call both
// unconditionally), and libipopt calls both through its PLT, so these definitions replace its
// own (bench_planner's Ipopt benchmarks with and without them: docs/planner.md). The planner
// reports wall times only (PDSystemSolverTotal's wall clock; WallclockTime() is untouched);
// Ipopt's CPU time (its max_cpu_time limit, the CPU columns of print_timing_statistics)
// becomes the monotonic wall clock and its system time zero. Test: IpoptTimers.*.
#include <IpUtils.hpp>

#include <atomic>
#include <chrono>

#include "unthrottled/planner/ipopt_timers_detail.h"

namespace unthrottled::planner_detail {
namespace {
std::atomic<long> timer_calls{0};
}  // namespace

long ipopt_timer_calls() { return timer_calls.load(std::memory_order_relaxed); }
}  // namespace unthrottled::planner_detail

namespace Ipopt {
Number CpuTime() {
  unthrottled::planner_detail::timer_calls.fetch_add(1, std::memory_order_relaxed);
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
Number SysTime() {
  unthrottled::planner_detail::timer_calls.fetch_add(1, std::memory_order_relaxed);
  return 0.0;
}
}  // namespace Ipopt
