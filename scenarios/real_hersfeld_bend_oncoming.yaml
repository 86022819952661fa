# Bad Hersfeld (OpenStreetMap, see maps/ATTRIBUTION.md): a residential street that bends 90
# degrees to the right, two-way with a 3.2 m lane each way; cars parked at the kerb before and after
# the bend, and oncoming traffic that the ego must let through before it uses the opposite lane.
name: real_hersfeld_bend_oncoming
map: ../maps/real_bad_hersfeld.net.xml
duration: 60.0
seed: 42
ego:
  route: ['-25945925#3', '25945929#0', '830000331#1']
  start: {lane: 0, pos: 110.0, speed: 6.0}
  goal: {edge: '830000331#1', pos: 30.0}
  target_speed: 8.0
corridor: {lanes: whole_road}
parked:
  - {edge: '25945929#0', lane: 0, pos: 60.0, lat: -0.6}
  - {edge: '25945929#0', lane: 0, pos: 160.0, lat: -0.6}
traffic:
  flows:
    - {route: ['-830000331#4', '-25945929#1', '25945925#0'], period: 9.0, speed: 7.0, pos: 120.0, end: 40.0}
expect: success
#
# WAS A KNOWN FAILURE (measured with --iteration-budget 60 before the fix below): ended `planner_failure` at t = 31.0 s.
# At cycle 300 (t = 30.0 s) the ego is on the bend's second leg at s = 297.0 m, 20 m before the
# second parked car; the oncoming car flow0.2, 48 m ahead in its own lane, is on a lane segment
# heading 106 deg just before a 5 deg kink of the OSM polyline. The corridor builder sweeps
# oncoming traffic straight along its current heading over the horizon (6 s x 7 m/s = 42 m), so
# the swept box drifts 42 m x sin 5 deg = 3.7 m sideways, across the centre line into the ego's
# own lane: the travel limit drops from 6.7 m to 0 (cycles 300-308, "travel limit closer than the
# stopping distance") and then the box covers the ego itself ("start outside the corridor by
# 5.77 m"); 10 failed cycles in a row (301-310). A careful driver keeps to its lane and passes.
# Fix: sweep oncoming traffic along its lane (or its route), not along a straight line.
# FIXED (issue 8, fourth round; regression scenario since): oncoming traffic is predicted along
# the route in time instead of swept straight along its heading. Success at 53.5 s
# (--iteration-budget 60).
