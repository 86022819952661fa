# Regression (issue 8, class 7, the narrow gaps; berlin_narrow seed 19): parked cars leave a gap of
# 2.512 m, the car's width and two 0.3 m margins, which a careful driver passes slowly. With the
# margin the corridor beside them was narrower than six circles and 0.2 m (2.268 m): stuck at
# the block. Now (sim/loop/src/squeeze.cpp) the cars that close the corridor are
# passed with loop.squeeze_margin (0.1 m) at most at loop.squeeze_speed (5 m/s), the reference
# moved over to the gap's middle before them; the ego reaches its goal (summary.json counts
# the squeezed cars in squeezed_parked).
# Drawn by `testbed draw` from family berlin_narrow, seed 19 (attempt 1): route 260.158 m over 2 edges, 4 parked cars (narrowest gap 2.512 m), sharpest turn 12.079 m (car 4.893 m).
name: real_berlin_narrow_squeeze
map: ../maps/real_berlin_adlershof.net.xml
duration: 116.0
seed: 19
ego:
  route: ['140964924', '-178028204#4']
  start: {lane: 1, pos: 2.349, speed: 1.863}
  goal: {edge: '-178028204#4', pos: 28.098}
  target_speed: 6.839
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '140964924', lane: 1, pos: 31.856, lat: 0.886, length: 4.758, width: 1.873, angle: -1.264}
  - {edge: '140964924', lane: 1, pos: 91.194, lat: 0.7, length: 5.018, width: 1.909, angle: -0.859}
  - {edge: '140964924', lane: 1, pos: 106.027, lat: 1.374, length: 4.738, width: 1.719, angle: -1.373}
  - {edge: '140964924', lane: 1, pos: 142.693, lat: 1.273, length: 5.105, width: 1.868, angle: -1.505}
loop: {obstacle_margin: 0.3}
expect: success
