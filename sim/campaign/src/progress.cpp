#include "sim/campaign/progress.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "sim/campaign/files.hpp"

namespace sim::campaign {
namespace {

std::string clock_text(double s) {
  const long t = std::lround(std::max(0.0, s));
  std::ostringstream os;
  if (t >= 3600) os << t / 3600 << "h";
  if (t >= 60) os << (t / 60) % 60 << "m";
  os << t % 60 << "s";
  return os.str();
}

}  // namespace

Progress::Progress(int total, bool in_place, std::ostream& out)
    : total_(total), in_place_(in_place), out_(out), t0_(std::chrono::steady_clock::now()) {}

void Progress::count_existing(const std::string& dir, const std::vector<RunSpec>& runs) {
  for (const auto& r : runs) {
    const std::string f = dir + "/runs/" + r.id + "/record.json";
    if (!std::filesystem::exists(f)) continue;
    try {
      const auto rec = read_json(f);
      ++done_;
      ++resumed_;
      if (rec.value("outcome", "") == rec.value("expect", "success"))
        ++success_;
      else
        ++failures_[rec.value("outcome", "error")];
    } catch (const std::exception&) {
    }
  }
}

void Progress::add(const nlohmann::json& rec) {
  ++done_;
  last_id_ = rec.value("id", "");
  last_outcome_ = rec.value("outcome", "error");
  if (last_outcome_ == rec.value("expect", "success"))
    ++success_;
  else
    ++failures_[last_outcome_];
  if (in_place_)
    out_ << "\r" << line() << "\x1b[K" << std::flush;
  else
    out_ << line() << "  " << last_id_ << ": " << last_outcome_ << "\n" << std::flush;
}

void Progress::finish() {
  if (in_place_) out_ << "\r" << line() << "\x1b[K\n" << std::flush;
}

std::string Progress::line() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  std::ostringstream os;
  os << "[" << done_ << "/" << total_ << "] " << success_ << " as expected";
  for (const auto& [k, v] : failures_) os << ", " << v << " " << k;
  os << "; " << clock_text(elapsed);
  const int fresh = done_ - resumed_;
  if (fresh > 0 && done_ < total_)
    os << ", ~" << clock_text(elapsed / fresh * (total_ - done_)) << " left";
  return os.str();
}

}  // namespace sim::campaign
