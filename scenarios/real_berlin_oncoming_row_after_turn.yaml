# Regression (issue 8, class 6, "passes with no safe end"; berlin_passable seed 47): the ego is
# beside a row of parked cars in the oncoming lane while oncoming cars come every 10.9 s that do
# not yield (SUMO keeps the ego on its own lane): planner_failure at 31.9 s, the plans running
# into the oncoming car's predicted box 4-5 s ahead. Now the ego decides before the row whether
# it can pass it before the oncoming car in sight arrives, and an oncoming car that can still
# stop comfortably waits beyond the row (sim/loop/src/pass_gap.cpp): it reaches its goal.
# Drawn by `testbed draw` from family berlin_passable, seed 47 (attempt 3): route 268.243 m over 6 edges, 4 parked cars (narrowest gap 4.224 m), sharpest turn 5.462 m (car 4.893 m).
name: real_berlin_oncoming_row_after_turn
map: ../maps/real_berlin_adlershof.net.xml
duration: 111.0
seed: 47
ego:
  route: ['-1093549550#0', '20553444', '-35554229#1', '-35554229#0', '-25771472#2', '140964910#1']
  start: {lane: 1, pos: 8.326, speed: 2.679}
  goal: {edge: '-25771472#2', pos: 90.474}
  target_speed: 7.381
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-1093549550#0', lane: 1, pos: 41.384, lat: -0.573, length: 4.966, width: 1.712, angle: -3.711}
  - {edge: '-1093549550#0', lane: 1, pos: 57.701, lat: -0.61, length: 4.33, width: 1.803, angle: -1.256}
  - {edge: '-25771472#2', lane: 1, pos: 44.411, lat: -0.395, length: 4.913, width: 1.755, angle: -2.254}
  - {edge: '-25771472#2', lane: 1, pos: 58.35, lat: -0.525, length: 4.761, width: 1.926, angle: 0.364}
traffic:
  flows:
    - {route: ['-1093549550#0', '20553444', '-35554229#1', '-35554229#0', '-25771472#2', '140964910#1'], lane: 1, period: 9.034, speed: 7.859, begin: 2.0}
    - {route: ['-140964910#1', '25771472#2', '35554229#0', '35554229#1', '35215636', '1093549489#1'], lane: 1, period: 10.912, speed: 6.012}
loop: {obstacle_margin: 0.3}
expect: success
