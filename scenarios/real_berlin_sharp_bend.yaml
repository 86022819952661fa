# Regression (issue 8, stalls: berlin_passable seed 34 of the default campaign, run berlin_passable-34):
# a bend of about 80 degrees in a narrow street: the car followed the lane's centre line,
# arrived pointing past the bend with its front circle at the outer side and ended `stuck` 52 m
# before the goal (4b182ec's testbed). The planner's reference is now
# eased through sharp bends (drivable_reference.hpp: wide before the bend, inside at its apex);
# the run reaches its goal.
name: real_berlin_sharp_bend
map: ../maps/real_berlin_adlershof.net.xml
duration: 133.0
seed: 34
ego:
  route: [153021549#1, 1102336903#0, -23925119#3, 23925122#1, 23925123#1]
  start: {lane: 0, pos: 3.243, speed: 2.645}
  goal: {edge: 23925123#1, pos: 46.891}
  target_speed: 6.507
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: 153021549#1, lane: 0, pos: 52.407, lat: -0.555, length: 4.657, width: 1.763, angle: -2.561}
traffic:
  flows:
    - {route: [153021549#1, 1102336903#0, -23925119#3, 23925122#1, 23925123#1], lane: 0, period: 13.495, speed: 6.565, begin: 2.0}
    - {route: [-23925122#1, 23925119#3], lane: 0, period: 18.999, speed: 7.827}
loop: {obstacle_margin: 0.3}
expect: success
