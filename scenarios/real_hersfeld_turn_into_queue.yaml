# Regression (issue 8, stalls: hersfeld_passable seed 1 of the default campaign, run hersfeld_passable-1):
# a right turn into a street where SUMO's cars queue: the car arrived pointing past the
# turn beside them and ended `stuck` 7 m before the goal (4b182ec's testbed). The planner's reference is now
# eased through sharp bends (drivable_reference.hpp: wide before the bend, inside at its apex);
# the run reaches its goal.
name: real_hersfeld_turn_into_queue
map: ../maps/real_bad_hersfeld.net.xml
duration: 77.0
seed: 1
ego:
  route: [101371626#0, 101371626#1, -85131428#2]
  start: {lane: 0, pos: 9.202, speed: 2.39}
  goal: {edge: -85131428#2, pos: 1.0}
  target_speed: 6.761
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: 101371626#0, lane: 0, pos: 31.238, lat: -0.453, length: 4.895, width: 1.862, angle: 2.322}
  - {edge: 101371626#1, lane: 0, pos: 55.968, lat: -0.529, length: 4.289, width: 1.839, angle: 2.317}
  - {edge: 101371626#1, lane: 0, pos: 72.494, lat: -0.62, length: 4.658, width: 1.777, angle: -1.426}
traffic:
  flows:
    - {route: [101371626#0, 101371626#1, -85131428#2], lane: 0, period: 11.373, speed: 9.554, begin: 2.0}
    - {route: [85131428#0, -101371626#1, -101371626#0], lane: 0, period: 12.447, speed: 6.154}
loop: {obstacle_margin: 0.3}
expect: success
