#include "sim/campaign/driver.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sim/campaign/files.hpp"
#include "sim/campaign/progress.hpp"
#include "sim/campaign/record.hpp"

namespace sim::campaign {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Starts `args` with stdout and stderr appended to `log`; returns the child's pid.
pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    ::setpgid(0, 0);  // its own process group: a signal to the driver's terminal stays ours
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // a driver killed with -9 takes its runs along
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  return pid;
}

enum class Phase { kRun, kRender };

struct Job {
  const RunSpec* spec = nullptr;
  Phase phase = Phase::kRun;
  pid_t pid = -1;
  Clock::time_point started, phase_started;
  bool killed = false;
  int attempt = 1;
  Clock::time_point kill_time;
  ProcessEnd run_end;
  std::vector<std::string> run_args;
};

class Pool {
 public:
  Pool(const CampaignSpec& spec, const DriverOptions& o, DriverStats* stats, Progress* progress)
      : spec_(spec), o_(o), stats_(stats), progress_(progress) {}

  void start(const RunSpec& r) {
    Job j;
    j.spec = &r;
    j.started = Clock::now();
    const std::string tmp = tmp_dir(r), log = log_file(r);
    fs::remove_all(tmp);
    fs::create_directories(fs::path(log).parent_path());
    fs::remove(log);
    const std::string input = o_.out_dir + "/inputs/" + r.id + "/scenario.yaml";
    fs::create_directories(fs::path(input).parent_path());
    write_atomic(input, scenario_text(r, input));
    std::vector<std::string> args = {o_.testbed_exe, "run", input, "--out", tmp};
    if (spec_.timing == Timing::kIterationBudget)
      args.insert(args.end(), {"--iteration-budget", std::to_string(spec_.iteration_budget)});
    if (!o_.fault_match.empty() && r.id.find(o_.fault_match) != std::string::npos)
      args.insert(args.end(), {"--fault", o_.fault_kind});
    j.run_args = args;
    begin_phase(&j, Phase::kRun, args);
    ++stats_->started;
    jobs_.push_back(j);
  }

  bool busy() const { return !jobs_.empty(); }
  size_t size() const { return jobs_.size(); }

  /// Reaps finished processes, advances their jobs, kills the overdue; true if anything ended.
  bool poll() {
    bool any = false;
    int status = 0;
    pid_t pid;
    while ((pid = ::waitpid(-1, &status, WNOHANG)) > 0) {
      for (size_t k = 0; k < jobs_.size(); ++k) {
        if (jobs_[k].pid != pid) continue;
        any = true;
        if (advance(&jobs_[k], status)) jobs_.erase(jobs_.begin() + static_cast<long>(k));
        break;
      }
    }
    for (auto& j : jobs_) enforce_timeout(&j);
    return any;
  }

  /// Stops the runs in flight; they end unrecorded (and run again on resume).
  void stop_all() {
    stopping_ = true;
    for (auto& j : jobs_) ::kill(-j.pid, SIGTERM);
  }

 private:
  // Named after this driver: a run orphaned by a killed driver never writes into a new one's.
  std::string tmp_dir(const RunSpec& r) const {
    return o_.out_dir + "/runs/" + r.id + ".tmp-" + std::to_string(::getpid());
  }
  std::string log_file(const RunSpec& r) const { return o_.out_dir + "/logs/" + r.id + ".log"; }

  void begin_phase(Job* j, Phase p, const std::vector<std::string>& args) {
    j->phase = p;
    j->phase_started = Clock::now();
    j->killed = false;
    j->pid = spawn(args, log_file(*j->spec));
  }

  void enforce_timeout(Job* j) {
    const double limit = spec_.run_timeout_s;
    if (!j->killed && since(j->phase_started) > limit) {
      ::kill(-j->pid, SIGTERM);
      j->killed = true;
      j->kill_time = Clock::now();
    } else if (j->killed && since(j->kill_time) > 5.0) {
      ::kill(-j->pid, SIGKILL);  // it did not stop within 5 s of SIGTERM
    }
  }

  // Returns true when the job is done (recorded).
  bool advance(Job* j, int status) {
    if (stopping_) return true;
    ProcessEnd end;
    end.exited = WIFEXITED(status);
    end.exit_code = end.exited ? WEXITSTATUS(status) : -1;
    end.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    end.timed_out = j->killed;
    end.seconds = since(j->phase_started);
    end.limit_s = spec_.run_timeout_s;
    if (j->phase == Phase::kRun && end.signal == SIGKILL && !end.timed_out && j->attempt == 1) {
      // Killed from outside (kill -9, or the OOM killer): once more; a second time is recorded.
      ++j->attempt;
      fs::remove_all(tmp_dir(*j->spec));
      begin_phase(j, Phase::kRun, j->run_args);
      return false;
    }
    if (j->phase == Phase::kRun && end.exited && end.exit_code == 2 &&
        !fs::exists(tmp_dir(*j->spec) + "/summary.json")) {
      // Not a result of the run but of where it runs (a full disk, an unwritable folder): stop
      // starting runs, record none of this one, and let a later resume do it again.
      stats_->fatal = "run " + j->spec->id + " could not run: " + last_line(log_file(*j->spec));
      fs::remove_all(tmp_dir(*j->spec));
      return true;
    }
    if (j->phase == Phase::kRun) {
      j->run_end = end;
      stats_->run_proc_s += end.seconds;
      const std::string tmp = tmp_dir(*j->spec);
      const bool failed = run_failed(tmp, *j->spec, end);
      const bool draw =
          spec_.render == RenderPolicy::kAll || (spec_.render == RenderPolicy::kFailed && failed);
      if (draw && fs::exists(tmp + "/summary.json")) {
        begin_phase(j, Phase::kRender, render_args(tmp));
        return false;
      }
    }
    finish(*j);
    return true;
  }

  std::vector<std::string> render_args(const std::string& tmp) const {
    std::vector<std::string> args = {o_.testbed_exe, "render", tmp, "--size", "800x560"};
    try {
      const auto s = read_json(tmp + "/summary.json");
      const int last = s.value("cycles", 0) - 1;
      if (last >= 0) args.insert(args.end(), {"--cycle", std::to_string(last)});
    } catch (const std::exception&) {
    }
    return args;
  }

  void finish(const Job& j) {
    const RunSpec& r = *j.spec;
    const std::string tmp = tmp_dir(r);
    fs::create_directories(tmp);
    nlohmann::json rec = make_record(r, tmp, j.run_end, since(j.started));
    const bool keep_plans = spec_.render == RenderPolicy::kAll || rec["outcome"] != r.expect;
    if (!keep_plans) {
      fs::remove(tmp + "/plans.csv");
      fs::remove(tmp + "/corridors.csv");
    }
    const std::string log = log_file(r);
    if (fs::exists(log)) fs::rename(log, tmp + "/run.log");
    rec["disk_bytes"] = folder_bytes(tmp);
    write_atomic(tmp + "/record.json", rec.dump(2) + "\n");
    const std::string final_dir = o_.out_dir + "/runs/" + r.id;
    fs::remove_all(final_dir);
    fs::rename(tmp, final_dir);
    ++stats_->finished;
    stats_->killed += j.run_end.timed_out;
    stats_->crashed += j.run_end.signal != 0 && !j.run_end.timed_out;
    progress_->add(rec);
  }

  const CampaignSpec& spec_;
  const DriverOptions& o_;
  DriverStats* stats_;
  Progress* progress_;
  std::vector<Job> jobs_;
  bool stopping_ = false;
};

// Takes the folder for this process (a second driver on it fails at once).
int claim(const std::string& dir) {
  fs::create_directories(dir + "/runs");
  const std::string lock = dir + "/.lock";
  // Close-on-exec: the runs must not inherit the lock (a run outliving a killed driver would
  // keep the folder locked).
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(lock + ": cannot create: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw std::runtime_error(dir + ": another campaign driver is writing this folder");
  }
  return fd;
}

// Folders of runs that were in flight when an earlier driver was killed.
void remove_stale(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir + "/runs"))
    if (e.is_directory() && e.path().filename().string().find(".tmp-") != std::string::npos)
      fs::remove_all(e.path());
}

}  // namespace

std::vector<RunSpec> shard_runs(const std::vector<RunSpec>& all, int index, int count) {
  std::vector<RunSpec> out;
  for (size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % static_cast<size_t>(count)) == index) out.push_back(all[i]);
  return out;
}

void write_plan(const std::string& dir, const CampaignSpec& spec, const std::vector<RunSpec>& all,
                int shard_index, int shard_count) {
  nlohmann::json plan;
  plan["campaign"] = spec.name;
  plan["campaign_file"] = spec.file;
  plan["timing"] = spec.timing == Timing::kWallClock ? "wall_clock" : "iteration_budget";
  plan["iteration_budget"] = spec.iteration_budget;
  std::string ids;
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : all) {
    ids += r.id + "\n";
    runs.push_back(spec_json(r));
  }
  plan["campaign_hash"] = content_hash(ids);
  plan["shard"] = {{"index", shard_index}, {"count", shard_count}};
  plan["runs"] = runs;
  write_atomic(dir + "/plan.json", plan.dump(1) + "\n");
}

DriverStats run_campaign(const CampaignSpec& spec, const std::vector<RunSpec>& all,
                         const DriverOptions& o, const volatile bool* stop) {
  const auto t0 = Clock::now();
  const int lock = claim(o.out_dir);
  struct Unlock {
    int fd;
    ~Unlock() { ::close(fd); }
  } unlock{lock};
  remove_stale(o.out_dir);
  write_plan(o.out_dir, spec, all, o.shard_index, o.shard_count);
  DriverStats stats;
  const std::vector<RunSpec> mine = shard_runs(all, o.shard_index, o.shard_count);
  std::vector<const RunSpec*> todo;
  for (const auto& r : mine) {
    if (fs::exists(o.out_dir + "/runs/" + r.id + "/record.json"))
      ++stats.skipped;
    else
      todo.push_back(&r);
  }
  Progress progress(static_cast<int>(mine.size()), o.progress_in_place, std::cout);
  progress.count_existing(o.out_dir, mine);
  Pool pool(spec, o, &stats, &progress);
  size_t next = 0;
  bool stopping = false;
  while (next < todo.size() || pool.busy()) {
    if (*stop && !stopping) {
      stopping = true;
      pool.stop_all();
    }
    while (!stopping && stats.fatal.empty() && next < todo.size() &&
           static_cast<int>(pool.size()) < o.jobs)
      pool.start(*todo[next++]);
    if (!pool.poll()) ::usleep(5000);
    if ((stopping || !stats.fatal.empty()) && !pool.busy()) break;
  }
  progress.finish();
  stats.wall_s = since(t0);
  return stats;
}

}  // namespace sim::campaign
