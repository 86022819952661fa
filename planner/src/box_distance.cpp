// Signed distance from a point to an oriented box, computed in the box's frame and rotated back.

#include "planner/box_distance.hpp"

#include <cmath>

namespace planner {

BoxDistance box_distance(Point2 p, const PredictedBox& pose) {
  const double half_length = 0.5 * pose.length, half_width = 0.5 * pose.width;
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const double rx = p.x - pose.x, ry = p.y - pose.y;
  const double u = c * rx + s * ry, w = -s * rx + c * ry;  // along and across the box
  const double su = u >= 0.0 ? 1.0 : -1.0, sw = w >= 0.0 ? 1.0 : -1.0;
  const double du = std::abs(u) - half_length, dw = std::abs(w) - half_width;
  BoxDistance out;
  double gu = 0.0, gw = 0.0, huu = 0.0, huw = 0.0, hww = 0.0;  // in the box frame
  if (du > 0.0 && dw > 0.0) {                                  // beside a corner
    out.dist = std::hypot(du, dw);
    const double nu = du / out.dist, nw = dw / out.dist;
    gu = su * nu;
    gw = sw * nw;
    huu = (1.0 - nu * nu) / out.dist;
    huw = -su * sw * nu * nw / out.dist;
    hww = (1.0 - nw * nw) / out.dist;
  } else if (du >= dw) {  // beside an end, or inside nearer an end
    out.dist = du;
    gu = su;
  } else {  // beside a side, or inside nearer a side
    out.dist = dw;
    gw = sw;
  }
  // Back to the map frame: grad = R g, hess = R H R^T with R = [c -s; s c].
  out.grad[0] = c * gu - s * gw;
  out.grad[1] = s * gu + c * gw;
  out.hess[0] = c * c * huu - 2.0 * c * s * huw + s * s * hww;
  out.hess[1] = c * s * (huu - hww) + (c * c - s * s) * huw;
  out.hess[2] = s * s * huu + 2.0 * c * s * huw + c * c * hww;
  return out;
}

}  // namespace planner
