# Regression (issue 8, moving obstacles; berlin_passable seed 46): the oncoming flow enters the
# network at the start of the reverse of the ego's second-to-last edge. SUMO inserted its car
# 22 m ahead of the ego at 6.5 m/s while the ego, at 8.5 m/s, was passing a parked car in that
# lane: no plan could avoid it, and the run ended in planner_failure at t = 22.6 s, still
# driving towards the car (3d23843). A flow's car now enters only with the ego 60 m clear of its
# entry (sumo_world_impl.hpp, kEntryClear).
# The draw, by `testbed draw` from family berlin_passable, seed 46 (attempt 1): route 259.956 m over 5 edges, 3 parked cars (narrowest gap 4.224 m), sharpest turn 7.536 m (car 4.893 m).
name: real_berlin_flow_entry_ahead
map: ../maps/real_berlin_adlershof.net.xml
duration: 93.0
seed: 46
ego:
  route: ['-187123053#4', '-187123053#3', '-140964905#5', '-140964905#2', '40191607#4']
  start: {lane: 1, pos: 2.975, speed: 1.537}
  goal: {edge: '40191607#4', pos: 64.381}
  target_speed: 9.003
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-140964905#5', lane: 0, pos: 6.952, lat: -0.434, length: 5.194, width: 1.799, angle: -0.47}
  - {edge: '-140964905#2', lane: 0, pos: 43.154, lat: -0.385, length: 5.035, width: 1.727, angle: -2.282}
  - {edge: '40191607#4', lane: 0, pos: 51.118, lat: -0.437, length: 4.208, width: 1.891, angle: -3.571}
traffic:
  flows:
    - {route: ['-187123053#4', '-187123053#3', '-140964905#5', '-140964905#2', '40191607#4'], lane: 1, period: 6.881, speed: 7.93, begin: 2.0}
    - {route: ['140964905#2', '140964905#5', '187123053#3', '187123053#4'], lane: 0, period: 10.756, speed: 6.46}
loop: {obstacle_margin: 0.3}
expect: success
