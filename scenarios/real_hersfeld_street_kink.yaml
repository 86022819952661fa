# Regression (issue 8, from hersfeld_passable seed 66 of the default campaign): Bad Hersfeld's
# 50463835 and 50463834#0, the two directions of one street, lie side by side and kink by 85
# degrees at (415, 398). SUMO offsets lanes with mitred corners, so they meet there without a
# gap, but the road-departure check modelled a lane as capsules around its segments (round
# corners) and left a sliver between them; the ego's corner crossed it on the way round
# (`off_road` at (414.798, 398.883), t = 30.0 s). The road surface now has the lanes' mitred
# corners (road_surface.cpp); the run reaches its goal.
name: real_hersfeld_street_kink
map: ../maps/real_bad_hersfeld.net.xml
duration: 85.0
seed: 66
ego:
  route: [50463836#1, 50463835]
  start: {lane: 0, pos: 5.725, speed: 5.283}
  goal: {edge: 50463835, pos: 127.507}
  target_speed: 7.74
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: 50463836#1, lane: 0, pos: 56.946, lat: -0.598, length: 4.603, width: 1.74, angle: 1.413}
  - {edge: 50463835, lane: 0, pos: 26.196, lat: -0.508, length: 4.844, width: 1.85, angle: 3.086}
  - {edge: 50463835, lane: 0, pos: 110.253, lat: -0.425, length: 4.421, width: 1.875, angle: 3.69}
traffic:
  flows:
    - {route: [50463836#1, 50463835], lane: 0, period: 8.432, speed: 7.195, begin: 2.0}
    - {route: [50463834#0, -50463836#1], lane: 0, period: 14.533, speed: 8.676}
loop: {obstacle_margin: 0.3}
expect: success
