# Regression (issue 8, class 6, "passes with no safe end"; berlin_passable seed 53): a two-way
# residential street (one 3.2 m lane each way) with a row of three parked cars in the ego's lane
# (40 m, gaps under 15 m) and oncoming cars every 12.4 s at 9.5 m/s. The ego set out to pass the
# row with an oncoming car 100 m away, ended its plans beside the parked cars in the oncoming
# lane, and when the car's predicted box reached them no plan was feasible: planner_failure at
# 13.3 s. Now (sim/loop/src/pass_gap.cpp) the ego decides on the approach whether it can pass
# the row before the oncoming car in sight arrives; an oncoming car that can still stop
# comfortably waits beyond the row (SUMO holds it) while the ego passes, one that cannot is let
# through first. The ego reaches its goal (summary.json counts the holds in traffic_holds).
# Drawn by `testbed draw` from family berlin_passable, seed 53 (attempt 1): route 216.442 m over 2 edges, 4 parked cars (narrowest gap 4.06 m), sharpest turn 5.607 m (car 4.893 m).
name: real_berlin_oncoming_waits_for_pass
map: ../maps/real_berlin_adlershof.net.xml
duration: 77.0
seed: 53
ego:
  route: ['23788323', '-178028204#3']
  start: {lane: 1, pos: 4.441, speed: 5.517}
  goal: {edge: '-178028204#3', pos: 1.0}
  target_speed: 9.319
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '23788323', lane: 1, pos: 124.277, lat: -0.299, length: 4.35, width: 1.943, angle: -1.85}
  - {edge: '23788323', lane: 1, pos: 139.277, lat: -0.694, length: 4.288, width: 1.747, angle: 0.533}
  - {edge: '23788323', lane: 1, pos: 159.068, lat: -0.498, length: 4.608, width: 1.846, angle: -0.023}
  - {edge: '23788323', lane: 1, pos: 195.884, lat: -0.45, length: 5.117, width: 1.785, angle: -3.732}
traffic:
  flows:
    - {route: ['23788323', '-178028204#3'], lane: 1, period: 7.988, speed: 8.054, begin: 2.0}
    - {route: ['178028204#1', '-23788323'], lane: 1, period: 12.409, speed: 9.462}
loop: {obstacle_margin: 0.3}
expect: success
