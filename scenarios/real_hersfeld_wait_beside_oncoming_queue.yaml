# Regression (issue 8: waiting for oncoming traffic counted as stuck; hersfeld_passable seed
# 130, out of sample: seeds 81-130 at 215ab64). The ego waits behind a parked car while a queue
# of oncoming cars stands beside it (at their light). The travel limit for the oncoming traffic
# lies a few metres beyond where the ego can go (the queue's predicted boxes stop it first), and
# a wait counted only within 1 m of the limit: `stuck` after 10 s ("corridor blocked 7.1 m ahead
# by oncoming traffic", 215ab64's testbed). Standing short of that limit with an oncoming
# vehicle between the front bumper and the limit is waiting now (is_waiting, monitor.hpp); the
# queue moves off at green and the ego reaches its goal at 107.9 s.
# Drawn by `testbed draw` from family hersfeld_passable, seed 130 (attempt 6): route 231.391 m over 5 edges, 2 parked cars (narrowest gap 4.147 m), sharpest turn 9.004 m (car 4.893 m), red lights up to 63.0 s.
name: real_hersfeld_wait_beside_oncoming_queue
map: ../maps/real_bad_hersfeld.net.xml
duration: 149.0
seed: 130
ego:
  route: ['-902042032#1', '-902042032#0', '-902040676#0', '-26135695#1', '902040675']
  start: {lane: 0, pos: 7.237, speed: 3.585}
  goal: {edge: '-26135695#1', pos: 55.837}
  target_speed: 8.835
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-902040676#0', lane: 0, pos: 25.907, lat: -0.382, length: 4.744, width: 1.844, angle: -2.808}
  - {edge: '-26135695#1', lane: 0, pos: 28.133, lat: -0.414, length: 5.126, width: 1.783, angle: -1.516}
traffic:
  flows:
    - {route: ['-902042032#1', '-902042032#0', '-902040676#0', '-26135695#1', '902040675'], lane: 0, period: 8.21, speed: 7.374, begin: 2.0}
    - {route: ['26135695#0', '902040676#0', '902042032#0', '902042032#1'], lane: 0, period: 17.433, speed: 9.458}
loop: {obstacle_margin: 0.3}
expect: success
