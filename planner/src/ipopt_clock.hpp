#pragma once
// Ipopt 3.11 times each of its internal tasks with Ipopt::CpuTime() and Ipopt::SysTime() at the
// start and the end, and each makes a getrusage() system call: about 80 system calls per
// iteration, measured at 9-10 % of a closed-loop run in perf. ipopt_clock.cpp defines these two
// functions in the planner, so that the dynamic linker resolves libipopt's calls to them (libipopt
// calls them through its PLT); with `fast` set they read the monotonic clock (vDSO, no system call)
// instead. Ipopt uses them only for its timing statistics and `max_cpu_time`, which then counts
// wall time. With `fast` cleared they do what Ipopt's own do.

#include <atomic>
#include <cstdint>

namespace planner::ipopt_clock {

/// Monotonic clock instead of getrusage (set from SolverOptions::fast_ipopt_clock per solve).
extern std::atomic<bool> fast;
/// How often libipopt called CpuTime() since start (to check that the interposition is active).
extern std::atomic<std::uint64_t> calls;

}  // namespace planner::ipopt_clock
