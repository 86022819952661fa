#include "ipopt_clock.hpp"

#include <sys/resource.h>
#include <time.h>

namespace planner::ipopt_clock {

std::atomic<bool> fast{true};
std::atomic<std::uint64_t> calls{0};

namespace {

double monotonic_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double rusage_s(bool user) {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const timeval& tv = user ? u.ru_utime : u.ru_stime;
  return static_cast<double>(tv.tv_sec) + 1e-6 * static_cast<double>(tv.tv_usec);
}

}  // namespace
}  // namespace planner::ipopt_clock

// The same signatures as Ipopt's (IpUtils.hpp: Number CpuTime(); Number SysTime();).
namespace Ipopt {

double CpuTime() {
  using namespace planner::ipopt_clock;
  calls.fetch_add(1, std::memory_order_relaxed);
  return fast.load(std::memory_order_relaxed) ? monotonic_s() : rusage_s(true);
}

double SysTime() {
  using namespace planner::ipopt_clock;
  return fast.load(std::memory_order_relaxed) ? 0.0 : rusage_s(false);
}

}  // namespace Ipopt
