# Regression (issue 8, from berlin_passable seed 5 of the default campaign): where Berlin's
# -35554229#1 forks beside a traffic island at (2970, 1077), the island's tip is a wedge that
# the road-surface clip's rays (every 0.5 m, across the path) crossed in under 0.5 m, so they
# took it for a seam between a lane and a junction and the corridor reached over it for 4.5 m;
# the car's corner cut the tip (`off_road` at t = 20.3 s). A thin off-road stretch that joins
# the road's edge on the next ray now counts as the edge (road_reach.cpp); the run reaches its
# goal.
name: real_berlin_island_tip
map: ../maps/real_berlin_adlershof.net.xml
duration: 45.0
seed: 5
ego:
  route: ['-1093549550#1', '-1093549550#0', '20553444', '-35554229#1', '-35554229#0', '-25771472#2']
  start: {lane: 1, pos: 3.028, speed: 3.811}
  goal: {edge: '-25771472#2', pos: 31.295}
  target_speed: 9.832
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-1093549550#0', lane: 1, pos: 30.241, lat: -0.337, length: 4.252, width: 1.843, angle: -1.762}
  - {edge: '-1093549550#0', lane: 1, pos: 42.057, lat: -0.392, length: 4.796, width: 1.763, angle: 2.901}
  - {edge: '-1093549550#0', lane: 1, pos: 49.227, lat: -0.302, length: 4.347, width: 1.811, angle: 3.735}
  - {edge: '-35554229#0', lane: 1, pos: 41.896, lat: -0.398, length: 4.286, width: 1.826, angle: -1.871}
traffic:
  flows:
    - {route: ['-1093549550#1', '-1093549550#0', '20553444', '-35554229#1', '-35554229#0', '-25771472#2'], lane: 1, period: 10.034, speed: 7.223, begin: 2.0}
    - {route: ['25771472#2', '35554229#0', '35554229#1', '35215636', '1093549489#1', '1093549550#1'], lane: 1, period: 8.315, speed: 8.48}
loop: {obstacle_margin: 0.3}
expect: success
