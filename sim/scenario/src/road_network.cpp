#include "sim/scenario/road_network.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <pugixml.hpp>
#include <sstream>

#include "planner/polyline.hpp"
#include "sim/io/errors.hpp"

namespace sim {
namespace {

// A lane is for passenger cars unless its permissions say otherwise.
bool allows_passenger(const std::string& allow, const std::string& disallow) {
  auto has = [](const std::string& list, const std::string& word) {
    std::istringstream in(list);
    std::string w;
    while (in >> w) {
      if (w == word) return true;
    }
    return false;
  };
  if (!allow.empty()) return has(allow, "passenger") || has(allow, "all") || has(allow, "private");
  if (!disallow.empty()) return !(has(disallow, "passenger") || has(disallow, "all"));
  return true;
}

}  // namespace

bool parse_shape(const std::string& text, Polyline2* out) {
  out->clear();
  std::istringstream in(text);
  std::string pair;
  while (in >> pair) {
    const auto c = pair.find(',');
    if (c == std::string::npos) return false;
    char* end = nullptr;
    const double x = std::strtod(pair.c_str(), &end);
    if (end != pair.c_str() + c) return false;
    const char* ys = pair.c_str() + c + 1;
    const double y = std::strtod(ys, &end);
    // A third coordinate (z) may follow.
    if (end == ys || (*end != '\0' && *end != ',')) return false;
    if (!std::isfinite(x) || !std::isfinite(y)) return false;
    out->push_back({x, y});
  }
  return true;
}

Point2 lane_point(const Lane& lane, double pos, double lat, double* heading) {
  const double geom = planner::polyline_length(lane.shape);
  double s = lane.length > 0.0 ? pos * geom / lane.length : pos;
  s = std::clamp(s, 0.0, geom);
  for (size_t k = 0; k + 1 < lane.shape.size(); ++k) {
    const Point2 a = lane.shape[k], b = lane.shape[k + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (s <= len || k + 2 == lane.shape.size()) {
      const double f = len > 0 ? std::min(s / len, 1.0) : 0.0;
      const double h = std::atan2(b.y - a.y, b.x - a.x);
      if (heading) *heading = h;
      return {a.x + f * (b.x - a.x) - lat * std::sin(h), a.y + f * (b.y - a.y) + lat * std::cos(h)};
    }
    s -= len;
  }
  if (heading) *heading = 0.0;
  return lane.shape.back();
}

struct RoadNetwork::Reader {
  static RoadNetwork read(const pugi::xml_document& doc, const std::string& path);
  static void read_edge(const pugi::xml_node& e, const std::string& path, RoadNetwork& n);
  static void read_connections(const pugi::xml_node& net, RoadNetwork& n);
  static void read_junctions(const pugi::xml_node& net, RoadNetwork& n);
  static void read_signals(const pugi::xml_node& net, const std::string& path, RoadNetwork& n);
};

RoadNetwork RoadNetwork::load(const std::string& path) {
  std::error_code ec;
  if (path.empty()) throw InputError("(empty path)", "", "no network file given");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "is a folder, expected a SUMO network file (.net.xml)");
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "", "is not a regular file, expected a SUMO network file (.net.xml)");
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_file(path.c_str());
  if (!ok) {
    if (ok.status == pugi::status_file_not_found || ok.status == pugi::status_io_error) {
      throw InputError(path, "", "cannot open the network file");
    }
    throw InputError(path, "",
                     std::string("malformed XML: ") + ok.description() + " at byte " +
                         std::to_string(ok.offset));
  }
  return Reader::read(doc, path);
}

RoadNetwork RoadNetwork::parse(const std::string& xml, const std::string& name) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_string(xml.c_str());
  if (!ok) {
    throw InputError(name, "",
                     std::string("malformed XML: ") + ok.description() + " at byte " +
                         std::to_string(ok.offset));
  }
  return Reader::read(doc, name);
}

RoadNetwork RoadNetwork::Reader::read(const pugi::xml_document& doc, const std::string& path) {
  const pugi::xml_node net = doc.child("net");
  if (!net) throw InputError(path, "net", "not a SUMO network (no <net> element)");
  RoadNetwork n;
  n.path_ = path;
  for (pugi::xml_node e : net.children("edge")) read_edge(e, path, n);
  read_connections(net, n);
  read_junctions(net, n);
  read_signals(net, path, n);
  if (n.lanes_.empty()) throw InputError(path, "edge", "the network has no lanes");
  return n;
}

// One <edge> with its lanes (crossings and walking areas left out).
void RoadNetwork::Reader::read_edge(const pugi::xml_node& e, const std::string& path,
                                    RoadNetwork& n) {
  Edge edge;
  edge.id = e.attribute("id").as_string();
  const std::string function = e.attribute("function").as_string();
  if (function == "crossing" || function == "walkingarea") return;
  edge.internal = function == "internal";
  edge.from = e.attribute("from").as_string();
  edge.to = e.attribute("to").as_string();
  for (pugi::xml_node l : e.children("lane")) {
    Lane lane;
    lane.id = l.attribute("id").as_string();
    lane.edge = edge.id;
    lane.index = l.attribute("index").as_int();
    lane.width = l.attribute("width").as_double(3.2);
    lane.speed = l.attribute("speed").as_double(13.89);
    lane.length = l.attribute("length").as_double(0.0);
    lane.internal = edge.internal;
    lane.passenger =
        allows_passenger(l.attribute("allow").as_string(), l.attribute("disallow").as_string());
    if (!parse_shape(l.attribute("shape").as_string(), &lane.shape) || lane.shape.size() < 2) {
      throw InputError(path, "lane " + lane.id + ".shape", "expected at least two x,y points");
    }
    n.lane_index_[lane.id] = static_cast<int>(n.lanes_.size());
    n.lanes_.push_back(lane);
  }
  std::vector<int> idx;
  for (size_t k = n.lanes_.size(); k-- > 0 && n.lanes_[k].edge == edge.id;)
    idx.push_back(static_cast<int>(k));
  std::sort(idx.begin(), idx.end(),
            [&n](int a, int b) { return n.lanes_[a].index < n.lanes_[b].index; });
  edge.lanes = idx;
  n.edge_index_[edge.id] = static_cast<int>(n.edges_.size());
  n.edges_.push_back(edge);
}

// The <connection>s between normal edges, and the internal lanes that continue through others.
void RoadNetwork::Reader::read_connections(const pugi::xml_node& net, RoadNetwork& n) {
  for (pugi::xml_node c : net.children("connection")) {
    Connection con;
    con.from_edge = c.attribute("from").as_string();
    con.to_edge = c.attribute("to").as_string();
    con.from_lane = c.attribute("fromLane").as_int();
    con.to_lane = c.attribute("toLane").as_int();
    con.via = c.attribute("via").as_string();
    con.tl = c.attribute("tl").as_string();
    con.link_index = c.attribute("linkIndex").as_int(-1);
    if (con.from_edge.empty()) continue;
    if (con.from_edge[0] == ':') {
      // An internal lane that continues through another internal lane (split left turns).
      if (!con.via.empty())
        n.internal_next_[con.from_edge + "_" + std::to_string(con.from_lane)] = con.via;
      continue;
    }
    n.connections_.push_back(con);
  }
}

// The <junction>s (internal ones left out) with their outlines and internal lanes.
void RoadNetwork::Reader::read_junctions(const pugi::xml_node& net, RoadNetwork& n) {
  for (pugi::xml_node j : net.children("junction")) {
    Junction jn;
    jn.id = j.attribute("id").as_string();
    jn.type = j.attribute("type").as_string();
    if (jn.type == "internal") continue;
    parse_shape(j.attribute("shape").as_string(), &jn.shape);
    std::istringstream lanes(j.attribute("intLanes").as_string());
    std::string id;
    while (lanes >> id) {
      jn.internal_lanes.push_back(id);
      n.junction_of_lane_[id] = static_cast<int>(n.junctions_.size());
    }
    n.junctions_.push_back(jn);
  }
}

// The <tlLogic>s: the first program of each light, its phases' states and longest durations.
void RoadNetwork::Reader::read_signals(const pugi::xml_node& net, const std::string& path,
                                       RoadNetwork& n) {
  for (pugi::xml_node t : net.children("tlLogic")) {
    const std::string id = t.attribute("id").as_string();
    if (n.signals_.count(id) != 0) continue;
    std::vector<SignalPhase> phases;
    for (pugi::xml_node ph : t.children("phase")) {
      SignalPhase p;
      p.duration = ph.attribute("maxDur").as_double(ph.attribute("duration").as_double(-1.0));
      p.state = ph.attribute("state").as_string();
      if (!(p.duration >= 0.0) || !std::isfinite(p.duration))
        throw InputError(path, "tlLogic " + id + ".phase.duration", "expected a number >= 0");
      phases.push_back(std::move(p));
    }
    n.signals_[id] = std::move(phases);
  }
}

const std::vector<SignalPhase>* RoadNetwork::signal(const std::string& id) const {
  const auto it = signals_.find(id);
  return it == signals_.end() ? nullptr : &it->second;
}

const Edge* RoadNetwork::edge(const std::string& id) const {
  const auto it = edge_index_.find(id);
  return it == edge_index_.end() ? nullptr : &edges_[it->second];
}

const Lane* RoadNetwork::lane(const std::string& id) const {
  const auto it = lane_index_.find(id);
  return it == lane_index_.end() ? nullptr : &lanes_[it->second];
}

const Lane* RoadNetwork::lane(const std::string& edge_id, int index) const {
  const Edge* e = edge(edge_id);
  if (e == nullptr) return nullptr;
  for (int k : e->lanes) {
    if (lanes_[k].index == index) return &lanes_[k];
  }
  return nullptr;
}

std::vector<const Connection*> RoadNetwork::connections(const std::string& from_edge, int from_lane,
                                                        const std::string& to_edge) const {
  std::vector<const Connection*> out;
  for (const auto& c : connections_) {
    if (c.from_edge == from_edge && c.to_edge == to_edge &&
        (from_lane < 0 || c.from_lane == from_lane)) {
      out.push_back(&c);
    }
  }
  return out;
}

const Junction* RoadNetwork::junction_of(const std::string& internal_lane) const {
  const auto it = junction_of_lane_.find(internal_lane);
  if (it != junction_of_lane_.end()) return &junctions_[it->second];
  // Internal lanes behind an internal junction (split turns) are not listed by their junction;
  // their id is ":<junction>_<link>_<lane>".
  if (internal_lane.size() < 2 || internal_lane[0] != ':') return nullptr;
  const auto last = internal_lane.rfind('_');
  if (last == std::string::npos || last == 0) return nullptr;
  const auto prev = internal_lane.rfind('_', last - 1);
  if (prev == std::string::npos || prev <= 1) return nullptr;
  const std::string id = internal_lane.substr(1, prev - 1);
  for (const auto& j : junctions_) {
    if (j.id == id) return &j;
  }
  return nullptr;
}

std::vector<const Lane*> RoadNetwork::via_lanes(const Connection& c) const {
  std::vector<const Lane*> out;
  std::string id = c.via;
  for (int guard = 0; !id.empty() && guard < 16; ++guard) {
    const Lane* l = lane(id);
    if (l == nullptr) break;
    out.push_back(l);
    const auto it = internal_next_.find(id);
    id = it == internal_next_.end() ? "" : it->second;
  }
  return out;
}

const Edge* RoadNetwork::opposite(const Edge& e) const {
  if (e.internal) return nullptr;
  for (const auto& o : edges_) {
    if (!o.internal && o.from == e.to && o.to == e.from) return &o;
  }
  return nullptr;
}

std::array<double, 4> RoadNetwork::bounds() const {
  std::array<double, 4> b{
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& l : lanes_) {
    for (const auto& p : l.shape) {
      b[0] = std::min(b[0], p.x);
      b[1] = std::min(b[1], p.y);
      b[2] = std::max(b[2], p.x);
      b[3] = std::max(b[3], p.y);
    }
  }
  return b;
}

}  // namespace sim
