#include "sim/loop/run_scenario.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <string>

#include "sim/io/errors.hpp"
#include "sim/io/plan_io.hpp"
#include "sim/loop/closed_loop.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;

// Set by SIGINT or SIGTERM; the loop finishes the cycle and ends the run as interrupted.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

}  // namespace

void prepare_out_dir(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError(dir, "--out", "exists and is not a folder");
    if (!fs::is_empty(dir, ec)) {
      throw InputError(dir, "--out", "already holds files (another run?); choose a new folder");
    }
  }
  try {
    make_dirs(dir);
  } catch (const OutputError& e) {
    throw InputError(dir, "--out", e.what());
  }
  // The claim: of two runs that both found the folder empty, only one creates the lock file.
  const std::string lock = dir + "/run.lock";
  const int fd = ::open(lock.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST)
      throw InputError(dir, "--out", "another run is writing into this folder; choose a new one");
    throw InputError(dir, "--out", std::string("cannot claim the folder: ") + std::strerror(errno));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  const bool ok = ::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
  ::close(fd);
  if (!ok) throw InputError(dir, "--out", "cannot write " + lock);
}

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  // A second signal ends the process at once (the default action).
  sa.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stop_signal() { return g_stop_signal; }

int exit_code(const Scenario& s, const RunResult& r) {
  if (r.outcome == Outcome::kError) return 2;
  return to_string(r.outcome) == s.expect ? 0 : 1;
}

RunResult run_scenario(const Scenario& sc, const RoadNetwork& net, World& world,
                       const RunOptions& opt) {
  ClosedLoop loop(sc, net, world, opt);
  try {
    loop.start();
    while (!loop.step()) {
    }
  } catch (const OutputError&) {
    world.close();
    throw;
  } catch (const InputError&) {
    world.close();
    throw;
  } catch (const std::exception& e) {
    // A signal also ends a separate sumo process (--traci), whose loss is then the error.
    loop.end_with_error(stop_signal() != 0 ? "interrupted" : e.what());
  }
  return loop.finish();
}

}  // namespace sim
