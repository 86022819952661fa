# Regression (issue 8, "other planner failures"; berlin_passable seed 14): Altheider Strasse,
# 9.3 m/s, parked cars in the ego's lane in two rows (57.7-70.7 m and 98-146 m, 22 m apart),
# the second ending 8 m before a junction; an oncoming flow every 20 s. The gap acceptance
# before a row (limit_before_pass, sim/loop/src/pass_gap.cpp) looked at the first row only, and
# left a row ending at a junction to the planner: the second row was decided once the ego was
# beside it, committed, with the oncoming car 68 m ahead and too close to be held. Every plan
# ended infeasible beside the row: planner_failure at 13.9 s. Now every row ahead is decided in
# order, and a vehicle is held past the junction at the row's end: the oncoming car waits there
# and the ego reaches its goal at 28.8 s.
# Drawn by `testbed draw` from family berlin_passable, seed 14 (attempt 1): route 250.815 m over 3 edges, 8 parked cars (narrowest gap 4.045 m), sharpest turn none (car 4.893 m).
name: real_berlin_second_row_before_junction
map: ../maps/real_berlin_adlershof.net.xml
duration: 88.0
seed: 14
ego:
  route: ['-140964905#8', '-140964905#5', '-140964905#2']
  start: {lane: 0, pos: 1.375, speed: 1.971}
  goal: {edge: '-140964905#2', pos: 9.265}
  target_speed: 9.301
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-140964905#8', lane: 0, pos: 57.722, lat: -0.396, length: 5.162, width: 1.726, angle: -2.593}
  - {edge: '-140964905#8', lane: 0, pos: 70.654, lat: -0.488, length: 5.178, width: 1.79, angle: 3.754}
  - {edge: '-140964905#8', lane: 0, pos: 97.994, lat: -0.519, length: 4.614, width: 1.784, angle: -0.106}
  - {edge: '-140964905#8', lane: 0, pos: 114.627, lat: -0.518, length: 4.367, width: 1.768, angle: -0.484}
  - {edge: '-140964905#8', lane: 0, pos: 132.484, lat: -0.302, length: 4.932, width: 1.798, angle: -3.238}
  - {edge: '-140964905#8', lane: 0, pos: 145.928, lat: -0.614, length: 4.601, width: 1.822, angle: -1.253}
  - {edge: '-140964905#5', lane: 0, pos: 29.561, lat: -0.28, length: 4.446, width: 1.83, angle: 3.263}
  - {edge: '-140964905#5', lane: 0, pos: 37.67, lat: -0.453, length: 4.35, width: 1.838, angle: -0.163}
traffic:
  flows:
    - {route: ['-140964905#8', '-140964905#5', '-140964905#2'], lane: 0, period: 9.489, speed: 8.421, begin: 2.0}
    - {route: ['140964905#2', '140964905#5', '140964905#8'], lane: 0, period: 19.977, speed: 9.654}
loop: {obstacle_margin: 0.3}
expect: success
