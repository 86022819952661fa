# Regression (issue 8, the narrow gaps, berlin_narrow seed 13): after a squeezed gap, a second, open gap
# of 2.47 m of corridor (tight, 0.2 m more than the six circles need), approached at 8 m/s: ten
# planner failures in a row before it. Now (sim/loop/src/squeeze.cpp, loop.squeeze_slack) the
# tight open gap the reference runs into is squeezed and lined up with, slowly; the ego reaches
# its goal.
# Drawn by `testbed draw` from family berlin_narrow, seed 13 (attempt 1): route 241.543 m over 4 edges, 5 parked cars (narrowest gap 2.502 m), sharpest turn none (car 4.893 m).
name: real_berlin_narrow_open_gap
map: ../maps/real_berlin_adlershof.net.xml
duration: 90.0
seed: 13
ego:
  route: ['-35554226#3', '-35554226#2', '-35554226#1', '-140964927#4']
  start: {lane: 1, pos: 1.167, speed: 2.887}
  goal: {edge: '-140964927#4', pos: 28.52}
  target_speed: 8.692
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-35554226#3', lane: 1, pos: 39.926, lat: 1.305, length: 4.725, width: 1.9, angle: 1.042}
  - {edge: '-35554226#2', lane: 1, pos: 4.566, lat: 0.9, length: 5.037, width: 1.875, angle: -3.963}
  - {edge: '-35554226#2', lane: 1, pos: 29.439, lat: 0.69, length: 4.732, width: 1.715, angle: 3.734}
  - {edge: '-35554226#1', lane: 1, pos: 18.337, lat: 1.202, length: 5.056, width: 1.719, angle: 3.377}
  - {edge: '-140964927#4', lane: 1, pos: 22.185, lat: 1.221, length: 4.356, width: 1.753, angle: -3.909}
loop: {obstacle_margin: 0.3}
expect: success
