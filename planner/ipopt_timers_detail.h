// Internal to the planner: whether Ipopt's timers are ours (ipopt_timers.cc).
#pragma once

namespace unthrottled::planner_detail {

/// Calls Ipopt made to its CpuTime() and SysTime() that reached ipopt_timers.cc's
/// definitions, on any thread since the start of the program.
long ipopt_timer_calls();

}  // namespace unthrottled::planner_detail
