# Regression (issue 8, class 7, the narrow gaps; hersfeld_narrow seed 13): parked cars leave a gap of
# 2.513 m, the car's width and two 0.3 m margins, which a careful driver passes slowly. With the
# margin the corridor beside them was narrower than six circles and 0.2 m (2.268 m): stuck at
# the block. Now (sim/loop/src/squeeze.cpp) the cars that close the corridor are
# passed with loop.squeeze_margin (0.1 m) at most at loop.squeeze_speed (5 m/s), the reference
# moved over to the gap's middle before them; the ego reaches its goal (summary.json counts
# the squeezed cars in squeezed_parked).
# Drawn by `testbed draw` from family hersfeld_narrow, seed 13 (attempt 14): route 194.082 m over 3 edges, 2 parked cars (narrowest gap 2.513 m), sharpest turn 9.547 m (car 4.893 m).
name: real_hersfeld_narrow_squeeze
map: ../maps/real_bad_hersfeld.net.xml
duration: 70.0
seed: 13
ego:
  route: ['26135695#0', '157535160', '218965108#0']
  start: {lane: 0, pos: 8.646, speed: 3.173}
  goal: {edge: '218965108#0', pos: 64.166}
  target_speed: 9.773
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '26135695#0', lane: 0, pos: 24.562, lat: 0.753, length: 5.112, width: 1.786, angle: 0.827}
  - {edge: '218965108#0', lane: 0, pos: 11.449, lat: 1.301, length: 4.633, width: 1.767, angle: -2.621}
loop: {obstacle_margin: 0.3}
expect: success
