#include "sim/loop/corridor_builder.hpp"

#include <algorithm>
#include <cmath>

#include "corridor_parts.hpp"

namespace sim {

double idm_acceleration(double v, double v_desired, double gap, double v_lead, const IdmParams& p) {
  const double v0 = std::max(v_desired, 0.1);
  const double s_star =
      p.min_gap +
      std::max(0.0, v * p.time_headway + v * (v - v_lead) / (2.0 * std::sqrt(p.accel * p.decel)));
  const double g = std::max(gap, 0.1);
  return p.accel * (1.0 - std::pow(v / v0, 4) - (s_star / g) * (s_star / g));
}

std::pair<double, double> lane_extent(const RoadNetwork& net, const Lane& lane, CorridorMode mode) {
  double left = 0.5 * lane.width, right = -0.5 * lane.width;
  // Inside a junction the parallel internal lanes of the same bundle count as same-direction
  // lanes (a turn onto a two-lane street may use both).
  if (mode == CorridorMode::kOwnLane) return {left, right};
  const Edge* e = net.edge(lane.edge);
  // Contiguous passenger lanes on either side (higher index is further left).
  for (int idx = lane.index + 1;; ++idx) {
    const Lane* l = net.lane(lane.edge, idx);
    if (l == nullptr || !l->passenger) break;
    left += l->width;
  }
  for (int idx = lane.index - 1; idx >= 0; --idx) {
    const Lane* l = net.lane(lane.edge, idx);
    if (l == nullptr || !l->passenger) break;
    right -= l->width;
  }
  if (mode == CorridorMode::kWholeRoad && e != nullptr) {
    // Only if our lanes reach the edge's left side: the opposite edge's lanes continue from there.
    const bool leftmost = net.lane(lane.edge, static_cast<int>(e->lanes.size())) == nullptr;
    if (const Edge* o = net.opposite(*e); o != nullptr && leftmost) {
      for (int idx = static_cast<int>(o->lanes.size()) - 1; idx >= 0; --idx) {
        const Lane* l = net.lane(o->id, idx);
        if (l == nullptr || !l->passenger) break;
        left += l->width;
      }
    }
  }
  return {left, right};
}

namespace {

// One build, and the parked cars that block it at the full margin (squeeze.cpp).
struct Attempt {
  CorridorBuild out;
  std::vector<std::string> to_squeeze;
};

Attempt build_once(const CorridorRequest& r) {
  using namespace corridor;
  Attempt at;
  CorridorBuild& out = at.out;
  out.target_speed = r.target_speed;
  if (r.squeezed != nullptr) out.squeezed = *r.squeezed;
  const planner::Projection ep = r.path->project_near({r.ego.x, r.ego.y}, r.s_hint);
  out.ego_s = std::clamp(ep.s, 0.0, r.path->length());
  Window w = window_of(r, out.ego_s);
  Extents iv = path_extents(r, w);
  ActorsPlaced actors = place_actors(r, w, iv);
  out.cut = std::move(actors.cut);
  out.moving = std::move(actors.moving);
  out.moving_tight = std::move(actors.moving_tight);
  out.lead_id = actors.lead.id;

  TravelLimit limit;
  if (const std::optional<Block> b = limit_at_block(r, w, iv, actors, limit))
    at.to_squeeze = squeeze_candidates(r, actors, *b);
  if (at.to_squeeze.empty()) at.to_squeeze = tight_gap_candidates(r, w, iv, actors);
  limit_at_tight_turn(r, w, limit);
  limit_at_route_end(r, w, limit);
  limit_behind_lead(r, w, actors.lead, out, limit);
  const std::optional<SqueezedGap> gap = next_squeezed_gap(r, w, iv, actors);
  if (gap) out.target_speed = std::min(out.target_speed, r.squeeze_speed);
  limit_at_light(r, w, limit);
  limit_before_pass(r, w, actors, limit, out);
  limit_before_junction(r, w, actors.lead, limit);
  out.max_travel = std::isfinite(limit.limit) ? limit.limit : -1.0;
  out.stop = limit.stop;

  offset_sides(r, w, iv, out);
  if (gap) line_up_for_squeeze(*gap, out);
  return at;
}

}  // namespace

CorridorBuild build_corridor(const CorridorRequest& r) {
  Attempt first = build_once(r);
  if (first.to_squeeze.empty()) return std::move(first.out);
  // Parked cars close the corridor at the full margin: build again with them squeezed.
  std::vector<std::string> squeezed = first.out.squeezed;
  squeezed.insert(squeezed.end(), first.to_squeeze.begin(), first.to_squeeze.end());
  CorridorRequest again = r;
  again.squeezed = &squeezed;
  return std::move(build_once(again).out);
}

std::vector<std::pair<double, double>> road_extents(const CorridorRequest& r, double step) {
  corridor::Window w;
  w.s0 = 0.0;
  w.s1 = r.path->length();
  const corridor::Extents iv = corridor::path_extents(r, w);
  const int m = std::max(1, static_cast<int>(std::ceil(w.s1 / step - 1e-9)));
  std::vector<std::pair<double, double>> out(m + 1, {0.0, 0.0});
  size_t piece = 0;
  for (int k = 0; k <= m; ++k) {
    const double s = std::min(k * step, w.s1);
    while (piece + 1 < iv.size() && iv[piece].b < s) ++piece;
    const corridor::Interval& x = iv[piece];
    out[k] = {std::max(0.0, x.left_at(s)), std::max(0.0, -x.right_at(s))};
  }
  return out;
}

}  // namespace sim
