# Passes again (default campaigns at ed1a4cf, a2e0808 and 308bbec, iteration budget 60): with
# six circles it had ended planner_failure at 33.8 s against flow1.3 (eighth round); it is back
# in scenarios/ since the fourteenth round of issue 8.
# Regression (issue 8, predicted traffic on bends; known failure at f506684, planner_failure at
# 21.8 s, passes at traffic2): the oncoming flow1.1 comes down the street behind the corner and
# turns into the ego's road while the ego passes parked_3 before the corner. Its predicted box
# grew 0.5 m per second before and behind as a straight box along its heading in the turn, and
# reached across the inside of the bend; the box now grows only as far as its lane stays within
# 0.25 m of the box's centre line on a junction's internal lane (prediction.cpp). It reaches its
# goal at 39.2 s, but seven cycles fail (207, 211-215, 255: five in a row at most) and the
# other_guess rescue keeps cycles 165 and 218: still near the edge.
# Regression (issue 8, moving obstacles; berlin_passable seed 15 of the default campaign): the ego
# passes a parked car 30 m before a corner, its nose already out in the opposite lane, while an
# oncoming car (flow1.1) comes down the street behind the corner and turns into the ego's. The
# loop's guess, following the corridor, yields beside the parked car, where the predicted box
# (grown by 6 m at the end of the horizon, turning) leaves no room: ten cycles converged to local
# infeasibility and the run ended in planner_failure at t = 21.4 s (3d23843). The rescue from
# the other guess (along the lane's centre, Replanner::plan) finds the plan that completes the
# pass and turns the corner before the car arrives.
# The draw, by `testbed draw` from family berlin_passable, seed 15 (attempt 1): route 279.825 m over 4 edges, 6 parked cars (narrowest gap 4.126 m), sharpest turn 9.864 m (car 4.893 m).
name: real_berlin_turn_in_while_passing
map: ../maps/real_berlin_adlershof.net.xml
duration: 88.0
seed: 15
ego:
  route: ['-140964910#2', '-140964910#1', '25771472#2', '35554229#0']
  start: {lane: 1, pos: 5.484, speed: 5.654}
  goal: {edge: '35554229#0', pos: 1.0}
  target_speed: 9.852
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-140964910#2', lane: 1, pos: 51.337, lat: -0.336, length: 5.028, width: 1.825, angle: 2.323}
  - {edge: '-140964910#2', lane: 1, pos: 83.595, lat: -0.419, length: 4.914, width: 1.729, angle: 2.454}
  - {edge: '-140964910#1', lane: 1, pos: 5.542, lat: -0.568, length: 4.886, width: 1.791, angle: -0.903}
  - {edge: '-140964910#1', lane: 1, pos: 30.463, lat: -0.482, length: 4.883, width: 1.724, angle: -1.208}
  - {edge: '25771472#2', lane: 1, pos: 49.114, lat: -0.402, length: 4.802, width: 1.927, angle: 1.67}
  - {edge: '25771472#2', lane: 1, pos: 63.619, lat: -0.626, length: 4.35, width: 1.825, angle: 1.448}
traffic:
  flows:
    - {route: ['-140964910#2', '-140964910#1', '25771472#2', '35554229#0'], lane: 1, period: 7.453, speed: 8.046, begin: 2.0}
    - {route: ['-35554229#0', '-25771472#2', '140964910#1', '140964910#2'], lane: 1, period: 9.078, speed: 9.841}
loop: {obstacle_margin: 0.3}
expect: success
