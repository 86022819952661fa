// Random scenario families: determinism, validity of every draw, and the geometric rules behind
// the expected outcome, checked independently of the generator's own code.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "sim/campaign/random_family.hpp"
#include "sim/io/errors.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/scenario/road_surface.hpp"
#include "sim/scenario/route_path.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/signal_wait.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kFamilies = TESTBED_FAMILIES;

const sim::RoadNetwork& network(const std::string& path) {
  static std::map<std::string, sim::RoadNetwork> cache;
  auto it = cache.find(path);
  if (it == cache.end()) it = cache.emplace(path, sim::RoadNetwork::load(path)).first;
  return it->second;
}

struct Drawn {
  sim::Scenario scenario;
  std::string text;
};

// Draws, writes into a temporary folder of the running test's own (ctest runs tests in parallel:
// two tests writing and reading the same files read a half-written one) and loads back through
// the ordinary scenario loader.
Drawn draw_and_load(const std::string& family, std::uint64_t seed) {
  const sim::RandomFamily f = sim::load_random_family(kFamilies + "/" + family + ".yaml");
  const fs::path dir = fs::temp_directory_path() / "random_family_test" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  const std::string ref = fs::relative(f.map, dir).generic_string();
  const sim::DrawnScenario d =
      sim::draw_scenario(f, network(f.map), seed, ref, f.name + "_" + std::to_string(seed));
  const fs::path file = dir / (f.name + "_" + std::to_string(seed) + ".yaml");
  std::ofstream(file) << d.yaml;
  return {sim::load_scenario(file.string()), d.yaml};
}

bool inside(const sim::OrientedBox& b, sim::Point2 p) {
  const double dx = p.x - b.x, dy = p.y - b.y;
  const double u = dx * std::cos(b.heading) + dy * std::sin(b.heading);
  const double v = -dx * std::sin(b.heading) + dy * std::cos(b.heading);
  return std::abs(u) <= 0.5 * b.length && std::abs(v) <= 0.5 * b.width;
}

// How far the road reaches from c along the unit vector d, by points every centimetre: up to
// the first stretch of at least 0.5 m off the road surface (as the road-departure check sees it,
// 0.1 m tolerance; shorter stretches are seams of the map), at most `cap`.
double road_edge(const sim::RoadSurface& road, sim::Point2 c, sim::Point2 d, double cap) {
  double last_on = 0.0;
  for (double t = 0.01; t <= cap; t += 0.01) {
    if (road.on_road({c.x + t * d.x, c.y + t * d.y}, 0.1)) {
      last_on = t;
    } else if (t - last_on >= 0.5) {
      break;
    }
  }
  return last_on;
}

// The narrowest free width beside any parked car, by sampling points across the corridor every
// centimetre at stations every 0.137 m (no line clipping, unlike the generator), within the
// corridor's lane extents and the road surface around the path (road_edge).
double sampled_min_gap(const sim::Scenario& s, const sim::RoadNetwork& net) {
  static std::map<const sim::RoadNetwork*, std::unique_ptr<sim::RoadSurface>> roads;
  auto& road = roads[&net];
  if (!road) road = std::make_unique<sim::RoadSurface>(net);
  const sim::RoutePath path = sim::RoutePath::build(net, s.ego.route, s.ego.start_lane, s.file);
  std::vector<sim::OrientedBox> boxes;
  for (const auto& c : s.parked) boxes.push_back(sim::parked_box(net, c));
  double worst = INFINITY;
  for (double st = 0.0; st < path.length(); st += 0.137) {
    const sim::Point2 c = path.point_at(st);
    const double h = path.heading_at(st);
    auto [left, right] = sim::lane_extent(net, *path.pieces()[path.piece_at(st)].lane, s.corridor);
    bool near = false;  // stations far from every car cannot be beside one
    for (const auto& b : boxes) near = near || std::hypot(b.x - c.x, b.y - c.y) < 15.0;
    if (!near) continue;
    if (road->on_road(c, 0.1)) {
      const sim::Point2 n{-std::sin(h), std::cos(h)};
      left = std::min(left, road_edge(*road, c, n, left + 0.5));
      right = std::max(right, -road_edge(*road, c, {-n.x, -n.y}, -right + 0.5));
    }
    bool hit = false;
    double run = 0.0, best = 0.0;
    for (double t = right; t <= left; t += 0.01) {
      const sim::Point2 p{c.x - t * std::sin(h), c.y + t * std::cos(h)};
      bool occ = false;
      for (const auto& b : boxes) occ = occ || inside(b, p);
      hit = hit || occ;
      run = occ ? 0.0 : run + 0.01;
      best = std::max(best, run);
    }
    if (hit) worst = std::min(worst, best);
  }
  return worst;
}

// Heading of a polyline over its first (at_end = false) or last metre.
double end_heading(const planner::Polyline2& p, bool at_end) {
  double acc = 0.0;
  if (at_end) {
    size_t k = p.size() - 1;
    while (k > 0 && acc < 1.0) {
      acc += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
      --k;
    }
    return std::atan2(p.back().y - p[k].y, p.back().x - p[k].x);
  }
  size_t k = 0;
  while (k + 1 < p.size() && acc < 1.0) {
    acc += std::hypot(p[k + 1].x - p[k].x, p[k + 1].y - p[k].y);
    ++k;
  }
  return std::atan2(p[k].y - p[0].y, p[k].x - p[0].x);
}

// The sharpest junction passage up to the goal, by the chord of the arc: R = c / (2 sin(a/2)),
// with the turn angle from the lanes before and after (passages under 30 degrees excluded).
double sharpest_turn(const sim::Scenario& s, const sim::RoadNetwork& net) {
  const sim::RoutePath path = sim::RoutePath::build(net, s.ego.route, s.ego.start_lane, s.file);
  const auto& pc = path.pieces();
  double r = INFINITY;
  for (size_t k = 1; k + 1 < pc.size(); ++k) {
    if (!pc[k].lane->internal || pc[k - 1].lane->internal) continue;
    size_t e = k;
    while (pc[e + 1].lane->internal) ++e;
    const double a = std::abs(std::remainder(
        end_heading(pc[e + 1].lane->shape, false) - end_heading(pc[k - 1].lane->shape, true),
        2.0 * M_PI));
    if (a < M_PI / 6.0) continue;
    const planner::Point2 p = pc[k].lane->shape.front(), q = pc[e].lane->shape.back();
    r = std::min(r, std::hypot(q.x - p.x, q.y - p.y) / (2.0 * std::sin(0.5 * a)));
  }
  return r;
}

// Two circles of the default vehicle (4.9 x 1.9 m, wheelbase 3.0, rear overhang 0.9): radius
// hypot(1.0, 0.95) = 1.3793 m; the passable gap 2 * 1.3793 + 2 * 0.3 = 3.3586 m.
constexpr double kPassable = 3.3586;
constexpr double kNarrow = 1.9 + 0.6;
// wheelbase / tan(0.55) = 3.0 / 0.61311
constexpr double kMinRadius = 4.893;

const char* kAll[] = {"berlin_passable", "berlin_narrow", "hersfeld_passable", "hersfeld_narrow"};

}  // namespace

TEST(RandomFamily, UniformMappingIsTheTop53Bits) {
  std::mt19937_64 g(7), h(7);
  for (int k = 0; k < 100; ++k) {
    const double u = sim::unit_uniform(g);
    EXPECT_EQ(u, std::ldexp(static_cast<double>(h() >> 11), -53));
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  // The standard fixes mt19937_64's 10000th output; our mapping then fixes the doubles.
  std::mt19937_64 d;
  d.discard(9999);
  EXPECT_EQ(d(), 9981545732273789042ULL);
}

TEST(RandomFamily, SameSeedSameTextOtherSeedsDiffer) {
  for (const char* fam : kAll) {
    std::set<std::string> texts;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const std::string a = draw_and_load(fam, seed).text;
      EXPECT_EQ(a, draw_and_load(fam, seed).text) << fam << " seed " << seed;
      texts.insert(a.substr(a.find('\n')));  // the first line names the seed
    }
    EXPECT_EQ(texts.size(), 8u) << fam;
  }
}

// Points every 10 cm around the car's outline at its start, its sides `room` farther out, that
// are not on the road.
int start_outline_off_road(const sim::Scenario& s, const sim::RoadNetwork& net,
                           const sim::RoadSurface& road, double room = 0.0) {
  const sim::RoutePath path = sim::RoutePath::build(net, s.ego.route, s.ego.start_lane, s.file);
  const double st = path.s_of(s.ego.route[0], s.ego.start_pos);
  const sim::Point2 c = path.point_at(st);
  const double h = path.heading_at(st);
  const auto& v = s.ego.vehicle;
  const double lo = -v.rear_overhang, hi = v.length - v.rear_overhang, w = 0.5 * v.width + room;
  int off = 0;
  auto check = [&](double u, double t) {
    off += road.on_road(
               {c.x + u * std::cos(h) - t * std::sin(h), c.y + u * std::sin(h) + t * std::cos(h)})
               ? 0
               : 1;
  };
  for (double u = lo; u <= hi; u += 0.1) check(u, -w), check(u, w);
  for (double t = -w; t <= w; t += 0.1) check(lo, t), check(hi, t);
  return off;
}

TEST(RandomFamily, EveryDrawLoadsAndValidatesAgainstItsMap) {
  for (const char* fam : kAll) {
    for (std::uint64_t seed = 1; seed <= 25; ++seed) {
      const Drawn d = draw_and_load(fam, seed);
      const sim::RoadNetwork& net = network(d.scenario.map);
      EXPECT_NO_THROW(sim::validate_scenario(d.scenario, net)) << fam << " seed " << seed;
      static std::map<std::string, sim::RoadSurface> roads;
      auto road = roads.find(d.scenario.map);
      if (road == roads.end()) road = roads.try_emplace(d.scenario.map, net).first;
      // The car stands on the road at its start (hersfeld_passable-18 stuck out over a junction).
      EXPECT_EQ(start_outline_off_road(d.scenario, net, road->second), 0)
          << fam << " seed " << seed;
      EXPECT_EQ(d.scenario.expect, "success");
      EXPECT_DOUBLE_EQ(d.scenario.loop.obstacle_margin, 0.3);
    }
  }
}

// Room beside the car at its start: hersfeld_passable-84 started at 5.9 m/s with its front corner
// 0.1 m from an island just beyond its 3.8 m lane, heading towards it, and left the road.
TEST(RandomFamily, EveryStartLeavesRoomBesideTheCar) {
  for (std::uint64_t seed = 80; seed <= 90; ++seed) {
    const Drawn d = draw_and_load("hersfeld_passable", seed);
    const sim::RoadNetwork& net = network(d.scenario.map);
    static const sim::RoadSurface road(net);
    EXPECT_EQ(start_outline_off_road(d.scenario, net, road, 0.2), 0) << "seed " << seed;
  }
}

TEST(RandomFamily, PassableGapsAndTurnsHoldOnTheDrawnGeometry) {
  int cars = 0;
  for (const char* fam : {"berlin_passable", "hersfeld_passable"}) {
    for (std::uint64_t seed = 1; seed <= 25; ++seed) {
      const Drawn d = draw_and_load(fam, seed);
      const sim::RoadNetwork& net = network(d.scenario.map);
      cars += d.scenario.parked.size();
      // Sampling at 1 cm may see up to 2 cm less than the exact gap.
      EXPECT_GE(sampled_min_gap(d.scenario, net), kPassable - 0.02) << fam << " seed " << seed;
      EXPECT_GE(sharpest_turn(d.scenario, net), 0.9 * kMinRadius) << fam << " seed " << seed;
    }
  }
  EXPECT_GT(cars, 50);  // the rule is exercised, not vacuous
}

// A drawn start is no faster than a careful driver arrives at the turns ahead: v^2 <= 1.5 R +
// 3 d for every turn of radius R beginning d ahead. hersfeld_passable seed 12 drew 5.859 m/s on
// the first 0.1 m of its route, where a 14.6 m turn begins; the closed loop found no plan
// (planner_failure at 1.0 s) and solves its first cycle from 5.0 m/s or less.
TEST(RandomFamily, StartsNoFasterThanTheTurnsAheadAllow) {
  int capped = 0;
  for (const char* fam : {"berlin_passable", "hersfeld_passable"}) {
    for (std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}) {
      const Drawn d = draw_and_load(fam, seed);
      const sim::RoadNetwork& net = network(d.scenario.map);
      const sim::RoutePath path =
          sim::RoutePath::build(net, d.scenario.ego.route, d.scenario.ego.start_lane, "x");
      const double st = path.s_of(d.scenario.ego.route[0], d.scenario.ego.start_pos);
      const double v = d.scenario.ego.start_speed;
      for (const sim::PathTurn& t : path.turns()) {
        if (t.s1 <= st || !std::isfinite(t.radius)) continue;
        EXPECT_LE(v * v, 1.5 * t.radius + 3.0 * std::max(0.0, t.s0 - st) + 1e-9)
            << fam << " seed " << seed << ": turn at " << t.s0;
      }
      capped += std::abs(v - sim::approach_speed(path, st)) < 1e-3;
    }
  }
  EXPECT_GE(capped, 2);  // berlin_passable-4 and hersfeld_passable-12 are capped
  const Drawn h12 = draw_and_load("hersfeld_passable", 12);
  EXPECT_LT(h12.scenario.ego.start_speed, 5.0);
}

// The duration covers the drive (20 s + 2.5 times the route from the start to the goal at the
// target speed, the families' setting; the drawn length it took before could be short of the
// route) and the longest red of every light on the route (hersfeld_passable-91 stood 20 s at
// a red light and timed out 2 s after it turned green).
TEST(RandomFamily, TheDurationCoversTheDriveAndTheLongestRedOfEveryLight) {
  int with_lights = 0;
  for (const char* fam : {"berlin_passable", "hersfeld_passable"}) {
    for (std::uint64_t seed = 1; seed <= 25; ++seed) {
      const Drawn d = draw_and_load(fam, seed);
      const sim::RoadNetwork& net = network(d.scenario.map);
      const sim::EgoSpec& e = d.scenario.ego;
      const sim::RoutePath path = sim::RoutePath::build(net, e.route, e.start_lane, "x");
      const double route = path.s_of(e.goal_edge, e.goal_pos) - path.s_of(e.route[0], e.start_pos);
      const double red = sim::route_signal_wait(net, e.route);
      with_lights += red > 0.0;
      EXPECT_NEAR(d.scenario.duration, 20.0 + 2.5 * route / e.target_speed + red, 1.0)
          << fam << " seed " << seed;
    }
  }
  EXPECT_GE(with_lights, 3);  // the rule is exercised, not vacuous
}

TEST(RandomFamily, NarrowGapsLieBetweenTheCarsWidthAndThePassableGap) {
  for (const char* fam : {"berlin_narrow", "hersfeld_narrow"}) {
    for (std::uint64_t seed = 1; seed <= 25; ++seed) {
      const Drawn d = draw_and_load(fam, seed);
      const double g = sampled_min_gap(d.scenario, network(d.scenario.map));
      ASSERT_FALSE(d.scenario.parked.empty());
      EXPECT_GE(g, kNarrow - 0.02) << fam << " seed " << seed;
      EXPECT_LT(g, kPassable) << fam << " seed " << seed;
    }
  }
}

TEST(RandomFamily, ThresholdsFollowTheVehicle) {
  planner::VehicleParams v;
  EXPECT_NEAR(sim::passable_gap(v, 0.3), kPassable, 1e-4);
  EXPECT_NEAR(sim::narrow_gap(v, 0.3), kNarrow, 1e-12);
  EXPECT_NEAR(sim::min_turning_radius(v, 0.55), kMinRadius, 1e-3);
}

TEST(RandomFamily, GivesUpWithAClearErrorAfterTheAttemptBound) {
  const std::string file = (fs::temp_directory_path() / "family_impossible.yaml").string();
  std::ofstream(file) << "name: impossible\nmap: " << TESTBED_MAPS
                      << "/narrow_street.net.xml\nroute_length: [4000, 5000]\nmax_attempts: 7\n";
  const sim::RandomFamily f = sim::load_random_family(file);
  try {
    sim::draw_scenario(f, network(f.map), 1, "x.net.xml", "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("family impossible: no acceptable draw in 7 attempts"),
              std::string::npos)
        << e.what();
  }
}

namespace {

std::string parse_error(const std::string& yaml) {
  try {
    sim::parse_random_family(YAML::Load(yaml), "campaign.yaml", "families[2]", TESTBED_MAPS);
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), "campaign.yaml");
    return e.field();
  }
  return "(no error)";
}

}  // namespace

TEST(RandomFamily, ParseErrorsNameTheField) {
  const std::string m = "map: real_bad_hersfeld.net.xml\n";
  EXPECT_EQ(parse_error(m), "(no error)");
  EXPECT_EQ(parse_error(m + "route_lenght: [1, 2]\n"), "families[2].route_lenght");
  EXPECT_EQ(parse_error(m + "route_length: [300, 100]\n"), "families[2].route_length");
  EXPECT_EQ(parse_error(m + "route_length: [.nan, 100]\n"), "families[2].route_length[0]");
  EXPECT_EQ(parse_error(m + "route_length: [1, 2, 3]\n"), "families[2].route_length");
  EXPECT_EQ(parse_error(m + "parked: {width: [1.8, 30]}\n"), "families[2].parked.width");
  EXPECT_EQ(parse_error(m + "parked: {colour: red}\n"), "families[2].parked.colour");
  EXPECT_EQ(parse_error(m + "gap: wide\n"), "families[2].gap");
  EXPECT_EQ(parse_error(m + "corridor: everywhere\n"), "families[2].corridor");
  EXPECT_EQ(parse_error(m + "traffic: {behind: {period: [0, 5]}}\n"),
            "families[2].traffic.behind.period");
  EXPECT_EQ(parse_error(m + "traffic: {oncoming: sometimes}\n"), "families[2].traffic.oncoming");
  EXPECT_EQ(parse_error(m + "target_speed: [5, 90]\n"), "families[2].target_speed");
  EXPECT_EQ(parse_error(m + "vehicle: {wheelbase: 4.5, rear_overhang: 0.6}\n"),
            "families[2].vehicle.wheelbase");
  EXPECT_EQ(parse_error(m + "max_attempts: 2.5\n"), "families[2].max_attempts");
  EXPECT_EQ(parse_error("map: nowhere.net.xml\n"), "families[2].map");
  EXPECT_EQ(parse_error("name: x\n"), "families[2].map");
  EXPECT_EQ(parse_error(m + "name: Bad Name\n"), "families[2].name");
}

TEST(RandomFamily, ParsedValuesAndDefaults) {
  const sim::RandomFamily f = sim::parse_random_family(
      YAML::Load("map: real_bad_hersfeld.net.xml\nroute_length: 120\nparked: {density: [0, 2]}\n"
                 "gap: narrow\ntraffic: {behind: off, oncoming: {period: [5, 9], speed: 8}}\n"),
      "c.yaml", "", TESTBED_MAPS);
  EXPECT_EQ(f.map, fs::path(std::string(TESTBED_MAPS) + "/real_bad_hersfeld.net.xml")
                       .lexically_normal()
                       .string());
  EXPECT_EQ(f.route_length.min, 120.0);
  EXPECT_EQ(f.route_length.max, 120.0);
  EXPECT_EQ(f.parked_density.max, 2.0);
  EXPECT_EQ(f.gap, sim::GapClass::kNarrow);
  EXPECT_FALSE(f.behind.enabled);
  EXPECT_TRUE(f.oncoming.enabled);
  EXPECT_EQ(f.oncoming.speed.min, 8.0);
  EXPECT_EQ(f.vehicle.length, planner::VehicleParams{}.length);
  EXPECT_EQ(f.corridor, sim::CorridorMode::kWholeRoad);
}
