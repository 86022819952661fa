# Regression (issue 8: a tooth in the corridor at a node inside a street; hersfeld_passable seed
# 83, out of sample: seeds 81-130). The route passes straight through a node whose junction
# outline is narrower than the street. There the far side of the corridor was the 0.3 m internal
# lane's own extent, 2.3 m inside the road (a tooth). The ego stopped in the 8 m bay between two
# parked cars with its front circle at the tooth, and was stuck at 55.3 s. A straight internal
# lane between two normal lanes now keeps at least the lesser of their extents
# (corridor_extents.cpp, internal_extent), and the ego reaches the goal.
# Drawn by `testbed draw` from family hersfeld_passable, seed 83 (attempt 3): route 275.675 m over 4 edges, 3 parked cars (narrowest gap 4.202 m), sharpest turn 5.698 m (car 4.893 m), red lights up to 8.0 s.
name: real_hersfeld_node_inside_street
map: ../maps/real_bad_hersfeld.net.xml
duration: 131.0
seed: 83
ego:
  route: ['-104709794#2', '28534932#5', '-244486738#1', '-244486738#0']
  start: {lane: 0, pos: 9.821, speed: 4.933}
  goal: {edge: '-244486738#0', pos: 59.848}
  target_speed: 6.742
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '-104709794#2', lane: 0, pos: 36.331, lat: -0.388, length: 4.316, width: 1.894, angle: 1.08}
  - {edge: '-244486738#1', lane: 0, pos: 6.377, lat: -0.472, length: 4.527, width: 1.881, angle: 1.683}
  - {edge: '-244486738#0', lane: 0, pos: 5.011, lat: -0.433, length: 4.99, width: 1.846, angle: -0.812}
traffic:
  flows:
    - {route: ['-104709794#2', '28534932#5', '-244486738#1', '-244486738#0'], lane: 0, period: 9.114, speed: 9.665, begin: 2.0}
    - {route: ['244486738#0', '244486738#1', '-28534932#6', '104709794#0'], lane: 0, period: 18.369, speed: 7.07}
loop: {obstacle_margin: 0.3}
expect: success
