# Regression (issue 8, class 1: stalls before sharp turns; hersfeld_passable seed 63 of the
# default campaign at ed1a4cf, run hersfeld_passable-63): the ego waits before its row of parked
# cars for an oncoming car, comes out of the row slowly (1.6 m/s at 47.9 s) and close to the
# last parked car, 10 m before a sharp left turn. Each warm plan then went straight on and
# stopped at the turn's inner corner, and the cold rescues of the stalled cycles (47.4-55 s, at
# the target speed of 8.8 m/s) converged to points of local infeasibility: `stuck` at 56 s,
# 34 m before the goal (dc9a362's testbed). From the same cycles the problem with the target
# speed lowered (1.5-3.5 m/s) is optimal with a plan through the turn; the replanner now solves
# a stalled cycle whose cold rescue kept the warm plan once more at the bend's speed
# (bend_rescue_speed, 3.52 m/s here) and keeps that plan if it covers more within the stall
# check's window (sim/loop/src/replanner.cpp): one such rescue at 47.4 s, and the ego reaches
# its goal at 56.7 s.
# Drawn by `testbed draw` from family hersfeld_passable, seed 63 (attempt 4): route 268.191 m over 4 edges, 4 parked cars (narrowest gap 4.162 m), sharpest turn 8.458 m (car 4.893 m).
name: real_hersfeld_turn_after_row
map: ../maps/real_bad_hersfeld.net.xml
duration: 70.0
seed: 63
ego:
  route: ['26013145#0', '26013145#2', '26013145#3', '25946391']
  start: {lane: 0, pos: 3.876, speed: 5.479}
  goal: {edge: '25946391', pos: 21.448}
  target_speed: 8.822
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '26013145#2', lane: 0, pos: 17.424, lat: -0.501, length: 4.848, width: 1.846, angle: 2.312}
  - {edge: '26013145#2', lane: 0, pos: 25.204, lat: -0.617, length: 5.094, width: 1.829, angle: 0.228}
  - {edge: '26013145#2', lane: 0, pos: 46.979, lat: -0.537, length: 4.693, width: 1.935, angle: -0.609}
  - {edge: '26013145#3', lane: 0, pos: 62.642, lat: -0.449, length: 4.947, width: 1.893, angle: 3.414}
traffic:
  flows:
    - {route: ['26013145#0', '26013145#2', '26013145#3', '25946391'], lane: 0, period: 8.954, speed: 8.74, begin: 2.0}
    - {route: ['-26013145#3', '-26013145#2', '-26013145#1'], lane: 0, period: 9.918, speed: 9.745}
loop: {obstacle_margin: 0.3}
expect: success
