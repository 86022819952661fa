# Was a known failure (scenarios/known_failures/ from f506684 to dc9a362): fixed on its branch
# (stalls) by the eased reference, it ended `timeout`, later `stuck` ("no progress for 10 s",
# 29.8 m before the goal at 91.1 s with dc9a362's testbed), creeping from 72 s on beside a parked
# car before the turn; it passed with warm_tail_steps 0 (74.6 s). The cold rescues of its stalled
# cycles at the target speed (8.0 m/s) found nothing better; the replanner now solves such a
# cycle once more at the bend's speed and keeps that plan if it covers more within the stall
# check's window (sim/loop/src/replanner.cpp): one such rescue at 73.6 s, goal at 81.5 s.
# Regression (issue 8, stalls: hersfeld_passable seed 10 of the default campaign, run hersfeld_passable-10):
# a sharp left turn after passing a parked car: the car arrived pointing past the turn with
# its front at the outer side and ended `stuck` 20 m before the goal (4b182ec's testbed). The planner's reference is now
# eased through sharp bends (drivable_reference.hpp: wide before the bend, inside at its apex);
# the run reaches its goal.
name: real_hersfeld_sharp_left_turn
map: ../maps/real_bad_hersfeld.net.xml
duration: 95.0
seed: 10
ego:
  route: [680563955, 157571148#0, -26222421#1, -157539102#1]
  start: {lane: 0, pos: 3.401, speed: 2.419}
  goal: {edge: -157539102#1, pos: 1.0}
  target_speed: 8.049
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: 680563955, lane: 0, pos: 44.496, lat: -0.387, length: 5.119, width: 1.851, angle: 3.18}
  - {edge: 157571148#0, lane: 0, pos: 16.85, lat: -0.345, length: 4.42, width: 1.873, angle: -3.627}
  - {edge: -26222421#1, lane: 0, pos: 88.264, lat: -0.313, length: 4.513, width: 1.794, angle: -2.89}
traffic:
  flows:
    - {route: [680563955, 157571148#0, -26222421#1, -157539102#1], lane: 0, period: 8.511, speed: 7.211, begin: 2.0}
    - {route: [157539102#0, 26222421#0], lane: 0, period: 10.055, speed: 7.377}
loop: {obstacle_margin: 0.3}
expect: success
