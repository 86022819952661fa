# Regression (issue 8, class 1, hersfeld_narrow seed 9): a parked car just past a 30-degree bend
# of the road leaves an open gap of 2.72 m (2.42 m of corridor at the 0.3 m margin, 0.15 m more
# than the six circles need). The plans kept to the lane's centre, which runs into the car, and
# slowed each cycle towards the place beside the car where they had to swerve in: stuck 3 m
# behind it (no progress for 10 s). Now (sim/loop/src/squeeze.cpp, loop.squeeze_slack) a tight
# open gap the reference runs into is squeezed like a blocked one (0.1 m margin, at most 5 m/s,
# the reference lined up with the gap's middle, also where the drivable reference would bend it);
# the ego reaches its goal.
# Drawn by `testbed draw` from family hersfeld_narrow, seed 9 (attempt 3): route 156.236 m over 2 edges, 3 parked cars (narrowest gap 2.724 m), sharpest turn 12.144 m (car 4.893 m).
name: real_hersfeld_narrow_gap_at_bend
map: ../maps/real_bad_hersfeld.net.xml
duration: 82.0
seed: 9
ego:
  route: ['-26013148#1', '26013146#0']
  start: {lane: 0, pos: 4.193, speed: 1.514}
  goal: {edge: '26013146#0', pos: 42.684}
  target_speed: 6.337
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-26013148#1', lane: 0, pos: 42.526, lat: 1.07, length: 4.303, width: 1.827, angle: 2.546}
  - {edge: '-26013148#1', lane: 0, pos: 73.581, lat: 1.046, length: 4.331, width: 1.895, angle: 0.621}
  - {edge: '-26013148#1', lane: 0, pos: 94.046, lat: 0.794, length: 5.069, width: 1.725, angle: -1.344}
loop: {obstacle_margin: 0.3}
expect: success
