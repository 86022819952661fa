# Regression (issue 8, class 6: passes with no safe end; hersfeld_passable seed 18 of the
# default campaign at 308bbec, run hersfeld_passable-18): at 40.6 s the ego comes into a V-bend
# behind which two parked cars (a 20 m row) take its lane; an oncoming car (flow1.4) is held
# beyond the row for the pass. At 40.7 s another oncoming car (flow1.3), 3 m ahead of the ego
# and already past the row's start, was taken as meeting the pass: the ego was told to wait
# 4 m before the row, just beyond the V, the held car was let go, and every plan then ended in
# its path (ten timeouts, planner_failure at 43.0 s, e107772's testbed). An oncoming car past
# the row's start passes the ego in its own lane and takes no gap now
# (sim/loop/src/pass_gap.cpp): the held car stays held, and the ego reaches its goal at 49.2 s.
# Drawn by `testbed draw` from family hersfeld_passable, seed 18 (attempt 6): route 263.084 m over 4 edges, 3 parked cars (narrowest gap 4.136 m), sharpest turn 9.859 m (car 4.893 m).
name: real_hersfeld_row_beyond_v_bend
map: ../maps/real_bad_hersfeld.net.xml
duration: 120.0
seed: 18
ego:
  route: ['902040671', '527053553#0', '527053553#1', '50463834#0']
  start: {lane: 0, pos: 1.336, speed: 3.298}
  goal: {edge: '50463834#0', pos: 91.073}
  target_speed: 6.639
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '50463834#0', lane: 0, pos: 30.517, lat: -0.337, length: 4.357, width: 1.908, angle: 3.358}
  - {edge: '50463834#0', lane: 0, pos: 71.837, lat: -0.391, length: 4.696, width: 1.809, angle: -3.572}
  - {edge: '50463834#0', lane: 0, pos: 86.733, lat: -0.352, length: 4.596, width: 1.844, angle: 2.116}
traffic:
  flows:
    - {route: ['902040671', '527053553#0', '527053553#1', '50463834#0'], lane: 0, period: 11.454, speed: 6.245, begin: 2.0}
    - {route: ['50463835'], lane: 0, period: 9.267, speed: 7.658}
loop: {obstacle_margin: 0.3}
expect: success
