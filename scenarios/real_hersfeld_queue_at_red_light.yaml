# Regression (issue 8: traffic that does not see the ego; hersfeld_passable seed 91, out of
# sample: seeds 81-130 at b7bde66). The ego stands 20 s at a red light with its front 1 m
# before the stop line. SUMO 1.15 did not see the ego it is given by moveToXY there: a car
# beside it changed into its lane onto it (keepRight; collision at 63.0 s), and with that
# change forbidden a car changed in behind it (speedGain) and, having no leader by SUMO's
# getLeader, drove into its back when the light turned green (85.9 s). The SUMO world now slows
# the car behind the ego to a speed it can stop at behind the ego, and keeps the cars beside
# it in their lanes (SumoWorldT::guard_ego; summary.json's traffic_yields). The light's red
# (up to 96 s) was not in the drawn duration either (87 s: timeout 2 s after green); the
# families' durations now add the longest red of every light on the route (signal_wait.hpp):
# 186.0 s, goal at 94.0 s.
# Drawn by `testbed draw` from family hersfeld_passable, seed 91 (attempt 2): route 235.976 m over 5 edges, 1 parked cars (narrowest gap 10.595 m), sharpest turn 5.607 m (car 4.893 m), red lights up to 96.0 s.
name: real_hersfeld_queue_at_red_light
map: ../maps/real_bad_hersfeld.net.xml
duration: 186.0
seed: 91
ego:
  route: ['160011851', '827717810#1', '720137341', '23979554', '225006793#0']
  start: {lane: 0, pos: 8.394, speed: 0.479}
  goal: {edge: '225006793#0', pos: 1.011}
  target_speed: 8.513
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '23979554', lane: 0, pos: 17.743, lat: -0.359, length: 4.526, width: 1.758, angle: 2.254}
traffic:
  flows:
    - {route: ['160011851', '827717810#1', '720137341', '23979554', '225006793#0'], lane: 0, period: 14.244, speed: 8.456, begin: 2.0}
    - {route: ['286119049'], lane: 0, period: 11.555, speed: 7.139}
loop: {obstacle_margin: 0.3}
expect: success
