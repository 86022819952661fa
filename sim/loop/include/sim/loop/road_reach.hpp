#pragma once
/// @file road_reach.hpp
/// How far the road surface reaches to each side of the ego's path: the distance along the
/// path's normal from its centre line to where the road (lanes and junction outlines) ends. The
/// corridor builder clips the corridor's sides to it, so that a corridor built from lane extents
/// and junction outlines does not reach over a traffic island between two roads that fork
/// (issue 8: berlin_passable-5 and -8 drove over one at (2969, 1070) of the Berlin map).

#include <vector>

#include "sim/scenario/road_surface.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {

class RoadReach {
 public:
  /// Samples the reach every `step` metres along the path, marching along the normal in steps of
  /// `march` metres up to `cap` metres. Where the centre line itself is off the road, the reach
  /// is unlimited there (nothing to clip against).
  RoadReach(const RoutePath& path, const RoadSurface& road, double step = 0.5, double march = 0.1,
            double cap = 8.0);

  /// Least reach to the left (side > 0) or right (side < 0) over the path's arc lengths [a, b]
  /// [m]: the last on-road sample before the road ends; infinity where the road reaches `cap`
  /// (or the centre line is off the road) everywhere in [a, b].
  double least(double a, double b, int side) const;
  double cap() const { return cap_; }

 private:
  double step_, cap_;
  std::vector<double> left_, right_;
};

}  // namespace sim
