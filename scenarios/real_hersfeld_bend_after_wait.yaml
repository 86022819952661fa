# Regression (issue 8, "other planner failures"; hersfeld_passable seed 71): the ego waits at a
# travel limit 4 m ahead until 45 s, then sets off from standstill 12 m before a left bend of
# the one-lane street (radius of its centre 6.2 m) with a target speed of 9.3 m/s. Every cold
# solve (the cycle's and the rescue's) accelerated the iterates through the bend, and Ipopt ran
# out of iterations with the plan's end outside the corridor: ten failures in a row ended the
# run `planner_failure` at 46 s. The problem is feasible (its optimum at 3-5 m/s target speed
# is found in 10-12 iterations); the replanner now solves a cycle without a warm start that no
# other rescue solved once more with the target speed lowered to the speed the bend allows at
# half the centripetal limit (bend_rescue_speed, sim/loop/src/replanner.cpp), and the ego
# reaches its goal at 68.5 s.
# Drawn by `testbed draw` from family hersfeld_passable, seed 71 (attempt 1): route 187.785 m over 4 edges, 0 parked cars, sharpest turn 12.751 m (car 4.893 m).
name: real_hersfeld_bend_after_wait
map: ../maps/real_bad_hersfeld.net.xml
duration: 71.0
seed: 71
ego:
  route: ['23979551#0', '33139932', '240561452', '23979061']
  start: {lane: 0, pos: 6.175, speed: 0.776}
  goal: {edge: '240561452', pos: 33.587}
  target_speed: 9.308
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
traffic:
  flows:
    - {route: ['23979551#0', '33139932', '240561452', '23979061'], lane: 0, period: 12.616, speed: 7.253, begin: 2.0}
loop: {obstacle_margin: 0.3}
expect: success
