# Regression (issue 8, moving obstacles; hersfeld_passable seed 28): SUMO inserted an oncoming
# flow's car 32 m ahead of the ego at 9.5 m/s while the ego, at 6.8 m/s, was in its lane passing
# a parked car: ten cycles without a plan, planner_failure at t = 24.5 s (3d23843). A flow's car
# now enters only with the ego 60 m clear of its entry (sumo_world_impl.hpp, kEntryClear).
# The draw, by `testbed draw` from family hersfeld_passable, seed 28 (attempt 1): route 196.878 m over 5 edges, 3 parked cars (narrowest gap 4.222 m), sharpest turn 5.533 m (car 4.893 m).
name: real_hersfeld_flow_entry_passing
map: ../maps/real_bad_hersfeld.net.xml
duration: 91.0
seed: 28
ego:
  route: ['26013145#3', '-25946390#1', '124416781#0', '124416781#1', '101371626#0']
  start: {lane: 0, pos: 3.854, speed: 3.196}
  goal: {edge: '101371626#0', pos: 1.0}
  target_speed: 6.789
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '26013145#3', lane: 0, pos: 51.544, lat: -0.437, length: 5.167, width: 1.815, angle: 2.433}
  - {edge: '-25946390#1', lane: 0, pos: 4.5, lat: -0.45, length: 4.375, width: 1.796, angle: 1.843}
  - {edge: '-25946390#1', lane: 0, pos: 39.489, lat: -0.399, length: 5.048, width: 1.7, angle: -1.979}
traffic:
  flows:
    - {route: ['26013145#3', '-25946390#1', '124416781#0', '124416781#1', '101371626#0'], lane: 0, period: 7.096, speed: 6.832, begin: 2.0}
    - {route: ['25946390#0', '-26013145#3'], lane: 0, period: 11.722, speed: 9.478}
loop: {obstacle_margin: 0.3}
expect: success
