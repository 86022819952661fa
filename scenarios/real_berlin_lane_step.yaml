# Regression (issue 8, from berlin_passable seed 32 of the default campaign): where Berlin's
# -45875465 joins -45875465.50 the sidewalk widens and SUMO's lanes step 1.6 m sideways at a node
# of no length (an internal lane pointing straight across the road). The joined centre line had a
# sideways piece; the corridor's sides folded there into a throat 1.4 m wide, and the car stopped
# in front of it until the run ended `stuck`. The centre line now eases over the step along a
# ramp on the lane before it (route_jogs.hpp); the run reaches its goal.
name: real_berlin_lane_step
map: ../maps/real_berlin_adlershof.net.xml
duration: 40.0
seed: 32
ego:
  route: [-45875465, -45875465.50, 24152326#0]
  start: {lane: 1, pos: 26.0, speed: 6.0}
  goal: {edge: 24152326#0, pos: 20.0}
  target_speed: 8.016
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
traffic:
  flows:
    - {route: [-45875465, -45875465.50, 24152326#0], lane: 1, period: 9.647, speed: 8.729, begin: 2.0}
loop: {obstacle_margin: 0.3}
expect: success
