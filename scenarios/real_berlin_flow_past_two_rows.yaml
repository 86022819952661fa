# Regression (issue 8: a flow that never leaves the gap; berlin_passable seed 98, out of
# sample: seeds 81-130 at 2937dd1). The ego waits behind a row of two parked cars on the living
# street Süßer Grund (2.8 m/s) while a flow of oncoming cars (every 12.3 s) comes round the
# corner from Radickestraße, where a second row of two parked cars stands 20 m after the first.
# The first row's place for a held car was beside the second row, so no car could be held
# there; and a car was held only once the ego could go, when each car of the flow had passed
# its place by the time the one before had passed the ego. The ego waited 15 s, the planner
# then waited by itself for the car in the row, and the run ended stuck at 52.9 s, 62 m before
# the goal (bc9f0e3's testbed). Now a row whose held car would stand beside the next row holds
# it beyond that row, and the cars that can still stop are held while the ego waits for the
# ones that cannot: goal at 51.0 s, one oncoming car held.
# Drawn by `testbed draw` from family berlin_passable, seed 98 (attempt 1): route 235.629 m over 3 edges, 7 parked cars (narrowest gap 3.966 m), sharpest turn 5.542 m (car 4.893 m).
name: real_berlin_flow_past_two_rows
map: ../maps/real_berlin_adlershof.net.xml
duration: 91.0
seed: 98
ego:
  route: ['149611534#0', '149611534#1', '1066222296#0']
  start: {lane: 1, pos: 2.635, speed: 2.229}
  goal: {edge: '1066222296#0', pos: 22.105}
  target_speed: 8.328
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '149611534#0', lane: 1, pos: 45.416, lat: -0.466, length: 4.886, width: 1.706, angle: 2.855}
  - {edge: '149611534#0', lane: 1, pos: 72.406, lat: -0.366, length: 5.105, width: 1.853, angle: 3.958}
  - {edge: '149611534#1', lane: 1, pos: 59.305, lat: -0.305, length: 4.42, width: 1.861, angle: 3.779}
  - {edge: '149611534#1', lane: 1, pos: 92.786, lat: -0.459, length: 4.712, width: 1.738, angle: -3.482}
  - {edge: '149611534#1', lane: 1, pos: 102.8, lat: -0.238, length: 4.834, width: 1.873, angle: 3.363}
  - {edge: '1066222296#0', lane: 1, pos: 6.09, lat: -0.657, length: 4.352, width: 1.712, angle: -1.438}
  - {edge: '1066222296#0', lane: 1, pos: 18.933, lat: -0.375, length: 5.136, width: 1.716, angle: -2.34}
traffic:
  flows:
    - {route: ['149611534#0', '149611534#1', '1066222296#0'], lane: 1, period: 13.208, speed: 7.226, begin: 2.0}
    - {route: ['-1066222296#0', '-149611534#1', '-149611534#0'], lane: 1, period: 12.321, speed: 6.534}
loop: {obstacle_margin: 0.3}
expect: success
