# Regression (issue 8: bends the car cannot take forwards; berlin_passable seed 94, out of
# sample: seeds 81-130 at 2937dd1; seed 90 and the in-sample -51, -66 stop at the same turn).
# The one-way Abtstrasse (23925123#1) turns right by 84 degrees into the one-way
# Anna-Seghers-Strasse (24152326#1) through a junction 7.6 m long (radius 5.20 m, the car's
# turning radius 4.89 m). The car stands at full lock (91 %) with its front at the exit road's
# outer kerb; scripts/bend_feasibility.py finds no forward path in the cycle-230 problem of
# seed 90 (least clearance -0.025 m with the circles, -0.021 m with the car's rectangle), as
# branch jext-outline found for -51 with an outline-exact corridor (fifteenth round). So
# `stuck` is the outcome (forward driving only); the family's turn rule does not see the exit
# road's edge and draws it as passable. The reason named the route's end 33 m ahead (bc9f0e3's testbed), classed as
# "stuck before the route's end"; it now names the turn: "at full lock (91 % of the car's
# tightest curvature) in the turn at s 179.9-187.5 m, radius 5.20 m".
# Drawn by `testbed draw` from family berlin_passable, seed 94 (attempt 2): route 180.872 m over 4 edges, 1 parked cars (narrowest gap 4.419 m), sharpest turn 5.198 m (car 4.893 m).
name: real_berlin_full_lock_turn
map: ../maps/real_berlin_adlershof.net.xml
duration: 66.0
seed: 94
ego:
  route: ['-23925119#3', '23925122#1', '23925123#1', '24152326#1']
  start: {lane: 0, pos: 7.652, speed: 2.366}
  goal: {edge: '24152326#1', pos: 1.0}
  target_speed: 9.869
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '23925122#1', lane: 0, pos: 4.546, lat: -0.59, length: 4.221, width: 1.72, angle: 3.142}
traffic:
  flows:
    - {route: ['-23925119#3', '23925122#1', '23925123#1', '24152326#1'], lane: 0, period: 6.729, speed: 7.635, begin: 2.0}
    - {route: ['-23925122#1', '23925119#3'], lane: 0, period: 10.265, speed: 6.979}
loop: {obstacle_margin: 0.3}
expect: stuck
