#pragma once
/// @file road_network.hpp
/// The road geometry of a SUMO network (.net.xml), read directly from the file: lanes with their
/// centre lines and widths, edges, connections through junctions, junction shapes. The corridor
/// builder, the road-departure check and the renderer work from this value type; SUMO itself is
/// only needed to simulate traffic.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "planner/types.hpp"

namespace sim {

using planner::Point2;
using planner::Polyline2;

struct Lane {
  std::string id;
  std::string edge;
  int index = 0;          ///< 0 is the rightmost lane
  double width = 3.2;     ///< [m]
  double speed = 13.89;   ///< limit [m/s]
  double length = 0.0;    ///< [m], as SUMO states it
  Polyline2 shape;        ///< centre line in driving direction
  bool internal = false;  ///< inside a junction
  bool passenger = true;  ///< passenger cars may use it
};

struct Edge {
  std::string id;
  std::string from, to;  ///< junction ids (empty for internal edges)
  bool internal = false;
  std::vector<int> lanes;  ///< indices into RoadNetwork::lanes(), by lane index
};

struct Connection {
  std::string from_edge, to_edge;
  int from_lane = 0, to_lane = 0;
  std::string via;      ///< internal lane id the connection drives through (may be empty)
  std::string tl;       ///< the traffic light controlling it (empty: none)
  int link_index = -1;  ///< its link in the light's phase states
};

/// One phase of a traffic light's program: its states by link (SUMO's letters) and how long it
/// can last (maxDur for an actuated light, else its duration) [s].
struct SignalPhase {
  double duration = 0.0;
  std::string state;
};

struct Junction {
  std::string id;
  std::string type;
  Polyline2 shape;  ///< outline (closed implicitly)
  std::vector<std::string> internal_lanes;
};

class RoadNetwork {
 public:
  /// Reads a .net.xml file. Throws InputError naming the file for a missing or malformed file.
  static RoadNetwork load(const std::string& path);
  /// The same from the text of a network file (`name` stands for the file in errors): networks
  /// made in memory, for tests without files.
  static RoadNetwork parse(const std::string& xml, const std::string& name);

  const std::string& path() const { return path_; }
  const std::vector<Lane>& lanes() const { return lanes_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const std::vector<Connection>& connections() const { return connections_; }
  const std::vector<Junction>& junctions() const { return junctions_; }
  /// The phases of traffic light `id`'s (first) program, or null.
  const std::vector<SignalPhase>* signal(const std::string& id) const;

  const Edge* edge(const std::string& id) const;
  const Lane* lane(const std::string& id) const;
  /// Lane `index` of an edge, or null.
  const Lane* lane(const std::string& edge, int index) const;
  /// Connections from a lane of `from_edge` (any lane if from_lane < 0) to `to_edge`.
  std::vector<const Connection*> connections(const std::string& from_edge, int from_lane,
                                             const std::string& to_edge) const;
  /// The internal lanes a connection drives through, in order (empty if it has none).
  std::vector<const Lane*> via_lanes(const Connection& c) const;
  /// The edge running the other way between the same junctions, or null.
  const Edge* opposite(const Edge& e) const;
  /// The junction an internal lane belongs to, or null.
  const Junction* junction_of(const std::string& internal_lane) const;
  /// Bounding box of all lane shapes: min x, min y, max x, max y.
  std::array<double, 4> bounds() const;

 private:
  struct Reader;
  std::string path_;
  std::vector<Lane> lanes_;
  std::vector<Edge> edges_;
  std::vector<Connection> connections_;
  std::vector<Junction> junctions_;
  std::map<std::string, std::vector<SignalPhase>> signals_;
  std::map<std::string, int> lane_index_, edge_index_;
  std::map<std::string, std::string> internal_next_;
  std::map<std::string, int> junction_of_lane_;
};

/// Point at SUMO lane position `pos` (scaled from the lane's length to its shape) offset `lat`
/// to the left, and the lane's heading there [rad].
Point2 lane_point(const Lane& lane, double pos, double lat, double* heading);

/// Parses a SUMO shape attribute "x,y x,y ...". Returns false on malformed text.
bool parse_shape(const std::string& text, Polyline2* out);

}  // namespace sim
