#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "planner/types.hpp"

namespace planner {

CollisionCircles collision_circles(const VehicleParams& veh, int count) {
  if (count < 2 || count > 8)
    throw std::invalid_argument("num_circles: must be in [2, 8], got " + std::to_string(count));
  const double hw = 0.5 * veh.width;
  CollisionCircles c;
  if (count == 2) {
    c.offsets = {0.0, veh.wheelbase};
    c.radius = std::max(std::hypot(veh.rear_overhang, hw), std::hypot(veh.front_overhang(), hw));
    return c;
  }
  // Each circle covers a length / count slice of the body about its centre.
  const double half_slice = 0.5 * veh.length / count;
  for (int i = 0; i < count; ++i) c.offsets.push_back((2 * i + 1) * half_slice - veh.rear_overhang);
  c.radius = std::hypot(half_slice, hw);
  return c;
}

}  // namespace planner
