# Regression (issue 8, from hersfeld_passable seed 31 of the default campaign): the route runs
# through a junction cluster over a route edge 0.2 m long (-541887705). Placed by moveToXY past
# that edge, the ego kept SUMO's lane continuations of it, and SUMO 1.15 aborted the process in
# MSVehicle::planMoveInternal (assertion `bestLaneConts.size() > 0`) at t = 45.2 s. The SUMO
# adapter now rebuilds them whenever the ego arrives on another lane; the run reaches its goal.
name: real_hersfeld_skipped_edge
map: ../maps/real_bad_hersfeld.net.xml
duration: 101.0
seed: 31
ego:
  route: ['-233150002', '-159950717#0', '-541887705', '128898030#0']
  start: {lane: 0, pos: 4.504, speed: 0.693}
  goal: {edge: '128898030#0', pos: 4.217}
  target_speed: 9.168
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-233150002', lane: 0, pos: 83.003, lat: -0.45, length: 4.568, width: 1.898, angle: -2.587}
  - {edge: '-233150002', lane: 0, pos: 166.305, lat: -0.393, length: 4.321, width: 1.792, angle: 1.677}
  - {edge: '-159950717#0', lane: 0, pos: 21.002, lat: -0.358, length: 4.383, width: 1.945, angle: 0.744}
traffic:
  flows:
    - {route: ['-233150002', '-159950717#0', '-541887705', '128898030#0'], lane: 0, period: 11.971, speed: 6.61, begin: 2.0}
    - {route: ['-266888337#4', '541887705', '159950717#0', '159950717#1'], lane: 0, period: 8.875, speed: 6.984}
loop: {obstacle_margin: 0.3}
expect: success
