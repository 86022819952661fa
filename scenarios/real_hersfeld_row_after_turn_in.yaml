# Regression (issue 8, class 6: passes with no safe end; hersfeld_passable seed 56 of the
# default campaign at 308bbec, run hersfeld_passable-56): the ego turns in at a junction beside
# a 39 m row of four parked cars that takes its lane, and an oncoming car comes at 9.5 m/s,
# 115 m away. The gap acceptance before rows left rows that begin at a junction to the planner
# (the ego must not wait there for cars queueing at their light beside the row,
# real_hersfeld_keep_junction_clear), holds included: the car was never held, and beside the
# row the ego could neither finish the pass nor stop clear (planner_failure at 21.1 s,
# e107772's testbed). Such rows now hold oncoming cars that can still stop; only the wait is
# the planner's (sim/loop/src/pass_gap.cpp): one hold, and the ego reaches its goal at 27.6 s.
# Drawn by `testbed draw` from family hersfeld_passable, seed 56 (attempt 1): route 207.731 m over 5 edges, 4 parked cars (narrowest gap 3.952 m), sharpest turn 9.329 m (car 4.893 m).
name: real_hersfeld_row_after_turn_in
map: ../maps/real_bad_hersfeld.net.xml
duration: 79.0
seed: 56
ego:
  route: ['104709810#0', '104709810#2', '624255414#0', '128897281#0', '26013146#0']
  start: {lane: 0, pos: 2.862, speed: 3.329}
  goal: {edge: '26013146#0', pos: 77.169}
  target_speed: 8.832
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '26013146#0', lane: 0, pos: 11.617, lat: -0.309, length: 4.842, width: 1.902, angle: 2.001}
  - {edge: '26013146#0', lane: 0, pos: 17.634, lat: -0.325, length: 4.857, width: 1.883, angle: -1.837}
  - {edge: '26013146#0', lane: 0, pos: 33.855, lat: -0.371, length: 4.995, width: 1.878, angle: -3.15}
  - {edge: '26013146#0', lane: 0, pos: 45.154, lat: -0.229, length: 5.059, width: 1.948, angle: 2.376}
traffic:
  flows:
    - {route: ['104709810#0', '104709810#2', '624255414#0', '128897281#0', '26013146#0'], lane: 0, period: 9.032, speed: 6.372, begin: 2.0}
    - {route: ['-26013146#4', '-128897281#1', '-624255414#1'], lane: 0, period: 14.452, speed: 9.614}
loop: {obstacle_margin: 0.3}
expect: success
