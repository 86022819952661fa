# Regression (issue 8, SUMO abort): at t = 23.4 s, with the ego's front on the internal lane
# :1208477963_1_0 just past Bad Hersfeld's 0.2 m edge 902040674#0, SUMO 1.15 aborted the process
# in MSVehicle::getBackPositionOnLane (`assert(false)`), called from flow0.0's planMove. moveToXY
# kept the ego on its lane and never updated the lanes its back covers: SUMO still listed it on
# the 0.2 m lane and the internal lane before it, which its back had left. The ego is now
# re-inserted where it stands after every step in which its back may be on the lanes behind
# (sumo_world_impl.hpp, clear_stale_further_lanes).
# Regression (issue 8, moving obstacles; hersfeld_passable seed 4): SUMO inserted an oncoming
# flow's car 36 m ahead of the ego at 9.2 m/s while the ego, at 9.4 m/s, was passing a parked car
# in its lane: no plan could avoid it, planner_failure at t = 13.8 s (3d23843). A flow's car now
# enters only with the ego 60 m clear of its entry (sumo_world_impl.hpp, kEntryClear).
# The draw, by `testbed draw` from family hersfeld_passable, seed 4 (attempt 2): route 232.197 m over 6 edges, 4 parked cars (narrowest gap 4.108 m), sharpest turn 6.154 m (car 4.893 m).
name: real_hersfeld_flow_entry_ahead
map: ../maps/real_bad_hersfeld.net.xml
duration: 80.0
seed: 4
ego:
  route: ['-157535160', '-26135695#1', '902040675', '902040674#0', '902040674#1', '-128341584']
  start: {lane: 0, pos: 8.571, speed: 1.098}
  goal: {edge: '-128341584', pos: 66.546}
  target_speed: 9.777
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-26135695#1', lane: 0, pos: 25.866, lat: -0.405, length: 5.096, width: 1.931, angle: -3.2}
  - {edge: '-26135695#1', lane: 0, pos: 37.825, lat: -0.428, length: 5.099, width: 1.755, angle: -2.992}
  - {edge: '-26135695#1', lane: 0, pos: 55.881, lat: -0.556, length: 5.113, width: 1.872, angle: -1.077}
  - {edge: '-128341584', lane: 0, pos: 7.184, lat: -0.426, length: 5.041, width: 1.782, angle: 3.452}
traffic:
  flows:
    - {route: ['-157535160', '-26135695#1', '902040675', '902040674#0', '902040674#1', '-128341584'], lane: 0, period: 14.242, speed: 8.444, begin: 2.0}
    - {route: ['26135695#0', '157535160'], lane: 0, period: 12.793, speed: 9.152}
loop: {obstacle_margin: 0.3}
expect: success
