# Regression (issue 8, stalls: berlin_passable seed 11 of the default campaign, run berlin_passable-11):
# a left turn from 20553068#3 into 166142947#1 inside a wide junction: the car followed
# the lane's centre line to the corner, turned at full lock too late, stood pointing at the
# corridor's outer side and ended `stuck` 140 m before the goal (4b182ec's testbed). The planner's reference is now
# eased through sharp bends (drivable_reference.hpp: wide before the bend, inside at its apex);
# the run reaches its goal.
name: real_berlin_wide_left_turn
map: ../maps/real_berlin_adlershof.net.xml
duration: 91.0
seed: 11
ego:
  route: [20553068#3, 166142947#1, -187123053#6, -187123053#5, 23913526#0]
  start: {lane: 1, pos: 4.402, speed: 5.997}
  goal: {edge: -187123053#5, pos: 14.103}
  target_speed: 6.189
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: 166142947#1, lane: 1, pos: 11.939, lat: -0.295, length: 4.516, width: 1.794, angle: -3.973}
  - {edge: 166142947#1, lane: 1, pos: 18.802, lat: -0.426, length: 5.135, width: 1.89, angle: 2.891}
  - {edge: 166142947#1, lane: 1, pos: 39.874, lat: -0.585, length: 4.209, width: 1.722, angle: 0.867}
  - {edge: 166142947#1, lane: 1, pos: 55.522, lat: -0.31, length: 5.072, width: 1.768, angle: -3.211}
traffic:
  flows:
    - {route: [20553068#3, 166142947#1, -187123053#6, -187123053#5, 23913526#0], lane: 1, period: 14.758, speed: 8.639, begin: 2.0}
    - {route: [-23913526#0, 187123053#5, 187123053#6, -152839426, -20553068#3], lane: 1, period: 12.943, speed: 7.448}
loop: {obstacle_margin: 0.3}
expect: success
