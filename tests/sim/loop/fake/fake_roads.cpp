#include "fake_roads.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace sim::fake {
namespace {

double polyline_length(const Polyline2& p) {
  double s = 0.0;
  for (size_t k = 1; k < p.size(); ++k) s += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
  return s;
}

// A SUMO network file's text with one edge of the given lane centre lines, lane 0 first.
std::string network_xml(const std::vector<Polyline2>& lanes, double width) {
  std::ostringstream xml;
  xml.precision(12);
  xml << "<net>\n  <edge id=\"E0\" from=\"J0\" to=\"J1\">\n";
  for (size_t k = 0; k < lanes.size(); ++k) {
    xml << "    <lane id=\"E0_" << k << "\" index=\"" << k << "\" speed=\"13.89\" length=\""
        << polyline_length(lanes[k]) << "\" width=\"" << width << "\" shape=\"";
    for (size_t i = 0; i < lanes[k].size(); ++i)
      xml << (i ? " " : "") << lanes[k][i].x << ',' << lanes[k][i].y;
    xml << "\"/>\n";
  }
  xml << "  </edge>\n</net>\n";
  return xml.str();
}

}  // namespace

RoadNetwork straight_road(double length, int lanes, double width) {
  std::vector<Polyline2> shapes;
  for (int k = 0; k < lanes; ++k) shapes.push_back({{0.0, k * width}, {length, k * width}});
  return RoadNetwork::parse(network_xml(shapes, width), "fake straight road");
}

RoadNetwork curved_road(double radius, double angle, int lanes, double width) {
  std::vector<Polyline2> shapes;
  const int n = std::max(2, static_cast<int>(std::ceil(radius * angle)) + 1);
  for (int k = 0; k < lanes; ++k) {
    const double r = radius - k * width;
    Polyline2 line;
    for (int i = 0; i < n; ++i) {
      const double phi = angle * i / (n - 1);
      line.push_back({r * std::sin(phi), radius - r * std::cos(phi)});
    }
    shapes.push_back(line);
  }
  return RoadNetwork::parse(network_xml(shapes, width), "fake curved road");
}

}  // namespace sim::fake
