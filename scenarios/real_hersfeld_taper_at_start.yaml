# Regression (issue 8: a taper first seen within the stopping distance; hersfeld_passable seed
# 90, out of sample: seeds 81-130). The ego starts at 3.9 m/s with its front bumper 6 m behind a
# parked car in its lane. The 5 m taper before the car's cut-out began 0.5 m ahead of the front
# bumper; the car could neither stop before its steps nor steer out by their depth at that
# speed (the same problem solves at 2 m/s), and every solve failed (planner_failure at 1.0 s).
# The taper now begins beyond the ego's shortest stopping distance (CorridorRequest::
# stop_distance): the ego steers out beside the car and reaches the goal.
# Drawn by `testbed draw` from family hersfeld_passable, seed 90 (attempt 1): route 268.458 m over 4 edges, 3 parked cars (narrowest gap 4.026 m), sharpest turn 5.036 m (car 4.893 m).
name: real_hersfeld_taper_at_start
map: ../maps/real_bad_hersfeld.net.xml
duration: 100.0
seed: 90
ego:
  route: ['50463836#0', '50463836#1', '50463835', '902040672#0']
  start: {lane: 0, pos: 5.938, speed: 3.861}
  goal: {edge: '50463835', pos: 155.743}
  target_speed: 8.415
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '50463836#0', lane: 0, pos: 18.065, lat: -0.295, length: 4.529, width: 1.857, angle: -3.654}
  - {edge: '50463836#1', lane: 0, pos: 13.998, lat: -0.367, length: 4.847, width: 1.771, angle: 3.864}
  - {edge: '50463835', lane: 0, pos: 29.031, lat: -0.642, length: 4.773, width: 1.766, angle: -0.467}
traffic:
  flows:
    - {route: ['50463836#0', '50463836#1', '50463835', '902040672#0'], lane: 0, period: 7.422, speed: 7.61, begin: 2.0}
    - {route: ['50463834#0', '-50463836#1', '-50463836#0'], lane: 0, period: 12.091, speed: 7.113}
loop: {obstacle_margin: 0.3}
expect: success
