#include "corridor_cache.hpp"

#include <utility>

namespace planner {
namespace {

bool same(const Polyline2& a, const Polyline2& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
  }
  return true;
}

bool same(const CorridorOptions& a, const CorridorOptions& b) {
  return a.smooth == b.smooth && a.resample == b.resample && a.step == b.step &&
         a.smoothing.min_radius == b.smoothing.min_radius &&
         a.smoothing.max_cut == b.smoothing.max_cut &&
         a.smoothing.max_bulge == b.smoothing.max_bulge && a.build_index == b.build_index;
}

}  // namespace

const PreparedCorridor& CorridorCache::prepare(const PlanningProblem& p,
                                               const CorridorOptions& options) {
  if (corridor_ && same(options, options_) && same(p.reference, reference_) &&
      same(p.left, left_) && same(p.right, right_)) {
    return *corridor_;
  }
  corridor_.reset();
  auto prepared = prepare_corridor(p.reference, p.left, p.right, options);
  check_corridor_orientation(*prepared, p.left, p.right);
  corridor_ = std::move(prepared);
  reference_ = p.reference;
  left_ = p.left;
  right_ = p.right;
  options_ = options;
  return *corridor_;
}

}  // namespace planner
