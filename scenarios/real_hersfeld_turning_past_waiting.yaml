# Regression (issue 8, moving obstacles; hersfeld_passable seed 3): the ego waits in its lane
# (0.6 m/s) before a parked car while an oncoming car (flow1.0) turns past its front in a bend.
# Predicted with the offset it had from its lane's centre kept over the whole horizon and with
# the full margins (0.3 m, growing 0.5 m/s), its box reached the standing ego by 0.15 m: ten
# infeasible cycles, planner_failure at t = 19.6 s (3d23843). The offset now fades back to the
# lane's centre in 2 s (prediction.cpp), and a cycle with no plan against the full margins is
# solved against the vehicles with tight ones (0.1 m, growing 0.25 m/s; Replanner::plan): the
# ego waits and the car passes.
# The draw, by `testbed draw` from family hersfeld_passable, seed 3 (attempt 1): route 233.815 m over 1 edges, 4 parked cars (narrowest gap 4.208 m), sharpest turn none (car 4.893 m).
name: real_hersfeld_turning_past_waiting
map: ../maps/real_bad_hersfeld.net.xml
duration: 92.0
seed: 3
ego:
  route: ['-266888337#4']
  start: {lane: 0, pos: 6.312, speed: 3.914}
  goal: {edge: '-266888337#4', pos: 240.128}
  target_speed: 8.178
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-266888337#4', lane: 0, pos: 25.256, lat: -0.47, length: 4.278, width: 1.904, angle: -1.959}
  - {edge: '-266888337#4', lane: 0, pos: 42.946, lat: -0.464, length: 4.791, width: 1.842, angle: 3.305}
  - {edge: '-266888337#4', lane: 0, pos: 80.58, lat: -0.511, length: 4.992, width: 1.945, angle: -0.052}
  - {edge: '-266888337#4', lane: 0, pos: 140.805, lat: -0.422, length: 4.561, width: 1.884, angle: -0.619}
traffic:
  flows:
    - {route: ['-266888337#4'], lane: 0, period: 6.272, speed: 8.531, begin: 2.0}
    - {route: ['128898030#0'], lane: 0, period: 10.996, speed: 7.816}
loop: {obstacle_margin: 0.3}
expect: success
