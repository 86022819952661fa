# Regression (issue 8, from hersfeld_passable seed 7 of the default campaign): where the one-way
# 85083290 becomes the two-way 927073459, the lane moves 1.6 m to the right inside a junction
# 3 m long. Along the lane's 3.2 m two circles (2.76 m) had 0.22 m on each side, could not follow
# the jog, and every cold solve from the start ended infeasible: ten planner failures in the
# first second. The closed loop's four circles and the eased centre line (route_jogs.hpp) pass
# it, and the parked car after the bend.
name: real_hersfeld_lane_jog
map: ../maps/real_bad_hersfeld.net.xml
duration: 40.0
seed: 7
ego:
  route: ['85083290', '927073459', '927073458']
  start: {lane: 0, pos: 2.057, speed: 1.307}
  goal: {edge: '927073458', pos: 30.0}
  target_speed: 6.696
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '927073458', lane: 0, pos: 15.727, lat: -0.614, length: 4.762, width: 1.849, angle: -1.207}
traffic:
  flows:
    - {route: ['85083290', '927073459', '927073458'], lane: 0, period: 12.035, speed: 6.507, begin: 2.0}
    - {route: ['-927073458', '-927073459'], lane: 0, period: 17.565, speed: 6.329}
loop: {obstacle_margin: 0.3}
expect: success
