# (A known failure from f506684 until this session: with the closed loop's six circles it
# reaches its goal again, at 40.5 s in the default campaign at 100ca33.)
# Regression (issue 8, moving obstacles; berlin_passable seed 63): the ego passes a row of parked
# cars in the opposite lane when an oncoming car (flow1.1), first predicted 82 m ahead, comes
# round a bend. Braking leaves it in the car's lane where the prediction (grown by 3 m at 6 s)
# reaches it, and the corridor-following guess yields into that basin: ten cycles without a
# plan, planner_failure at t = 32.3 s (3d23843). The rescue from the other guess finds the plan
# that completes the pass and pulls in after the row before the car arrives.
# The draw, by `testbed draw` from family berlin_passable, seed 63 (attempt 2): route 264.634 m over 4 edges, 6 parked cars (narrowest gap 4.038 m), sharpest turn 6.855 m (car 4.893 m).
name: real_berlin_oncoming_end_of_row
map: ../maps/real_berlin_adlershof.net.xml
duration: 98.0
seed: 63
ego:
  route: ['-178028204#9', '-178028204#9.72', '-178028204#4', '-23788323']
  start: {lane: 1, pos: 1.896, speed: 5.321}
  goal: {edge: '-23788323', pos: 108.065}
  target_speed: 8.496
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-178028204#4', lane: 1, pos: 39.913, lat: -0.372, length: 5.142, width: 1.806, angle: -2.099}
  - {edge: '-23788323', lane: 1, pos: 17.212, lat: -0.388, length: 4.784, width: 1.897, angle: -1.887}
  - {edge: '-23788323', lane: 1, pos: 31.55, lat: -0.277, length: 4.528, width: 1.871, angle: -2.721}
  - {edge: '-23788323', lane: 1, pos: 41.861, lat: -0.436, length: 4.974, width: 1.932, angle: -2.414}
  - {edge: '-23788323', lane: 1, pos: 47.86, lat: -0.501, length: 4.438, width: 1.814, angle: 0.537}
  - {edge: '-23788323', lane: 1, pos: 77.054, lat: -0.504, length: 4.509, width: 1.713, angle: -0.222}
traffic:
  flows:
    - {route: ['-178028204#9', '-178028204#9.72', '-178028204#4', '-23788323'], lane: 1, period: 8.405, speed: 9.358, begin: 2.0}
    - {route: ['23788323', '178028204#4', '178028204#9', '178028204#9.13'], lane: 1, period: 14.577, speed: 7.292}
loop: {obstacle_margin: 0.3}
expect: success
