# Regression (issue 8, moving obstacles; hersfeld_passable seed 36): a car of the flow behind the
# ego (flow0.1) comes round a bend 37 m behind it; seen across the route there, it is predicted
# as crossing traffic along its own lanes, which run into the ego's lane behind the ego and on
# through it while the ego slows down to wait for an oncoming car: ten infeasible cycles,
# planner_failure at t = 13.6 s (3d23843). A vehicle predicted into the ego's lane behind the
# ego now stays behind it (prediction.cpp, hold_behind): SUMO's car follows the ego.
# The draw, by `testbed draw` from family hersfeld_passable, seed 36 (attempt 2): route 280.311 m over 5 edges, 2 parked cars (narrowest gap 4.156 m), sharpest turn 4.915 m (car 4.893 m).
name: real_hersfeld_turn_in_behind
map: ../maps/real_bad_hersfeld.net.xml
duration: 105.0
seed: 36
ego:
  route: ['233791129#0', '65547466', '720137343#0', '104668976#0', '286119049']
  start: {lane: 0, pos: 8.783, speed: 2.313}
  goal: {edge: '286119049', pos: 66.479}
  target_speed: 8.312
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '65547466', lane: 0, pos: 43.762, lat: -0.391, length: 5.029, width: 1.807, angle: -3.09}
  - {edge: '286119049', lane: 0, pos: 24.601, lat: -0.453, length: 4.878, width: 1.721, angle: 1.566}
traffic:
  flows:
    - {route: ['233791129#0', '65547466', '720137343#0', '104668976#0', '286119049'], lane: 0, period: 7.059, speed: 7.259, begin: 2.0}
    - {route: ['-720137343#1', '-65547466'], lane: 0, period: 13.313, speed: 6.928}
loop: {obstacle_margin: 0.3}
expect: success
