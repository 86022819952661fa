# Regression (issue 8: waiting for oncoming traffic with room to steer out; hersfeld_passable
# seed 114, out of sample: seeds 81-130). A standing oncoming queue beside a parked car closes the
# corridor. The ego waited with its front bumper 0.3 m behind the parked car's wall; when the
# queue had gone it could not steer out beside the car, and every solve failed (planner_failure
# at 46.1 s). It now waits 4 m short of the parked cars beside the narrowing
# (corridor_limits.cpp, wait_before) and reaches the goal.
# Drawn by `testbed draw` from family hersfeld_passable, seed 114 (attempt 1): route 245.575 m over 6 edges, 3 parked cars (narrowest gap 4.112 m), sharpest turn 12.524 m (car 4.893 m), red lights up to 107.0 s.
name: real_hersfeld_wait_back_from_queue
map: ../maps/real_bad_hersfeld.net.xml
duration: 210.0
seed: 114
ego:
  route: ['244486732#0', '34750555#0', '244486735#0', '244486735#1', '244486735#3', '-443001709#1']
  start: {lane: 0, pos: 1.905, speed: 0.694}
  goal: {edge: '-443001709#1', pos: 99.083}
  target_speed: 7.475
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '244486735#3', lane: 0, pos: 8.341, lat: -0.427, length: 5.163, width: 1.885, angle: 0.66}
  - {edge: '-443001709#1', lane: 0, pos: 13.131, lat: -0.308, length: 4.692, width: 1.736, angle: 3.22}
  - {edge: '-443001709#1', lane: 0, pos: 61.07, lat: -0.311, length: 4.682, width: 1.83, angle: 1.873}
traffic:
  flows:
    - {route: ['244486732#0', '34750555#0', '244486735#0', '244486735#1', '244486735#3', '-443001709#1'], lane: 0, period: 14.994, speed: 7.196, begin: 2.0}
    - {route: ['443001709#0', '-244486735#3', '-244486735#1', '-244486735#0', '-34750555#0', '-244486732#0'], lane: 0, period: 9.428, speed: 8.849}
loop: {obstacle_margin: 0.3}
expect: success
